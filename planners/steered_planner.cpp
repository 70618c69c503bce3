// OMPL adaptation of the steered bidirectional search (see steered_planner.hpp): state space
// and validity over the driven joints, the steering motion validator with its connection cache,
// the sampleable goal (joint values or inverse kinematics) and the budgeted termination.
#include "planners/steered_planner.hpp"


#include <ompl/base/MotionValidator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <unordered_map>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rnsplan {
namespace {

// Longest tree extension, rad of joint-space distance: the steering function connects targets
// this far away reliably (across the distribution, too), and the loops it needs stay short.
constexpr double kRange = 0.35;
// Inverse kinematics of link goals (TaskGoal::solveNear): restarts per goal sample.
constexpr int kIkRestarts = 8;
// Price of a gap across the distribution in the distance, rad^(1/2): a gap g needs loops of
// size ~sqrt(g / sigma_b); 30 stands for sigma_b ~ 1e-3 rad/rad^2, the weak bracket directions
// of a light arm on a heavy spacecraft (servicer7).
constexpr double kAcrossCost = 30.0;
// Share of the requested step by which an extension must bring its target closer.
constexpr double kMinimumProgress = 0.3;
// Goal-directed runs: longest run in steps, and the controller's final convergence rate per step.
constexpr int kControllerSteps = 3000;
constexpr std::size_t kControllerEvery = 8;
constexpr double kControllerGainPerStep = 0.5;

// The bytes of a configuration (of two, for a connection): exact keys for the caches.
std::string keyOf(const Eigen::VectorXd& a) {
  std::string key(sizeof(double) * static_cast<std::size_t>(a.size()), '\0');
  if (a.size() > 0) std::memcpy(&key[0], a.data(), key.size());
  return key;
}

std::string keyOf(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return keyOf(a) + keyOf(b); }

// Shared state of one search: the problem, scratch, counters and the steered connections.
struct Context {
  const SteeredPlanRequest& req;
  int na;
  RnsScratch scratch;
  RnsSteering steering;
  std::uint64_t work = 0;
  // Smallest normalized goal error (<= 1 inside) of a configuration reached from the start (a
  // start-tree node or a goal-directed run's step): how close the search came. The goal tree's
  // configurations, grown from goal configurations, do not count.
  double best_goal = INFINITY;
  std::uint64_t steers = 0, steer_failures = 0, blocked = 0, goal_samples = 0, goal_failures = 0;
  // Smallest base rotation (rad) of the straight joint path from the start to a goal
  // configuration: what the joint loops of a reactionless path to it must undo.
  double goal_turn = INFINITY;
  // Pure RNS (no wheel help): directions across the distribution are expensive.
  bool sub_riemannian = false;
  // The start tree as the motion checks see it (RRTConnect checks start-tree motions from the
  // tree node outwards): its configurations and each one's parent, for the goal-directed runs.
  std::vector<Eigen::VectorXd> start_tree;
  std::unordered_map<std::string, Eigen::VectorXd> start_parent;
  // A solution found by a goal-directed run: the connections from the start (empty: none yet).
  std::vector<SteeredPath> direct;
  struct Connection {
    bool checked = false;  // limits and collisions checked at every node
    bool valid = false;
    SteeredPath path;
  };
  std::unordered_map<std::string, Connection> connections;  // by (from, to)
  // Per configuration: the map v -> reactionless rate (RnsSystem::drivenField), for distances.
  std::unordered_map<std::string, Eigen::MatrixXd> field_maps;
  std::string key_buffer;
  Eigen::VectorXd difference, along;  // distance() buffers

  Context(const SteeredPlanRequest& r, SteeringOptions options)
      : req(r), na(r.system->numDriven()), scratch(r.system->model()), steering(*r.system, options) {}

  bool withinBounds(const Eigen::VectorXd& x) const {
    return (x.array() >= req.system->lower().head(na).array()).all() &&
           (x.array() <= req.system->upper().head(na).array()).all();
  }
  bool valid(const Eigen::VectorXd& x) {
    return withinBounds(x) && req.collision_free(req.system->fullFromDriven(scratch, x));
  }
  double goalError(const Eigen::VectorXd& x) {
    return req.goal->errors(scratch.ws, req.system->fullFromDriven(scratch, x)).normalized;
  }
  // goalError of a configuration reached from the start, kept in best_goal.
  double reachedGoalError(const Eigen::VectorXd& x) {
    const double e = goalError(x);
    best_goal = std::min(best_goal, e);
    return e;
  }

