// The momentum regressor of a free-floating robot: the total spatial momentum is linear in the
// inertial parameters of the bodies (PHYSICS.md sec. 5; Gautier & Khalil's linear
// parametrization, IEEE T-RA 6(3) 1990; for momentum rather than forces, Naveen, Shah & Misra,
// arXiv:1809.00367, eq. 10-12). With zero system momentum, Y(q, dq, nu0) phi = 0 at every
// instant: the identification equation of identify/inertial_identification.hpp.
//
// Parameters of one body (or one URDF link) about the origin of a frame F, in F's axes, in this
// order: phi = (m, h_x, h_y, h_z, I_xx, I_yy, I_zz, I_yz, I_xz, I_xy), h = m p_FC the first
// moment (kg m), I the rotational inertia about F's origin (kg m^2). Momentum is [P; L_O] in
// base coordinates about the base origin O, as everywhere in src/dynamics.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dynamics/workspace.hpp"
#include "model/robot_model.hpp"

namespace rnsplan {

constexpr int kInertialParameters = 10;
using InertialParameters = Eigen::Matrix<double, kInertialParameters, 1>;
using ParameterTransform = Eigen::Matrix<double, kInertialParameters, kInertialParameters>;
using BodyRegressor = Eigen::Matrix<double, 6, kInertialParameters>;

// Names of the ten components, in the order above: "m", "hx", ..., "Ixy".
const char* inertialParameterName(int k);

// phi of mass properties given in frame F (com p_FC, inertia about the com in F axes).
InertialParameters inertialParameters(const MassProperties& mp);
// The inverse: com h / m, inertia about the com (parallel-axis theorem). Needs m > 0; returns
// zero mass properties for m <= 0 (the caller checks physical consistency).
MassProperties massProperties(const InertialParameters& phi);

// T with phi_B = T phi_F for the same body, F placed in B by X_BF: h_B = R h_F + m p,
// I_B = R I_F R^T - m [p]x^2 - [p]x [R h_F]x - [R h_F]x [p]x (Steiner's theorem with the
// first moment, Featherstone 2008, eq. 2.63 rearranged). Linear in phi_F.
ParameterTransform parameterTransform(const Eigen::Isometry3d& X_BF);

// 6 x 10 regressor of a body with pose (R_0B, p_0B) in the base frame moving with spatial
// velocity v = [v_O; w] (base coordinates about O): its momentum [P; L_O] = Y phi_B, phi_B in
// its own frame B. In B the momentum about B's origin is P_B = m v_B + w_B x h,
// L_B = h x v_B + I w_B (v_B the velocity of B's origin); it is then moved to O.
BodyRegressor bodyMomentumRegressor(const Eigen::Matrix3d& R_0B, const Eigen::Vector3d& p_0B, const Vector6d& v);

// The regressor of the whole robot, 6 x 10 nb (block i for body i, parameters in body frames):
// total momentum = Y [phi_0; ...; phi_nb-1] at base twist nu0 = [v0; w0] (base frame) and joint
// rates dq. Needs forwardKinematics at q; uses ws.v (rnea's per-body velocity buffer) for the
// body velocities v_i = v_parent + S_j dq_j. Y is resized when its size differs.
void momentumRegressor(const RobotModel& model, Workspace& ws, const Vector6d& nu0, const Eigen::VectorXd& dq,
                       Eigen::MatrixXd& Y);

}  // namespace rnsplan
