// Flexible-base robot: the virtual-joint chain from the inertial frame to the base, the spring
// and damper forces of eq. (1) (Wimböck et al., IROS 2009), forward dynamics and RK4.
#include "dynamics/flexible_base.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dynamics/crba.hpp"
#include "dynamics/rnea.hpp"

namespace rnsplan {

const char* toString(BaseCoordinate c) {
  switch (c) {
    case BaseCoordinate::X: return "x";
    case BaseCoordinate::Y: return "y";
    case BaseCoordinate::Z: return "z";
    case BaseCoordinate::Yaw: return "yaw";
    case BaseCoordinate::Pitch: return "pitch";
    case BaseCoordinate::Roll: return "roll";
  }
  return "?";
}

const std::vector<std::string>& baseCoordinateNames() {
  static const std::vector<std::string> names{"x", "y", "z", "yaw", "pitch", "roll"};
  return names;
}

std::vector<FlexibleBaseSpec::Spring> flexibleCoordinates(const FlexibleBaseSpec& spec) {
  std::vector<FlexibleBaseSpec::Spring> springs = spec.springs;
  std::sort(springs.begin(), springs.end(), [](const auto& a, const auto& b) { return a.coordinate < b.coordinate; });
  return springs;
}

RobotModel flexibleBaseModel(const RobotModel& robot, const FlexibleBaseSpec& spec, const Eigen::Vector3d& xyz0,
                             const Eigen::Vector3d& rpy0) {
  const std::vector<FlexibleBaseSpec::Spring> springs = flexibleCoordinates(spec);
  const int k = static_cast<int>(springs.size());
  if (k == 0) throw std::invalid_argument("flexibleBaseModel: no flexible coordinate");
  const double inf = std::numeric_limits<double>::infinity();

  std::vector<Body> bodies;
  Body world;
  world.name = "inertial_frame";
  bodies.push_back(world);
  // F: the fixed part of the chain since the last virtual joint (start values of the coordinates).
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  F.translation() = xyz0;
  const Eigen::Vector3d unit[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  std::size_t next = 0;
  for (int c = 0; c < 6; ++c) {
    const auto coordinate = static_cast<BaseCoordinate>(c);
    // Rotations about z (yaw), y (pitch), x (roll), each at its start value first.
    const int axis = c < 3 ? c : 5 - c;
    if (c >= 3) F.rotate(Eigen::AngleAxisd(rpy0(axis), unit[axis]));
    if (next == springs.size() || springs[next].coordinate != coordinate) continue;
    Body b;
    b.name = "flex." + std::string(toString(coordinate));
    b.parent = static_cast<int>(bodies.size()) - 1;
    b.joint_name = b.name;
    b.joint_type = c < 3 ? JointType::Prismatic : JointType::Continuous;
    b.X_PJ = F;
    b.axis = unit[axis];
    b.lower = -inf;
    b.upper = inf;
    bodies.back().children.push_back(static_cast<int>(bodies.size()));
    bodies.push_back(b);
    F.setIdentity();
    ++next;
  }
  // The last virtual body is the robot's base; F (the start values after the last flexible
  // coordinate) places the base's own frame in it.
  const Body& base = robot.body(0);
  Body& top = bodies.back();
  top.name = base.name;
  top.inertia.mass = base.inertia.mass;
  top.inertia.com = F * base.inertia.com;
  top.inertia.inertia_com = F.linear() * base.inertia.inertia_com * F.linear().transpose();
  for (CollisionShape s : base.shapes) {
    s.X_BG = F * s.X_BG;
    top.shapes.push_back(s);
  }
  for (int i = 1; i < robot.numBodies(); ++i) {
    Body b = robot.body(i);
    b.parent += k;
    for (int& child : b.children) child += k;
    if (robot.body(i).parent == 0) {
      b.X_PJ = F * b.X_PJ;
      top.children.push_back(i + k);
    }
    bodies.push_back(b);
  }
  std::vector<Frame> frames = robot.frames();
  for (Frame& f : frames) {
    if (f.body == 0) f.X_BF = F * f.X_BF;
    f.body += k;
  }
  return RobotModel(robot.name(), robot.source(), std::move(bodies), std::move(frames), robot.warnings());
}

RobotModel scaledMassModel(const RobotModel& robot, const std::vector<double>& scale) {
  std::vector<Body> bodies = robot.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    bodies[i].inertia.mass *= scale[i];
    bodies[i].inertia.inertia_com *= scale[i];
  }
  return RobotModel(robot.name(), robot.source(), std::move(bodies), robot.frames(), robot.warnings());
}

Eigen::VectorXd fixedRootInverseDynamics(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                                         const Eigen::Vector3d& gravity) {
  checkWorkspace(model, ws, "fixedRootInverseDynamics");
  checkJointVector(model, "fixedRootInverseDynamics", "q", q.size());
  checkJointVector(model, "fixedRootInverseDynamics", "dq", dq.size());
  checkJointVector(model, "fixedRootInverseDynamics", "ddq", ddq.size());
  Vector6d root_acceleration = Vector6d::Zero();
  root_acceleration.head<3>() = -gravity;
  return rnea(model, ws, q, Vector6d::Zero(), dq, root_acceleration, ddq).tail(model.numJoints());
}

Eigen::VectorXd springForce(const std::vector<FlexibleBaseSpec::Spring>& springs, const FlexibleState& x) {
  Eigen::VectorXd f(springs.size());
  for (std::size_t i = 0; i < springs.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    f(r) = -springs[i].stiffness * x.q(r) - springs[i].damping * x.dq(r);
  }
  return f;
}

Eigen::VectorXd flexibleForwardDynamics(const RobotModel& model, Workspace& ws,
                                        const std::vector<FlexibleBaseSpec::Spring>& springs,
                                        const Eigen::Vector3d& gravity, const FlexibleState& x,
                                        const Eigen::VectorXd& tau) {
  checkWorkspace(model, ws, "flexibleForwardDynamics");
  checkJointVector(model, "flexibleForwardDynamics", "x.q", x.q.size());
  checkJointVector(model, "flexibleForwardDynamics", "x.dq", x.dq.size());
  const int N = model.numJoints();
  checkArgumentSize("flexibleForwardDynamics", "tau", tau.size(), N - static_cast<Eigen::Index>(springs.size()),
                    "one entry per actuated joint: the moving joints after the springs' coordinates");
  Eigen::VectorXd rhs(N);
  rhs << springForce(springs, x), tau;
  rhs -= fixedRootInverseDynamics(model, ws, x.q, x.dq, Eigen::VectorXd::Zero(N), gravity);
  crba(model, ws, x.q);
  return ws.H.bottomRightCorner(N, N).ldlt().solve(rhs);
}

void stepFlexible(const RobotModel& model, Workspace& ws, const std::vector<FlexibleBaseSpec::Spring>& springs,
                  const Eigen::Vector3d& gravity, const TorqueLaw& torque, double t, double dt, FlexibleState& x) {
  checkWorkspace(model, ws, "stepFlexible");
  checkJointVector(model, "stepFlexible", "x.q", x.q.size());
  checkJointVector(model, "stepFlexible", "x.dq", x.dq.size());
  const auto rate = [&](double s, const FlexibleState& y) {
    FlexibleState d;
    d.q = y.dq;
    d.dq = flexibleForwardDynamics(model, ws, springs, gravity, y, torque(s, y));
    return d;
  };
  const auto advance = [](const FlexibleState& y, const FlexibleState& d, double h) {
    return FlexibleState{y.q + h * d.q, y.dq + h * d.dq};
  };
  const FlexibleState k1 = rate(t, x);
  const FlexibleState k2 = rate(t + 0.5 * dt, advance(x, k1, 0.5 * dt));
  const FlexibleState k3 = rate(t + 0.5 * dt, advance(x, k2, 0.5 * dt));
  const FlexibleState k4 = rate(t + dt, advance(x, k3, dt));
  x.q += (dt / 6.0) * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
  x.dq += (dt / 6.0) * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq);
}

