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
};

// The timing at its stages: path parameter s, s_dot (0 at both ends) and time t. Stages are
// the path's nodes, with path intervals that move an acceleration-limited joint by more than
// 0.01 rad split evenly.
struct TimedPiece {
  PathPiece path;
  std::vector<double> s, s_dot, t;
  double duration() const { return t.empty() ? 0.0 : t.back(); }
  // Position and velocity at time tau in [0, duration()].
  void evaluate(double tau, Eigen::VectorXd& q, Eigen::VectorXd& dq) const;
};

// Velocity and acceleration limits only (limits.effort must be empty).
TimedPiece timeParametrize(PathPiece path, const TimingLimits& limits);

// With effort limits too: the dynamics of `model` (the piece's q are its full configurations)
// evaluated in ws.
TimedPiece timeParametrize(PathPiece path, const TimingLimits& limits, const RobotModel& model, Workspace& ws);

}  // namespace rnsplan
