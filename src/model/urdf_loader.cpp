// URDF -> RobotModel: parse with urdfdom, validate, merge fixed joints into bodies (mass
// properties combined by the parallel-axis theorem), order the moving joints, resolve meshes.
#include "model/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <mutex>
#include <sstream>

#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "model/limits.hpp"

namespace rnsplan {
namespace {

// urdfdom reports parse problems through console_bridge, and on a value it cannot read (mass
// "nan", box size "nan 1 1", an empty <geometry>) logs an error, drops the element and returns a
// model anyway. Collect every warning and error: a URDF that makes urdfdom complain is refused.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

urdf::ModelInterfaceSharedPtr parseWithCapturedErrors(const std::string& xml, std::vector<std::string>& messages) {
  static std::mutex console_mutex;  // console_bridge's handler is process-global
  std::lock_guard<std::mutex> lock(console_mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  messages = std::move(handler.messages);
  return parsed;
}

// The element urdfdom's messages name ("... for Link [arm_l1]" -> link "arm_l1"), or empty.
std::string urdfdomPlace(const std::vector<std::string>& messages) {
  for (const char* kind : {"Link", "joint", "Joint"}) {
    const std::string tag = std::string(kind) + " [";
    for (const std::string& m : messages) {
      const std::size_t at = m.find(tag);
      const std::size_t end = at == std::string::npos ? at : m.find(']', at);
      if (end != std::string::npos) {
        std::string element = kind;
        element[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(element[0])));
        return element + " \"" + m.substr(at + tag.size(), end - at - tag.size()) + "\"";
      }
    }
  }
  return "";
}

// urdfdom links a parsed tree by shared_ptr from parent to child lists; a kinematic loop (a joint
// whose parent and child are the same link, or a closed chain) is a cycle that never frees. Emptying the
// child lists when the parsed model goes out of scope frees every model, valid or not.
class ParsedUrdf {
 public:
  explicit ParsedUrdf(urdf::ModelInterfaceSharedPtr model) : model_(std::move(model)) {}
  ~ParsedUrdf() {
    if (!model_) return;
    for (auto& entry : model_->links_) {
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
  }
  ParsedUrdf(const ParsedUrdf&) = delete;
  ParsedUrdf& operator=(const ParsedUrdf&) = delete;
  const urdf::ModelInterface* get() const { return model_.get(); }

 private:
  urdf::ModelInterfaceSharedPtr model_;
};

// Before urdfdom sees the text: well-formed XML (else "line L, column C" of the first syntax
// error: urdfdom does not say where, TinyXML, the parser it uses, does), a <robot> root (a JSON
// file or /etc/passwd is "not a URDF", not urdfdom's "Error document empty"), and at most
// kMaxLinks links, counted before any tree walk recurses over them; before all, at most
// kMaxXmlDepth levels of elements (TinyXML's recursion).
void checkUrdfDocument(const std::string& xml, const std::string& source) {
  checkXmlNesting(xml, source);
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    const std::string place = document.ErrorRow() > 0 ? "line " + std::to_string(document.ErrorRow()) + ", column " +
                                                            std::to_string(document.ErrorCol())
                                                      : "";
    const TiXmlElement* root = document.RootElement();
    if (!root) throw InputError(source, place, "not a URDF: expected XML with a <robot> root element");
    throw InputError(source, place, std::string("not a valid URDF: ") + document.ErrorDesc());
  }
  const TiXmlElement* root = document.RootElement();
  if (!root || std::string(root->Value()) != "robot")
    throw InputError(source, "", std::string("not a URDF: expected a <robot> root element, found ") +
                                     (root ? "<" + std::string(root->Value()).substr(0, 40) + ">" : "none"));
  std::size_t links = 0;
  for (const TiXmlElement* e = root->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) ++links;
  if (links > kMaxLinks)
    throw InputError(source, "", std::to_string(links) + " links: rnsplan loads at most " + std::to_string(kMaxLinks) +
                                     " (at most " + std::to_string(kMaxMovingJoints) +
                                     " moving joints, the rest merged by fixed joints)");
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z).normalized().toRotationMatrix();
  X.translation() << pose.position.x, pose.position.y, pose.position.z;
  return X;
}

// Natural order: digit runs compare by value, so "j2" < "j10".
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, k = 0;
  while (i < a.size() && k < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[k]))) {
      std::size_t i2 = i, k2 = k;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (k2 < b.size() && std::isdigit(static_cast<unsigned char>(b[k2]))) ++k2;
      const std::string da = a.substr(i, i2 - i), db = b.substr(k, k2 - k);
      const std::size_t za = da.find_first_not_of('0'), zb = db.find_first_not_of('0');
      const std::string na = za == std::string::npos ? "" : da.substr(za);
      const std::string nb = zb == std::string::npos ? "" : db.substr(zb);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = i2;
      k = k2;
    } else {
      if (a[i] != b[k]) return a[i] < b[k];
      ++i;
      ++k;
    }
  }
  return a.size() - i < b.size() - k;
}

