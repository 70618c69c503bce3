// Per-thread mutable buffers of the dynamics algorithms (Pinocchio's Model/Data split): the
// RobotModel stays immutable and shared; each planner thread owns one Workspace, sized once
// at construction so the algorithms never allocate. Every algorithm has the form
// `algo(const RobotModel&, Workspace&, inputs)` and leaves its result in the fields named in
// its header. All spatial quantities are in base-frame coordinates about the base origin O.
#pragma once

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <vector>

#include "dynamics/spatial.hpp"
#include "model/argument_checks.hpp"
#include "model/robot_model.hpp"

namespace rnsplan {

struct Workspace {
  explicit Workspace(const RobotModel& model);

  int n;  // moving joints

  // forwardKinematics: pose of every body in the base frame (X_0B = (R_0B, p_0B)) and the
  // joint motion subspaces S (6 x n, column j for joint j, base coordinates about O).
  std::vector<Eigen::Matrix3d> R_0B;
  std::vector<Eigen::Vector3d> p_0B;
  Matrix6Xd S;

  // compositeInertias: per-body inertia and subtree (composite) inertia in frame 0.
  std::vector<RigidInertia> body_inertia;
  std::vector<RigidInertia> composite;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // system CoM, base frame (c(q))

  // Base rows of the generalized inertia: Hb (6 x 6) and Hbm (6 x n); full H by crba().
  Matrix6d Hb;
  Matrix6Xd Hbm;
  Eigen::MatrixXd H;

  // angularCoupling: Hbar (3 x n, about the system CoM, base frame) and the system inertia
  // about the CoM Hw (3 x 3), so that w0 = -Hw^-1 Hbar dq under zero momentum.
  Matrix3Xd Hbar;
  Eigen::Matrix3d Hw;

  // rnsProjector: P = I - Hbar^+ Hbar (n x n), rank of Hbar and its singular values. Householder
  // QR Hbar^T = Q R (n x 3, n >= 3); the singular values of Hbar are those of the 3 x 3 factor R
  // (from the eigenvalues of R^T R when Hbar is well conditioned, else from the SVD R = U S W^T,
  // which also gives the row space Q U of a rank-deficient Hbar). row_space holds those
  // orthonormal columns. Fixed maximum sizes, so nothing allocates.
  using CouplingTranspose = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxMovingJoints, 3>;
  Eigen::HouseholderQR<CouplingTranspose> coupling_qr;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> coupling_gram_eigen;
  Eigen::JacobiSVD<Eigen::Matrix3d> coupling_r_svd;
  CouplingTranspose row_space;
  Eigen::Vector3d coupling_singular_values = Eigen::Vector3d::Zero();
  int coupling_rank = 0;
  Eigen::MatrixXd P;

  // baseTwistMap: Jbm (6 x n), nu0 = Jbm dq under zero momentum.
  Eigen::LDLT<Matrix6d> Hb_ldlt;
  Matrix6Xd Jbm;

  // generalizedJacobian: Jg (6 x n) of a frame, [v; w] of the frame origin, base frame.
  Matrix6Xd Jg;

  // rnea: generalized forces [F_base (6); tau (n)], and per-body velocity/acceleration/force.
  std::vector<Vector6d> v, a, f;
  Eigen::VectorXd generalized_force;

  // forwardDynamics: [dnu0 (6); ddq (n)]; zero_joint_accelerations (n zeros) feeds the bias
  // term to rnea without a temporary.
  Eigen::LDLT<Eigen::MatrixXd> H_ldlt;
  Eigen::VectorXd zero_joint_accelerations;
  Eigen::VectorXd rhs;
  Eigen::VectorXd acceleration;
};

// Entry check of every algorithm taking a model and a workspace: the workspace was made for a
// robot with model's moving joints (its buffers have one slot per body and joint).
inline void checkWorkspace(const RobotModel& model, const Workspace& ws, const char* function) {
  checkArgumentSize(function, "ws (its moving joints)", ws.n, model.numJoints(),
                    "make it with Workspace(model) for this robot");
}

}  // namespace rnsplan