  // The cached field map at x. The nearest-neighbour scan calls this for every tree node, so a
  // hit neither allocates nor recomputes: the key is built in a kept buffer.
  const Eigen::MatrixXd& fieldMap(const Eigen::Ref<const Eigen::VectorXd>& x) {
    key_buffer.assign(reinterpret_cast<const char*>(x.data()), sizeof(double) * static_cast<std::size_t>(x.size()));
    auto it = field_maps.find(key_buffer);
    if (it != field_maps.end()) return it->second;
    Eigen::VectorXd unused;
    Eigen::MatrixXd Pi;
    req.system->drivenField(scratch, x, Eigen::VectorXd::Zero(na), unused, &Pi);
    return field_maps.emplace(key_buffer, std::move(Pi)).first->second;
  }

  // Distance that knows which directions are expensive (PHYSICS.md sec. 3): the part of b - a
  // along the distribution at a costs its length, the part across it costs the loops that
  // produce it, ~ sqrt(|across| / sigma_b).
  double distance(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) {
    difference = b - a;
    along.noalias() = fieldMap(a) * difference;
    return along.norm() + kAcrossCost * std::sqrt((difference - along).norm());
  }

  // Tree extension: the reactionless flow of the constant control v = to - from for the
  // fraction t of unit time (the steering function with no harmonics), on the fine grid.
  // Stored as the connection (from, end), checked when the planner asks for that motion.
  Eigen::VectorXd extend(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double t) {
    Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(na, 2 * steering.options().harmonics + 1);
    lambda.col(0) = t * (to - from);
    Eigen::VectorXd rate;
    req.system->drivenField(scratch, from, lambda.col(0), rate);
    Eigen::VectorXd dstate = Eigen::VectorXd::Zero(req.system->stateSize());
    dstate.head(na) = rate;
    int steps = std::max(2, static_cast<int>(std::ceil(1.25 * req.system->pointSpeedBound(dstate) / req.step)));
    Connection c;
    for (int refine = 0; refine < 4; ++refine) {
      steering.integrate(scratch, from, lambda, steps, nullptr, &c.path);
      work += static_cast<std::uint64_t>(steps);
      double longest = 0.0;
      for (std::size_t k = 1; k < c.path.nodes.size(); ++k) {
        dstate.head(na) = c.path.nodes[k] - c.path.nodes[k - 1];
        longest = std::max(longest, req.system->pointSpeedBound(dstate));
      }
      if (longest <= req.step) break;
      steps *= 2;
    }
    const Eigen::VectorXd end = c.path.nodes.back();
    // Progress or nothing: an extension must cut the distance to its target by a share of the
    // step it was asked for, or RRTConnect's connect loop (which does not look at the
    // termination condition) could follow the flow forever without arriving. Returning `from`
    // makes the planner see a trapped extension.
    const double before = distance(from, to);
    if (distance(end, to) > before - kMinimumProgress * t * before) return from;
    connections[keyOf(from, end)] = std::move(c);
    return end;
  }

  // Attitude change of the base along the straight segment a -> b (RnsSystem::straightSegmentTurn).
  Eigen::Vector3d segmentAttitude(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    int steps = 0;
    const Eigen::Vector3d turn = req.system->straightSegmentTurn(scratch, a, b, &steps);
    work += 3 * static_cast<std::uint64_t>(steps);
    return turn;
  }

  // Inverse kinematics of the goal from x, in place (TaskGoal::solveNear).
  bool inverseKinematics(Eigen::VectorXd& x) { return req.goal->solveNear(scratch, x, work); }

  void recordStartTreeEdge(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const std::string ka = keyOf(a), kb = keyOf(b);
    const bool a_in = a == req.start || start_parent.count(ka) > 0;
    if (!a_in || b == req.start || start_parent.count(kb) > 0) return;
    start_parent.emplace(kb, a);
    start_tree.push_back(b);
    reachedGoalError(b);
    // Every kControllerEvery-th new start-tree configuration also starts a goal-directed run:
    // the tree spreads over the configurations reachable without disturbing the attitude, and
    // the controller's basin differs from one to the next.
    if (direct.empty() && start_tree.size() % kControllerEvery == 0) reachByController(b);
  }

