// The text of the plan outputs: trajectory.csv, trajectory.json and wheels.csv (written by
// OutputFolder, trajectory/output_folder.hpp). Numbers are printed with a fixed format (%.12g),
// so the same plan gives byte-identical files.
#pragma once

#include <nlohmann/json.hpp>
#include <cstddef>
#include <string>

#include "trajectory/trajectory.hpp"

namespace rnsplan {

std::string trajectoryCsv(const Trajectory& trajectory);
nlohmann::json trajectoryJson(const Trajectory& trajectory);
std::string wheelsCsv(const WheelSchedule& wheels);

// Refuses a trajectory whose files would exceed limits::kMaxOutputNumbers (samples x CSV
// columns), before its samples are computed: InputError naming mission_file, /output/dt (the
// knob), the numbers and the sample period that would fit.
void checkTrajectorySize(const std::string& mission_file, double duration_s, std::size_t samples,
                         std::size_t joints, double dt);

}  // namespace rnsplan
