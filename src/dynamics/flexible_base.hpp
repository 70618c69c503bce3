// A robot whose base is held to the inertial frame by springs and dampers on chosen base
// coordinates, under gravity (Wimböck, Nenchev, Albu-Schäffer, Hirzinger, IROS 2009, eq. 1;
// Nenchev et al., IEEE T-RA 15(6), 1999). The base pose is X_IB = Trans(x, y, z) Rz(yaw)
// Ry(pitch) Rx(roll) (URDF rpy); each flexible coordinate becomes a virtual joint between the
// inertial frame and the base, the others stay at their start values. The result is a
// fixed-root tree (root = inertial frame, massless) that the dynamics layer handles as it is:
// CRBA gives the inertia [[H_b, H_bm], [H_bm^T, H_m]] of eq. (1) in the coordinates
// (deflection, q), RNEA with the root accelerating at -g gives c + g (Featherstone 2008,
// sec. 5.3). Free floating is the special case of all six coordinates with K_b = D_b = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "dynamics/workspace.hpp"
#include "model/robot_model.hpp"

namespace rnsplan {

// The six base coordinates, in the order of the chain from the inertial frame to the base.
enum class BaseCoordinate { X, Y, Z, Yaw, Pitch, Roll };
// "x", "y", "z", "yaw", "pitch", "roll".
const char* toString(BaseCoordinate c);
const std::vector<std::string>& baseCoordinateNames();

struct FlexibleBaseSpec {
  struct Spring {
    BaseCoordinate coordinate = BaseCoordinate::Roll;
    double stiffness = 0.0;  // N/m (x, y, z) or N m/rad, >= 0
    double damping = 0.0;    // N s/m or N m s/rad, >= 0
  };
  std::vector<Spring> springs;  // distinct coordinates, any order
};

// The robot with its base on the virtual joints "flex.<coordinate>" (in chain order), whose
// positions are the deflections from the start pose (xyz0, rpy0) (so q = 0 is the start pose).
// Joints 0 .. k-1 of the result are the flexible coordinates, in chain order, and joint
// k + j is joint j of `robot`; body 0 is the inertial frame, massless; frames keep their
// names. flexibleCoordinates gives the chain order of the spec's springs.
RobotModel flexibleBaseModel(const RobotModel& robot, const FlexibleBaseSpec& spec, const Eigen::Vector3d& xyz0,
                             const Eigen::Vector3d& rpy0);
std::vector<FlexibleBaseSpec::Spring> flexibleCoordinates(const FlexibleBaseSpec& spec);

// A copy of `robot` whose body i has its mass and rotational inertia multiplied by
// scale[i] (CoM kept): the model error between a controller's model and the simulated robot.
RobotModel scaledMassModel(const RobotModel& robot, const std::vector<double>& scale);

// Generalized forces of the fixed-root model: RNEA with the root at rest and accelerating at
// -g (g in inertial coordinates, m/s^2): H(q) ddq + c(q, dq) + g(q), size N = numJoints.
// Result in ws.generalized_force.tail(N).
Eigen::VectorXd fixedRootInverseDynamics(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                                         const Eigen::Vector3d& gravity);

// The state of the flexible-base robot in the coordinates of flexibleBaseModel: x = (q, dq),
// q = [deflections (k); joints (n)].
struct FlexibleState {
  Eigen::VectorXd q, dq;
};

// What the support exerts through the springs and dampers, per flexible coordinate:
// -(K dxi + D dxi/dt) (N or N m). The wrench the robot exerts on its support is its negative.
Eigen::VectorXd springForce(const std::vector<FlexibleBaseSpec::Spring>& springs, const FlexibleState& x);

// ddq of eq. (1): H ddq = [spring force; tau] - c - g. tau: the n actuated joints.
Eigen::VectorXd flexibleForwardDynamics(const RobotModel& model, Workspace& ws,
                                        const std::vector<FlexibleBaseSpec::Spring>& springs,
                                        const Eigen::Vector3d& gravity, const FlexibleState& x,
                                        const Eigen::VectorXd& tau);

// One classical Runge-Kutta step of length dt; the joint torques are re-evaluated at every stage
// (a continuous-time controller): torque(t, x) gives the n actuated torques.
using TorqueLaw = std::function<Eigen::VectorXd(double t, const FlexibleState& x)>;
void stepFlexible(const RobotModel& model, Workspace& ws, const std::vector<FlexibleBaseSpec::Spring>& springs,
                  const Eigen::Vector3d& gravity, const TorqueLaw& torque, double t, double dt, FlexibleState& x);

// Static equilibrium of the springs under gravity with the joints held at q_joints: the
// deflections with K dxi = generalized gravity force on the flexible coordinates (fixed-point
// iteration; every flexible coordinate needs K > 0 when gravity acts on it). Returns the
// deflections (k).
Eigen::VectorXd staticDeflection(const RobotModel& model, Workspace& ws,
                                 const std::vector<FlexibleBaseSpec::Spring>& springs,
                                 const Eigen::Vector3d& gravity, const Eigen::VectorXd& q_joints);

}  // namespace rnsplan
