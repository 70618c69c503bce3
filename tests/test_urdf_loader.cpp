// URDF loader: joint order, fixed-joint merging, massless frames, limits, mesh paths, wheel
// candidates, and the InputError every invalid robot description must give (file + element).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "model/errors.hpp"
#include "dynamics/rns.hpp"
#include "model/urdf_loader.hpp"
#include "random_robot.hpp"

namespace rnsplan {
namespace {

// ---- small URDF writers --------------------------------------------------------------------

std::string inertial(double mass, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
                     const std::string& diag = "1 1 1") {
  std::istringstream d(diag);
  double ixx, iyy, izz;
  d >> ixx >> iyy >> izz;
  std::ostringstream os;
  os << "<inertial><origin xyz=\"" << xyz << "\" rpy=\"" << rpy << "\"/><mass value=\"" << mass
     << "\"/><inertia ixx=\"" << ixx << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << iyy << "\" iyz=\"0\" izz=\""
     << izz << "\"/></inertial>";
  return os.str();
}

std::string link(const std::string& name, const std::string& body = inertial(1.0)) {
  return "<link name=\"" + name + "\">" + body + "</link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
                  const std::string& extra = "<axis xyz=\"0 0 1\"/>") {
  std::string limit;
  if (type == "revolute" || type == "prismatic")
    limit = "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/>";
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
         child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/>" + extra + limit + "</joint>";
}

std::string robot(const std::string& body) { return "<robot name=\"t\">" + body + "</robot>"; }

// The InputError message of fn(), or "" when it does not throw InputError.
std::string inputError(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string loadError(const std::string& xml, const UrdfLoadOptions& options = {}) {
  return inputError([&] { loadUrdfString(xml, "t.urdf", options); });
}

Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

int bodyOfLink(const RobotModel& m, const std::string& link_name) {
  const std::optional<int> f = m.findFrame(link_name);
  EXPECT_TRUE(f.has_value()) << link_name;
  return f ? m.frames()[*f].body : -1;
}

// ---- joint order -----------------------------------------------------------------------------

TEST(UrdfLoader, JointOrderIsDepthFirstWithNaturalSiblingOrder) {
  // Written in scrambled order; siblings j10, j2, j1 on the base and j2_10, j2_9 on a2.
  const std::string xml = robot(link("base") + link("a10") + link("a2") + link("a1") + link("b10") + link("b9") +
                                joint("j10", "revolute", "base", "a10") + joint("j2_10", "revolute", "a2", "b10") +
                                joint("j2", "revolute", "base", "a2") + joint("j2_9", "revolute", "a2", "b9") +
                                joint("j1", "revolute", "base", "a1"));
  const RobotModel m = loadUrdfString(xml, "t.urdf");
  EXPECT_EQ(m.jointNames(), (std::vector<std::string>{"j1", "j2", "j2_9", "j2_10", "j10"}));
  EXPECT_EQ(m.body(0).name, "base");
  EXPECT_EQ(m.jointBody(2).name, "b9");
  EXPECT_EQ(m.jointBody(2).parent, 2);  // a2 is body 2 (joint j2 = index 1)
  EXPECT_EQ(m.body(0).children, (std::vector<int>{1, 2, 5}));
}

// Natural order of the generator's names: a letter prefix, then a number ("j2" < "j10").
bool generatedNameLess(const std::string& a, const std::string& b) {
  const std::size_t ia = a.find_first_of("0123456789"), ib = b.find_first_of("0123456789");
  const std::string pa = a.substr(0, ia), pb = b.substr(0, ib);
  if (pa != pb) return pa < pb;
  return std::stoi(a.substr(ia)) < std::stoi(b.substr(ib));
}

// The documented order, computed from the generator's own tree: depth-first over the URDF
// links, each link's child joints in natural order, recording the moving joints as met.
void expectedOrder(const test::RandomRobot& r, const std::string& link_name, std::vector<std::string>& out) {
  std::vector<const test::RandomLink*> children;
  for (const test::RandomLink& l : r.links)
    if (l.parent_link == link_name) children.push_back(&l);
  std::sort(children.begin(), children.end(), [](const test::RandomLink* a, const test::RandomLink* b) {
    return generatedNameLess(a->joint_name, b->joint_name);
  });
  for (const test::RandomLink* c : children) {
    if (c->joint_type != "fixed") out.push_back(c->joint_name);
    expectedOrder(r, c->name, out);
  }
}

TEST(UrdfLoader, RandomTreesFollowTheDocumentedOrderAndBodyStructure) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    test::RandomRobotSpec spec;
    spec.moving_joints = 12;  // >= 10 so that "j2" vs "j10" sorting matters
    spec.massive_fixed_links = 3;
    spec.massless_frames = 3;
    const test::RandomRobot r = test::randomRobot(seed, spec);
    const RobotModel m = loadUrdfString(r.urdf, "random.urdf");
    std::vector<std::string> expected;
    expectedOrder(r, "base", expected);
    EXPECT_EQ(m.jointNames(), expected);
    ASSERT_EQ(m.numJoints(), spec.moving_joints);
    EXPECT_TRUE(m.warnings().empty());
    // Every link is a frame; a link hangs on its parent link's body iff its joint is fixed.
    EXPECT_EQ(m.frames().size(), r.links.size());
    for (std::size_t k = 1; k < r.links.size(); ++k) {
      const test::RandomLink& l = r.links[k];
      const int b = bodyOfLink(m, l.name), pb = bodyOfLink(m, l.parent_link);
      if (l.joint_type == "fixed") {
        EXPECT_EQ(b, pb) << l.name;
      } else {
        EXPECT_EQ(m.body(b).name, l.name);
        EXPECT_EQ(m.body(b).joint_name, l.joint_name);
        EXPECT_EQ(m.body(b).parent, pb) << l.name;
        EXPECT_EQ(toString(m.body(b).joint_type), l.joint_type);
        EXPECT_NEAR(m.body(b).axis.norm(), 1.0, 1e-15);
      }
    }
    // Parents precede children, and each body's subtree is the contiguous block after it
    // (pre-order), which the backward sweeps of the dynamics rely on.
    std::vector<int> subtree(m.numBodies(), 1);
    for (int i = m.numBodies() - 1; i > 0; --i) {
      EXPECT_LT(m.body(i).parent, i);
      subtree[m.body(i).parent] += subtree[i];
    }
    for (int i = 1; i < m.numBodies(); ++i) {
      int last_descendant = i;
      for (int k = i + 1; k < m.numBodies(); ++k) {
        int a = k;
        while (a > i) a = m.body(a).parent;
        if (a == i) last_descendant = k;
      }
      EXPECT_EQ(last_descendant, i + subtree[i] - 1) << "body " << i;
    }
  }
}

// ---- fixed-joint merging and massless frames -------------------------------------------------

TEST(UrdfLoader, FixedJointMergeCombinesMassPropertiesByHand) {
  // base: 2 kg at O, inertia diag(1, 2, 3). Fixed child "f" at (1, 0, 0) yawed +90 deg; its
  // 1 kg CoM at (0, 0.5, 0) in f, i.e. (1, 0, 0) + Rz(90)(0, 0.5, 0) = (0.5, 0, 0) in base;
  // its inertia diag(0.1, 0.2, 0.3) in f axes is diag(0.2, 0.1, 0.3) in base axes (Rz(90)
  // swaps x and y). Combined: m = 3, CoM = (2*0 + 1*0.5)/3 = (1/6, 0, 0). Parallel axis along
  // x adds m d^2 to yy and zz: base d = 1/6 -> 2/36, child d = 1/3 -> 1/9, total 1/6.
  // Inertia about the CoM: diag(1.2, 2.1 + 1/6, 3.3 + 1/6).
  const std::string xml = robot(
      link("base", inertial(2.0, "0 0 0", "0 0 0", "1 2 3")) +
      "<link name=\"f\">" + inertial(1.0, "0 0.5 0", "0 0 0", "0.1 0.2 0.3") +
      "<collision><origin xyz=\"0 0.5 0\" rpy=\"0 0 0\"/><geometry><box size=\"0.1 0.2 0.3\"/></geometry></collision></link>" +
      link("l1") + joint("fj", "fixed", "base", "f", "1 0 0", "0 0 1.5707963267948966", "") +
      joint("j1", "revolute", "f", "l1", "0.2 0 0", "0 0 0", "<axis xyz=\"1 0 0\"/>"));
  const RobotModel m = loadUrdfString(xml, "t.urdf");
  ASSERT_EQ(m.numBodies(), 2);
  const MassProperties& b = m.body(0).inertia;
  EXPECT_DOUBLE_EQ(b.mass, 3.0);
  EXPECT_LT((b.com - Eigen::Vector3d(1.0 / 6.0, 0, 0)).norm(), 1e-15);
  const Eigen::Matrix3d expected = Eigen::Vector3d(1.2, 2.1 + 1.0 / 6.0, 3.3 + 1.0 / 6.0).asDiagonal();
  // Rz(pi/2) from a decimal rpy is exact to ~1e-16, times inertias of order 1.
  EXPECT_LT((b.inertia_com - expected).norm(), 1e-14) << b.inertia_com;
  EXPECT_DOUBLE_EQ(m.totalMass(), 4.0);

  // The merged link is a frame on the base body; its collision box moved with it.
  const Frame& f = m.frames()[*m.findFrame("f")];
  EXPECT_EQ(f.body, 0);
  EXPECT_LT((f.X_BF.translation() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((f.X_BF.linear() - rotZ(EIGEN_PI / 2)).norm(), 1e-15);
  ASSERT_EQ(m.body(0).shapes.size(), 1u);
  EXPECT_EQ(m.body(0).shapes[0].link, "f");
  EXPECT_LT((m.body(0).shapes[0].X_BG.translation() - Eigen::Vector3d(0.5, 0, 0)).norm(), 1e-15);

  // The moving joint after it: joint frame = X_BF * origin = (1, 0.2, 0) yawed 90 deg; the
  // axis stays in the joint frame.
  const Body& l1 = m.body(1);
  EXPECT_EQ(l1.parent, 0);
  EXPECT_LT((l1.X_PJ.translation() - Eigen::Vector3d(1, 0.2, 0)).norm(), 1e-15);
  EXPECT_LT((l1.X_PJ.linear() - rotZ(EIGEN_PI / 2)).norm(), 1e-15);
  EXPECT_EQ(l1.axis, Eigen::Vector3d::UnitX());
}

TEST(UrdfLoader, RotatedInertialOriginRotatesTheTensor) {
  // A single 1 kg base with inertia diag(1, 2, 3) in an inertial frame rolled +90 deg about
  // x: in base axes y and z swap, diag(1, 3, 2); CoM at the inertial origin (0.1, 0.2, 0.3).
  const RobotModel m = loadUrdfString(
      robot(link("base", inertial(1.0, "0.1 0.2 0.3", "1.5707963267948966 0 0", "1 2 3"))), "t.urdf");
  EXPECT_LT((m.body(0).inertia.com - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
  EXPECT_LT((m.body(0).inertia.inertia_com - Eigen::Matrix3d(Eigen::Vector3d(1, 3, 2).asDiagonal())).norm(), 1e-14);
}

TEST(UrdfLoader, MasslessFrameLinks) {
  // "tool" (no inertial) on a fixed joint: a frame, no body, no mass. "wrist" (no inertial) on a
  // moving joint is fine because its fixed child "hand" has mass: the body's mass is the hand's.
  const std::string xml = robot(link("base", inertial(5.0)) + "<link name=\"tool\"/>" + "<link name=\"wrist\"/>" +
                                link("hand", inertial(2.0, "0 0 0.5")) +
                                joint("tool_joint", "fixed", "base", "tool", "0 0 1", "0 0 0", "") +
                                joint("j1", "revolute", "base", "wrist", "1 0 0") +
                                joint("hand_joint", "fixed", "wrist", "hand", "0.3 0 0", "0 0 0", ""));
  const RobotModel m = loadUrdfString(xml, "t.urdf");
  ASSERT_EQ(m.numBodies(), 2);
  // Depth-first over links, child joints by name: "j1" (wrist, then its child hand) before "tool_joint".
  EXPECT_EQ(m.frameNames(), (std::vector<std::string>{"base", "wrist", "hand", "tool"}));
  EXPECT_EQ(m.frames()[*m.findFrame("tool")].body, 0);
  EXPECT_EQ(m.body(0).inertia.mass, 5.0);
  EXPECT_EQ(m.body(0).inertia.com, Eigen::Vector3d::Zero());
  EXPECT_EQ(m.body(1).inertia.mass, 2.0);
  EXPECT_LT((m.body(1).inertia.com - Eigen::Vector3d(0.3, 0, 0.5)).norm(), 1e-15);
  EXPECT_LT((m.body(1).inertia.inertia_com - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_EQ(m.totalMass(), 7.0);
  EXPECT_TRUE(m.warnings().empty());
}

// ---- limits ----------------------------------------------------------------------------------

TEST(UrdfLoader, LimitsAndContinuousJointsUnbounded) {
  const std::string xml = robot(
      link("base") + link("a") + link("b") + link("c") + link("d") +
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 0 2\"/>"
      "<limit lower=\"-1.5\" upper=\"0.5\" effort=\"30\" velocity=\"0.7\"/></joint>"
      "<joint name=\"j2\" type=\"prismatic\"><parent link=\"base\"/><child link=\"b\"/><axis xyz=\"1 0 0\"/>"
      "<limit lower=\"-0.2\" upper=\"0.3\" effort=\"100\" velocity=\"0.1\"/></joint>"
      "<joint name=\"j3\" type=\"continuous\"><parent link=\"base\"/><child link=\"c\"/><axis xyz=\"0 1 0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"0.1\" velocity=\"700\"/></joint>"
      "<joint name=\"j4\" type=\"continuous\"><parent link=\"base\"/><child link=\"d\"/><axis xyz=\"0 1 0\"/></joint>");
  const RobotModel m = loadUrdfString(xml, "t.urdf");
  const double inf = std::numeric_limits<double>::infinity();
  const Body& j1 = m.jointBody(0);
  EXPECT_EQ(j1.joint_type, JointType::Revolute);
  EXPECT_EQ(j1.lower, -1.5);
  EXPECT_EQ(j1.upper, 0.5);
  EXPECT_EQ(j1.effort_limit, 30.0);
  EXPECT_EQ(j1.velocity_limit, 0.7);
  EXPECT_EQ(j1.axis, Eigen::Vector3d::UnitZ());  // "0 0 2" normalized
  const Body& j2 = m.jointBody(1);
  EXPECT_EQ(j2.joint_type, JointType::Prismatic);
  EXPECT_EQ(j2.lower, -0.2);
  EXPECT_EQ(j2.upper, 0.3);
  const Body& j3 = m.jointBody(2);  // a continuous joint ignores lower/upper, keeps effort/velocity
  EXPECT_EQ(j3.joint_type, JointType::Continuous);
  EXPECT_EQ(j3.lower, -inf);
  EXPECT_EQ(j3.upper, inf);
  EXPECT_EQ(j3.effort_limit, 0.1);
  EXPECT_EQ(j3.velocity_limit, 700.0);
  const Body& j4 = m.jointBody(3);
  EXPECT_EQ(j4.lower, -inf);
  EXPECT_EQ(j4.upper, inf);
  EXPECT_EQ(j4.velocity_limit, 0.0);  // none given
  EXPECT_EQ(j4.effort_limit, 0.0);
}

TEST(UrdfLoader, InconsistentLimitsAreRefused) {
  const std::string lower_above_upper = robot(
      link("base") + link("a") +
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/></joint>");
  std::string e = loadError(lower_above_upper);
  EXPECT_NE(e.find("t.urdf: joint \"j1\" <limit>"), std::string::npos) << e;
  EXPECT_NE(e.find("lower"), std::string::npos) << e;
  const std::string negative_velocity = robot(
      link("base") + link("a") +
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"-1\"/></joint>");
  e = loadError(negative_velocity);
  EXPECT_NE(e.find("t.urdf: joint \"j1\" <limit>"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 0"), std::string::npos) << e;
  // urdfdom itself refuses a revolute joint without <limit>; the message still names the joint.
  e = loadError(robot(link("base") + link("a") +
                      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/></joint>"));
  EXPECT_NE(e.find("t.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("j1"), std::string::npos) << e;
  EXPECT_NE(e.find("limits"), std::string::npos) << e;
}

// ---- meshes ----------------------------------------------------------------------------------

std::string meshLink(const std::string& name, const std::string& uri) {
  return "<link name=\"" + name + "\">" + inertial(1.0) + "<collision><geometry><mesh filename=\"" + uri +
         "\" scale=\"2 3 4\"/></geometry></collision></link>";
}

TEST(UrdfLoader, MeshPathsResolveAgainstTheUrdfDirectory) {
  ::unsetenv("ROS_PACKAGE_PATH");
  ::unsetenv("AMENT_PREFIX_PATH");
  const std::string xml =
      robot(meshLink("base", "meshes/a.stl") + meshLink("a", "../shared/b.stl") + meshLink("b", "file:///abs/c.stl") +
            meshLink("c", "package://pkg/d.stl") + meshLink("d", "/abs/e.stl") +
            joint("j1", "revolute", "base", "a") + joint("j2", "revolute", "base", "b") +
            joint("j3", "revolute", "base", "c") + joint("j4", "revolute", "base", "d"));
  const RobotModel m = loadUrdfString(xml, "t.urdf", {}, "/data/robots/x");
  std::map<std::string, std::string> path;
  for (const Body& b : m.bodies()) {
    ASSERT_EQ(b.shapes.size(), 1u);
    EXPECT_EQ(b.shapes[0].kind, CollisionShape::Kind::Mesh);
    EXPECT_EQ(b.shapes[0].mesh_scale, Eigen::Vector3d(2, 3, 4));
    path[b.name] = b.shapes[0].mesh_path;
  }
  EXPECT_EQ(path["base"], "/data/robots/x/meshes/a.stl");
  EXPECT_EQ(path["a"], "/data/robots/shared/b.stl");
  EXPECT_EQ(path["b"], "/abs/c.stl");
  EXPECT_EQ(path["c"], "package://pkg/d.stl");  // no package "pkg" anywhere: kept as written
  EXPECT_EQ(path["d"], "/abs/e.stl");

  // From a file, relative paths resolve against the file's directory.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rnsplan_test_mesh";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "r.urdf").string();
  std::ofstream(file) << robot(meshLink("base", "meshes/a.stl"));
  const RobotModel from_file = loadUrdfFile(file);
  EXPECT_EQ(from_file.body(0).shapes[0].mesh_path, (dir / "meshes/a.stl").string());
  EXPECT_EQ(from_file.source(), file);
  std::filesystem::remove_all(dir);
}

TEST(UrdfLoader, PackageUrisResolveLikeRosTools) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "rnsplan_test_packages";
  fs::remove_all(root);
  // A URDF inside its own package; a second package on ROS_PACKAGE_PATH; a third installed ROS 2 style.
  for (const char* d : {"ws/src/my_robot/urdf", "ws/src/tools/meshes", "install/share/gripper"}) fs::create_directories(root / d);
  const std::string file = (root / "ws/src/my_robot/urdf/r.urdf").string();
  std::ofstream(file) << robot(meshLink("base", "package://my_robot/meshes/base.stl") +
                               meshLink("a", "package://tools/meshes/a.stl") + meshLink("b", "package://gripper/b.stl") +
                               meshLink("c", "package://nowhere/c.stl") + joint("j1", "revolute", "base", "a") +
                               joint("j2", "revolute", "base", "b") + joint("j3", "revolute", "base", "c"));
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (root / "ws/src").string()).c_str(), 1);
  ::setenv("AMENT_PREFIX_PATH", (root / "install").string().c_str(), 1);
  const RobotModel m = loadUrdfFile(file);
  ::unsetenv("ROS_PACKAGE_PATH");
  ::unsetenv("AMENT_PREFIX_PATH");
  std::map<std::string, std::string> path;
  for (const Body& b : m.bodies()) path[b.name] = b.shapes.at(0).mesh_path;
  EXPECT_EQ(path["base"], (root / "ws/src/my_robot/meshes/base.stl").string());
  EXPECT_EQ(path["a"], (root / "ws/src/tools/meshes/a.stl").string());
  EXPECT_EQ(path["b"], (root / "install/share/gripper/b.stl").string());
  EXPECT_EQ(path["c"], "package://nowhere/c.stl");
  // Without the environment only the URDF's own package resolves.
  const RobotModel bare = loadUrdfFile(file);
  EXPECT_EQ(bare.body(0).shapes.at(0).mesh_path, path["base"]);
  EXPECT_EQ(bare.body(1).shapes.at(0).mesh_path, "package://tools/meshes/a.stl");
  fs::remove_all(root);
}

// ---- reaction wheels ---------------------------------------------------------------------------

TEST(UrdfLoader, WheelCandidatesAndValidateWheels) {
  const std::string xml = robot(link("base") + link("w1r") + link("w2r") + link("a") + link("cr") +
                                joint("w1", "continuous", "base", "w1r") + joint("w2", "continuous", "base", "w2r") +
                                joint("r1", "revolute", "base", "a") + joint("c1", "continuous", "a", "cr"));
  const RobotModel m = loadUrdfString(xml, "t.urdf");
  EXPECT_TRUE(m.isWheelCandidate(*m.findJoint("w1")));
  EXPECT_TRUE(m.isWheelCandidate(*m.findJoint("w2")));
  EXPECT_FALSE(m.isWheelCandidate(*m.findJoint("r1")));  // not continuous
  EXPECT_FALSE(m.isWheelCandidate(*m.findJoint("c1")));  // not on the base

  EXPECT_NO_THROW(validateWheels(m, {"w1", "w2"}, "m.json", "/robot/reaction_wheels"));
  EXPECT_NO_THROW(validateWheels(m, {}, "m.json", "/robot/reaction_wheels"));
  const auto err = [&](const std::vector<std::string>& names) {
    return inputError([&] { validateWheels(m, names, "m.json", "/robot/reaction_wheels"); });
  };
  std::string e = err({"nope"});
  EXPECT_EQ(e.rfind("m.json: /robot/reaction_wheels/0: ", 0), 0u) << e;
  EXPECT_NE(e.find("no joint \"nope\""), std::string::npos) << e;
  EXPECT_NE(e.find("wheel candidates: w1, w2"), std::string::npos) << e;
  e = err({"w1", "r1"});
  EXPECT_EQ(e.rfind("m.json: /robot/reaction_wheels/1: ", 0), 0u) << e;
  EXPECT_NE(e.find("a revolute joint"), std::string::npos) << e;
  e = err({"c1"});
  EXPECT_NE(e.find("not attached to the base (parent \"a\")"), std::string::npos) << e;
  e = err({"w2", "w2"});
  EXPECT_EQ(e.rfind("m.json: /robot/reaction_wheels/1: ", 0), 0u) << e;
  EXPECT_NE(e.find("listed twice"), std::string::npos) << e;

  const RobotModel no_wheels = loadUrdfString(robot(link("base") + link("a") + joint("r1", "revolute", "base", "a")), "t.urdf");
  e = inputError([&] { validateWheels(no_wheels, {"r1"}, "m.json", "/w"); });
  EXPECT_NE(e.find("the robot has no continuous joint on the base"), std::string::npos) << e;
}

// ---- invalid robot descriptions -------------------------------------------------------------------

TEST(UrdfLoader, UnreadableFile) {
  std::string e = inputError([] { loadUrdfFile("/nonexistent/dir/robot.urdf"); });
  EXPECT_EQ(e.rfind("/nonexistent/dir/robot.urdf: ", 0), 0u) << e;
  EXPECT_NE(e.find("cannot read"), std::string::npos) << e;
  const std::string dir = std::filesystem::temp_directory_path().string();
  e = inputError([&] { loadUrdfFile(dir); });  // a directory is not a file
  EXPECT_EQ(e, dir + ": is a folder; expected a URDF file");
}

TEST(UrdfLoader, MalformedXmlNamesTheFileAndTheLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rnsplan_test_malformed";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "broken.urdf").string();
  // Line 3 holds a tag that is never closed.
  std::ofstream(file) << "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"l1\" <visual/></link>\n</robot>\n";
  std::string e = inputError([&] { loadUrdfFile(file); });
  EXPECT_EQ(e.rfind(file + ": line 3, column ", 0), 0u) << e;
  EXPECT_NE(e.find("not a valid URDF"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  // Well-formed XML that is not a valid URDF has no XML error to point at.
  std::ofstream(file) << "<robot name=\"r\"><link name=\"base\"/><link name=\"other\"/></robot>";
  e = inputError([&] { loadUrdfFile(file); });
  std::filesystem::remove_all(dir);
  EXPECT_EQ(e.rfind(file + ": not a valid URDF", 0), 0u) << e;
}

TEST(UrdfLoader, BadInertialsNameTheLink) {
  const auto withL1 = [](const std::string& l1_inertial) {
    return robot(link("base") + "<link name=\"l1\">" + l1_inertial + "</link>" + joint("j1", "revolute", "base", "l1"));
  };
  std::string e = loadError(withL1(inertial(-1.0)));
  EXPECT_EQ(e.rfind("t.urdf: link \"l1\" <inertial>: ", 0), 0u) << e;
  EXPECT_NE(e.find("negative mass"), std::string::npos) << e;

  e = loadError(withL1(inertial(1.0, "0 0 0", "0 0 0", "1 -1 1")));
  EXPECT_EQ(e.rfind("t.urdf: link \"l1\" <inertial>: ", 0), 0u) << e;
  EXPECT_NE(e.find("not positive definite"), std::string::npos) << e;
  e = loadError(withL1(inertial(1.0, "0 0 0", "0 0 0", "0 0 0")));  // mass without inertia
  EXPECT_NE(e.find("not positive definite"), std::string::npos) << e;
  // Off-diagonal terms can break definiteness with positive diagonals: [[1, 2], [2, 1]] has -1.
  e = loadError(withL1("<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"2\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"));
  EXPECT_NE(e.find("not positive definite"), std::string::npos) << e;
}

TEST(UrdfLoader, TriangleInequalityWarnsOrRefusesUnderStrict) {
  // Principal moments 1 + 1 < 3: impossible for a real body, but published models have such.
  const std::string xml =
      robot(link("base") + link("l1", inertial(1.0, "0 0 0", "0 0 0", "1 1 3")) + joint("j1", "revolute", "base", "l1"));
  const RobotModel m = loadUrdfString(xml, "t.urdf");
  ASSERT_EQ(m.warnings().size(), 1u);
  EXPECT_EQ(m.warnings()[0].rfind("t.urdf: link \"l1\" <inertial>: ", 0), 0u) << m.warnings()[0];
  EXPECT_NE(m.warnings()[0].find("triangle inequality"), std::string::npos);
  EXPECT_EQ(m.body(1).inertia.inertia_com(2, 2), 3.0);  // loaded as given

  UrdfLoadOptions strict;
  strict.strict = true;
  const std::string e = loadError(xml, strict);
  EXPECT_EQ(e.rfind("t.urdf: link \"l1\" <inertial>: ", 0), 0u) << e;
  EXPECT_NE(e.find("triangle inequality"), std::string::npos) << e;

  // The equality case (a flat plate: 1 + 2 = 3) is physical and loads silently, even strictly.
  const RobotModel plate = loadUrdfString(
      robot(link("base") + link("l1", inertial(1.0, "0 0 0", "0 0 0", "1 2 3")) + joint("j1", "revolute", "base", "l1")),
      "t.urdf", strict);
  EXPECT_TRUE(plate.warnings().empty());
}

TEST(UrdfLoader, MovingJointWithMasslessSubtree) {
  // j1 moves only massless links (l1 and its fixed child tool): H would be singular.
  const std::string xml = robot(link("base") + "<link name=\"l1\"/><link name=\"tool\"/>" +
                                joint("j1", "revolute", "base", "l1") + joint("t", "fixed", "l1", "tool", "0 0 0", "0 0 0", ""));
  const std::string e = loadError(xml);
  EXPECT_EQ(e.rfind("t.urdf: joint \"j1\": ", 0), 0u) << e;
  EXPECT_NE(e.find("massless"), std::string::npos) << e;
  // A robot with no mass at all.
  const std::string none = loadError(robot("<link name=\"base\"/>"));
  EXPECT_NE(none.find("no mass"), std::string::npos) << none;
}

TEST(UrdfLoader, BaseOnlyRobotLoadsAndHasAnEmptyNullSpace) {
  // A lone base is a valid model (no joint to plan); the RNS algorithms must not touch a 3 x 0
  // coupling matrix's SVD.
  const RobotModel m = loadUrdfString(robot(link("base")), "t.urdf");
  ASSERT_EQ(m.numJoints(), 0);
  Workspace ws(m);
  const Eigen::VectorXd q(0);
  EXPECT_EQ(rnsProjector(m, ws, q).size(), 0);
  EXPECT_EQ(ws.coupling_rank, 0);
  EXPECT_EQ(rnsBasis(m, ws, q).size(), 0);
}

TEST(UrdfLoader, SelfParentedJointIsRefusedNotRecursedInto) {
  // urdfdom accepts a fixed joint whose parent is its child; walking it would never end.
  const std::string xml = robot(link("base") + link("b") + joint("j1", "revolute", "base", "b") +
                                joint("loop", "fixed", "b", "b", "0 0 0", "0 0 0", ""));
  const std::string e = loadError(xml);
  if (e.empty()) {
    ADD_FAILURE() << "a self-parented joint loaded";
  } else {
    EXPECT_NE(e.find("link \"b\""), std::string::npos) << e;
    EXPECT_NE(e.find("tree"), std::string::npos) << e;
  }
}

TEST(UrdfLoader, ZeroVelocityLimitAndMimicWarn) {
  // The extra elements come before joint()'s own <limit>; urdfdom reads the first one.
  const std::string zero_velocity = "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"0\"/>";
  const std::string mimic = "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"1\"/>"
                            "<mimic joint=\"j1\" multiplier=\"2\"/>";
  const RobotModel m = loadUrdfString(robot(link("base") + link("l1") + link("l2") +
                                            joint("j1", "revolute", "base", "l1", "0 0 0", "0 0 0", zero_velocity) +
                                            joint("j2", "revolute", "l1", "l2", "0 0 0", "0 0 0", mimic)),
                                      "t.urdf");
  ASSERT_EQ(m.warnings().size(), 2u);
  EXPECT_EQ(m.warnings()[0].rfind("t.urdf: joint \"j1\": <limit velocity> is 0", 0), 0u) << m.warnings()[0];
  EXPECT_EQ(m.warnings()[1].rfind("t.urdf: joint \"j2\": <mimic> is ignored", 0), 0u) << m.warnings()[1];
  EXPECT_EQ(m.jointBody(1).velocity_limit, 1.0);  // the mimic joint keeps its own limits
}

TEST(UrdfLoader, ClosedChainDetachedFromTheRootIsRefused) {
  // Links a and b are each other's parent: urdfdom finds the single root "base" and accepts the
  // file, but the walk from the root never reaches them.
  const std::string xml = robot(link("base") + link("l1") + link("a") + link("b") + joint("j1", "revolute", "base", "l1") +
                                joint("ab", "revolute", "a", "b") + joint("ba", "fixed", "b", "a", "0 0 0", "0 0 0", ""));
  const std::string e = loadError(xml);
  EXPECT_EQ(e.rfind("t.urdf: link \"a\": is not reached from the root link \"base\"", 0), 0u) << e;
  EXPECT_NE(e.find("closed loop"), std::string::npos) << e;
}

TEST(UrdfLoader, FloatingAndPlanarJointsAreRefused) {
  for (const std::string type : {"floating", "planar"}) {
    const std::string e = loadError(robot(link("base") + link("l1") + joint("j1", type, "base", "l1")));
    EXPECT_EQ(e.rfind("t.urdf: joint \"j1\": ", 0), 0u) << e;
    EXPECT_NE(e.find(type + " joints are not supported"), std::string::npos) << e;
  }
  // An unknown type is refused by urdfdom; the message names the joint and the type.
  const std::string e = loadError(robot(link("base") + link("l1") + joint("j1", "screw", "base", "l1")));
  EXPECT_EQ(e.rfind("t.urdf: joint \"j1\": not a valid URDF", 0), 0u) << e;
  EXPECT_NE(e.find("j1"), std::string::npos) << e;
  EXPECT_NE(e.find("screw"), std::string::npos) << e;
}

TEST(UrdfLoader, ZeroAxisIsRefusedClearly) {
  // urdfdom accepts <axis xyz="0 0 0"> (it only parses three numbers); the loader must refuse it.
  const std::string e =
      loadError(robot(link("base") + link("l1") + joint("j1", "revolute", "base", "l1", "0 0 0", "0 0 0", "<axis xyz=\"0 0 0\"/>")));
  EXPECT_EQ(e.rfind("t.urdf: joint \"j1\" <axis>: ", 0), 0u) << e;
  EXPECT_NE(e.find("zero"), std::string::npos) << e;
  // A missing <axis> is URDF's default (1, 0, 0), not an error.
  const RobotModel m = loadUrdfString(robot(link("base") + link("l1") + joint("j1", "revolute", "base", "l1", "0 0 0", "0 0 0", "")), "t.urdf");
  EXPECT_EQ(m.jointBody(0).axis, Eigen::Vector3d::UnitX());
}

TEST(UrdfLoader, StructuralErrorsFromUrdfdomNameTheFile) {
  // Two root links; a joint to a link that does not exist.
  std::string e = loadError(robot(link("base") + link("other")));
  EXPECT_EQ(e.rfind("t.urdf: not a valid URDF", 0), 0u) << e;
  EXPECT_NE(e.find("root"), std::string::npos) << e;
  e = loadError(robot(link("base") + joint("j1", "revolute", "base", "ghost")));
  EXPECT_EQ(e.rfind("t.urdf: joint \"j1\": not a valid URDF", 0), 0u) << e;
  EXPECT_NE(e.find("ghost"), std::string::npos) << e;
}

TEST(UrdfLoader, ShippedRobotsLoadWithoutWarnings) {
  // Every robot of the list is checked: a missing file throws and fails the test.
  ASSERT_EQ(test::shippedRobotNames().size(), 4u);
  for (const std::string& name : test::shippedRobotNames()) {
    SCOPED_TRACE(name);
    const RobotModel m = test::loadShippedRobot(name);
    EXPECT_EQ(m.name(), name);
    EXPECT_TRUE(m.warnings().empty()) << joinNames(m.warnings());
    EXPECT_GT(m.numJoints(), 0);
    for (int j = 0; j < m.numJoints(); ++j) {
      const Body& b = m.jointBody(j);
      if (b.joint_type != JointType::Continuous) {
        EXPECT_LT(b.lower, b.upper) << b.joint_name;
      }
      EXPECT_GT(b.velocity_limit, 0.0) << b.joint_name;
    }
  }
}

}  // namespace
}  // namespace rnsplan
