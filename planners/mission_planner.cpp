// Mission orchestration (see mission_planner.hpp).
#include "planners/mission_planner.hpp"

#include "planners/steered_planner.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "collision/collision_query.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rns.hpp"
#include "model/errors.hpp"
#include "model/urdf_loader.hpp"
#include "trajectory/sample_interpolation.hpp"
#include "trajectory/sample_limits.hpp"
#include "trajectory/time_parametrization.hpp"
#include "trajectory/export.hpp"

namespace rnsplan {
namespace {

// Gain of the attitude drift correction, per propagation step (PHYSICS.md sec. 2).
constexpr double kAttitudeCorrectionPerStep = 0.5;
// Steps of the baseline's attitude integration along the straight joint-space line.
constexpr int kBaselineSteps = 400;
// URDF joints without a velocity limit move at most this fast, rad/s (or m/s).
constexpr double kDefaultVelocityLimit = 1.0;
// Search bound of wheel angles, rad: wheels turn freely, this only keeps OMPL's box finite.
constexpr double kWheelAngleBound = 1e9;
// Share of a joint's effort limit that the timing spends; the rest covers the difference
// between the path's torque at its collocation points and the torque a reader of the samples
// finds (inverse dynamics at each sample under its interpolant's acceleration there).
constexpr double kEffortShare = 0.98;
// Default work budgets per task (RK4 steps of the field, planner.max_propagations overrides):
// the control planners' 400 000 steps take ~10 s on one core; the steered search spends
// steps in the steering solves (a variational step counts 1 + 2 n), 2 000 000 take ~10-15 s.
constexpr std::uint64_t kControlWorkBudget = 400000;
constexpr std::uint64_t kSteeredWorkBudget = 2000000;
// Price of wheel motion in the weighted RNS of "assist" (RnsSystem::drivenField): at 0.1 the
// arm's own null-space motion is ten times cheaper than handing the same share of reaction to
// the wheels, so the wheels take only what the arm would need loops for.
constexpr double kAssistWheelShare = 0.1;
// Longest RK4 step of the attitude measured over the written samples, s, and the fewest steps
// per sample interval. One step per interval overstates the attitude along the quintic
// interpolant by ~25 % whatever the interval (planar3-reach: 8.6e-8 rad at output.dt 0.01 s
// with 10 ms steps, and at 0.001 s with 1 ms steps, against 6.9e-8 converged; where the path's
// acceleration steps inside an interval the quintic bends within it); four steps agree with
// the converged figure to the three digits printed.
constexpr double kMeasureStep = 0.001;
constexpr int kMinMeasureSteps = 4;
// Halvings of a sample interval at most when its clearance bound falls below the padding
// (2^6 = 64 checks per interval at worst, in the few intervals that come that close).
constexpr int kClearanceHalvings = 6;
// Uniform slowdowns by half at most of a task whose samples' interpolation leaves its
// reactionless path or exceeds a jerk limit the mission sets (the fourth is 16 times slower,
// the interpolant's departure 256 times smaller or more, its jerk 256 times or more).
constexpr int kSlowdowns = 4;
// Allowance of the limit checks on the written samples, as `simulate` allows the CSV's
// 12-digit rounding (planners/trajectory_simulation.cpp).
constexpr double kLimitSlack = 1e-9;

// A number in messages, three significant digits.
std::string shortNumber(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

std::string configurationText(const RobotModel& model, const Eigen::VectorXd& q) {
  std::ostringstream os;
  os.precision(10);
  for (int j = 0; j < model.numJoints(); ++j) os << (j ? "," : "") << model.jointName(j) << "=" << q(j);
  return os.str();
}

Obstacle toCollisionObstacle(const Mission::Obstacle& o) {
  const Eigen::Isometry3d X = poseToIsometry(o.pose.xyz, o.pose.rpy);
  switch (o.shape) {
    case Mission::Obstacle::Shape::Box: return Obstacle::box(o.name, o.box_size, X);
    case Mission::Obstacle::Shape::Sphere: return Obstacle::sphere(o.name, o.radius, X);
    case Mission::Obstacle::Shape::Cylinder: return Obstacle::cylinder(o.name, o.radius, o.length, X);
    case Mission::Obstacle::Shape::Mesh: return Obstacle::mesh(o.name, o.mesh_path, o.mesh_scale, X);
  }
  return Obstacle::sphere(o.name, o.radius, X);
}

double rotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.inverse() * b).angle();
}

// "position 0.0123 m, orientation 0.004 rad" for the components the goal has.
std::string goalErrorText(const GoalErrors& e) {
  std::string text;
  const auto add = [&](const char* name, double v, const char* unit) {
    if (v > 0.0) text += (text.empty() ? "" : ", ") + std::string(name) + " " + shortNumber(v) + " " + unit;
  };
  add("position", e.position_m, "m");
  add("orientation", e.orientation_rad, "rad");
  add("joint", e.joint_rad, "rad");
  return text.empty() ? "no error" : text;
}

struct TimedTaskPiece {
  TimedPiece timed;
  double start = 0.0;                // global time of the piece's first node
  const RnsSystem* system = nullptr; // the joint roles it was planned with
  std::size_t task = 0;              // index of the mission task it belongs to
};

// Re-integrates a found path exactly as the planner propagated it, with attitude drift
// correction, into C1 path pieces (one per steering segment; each starts and ends at rest).
std::vector<PathPiece> reintegrate(const RnsSystem& sys, RnsScratch& scratch, const TaskGoal& goal,
                                   const TaskPlanResult& found, const Eigen::VectorXd& start, double step,
                                   Eigen::Quaterniond& attitude, const Eigen::Quaterniond& held) {
  const RobotModel& model = sys.model();
  Workspace ws(model);
  std::vector<PathPiece> pieces;
  Eigen::VectorXd x = start;
  for (const SteeringSegment& seg : found.segments) {
    PathPiece piece;
    piece.ds = step;
    Eigen::VectorXd correction = Eigen::VectorXd::Zero(sys.stateSize());
    const auto field = [&](const Eigen::VectorXd& y) {
      return Eigen::VectorXd(steeringVelocity(sys, scratch, goal, seg.control, y, step) + correction);
    };
    for (unsigned k = 0; k <= seg.steps; ++k) {
      // Correction for the attitude error accumulated so far: w0 = gain * e wanted, so
      // Hbar_s dq_c = -Hw gain e (w0 = -Hw^-1 Hbar dq), e the rotation from now to held,
      // Hbar_s the coupling of the state joints; least-norm over them.
      const Eigen::VectorXd q_full = sys.fullConfiguration(x);
      angularCoupling(model, ws, q_full);
      Eigen::MatrixXd Hbar_s(3, sys.stateSize());
      for (int i = 0; i < sys.stateSize(); ++i) Hbar_s.col(i) = ws.Hbar.col(sys.stateJoints()[i]);
      const Eigen::AngleAxisd err(attitude.inverse() * held);
      const Eigen::Vector3d e = err.axis() * err.angle();
      const double gain = kAttitudeCorrectionPerStep / step;
      correction = Eigen::JacobiSVD<Eigen::MatrixXd>(Hbar_s, Eigen::ComputeThinU | Eigen::ComputeThinV)
                       .solve(Eigen::Vector3d(-gain * (ws.Hw * e)));
      piece.q.push_back(q_full);
      piece.tangent.push_back(sys.fullRates(field(x)));
      if (k == seg.steps) break;
      x = RnsSystem::rk4Step(field, x, step);
      if (piece.q.size() >= 2) {
        // Attitude along the C1 interpolant of the previous node pair.
        PathPiece last;
        last.ds = step;
        last.q = {piece.q[piece.q.size() - 2], piece.q.back()};
        last.tangent = {piece.tangent[piece.tangent.size() - 2], piece.tangent.back()};
        attitude = integrateBaseAttitude(
            model, ws, [&](double s, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { qs = last.at(s), dqs = last.slope(s); },
            0.0, step, 2, attitude);
      }
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// The path pieces of a steered path (one per connection; each starts and ends at rest): full
// configurations at the steering nodes, the wheels' rates from the driven ones (stateRates)
// and their angles by Simpson's rule with the rate at the midpoint of the driven joints' cubic
// Hermite interval, so that the wheel angles agree with the C1 curve the timing interpolates
// to O(ds^5) (a rotor's angle does not change the coupling, its rate does).
std::vector<PathPiece> steeredPieces(const RnsSystem& sys, RnsScratch& scratch, const std::vector<SteeredPath>& path,
                                     const Eigen::VectorXd& q_start) {
  std::vector<PathPiece> pieces;
  Eigen::VectorXd state = sys.statePart(q_start);
  const int na = sys.numDriven(), nw = sys.stateSize() - na;
  const auto rates_at = [&](const Eigen::VectorXd& x_a, const Eigen::VectorXd& dx_a) {
    if (nw == 0) return dx_a;  // no wheels: nothing follows from the driven rates
    state.head(na) = x_a;
    sys.couplingMaps(scratch, sys.fullConfiguration(state));
    return sys.stateRates(scratch, dx_a);
  };
  for (const SteeredPath& connection : path) {
    PathPiece piece;
    piece.ds = 1.0 / static_cast<double>(connection.nodes.size() - 1);
    const double h = piece.ds;
    Eigen::VectorXd wheels = state.tail(nw), previous;
    for (std::size_t k = 0; k < connection.nodes.size(); ++k) {
      const Eigen::VectorXd rates = rates_at(connection.nodes[k], connection.rates[k]);
      if (k > 0 && nw > 0) {
        const Eigen::VectorXd &x0 = connection.nodes[k - 1], &x1 = connection.nodes[k];
        const Eigen::VectorXd &t0 = connection.rates[k - 1], &t1 = connection.rates[k];
        const Eigen::VectorXd mid = rates_at(0.5 * (x0 + x1) + h / 8.0 * (t0 - t1), 1.5 * (x1 - x0) / h - 0.25 * (t0 + t1));
        wheels += h / 6.0 * (previous.tail(nw) + 4.0 * mid.tail(nw) + rates.tail(nw));
      }
      state.head(na) = connection.nodes[k];
      state.tail(nw) = wheels;
      piece.q.push_back(sys.fullConfiguration(state));
      piece.tangent.push_back(sys.fullRates(rates));
      previous = rates;
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

}  // namespace

MissionScene loadMissionScene(const Mission& mission) {
  MissionScene scene;
  auto model = std::make_shared<RobotModel>(loadMissionRobot(mission));
  if (model->numJoints() == 0)
    throw InputError(mission.robot.urdf_path, "", "the robot has no moving joint (revolute, continuous or "
                                                  "prismatic): there is nothing to plan");
  validateMissionAgainstRobot(mission, *model);
  std::vector<Obstacle> obstacles;
  for (const Mission::Obstacle& o : mission.environment) obstacles.push_back(toCollisionObstacle(o));
  CollisionWorldOptions options;
  options.padding_m = mission.robot.padding_m;
  options.disabled_pairs = mission.robot.disabled_collisions;
  if (!mission.robot.srdf_path.empty())
    scene.srdf_path = mission.robot.srdf_path;
  else if (const auto beside = srdfBesideUrdf(mission.robot.urdf_path))
    scene.srdf_path = *beside;
  if (!scene.srdf_path.empty()) {
    const Srdf srdf = readSrdf(scene.srdf_path);
    checkSrdfAgainstRobot(srdf, *model, scene.srdf_path);
    scene.srdf_disabled = srdf.disabled;
  }
  // The SRDF's pairs come after the mission's: a bad link name is reported at its mission place.
  for (const DisabledCollision& d : scene.srdf_disabled) options.disabled_pairs.emplace_back(d.link1, d.link2);
  options.input_file = mission.source;
  options.disabled_pairs_place = "/robot/disabled_collisions";
  scene.world = std::make_shared<CollisionWorld>(*model, std::move(obstacles), options);

  scene.q_start = Eigen::VectorXd::Zero(model->numJoints());
  for (const auto& [name, value] : mission.start.joints) scene.q_start(*model->findJoint(name)) = value;
  // Joints the mission does not name start at 0: that must lie within their limits too (a
  // gripper or torso joint limited to [0.1, 0.5] would otherwise start outside them).
  for (int j = 0; j < model->numJoints(); ++j) {
    const Body& b = model->jointBody(j);
    if (mission.start.joints.count(model->jointName(j)) || (b.lower <= 0.0 && 0.0 <= b.upper)) continue;
    std::ostringstream os;
    os.precision(6);
    os << "joint \"" << model->jointName(j) << "\" is not named here, so it starts at 0, outside its URDF limits ["
       << b.lower << ", " << b.upper << "]; give it a start value within them in start.joints";
    throw InputError(mission.source, "/start/joints", os.str());
  }
  for (const std::string& w : mission.robot.reaction_wheels) scene.wheels.push_back(*model->findJoint(w));
  if (mission.reaction.compensators)
    for (const std::string& c : *mission.reaction.compensators) scene.compensators.push_back(*model->findJoint(c));
  for (std::size_t t = 0; t < mission.tasks.size(); ++t)
    if (const auto* goal = std::get_if<Mission::JointGoal>(&mission.tasks[t].goal))
      for (const auto& [name, value] : goal->joints)
        if (std::find(scene.compensators.begin(), scene.compensators.end(), *model->findJoint(name)) !=
            scene.compensators.end())
          throw InputError(mission.source, "/tasks/" + std::to_string(t) + "/goal/joints/" + name,
                           "\"" + name + "\" is a compensator (reaction.compensators): its motion follows the "
                           "driven joints, so a goal cannot name it");
  scene.X_IB_start = poseToIsometry(mission.start.base_pose.xyz, mission.start.base_pose.rpy);
  Workspace ws(*model);
  forwardKinematics(*model, ws, scene.q_start);
  compositeInertias(*model, ws);
  scene.r_IG = scene.X_IB_start * ws.com;

  // Compensating joints must span every reaction: Hbar_c of full rank 3 at the start.
  if (!scene.compensators.empty()) {
    angularCoupling(*model, ws, scene.q_start);
    Eigen::MatrixXd Hbar_c(3, scene.compensators.size());
    for (std::size_t k = 0; k < scene.compensators.size(); ++k) Hbar_c.col(k) = ws.Hbar.col(scene.compensators[k]);
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(Hbar_c).singularValues();
    scene.compensator_condition = sv.size() == 3 && sv(2) > kCouplingRankTolerance * sv(0) ? sv(0) / sv(2) : INFINITY;
    if (!std::isfinite(scene.compensator_condition)) {
      std::ostringstream os;
      os << "the compensating joints cannot absorb every reaction at the start: their coupling Hbar_c has rank "
         << (sv.size() < 3 ? sv.size() : static_cast<Eigen::Index>((sv.array() > kCouplingRankTolerance * sv(0)).count()))
         << " < 3 (condition number inf); name more joints (at least 3 with independent axes) or use wheels";
      throw InputError(mission.source, "/reaction/compensators", os.str());
    }
  }

  // Every colliding pair at once, and the disabled_collisions entries that would accept the
  // self pairs that touch by design (touchingByDesign); the others need other start joints.
  CollisionWorkspace cws(*scene.world);
  CollisionRequest request;
  request.max_pairs = std::numeric_limits<std::size_t>::max();
  CollisionResult hit;
  if (inCollision(*scene.world, cws, scene.X_IB_start, scene.q_start, request, hit)) {
    ClearanceResult near;
    clearance(*scene.world, cws, scene.X_IB_start, scene.q_start, ClearanceRequest{}, near);
    std::ostringstream os, disable;
    os << "the start state is in collision (closest distance " << near.distance << " m, padding "
       << mission.robot.padding_m << " m): ";
    bool movable = false;  // some pair that other start joints or obstacle poses must separate
    for (std::size_t k = 0; k < hit.pairs.size(); ++k) {
      const CollisionPair& p = hit.pairs[k];
      os << (k ? ", " : "") << "link \"" << p.link << "\" and " << (p.obstacle ? "obstacle" : "link") << " \""
         << p.other << "\"";
      if (const auto why = p.obstacle ? std::nullopt : touchingByDesign(*scene.world, scene.X_IB_start, p))
        disable << (disable.tellp() > 0 ? ", " : "") << "[\"" << p.link << "\", \"" << p.other << "\"] (" << *why
                << ")";
      else
        movable = true;
    }
    if (movable) os << "; move the start joints or the obstacles";
    if (disable.tellp() > 0) {
      const std::string srdf = scene.srdf_path.empty() ? srdfPathForUrdf(mission.robot.urdf_path) : scene.srdf_path;
      os << "; pairs that touch by design go in /robot/disabled_collisions: " << disable.str()
         << "; or let `rnsplan collisions " << mission.robot.urdf_path << " -o " << srdf
         << "` write every such pair of the robot into the SRDF that check and plan read";
    }
    os << ". q: " << configurationText(*model, scene.q_start);
    throw InputError(mission.source, "/start", os.str());
  }
  scene.model = std::move(model);
  return scene;
}

RnsSystem taskSystem(const RobotModel& model, const MissionScene& scene, bool with_wheels, const Eigen::VectorXd& q,
                     double wheel_share) {
  const auto contains = [](const std::vector<int>& v, int j) { return std::find(v.begin(), v.end(), j) != v.end(); };
  JointSplit split;
  for (int j = 0; j < model.numJoints(); ++j)
    if (!contains(scene.wheels, j) && !contains(scene.compensators, j)) split.driven.push_back(j);
  split.compensating = scene.compensators;
  if (with_wheels) {
    split.compensating.insert(split.compensating.end(), scene.wheels.begin(), scene.wheels.end());
    split.wheels = scene.wheels;
    split.wheel_share = wheel_share;
  }
  std::vector<int> joints = split.driven;
  joints.insert(joints.end(), split.compensating.begin(), split.compensating.end());
  Eigen::VectorXd lower(joints.size()), upper(joints.size());
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const Body& b = model.jointBody(joints[k]);
    const bool bounded = std::isfinite(b.lower) && std::isfinite(b.upper);
    // Wheel angles are unbounded; other continuous joints get one turn either way.
    const double turn = contains(split.wheels, joints[k]) ? kWheelAngleBound : 2.0 * M_PI;
    lower(k) = bounded ? b.lower : q(joints[k]) - turn;
    upper(k) = bounded ? b.upper : q(joints[k]) + turn;
  }
  return RnsSystem(model, std::move(split), q, std::move(lower), std::move(upper));
}

void checkGoalsReachable(const Mission& mission, const MissionScene& scene) {
  const RobotModel& model = *scene.model;
  Workspace ws(model);
  forwardKinematics(model, ws, scene.q_start);
  for (std::size_t t = 0; t < mission.tasks.size(); ++t) {
    const auto* goal = std::get_if<Mission::LinkGoal>(&mission.tasks[t].goal);
    if (!goal) continue;
    const Frame& frame = model.frames()[*model.findFrame(goal->link)];
    if (frame.body == 0) continue;  // a base frame: moves only with the base
    // Walk from the frame to the first moving joint, summing the rigid offsets.
    double radius = frame.X_BF.translation().norm();
    int body = frame.body;
    double subtree_mass = 0.0;
    while (model.body(body).parent != 0) {
      const Body& b = model.body(body);
      radius += b.X_PJ.translation().norm();
      if (b.joint_type == JointType::Prismatic) radius += std::max(std::abs(b.lower), std::abs(b.upper));
      body = b.parent;
    }
    const Body& first = model.body(body);
    if (first.joint_type == JointType::Prismatic) radius += std::max(std::abs(first.lower), std::abs(first.upper));
    for (int b = body; b < model.numBodies(); ++b) {
      int a = b;
      while (a > body) a = model.body(a).parent;
      if (a == body) subtree_mass += model.body(b).inertia.mass;
    }
    // The CoM stays fixed, so the base (and the chain's root) moves by at most the chain's
    // mass fraction times the chain's own sweep (diameter).
    radius *= 1.0 + 2.0 * subtree_mass / model.totalMass();
    const Eigen::Vector3d root = scene.X_IB_start * (bodyPoseInBase(ws, body).translation());
    const double distance = (goal->xyz - root).norm();
    if (distance > radius) {
      std::ostringstream os;
      os << "goal of link \"" << goal->link << "\" is unreachable: it is " << distance
         << " m from the chain's first joint \"" << first.joint_name << "\" at [" << root.transpose()
         << "], but the chain reaches at most " << radius << " m; move the goal closer";
      throw InputError(mission.source, "/tasks/" + std::to_string(t) + "/goal/xyz", os.str());
    }
    if (const std::optional<std::string> inside =
            shapeAtFramePoint(*scene.world, scene.X_IB_start, scene.q_start, *model.findFrame(goal->link), goal->xyz))
      throw InputError(mission.source, "/tasks/" + std::to_string(t) + "/goal/xyz",
                       "goal of link \"" + goal->link + "\" lies inside " + *inside +
                           ", and the link's origin lies inside its own collision shapes, so the link would "
                           "overlap it there; move the goal out of it (by at least the padding)");
  }
}

// Samples the timed pieces at output.dt and verifies them, task by task, as `simulate` reading
// them would (fills the samples, the measurements and the tasks' verdicts of plan). Returns the
// tasks that fail for what a slower timing of the same path removes: the interpolation between
// their samples leaves the reactionless path by more than the attitude tolerance, or their
// jerk exceeds a limits.joint_jerk_rad_s3 the mission sets (slowdowns: how often each task has
// been slowed by half).
std::vector<std::size_t> sampleAndVerify(const Mission& mission, const MissionScene& scene,
                                         const std::vector<TimedTaskPiece>& timed,
                                         const std::vector<std::unique_ptr<TaskGoal>>& goals,
                                         const Eigen::Quaterniond& held, const std::vector<int>& slowdowns,
                                         MissionPlan& plan) {
  // Uniform samples over all pieces; the driven rates projected onto their reactionless
  // subspace and the compensators' rates recomputed from them, so the written velocities are
  // reactionless to rounding.
  const RobotModel& model = *scene.model;
  const int n = model.numJoints();
  const double padding = mission.robot.padding_m;
  const double clock = timed.empty() ? 0.0 : timed.back().start + timed.back().timed.duration();
  CollisionWorkspace cws(*scene.world);
  std::vector<std::size_t> slow;
  const double dt = mission.output.dt;
  const std::size_t N = static_cast<std::size_t>(std::ceil(clock / dt - 1e-9));
  checkTrajectorySize(mission.source, clock, N + 1, static_cast<std::size_t>(n), dt);  // before the samples take memory
  RnsScratch scratch(model);
  Workspace& ws = scratch.ws;
  std::size_t piece = 0;
  for (std::size_t i = 0; i <= N; ++i) {
    TrajectorySample s;
    s.t = static_cast<double>(i) * dt;
    while (piece + 1 < timed.size() && s.t >= timed[piece + 1].start) ++piece;
    if (timed.empty()) {
      s.q = scene.q_start;
      s.dq = s.ddq = Eigen::VectorXd::Zero(n);
    } else {
      const TimedTaskPiece& tp = timed[piece];
      tp.timed.evaluate(s.t - tp.start, s.q, s.dq, s.ddq);
      tp.system->couplingMaps(scratch, s.q);
      const Eigen::VectorXd dq_a = scratch.P * tp.system->statePart(s.dq).head(tp.system->numDriven());
      s.dq = tp.system->fullRates(tp.system->stateRates(scratch, dq_a));
    }
    plan.trajectory.samples.push_back(std::move(s));
  }

  // The plan's own attitude integration over the written samples (along their C2 interpolant,
  // the one `simulate` follows: trajectory/sample_interpolation.hpp; RK4 steps of at most
  // kMeasureStep, the error taken after every step, so a coarse output.dt shows what happens
  // between samples), then the base position from the fixed CoM, and the clearance of every
  // sample.
  const std::vector<TrajectorySample>& S = plan.trajectory.samples;
  const SampleInterpolant motion(S);
  const int substeps = std::max(kMinMeasureSteps, static_cast<int>(std::ceil(dt / kMeasureStep - 1e-9)));
  Eigen::Quaterniond att = held;
  plan.clearance_m_min = INFINITY;
  std::vector<double> sample_clearance(plan.trajectory.samples.size());
  std::vector<double> interval_attitude_error(plan.trajectory.samples.size(), 0.0);  // over (t_i-1, t_i]
  Eigen::VectorXd ddq_unused;
  for (std::size_t i = 0; i < plan.trajectory.samples.size(); ++i) {
    TrajectorySample& s = plan.trajectory.samples[i];
    if (i > 0) {
      const double t0 = plan.trajectory.samples[i - 1].t, h = (s.t - t0) / substeps;
      for (int k = 0; k < substeps; ++k) {
        att = integrateBaseAttitude(
            model, ws, [&](double t, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { motion.evaluate(i, t, qs, dqs, ddq_unused); },
            t0 + k * h, t0 + (k + 1) * h, 1, att);
        interval_attitude_error[i] = std::max(interval_attitude_error[i], rotationAngle(held, att));
      }
    }
    s.q_IB = att;
    forwardKinematics(model, ws, s.q);
    compositeInertias(model, ws);
    s.p_IB = basePositionForCom(ws, att.toRotationMatrix(), scene.r_IG);
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = att.toRotationMatrix();
    X_IB.translation() = s.p_IB;
    ClearanceResult cr;
    sample_clearance[i] = clearance(*scene.world, cws, X_IB, s.q, ClearanceRequest{}, cr);
    plan.clearance_m_min = std::min(plan.clearance_m_min, sample_clearance[i]);
    plan.attitude_error_rad_max = std::max(plan.attitude_error_rad_max, interval_attitude_error[i]);
  }

  // Clearance over the sample interval (t_i-1, t_i]: the distance of two bodies changes no
  // faster than the points of the robot move, at most pointSpeedBound (RnsSystem; the same for
  // every task's system: wheels, which spin in place, count 0) of a bound on the joint rates of
  // the interpolant there (SampleInterpolant::rateBound), so between two checks c_a, c_b a
  // displacement bound d leaves at least (c_a + c_b - d) / 2. Where that is below the padding
  // the interval is halved, with a check at the new point, up to kClearanceHalvings times; the
  // lower bound is returned.
  const auto intervalClearance = [&](std::size_t i) {
    if (timed.empty() || !std::isfinite(sample_clearance[i])) return sample_clearance[i];
    const RnsSystem& sys = *timed.front().system;
    const Eigen::Quaterniond att_mid = S[i - 1].q_IB.slerp(0.5, S[i].q_IB);
    Eigen::VectorXd qm, dqm, ddqm;
    std::function<double(double, double, double, double, int)> bound = [&](double t0, double t1, double c0, double c1,
                                                                            int halvings) {
      const double d = sys.pointSpeedBound(sys.statePart(motion.rateBound(i, t0, t1))) * (t1 - t0);
      const double low = std::min({c0, c1, 0.5 * (c0 + c1 - d)});
      if (low >= padding || halvings == 0) return low;
      const double tm = 0.5 * (t0 + t1);
      motion.evaluate(i, tm, qm, dqm, ddqm);
      forwardKinematics(model, ws, qm);
      compositeInertias(model, ws);
      Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
      X_IB.linear() = att_mid.toRotationMatrix();
      X_IB.translation() = basePositionForCom(ws, X_IB.linear(), scene.r_IG);
      ClearanceResult cr;
      const double cm = clearance(*scene.world, cws, X_IB, qm, ClearanceRequest{}, cr);
      return std::min(bound(t0, tm, c0, cm, halvings - 1), bound(tm, t1, cm, c1, halvings - 1));
    };
    return bound(S[i - 1].t, S[i].t, sample_clearance[i - 1], sample_clearance[i], kClearanceHalvings);
  };

  // Verification of the written samples, task by task: "solved" is what `simulate` reading
  // them would say. The goal at the task's end (the samples' interpolant there), the
  // attitude tolerance, clearance >= padding at the samples and between them, every limit.
  const double tolerance = mission.reaction.attitude_tolerance_rad;
  SampleLimitSpec spec;
  spec.is_wheel.assign(n, false);
  for (int j : scene.wheels) spec.is_wheel[j] = true;
  spec.velocity_scale = mission.limits.joint_velocity_scale;
  spec.acceleration = mission.limits.joint_acceleration_rad_s2;
  spec.jerk = mission.limits.joint_jerk_rad_s3;
  SampleLimits all_limits;
  for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
    TaskReport& r = plan.tasks[t];
    plan.trajectory.tasks.push_back(TaskSpan{r.name, r.start_s, r.end_s});
    r.clearance_m = INFINITY;
    double clearance_bound = INFINITY;
    const bool last = t + 1 == plan.tasks.size();  // the samples after the end (rest) count for it
    std::size_t first = S.size(), end = 0;  // the task's samples: first .. end
    for (std::size_t i = 0; i < S.size(); ++i) {
      const double ts = S[i].t;
      if (ts >= r.start_s - 1e-12 && ts <= r.end_s + dt) {
        r.clearance_m = std::min(r.clearance_m, sample_clearance[i]);
        first = std::min(first, i), end = i;
      }
      // The interval (t_i-1, t_i] belongs to the task that holds its midpoint.
      const double mid = ts - 0.5 * dt;
      if (i > 0 && mid >= r.start_s && (mid < r.end_s || last)) {
        r.attitude_error_rad = std::max(r.attitude_error_rad, interval_attitude_error[i]);
        clearance_bound = std::min(clearance_bound, intervalClearance(i));
        first = std::min(first, i - 1), end = std::max(end, i);
      }
    }
    if (!r.solved) continue;
    const auto fail = [&](std::string reason) {
      r.solved = false;
      plan.solved = false;
      r.reason = "the written samples " + std::move(reason);
    };
    const SampleLimits limits_here = measureSampleLimits(model, ws, spec, motion, first, end);
    all_limits.merge(limits_here);
    const Eigen::VectorXd q_end = motion.position(r.end_s);
    r.goal_errors = goals[t]->errors(ws, q_end);
    const LimitPeak* exceeded = nullptr;
    std::string what;
    for (const auto& [peak, name] : {std::pair{&limits_here.velocity_fraction, "velocity"},
                                     std::pair{&limits_here.acceleration_fraction, "acceleration"},
                                     std::pair{&limits_here.effort_fraction, "effort"}})
      if (!exceeded && peak->value > 1.0 + kLimitSlack) exceeded = peak, what = name;
    const bool jerk_exceeded = mission.limits.jerk_explicit && limits_here.jerk_fraction.value > 1.0 + kLimitSlack;
    const std::string slower =
        slowdowns[t] ? " even timed " + std::to_string(1 << slowdowns[t]) + " times slower than the limits allow" : "";
    // The written samples are the product: where their interpolation leaves the null space by
    // more than the tolerance (a coarse output.dt), the task is not solved.
    if (r.attitude_error_rad > tolerance) {
      slow.push_back(t);
      fail("turn the base by " + shortNumber(r.attitude_error_rad) + " rad, more than reaction.attitude_tolerance_rad " +
           shortNumber(tolerance) + ": the interpolation between samples " + shortNumber(dt) +
           " s apart departs from the reactionless path" + slower + "; use a smaller output.dt");
    } else if (!goals[t]->satisfied(r.goal_errors))
      fail("miss the goal at the task's end (" + goalErrorText(r.goal_errors) + ")");
    else if (clearance_bound < padding)
      fail("come closer than robot.padding_m " + shortNumber(padding) + " m to an obstacle or another link (" +
           shortNumber(clearance_bound) + " m at or between samples)");
    else if (limits_here.position_excess.value > kLimitSlack)
      fail("leave the URDF limits of joint \"" + model.jointName(limits_here.position_excess.joint) + "\" by " +
           shortNumber(limits_here.position_excess.value));
    else if (exceeded)
      fail("exceed the " + what + " limit of joint \"" + model.jointName(exceeded->joint) + "\" (" +
           shortNumber(exceeded->value) + " of it)");
    else if (jerk_exceeded) {
      // The acceleration steps at the nodes of the C1 path, which the interpolant spreads over
      // a sample interval, fall with the square of a uniform slowdown.
      slow.push_back(t);
      fail("exceed limits.joint_jerk_rad_s3 " + shortNumber(mission.limits.joint_jerk_rad_s3) + " rad/s^3 at joint \"" +
           model.jointName(limits_here.jerk_fraction.joint) + "\" (" + shortNumber(limits_here.jerk_fraction.value) +
           " of it)" + slower + "; raise limits.joint_jerk_rad_s3 (the path's acceleration steps at its nodes, which " +
           "the interpolation spreads over one output.dt, make most of this jerk)");
    }
    plan.task_position_error_m_max = std::max(plan.task_position_error_m_max, r.goal_errors.position_m);
    plan.task_orientation_error_rad_max = std::max(plan.task_orientation_error_rad_max, r.goal_errors.orientation_rad);
    plan.task_joint_error_rad_max = std::max(plan.task_joint_error_rad_max, r.goal_errors.joint_rad);
  }
  plan.limit_fractions = all_limits;
  plan.wheel_speed_fraction_max = all_limits.wheel_speed_fraction.value;
  plan.wheel_torque_fraction_max = all_limits.wheel_torque_fraction.value;
  return slow;
}

MissionPlan planMission(const Mission& mission, const MissionScene& scene, const PlanOptions& options) {
  const RobotModel& model = *scene.model;
  const int n = model.numJoints();
  MissionPlan plan;
  plan.seed = mission.planner.seed;
  plan.compensator_condition = scene.compensator_condition;
  plan.trajectory.joint_names = model.jointNames();
  plan.trajectory.dt = mission.output.dt;

  // Arm joints: URDF velocity x joint_velocity_scale, the mission's acceleration and jerk; wheels:
  // their own speed limit, no acceleration limit of their own; every joint with a URDF effort
  // limit: kEffortShare of it, for the joint torque of the free-floating dynamics (a wheel's
  // torque includes its coupling with the arm).
  TimingLimits limits;
  limits.velocity.resize(n);
  limits.acceleration.resize(n);
  limits.effort.resize(n);
  limits.jerk.resize(n);
  for (int j = 0; j < n; ++j) {
    const Body& b = model.jointBody(j);
    const double v = b.velocity_limit > 0.0 ? b.velocity_limit : kDefaultVelocityLimit;
    const bool wheel = std::find(scene.wheels.begin(), scene.wheels.end(), j) != scene.wheels.end();
    limits.velocity(j) = wheel ? v : v * mission.limits.joint_velocity_scale;
    limits.acceleration(j) = wheel ? INFINITY : mission.limits.joint_acceleration_rad_s2;
    limits.effort(j) = b.effort_limit > 0.0 ? kEffortShare * b.effort_limit : INFINITY;
    limits.jerk(j) = wheel ? INFINITY : mission.limits.joint_jerk_rad_s3;
  }

  const Eigen::Matrix3d R_IB = scene.X_IB_start.linear();
  const Eigen::Quaterniond held(R_IB);
  const double padding = mission.robot.padding_m;
  // Largest point displacement between two collision checks: below the padding, so a motion
  // between two states with clearance >= padding cannot reach contact (see rns_system.hpp).
  const double step = padding > 0.0 ? std::min(padding, 0.02) : 0.005;
  // The steering search plans the driven joints with the wheels' rates following from them; a
  // compensating arm (reaction.compensators) has positions of its own that the path carries,
  // which the control-based planners handle.
  const bool steered = mission.planner.algorithm == PlannerAlgorithm::RrtConnect && scene.compensators.empty();

  CollisionWorkspace cws(*scene.world);
  Workspace timing_ws(model);
  const FreeFloatingBase base{R_IB, scene.r_IG};
  Eigen::VectorXd q = scene.q_start;
  Eigen::Quaterniond attitude = held;
  std::vector<TimedTaskPiece> timed;
  std::vector<std::unique_ptr<RnsSystem>> systems;  // the system of every timed piece
  std::vector<std::unique_ptr<TaskGoal>> goals(mission.tasks.size());  // of every timed task
  double clock = 0.0;
  plan.solved = true;

  for (std::size_t t = 0; t < mission.tasks.size(); ++t) {
    const Mission::Task& task = mission.tasks[t];
    TaskReport report;
    report.name = task.name;
    report.start_s = clock;
    if (!plan.solved) {
      report.reason = "not planned: an earlier task was not solved";
      plan.tasks.push_back(report);
      continue;
    }
    const std::uint64_t budget =
        mission.planner.max_propagations.value_or(steered ? kSteeredWorkBudget : kControlWorkBudget);
    const Eigen::VectorXd q_task_start = q;
    {
      // "only": the wheels absorb every reaction; "assist": one weighted RNS over arm and wheels
      // in which wheel motion is expensive (RnsSystem::drivenField), so the arm nulls what it
      // can and the wheels take the rest; "off": the arm's own RNS.
      const bool with_wheels = mission.reaction.wheels != WheelMode::Off;
      const double wheel_share = mission.reaction.wheels == WheelMode::Assist ? kAssistWheelShare : INFINITY;
      auto sys = std::make_unique<RnsSystem>(taskSystem(model, scene, with_wheels, q, wheel_share));
      RnsScratch scratch(model);
      const TaskGoal goal(*sys, task, R_IB, scene.r_IG);
      report.rns_dimension = sys->rnsDimension(scratch, q);
      report.goal_dimension = goal.effectiveDimension(scratch.ws, q);
      report.wheels_used = with_wheels;
      for (int j : sys->stateJoints()) report.moving_joints.push_back(model.jointName(j));
      report.goal_errors = goal.errors(scratch.ws, q);
      SearchRequest search;
      search.system = sys.get();
      search.goal = &goal;
      search.collision_free = [&](const Eigen::VectorXd& qf) { return !inCollision(*scene.world, cws, base, qf); };
      search.seed = mission.planner.seed + static_cast<std::uint32_t>(7919 * t);
      search.max_work = budget;
      search.time_limit_s = mission.planner.time_limit_s;
      search.step = step;
      search.interrupt = options.interrupt;
      if (options.progress) search.progress = [&](const SearchProgress& p) { options.progress(task.name, p); };
      std::vector<PathPiece> pieces;
      bool found_path = false, interrupted = false;
      std::string reason;
      if (steered) {
        SteeredPlanRequest req;
        static_cast<SearchRequest&>(req) = search;
        req.start = sys->statePart(q).head(sys->numDriven());
        const SteeredPlanResult found = planTaskSteered(req);
        report.planning_time_s = found.planning_time_s;
        report.propagations = found.work;
        report.time_cap_hit = found.time_cap_hit;
        found_path = found.solved, interrupted = found.interrupted, reason = found.reason;
        if (found.solved) pieces = steeredPieces(*sys, scratch, found.path, q);
      } else {
        TaskPlanRequest req;
        static_cast<SearchRequest&>(req) = search;
        req.start = sys->statePart(q);
        // rrtconnect with a compensating arm: the control planner of the same family runs.
        req.algorithm = mission.planner.algorithm == PlannerAlgorithm::RrtConnect ? PlannerAlgorithm::Rrt
                                                                                    : mission.planner.algorithm;
        const TaskPlanResult found = planTask(req);
        report.planning_time_s = found.planning_time_s;
        report.propagations = found.propagations;
        report.time_cap_hit = found.time_cap_hit;
        found_path = found.solved, interrupted = found.interrupted, reason = found.reason;
        if (found.solved) pieces = reintegrate(*sys, scratch, goal, found, req.start, step, attitude, held);
      }
      plan.interrupted = plan.interrupted || interrupted;
      if (!found_path) {
        // Which limit ended the search and the knob that raises it; with idle wheels, how to let
        // them help; a nearer intermediate goal shortens what one search must find.
        const bool idle_wheels = mission.reaction.wheels == WheelMode::Off && !scene.wheels.empty();
        std::ostringstream help;
        if (!interrupted && (report.time_cap_hit || report.propagations >= budget)) {
          if (report.time_cap_hit)
            help << "; the time limit ended the search: raise planner.time_limit_s (now "
                 << shortNumber(mission.planner.time_limit_s) << " s) or plan --time-limit";
          else
            help << "; the work budget ended the search: raise planner.max_propagations (now " << budget
                 << (mission.planner.max_propagations ? "" : ", the default") << ")";
          help << (idle_wheels ? "; or let the reaction wheels help (reaction.wheels \"assist\")" : "")
               << "; or add a task with a nearer intermediate goal before this one";
        }
        report.reason = reason + help.str();
      } else {
        for (PathPiece& piece : pieces) {
          TimedTaskPiece tp;
          tp.timed = timeParametrize(std::move(piece), limits, model, timing_ws);
          tp.start = clock;
          tp.system = sys.get();
          tp.task = t;
          clock += tp.timed.duration();
          q = tp.timed.path.q.back();
          timed.push_back(std::move(tp));
        }
        // The re-integrated path is what gets timed and written: its end must meet the goal.
        report.goal_errors = goal.errors(scratch.ws, q);
        const bool timing_ends = std::isfinite(clock);
        report.solved = timing_ends && goal.satisfied(report.goal_errors);
        if (!timing_ends)
          report.reason = "the found path cannot be timed: the time parametrization's admissible speed falls to zero "
                          "inside it, so its duration does not end; plan again with another planner.seed or with "
                          "planner.algorithm \"rrtconnect\"";
        else if (!report.solved)
          report.reason = "the re-integrated path ends outside the goal's tolerance (" + goalErrorText(report.goal_errors) +
                          "); q: " + configurationText(model, q);
        goals[t] = std::make_unique<TaskGoal>(goal);
        systems.push_back(std::move(sys));
      }
    }
    report.end_s = clock;
    report.duration_s = clock - report.start_s;
    if (!report.solved) {
      plan.solved = false;
      plan.tasks.push_back(report);
      continue;
    }

    // What a direct joint-space interpolation from the task's start to its end would do.
    Workspace ws(model);
    const Eigen::VectorXd delta = q - q_task_start;
    const Eigen::Quaterniond baseline = integrateBaseAttitude(
        model, ws, [&](double s, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { qs = q_task_start + s * delta, dqs = delta; },
        0.0, 1.0, kBaselineSteps, held);
    report.baseline_attitude_error_rad = rotationAngle(held, baseline);
    plan.tasks.push_back(report);
  }

  // Sampling and verification. A task that fails only because its samples are too far apart
  // along the path for their interpolation to stay reactionless, or because their jerk
  // exceeds a jerk limit the mission sets, is timed again at half the speed (velocity / 2,
  // acceleration / 4, jerk / 8 of each limit: the same path, slowed uniformly), at most
  // kSlowdowns times and while the samples stay within the output bound: the interpolant's
  // departure from the path falls at least with the square of the path length between
  // samples, and its jerk at least with the square of the speed (the acceleration steps at the
  // path's nodes scale with s_dot^2, the rest of the jerk with s_dot^3).
  MissionPlan planned = plan;
  std::vector<int> slowdowns(mission.tasks.size(), 0);
  for (;;) {
    plan = planned;
    std::vector<std::size_t> slow = sampleAndVerify(mission, scene, timed, goals, held, slowdowns, plan);
    slow.erase(std::remove_if(slow.begin(), slow.end(), [&](std::size_t t) { return slowdowns[t] >= kSlowdowns; }),
               slow.end());
    if (slow.empty()) break;
    std::vector<TimedTaskPiece> slower = timed;
    for (std::size_t t : slow) ++slowdowns[t];
    for (TimedTaskPiece& tp : slower) {
      if (std::find(slow.begin(), slow.end(), tp.task) == slow.end()) continue;
      const double f = std::ldexp(1.0, -slowdowns[tp.task]);
      TimingLimits slowed = limits;
      slowed.velocity *= f;
      slowed.acceleration *= f * f;
      slowed.jerk *= f * f * f;
      tp.timed = timeParametrize(std::move(tp.timed.path), slowed, model, timing_ws);
    }
    double clock_slower = 0.0;
    std::size_t k = 0;
    std::vector<TaskReport> tasks = planned.tasks;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      tasks[t].start_s = clock_slower;
      for (; k < slower.size() && slower[k].task == t; ++k) slower[k].start = clock_slower, clock_slower += slower[k].timed.duration();
      tasks[t].end_s = clock_slower;
      tasks[t].duration_s = clock_slower - tasks[t].start_s;
    }
    const auto samples = static_cast<std::size_t>(std::ceil(clock_slower / mission.output.dt - 1e-9)) + 1;
    if (!trajectoryFits(samples, static_cast<std::size_t>(n))) break;  // keep this verdict
    timed = std::move(slower);
    planned.tasks = std::move(tasks);
  }

  // The wheel schedule: torques from the inverse dynamics at the samples, as report.json's
  // wheel_torque_fraction_max measures them (sampleJointForces).
  const std::vector<TrajectorySample>& S = plan.trajectory.samples;
  if (!scene.wheels.empty()) {
    WheelSchedule w;
    for (int j : scene.wheels) w.wheels.push_back(model.jointName(j));
    const SampleInterpolant motion(S);
    Eigen::VectorXd tau;
    for (std::size_t i = 0; i < S.size(); ++i) {
      sampleJointForces(model, timing_ws, motion, i, tau);
      Eigen::VectorXd speed(scene.wheels.size()), momentum(scene.wheels.size()), torque(scene.wheels.size());
      for (std::size_t k = 0; k < scene.wheels.size(); ++k) {
        const int j = scene.wheels[k];
        speed(k) = S[i].dq(j);
        momentum(k) = rotorInertia(model, j) * speed(k);
        torque(k) = tau(j);
      }
      plan.wheel_momentum_max = std::max(plan.wheel_momentum_max, momentum.cwiseAbs().maxCoeff());
      if (i + 1 == S.size()) plan.wheel_momentum_final = momentum.cwiseAbs().maxCoeff();
      w.t.push_back(S[i].t);
      w.speed.push_back(speed);
      w.momentum.push_back(momentum);
      w.torque.push_back(torque);
    }
    plan.wheels = std::move(w);
  }
  return plan;
}

nlohmann::json reportJson(const Mission& mission, const MissionPlan& plan) {
  nlohmann::json j;
  j["rnsplan_version"] = RNSPLAN_VERSION;
  j["mission"] = mission.name;
  j["seed"] = plan.seed;
  j["solved"] = plan.solved;
  if (plan.interrupted) j["reason"] = "interrupted";
  nlohmann::json tasks = nlohmann::json::array();
  for (const TaskReport& r : plan.tasks) {
    nlohmann::json t{{"name", r.name},
                     {"solved", r.solved},
                     {"planning_time_s", r.planning_time_s},
                     {"duration_s", r.duration_s},
                     {"start_s", r.start_s},
                     {"end_s", r.end_s},
                     {"propagations", r.propagations},
                     {"time_limit_hit", r.time_cap_hit},
                     {"rns_dimension", r.rns_dimension},
                     {"goal_dimension", r.goal_dimension},
                     {"wheels_used", r.wheels_used},
                     {"moving_joints", r.moving_joints},
                     {"attitude_error_rad", r.attitude_error_rad},
                     {"baseline_attitude_error_rad", r.baseline_attitude_error_rad},
                     {"clearance_m", finiteOrNull(r.clearance_m)},
                     {"position_error_m", r.goal_errors.position_m},
                     {"orientation_error_rad", r.goal_errors.orientation_rad},
                     {"joint_error_rad", r.goal_errors.joint_rad}};
    if (!r.solved) t["reason"] = r.reason;
    tasks.push_back(t);
  }
  j["tasks"] = tasks;
  j["attitude_error_rad_max"] = plan.attitude_error_rad_max;
  j["clearance_m_min"] = finiteOrNull(plan.clearance_m_min);
  j["wheel_speed_fraction_max"] = plan.wheel_speed_fraction_max;
  j["wheel_torque_fraction_max"] = plan.wheel_torque_fraction_max;
  // Peak fraction of each limit over the written samples, with the joint where it peaks.
  nlohmann::json fractions;
  const SampleLimits& l = plan.limit_fractions;
  for (const auto& [name, peak] : {std::pair{"velocity", &l.velocity_fraction}, std::pair{"acceleration", &l.acceleration_fraction},
                                   std::pair{"jerk", &l.jerk_fraction},
                                   std::pair{"effort", &l.effort_fraction}, std::pair{"wheel_speed", &l.wheel_speed_fraction},
                                   std::pair{"wheel_torque", &l.wheel_torque_fraction}})
    fractions[name] = {{"fraction", peak->value},
                       {"joint", peak->joint >= 0 ? nlohmann::json(plan.trajectory.joint_names[peak->joint]) : nlohmann::json(nullptr)}};
  // The jerk is a check only where the mission sets limits.joint_jerk_rad_s3.
  fractions["jerk"]["enforced"] = mission.limits.jerk_explicit;
  j["limit_fractions"] = fractions;
  j["task_position_error_m_max"] = plan.task_position_error_m_max;
  j["task_orientation_error_rad_max"] = plan.task_orientation_error_rad_max;
  j["task_joint_error_rad_max"] = plan.task_joint_error_rad_max;
  j["wheels"] = toString(mission.reaction.wheels);
  if (std::isfinite(plan.compensator_condition)) j["compensator_condition"] = plan.compensator_condition;
  if (plan.wheels) {
    j["wheel_momentum_max_Nms"] = plan.wheel_momentum_max;
    j["wheel_momentum_final_Nms"] = plan.wheel_momentum_final;
  }
  return j;
}

}  // namespace rnsplan
