// Free-floating system: base placement, momentum, forward dynamics and RK4 integration.
#include "dynamics/free_floating.hpp"

#include "dynamics/crba.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rnea.hpp"
#include "dynamics/rns.hpp"

namespace rnsplan {

Eigen::Vector3d basePositionForCom(const Workspace& ws, const Eigen::Matrix3d& R_IB,
                                   const Eigen::Vector3d& r_IG) {
  return r_IG - R_IB * ws.com;
}

Vector6d totalMomentum(const Workspace& ws, const Vector6d& nu0, const Eigen::VectorXd& dq) {
  checkArgumentSize("totalMomentum", "dq", dq.size(), ws.n, "one entry per moving joint of the workspace's robot");
  return ws.Hb * nu0 + ws.Hbm * dq;
}

Vector6d momentumInInertialFrame(const Eigen::Isometry3d& X_IB, const Vector6d& mu_base) {
  Vector6d mu;
  mu.head<3>() = X_IB.linear() * mu_base.head<3>();
  mu.tail<3>() = X_IB.linear() * mu_base.tail<3>() + X_IB.translation().cross(Eigen::Vector3d(mu.head<3>()));
  return mu;
}

void zeroMomentumInverseDynamics(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq, Eigen::VectorXd& tau) {
  checkWorkspace(model, ws, "zeroMomentumInverseDynamics");
  checkJointVector(model, "zeroMomentumInverseDynamics", "q", q.size());
  checkJointVector(model, "zeroMomentumInverseDynamics", "dq", dq.size());
  checkJointVector(model, "zeroMomentumInverseDynamics", "ddq", ddq.size());
  forwardKinematics(model, ws, q);
  compositeInertias(model, ws);
  baseInertiaRows(model, ws);
  ws.Hb_ldlt.compute(ws.Hb);
  const Vector6d nu0 = -ws.Hb_ldlt.solve(ws.Hbm * dq);
  const Vector6d bias_base = rnea(model, ws, q, nu0, dq, Vector6d::Zero(), ws.zero_joint_accelerations).head<6>();
  const Vector6d dnu0 = -ws.Hb_ldlt.solve(ws.Hbm * ddq + bias_base);
  tau = rnea(model, ws, q, nu0, dq, dnu0, ddq).tail(q.size());
}

Eigen::Quaterniond integrateBaseAttitude(const RobotModel& model, Workspace& ws, const JointPath& path,
                                         double s0, double s1, int steps, const Eigen::Quaterniond& q_IB) {
  checkWorkspace(model, ws, "integrateBaseAttitude");
  Eigen::VectorXd q, dq;
  const auto omega = [&](double s) {
    path(s, q, dq);
    checkJointVector(model, "integrateBaseAttitude", "q from path", q.size());
    checkJointVector(model, "integrateBaseAttitude", "dq from path", dq.size());
    angularCoupling(model, ws, q);
    return baseAngularVelocity(ws, dq);
  };
  // dq_IB/ds = 0.5 q_IB (0, w0)
  const auto rate = [](const Eigen::Vector4d& x, const Eigen::Vector3d& w) {
    const Eigen::Quaterniond r = Eigen::Quaterniond(x(0), x(1), x(2), x(3)) * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
    return Eigen::Vector4d(0.5 * r.w(), 0.5 * r.x(), 0.5 * r.y(), 0.5 * r.z());
  };
  Eigen::Vector4d x(q_IB.w(), q_IB.x(), q_IB.y(), q_IB.z());
  const double h = (s1 - s0) / steps;
  for (int i = 0; i < steps; ++i) {
    const double s = s0 + i * h;
    const Eigen::Vector3d w1 = omega(s), w2 = omega(s + 0.5 * h), w3 = omega(s + h);
    const Eigen::Vector4d k1 = rate(x, w1);
    const Eigen::Vector4d k2 = rate(x + 0.5 * h * k1, w2);
    const Eigen::Vector4d k3 = rate(x + 0.5 * h * k2, w2);
    const Eigen::Vector4d k4 = rate(x + h * k3, w3);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    x.normalize();
  }
  return Eigen::Quaterniond(x(0), x(1), x(2), x(3));
}

Eigen::Isometry3d FreeFloatingState::basePose() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q_IB.normalized().toRotationMatrix();
  X.translation() = p_IB;
  return X;
}

