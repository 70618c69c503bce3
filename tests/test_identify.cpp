// Inertial-parameter identification from momentum (src/identify/, PHYSICS.md sec. 5), on random
// URDF trees (fixed seeds): the regressor against the dynamics' total momentum (CRBA rows, an
// independent computation), the link-to-body parameter transform against the loader's merge,
// the identifiable set (dependent columns are the combinations K says, on fresh states), exact
// recovery from noise-free records of a "true" robot by a model with wrong unknown links, and a
// Monte Carlo of 1 % measurement noise against the predicted standard deviations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <sstream>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/gjm.hpp"
#include "dynamics/kinematics.hpp"
#include "cli_run.hpp"
#include "identify/excitation_design.hpp"
#include "identify/inertial_identification.hpp"
#include "identify/momentum_regressor.hpp"
#include "identify/motion_record.hpp"
#include "identify/periodic_fit.hpp"
#include "mission/mission.hpp"
#include "planners/mission_planner.hpp"
#include "planners/trajectory_simulation.hpp"
#include "trajectory/csv_reader.hpp"
#include "model/urdf_loader.hpp"
#include "model/urdf_writer.hpp"
#include "random_robot.hpp"

namespace rnsplan {
namespace {

using Eigen::VectorXd;

VectorXd randomVector(std::mt19937& rng, Eigen::Index n, double scale = 1.0) {
  std::normal_distribution<double> normal(0.0, scale);
  VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k) v(k) = normal(rng);
  return v;
}

VectorXd bodyParameters(const RobotModel& model) {
  VectorXd phi(kInertialParameters * model.numBodies());
  for (int b = 0; b < model.numBodies(); ++b)
    phi.segment<kInertialParameters>(kInertialParameters * b) = inertialParameters(model.body(b).inertia);
  return phi;
}

// A zero-momentum record of `model`: random q (within +-1 rad / the limits), random dq, the
// base twist nu0 = Jbm(q) dq that zero momentum gives (gjm.hpp).
std::vector<MotionSample> zeroMomentumRecord(const RobotModel& model, std::uint32_t seed, int samples) {
  std::mt19937 rng(seed);
  Workspace ws(model);
  std::vector<MotionSample> out(static_cast<std::size_t>(samples));
  for (MotionSample& s : out) {
    s.q = randomVector(rng, model.numJoints(), 0.5);
    for (int j = 0; j < model.numJoints(); ++j) {
      const Body& b = model.jointBody(j);
      s.q(j) = std::clamp(s.q(j), std::max(b.lower, -3.0), std::min(b.upper, 3.0));
    }
    s.dq = randomVector(rng, model.numJoints());
    s.nu0 = baseTwistMap(model, ws, s.q) * s.dq;
  }
  return out;
}

// The unknown links of a test: one moving link's body and one fixed massive link (merged into
// another body by the loader), as a payload on a tool would be.
std::vector<int> unknownFrames(const RobotModel& model) {
  return {*model.findFrame("l3"), *model.findFrame("f1")};
}

// The true inertias of the unknown links, changed: the "wrong" model the identification starts
// from (mass x1.5, com shifted by 5 cm, inertia x0.7).
RobotModel wrongModel(const RobotModel& truth, const std::vector<int>& frames) {
  std::vector<std::pair<int, MassProperties>> changed;
  for (const int f : frames) {
    MassProperties mp = truth.frames()[f].inertia;
    mp.mass *= 1.5;
    mp.com += Eigen::Vector3d(0.05, -0.05, 0.05);
    mp.inertia_com *= 0.7;
    changed.emplace_back(f, mp);
  }
  return withLinkInertias(truth, changed);
}

VectorXd trueColumns(const RobotModel& truth, const IdentificationProblem& problem) {
  VectorXd phi(static_cast<Eigen::Index>(problem.columns.size()));
  for (std::size_t k = 0; k < problem.columns.size(); ++k) {
    const auto& [l, j] = problem.columns[k];
    phi(static_cast<Eigen::Index>(k)) = inertialParameters(truth.frames()[problem.frames[l]].inertia)(j);
  }
  return phi;
}

TEST(Identify, RegressorTimesParametersIsTheDynamicsMomentum) {
  // Y(q, dq, nu0) phi against Hb nu0 + Hbm dq (CRBA's base rows): any state, not only zero
  // momentum. Both are sums of the same body momenta in different orders, so they agree to
  // rounding: 1e-9 of the momentum scale (the sum of |body momentum|).
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const RobotModel model = loadUrdfString(test::randomRobot(seed).urdf, "random");
    Workspace ws(model);
    std::mt19937 rng(seed);
    const VectorXd phi = bodyParameters(model);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorXd q = randomVector(rng, model.numJoints());
      const VectorXd dq = randomVector(rng, model.numJoints());
      const Vector6d nu0 = randomVector(rng, 6);
      forwardKinematics(model, ws, q);
      Eigen::MatrixXd Y;
      momentumRegressor(model, ws, nu0, dq, Y);
      compositeInertias(model, ws);
      baseInertiaRows(model, ws);
      const Vector6d mu = totalMomentum(ws, nu0, dq);
      double scale = 0.0;
      for (int b = 0; b < model.numBodies(); ++b)
        scale += (Y.middleCols<kInertialParameters>(kInertialParameters * b) *
                  phi.segment<kInertialParameters>(kInertialParameters * b))
                     .norm();
      EXPECT_LE((Y * phi - mu).norm(), 1e-9 * scale) << "seed " << seed << " trial " << trial;
    }
  }
}

TEST(Identify, ZeroMomentumMotionIsInTheRegressorKernel) {
  // nu0 = Jbm dq (zero momentum by gjm.hpp) makes Y phi vanish: the identification equation.
  for (std::uint32_t seed = 11; seed <= 15; ++seed) {
    const RobotModel model = loadUrdfString(test::randomRobot(seed).urdf, "random");
    Workspace ws(model);
    const VectorXd phi = bodyParameters(model);
    for (const MotionSample& s : zeroMomentumRecord(model, seed, 5)) {
      forwardKinematics(model, ws, s.q);
      Eigen::MatrixXd Y;
      momentumRegressor(model, ws, s.nu0, s.dq, Y);
      double scale = 0.0;
      for (int b = 0; b < model.numBodies(); ++b)
        scale += (Y.middleCols<kInertialParameters>(kInertialParameters * b) *
                  phi.segment<kInertialParameters>(kInertialParameters * b)).norm();
      EXPECT_GT(scale, 1e-3);
      EXPECT_LE((Y * phi).norm(), 1e-9 * scale) << "seed " << seed;
    }
  }
}

TEST(Identify, LinkParametersTransformedSumToTheLoadersMergedBody) {
  // The loader merges fixed links by the parallel-axis theorem on mass properties
  // (urdf_loader.cpp); sum_F T(X_BF) phi_F is the same merge done on parameters.
  for (std::uint32_t seed = 21; seed <= 25; ++seed) {
    const RobotModel model = loadUrdfString(test::randomRobot(seed, {6, 4, 2}).urdf, "random");
    std::vector<InertialParameters> sum(static_cast<std::size_t>(model.numBodies()), InertialParameters::Zero());
    for (const Frame& f : model.frames()) sum[static_cast<std::size_t>(f.body)] += parameterTransform(f.X_BF) * inertialParameters(f.inertia);
    for (int b = 0; b < model.numBodies(); ++b) {
      const InertialParameters phi = inertialParameters(model.body(b).inertia);
      EXPECT_LE((sum[static_cast<std::size_t>(b)] - phi).norm(), 1e-12 * phi.norm()) << "seed " << seed << " body " << b;
      // and the inverse map gives the mass properties back
      const MassProperties back = massProperties(phi);
      EXPECT_NEAR(back.mass, model.body(b).inertia.mass, 1e-12 * back.mass);
      EXPECT_LE((back.com - model.body(b).inertia.com).norm(), 1e-12);
      EXPECT_LE((back.inertia_com - model.body(b).inertia.inertia_com).norm(), 1e-10 * back.inertia_com.norm());
    }
  }
}

