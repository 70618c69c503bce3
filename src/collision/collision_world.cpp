// Building the collision scene: FCL geometry for every robot shape and obstacle (meshes as
// OBBRSS bounding-volume hierarchies from STL), the self-collision pair list and the
// environment's broadphase tree.
#include "collision/collision_world.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "collision/stl_mesh.hpp"
#include "model/errors.hpp"

namespace rnsplan {
namespace {

using Kind = CollisionShape::Kind;

// The shape parameters shared by robot shapes and obstacles.
struct ShapeParams {
  Kind kind;
  Eigen::Vector3d box_size;
  double radius, length;
  std::string mesh_path;
  Eigen::Vector3d mesh_scale;
};

struct BuiltShape {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  ShapeBound bound;
};

// Meshes are loaded once per (file, scale) and shared by every shape that uses them.
class MeshCache {
 public:
  // used_by names the shape in messages, e.g. "link \"arm_l1\"" or "obstacle \"dock\"".
  const BuiltShape& get(const std::string& path, const Eigen::Vector3d& scale, const std::string& used_by) {
    const std::string key = path + '\n' + std::to_string(scale.x()) + ' ' + std::to_string(scale.y()) +
                            ' ' + std::to_string(scale.z());
    auto it = cache_.find(key);
    if (it == cache_.end()) it = cache_.emplace(key, load(path, scale, used_by)).first;
    return it->second;
  }

 private:
  static BuiltShape load(const std::string& path, const Eigen::Vector3d& scale, const std::string& used_by) {
    if (path.rfind("package://", 0) == 0)
      throw InputError(path, "", "mesh of " + used_by + ": cannot resolve this URI: no folder of that "
                                 "package name in ROS_PACKAGE_PATH, AMENT_PREFIX_PATH/share or above the "
                                 "URDF (set ROS_PACKAGE_PATH, or give a path relative to the URDF)");
    if (path.find("://") != std::string::npos)
      throw InputError(path, "", "mesh of " + used_by + ": cannot resolve this URI (give a path "
                                 "relative to the URDF, or absolute)");
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".stl")
      throw InputError(path, "", "mesh of " + used_by + ": unsupported mesh format \"" + ext +
                                 "\" (rnsplan reads STL meshes only; convert it to .stl)");
    TriangleMesh mesh;
    try {
      mesh = readStl(path);
    } catch (const InputError& e) {  // "path: what" -> "path: mesh of <user>: what"
      std::string what = e.what();
      if (what.rfind(path + ": ", 0) == 0) what.erase(0, path.size() + 2);
      throw InputError(path, "mesh of " + used_by, what);
    }
    std::vector<fcl::Vector3d> vertices;
    std::vector<fcl::Triangle> triangles;
    vertices.reserve(mesh.vertices.size());
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : mesh.vertices) {
      vertices.push_back(v.cwiseProduct(scale));
      box.extend(vertices.back());
    }
    for (std::size_t t = 0; t < vertices.size() / 3; ++t) triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
    bvh->addSubModel(vertices, triangles);
    bvh->endModel();
    ShapeBound bound;
    bound.kind = Kind::Mesh;
    bound.half_extent = box.sizes() / 2.0;
    bound.center = box.center();
    return BuiltShape{bvh, bound};
  }

  std::map<std::string, BuiltShape> cache_;
};

BuiltShape buildShape(const ShapeParams& p, MeshCache& meshes, const std::string& used_by) {
  ShapeBound bound;
  bound.kind = p.kind;
  switch (p.kind) {
    case Kind::Box:
      bound.half_extent = p.box_size / 2.0;
      return BuiltShape{std::make_shared<fcl::Boxd>(p.box_size), bound};
    case Kind::Sphere:
      bound.half_extent.setConstant(p.radius);
      return BuiltShape{std::make_shared<fcl::Sphered>(p.radius), bound};
    case Kind::Cylinder:
      bound.half_extent << p.radius, p.radius, p.length / 2.0;
      return BuiltShape{std::make_shared<fcl::Cylinderd>(p.radius, p.length), bound};
    case Kind::Mesh:
      break;
  }
  return meshes.get(p.mesh_path, p.mesh_scale, used_by);
}

void checkObstacle(const Obstacle& o) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("obstacle \"" + o.name + "\": " + what);
  };
  switch (o.kind) {
    case Kind::Box:
      if (!(o.box_size.minCoeff() > 0.0) || !o.box_size.allFinite()) fail("box size must be three positive lengths");
      break;
    case Kind::Sphere:
      if (!(o.radius > 0.0) || !std::isfinite(o.radius)) fail("sphere radius must be positive");
      break;
    case Kind::Cylinder:
      if (!(o.radius > 0.0 && o.length > 0.0) || !std::isfinite(o.radius) || !std::isfinite(o.length))
        fail("cylinder radius and length must be positive");
      break;
    case Kind::Mesh:
      if (!(o.mesh_scale.minCoeff() > 0.0) || !o.mesh_scale.allFinite()) fail("mesh scale must be positive");
      break;
  }
  if (!o.X_IO.matrix().allFinite()) fail("pose is not finite");
}

void* indexAsUserData(std::size_t i) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(i)); }

}  // namespace

Obstacle Obstacle::box(std::string name, const Eigen::Vector3d& size, const Eigen::Isometry3d& X_IO) {
  Obstacle o;
  o.name = std::move(name);
  o.kind = Kind::Box;
  o.box_size = size;
  o.X_IO = X_IO;
  return o;
}

