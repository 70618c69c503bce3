// Tests of `rnsplan simulate` (planners/trajectory_simulation.*, src/trajectory/csv_reader.*,
// src/cli/simulate.cpp): planned trajectories simulate reactionless; a hand-made single-joint
// swing of planar3 rotates the base by its closed-form angle and fails the mission's limit;
// momentum stays zero to rounding, and on a brisk 3-D joint loop to RK4's 4th-order precision;
// the loop's simulated attitude agrees with the kinematic integral of w0 = Jw(q) dq; the servo
// holds a replay that diverges open loop; malformed CSV and trajectory.json files give
// InputError naming file, line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "dynamics/free_floating.hpp"
#include "dynamics/gjm.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/urdf_loader.hpp"
#include "planners/mission_planner.hpp"
#include "planners/trajectory_simulation.hpp"
#include "trajectory/csv_reader.hpp"
#include "trajectory/time_parametrization.hpp"
#include "cli_run.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSource = RNSPLAN_SOURCE_DIR;

using test::runCli;
using test::TempDir;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// q(t) = Q (10 s^3 - 15 s^4 + 6 s^5), s = t / T: rest to rest, C2.
double quintic(double t, double T, double& rate) {
  const double s = t / T;
  rate = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T;
  return 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
}

// A CSV of the given samples with the columns in a scrambled order (dq first, t in the middle)
// and no base columns: a file that no rnsplan run wrote.
std::string userCsv(const std::vector<std::string>& joints, const std::vector<double>& t,
                    const std::vector<Eigen::VectorXd>& q, const std::vector<Eigen::VectorXd>& dq) {
  std::ostringstream os;
  os.precision(17);
  for (std::size_t j = 0; j < joints.size(); ++j) os << "dq." << joints[j] << ",";
  os << "t";
  for (std::size_t j = joints.size(); j-- > 0;) os << ",q." << joints[j];
  os << "\r\n";  // Windows line ends are accepted
  for (std::size_t k = 0; k < t.size(); ++k) {
    for (Eigen::Index j = 0; j < dq[k].size(); ++j) os << dq[k](j) << ",";
    os << t[k];
    for (Eigen::Index j = q[k].size(); j-- > 0;) os << "," << q[k](j);
    os << "\r\n";
  }
  return os.str();
}

double rotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.inverse() * b).angle();
}

// ---- (a), (c): planned trajectories ---------------------------------------------------------

class PlannedTrajectory : public ::testing::TestWithParam<const char*> {};

