// Plans one task in the Reaction Null-Space with an ompl::control planner (RRT, SST, KPIECE1,
// EST, PDST): state = driven + compensating joints, control = a steering law of RnsSystem,
// propagation = RK4 of the reactionless rates, validity = joint limits + the caller's
// collision test. The search budget is counted in propagation steps, so a seed reproduces the same tree; the wall-clock limit is
// only a safety cap that the result flags when it fires.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "planners/search_request.hpp"

namespace rnsplan {

struct TaskPlanRequest : SearchRequest {
  Eigen::VectorXd start;  // state joints (RnsSystem::stateJoints)
  PlannerAlgorithm algorithm = PlannerAlgorithm::Rrt;
};

// One segment of the found path: the steering law and how many steps it was applied.
struct SteeringSegment {
  Eigen::VectorXd control;  // [target (n_d); mode], mode >= 0.5: task controller
  unsigned steps = 0;
};

struct TaskPlanResult {
  bool solved = false;
  std::string reason;  // when not solved
  bool time_cap_hit = false;
  bool interrupted = false;
  double planning_time_s = 0.0;
  std::uint64_t propagations = 0;
  std::vector<SteeringSegment> segments;  // from the start; empty when it already satisfies the goal
};

TaskPlanResult planTask(const TaskPlanRequest& request);

// The velocity field of one steering control at q_d (shared by the planner's propagation and
// the re-integration of the found path, so both follow the same ODE).
Eigen::VectorXd steeringVelocity(const RnsSystem& system, RnsScratch& scratch, const TaskGoal& goal,
                                 const Eigen::VectorXd& control, const Eigen::VectorXd& state,
                                 double step);

}  // namespace rnsplan
