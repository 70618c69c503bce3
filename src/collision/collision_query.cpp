// Collision and clearance queries: place the robot shapes, test self pairs (AABB cull, then
// narrowphase) and robot shapes against the environment's AABB tree.
#include "collision/collision_query.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "model/limits.hpp"

namespace rnsplan {
namespace {

// Keeps the environment's distance traversal visiting overlapping AABBs once a penetration
// (distance <= 0) is known, so that the deepest one is found: the traversal prunes boxes whose
// distance is not below the bound it is given, and overlapping boxes are at distance 0.
constexpr double kOverlapBound = 1e-300;

void checkJoints(const CollisionWorld& world, const Eigen::VectorXd& q) {
  if (q.size() != world.model().numJoints())
    throw std::invalid_argument("collision query: q has size " + std::to_string(q.size()) + ", robot \"" +
                                world.model().name() + "\" has " + std::to_string(world.model().numJoints()) +
                                " joints");
}

// Places every robot shape at X_IB X_0B X_BG with its AABB grown by margin. Needs
// forwardKinematics in ws.dynamics.
void placeRobot(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB, double margin) {
  const std::vector<RobotGeometry>& geometries = world.robotGeometries();
  for (std::size_t i = 0; i < geometries.size(); ++i)
    ws.robot[i].place(X_IB * bodyPoseInBase(ws.dynamics, geometries[i].body) * geometries[i].X_BG, margin);
}

bool isMesh(const fcl::CollisionObjectd& o) { return o.getObjectType() == fcl::OT_BVH; }

double unsignedDistance(CollisionWorkspace& ws, const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  ws.distance_request.enable_signed_distance = false;
  ws.distance_result.clear();
  return fcl::distance(&a, &b, ws.distance_request, ws.distance_result);
}

bool touching(CollisionWorkspace& ws, const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  ws.collision_result.clear();
  return fcl::collide(&a, &b, ws.collision_request, ws.collision_result) > 0;
}

// Whether the pair is closer than padding. FCL's distance is -1 for penetrating primitive
// pairs, but undefined for penetrating mesh pairs (a sphere-triangle overlap leaves it unset),
// so mesh pairs are tested for contact first.
bool pairCollides(CollisionWorkspace& ws, const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b,
                  double padding) {
  if (padding == 0.0) return touching(ws, a, b);
  if ((isMesh(a) || isMesh(b)) && touching(ws, a, b)) return true;
  return unsignedDistance(ws, a, b) < padding;
}

// Signed distance of the pair (see collision_query.hpp, "Exactness"). The unsigned query comes
// first because it uses FCL's closed forms; the signed one (GJK/EPA) only for the depth.
double pairDistance(CollisionWorkspace& ws, const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (isMesh(a) || isMesh(b)) return touching(ws, a, b) ? 0.0 : unsignedDistance(ws, a, b);
  const double d = unsignedDistance(ws, a, b);
  if (d >= 0.0) return d;
  ws.distance_request.enable_signed_distance = true;
  ws.distance_result.clear();
  return std::min(0.0, fcl::distance(&a, &b, ws.distance_request, ws.distance_result));
}

std::size_t obstacleIndex(const fcl::CollisionObjectd& o) {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(o.getUserData()));
}

// The obstacle of a (tree object, query object) pair from the environment manager.
const fcl::CollisionObjectd& obstacleOf(const fcl::CollisionObjectd* o1, const fcl::CollisionObjectd* o2,
                                        const fcl::CollisionObjectd* query) {
  return o1 == query ? *o2 : *o1;
}

CollisionPair selfPairName(const CollisionWorld& world, int a, int b) {
  return CollisionPair{world.robotGeometries()[a].link, world.robotGeometries()[b].link, false};
}

CollisionPair obstaclePairName(const CollisionWorld& world, int robot, std::size_t obstacle) {
  return CollisionPair{world.robotGeometries()[robot].link, world.obstacles()[obstacle].name, true};
}

// --- inCollision ----------------------------------------------------------------------------

struct Detection {
  const CollisionWorld& world;
  CollisionWorkspace& ws;
  const CollisionRequest& request;
  CollisionResult* result;  // null: stop at the first pair, record nothing
  int robot = 0;            // robot shape being queried against the environment
  bool done = false;

