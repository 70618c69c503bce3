// OMPL adaptation of the RNS control system: state space, steering control samplers, the RK4
// propagator, goal region, validity checker and the budgeted termination condition.
#include "planners/rns_planner.hpp"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace rnsplan {
namespace {

// Steering mix: the share of controls that run the task controller, and of random targets
// among the directed ones (the rest steer at the planner's sample, "pseudo-velocity").
constexpr double kGoalControlShare = 0.15;
constexpr double kRandomTargetShare = 0.2;
// Longest extension, m of point displacement; a task controller may run this many times longer.
constexpr double kExtensionLength = 0.4;
constexpr unsigned kGoalExtensionFactor = 4;
// Rate of the steering laws' final exponential convergence, per step.
constexpr double kGainPerStep = 0.5;

// A control is [target of the driven joints (na); mode].
Eigen::VectorXd controlToEigen(const oc::Control* c, int na) {
  const auto* v = c->as<oc::RealVectorControlSpace::ControlType>();
  return Eigen::Map<const Eigen::VectorXd>(v->values, na + 1);
}

// Shared state of one planning run: counters, scratch, and the problem. n: state size;
// na: driven joints (the first na state entries).
struct Context {
  const TaskPlanRequest& req;
  int n, na;
  RnsScratch scratch;
  std::uint64_t propagations = 0;
  double best_goal = INFINITY;
  explicit Context(const TaskPlanRequest& r)
      : req(r), n(r.system->stateSize()), na(r.system->numDriven()), scratch(r.system->model()) {}
};

// Joint space of the state, with distances and projections over the driven joints only: the
// compensators' positions follow from the path (wheel angles grow without bound) and say
// nothing about where the tree should grow.
class StateSpace : public ob::RealVectorStateSpace {
 public:
  StateSpace(int n, int na) : ob::RealVectorStateSpace(n), na_(na) {}
  double distance(const ob::State* a, const ob::State* b) const override {
    const double* x = a->as<StateType>()->values;
    const double* y = b->as<StateType>()->values;
    double d = 0.0;
    for (int i = 0; i < na_; ++i) d += (x[i] - y[i]) * (x[i] - y[i]);
    return std::sqrt(d);
  }
  void registerProjections() override {
    // KPIECE1, EST and PDST need a projection: a random 2-D one of the driven joints.
    const int k = std::min(na_, 2);
    ob::ProjectionMatrix::Matrix m = ob::ProjectionMatrix::Matrix::Zero(k, getDimension());
    m.leftCols(na_) = ob::ProjectionMatrix::ComputeRandom(na_, k);
    registerDefaultProjection(std::make_shared<ob::RealVectorLinearProjectionEvaluator>(this, m));
  }

 private:
  int na_;
};

class Propagator : public oc::StatePropagator {
 public:
  Propagator(const oc::SpaceInformationPtr& si, Context& ctx) : oc::StatePropagator(si), ctx_(ctx) {}
  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    Eigen::VectorXd q = toEigen(state, ctx_.n);
    const Eigen::VectorXd u = controlToEigen(control, ctx_.na);
    const int substeps = std::max(1, static_cast<int>(std::ceil(duration / ctx_.req.step - 1e-9)));
    const double h = duration / substeps;
    for (int i = 0; i < substeps; ++i) {
      q = RnsSystem::rk4Step(
          [&](const Eigen::VectorXd& x) {
            return steeringVelocity(*ctx_.req.system, ctx_.scratch, *ctx_.req.goal, u, x, ctx_.req.step);
          },
          q, h);
      ++ctx_.propagations;
    }
    fromEigen(q, result);
  }

 private:
  Context& ctx_;
};

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, Context& ctx) : ob::StateValidityChecker(si), ctx_(ctx) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && ctx_.req.collision_free(ctx_.req.system->fullConfiguration(toEigen(s, ctx_.n)));
  }

 private:
  Context& ctx_;
};

class Goal : public ob::GoalRegion {
 public:
  // GoalRegion accepts distanceGoal() < threshold (default epsilon): distance 0 is inside.
  Goal(const ob::SpaceInformationPtr& si, Context& ctx) : ob::GoalRegion(si), ctx_(ctx) {}
  double distanceGoal(const ob::State* s) const override {
    const GoalErrors e =
        ctx_.req.goal->errors(ctx_.scratch.ws, ctx_.req.system->fullConfiguration(toEigen(s, ctx_.n)));
    ctx_.best_goal = std::min(ctx_.best_goal, e.normalized);
    return std::max(0.0, e.normalized - 1.0);
  }

 private:
  Context& ctx_;
};

void setControl(oc::Control* c, const Eigen::VectorXd& target, double mode) {
  auto* v = c->as<oc::RealVectorControlSpace::ControlType>();
  for (Eigen::Index i = 0; i < target.size(); ++i) v->values[i] = target(i);
  v->values[target.size()] = mode;
}

