// `rnsplan identify MISSION.json RECORD.csv [--unknown LINK,...] [-o DIR] [--json]`: the
// inertial parameters of unknown links (a grasped payload) from a recorded free-floating motion
// through the momentum equations (identify/inertial_identification.hpp), with standard
// deviations, physical-consistency checks and the updated URDF, written through an OutputFolder.
// `rnsplan identify MISSION.json --design [...]`: the excitation trajectory for such a record
// (identify/excitation_design.hpp), written as a trajectory.csv that `simulate` accepts.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "identify/excitation_design.hpp"
#include "identify/inertial_identification.hpp"
#include "identify/motion_record.hpp"
#include "identify/periodic_fit.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/urdf_writer.hpp"
#include "planners/mission_planner.hpp"
#include "trajectory/export.hpp"
#include "trajectory/csv_reader.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::cli {
namespace {

struct IdentifyOptions {
  std::string mission;
  std::string record;
  std::vector<std::string> unknown;
  std::string out_dir;
  bool json = false;
  bool design = false;
  double duration = 20.0;
  int harmonics = 3;
  double period = 0.0;  // > 0: the record is a periodic excitation; q, dq fitted to its harmonics
  int evaluations = 300;
  std::uint32_t seed = 1;
};

// What one unknown link came out as.
struct LinkResult {
  std::string name;
  InertialParameters phi = InertialParameters::Zero();
  InertialParameters model_phi = InertialParameters::Zero();
  std::vector<bool> from_model;  // per parameter: a dependent column left at the model's value
  ParameterTransform covariance = ParameterTransform::Zero();  // of the ten parameters
  MassPropertiesSd sd;
  std::string inconsistency;     // empty when physically consistent
};

std::vector<double> toVector(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

nlohmann::json massJson(const InertialParameters& phi) {
  const MassProperties mp = massProperties(phi);
  nlohmann::json j;
  j["mass_kg"] = phi(0);
  j["com_m"] = {mp.com.x(), mp.com.y(), mp.com.z()};
  const Eigen::Matrix3d& I = mp.inertia_com;
  j["inertia_com_kg_m2"] = {{"ixx", I(0, 0)}, {"iyy", I(1, 1)}, {"izz", I(2, 2)},
                            {"ixy", I(0, 1)}, {"ixz", I(0, 2)}, {"iyz", I(1, 2)}};
  j["parameters"] = toVector(phi);
  return j;
}

// The unknown links: --unknown, else the mission's identify.unknown_links; InputError when none
// or a name is not a link.
std::vector<int> unknownFrames(const IdentifyOptions& opt, const Mission& mission, const RobotModel& model,
                               std::vector<std::string>& names_out) {
  const bool from_option = !opt.unknown.empty();
  const std::vector<std::string>& names = from_option ? opt.unknown : mission.identify.unknown_links;
  if (names.empty())
    throw InputError(mission.source, "/identify/unknown_links",
                     "no unknown links: list them here or give --unknown LINK,... (links: " +
                         joinNames(model.frameNames()) + ")");
  std::vector<int> frames;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string place = from_option ? "--unknown" : "/identify/unknown_links/" + std::to_string(i);
    const std::optional<int> f = model.findFrame(names[i]);
    if (!f)
      throw InputError(from_option ? "" : mission.source, place,
                       "no link \"" + names[i] + "\" in robot \"" + model.name() + "\" (links: " +
                           joinNames(model.frameNames()) + ")");
    if (std::find(frames.begin(), frames.end(), *f) != frames.end())
      throw InputError(from_option ? "" : mission.source, place, "link \"" + names[i] + "\" is named twice");
    frames.push_back(*f);
  }
  names_out = names;
  return frames;
}

int runDesign(const IdentifyOptions& opt, const Mission& mission) {
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  std::vector<std::string> names;
  const std::vector<int> frames = unknownFrames(opt, mission, model, names);
  const std::string dir = opt.out_dir.empty() ? "out/" + mission.name + "-design" : opt.out_dir;
  OutputFolder out(dir, {"trajectory.csv", "design.json"}, {opt.mission, mission.robot.urdf_path});

  Workspace ws(model);
  const IdentificationProblem problem = identificationProblem(model, frames);
  const IdentifiableSet set = identifiableSet(model, ws, problem);
  ExcitationSpec spec;
  spec.q_start = scene.q_start;
  spec.X_IB_start = scene.X_IB_start;
  spec.r_IG = scene.r_IG;
  for (int j = 0; j < model.numJoints(); ++j) {
    const bool wheel = std::find(scene.wheels.begin(), scene.wheels.end(), j) != scene.wheels.end();
    spec.moving.push_back(!wheel);
    spec.velocity_limit.push_back(model.jointBody(j).velocity_limit * mission.limits.joint_velocity_scale);
  }
  if (std::none_of(spec.moving.begin(), spec.moving.end(), [](bool m) { return m; }))
    throw InputError(mission.source, "/robot/reaction_wheels",
                     "every moving joint is a reaction wheel or locked: the excitation moves arm joints; unlock some");
  spec.acceleration_limit = mission.limits.joint_acceleration_rad_s2;
  spec.duration_s = opt.duration;
  spec.harmonics = opt.harmonics;
  spec.evaluations = opt.evaluations;
  spec.dt = mission.output.dt;
  spec.seed = opt.seed;
  const ExcitationDesign design = designExcitation(model, *scene.world, problem, set, spec);

  nlohmann::json report;
  report["mission"] = mission.name;
  report["unknown_links"] = names;
  report["identifiable"] = set.rank;
  report["duration_s"] = spec.duration_s;
  report["harmonics"] = spec.harmonics;
  report["seed"] = spec.seed;
  report["evaluations"] = design.evaluations;
  report["grid"] = spec.grid;
  report["condition_number"] = design.condition_number;
  report["random_condition_number"] = design.random_condition_number;
  report["feasible"] = design.feasible;
  if (!design.feasible) report["reason"] = design.infeasibility;
  out.write("design.json", report.dump(2) + "\n");
  if (design.feasible) out.write("trajectory.csv", trajectoryCsv(design.trajectory));
  out.commit();
  if (opt.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::printf("design       %s: %d identifiable combinations of %s\n", mission.name.c_str(), set.rank,
                joinNames(names).c_str());
    std::printf("             %.3g s, %d harmonics, %d evaluations: regressor condition number %.4g (random start "
                "of the same length %.4g)\n",
                spec.duration_s, spec.harmonics, design.evaluations, design.condition_number,
                design.random_condition_number);
    if (design.feasible)
      std::printf("trajectory   %s/trajectory.csv (within the limits, collision-free); record it with `simulate "
                  "--record`\n", dir.c_str());
    else
      std::printf("NOT feasible: %s\n", design.infeasibility.c_str());
  }
  return design.feasible ? kExitOk : kExitFailed;
}

int runIdentify(const IdentifyOptions& opt) {
  const Mission mission = parseMissionFile(opt.mission);
  if (opt.design) return runDesign(opt, mission);
  if (opt.record.empty())
    throw InputError("", "identify", "give the record CSV (MISSION.json RECORD.csv), or --design for an excitation");
  const RobotModel model = loadMissionRobot(mission);
  validateMissionAgainstRobot(mission, model);
  std::vector<std::string> names;
  const std::vector<int> frames = unknownFrames(opt, mission, model, names);

  const std::string robot_file = std::filesystem::path(mission.robot.urdf_path).filename().string();
  const std::string dir = opt.out_dir.empty() ? "out/" + mission.name + "-identify" : opt.out_dir;
  OutputFolder out(dir, {"identification.json", robot_file}, {opt.mission, opt.record, mission.robot.urdf_path});

  const TrajectoryFile file = readTrajectoryCsv(opt.record, model.jointNames());
  if (!file.has_base_twist && !file.has_base_pose)
    throw InputError(opt.record, "line 1",
                     "a record needs the base motion: the base pose base.x .. base.qz (differentiated) or the base "
                     "twist base.vx .. base.wz (base frame); identification from momentum needs the base to move");
  if (!file.has_base_twist && file.trajectory.samples.size() < 3)
    throw InputError(opt.record, "", "differentiating the base pose needs at least 3 samples");
  const std::vector<MotionSample> samples = motionSamples(file);

  Workspace ws(model);
  const IdentificationProblem problem = identificationProblem(model, frames);
  const IdentifiableSet set = identifiableSet(model, ws, problem);
  const bool periodic = opt.period > 0.0;
  const std::size_t fit_samples = 2 * (2 * static_cast<std::size_t>(opt.harmonics) + 1);
  if (periodic && samples.size() < fit_samples)
    throw InputError(opt.record, "", std::to_string(samples.size()) + " samples cannot be fitted to " +
                                         std::to_string(opt.harmonics) + " harmonics (need " +
                                         std::to_string(fit_samples) + "); give fewer --harmonics or a longer record");
  const PeriodicFit fit = periodic ? fitPeriodicJoints(samples, opt.period, opt.harmonics) : PeriodicFit{};
  const ParameterEstimate e = periodic ? estimateFromFittedRecord(model, ws, set, problem, fit, samples)
                                       : estimateParameters(set, problem, stackRegressor(model, ws, problem, samples));
  const bool excited = e.data_rank == set.rank && e.rows > set.rank;

  const Eigen::MatrixXd covariance = parameterCovariance(set, e);
  std::vector<LinkResult> links;
  for (std::size_t l = 0; l < frames.size(); ++l) {
    LinkResult r;
    r.name = names[l];
    r.model_phi = inertialParameters(model.frames()[frames[l]].inertia);
    r.phi = r.model_phi;
    r.from_model.assign(kInertialParameters, false);
    for (std::size_t k = 0; k < problem.columns.size(); ++k) {
      if (problem.columns[k].first != static_cast<int>(l)) continue;
      const int j = problem.columns[k].second;
      r.phi(j) = e.phi(static_cast<Eigen::Index>(k));
      r.from_model[j] = std::find(set.dependent.begin(), set.dependent.end(), static_cast<int>(k)) != set.dependent.end();
      for (std::size_t k2 = 0; k2 < problem.columns.size(); ++k2)
        if (problem.columns[k2].first == static_cast<int>(l))
          r.covariance(j, problem.columns[k2].second) = covariance(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k2));
    }
    if (excited) r.sd = massPropertiesSd(r.phi, r.covariance);
    r.inconsistency = physicalConsistency(r.phi);
    links.push_back(std::move(r));
  }
  const bool consistent = std::all_of(links.begin(), links.end(), [](const LinkResult& r) { return r.inconsistency.empty(); });
  const bool identified = excited && consistent;

