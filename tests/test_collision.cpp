// Tests of the collision layer (src/collision/): the broadphase queries against brute-force
// pairwise FCL calls on random configurations, the free-floating base placement against a
// simulation of the free-floating dynamics (and collisions that only the base's translation
// causes), pair filtering (adjacent bodies, disabled link pairs), the padding margin, pair names,
// each primitive against its closed-form distance, the STL reader, and sharing one world
// between threads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "collision/collision_query.hpp"
#include "collision/collision_world.hpp"
#include "collision/stl_mesh.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "model/errors.hpp"
#include "model/urdf_loader.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
const double kPi = std::acos(-1.0);

// --- URDF text -------------------------------------------------------------------------------

std::string collision(const std::string& geometry, const std::string& xyz = "0 0 0",
                      const std::string& rpy = "0 0 0") {
  return "<collision><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><geometry>" + geometry +
         "</geometry></collision>";
}

std::string link(const std::string& name, const std::string& collisions, double mass = 1.0) {
  const std::string inertia = std::to_string(0.01 * mass);
  return "<link name=\"" + name + "\"><inertial><mass value=\"" + std::to_string(mass) +
         "\"/><inertia ixx=\"" + inertia + "\" iyy=\"" + inertia + "\" izz=\"" + inertia +
         "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>" + collisions + "</link>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& xyz, const std::string& axis = "0 0 1") {
  std::string j = "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
                  "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\"/>";
  if (type != "fixed") j += "<axis xyz=\"" + axis + "\"/><limit lower=\"-4\" upper=\"4\" effort=\"10\" velocity=\"1\"/>";
  return j + "</joint>\n";
}

std::string robot(const std::string& name, const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"" + name + "\">\n" + body + "</robot>\n";
}

std::string box(double x, double y, double z) {
  std::ostringstream s;
  s << "<box size=\"" << x << " " << y << " " << z << "\"/>";
  return s.str();
}
std::string sphere(double r) { return "<sphere radius=\"" + std::to_string(r) + "\"/>"; }
std::string cylinder(double r, double l) {
  return "<cylinder radius=\"" + std::to_string(r) + "\" length=\"" + std::to_string(l) + "\"/>";
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

// --- STL files -------------------------------------------------------------------------------

// The 12 triangles of an axis-aligned box centred on the origin, outward facing.
std::vector<Eigen::Vector3d> boxTriangles(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = size / 2.0;
  const auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  };
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  std::vector<Eigen::Vector3d> v;
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) v.push_back(corner(f[k]));
  return v;
}

void writeBinaryStl(const fs::path& path, const std::vector<Eigen::Vector3d>& vertices) {
  std::ofstream out(path, std::ios::binary);
  // 80-byte header that starts with "solid", as some exporters write: size decides the format.
  std::string header = "solid binary file";
  header.resize(80, ' ');
  out.write(header.data(), 80);
  const std::uint32_t count = static_cast<std::uint32_t>(vertices.size() / 3);
  out.write(reinterpret_cast<const char*>(&count), 4);  // x86-64 is little-endian, as STL
  for (std::uint32_t t = 0; t < count; ++t) {
    const float normal[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f v = vertices[3 * t + k].cast<float>();
      out.write(reinterpret_cast<const char*>(v.data()), 12);
    }
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
  ASSERT_TRUE(out.good());
}

// The vertices as a binary STL stores them.
std::vector<Eigen::Vector3d> floatRounded(std::vector<Eigen::Vector3d> vertices) {
  for (Eigen::Vector3d& v : vertices) v = v.cast<float>().cast<double>();
  return vertices;
}

void writeAsciiStl(const fs::path& path, const std::vector<Eigen::Vector3d>& vertices) {
  std::ofstream out(path);
  out << "solid cube\n";
  for (std::size_t t = 0; t < vertices.size() / 3; ++t) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k)
      out << "      vertex " << vertices[3 * t + k].x() << " " << vertices[3 * t + k].y() << " "
          << vertices[3 * t + k].z() << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid cube\n";
  ASSERT_TRUE(out.good());
}