TEST(Identify, WrittenUrdfLoadsAsTheModelWithTheNewLinkInertias) {
  // urdfWithLinkInertias edits the XML; the loader merges it again. The loaded model must be
  // withLinkInertias' (a merge on parameters): bodies' mass properties to rounding of %.12g.
  for (std::uint32_t seed = 71; seed <= 74; ++seed) {
    const test::RandomRobot robot = test::randomRobot(seed);
    const RobotModel model = loadUrdfString(robot.urdf, "random");
    test::TempDir dir("identify_urdf");
    const std::string path = dir.file("r.urdf", robot.urdf);
    const std::vector<int> frames = unknownFrames(model);
    std::vector<std::pair<int, MassProperties>> changed;
    std::vector<std::pair<std::string, MassProperties>> named;
    for (const int f : frames) {
      MassProperties mp = model.frames()[f].inertia;
      mp.mass *= 2.0;
      mp.com += Eigen::Vector3d(0.1, 0.0, -0.1);
      changed.emplace_back(f, mp);
      named.emplace_back(model.frames()[f].name, mp);
    }
    const RobotModel expected = withLinkInertias(model, changed);
    const RobotModel written = loadUrdfString(urdfWithLinkInertias(path, named, dir.path().string()), "written");
    ASSERT_EQ(written.numBodies(), model.numBodies());
    for (int b = 0; b < model.numBodies(); ++b) {
      const MassProperties &x = written.body(b).inertia, &y = expected.body(b).inertia;
      EXPECT_NEAR(x.mass, y.mass, 1e-10 * y.mass) << "seed " << seed << " body " << b;
      EXPECT_LE((x.com - y.com).norm(), 1e-10);
      EXPECT_LE((x.inertia_com - y.inertia_com).norm(), 1e-9 * y.inertia_com.norm());
    }
    EXPECT_NEAR(written.totalMass(), expected.totalMass(), 1e-9);
    EXPECT_NE(written.totalMass(), model.totalMass());
  }
}

TEST(Identify, MassPropertySdFollowsFromTheParameterCovariance) {
  // Closed forms of first-order propagation: a variance s^2 on m alone gives sd(m) = s and
  // sd(c_i) = |h_i| s / m^2 (c = h / m); one on h_x alone gives sd(c_x) = s / m and, for the
  // inertia about the com I_c = I - (|h|^2 1 - h h^T) / m, sd(I_c,yy) = sd(I_c,zz) = 2 |h_x| s / m.
  MassProperties mp{4.0, Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(0.5, 0.6, 0.7).asDiagonal()};
  const InertialParameters phi = inertialParameters(mp);
  const double s = 1e-3;
  ParameterTransform cov = ParameterTransform::Zero();
  cov(0, 0) = s * s;
  MassPropertiesSd sd = massPropertiesSd(phi, cov);
  EXPECT_NEAR(sd.mass, s, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sd.com(i), std::abs(phi(1 + i)) * s / (mp.mass * mp.mass), 1e-9 * s);
  cov.setZero();
  cov(1, 1) = s * s;
  sd = massPropertiesSd(phi, cov);
  EXPECT_NEAR(sd.mass, 0.0, 1e-15);
  EXPECT_NEAR(sd.com.x(), s / mp.mass, 1e-9 * s);
  EXPECT_NEAR(sd.com.y(), 0.0, 1e-9 * s);
  EXPECT_NEAR(sd.inertia_com(1, 1), 2.0 * std::abs(phi(1)) * s / mp.mass, 1e-8 * s);
  EXPECT_NEAR(sd.inertia_com(2, 2), 2.0 * std::abs(phi(1)) * s / mp.mass, 1e-8 * s);
  EXPECT_NEAR(sd.inertia_com(0, 0), 0.0, 1e-8 * s);
}

TEST(Identify, DependentColumnsAreTheCombinationsOfTheIdentifiableSet) {
  // Every link of the robot unknown: the set is found on random states of seed 1; on states of
  // another seed the dependent columns must still be W1 K (a structural fact, or K is wrong).
  // The base mass stays known, so rank <= 10 nb - 1; with every link unknown some combinations
  // are not separable (e.g. fixed links on one body), so rank < columns.
  for (std::uint32_t seed = 31; seed <= 34; ++seed) {
    const RobotModel model = loadUrdfString(test::randomRobot(seed, {5, 2, 1}).urdf, "random");
    std::vector<int> all;
    for (std::size_t f = 0; f < model.frames().size(); ++f)
      if (model.frames()[f].inertia.mass > 0.0) all.push_back(static_cast<int>(f));
    Workspace ws(model);
    const IdentificationProblem problem = identificationProblem(model, all);
    const IdentifiableSet set = identifiableSet(model, ws, problem);
    EXPECT_LT(set.rank, static_cast<int>(problem.columns.size()));
    EXPECT_GT(set.rank, 0);
    const IdentifiableSet other = identifiableSet(model, ws, problem, 99);
    EXPECT_EQ(other.rank, set.rank) << "the rank is structural, not a property of the states";
    std::vector<MotionSample> fresh(20);
    std::mt19937 rng(seed);
    for (MotionSample& s : fresh) {
      s.q = randomVector(rng, model.numJoints());
      s.dq = randomVector(rng, model.numJoints());
      s.nu0 = randomVector(rng, 6);
    }
    const StackedRegressor data = stackRegressor(model, ws, problem, fresh);
    Eigen::MatrixXd W1(data.W.rows(), set.rank), W2(data.W.rows(), static_cast<Eigen::Index>(set.dependent.size()));
    for (int i = 0; i < set.rank; ++i) W1.col(i) = data.W.col(set.independent[static_cast<std::size_t>(i)]);
    for (std::size_t j = 0; j < set.dependent.size(); ++j) W2.col(static_cast<Eigen::Index>(j)) = data.W.col(set.dependent[j]);
    EXPECT_LE((W2 - W1 * set.K).norm(), 1e-8 * data.W.norm()) << "seed " << seed;
  }
}

TEST(Identify, OneRigidLinkIsFullyIdentifiable) {
  // A rigid body moving with a generic twist shows all ten parameters in its momentum
  // (P = m v + w x h, L = h x v + I w): a payload link has rank 10, the base (mass known) 9.
  const RobotModel model = loadUrdfString(test::randomRobot(41).urdf, "random");
  Workspace ws(model);
  EXPECT_EQ(identifiableSet(model, ws, identificationProblem(model, {*model.findFrame("f1")})).rank, 10);
  EXPECT_EQ(identifiableSet(model, ws, identificationProblem(model, {0})).rank, 9);
}

