// Time-optimal parametrization of a geometric path piece that starts and ends at rest, by
// reachability analysis (TOPP-RA: H. Pham, Q.-C. Pham, "A New Approach to Time-Optimal Path
// Parameterization Based on Reachability Analysis", IEEE T-RO 34(3), 2018). Along the fixed
// path q(s), with u = s_ddot and x = s_dot^2, every limit is linear in (u, x):
//   joint velocity      q'_j^2 x <= v_j^2
//   joint acceleration  |q'_j u + q''_j x| <= a_j
//   joint effort        |A_j(s) u + B_j(s) x| <= e_j,  A = Mbar(q) q', B = Mbar(q) q'' + c(q, q'),
// the last from the free-floating joint dynamics under zero momentum, tau = Mbar(q) ddq +
// c(q, dq) (dynamics/free_floating.hpp; no gravity, so no constant term). A reaction wheel is a
// joint like any other: its speed and torque limits are its velocity and effort rows. On each
// stage interval [s_i, s_i+1] (the piece's nodes, finer where they lie far apart) u is constant
// (x linear in s) and the rows are imposed at its ends and three interior points, with x there
// written in (u_i, x_i) (the paper's "first-order interpolation" discretization, plus the
// interior points). The backward pass computes the controllable sets [lo_i, hi_i] of x (each a
// 2-variable LP, solved exactly by eliminating u: every pair of a lower and an upper bound on
// u gives a bound on x, Fourier-Motzkin); the forward pass takes the largest u that stays
// controllable. Only the timing changes: the
// geometric path (cubic Hermite through nodes and tangents, C1) is kept as it is, so the
// attitude a driftless path produces is the same however it is timed (PHYSICS.md sec. 2).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynamics/workspace.hpp"

namespace rnsplan {

// Nodes q_k at uniform path-parameter spacing ds with tangents dq/ds; full configurations.
struct PathPiece {
  double ds = 1.0;
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::VectorXd> tangent;
  Eigen::VectorXd at(double s) const;     // Hermite position at s in [0, ds (K-1)]
  Eigen::VectorXd slope(double s) const;  // Hermite dq/ds at s
  Eigen::VectorXd curvature(double s) const;  // Hermite d2q/ds2 at s (of the interval that holds s)
  // d^order q / ds^order (order 0, 1, 2) on interval k at u in [0, 1], the interval's own
  // polynomial at both ends (q'' jumps at the nodes).
  Eigen::VectorXd onInterval(std::size_t k, double u, int order) const;
  double length() const { return ds * (q.size() > 1 ? q.size() - 1 : 0); }
};

struct TimingLimits {
  // Per joint, > 0; INFINITY where a joint has no such limit (rad/s, rad/s^2, N m; m/s, m/s^2, N).
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
  // Per joint, > 0 or INFINITY; empty: no effort rows (and no dynamics needed).
  Eigen::VectorXd effort;
  // Per joint, > 0 or INFINITY (rad/s^3, m/s^3); empty: none (the TOPP-RA profile as it is).
  Eigen::VectorXd jerk;
};

// The timing at its stages: path parameter s, s_dot (0 at both ends) and time t of the TOPP-RA
// profile. Stages are the path's nodes, with path intervals that move an acceleration-limited
// joint by more than 0.01 rad split evenly. The profile followed is that one's moving average
// over `window` seconds (0: none): s_f(t) = (1/T) int_{t-T}^{t} s(r) dr, so s_dot_f is the mean
// of s_dot over the window and s_ddot_f = (s_dot(t) - s_dot(t - T)) / T is continuous, with
// jerk s_dddot_f = (s_ddot(t) - s_ddot(t - T)) / T: starting and ending at rest with zero
// acceleration, a piece joins the next one with continuous acceleration.
struct TimedPiece {
  PathPiece path;
  std::vector<double> s, s_dot, t;
  double window = 0.0;
  std::vector<double> s_integral;  // integral of s over [0, t_i] at every stage
  double duration() const { return t.empty() ? 0.0 : t.back() + window; }
  // The followed profile at time tau (any tau: at rest before 0 and after the end).
  void profile(double tau, double& s, double& s_dot, double& s_ddot) const;
  // Position, velocity (and acceleration) at time tau in [0, duration()].
  void evaluate(double tau, Eigen::VectorXd& q, Eigen::VectorXd& dq) const;
  void evaluate(double tau, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const;
};

// Jerk. With jerk limits the window is T = max_j 2 a_j / j_j over the joints with both limits:
// a joint acceleration q' s_ddot within +-a_j changes by at most 2 a_j over a window, so its
// dominant jerk term q' s_dddot stays within j_j (the terms of the path's curvature,
// 3 q'' s_dot s_ddot + q''' s_dot^3, come on top). The average can exceed a limit the raw
// profile met (it takes s_dot from around the point): checked on a grid of 32 points per
// window (at most 2 ms apart), and where a limit is exceeded the stage intervals that the
// average takes there are timed again with their limits lowered by the excess (at most 10
// rounds), the rest of the piece keeping its speed.

// Velocity and acceleration limits only (limits.effort must be empty).
TimedPiece timeParametrize(PathPiece path, const TimingLimits& limits);

// With effort limits too: the dynamics of `model` (the piece's q are its full configurations)
// evaluated in ws.
TimedPiece timeParametrize(PathPiece path, const TimingLimits& limits, const RobotModel& model, Workspace& ws);

}  // namespace rnsplan