// A fresh folder per test process for generated files, removed at exit.
fs::path scratchDir() {
  struct Folder {
    fs::path path = fs::temp_directory_path() / ("rnsplan_collision_" + std::to_string(getpid()));
    Folder() { fs::create_directories(path); }
    ~Folder() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

// --- closed-form distances -------------------------------------------------------------------

// Signed distance of point p (box frame) from a box of half extents h.
double pointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d d = p.cwiseAbs() - h;
  if (d.maxCoeff() > 0.0) return d.cwiseMax(0.0).norm();
  return d.maxCoeff();
}

// Distance of point p (cylinder frame, axis z) outside a cylinder of radius r, half length l.
double pointCylinderDistance(const Eigen::Vector3d& p, double r, double l) {
  const double dr = std::max(p.head<2>().norm() - r, 0.0), dz = std::max(std::abs(p.z()) - l, 0.0);
  return std::hypot(dr, dz);
}

// --- brute force -----------------------------------------------------------------------------

// FCL geometry made here from the model's shapes, independently of the collision layer.
std::shared_ptr<fcl::CollisionGeometryd> bruteGeometry(const CollisionShape::Kind kind, const Eigen::Vector3d& size,
                                                       double radius, double length,
                                                       const std::vector<Eigen::Vector3d>& mesh) {
  switch (kind) {
    case CollisionShape::Kind::Box: return std::make_shared<fcl::Boxd>(size);
    case CollisionShape::Kind::Sphere: return std::make_shared<fcl::Sphered>(radius);
    case CollisionShape::Kind::Cylinder: return std::make_shared<fcl::Cylinderd>(radius, length);
    case CollisionShape::Kind::Mesh: break;
  }
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  for (std::size_t t = 0; t < mesh.size() / 3; ++t) triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
  bvh->beginModel();
  bvh->addSubModel(mesh, triangles);
  bvh->endModel();
  return bvh;
}

struct BruteElement {
  std::string name;
  int body;  // -1 for obstacles
  bool mesh;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Isometry3d X_BG;  // robot: in the body frame; obstacle: in the inertial frame
};

struct BruteAnswer {
  std::vector<std::string> colliding;  // "link|other", sorted
  double clearance = std::numeric_limits<double>::infinity();
};

// Every allowed pair, one fcl::collide / fcl::distance each, fresh objects.
BruteAnswer bruteForce(const std::vector<BruteElement>& robot, const std::vector<BruteElement>& obstacles,
                       const std::vector<std::pair<int, int>>& allowed_self, const Workspace& ws,
                       const Eigen::Isometry3d& X_IB, double padding) {
  BruteAnswer answer;
  const auto check = [&](const BruteElement& a, const Eigen::Isometry3d& X_a, const BruteElement& b,
                         const Eigen::Isometry3d& X_b, bool obstacle) {
    const fcl::CollisionObjectd oa(a.geometry, X_a), ob(b.geometry, X_b);
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    const bool touching = fcl::collide(&oa, &ob, creq, cres) > 0;
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    const double separation = touching ? 0.0 : fcl::distance(&oa, &ob, dreq, dres);
    if (touching || (padding > 0.0 && separation < padding))
      answer.colliding.push_back(a.name + "|" + b.name + (obstacle ? "|obstacle" : ""));
    double d = separation;
    if (touching && !a.mesh && !b.mesh) {
      fcl::DistanceRequestd sreq;
      sreq.enable_signed_distance = true;
      fcl::DistanceResultd sres;
      d = std::min(0.0, fcl::distance(&oa, &ob, sreq, sres));
    }
    answer.clearance = std::min(answer.clearance, d);
  };
  const auto X_IG = [&](const BruteElement& e) { return X_IB * bodyPoseInBase(ws, e.body) * e.X_BG; };
  for (const auto& [a, b] : allowed_self) check(robot[a], X_IG(robot[a]), robot[b], X_IG(robot[b]), false);
  for (const BruteElement& r : robot)
    for (const BruteElement& o : obstacles) check(r, X_IG(r), o, o.X_BG, true);
  std::sort(answer.colliding.begin(), answer.colliding.end());
  return answer;
}

std::vector<std::string> pairStrings(const CollisionResult& result) {
  std::vector<std::string> s;
  for (const CollisionPair& p : result.pairs) s.push_back(p.link + "|" + p.other + (p.obstacle ? "|obstacle" : ""));
  std::sort(s.begin(), s.end());
  return s;
}

// A two-armed robot with every shape kind, a link merged into the base by a fixed joint
// (base_top) and an STL mesh link (a4); 6 moving joints.
struct TwoArmScene {
  fs::path mesh_file;
  std::vector<Eigen::Vector3d> mesh;  // a4's mesh as read back from the binary (float32) file
  RobotModel model;
  std::vector<Obstacle> obstacles;
  std::vector<std::pair<std::string, std::string>> disabled{{"base_top", "a2"}, {"b2", "a4"}};

  static std::string urdf(const fs::path& mesh_file) {
    return robot("two_arm",
                 link("base", collision(box(0.8, 0.8, 0.8)), 50.0) +
                     link("base_top", collision(sphere(0.2))) + joint("top_fixed", "fixed", "base", "base_top", "0 0 0.5") +
                     link("a1", collision(cylinder(0.06, 0.5), "0.25 0 0", "0 1.5708 0")) +
                     joint("ja1", "revolute", "base", "a1", "0.4 0 0.2") +
                     link("a2", collision(box(0.5, 0.1, 0.1), "0.25 0 0")) +
                     joint("ja2", "revolute", "a1", "a2", "0.5 0 0", "0 1 0") +
                     link("a3", collision(cylinder(0.05, 0.4), "0.2 0 0", "0 1.5708 0") +
                                    collision(sphere(0.08), "0.4 0 0")) +
                     joint("ja3", "revolute", "a2", "a3", "0.5 0 0") +
                     link("a4", collision("<mesh filename=\"" + mesh_file.string() + "\"/>", "0.15 0 0")) +
                     joint("ja4", "revolute", "a3", "a4", "0.4 0 0", "1 0 0") +
                     link("b1", collision(box(0.5, 0.1, 0.1), "-0.25 0 0")) +
                     joint("jb1", "revolute", "base", "b1", "-0.4 0 0.2") +
                     link("b2", collision(sphere(0.1), "-0.3 0 0") + collision(cylinder(0.04, 0.3), "-0.15 0 0", "0 1.5708 0")) +
                     joint("jb2", "revolute", "b1", "b2", "-0.5 0 0", "0 1 0"));
  }

  TwoArmScene()
      : mesh_file(scratchDir() / "a4.stl"),
        mesh(floatRounded(boxTriangles(Eigen::Vector3d(0.3, 0.15, 0.15)))),
        model((writeBinaryStl(mesh_file, mesh), loadUrdfString(urdf(mesh_file), "<two_arm>"))) {
    std::mt19937 rng(7);
    obstacles.push_back(Obstacle::box("crate", Eigen::Vector3d(0.4, 0.3, 0.5), pose({1.4, 0.3, 0.1}, randomRotation(rng))));
    obstacles.push_back(Obstacle::sphere("ball", 0.2, pose({0.2, 1.2, 0.3})));
    obstacles.push_back(Obstacle::cylinder("boom", 0.08, 1.0, pose({-1.1, -0.8, 0.0}, randomRotation(rng))));
    obstacles.push_back(Obstacle::mesh("panel", mesh_file.string(), Eigen::Vector3d(2.0, 3.0, 1.0),
                                       pose({0.4, -1.2, 0.6}, randomRotation(rng))));
    obstacles.push_back(Obstacle::box("far", Eigen::Vector3d(1, 1, 1), pose({5, 5, 5})));
  }
};

// (1) The broadphase path finds exactly the pairs, and the clearance, of pairwise brute force.
TEST(CollisionWorld, BroadphaseAgreesWithBruteForce) {
  const TwoArmScene scene;
  const RobotModel& model = scene.model;

  // Brute-force elements and the allowed self pairs, derived here from the model.
  std::vector<BruteElement> robot_elements, obstacle_elements;
  for (int b = 0; b < model.numBodies(); ++b)
    for (const CollisionShape& s : model.body(b).shapes)
      robot_elements.push_back(BruteElement{s.link, b, s.kind == CollisionShape::Kind::Mesh,
                                            bruteGeometry(s.kind, s.box_size, s.radius, s.length, scene.mesh),
                                            s.X_BG});
  for (const Obstacle& o : scene.obstacles) {
    std::vector<Eigen::Vector3d> scaled;
    for (const Eigen::Vector3d& v : scene.mesh) scaled.push_back(v.cwiseProduct(o.mesh_scale));
    obstacle_elements.push_back(BruteElement{o.name, -1, o.kind == CollisionShape::Kind::Mesh,
                                             bruteGeometry(o.kind, o.box_size, o.radius, o.length, scaled), o.X_IO});
  }
  std::vector<std::pair<int, int>> allowed;
  for (std::size_t a = 0; a < robot_elements.size(); ++a)
    for (std::size_t b = a + 1; b < robot_elements.size(); ++b) {
      const int ba = robot_elements[a].body, bb = robot_elements[b].body;
      const std::string &la = robot_elements[a].name, &lb = robot_elements[b].name;
      const bool adjacent = model.body(ba).parent == bb || model.body(bb).parent == ba;
      bool disabled = false;
      for (const auto& [x, y] : scene.disabled) disabled |= (x == la && y == lb) || (x == lb && y == la);
      if (ba != bb && !adjacent && !disabled) allowed.emplace_back(int(a), int(b));
    }
  ASSERT_EQ(robot_elements.size(), 10u);

  for (const double padding : {0.0, 0.05}) {
    CollisionWorldOptions options;
    options.padding_m = padding;
    options.disabled_pairs = scene.disabled;
    const CollisionWorld world(model, scene.obstacles, options);
    ASSERT_EQ(world.selfPairs().size(), allowed.size());
    CollisionWorkspace ws(world);
    Workspace brute_ws(model);

    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> angle(-2.2, 2.2), offset(-0.3, 0.3);
    int colliding = 0, self_colliding_only = 0, environment_colliding = 0;
    const int samples = 400;
    for (int k = 0; k < samples; ++k) {
      Eigen::VectorXd q(model.numJoints());
      for (int j = 0; j < q.size(); ++j) q(j) = angle(rng);
      const Eigen::Isometry3d X_IB = pose({offset(rng), offset(rng), offset(rng)}, randomRotation(rng));
      forwardKinematics(model, brute_ws, q);
      const BruteAnswer expected = bruteForce(robot_elements, obstacle_elements, allowed, brute_ws, X_IB, padding);
      const std::string state = "padding " + std::to_string(padding) + ", sample " + std::to_string(k);

      EXPECT_EQ(inCollision(world, ws, X_IB, q), !expected.colliding.empty()) << state;
      CollisionRequest all;
      all.max_pairs = 1000;
      CollisionResult result;
      EXPECT_EQ(inCollision(world, ws, X_IB, q, all, result), !expected.colliding.empty()) << state;
      EXPECT_EQ(pairStrings(result), expected.colliding) << state;

      ClearanceResult nearest;
      const double d = clearance(world, ws, X_IB, q, ClearanceRequest{}, nearest);
      // Same FCL calls on the same poses: equal up to rounding of the pose products.
      EXPECT_NEAR(d, expected.clearance, 1e-9) << state;
      EXPECT_EQ(d < padding || (padding == 0.0 && d <= 0.0), !expected.colliding.empty()) << state;

      colliding += !expected.colliding.empty();
      bool self = false, environment = false;
      for (const std::string& p : expected.colliding) (p.find("|obstacle") == std::string::npos ? self : environment) = true;
      self_colliding_only += self && !environment;
      environment_colliding += environment;
    }
    // The scene must exercise both outcomes and both kinds of pair.
    EXPECT_GT(colliding, samples / 5);
    EXPECT_LT(colliding, samples * 4 / 5);
    EXPECT_GT(self_colliding_only, samples / 20);
    EXPECT_GT(environment_colliding, samples / 20);
  }
}

// (2) Moving the arm moves the base so that the inertial CoM stays put; the collision check
// follows the base there.
//
// Base: a 1 m cube of 100 kg. Arm: one 50 kg link on a z joint at the base's +x face (x = 0.5),
// its CoM 1 m out, its box from 0.1 to 1.7 m along the link. c(q) = 50/150 p_arm: at q0 = 0
// (arm along +x) c = (0.5, 0, 0); at q1 = pi/2 (arm along +y) c = (1/6, 1/3, 0). With the CoM
// fixed at r_IG = (0.5, 0, 0) and the attitude held, the base moves from the origin to
// (1/3, -1/3, 0). A ball of radius 0.1 at (0.2, -0.7, 0) is 0.1 m from the base at q0 and inside
// it at q1, while the arm (now along +y, at x = 5/6) stays far from it.
const std::string kSwingArm =
    robot("swing", link("base", collision(box(1, 1, 1)), 100.0) +
                       link("arm", collision(box(1.6, 0.1, 0.1), "0.9 0 0"), 50.0) +
                       joint("j1", "revolute", "base", "arm", "0.5 0 0"));

TEST(CollisionFreeFloating, BaseFollowsMomentumConservationAndCollisionsFollowTheBase) {
  // The arm link's CoM is at 1 m along the link: write it into the URDF.
  std::string xml = kSwingArm;
  const std::string arm_inertial = "<link name=\"arm\"><inertial>";
  xml.replace(xml.find(arm_inertial), arm_inertial.size(), arm_inertial + "<origin xyz=\"1 0 0\"/>");
  const RobotModel model = loadUrdfString(xml, "<swing>");
  ASSERT_NEAR(model.body(1).inertia.com.x(), 1.0, 1e-12);

  // Independent check of the placement: integrate the free-floating dynamics from rest under a
  // PD torque that swings the arm, and compare the simulated base position with the placement
  // computed from the simulated attitude and joint angle. The base also rotates here (the
  // arm's reaction), which the placement must take into account.
  {
    Workspace ws(model);
    FreeFloatingState x;
    x.q = Eigen::VectorXd::Zero(1);
    x.dq = Eigen::VectorXd::Zero(1);
    x.p_IB = Eigen::Vector3d(0.3, -0.2, 0.1);
    forwardKinematics(model, ws, x.q);
    compositeInertias(model, ws);
    const Eigen::Vector3d r_IG = x.p_IB + ws.com;  // R_IB = I at the start
    for (int step = 0; step < 2000; ++step) {
      const Eigen::VectorXd tau = 400.0 * (Eigen::VectorXd::Constant(1, kPi / 2) - x.q) - 200.0 * x.dq;
      stepFreeFloating(model, ws, x, tau, 1e-3);
    }
    ASSERT_GT(x.q(0), 0.5);  // the arm really swung
    const Eigen::Isometry3d placed = freeFloatingBasePose(model, ws, FreeFloatingBase{x.basePose().linear(), r_IG}, x.q);
    // RK4 at 1 ms conserves the (linear) momentum to ~1e-12 relative; 1e-8 m leaves margin.
    EXPECT_LT((placed.translation() - x.p_IB).norm(), 1e-8);
    EXPECT_GT((x.p_IB - Eigen::Vector3d(0.3, -0.2, 0.1)).norm(), 0.1);  // and the base really moved
    EXPECT_LT((x.p_IB + x.basePose().linear() * ws.com - r_IG).norm(), 1e-8);
  }

  const CollisionWorld world(model, {Obstacle::sphere("ball", 0.1, pose({0.2, -0.7, 0.0}))});
  CollisionWorkspace ws(world);
  const FreeFloatingBase base{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.5, 0.0, 0.0)};
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(1), q1 = Eigen::VectorXd::Constant(1, kPi / 2);

  CollisionRequest all;
  all.max_pairs = 10;
  CollisionResult at0, at1;
  EXPECT_FALSE(inCollision(world, ws, base, q0, all, at0));
  EXPECT_LT(at0.X_IB.translation().norm(), 1e-12);
  EXPECT_TRUE(inCollision(world, ws, base, q1, all, at1));
  EXPECT_LT((at1.X_IB.translation() - Eigen::Vector3d(1.0 / 3, -1.0 / 3, 0)).norm(), 1e-12);
  EXPECT_LT((at1.X_IB.translation() + ws.dynamics.com - base.r_IG).norm(), 1e-12);
  ASSERT_EQ(at1.pairs.size(), 1u);  // only the base touches the ball, not the arm
  EXPECT_EQ(at1.pairs[0].link, "base");
  EXPECT_EQ(at1.pairs[0].other, "ball");

  ClearanceResult c0, c1;
  EXPECT_NEAR(clearance(world, ws, base, q0, ClearanceRequest{}, c0), 0.1, 1e-9);
  EXPECT_LT(clearance(world, ws, base, q1, ClearanceRequest{}, c1), 0.0);
  EXPECT_EQ(c1.pair.link, "base");
  // A check that forgot the base's translation would call q1 free.
  EXPECT_FALSE(inCollision(world, ws, Eigen::Isometry3d::Identity(), q1));
}