  nlohmann::json report;
  report["mission"] = mission.name;
  report["record"] = opt.record;
  report["unknown_links"] = names;
  report["samples"] = samples.size();
  report["rows"] = e.rows;
  report["base_twist"] = file.has_base_twist ? "record" : "differentiated from the base pose";
  report["estimator"] = periodic ? "q, dq fitted to the period's harmonics; bias-compensated weighted least squares"
                                 : "least squares";
  if (periodic) {
    nlohmann::json jf;
    jf["period_s"] = fit.period_s;
    jf["harmonics"] = fit.harmonics;
    nlohmann::json sd = nlohmann::json::object();
    for (int j = 0; j < model.numJoints(); ++j)
      if (fit.fitted[static_cast<std::size_t>(j)])
        sd[model.jointName(j)] = {{"q", fit.q_residual_sd(j)}, {"dq", fit.dq_residual_sd(j)}};
    jf["residual_sd"] = sd;
    const Vector6d twist_sd = twistNoiseVariance(samples).cwiseSqrt();
    jf["twist_noise_sd"] = toVector(twist_sd);
    report["periodic_fit"] = jf;
  }
  report["parameters"] = problem.columns.size();
  report["identifiable"] = set.rank;
  report["data_rank"] = e.data_rank;
  report["condition_number"] = e.condition_number;
  report["residual_sd"] = e.sigma;
  nlohmann::json combos = nlohmann::json::array();
  const Eigen::VectorXd beta_model = baseParameters(set, problem.model_values);
  for (int i = 0; i < set.rank; ++i)
    combos.push_back({{"combination", combinationName(set, problem, i)},
                      {"estimate", e.beta(i)},
                      {"sd", e.beta_sd(i)},
                      {"model", beta_model(i)}});
  report["combinations"] = combos;
  nlohmann::json not_separable = nlohmann::json::array(), no_effect = nlohmann::json::array();
  for (const int k : set.dependent) {
    const bool none = std::find(set.without_effect.begin(), set.without_effect.end(), k) != set.without_effect.end();
    (none ? no_effect : not_separable).push_back(problem.column_names[static_cast<std::size_t>(k)]);
  }
  report["only_in_combination"] = not_separable;
  report["without_effect"] = no_effect;
  nlohmann::json jl = nlohmann::json::array();
  for (const LinkResult& r : links) {
    nlohmann::json j = massJson(r.phi);
    j["name"] = r.name;
    const Eigen::Matrix3d& I = r.sd.inertia_com;
    j["sd"] = {{"mass_kg", r.sd.mass},
               {"com_m", {r.sd.com.x(), r.sd.com.y(), r.sd.com.z()}},
               {"inertia_com_kg_m2",
                {{"ixx", I(0, 0)}, {"iyy", I(1, 1)}, {"izz", I(2, 2)}, {"ixy", I(0, 1)}, {"ixz", I(0, 2)}, {"iyz", I(1, 2)}}}};
    nlohmann::json kept = nlohmann::json::array();
    for (int k = 0; k < kInertialParameters; ++k)
      if (r.from_model[static_cast<std::size_t>(k)]) kept.push_back(inertialParameterName(k));
    j["kept_at_model_values"] = kept;
    j["model"] = massJson(r.model_phi);
    j["consistent"] = r.inconsistency.empty();
    if (!r.inconsistency.empty()) j["inconsistency"] = r.inconsistency;
    jl.push_back(j);
  }
  report["links"] = jl;
  report["identified"] = identified;
  std::string reason;
  if (!excited)
    reason = "the record excites " + std::to_string(e.data_rank) + " of the " + std::to_string(set.rank) +
             " identifiable combinations: the motion does not move the unknown links in enough directions; "
             "record an excitation from `identify --design`";
  else if (!consistent)
    reason = set.dependent.empty()
                 ? "an estimate is not physically consistent (see links); the record may be too short or too noisy"
                 : "an estimate is not physically consistent (see links): " + std::to_string(set.dependent.size()) +
                       " parameters are determined only in combination and kept at the model's values; name fewer "
                       "unknown links (a link on a joint next to another unknown one shares combinations with it)";
  if (!reason.empty()) report["reason"] = reason;
  report["urdf"] = identified ? nlohmann::json(robot_file) : nlohmann::json(nullptr);