// Tolerances. Attitude: the mission's own 1e-6 rad. The rest are the simulation's step error
// (torque held at the step midpoint, second order in the 1 ms step). With the servo (default)
// the shipped missions track to 2.5-6.2e-8 rad and meet the planner's predicted base attitude
// to <= 1.5e-10 rad and position to <= 2.4e-9 m: bounds 1e-6 rad, 1e-8 rad, 5e-8 m. Open loop
// they track to 0.5-1.4e-6 rad (converging as h^2: 5.8e-6 at 2 ms, 3.6e-7 at 0.5 ms on
// planar3): bound 1e-5 rad. Momentum: RK4's error in this nonlinear invariant is O(h^4)
// (see the loop test below), here far below rounding: observed 2e-15 to 3e-14 relative and
// 1e-14 absolute; 1e-11 leaves room for rounding growth over 5e4 steps.
TEST_P(PlannedTrajectory, SimulatesReactionlessWithinTheMissionsLimits) {
  const std::string name = GetParam();
  const TempDir dir(name);
  const std::string mission = kSource + "/missions/" + name + ".json";
  const test::CliRun planned = runCli("plan " + mission + " -o " + dir.path().string() + " --quiet");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const std::string args = "simulate " + mission + " " + (dir.path() / "trajectory.csv").string() + " --json";
  const test::CliRun simulated = runCli(args);
  EXPECT_EQ(simulated.exit_code, 0) << simulated.output();
  const json r = json::parse(simulated.out);
  EXPECT_TRUE(r["within_limits"].get<bool>());
  EXPECT_TRUE(r["task_spans"].get<bool>());
  EXPECT_LT(r["attitude_error_rad_max"].get<double>(), 1e-6);
  EXPECT_LT(r["tracking_error_max"].get<double>(), 1e-6);
  EXPECT_LT(r["base_attitude_prediction_error_rad_max"].get<double>(), 1e-8);
  EXPECT_LT(r["base_position_prediction_error_m_max"].get<double>(), 5e-8);
  EXPECT_LT(r["momentum_relative_max"].get<double>(), 1e-11);
  EXPECT_LT(r["momentum_linear_max"].get<double>(), 1e-11);
  EXPECT_LT(r["momentum_angular_max"].get<double>(), 1e-11);
  const Mission m = parseMissionFile(mission);
  ASSERT_EQ(r["tasks"].size(), m.tasks.size());
  EXPECT_GE(r["clearance_m_min"].get<double>(), m.robot.padding_m);

  if (m.reaction.wheels != WheelMode::Off) {
    // Wheel torque: plan and simulate measure it by the same rule (trajectory/sample_limits.hpp:
    // inverse dynamics at each sample under the interpolant's acceleration), the plan on its samples, the
    // simulation on the CSV's 12-digit copy of them: equal to ~1e-10.
    const json report = json::parse(readText(dir.path() / "report.json"));
    const double planned = report["wheel_torque_fraction_max"].get<double>();
    const double simulated = r["wheel_torque_fraction_max"].get<double>();
    EXPECT_GT(planned, 0.1);  // the wheels work in this mission
    EXPECT_NEAR(simulated, planned, 1e-6);
    EXPECT_LE(simulated, 1.0);
    // A tighter expectation than the trajectory meets fails, named.
    json tight = json::parse(readText(mission));
    tight["robot"]["urdf"] = (fs::path(mission).parent_path() / tight["robot"]["urdf"].get<std::string>()).string();
    tight["expect"]["wheel_torque_fraction_max"] = 0.5 * simulated;
    std::ofstream(dir.path() / "tight.json") << tight.dump();
    const test::CliRun tight_run =
        runCli("simulate " + (dir.path() / "tight.json").string() + " " + (dir.path() / "trajectory.csv").string());
    EXPECT_EQ(tight_run.exit_code, 1);
    EXPECT_NE(tight_run.out.find("wheel torque fraction max"), std::string::npos);
  }

  const test::CliRun open_run = runCli(args + " --servo 0");
  EXPECT_EQ(open_run.exit_code, 0) << open_run.output();
  const json open = json::parse(open_run.out);
  EXPECT_LT(open["attitude_error_rad_max"].get<double>(), 1e-6);
  EXPECT_LT(open["tracking_error_max"].get<double>(), 1e-5);
  EXPECT_EQ(open["servo_torque_max"].get<double>(), 0.0);
  EXPECT_LT(open["momentum_relative_max"].get<double>(), 1e-11);
}

INSTANTIATE_TEST_SUITE_P(ShippedMissions, PlannedTrajectory,
                         ::testing::Values("planar3-reach", "servicer7-reach-handle", "servicer7-wheels-only"));

// ---- (b): a motion outside the reaction null space --------------------------------------------