// (3) Pair filtering, padding and names. Base: a 0.4 m cube. l1: a box from x = 0.15 to 0.75 on a z
// joint at the base's +x face: it overlaps the base (adjacent, skipped). l2: a sphere of radius
// 0.1 at 0.25 m from a z joint at x = 0.5: it overlaps l1 (adjacent, skipped) and, with q1 = 0
// and q2 = theta, has its centre at (0.5 + 0.25 cos theta, 0.25 sin theta): 0.05 m outside the
// base's +x face at theta = pi (so 0.05 m deep in the base), 5 mm from that face where
// cos theta = -0.78 (|y| = 0.156 < 0.2, so the nearest feature is the face: x - 0.2 - 0.1).
const std::string kThreeBody =
    robot("three", link("base", collision(box(0.4, 0.4, 0.4)), 10.0) +
                       link("l1", collision(box(0.6, 0.1, 0.1), "0.25 0 0")) + joint("j1", "revolute", "base", "l1", "0.2 0 0") +
                       link("l2", collision(sphere(0.1), "0.25 0 0")) + joint("j2", "revolute", "l1", "l2", "0.3 0 0") +
                       link("l2_tip", "") + joint("tip", "fixed", "l2", "l2_tip", "0.3 0 0"));

Eigen::VectorXd joints(double q1, double q2) { return Eigen::Vector2d(q1, q2); }

