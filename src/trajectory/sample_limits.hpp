// The limits of a written trajectory as its samples state them, measured one way for both
// readers: `plan`, before it calls a task solved, and `simulate`, which checks a trajectory file.
// Per sample: joint positions against the URDF limits, |dq| against the velocity limits (arm
// joints x limits.joint_velocity_scale, wheels at their own), and the joint forces of the
// zero-momentum inverse dynamics (dynamics/free_floating.hpp) under the samples' C2
// interpolant's acceleration there (trajectory/sample_interpolation.hpp) against every URDF
// effort limit, wheels included (the torques wheels.csv writes). Per sample interval [a, b]:
// the mean acceleration (dq_b - dq_a) / (t_b - t_a), which the samples vouch for whatever
// happens between them, against limits.joint_acceleration_rad_s2 (arm joints), and the
// interpolant's largest jerk there against limits.joint_jerk_rad_s3.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "trajectory/sample_interpolation.hpp"
#include "trajectory/trajectory.hpp"
#include "dynamics/workspace.hpp"

namespace rnsplan {

struct SampleLimitSpec {
  std::vector<bool> is_wheel;       // per joint
  double velocity_scale = 1.0;      // limits.joint_velocity_scale (arm joints)
  double acceleration = INFINITY;   // limits.joint_acceleration_rad_s2 (arm joints)
  double jerk = INFINITY;           // limits.joint_jerk_rad_s3 (arm joints)
};

// A peak and the joint (model index, -1 when none) where it occurs.
struct LimitPeak {
  double value = 0.0;
  int joint = -1;
  void offer(double v, int j) {
    if (v > value) value = v, joint = j;
  }
};

struct SampleLimits {
  LimitPeak position_excess;      // largest distance of a q outside [lower, upper], rad or m
  LimitPeak velocity_fraction;    // |dq| / velocity limit (joints with a URDF velocity limit)
  LimitPeak acceleration_fraction;  // |mean ddq| / acceleration limit (arm joints)
  // largest |d3q/dt3| of the interpolant / jerk limit (arm joints): a check only where the
  // mission sets limits.joint_jerk_rad_s3 (Mission::Limits::jerk_explicit)
  LimitPeak jerk_fraction;
  LimitPeak effort_fraction;      // |tau| / effort limit (joints with a URDF effort limit)
  LimitPeak wheel_speed_fraction, wheel_torque_fraction;  // the same, wheels only
  void merge(const SampleLimits& other);
};

// Over the samples first .. last of the interpolant and the intervals between them.
SampleLimits measureSampleLimits(const RobotModel& model, Workspace& ws, const SampleLimitSpec& spec,
                                 const SampleInterpolant& motion, std::size_t first, std::size_t last);

// The joint forces at sample i (N m, N; every moving joint, model order): zero-momentum inverse
// dynamics at its q, dq and the interpolant's acceleration there.
void sampleJointForces(const RobotModel& model, Workspace& ws, const SampleInterpolant& motion, std::size_t i,
                       Eigen::VectorXd& tau);

}  // namespace rnsplan
