// Forward kinematics: one pass from the base outward (parents precede children).
#include "dynamics/kinematics.hpp"

#include <cmath>

namespace rnsplan {
namespace {

// Rodrigues' formula for a unit axis u, without forming [u]x^2 = u u^T - I:
// Rot(u, q) = cos q I + sin q [u]x + (1 - cos q) u u^T.
Eigen::Matrix3d rotationAboutUnitAxis(const Eigen::Vector3d& u, double angle) {
  const double s = std::sin(angle), c = std::cos(angle);
  Eigen::Matrix3d R = (1.0 - c) * (u * u.transpose());
  R.diagonal().array() += c;
  R(0, 1) -= s * u.z();
  R(1, 0) += s * u.z();
  R(0, 2) += s * u.y();
  R(2, 0) -= s * u.y();
  R(1, 2) -= s * u.x();
  R(2, 1) += s * u.x();
  return R;
}

}  // namespace

void forwardKinematics(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q) {
  checkWorkspace(model, ws, "forwardKinematics");
  checkJointVector(model, "forwardKinematics", "q", q.size());
  ws.R_0B[0].setIdentity();
  ws.p_0B[0].setZero();
  for (int i = 1; i < model.numBodies(); ++i) {
    const Body& b = model.body(i);
    const int j = i - 1;
    // Joint frame at q = 0: X_0J = X_0P X_PJ.
    const Eigen::Matrix3d R_0J = ws.R_0B[b.parent] * b.X_PJ.linear();
    const Eigen::Vector3d p_0J = ws.p_0B[b.parent] + ws.R_0B[b.parent] * b.X_PJ.translation();
    const Eigen::Vector3d a = R_0J * b.axis;
    if (b.joint_type == JointType::Prismatic) {
      ws.R_0B[i] = R_0J;
      ws.p_0B[i] = p_0J + q(j) * a;
      ws.S.col(j) << a, Eigen::Vector3d::Zero();
    } else {
      // Rotation about the joint axis, in the joint frame: R_0B = R_0J Rot(axis, q).
      ws.R_0B[i].noalias() = R_0J * rotationAboutUnitAxis(b.axis, q(j));
      ws.p_0B[i] = p_0J;
      ws.S.col(j) << p_0J.cross(a), a;
    }
  }
}

Eigen::Isometry3d bodyPoseInBase(const Workspace& ws, int body) {
  checkIndex("bodyPoseInBase", "body", body, static_cast<Eigen::Index>(ws.R_0B.size()), "bodies of the workspace's robot");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = ws.R_0B[body];
  X.translation() = ws.p_0B[body];
  return X;
}

Eigen::Isometry3d framePoseInBase(const RobotModel& model, const Workspace& ws, int frame) {
  checkWorkspace(model, ws, "framePoseInBase");
  checkIndex("framePoseInBase", "frame", frame, static_cast<Eigen::Index>(model.frames().size()), "model.frames()");
  const Frame& f = model.frames()[frame];
  return bodyPoseInBase(ws, f.body) * f.X_BF;
}

}  // namespace rnsplan