  // Notes a colliding pair; true when the query can stop.
  bool found(int a, std::size_t b, bool obstacle) {
    if (result) {
      result->collision = true;
      result->pairs.push_back(obstacle ? obstaclePairName(world, a, b) : selfPairName(world, a, static_cast<int>(b)));
      done = result->pairs.size() >= request.max_pairs;
    } else {
      done = true;
    }
    return done;
  }
};

bool environmentCollisionCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  Detection& d = *static_cast<Detection*>(data);
  const fcl::CollisionObjectd& obstacle = obstacleOf(o1, o2, &d.ws.robot[d.robot]);
  if (!pairCollides(d.ws, d.ws.robot[d.robot], obstacle, d.world.padding())) return false;
  return d.found(d.robot, obstacleIndex(obstacle), true);
}

// Needs forwardKinematics in ws.dynamics.
bool detect(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
            const CollisionRequest& request, CollisionResult* result) {
  if (request.max_pairs < 1) throw std::invalid_argument("CollisionRequest::max_pairs must be >= 1");
  if (result) {
    result->collision = false;
    result->pairs.clear();
    result->X_IB = X_IB;
  }
  const double padding = world.padding();
  placeRobot(world, ws, X_IB, padding);
  Detection detection{world, ws, request, result};
  if (request.self)
    for (const auto& [a, b] : world.selfPairs()) {
      const PlacedObject &oa = ws.robot[a], &ob = ws.robot[b];
      if (!oa.getAABB().overlap(ob.getAABB()) || !pairCollides(ws, oa, ob, padding)) continue;
      if (detection.found(a, static_cast<std::size_t>(b), false)) return true;
    }
  if (request.environment)
    for (std::size_t i = 0; i < ws.robot.size() && !detection.done; ++i) {
      detection.robot = static_cast<int>(i);
      world.environment().collide(&ws.robot[i], &detection, environmentCollisionCallback);
    }
  return result ? result->collision : detection.done;
}

// --- clearance ------------------------------------------------------------------------------

struct Nearest {
  CollisionWorkspace& ws;
  int robot = 0;  // robot shape being queried against the environment
  double distance = std::numeric_limits<double>::infinity();
  int best_robot = -1;
  std::size_t best_other = 0;
  bool best_is_obstacle = false;

  void offer(double d, int a, std::size_t b, bool obstacle) {
    if (d >= distance) return;
    distance = d;
    best_robot = a;
    best_other = b;
    best_is_obstacle = obstacle;
  }
};

bool environmentDistanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data, double& bound) {
  Nearest& n = *static_cast<Nearest*>(data);
  const fcl::CollisionObjectd& obstacle = obstacleOf(o1, o2, &n.ws.robot[n.robot]);
  n.offer(pairDistance(n.ws, n.ws.robot[n.robot], obstacle), n.robot, obstacleIndex(obstacle), true);
  bound = n.distance > 0.0 ? n.distance : kOverlapBound;
  return false;
}

// Needs forwardKinematics in ws.dynamics.
double nearest(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
               const ClearanceRequest& request, ClearanceResult& result) {
  placeRobot(world, ws, X_IB, 0.0);
  Nearest n{ws};
  if (request.self)
    for (const auto& [a, b] : world.selfPairs()) {
      const PlacedObject &oa = ws.robot[a], &ob = ws.robot[b];
      const double lower_bound = oa.getAABB().distance(ob.getAABB());
      if (lower_bound > 0.0 && lower_bound >= n.distance) continue;
      n.offer(pairDistance(ws, oa, ob), a, static_cast<std::size_t>(b), false);
    }
  if (request.environment)
    for (std::size_t i = 0; i < ws.robot.size(); ++i) {
      n.robot = static_cast<int>(i);
      world.environment().distance(&ws.robot[i], &n, environmentDistanceCallback);
    }
  result.distance = n.distance;
  result.X_IB = X_IB;
  if (n.best_robot < 0)
    result.pair = CollisionPair{};
  else if (n.best_is_obstacle)
    result.pair = obstaclePairName(world, n.best_robot, n.best_other);
  else
    result.pair = selfPairName(world, n.best_robot, static_cast<int>(n.best_other));
  return result.distance;
}

// Distance from p_W, a point inside the placed primitive o, to its surface, m (0 for meshes):
// the nearest face of a box, the sphere's radius less the distance to its centre, the nearer of
// a cylinder's mantle and caps.
double primitiveDepth(const fcl::CollisionObjectd& o, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = o.getTransform().inverse() * p_W;
  const fcl::CollisionGeometryd* g = o.collisionGeometry().get();
  if (const auto* box = dynamic_cast<const fcl::Boxd*>(g)) return (0.5 * box->side - p.cwiseAbs()).minCoeff();
  if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(g)) return sphere->radius - p.norm();
  if (const auto* cylinder = dynamic_cast<const fcl::Cylinderd*>(g))
    return std::min(cylinder->radius - p.head<2>().norm(), 0.5 * cylinder->lz - std::abs(p.z()));
  return 0.0;
}

