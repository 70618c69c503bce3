// Random valid URDF trees for the model and dynamics tests, and the shipped-robot loader.
#include "random_robot.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <random>
#include <sstream>

#include "model/urdf_loader.hpp"

namespace rnsplan::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

class Generator {
 public:
  explicit Generator(std::uint32_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int index(int size) { return std::uniform_int_distribution<int>(0, size - 1)(rng_); }
  std::mt19937& rng() { return rng_; }

  Eigen::Vector3d unitVector() {
    std::normal_distribution<double> normal;
    Eigen::Vector3d v;
    do v << normal(rng_), normal(rng_), normal(rng_);
    while (v.norm() < 1e-3);
    return v.normalized();
  }

  Eigen::Matrix3d rotation() {  // uniform on SO(3): normalized Gaussian quaternion
    std::normal_distribution<double> normal;
    Eigen::Quaterniond q(normal(rng_), normal(rng_), normal(rng_), normal(rng_));
    return q.normalized().toRotationMatrix();
  }

  std::string origin(double max_offset) {
    std::ostringstream os;
    os << std::setprecision(17) << "<origin xyz=\"" << uniform(-max_offset, max_offset) << " "
       << uniform(-max_offset, max_offset) << " " << uniform(-max_offset, max_offset) << "\" rpy=\""
       << uniform(-kPi, kPi) << " " << uniform(-kPi / 2, kPi / 2) << " " << uniform(-kPi, kPi)
       << "\"/>";
    return os.str();
  }

  // A physically valid <inertial>: principal moments from positive second moments (so the
  // triangle inequality holds with margin), rotated by a random rotation.
  std::string inertial(double mass) {
    const double a = mass * std::pow(uniform(0.05, 0.4), 2);
    const double b = mass * std::pow(uniform(0.05, 0.4), 2);
    const double c = mass * std::pow(uniform(0.05, 0.4), 2);
    const Eigen::Matrix3d R = rotation();
    const Eigen::Matrix3d I = R * Eigen::Vector3d(b + c, a + c, a + b).asDiagonal() * R.transpose();
    std::ostringstream os;
    os << std::setprecision(17) << "<inertial>" << origin(0.3) << "<mass value=\"" << mass
       << "\"/><inertia ixx=\"" << I(0, 0) << "\" ixy=\"" << I(0, 1) << "\" ixz=\"" << I(0, 2)
       << "\" iyy=\"" << I(1, 1) << "\" iyz=\"" << I(1, 2) << "\" izz=\"" << I(2, 2) << "\"/></inertial>";
    return os.str();
  }

 private:
  std::mt19937 rng_;
};

std::vector<int> shuffledNumbers(int count, std::mt19937& rng) {
  std::vector<int> v(count);
  std::iota(v.begin(), v.end(), 1);
  std::shuffle(v.begin(), v.end(), rng);
  return v;
}

}  // namespace

