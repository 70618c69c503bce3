// The limits of a written trajectory as its samples state them, measured one way for both
// readers: `plan`, before it calls a task solved, and `simulate`, which checks a trajectory file.
// Per sample: joint positions against the URDF limits, |dq| against the velocity limits (arm
// joints x limits.joint_velocity_scale, wheels at their own). Per sample interval [a, b]: the
// mean acceleration (dq_b - dq_a) / (t_b - t_a), which the samples vouch for whatever happens
// between them, against limits.joint_acceleration_rad_s2 (arm joints), and the joint forces
// that acceleration needs, by the zero-momentum inverse dynamics (dynamics/free_floating.hpp)
// at the interval's cubic-Hermite midpoint, against every URDF effort limit (wheels included);
// the change of that mean acceleration between neighbouring intervals against the jerk limit.
#pragma once

#include <Eigen/Core>
#include <vector>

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
  // |change of mean ddq between consecutive intervals| / (their mid-time distance) / jerk
  // limit (arm joints): reported, not a check (the C1 path's q'' steps at its nodes show here).
  LimitPeak jerk_fraction;
  LimitPeak effort_fraction;      // |tau| / effort limit (joints with a URDF effort limit)
  LimitPeak wheel_speed_fraction, wheel_torque_fraction;  // the same, wheels only
  void merge(const SampleLimits& other);
};

// Over samples[first .. last] and the intervals between them.
SampleLimits measureSampleLimits(const RobotModel& model, Workspace& ws, const SampleLimitSpec& spec,
                                 const std::vector<TrajectorySample>& samples, std::size_t first, std::size_t last);

}  // namespace rnsplan
