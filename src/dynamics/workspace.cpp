// Sizes every buffer of the Workspace once, from the model.
#include "dynamics/workspace.hpp"

namespace rnsplan {

Workspace::Workspace(const RobotModel& model)
    : n(model.numJoints()),
      R_0B(model.numBodies(), Eigen::Matrix3d::Identity()),
      p_0B(model.numBodies(), Eigen::Vector3d::Zero()),
      S(Matrix6Xd::Zero(6, n)),
      body_inertia(model.numBodies()),
      composite(model.numBodies()),
      Hb(Matrix6d::Zero()),
      Hbm(Matrix6Xd::Zero(6, n)),
      H(Eigen::MatrixXd::Zero(6 + n, 6 + n)),
      Hbar(Matrix3Xd::Zero(3, n)),
      Hw(Eigen::Matrix3d::Zero()),
      coupling_qr(n, 3),
      row_space(CouplingTranspose::Zero(n, 3)),
      P(Eigen::MatrixXd::Identity(n, n)),
      Jbm(Matrix6Xd::Zero(6, n)),
      Jg(Matrix6Xd::Zero(6, n)),
      v(model.numBodies(), Vector6d::Zero()),
      a(model.numBodies(), Vector6d::Zero()),
      f(model.numBodies(), Vector6d::Zero()),
      generalized_force(Eigen::VectorXd::Zero(6 + n)),
      H_ldlt(6 + n),
      zero_joint_accelerations(Eigen::VectorXd::Zero(n)),
      rhs(Eigen::VectorXd::Zero(6 + n)),
      acceleration(Eigen::VectorXd::Zero(6 + n)) {}

}  // namespace rnsplan
