// What `plot` and `replay` read from a plan's output folder (the files `plan` writes there:
// trajectory.csv, trajectory.json, report.json, wheels.csv), with the mission it was planned
// for, and what they share: the samples to draw, the attitude error and clearance per sample,
// and the data files installed beside the executable (share/rnsplan/).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "planners/mission_planner.hpp"
#include "trajectory/csv_reader.hpp"

namespace rnsplan::cli {

// A trajectory CSV with the task spans of the trajectory.json beside it, when there is one
// (checked against the mission), as `simulate` reads it.
TrajectoryFile readTrajectoryWithSpans(const Mission& mission, const RobotModel& model, const std::string& csv);

struct PlanFolder {
  std::string dir;
  Mission mission;
  MissionScene scene;
  TrajectoryFile file;    // trajectory.csv (+ the spans of trajectory.json)
  nlohmann::json report;  // report.json, or null when the folder has none
};

// dir empty: out/<mission name>, as `plan` writes. InputError naming dir when it holds no
// trajectory.csv (with the command that writes one), and for every defect of the files.
PlanFolder readPlanFolder(const std::string& mission_file, const std::string& dir);

// At most max_count sample indices, evenly spaced, the first and the last included.
std::vector<std::size_t> drawnSamples(std::size_t samples, std::size_t max_count);

// Rotation angle of each sample's base attitude from the mission's start attitude, rad.
double attitudeError(const PlanFolder& plan, const TrajectorySample& sample);
// Minimum distance over the checked pairs at a sample (its base pose), m; +inf without pairs.
double sampleClearance(const PlanFolder& plan, CollisionWorkspace& ws, const TrajectorySample& sample);

// share/rnsplan/NAME beside the executable (build tree: <bin>/share/rnsplan; installed:
// <prefix>/bin/../share/rnsplan). EnvironmentError naming the places looked in when missing.
std::string shareFile(const std::string& name);

}  // namespace rnsplan::cli
