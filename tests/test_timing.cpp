// Time parametrization with torque limits (TOPP-RA, trajectory/time_parametrization.hpp) and the
// verification behind "solved": the timed torques against the effort limits by an inverse
// dynamics that shares no code with the timing's (the CRBA matrix and the RNEA bias term,
// solved for the zero-momentum joint forces), the attitude of one path timed two ways, effort
// limits that bind on a mission built for it, and plan/simulate agreement on what was written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/rnea.hpp"
#include "mission/mission.hpp"
#include "planners/mission_planner.hpp"
#include "planners/trajectory_simulation.hpp"
#include "random_robot.hpp"
#include "trajectory/csv_reader.hpp"
#include "trajectory/time_parametrization.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
const std::string kSource = RNSPLAN_SOURCE_DIR;

// Zero-momentum joint forces from the full equation of motion H [dnu0; ddq] + C = [0; tau]:
// dnu0 = -Hb^-1 (Hbm ddq + C_b), tau = Hbm^T dnu0 + Hm ddq + C_m, with H from CRBA and C from
// RNEA at zero accelerations (PHYSICS.md sec. 1; not dynamics::zeroMomentumInverseDynamics).
Eigen::VectorXd torqueFromCrba(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                               const Eigen::VectorXd& ddq) {
  const int n = model.numJoints();
  const Eigen::MatrixXd H = crba(model, ws, q);
  const Vector6d nu0 = -H.topLeftCorner<6, 6>().ldlt().solve(H.topRightCorner(6, n) * dq);
  const Eigen::VectorXd C = rnea(model, ws, q, nu0, dq, Vector6d::Zero(), Eigen::VectorXd::Zero(n));
  const Vector6d dnu0 = -H.topLeftCorner<6, 6>().ldlt().solve(H.topRightCorner(6, n) * ddq + C.head<6>());
  return H.bottomLeftCorner(n, 6) * dnu0 + H.bottomRightCorner(n, n) * ddq + C.tail(n);
}

// A curved joint-space path of servicer7's arm (wheels still): q_j(s) = q0_j + A_j sin(w_j s),
// s in [0, 1], nodes every 0.01 with exact tangents.
PathPiece curvedArmPath(const RobotModel& model) {
  PathPiece p;
  p.ds = 0.01;
  const int n = model.numJoints();
  for (int k = 0; k <= 100; ++k) {
    const double s = k * p.ds;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n), t = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < 7; ++j) {
      const double A = 0.4 + 0.1 * j, w = 2.0 + 0.5 * j;
      q(j) = A * std::sin(w * s);
      t(j) = A * w * std::cos(w * s);
    }
    p.q.push_back(q);
    p.tangent.push_back(t);
  }
  return p;
}

TimingLimits armLimits(const RobotModel& model) {
  const int n = model.numJoints();
  TimingLimits lim;
  lim.velocity = Eigen::VectorXd::Constant(n, INFINITY);
  lim.acceleration = Eigen::VectorXd::Constant(n, INFINITY);
  for (int j = 0; j < 7; ++j) lim.velocity(j) = model.jointBody(j).velocity_limit, lim.acceleration(j) = 0.5;
  return lim;
}

// Peak |tau_j| / effort_j over the timed piece: positions and rates from evaluate() every
// 1 ms, accelerations by central differences of the rates (h = 1e-5 s: inside an interval
// s_ddot is constant and the error is O(h^2 |dddq|) ~ 1e-10; a difference across a node lies
// between the two sides' values).
double peakEffortFraction(const RobotModel& model, const TimedPiece& timed, const Eigen::VectorXd& effort,
                          Eigen::VectorXd* peak_tau = nullptr) {
  Workspace ws(model);
  Eigen::VectorXd q, dq, qa, dqa, qb, dqb;
  const double h = 1e-5;
  double peak = 0.0;
  if (peak_tau) *peak_tau = Eigen::VectorXd::Zero(model.numJoints());
  for (double t = h; t < timed.duration() - h; t += 1e-3) {
    timed.evaluate(t, q, dq);
    timed.evaluate(t - h, qa, dqa);
    timed.evaluate(t + h, qb, dqb);
    const Eigen::VectorXd tau = torqueFromCrba(model, ws, q, dq, (dqb - dqa) / (2 * h));
    if (peak_tau) *peak_tau = peak_tau->cwiseMax(tau.cwiseAbs());
    for (int j = 0; j < tau.size(); ++j)
      if (std::isfinite(effort(j))) peak = std::max(peak, std::abs(tau(j)) / effort(j));
  }
  return peak;
}