struct PartialMass {
  double mass;
  Eigen::Vector3d com;        // in body frame
  Eigen::Matrix3d inertia;    // about com, body axes
};

// Combined mass properties of rigidly attached parts (parallel-axis theorem).
MassProperties combine(const std::vector<PartialMass>& parts) {
  MassProperties out;
  for (const PartialMass& p : parts) {
    out.mass += p.mass;
    out.com += p.mass * p.com;
  }
  if (out.mass <= 0.0) return MassProperties{};
  out.com /= out.mass;
  for (const PartialMass& p : parts) {
    const Eigen::Vector3d d = p.com - out.com;
    out.inertia_com += p.inertia + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

class Builder {
 public:
  Builder(const urdf::ModelInterface& urdf, std::string source, std::string base_dir,
          const UrdfLoadOptions& options)
      : urdf_(urdf), source_(std::move(source)), base_dir_(std::move(base_dir)), options_(options) {}

  RobotModel build() {
    urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw InputError(source_, "", "the URDF has no root link");
    bodies_.push_back(Body{});
    bodies_[0].name = root->name;
    masses_.emplace_back();
    visit(*root, 0, Eigen::Isometry3d::Identity());
    for (const auto& entry : options_.locked_joints)
      if (std::find(locked_.begin(), locked_.end(), entry.first) == locked_.end()) {
        std::vector<std::string> moving;
        for (const auto& [name, joint] : urdf_.joints_)
          if (joint->type != urdf::Joint::FIXED) moving.push_back(name);
        throw InputError(options_.locked_joints_file, options_.locked_joints_place + "/" + entry.first,
                         "no moving joint \"" + entry.first + "\" in " + source_ + " (moving joints: " +
                             joinNames(moving) + ")");
      }
    // Every link but the root has a parent in urdfdom's tree, so one the walk missed belongs to a
    // closed chain detached from the root.
    if (frames_.size() != urdf_.links_.size())
      for (const auto& entry : urdf_.links_)
        if (std::none_of(frames_.begin(), frames_.end(), [&](const Frame& f) { return f.name == entry.first; }))
          throw InputError(source_, "link \"" + entry.first + "\"",
                           "is not reached from the root link \"" + root->name +
                               "\": its joints form a closed loop; a URDF must be a tree");
    for (std::size_t i = 0; i < bodies_.size(); ++i) bodies_[i].inertia = combine(masses_[i]);
    checkSubtreeMasses();
    if (static_cast<int>(bodies_.size()) - 1 > kMaxMovingJoints)
      throw InputError(source_, "", std::to_string(bodies_.size() - 1) + " moving joints: rnsplan supports at most " +
                                        std::to_string(kMaxMovingJoints) + "; make unused joints fixed");
    return RobotModel(urdf_.getName(), source_, std::move(bodies_), std::move(frames_),
                      std::move(warnings_));
  }

 private:
  void visit(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
    // urdfdom accepts a joint whose parent is its own child; a tree visits each link once.
    for (const Frame& f : frames_)
      if (f.name == link.name)
        throw InputError(source_, "link \"" + link.name + "\"",
                         "is reached twice (a joint names it as both parent and child, or the links form "
                         "a loop); a URDF must be a tree");
    frames_.push_back(Frame{link.name, body, X_BL, MassProperties{}});
    addInertial(link, body, X_BL);
    addCollisions(link, body, X_BL);

    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::sort(joints.begin(), joints.end(),
              [](const urdf::JointSharedPtr& a, const urdf::JointSharedPtr& b) { return naturalLess(a->name, b->name); });
    for (const urdf::JointSharedPtr& joint : joints) {
      urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      const Eigen::Isometry3d X_LJ = toIsometry(joint->parent_to_joint_origin_transform);
      checkOrigin(X_LJ, "joint \"" + joint->name + "\" <origin>");
      if (joint->type == urdf::Joint::FIXED) {
        visit(*child, body, X_BL * X_LJ);
        continue;
      }
      if (const auto locked = options_.locked_joints.find(joint->name); locked != options_.locked_joints.end()) {
        visit(*child, body, X_BL * X_LJ * lockedMotion(*joint, locked->second));
        continue;
      }
      const int child_body = addMovingBody(*joint, body, X_BL * X_LJ);
      visit(*child, child_body, Eigen::Isometry3d::Identity());
    }
  }

  // The motion of a locked joint at `value`, in its joint frame (as forwardKinematics moves it):
  // a translation along the axis (prismatic) or a rotation about it. The value must lie within
  // the joint's limits.
  Eigen::Isometry3d lockedMotion(const urdf::Joint& joint, double value) {
    const std::string place = options_.locked_joints_place + "/" + joint.name;
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS &&
        joint.type != urdf::Joint::PRISMATIC)
      throw InputError(options_.locked_joints_file, place, "only revolute, continuous and prismatic joints can be locked");
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9)
      throw InputError(source_, "joint \"" + joint.name + "\" <axis>", "the joint axis is zero or not finite");
    const bool bounded = joint.type != urdf::Joint::CONTINUOUS && joint.limits;
    if (bounded && (value < joint.limits->lower || value > joint.limits->upper))
      throw InputError(options_.locked_joints_file, place,
                       shortNumber(value) + " is outside the URDF limits [" + shortNumber(joint.limits->lower) + ", " +
                           shortNumber(joint.limits->upper) + "] of joint \"" + joint.name + "\"");
    locked_.push_back(joint.name);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (joint.type == urdf::Joint::PRISMATIC)
      X.translation() = value * axis.normalized();
    else
      X.linear() = Eigen::AngleAxisd(value, axis.normalized()).toRotationMatrix();
    return X;
  }

  int addMovingBody(const urdf::Joint& joint, int parent, const Eigen::Isometry3d& X_PJ) {
    const std::string place = "joint \"" + joint.name + "\"";
    Body b;
    b.name = joint.child_link_name;
    b.parent = parent;
    b.joint_name = joint.name;
    b.X_PJ = X_PJ;
    switch (joint.type) {
      case urdf::Joint::REVOLUTE: b.joint_type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: b.joint_type = JointType::Continuous; break;
      case urdf::Joint::PRISMATIC: b.joint_type = JointType::Prismatic; break;
      case urdf::Joint::FLOATING:
      case urdf::Joint::PLANAR:
        throw InputError(source_, place,
                         std::string(joint.type == urdf::Joint::FLOATING ? "floating" : "planar") +
                             " joints are not supported inside the tree (only the base floats; "
                             "use revolute, continuous, prismatic or fixed)");
      default:
        throw InputError(source_, place, "unknown joint type (use revolute, continuous, prismatic or fixed)");
    }
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    checkFinite(axis, place + " <axis>");
    if (axis.norm() < 1e-9)
      throw InputError(source_, place + " <axis>", "the joint axis is zero; give a nonzero xyz, e.g. \"0 0 1\"");
    b.axis = axis.normalized();

    if (b.joint_type == JointType::Continuous) {
      b.lower = -std::numeric_limits<double>::infinity();
      b.upper = std::numeric_limits<double>::infinity();
    }
    if (joint.limits) {
      const urdf::JointLimits& lim = *joint.limits;
      checkFinite(Eigen::Vector4d(lim.lower, lim.upper, lim.effort, lim.velocity), place + " <limit>");
      if (lim.effort < 0.0 || lim.velocity < 0.0)
        throw InputError(source_, place + " <limit>", "effort and velocity limits must be >= 0");
      if (lim.velocity != 0.0 && !limits::kJointSpeed.contains(lim.velocity))
        throw InputError(source_, place + " <limit velocity>", outOfRange(lim.velocity, limits::kJointSpeed));
      b.effort_limit = lim.effort;
      b.velocity_limit = lim.velocity;
      if (b.joint_type != JointType::Continuous) {
        if (lim.lower > lim.upper)
          throw InputError(source_, place + " <limit>",
                           "lower (" + shortNumber(lim.lower) + ") is above upper (" + shortNumber(lim.upper) + ")");
        b.lower = lim.lower;
        b.upper = lim.upper;
      }
    }
    // A continuous joint may leave out <limit>; a <limit> with velocity 0 is a forgotten number.
    if (joint.limits && b.velocity_limit <= 0.0)
      warnings_.push_back(source_ + ": " + place + ": <limit velocity> is 0 or missing; rnsplan "
                          "moves it at up to 1 " + std::string(b.joint_type == JointType::Prismatic ? "m/s" : "rad/s") +
                          "; give the real limit");
    if (joint.mimic)
      warnings_.push_back(source_ + ": " + place + ": <mimic> is ignored; rnsplan plans \"" + joint.name +
                          "\" as an independent joint");
    bodies_[parent].children.push_back(static_cast<int>(bodies_.size()));
    bodies_.push_back(std::move(b));
    masses_.emplace_back();
    return static_cast<int>(bodies_.size()) - 1;
  }

  void addInertial(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
    if (!link.inertial) return;  // a massless frame, as URDF intends
    const urdf::Inertial& in = *link.inertial;
    const std::string place = "link \"" + link.name + "\" <inertial>";
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    checkFinite(I, place);
    if (!std::isfinite(in.mass)) throw InputError(source_, place, "mass is not a finite number");
    if (in.mass < 0.0)
      throw InputError(source_, place, "negative mass " + shortNumber(in.mass) + " kg; a mass is >= 0");
    if (in.mass == 0.0) return;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d m = eig.eigenvalues();  // ascending
    if (m(0) <= 0.0) {
      std::ostringstream os;
      os << "inertia tensor is not positive definite (principal moments " << m(0) << ", " << m(1)
         << ", " << m(2) << " kg m^2); every principal moment of a body with mass must be > 0";
      throw InputError(source_, place, os.str());
    }
    // Principal moments of a real body satisfy I1 + I2 >= I3 (rounding slack 1e-9 relative).
    if (m(0) + m(1) < m(2) * (1.0 - 1e-9)) {
      std::ostringstream os;
      os << "inertia violates the triangle inequality (principal moments " << m(0) << " + " << m(1)
         << " < " << m(2) << " kg m^2): physically impossible";
      if (options_.strict) throw InputError(source_, place, os.str() + " (refused under --strict)");
      warnings_.push_back(source_ + ": " + place + ": " + os.str() + "; loaded anyway");
    }
    checkOrigin(toIsometry(in.origin), place + " <origin>");
    const Eigen::Isometry3d X_LC = toIsometry(in.origin);
    frames_.back().inertia = MassProperties{in.mass, X_LC.translation(), X_LC.linear() * I * X_LC.linear().transpose()};
    const Eigen::Isometry3d X_BC = X_BL * X_LC;
    masses_[body].push_back(PartialMass{in.mass, X_BC.translation(),
                                        X_BC.linear() * I * X_BC.linear().transpose()});
  }

  void addCollisions(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
    const std::string place = "link \"" + link.name + "\" <collision>";
    for (const urdf::CollisionSharedPtr& c : link.collision_array) {
      if (!c || !c->geometry) continue;
      CollisionShape s;
      s.link = link.name;
      checkOrigin(toIsometry(c->origin), place + " <origin>");
      s.X_BG = X_BL * toIsometry(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& g = static_cast<const urdf::Box&>(*c->geometry);
          s.kind = CollisionShape::Kind::Box;
          s.box_size << g.dim.x, g.dim.y, g.dim.z;
          for (const double edge : {g.dim.x, g.dim.y, g.dim.z}) checkRange(edge, limits::kShapeLength, place + " <box size>");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& g = static_cast<const urdf::Cylinder&>(*c->geometry);
          s.kind = CollisionShape::Kind::Cylinder;
          s.radius = g.radius;
          s.length = g.length;
          checkRange(s.radius, limits::kShapeLength, place + " <cylinder radius>");
          checkRange(s.length, limits::kShapeLength, place + " <cylinder length>");
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& g = static_cast<const urdf::Sphere&>(*c->geometry);
          s.kind = CollisionShape::Kind::Sphere;
          s.radius = g.radius;
          checkRange(s.radius, limits::kShapeLength, place + " <sphere radius>");
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& g = static_cast<const urdf::Mesh&>(*c->geometry);
          s.kind = CollisionShape::Kind::Mesh;
          s.mesh_path = resolveMesh(g.filename);
          s.mesh_scale << g.scale.x, g.scale.y, g.scale.z;
          for (const double f : {g.scale.x, g.scale.y, g.scale.z}) checkRange(f, limits::kMeshScale, place + " <mesh scale>");
          break;
        }
      }
      bodies_[body].shapes.push_back(s);
    }
  }

  std::string resolveMesh(const std::string& uri) const {
    std::string path = uri;
    const std::string file_scheme = "file://", package_scheme = "package://";
    if (path.rfind(file_scheme, 0) == 0) path = path.substr(file_scheme.size());
    if (path.rfind(package_scheme, 0) == 0) return resolvePackageUri(path.substr(package_scheme.size()));
    if (path.find("://") != std::string::npos) return path;  // another scheme: the scene refuses it
    const std::filesystem::path p(path);
    return p.is_absolute() ? path : (std::filesystem::path(base_dir_) / p).lexically_normal().string();
  }

  // "NAME/REST" of a package:// URI, resolved the way ROS tools find package NAME (by folder
  // name here, not by reading package.xml): <dir>/NAME for a dir of ROS_PACKAGE_PATH (or dir itself
  // when it is named NAME), <prefix>/share/NAME for a prefix of AMENT_PREFIX_PATH (ROS 2), else
  // the nearest ancestor of the URDF's folder named NAME (a URDF inside its own package). Kept as
  // written when none exists; the collision scene then names it.
  std::string resolvePackageUri(const std::string& rest) const {
    namespace fs = std::filesystem;
    const std::string package = rest.substr(0, rest.find('/'));
    if (package.empty()) return "package://" + rest;  // no package name: the scene names the URI
    const std::string inside = rest.size() > package.size() ? rest.substr(package.size() + 1) : "";
    std::vector<fs::path> candidates;
    const auto searchPath = [&](const char* variable, const char* subfolder) {
      const char* value = std::getenv(variable);
      std::stringstream list(value ? value : "");
      for (std::string dir; std::getline(list, dir, ':');) {
        if (dir.empty()) continue;
        if (fs::path(dir).filename() == package) candidates.emplace_back(dir);
        candidates.push_back(fs::path(dir) / subfolder / package);
      }
    };
    searchPath("ROS_PACKAGE_PATH", "");
    searchPath("AMENT_PREFIX_PATH", "share");
    std::error_code ec;
    const fs::path urdf_dir = fs::absolute(base_dir_.empty() ? "." : base_dir_, ec).lexically_normal();
    for (fs::path dir = urdf_dir; !ec && dir.has_relative_path(); dir = dir.parent_path())
      if (dir.filename() == package) candidates.push_back(dir);
    for (const fs::path& dir : candidates)
      if (fs::is_directory(dir, ec)) return (dir / inside).lexically_normal().string();
    return "package://" + rest;
  }

  void checkSubtreeMasses() const {
    std::vector<double> subtree(bodies_.size(), 0.0);
    for (int i = static_cast<int>(bodies_.size()) - 1; i >= 0; --i) {
      subtree[i] += bodies_[i].inertia.mass;
      if (i > 0) subtree[bodies_[i].parent] += subtree[i];
    }
    for (std::size_t i = 1; i < bodies_.size(); ++i)
      if (subtree[i] <= 0.0)
        throw InputError(source_, "joint \"" + bodies_[i].joint_name + "\"",
                         "everything this joint moves is massless, so the inertia matrix is singular; "
                         "give link \"" + bodies_[i].name + "\" (or a link after it) an <inertial>, "
                         "or make the joint fixed");
    if (subtree[0] <= 0.0)
      throw InputError(source_, "", "the robot has no mass; give the base link an <inertial>");
  }

  void checkRange(double v, const NumberRange& range, const std::string& place) const {
    if (!range.contains(v)) throw InputError(source_, place, outOfRange(v, range));
  }

  // A finite rotation and a translation within limits::kCoordinate.
  void checkOrigin(const Eigen::Isometry3d& X, const std::string& place) const {
    checkFinite(X.matrix(), place);
    for (int i = 0; i < 3; ++i) checkRange(X.translation()(i), limits::kCoordinate, place + " xyz");
  }

  template <typename Derived>
  void checkFinite(const Eigen::MatrixBase<Derived>& m, const std::string& place) const {
    if (!m.allFinite()) throw InputError(source_, place, "contains a value that is not a finite number");
  }

  const urdf::ModelInterface& urdf_;
  std::string source_, base_dir_;
  UrdfLoadOptions options_;
  std::vector<Body> bodies_;
  std::vector<std::vector<PartialMass>> masses_;
  std::vector<Frame> frames_;
  std::vector<std::string> warnings_;
  std::vector<std::string> locked_;  // the locked joints met in the walk
};

}  // namespace

