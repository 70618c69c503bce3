// The free-floating system as a whole: base placement from the fixed system CoM, total
// momentum, and the full state with its forward dynamics and integrator (PHYSICS.md sec. 1;
// Yoshida & Nenchev, Space Robotics, 2014).
#pragma once

#include <Eigen/Geometry>
#include <functional>

#include "dynamics/workspace.hpp"

namespace rnsplan {

// Position of the base origin in the inertial frame that keeps the system CoM at r_IG:
// p_IB = r_IG - R_IB c(q). Needs compositeInertias (ws.com = c(q)).
Eigen::Vector3d basePositionForCom(const Workspace& ws, const Eigen::Matrix3d& R_IB,
                                   const Eigen::Vector3d& r_IG);

// Total spatial momentum [P; L_O] in base coordinates about the base origin:
// Hb nu0 + Hbm dq. Needs baseInertiaRows at the same q.
Vector6d totalMomentum(const Workspace& ws, const Vector6d& nu0, const Eigen::VectorXd& dq);

// Momentum [P; L] in inertial coordinates, L about the inertial origin, from the base-frame
// momentum about the base origin and the base pose. This is the conserved quantity.
Vector6d momentumInInertialFrame(const Eigen::Isometry3d& X_IB, const Vector6d& mu_base);

// Base attitude after the joints follow a path under zero momentum: integrates
// dR_IB/dt = R_IB [w0]x with w0 = -Hw^-1 Hbar(q) dq (PHYSICS.md sec. 1) by RK4 on the unit
// quaternion over `steps` equal steps of s in [s0, s1]. path(s, q, dq) gives the joint
// positions and their derivative with respect to s at s (full configuration).
using JointPath = std::function<void(double s, Eigen::VectorXd& q, Eigen::VectorXd& dq)>;
Eigen::Quaterniond integrateBaseAttitude(const RobotModel& model, Workspace& ws, const JointPath& path,
                                         double s0, double s1, int steps, const Eigen::Quaterniond& q_IB);

// Full state of the free-floating robot: base pose, base twist nu0 = [v0; w0] in the base
// frame, joint positions and rates.
struct FreeFloatingState {
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_IB = Eigen::Vector3d::Zero();
  Vector6d nu0 = Vector6d::Zero();
  Eigen::VectorXd q, dq;

  Eigen::Isometry3d basePose() const;
};

// [dnu0; ddq] (6 + n) under joint forces tau and no external force: solves
// H a = [0; tau] - C(q, nu0, dq) (Featherstone 2008, sec. 9.3). Result in ws.acceleration.
const Eigen::VectorXd& forwardDynamics(const RobotModel& model, Workspace& ws,
                                       const FreeFloatingState& x, const Eigen::VectorXd& tau);

// Joint forces tau (n) under which the free-floating system with zero total momentum moves with
// (q, dq, ddq): nu0 = -Hb^-1 Hbm dq, C = RNEA(q, nu0, dq, 0, 0), Hb dnu0 = -Hbm ddq - C_b, and
// tau = joint rows of RNEA(q, nu0, dq, dnu0, ddq) (Featherstone 2008, sec. 9.3; Yoshida &
// Nenchev, Space Robotics, 2014; the base rows of the result are zero up to rounding). Linear
// in ddq and quadratic in dq (no gravity): tau = Mbar(q) ddq + c(q, dq).
void zeroMomentumInverseDynamics(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq, Eigen::VectorXd& tau);

// One classical Runge-Kutta step of length dt under constant tau (the base orientation is
// integrated as a unit quaternion, renormalized after the step).
void stepFreeFloating(const RobotModel& model, Workspace& ws, FreeFloatingState& x,
                      const Eigen::VectorXd& tau, double dt);

}  // namespace rnsplan
