// Planner tests: RNS propagation stays reactionless, the written trajectories honour the
// contract (attitude from an independent integration of the CSV, base pose from the fixed CoM,
// limits, rest at the end, goals), blocked or impossible goals fail with a reason, and seeds
// reproduce byte-identical files.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rns.hpp"
#include "mission/mission.hpp"
#include "planners/mission_planner.hpp"
#include "planners/rns_planner.hpp"
#include "trajectory/time_parametrization.hpp"

namespace rnsplan {
namespace {

const std::string kSource = RNSPLAN_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Minimal CSV table: header names and numeric rows (the test's own reader, independent of
// the project's).
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Table readCsv(const std::string& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> v;
    for (std::string c; std::getline(row, c, ',');) v.push_back(std::stod(c));
    t.rows.push_back(v);
  }
  return t;
}

// Runs `rnsplan ARGS` through the shell (ARGS may continue the shell command line).
int runCli(const std::string& args) {
  const std::string cmd = "sh -c '" + std::string(RNSPLAN_CLI) + " " + args + "' >/dev/null 2>&1";
  return WEXITSTATUS(std::system(cmd.c_str()));
}

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rnsplan_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// The planning missions of missions/ (not those `rnsplan control` runs: they have no tasks).
std::vector<std::string> shippedMissions() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/missions"))
    if (e.path().extension() == ".json" && !parseMissionFile(e.path().string()).control)
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RnsPropagation, LongRandomSteeringKeepsTheBaseStill) {
  Mission mission = parseMissionFile(kSource + "/missions/servicer7-reach-handle.json");
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const RnsSystem sys = taskSystem(model, scene, false, scene.q_start);
  RnsScratch scratch(model);
  const TaskGoal goal(sys, mission.tasks[0], scene.X_IB_start.linear(), scene.r_IG);
  std::mt19937 rng(7);
  const double step = 0.01;
  Eigen::VectorXd q = sys.statePart(scene.q_start);
  Workspace ws(model);
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  double path_length = 0.0;
  for (int segment = 0; segment < 20; ++segment) {
    Eigen::VectorXd control(sys.numDriven() + 1);
    for (int k = 0; k < sys.numDriven(); ++k)
      control(k) = std::uniform_real_distribution<double>(sys.lower()(k), sys.upper()(k))(rng);
    control(sys.numDriven()) = 0.0;
    const auto field = [&](const Eigen::VectorXd& x) { return steeringVelocity(sys, scratch, goal, control, x, step); };
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd f0 = field(q);
      // Every stage velocity is reactionless to rounding: |w0| < 1e-12 |dq| (relative).
      angularCoupling(model, ws, sys.fullConfiguration(q));
      Eigen::VectorXd dq_full = Eigen::VectorXd::Zero(model.numJoints());
      for (int i = 0; i < sys.numDriven(); ++i) dq_full(sys.driven()[i]) = f0(i);
      ASSERT_LT(baseAngularVelocity(ws, dq_full).norm(), 1e-12 * std::max(1.0, dq_full.norm()));
      const Eigen::VectorXd q1 = RnsSystem::rk4Step(field, q, step);
      const Eigen::VectorXd f1 = field(q1);
      // Base rotation along the C1 interpolant of the step (the curve the samples describe).
      PathPiece piece;
      piece.ds = step;
      piece.q = {sys.fullConfiguration(q), sys.fullConfiguration(q1)};
      Eigen::VectorXd t0 = Eigen::VectorXd::Zero(model.numJoints()), t1 = t0;
      for (int i = 0; i < sys.numDriven(); ++i) t0(sys.driven()[i]) = f0(i), t1(sys.driven()[i]) = f1(i);
      piece.tangent = {t0, t1};
      attitude = integrateBaseAttitude(
          model, ws, [&](double s, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { qs = piece.at(s), dqs = piece.slope(s); },
          0.0, step, 4, attitude);
      path_length += (q1 - q).norm();
      q = q1;
    }
  }
  ASSERT_GT(path_length, 1.0);  // the arm really moved (rad of joint travel)
  // RK4 with 1 cm point steps: local error O(h^5) of a unit-speed field, so after 2000 steps
  // the accumulated rotation stays near 1e-9 rad; 1e-8 leaves a margin and is still 100 times
  // below the 1e-6 mission tolerance.
  EXPECT_LT(Eigen::AngleAxisd(attitude).angle(), 1e-8);
}

TEST(WheelCompensation, PyramidNullSpaceLowersPeakSpeedAndKeepsTheBaseStill) {
  Mission mission = parseMissionFile(kSource + "/missions/dual7-pyramid.json");
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const RnsSystem sys = taskSystem(model, scene, true, scene.q_start);
  RnsScratch s(model);
  Workspace ws(model);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  int lowered = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::VectorXd x = sys.statePart(scene.q_start);
    for (int k = 0; k < sys.numDriven(); ++k) x(k) += 0.3 * normal(rng);
    const Eigen::VectorXd q = sys.fullConfiguration(x);
    sys.couplingMaps(s, q);
    Eigen::VectorXd dq_a(sys.numDriven());
    for (int k = 0; k < dq_a.size(); ++k) dq_a(k) = normal(rng);
    const Eigen::VectorXd rates = sys.stateRates(s, dq_a);
    // Base angular velocity with the wheels included: zero to rounding.
    angularCoupling(model, ws, q);
    const Eigen::VectorXd dq = sys.fullRates(rates);
    ASSERT_LT(baseAngularVelocity(ws, dq).norm(), 1e-12 * dq.norm());
    // Peak speed fraction against the minimum-norm wheel rates -Hbar_c^+ Hbar_a dq_a.
    const Eigen::VectorXd min_norm = s.K * dq_a;
    double peak = 0.0, peak_min_norm = 0.0;
    for (std::size_t w = 0; w < scene.wheels.size(); ++w) {
      const double limit = model.jointBody(sys.compensating()[w]).velocity_limit;
      peak = std::max(peak, std::abs(rates(sys.numDriven() + w)) / limit);
      peak_min_norm = std::max(peak_min_norm, std::abs(min_norm(w)) / limit);
    }
    ASSERT_LE(peak, peak_min_norm * (1 + 1e-12));
    if (peak < peak_min_norm * (1 - 1e-3)) ++lowered;
  }
  // Min-norm spreads speed over all four wheels; the peak optimum equalizes the largest ones,
  // which differs from min-norm for almost every random rate (a tie needs a special direction).
  EXPECT_GT(lowered, trials * 9 / 10);
}