TEST(Topp, EffortLimitsBindAndTheTorquesStayWithinThem) {
  RNSPLAN_LOAD_SHIPPED_OR_SKIP(model, "servicer7");
  const PathPiece path = curvedArmPath(*model);
  Workspace ws(*model);
  TimingLimits lim = armLimits(*model);
  const TimedPiece free = timeParametrize(path, lim);
  Eigen::VectorXd tau_free;
  peakEffortFraction(*model, free, Eigen::VectorXd::Constant(model->numJoints(), INFINITY), &tau_free);
  // Effort limits at 10 % of the torques the kinematic limits alone lead to: they must bind.
  lim.effort = Eigen::VectorXd::Constant(model->numJoints(), INFINITY);
  for (int j = 0; j < 7; ++j) lim.effort(j) = 0.1 * tau_free(j);
  const TimedPiece slow = timeParametrize(path, lim, *model, ws);
  EXPECT_GT(slow.duration(), 1.2 * free.duration());
  const double peak = peakEffortFraction(*model, slow, lim.effort);
  // The rows hold at five points per interval (ends, quarters, midpoint); between them the torque of
  // the 0.01-long Hermite interval departs from its quadratic fit by O(ds^3): observed
  // 1 + 2e-6; the greedy forward pass makes some limit active on every interval, so the peak
  // reaches the limit.
  EXPECT_LE(peak, 1.0 + 1e-4);
  EXPECT_GE(peak, 0.99);
  // The geometric path is the one given, node for node.
  for (std::size_t k = 0; k < path.q.size(); ++k) EXPECT_EQ(slow.path.q[k], path.q[k]);
  Eigen::VectorXd q, dq;
  slow.evaluate(slow.duration(), q, dq);
  EXPECT_EQ(dq.norm(), 0.0);
  EXPECT_EQ(q, path.q.back());
}

