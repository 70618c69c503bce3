// The animated scene of a plan that `rnsplan replay` writes twice: as the three.js page
// (replay.cpp) and as glTF 2.0 binary (sceneGlb, for Blender and other viewers). Bodies carry the
// robot's collision shapes; obstacles are static; each frame gives every body's pose in the
// inertial frame (base placed as the sample says, the arm by forward kinematics).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "cli/plan_folder.hpp"
#include "model/robot_model.hpp"

namespace rnsplan::cli {

struct ReplayShape {
  int body = -1;  // body index; -1: an obstacle (X in the inertial frame)
  CollisionShape::Kind kind = CollisionShape::Kind::Box;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  double radius = 0.0, length = 0.0;
  std::vector<Eigen::Vector3d> mesh_vertices;  // Mesh: triangle soup, scaled (stl_mesh.hpp)
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // shape frame in its body frame (or inertial)
  Eigen::Vector3d colour = Eigen::Vector3d::Ones();    // linear RGB in [0, 1]
};

struct ReplayScene {
  std::string mission;
  double tolerance = 0.0;  // reaction.attitude_tolerance_rad
  int bodies = 0;
  std::vector<ReplayShape> shapes;
  std::vector<double> t, attitude_error;                // per frame
  std::vector<std::vector<Eigen::Isometry3d>> poses;    // per frame, per body: X_I(body)
  std::vector<TaskSpan> tasks;
};

// At most max_frames frames of the plan's samples (drawnSamples).
ReplayScene replayScene(const PlanFolder& plan, std::size_t max_frames);

// "#rrggbb" of a colour.
std::string hexColour(const Eigen::Vector3d& rgb);

// The scene as glTF 2.0 binary (.glb): a node per body animated by linear translation and
// rotation channels at the frame times, its shapes as child meshes (primitives tessellated by
// FCL's generateBVHModel, flat-shaded, double-sided), the obstacles as static meshes; z up as
// rnsplan's frames (glTF viewers that assume y up show the scene on its side).
std::string sceneGlb(const ReplayScene& scene);

}  // namespace rnsplan::cli