TEST(Identify, NoiseFreeRecordRecoversTheIdentifiableParametersExactly) {
  // Record of the true robot; identification with a model whose unknown links are wrong. The
  // identifiable combinations must come out as the truth's to 1e-8 relative (least squares of
  // a consistent system: rounding times the condition number), whatever the wrong values.
  for (std::uint32_t seed = 51; seed <= 58; ++seed) {
    const RobotModel truth = loadUrdfString(test::randomRobot(seed).urdf, "random");
    const std::vector<int> frames = unknownFrames(truth);
    const RobotModel wrong = wrongModel(truth, frames);
    Workspace ws(wrong);
    const IdentificationProblem problem = identificationProblem(wrong, frames);
    const IdentifiableSet set = identifiableSet(wrong, ws, problem);
    const StackedRegressor data = stackRegressor(wrong, ws, problem, zeroMomentumRecord(truth, seed, 60));
    const ParameterEstimate e = estimateParameters(set, problem, data);
    ASSERT_EQ(e.data_rank, set.rank);
    const VectorXd beta_true = baseParameters(set, trueColumns(truth, problem));
    const VectorXd beta_wrong = baseParameters(set, problem.model_values);
    EXPECT_GT((beta_wrong - beta_true).norm(), 1e-2 * beta_true.norm()) << "the start model must be wrong";
    for (int i = 0; i < set.rank; ++i)
      EXPECT_LE(std::abs(e.beta(i) - beta_true(i)), 1e-8 * std::max(std::abs(beta_true(i)), 1e-3 * beta_true.norm()))
          << "seed " << seed << " " << combinationName(set, problem, i);
    EXPECT_LE(e.sigma, 1e-9);
  }
}

TEST(Identify, OnePercentNoiseErrorsLieWithinThreeSigmaInNinetyFivePercentOfRuns) {
  // 50 seeds of one robot and record; white noise of 1 % of each channel's RMS on q, dq and
  // the base twist (the measurements). The predicted sd comes from the residual and W1. Each
  // (run, identifiable combination) pair counts: at least 95 % of the errors within 3 sd (a
  // Gaussian gives 99.7 %; the noise in the regressor itself, errors-in-variables, biases
  // ordinary least squares a little, docs/identify.md). And the mean of (error / sd)^2 must be
  // near 1: the sd is neither much too small nor much too large.
  const RobotModel truth = loadUrdfString(test::randomRobot(61).urdf, "random");
  const std::vector<int> frames = unknownFrames(truth);
  const RobotModel wrong = wrongModel(truth, frames);
  Workspace ws(wrong);
  const IdentificationProblem problem = identificationProblem(wrong, frames);
  const IdentifiableSet set = identifiableSet(wrong, ws, problem);
  const VectorXd beta_true = baseParameters(set, trueColumns(truth, problem));
  const std::vector<MotionSample> clean = zeroMomentumRecord(truth, 61, 100);
  auto rms = [&](auto channel) {
    double s = 0.0;
    for (const MotionSample& m : clean) s += channel(m).squaredNorm();
    return std::sqrt(s / static_cast<double>(clean.size() * channel(clean[0]).size()));
  };
  const double q_rms = rms([](const MotionSample& m) -> VectorXd { return m.q; });
  const double dq_rms = rms([](const MotionSample& m) -> VectorXd { return m.dq; });
  const double nu_rms = rms([](const MotionSample& m) -> VectorXd { return m.nu0; });
  int passed = 0, pairs = 0;
  double z2 = 0.0;
  for (std::uint32_t seed = 1; seed <= 50; ++seed) {
    std::mt19937 rng(seed);
    std::vector<MotionSample> noisy = clean;
    for (MotionSample& m : noisy) {
      m.q += randomVector(rng, m.q.size(), 0.01 * q_rms);
      m.dq += randomVector(rng, m.dq.size(), 0.01 * dq_rms);
      m.nu0 += randomVector(rng, 6, 0.01 * nu_rms);
    }
    const ParameterEstimate e = estimateParameters(set, problem, stackRegressor(wrong, ws, problem, noisy));
    ASSERT_EQ(e.data_rank, set.rank);
    ASSERT_GT(e.beta_sd.minCoeff(), 0.0);
    for (int i = 0; i < set.rank; ++i) {
      const double z = (e.beta(i) - beta_true(i)) / e.beta_sd(i);
      passed += std::abs(z) <= 3.0;
      z2 += z * z;
      ++pairs;
    }
  }
  EXPECT_GE(passed, 0.95 * pairs) << passed << " of " << pairs << " errors within 3 sigma";
  EXPECT_GT(z2 / pairs, 0.5);
  EXPECT_LT(z2 / pairs, 2.0);
  std::printf("[ measured ] %d of %d errors within 3 sd (%.1f %%), mean (error / sd)^2 = %.3f\n", passed, pairs,
              100.0 * passed / pairs, z2 / pairs);
}

TEST(Identify, DifferentiatedBasePoseGivesTheTwistToSecondOrder) {
  // A base turning at the body rate w(t) = w0 + w1 t (integrated exactly enough by 200 RK4
  // substeps per sample) and moving along p(t) = (t^2, sin t, 0.3 t): the twist from central
  // differences of the pose against the closed form v_B = R^T p', w_B = w(t); the error must fall
  // about 4x when the sample period halves (second order).
  const Eigen::Vector3d w0(0.2, -0.1, 0.3), w1(0.05, 0.02, -0.04);
  auto errors = [&](double dt) {
    TrajectoryFile file;
    file.has_base_pose = true;
    Eigen::Quaterniond R = Eigen::Quaterniond::Identity();
    const int n = static_cast<int>(std::round(2.0 / dt));
    for (int k = 0; k <= n; ++k) {
      TrajectorySample s;
      s.t = k * dt;
      s.q = s.dq = VectorXd::Zero(1);
      s.p_IB = Eigen::Vector3d(s.t * s.t, std::sin(s.t), 0.3 * s.t);
      s.q_IB = R;
      file.trajectory.samples.push_back(s);
      const int sub = 200;
      for (int i = 0; i < sub; ++i) {  // midpoint rotation update: error O(h^3) per substep
        const double t = s.t + (i + 0.5) * dt / sub;
        const Eigen::Vector3d w = (w0 + w1 * t) * (dt / sub);
        R = (R * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()))).normalized();
      }
    }
    const std::vector<MotionSample> m = motionSamples(file);
    EXPECT_EQ(m.size(), file.trajectory.samples.size() - 2);
    double ev = 0.0, ew = 0.0;
    for (std::size_t k = 0; k < m.size(); ++k) {
      const TrajectorySample& s = file.trajectory.samples[k + 1];
      const Eigen::Vector3d v = s.q_IB.conjugate() * Eigen::Vector3d(2.0 * s.t, std::cos(s.t), 0.3);
      ev = std::max(ev, (m[k].nu0.head<3>() - v).norm());
      ew = std::max(ew, (m[k].nu0.tail<3>() - (w0 + w1 * s.t)).norm());
    }
    return std::make_pair(ev, ew);
  };
  const auto coarse = errors(0.02), fine = errors(0.01);
  EXPECT_LT(coarse.first, 1e-3);
  EXPECT_LT(coarse.second, 1e-3);
  EXPECT_GT(coarse.first / fine.first, 3.0);
  EXPECT_GT(coarse.second / fine.second, 3.0);
}

