// The immutable robot: a kinematic tree of rigid bodies rooted at the free-floating base,
// built once from a URDF (see urdf_loader.hpp) and shared read-only by every algorithm and
// thread. Mutable buffers live in dynamics/workspace.hpp, never here.
//
// Bodies and joints. Fixed joints are merged: a body is a maximal set of links rigidly attached
// to each other, named after its root link. Body 0 is the base. Body i (i >= 1) is attached to
// its parent body by moving joint j = i - 1, so "joint j" and "body j+1" are the same index
// space and every vector q, dq, tau of size n uses it. Order: depth-first pre-order from the
// base, siblings by joint name in natural order ("j2" before "j10"); parents come before
// children. Frames follow docs/notation.md: X_PJ is the pose of frame J in frame P.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace rnsplan {

enum class JointType { Revolute, Continuous, Prismatic };

// Largest number of moving joints (the dynamics workspace keeps fixed-size SVD storage).
constexpr int kMaxMovingJoints = 128;
// Largest number of URDF links: room for fixed-joint frames beside the moving bodies, and a bound
// on the depth of the loader's tree walk (recursive: 70 000 chained links overflow the stack).
constexpr int kMaxLinks = 1024;

const char* toString(JointType type);

// Mass properties of one body in its own frame B.
struct MassProperties {
  double mass = 0.0;                                         // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             // p_BC, m
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();     // about C, B axes, kg m^2
};

// One collision element of a URDF link, re-expressed in the frame of the body it merged into.
struct CollisionShape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Sphere;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full edge lengths, m (Box)
  double radius = 0.0;                                  // m (Cylinder, Sphere)
  double length = 0.0;                                  // m, along the shape's z (Cylinder)
  std::string mesh_path;                                // resolved file path (Mesh)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();  // shape frame G in body frame B
  std::string link;                                     // URDF link it came from
};

struct Body {
  std::string name;  // URDF name of the body's root link
  int parent = -1;   // parent body index; -1 for the base
  std::vector<int> children;

  // The joint from the parent (meaningless for the base).
  std::string joint_name;
  JointType joint_type = JointType::Revolute;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // body frame at q = 0, in parent body frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          // unit axis, in the body (= joint) frame
  double lower = 0.0, upper = 0.0;  // position limits (rad or m); -inf/+inf for continuous
  double velocity_limit = 0.0;      // rad/s or m/s; 0 when the URDF gives none
  double effort_limit = 0.0;        // N m or N; 0 when the URDF gives none

  MassProperties inertia;               // all links merged into this body
  std::vector<CollisionShape> shapes;   // all collision elements of those links
};

// Every URDF link, located on the body it belongs to.
struct Frame {
  std::string name;
  int body = 0;
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();  // link frame F in body frame B
  // The link's own <inertial> in its frame F (com p_FC, inertia about C in F axes); zero mass
  // for a massless frame. Body::inertia is the merge of these over the body's links; inertial
  // identification (identify/) keeps one link, e.g. a grasped payload, apart from its body.
  MassProperties inertia;
};

class RobotModel {
 public:
  RobotModel(std::string name, std::string source, std::vector<Body> bodies,
             std::vector<Frame> frames, std::vector<std::string> warnings);

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }  // file it was loaded from
  int numBodies() const { return static_cast<int>(bodies_.size()); }
  int numJoints() const { return numBodies() - 1; }
  const Body& body(int i) const { return bodies_[i]; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Body& jointBody(int j) const { return bodies_[j + 1]; }
  const std::string& jointName(int j) const { return bodies_[j + 1].joint_name; }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const std::vector<Frame>& frames() const { return frames_; }
  std::vector<std::string> frameNames() const;
  std::optional<int> findJoint(const std::string& name) const;
  std::optional<int> findFrame(const std::string& name) const;
  double totalMass() const { return total_mass_; }
  // A joint that can serve as a reaction wheel: continuous, parent body is the base.
  bool isWheelCandidate(int joint) const;
  // Non-fatal findings of the loader (e.g. an inertia that violates the triangle inequality).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::string name_, source_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  std::vector<std::string> joint_names_;
  std::vector<std::string> warnings_;
  double total_mass_ = 0.0;
};

// Moment of inertia of joint j's body about the joint axis, kg m^2 (m^2 kg for a prismatic
// joint: its mass): the axial inertia about the CoM plus the parallel-axis term m |c_perp|^2
// of a CoM off the axis. For a reaction wheel (a rotor without children) this is the rotor
// inertia I_axial of momentum = I_axial * speed, and equals H_mm(j, j) of CRBA; check, plan and
// simulate all use it.
double rotorInertia(const RobotModel& model, int joint);

// "a, b, c" for error messages listing the valid choices.
std::string joinNames(const std::vector<std::string>& names, std::size_t max_shown = 40);

}  // namespace rnsplan