  // Goal-directed run from a start-tree configuration: the RNS task controller (resolved-rate
  // control in the null space, RnsSystem::towardTask) integrated by RK4 with point steps of
  // req.step, checked at every step, until the goal holds (then `direct` is the solution) or
  // the controller stalls (where the goal leaves the distribution) or is blocked.
  bool reachByController(const Eigen::VectorXd& from) {
    const RnsSystem& sys = *req.system;
    Eigen::VectorXd x = sys.statePart(sys.fullFromDriven(scratch, from));
    const double gain = kControllerGainPerStep / req.step;
    const auto field = [&](const Eigen::VectorXd& y) { return sys.towardTask(scratch, y, *req.goal, gain); };
    std::vector<Eigen::VectorXd> nodes{from}, rates{field(x).head(na)};
    bool reached = false;
    for (int k = 0; k < kControllerSteps; ++k) {
      const Eigen::VectorXd next = RnsSystem::rk4Step(field, x, req.step);
      work += 1;
      const Eigen::VectorXd moved = next - x;
      x = next;
      if (!valid(x.head(na))) return false;
      nodes.push_back(x.head(na));
      rates.push_back(field(x).head(na));
      if (reachedGoalError(x.head(na)) <= TaskGoal::kIkAccept) {
        reached = true;
        break;
      }
      if (sys.pointSpeedBound(moved) < 1e-3 * req.step) break;  // stalled
    }
    // Stalled inside the tolerance (a singular task direction slows the last millimetres).
    reached = reached || goalError(nodes.back()) <= 1.0;
    std::vector<SteeredPath> runs(1);
    if (!reached) {
      // Where the controller stalls, the goal has left the distribution: the nearest goal
      // configuration (inverse kinematics from here, minimum-norm) is a small gap across it,
      // which the steering function closes exactly when the brackets allow.
      const Eigen::VectorXd end = nodes.back();
      Eigen::VectorXd target = end;
      if (!inverseKinematics(target) || target == end) return false;
      const Connection& closure = connect(end, target, true);
      if (!closure.valid) return false;
      runs.push_back(closure.path);
    }
    // The run as one connection: nodes at k / N of unit time, rates scaled to match.
    SteeredPath& run = runs.front();
    const double scale = req.step * static_cast<double>(nodes.size() - 1);
    run.nodes = std::move(nodes);
    for (Eigen::VectorXd& r : rates) run.rates.push_back(r * scale);
    // The chain of start-tree connections down to `from`, in reverse.
    std::vector<SteeredPath> chain(runs.rbegin(), runs.rend());
    Eigen::VectorXd node = from;
    while (node != req.start) {
      const Eigen::VectorXd parent = start_parent.at(keyOf(node));
      chain.push_back(connect(parent, node).path);
      node = parent;
    }
    direct.assign(chain.rbegin(), chain.rend());
    return true;
  }

  // The connection from a to b, checked node by node (limits, collisions): a stored extension,
  // or the steering function's exact connection; cached, and served reversed for (b, a).
  const Connection& connect(const Eigen::VectorXd& a, const Eigen::VectorXd& b, bool closure = false) {
    const std::string key = keyOf(a, b);
    auto it = connections.find(key);
    if (it == connections.end()) {
      if (auto back = connections.find(keyOf(b, a)); back != connections.end() && back->second.checked) {
        Connection reverse{true, back->second.valid, back->second.valid ? back->second.path.reversed() : SteeredPath{}};
        return connections.emplace(key, std::move(reverse)).first->second;
      }
      Connection c;
      ++steers;
      if (!steering.steer(scratch, a, b, c.path, work, closure)) {
        ++steer_failures;
        c.checked = true;
      }
      it = connections.emplace(key, std::move(c)).first;
    }
    Connection& c = it->second;
    if (!c.checked) {
      c.checked = true;
      c.valid = true;
      for (std::size_t k = 1; k < c.path.nodes.size() && c.valid; ++k) c.valid = valid(c.path.nodes[k]);
      if (!c.valid) ++blocked;
    }
    if (!c.valid) c.path = SteeredPath{};
    return c;
  }
};

// Joint space of the driven joints with the distribution-aware distance and the reactionless
// flow as interpolation (as OMPL's Dubins space interpolates along Dubins curves).
class StateSpace : public ob::RealVectorStateSpace {
 public:
  StateSpace(int n, Context& ctx) : ob::RealVectorStateSpace(n), ctx_(ctx) {}
  double distance(const ob::State* a, const ob::State* b) const override {
    if (!ctx_.sub_riemannian) return ob::RealVectorStateSpace::distance(a, b);
    using Values = Eigen::Map<const Eigen::VectorXd>;
    return ctx_.distance(Values(a->as<StateType>()->values, ctx_.na), Values(b->as<StateType>()->values, ctx_.na));
  }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    fromEigen(ctx_.extend(toEigen(from, ctx_.na), toEigen(to, ctx_.na), t), state);
  }