// A record of 2000 random samples of two joints at 100 Hz, the base moving along x and turning
// about z.
Trajectory randomRecord() {
  Trajectory clean;
  std::mt19937 rng(5);
  for (int k = 0; k < 2000; ++k) {
    TrajectorySample s;
    s.t = 0.01 * k;
    s.q = randomVector(rng, 2);
    s.dq = randomVector(rng, 2, 3.0);
    s.v_B = randomVector(rng, 3, 0.1);
    s.w_B = randomVector(rng, 3, 0.01);
    s.p_IB = Eigen::Vector3d(1e-3 * k, 0.0, 0.0);
    s.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(1e-3 * k, Eigen::Vector3d::UnitZ()));
    clean.samples.push_back(s);
  }
  return clean;
}

TEST(Identify, MeasurementNoiseHasTheRequestedSizeAndSeed) {
  // 1 % of each channel's RMS: the sample sd of (noisy - clean) over 2000 samples is within 10 %
  // of it (the sd of a sample sd is ~1/sqrt(2 N) = 1.6 %); the first sample is untouched; the
  // same seed gives the same record, another seed another.
  const Trajectory clean = randomRecord();
  Trajectory a = clean, b = clean, c = clean;
  addMeasurementNoise(a, 0.01, 7);
  addMeasurementNoise(b, 0.01, 7);
  addMeasurementNoise(c, 0.01, 8);
  EXPECT_EQ(a.samples[0].q, clean.samples[0].q);
  EXPECT_EQ(a.samples[0].dq, clean.samples[0].dq);
  double sq = 0, sdq = 0, rq = 0, rdq = 0, sw = 0, rw = 0;
  for (std::size_t k = 0; k < clean.samples.size(); ++k) {
    rq += clean.samples[k].q(1) * clean.samples[k].q(1);
    rdq += clean.samples[k].dq(0) * clean.samples[k].dq(0);
    rw += clean.samples[k].w_B.squaredNorm();
    if (k == 0) continue;
    sq += std::pow(a.samples[k].q(1) - clean.samples[k].q(1), 2);
    sdq += std::pow(a.samples[k].dq(0) - clean.samples[k].dq(0), 2);
    sw += (a.samples[k].w_B - clean.samples[k].w_B).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sq / rq), 0.01, 1e-3);
  EXPECT_NEAR(std::sqrt(sdq / rdq), 0.01, 1e-3);
  EXPECT_NEAR(std::sqrt(sw / rw), 0.01, 1e-3);
  EXPECT_EQ(a.samples[100].dq, b.samples[100].dq);
  EXPECT_NE(a.samples[100].dq, c.samples[100].dq);
}