TEST(TimeParametrization, RespectsLimitsAndStartsAndEndsAtRest) {
  // A curved path in 2 joints: q(s) = (sin s, 1 - cos s).
  PathPiece p;
  p.ds = 0.05;
  for (int k = 0; k <= 60; ++k) {
    const double s = k * p.ds;
    p.q.push_back(Eigen::Vector2d(std::sin(s), 1.0 - std::cos(s)));
    p.tangent.push_back(Eigen::Vector2d(std::cos(s), std::sin(s)));
  }
  TimingLimits lim;
  lim.velocity = Eigen::Vector2d(0.3, 0.5);
  lim.acceleration = Eigen::Vector2d(0.4, 0.4);
  const TimedPiece timed = timeParametrize(p, lim);
  ASSERT_GT(timed.duration(), 0.0);
  Eigen::VectorXd q, dq, q_prev, dq_prev;
  const double dt = 1e-3;
  for (double t = 0.0; t <= timed.duration() + dt; t += dt) {
    timed.evaluate(t, q, dq);
    EXPECT_LE(std::abs(dq(0)), 0.3 * (1 + 1e-9));
    EXPECT_LE(std::abs(dq(1)), 0.5 * (1 + 1e-9));
    if (t > 0.0) {
      // Position and velocity agree (finite differences), acceleration within the limit
      // (the Hermite path deviates from the tangents by O(ds^3): 2 % slack).
      EXPECT_NEAR((q - q_prev).norm() / dt, (0.5 * (dq + dq_prev)).norm(), 2e-3);
      EXPECT_LE(((dq - dq_prev) / dt).cwiseAbs().maxCoeff(), 0.4 * 1.02);
    }
    q_prev = q, dq_prev = dq;
  }
  timed.evaluate(0.0, q, dq);
  EXPECT_EQ(dq.norm(), 0.0);
  timed.evaluate(timed.duration(), q, dq);
  EXPECT_EQ(dq.norm(), 0.0);
  EXPECT_NEAR((q - p.q.back()).norm(), 0.0, 1e-12);
}

