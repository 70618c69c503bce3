// `rnsplan plan MISSION.json [-o DIR] [--seed N] [--time-limit S] [--quiet]`. The output folder
// is prepared (created, checked writable, checked against the inputs) before planning and
// committed as a whole after it (trajectory/output_folder.hpp); a termination signal stops the
// search, and the report of what was planned is still written (exit 130).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/signals.hpp"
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
  bool quiet = false;
};

// The files the run reads, which no output may replace.
std::vector<std::string> inputFiles(const std::string& mission_file, const Mission& mission, const MissionScene& scene) {
  std::vector<std::string> files{mission_file, mission.robot.urdf_path};
  for (const Mission::Obstacle& o : mission.environment)
    if (!o.mesh_path.empty()) files.push_back(o.mesh_path);
  for (const Body& body : scene.model->bodies())
    for (const CollisionShape& shape : body.shapes)
      if (!shape.mesh_path.empty()) files.push_back(shape.mesh_path);
  return files;
}

void printSummary(const MissionPlan& plan, const std::string& dir) {
  std::printf("%-24s %-7s %10s %10s %12s %12s %12s\n", "task", "solved", "plan [s]", "dur [s]", "att.err [rad]",
              "baseline", "clear. [m]");
  for (const TaskReport& r : plan.tasks) {
    std::printf("%-24s %-7s %10.3f %10.2f %12.3g %12.3g %12.4f\n", r.name.c_str(), r.solved ? "yes" : "NO",
                r.planning_time_s, r.duration_s, r.attitude_error_rad, r.baseline_attitude_error_rad,
                std::isfinite(r.clearance_m) ? r.clearance_m : 0.0);
    if (!r.solved) std::printf("  reason: %s\n", r.reason.c_str());
  }
  std::printf("%s: attitude error max %.3g rad, clearance min %.4f m, outputs in %s\n",
              plan.solved ? "solved" : "NOT solved", plan.attitude_error_rad_max,
              std::isfinite(plan.clearance_m_min) ? plan.clearance_m_min : 0.0, dir.c_str());
}

int runPlan(const PlanCliOptions& opt) {
  pollInterrupts();
  Mission mission = parseMissionFile(opt.mission);
  if (opt.seed) mission.planner.seed = *opt.seed;
  if (opt.time_limit) mission.planner.time_limit_s = *opt.time_limit;
  throwIfInterrupted();
  const MissionScene scene = loadMissionScene(mission);
  checkGoalsReachable(mission, scene);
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
  const MissionPlan plan = planMission(mission, scene, options);
  if (!opt.quiet && tty) std::fprintf(stderr, "\r%80s\r", "");

  // An unsolved plan writes no trajectory, and commit removes an earlier run's: none may pass
  // for this one's.
  if (plan.solved) {
    out.write("trajectory.csv", trajectoryCsv(plan.trajectory));
    out.write("trajectory.json", trajectoryJson(plan.trajectory).dump(1) + "\n");
    if (plan.wheels) out.write("wheels.csv", wheelsCsv(*plan.wheels));
  }
  out.write("report.json", reportJson(mission, plan).dump(2) + "\n");
  out.commit();
  if (!opt.quiet) printSummary(plan, dir);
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
      "wheels.csv (robots with wheels) and report.json into DIR, and prints a summary.\n"
      "The files are written under temporary names and renamed together when all are complete;\n"
      "runs into one folder leave the files of one run.\n"
      "Exit: 0 all tasks solved; 1 not solved (report.json says why); 2 invalid input;\n"
      "3 internal error; 4 DIR or a file in it cannot be written (checked before planning: the\n"
      "message names the path); 130 interrupted (SIGINT, SIGTERM, SIGHUP: the report is still\n"
      "written once the mission is loaded).");
  sub->add_option("mission", opt->mission, "mission file (JSON, format 1)")->required();
  sub->add_option("-o,--output", opt->out_dir, "output folder (default out/<mission name>/)");
  sub->add_option("--seed", opt->seed, "random seed, overrides planner.seed (same seed, same output)");
  sub->add_option("--time-limit", opt->time_limit, "safety cap per task in seconds, overrides planner.time_limit_s")
      ->check(finiteIn(1e-3, 1e6));
  sub->add_flag("-q,--quiet", opt->quiet, "print nothing but errors");
  sub->callback([opt, &exit_code] { exit_code = runPlan(*opt); });
}

}  // namespace rnsplan::cli