const Eigen::VectorXd& forwardDynamics(const RobotModel& model, Workspace& ws,
                                       const FreeFloatingState& x, const Eigen::VectorXd& tau) {
  checkWorkspace(model, ws, "forwardDynamics");
  checkJointVector(model, "forwardDynamics", "x.q", x.q.size());
  checkJointVector(model, "forwardDynamics", "x.dq", x.dq.size());
  checkJointVector(model, "forwardDynamics", "tau", tau.size());
  const int n = model.numJoints();
  const Eigen::VectorXd& bias = rnea(model, ws, x.q, x.nu0, x.dq, Vector6d::Zero(), ws.zero_joint_accelerations);
  ws.rhs = -bias;
  ws.rhs.tail(n) += tau;
  crba(model, ws, x.q);
  ws.H_ldlt.compute(ws.H);
  ws.acceleration = ws.H_ldlt.solve(ws.rhs);
  return ws.acceleration;
}

namespace {

struct Derivative {
  Eigen::Vector4d dquat;  // (w, x, y, z) rate
  Eigen::Vector3d dp;
  Vector6d dnu0;
  Eigen::VectorXd dq, ddq;
};

Derivative derivative(const RobotModel& model, Workspace& ws, const FreeFloatingState& x,
                      const Eigen::VectorXd& tau) {
  const int n = model.numJoints();
  Derivative d;
  const Eigen::Quaterniond qn = x.q_IB.normalized();
  const Eigen::Vector3d w = x.nu0.tail<3>();
  // dq_IB/dt = 0.5 q_IB (0, w), w in the base frame.
  const Eigen::Quaterniond rate = qn * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  d.dquat << 0.5 * rate.w(), 0.5 * rate.x(), 0.5 * rate.y(), 0.5 * rate.z();
  d.dp = qn.toRotationMatrix() * x.nu0.head<3>();
  const Eigen::VectorXd& acc = forwardDynamics(model, ws, x, tau);
  d.dnu0 = acc.head<6>();
  d.ddq = acc.tail(n);
  d.dq = x.dq;
  return d;
}

FreeFloatingState advance(const FreeFloatingState& x, const Derivative& d, double h) {
  FreeFloatingState y = x;
  y.q_IB = Eigen::Quaterniond(x.q_IB.w() + h * d.dquat(0), x.q_IB.x() + h * d.dquat(1),
                              x.q_IB.y() + h * d.dquat(2), x.q_IB.z() + h * d.dquat(3));
  y.p_IB = x.p_IB + h * d.dp;
  y.nu0 = x.nu0 + h * d.dnu0;
  y.q = x.q + h * d.dq;
  y.dq = x.dq + h * d.ddq;
  return y;
}

}  // namespace

void stepFreeFloating(const RobotModel& model, Workspace& ws, FreeFloatingState& x,
                      const Eigen::VectorXd& tau, double dt) {
  checkWorkspace(model, ws, "stepFreeFloating");
  checkJointVector(model, "stepFreeFloating", "x.q", x.q.size());
  checkJointVector(model, "stepFreeFloating", "x.dq", x.dq.size());
  checkJointVector(model, "stepFreeFloating", "tau", tau.size());
  const Derivative k1 = derivative(model, ws, x, tau);
  const Derivative k2 = derivative(model, ws, advance(x, k1, 0.5 * dt), tau);
  const Derivative k3 = derivative(model, ws, advance(x, k2, 0.5 * dt), tau);
  const Derivative k4 = derivative(model, ws, advance(x, k3, dt), tau);
  Derivative sum;
  sum.dquat = k1.dquat + 2.0 * k2.dquat + 2.0 * k3.dquat + k4.dquat;
  sum.dp = k1.dp + 2.0 * k2.dp + 2.0 * k3.dp + k4.dp;
  sum.dnu0 = k1.dnu0 + 2.0 * k2.dnu0 + 2.0 * k3.dnu0 + k4.dnu0;
  sum.dq = k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq;
  sum.ddq = k1.ddq + 2.0 * k2.ddq + 2.0 * k3.ddq + k4.ddq;
  x = advance(x, sum, dt / 6.0);
  x.q_IB.normalize();
}

}  // namespace rnsplan
