// The planned trajectory as written to disk: uniform samples of every moving joint with the
// base pose the plan predicts, and the task boundaries (the motion between samples:
// trajectory/sample_interpolation.hpp).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <string>
#include <vector>

namespace rnsplan {

struct TrajectorySample {
  double t = 0.0;                 // s
  Eigen::VectorXd q, dq;          // every moving joint, model order (rad, rad/s; m, m/s)
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();  // base attitude, inertial frame
  Eigen::Vector3d p_IB = Eigen::Vector3d::Zero();            // base origin, inertial frame, m
  // Base twist in the base frame (velocity of the base origin, angular velocity), read from a
  // record's optional base.vx .. base.wz columns (zero when absent; plans do not write them).
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();  // rad/s
  // Acceleration (rad/s^2; m/s^2) where the file gives it (the optional ddq.<joint> columns;
  // plans write them), else empty: SampleInterpolant then estimates it from the rates.
  Eigen::VectorXd ddq;
};

// Every sample carries its acceleration (ddq as long as dq): plans do, simulate's records not.
inline bool carriesAccelerations(const std::vector<TrajectorySample>& samples) {
  return std::all_of(samples.begin(), samples.end(),
                     [](const TrajectorySample& s) { return s.ddq.size() == s.dq.size(); });
}

struct TaskSpan {
  std::string name;
  double start = 0.0, end = 0.0;  // s
};

struct Trajectory {
  std::vector<std::string> joint_names;  // model order
  double dt = 0.01;
  std::vector<TrajectorySample> samples;  // t = 0, dt, 2 dt, ...; the last at rest
  std::vector<TaskSpan> tasks;
};

// Per-wheel schedule derived from the samples: speed (rad/s), momentum I_axial * speed
// (N m s), torque (N m: the wheel joint's force of sampleJointForces, trajectory/sample_limits.hpp,
// the one report.json's wheel_torque_fraction_max measures).
struct WheelSchedule {
  std::vector<std::string> wheels;
  std::vector<double> t;
  std::vector<Eigen::VectorXd> speed, momentum, torque;
};

}  // namespace rnsplan