Obstacle Obstacle::sphere(std::string name, double radius, const Eigen::Isometry3d& X_IO) {
  Obstacle o;
  o.name = std::move(name);
  o.kind = Kind::Sphere;
  o.radius = radius;
  o.X_IO = X_IO;
  return o;
}

Obstacle Obstacle::cylinder(std::string name, double radius, double length, const Eigen::Isometry3d& X_IO) {
  Obstacle o;
  o.name = std::move(name);
  o.kind = Kind::Cylinder;
  o.radius = radius;
  o.length = length;
  o.X_IO = X_IO;
  return o;
}

Obstacle Obstacle::mesh(std::string name, std::string path, const Eigen::Vector3d& scale,
                        const Eigen::Isometry3d& X_IO) {
  Obstacle o;
  o.name = std::move(name);
  o.kind = Kind::Mesh;
  o.mesh_path = std::move(path);
  o.mesh_scale = scale;
  o.X_IO = X_IO;
  return o;
}

fcl::AABBd ShapeBound::worldBox(const Eigen::Isometry3d& X_WG, double margin) const {
  const Eigen::Matrix3d& R = X_WG.linear();
  Eigen::Vector3d c = X_WG.translation();
  Eigen::Vector3d h = half_extent;  // a sphere's box whatever the rotation
  if (kind == Kind::Cylinder) {
    // Extent along world axis i of a disc of radius r with unit normal a: r sqrt(1 - a_i^2);
    // plus the half length projected on that axis.
    const Eigen::Vector3d a = R.col(2);
    for (int i = 0; i < 3; ++i)
      h(i) = half_extent.x() * std::sqrt(std::max(0.0, 1.0 - a(i) * a(i))) + half_extent.z() * std::abs(a(i));
  } else if (kind == Kind::Box || kind == Kind::Mesh) {
    c += R * center;
    h = R.cwiseAbs() * half_extent;
  }
  h.array() += margin;
  return fcl::AABBd(c - h, c + h);
}

PlacedObject::PlacedObject(std::shared_ptr<fcl::CollisionGeometryd> geometry, const ShapeBound& bound)
    : fcl::CollisionObjectd(std::move(geometry)), bound_(bound) {
  place(Eigen::Isometry3d::Identity(), 0.0);
}

void PlacedObject::place(const Eigen::Isometry3d& X_WG, double margin) {
  setTransform(X_WG);
  aabb = bound_.worldBox(X_WG, margin);
}

CollisionWorld::CollisionWorld(const RobotModel& model, std::vector<Obstacle> obstacles,
                               const CollisionWorldOptions& options)
    : model_(&model),
      padding_(options.padding_m),
      obstacles_(std::move(obstacles)),
      environment_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()) {
  if (!(padding_ >= 0.0) || !std::isfinite(padding_))
    throw std::invalid_argument("collision padding must be a finite length >= 0 m, got " + std::to_string(padding_));
  MeshCache meshes;

  for (int b = 0; b < model.numBodies(); ++b)
    for (const CollisionShape& s : model.body(b).shapes) {
      const BuiltShape built = buildShape(ShapeParams{s.kind, s.box_size, s.radius, s.length, s.mesh_path, s.mesh_scale},
                                          meshes, "link \"" + s.link + "\" (" + model.source() + ")");
      robot_.push_back(RobotGeometry{b, s.link, s.X_BG});
      robot_objects_.emplace_back(built.geometry, built.bound);
    }

  obstacle_objects_.reserve(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    checkObstacle(o);
    const BuiltShape built = buildShape(ShapeParams{o.kind, o.box_size, o.radius, o.length, o.mesh_path, o.mesh_scale},
                                        meshes, "obstacle \"" + o.name + "\"");
    obstacle_objects_.emplace_back(built.geometry, built.bound);
    obstacle_objects_.back().place(o.X_IO, 0.0);
    obstacle_objects_.back().setUserData(indexAsUserData(i));
  }
  std::vector<fcl::CollisionObjectd*> registered;
  for (PlacedObject& o : obstacle_objects_) registered.push_back(&o);
  environment_->registerObjects(registered);
  environment_->setup();

  // Disabled pairs: validate the link names, then compare shapes by the link they came from.
  const std::string file = options.input_file.empty() ? model.source() : options.input_file;
  for (std::size_t i = 0; i < options.disabled_pairs.size(); ++i) {
    const std::string* names[2] = {&options.disabled_pairs[i].first, &options.disabled_pairs[i].second};
    for (int k = 0; k < 2; ++k)
      if (!model.findFrame(*names[k]))
        throw InputError(file, options.disabled_pairs_place + "/" + std::to_string(i) + "/" + std::to_string(k),
                         "no link \"" + *names[k] + "\" in robot \"" + model.name() + "\" (links: " +
                             joinNames(model.frameNames()) + ")");
  }
  const auto disabled = [&](const std::string& a, const std::string& b) {
    for (const auto& [x, y] : options.disabled_pairs)
      if ((x == a && y == b) || (x == b && y == a)) return true;
    return false;
  };
  for (std::size_t a = 0; a < robot_.size(); ++a)
    for (std::size_t b = a + 1; b < robot_.size(); ++b) {
      const int ba = robot_[a].body, bb = robot_[b].body;
      if (ba == bb) continue;
      if (model.body(ba).parent == bb || model.body(bb).parent == ba) continue;
      if (disabled(robot_[a].link, robot_[b].link)) continue;
      self_pairs_.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
}

CollisionWorkspace::CollisionWorkspace(const CollisionWorld& world)
    : dynamics(world.model()), robot(world.robotPrototypes()) {}

}  // namespace rnsplan