  out.write("identification.json", report.dump(2) + "\n");
  if (identified) {
    std::vector<std::pair<std::string, MassProperties>> updated;
    for (const LinkResult& r : links) updated.emplace_back(r.name, massProperties(r.phi));
    out.write(robot_file, urdfWithLinkInertias(mission.robot.urdf_path, updated, dir));
  }
  out.commit();

  if (opt.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::printf("identify     %s: %s\n", mission.name.c_str(), opt.record.c_str());
    std::printf("             %zu samples (%d rows), base twist %s\n", samples.size(), e.rows,
                file.has_base_twist ? "from the record" : "differentiated from the base pose");
    if (periodic)
      std::printf("             q, dq fitted to %d harmonics of a %.6g s period (sd include the fit's)\n", fit.harmonics,
                  fit.period_s);
    std::printf("identifiable %d of %zu parameters (%zu only in combination, %zu without effect); regressor "
                "condition number %.3g, residual sd %.3g\n",
                set.rank, problem.columns.size(), not_separable.size(), no_effect.size(), e.condition_number, e.sigma);
    for (int i = 0; i < set.rank; ++i)
      std::printf("  %-40s %14.8g +- %-10.3g (model %.6g)\n", combinationName(set, problem, i).c_str(), e.beta(i),
                  e.beta_sd(i), beta_model(i));
    const auto list = [](const nlohmann::json& names) {
      std::string out;
      for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
      return out;
    };
    if (!not_separable.empty())
      std::printf("only in the combinations above (kept at the model's values): %s\n", list(not_separable).c_str());
    if (!no_effect.empty())
      std::printf("without effect on the momentum (not identifiable, kept): %s\n", list(no_effect).c_str());
    for (const LinkResult& r : links) {
      const MassProperties mp = massProperties(r.phi);
      const MassPropertiesSd& sd = r.sd;
      std::printf("link %s: mass %.6g +- %.2g kg, com (%.6g, %.6g, %.6g) +- (%.2g, %.2g, %.2g) m,\n"
                  "             inertia about the com diag (%.6g, %.6g, %.6g) +- (%.2g, %.2g, %.2g) kg m^2%s\n",
                  r.name.c_str(), r.phi(0), sd.mass, mp.com.x(), mp.com.y(), mp.com.z(), sd.com.x(), sd.com.y(),
                  sd.com.z(), mp.inertia_com(0, 0), mp.inertia_com(1, 1), mp.inertia_com(2, 2), sd.inertia_com(0, 0),
                  sd.inertia_com(1, 1), sd.inertia_com(2, 2),
                  r.inconsistency.empty() ? "" : ("; NOT CONSISTENT: " + r.inconsistency).c_str());
    }
    if (identified)
      std::printf("identified: updated robot %s/%s, report %s/identification.json\n", dir.c_str(), robot_file.c_str(),
                  dir.c_str());
    else
      std::printf("NOT identified: %s (report %s/identification.json)\n", reason.c_str(), dir.c_str());
  }
  return identified ? kExitOk : kExitFailed;
}

}  // namespace

