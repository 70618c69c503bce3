// The motion between a trajectory's samples, one interpolant for every reader: `plan` verifying
// what it writes, `simulate` following a CSV, `control` driving a CSV motion. A quintic Hermite
// on each sample interval through (q, dq, ddq) at both samples: C2, the acceleration continuous
// across samples. The acceleration at a sample is the file's where it gives one (the optional
// ddq.<joint> columns, which plans write: the timed path's own acceleration there); a file
// with q and dq only (SPEC.md "Outputs") gets at sample i the derivative at t_i of the
// parabola through the rates of samples i-1, i, i+1 (the one-sided parabola through the first
// or last three at the ends; the chord with two samples), a second-order estimate both
// intervals at the sample share, so that the interpolant is C2 for any file. The estimate was
// measured against the plan's accelerations on the shipped missions: it leaves the attitude
// ~2 % worse and the interpolant's jerk peaks higher, hence the columns. Quintic Hermite
// interpolation: e.g. C. de Boor, A Practical Guide to Splines (Springer 2001), on osculatory
// interpolation; the rate bound is the convex-hull property of the same quintic in Bezier form
// (G. Farin, Curves and Surfaces for CAGD, 5th ed., ch. 4-5).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "trajectory/trajectory.hpp"

namespace rnsplan {

class SampleInterpolant {
 public:
  // Keeps a reference to samples (t strictly increasing, at least one: a single sample is at
  // rest and has no interval), which must outlive it.
  explicit SampleInterpolant(const std::vector<TrajectorySample>& samples);

  const std::vector<TrajectorySample>& samples() const { return samples_; }
  // The interpolant's acceleration at sample i (rad/s^2, m/s^2).
  const Eigen::VectorXd& acceleration(std::size_t i) const { return ddq_[i]; }
  // The interval (i - 1, i) that holds t, i >= 1 (the first or last one outside the samples).
  std::size_t intervalAt(double t) const;
  // Position, rate and acceleration on interval i (samples i-1 and i) at time t in [t_i-1, t_i].
  void evaluate(std::size_t i, double t, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const;
  // Position at any time (the first or last sample's outside them).
  Eigen::VectorXd position(double t) const;
  // Per joint, the largest |d3q/dt3| on interval i (a quadratic in time there: exact).
  Eigen::VectorXd jerkMax(std::size_t i) const;
  // Per joint, a bound on |dq| over [t0, t1] inside interval i (the sub-interval's Bezier
  // polygon: at least the true maximum, tending to it as t1 - t0 shrinks).
  Eigen::VectorXd rateBound(std::size_t i, double t0, double t1) const;

 private:
  const std::vector<TrajectorySample>& samples_;
  std::vector<Eigen::VectorXd> ddq_;
};

}  // namespace rnsplan