TEST(CollisionPairs, AdjacentBodiesAreSkippedOthersChecked) {
  const RobotModel model = loadUrdfString(kThreeBody, "<three>");
  const CollisionWorld world(model, {});
  ASSERT_EQ(world.selfPairs().size(), 1u);
  const auto [a, b] = world.selfPairs()[0];
  EXPECT_EQ(world.robotGeometries()[a].link, "base");
  EXPECT_EQ(world.robotGeometries()[b].link, "l2");

  // The adjacent shapes really overlap at q = 0 (checked with FCL directly) ...
  CollisionWorkspace ws(world);
  EXPECT_FALSE(inCollision(world, ws, Eigen::Isometry3d::Identity(), joints(0, 0)));
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  EXPECT_GT(fcl::collide(&ws.robot[0], &ws.robot[1], request, result), 0u);  // base - l1
  result.clear();
  EXPECT_GT(fcl::collide(&ws.robot[1], &ws.robot[2], request, result), 0u);  // l1 - l2
  // ... and the non-adjacent pair is checked.
  CollisionResult hit;
  EXPECT_TRUE(inCollision(world, ws, Eigen::Isometry3d::Identity(), joints(0, kPi), CollisionRequest{}, hit));
  ASSERT_EQ(hit.pairs.size(), 1u);
  EXPECT_EQ(hit.pairs[0].link, "base");
  EXPECT_EQ(hit.pairs[0].other, "l2");
  EXPECT_FALSE(hit.pairs[0].obstacle);
}