// planar3 (every joint axis along the base z, every link in the base x-y plane) swinging arm_j1
// alone by Q, arm_j2 = arm_j3 = 0: a base and one rigid composite link. With phi0 the base angle,
// a the joint position from the base CoM (base frame), b the composite link's CoM from the joint
// (link frame), masses m0, m1, mu = m0 m1 / (m0 + m1), inertias I0, I1 about their own CoMs, the
// angular momentum about the system CoM is (two-body reduction, d = r1 - r0 = R0 a + R1 b):
//   L = I0 phi0' + I1 (phi0' + q') + mu (d x d'),
//   d x d' = phi0' |a|^2 + (phi0' + q') |b|^2 + (2 phi0' + q') |a||b| cos(gamma),
// gamma = q + gamma0 the angle from a to the rotated b. L = 0 gives
//   dphi0/dq = -(A + B cos gamma) / (C + D cos gamma),
//   A = I1 + mu |b|^2, B = mu |a||b|, C = I0 + I1 + mu (|a|^2 + |b|^2), D = 2 B,
// and since B / D = 1/2 the integral is elementary:
//   Delta phi0 = -[Q / 2 + (A - C / 2) (F(gamma0 + Q) - F(gamma0))],
//   F(g) = 2 / sqrt(C^2 - D^2) atan(sqrt((C - D) / (C + D)) tan(g / 2)),  |g| < pi.
// The inputs come from the URDF's numbers (model bodies), not from any dynamics routine.
double planar3SwingClosedForm(const RobotModel& model, double Q) {
  const Body& base = model.body(0);
  const double m0 = base.inertia.mass, I0 = base.inertia.inertia_com(2, 2);
  const Eigen::Vector3d a = model.body(1).X_PJ.translation() - base.inertia.com;
  EXPECT_TRUE(model.body(1).X_PJ.linear().isIdentity(1e-15));  // link frame = base axes at q = 0
  double m1 = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  std::vector<Eigen::Isometry3d> X_1k(model.numBodies());
  for (int k = 1; k < model.numBodies(); ++k) {
    X_1k[k] = k == 1 ? Eigen::Isometry3d::Identity() : X_1k[model.body(k).parent] * model.body(k).X_PJ;
    m1 += model.body(k).inertia.mass;
    first_moment += model.body(k).inertia.mass * (X_1k[k] * model.body(k).inertia.com);
  }
  const Eigen::Vector3d b = first_moment / m1;
  double I1 = 0.0;
  for (int k = 1; k < model.numBodies(); ++k) {
    const Eigen::Matrix3d R = X_1k[k].linear();
    const Eigen::Vector3d r = X_1k[k] * model.body(k).inertia.com - b;
    I1 += (R * model.body(k).inertia.inertia_com * R.transpose())(2, 2) + model.body(k).inertia.mass * r.head<2>().squaredNorm();
  }
  const double mu = m0 * m1 / (m0 + m1), la = a.head<2>().norm(), lb = b.head<2>().norm();
  const double A = I1 + mu * lb * lb, B = mu * la * lb, C = I0 + I1 + mu * (la * la + lb * lb), D = 2 * B;
  const double gamma0 = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
  const auto F = [&](double g) { return 2 / std::sqrt(C * C - D * D) * std::atan(std::sqrt((C - D) / (C + D)) * std::tan(g / 2)); };
  return -(Q / 2 + (A - C / 2) * (F(gamma0 + Q) - F(gamma0)));
}

std::string planar3SwingMission(double goal) {
  json m = {{"rnsplan", 1},
            {"name", "planar3-swing"},
            {"robot", {{"urdf", kSource + "/robots/planar3/planar3.urdf"}, {"padding_m", 0.01}}},
            {"start", {{"base_pose", {{"xyz", {0.1, -0.2, 0.0}}, {"rpy", {0.0, 0.0, 0.3}}}}}},
            {"tasks", {{{"name", "swing"}, {"goal", {{"joints", {{"arm_j1", goal}}}}}, {"tolerance", {{"joint_rad", 0.01}}}}}},
            {"reaction", {{"wheels", "off"}, {"attitude_tolerance_rad", 1e-6}}}};
  return m.dump(1);
}

// A user CSV: planar3's arm_j1 from 0 to Q along the quintic in T s, sampled every dt, the other
// joints at rest.
std::string planar3SwingCsv(const RobotModel& model, double Q, double T, double dt) {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, dq;
  for (int k = 0; k <= static_cast<int>(std::lround(T / dt)); ++k) {
    t.push_back(k * dt);
    double rate = 0.0;
    q.push_back(Eigen::Vector3d(Q * quintic(t.back(), T, rate), 0.0, 0.0));
    dq.push_back(Eigen::Vector3d(Q * rate, 0.0, 0.0));
  }
  return userCsv(model.jointNames(), t, q, dq);
}