class PlannedMission : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannedMission, TrajectoryHonoursTheContract) {
  const std::string path = GetParam();
  const std::string dir = tempDir(std::filesystem::path(path).stem().string());
  // The work budget ends the search, not the clock (sanitizer builds run ~10-20x slower).
  ASSERT_EQ(runCli("plan " + path + " -o " + dir + " --quiet --time-limit 600"), 0);
  const Mission mission = parseMissionFile(path);
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const Table csv = readCsv(dir + "/trajectory.csv");
  ASSERT_GE(csv.rows.size(), 2u);
  const int n = model.numJoints();
  std::vector<int> qc(n), dqc(n);
  for (int j = 0; j < n; ++j) qc[j] = csv.col("q." + model.jointName(j)), dqc[j] = csv.col("dq." + model.jointName(j));
  const auto sample = [&](std::size_t i, Eigen::VectorXd& q, Eigen::VectorXd& dq) {
    q.resize(n), dq.resize(n);
    for (int j = 0; j < n; ++j) q(j) = csv.rows[i][qc[j]], dq(j) = csv.rows[i][dqc[j]];
  };
  const int tc = csv.col("t"), xc = csv.col("base.x"), wc = csv.col("base.qw");

  // Attitude from the CSV by an integration that does not reuse the planner: base angular
  // velocity from the full CRBA matrix, w0 = angular rows of -Hb^-1 Hbm dq, trapezoidal
  // rule on the rotation vector between samples.
  Workspace ws(model);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double attitude_max = 0.0;
  const auto omega = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    const Eigen::MatrixXd& H = crba(model, ws, q);
    const Vector6d nu0 = -H.topLeftCorner<6, 6>().ldlt().solve(H.topRightCorner(6, n) * dq);
    return Eigen::Vector3d(nu0.tail<3>());
  };
  Eigen::VectorXd q, dq, q1, dq1;
  const double dt = mission.output.dt;
  for (std::size_t i = 0; i + 1 < csv.rows.size(); ++i) {
    sample(i, q, dq);
    sample(i + 1, q1, dq1);
    ASSERT_NEAR(csv.rows[i + 1][tc] - csv.rows[i][tc], dt, 1e-9);
    const Eigen::Vector3d w = 0.5 * (omega(q, dq) + omega(q1, dq1));
    R = R * Eigen::AngleAxisd(w.norm() * dt, w.norm() > 0 ? Eigen::Vector3d(w.normalized()) : Eigen::Vector3d::UnitX())
                .toRotationMatrix();
    attitude_max = std::max(attitude_max, Eigen::AngleAxisd(R).angle());
    // Joint velocity limits (URDF x scale; 1e-9 relative for rounding).
    for (int j = 0; j < n; ++j) {
      const double v = model.jointBody(j).velocity_limit * mission.limits.joint_velocity_scale;
      if (v > 0) {
        EXPECT_LE(std::abs(dq(j)), v * (1 + 1e-9)) << model.jointName(j) << " at row " << i;
      }
    }
  }
  EXPECT_LT(attitude_max, mission.reaction.attitude_tolerance_rad);

  // Base pose columns: the base translates so that the system CoM stays at r_IG.
  for (std::size_t i = 0; i < csv.rows.size(); i += 7) {
    sample(i, q, dq);
    forwardKinematics(model, ws, q);
    compositeInertias(model, ws);
    const Eigen::Quaterniond quat(csv.rows[i][wc], csv.rows[i][wc + 1], csv.rows[i][wc + 2], csv.rows[i][wc + 3]);
    const Eigen::Vector3d p(csv.rows[i][xc], csv.rows[i][xc + 1], csv.rows[i][xc + 2]);
    EXPECT_LT((p + quat.toRotationMatrix() * ws.com - scene.r_IG).norm(), 1e-9) << "row " << i;
  }

  // Wheel schedule within the limits (central differences of a rate whose derivative is
  // bounded are bounded by the same number; 1e-6 relative for the %.12g rounding).
  if (!scene.wheels.empty()) {
    const Table wheels = readCsv(dir + "/wheels.csv");
    for (int j : scene.wheels) {
      const Body& b = model.jointBody(j);
      const int sc = wheels.col("speed." + model.jointName(j)), tc2 = wheels.col("torque." + model.jointName(j));
      for (const auto& row : wheels.rows) {
        EXPECT_LE(std::abs(row[sc]), b.velocity_limit * (1 + 1e-6));
        EXPECT_LE(std::abs(row[tc2]), b.effort_limit * (1 + 1e-6));
      }
    }
  }

  // Ends at rest at the last task's goal.
  sample(csv.rows.size() - 1, q, dq);
  EXPECT_EQ(dq.norm(), 0.0);
  const nlohmann::json report = nlohmann::json::parse(slurp(dir + "/report.json"));
  EXPECT_TRUE(report["solved"].get<bool>());
  const Mission::Task& last = mission.tasks.back();
  const RnsSystem sys = taskSystem(model, scene, mission.reaction.wheels == WheelMode::Only, q);
  const TaskGoal goal(sys, last, scene.X_IB_start.linear(), scene.r_IG);
  EXPECT_TRUE(goal.satisfied(goal.errors(ws, q)));
  if (mission.expect.clearance_m_min) {
    EXPECT_GE(report["clearance_m_min"].get<double>(), *mission.expect.clearance_m_min);
  }

  // "solved" is what `simulate` says of the written trajectory: every one of its checks passes
  // (attitude, clearance >= padding, goals, joint position, speed, acceleration and effort,
  // wheel limits), and the limit fractions the plan reports are the ones simulate measures
  // from the CSV (the same rule on the same samples; the CSV's 12 digits move a fraction by
  // ~1e-10, so 1e-6).
  ASSERT_EQ(runCli("simulate " + path + " " + dir + "/trajectory.csv --json > " + dir + "/sim.json"), 0);
  const nlohmann::json sim = nlohmann::json::parse(slurp(dir + "/sim.json"));
  EXPECT_TRUE(sim["within_limits"].get<bool>());
  for (const auto& c : sim["checks"]) EXPECT_TRUE(c["passed"].get<bool>()) << c.dump();
  const nlohmann::json& fractions = report["limit_fractions"];
  EXPECT_NEAR(fractions["velocity"]["fraction"].get<double>(), sim["joint_velocity_fraction_max"].get<double>(), 1e-6);
  EXPECT_NEAR(fractions["acceleration"]["fraction"].get<double>(), sim["joint_acceleration_fraction_max"].get<double>(), 1e-6);
  EXPECT_NEAR(fractions["effort"]["fraction"].get<double>(), sim["joint_effort_fraction_max"].get<double>(), 1e-6);
  EXPECT_NEAR(report["wheel_speed_fraction_max"].get<double>(), sim["wheel_speed_fraction_max"].get<double>(), 1e-6);
  EXPECT_NEAR(report["wheel_torque_fraction_max"].get<double>(), sim["wheel_torque_fraction_max"].get<double>(), 1e-6);
  EXPECT_GE(sim["clearance_m_min"].get<double>(), mission.robot.padding_m);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Missions, PlannedMission, ::testing::ValuesIn(shippedMissions()),
                         [](const auto& info) {
                           std::string s = std::filesystem::path(info.param).stem().string();
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(PlanCli, SameSeedGivesIdenticalFilesAndAnotherSeedAnotherPath) {
  // The mission's work budget bounds the search, not the wall clock: a large time limit keeps
  // the result independent of machine speed (sanitizer builds run ~20x slower). chain7-reach
  // runs the control-based RRT ("algorithm": "rrt"), whose every extension depends on the seed.
  const std::string plan = "plan " + kSource + "/missions/scaling/chain7-reach.json --quiet --time-limit 600";
  const std::string a = tempDir("seed_a"), b = tempDir("seed_b"), c = tempDir("seed_c");
  ASSERT_EQ(runCli(plan + " -o " + a + " --seed 5"), 0);
  ASSERT_EQ(runCli(plan + " -o " + b + " --seed 5"), 0);
  ASSERT_EQ(runCli(plan + " -o " + c + " --seed 6"), 0);
  for (const char* f : {"trajectory.csv", "trajectory.json"})
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  EXPECT_NE(slurp(a + "/trajectory.csv"), slurp(c + "/trajectory.csv"));
  // report.json differs only in the measured planning times (README): byte for byte elsewhere.
  const std::regex timing("\"planning_time_s\": *[-+.0-9eE]+");
  const std::string ra = slurp(a + "/report.json"), rb = slurp(b + "/report.json");
  EXPECT_NE(ra.find("\"planning_time_s\""), std::string::npos);
  EXPECT_EQ(std::regex_replace(ra, timing, "T"), std::regex_replace(rb, timing, "T"));
  for (const auto& d : {a, b, c}) std::filesystem::remove_all(d);
}

TEST(PlanCli, SteeredSearchGivesIdenticalFilesForTheSameSeed) {
  // The default planner (rrtconnect): caches keyed by exact configurations, deterministic
  // steering seeds and a budget in work must give byte-identical outputs run after run.
  const std::string plan = "plan " + kSource + "/missions/dual7-two-arm.json --quiet --time-limit 600 --seed 9";
  const std::string a = tempDir("steered_a"), b = tempDir("steered_b");
  ASSERT_EQ(runCli(plan + " -o " + a), 0);
  ASSERT_EQ(runCli(plan + " -o " + b), 0);
  for (const char* f : {"trajectory.csv", "trajectory.json", "wheels.csv"})
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  for (const auto& d : {a, b}) std::filesystem::remove_all(d);
}

// Writes a variant of a shipped mission with absolute paths and the given edits.
std::string writeMission(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json m = nlohmann::json::parse(slurp(kSource + "/missions/" + name + ".json"));
  m["robot"]["urdf"] = kSource + "/missions/" + m["robot"]["urdf"].get<std::string>();
  edit(m);
  const std::string dir = tempDir("mission_" + name);
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << m.dump(2);
  return path;
}

// Six walls 3 cm thick closing a 24 cm cube around servicer7-reach-handle's goal point: the
// point is free, but no collision-free path reaches it (a goal inside an obstacle is refused
// by check instead).
void addCage(nlohmann::json& m) {
  const double goal[3] = {2.5, 0.0, 1.45};
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      nlohmann::json xyz = {goal[0], goal[1], goal[2]}, size = {0.3, 0.3, 0.3};
      xyz[axis] = goal[axis] + side * 0.135;
      size[axis] = 0.03;
      m["environment"].push_back({{"name", "cage" + std::to_string(2 * axis + (side > 0))}, {"box", size},
                                  {"pose", {{"xyz", xyz}}}});
    }
}