TEST(CollisionPairs, DisabledPairsAreHonouredAndValidated) {
  const RobotModel model = loadUrdfString(kThreeBody, "<three>");
  CollisionWorldOptions options;
  options.disabled_pairs = {{"l2", "base"}};
  const CollisionWorld world(model, {}, options);
  EXPECT_TRUE(world.selfPairs().empty());
  CollisionWorkspace ws(world);
  EXPECT_FALSE(inCollision(world, ws, Eigen::Isometry3d::Identity(), joints(0, kPi)));

  // A disabled pair names links, not bodies: l2_tip has no shapes, so disabling it changes nothing.
  options.disabled_pairs = {{"base", "l2_tip"}};
  EXPECT_EQ(CollisionWorld(model, {}, options).selfPairs().size(), 1u);

  options.disabled_pairs = {{"base", "l1"}, {"base", "nope"}};
  options.input_file = "missions/m.json";
  options.disabled_pairs_place = "/robot/disabled_collisions";
  try {
    CollisionWorld bad(model, {}, options);
    FAIL() << "unknown link accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "missions/m.json: /robot/disabled_collisions/1/1: no link \"nope\" in robot "
                                     "\"three\" (links: base, l1, l2, l2_tip)");
  }
}

TEST(CollisionPairs, PaddingIsAMarginAndClearanceNamesThePair) {
  const RobotModel model = loadUrdfString(kThreeBody, "<three>");
  // A ball 5 mm beyond the base's +y face.
  const std::vector<Obstacle> ball{Obstacle::sphere("ball", 0.1, pose({0.0, 0.2 + 0.005 + 0.1, 0.0}))};
  const Eigen::VectorXd free_q = joints(0, 0);
  const Eigen::VectorXd self_5mm = joints(0, std::acos(-0.78));

  for (const double padding : {0.010, 0.001}) {
    CollisionWorldOptions options;
    options.padding_m = padding;
    const CollisionWorld world(model, ball, options);
    CollisionWorkspace ws(world);
    const bool expected = padding > 0.005;
    CollisionResult result;
    EXPECT_EQ(inCollision(world, ws, Eigen::Isometry3d::Identity(), free_q, CollisionRequest{}, result), expected)
        << "padding " << padding;
    if (expected) {
      ASSERT_EQ(result.pairs.size(), 1u);
      EXPECT_EQ(result.pairs[0].link, "base");
      EXPECT_EQ(result.pairs[0].other, "ball");
      EXPECT_TRUE(result.pairs[0].obstacle);
    }
    // The same margin holds for a self pair (base - l2 at 5 mm); the ball is 5 mm away too.
    CollisionRequest self_only;
    self_only.environment = false;
    EXPECT_EQ(inCollision(world, ws, Eigen::Isometry3d::Identity(), self_5mm, self_only, result), expected)
        << "padding " << padding;

    ClearanceResult c;
    // Sphere-box is a closed form in FCL: exact to rounding.
    EXPECT_NEAR(clearance(world, ws, Eigen::Isometry3d::Identity(), free_q, ClearanceRequest{}, c), 0.005, 1e-12);
    EXPECT_EQ(c.pair.link, "base");
    EXPECT_EQ(c.pair.other, "ball");
    EXPECT_TRUE(c.pair.obstacle);
    ClearanceRequest self_pairs;
    self_pairs.environment = false;
    EXPECT_NEAR(clearance(world, ws, Eigen::Isometry3d::Identity(), self_5mm, self_pairs, c), 0.005, 1e-12);
    EXPECT_EQ(c.pair.link, "base");
    EXPECT_EQ(c.pair.other, "l2");
    EXPECT_FALSE(c.pair.obstacle);
  }

  // Several pairs at once, self pairs first; a penetrating pair has negative clearance.
  CollisionWorldOptions options;
  options.padding_m = 0.01;
  const CollisionWorld world(model, ball, options);
  CollisionWorkspace ws(world);
  CollisionRequest all;
  all.max_pairs = 5;
  CollisionResult result;
  ASSERT_TRUE(inCollision(world, ws, Eigen::Isometry3d::Identity(), joints(0, kPi), all, result));
  ASSERT_EQ(result.pairs.size(), 2u);
  EXPECT_EQ(result.pairs[0].other, "l2");
  EXPECT_EQ(result.pairs[1].other, "ball");
  ClearanceResult c;
  // l2's centre at x = 0.25 is 0.05 m beyond the +x face at x = 0.2: penetration 0.1 - 0.05.
  // libccd's penetration depth (EPA) is an iterative estimate: 1e-6 m.
  EXPECT_NEAR(clearance(world, ws, Eigen::Isometry3d::Identity(), joints(0, kPi), ClearanceRequest{}, c), -0.05, 1e-6);
  EXPECT_EQ(c.pair.other, "l2");
}