// Largest distance the base can move while the CoM stays fixed, m: each body's CoM is within
// r_b of the base origin (its chain's joint offsets and prismatic ranges), so it moves by at
// most 2 r_b, and the base by the bodies' mass-weighted sum.
double baseShiftBound(const RobotModel& model) {
  std::vector<double> reach(static_cast<std::size_t>(model.numBodies()), 0.0);
  double shift = 0.0;
  for (int b = 1; b < model.numBodies(); ++b) {
    const Body& body = model.body(b);
    reach[b] = reach[body.parent] + body.X_PJ.translation().norm() +
               (body.joint_type == JointType::Prismatic ? std::max(std::abs(body.lower), std::abs(body.upper)) : 0.0);
    shift += body.inertia.mass / model.totalMass() * 2.0 * (reach[b] + body.inertia.com.norm());
  }
  return shift;
}

}  // namespace

Eigen::Isometry3d freeFloatingBasePose(const RobotModel& model, Workspace& ws, const FreeFloatingBase& base,
                                       const Eigen::VectorXd& q) {
  forwardKinematics(model, ws, q);
  compositeInertias(model, ws);
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
  X_IB.linear() = base.R_IB;
  X_IB.translation() = basePositionForCom(ws, base.R_IB, base.r_IG);
  return X_IB;
}

bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
                 const Eigen::VectorXd& q, const CollisionRequest& request, CollisionResult& result) {
  checkJoints(world, q);
  forwardKinematics(world.model(), ws.dynamics, q);
  return detect(world, ws, X_IB, request, &result);
}

bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const FreeFloatingBase& base,
                 const Eigen::VectorXd& q, const CollisionRequest& request, CollisionResult& result) {
  checkJoints(world, q);
  return detect(world, ws, freeFloatingBasePose(world.model(), ws.dynamics, base, q), request, &result);
}

bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
                 const Eigen::VectorXd& q) {
  checkJoints(world, q);
  forwardKinematics(world.model(), ws.dynamics, q);
  return detect(world, ws, X_IB, CollisionRequest{}, nullptr);
}

bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const FreeFloatingBase& base,
                 const Eigen::VectorXd& q) {
  checkJoints(world, q);
  return detect(world, ws, freeFloatingBasePose(world.model(), ws.dynamics, base, q), CollisionRequest{}, nullptr);
}

double clearance(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
                 const Eigen::VectorXd& q, const ClearanceRequest& request, ClearanceResult& result) {
  checkJoints(world, q);
  forwardKinematics(world.model(), ws.dynamics, q);
  return nearest(world, ws, X_IB, request, result);
}

double clearance(const CollisionWorld& world, CollisionWorkspace& ws, const FreeFloatingBase& base,
                 const Eigen::VectorXd& q, const ClearanceRequest& request, ClearanceResult& result) {
  checkJoints(world, q);
  return nearest(world, ws, freeFloatingBasePose(world.model(), ws.dynamics, base, q), request, result);
}

std::vector<ShapeHoldingPoint> shapesHoldingPoint(const CollisionWorld& world, CollisionWorkspace& ws,
                                                  const Eigen::Isometry3d& X_IB, const Eigen::VectorXd& q,
                                                  const Eigen::Vector3d& p_I, bool obstacles,
                                                  const std::vector<int>& bodies) {
  // The smallest shape size limits.hpp allows: inside to within 1e-6 m. FCL's unsigned distance
  // of a sphere to a primitive is closed-form and -1 on overlap; its signed one (libccd EPA)
  // does not terminate on so small a sphere.
  constexpr double kPointRadius = 1e-6;
  checkJoints(world, q);
  forwardKinematics(world.model(), ws.dynamics, q);
  placeRobot(world, ws, X_IB, 0.0);
  Eigen::Isometry3d X_IP = Eigen::Isometry3d::Identity();
  X_IP.translation() = p_I;
  const fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(kPointRadius), X_IP);
  std::vector<ShapeHoldingPoint> out;
  const auto offer = [&](const fcl::CollisionObjectd& shape, const std::string& name, bool obstacle) {
    if (isMesh(shape) || unsignedDistance(ws, point, shape) >= 0.0) return;
    out.push_back(ShapeHoldingPoint{name, obstacle, primitiveDepth(shape, p_I)});
  };
  if (obstacles) {
    std::vector<fcl::CollisionObjectd*> objects;
    world.environment().getObjects(objects);
    for (const fcl::CollisionObjectd* o : objects) offer(*o, world.obstacles()[obstacleIndex(*o)].name, true);
  }
  for (std::size_t i = 0; i < world.robotGeometries().size(); ++i)
    if (std::find(bodies.begin(), bodies.end(), world.robotGeometries()[i].body) != bodies.end())
      offer(ws.robot[i], world.robotGeometries()[i].link, false);
  return out;
}