// The sd of noisy - clean per channel class of SensorNoise, over every sample but the first and
// every joint or component (the noise has zero mean, so the root mean square), the attitude's
// from the small rotation clean^-1 noisy; and the number of draws behind each.
struct NoiseSpread {
  SensorNoise sd{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double joint_draws = 0.0, component_draws = 0.0;
};

NoiseSpread noiseSpread(const Trajectory& clean, const Trajectory& noisy) {
  NoiseSpread out;
  SensorNoise& sum = out.sd;  // sums of squares first
  for (std::size_t k = 1; k < clean.samples.size(); ++k) {
    const TrajectorySample &c = clean.samples[k], &n = noisy.samples[k];
    sum.q_rad += (n.q - c.q).squaredNorm();
    sum.dq_rad_s += (n.dq - c.dq).squaredNorm();
    sum.position_m += (n.p_IB - c.p_IB).squaredNorm();
    sum.attitude_rad += std::pow(c.q_IB.angularDistance(n.q_IB), 2);
    sum.velocity_m_s += (n.v_B - c.v_B).squaredNorm();
    sum.rate_rad_s += (n.w_B - c.w_B).squaredNorm();
    out.joint_draws += static_cast<double>(c.q.size());
    out.component_draws += 3.0;
  }
  for (double* v : {&sum.q_rad, &sum.dq_rad_s}) *v = std::sqrt(*v / out.joint_draws);
  for (double* v : {&sum.position_m, &sum.attitude_rad, &sum.velocity_m_s, &sum.rate_rad_s})
    *v = std::sqrt(*v / out.component_draws);
  return out;
}

// Every channel's measured sd within 5 sigma of the requested one: the root mean square s of n
// zero-mean normal draws of sd sigma has sd sigma / sqrt(2 n) (to first order), so a wrong
// channel (another's sd, or none) fails while a correct one fails once in 1.7 million.
void expectSensorNoise(const NoiseSpread& got, const SensorNoise& want) {
  const auto check = [](const char* channel, double s, double sigma, double draws) {
    EXPECT_NEAR(s, sigma, 5.0 * sigma / std::sqrt(2.0 * draws)) << channel << " over " << draws << " draws";
  };
  check("q", got.sd.q_rad, want.q_rad, got.joint_draws);
  check("dq", got.sd.dq_rad_s, want.dq_rad_s, got.joint_draws);
  check("position", got.sd.position_m, want.position_m, got.component_draws);
  check("velocity", got.sd.velocity_m_s, want.velocity_m_s, got.component_draws);
  check("rate", got.sd.rate_rad_s, want.rate_rad_s, got.component_draws);
  // The angle of a rotation vector of three components of sd sigma: its mean square is 3 sigma^2
  // as for the vectors above (a chi-square of 3 n degrees of freedom).
  check("attitude", got.sd.attitude_rad, want.attitude_rad, got.component_draws);
}

TEST(Identify, SensorNoiseHasEachChannelsSdAndFollowsItsSeed) {
  // A distinct sd per channel class, so that a channel given another's sd, or none, fails; the
  // first sample, the known start, untouched; the same seed gives the same record, another seed
  // another.
  const Trajectory clean = randomRecord();
  const SensorNoise sd{1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3};
  Trajectory a = clean, b = clean, c = clean;
  addSensorNoise(a, sd, 7);
  addSensorNoise(b, sd, 7);
  addSensorNoise(c, sd, 8);
  expectSensorNoise(noiseSpread(clean, a), sd);
  const TrajectorySample &first = a.samples.front(), &start = clean.samples.front();
  EXPECT_EQ(first.q, start.q);
  EXPECT_EQ(first.dq, start.dq);
  EXPECT_EQ(first.p_IB, start.p_IB);
  EXPECT_EQ(first.q_IB.coeffs(), start.q_IB.coeffs());
  EXPECT_EQ(first.v_B, start.v_B);
  EXPECT_EQ(first.w_B, start.w_B);
  for (std::size_t k : {std::size_t{1}, std::size_t{1999}}) {
    EXPECT_EQ(a.samples[k].q, b.samples[k].q);
    EXPECT_EQ(a.samples[k].q_IB.coeffs(), b.samples[k].q_IB.coeffs());
    EXPECT_NE(a.samples[k].q, c.samples[k].q);
    EXPECT_NE(a.samples[k].w_B, c.samples[k].w_B);
  }
}

// The digital-twin missions: the robot as believed (wrong payload) and as it is.
std::string twinMission(const std::string& which) {
  return std::string(RNSPLAN_SOURCE_DIR) + "/missions/digital-twin/servicer7-twin-" + which + ".json";
}

// An excitation of the twin's arm joints (not its wheels) from the mission's start, within its
// acceleration limit and the URDF's velocity limits.
ExcitationSpec twinExcitationSpec(const Mission& mission, const MissionScene& scene, double duration_s) {
  const RobotModel& model = *scene.model;
  ExcitationSpec spec;
  spec.q_start = scene.q_start;
  spec.X_IB_start = scene.X_IB_start;
  spec.r_IG = scene.r_IG;
  for (int j = 0; j < model.numJoints(); ++j) {
    spec.moving.push_back(model.jointName(j).rfind("arm_", 0) == 0);
    spec.velocity_limit.push_back(model.jointBody(j).velocity_limit);
  }
  spec.acceleration_limit = mission.limits.joint_acceleration_rad_s2;
  spec.duration_s = duration_s;
  return spec;
}

TEST(Identify, ExcitationDesignLowersTheConditionNumberWithinTheLimits) {
  // The design against its own random start of the same length (the acceptance of issue 14):
  // lower condition number, every sample within the position and velocity limits and
  // collision-free (checked here again on the written samples), at rest at the start
  // configuration at both ends.
  const Mission mission = parseMissionFile(twinMission("believed"));
  const MissionScene scene = loadMissionScene(mission);
  const RobotModel& model = *scene.model;
  Workspace ws(model);
  const IdentificationProblem problem = identificationProblem(model, {*model.findFrame("payload")});
  const IdentifiableSet set = identifiableSet(model, ws, problem);
  ASSERT_EQ(set.rank, 10);
  ExcitationSpec spec = twinExcitationSpec(mission, scene, 10.0);
  spec.evaluations = 150;
  const ExcitationDesign d = designExcitation(model, *scene.world, problem, set, spec);
  ASSERT_TRUE(d.feasible) << d.infeasibility;
  EXPECT_LT(d.condition_number, d.random_condition_number);
  const std::vector<TrajectorySample>& S = d.trajectory.samples;
  EXPECT_NEAR(S.back().t, spec.duration_s, 1e-12);
  EXPECT_LE((S.front().q - scene.q_start).norm(), 1e-12);
  EXPECT_LE((S.back().q - scene.q_start).norm(), 1e-9);
  EXPECT_EQ(S.back().dq.norm(), 0.0);
  CollisionWorkspace cws(*scene.world);
  for (const TrajectorySample& s : S) {
    for (int j = 0; j < model.numJoints(); ++j) {
      const Body& b = model.jointBody(j);
      EXPECT_LE(s.q(j), b.upper);
      EXPECT_GE(s.q(j), b.lower);
      EXPECT_LE(std::abs(s.dq(j)), b.velocity_limit * (1 + 1e-9)) << model.jointName(j) << " at " << s.t;
    }
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = s.q_IB.toRotationMatrix();
    X_IB.translation() = s.p_IB;
    EXPECT_FALSE(inCollision(*scene.world, cws, X_IB, s.q)) << "t = " << s.t;
  }
}

TEST(IdentifyFit, HarmonicBasisDerivativeAndNoiseFreeFitAreExact) {
  // The derivative row against central differences of the value row; a record that is a
  // 3-harmonic series (q, dq its analytic derivative) fits back to its coefficients to rounding,
  // with zero residual; a joint at rest is left alone.
  const double T = 7.0, h = 1e-6;
  for (const double t : {0.0, 1.3, 5.9}) {
    const Eigen::RowVectorXd fd = (harmonicRow(t + h, T, 3, false) - harmonicRow(t - h, T, 3, false)) / (2 * h);
    EXPECT_LE((harmonicRow(t, T, 3, true) - fd).norm(), 1e-8);
  }
  std::mt19937 rng(3);
  const VectorXd c = randomVector(rng, 7);
  std::vector<MotionSample> samples;
  for (int k = 0; k <= 200; ++k) {
    MotionSample m;
    m.t = 0.05 * k;
    m.q = VectorXd::Zero(2);
    m.dq = VectorXd::Zero(2);
    m.q(0) = harmonicRow(m.t, T, 3, false).dot(c);
    m.dq(0) = harmonicRow(m.t, T, 3, true).dot(c);
    m.q(1) = 0.4;  // at rest
    samples.push_back(m);
  }
  const PeriodicFit fit = fitPeriodicJoints(samples, T, 3);
  EXPECT_TRUE(fit.fitted[0]);
  EXPECT_FALSE(fit.fitted[1]);
  EXPECT_LE((fit.coefficients.col(0) - c).norm(), 1e-10 * c.norm());
  EXPECT_LE(fit.q_residual_sd(0), 1e-12);
  const std::vector<MotionSample> back = withFittedJoints(fit, samples);
  EXPECT_EQ(back[17].q(1), 0.4);
  EXPECT_NEAR(back[17].dq(0), samples[17].dq(0), 1e-10);
  EXPECT_THROW(fitPeriodicJoints(samples, 0.0, 3), std::invalid_argument);
}

TEST(IdentifyFit, TwistNoiseVarianceFromSecondDifferences) {
  // White noise of known sd on a smooth twist (a 0.5 Hz sine sampled at 100 Hz): the estimate
  // is within 5 % of the sd per component (4000 samples: the sd of the estimate is ~2 %; the
  // sine's own second differences add (w^2 dt^2)^2 / 6 of its variance, ~1e-7 relative).
  std::mt19937 rng(9);
  std::normal_distribution<double> normal;
  Vector6d sd;
  sd << 1e-3, 2e-3, 5e-4, 1e-4, 3e-4, 2e-4;
  std::vector<MotionSample> samples(4000);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    for (int i = 0; i < 6; ++i) samples[k].nu0(i) = 0.1 * std::sin(3.14159 * t + i) + sd(i) * normal(rng);
  }
  const Vector6d estimate = twistNoiseVariance(samples).cwiseSqrt();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(estimate(i), sd(i), 0.05 * sd(i)) << "component " << i;
}

// Mass errors of the twin's payload over noise seeds, from the clean record of the twin's
// 10 s design, at 1 % noise (simulate --noise's definition, addMeasurementNoise), by least
// squares on the raw record and on the periodic fit.
struct TwinMonteCarlo {
  std::vector<double> raw_error, fit_error, fit_sd;
  int fit_within = 0, fit_pairs = 0;
};

// twist_only: the noise on the base twist alone (q, dq exact), else on every channel.
TwinMonteCarlo twinMonteCarlo(int seeds, double relative, bool twist_only) {
  const Mission believed = parseMissionFile(twinMission("believed"));
  const MissionScene scene = loadMissionScene(believed);
  const RobotModel& model = *scene.model;
  Workspace ws(model);
  const IdentificationProblem problem = identificationProblem(model, {*model.findFrame("payload")});
  const IdentifiableSet set = identifiableSet(model, ws, problem);
  ExcitationSpec spec = twinExcitationSpec(believed, scene, 10.0);
  spec.dt = 0.02;
  spec.evaluations = 100;
  const ExcitationDesign d = designExcitation(model, *scene.world, problem, set, spec);
  EXPECT_TRUE(d.feasible) << d.infeasibility;
  const Mission truth_mission = parseMissionFile(twinMission("true"));
  const MissionScene truth = loadMissionScene(truth_mission);
  TrajectoryFile design{d.trajectory, true, false};
  const SimulationReport sim = simulateTrajectory(truth_mission, *truth.model, *truth.world, design, "design");
  // The true robot is the twin's true mission's (same frames as the believed one).
  const double m_true = truth.model->frames()[*truth.model->findFrame("payload")].inertia.mass;
  const VectorXd beta_true = baseParameters(set, trueColumns(*truth.model, problem));
  int mass_index = -1;
  for (int i = 0; i < set.rank; ++i)
    if (problem.columns[static_cast<std::size_t>(set.independent[static_cast<std::size_t>(i)])].second == 0) mass_index = i;
  EXPECT_GE(mass_index, 0);
  TwinMonteCarlo mc;
  double v_ms = 0.0, w_ms = 0.0;  // as addMeasurementNoise measures them
  for (const TrajectorySample& s : sim.record.samples) {
    v_ms += s.v_B.squaredNorm() / sim.record.samples.size();
    w_ms += s.w_B.squaredNorm() / sim.record.samples.size();
  }
  for (int seed = 1; seed <= seeds; ++seed) {
    Trajectory noisy = sim.record;
    if (twist_only) {
      std::mt19937 rng(static_cast<std::uint32_t>(seed));
      for (std::size_t k = 1; k < noisy.samples.size(); ++k) {
        noisy.samples[k].v_B += randomVector(rng, 3, relative * std::sqrt(v_ms / 3.0));
        noisy.samples[k].w_B += randomVector(rng, 3, relative * std::sqrt(w_ms / 3.0));
      }
    } else {
      addMeasurementNoise(noisy, relative, static_cast<std::uint32_t>(seed));
    }
    const std::vector<MotionSample> samples = motionSamples(TrajectoryFile{noisy, true, true});
    const ParameterEstimate raw = estimateParameters(set, problem, stackRegressor(model, ws, problem, samples));
    const PeriodicFit fit = fitPeriodicJoints(samples, spec.duration_s, spec.harmonics);
    const ParameterEstimate e = estimateFromFittedRecord(model, ws, set, problem, fit, samples);
    mc.raw_error.push_back(raw.beta(mass_index) - m_true);
    mc.fit_error.push_back(e.beta(mass_index) - m_true);
    mc.fit_sd.push_back(e.beta_sd(mass_index));
    for (int i = 0; i < set.rank; ++i) {
      mc.fit_within += std::abs(e.beta(i) - beta_true(i)) <= 3.0 * e.beta_sd(i);
      ++mc.fit_pairs;
    }
  }
  return mc;
}