// (4) Each primitive against its closed-form distance, at random poses. Robot: a base carrying
// the shape under test (and one small link far away that keeps the model non-trivial).
TEST(CollisionPrimitives, DistancesMatchClosedForms) {
  const Eigen::Vector3d box_size(0.4, 0.6, 0.8);
  const double cyl_r = 0.2, cyl_l = 0.8, sph_r = 0.3, ball_r = 0.15;
  struct Case {
    std::string name, geometry;
    std::function<double(const Eigen::Vector3d&)> point_distance;  // point in the shape frame
    double tolerance;  // FCL's sphere-box, -cylinder, -sphere are closed forms: rounding only
  };
  const std::vector<Case> cases = {
      {"box", box(box_size.x(), box_size.y(), box_size.z()),
       [&](const Eigen::Vector3d& p) { return pointBoxDistance(p, box_size / 2); }, 1e-10},
      {"cylinder", cylinder(cyl_r, cyl_l),
       [&](const Eigen::Vector3d& p) { return pointCylinderDistance(p, cyl_r, cyl_l / 2); }, 1e-10},
      {"sphere", sphere(sph_r), [&](const Eigen::Vector3d& p) { return p.norm() - sph_r; }, 1e-10},
  };
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  for (const Case& c : cases) {
    const RobotModel model = loadUrdfString(
        robot("one", link("base", collision(c.geometry), 10.0) + link("tiny", collision(sphere(0.01))) +
                         joint("j", "revolute", "base", "tiny", "0 0 10")),
        "<" + c.name + ">");
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
    int tested = 0;
    while (tested < 50) {
      const Eigen::Vector3d p_IO(coordinate(rng), coordinate(rng), coordinate(rng));
      const Eigen::Isometry3d X_IB = pose(Eigen::Vector3d(coordinate(rng), coordinate(rng), 0) * 0.1, randomRotation(rng));
      const double expected = c.point_distance(X_IB.inverse() * p_IO) - ball_r;
      if (expected <= 1e-3) continue;  // separated cases: the closed forms above are for outside points
      const CollisionWorld world(model, {Obstacle::sphere("ball", ball_r, pose(p_IO))});
      CollisionWorkspace ws(world);
      ClearanceResult result;
      ClearanceRequest environment_only;
      environment_only.self = false;
      EXPECT_NEAR(clearance(world, ws, X_IB, q, environment_only, result), expected, c.tolerance) << c.name;
      EXPECT_EQ(result.pair.other, "ball");
      ++tested;
    }
  }

  // Shape obstacles of each kind against a spherical robot base, and box-box, cylinder-box,
  // cylinder-cylinder cases whose distance is a gap along one axis (libccd GJK: tolerance
  // 1e-6 m in FCL's default request, 1e-5 leaves margin for its curved supports).
  const RobotModel ball_robot = loadUrdfString(
      robot("ball", link("base", collision(sphere(sph_r)), 10.0) + link("tiny", collision(sphere(0.01))) +
                        joint("j", "revolute", "base", "tiny", "0 0 10")),
      "<ball>");
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  const Eigen::Matrix3d R = randomRotation(rng);
  const Eigen::Vector3d p_box(0.9, 0.5, -0.6), p_cyl(-0.9, 0.2, 0.1);
  const CollisionWorld world(ball_robot, {Obstacle::box("box", box_size, pose(p_box, R)),
                                          Obstacle::cylinder("cyl", cyl_r, cyl_l, pose(p_cyl, R))});
  CollisionWorkspace ws(world);
  ClearanceResult result;
  const double d_box = pointBoxDistance(R.transpose() * -p_box, box_size / 2) - sph_r;
  const double d_cyl = pointCylinderDistance(R.transpose() * -p_cyl, cyl_r, cyl_l / 2) - sph_r;
  ASSERT_GT(std::min(d_box, d_cyl), 0.0);
  EXPECT_NEAR(clearance(world, ws, Eigen::Isometry3d::Identity(), q, ClearanceRequest{}, result), std::min(d_box, d_cyl), 1e-10);
  EXPECT_EQ(result.pair.other, d_box < d_cyl ? "box" : "cyl");

  const RobotModel box_robot = loadUrdfString(
      robot("boxy", link("base", collision(box(1, 1, 1)) + collision(cylinder(0.5, 1.0), "0 0 3"), 10.0) +
                        link("tiny", collision(sphere(0.01))) + joint("j", "revolute", "base", "tiny", "0 0 10")),
      "<boxy>");
  // Base box [-0.5, 0.5]^3 and cylinder (r 0.5, z in [2.5, 3.5]), axis z.
  const struct {
    Obstacle obstacle;
    double expected;
  } gaps[] = {
      {Obstacle::box("face", Eigen::Vector3d(1, 1, 1), pose({1.07, 0.2, -0.3})), 0.07},
      {Obstacle::box("edge", Eigen::Vector3d(1, 1, 1), pose({1.03, 1.04, 0.1})), std::hypot(0.03, 0.04)},
      {Obstacle::box("beside_cylinder", Eigen::Vector3d(0.4, 0.4, 0.4), pose({0.76, 0.0, 3.1})), 0.06},
      {Obstacle::cylinder("parallel", 0.3, 1.0, pose({0.0, 0.85, 3.2})), 0.05},
  };
  for (const auto& gap : gaps) {
    const CollisionWorld one(box_robot, {gap.obstacle});
    CollisionWorkspace one_ws(one);
    EXPECT_NEAR(clearance(one, one_ws, Eigen::Isometry3d::Identity(), q, ClearanceRequest{}, result), gap.expected, 1e-5)
        << gap.obstacle.name;
  }

  // Penetration: a ball whose centre is 0.1 m inside the box face is 0.1 + r deep.
  const CollisionWorld deep(box_robot, {Obstacle::sphere("deep", 0.2, pose({0.4, 0.0, 0.0}))});
  CollisionWorkspace deep_ws(deep);
  EXPECT_NEAR(clearance(deep, deep_ws, Eigen::Isometry3d::Identity(), q, ClearanceRequest{}, result), -0.3, 1e-4);
  EXPECT_TRUE(inCollision(deep, deep_ws, Eigen::Isometry3d::Identity(), q));
}

