// What every task search takes and reports, whichever planner runs it (planners/rns_planner:
// OMPL control planners; planners/steered_planner: the steered bidirectional search): the
// problem, the seed, the budget in work and the wall-clock safety cap, and the progress
// callback; and the OMPL glue both adaptations share (real-vector states <-> Eigen, the
// budgeted termination condition).
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>

#include "planners/rns_system.hpp"
#include "planners/task_goal.hpp"

namespace rnsplan {

struct SearchProgress {
  std::uint64_t propagations = 0;   // work so far: RK4 steps of the field
  double best_goal_distance = 0.0;  // normalized (<= 1 is inside the tolerance)
  double elapsed_s = 0.0;
};

struct SearchRequest {
  const RnsSystem* system = nullptr;
  const TaskGoal* goal = nullptr;
  // Collision test of a full configuration (base placed by the caller's convention).
  std::function<bool(const Eigen::VectorXd& q_full)> collision_free;
  std::uint32_t seed = 1;
  std::uint64_t max_work = 400000;  // RK4 steps of the field; ends the search deterministically
  double time_limit_s = 10.0;       // safety cap; the result flags it when it fires
  double step = 0.01;  // largest point displacement between collision checks, m
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const SearchProgress&)> progress;  // called about once per second
};

// How a search ended, besides its solution.
struct SearchEnd {
  bool time_cap_hit = false;
  bool interrupted = false;
};

inline Eigen::VectorXd toEigen(const ompl::base::State* s, int n) {
  return Eigen::Map<const Eigen::VectorXd>(s->as<ompl::base::RealVectorStateSpace::StateType>()->values, n);
}

inline void fromEigen(const Eigen::VectorXd& x, ompl::base::State* s) {
  auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
  for (Eigen::Index i = 0; i < x.size(); ++i) v->values[i] = x(i);
}

// The termination condition of a search started at t0: interrupted, or `done()`, or past the
// wall-clock cap, or work() >= req.max_work; calls req.progress about once per second. `end`
// records an interrupt or the cap. The references must outlive the condition.
inline ompl::base::PlannerTerminationCondition budgetedTermination(const SearchRequest& req,
                                                                   std::chrono::steady_clock::time_point t0,
                                                                   const std::uint64_t& work, const double& best_goal,
                                                                   std::function<bool()> done, SearchEnd& end) {
  auto last_report = std::make_shared<std::chrono::steady_clock::time_point>(t0);
  return ompl::base::PlannerTerminationCondition([&req, t0, &work, &best_goal, done, &end, last_report] {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - t0).count();
    if (req.progress && std::chrono::duration<double>(now - *last_report).count() >= 1.0) {
      *last_report = now;
      req.progress(SearchProgress{work, best_goal, elapsed});
    }
    if (req.interrupt && req.interrupt->load()) return end.interrupted = true;
    if (done && done()) return true;
    if (elapsed > req.time_limit_s) return end.time_cap_hit = true;
    return work >= req.max_work;
  });
}

}  // namespace rnsplan