TEST(SimulateNonReactionless, SingleJointSwingRotatesTheBaseByTheClosedFormAngle) {
  const TempDir dir("swing");
  constexpr double Q = 0.6, T = 4.0, dt = 0.01;
  const std::string mission_path = dir.file("mission.json", planar3SwingMission(Q));
  const Mission mission = parseMissionFile(mission_path);
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const std::string csv = dir.file("swing.csv", planar3SwingCsv(model, Q, T, dt));
  const TrajectoryFile file = readTrajectoryCsv(csv, model.jointNames());
  EXPECT_FALSE(file.has_base_pose);
  const SimulationReport r = simulateTrajectory(mission, model, *scene.world, file, csv);

  // The path is one-dimensional (only arm_j1 moves), so the base rotation depends on the end
  // points alone; the simulation's q_j1 ends within its tracking error (<= 1e-6 rad, asserted)
  // of Q, and |dphi0/dq| < 1, so 1e-7 rad bounds the disagreement with room for the inner joints'
  // own tracking error. Observed: 3.6e-9 rad (tracking 7.4e-9 rad).
  const double expected = planar3SwingClosedForm(model, Q);
  EXPECT_GT(std::abs(expected), 0.1);  // a clearly visible rotation: 0.294 rad, about 17 degrees
  const Eigen::AngleAxisd turn(Eigen::Quaterniond(scene.X_IB_start.linear()).inverse() * r.q_IB_final);
  EXPECT_NEAR(turn.angle() * turn.axis().z(), expected, 1e-7);
  EXPECT_NEAR(r.attitude_error_rad_final, std::abs(expected), 1e-7);
  EXPECT_NEAR(r.attitude_error_rad_max, std::abs(expected), 1e-7);  // monotonic: dphi0/dq < 0
  EXPECT_LT(r.tracking_error_max, 1e-6);
  // (c) momentum: zero to rounding (see PlannedTrajectory for the threshold).
  EXPECT_LT(r.momentum_relative_max, 1e-11);

  EXPECT_FALSE(r.withinLimits());
  ASSERT_EQ(r.tasks.size(), 1u);  // no trajectory.json: the last task at the final sample
  EXPECT_FALSE(r.task_spans);
  EXPECT_LT(r.tasks[0].joint_error_rad, 1e-6);
  for (const LimitCheck& c : r.checks) EXPECT_EQ(c.passed, c.what != "attitude error max") << c.what;

  // The CLI: exit 1 and the failed limit named.
  const test::CliRun run = runCli("simulate " + mission_path + " " + csv);
  EXPECT_EQ(run.exit_code, 1);
  const std::string& text = run.out;
  EXPECT_NE(text.find("OUTSIDE the mission's limits: attitude error max (reaction.attitude_tolerance_rad)"),
            std::string::npos)
      << text;
}

TEST(SimulateLimits, SamplesBeyondTheUrdfLimitsFailTheirChecks) {
  // A user trajectory that swings arm_j1 to 2.3 rad (URDF upper limit 2.094395102 rad) in 4 s: its
  // peak rate, 1.875 Q / T = 1.078 rad/s at t = T / 2 (a sample), is 2.16 times the 0.5 rad/s limit.
  const TempDir dir("beyond_limits");
  constexpr double Q = 2.3, T = 4.0, dt = 0.01;
  // The mission's goal must lie within the limits (the parser says so): 2.0 rad.
  const std::string mission_path = dir.file("mission.json", planar3SwingMission(2.0));
  const Mission mission = parseMissionFile(mission_path);
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  const std::string csv = dir.file("swing.csv", planar3SwingCsv(model, Q, T, dt));
  const SimulationReport r =
      simulateTrajectory(mission, model, *scene.world, readTrajectoryCsv(csv, model.jointNames()), csv);
  EXPECT_NEAR(r.joint_position_excess_max, Q - model.jointBody(0).upper, 1e-12);
  EXPECT_EQ(r.joint_position_excess_joint, "arm_j1");
  EXPECT_NEAR(r.joint_velocity_fraction_max, 1.875 * Q / T / model.jointBody(0).velocity_limit, 1e-12);
  EXPECT_EQ(r.joint_velocity_fraction_joint, "arm_j1");
  int failed_limits = 0;
  for (const LimitCheck& c : r.checks)
    if (!c.passed && c.what.find("(arm_j1)") != std::string::npos) ++failed_limits;
  EXPECT_EQ(failed_limits, 2);
  const test::CliRun run = runCli("simulate " + mission_path + " " + csv);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("joint speed fraction max (arm_j1)"), std::string::npos);
}

// ---- (c), (e): a 3-D joint loop: momentum, and dynamics against kinematics --------------------

