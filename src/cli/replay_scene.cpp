// The animated scene of a plan and its glTF export (replay_scene.hpp), with TinyGLTF (Debian
// libtinygltf-dev) for the glTF 2.0 format and FCL's tessellation of boxes, spheres, cylinders.
#include "cli/replay_scene.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/geometric_shape_to_BVH_model.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <tuple>

#include "collision/collision_query.hpp"
#include "collision/stl_mesh.hpp"
#include "dynamics/kinematics.hpp"

namespace rnsplan::cli {
namespace {

const Eigen::Vector3d kBaseColour(0.553, 0.635, 0.733);   // #8da2bb: the base and the wheels inside it
const Eigen::Vector3d kArmColour(1.0, 0.549, 0.102);      // #ff8c1a: every other body, what moves
const Eigen::Vector3d kObstacleColour(0.706, 0.706, 0.706);  // #b4b4b4

ReplayShape fromShape(int body, CollisionShape::Kind kind, const Eigen::Vector3d& box, double radius, double length,
                      const std::string& mesh_path, const Eigen::Vector3d& scale, const Eigen::Isometry3d& X,
                      const Eigen::Vector3d& colour) {
  ReplayShape s{body, kind, box, radius, length, {}, X, colour};
  if (kind == CollisionShape::Kind::Mesh)
    for (const Eigen::Vector3d& p : readStl(mesh_path).vertices) s.mesh_vertices.push_back(p.cwiseProduct(scale));
  return s;
}

// Triangle soup of a shape in its own frame: FCL's tessellation of the primitives.
std::vector<Eigen::Vector3d> triangles(const ReplayShape& s) {
  if (s.kind == CollisionShape::Kind::Mesh) return s.mesh_vertices;
  fcl::BVHModel<fcl::OBBRSSd> model;
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  switch (s.kind) {
    case CollisionShape::Kind::Box:
      fcl::generateBVHModel(model, fcl::Boxd(s.box_size), identity);
      break;
    case CollisionShape::Kind::Sphere:
      fcl::generateBVHModel(model, fcl::Sphered(s.radius), identity, 24u, 12u);
      break;
    case CollisionShape::Kind::Cylinder:
      fcl::generateBVHModel(model, fcl::Cylinderd(s.radius, s.length), identity, 24u, 1u);
      break;
    case CollisionShape::Kind::Mesh:
      break;
  }
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < model.num_tris; ++k)
    for (int i = 0; i < 3; ++i) out.push_back(model.vertices[model.tri_indices[k][i]]);
  return out;
}

// Appends floats to the one buffer (4-byte aligned) and adds a view and an accessor over them.
int addAccessor(tinygltf::Model& gltf, const std::vector<float>& values, int type, int components,
                bool with_bounds) {
  std::vector<unsigned char>& data = gltf.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = values.size() * sizeof(float);
  data.resize(data.size() + view.byteLength);
  std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
  gltf.bufferViews.push_back(view);
  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(gltf.bufferViews.size()) - 1;
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.count = values.size() / components;
  accessor.type = type;
  if (with_bounds) {  // required for positions and animation inputs
    accessor.minValues.assign(components, INFINITY);
    accessor.maxValues.assign(components, -INFINITY);
    for (std::size_t k = 0; k < values.size(); ++k) {
      accessor.minValues[k % components] = std::min<double>(accessor.minValues[k % components], values[k]);
      accessor.maxValues[k % components] = std::max<double>(accessor.maxValues[k % components], values[k]);
    }
  }
  gltf.accessors.push_back(accessor);
  return static_cast<int>(gltf.accessors.size()) - 1;
}

void setNodePose(tinygltf::Node& node, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  node.translation = {X.translation().x(), X.translation().y(), X.translation().z()};
  node.rotation = {q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

ReplayScene replayScene(const PlanFolder& plan, std::size_t max_frames) {
  const RobotModel& model = *plan.scene.model;
  const Trajectory& tr = plan.file.trajectory;
  ReplayScene scene;
  scene.mission = plan.mission.name;
  scene.tolerance = plan.mission.reaction.attitude_tolerance_rad;
  scene.bodies = model.numBodies();
  scene.tasks = tr.tasks;
  for (int b = 0; b < model.numBodies(); ++b) {
    const auto& wheels = plan.scene.wheels;
    const bool wheel = b > 0 && std::find(wheels.begin(), wheels.end(), b - 1) != wheels.end();
    for (const CollisionShape& c : model.body(b).shapes)
      scene.shapes.push_back(fromShape(b, c.kind, c.box_size, c.radius, c.length, c.mesh_path, c.mesh_scale, c.X_BG,
                                       b == 0 || wheel ? kBaseColour : kArmColour));
  }
  for (const Obstacle& o : plan.scene.world->obstacles())
    scene.shapes.push_back(
        fromShape(-1, o.kind, o.box_size, o.radius, o.length, o.mesh_path, o.mesh_scale, o.X_IO, kObstacleColour));
  Workspace ws(model);
  for (std::size_t i : drawnSamples(tr.samples.size(), max_frames)) {
    const TrajectorySample& sample = tr.samples[i];
    const Eigen::Isometry3d X_IB =
        freeFloatingBasePose(model, ws, FreeFloatingBase{sample.q_IB.toRotationMatrix(), plan.scene.r_IG}, sample.q);
    std::vector<Eigen::Isometry3d> frame;
    for (int b = 0; b < model.numBodies(); ++b) frame.push_back(X_IB * bodyPoseInBase(ws, b));
    scene.t.push_back(sample.t);
    scene.attitude_error.push_back(attitudeError(plan, sample));
    scene.poses.push_back(std::move(frame));
  }
  return scene;
}

std::string hexColour(const Eigen::Vector3d& rgb) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(255 * rgb.x())),
                static_cast<int>(std::lround(255 * rgb.y())), static_cast<int>(std::lround(255 * rgb.z())));
  return text;
}

