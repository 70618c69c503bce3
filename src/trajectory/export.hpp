// Writing plan outputs: trajectory.csv, trajectory.json, wheels.csv and JSON reports. Every
// file is written under a temporary name in the same folder and renamed when complete, so a
// reader never sees half a file. Numbers are printed with a fixed format (%.12g), so the same
// plan gives byte-identical files.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "trajectory/trajectory.hpp"

namespace rnsplan {

std::string trajectoryCsv(const Trajectory& trajectory);
nlohmann::json trajectoryJson(const Trajectory& trajectory);
std::string wheelsCsv(const WheelSchedule& wheels);

// Output size above which a plan's files deserve a warning, bytes: a long motion at a fine
// output.dt writes hundreds of MB that few tools read comfortably.
inline constexpr std::size_t kLargeOutputBytes = std::size_t{50} << 20;

// The warning for outputs of `bytes` in total sampling `trajectory`, naming the sample count,
// the duration and the knobs that shrink them (output.dt, plan --dt); nullopt at or below
// kLargeOutputBytes.
std::optional<std::string> largeOutputWarning(const Trajectory& trajectory, std::size_t bytes);

// Writes text to path atomically (temporary file + rename). Throws std::runtime_error naming
// the path when the folder is not writable.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace rnsplan
