// Collision and clearance queries of a CollisionWorld at one robot configuration, FCL-style
// request/result structs. Each query runs forward kinematics in the caller's CollisionWorkspace
// and places every robot shape at X_IG = X_IB X_0B(q) X_BG (frames in collision_world.hpp).
//
// The base pose is given either directly (X_IB) or the free-floating way (FreeFloatingBase:
// attitude R_IB and the fixed inertial position r_IG of the system CoM, from which the base
// position p_IB = r_IG - R_IB c(q) follows, PHYSICS.md sec. 1). Planners use the second: the
// base translates whenever the arm moves, so a check with a fixed base position is wrong.
//
// Exactness. With padding p = 0 a pair collides when FCL's narrowphase (fcl::collide) reports
// contact; with p > 0, when FCL's distance between the two shapes (fcl::distance) is < p. This
// is a distance query, not an inflated shape, so box corners are not rounded off and the margin
// is exact. The broadphase only culls pairs whose AABBs, grown by p, do not overlap: it never
// changes an answer. Distances are FCL 0.7's: closed forms for sphere-sphere, sphere-box and
// sphere-cylinder, libccd GJK otherwise (tolerance about 1e-6 m). Clearance of a penetrating
// pair is minus FCL's penetration depth (libccd EPA) for primitive pairs and 0 for pairs with a
// mesh (FCL 0.7 gives no reliable depth for meshes). A mesh is a triangle surface: a shape
// entirely inside a closed mesh does not touch it.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"

namespace rnsplan {

// Base placement of a free-floating robot whose system CoM stays at r_IG.
struct FreeFloatingBase {
  Eigen::Matrix3d R_IB = Eigen::Matrix3d::Identity();  // base attitude in the inertial frame
  Eigen::Vector3d r_IG = Eigen::Vector3d::Zero();      // system CoM in the inertial frame, m
};

// X_IB = (R_IB, r_IG - R_IB c(q)). Runs forwardKinematics and compositeInertias into ws.
Eigen::Isometry3d freeFloatingBasePose(const RobotModel& model, Workspace& ws, const FreeFloatingBase& base,
                                       const Eigen::VectorXd& q);

// Two collision elements, by name.
struct CollisionPair {
  std::string link;        // URDF link of the robot shape
  std::string other;       // URDF link of the second robot shape, or the obstacle's name
  bool obstacle = false;   // other is an obstacle
};

struct CollisionRequest {
  bool self = true;             // check robot self pairs (selfPairs())
  bool environment = true;      // check robot shapes against the obstacles
  std::size_t max_pairs = 1;    // stop after this many colliding pairs (>= 1)
};

struct CollisionResult {
  bool collision = false;
  std::vector<CollisionPair> pairs;  // the colliding pairs found, at most max_pairs, self pairs first
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();  // base pose the query used
};

struct ClearanceRequest {
  bool self = true;
  bool environment = true;
};

struct ClearanceResult {
  // Minimum distance over the checked pairs, m; <= 0 when some pair penetrates; +infinity when
  // there is no pair to check (then pair is empty).
  double distance = std::numeric_limits<double>::infinity();
  CollisionPair pair;  // a pair at that distance
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
};

// True when some checked pair is closer than world.padding() (or touches, when it is 0). q has
// size n (rad or m); std::invalid_argument otherwise. result is overwritten.
bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
                 const Eigen::VectorXd& q, const CollisionRequest& request, CollisionResult& result);
bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const FreeFloatingBase& base,
                 const Eigen::VectorXd& q, const CollisionRequest& request, CollisionResult& result);
// Default request, stops at the first colliding pair: the planners' validity check.
bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
                 const Eigen::VectorXd& q);
bool inCollision(const CollisionWorld& world, CollisionWorkspace& ws, const FreeFloatingBase& base,
                 const Eigen::VectorXd& q);

// Minimum distance over the checked pairs (padding not subtracted), also left in
// result.distance. Agrees with inCollision: collision iff distance < padding (up to the GJK
// tolerance), except that touching shapes at padding 0 may go either way.
double clearance(const CollisionWorld& world, CollisionWorkspace& ws, const Eigen::Isometry3d& X_IB,
                 const Eigen::VectorXd& q, const ClearanceRequest& request, ClearanceResult& result);
double clearance(const CollisionWorld& world, CollisionWorkspace& ws, const FreeFloatingBase& base,
                 const Eigen::VectorXd& q, const ClearanceRequest& request, ClearanceResult& result);

// A shape that holds a point, and how deep the point lies below its surface (m, >= 0).
struct ShapeHoldingPoint {
  std::string name;       // the obstacle's name, or the URDF link of the robot shape
  bool obstacle = false;
  double depth = 0.0;
};

// The shapes that hold the point p_I (inertial frame, m): every primitive obstacle when
// `obstacles`, and the robot shapes on `bodies` placed at X_IB and q. FCL signed distance of a
// point-sized sphere; meshes are skipped (FCL's mesh distance is to the surface, inside or out).
std::vector<ShapeHoldingPoint> shapesHoldingPoint(const CollisionWorld& world, CollisionWorkspace& ws,
                                                  const Eigen::Isometry3d& X_IB, const Eigen::VectorXd& q,
                                                  const Eigen::Vector3d& p_I, bool obstacles,
                                                  const std::vector<int>& bodies);

// Whether placing the origin of link frame frame_index at p_I (inertial) makes its body's
// collision shapes overlap an obstacle or the base, whatever the joints: the frame's origin
// lies inside its own shapes, and p_I inside an obstacle, or inside a base shape that is
// checked against that body deeper than the base can move while the CoM stays fixed (from its
// pose X_IB at q). Names the shape ("obstacle \"box\""), or nullopt.
std::optional<std::string> shapeAtFramePoint(const CollisionWorld& world, const Eigen::Isometry3d& X_IB,
                                             const Eigen::VectorXd& q, int frame_index, const Eigen::Vector3d& p_I);

// Joint values drawn uniformly within the joint limits (continuous joints: one turn, [-pi, pi]);
// q is resized to the model's joints.
void sampleConfiguration(const RobotModel& model, std::mt19937& random, Eigen::VectorXd& q);

// Why bodies a and b count as neighbours although neither is the other's parent: one is the
// grandchild of the other through a body without collision shapes (a frame between two joints,
// as MoveIt's Setup Assistant treats links without geometry); nullopt otherwise.
std::optional<std::string> neighboursAcrossShapelessBody(const RobotModel& model, int a, int b);

// Configurations drawn by touchingByDesign.
inline constexpr int kDesignSamples = 64;

// Why a colliding self pair touches by design, so that robot.disabled_collisions may accept it,
// or nullopt: its links are on bodies that are neighbours across a body without collision
// shapes (a frame between two joints), or the pair collides in each of kDesignSamples
// configurations drawn uniformly within the joint limits (continuous joints: one turn; fixed
// seed), the base at X_IB.
std::optional<std::string> touchingByDesign(const CollisionWorld& world, const Eigen::Isometry3d& X_IB,
                                            const CollisionPair& pair);

}  // namespace rnsplan