// servicer7's arm_j1 and arm_j2 trace a closed loop of radius 0.3 rad in 6 s (joint rates up to
// 0.6 rad/s, accelerations up to 1.8 rad/s^2): the "falling cat", the base ends rotated although
// every joint returns.
class JointLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::make_unique<TempDir>("loop");
    const std::string mission_path = dir_->file(
        "mission.json",
        json{{"rnsplan", 1},
             {"name", "servicer7-loop"},
             {"robot", {{"urdf", kSource + "/robots/servicer7/servicer7.urdf"}, {"reaction_wheels", {"rw1", "rw2", "rw3"}}}},
             {"start", {{"joints", {{"arm_j2", 0.2}, {"arm_j4", 0.8}}}}},
             {"tasks", {{{"name", "loop"}, {"goal", {{"joints", {{"arm_j1", 0.0}, {"arm_j2", 0.2}}}}}}}}}
            .dump(1));
    mission_ = parseMissionFile(mission_path);
    scene_ = loadMissionScene(mission_);
    const RobotModel& model = *scene_.model;
    const int j1 = *model.findJoint("arm_j1"), j2 = *model.findJoint("arm_j2");
    constexpr double T = 6.0, dt = 0.01, radius = 0.3;
    std::vector<double> t;
    std::vector<Eigen::VectorXd> q, dq;
    for (int k = 0; k <= static_cast<int>(std::lround(T / dt)); ++k) {
      t.push_back(k * dt);
      double rate = 0.0;
      const double phi = 2 * M_PI * quintic(t.back(), T, rate), dphi = 2 * M_PI * rate;
      Eigen::VectorXd qk = scene_.q_start, dqk = Eigen::VectorXd::Zero(model.numJoints());
      qk(j1) = radius * std::sin(phi);
      qk(j2) = 0.2 + radius * (1 - std::cos(phi));
      dqk(j1) = radius * std::cos(phi) * dphi;
      dqk(j2) = radius * std::sin(phi) * dphi;
      q.push_back(qk);
      dq.push_back(dqk);
    }
    csv_ = dir_->file("loop.csv", userCsv(model.jointNames(), t, q, dq));
    file_ = readTrajectoryCsv(csv_, model.jointNames());
  }

  SimulationReport simulate(double step, double servo) const {
    SimulationOptions options;
    options.step_s = step;
    options.servo_bandwidth_rad_s = servo;
    return simulateTrajectory(mission_, *scene_.model, *scene_.world, file_, csv_, options);
  }

  std::unique_ptr<TempDir> dir_;
  Mission mission_;
  MissionScene scene_;
  std::string csv_;
  TrajectoryFile file_;
};