TEST(PlanCli, BlockedGoalFailsWithAReasonAndExitOne) {
  const std::string path = writeMission("servicer7-reach-handle", [](nlohmann::json& m) {
    addCage(m);
    m["planner"]["max_propagations"] = 30000;
  });
  const std::string out = tempDir("blocked");
  EXPECT_EQ(runCli("plan " + path + " -o " + out + " --quiet"), 1);
  const nlohmann::json report = nlohmann::json::parse(slurp(out + "/report.json"));
  EXPECT_FALSE(report["solved"].get<bool>());
  const std::string reason = report["tasks"][0]["reason"].get<std::string>();
  EXPECT_NE(reason.find("no path found"), std::string::npos) << reason;
  // servicer7 has wheels, off in this mission: the reason says how to let them help.
  EXPECT_NE(reason.find("reaction.wheels \"assist\""), std::string::npos) << reason;
  EXPECT_FALSE(std::filesystem::exists(out + "/trajectory.csv"));  // no trajectory for an unsolved mission
}

TEST(PlanCli, SamplesTooCoarseForTheTimingAreSlowedDownUntilTheyHoldTheAttitude) {
  // output.dt = 2 s: at the speed the limits allow, the interpolation between samples
  // leaves the null space by more than the 1e-6 rad tolerance (1e-5 .. 1e-4 rad), although the
  // planned path holds it. The same path timed slower (halvings of the speed) puts the samples
  // closer along it: the plan lasts a power of two times longer, and simulate, which reads the
  // samples, finds the attitude held.
  const std::string plan = " --quiet --time-limit 600";
  const std::string fine_out = tempDir("fine_dt"), coarse_out = tempDir("coarse_dt");
  ASSERT_EQ(runCli("plan " + kSource + "/missions/servicer7-reach-handle.json -o " + fine_out + plan), 0);
  const std::string coarse = writeMission("servicer7-reach-handle", [](nlohmann::json& m) { m["output"]["dt"] = 2.0; });
  ASSERT_EQ(runCli("plan " + coarse + " -o " + coarse_out + plan), 0);
  const nlohmann::json fine_report = nlohmann::json::parse(slurp(fine_out + "/report.json"));
  const nlohmann::json report = nlohmann::json::parse(slurp(coarse_out + "/report.json"));
  ASSERT_TRUE(report["solved"].get<bool>());
  EXPECT_LE(report["attitude_error_rad_max"].get<double>(), 1e-6);
  const double ratio = report["tasks"][0]["duration_s"].get<double>() / fine_report["tasks"][0]["duration_s"].get<double>();
  EXPECT_GE(ratio, 1.9);
  // Uniformly scaled limits scale the TOPP-RA profile exactly; only the stage grid's rounding
  // differs (2e-7 relative measured), so 1e-5 separates a power of two from anything else.
  EXPECT_NEAR(std::exp2(std::round(std::log2(ratio))), ratio, 1e-5 * ratio) << "slowed by " << ratio;
  EXPECT_EQ(runCli("simulate " + coarse + " " + coarse_out + "/trajectory.csv --json > /dev/null"), 0);

  // A tolerance of 1e-11 rad (the path itself holds 5e-13): even 16 times slower the samples
  // 2 s apart do not hold it (1.2e-10 rad measured along their quintic interpolant).
  const std::string tight = writeMission("servicer7-reach-handle", [](nlohmann::json& m) {
    m["output"]["dt"] = 2.0;
    m["reaction"]["attitude_tolerance_rad"] = 1e-11;
  });
  const std::string tight_out = tempDir("tight_dt");
  EXPECT_EQ(runCli("plan " + tight + " -o " + tight_out + plan), 1);
  const nlohmann::json refused = nlohmann::json::parse(slurp(tight_out + "/report.json"));
  EXPECT_FALSE(refused["solved"].get<bool>());
  EXPECT_GT(refused["attitude_error_rad_max"].get<double>(), 1e-11);
  const std::string reason = refused["tasks"][0]["reason"].get<std::string>();
  EXPECT_NE(reason.find("16 times slower"), std::string::npos) << reason;
  EXPECT_NE(reason.find("use a smaller output.dt"), std::string::npos) << reason;
  EXPECT_FALSE(std::filesystem::exists(tight_out + "/trajectory.csv"));
  for (const auto& d : {fine_out, coarse_out, tight_out}) std::filesystem::remove_all(d);
}

