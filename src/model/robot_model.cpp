// RobotModel lookups and the small helpers every layer uses in messages.
#include "model/robot_model.hpp"

namespace rnsplan {

const char* toString(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "?";
}

RobotModel::RobotModel(std::string name, std::string source, std::vector<Body> bodies,
                       std::vector<Frame> frames, std::vector<std::string> warnings)
    : name_(std::move(name)),
      source_(std::move(source)),
      bodies_(std::move(bodies)),
      frames_(std::move(frames)),
      warnings_(std::move(warnings)) {
  for (std::size_t i = 1; i < bodies_.size(); ++i) joint_names_.push_back(bodies_[i].joint_name);
  for (const Body& b : bodies_) total_mass_ += b.inertia.mass;
}

std::vector<std::string> RobotModel::frameNames() const {
  std::vector<std::string> names;
  for (const Frame& f : frames_) names.push_back(f.name);
  return names;
}

std::optional<int> RobotModel::findJoint(const std::string& name) const {
  for (int j = 0; j < numJoints(); ++j)
    if (joint_names_[j] == name) return j;
  return std::nullopt;
}

std::optional<int> RobotModel::findFrame(const std::string& name) const {
  for (std::size_t f = 0; f < frames_.size(); ++f)
    if (frames_[f].name == name) return static_cast<int>(f);
  return std::nullopt;
}

bool RobotModel::isWheelCandidate(int joint) const {
  const Body& b = jointBody(joint);
  return b.joint_type == JointType::Continuous && b.parent == 0;
}

double rotorInertia(const RobotModel& model, int joint) {
  const Body& b = model.jointBody(joint);
  if (b.joint_type == JointType::Prismatic) return b.inertia.mass;
  const Eigen::Vector3d& a = b.axis;
  const Eigen::Vector3d c_perp = b.inertia.com - a * a.dot(b.inertia.com);
  return a.dot(b.inertia.inertia_com * a) + b.inertia.mass * c_perp.squaredNorm();
}

std::string joinNames(const std::vector<std::string>& names, std::size_t max_shown) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < max_shown; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > max_shown) s += ", ... (" + std::to_string(names.size()) + " in all)";
  return s;
}

}  // namespace rnsplan