RandomRobot randomRobot(std::uint32_t seed, const RandomRobotSpec& spec) {
  Generator g(seed);
  RandomRobot robot;
  std::vector<std::string> elements;

  robot.links.push_back(RandomLink{"base", "", "", "", true});
  elements.push_back("<link name=\"base\">" + g.inertial(g.uniform(20.0, 100.0)) + "</link>");

  // Kinds of the links to create, in random order: 0 moving, 1 massive fixed, 2 massless frame.
  std::vector<int> kinds;
  kinds.insert(kinds.end(), spec.moving_joints, 0);
  kinds.insert(kinds.end(), spec.massive_fixed_links, 1);
  kinds.insert(kinds.end(), spec.massless_frames, 2);
  std::shuffle(kinds.begin(), kinds.end(), g.rng());
  const std::vector<int> moving_numbers = shuffledNumbers(spec.moving_joints, g.rng());
  const std::vector<int> fixed_numbers = shuffledNumbers(spec.massive_fixed_links, g.rng());
  const std::vector<int> frame_numbers = shuffledNumbers(spec.massless_frames, g.rng());
  int moving = 0, fixed = 0, frame = 0;

  for (const int kind : kinds) {
    // Mostly extend the newest link (long chains), sometimes branch from any earlier link.
    const int count = static_cast<int>(robot.links.size());
    const int parent = g.uniform(0.0, 1.0) < 0.6 ? count - 1 : g.index(count);
    RandomLink link;
    link.parent_link = robot.links[parent].name;
    std::string limit;
    if (kind == 0) {
      const std::string k = std::to_string(moving_numbers[moving++]);
      link.name = "l" + k;
      link.joint_name = "j" + k;
      link.has_mass = true;
      const double u = g.uniform(0.0, 1.0);
      std::ostringstream os;
      os << std::setprecision(17);
      if (u < spec.prismatic_fraction) {
        link.joint_type = "prismatic";
        os << "<limit lower=\"" << g.uniform(-0.3, -0.05) << "\" upper=\"" << g.uniform(0.05, 0.3)
           << "\" effort=\"" << g.uniform(1.0, 100.0) << "\" velocity=\"" << g.uniform(0.1, 1.0) << "\"/>";
      } else if (u < spec.prismatic_fraction + spec.continuous_fraction) {
        link.joint_type = "continuous";
        if (g.uniform(0.0, 1.0) < 0.5)
          os << "<limit effort=\"" << g.uniform(0.01, 1.0) << "\" velocity=\"" << g.uniform(10.0, 700.0) << "\"/>";
      } else {
        link.joint_type = "revolute";
        os << "<limit lower=\"" << g.uniform(-3.0, -0.5) << "\" upper=\"" << g.uniform(0.5, 3.0)
           << "\" effort=\"" << g.uniform(1.0, 100.0) << "\" velocity=\"" << g.uniform(0.1, 1.0) << "\"/>";
      }
      const Eigen::Vector3d axis = g.unitVector();
      os << "<axis xyz=\"" << axis.x() << " " << axis.y() << " " << axis.z() << "\"/>";
      limit = os.str();
    } else if (kind == 1) {
      const std::string k = std::to_string(fixed_numbers[fixed++]);
      link.name = "f" + k;
      link.joint_name = "k" + k;
      link.joint_type = "fixed";
      link.has_mass = true;
    } else {
      const std::string k = std::to_string(frame_numbers[frame++]);
      link.name = "e" + k;
      link.joint_name = "m" + k;
      link.joint_type = "fixed";
      link.has_mass = false;
    }
    elements.push_back("<link name=\"" + link.name + "\">" +
                       (link.has_mass ? g.inertial(g.uniform(0.5, 10.0)) : std::string()) + "</link>");
    elements.push_back("<joint name=\"" + link.joint_name + "\" type=\"" + link.joint_type +
                       "\"><parent link=\"" + link.parent_link + "\"/><child link=\"" + link.name +
                       "\"/>" + g.origin(0.4) + limit + "</joint>");
    robot.links.push_back(link);
  }

  std::shuffle(elements.begin(), elements.end(), g.rng());
  robot.urdf = "<?xml version=\"1.0\"?>\n<robot name=\"random" + std::to_string(seed) + "\">\n";
  for (const std::string& e : elements) robot.urdf += "  " + e + "\n";
  robot.urdf += "</robot>\n";
  return robot;
}

std::string symmetricRotorsUrdf() {
  std::string xml =
      "<robot name=\"rotors\"><link name=\"base\"><inertial><mass value=\"100\"/><inertia ixx=\"20\" ixy=\"1\" "
      "ixz=\"0.5\" iyy=\"25\" iyz=\"-0.3\" izz=\"30\"/></inertial><collision><geometry><box size=\"1 1 1\"/>"
      "</geometry></collision></link>";
  const char* rpy[] = {"0 0 0", "1.5707963 0 0", "0 1.5707963 0", "0.6 0.3 0", "-0.4 1.1 0.2"};
  for (int k = 0; k < 5; ++k) {
    const std::string i = std::to_string(k);
    xml += "<link name=\"r" + i + "\"><inertial><mass value=\"2\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"0.01\" iyz=\"0\" izz=\"0.02\"/></inertial></link><joint name=\"w" + i +
           "\" type=\"continuous\"><parent link=\"base\"/><child link=\"r" + i + "\"/><origin xyz=\"0." + i +
           " -0.2 0.3\" rpy=\"" + rpy[k] + "\"/><axis xyz=\"0 0 1\"/><limit effort=\"1\" velocity=\"10\"/></joint>";
  }
  return xml + "</robot>";
}

std::string shippedRobotPath(const std::string& name) {
  return std::string(RNSPLAN_SOURCE_DIR) + "/robots/" + name + "/" + name + ".urdf";
}

RobotModel loadShippedRobot(const std::string& name) { return loadUrdfFile(shippedRobotPath(name)); }

}  // namespace rnsplan::test