TEST(PlanCli, InterruptStopsTheSearchWritesTheReportAndExits130) {
  // A blocked goal with a large budget keeps the search running until SIGINT arrives.
  const std::string path = writeMission("servicer7-reach-handle", [](nlohmann::json& m) {
    addCage(m);
    m["planner"]["max_propagations"] = 100000000;
    m["planner"]["time_limit_s"] = 600;
  });
  const std::string out = tempDir("interrupt");
  EXPECT_EQ(runCli("plan " + path + " -o " + out + " --quiet & pid=$!; sleep 1; kill -INT $pid; wait $pid; exit $?"), 130);
  const nlohmann::json report = nlohmann::json::parse(slurp(out + "/report.json"));
  EXPECT_FALSE(report["solved"].get<bool>());
  EXPECT_EQ(report["reason"].get<std::string>(), "interrupted");
  EXPECT_EQ(report["tasks"][0]["reason"].get<std::string>(), "interrupted");
}

TEST(PlanCli, GoalWithMoreDimensionsThanTheRnsIsSearchedNotRefused) {
  // A full pose goal (6-D) for ETS-VII's 6-DOF arm without wheels: RNS dimension 3. The RNS
  // distribution is bracket-generating (PHYSICS.md sec. 3), so the goal is reachable in
  // principle: the planner searches (here on a small budget) instead of refusing at once, and
  // an unsolved search says what it tried.
  const std::string path = writeMission("ets7-reach-target", [](nlohmann::json& m) {
    m["tasks"][0]["goal"]["rpy"] = {0.0, 0.0, 0.0};
    m["planner"]["max_propagations"] = 20000;
  });
  const std::string out = tempDir("dimension");
  const int code = runCli("plan " + path + " -o " + out + " --quiet --time-limit 600");
  ASSERT_TRUE(code == 0 || code == 1) << code;
  const nlohmann::json report = nlohmann::json::parse(slurp(out + "/report.json"));
  const nlohmann::json& task = report["tasks"][0];
  EXPECT_EQ(task["goal_dimension"].get<int>(), 6);
  EXPECT_EQ(task["rns_dimension"].get<int>(), 3);
  // The report names the joints the plan moves: ETS-VII's six arm joints.
  EXPECT_EQ(task["moving_joints"].size(), 6u) << task["moving_joints"].dump();
  EXPECT_GT(task["propagations"].get<std::uint64_t>(), 0u);  // it searched
  if (code == 1) {
    const std::string reason = task["reason"].get<std::string>();
    EXPECT_NE(reason.find("steered connections tried"), std::string::npos) << reason;
    EXPECT_EQ(reason.find("without disturbing the attitude"), std::string::npos) << reason;
  } else {
    EXPECT_LE(report["attitude_error_rad_max"].get<double>(), 1e-6);
  }
}

