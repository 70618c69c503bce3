// `rnsplan simulate MISSION.json TRAJECTORY.csv [--step S] [--json] [--record FILE [--noise F |
// --sensor-noise default|KEY=SD,...] [--noise-seed N]]`: the independent dynamic check of a trajectory
// (planners/trajectory_simulation.hpp), printed as a report; optionally the simulated motion
// written as a record for `identify`, with seeded measurement noise, relative or a sensor's in
// physical units (identify/motion_record.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/plan_folder.hpp"
#include "identify/motion_record.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/limits.hpp"
#include "planners/mission_planner.hpp"
#include "planners/trajectory_simulation.hpp"
#include "trajectory/csv_reader.hpp"
#include "trajectory/export.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::cli {
namespace {

struct SimulateOptions {
  std::string mission;
  std::string trajectory;
  double step = 0.0;
  double servo = SimulationOptions::kDefaultServoBandwidth;
  bool json = false;
  std::string record;
  double noise = 0.0;
  std::vector<std::string> sensor_noise;  // --sensor-noise items: "default" or KEY=SD
  std::uint32_t noise_seed = 1;
};

// Bounds of the options: the step at least the CSV's finest sample spacing, at most 1 s; the
// servo at most 1000 rad/s, so that w h <= 1 at the default step (<= 1 ms), well inside RK4's
// stability bound (w h < 2.8).
constexpr double kMinStep = 1e-6, kMaxStep = 1.0, kMaxServo = 1e3;
// Largest sensor noise sd, in the channel's unit (rad, rad/s, m, m/s): a radian or a metre of
// noise measures nothing of an arm's motion and is a unit mistake; it also keeps the noisy
// record within the ranges the CSV reader accepts.
constexpr double kMaxSensorSd = 1.0;

// The channel classes of --sensor-noise: key, unit, member of SensorNoise.
struct SensorChannel {
  const char* key;
  const char* unit;
  double SensorNoise::*sd;
};
constexpr std::array<SensorChannel, 6> kSensorChannels{{{"q", "rad", &SensorNoise::q_rad},
                                                         {"dq", "rad/s", &SensorNoise::dq_rad_s},
                                                         {"position", "m", &SensorNoise::position_m},
                                                         {"attitude", "rad", &SensorNoise::attitude_rad},
                                                         {"velocity", "m/s", &SensorNoise::velocity_m_s},
                                                         {"rate", "rad/s", &SensorNoise::rate_rad_s}}};

// "q=2e-06 rad, dq=0.0003 rad/s, ..." of a noise model (units or not).
std::string sensorNoiseText(const SensorNoise& noise, bool units) {
  std::string out;
  for (const SensorChannel& c : kSensorChannels)
    out += (out.empty() ? "" : ", ") + std::string(c.key) + "=" + shortNumber(noise.*c.sd) +
           (units ? std::string(" ") + c.unit : "");
  return out;
}

// --sensor-noise: "default", or KEY=SD items; the channels not named keep their defaults.
SensorNoise parseSensorNoise(const std::vector<std::string>& items) {
  SensorNoise noise;
  if (items.size() == 1 && items.front() == "default") return noise;
  std::vector<std::string> seen;
  const std::string example = "e.g. --sensor-noise q=2e-6,rate=1e-5 (defaults: " + sensorNoiseText(SensorNoise{}, false) + ")";
  for (const std::string& item : items) {
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const auto c = std::find_if(kSensorChannels.begin(), kSensorChannels.end(),
                                [&](const SensorChannel& ch) { return key == ch.key; });
    if (eq == std::string::npos || c == kSensorChannels.end())
      throw InputError("--sensor-noise", "\"" + item + "\"",
                       "not KEY=SD with KEY one of q, dq, position, attitude, velocity, rate (or the whole option "
                       "\"default\"); " + example);
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw InputError("--sensor-noise", "\"" + item + "\"", key + " is given twice; name each channel once");
    seen.push_back(key);
    const std::string value = item.substr(eq + 1);
    double sd = 0.0;
    std::size_t used = 0;
    try {
      sd = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || !std::isfinite(sd) || sd < 0.0 || sd > kMaxSensorSd)
      throw InputError("--sensor-noise", "\"" + item + "\"",
                       "the sd must be a number in [0, " + shortNumber(kMaxSensorSd) + "] " + c->unit + "; " + example);
    noise.*(c->sd) = sd;
  }
  return noise;
}

std::string failedLimits(const SimulationReport& r) {
  std::string out;
  for (const LimitCheck& c : r.checks)
    if (!c.passed) out += (out.empty() ? "" : "; ") + c.what + " (" + c.limit_source + ")";
  return out;
}

void printReport(const Mission& mission, const std::string& csv, const SimulationReport& r) {
  std::printf("simulate     %s: %s\n", mission.name.c_str(), csv.c_str());
  std::printf("             %zu samples, %.3f s, RK4 step %.3g s (%zu steps)\n", r.samples, r.duration_s, r.step_s,
              r.steps);
  if (r.servo_bandwidth_rad_s > 0.0)
    std::printf("servo        %.3g rad/s: peak servo torque %.3g (%.3g of the inverse-dynamics torque)\n",
                r.servo_bandwidth_rad_s, r.servo_torque_max, r.servo_torque_relative);
  else
    std::printf("servo        off: inverse-dynamics torques replayed open loop\n");
  std::printf("attitude     error max %.3g rad, final %.3g rad (tolerance %.3g rad)\n", r.attitude_error_rad_max,
              r.attitude_error_rad_final, mission.reaction.attitude_tolerance_rad);
  std::printf("momentum     residual |P| %.3g N s, |L| %.3g N m s (relative %.3g)\n", r.momentum_linear_max,
              r.momentum_angular_max, r.momentum_relative_max);
  if (r.has_base_prediction)
    std::printf("base pose    predicted vs simulated: position %.3g m, attitude %.3g rad\n",
                r.base_position_prediction_error_m_max, r.base_attitude_prediction_error_rad_max);
  else
    std::printf("base pose    no prediction in the CSV\n");
  std::printf("             simulated at the end: xyz (%.6g, %.6g, %.6g) m\n", r.p_IB_final.x(), r.p_IB_final.y(),
              r.p_IB_final.z());
  std::printf("tracking     max |q_sim - q_csv| %.3g (%s), max |dq_sim - dq_csv| %.3g\n", r.tracking_error_max,
              r.tracking_error_joint.empty() ? "-" : r.tracking_error_joint.c_str(), r.tracking_rate_error_max);
  std::printf("limits       samples: q outside the URDF range by %.3g (%s), speed peak %.3g of the limit (%s)\n",
              r.joint_position_excess_max,
              r.joint_position_excess_joint.empty() ? "-" : r.joint_position_excess_joint.c_str(),
              r.joint_velocity_fraction_max,
              r.joint_velocity_fraction_joint.empty() ? "-" : r.joint_velocity_fraction_joint.c_str());
  std::printf("             effort peak %.3g of the limit (%s); interval means: acceleration peak %.3g of the limit (%s)\n",
              r.joint_effort_fraction_max, r.joint_effort_fraction_joint.empty() ? "-" : r.joint_effort_fraction_joint.c_str(),
              r.joint_acceleration_fraction_max,
              r.joint_acceleration_fraction_joint.empty() ? "-" : r.joint_acceleration_fraction_joint.c_str());
  std::printf("             jerk peak %.3g of limits.joint_jerk_rad_s3 (%s)%s\n", r.joint_jerk_fraction_max,
              r.joint_jerk_fraction_joint.empty() ? "-" : r.joint_jerk_fraction_joint.c_str(),
              mission.limits.jerk_explicit ? "" : "; not a check: the mission does not set the limit");
  if (!mission.robot.reaction_wheels.empty())
    std::printf("wheels       speed peak %.3g of the limit (%s), torque peak %.3g of the effort limit (%s)\n",
                r.wheel_speed_fraction_max, r.wheel_speed_fraction_wheel.empty() ? "-" : r.wheel_speed_fraction_wheel.c_str(),
                r.wheel_torque_fraction_max, r.wheel_torque_fraction_wheel.empty() ? "-" : r.wheel_torque_fraction_wheel.c_str());
  if (!r.torque_fraction_joint.empty())
    std::printf("torque       peak %.3g of the effort limit (%s) along the interpolant between samples; not a\n"
                "             check (the samples' torques above are)\n",
                r.torque_fraction_max, r.torque_fraction_joint.c_str());
  if (std::isfinite(r.clearance_m_min))
    std::printf("clearance    min %.4f m at t = %.3f s (%s - %s)\n", r.clearance_m_min, r.clearance_time_s,
                r.clearance_pair.link.c_str(), r.clearance_pair.other.c_str());
  std::printf("tasks        %s\n", r.task_spans ? "ends from trajectory.json" : "no trajectory.json: last task at the final sample");
  for (const SimulatedTask& t : r.tasks) {
    std::printf("  %-22s t = %.3f s:", t.name.c_str(), t.time_s);
    if (t.link_goal) {
      std::printf(" position error %.3g m", t.position_error_m);
      if (t.has_orientation) std::printf(", orientation error %.3g rad", t.orientation_error_rad);
    } else {
      std::printf(" joint error %.3g rad", t.joint_error_rad);
    }
    std::printf("\n");
  }
  std::printf("checks\n");
  for (const LimitCheck& c : r.checks)
    std::printf("  %-4s %s %.4g %s %.4g (%s)\n", c.passed ? "ok" : "FAIL", c.what.c_str(), c.value,
                c.at_most ? "<=" : ">=", c.limit, c.limit_source.c_str());
  if (r.withinLimits())
    std::printf("within the mission's limits\n");
  else
    std::printf("OUTSIDE the mission's limits: %s\n", failedLimits(r).c_str());
}

int runSimulate(const SimulateOptions& opt) {
  Mission mission = parseMissionFile(opt.mission);
  if (mission.tasks.empty())
    throw InputError(opt.mission, "/tasks", "none: a mission with only a \"control\" section is run by `rnsplan control`");
  const MissionScene scene = loadMissionScene(mission);
  wrapContinuousJointGoals(mission, *scene.model);  // as plan does (its notes are plan's to show)
  const TrajectoryFile file = readTrajectoryWithSpans(mission, *scene.model, opt.trajectory);
  if (opt.step > 0.0 && opt.servo * opt.step > 1.0)
    throw InputError("--servo", "", shortNumber(opt.servo) + " rad/s at --step " + shortNumber(opt.step) +
                                        " s: w h = " + shortNumber(opt.servo * opt.step) +
                                        " must be at most 1 (RK4 of the servo is unstable beyond ~2.8)");
  const std::optional<SensorNoise> sensor =
      opt.sensor_noise.empty() ? std::nullopt : std::optional<SensorNoise>(parseSensorNoise(opt.sensor_noise));
  // Prepared before the simulation: a folder that cannot be written is refused first.
  std::unique_ptr<OutputFolder> record;
  if (!opt.record.empty()) {
    const std::filesystem::path path(opt.record);
    if (path.filename().empty() || std::filesystem::is_directory(path))
      throw InputError("--record", "", opt.record + " is a folder; name the record file, e.g. record.csv");
    record = std::make_unique<OutputFolder>(path.parent_path().empty() ? "." : path.parent_path().string(),
                                            std::vector<std::string>{path.filename().string()},
                                            std::vector<std::string>{opt.mission, opt.trajectory});
  }
  SimulationOptions options;
  options.step_s = opt.step;
  options.servo_bandwidth_rad_s = opt.servo;
  SimulationReport report = simulateTrajectory(mission, *scene.model, *scene.world, file, opt.trajectory, options);
  if (record) {
    if (sensor)
      addSensorNoise(report.record, *sensor, opt.noise_seed);
    else
      addMeasurementNoise(report.record, opt.noise, opt.noise_seed);
    record->write(std::filesystem::path(opt.record).filename().string(), trajectoryCsv(report.record, true));
    record->commit();
  }
  if (opt.json) {
    std::cout << simulationReportJson(report).dump(2) << "\n";
    if (!report.withinLimits()) std::cerr << "outside the mission's limits: " << failedLimits(report) << "\n";
  } else {
    printReport(mission, opt.trajectory, report);
  }
  return report.withinLimits() ? kExitOk : kExitFailed;
}

}  // namespace