RobotModel loadUrdfString(const std::string& xml, const std::string& source,
                          const UrdfLoadOptions& options, const std::string& base_dir) {
  checkUrdfDocument(xml, source);
  std::vector<std::string> messages;
  const ParsedUrdf parsed(parseWithCapturedErrors(xml, messages));
  std::string complaints;
  for (const std::string& m : messages) complaints += (complaints.empty() ? "" : "; ") + m;
  if (!parsed.get())
    throw InputError(source, urdfdomPlace(messages), "not a valid URDF" + (complaints.empty() ? "" : ": " + complaints));
  if (!messages.empty())
    throw InputError(source, urdfdomPlace(messages),
                     "urdfdom cannot read it (" + complaints +
                         "); write every number as a finite decimal (e.g. 0.5) and give every element its content");
  return Builder(*parsed.get(), source, base_dir, options).build();
}

RobotModel loadUrdfFile(const std::string& path, const UrdfLoadOptions& options) {
  const std::string xml = readInputFile(path, "URDF file");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return loadUrdfString(xml, path, options, dir.empty() ? "." : dir);
}

void validateWheels(const RobotModel& model, const std::vector<std::string>& wheel_names,
                    const std::string& file, const std::string& place) {
  for (std::size_t w = 0; w < wheel_names.size(); ++w) {
    const std::string where = place + "/" + std::to_string(w);
    const std::optional<int> j = model.findJoint(wheel_names[w]);
    std::vector<std::string> candidates;
    for (int k = 0; k < model.numJoints(); ++k)
      if (model.isWheelCandidate(k)) candidates.push_back(model.jointName(k));
    const std::string hint = candidates.empty()
                                 ? "the robot has no continuous joint on the base"
                                 : "wheel candidates: " + joinNames(candidates);
    if (!j)
      throw InputError(file, where, "no joint \"" + wheel_names[w] + "\" in robot \"" + model.name() +
                                        "\" (" + hint + ")");
    if (!model.isWheelCandidate(*j)) {
      const Body& b = model.jointBody(*j);
      const std::string why = b.joint_type != JointType::Continuous
                                  ? std::string("a ") + toString(b.joint_type) + " joint"
                                  : "not attached to the base (parent \"" + model.body(b.parent).name + "\")";
      throw InputError(file, where, "\"" + wheel_names[w] + "\" cannot be a reaction wheel: it is " + why +
                                        "; a wheel is a continuous joint whose parent is the base (" + hint + ")");
    }
    for (std::size_t k = 0; k < w; ++k)
      if (wheel_names[k] == wheel_names[w])
        throw InputError(file, where, "wheel \"" + wheel_names[w] + "\" is listed twice");
  }
}

}  // namespace rnsplan