std::optional<std::string> shapeAtFramePoint(const CollisionWorld& world, const Eigen::Isometry3d& X_IB,
                                             const Eigen::VectorXd& q, int frame_index, const Eigen::Vector3d& p_I) {
  const Frame& frame = world.model().frames()[frame_index];
  CollisionWorkspace cws(world);
  forwardKinematics(world.model(), cws.dynamics, q);
  const Eigen::Vector3d p_frame = X_IB * (bodyPoseInBase(cws.dynamics, frame.body) * frame.X_BF).translation();
  if (shapesHoldingPoint(world, cws, X_IB, q, p_frame, false, {frame.body}).empty())
    return std::nullopt;
  const auto checked_with_frame_body = [&](const std::string& base_link) {
    const std::vector<RobotGeometry>& g = world.robotGeometries();
    for (const auto& [a, b] : world.selfPairs())
      if ((g[a].body == 0 && g[a].link == base_link && g[b].body == frame.body) ||
          (g[b].body == 0 && g[b].link == base_link && g[a].body == frame.body))
        return true;
    return false;
  };
  const double shift = baseShiftBound(world.model());
  for (const ShapeHoldingPoint& s : shapesHoldingPoint(world, cws, X_IB, q, p_I, true, {0})) {
    if (s.obstacle) return "obstacle \"" + s.name + "\"";
    if (s.depth > shift && checked_with_frame_body(s.name))
      return "the base (link \"" + s.name + "\", " + rnsplan::shortNumber(s.depth) + " m deep, more than the " +
             rnsplan::shortNumber(shift) + " m the base can move)";
  }
  return std::nullopt;
}

void sampleConfiguration(const RobotModel& model, std::mt19937& random, Eigen::VectorXd& q) {
  q.resize(model.numJoints());
  for (int j = 0; j < model.numJoints(); ++j) {
    const Body& body = model.jointBody(j);
    const bool bounded = std::isfinite(body.lower) && std::isfinite(body.upper);
    q(j) = std::uniform_real_distribution<double>(bounded ? body.lower : -M_PI, bounded ? body.upper : M_PI)(random);
  }
}

std::optional<std::string> neighboursAcrossShapelessBody(const RobotModel& model, int a, int b) {
  for (const auto& [child, grandparent] : {std::pair{a, b}, std::pair{b, a}}) {
    if (child == 0 || model.body(child).parent == 0) continue;
    const int middle = model.body(child).parent;
    if (model.body(middle).parent == grandparent && model.body(middle).shapes.empty())
      return "neighbours across link \"" + model.body(middle).name + "\", which has no collision shape";
  }
  return std::nullopt;
}

std::optional<std::string> touchingByDesign(const CollisionWorld& world, const Eigen::Isometry3d& X_IB,
                                            const CollisionPair& pair) {
  const RobotModel& model = world.model();
  const int a = model.frames()[*model.findFrame(pair.link)].body, b = model.frames()[*model.findFrame(pair.other)].body;
  if (auto why = neighboursAcrossShapelessBody(model, a, b)) return why;
  std::mt19937 random(1);
  CollisionWorkspace ws(world);
  CollisionRequest request;
  request.max_pairs = std::numeric_limits<std::size_t>::max();
  CollisionResult result;
  Eigen::VectorXd q;
  for (int k = 0; k < kDesignSamples; ++k) {
    sampleConfiguration(model, random, q);
    inCollision(world, ws, X_IB, q, request, result);
    const bool hit = std::any_of(result.pairs.begin(), result.pairs.end(), [&](const CollisionPair& p) {
      return !p.obstacle && ((p.link == pair.link && p.other == pair.other) || (p.link == pair.other && p.other == pair.link));
    });
    if (!hit) return std::nullopt;
  }
  return "colliding in all " + std::to_string(kDesignSamples) + " configurations sampled within the joint limits";
}

}  // namespace rnsplan
