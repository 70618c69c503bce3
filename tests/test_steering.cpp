// Steering-function tests: connections across the RNS distribution land exactly on their target
// with zero attitude change (checked by an independent attitude integration of the returned
// nodes), are pure functions of their endpoints, and the weighted arm + wheel field of "assist"
// is reactionless for arm and wheels together.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "collision/collision_query.hpp"

#include "dynamics/free_floating.hpp"
#include "dynamics/rns.hpp"
#include "mission/mission.hpp"
#include "planners/mission_planner.hpp"
#include "planners/rns_steering.hpp"
#include "planners/task_goal.hpp"
#include "trajectory/time_parametrization.hpp"

namespace rnsplan {
namespace {

const std::string kSource = RNSPLAN_SOURCE_DIR;

// Base rotation along the C1 Hermite curve through the path's nodes and rates (the curve the
// planner hands to the timing), RK4 with 8 sub-steps per interval.
double attitudeChange(const RnsSystem& sys, const SteeredPath& path) {
  const RobotModel& model = sys.model();
  Workspace ws(model);
  RnsScratch s(model);
  PathPiece piece;
  piece.ds = 1.0 / static_cast<double>(path.nodes.size() - 1);
  for (std::size_t k = 0; k < path.nodes.size(); ++k) {
    piece.q.push_back(sys.fullFromDriven(s, path.nodes[k]));
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(model.numJoints());
    for (int i = 0; i < sys.numDriven(); ++i) dq(sys.driven()[i]) = path.rates[k](i);
    piece.tangent.push_back(dq);
  }
  const Eigen::Quaterniond q = integrateBaseAttitude(
      model, ws, [&](double x, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { qs = piece.at(x), dqs = piece.slope(x); },
      0.0, piece.length(), 8 * static_cast<int>(path.nodes.size() - 1), Eigen::Quaterniond::Identity());
  return Eigen::AngleAxisd(q).angle();
}

TEST(RnsSteering, ConnectsAcrossTheDistributionWithoutTurningTheBase) {
  const Mission mission = parseMissionFile(kSource + "/missions/servicer7-reach-handle.json");
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const RnsSystem sys = taskSystem(model, scene, false, scene.q_start);
  RnsScratch s(model);
  SteeringOptions options;
  options.step = 0.01;
  const RnsSteering steering(sys, options);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::VectorXd from = sys.statePart(scene.q_start).head(sys.numDriven());
  int solved = 0;
  const int trials = 10;
  for (int trial = 0; trial < trials; ++trial) {
    // A target reachable by construction: the end of a random Fourier control of the RNS
    // field (loops of ~0.4 rad amplitude), so its displacement has a part across the 4-D
    // distribution (7 joints); the steering function is not told that control.
    Eigen::MatrixXd witness(sys.numDriven(), 2 * options.harmonics + 1);
    for (int i = 0; i < witness.rows(); ++i)
      for (int m = 0; m < witness.cols(); ++m) witness(i, m) = (m == 0 ? 0.1 : 0.4) * unit(rng);
    const Eigen::VectorXd to = steering.integrate(s, from, witness, 400, nullptr, nullptr);
    SteeredPath path;
    std::uint64_t work = 0;
    if (!steering.steer(s, from, to, path, work)) continue;
    ++solved;
    EXPECT_EQ(path.nodes.front(), from);
    EXPECT_EQ(path.nodes.back(), to);
    // Reactionless at every node to rounding ...
    for (std::size_t k = 0; k < path.nodes.size(); ++k) {
      angularCoupling(model, s.ws, sys.fullFromDriven(s, path.nodes[k]));
      Eigen::VectorXd dq = Eigen::VectorXd::Zero(model.numJoints());
      for (int i = 0; i < sys.numDriven(); ++i) dq(sys.driven()[i]) = path.rates[k](i);
      ASSERT_LT(baseAngularVelocity(s.ws, dq).norm(), 1e-12 * std::max(1.0, dq.norm()));
    }
    // ... and along the interpolated curve (RK4 nodes at <= 1 cm of point motion: ~1e-12 rad
    // expected; 1e-9 is 1000 times below the missions' 1e-6 tolerance).
    const double steered_turn = attitudeChange(sys, path);
    EXPECT_LT(steered_turn, 1e-9) << "trial " << trial;
    // A straight joint-space line to the same target would turn the base: the target really
    // lies across the distribution.
    Workspace ws(model);
    const Eigen::VectorXd qa = sys.fullFromDriven(s, from), qb = sys.fullFromDriven(s, to);
    const Eigen::Quaterniond straight = integrateBaseAttitude(
        model, ws, [&](double x, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { qs = qa + x * (qb - qa), dqs = qb - qa; },
        0.0, 1.0, 200, Eigen::Quaterniond::Identity());
    EXPECT_GT(Eigen::AngleAxisd(straight).angle(), 100.0 * std::max(steered_turn, 1e-9));
    // Pure function of the endpoints: the same request gives the same nodes.
    SteeredPath again;
    ASSERT_TRUE(steering.steer(s, from, to, again, work));
    EXPECT_EQ(again.nodes.size(), path.nodes.size());
    EXPECT_EQ(again.nodes[path.nodes.size() / 2], path.nodes[path.nodes.size() / 2]);
  }
  EXPECT_GE(solved, 8) << "of " << trials;
}

TEST(RnsSystem, StraightSegmentTurnIsTheCouplingToFirstOrderAndReversesWithTheSegment) {
  const Mission mission = parseMissionFile(kSource + "/missions/servicer7-reach-handle.json");
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const RnsSystem sys = taskSystem(model, scene, false, scene.q_start);
  RnsScratch s(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::VectorXd from = sys.statePart(scene.q_start).head(sys.numDriven());
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd d(sys.numDriven());
    for (int i = 0; i < d.size(); ++i) d(i) = unit(rng);
    // A short segment: the turn is w0 = -Hw^-1 Hbar dq at its midpoint times its length, up to
    // third-order terms (relative error ~ |h|^2).
    const double h = 1e-3;
    const Eigen::VectorXd to = from + h * d;
    const Eigen::VectorXd mid = sys.fullFromDriven(s, from + 0.5 * h * d);
    Workspace ws(model);
    angularCoupling(model, ws, mid);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(model.numJoints());
    for (int i = 0; i < sys.numDriven(); ++i) dq(sys.driven()[i]) = h * d(i);
    const Eigen::Vector3d expected = baseAngularVelocity(ws, dq);
    const Eigen::Vector3d turn = sys.straightSegmentTurn(s, from, to);
    EXPECT_LT((turn - expected).norm(), 1e-5 * expected.norm()) << turn.transpose() << " vs " << expected.transpose();
    // A long segment run backwards undoes its rotation (w0 depends on q only): R(b -> a) = R(a -> b)^T.
    const Eigen::VectorXd far = from + 0.8 * d;
    int steps = 0;
    const Eigen::Vector3d forward = sys.straightSegmentTurn(s, from, far, &steps);
    const Eigen::Vector3d backward = sys.straightSegmentTurn(s, far, from);
    EXPECT_GE(steps, 4);
    EXPECT_GT(forward.norm(), 1e-3);
    EXPECT_LT((forward + backward).norm(), 1e-6 * forward.norm());
  }
}

TEST(TaskGoal, SolveNearMovesOnlyTheGoalJointsForAJointGoalAndMeetsALinkGoal) {
  const Mission mission = parseMissionFile(kSource + "/missions/servicer7-reach-handle.json");
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const RnsSystem sys = taskSystem(model, scene, false, scene.q_start);
  RnsScratch s(model);
  const Eigen::VectorXd from = sys.statePart(scene.q_start).head(sys.numDriven());
  // Minimum-norm steps: a goal on three joints leaves the other four where they were.
  Mission::Task stow;
  stow.name = "stow";
  stow.goal = Mission::JointGoal{{{"arm_j4", 0.7}, {"arm_j5", -0.4}, {"arm_j6", 0.3}}};
  const TaskGoal joint_goal(sys, stow, scene.X_IB_start.linear(), scene.r_IG);
  Eigen::VectorXd x = from;
  std::uint64_t work = 0;
  ASSERT_TRUE(joint_goal.solveNear(s, x, work));
  EXPECT_GT(work, 0u);
  const Eigen::VectorXd q = sys.fullFromDriven(s, x);
  for (int j = 0; j < model.numJoints(); ++j) {
    const std::string& name = model.jointName(j);
    const double target = name == "arm_j4" ? 0.7 : name == "arm_j5" ? -0.4 : name == "arm_j6" ? 0.3 : scene.q_start(j);
    const double allowed = (name == "arm_j4" || name == "arm_j5" || name == "arm_j6")
                               ? TaskGoal::kIkAccept * stow.tolerance.joint_rad
                               : 1e-15;
    EXPECT_LE(std::abs(q(j) - target), allowed) << name;
  }
  // The shipped link goal: its error at the solution is within the acceptance, measured by
  // TaskGoal::errors (the goal's own report of position error in metres).
  const TaskGoal link_goal(sys, mission.tasks[0], scene.X_IB_start.linear(), scene.r_IG);
  x = from;
  ASSERT_TRUE(link_goal.solveNear(s, x, work));
  const GoalErrors e = link_goal.errors(s.ws, sys.fullFromDriven(s, x));
  EXPECT_LE(e.position_m, TaskGoal::kIkAccept * mission.tasks[0].tolerance.position_m + 1e-12);
  EXPECT_TRUE(link_goal.satisfied(e));
}

// The seed's loops move the configuration across the distribution by the requested gap to first
// order: the across part of the endpoint error, relative to the gap, shrinks with the gap (as
// sqrt(gap), the loops' third-order terms over their second-order area), on servicer7, whose
// brackets are weak (sigma_b ~ 3e-4 rad/rad^2: the loops are large for a small gap).
TEST(RnsSteering, BracketSeedMovesAcrossTheDistributionByTheGapToFirstOrder) {
  const Mission mission = parseMissionFile(kSource + "/missions/servicer7-reach-handle.json");
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const RnsSystem sys = taskSystem(model, scene, false, scene.q_start);
  RnsScratch s(model);
  const RnsSteering steering(sys, SteeringOptions{});
  const int na = sys.numDriven(), nb = 2 * steering.options().harmonics + 1;
  const Eigen::VectorXd from = sys.statePart(scene.q_start).head(na);
  Eigen::VectorXd along;
  Eigen::MatrixXd Pi;
  sys.drivenField(s, from, Eigen::VectorXd::Zero(na), along, &Pi);
  const Eigen::MatrixXd across_projector = Eigen::MatrixXd::Identity(na, na) - Pi;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd direction(na);
    for (int i = 0; i < na; ++i) direction(i) = unit(rng);
    direction = across_projector * direction;
    direction.normalize();
    std::vector<double> relative;
    for (const double gap : {1e-7, 1e-9}) {
      Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(na, nb);
      ASSERT_TRUE(steering.bracketSeed(s, from, gap * direction, lambda));
      EXPECT_GT(lambda.rightCols(nb - 1).norm(), 0.0);
      const Eigen::VectorXd end = steering.integrate(s, from, lambda, 2000, nullptr, nullptr);
      relative.push_back((across_projector * (end - from) - gap * direction).norm() / gap);
    }
    EXPECT_LT(relative[1], 0.1) << "trial " << trial;
    EXPECT_LT(relative[1], 0.5 * relative[0]) << "trial " << trial;
  }
}

TEST(RnsSteering, AssistFieldIsReactionlessForArmAndWheelsTogether) {
  const Mission mission = parseMissionFile(kSource + "/missions/servicer7-wheels-assist.json");
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  RnsSystem sys = taskSystem(model, scene, true, scene.q_start, 0.1);
  RnsScratch s(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::VectorXd x = sys.statePart(scene.q_start).head(sys.numDriven());
  double wheel_share_sum = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd v(sys.numDriven());
    for (int i = 0; i < v.size(); ++i) v(i) = unit(rng);
    Eigen::VectorXd dq_a;
    sys.drivenField(s, x, v, dq_a);
    sys.couplingMaps(s, sys.fullFromDriven(s, x));
    const Eigen::VectorXd rates = sys.fullRates(sys.stateRates(s, dq_a));
    angularCoupling(model, s.ws, sys.fullFromDriven(s, x));
    EXPECT_LT(baseAngularVelocity(s.ws, rates).norm(), 1e-12 * std::max(1.0, rates.norm()));
    // The arm still nulls part of the reaction itself: the wheels take less angular momentum
    // than they would if the arm moved with v unchanged ("only").
    Eigen::VectorXd arm = Eigen::VectorXd::Zero(model.numJoints());
    for (int i = 0; i < sys.numDriven(); ++i) arm(sys.driven()[i]) = v(i);
    const double only = (s.ws.Hbar * arm).norm();
    Eigen::VectorXd arm_a = Eigen::VectorXd::Zero(model.numJoints());
    for (int i = 0; i < sys.numDriven(); ++i) arm_a(sys.driven()[i]) = dq_a(i);
    wheel_share_sum += (s.ws.Hbar * arm_a).norm() / only;
  }
  // Closed form: in an eigen-direction of Hbar_a Hbar_a^T (eigenvalue a_i) the wheels keep
  // e b / (a_i + e b) of the reaction, e b ~ 0.1 mean(a) for three orthogonal wheels of equal
  // inertia (b = tr(Hbar_w Hbar_w^T) / 3): 0.09 where a_i is the mean, more only along weakly
  // coupled directions. servicer7 averages 0.074; 0.15 leaves a factor of two.
  EXPECT_LT(wheel_share_sum / 20.0, 0.15);
}

TEST(PlannerReach, FullJointGoalAtTheEndOfAReactionlessWalkIsSolvedAndSimulated) {
  // planar3: three joints, coupling rank 1, RNS dimension 2, so a full joint goal (dimension 3)
  // lies across the distribution. Goals at the end of random reactionless Fourier controls (the
  // witnesses: a zero-disturbance path exists) must be solved, and `simulate` (an independent
  // free-floating integration of the written CSV) must find the attitude within tolerance.
  namespace fs = std::filesystem;
  const std::string base = kSource + "/missions/planar3-reach.json";
  const Mission mission = parseMissionFile(base);
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const RnsSystem sys = taskSystem(model, scene, false, scene.q_start);
  RnsScratch s(model);
  const RnsSteering steering(sys, SteeringOptions{});
  CollisionWorkspace cws(*scene.world);
  const FreeFloatingBase placement{scene.X_IB_start.linear(), scene.r_IG};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::VectorXd from = sys.statePart(scene.q_start).head(sys.numDriven());
  const fs::path dir = fs::temp_directory_path() / ("rnsplan_reach_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int goals = 0;
  for (int trial = 0; trial < 20 && goals < 3; ++trial) {
    Eigen::MatrixXd witness(sys.numDriven(), 5);
    for (int i = 0; i < witness.rows(); ++i)
      for (int m = 0; m < witness.cols(); ++m) witness(i, m) = (m == 0 ? 0.6 : 0.5) * unit(rng);
    SteeredPath walk;
    steering.integrate(s, from, witness, 400, nullptr, &walk);
    bool free = true;
    for (const Eigen::VectorXd& x : walk.nodes)
      free = free && (x.array() >= sys.lower().array()).all() && (x.array() <= sys.upper().array()).all() &&
             !inCollision(*scene.world, cws, placement, sys.fullFromDriven(s, x));
    if (!free) continue;
    ++goals;
    nlohmann::json m = nlohmann::json::parse(std::ifstream(base));
    m["robot"]["urdf"] = kSource + "/robots/planar3/planar3.urdf";
    m["name"] = "walk" + std::to_string(goals);
    nlohmann::json joints;
    for (int i = 0; i < sys.numDriven(); ++i) joints[model.jointName(sys.driven()[i])] = walk.nodes.back()(i);
    m["tasks"] = {{{"name", "walk-goal"}, {"goal", {{"joints", joints}}}, {"tolerance", {{"joint_rad", 0.01}}}}};
    m["expect"] = {{"solved", true}, {"attitude_error_rad_max", 1e-6}};
    m["planner"]["time_limit_s"] = 600;  // the work budget ends the search, not the clock
    const fs::path file = dir / ("walk" + std::to_string(goals) + ".json"), out = dir / ("out" + std::to_string(goals));
    std::ofstream(file) << m.dump(2);
    const std::string cli = RNSPLAN_CLI;
    ASSERT_EQ(WEXITSTATUS(std::system((cli + " plan " + file.string() + " -o " + out.string() + " --quiet >/dev/null 2>&1").c_str())), 0)
        << "walk goal " << goals << " not solved: " << std::ifstream(out / "report.json").rdbuf();
    const std::string sim = (out / "sim.json").string();
    ASSERT_EQ(WEXITSTATUS(std::system((cli + " simulate " + file.string() + " " + (out / "trajectory.csv").string() +
                                       " --json > " + sim + " 2>/dev/null").c_str())), 0);
    const nlohmann::json r = nlohmann::json::parse(std::ifstream(sim));
    EXPECT_LE(r["attitude_error_rad_max"].get<double>(), 1e-6) << r.dump();
  }
  EXPECT_EQ(goals, 3);
  fs::remove_all(dir);
}

TEST(PlannerReach, AssistTurnsTheWheelsLessThanOnly) {
  // SPEC: in "assist" the planner prefers less wheel use. The same mission planned with the
  // wheels taking every reaction ("only") must turn the wheels further: their total angle
  // travelled, a property of the path (the peak momentum also depends on the timing, which
  // takes both plans to the wheels' torque limits).
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rnsplan_assist_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  nlohmann::json m = nlohmann::json::parse(std::ifstream(kSource + "/missions/servicer7-wheels-assist.json"));
  m["robot"]["urdf"] = kSource + "/robots/servicer7/servicer7.urdf";
  m["planner"]["time_limit_s"] = 600;  // the work budget ends the search, not the clock
  double travel[2] = {0.0, 0.0};  // rad, summed over the wheels
  for (int k = 0; k < 2; ++k) {
    m["reaction"]["wheels"] = k == 0 ? "assist" : "only";
    const fs::path file = dir / ("m" + std::to_string(k) + ".json"), out = dir / ("out" + std::to_string(k));
    std::ofstream(file) << m.dump(2);
    const std::string cmd = std::string(RNSPLAN_CLI) + " plan " + file.string() + " -o " + out.string() + " --quiet >/dev/null 2>&1";
    ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << m["reaction"]["wheels"];
    const nlohmann::json r = nlohmann::json::parse(std::ifstream(out / "report.json"));
    EXPECT_LE(r["attitude_error_rad_max"].get<double>(), 1e-6);
    std::ifstream csv(out / "trajectory.csv");
    std::string line;
    std::getline(csv, line);
    std::vector<std::size_t> wheel_columns;
    std::stringstream header(line);
    std::size_t column = 0;
    for (std::string name; std::getline(header, name, ','); ++column)
      if (name.rfind("q.rw", 0) == 0) wheel_columns.push_back(column);
    std::vector<double> previous;
    while (std::getline(csv, line)) {
      std::vector<double> row;
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
      if (!previous.empty())
        for (std::size_t c : wheel_columns) travel[k] += std::abs(row[c] - previous[c]);
      previous = row;
    }
  }
  EXPECT_GT(travel[0], 0.0);  // the wheels did help
  // Observed: 286 rad against 574 rad.
  EXPECT_LT(travel[0], 0.8 * travel[1]) << "assist " << travel[0] << " rad, only " << travel[1];
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rnsplan