// (e) The simulated attitude against the RK4 integral of dR_IB/dt = R_IB [w0]x with
// w0 = Jw(q) dq = -Hw^-1 Hbar dq (integrateBaseAttitude, 4 steps per sample interval) along the
// same Hermite interpolant of the CSV samples. The kinematic integral's own error is O(h^4)
// with h = 2.5 ms, below 1e-10 rad here. The simulation's joints deviate from the interpolant
// by e <= tracking_error_max (the servo holds it; asserted below 1e-6 rad), which moves the
// base by |Jw| e at the end plus, along the way, the derivative of Jw times e times the path
// length (under 2 rad for this loop, with |dJw/dq| of the order of |Jw|): 10 |Jw|max e bounds
// the sum. Observed: 4e-9 rad against a bound of 9e-7 (|Jw| 0.37, e 2.6e-7 rad).
TEST_F(JointLoop, AttitudeAgreesWithTheKinematicIntegralOfJwDq) {
  const RobotModel& model = *scene_.model;
  const SimulationReport r = simulate(0.0, SimulationOptions::kDefaultServoBandwidth);
  Workspace ws(model);
  const Eigen::Quaterniond start(scene_.X_IB_start.linear());
  Eigen::Quaterniond kinematic = start;
  double jw_max = 0.0;
  const std::vector<TrajectorySample>& S = file_.trajectory.samples;
  for (std::size_t k = 0; k + 1 < S.size(); ++k) {
    PathPiece interval;
    interval.ds = S[k + 1].t - S[k].t;
    interval.q = {S[k].q, S[k + 1].q};
    interval.tangent = {S[k].dq, S[k + 1].dq};
    kinematic = integrateBaseAttitude(
        model, ws, [&](double s, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { qs = interval.at(s), dqs = interval.slope(s); },
        0.0, interval.ds, 4, kinematic);
    jw_max = std::max(jw_max, baseTwistMap(model, ws, S[k].q).bottomRows<3>().norm());
  }
  const double rotation = rotationAngle(start, kinematic);
  EXPECT_GT(rotation, 0.01);  // the loop does rotate the base: about 1.8 degrees
  EXPECT_NEAR(r.attitude_error_rad_final, rotation, 1e-8);
  EXPECT_LT(r.tracking_error_max, 1e-6);
  const double tolerance = 10 * jw_max * r.tracking_error_max + 1e-10;
  EXPECT_LT(rotationAngle(kinematic, r.q_IB_final), tolerance)
      << "rotation " << rotation << ", |Jw| " << jw_max << ", tracking " << r.tracking_error_max;
}

// (c) Momentum stays zero to integrator precision: RK4 is 4th order, so the residual shrinks
// 16-fold when the step halves, until rounding (~1e-14 relative) takes over. The loop is brisk
// enough for the truncation to show: about 3e-12 relative at 1 ms.
TEST_F(JointLoop, MomentumResidualIsFourthOrderInTheStep) {
  const SimulationReport coarse = simulate(1e-3, SimulationOptions::kDefaultServoBandwidth);
  const SimulationReport fine = simulate(5e-4, SimulationOptions::kDefaultServoBandwidth);
  EXPECT_LT(coarse.momentum_relative_max, 1e-10);
  EXPECT_GT(coarse.momentum_relative_max / fine.momentum_relative_max, 10.0)
      << coarse.momentum_relative_max << " at 1 ms, " << fine.momentum_relative_max << " at 0.5 ms";
  EXPECT_LT(fine.momentum_linear_max, 1e-10);   // N s (observed 5e-12)
  EXPECT_LT(fine.momentum_angular_max, 1e-10);  // N m s (observed 1.3e-11)
}

// Open loop the same replay diverges (why the servo exists): the step error grows until the
// simulated joints leave the file by ~1e-3 rad; the servo holds them within ~3e-7 rad with a
// torque below 1e-5 of the inverse-dynamics torque.
TEST_F(JointLoop, ServoHoldsTheReplayThatDivergesOpenLoop) {
  const SimulationReport open = simulate(0.0, 0.0);
  const SimulationReport servo = simulate(0.0, SimulationOptions::kDefaultServoBandwidth);
  EXPECT_GT(open.tracking_error_max, 1e-4);
  EXPECT_LT(servo.tracking_error_max, 1e-6);
  EXPECT_LT(servo.servo_torque_relative, 1e-5);
  EXPECT_EQ(open.servo_torque_max, 0.0);
}

// ---- start state, task spans ---------------------------------------------------------------------

TEST(SimulateInput, TrajectoryNotStartingAtTheStartStateIsInvalid) {
  const TempDir dir("start");
  const Mission mission = parseMissionFile(dir.file("mission.json", planar3SwingMission(0.5)));
  const MissionScene scene = loadMissionScene(mission);
  const std::vector<std::string> names = scene.model->jointNames();
  const Eigen::VectorXd rest = Eigen::Vector3d::Zero();
  const TrajectoryFile moved = parseTrajectoryCsv(
      userCsv(names, {0.0, 1.0}, {Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.1, 0, 0)}, {rest, rest}), "moved.csv", names);
  try {
    simulateTrajectory(mission, *scene.model, *scene.world, moved, "moved.csv");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("moved.csv: first sample, column q.arm_j1: 0.1 is not the mission's start value 0"),
              std::string::npos)
        << e.what();
  }
  const TrajectoryFile moving = parseTrajectoryCsv(
      userCsv(names, {0.0, 1.0}, {rest, rest}, {Eigen::Vector3d(0, 0.2, 0), rest}), "moving.csv", names);
  EXPECT_THROW(simulateTrajectory(mission, *scene.model, *scene.world, moving, "moving.csv"), InputError);

  EXPECT_THROW(checkTaskSpans(mission, moving.trajectory, {{"other", 0.0, 1.0}}, "trajectory.json"), InputError);
  EXPECT_THROW(checkTaskSpans(mission, moving.trajectory, {{"swing", 0.0, 2.0}}, "trajectory.json"), InputError);
  EXPECT_NO_THROW(checkTaskSpans(mission, moving.trajectory, {{"swing", 0.0, 1.0}}, "trajectory.json"));
}

// ---- (d): the CSV reader -------------------------------------------------------------------------

const std::vector<std::string> kJoints{"arm_j1", "arm_j2"};

