// Reading a plan's output folder for `plot` and `replay` (plan_folder.hpp).
#include "cli/plan_folder.hpp"

#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "collision/collision_query.hpp"
#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "planners/trajectory_simulation.hpp"

namespace rnsplan::cli {

namespace fs = std::filesystem;

TrajectoryFile readTrajectoryWithSpans(const Mission& mission, const RobotModel& model, const std::string& csv) {
  TrajectoryFile file = readTrajectoryCsv(csv, model.jointNames());
  const fs::path spans_path = fs::path(csv).parent_path() / "trajectory.json";
  if (fs::exists(spans_path)) {
    const std::vector<TaskSpan> spans = readTaskSpans(spans_path.string());
    checkTaskSpans(mission, file.trajectory, spans, spans_path.string());
    file.trajectory.tasks = spans;
  }
  return file;
}

PlanFolder readPlanFolder(const std::string& mission_file, const std::string& dir) {
  PlanFolder plan;
  plan.mission = parseMissionFile(mission_file);
  plan.scene = loadMissionScene(plan.mission);
  wrapContinuousJointGoals(plan.mission, *plan.scene.model);  // as plan does
  plan.dir = dir.empty() ? "out/" + plan.mission.name : dir;
  const fs::path csv = fs::path(plan.dir) / "trajectory.csv";
  if (!fs::is_regular_file(csv))
    throw InputError(plan.dir, "", "no trajectory.csv in this folder: plan the mission into it first (rnsplan plan " +
                                       mission_file + " -o " + plan.dir + ")");
  plan.file = readTrajectoryWithSpans(plan.mission, *plan.scene.model, csv.string());
  const fs::path report = fs::path(plan.dir) / "report.json";
  if (fs::is_regular_file(report))
    plan.report = parseJsonText(readInputFile(report.string(), "plan report (report.json)"), report.string());
  return plan;
}

std::vector<std::size_t> drawnSamples(std::size_t samples, std::size_t max_count) {
  std::vector<std::size_t> out;
  if (samples == 0) return out;
  const std::size_t count = std::max<std::size_t>(2, std::min(samples, max_count));
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = samples == 1 ? 0 : (k * (samples - 1) + (count - 1) / 2) / (count - 1);
    if (out.empty() || i != out.back()) out.push_back(i);
  }
  return out;
}

double attitudeError(const PlanFolder& plan, const TrajectorySample& sample) {
  const Eigen::Quaterniond start(plan.scene.X_IB_start.linear());
  return start.angularDistance(sample.q_IB);
}

double sampleClearance(const PlanFolder& plan, CollisionWorkspace& ws, const TrajectorySample& sample) {
  ClearanceResult result;
  const FreeFloatingBase base{sample.q_IB.toRotationMatrix(), plan.scene.r_IG};
  return clearance(*plan.scene.world, ws, base, sample.q, ClearanceRequest{}, result);
}

std::string shareFile(const std::string& name) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> places;
  if (!ec) places = {exe.parent_path() / "share/rnsplan", exe.parent_path().parent_path() / "share/rnsplan"};
  for (const fs::path& place : places)
    if (fs::is_regular_file(place / name, ec)) return (place / name).string();
  std::string looked;
  for (const fs::path& place : places) looked += (looked.empty() ? "" : ", ") + (place / name).string();
  throw EnvironmentError(name, "rnsplan's data file is missing (looked for " + (looked.empty() ? "none" : looked) +
                                   "): reinstall rnsplan or rebuild it (cmake copies share/rnsplan/ beside the binary)");
}

}  // namespace rnsplan::cli
