// `rnsplan control MISSION.json [-o DIR] [--quiet]`: the dynamic reactionless control
// experiment of a flexible-base mission (planners/reactionless_control.hpp): three simulated
// runs (without compensation, with it, with it and a model error), one CSV each and
// report.json in DIR, written through an OutputFolder.
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/robot_model.hpp"
#include "planners/reactionless_control.hpp"
#include "trajectory/export.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::cli {
namespace {

struct ControlCliOptions {
  std::string mission;
  std::string out_dir;
  bool quiet = false;
};

std::string runCsv(const ControlExperiment& e, const ControlRun& run) {
  std::ostringstream o;
  o.precision(10);
  o << "t";
  for (const std::string& c : e.coordinates) o << ",deflection." << c;
  for (const std::string& c : e.coordinates) o << ",reaction." << c;
  o << ",error.driven,error.compensating,cond_Hbc";
  for (const std::string& j : e.joints) o << ",tau." << j;
  o << "\n";
  for (const ControlSample& s : run.samples) {
    o << s.t;
    for (Eigen::Index i = 0; i < s.deflection.size(); ++i) o << "," << s.deflection(i);
    for (Eigen::Index i = 0; i < s.reaction.size(); ++i) o << "," << s.reaction(i);
    o << "," << s.driven_error << "," << s.compensating_error << "," << s.condition;
    for (Eigen::Index i = 0; i < s.tau.size(); ++i) o << "," << s.tau(i);
    o << "\n";
  }
  return o.str();
}


nlohmann::json reportJson(const Mission& mission, const ControlExperiment& e) {
  nlohmann::json r;
  r["mission"] = mission.name;
  r["solved"] = true;  // the experiment ran; regress reads the ratios
  r["coordinates"] = e.coordinates;
  r["measured_coordinate"] = e.coordinates[e.measured];
  r["phase_ends_s"] = e.phase_ends;
  r["natural_frequency_hz"] = e.natural_frequency_hz;
  r["damping_ratio"] = e.damping_ratio;
  r["reaction_ratio"] = finiteOrNull(e.reaction_ratio);
  r["reaction_ratio_model_error"] = finiteOrNull(e.reaction_ratio_model_error);
  r["compensating_feedback"] = mission.control->rns_feedback ? "rns" : "pd";
  r["compensating_rate"] = mission.control->rns_rate ? "rns" : "zero";
  r["runs"] = nlohmann::json::array();
  for (const ControlRun& run : e.runs)
    r["runs"].push_back({{"name", run.name},
                         {"compensate", run.compensate},
                         {"mass_error", run.mass_error},
                         {"phase_peak_reaction", run.phase_peak},
                         {"condition_Hbc_max", run.condition_max},
                         {"file", run.name + ".csv"}});
  r["warnings"] = e.warnings;
  return r;
}

void printReport(const Mission& mission, const ControlExperiment& e, const std::string& dir) {
  const std::string unit = e.coordinates[e.measured] == "x" || e.coordinates[e.measured] == "y" ||
                                   e.coordinates[e.measured] == "z"
                               ? "N"
                               : "N m";
  std::printf("control      %s: base on springs (%zu coordinates), reaction measured on %s [%s]\n",
              mission.name.c_str(), e.coordinates.size(), e.coordinates[e.measured].c_str(), unit.c_str());
  for (std::size_t i = 0; i < e.coordinates.size(); ++i)
    std::printf("base         %-5s natural frequency %.3g Hz, damping ratio %.3g (joints held at the start)\n",
                e.coordinates[i].c_str(), e.natural_frequency_hz[i], e.damping_ratio[i]);
  std::printf("%-16s", "peak |reaction|");
  double from = 0.0;
  for (double end : e.phase_ends) {
    std::printf("  %5.2f-%-5.2f s", from, end);
    from = end;
  }
  std::printf("  after %-5.2f s   cond(H_bc) max\n", from);
  for (const ControlRun& run : e.runs) {
    std::printf("%-16s", run.name.c_str());
    for (double p : run.phase_peak) std::printf("  %13.4g", p);
    if (run.compensate)
      std::printf("  %14.3g\n", run.condition_max);
    else
      std::printf("  %14s\n", "-");
  }
  std::printf("ratio        first phase, compensated / uncompensated %.3g", e.reaction_ratio);
  if (std::isfinite(e.reaction_ratio_model_error))
    std::printf("; with the model error %.3g", e.reaction_ratio_model_error);
  std::printf("\noutputs      %s\n", dir.c_str());
}

int runControl(const ControlCliOptions& opt) {
  const Mission mission = parseMissionFile(opt.mission);
  if (!mission.control)
    throw InputError(opt.mission, "/control",
                     "missing: rnsplan control runs the \"control\" section of a flexible-base mission (see the README)");
  const RobotModel robot = loadMissionRobot(mission);
  validateMissionAgainstRobot(mission, robot);
  const std::string dir = opt.out_dir.empty() ? "out/" + mission.name : opt.out_dir;
  std::vector<std::string> inputs{opt.mission, mission.robot.urdf_path};
  if (!mission.control->motion_csv_path.empty()) inputs.push_back(mission.control->motion_csv_path);
  OutputFolder out(dir, {"uncompensated.csv", "compensated.csv", "model-error.csv", "report.json"}, inputs);
  const ControlExperiment e = runControlExperiment(mission, robot, mission.output.dt);
  for (const ControlRun& run : e.runs) out.write(run.name + ".csv", runCsv(e, run));
  out.write("report.json", reportJson(mission, e).dump(2) + "\n");
  out.commit();
  if (!opt.quiet) {
    for (const std::string& w : e.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    printReport(mission, e, dir);
  }
  return kExitOk;
}

}  // namespace

void setupControl(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ControlCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "control",
      "Dynamic reactionless control on a flexible base (the DLR Justin experiment): the mission's\n"
      "/base/flexible puts the base on springs and dampers, /control names the compensating\n"
      "joints, the spline the driven joints follow and the P gains. The controller gives the\n"
      "compensating joints the acceleration that nulls the base reaction of its model and adds\n"
      "an augmented PD (the compensating joints are regulated back to their start; by default\n"
      "their PD acts through the reaction null space while the driven joints move and returns\n"
      "them over /control/return_s afterwards, /control/compensating_feedback). Three runs\n"
      "are simulated from rest at the springs' static deflection: uncompensated (PD and\n"
      "feedforward of the driven motion only), compensated, and compensated with the link masses\n"
      "of the simulated robot off by +-/control/model_error/mass_fraction. Writes\n"
      "uncompensated.csv, compensated.csv, model-error.csv (t, deflection.<c>, reaction.<c>: what\n"
      "the robot exerts on its support, error.driven, error.compensating, cond_Hbc, tau.<joint>)\n"
      "and report.json (peak reaction per phase, the ratios regress checks) into DIR.\n"
      "Exit: 0 done; 2 invalid input; 4 DIR cannot be written.");
  sub->add_option("mission", opt->mission, "mission file (JSON, format 1) with base and control sections")->required();
  sub->add_option("-o,--output", opt->out_dir, "output folder (default out/<mission name>/)");
  sub->add_flag("--quiet", opt->quiet, "print nothing on success");
  sub->callback([opt, &exit_code] { exit_code = runControl(*opt); });
}

}  // namespace rnsplan::cli