TEST(Topp, RetimingLeavesTheAttitudeUnchanged) {
  RNSPLAN_LOAD_SHIPPED_OR_SKIP(model, "servicer7");
  const PathPiece path = curvedArmPath(*model);
  Workspace ws(*model);
  TimingLimits lim = armLimits(*model);
  const TimedPiece a = timeParametrize(path, lim);
  lim.effort = Eigen::VectorXd::Constant(model->numJoints(), 2.0);  // binds: a different timing
  const TimedPiece b = timeParametrize(path, lim, *model, ws);
  ASSERT_GT(b.duration(), 1.1 * a.duration());
  // The base rotation of this (not reactionless) path, integrated in time along each timing
  // and in s along the path itself. The time integrands have kinks where s_ddot switches, so
  // RK4 is second order there: 40 000 steps leave ~1e-10 rad.
  const auto inTime = [&](const TimedPiece& p) {
    return integrateBaseAttitude(*model, ws, [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& dq) { p.evaluate(t, q, dq); },
                                 0.0, p.duration(), 40000, Eigen::Quaterniond::Identity());
  };
  const Eigen::Quaterniond in_s = integrateBaseAttitude(
      *model, ws, [&](double s, Eigen::VectorXd& q, Eigen::VectorXd& dq) { q = path.at(s), dq = path.slope(s); }, 0.0,
      path.length(), 4000, Eigen::Quaterniond::Identity());
  const double turned = Eigen::AngleAxisd(in_s).angle();
  ASSERT_GT(turned, 1e-3);  // the path does rotate the base
  EXPECT_LT(Eigen::AngleAxisd(inTime(a).inverse() * in_s).angle(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(inTime(b).inverse() * in_s).angle(), 1e-9);
  lim.jerk = Eigen::VectorXd::Constant(model->numJoints(), 1.0);  // and a third, jerk-smoothed
  EXPECT_LT(Eigen::AngleAxisd(inTime(timeParametrize(path, lim, *model, ws)).inverse() * in_s).angle(), 1e-9);
}

// Largest change of the mean acceleration between neighbouring intervals of samples taken
// every dt, over the joints, and the largest mean acceleration / a.
void accelerationSteps(const TimedPiece& p, double dt, double& step, double& peak) {
  Eigen::VectorXd q, dq, dq_prev, a, a_prev;
  step = peak = 0.0;
  p.evaluate(0.0, q, dq_prev);
  for (int i = 1; i * dt <= p.duration() + dt; ++i) {
    p.evaluate(i * dt, q, dq);
    a = (dq - dq_prev) / dt;
    peak = std::max(peak, a.cwiseAbs().maxCoeff());
    if (i > 1) step = std::max(step, (a - a_prev).cwiseAbs().maxCoeff());
    a_prev = a, dq_prev = dq;
  }
}

TEST(Topp, JerkWindowMakesTheAccelerationContinuous) {
  RNSPLAN_LOAD_SHIPPED_OR_SKIP(model, "servicer7");
  const PathPiece path = curvedArmPath(*model);
  TimingLimits lim = armLimits(*model);  // a = 0.5 rad/s^2
  const double dt = 0.01, jerk = 2.0;
  double raw_step = 0.0, raw_peak = 0.0, step = 0.0, peak = 0.0;
  const TimedPiece raw = timeParametrize(path, lim);
  accelerationSteps(raw, dt, raw_step, raw_peak);
  lim.jerk = Eigen::VectorXd::Constant(model->numJoints(), jerk);
  const TimedPiece smooth = timeParametrize(path, lim);
  EXPECT_NEAR(smooth.window, 2.0 * 0.5 / jerk, 1e-15);
  accelerationSteps(smooth, dt, step, peak);
  // Interval means of a jerk-bounded acceleration differ by at most J dt between neighbours;
  // the dominant term q' s_dddot is within J, the curvature terms of this smooth path add a few
  // per cent (observed 0.6 J dt). The raw TOPP-RA profile switches s_ddot at once: ~2 a.
  EXPECT_LE(step, jerk * dt);
  EXPECT_GT(raw_step, 10.0 * jerk * dt);
  EXPECT_LE(peak, 0.5 * (1.0 + 1e-9));  // the limits still hold (on the interval means)
  Eigen::VectorXd q, dq;
  for (double t = 0.0; t <= smooth.duration(); t += 1e-3) {
    smooth.evaluate(t, q, dq);
    for (int j = 0; j < 7; ++j) EXPECT_LE(std::abs(dq(j)), lim.velocity(j) * (1.0 + 1e-9));
  }
  smooth.evaluate(smooth.duration(), q, dq);
  EXPECT_EQ(q, path.q.back());
  EXPECT_EQ(dq.norm(), 0.0);
}

// ---- missions ----------------------------------------------------------------------------

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class TimedMission : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rnsplan_timing_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // servicer7-reach-handle with the arm's effort limits multiplied by `scale` (0: none given).
  Mission reachHandle(double scale) const {
    std::string urdf = slurp(kSource + "/robots/servicer7/servicer7.urdf");
    const std::regex arm_limit("(lower=\"[^\"]*\" upper=\"[^\"]*\" effort=\")([0-9.]+)\"");
    std::string out;
    std::smatch m;
    while (std::regex_search(urdf, m, arm_limit)) {
      out += m.prefix().str() + m[1].str() + std::to_string(scale * std::stod(m[2].str())) + "\"";
      urdf = m.suffix().str();
    }
    out += urdf;
    const fs::path urdf_path = dir_ / ("servicer7_" + std::to_string(scale) + ".urdf");
    std::ofstream(urdf_path) << out;
    nlohmann::json doc = nlohmann::json::parse(slurp(kSource + "/missions/servicer7-reach-handle.json"));
    doc["robot"]["urdf"] = urdf_path.string();
    return parseMissionJson(doc, (dir_ / "mission.json").string());
  }

  fs::path dir_;
};