TEST(CheckCli, UnnamedJointWhoseZeroIsOutsideItsLimitsIsInvalidInput) {
  // planar3 with arm_j3 limited to [0.5, 1.5]: the mission leaves it unnamed, so it would start
  // at 0, outside its limits; check and plan refuse the mission and name the joint.
  const std::string dir = tempDir("start_limits");
  std::string urdf = slurp(kSource + "/robots/planar3/planar3.urdf");
  const std::string limit = R"(<limit lower="-2.094395102" upper="2.094395102" effort="10")";
  ASSERT_NE(urdf.find(limit), std::string::npos);
  urdf.replace(urdf.find(limit), limit.size(), R"(<limit lower="0.5" upper="1.5" effort="10")");
  std::ofstream(dir + "/planar3.urdf") << urdf;
  nlohmann::json m = nlohmann::json::parse(slurp(kSource + "/missions/planar3-reach.json"));
  m["robot"]["urdf"] = dir + "/planar3.urdf";
  m["start"]["joints"].erase("arm_j3");
  std::ofstream(dir + "/m.json") << m.dump(2);
  EXPECT_EQ(runCli("check " + dir + "/m.json 2> " + dir + "/err.txt"), 2);
  const std::string err = slurp(dir + "/err.txt");
  EXPECT_NE(err.find("/start/joints"), std::string::npos) << err;
  EXPECT_NE(err.find("\"arm_j3\" is not named here, so it starts at 0, outside its URDF limits [0.5, 1.5]"),
            std::string::npos) << err;
  EXPECT_EQ(runCli("plan " + dir + "/m.json -o " + dir + "/out --quiet"), 2);
  // Named at a value inside its limits, the same robot is valid.
  m["start"]["joints"]["arm_j3"] = 0.8;
  std::ofstream(dir + "/m.json") << m.dump(2);
  EXPECT_EQ(runCli("check " + dir + "/m.json"), 0);
}