std::string csvError(const std::string& text) {
  try {
    parseTrajectoryCsv(text, "traj.csv", kJoints);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryCsvReader, ReadsColumnsInAnyOrderWithAndWithoutBasePose) {
  const TrajectoryFile a = parseTrajectoryCsv(
      "dq.arm_j2, q.arm_j1 ,t,dq.arm_j1,q.arm_j2\n0,0.5,0,0,0.25\n2,0.75,0.1,1,0.5\n\n", "a.csv", kJoints);
  ASSERT_EQ(a.trajectory.samples.size(), 2u);
  EXPECT_FALSE(a.has_base_pose);
  EXPECT_EQ(a.trajectory.joint_names, kJoints);
  EXPECT_DOUBLE_EQ(a.trajectory.dt, 0.1);
  const TrajectorySample& s = a.trajectory.samples[1];
  EXPECT_DOUBLE_EQ(s.t, 0.1);
  EXPECT_DOUBLE_EQ(s.q(0), 0.75);
  EXPECT_DOUBLE_EQ(s.q(1), 0.5);
  EXPECT_DOUBLE_EQ(s.dq(0), 1.0);
  EXPECT_DOUBLE_EQ(s.dq(1), 2.0);
  EXPECT_EQ(s.ddq.size(), 0);  // no ddq columns: SampleInterpolant estimates them

  const TrajectoryFile c = parseTrajectoryCsv("t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2,ddq.arm_j2,ddq.arm_j1\n"
                                              "0,0,0,0,0,0,0\n0.1,0,0,0,0,-3,4.5\n", "c.csv", kJoints);
  ASSERT_EQ(c.trajectory.samples[1].ddq.size(), 2);
  EXPECT_DOUBLE_EQ(c.trajectory.samples[1].ddq(0), 4.5);
  EXPECT_DOUBLE_EQ(c.trajectory.samples[1].ddq(1), -3.0);

  const TrajectoryFile b = parseTrajectoryCsv(
      "t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2,base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz\n"
      "0,0,0,0,0,1,2,3,1,0,0,0\n0.5,0,0,0,0,1,2,3,0.7071067811865476,0,0,0.7071067811865476\n",
      "b.csv", kJoints);
  EXPECT_TRUE(b.has_base_pose);
  EXPECT_TRUE(b.trajectory.samples[1].p_IB.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_NEAR(b.trajectory.samples[1].q_IB.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
}

TEST(TrajectoryCsvReader, MalformedFilesNameFileLineAndColumn) {
  const std::string header = "t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2\n";
  const std::string row0 = "0,0,0,0,0\n";
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"", "traj.csv: line 1: expected the header row (expected columns: t, q.arm_j1, q.arm_j2, dq.arm_j1, dq.arm_j2"},
      {"t,q.arm_j1,dq.arm_j1\n0,0,0\n1,0,0\n",
       "traj.csv: line 1: missing columns q.arm_j2, dq.arm_j2 (expected columns: t, q.arm_j1, q.arm_j2, dq.arm_j1, dq.arm_j2"},
      {"q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2\n", "traj.csv: line 1: missing column t"},
      {"t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2,q.arm_j9\n", "traj.csv: line 1: unknown column \"q.arm_j9\" (expected columns: t,"},
      {"t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2,t\n", "traj.csv: line 1: column \"t\" appears twice"},
      {"t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2,ddq.arm_j2\n",
       "traj.csv: line 1: the accelerations need a ddq.<joint> column for every joint or none; missing ddq.arm_j1"},
      {header.substr(0, header.size() - 1) + ",ddq.arm_j1,ddq.arm_j2\n0,0,0,0,0,0,0\n0.1,0,0,0,0,2e6,0\n",
       "traj.csv: line 3, column ddq.arm_j1: 2e+06 rad/s^2 (m/s^2 for prismatic joints) is outside the allowed range"},
      {"t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2,base.x,base.y,base.z\n",
       "traj.csv: line 1: the base pose needs all seven base.* columns or none; missing base.qw, base.qx"},
      {header + row0 + "0.1,0,abc,0,0\n", "traj.csv: line 3, column q.arm_j2: \"abc\" is not a number"},
      {header + row0 + "0.1,0,0,0,1.5x\n", "traj.csv: line 3, column dq.arm_j2: \"1.5x\" is not a number"},
      {header + row0 + "0.1,nan,0,0,0\n", "traj.csv: line 3, column q.arm_j1: \"nan\" is not a finite number"},
      {header + row0 + "0.1,0,0,inf,0\n", "traj.csv: line 3, column dq.arm_j1: \"inf\" is not a finite number"},
      {header + row0 + "0.1,0,,0,0\n", "traj.csv: line 3, column q.arm_j2: empty cell"},
      {header + row0 + "0.1,0,0,0\n", "traj.csv: line 3: has 4 cells, the header has 5"},
      {header + row0 + "0.1,0,0,0,0,\n", "traj.csv: line 3: has 6 cells, the header has 5"},
      {header + row0 + "0.1,0,0,0,0\n0.1,0,0,0,0\n",
       "traj.csv: line 4, column t: t = 0.1 does not increase (the previous row has t = 0.1)"},
      {header + "0.2,0,0,0,0\n0.1,0,0,0,0\n", "traj.csv: line 3, column t: t = 0.1 does not increase"},
      {header + row0, "traj.csv: has 1 sample row(s) after the header; a trajectory needs at least 2"},
      {header, "traj.csv: has 0 sample row(s)"},
      {"t,q.arm_j1,q.arm_j2,dq.arm_j1,dq.arm_j2,base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz\n"
       "0,0,0,0,0,0,0,0,1,0,0,0\n1,0,0,0,0,0,0,0,0.5,0,0,0\n",
       "traj.csv: line 3: the base quaternion (base.qw, base.qx, base.qy, base.qz) has norm 0.5"},
  };
  for (const Case& c : cases) {
    const std::string message = csvError(c.text);
    EXPECT_EQ(message.rfind(c.expected, 0), 0u) << "input:\n" << c.text << "\nmessage: " << message;
  }
}

TEST(TrajectoryCsvReader, MissingFileAndCliExitCode) {
  const TempDir dir("reader");
  try {
    readTrajectoryCsv((dir.path() / "none.csv").string(), kJoints);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.csv: cannot read the trajectory file"), std::string::npos) << e.what();
  }
  // Invalid input at the CLI: exit 2 and one message naming the file and line.
  const std::string csv = dir.file("bad.csv", "t,q.arm_j1,q.arm_j2,q.arm_j3,dq.arm_j1,dq.arm_j2,dq.arm_j3\n0,0,0,0,0,0,0\n0.1,0,x,0,0,0,0\n");
  const test::CliRun run = runCli("simulate " + kSource + "/missions/planar3-reach.json " + csv);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.csv: line 3, column q.arm_j2: \"x\" is not a number"), std::string::npos) << run.err;
}