Eigen::VectorXd uniformTarget(ompl::RNG& rng, const TaskPlanRequest& req) {
  Eigen::VectorXd t(req.system->numDriven());
  for (Eigen::Index i = 0; i < t.size(); ++i) t(i) = rng.uniformReal(req.system->lower()(i), req.system->upper()(i));
  return t;
}

// Random controls for planners that sample controls without a target (KPIECE1, EST, PDST).
class ControlSampler : public oc::ControlSampler {
 public:
  ControlSampler(const oc::ControlSpace* space, Context& ctx, std::uint32_t seed)
      : oc::ControlSampler(space), ctx_(ctx) {
    rng_.setLocalSeed(seed);
  }
  void sample(oc::Control* c) override {
    const bool goal = rng_.uniform01() < kGoalControlShare;
    setControl(c, uniformTarget(rng_, ctx_.req), goal ? 1.0 : 0.0);
  }

 private:
  Context& ctx_;
};

// Steering toward a given state, for planners that extend toward samples (RRT, SST).
class DirectedSampler : public oc::DirectedControlSampler {
 public:
  DirectedSampler(const oc::SpaceInformation* si, Context& ctx, std::uint32_t seed)
      : oc::DirectedControlSampler(si), ctx_(ctx), siC_(si) {
    rng_.setLocalSeed(seed);
  }

  unsigned sampleTo(oc::Control* control, const ob::State* source, ob::State* dest) override {
    const unsigned max_steps =
        std::max(1u, static_cast<unsigned>(std::ceil(kExtensionLength / ctx_.req.step)));
    const double r = rng_.uniform01();
    const Eigen::VectorXd target = toEigen(dest, ctx_.n).head(ctx_.na);
    if (r < kGoalControlShare) {
      setControl(control, target, 1.0);
      return extend(control, source, dest, kGoalExtensionFactor * max_steps, true);
    }
    if (r < kGoalControlShare + kRandomTargetShare) setControl(control, uniformTarget(rng_, ctx_.req), 0.0);
    else setControl(control, target, 0.0);
    return extend(control, source, dest, max_steps, false);
  }

  unsigned sampleTo(oc::Control* control, const oc::Control*, const ob::State* source, ob::State* dest) override {
    return sampleTo(control, source, dest);
  }

 private:
  // Steps while valid, stopping early once the task controller is well inside the goal or the
  // target steering has come to rest; dest receives the last valid state.
  unsigned extend(const oc::Control* control, const ob::State* source, ob::State* dest, unsigned max_steps,
                  bool to_goal) {
    ob::State* cur = siC_->allocState();
    ob::State* next = siC_->allocState();
    siC_->copyState(cur, source);
    unsigned steps = 0;
    while (steps < max_steps) {
      siC_->propagate(cur, control, 1, next);
      if (!siC_->isValid(next)) break;
      const double moved = ctx_.req.system->pointSpeedBound(toEigen(next, ctx_.n) - toEigen(cur, ctx_.n));
      std::swap(cur, next);
      ++steps;
      if (to_goal) {
        const GoalErrors e =
            ctx_.req.goal->errors(ctx_.scratch.ws, ctx_.req.system->fullConfiguration(toEigen(cur, ctx_.n)));
        ctx_.best_goal = std::min(ctx_.best_goal, e.normalized);
        if (e.normalized < 0.25) break;
      }
      if (moved < 1e-3 * ctx_.req.step) break;  // converged or stuck: further steps add nothing
    }
    siC_->copyState(dest, cur);
    siC_->freeState(cur);
    siC_->freeState(next);
    return steps;
  }

  Context& ctx_;
  const oc::SpaceInformation* siC_;
  ompl::RNG rng_;
};

// OMPL 1.5's SST deletes its witnesses without freeing their state and control (SST::freeMemory
// deletes the Witness objects only; the states come from SST::findClosestWitness), a leak that
// LeakSanitizer reports for every plan with "sst". They are freed here first, before SST's own
// clear() and destructor delete the objects.
class WitnessFreeingSst : public oc::SST {
 public:
  using oc::SST::SST;
  ~WitnessFreeingSst() override { freeWitnessStates(); }
  void clear() override {
    freeWitnessStates();
    oc::SST::clear();
  }

 private:
  void freeWitnessStates() {
    if (!witnesses_) return;
    std::vector<Motion*> witnesses;
    witnesses_->list(witnesses);
    for (Motion* w : witnesses) {
      if (w->state_) si_->freeState(w->state_);
      if (w->control_) siC_->freeControl(w->control_);
      w->state_ = nullptr;
      w->control_ = nullptr;
    }
  }
};

