// Mission orchestration: the scene and start state from a Mission, each task planned in order
// in the Reaction Null-Space (each starting where the previous one ended, at rest), the found
// paths re-integrated with attitude drift correction, timed, sampled, and measured (attitude
// error, clearance, goal errors, the joint-space baseline). Returns values; never prints.
#pragma once

#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "mission/mission.hpp"
#include "model/robot_model.hpp"
#include "model/srdf.hpp"
#include "planners/rns_planner.hpp"
#include "trajectory/sample_limits.hpp"
#include "trajectory/trajectory.hpp"

namespace rnsplan {

// Everything a mission needs that is built once from its files.
struct MissionScene {
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const CollisionWorld> world;
  Eigen::VectorXd q_start;              // full configuration at t = 0
  Eigen::Isometry3d X_IB_start;         // base pose at t = 0
  Eigen::Vector3d r_IG;                 // system CoM, inertial frame: fixed for all time
  std::vector<int> wheels;              // joint indices of the mission's reaction wheels
  std::vector<int> compensators;        // joint indices of reaction.compensators
  double compensator_condition = INFINITY;  // cond(Hbar_c) of the compensators at the start
  // The SRDF whose disable_collisions the world uses (robot.srdf, or the one beside the URDF;
  // empty: none) and its entries, with /robot/disabled_collisions added to the world as well.
  std::string srdf_path;
  std::vector<DisabledCollision> srdf_disabled;
};

// Loads the URDF, checks the mission against it, builds the collision world, and checks the
// start state (limits, collision with clearance). Throws InputError naming the mission file.
MissionScene loadMissionScene(const Mission& mission);

// The system a task plans with: every joint but the wheels and the compensators is driven;
// the compensators compensate, and so do the wheels when with_wheels (otherwise they stay at
// their values in q). Bounds from the URDF limits; continuous joints get one turn either way
// of q, wheels turn freely. wheel_share: the price of wheel motion in the weighted RNS of
// RnsSystem::drivenField (INFINITY: the wheels absorb everything, "only").
RnsSystem taskSystem(const RobotModel& model, const MissionScene& scene, bool with_wheels, const Eigen::VectorXd& q,
                     double wheel_share = INFINITY);

// Necessary reachability of every link goal: the goal lies inside the sphere that the link's
// chain can sweep from its first moving joint (chain lengths, prismatic ranges, and the base's
// CoM-driven translation). Throws InputError naming /tasks/<i>/goal with the distances.
void checkGoalsReachable(const Mission& mission, const MissionScene& scene);

struct PlanOptions {
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const std::string& task, const SearchProgress&)> progress;
};

struct TaskReport {
  std::string name;
  bool solved = false;
  std::string reason;
  double planning_time_s = 0.0;
  double duration_s = 0.0;
  double start_s = 0.0, end_s = 0.0;
  std::uint64_t propagations = 0;
  bool time_cap_hit = false;
  int rns_dimension = 0, goal_dimension = 0;
  bool wheels_used = false;  // planned with the wheels compensating
  std::vector<std::string> moving_joints;  // the joints the task's plan moves (driven, then compensating)
  double attitude_error_rad = 0.0;           // plan's own integration over this task
  double baseline_attitude_error_rad = 0.0;  // direct joint interpolation start -> end
  double clearance_m = 0.0;
  GoalErrors goal_errors;
};

struct MissionPlan {
  bool solved = false;
  bool interrupted = false;
  std::uint32_t seed = 0;
  std::vector<TaskReport> tasks;
  Trajectory trajectory;
  std::optional<WheelSchedule> wheels;  // when the mission names reaction wheels
  double attitude_error_rad_max = 0.0;
  double clearance_m_min = 0.0;
  double wheel_speed_fraction_max = 0.0;
  double wheel_torque_fraction_max = 0.0;
  double task_position_error_m_max = 0.0;
  double task_orientation_error_rad_max = 0.0;
  double task_joint_error_rad_max = 0.0;
  double wheel_momentum_max = 0.0;    // largest |I_axial * speed| over wheels and samples, N m s
  double wheel_momentum_final = 0.0;  // the same at the last sample (zero at rest)
  double compensator_condition = INFINITY;
  // Peak fraction of every limit over the written samples (trajectory/sample_limits.hpp).
  SampleLimits limit_fractions;
};

MissionPlan planMission(const Mission& mission, const MissionScene& scene, const PlanOptions& options = {});

// report.json (SPEC.md "Outputs").
nlohmann::json reportJson(const Mission& mission, const MissionPlan& plan);

}  // namespace rnsplan