TEST(PlanCli, UnreachableGoalIsInvalidInput) {
  const std::string path = writeMission("ets7-reach-target", [](nlohmann::json& m) {
    m["tasks"][0]["goal"]["xyz"] = {20.0, 0.0, 0.0};
  });
  EXPECT_EQ(runCli("plan " + path + " -o " + tempDir("unreachable") + " --quiet"), 2);
  EXPECT_EQ(runCli("check " + path), 2);
}

TEST(CheckCli, WarnsAboutGoalsTheJointsCannotSpan) {
  // planar3's joints all turn about the base z axis: its tool moves in 2 of a position goal's 3
  // directions (the goal must lie in the arm's plane), and the coupling has rank 1.
  const std::string out = tempDir("check_span") + "/check.txt";
  EXPECT_EQ(runCli("check " + kSource + "/missions/planar3-reach.json > " + out), 0);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("the joints move the goal link in only 2 of the goal's 3 directions"), std::string::npos) << text;
  EXPECT_NE(text.find("coupling has rank < 3 at the start"), std::string::npos) << text;
}

// PlannedMission is not empty: missions/ holds 9 planning missions (and 3 control ones).
TEST(PlannedMissionSuite, CoversEveryShippedPlanningMission) { EXPECT_GE(shippedMissions().size(), 9u); }

