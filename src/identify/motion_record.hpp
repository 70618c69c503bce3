// Motion records for identification: the samples of a record CSV (trajectory/csv_reader.hpp:
// t, q.*, dq.*, the base pose and optionally the base twist) turned into the MotionSample list
// of inertial_identification.hpp, and the measurement noise that `simulate --noise` (relative to
// each channel's RMS) or `simulate --sensor-noise` (a sensor's noise in physical units) puts on a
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

// White noise of a sensor suite, one standard deviation per channel class in physical units,
// the same for every joint and every component (x, y, z; the attitude as a random small
// rotation of that sd about each base axis). The defaults are the orders of magnitude of
// common sensors sampled at 100 Hz (docs/identify.md, "Sensor noise"); a white sd belongs to
// its sample rate (a gyro's grows with sqrt(rate)).
struct SensorNoise {
  double q_rad = 2e-6;         // 20-bit absolute joint encoder: step 6.0e-6 rad, quantization sd step / sqrt(12)
  double dq_rad_s = 3e-4;      // that encoder differentiated over 0.01 s: sqrt(2) 1.7e-6 / 0.01 = 2.4e-4
  double position_m = 1e-3;    // base position from relative navigation (lidar or camera, metres away)
  double attitude_rad = 2e-5;  // star tracker of a few arcsec (1 arcsec = 4.8e-6 rad)
  double velocity_m_s = 1e-4;  // base velocity from relative navigation, the position filtered with an IMU
  double rate_rad_s = 3e-6;    // navigation-grade fibre-optic gyro: angle random walk 1e-3 deg/sqrt(h) at 100 Hz
};

// Adds that noise (seeded std::mt19937, drawn in addMeasurementNoise's order) to q, dq, the base
// twist, position and attitude of every sample but the first (the known start state).
void addSensorNoise(Trajectory& record, const SensorNoise& sd, std::uint32_t seed);

}  // namespace rnsplan