TEST_F(TimedMission, EffortLimitsBindOnAMissionWithWeakJoints) {
  // servicer7's joints are strong enough that the 0.2 rad/s^2 acceleration limit binds first;
  // with 1/400 of their effort the torques bind instead.
  const Mission unlimited = reachHandle(0.0), weak = reachHandle(1.0 / 400.0);
  const MissionPlan a = planMission(unlimited, loadMissionScene(unlimited));
  const MissionPlan b = planMission(weak, loadMissionScene(weak));
  ASSERT_TRUE(a.solved) << a.tasks.front().reason;
  ASSERT_TRUE(b.solved) << b.tasks.front().reason;
  // No arm effort limit given: only the idle wheels' torque (~1e-7 of theirs) is measured.
  EXPECT_LT(a.limit_fractions.effort_fraction.value, 1e-6);
  EXPECT_GT(b.trajectory.samples.back().t, 1.2 * a.trajectory.samples.back().t);
  EXPECT_GE(b.limit_fractions.effort_fraction.value, 0.9);
  EXPECT_LE(b.limit_fractions.effort_fraction.value, 1.0);
  // The same path: the steered search does not see the limits, only the timing does.
  EXPECT_EQ(a.trajectory.samples.back().q, b.trajectory.samples.back().q);
  EXPECT_NEAR(a.attitude_error_rad_max, b.attitude_error_rad_max, 1e-9);
}

TEST_F(TimedMission, WrittenAccelerationIsContinuousThroughPathJoins) {
  // servicer7-reach-handle: several path pieces, each from rest to rest (a task boundary is
  // such a join too). The CSV's rates, differentiated over each sample interval: neighbouring
  // mean accelerations differ by at most J dt where the jerk is within J
  // (limits.joint_jerk_rad_s3, default 2 rad/s^3), plus what the path's curvature adds (its q''
  // steps at the nodes of the C1 Hermite path); observed 0.52 J dt. The TOPP-RA profile alone
  // switches s_ddot at once: steps of 0.185 rad/s^2 (9 J dt), the former timing 0.093.
  const std::string mission = kSource + "/missions/servicer7-reach-handle.json";
  const fs::path out = dir_ / "reach";
  const std::string cmd = std::string(RNSPLAN_CLI) + " plan " + mission + " -o " + out.string() + " --quiet --time-limit 600";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0);
  const Mission m = parseMissionFile(mission);
  const RobotModel model = *loadMissionScene(m).model;
  const TrajectoryFile file = readTrajectoryCsv((out / "trajectory.csv").string(), model.jointNames());
  const std::vector<TrajectorySample>& S = file.trajectory.samples;
  ASSERT_GT(S.size(), 100u);
  const double J = m.limits.joint_jerk_rad_s3, dt = m.output.dt;
  double step = 0.0;
  Eigen::VectorXd a_prev;
  for (std::size_t i = 1; i < S.size(); ++i) {
    const Eigen::VectorXd a = (S[i].dq - S[i - 1].dq) / (S[i].t - S[i - 1].t);
    if (i > 1) step = std::max(step, (a - a_prev).cwiseAbs().maxCoeff());
    a_prev = a;
  }
  EXPECT_LE(step, J * dt);
}

}  // namespace
}  // namespace rnsplan