 private:
  Context& ctx_;
};

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, Context& ctx) : ob::StateValidityChecker(si), ctx_(ctx) {}
  bool isValid(const ob::State* s) const override { return ctx_.valid(toEigen(s, ctx_.na)); }

 private:
  Context& ctx_;
};

class SteeredMotion : public ob::MotionValidator {
 public:
  SteeredMotion(const ob::SpaceInformationPtr& si, Context& ctx) : ob::MotionValidator(si), ctx_(ctx) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Eigen::VectorXd a = toEigen(s1, ctx_.na), b = toEigen(s2, ctx_.na);
    const bool ok = ctx_.connect(a, b).valid;
    (ok ? valid_ : invalid_)++;
    if (ok) ctx_.recordStartTreeEdge(a, b);
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    if (last.first) si_->copyState(last.first, s1);
    last.second = 0.0;
    return false;
  }

 private:
  Context& ctx_;
};

// Goal configurations: a joint goal's values (free joints first at their start values, then
// uniform), or inverse kinematics of a link goal (damped least squares on the tolerance-scaled
// error with a finite-difference Jacobian of the static map q -> link pose, the base held at its
// attitude and placed by the fixed CoM; first from the start, then from uniform restarts).
class Goal : public ob::GoalSampleableRegion {
 public:
  Goal(const ob::SpaceInformationPtr& si, Context& ctx, std::uint32_t seed) : ob::GoalSampleableRegion(si), ctx_(ctx) {
    rng_.setLocalSeed(seed);
  }
  double distanceGoal(const ob::State* s) const override {
    return std::max(0.0, ctx_.goalError(toEigen(s, ctx_.na)) - 1.0);
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }
  void sampleGoal(ob::State* s) const override {
    Eigen::VectorXd x;
    ++ctx_.goal_samples;
    // First the goal-directed run from a random start-tree configuration (the start at first).
    if (ctx_.direct.empty()) {
      const std::size_t n = ctx_.start_tree.size();
      const std::size_t pick = samples_ == 0 || n == 0 ? n : static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(n)));
      if (ctx_.reachByController(pick == n ? ctx_.req.start : ctx_.start_tree[pick])) {
        ++samples_;
        fromEigen(ctx_.direct.back().nodes.back(), s);
        return;
      }
    }
    for (int restart = 0; restart < kIkRestarts; ++restart) {
      x = restart == 0 && samples_ == 0 ? ctx_.req.start : uniform();
      if (ctx_.inverseKinematics(x) && ctx_.valid(x)) {
        ++samples_;
        if (ctx_.sub_riemannian)
          ctx_.goal_turn = std::min(ctx_.goal_turn, ctx_.segmentAttitude(ctx_.req.start, x).norm());
        fromEigen(x, s);
        return;
      }
    }
    ++samples_;
    ++ctx_.goal_failures;
    // Out of bounds: OMPL's goal-sample loop discards it and asks again (budget permitting).
    fromEigen(ctx_.req.system->lower().head(ctx_.na).array() - 1.0, s);
  }

 private:
  Eigen::VectorXd uniform() const {
    Eigen::VectorXd x(ctx_.na);
    for (int i = 0; i < ctx_.na; ++i) x(i) = rng_.uniformReal(ctx_.req.system->lower()(i), ctx_.req.system->upper()(i));
    return x;
  }
  Context& ctx_;
  mutable ompl::RNG rng_;
  mutable unsigned samples_ = 0;
};

}  // namespace

