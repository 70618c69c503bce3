// Time parametrization with torque limits (TOPP-RA, trajectory/time_parametrization.hpp) and the
// verification behind "solved": the timed torques against the effort limits by an inverse
// dynamics that shares no code with the timing's (the CRBA matrix and the RNEA bias term,
// solved for the zero-momentum joint forces), the attitude of one path timed two ways, effort
// limits that bind on a mission built for it, and plan/simulate agreement on what was written;
// the samples' C2 interpolant (exact on polynomials it must reproduce, its acceleration
// continuous across a plan's samples by finite differences), wheels.csv's torques against
// report.json and against the rotor's I ddq, a goal the written samples miss failing both plan
// and simulate, and a jerk limit the mission sets failing or slowing a plan.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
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
#include "cli_run.hpp"
#include "trajectory/csv_reader.hpp"
#include "trajectory/export.hpp"
#include "trajectory/sample_interpolation.hpp"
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
  const RobotModel model = test::loadShippedRobot("servicer7");
  const PathPiece path = curvedArmPath(model);
  Workspace ws(model);
  TimingLimits lim = armLimits(model);
  const TimedPiece free = timeParametrize(path, lim);
  Eigen::VectorXd tau_free;
  peakEffortFraction(model, free, Eigen::VectorXd::Constant(model.numJoints(), INFINITY), &tau_free);
  // Effort limits at 10 % of the torques the kinematic limits alone lead to: they must bind.
  lim.effort = Eigen::VectorXd::Constant(model.numJoints(), INFINITY);
  for (int j = 0; j < 7; ++j) lim.effort(j) = 0.1 * tau_free(j);
  const TimedPiece slow = timeParametrize(path, lim, model, ws);
  EXPECT_GT(slow.duration(), 1.2 * free.duration());
  const double peak = peakEffortFraction(model, slow, lim.effort);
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
  const RobotModel model = test::loadShippedRobot("servicer7");
  const PathPiece path = curvedArmPath(model);
  Workspace ws(model);
  TimingLimits lim = armLimits(model);
  const TimedPiece a = timeParametrize(path, lim);
  lim.effort = Eigen::VectorXd::Constant(model.numJoints(), 2.0);  // binds: a different timing
  const TimedPiece b = timeParametrize(path, lim, model, ws);
  ASSERT_GT(b.duration(), 1.1 * a.duration());
  // The base rotation of this (not reactionless) path, integrated in time along each timing
  // and in s along the path itself. The time integrands have kinks where s_ddot switches, so
  // RK4 is second order there: 40 000 steps leave ~1e-10 rad.
  const auto inTime = [&](const TimedPiece& p) {
    return integrateBaseAttitude(model, ws, [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& dq) { p.evaluate(t, q, dq); },
                                 0.0, p.duration(), 40000, Eigen::Quaterniond::Identity());
  };
  const Eigen::Quaterniond in_s = integrateBaseAttitude(
      model, ws, [&](double s, Eigen::VectorXd& q, Eigen::VectorXd& dq) { q = path.at(s), dq = path.slope(s); }, 0.0,
      path.length(), 4000, Eigen::Quaterniond::Identity());
  const double turned = Eigen::AngleAxisd(in_s).angle();
  ASSERT_GT(turned, 1e-3);  // the path does rotate the base
  EXPECT_LT(Eigen::AngleAxisd(inTime(a).inverse() * in_s).angle(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(inTime(b).inverse() * in_s).angle(), 1e-9);
  lim.jerk = Eigen::VectorXd::Constant(model.numJoints(), 1.0);  // and a third, jerk-smoothed
  EXPECT_LT(Eigen::AngleAxisd(inTime(timeParametrize(path, lim, model, ws)).inverse() * in_s).angle(), 1e-9);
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
  const RobotModel model = test::loadShippedRobot("servicer7");
  const PathPiece path = curvedArmPath(model);
  TimingLimits lim = armLimits(model);  // a = 0.5 rad/s^2
  const double dt = 0.01, jerk = 2.0;
  double raw_step = 0.0, raw_peak = 0.0, step = 0.0, peak = 0.0;
  const TimedPiece raw = timeParametrize(path, lim);
  accelerationSteps(raw, dt, raw_step, raw_peak);
  lim.jerk = Eigen::VectorXd::Constant(model.numJoints(), jerk);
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


// ---- the samples' interpolant ------------------------------------------------------------

// Samples every h of q(t) = sum_k c_k t^k per joint (two joints), with dq and, if asked, ddq.
std::vector<TrajectorySample> polynomialSamples(const std::vector<std::vector<double>>& c, double h, int count,
                                                bool with_ddq) {
  std::vector<TrajectorySample> S;
  for (int i = 0; i < count; ++i) {
    TrajectorySample s;
    s.t = i == 0 ? 0.3 : S.back().t + h * (1.0 + 0.1 * (i % 3));  // uneven spacing
    s.q = s.dq = Eigen::VectorXd::Zero(2);
    if (with_ddq) s.ddq = Eigen::VectorXd::Zero(2);
    for (int j = 0; j < 2; ++j)
      for (std::size_t k = 0; k < c[j].size(); ++k) {
        s.q(j) += c[j][k] * std::pow(s.t, k);
        if (k >= 1) s.dq(j) += k * c[j][k] * std::pow(s.t, k - 1);
        if (with_ddq && k >= 2) s.ddq(j) += k * (k - 1) * c[j][k] * std::pow(s.t, k - 2);
      }
    S.push_back(std::move(s));
  }
  return S;
}

TEST(SampleInterpolation, ReproducesThePolynomialsItMustBeExactFor) {
  // With the accelerations given, the quintic Hermite reproduces every polynomial of degree
  // <= 5; without, the parabola through three rates is exact for rates of degree <= 2, so a
  // cubic q(t) comes out exactly, first and last interval included. Rounding: values ~1,
  // |c| <= 2 and t <= 2: 1e-11 on q, dq, ddq (h = 0.1 divides ddq's rounding by h^2 ~ 1e-2).
  const std::vector<std::vector<double>> quintic{{0.2, -1.0, 0.5, 0.3, -0.2, 0.05}, {-0.1, 0.4, -0.7, 0.2, 0.1, -0.02}};
  const std::vector<std::vector<double>> cubic{{0.2, -1.0, 0.5, 0.3}, {-0.1, 0.4, -0.7, 0.2}};
  for (const auto& [c, with_ddq] : {std::pair{quintic, true}, std::pair{cubic, false}}) {
    const std::vector<TrajectorySample> S = polynomialSamples(c, 0.1, 12, with_ddq);
    const SampleInterpolant motion(S);
    Eigen::VectorXd q, dq, ddq;
    for (double t = S.front().t; t <= S.back().t; t += 0.0137) {
      motion.evaluate(motion.intervalAt(t), t, q, dq, ddq);
      for (int j = 0; j < 2; ++j) {
        double qe = 0, dqe = 0, ddqe = 0;
        for (std::size_t k = 0; k < c[j].size(); ++k) {
          qe += c[j][k] * std::pow(t, k);
          if (k >= 1) dqe += k * c[j][k] * std::pow(t, k - 1);
          if (k >= 2) ddqe += k * (k - 1) * c[j][k] * std::pow(t, k - 2);
        }
        EXPECT_NEAR(q(j), qe, 1e-11) << "t " << t << (with_ddq ? " quintic" : " cubic");
        EXPECT_NEAR(dq(j), dqe, 1e-11) << "t " << t;
        EXPECT_NEAR(ddq(j), ddqe, 1e-11) << "t " << t;
      }
    }
  }
}

// The cubic Hermite through (q, dq) of samples a, b: its d2q/dt2 at u = 0 and u = 1 (the
// interpolation simulate used before; here only to show what the test below detects).
void cubicEndAccelerations(const TrajectorySample& a, const TrajectorySample& b, Eigen::VectorXd& at_a,
                           Eigen::VectorXd& at_b) {
  const double h = b.t - a.t;
  at_a = (6.0 * (b.q - a.q) / h - 4.0 * a.dq - 2.0 * b.dq) / h;
  at_b = (-6.0 * (b.q - a.q) / h + 2.0 * a.dq + 4.0 * b.dq) / h;
}

TEST_F(TimedMission, InterpolatedAccelerationIsContinuousAcrossTheWrittenSamples) {
  // planar3-reach (the largest acceleration steps of the shipped missions) as written: the
  // acceleration on both sides of every sample, by one-sided differences of the interpolant's
  // rate over delta, not by its own ddq. A one-sided difference is off from the side's
  // acceleration by at most delta / 2 times that side's largest jerk (SampleInterpolant::jerkMax),
  // and rounding of dq (~1e-16 |dq|) adds 2e-16 |dq| / delta per side: the two sides must agree
  // to the sum. The cubic Hermite of the same samples jumps by more at most samples.
  const std::string mission = kSource + "/missions/planar3-reach.json";
  const fs::path out = dir_ / "planar3";
  ASSERT_EQ(test::runCli("plan " + mission + " -o " + out.string() + " --quiet --time-limit 600").exit_code, 0);
  const Mission m = parseMissionFile(mission);
  const MissionScene scene = loadMissionScene(m);
  const RobotModel& model = *scene.model;
  const TrajectoryFile file = readTrajectoryCsv((out / "trajectory.csv").string(), model.jointNames());
  const std::vector<TrajectorySample>& S = file.trajectory.samples;
  ASSERT_EQ(S.front().ddq.size(), S.front().dq.size());  // the plan writes its accelerations
  const SampleInterpolant motion(S);
  const double delta = 1e-5;
  Eigen::VectorXd q, dq0, dq1, ddq, left, right, unused;
  double cubic_jump = 0.0, tolerance_max = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 1; i + 1 < S.size(); ++i) {
    const double t = S[i].t;
    motion.evaluate(i, t - delta, q, dq0, ddq);
    motion.evaluate(i, t, q, dq1, ddq);
    const Eigen::VectorXd before = (dq1 - dq0) / delta;
    motion.evaluate(i + 1, t, q, dq0, ddq);
    motion.evaluate(i + 1, t + delta, q, dq1, ddq);
    const Eigen::VectorXd after = (dq1 - dq0) / delta;
    const Eigen::VectorXd bound = 0.5 * delta * (motion.jerkMax(i) + motion.jerkMax(i + 1));
    cubicEndAccelerations(S[i - 1], S[i], unused, left);
    cubicEndAccelerations(S[i], S[i + 1], right, unused);
    for (Eigen::Index j = 0; j < before.size(); ++j) {
      const double tolerance = bound(j) + 4e-16 * S[i].dq.cwiseAbs().maxCoeff() / delta;
      EXPECT_LE(std::abs(before(j) - after(j)), tolerance) << "sample " << i << ", joint " << j;
      tolerance_max = std::max(tolerance_max, tolerance);
      cubic_jump = std::max(cubic_jump, std::abs(left(j) - right(j)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
  // The former cubic interpolation of the same samples jumps far beyond the bound.
  EXPECT_GT(cubic_jump, 10.0 * tolerance_max) << cubic_jump << " vs " << tolerance_max;

  // The attitude along both interpolants of these samples (kinematic integral, ten RK4 steps
  // per interval): the C2 one holds it no worse than the cubic did, to 1 %. Both turn the base
  // by the path's own ~6.9e-8 rad plus what their departure from it between samples adds
  // (measured: 6.89485e-8 against 6.89468e-8 rad, 3e-5 apart); 1 % is well below the 25 %
  // by which a coarse measure of the quintic was seen to overstate it.
  Workspace ws(model);
  const Eigen::Quaterniond held(scene.X_IB_start.linear());
  Eigen::Quaterniond quintic_att = held, cubic_att = held;
  double quintic_error = 0.0, cubic_error = 0.0;
  for (std::size_t i = 1; i < S.size(); ++i) {
    const TrajectorySample &a = S[i - 1], &b = S[i];
    const double h = b.t - a.t;
    quintic_att = integrateBaseAttitude(
        model, ws, [&](double t, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) { motion.evaluate(i, t, qs, dqs, ddq); }, a.t,
        b.t, 10, quintic_att);
    cubic_att = integrateBaseAttitude(
        model, ws,
        [&](double t, Eigen::VectorXd& qs, Eigen::VectorXd& dqs) {
          const double u = (t - a.t) / h, u2 = u * u, u3 = u2 * u;
          qs = (2 * u3 - 3 * u2 + 1) * a.q + (u3 - 2 * u2 + u) * h * a.dq + (-2 * u3 + 3 * u2) * b.q + (u3 - u2) * h * b.dq;
          dqs = (6 * u2 - 6 * u) / h * (a.q - b.q) + (3 * u2 - 4 * u + 1) * a.dq + (3 * u2 - 2 * u) * b.dq;
        },
        a.t, b.t, 10, cubic_att);
    quintic_error = std::max(quintic_error, Eigen::AngleAxisd(held.inverse() * quintic_att).angle());
    cubic_error = std::max(cubic_error, Eigen::AngleAxisd(held.inverse() * cubic_att).angle());
  }
  EXPECT_GT(cubic_error, 1e-9);  // planar3-reach's path turns the base by ~7e-8 rad
  EXPECT_LE(quintic_error, 1.01 * cubic_error) << quintic_error << " vs " << cubic_error;
}

// A shipped mission with absolute paths and the given edits, written into dir.
std::string editedMission(const fs::path& dir, const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json m = nlohmann::json::parse(slurp(kSource + "/missions/" + name + ".json"));
  m["robot"]["urdf"] = kSource + "/missions/" + m["robot"]["urdf"].get<std::string>();
  edit(m);
  const std::string path = (dir / (name + "-edited.json")).string();
  std::ofstream(path) << m.dump(1);
  return path;
}

TEST_F(TimedMission, WheelsCsvTorquesAreTheReportsAndTheRotorsIddq) {
  // servicer7-wheels-only: the wheels absorb every reaction near their torque limit. wheels.csv
  // and report.json's wheel torque fraction come from one computation (the inverse dynamics at
  // each sample): the largest |torque| / effort over the file's rows is the report's fraction
  // to the file's 12 digits. Independently, a wheel's torque is the rate of its rotor's axial
  // momentum, I (ddq_w + a . dw0), with dw0 ~ 0 in a reactionless motion: I times the central
  // difference of the file's speeds. That is off by O(h^2) of the torque's curvature, and by up
  // to half a step where the path's acceleration steps at a node between the two samples:
  // measured 1.2 % of the peak torque, bound 2 %.
  const std::string mission = kSource + "/missions/servicer7-wheels-only.json";
  const fs::path out = dir_ / "wheels";
  ASSERT_EQ(test::runCli("plan " + mission + " -o " + out.string() + " --quiet --time-limit 600").exit_code, 0);
  const Mission m = parseMissionFile(mission);
  const RobotModel model = *loadMissionScene(m).model;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  std::ifstream in(out / "wheels.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) header.push_back(cell);
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  ASSERT_GT(rows.size(), 100u);
  double fraction = 0.0, torque_peak = 0.0, difference = 0.0;
  for (const std::string& w : m.robot.reaction_wheels) {
    const int j = *model.findJoint(w);
    const double effort = model.jointBody(j).effort_limit, I = rotorInertia(model, j);
    const auto col = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    const std::size_t sc = col("speed." + w), tc = col("torque." + w);
    ASSERT_LT(tc, header.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      fraction = std::max(fraction, std::abs(rows[i][tc]) / effort);
      torque_peak = std::max(torque_peak, std::abs(rows[i][tc]));
      if (i == 0 || i + 1 == rows.size()) continue;
      const double central = I * (rows[i + 1][sc] - rows[i - 1][sc]) / (rows[i + 1][0] - rows[i - 1][0]);
      difference = std::max(difference, std::abs(rows[i][tc] - central));
    }
  }
  EXPECT_NEAR(fraction, report["wheel_torque_fraction_max"].get<double>(), 1e-9);
  EXPECT_GT(fraction, 0.9);  // the wheels work hard here
  EXPECT_LT(difference, 0.02 * torque_peak) << difference << " of " << torque_peak;
}

TEST_F(TimedMission, AGoalTheWrittenSamplesMissFailsPlanAndSimulateAlike) {
  // servicer7-reach-handle with samples 5 s apart, the goal's position tolerance 1 mm and a
  // loose attitude tolerance: the path ends within 0.2 mm of the goal, but the task ends between
  // two samples, and there the samples' interpolant is 3 mm off. plan refuses (exit 1) and names
  // the goal check; simulate, following the same samples, fails the same task's position check
  // and no other, with the same error (to its tracking, ~1e-7 rad over a ~2 m arm: 1e-5 m).
  const std::string path = editedMission(dir_, "servicer7-reach-handle", [](nlohmann::json& m) {
    m["output"]["dt"] = 5.0;
    m["reaction"]["attitude_tolerance_rad"] = 1e-3;
    m["tasks"][0]["tolerance"]["position_m"] = 0.001;
    m.erase("expect");  // regress's expectations are no part of "solved"
  });
  const fs::path out = dir_ / "missed";
  const test::CliRun planned = test::runCli("plan " + path + " -o " + out.string() + " --quiet --time-limit 600");
  EXPECT_EQ(planned.exit_code, 1) << planned.output();
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_FALSE(report["solved"].get<bool>());
  const std::string reason = report["tasks"][0]["reason"].get<std::string>();
  EXPECT_NE(reason.find("miss the goal at the task's end"), std::string::npos) << reason;

  // The same plan in memory (no files are written for it), its samples written as plan would.
  Mission m = parseMissionFile(path);
  m.planner.time_limit_s = 600;
  const MissionPlan plan = planMission(m, loadMissionScene(m));
  ASSERT_FALSE(plan.solved);
  EXPECT_EQ(plan.tasks[0].reason, reason);
  fs::create_directories(dir_ / "written");
  std::ofstream(dir_ / "written" / "trajectory.csv") << trajectoryCsv(plan.trajectory);
  std::ofstream(dir_ / "written" / "trajectory.json") << trajectoryJson(plan.trajectory).dump(1);
  const test::CliRun simulated =
      test::runCli("simulate " + path + " " + (dir_ / "written" / "trajectory.csv").string() + " --json");
  EXPECT_EQ(simulated.exit_code, 1) << simulated.output();
  const nlohmann::json sim = nlohmann::json::parse(simulated.out);
  for (const auto& c : sim["checks"]) {
    const bool position = c["what"].get<std::string>() == "task \"reach-handle\" position error";
    EXPECT_EQ(c["passed"].get<bool>(), !position) << c.dump();
  }
  EXPECT_NEAR(sim["tasks"][0]["position_error_m"].get<double>(), report["tasks"][0]["position_error_m"].get<double>(), 1e-5);
}

TEST_F(TimedMission, AJerkLimitTheMissionSetsIsAConditionOfSolved) {
  // planar3-reach: its C1 path's acceleration steps at the nodes, spread over a sample
  // interval by the interpolant, give jerk peaks far above the default 2 rad/s^3, which is
  // reported (enforced: false) and noted. Set in the mission, the limit is a check: the task is
  // timed slower by halves (jerk falls at least with the square of the speed) until its
  // samples meet it, and simulate checks the same limit on the same samples.
  const std::string shipped = kSource + "/missions/planar3-reach.json";
  const fs::path free_out = dir_ / "default";
  const test::CliRun free_run = test::runCli("plan " + shipped + " -o " + free_out.string() + " --time-limit 600");
  ASSERT_EQ(free_run.exit_code, 0) << free_run.output();
  EXPECT_NE(free_run.out.find("set the limit in the mission to enforce it"), std::string::npos) << free_run.out;
  const nlohmann::json free_report = nlohmann::json::parse(slurp(free_out / "report.json"));
  EXPECT_FALSE(free_report["limit_fractions"]["jerk"]["enforced"].get<bool>());
  EXPECT_GT(free_report["limit_fractions"]["jerk"]["fraction"].get<double>(), 1.0);

  const std::string path = editedMission(dir_, "planar3-reach", [](nlohmann::json& m) { m["limits"]["joint_jerk_rad_s3"] = 2.0; });
  const fs::path out = dir_ / "explicit";
  ASSERT_EQ(test::runCli("plan " + path + " -o " + out.string() + " --quiet --time-limit 600").exit_code, 0);
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_TRUE(report["limit_fractions"]["jerk"]["enforced"].get<bool>());
  EXPECT_LE(report["limit_fractions"]["jerk"]["fraction"].get<double>(), 1.0);
  const double ratio = report["tasks"][0]["duration_s"].get<double>() / free_report["tasks"][0]["duration_s"].get<double>();
  // A power of two up to the re-timed stretches of the averaged profile, whose check grid stays
  // at most 2 ms apart at any speed (0.2 % measured).
  EXPECT_NEAR(std::exp2(std::round(std::log2(ratio))), ratio, 1e-2 * ratio) << "slowed by " << ratio;
  EXPECT_GE(ratio, 2.0);
  const test::CliRun simulated = test::runCli("simulate " + path + " " + (out / "trajectory.csv").string() + " --json");
  EXPECT_EQ(simulated.exit_code, 0) << simulated.output();
  const nlohmann::json sim = nlohmann::json::parse(simulated.out);
  bool jerk_checked = false;
  for (const auto& c : sim["checks"])
    if (c["limit_source"].get<std::string>() == "limits.joint_jerk_rad_s3") jerk_checked = c["passed"].get<bool>();
  EXPECT_TRUE(jerk_checked);
  // The CSV's 12 digits of q (|q| <= 2.5 rad here) enter the quintic's jerk through coefficients
  // of up to 60 (q1 - q0) / dt^3: 120e-12 * 2.5 / dt^3 rad/s^3, over the 2 rad/s^3 limit.
  const double dt = parseMissionFile(path).output.dt;
  EXPECT_NEAR(sim["joint_jerk_fraction_max"].get<double>(), report["limit_fractions"]["jerk"]["fraction"].get<double>(),
              120e-12 * 2.5 / (dt * dt * dt) / 2.0);

  // Samples every 1 ms spread the same acceleration steps over a tenth of the time: even 16 times
  // slower the jerk exceeds the limit, and the plan says so.
  const std::string fine = editedMission(dir_, "planar3-reach", [](nlohmann::json& m) {
    m["limits"]["joint_jerk_rad_s3"] = 2.0;
    m["output"]["dt"] = 0.001;
  });
  const fs::path fine_out = dir_ / "fine";
  EXPECT_EQ(test::runCli("plan " + fine + " -o " + fine_out.string() + " --quiet --time-limit 600").exit_code, 1);
  const nlohmann::json refused = nlohmann::json::parse(slurp(fine_out / "report.json"));
  const std::string reason = refused["tasks"][0]["reason"].get<std::string>();
  EXPECT_NE(reason.find("exceed limits.joint_jerk_rad_s3"), std::string::npos) << reason;
  EXPECT_NE(reason.find("16 times slower"), std::string::npos) << reason;
  EXPECT_GT(refused["limit_fractions"]["jerk"]["fraction"].get<double>(), 1.0);

  // The shipped plan's samples against the explicit limit: simulate fails them, named.
  const test::CliRun strict = test::runCli("simulate " + path + " " + (free_out / "trajectory.csv").string());
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_NE(strict.out.find("joint jerk fraction max"), std::string::npos) << strict.out;
}

}  // namespace
}  // namespace rnsplan