void setupIdentify(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<IdentifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "identify",
      "Estimate the inertial parameters (mass, centre of mass, inertia) of unknown links, e.g. a\n"
      "grasped payload, from a recorded free-floating motion, without joint torques: under zero\n"
      "momentum the system momentum is linear in the parameters, Y(q, dq, base twist) phi = 0 at\n"
      "every sample, and the known links fix the scale. Reports which combinations the motion can\n"
      "determine at all (pivoted QR of the regressor), their estimates with standard deviations\n"
      "(from the residual), the regressor's condition number, and each link's mass, com and\n"
      "inertia checked for physical consistency (m > 0, triangle inequality). Writes\n"
      "identification.json and, when identified, the robot's URDF with the links' new <inertial>\n"
      "into DIR. The record needs t, q.<joint>, dq.<joint> and the base pose base.x .. base.qz\n"
      "(`simulate --record` writes one); its base twist base.vx .. base.wz (base frame) is used\n"
      "when present, else the pose is differentiated. The motion must move the unknown links in\n"
      "enough directions: `identify --design` makes such a motion. Unknown links default to the\n"
      "mission's identify.unknown_links.\n"
      "Example (the digital twin of docs/identify.md: design, record on the true robot, identify):\n"
      "  rnsplan identify missions/digital-twin/servicer7-twin-believed.json --design -o out/d\n"
      "  rnsplan simulate missions/digital-twin/servicer7-twin-true.json out/d/trajectory.csv \\\n"
      "      --record out/record.csv --noise 0.0001\n"
      "  rnsplan identify missions/digital-twin/servicer7-twin-believed.json out/record.csv --period 20 \\\n"
      "      -o out/id\n"
      "Exit: 0 identified; 1 not (the record does not excite every combination, or an estimate is\n"
      "not physical: the report says which); 2 invalid input; 4 DIR cannot be written.");
  sub->add_option("mission", opt->mission, "mission file (JSON, format 1): the robot and its start")->required();
  sub->add_option("record", opt->record, "motion record CSV (e.g. from simulate --record); not with --design");
  sub->add_option("--unknown", opt->unknown, "unknown links, comma-separated (default: identify.unknown_links)")
      ->delimiter(',');
  sub->add_option("-o,--output", opt->out_dir, "output folder (default out/<mission name>-identify/)");
  sub->add_flag("--json", opt->json, "print the report as JSON");
  auto* design = sub->add_flag("--design", opt->design,
                "design the excitation instead: a Fourier joint trajectory (rest at both ends) within the limits,\n"
                "collision-free, minimizing the regressor's condition number; writes trajectory.csv and\n"
                "design.json into DIR (default out/<mission name>-design/)");
  sub->add_option("--duration", opt->duration, "--design: trajectory length T in s (default 20)")->check(finiteIn(1.0, 3600.0));
  sub->add_option("--harmonics", opt->harmonics,
                  "harmonics of the Fourier series: of the --design, or those --period fits (default 3)")
      ->check(CLI::Range(1, 10));
  auto* period = sub->add_option("--period", opt->period,
                  "the record is a periodic excitation of this period in s (the --design's --duration): q and dq\n"
                  "are fitted to its --harmonics before identification, which removes the bias their noise puts\n"
                  "in the regressor; the sd include the fit's uncertainty (docs/identify.md)")
      ->check(finiteIn(1e-3, 1e6));
  period->excludes(design);
  sub->add_option("--evaluations", opt->evaluations, "--design: optimizer budget (default 300)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--seed", opt->seed, "--design: seed of the random start (default 1)");
  sub->callback([opt, &exit_code] { exit_code = runIdentify(*opt); });
}

}  // namespace rnsplan::cli