// Every planner.algorithm value plans planar3-reach (a 3-joint planar arm, one position goal):
// solved, and the attitude error, from the plan's own integration and from simulate's independent
// one, within reaction.attitude_tolerance_rad. The budget is work: at most 1e5 propagations
// (each algorithm solves it in 1e3 .. 3e4). kpiece runs seed 4: with seeds 1-3 its path is found
// but cannot be timed (the next test).
class EveryPlannerAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlannerAlgorithm, SolvesASmallShippedMissionWithinTheAttitudeTolerance) {
  const std::string algorithm = GetParam();
  const std::string path = writeMission("planar3-reach", [&](nlohmann::json& m) {
    m["planner"]["algorithm"] = algorithm;
    m["planner"]["max_propagations"] = 100000;
    m["planner"]["seed"] = algorithm == "kpiece" ? 4 : 1;
  });
  const std::string dir = tempDir("algorithm_" + algorithm);
  ASSERT_EQ(runCli("plan " + path + " -o " + dir + " --quiet --time-limit 600"), 0);
  const nlohmann::json report = nlohmann::json::parse(slurp(dir + "/report.json"));
  EXPECT_TRUE(report["solved"].get<bool>());
  const double tolerance = parseMissionFile(path).reaction.attitude_tolerance_rad;
  EXPECT_LE(report["attitude_error_rad_max"].get<double>(), tolerance);
  ASSERT_EQ(runCli("simulate " + path + " " + dir + "/trajectory.csv --json > " + dir + "/sim.json"), 0);
  const nlohmann::json sim = nlohmann::json::parse(slurp(dir + "/sim.json"));
  EXPECT_TRUE(sim["within_limits"].get<bool>());
  EXPECT_LE(sim["attitude_error_rad_max"].get<double>(), tolerance);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

// A found path whose time parametrization stops inside it (admissible speed zero, duration
// infinite: kpiece's path of planar3-reach at seed 1) is refused with its reason, exit 1 and
// no trajectory, instead of the timing's limit check stepping through an endless profile (the
// plan never ended).
TEST(PlannerTiming, APathThatCannotBeTimedIsRefusedWithItsReason) {
  const std::string path = writeMission("planar3-reach", [&](nlohmann::json& m) {
    m["planner"]["algorithm"] = "kpiece";
    m["planner"]["max_propagations"] = 100000;
    m["planner"]["seed"] = 1;
  });
  const std::string dir = tempDir("untimeable");
  ASSERT_EQ(runCli("plan " + path + " -o " + dir + " --quiet --time-limit 600"), 1);
  const nlohmann::json report = nlohmann::json::parse(slurp(dir + "/report.json"));
  EXPECT_FALSE(report["solved"].get<bool>());
  EXPECT_NE(report["tasks"][0]["reason"].get<std::string>().find("cannot be timed"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/trajectory.csv"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

INSTANTIATE_TEST_SUITE_P(Values, EveryPlannerAlgorithm,
                         ::testing::Values("rrt", "sst", "kpiece", "est", "pdst", "rrtconnect"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace rnsplan