TEST(IdentifyFit, PeriodicFitRemovesTheErrorsInVariablesBiasAndItsSdIsHonest) {
  // 1 % noise on q, dq and the twist of the twin's periodic excitation. Least squares on the raw
  // record is biased (the noise of q, dq is in the regressor): the mean mass error over the
  // seeds lies far outside 3 sd / sqrt(N) (sd the spread the fit's estimates predict). With q, dq
  // fitted to the excitation's harmonics the mean lies within that bound, and the reported sd
  // (residual plus the fit's coefficient covariance) covers the errors: >= 95 % of the (seed,
  // combination) errors within 3 sd, the spread of the mass errors within a factor 2 of the sd.
  const int N = 50;  // the acceptance's Monte Carlo size
  const TwinMonteCarlo mc = twinMonteCarlo(N, 0.01, false);
  const auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
  const double sd = mean(mc.fit_sd);
  const double bound = 3.0 * sd / std::sqrt(static_cast<double>(N));
  double spread = 0.0;
  for (const double e : mc.fit_error) spread += (e - mean(mc.fit_error)) * (e - mean(mc.fit_error)) / (N - 1);
  spread = std::sqrt(spread);
  std::printf("[ measured ] mass error mean: raw %.4g kg, fitted %.4g kg; bound 3 sd / sqrt(%d) = %.3g kg; fitted "
              "spread %.3g kg, predicted sd %.3g kg; %d of %d errors within 3 sd\n",
              mean(mc.raw_error), mean(mc.fit_error), N, bound, spread, sd, mc.fit_within, mc.fit_pairs);
  EXPECT_GT(std::abs(mean(mc.raw_error)), 3.0 * bound) << "the raw estimate must show the bias this test guards";
  EXPECT_LE(std::abs(mean(mc.fit_error)), bound);
  EXPECT_GE(mc.fit_within, 0.95 * mc.fit_pairs);
  EXPECT_LT(spread, 2.0 * sd);
  EXPECT_GT(spread, 0.5 * sd);
}

