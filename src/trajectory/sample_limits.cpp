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

SampleLimits measureSampleLimits(const RobotModel& model, Workspace& ws, const SampleLimitSpec& spec,
                                 const std::vector<TrajectorySample>& samples, std::size_t first, std::size_t last) {
  SampleLimits r;
  const int n = model.numJoints();
  Eigen::VectorXd q_mid, dq_mid, ddq, ddq_before, tau;
  for (std::size_t i = first; i <= last && i < samples.size(); ++i) {
    const TrajectorySample& s = samples[i];
    for (int j = 0; j < n; ++j) {
      const Body& b = model.jointBody(j);
      r.position_excess.offer(std::max({0.0, b.lower - s.q(j), s.q(j) - b.upper}), j);  // infinite limits: 0
      if (b.velocity_limit <= 0.0) continue;  // no velocity limit given
      const double fraction = std::abs(s.dq(j)) / (b.velocity_limit * (spec.is_wheel[j] ? 1.0 : spec.velocity_scale));
      r.velocity_fraction.offer(fraction, j);
      if (spec.is_wheel[j]) r.wheel_speed_fraction.offer(fraction, j);
    }
    if (i == first) continue;
    const TrajectorySample& a = samples[i - 1];
    const double h = s.t - a.t;
    // Midpoint of the cubic Hermite through (q, dq) at both samples.
    q_mid = 0.5 * (a.q + s.q) + h / 8.0 * (a.dq - s.dq);
    dq_mid = 1.5 * (s.q - a.q) / h - 0.25 * (a.dq + s.dq);
    ddq = (s.dq - a.dq) / h;
    zeroMomentumInverseDynamics(model, ws, q_mid, dq_mid, ddq, tau);
    const bool second = i >= first + 2;  // an interval before this one in the range
    for (int j = 0; j < n; ++j) {
      if (!spec.is_wheel[j]) r.acceleration_fraction.offer(std::abs(ddq(j)) / spec.acceleration, j);
      if (!spec.is_wheel[j] && second)
        r.jerk_fraction.offer(std::abs(ddq(j) - ddq_before(j)) / (0.5 * (s.t - samples[i - 2].t)) / spec.jerk, j);
      const double effort = model.jointBody(j).effort_limit;
      if (effort <= 0.0) continue;
      r.effort_fraction.offer(std::abs(tau(j)) / effort, j);
      if (spec.is_wheel[j]) r.wheel_torque_fraction.offer(std::abs(tau(j)) / effort, j);
    }
    ddq_before = ddq;
  }
  return r;
}

}  // namespace rnsplan
