// The momentum regressor (see momentum_regressor.hpp).
#include "identify/momentum_regressor.hpp"

#include "dynamics/spatial.hpp"

namespace rnsplan {
namespace {

// Rotational inertia from its six components (I_xx, I_yy, I_zz, I_yz, I_xz, I_xy).
Eigen::Matrix3d inertiaMatrix(const InertialParameters& phi) {
  Eigen::Matrix3d I;
  I << phi(4), phi(9), phi(8), phi(9), phi(5), phi(7), phi(8), phi(7), phi(6);
  return I;
}

void setInertia(InertialParameters& phi, const Eigen::Matrix3d& I) {
  phi.tail<6>() << I(0, 0), I(1, 1), I(2, 2), I(1, 2), I(0, 2), I(0, 1);
}

}  // namespace

const char* inertialParameterName(int k) {
  static const char* const names[kInertialParameters] = {"m",   "hx",  "hy",  "hz",  "Ixx",
                                                         "Iyy", "Izz", "Iyz", "Ixz", "Ixy"};
  return names[k];
}

InertialParameters inertialParameters(const MassProperties& mp) {
  const RigidInertia r = RigidInertia::fromCom(mp.mass, mp.com, mp.inertia_com);
  InertialParameters phi;
  phi(0) = r.m;
  phi.segment<3>(1) = r.h;
  setInertia(phi, r.I);
  return phi;
}

MassProperties massProperties(const InertialParameters& phi) {
  if (!(phi(0) > 0.0)) return MassProperties{};
  RigidInertia r;
  r.m = phi(0);
  r.h = phi.segment<3>(1);
  r.I = inertiaMatrix(phi);
  return MassProperties{r.m, r.com(), r.inertiaAboutCom()};
}

ParameterTransform parameterTransform(const Eigen::Isometry3d& X_BF) {
  const Eigen::Matrix3d R = X_BF.linear();
  const Eigen::Matrix3d P = skew(X_BF.translation());
  ParameterTransform T;
  for (int k = 0; k < kInertialParameters; ++k) {
    const InertialParameters e = InertialParameters::Unit(k);
    const double m = e(0);
    const Eigen::Vector3d h = R * e.segment<3>(1);
    const Eigen::Matrix3d H = skew(h);
    InertialParameters out;
    out(0) = m;
    out.segment<3>(1) = h + m * X_BF.translation();
    setInertia(out, R * inertiaMatrix(e) * R.transpose() - m * P * P - P * H - H * P);
    T.col(k) = out;
  }
  return T;
}

BodyRegressor bodyMomentumRegressor(const Eigen::Matrix3d& R_0B, const Eigen::Vector3d& p_0B, const Vector6d& v) {
  const Eigen::Vector3d w = R_0B.transpose() * v.tail<3>();
  const Eigen::Vector3d vb = R_0B.transpose() * (v.head<3>() + v.tail<3>().cross(p_0B));
  // Momentum in B about B's origin per parameter: P = m vb + [w]x h, L = -[vb]x h + I w.
  BodyRegressor A = BodyRegressor::Zero();
  A.block<3, 1>(0, 0) = vb;
  A.block<3, 3>(0, 1) = skew(w);
  A.block<3, 3>(3, 1) = -skew(vb);
  A(3, 4) = w.x();
  A(4, 5) = w.y();
  A(5, 6) = w.z();
  A(4, 7) = w.z();  // I_yz
  A(5, 7) = w.y();
  A(3, 8) = w.z();  // I_xz
  A(5, 8) = w.x();
  A(3, 9) = w.y();  // I_xy
  A(4, 9) = w.x();
  // To base coordinates about O: P_0 = R P, L_O = R L + p x (R P).
  BodyRegressor Y;
  Y.topRows<3>() = R_0B * A.topRows<3>();
  Y.bottomRows<3>() = R_0B * A.bottomRows<3>() + skew(p_0B) * Y.topRows<3>();
  return Y;
}

void momentumRegressor(const RobotModel& model, Workspace& ws, const Vector6d& nu0, const Eigen::VectorXd& dq,
                       Eigen::MatrixXd& Y) {
  const int nb = model.numBodies();
  Y.resize(6, kInertialParameters * nb);
  ws.v[0] = nu0;
  for (int i = 0; i < nb; ++i) {
    if (i > 0) ws.v[i] = ws.v[model.body(i).parent] + ws.S.col(i - 1) * dq(i - 1);
    Y.middleCols<kInertialParameters>(kInertialParameters * i) = bodyMomentumRegressor(ws.R_0B[i], ws.p_0B[i], ws.v[i]);
  }
}

}  // namespace rnsplan
