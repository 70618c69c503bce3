// The text of the plan outputs: trajectory.csv, trajectory.json and wheels.csv (written by
// OutputFolder, trajectory/output_folder.hpp). Numbers are printed with a fixed format (%.12g),
// so the same plan gives byte-identical files.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "trajectory/trajectory.hpp"

namespace rnsplan {

// v as a JSON number, or null where it is not finite (JSON has no NaN or infinity).
nlohmann::json finiteOrNull(double v);

// Samples that all carry an acceleration (a plan's) add the columns ddq.<joint> after the base
// pose; with_twist adds the base twist columns base.vx .. base.wz (a motion record, csv_reader.hpp).
std::string trajectoryCsv(const Trajectory& trajectory, bool with_twist = false);
nlohmann::json trajectoryJson(const Trajectory& trajectory);
std::string wheelsCsv(const WheelSchedule& wheels);

// Whether `samples` rows of `joints` moving joints stay within limits::kMaxOutputNumbers.
bool trajectoryFits(std::size_t samples, std::size_t joints);

// Refuses a trajectory whose files would exceed limits::kMaxOutputNumbers (samples x CSV
// columns), before its samples are computed: InputError naming mission_file, /output/dt (the
// knob), the numbers and the sample period that would fit.
void checkTrajectorySize(const std::string& mission_file, double duration_s, std::size_t samples,
                         std::size_t joints, double dt);

// Output size above which a plan's files deserve a warning, bytes: a long motion at a fine
// output.dt writes hundreds of MB that few tools read comfortably.
inline constexpr std::size_t kLargeOutputBytes = std::size_t{50} << 20;

// The warning for outputs of `bytes` in total sampling `trajectory`, naming the sample count,
// the duration and the knobs that shrink them (output.dt, plan --dt); nullopt at or below
// kLargeOutputBytes.
std::optional<std::string> largeOutputWarning(const Trajectory& trajectory, std::size_t bytes);

}  // namespace rnsplan