void setupSimulate(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate",
      "Independent check of a trajectory: follows the C2 interpolant of its samples (quintic\n"
      "Hermite through q, dq and an acceleration shared by neighbouring intervals, the one plan\n"
      "verifies), finds the joint torques it needs (free-floating inverse\n"
      "dynamics, zero momentum), integrates the full free-floating dynamics (base and every joint,\n"
      "wheels included) under them from the mission's start state, with a joint servo (--servo)\n"
      "that corrects only the integration error, and reports the base attitude error, the momentum\n"
      "residual, the CSV's base-pose prediction error, joint tracking, task errors at the task ends\n"
      "(from trajectory.json beside the CSV, else the last task at the final sample), the\n"
      "clearance, and the samples against the URDF position, velocity and effort limits, the\n"
      "mission's acceleration limit (and its jerk limit when it sets one) and the wheels'\n"
      "speed and torque limits. The CSV needs t, q.<joint> and dq.<joint> for every moving joint,\n"
      "in any order; base.x .. base.qz are optional.\n"
      "Exit: 0 within the mission's limits; 1 outside (the failed limits are named); 2 invalid input.");
  sub->add_option("mission", opt->mission, "mission file (JSON, format 1)")->required();
  sub->add_option("trajectory", opt->trajectory, "trajectory CSV (e.g. out/<mission>/trajectory.csv)")->required();
  sub->add_option("--step", opt->step, "largest integrator step in s (default: min(sample interval / 10, 1 ms))")
      ->check(finiteIn(kMinStep, kMaxStep));
  sub->add_option("--servo", opt->servo,
                  "joint servo natural frequency in rad/s, 0 = replay the torques open loop (default " +
                      std::to_string(static_cast<int>(SimulationOptions::kDefaultServoBandwidth)) + ")")
      ->check(finiteIn(0.0, kMaxServo));
  sub->add_flag("--json", opt->json, "print the report as JSON");
  sub->add_option("--record", opt->record,
                  "write the simulated motion (q, dq, base pose and twist at the CSV's sample times) to this CSV,\n"
                  "a record for `identify`");
  auto* noise = sub->add_option("--noise", opt->noise,
                                "measurement noise on the record: sd as a fraction of each channel's RMS (e.g. 0.01)")
                    ->check(finiteIn(0.0, 1.0));
  auto* sensor = sub->add_option("--sensor-noise", opt->sensor_noise,
                                 "sensor noise on the record instead: white, one sd in physical units per channel\n"
                                 "class, the same for every joint and component: q (rad), dq (rad/s), position (m),\n"
                                 "attitude (rad, a small rotation about each base axis), velocity (m/s), rate (rad/s).\n"
                                 "default: " + sensorNoiseText(SensorNoise{}, true) + "\n"
                                 "(the sensors of docs/identify.md at 100 Hz); KEY=SD,...: those with the named keys\n"
                                 "changed (0 = exact)")
                     ->type_name("default|KEY=SD,...")
                     ->delimiter(',');
  auto* seed = sub->add_option("--noise-seed", opt->noise_seed, "seed of the --noise or --sensor-noise (default 1)");
  noise->needs("--record");
  sensor->needs("--record");
  sensor->excludes(noise);
  sub->callback([opt, noise, sensor, seed, &exit_code] {
    if (seed->count() > 0 && noise->count() == 0 && sensor->count() == 0)
      throw InputError("--noise-seed", "", "seeds the noise of --noise or --sensor-noise; give one of them");
    exit_code = runSimulate(*opt);
  });
}

}  // namespace rnsplan::cli