SteeredPlanResult planTaskSteered(const SteeredPlanRequest& req) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ompl::msg::noOutputHandler();  // a library does not print
  ompl::RNG::setSeed(req.seed == 0 ? 1u : req.seed);

  SteeredPlanResult result;
  SteeringOptions options;
  options.step = req.step;
  Context ctx(req, options);
  const int na = ctx.na;

  ctx.sub_riemannian = req.system->stateSize() == na;
  auto space = std::make_shared<StateSpace>(na, ctx);
  ob::RealVectorBounds bounds(na);
  for (int i = 0; i < na; ++i) {
    bounds.setLow(i, req.system->lower()(i));
    bounds.setHigh(i, req.system->upper()(i));
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, ctx));
  si->setMotionValidator(std::make_shared<SteeredMotion>(si, ctx));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  fromEigen(req.start, start.get());
  pdef->addStartState(start);
  auto goal = std::make_shared<Goal>(si, ctx, req.seed * 2654435761u + 17u);
  pdef->setGoal(goal);
  if (ctx.reachedGoalError(req.start) <= 1.0) {
    result.solved = true;
    result.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }

  auto planner = std::make_shared<og::RRTConnect>(si);
  // The distance is not symmetric (it uses the distribution at its first argument, a tree
  // node): a linear scan finds the true nearest, where GNAT's pruning assumes a metric.
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  planner->setRange(kRange);
  planner->setProblemDefinition(pdef);
  planner->setup();

  SearchEnd end;
  const ob::PlannerTerminationCondition ptc =
      budgetedTermination(req, t0, ctx.work, ctx.best_goal, [&ctx] { return !ctx.direct.empty(); }, end);
  const ob::PlannerStatus status = planner->solve(ptc);
  result.interrupted = end.interrupted;
  result.time_cap_hit = end.time_cap_hit;

  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    auto& path = static_cast<og::PathGeometric&>(*pdef->getSolutionPath());
    og::PathSimplifier(si).reduceVertices(path);
    result.solved = true;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      const Eigen::VectorXd a = toEigen(path.getState(i), na), b = toEigen(path.getState(i + 1), na);
      if (a == b) continue;
      const Context::Connection& c = ctx.connect(a, b);
      if (!c.valid) {  // every edge of the path was validated: this cannot happen
        result.solved = false;
        result.reason = "internal: an edge of the found path no longer steers";
        break;
      }
      result.path.push_back(c.path);
    }
  }
  if (!result.solved && !ctx.direct.empty()) {
    result.solved = true;
    result.time_cap_hit = false;
    for (SteeredPath& c : ctx.direct)
      if (c.nodes.size() > 1 && c.nodes.front() != c.nodes.back()) result.path.push_back(std::move(c));
  }
  result.work = ctx.work;
  result.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (result.solved) return result;
  if (result.interrupted) {
    result.reason = "interrupted";
    return result;
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "no path found within %s (%llu steps of work, %.2f s): %llu steered connections tried, %llu "
                "did not converge, %llu blocked by collisions or limits; %llu goal samples, %llu without a valid "
                "goal configuration; closest approach %.3g x the tolerance",
                result.time_cap_hit ? "the time limit" : "the work budget", static_cast<unsigned long long>(ctx.work),
                result.planning_time_s, static_cast<unsigned long long>(ctx.steers),
                static_cast<unsigned long long>(ctx.steer_failures), static_cast<unsigned long long>(ctx.blocked),
                static_cast<unsigned long long>(ctx.goal_samples), static_cast<unsigned long long>(ctx.goal_failures),
                ctx.best_goal);
  result.reason = buf;
  if (std::isfinite(ctx.goal_turn)) {
    std::snprintf(buf, sizeof buf,
                  "; a straight joint path from the start to the goal configurations found turns the base by at "
                  "least %.3g rad, which the joint loops of a reactionless path must undo",
                  ctx.goal_turn);
    result.reason += buf;
  }
  return result;
}

}  // namespace rnsplan
