// Motion records for identification: the samples of a record CSV (trajectory/csv_reader.hpp:
// t, q.*, dq.*, the base pose and optionally the base twist) turned into the MotionSample list
// of inertial_identification.hpp, and the measurement noise that `simulate --noise` puts on a
// simulated record (the digital twin of an experiment).
#pragma once

#include <cstdint>
#include <vector>

#include "identify/inertial_identification.hpp"
#include "trajectory/csv_reader.hpp"

namespace rnsplan {

// The record's samples with their base twist: the twist columns when the file has them, else
// central differences of the base pose at every interior sample (first and last dropped):
// v_B = R_k^T (p_k+1 - p_k-1) / (t_k+1 - t_k-1) and
// w_B = (log(R_k^T R_k+1) - log(R_k^T R_k-1)) / (t_k+1 - t_k-1), both O(dt^2) on uniform samples.
// Needs file.has_base_twist or file.has_base_pose (std::invalid_argument otherwise).
std::vector<MotionSample> motionSamples(const TrajectoryFile& file);

// Adds white Gaussian noise (seeded std::mt19937) to every measured channel of a record: q, dq,
// the base twist, the base position and attitude. The standard deviation of each is
// `relative` times the RMS of that channel over the record (per joint for q and dq, of the
// vector for v_B and w_B, of the displacement from the first sample for the position, of the
// rotation angle from the first sample for the attitude, applied as a random small rotation).
// The first sample is left as it is (the known start state).
void addMeasurementNoise(Trajectory& record, double relative, std::uint32_t seed);

}  // namespace rnsplan