ob::PlannerPtr makePlanner(PlannerAlgorithm a, const oc::SpaceInformationPtr& si) {
  switch (a) {
    case PlannerAlgorithm::Rrt: return std::make_shared<oc::RRT>(si);
    case PlannerAlgorithm::Sst: return std::make_shared<WitnessFreeingSst>(si);
    case PlannerAlgorithm::Kpiece: return std::make_shared<oc::KPIECE1>(si);
    case PlannerAlgorithm::Est: return std::make_shared<oc::EST>(si);
    case PlannerAlgorithm::Pdst: return std::make_shared<oc::PDST>(si);
    case PlannerAlgorithm::RrtConnect: break;  // not a control planner: planMission runs Rrt instead
  }
  return std::make_shared<oc::RRT>(si);
}

}  // namespace

Eigen::VectorXd steeringVelocity(const RnsSystem& system, RnsScratch& scratch, const TaskGoal& goal,
                                 const Eigen::VectorXd& control, const Eigen::VectorXd& q, double step) {
  const int na = system.numDriven();
  const double gain = kGainPerStep / step;
  if (control(na) >= 0.5) return system.towardTask(scratch, q, goal, gain);
  return system.towardTarget(scratch, q, control.head(na), gain);
}

TaskPlanResult planTask(const TaskPlanRequest& req) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ompl::msg::noOutputHandler();  // a library does not print
  ompl::RNG::setSeed(req.seed == 0 ? 1u : req.seed);

  TaskPlanResult result;
  Context ctx(req);
  const int n = ctx.n, na = ctx.na;

  auto space = std::make_shared<StateSpace>(n, na);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, req.system->lower()(i));
    bounds.setHigh(i, req.system->upper()(i));
  }
  space->setBounds(bounds);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, na + 1);
  ob::RealVectorBounds cb(na + 1);
  for (int i = 0; i < na; ++i) {
    cb.setLow(i, req.system->lower()(i));
    cb.setHigh(i, req.system->upper()(i));
  }
  cb.setLow(na, 0.0);
  cb.setHigh(na, 1.0);
  cspace->setBounds(cb);
  std::uint32_t sampler_seed = req.seed * 2654435761u + 1u;
  cspace->setControlSamplerAllocator([&ctx, &sampler_seed](const oc::ControlSpace* cs) {
    return std::make_shared<ControlSampler>(cs, ctx, sampler_seed++);
  });

  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  si->setStateValidityChecker(std::make_shared<Validity>(si, ctx));
  si->setStatePropagator(std::make_shared<Propagator>(si, ctx));
  si->setPropagationStepSize(req.step);
  const unsigned max_steps = std::max(1u, static_cast<unsigned>(std::ceil(kExtensionLength / req.step)));
  si->setMinMaxControlDuration(1, max_steps);
  si->setDirectedControlSamplerAllocator([&ctx, &sampler_seed](const oc::SpaceInformation* s) {
    return std::make_shared<DirectedSampler>(s, ctx, sampler_seed++);
  });
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  fromEigen(req.start, start.get());
  pdef->addStartState(start);
  auto goal = std::make_shared<Goal>(si, ctx);
  pdef->setGoal(goal);
  // Any solution is good enough: optimizing planners (SST) stop at the first one instead of
  // running on to the wall-clock cap, which is neither deterministic nor a budgeted search.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);

  // Already there: an empty motion.
  if (goal->isSatisfied(start.get())) {
    result.solved = true;
    result.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }

  ob::PlannerPtr planner = makePlanner(req.algorithm, si);
  planner->setProblemDefinition(pdef);
  planner->setup();

  SearchEnd end;
  const ob::PlannerTerminationCondition ptc =
      budgetedTermination(req, t0, ctx.propagations, ctx.best_goal, nullptr, end);
  const ob::PlannerStatus status = planner->solve(ptc);
  result.interrupted = end.interrupted;
  result.time_cap_hit = end.time_cap_hit;
  result.propagations = ctx.propagations;
  result.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();

  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    auto& path = static_cast<oc::PathControl&>(*pdef->getSolutionPath());
    result.solved = true;
    for (std::size_t i = 0; i < path.getControlCount(); ++i) {
      SteeringSegment seg;
      seg.control = controlToEigen(path.getControl(i), na);
      seg.steps = static_cast<unsigned>(std::lround(path.getControlDuration(i) / req.step));
      result.segments.push_back(seg);
    }
    return result;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "no path found within %s (%llu propagation steps, %.2f s); closest approach %.3g x the "
                "tolerance",
                result.interrupted ? "the interrupted search"
                : result.time_cap_hit ? "the time limit"
                                      : "the propagation budget",
                static_cast<unsigned long long>(ctx.propagations), result.planning_time_s, ctx.best_goal);
  result.reason = result.interrupted ? "interrupted" : buf;
  return result;
}

}  // namespace rnsplan