TEST(IdentifyFit, TwistNoiseBiasIsCompensated) {
  // The twist stays measured in the regressor; its noise biases least squares by the square of
  // the noise (a quarter sd per record at 1 %, too small for 50 seeds to see). At 10 % on the
  // twist alone the uncompensated bias is several sd per record; with the compensation the mean
  // mass error over 30 seeds lies within 3 sd / sqrt(30), and the errors within 3 sd.
  const int N = 30;
  const TwinMonteCarlo mc = twinMonteCarlo(N, 0.1, true);
  const double mean = std::accumulate(mc.fit_error.begin(), mc.fit_error.end(), 0.0) / N;
  const double sd = std::accumulate(mc.fit_sd.begin(), mc.fit_sd.end(), 0.0) / N;
  std::printf("[ measured ] twist-only 10 %% noise: mass error mean %.4g kg (raw %.4g kg), sd %.3g kg, %d of %d "
              "errors within 3 sd\n",
              mean, std::accumulate(mc.raw_error.begin(), mc.raw_error.end(), 0.0) / N, sd, mc.fit_within,
              mc.fit_pairs);
  EXPECT_LE(std::abs(mean), 3.0 * sd / std::sqrt(static_cast<double>(N)));
  EXPECT_GE(mc.fit_within, 0.95 * mc.fit_pairs);
  // The bias this test guards is there without the compensation.
  const double raw_mean = std::accumulate(mc.raw_error.begin(), mc.raw_error.end(), 0.0) / N;
  EXPECT_GT(std::abs(raw_mean), 3.0 * 3.0 * sd / std::sqrt(static_cast<double>(N)));
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The steps of scripts/digital-twin through the CLI, in `out`: a design of `duration` s on the
// believed robot, its record on the true robot (with `record_options`, e.g. noise), identify
// (with `identify_options`), the believed mission re-planned with the written URDF, and that
// plan simulated on the true robot (the returned run, simulate --json). identify writes into
// out/id.
test::CliRun runTwinLoop(const std::string& out, const std::string& duration, const std::string& record_options,
                         const std::string& identify_options) {
  const std::string believed = twinMission("believed");
  const test::CliRun design = test::runCli("identify " + believed + " --design --duration " + duration + " -o " + out +
                                           "/design");
  EXPECT_EQ(design.exit_code, 0) << design.output();
  // The excitation turns the base: simulate exits 1 (outside the limits) and writes the record.
  const test::CliRun record = test::runCli("simulate " + twinMission("true") + " " + out + "/design/trajectory.csv --record " +
                                           out + "/record.csv " + record_options);
  EXPECT_TRUE(std::filesystem::exists(out + "/record.csv")) << record.output();
  const test::CliRun id =
      test::runCli("identify " + believed + " " + out + "/record.csv " + identify_options + " -o " + out + "/id");
  EXPECT_EQ(id.exit_code, 0) << id.output();
  std::string mission = readText(believed);
  mission.replace(mission.find("../../robots/servicer7-payload/servicer7-payload.urdf"),
                  std::string("../../robots/servicer7-payload/servicer7-payload.urdf").size(), "servicer7-payload.urdf");
  std::ofstream(out + "/id/replan.json") << mission;
  EXPECT_EQ(test::runCli("plan " + out + "/id/replan.json -q -o " + out + "/replan").exit_code, 0);
  return test::runCli("simulate " + twinMission("true") + " " + out + "/replan/trajectory.csv --json");
}

double attitudeError(const test::CliRun& simulate_json) {
  return nlohmann::json::parse(simulate_json.out)["attitude_error_rad_max"].get<double>();
}

TEST(IdentifyCli, TheDigitalTwinLoopRecoversThePayloadAndTheReplanIsReactionless) {
  // missions/digital-twin (docs/identify.md), noise-free: the believed 15 kg payload plan turns
  // the true robot's base (the attitude error simulate reports exceeds the tolerance); design ->
  // simulate --record on the true robot -> identify gives the true payload (30 kg, URDF of the
  // true robot) to 1e-6, and the re-plan with the written URDF keeps the true robot's attitude
  // within 1e-6 rad (simulate exit 0).
  test::TempDir dir("identify_loop");
  const std::string out = dir.path().string();
  ASSERT_EQ(test::runCli("plan " + twinMission("believed") + " -q -o " + out + "/plan").exit_code, 0);
  const test::CliRun wrong = test::runCli("simulate " + twinMission("true") + " " + out + "/plan/trajectory.csv --json");
  EXPECT_EQ(wrong.exit_code, 1) << wrong.output();
  EXPECT_GT(attitudeError(wrong), 1e-3);

  const test::CliRun replanned = runTwinLoop(out, "10", "", "");
  const nlohmann::json report = nlohmann::json::parse(readText(out + "/id/identification.json"));
  EXPECT_EQ(report["identifiable"], 10);
  const RobotModel identified = loadUrdfFile(out + "/id/servicer7-payload.urdf");
  const RobotModel real = loadUrdfFile(std::string(RNSPLAN_SOURCE_DIR) +
                                       "/robots/servicer7-payload/servicer7-payload-true.urdf");
  const InertialParameters phi = inertialParameters(identified.frames()[*identified.findFrame("payload")].inertia);
  const InertialParameters phi_true = inertialParameters(real.frames()[*real.findFrame("payload")].inertia);
  EXPECT_LE((phi - phi_true).norm(), 1e-6 * phi_true.norm()) << phi.transpose() << "\n" << phi_true.transpose();
  EXPECT_EQ(replanned.exit_code, 0) << replanned.output();
  EXPECT_LT(attitudeError(replanned), 1e-6);
}

TEST(IdentifyCli, TheLoopUnderDefaultSensorNoiseMeetsTheAttitudeTolerance) {
  // Issue 14's loop with the sensors of docs/identify.md ("Sensor noise"): the 60 s design
  // recorded with --sensor-noise default (noise seed 1), identified with the periodic fit, the
  // re-plan keeps the true robot's attitude within its 1e-6 rad tolerance (measured 4.3e-7 rad,
  // seeds 1-5 all within 5e-7 in docs/identify.md), and the payload's mass lies within 4 of its
  // reported sd of the true 30 kg.
  test::TempDir dir("identify_sensor_loop");
  const test::CliRun replanned =
      runTwinLoop(dir.path().string(), "60", "--sensor-noise default --noise-seed 1", "--period 60");
  const nlohmann::json report = nlohmann::json::parse(readText(dir.path() / "id" / "identification.json"));
  const nlohmann::json& link = report["links"][0];
  EXPECT_LE(std::abs(link["mass_kg"].get<double>() - 30.0), 4.0 * link["sd"]["mass_kg"].get<double>()) << link.dump();
  EXPECT_EQ(replanned.exit_code, 0) << replanned.output();
  EXPECT_LT(attitudeError(replanned), 1e-6);
}

TEST(IdentifyCli, SensorNoiseGoesOnItsChannelsAndBadValuesAreRefused) {
  // simulate --record --sensor-noise on a 5 s design of the twin, against the same record
  // without noise: each key's sd on its own channel (a distinct sd per key; 5 sigma bounds, see
  // expectSensorNoise), "default" is SensorNoise's defaults, the seed repeats the record and
  // another seed changes it. Bad values are refused with exit 2 and a message naming the option,
  // before anything is written; --noise-seed without a noise option too.
  test::TempDir dir("identify_sensor_noise");
  const std::string out = dir.path().string();
  ASSERT_EQ(test::runCli("identify " + twinMission("believed") + " --design --duration 5 -o " + out + "/d").exit_code, 0);
  const std::string simulate = "simulate " + twinMission("true") + " " + out + "/d/trajectory.csv --record " + out + "/";
  const Mission mission = parseMissionFile(twinMission("true"));
  const std::vector<std::string> joints = loadMissionScene(mission).model->jointNames();
  const auto recorded = [&](const std::string& name, const std::string& options) {
    const test::CliRun run = test::runCli(simulate + name + " " + options);
    EXPECT_EQ(run.exit_code, 1) << run.output();  // the excitation turns the base
    return readTrajectoryCsv(out + "/" + name, joints).trajectory;
  };
  const Trajectory clean = recorded("clean.csv", "");
  const std::string keys = "--sensor-noise q=1e-3,dq=2e-3,position=3e-3,attitude=4e-3,velocity=5e-3,rate=6e-3";
  const Trajectory a = recorded("a.csv", keys + " --noise-seed 4");
  expectSensorNoise(noiseSpread(clean, a), SensorNoise{1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3});
  expectSensorNoise(noiseSpread(clean, recorded("default.csv", "--sensor-noise default")), SensorNoise{});
  recorded("b.csv", keys + " --noise-seed 4");
  recorded("c.csv", keys + " --noise-seed 5");
  EXPECT_EQ(test::readFile(out + "/a.csv"), test::readFile(out + "/b.csv"));
  EXPECT_NE(test::readFile(out + "/a.csv"), test::readFile(out + "/c.csv"));

  for (const std::string bad : {"--sensor-noise qq=1e-6", "--sensor-noise q=1e-6,q=2e-6", "--sensor-noise rate=-1e-6",
                                "--sensor-noise attitude=nan", "--sensor-noise position=2", "--sensor-noise dq=1e-4x",
                                "--sensor-noise q=1e-6 --noise 0.01", "--noise-seed 3"}) {
    const test::CliRun run = test::runCli(simulate + "bad.csv " + bad);
    EXPECT_EQ(run.exit_code, 2) << bad << ": " << run.output();
    EXPECT_NE(run.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(out + "/bad.csv")) << bad;
  }
}

TEST(IdentifyCli, PeriodicRecordIsFittedAndReportedSo) {
  // identify --period on a noisy record of a 5 s design: the report names the fit and the twist
  // noise it estimated (the record's twist noise is 1e-3 of the twist's RMS: the estimate within
  // a factor 2 of it), and the payload mass lies within 4 of its sd of the true 30 kg. --period
  // with --design is refused.
  test::TempDir dir("identify_periodic");
  const std::string out = dir.path().string();
  const std::string believed = twinMission("believed");
  ASSERT_EQ(test::runCli("identify " + believed + " --design --duration 5 -o " + out + "/d").exit_code, 0);
  test::runCli("simulate " + twinMission("true") + " " + out + "/d/trajectory.csv --record " + out +
               "/r.csv --noise 0.001 --noise-seed 3");
  const test::CliRun id = test::runCli("identify " + believed + " " + out + "/r.csv --period 5 -o " + out + "/id");
  ASSERT_EQ(id.exit_code, 0) << id.output();
  const nlohmann::json report = nlohmann::json::parse(readText(out + "/id/identification.json"));
  ASSERT_TRUE(report.contains("periodic_fit"));
  EXPECT_EQ(report["periodic_fit"]["period_s"], 5.0);
  EXPECT_EQ(report["periodic_fit"]["harmonics"], 3);
  const Mission mission = parseMissionFile(twinMission("true"));
  const MissionScene scene = loadMissionScene(mission);
  const TrajectoryFile clean = readTrajectoryCsv(out + "/d/trajectory.csv", scene.model->jointNames());
  const SimulationReport sim = simulateTrajectory(mission, *scene.model, *scene.world, clean, "design");
  double w_ms = 0.0;
  for (const TrajectorySample& s : sim.record.samples) w_ms += s.w_B.squaredNorm() / sim.record.samples.size();
  const double w_sd = 1e-3 * std::sqrt(w_ms / 3.0);  // addMeasurementNoise's per-component sd
  for (int i = 3; i < 6; ++i) {
    const double estimated = report["periodic_fit"]["twist_noise_sd"][i].get<double>();
    EXPECT_GT(estimated, 0.5 * w_sd);
    EXPECT_LT(estimated, 2.0 * w_sd);
  }
  const nlohmann::json& link = report["links"][0];
  EXPECT_LE(std::abs(link["mass_kg"].get<double>() - 30.0), 4.0 * link["sd"]["mass_kg"].get<double>());
  const test::CliRun both = test::runCli("identify " + believed + " --design --period 5 -o " + out + "/x");
  EXPECT_EQ(both.exit_code, 2) << both.output();
}

TEST(IdentifyCli, SimulatedRecordTwistIsTheDerivativeOfItsPose) {
  // simulate's record carries the integrator's base twist and pose at the samples; the pose,
  // differentiated (motionSamples without the twist), must give the same twist to O(dt^2):
  // 1e-4 of the twist's peak at dt = 0.01 s on a 5 s excitation of the true twin.
  test::TempDir dir("identify_record");
  const std::string out = dir.path().string();
  ASSERT_EQ(test::runCli("identify " + twinMission("believed") + " --design --duration 5 -o " + out).exit_code, 0);
  const Mission mission = parseMissionFile(twinMission("true"));
  const MissionScene scene = loadMissionScene(mission);
  const TrajectoryFile file = readTrajectoryCsv(out + "/trajectory.csv", scene.model->jointNames());
  const SimulationReport r = simulateTrajectory(mission, *scene.model, *scene.world, file, "design");
  ASSERT_EQ(r.record.samples.size(), file.trajectory.samples.size());
  TrajectoryFile with{r.record, true, true}, without{r.record, true, false};
  const std::vector<MotionSample> a = motionSamples(with), b = motionSamples(without);
  ASSERT_EQ(a.size(), b.size() + 2);
  double peak = 0.0, err = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    EXPECT_EQ(r.record.samples[k + 1].t, file.trajectory.samples[k + 1].t);
    peak = std::max(peak, a[k + 1].nu0.norm());
    err = std::max(err, (a[k + 1].nu0 - b[k].nu0).norm());
  }
  EXPECT_GT(peak, 1e-4) << "the excitation turns and moves the base";
  EXPECT_LT(err, 1e-4 * peak);
}