Eigen::VectorXd staticDeflection(const RobotModel& model, Workspace& ws,
                                 const std::vector<FlexibleBaseSpec::Spring>& springs,
                                 const Eigen::Vector3d& gravity, const Eigen::VectorXd& q_joints) {
  checkWorkspace(model, ws, "staticDeflection");
  const int N = model.numJoints(), k = static_cast<int>(springs.size());
  checkArgumentSize("staticDeflection", "q_joints", q_joints.size(), N - k,
                    "one entry per actuated joint: the moving joints after the springs' coordinates");
  Eigen::VectorXd q(N);
  q << Eigen::VectorXd::Zero(k), q_joints;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(N);
  // K dxi = -G_f(dxi): converges while the gravity stiffness m g h stays below K (a base that
  // gravity does not tip over).
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Eigen::VectorXd G = fixedRootInverseDynamics(model, ws, q, zero, zero, gravity).head(k);
    double change = 0.0;
    for (int i = 0; i < k; ++i) {
      const double s = springs[i].stiffness;
      const double next = s > 0.0 ? -G(i) / s : 0.0;
      change = std::max(change, std::abs(next - q(i)));
      q(i) = next;
    }
    if (change < 1e-14) break;
  }
  return q.head(k);
}

}  // namespace rnsplan