TEST(TaskSpanReader, ReadsTasksAndRejectsMalformedOnes) {
  const TempDir dir("spans");
  const std::vector<TaskSpan> spans = readTaskSpans(
      dir.file("ok.json", R"({"joints": [], "tasks": [{"name": "a", "start": 0, "end": 1.5}, {"name": "b", "start": 1.5, "end": 2}]})"));
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[1].name, "b");
  EXPECT_DOUBLE_EQ(spans[0].end, 1.5);
  const std::pair<const char*, const char*> bad[] = {
      {R"({"tasks": 3})", ": /tasks: expected a list"},
      {R"({"tasks": [{"name": "a", "start": 0}]})", ": /tasks/0/end: expected a time in seconds"},
      {R"({"tasks": [{"start": 0, "end": 1}]})", ": /tasks/0/name: expected the task's name"},
      {R"({"tasks": [{"name": "a", "start": 2, "end": 1}]})", ": /tasks/0/end: the task ends before it starts"},
      {R"({"tasks": [{"name": "a", "start": 0, "end": 2}, {"name": "b", "start": 1, "end": 3}]})",
       ": /tasks/1/start: the task starts before the previous one ends"},
      {R"({"tasks": [)", ": line 1, column "},
      {R"({"tasks": [], "tasks": []})", ": /tasks: duplicate key \"tasks\""},
      {R"({"tasks": [{"name": "a", "start": 1e400, "end": 1}]})", ": /tasks/0/start: expected a finite number"},
  };
  for (const auto& [text, expected] : bad) {
    const std::string path = dir.file("bad.json", text);
    try {
      readTaskSpans(path);
      ADD_FAILURE() << "no InputError for " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + expected, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace rnsplan