TEST(IdentifyCli, BadInputNamesTheFileThePlaceAndTheFix) {
  test::TempDir dir("identify_bad");
  const std::string believed = twinMission("believed");
  const test::CliRun no_record = test::runCli("identify " + believed);
  EXPECT_EQ(no_record.exit_code, 2);
  EXPECT_NE(no_record.err.find("--design"), std::string::npos) << no_record.err;
  const test::CliRun bad_link = test::runCli("identify " + believed + " --design --unknown payload,nolink -o " +
                                             dir.path().string() + "/d");
  EXPECT_EQ(bad_link.exit_code, 2);
  EXPECT_NE(bad_link.err.find("--unknown: no link \"nolink\""), std::string::npos) << bad_link.err;
  // A record without the base motion: identification from momentum needs it.
  const std::string csv = dir.file("r.csv", "t,q.arm_j1,q.arm_j2,q.arm_j3,q.arm_j4,q.arm_j5,q.arm_j6,q.arm_j7,q.rw1,"
                                            "q.rw2,q.rw3,dq.arm_j1,dq.arm_j2,dq.arm_j3,dq.arm_j4,dq.arm_j5,dq.arm_j6,"
                                            "dq.arm_j7,dq.rw1,dq.rw2,dq.rw3\n0,0,0.2,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n"
                                            "1,0,0.2,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  const test::CliRun no_base = test::runCli("identify " + believed + " " + csv + " -o " + dir.path().string() + "/i");
  EXPECT_EQ(no_base.exit_code, 2);
  EXPECT_NE(no_base.err.find(csv + ": line 1: a record needs the base motion"), std::string::npos) << no_base.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "i" / "identification.json"));
  // The mission's identify block is checked against the robot.
  std::string mission = readText(believed);
  mission.replace(mission.find("[\"payload\"]"), 11, "[\"paylaod\"]");
  mission.replace(mission.find("../../robots"), 12, std::string(RNSPLAN_SOURCE_DIR) + "/robots");
  const std::string bad_mission = dir.file("m.json", mission);
  const test::CliRun check = test::runCli("check " + bad_mission);
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_NE(check.err.find("/identify/unknown_links/0: no link \"paylaod\""), std::string::npos) << check.err;
}

TEST(IdentifyCli, APlansOwnRecordGivesBackTheModelThatMadeIt) {
  // The plan of the believed robot predicts its base pose by its own integration (an RNS
  // motion: the base does not turn, but it translates with the arm, CoM fixed). Identified from
  // that pose, differentiated (no twist columns), the payload is the believed one, 15 kg, to the
  // O(dt^2) differentiation error (1e-3 relative).
  test::TempDir dir("identify_rns");
  const std::string out = dir.path().string();
  const std::string believed = twinMission("believed");
  ASSERT_EQ(test::runCli("plan " + believed + " -q -o " + out + "/plan").exit_code, 0);
  const test::CliRun id = test::runCli("identify " + believed + " " + out + "/plan/trajectory.csv -o " + out + "/id");
  EXPECT_EQ(id.exit_code, 0) << id.output();
  const nlohmann::json report = nlohmann::json::parse(readText(out + "/id/identification.json"));
  EXPECT_EQ(report["base_twist"], "differentiated from the base pose");
  EXPECT_NEAR(report["links"][0]["mass_kg"].get<double>(), 15.0, 15e-3);
}

TEST(IdentifyCli, ARecordAtRestIsRefusedAsNotExciting) {
  // Nothing moves: no row of the regressor carries information. Exit 1, a report that says so,
  // no URDF.
  test::TempDir dir("identify_rest");
  std::string header = "t", row;
  for (const char* prefix : {"q.", "dq."})
    for (const char* j : {"arm_j1", "arm_j2", "arm_j3", "arm_j4", "arm_j5", "arm_j6", "arm_j7", "rw1", "rw2", "rw3"})
      header += std::string(",") + prefix + j;
  header += ",base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz\n";
  for (int k = 0; k < 20; ++k) row += ",0";
  std::string text = header;
  for (int t = 0; t < 4; ++t) text += std::to_string(t) + row + ",0,0,0,1,0,0,0\n";
  const std::string csv = dir.file("rest.csv", text);
  const std::string out = dir.path().string() + "/id";
  const test::CliRun id = test::runCli("identify " + twinMission("believed") + " " + csv + " -o " + out);
  EXPECT_EQ(id.exit_code, 1) << id.output();
  const nlohmann::json report = nlohmann::json::parse(readText(out + "/identification.json"));
  EXPECT_FALSE(report["identified"].get<bool>());
  EXPECT_EQ(report["data_rank"], 0);
  EXPECT_FALSE(std::filesystem::exists(out + "/servicer7-payload.urdf"));
}

}  // namespace
}  // namespace rnsplan