std::string sceneGlb(const ReplayScene& scene) {
  tinygltf::Model gltf;
  gltf.asset.version = "2.0";
  gltf.asset.generator = "rnsplan replay " RNSPLAN_VERSION;
  gltf.buffers.resize(1);
  gltf.scenes.resize(1);
  gltf.defaultScene = 0;
  for (const Eigen::Vector3d& colour : {kBaseColour, kArmColour, kObstacleColour}) {
    tinygltf::Material m;
    m.pbrMetallicRoughness.baseColorFactor = {colour.x(), colour.y(), colour.z(), 1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.doubleSided = true;
    gltf.materials.push_back(m);
  }
  // One node per body, at its pose in the first frame, animated below.
  for (int b = 0; b < scene.bodies; ++b) {
    tinygltf::Node node;
    node.name = "body " + std::to_string(b);
    setNodePose(node, scene.poses.front()[b]);
    gltf.nodes.push_back(node);
    gltf.scenes[0].nodes.push_back(b);
  }
  for (const ReplayShape& s : scene.shapes) {
    std::vector<float> positions;
    for (const Eigen::Vector3d& p : triangles(s))
      for (int i = 0; i < 3; ++i) positions.push_back(static_cast<float>(p(i)));
    if (positions.empty()) continue;
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = addAccessor(gltf, positions, TINYGLTF_TYPE_VEC3, 3, true);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = s.body < 0 ? 2 : s.colour == kBaseColour ? 0 : 1;
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(primitive);
    gltf.meshes.push_back(mesh);
    tinygltf::Node node;
    node.mesh = static_cast<int>(gltf.meshes.size()) - 1;
    setNodePose(node, s.X);
    gltf.nodes.push_back(node);
    const int index = static_cast<int>(gltf.nodes.size()) - 1;
    if (s.body < 0)
      gltf.scenes[0].nodes.push_back(index);
    else
      gltf.nodes[s.body].children.push_back(index);
  }
  // The motion: linear translation and rotation samplers per body over the frame times.
  tinygltf::Animation animation;
  animation.name = scene.mission;
  std::vector<float> times(scene.t.begin(), scene.t.end());
  const int input = addAccessor(gltf, times, TINYGLTF_TYPE_SCALAR, 1, true);
  for (int b = 0; b < scene.bodies; ++b) {
    std::vector<float> translation, rotation;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (std::size_t k = 0; k < scene.poses.size(); ++k) {
      const Eigen::Isometry3d& X = scene.poses[k][b];
      Eigen::Quaterniond q(X.linear());
      if (k > 0 && q.dot(previous) < 0) q.coeffs() *= -1.0;  // the short way between frames
      previous = q;
      for (int i = 0; i < 3; ++i) translation.push_back(static_cast<float>(X.translation()(i)));
      for (double c : {q.x(), q.y(), q.z(), q.w()}) rotation.push_back(static_cast<float>(c));
    }
    for (const auto& [path, values, type, components] :
         {std::tuple{"translation", &translation, TINYGLTF_TYPE_VEC3, 3}, std::tuple{"rotation", &rotation, TINYGLTF_TYPE_VEC4, 4}}) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = addAccessor(gltf, *values, type, components, false);
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
      channel.target_node = b;
      channel.target_path = path;
      animation.channels.push_back(channel);
    }
  }
  gltf.animations.push_back(animation);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&gltf, out, false, true)) throw std::runtime_error("glTF: the writer failed");
  return out.str();
}

}  // namespace rnsplan::cli
