// Limits measured on a trajectory's samples (see sample_limits.hpp).
#include "trajectory/sample_limits.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/free_floating.hpp"

namespace rnsplan {

void SampleLimits::merge(const SampleLimits& o) {
  position_excess.offer(o.position_excess.value, o.position_excess.joint);
  velocity_fraction.offer(o.velocity_fraction.value, o.velocity_fraction.joint);
  acceleration_fraction.offer(o.acceleration_fraction.value, o.acceleration_fraction.joint);
  jerk_fraction.offer(o.jerk_fraction.value, o.jerk_fraction.joint);
  effort_fraction.offer(o.effort_fraction.value, o.effort_fraction.joint);
  wheel_speed_fraction.offer(o.wheel_speed_fraction.value, o.wheel_speed_fraction.joint);
  wheel_torque_fraction.offer(o.wheel_torque_fraction.value, o.wheel_torque_fraction.joint);
}

void sampleJointForces(const RobotModel& model, Workspace& ws, const SampleInterpolant& motion, std::size_t i,
                       Eigen::VectorXd& tau) {
  const TrajectorySample& s = motion.samples()[i];
  zeroMomentumInverseDynamics(model, ws, s.q, s.dq, motion.acceleration(i), tau);
}

SampleLimits measureSampleLimits(const RobotModel& model, Workspace& ws, const SampleLimitSpec& spec,
                                 const SampleInterpolant& motion, std::size_t first, std::size_t last) {
  SampleLimits r;
  const int n = model.numJoints();
  const std::vector<TrajectorySample>& samples = motion.samples();
  Eigen::VectorXd tau;
  for (std::size_t i = first; i <= last && i < samples.size(); ++i) {
    const TrajectorySample& s = samples[i];
    sampleJointForces(model, ws, motion, i, tau);
    for (int j = 0; j < n; ++j) {
      const Body& b = model.jointBody(j);
      r.position_excess.offer(std::max({0.0, b.lower - s.q(j), s.q(j) - b.upper}), j);  // infinite limits: 0
      if (b.effort_limit > 0.0) {
        r.effort_fraction.offer(std::abs(tau(j)) / b.effort_limit, j);
        if (spec.is_wheel[j]) r.wheel_torque_fraction.offer(std::abs(tau(j)) / b.effort_limit, j);
      }
      if (b.velocity_limit <= 0.0) continue;  // no velocity limit given
      const double fraction = std::abs(s.dq(j)) / (b.velocity_limit * (spec.is_wheel[j] ? 1.0 : spec.velocity_scale));
      r.velocity_fraction.offer(fraction, j);
      if (spec.is_wheel[j]) r.wheel_speed_fraction.offer(fraction, j);
    }
    if (i == first) continue;
    const TrajectorySample& a = samples[i - 1];
    const Eigen::VectorXd ddq = (s.dq - a.dq) / (s.t - a.t);
    const Eigen::VectorXd jerk = motion.jerkMax(i);
    for (int j = 0; j < n; ++j) {
      if (spec.is_wheel[j]) continue;
      r.acceleration_fraction.offer(std::abs(ddq(j)) / spec.acceleration, j);
      r.jerk_fraction.offer(jerk(j) / spec.jerk, j);
    }
  }
  return r;
}

}  // namespace rnsplan
