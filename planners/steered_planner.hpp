// Plans one task by bidirectional search over the driven joints with the RNS steering function
// as the local planner (PHYSICS.md sec. 3): OMPL's geometric RRTConnect (Kuffner & LaValle 2000)
// whose motion validator steers between two configurations (rns_steering.hpp) and checks the
// steered path, as OMPL's Dubins and Reeds-Shepp spaces let geometric planners handle
// nonholonomic cars. The system is driftless, so a steered path run backwards is a valid
// motion: the goal tree grows from goal configurations (the goal's joint values, or inverse
// kinematics solutions of a link goal, sampled as the search goes) exactly as the start tree
// grows from the start. The found path is shortened by removing vertices whose neighbours can
// be steered to each other directly (OMPL's PathSimplifier::reduceVertices). Search work is
// counted in RK4 steps of the field, so a seed reproduces the same search; the wall-clock limit
// is a safety cap that the result flags when it fires.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planners/rns_steering.hpp"
#include "planners/search_request.hpp"

namespace rnsplan {

struct SteeredPlanRequest : SearchRequest {
  Eigen::VectorXd start;  // driven joints
};

struct SteeredPlanResult {
  bool solved = false;
  std::string reason;  // when not solved: what was tried and how close it came
  bool time_cap_hit = false;
  bool interrupted = false;
  double planning_time_s = 0.0;
  std::uint64_t work = 0;
  std::vector<SteeredPath> path;  // consecutive connections from the start; empty if already there
};

SteeredPlanResult planTaskSteered(const SteeredPlanRequest& request);

}  // namespace rnsplan
