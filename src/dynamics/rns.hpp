// The angular coupling matrix and the Reaction Null-Space (Nenchev, Yoshida, Umetani 1988;
// Nenchev et al., IEEE T-RA 15(6) 1999; Yoshida's inertia coupling about the system CoM).
// Under zero total momentum the base angular velocity is w0 = -Hw^-1 Hbar dq (base frame), so
// joint motion leaves the attitude alone exactly when dq lies in ker Hbar.
#pragma once

#include "dynamics/workspace.hpp"

namespace rnsplan {

// Relative singular-value threshold for the rank of Hbar: sigma_i counts when
// sigma_i > kCouplingRankTolerance * sigma_max. Structural zeros (planar arms) come out near
// 1e-16 sigma_max; genuine near-singular couplings of real robots stay far above 1e-10.
constexpr double kCouplingRankTolerance = 1e-10;

// ws.Hbar (3 x n) = angular momentum about the system CoM per unit joint rate with the base at
// rest, base frame; ws.Hw = system inertia about the CoM (3 x 3, SPD). Runs forwardKinematics,
// compositeInertias and baseInertiaRows (so ws.Hb and ws.Hbm are valid afterwards). O(n).
const Matrix3Xd& angularCoupling(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q);

// ws.P = I - Hbar^+ Hbar (n x n, the orthogonal projector onto ker Hbar), ws.coupling_rank and
// ws.coupling_singular_values (from a QR of Hbar^T and its 3 x 3 factor, see rns.cpp). Runs
// angularCoupling. Allocation-free.
const Eigen::MatrixXd& rnsProjector(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q);

// Orthonormal basis of ker Hbar (n x (n - rank)), from a full SVD. Not for hot loops: the sign
// and rotation of a basis are arbitrary between configurations; prefer the projector there.
Eigen::MatrixXd rnsBasis(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q);

// Base angular velocity (base frame) caused by dq under zero momentum: -Hw^-1 Hbar dq.
// Needs angularCoupling at the same q.
Eigen::Vector3d baseAngularVelocity(const Workspace& ws, const Eigen::VectorXd& dq);

}  // namespace rnsplan
