// `rnsplan plan MISSION.json [-o DIR] [--seed N] [--time-limit S] [--dt S] [--quiet]`. The
// output folder is prepared (created, checked writable, checked against the inputs) before
// planning and committed as a whole after it (trajectory/output_folder.hpp); a termination
// signal stops the search, and the report of what was planned is still written (exit 130).
// When a later task fails, the solved tasks before it are still written (trajectory, wheels)
// for the user to look at; report.json says which tasks they are.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/mission_warnings.hpp"
#include "cli/signals.hpp"
#include "model/errors.hpp"
#include "model/limits.hpp"
#include "mission/mission.hpp"
#include "planners/mission_planner.hpp"
#include "trajectory/export.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::cli {
namespace {

struct PlanCliOptions {
  std::string mission;
  std::string out_dir;
  std::optional<std::uint32_t> seed;
  std::optional<double> time_limit;
  std::optional<double> dt;
  bool quiet = false;
};

// The files the run reads, which no output may replace.
std::vector<std::string> inputFiles(const std::string& mission_file, const Mission& mission, const MissionScene& scene) {
  std::vector<std::string> files{mission_file, mission.robot.urdf_path};
  if (!scene.srdf_path.empty()) files.push_back(scene.srdf_path);
  for (const Mission::Obstacle& o : mission.environment)
    if (!o.mesh_path.empty()) files.push_back(o.mesh_path);
  for (const Body& body : scene.model->bodies())
    for (const CollisionShape& shape : body.shapes)
      if (!shape.mesh_path.empty()) files.push_back(shape.mesh_path);
  return files;
}

std::string clearanceText(double clearance) {
  if (!std::isfinite(clearance)) return "n/a";  // no pair to check: no collision geometry
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", clearance);
  return text;
}

// The leading solved tasks whose motion the trajectory holds when the mission is not solved:
// those before the first unsolved task, provided that task has no motion of its own (its
// search failed; a task refused for its samples' attitude error has motion, and then nothing
// is written).
std::size_t solvedPrefix(const MissionPlan& plan) {
  if (plan.solved || plan.interrupted) return 0;
  std::size_t k = 0;
  while (k < plan.tasks.size() && plan.tasks[k].solved) ++k;
  return k < plan.tasks.size() && plan.tasks[k].duration_s == 0.0 ? k : 0;
}

void printSummary(const Mission& mission, const MissionPlan& plan, const std::string& dir, std::size_t prefix) {
  std::printf("%-24s %-7s %10s %10s %12s %12s %12s\n", "task", "solved", "plan [s]", "dur [s]", "att.err [rad]",
              "baseline", "clear. [m]");
  for (const TaskReport& r : plan.tasks) {
    std::printf("%-24s %-7s %10.3f %10.2f %12.3g %12.3g %12s\n", r.name.c_str(), r.solved ? "yes" : "NO",
                r.planning_time_s, r.duration_s, r.attitude_error_rad, r.baseline_attitude_error_rad,
                clearanceText(r.clearance_m).c_str());
    if (!r.solved) std::printf("  reason: %s\n", r.reason.c_str());
  }
  std::printf("%s: attitude error max %.3g rad, clearance min %s m, outputs in %s\n", plan.solved ? "solved" : "NOT solved",
              plan.attitude_error_rad_max, clearanceText(plan.clearance_m_min).c_str(), dir.c_str());
  const LimitPeak& jerk = plan.limit_fractions.jerk_fraction;
  if (!mission.limits.jerk_explicit && jerk.value > 1.0)
    std::printf("note: the jerk peaks at %.3g x the default limits.joint_jerk_rad_s3 (%g rad/s^3) at joint %s, where\n"
                "      the path's acceleration steps at its nodes; set the limit in the mission to enforce it\n",
                jerk.value, mission.limits.joint_jerk_rad_s3, plan.trajectory.joint_names[jerk.joint].c_str());
  if (prefix > 0)
    std::printf("the trajectory holds the %zu solved task(s) before \"%s\", up to t = %.2f s\n", prefix,
                plan.tasks[prefix].name.c_str(), plan.tasks[prefix - 1].end_s);
}

int runPlan(const PlanCliOptions& opt) {
  pollInterrupts();
  Mission mission = parseMissionFile(opt.mission);
  if (mission.tasks.empty())
    throw InputError(opt.mission, "/tasks", "none: a mission with only a \"control\" section is run by `rnsplan control`");
  if (opt.seed) mission.planner.seed = *opt.seed;
  if (opt.time_limit) mission.planner.time_limit_s = *opt.time_limit;
  if (opt.dt) mission.output.dt = *opt.dt;
  throwIfInterrupted();
  const MissionScene scene = loadMissionScene(mission);
  checkGoalsReachable(mission, scene);
  const std::vector<std::string> notes = wrapContinuousJointGoals(mission, *scene.model);
  if (!opt.quiet) {
    for (const std::string& note : notes) std::fprintf(stderr, "note: %s\n", note.c_str());
    for (const std::string& w : missionWarnings(mission, scene)) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  throwIfInterrupted();

  const std::string dir = opt.out_dir.empty() ? "out/" + mission.name : opt.out_dir;
  OutputFolder out(dir, {"trajectory.csv", "trajectory.json", "wheels.csv", "report.json"},
                   inputFiles(opt.mission, mission, scene));

  PlanOptions options;
  options.interrupt = &interruptFlag();
  const bool tty = ::isatty(STDERR_FILENO);
  if (!opt.quiet)
    options.progress = [tty](const std::string& task, const SearchProgress& p) {
      std::fprintf(stderr, "%splanning %s: %.1f s, %llu propagation steps, closest %.3g x tolerance%s",
                   tty ? "\r" : "", task.c_str(), p.elapsed_s, static_cast<unsigned long long>(p.propagations),
                   p.best_goal_distance, tty ? "   " : "\n");
    };
  MissionPlan plan = planMission(mission, scene, options);
  if (!opt.quiet && tty) std::fprintf(stderr, "\r%80s\r", "");

  // An unsolved plan writes no trajectory beyond its solved prefix, and commit removes an
  // earlier run's: none may pass for this one's.
  const std::size_t prefix = solvedPrefix(plan);
  nlohmann::json report = reportJson(mission, plan);
  if (plan.solved || prefix > 0) {
    if (prefix > 0) {
      // The trajectory ends at rest where the last solved task ended; its spans are those tasks'.
      plan.trajectory.tasks.resize(prefix);
      report["trajectory_tasks"] = nlohmann::json::array();
      for (std::size_t k = 0; k < prefix; ++k) report["trajectory_tasks"].push_back(plan.tasks[k].name);
    }
    const std::string csv = trajectoryCsv(plan.trajectory);
    const std::string json = trajectoryJson(plan.trajectory).dump(1) + "\n";
    const std::string wheels = plan.wheels ? wheelsCsv(*plan.wheels) : "";
    if (const auto w = largeOutputWarning(plan.trajectory, csv.size() + json.size() + wheels.size()); w && !opt.quiet)
      std::fprintf(stderr, "warning: %s: %s\n", dir.c_str(), w->c_str());
    out.write("trajectory.csv", csv);
    out.write("trajectory.json", json);
    if (plan.wheels) out.write("wheels.csv", wheels);
  }
  out.write("report.json", report.dump(2) + "\n");
  out.commit();
  if (!opt.quiet) printSummary(mission, plan, dir, prefix);
  if (plan.interrupted || interruptFlag().load()) return kExitInterrupted;
  return plan.solved ? kExitOk : kExitFailed;
}

}  // namespace

void setupPlan(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<PlanCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan",
      "Plan every task of a mission in order, each starting where the previous one ended, with arm\n"
      "motions in the Reaction Null-Space (the base attitude stays put; the base still translates,\n"
      "since the system's centre of mass is fixed). Writes trajectory.csv, trajectory.json,\n"
      "wheels.csv (robots with wheels) and report.json into DIR, and prints a summary. When a\n"
      "later task is not solved, the tasks solved before it are still written (report.json:\n"
      "trajectory_tasks). The files are written under temporary names and renamed together when\n"
      "all are complete; runs into one folder leave the files of one run.\n"
      "Exit: 0 all tasks solved; 1 not solved (report.json says why); 2 invalid input;\n"
      "3 internal error; 4 DIR or a file in it cannot be written (checked before planning: the\n"
      "message names the path); 130 interrupted (SIGINT, SIGTERM, SIGHUP: the report is still\n"
      "written once the mission is loaded).");
  sub->add_option("mission", opt->mission, "mission file (JSON, format 1)")->required();
  sub->add_option("-o,--output", opt->out_dir, "output folder (default out/<mission name>/)");
  sub->add_option("--seed", opt->seed, "random seed, overrides planner.seed (same seed, same output)");
  sub->add_option("--time-limit", opt->time_limit, "safety cap per task in seconds, overrides planner.time_limit_s")
      ->check(finiteIn(1e-3, 1e6));
  sub->add_option("--dt", opt->dt, "sample period of the written trajectory in seconds, overrides output.dt")
      ->check(finiteIn(limits::kOutputDt.lo, limits::kOutputDt.hi));
  sub->add_flag("-q,--quiet", opt->quiet, "print nothing but errors");
  sub->callback([opt, &exit_code] { exit_code = runPlan(*opt); });
}

}  // namespace rnsplan::cli
