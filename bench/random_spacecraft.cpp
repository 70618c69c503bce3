// Random spacecraft-like URDFs (see random_spacecraft.hpp).
#include "bench/random_spacecraft.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace rnsplan::bench {

double Rng::uniform(double lo, double hi) {
  // 53 random bits -> [0, 1).
  const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

int Rng::integer(int lo, int hi) {
  return std::min(hi, lo + static_cast<int>(uniform(0.0, 1.0) * (hi - lo + 1)));
}

double Rng::normal() {
  const double u1 = 1.0 - uniform(0.0, 1.0);  // (0, 1]: log stays finite
  const double u2 = uniform(0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

namespace {

// Parameter ranges of the draw (engineering estimates of a small servicer, no specific robot).
constexpr double kBaseSideMin = 1.0, kBaseSideMax = 2.0;       // m
constexpr double kBaseMassMin = 300.0, kBaseMassMax = 1500.0;  // kg
constexpr double kLinkLengthMin = 0.25, kLinkLengthMax = 0.7;  // m, joint to joint
constexpr double kLinkRadiusMin = 0.035, kLinkRadiusMax = 0.06;  // m
constexpr double kLinearDensityMin = 10.0, kLinearDensityMax = 30.0;  // kg/m
constexpr double kLimitMin = 1.6, kLimitMax = 2.8;            // rad, symmetric limits
constexpr double kJointTwistMax = 0.25;                        // rad, rpy of the joint origins
// Gap between a link's collision shape and the joints at its ends, m (parent-child pairs are
// not checked; the gap keeps a grandchild's shape clear of the joint it turns about).
constexpr double kJointGap = 0.02;

struct LinkDraw {
  double length, radius, mass;
  bool box;
  char axis;           // 'x', 'y' or 'z' of the joint frame
  double limit;        // |lower| = upper
  std::array<double, 3> rpy;  // joint origin orientation in the parent frame
};

const char* axisText(char axis) {
  return axis == 'x' ? "1 0 0" : axis == 'y' ? "0 1 0" : "0 0 1";
}

LinkDraw drawLink(Rng& rng, char previous_axis, bool first) {
  LinkDraw d;
  d.length = rng.uniform(kLinkLengthMin, kLinkLengthMax);
  d.radius = rng.uniform(kLinkRadiusMin, kLinkRadiusMax);
  d.mass = d.length * rng.uniform(kLinearDensityMin, kLinearDensityMax);
  d.box = rng.uniform(0.0, 1.0) < 0.3;
  // The first joint turns about its mount's z; later axes differ from the previous one, so no
  // two neighbouring joints are parallel.
  static constexpr char kAxes[] = {'x', 'y', 'z'};
  d.axis = first ? 'z' : previous_axis;
  while (d.axis == previous_axis) d.axis = kAxes[rng.integer(0, 2)];
  d.limit = rng.uniform(kLimitMin, kLimitMax);
  d.rpy = {first ? 0.0 : rng.uniform(-kJointTwistMax, kJointTwistMax),
           first ? 0.0 : rng.uniform(-kJointTwistMax, kJointTwistMax),
           first ? 0.0 : rng.uniform(-kJointTwistMax, kJointTwistMax)};
  return d;
}

// One revolute joint + its link along the link's local +x: a solid cylinder (or square bar) of
// the drawn mass, with a cylinder and a sphere at the tip (or a box) as collision geometry.
void writeModule(std::ostream& os, const std::string& prefix, int index, const std::string& parent,
                 const std::array<double, 3>& xyz, const LinkDraw& d) {
  const std::string link = prefix + "_l" + std::to_string(index);
  const double m = d.mass, r = d.radius, L = d.length;
  const double ixx = d.box ? m * (8.0 * r * r) / 12.0 : m * r * r / 2.0;
  const double iyy = d.box ? m * (4.0 * r * r + L * L) / 12.0 : m * (3.0 * r * r + L * L) / 12.0;
  os << "  <joint name=\"" << prefix << "_j" << index << "\" type=\"revolute\">\n"
     << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << link << "\"/>\n"
     << "    <origin xyz=\"" << xyz[0] << " " << xyz[1] << " " << xyz[2] << "\" rpy=\"" << d.rpy[0] << " "
     << d.rpy[1] << " " << d.rpy[2] << "\"/>\n"
     << "    <axis xyz=\"" << axisText(d.axis) << "\"/>\n"
     << "    <limit lower=\"" << -d.limit << "\" upper=\"" << d.limit << "\" effort=\"50\" velocity=\"0.3\"/>\n"
     << "  </joint>\n"
     << "  <link name=\"" << link << "\">\n"
     << "    <inertial>\n      <origin xyz=\"" << L / 2 << " 0 0\" rpy=\"0 0 0\"/>\n"
     << "      <mass value=\"" << m << "\"/>\n"
     << "      <inertia ixx=\"" << ixx << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << iyy << "\" iyz=\"0\" izz=\"" << iyy
     << "\"/>\n    </inertial>\n";
  const double body = L - 2.0 * kJointGap;
  if (d.box) {
    os << "    <collision>\n      <origin xyz=\"" << L / 2 << " 0 0\" rpy=\"0 0 0\"/>\n"
       << "      <geometry><box size=\"" << body << " " << 2 * r << " " << 2 * r << "\"/></geometry>\n"
       << "    </collision>\n";
  } else {
    os << "    <collision>\n      <origin xyz=\"" << L / 2 << " 0 0\" rpy=\"0 1.5707963268 0\"/>\n"
       << "      <geometry><cylinder radius=\"" << r << "\" length=\"" << body << "\"/></geometry>\n"
       << "    </collision>\n"
       << "    <collision>\n      <origin xyz=\"" << L - kJointGap << " 0 0\" rpy=\"0 0 0\"/>\n"
       << "      <geometry><sphere radius=\"" << r << "\"/></geometry>\n"
       << "    </collision>\n";
  }
  os << "  </link>\n";
}

}  // namespace

std::string randomSpacecraftUrdf(const std::string& name, std::uint64_t seed, int dof, int attempt) {
  std::seed_seq seeds{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(dof), static_cast<std::uint32_t>(attempt)};
  Rng rng(seeds);
  const double a = rng.uniform(kBaseSideMin, kBaseSideMax), b = rng.uniform(kBaseSideMin, kBaseSideMax),
               c = rng.uniform(kBaseSideMin, kBaseSideMax);
  const double M = rng.uniform(kBaseMassMin, kBaseMassMax);
  const int boom_joints = rng.integer(0, std::min(2, dof - 6));
  const int arm_joints = dof - boom_joints;

  std::ostringstream os;
  os.precision(8);
  os << "<?xml version=\"1.0\"?>\n<!--\n" << name
     << ": a random spacecraft-like robot for the rnsplan reach benchmark, written by\n"
     << "rnsplan_make_missions --random-robot " << seed << ":" << dof << " (bench/random_spacecraft.cpp"
     << (attempt ? ", draw " + std::to_string(attempt) : std::string()) << ").\n"
     << "Base: uniform box " << a << " x " << b << " x " << c << " m, " << M << " kg, origin at its CoM.\n"
     << "Arm: " << arm_joints << " revolute joints arm_j1.. from the centre region of the base +x face, each\n"
     << "link along its local +x; boom: " << boom_joints << " revolute joint(s) boom_j1.. on the -y face.\n"
     << "Links " << kLinkLengthMin << "-" << kLinkLengthMax << " m, " << kLinearDensityMin << "-"
     << kLinearDensityMax << " kg/m, solid cylinders or square bars; joint axes x/y/z of the joint\n"
     << "frame, no two neighbours parallel; limits +-" << kLimitMin << ".." << kLimitMax
     << " rad. Tool frame arm_ee at the arm's tip.\n-->\n"
     << "<robot name=\"" << name << "\">\n"
     << "  <link name=\"base\">\n    <inertial>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
     << "      <mass value=\"" << M << "\"/>\n"
     << "      <inertia ixx=\"" << M * (b * b + c * c) / 12 << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << M * (a * a + c * c) / 12
     << "\" iyz=\"0\" izz=\"" << M * (a * a + b * b) / 12 << "\"/>\n    </inertial>\n"
     << "    <collision>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
     << "      <geometry><box size=\"" << a << " " << b << " " << c << "\"/></geometry>\n    </collision>\n"
     << "  </link>\n";

  std::string parent = "base";
  std::array<double, 3> xyz = {a / 2, rng.uniform(-0.3, 0.3) * b, rng.uniform(-0.3, 0.3) * c};
  char axis = 'z';
  double last_length = 0.0;
  for (int i = 1; i <= arm_joints; ++i) {
    const LinkDraw d = drawLink(rng, axis, i == 1);
    writeModule(os, "arm", i, parent, xyz, d);
    parent = "arm_l" + std::to_string(i);
    xyz = {d.length, 0.0, 0.0};
    axis = d.axis;
    last_length = d.length;
  }
  os << "  <joint name=\"arm_ee_joint\" type=\"fixed\">\n    <parent link=\"" << parent
     << "\"/>\n    <child link=\"arm_ee\"/>\n    <origin xyz=\"" << last_length << " 0 0\" rpy=\"0 0 0\"/>\n"
     << "  </joint>\n  <link name=\"arm_ee\"/>\n";

  parent = "base";
  xyz = {rng.uniform(-0.3, 0.3) * a, -b / 2, rng.uniform(-0.3, 0.3) * c};
  axis = 'z';
  for (int i = 1; i <= boom_joints; ++i) {
    LinkDraw d = drawLink(rng, axis, i == 1);
    if (i == 1) d.rpy = {0.0, 0.0, -M_PI / 2};  // the boom points along the base's -y
    writeModule(os, "boom", i, parent, xyz, d);
    parent = "boom_l" + std::to_string(i);
    xyz = {d.length, 0.0, 0.0};
    axis = d.axis;
  }
  os << "</robot>\n";
  return os.str();
}

}  // namespace rnsplan::bench