TEST(CollisionMeshes, StlReadersAgreeAndMeshDistanceIsExact) {
  const fs::path dir = scratchDir();
  const std::vector<Eigen::Vector3d> cube = boxTriangles(Eigen::Vector3d(0.5, 0.25, 1.0));
  writeAsciiStl(dir / "cube_ascii.stl", cube);
  writeBinaryStl(dir / "cube_binary.STL", cube);
  const TriangleMesh ascii = readStl((dir / "cube_ascii.stl").string());
  const TriangleMesh binary = readStl((dir / "cube_binary.STL").string());
  ASSERT_EQ(ascii.vertices.size(), cube.size());
  ASSERT_EQ(binary.vertices.size(), cube.size());
  for (std::size_t i = 0; i < cube.size(); ++i) {
    EXPECT_LT((ascii.vertices[i] - cube[i]).norm(), 1e-12);
    EXPECT_LT((binary.vertices[i] - cube[i]).norm(), 1e-7);  // float32
  }

  // A scaled mesh obstacle next to a spherical robot: the mesh is a box of size (1, 0.5, 1).
  const RobotModel model = loadUrdfString(
      robot("ball", link("base", collision(sphere(0.3)), 10.0) + link("tiny", collision(sphere(0.01))) +
                        joint("j", "revolute", "base", "tiny", "0 0 10")),
      "<ball>");
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  for (const char* file : {"cube_ascii.stl", "cube_binary.STL"}) {
    const CollisionWorld world(model, {Obstacle::mesh("panel", (dir / file).string(), Eigen::Vector3d(2, 2, 1),
                                                      pose({0.0, 0.3 + 0.02 + 0.25, 0.1}))});
    CollisionWorkspace ws(world);
    ClearanceResult result;
    EXPECT_NEAR(clearance(world, ws, Eigen::Isometry3d::Identity(), q, ClearanceRequest{}, result), 0.02, 1e-6) << file;
    EXPECT_EQ(result.pair.other, "panel");
    // Penetrating a mesh: clearance 0 (FCL gives no depth for meshes), and in collision.
    EXPECT_EQ(clearance(world, ws, pose({0.0, 0.1, 0.0}), q, ClearanceRequest{}, result), 0.0) << file;
    EXPECT_TRUE(inCollision(world, ws, pose({0.0, 0.1, 0.0}), q));
    EXPECT_FALSE(inCollision(world, ws, Eigen::Isometry3d::Identity(), q));
  }

  // Errors name the file and the problem.
  const auto message = [&](const std::string& file) {
    try {
      CollisionWorld world(model, {Obstacle::mesh("m", file, Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity())});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A robot link's mesh: the message names the link and the URDF too.
  const RobotModel with_mesh = loadUrdfString(
      "<robot name=\"m\"><link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" "
      "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry><mesh filename=\"missing.stl\"/></geometry>"
      "</collision></link></robot>",
      "m.urdf", {}, dir.string());
  try {
    CollisionWorld world(with_mesh, {});
    ADD_FAILURE() << "a missing link mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "missing.stl").string() + ": mesh of link \"base\" (m.urdf): cannot read the "
                                                                      "mesh file: no such file (check the path)");
  }
  std::ofstream(dir / "part.dae") << "<COLLADA/>";
  EXPECT_NE(message((dir / "part.dae").string()).find("unsupported mesh format \".dae\""), std::string::npos);
  EXPECT_NE(message("package://robot/meshes/a.stl").find("cannot resolve"), std::string::npos);
  EXPECT_NE(message((dir / "missing.stl").string()).find("cannot read the mesh file"), std::string::npos);
  std::ofstream(dir / "garbage.stl") << "not a mesh at all";
  EXPECT_NE(message((dir / "garbage.stl").string()).find("not an STL file"), std::string::npos);
  std::ofstream(dir / "empty.stl") << "solid empty\nendsolid empty\n";
  EXPECT_NE(message((dir / "empty.stl").string()).find("no triangles"), std::string::npos);
}

TEST(CollisionWorld, ContractViolationsThrow) {
  const RobotModel model = loadUrdfString(kThreeBody, "<three>");
  CollisionWorldOptions options;
  options.padding_m = -0.01;
  EXPECT_THROW({ const CollisionWorld w(model, {}, options); }, std::invalid_argument);
  EXPECT_THROW({ const CollisionWorld w(model, {Obstacle::sphere("s", 0.0, Eigen::Isometry3d::Identity())}); },
               std::invalid_argument);
  const CollisionWorld world(model, {});
  CollisionWorkspace ws(world);
  EXPECT_THROW(inCollision(world, ws, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

// One world, one workspace per thread: the same answers as one thread alone.
TEST(CollisionWorld, SharedBetweenThreads) {
  const TwoArmScene scene;
  CollisionWorldOptions options;
  options.padding_m = 0.02;
  options.disabled_pairs = scene.disabled;
  const CollisionWorld world(scene.model, scene.obstacles, options);

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::vector<Eigen::VectorXd> qs(300, Eigen::VectorXd(scene.model.numJoints()));
  for (Eigen::VectorXd& q : qs)
    for (int j = 0; j < q.size(); ++j) q(j) = angle(rng);
  const FreeFloatingBase base{randomRotation(rng), Eigen::Vector3d(0.1, 0.0, -0.1)};

  const auto run = [&](std::vector<double>& out) {
    CollisionWorkspace ws(world);
    ClearanceResult result;
    for (const Eigen::VectorXd& q : qs)
      out.push_back(inCollision(world, ws, base, q) ? 1.0 : clearance(world, ws, base, q, ClearanceRequest{}, result));
  };
  std::vector<double> alone, first, second;
  run(alone);
  std::thread t1(run, std::ref(first)), t2(run, std::ref(second));
  t1.join();
  t2.join();
  EXPECT_EQ(first, alone);
  EXPECT_EQ(second, alone);
}

}  // namespace
}  // namespace rnsplan
