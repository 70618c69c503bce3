// Free-floating dynamics checked two independent ways (PHYSICS.md sec. 5), on random URDF trees
// (fixed seeds) and on the four shipped robots: CRBA against RNEA, momentum and kinetic energy
// against finite-difference link velocities, Jw against a simulated base rotation, the RNS,
// conservation laws of the simulation, CoM-fixed base placement, the GJM against a
// finite-difference zero-momentum motion, forward dynamics against RNEA both ways, frame
// invariance, fixed-joint merging, a planar two-body case against its closed form; the RNS brackets: dHbar/dq and the brackets of the
// projector fields against finite differences, the across part against the pointwise identity
// Hbar [X, Y] = DHbar[Y] X - DHbar[X] Y, a joint loop's displacement against eps^2 [X, Y], and
// the bracket rank of planar and integrable (symmetric-rotor) cases.
//
// Independence: "finite-difference" velocities come from forwardKinematics poses only (body
// positions and orientations at perturbed q and base pose), never from the motion subspaces S,
// the composite inertias or any other spatial-algebra result.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/gjm.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rnea.hpp"
#include "dynamics/rns.hpp"
#include "dynamics/rns_brackets.hpp"
#include "model/urdf_loader.hpp"
#include "random_robot.hpp"

namespace rnsplan {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// ---- helpers -----------------------------------------------------------------------------------

Matrix3d expSO3(const Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0.0) return Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// Rotation vector of R (accurate for small angles: Eigen goes through the quaternion, atan2).
Vector3d logSO3(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Five-point central difference of f at 0: (8 (f(h) - f(-h)) - (f(2h) - f(-2h))) / 12h, error
// h^4 / 30 |f^(5)| (truncation) plus ~1.5 eps |f| / h (rounding). The step used below,
// h = 5e-4, makes both ~1e-12 relative for positions of a few metres and rates of a few rad/s.
constexpr double kStencilStep = 5e-4;

template <typename F>
auto fivePointDerivative(const F& f, double h) {
  return ((8.0 * (f(h) - f(-h)) - (f(2.0 * h) - f(-2.0 * h))) / (12.0 * h)).eval();
}

Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

VectorXd randomNormal(int size, std::mt19937& rng, double sigma = 1.0) {
  std::normal_distribution<double> n(0.0, sigma);
  VectorXd v(size);
  for (int i = 0; i < size; ++i) v(i) = n(rng);
  return v;
}

Vector3d randomVector3(std::mt19937& rng, double sigma = 1.0) { return randomNormal(3, rng, sigma); }

// Uniform within the limits; continuous joints in [-pi, pi].
VectorXd randomConfiguration(const RobotModel& m, std::mt19937& rng) {
  VectorXd q(m.numJoints());
  for (int j = 0; j < m.numJoints(); ++j) {
    const Body& b = m.jointBody(j);
    const double lo = std::isfinite(b.lower) ? b.lower : -EIGEN_PI;
    const double hi = std::isfinite(b.upper) ? b.upper : EIGEN_PI;
    q(j) = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// Joint torques that give joint accelerations `a` from rest (free-floating reduced inertia
// Hm - Hbm^T Hb^-1 Hbm), so every robot moves at a comparable, moderate pace in the simulations.
VectorXd torquesForAcceleration(const RobotModel& m, Workspace& ws, const VectorXd& q, const VectorXd& a) {
  const MatrixXd H = crba(m, ws, q);
  const int n = m.numJoints();
  const MatrixXd Hbm = H.topRightCorner(6, n);
  const MatrixXd reduced = H.bottomRightCorner(n, n) - Hbm.transpose() * H.topLeftCorner(6, 6).ldlt().solve(Hbm);
  return reduced * a;
}

// Inertial-frame pose of every body: CoM position and orientation, from forwardKinematics only.
struct BodyPose {
  Vector3d com;
  Matrix3d R;
};

std::vector<BodyPose> bodyPoses(const RobotModel& m, Workspace& ws, const Matrix3d& R_IB, const Vector3d& p_IB,
                                const VectorXd& q) {
  forwardKinematics(m, ws, q);
  std::vector<BodyPose> out(m.numBodies());
  for (int i = 0; i < m.numBodies(); ++i) {
    out[i].R = R_IB * ws.R_0B[i];
    out[i].com = p_IB + R_IB * (ws.p_0B[i] + ws.R_0B[i] * m.body(i).inertia.com);
  }
  return out;
}

Vector3d inertialCom(const RobotModel& m, Workspace& ws, const Matrix3d& R_IB, const Vector3d& p_IB, const VectorXd& q) {
  Vector3d sum = Vector3d::Zero();
  const std::vector<BodyPose> poses = bodyPoses(m, ws, R_IB, p_IB, q);
  for (int i = 0; i < m.numBodies(); ++i) sum += m.body(i).inertia.mass * poses[i].com;
  return sum / m.totalMass();
}

Vector6d twist(const Vector3d& top, const Vector3d& bottom) {
  Vector6d v;
  v << top, bottom;
  return v;
}

VectorXd stacked(const Vector6d& nu0, const VectorXd& dq) {
  VectorXd x(6 + dq.size());
  x << nu0, dq;
  return x;
}

double kineticEnergy(const RobotModel& m, Workspace& ws, const FreeFloatingState& x) {
  const VectorXd v = stacked(x.nu0, x.dq);
  return 0.5 * v.dot(crba(m, ws, x.q) * v);
}

Vector6d inertialMomentum(const RobotModel& m, Workspace& ws, const FreeFloatingState& x) {
  crba(m, ws, x.q);
  return momentumInInertialFrame(x.basePose(), totalMomentum(ws, x.nu0, x.dq));
}

// Frame used by the GJM checks: "arm_ee" if there, else the first "*_ee", else the last frame.
int endEffectorFrame(const RobotModel& m) {
  if (const auto f = m.findFrame("arm_ee")) return *f;
  for (std::size_t f = 0; f < m.frames().size(); ++f) {
    const std::string& name = m.frames()[f].name;
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "_ee") == 0) return static_cast<int>(f);
  }
  return static_cast<int>(m.frames().size()) - 1;
}

std::string format17(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

// ---- the robots under test ---------------------------------------------------------------------

// "randomK": a random tree with 3K + 1 moving joints (seed K); otherwise a shipped robot.
bool isRandom(const std::string& name) { return name.rfind("random", 0) == 0; }

test::RandomRobot randomCase(const std::string& name) {
  const int k = std::stoi(name.substr(6));
  test::RandomRobotSpec spec;
  spec.moving_joints = 3 * k + 1;
  return test::randomRobot(static_cast<std::uint32_t>(k), spec);
}

class DynamicsOnRobot : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string& name = GetParam();
    if (isRandom(name)) {
      urdf_ = randomCase(name).urdf;
      model_.emplace(loadUrdfString(urdf_, name + ".urdf"));
    } else {
      model_.emplace(test::loadShippedRobot(name));
      std::ifstream in(test::shippedRobotPath(name));
      std::stringstream text;
      text << in.rdbuf();
      urdf_ = text.str();
    }
    ASSERT_TRUE(model_->warnings().empty()) << joinNames(model_->warnings());
  }

  const RobotModel& model() const { return *model_; }
  int n() const { return model_->numJoints(); }
  // Rank of Hbar: 1 for the planar arm (only z angular momentum), 3 for every 3-D robot here
  // (random axes, and the shipped robots' own headers state rank 3).
  int expectedRank() const { return GetParam() == "planar3" ? 1 : std::min(3, n()); }

  std::optional<RobotModel> model_;
  std::string urdf_;
  std::mt19937 rng_{20240611};
};

// ---- H --------------------------------------------------------------------------------------

TEST_P(DynamicsOnRobot, MassMatrixIsSymmetricPositiveDefinite) {
  Workspace ws(model());
  for (int trial = 0; trial < 5; ++trial) {
    const MatrixXd H = crba(model(), ws, randomConfiguration(model(), rng_));
    ASSERT_EQ(H.rows(), 6 + n());
    // Blocks are mirrored explicitly; only the rotated body inertias R I R^T can differ from
    // their transposes, by rounding: a few eps of |H|.
    EXPECT_LE((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-14 * H.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(H);
    // Every body has mass and positive-definite inertia, so H is far from singular: the
    // smallest eigenvalue of these models is >= 1e-6 of the largest (a rounding-level eigenvalue
    // would be ~1e-16 of it).
    EXPECT_GT(eig.eigenvalues()(0), 1e-9 * eig.eigenvalues()(n() + 5)) << eig.eigenvalues().transpose();
    EXPECT_EQ(H.llt().info(), Eigen::Success);
    // The base block is the composite inertia of the whole robot: its mass block is M I.
    EXPECT_NEAR(H(0, 0), model().totalMass(), 1e-12 * model().totalMass());
  }
}

TEST_P(DynamicsOnRobot, CrbaEqualsRneaColumns) {
  Workspace ws(model());
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    const MatrixXd H = crba(model(), ws, q);
    const VectorXd zero_dq = VectorXd::Zero(n());
    // At zero velocity there is no bias force at all: every product in the RNEA has a zero factor.
    const VectorXd bias = rnea(model(), ws, q, Vector6d::Zero(), zero_dq, Vector6d::Zero(), zero_dq);
    EXPECT_EQ(bias.norm(), 0.0);
    for (int k = 0; k < 6 + n(); ++k) {
      Vector6d dnu0 = Vector6d::Zero();
      VectorXd ddq = VectorXd::Zero(n());
      if (k < 6) dnu0(k) = 1.0; else ddq(k - 6) = 1.0;
      const VectorXd column = rnea(model(), ws, q, Vector6d::Zero(), zero_dq, dnu0, ddq) - bias;
      // Both are O(n) sums of products bounded by max|H|: rounding ~ n eps max|H| ~ 1e-14 max|H|.
      EXPECT_LE((column - H.col(k)).cwiseAbs().maxCoeff(), 1e-12 * H.cwiseAbs().maxCoeff()) << "column " << k;
    }
  }
}

// Forward dynamics against RNEA, both ways, for the free-floating system with its base, at random
// states whose base twist is not zero (every velocity term of both algorithms takes part):
//  - RNEA -> FD: random joint accelerations ddq; the base acceleration dnu0 under no external force
//    from RNEA alone (its base rows are affine in dnu0 with slope Hb, read off six unit columns),
//    tau = joint rows of RNEA(q, nu0, dq, dnu0, ddq); FD(q, nu0, dq, tau) must give [dnu0; ddq].
//    Its rounding is ~ eps cond(H) |a| (LDLT is backward stable; the RNEA inputs are exact to
//    rounding): cond(H) is asserted below 1e6 (servicer7 and dual7 reach ~2e5 at random
//    configurations, the random trees less), so 1e-9 relative is >= 5x above it, while any
//    modelling difference between the two shows at O(1).
//  - FD -> RNEA: RNEA at FD's accelerations returns [0; tau], a residual that does not depend on
//    the conditioning: sums of products bounded by max|H| |a| + |f|, so 1e-12 of that.
TEST_P(DynamicsOnRobot, ForwardDynamicsInvertsRnea) {
  Workspace ws(model());
  for (int trial = 0; trial < 4; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    const Vector6d nu0 = twist(randomVector3(rng_, 0.2), randomVector3(rng_, 0.2));
    const VectorXd dq = randomNormal(n(), rng_, 0.5), ddq = randomNormal(n(), rng_, 1.0);
    const Vector6d base_force_at_rest = rnea(model(), ws, q, nu0, dq, Vector6d::Zero(), ddq).head<6>();
    Matrix6d Hb;
    for (int k = 0; k < 6; ++k)
      Hb.col(k) = rnea(model(), ws, q, nu0, dq, Vector6d::Unit(k), ddq).head<6>() - base_force_at_rest;
    const Vector6d dnu0 = -Hb.ldlt().solve(base_force_at_rest);
    const VectorXd f = rnea(model(), ws, q, nu0, dq, dnu0, ddq);
    const VectorXd tau = f.tail(n());
    FreeFloatingState x;
    x.q = q, x.nu0 = nu0, x.dq = dq;
    const VectorXd a = forwardDynamics(model(), ws, x, tau);
    const VectorXd expected = stacked(dnu0, ddq);
    const MatrixXd H = crba(model(), ws, q);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(H, Eigen::EigenvaluesOnly);
    ASSERT_LT(eig.eigenvalues()(n() + 5), 1e6 * eig.eigenvalues()(0)) << "cond(H) beyond the tolerance's reasoning";
    EXPECT_LE((a - expected).norm(), 1e-9 * expected.norm()) << "cond(H) " << eig.eigenvalues()(n() + 5) / eig.eigenvalues()(0) << "\nFD " << a.transpose() << "\nRNEA " << expected.transpose();
    VectorXd generalized_force(6 + n());
    generalized_force << Vector6d::Zero(), tau;
    const VectorXd residual = rnea(model(), ws, q, nu0, dq, a.head<6>(), a.tail(n())) - generalized_force;
    EXPECT_LE(residual.norm(), 1e-12 * (H.cwiseAbs().maxCoeff() * a.norm() + f.norm())) << residual.transpose();
  }
}

// The velocity-dependent RNEA terms, checked against the rate of change of H (central
// differences of crba along dq; H depends on q only in base coordinates):
//  - power: no bias force does work beyond what the changing inertia demands,
//    x^T C = 0.5 x^T dH/dt x (so that dE/dt = dq^T tau);
//  - momentum: with no external force the inertial momentum is constant; in base coordinates
//    d/dt mu + nu0 x* mu = 0 with mu = Hb nu0 + Hbm dq, which gives the base rows
//    C_b = dHb/dt nu0 + dHbm/dt dq + nu0 x* mu.
TEST_P(DynamicsOnRobot, RneaBiasMatchesInertiaRateAndMomentumRate) {
  Workspace ws(model());
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    const VectorXd dq = randomNormal(n(), rng_);
    const Vector6d nu0 = randomNormal(6, rng_, 0.5);
    const VectorXd x = stacked(nu0, dq);
    const VectorXd C = rnea(model(), ws, q, nu0, dq, Vector6d::Zero(), VectorXd::Zero(n()));
    const MatrixXd dH =
        fivePointDerivative([&](double t) { return MatrixXd(crba(model(), ws, q + t * dq)); }, kStencilStep);
    const MatrixXd H = crba(model(), ws, q);
    // Five-point stencil: ~1e-12 relative (see kStencilStep), 1e-9 leaves room for the fast
    // random chains; the scale is the size of the terms, |H| |x|^2.
    const double scale = H.cwiseAbs().maxCoeff() * x.squaredNorm();
    EXPECT_NEAR(x.dot(C), 0.5 * x.dot(dH * x), 1e-9 * scale);
    const Vector6d mu = H.topRows(6) * x;
    const Vector6d Cb = dH.topRows(6) * x + crossForce(nu0, mu);
    EXPECT_LE((C.head<6>() - Cb).norm(), 1e-9 * scale) << C.head<6>().transpose() << "\n" << Cb.transpose();
  }
}

// ---- momentum and energy against finite-difference link velocities ---------------------------

TEST_P(DynamicsOnRobot, MomentumAndEnergyMatchFiniteDifferenceLinkVelocities) {
  Workspace ws(model());
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    const VectorXd dq = randomNormal(n(), rng_);
    const Vector3d v0 = randomVector3(rng_, 0.5), w0 = randomVector3(rng_, 0.5);
    const Matrix3d R_IB = randomRotation(rng_);
    const Vector3d p_IB = randomVector3(rng_);
    // The motion through (R_IB, p_IB, q) at t = 0 with base twist (v0, w0) in base coordinates.
    const auto poses = [&](double t) {
      return bodyPoses(model(), ws, R_IB * expSO3(t * w0), p_IB + t * (R_IB * v0), q + t * dq);
    };
    const std::vector<BodyPose> now = poses(0.0);
    Vector3d P = Vector3d::Zero(), L = Vector3d::Zero();
    double P_scale = 0.0, L_scale = 0.0, energy = 0.0, energy_scale = 0.0;
    for (int i = 0; i < model().numBodies(); ++i) {
      const MassProperties& mp = model().body(i).inertia;
      // CoM velocity, and angular velocity (inertial frame) as the rate of the rotation vector
      // of R_i(t) R_i(0)^T; five-point stencils, ~1e-12 relative (see kStencilStep).
      const Vector3d v = fivePointDerivative([&](double t) { return poses(t)[i].com; }, kStencilStep);
      const Vector3d w = fivePointDerivative(
          [&](double t) { return logSO3(poses(t)[i].R * now[i].R.transpose()); }, kStencilStep);
      const Matrix3d I = now[i].R * mp.inertia_com * now[i].R.transpose();
      P += mp.mass * v;
      L += now[i].com.cross(mp.mass * v) + I * w;  // about the inertial origin
      energy += 0.5 * mp.mass * v.squaredNorm() + 0.5 * w.dot(I * w);
      P_scale += mp.mass * v.norm();
      L_scale += now[i].com.norm() * mp.mass * v.norm() + (I * w).norm();
      energy_scale = energy;  // a sum of non-negative terms: no cancellation
    }
    const MatrixXd H = crba(model(), ws, q);
    const Vector6d nu0 = twist(v0, w0);
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = R_IB;
    X_IB.translation() = p_IB;
    const Vector6d mu = momentumInInertialFrame(X_IB, totalMomentum(ws, nu0, dq));
    // Finite-difference error ~1e-12 relative (see kStencilStep); 1e-9 leaves a margin for
    // the fastest links of the long random chains. The scales are sums of the magnitudes of all
    // contributions, so cancellation cannot hide an error.
    EXPECT_LE((mu.head<3>() - P).norm(), 1e-9 * P_scale) << mu.head<3>().transpose() << " vs " << P.transpose();
    EXPECT_LE((mu.tail<3>() - L).norm(), 1e-9 * L_scale) << mu.tail<3>().transpose() << " vs " << L.transpose();
    const VectorXd x = stacked(nu0, dq);
    EXPECT_NEAR(0.5 * x.dot(H * x), energy, 1e-9 * energy_scale);
  }
}

// ---- Jw against a simulated free-floating motion ------------------------------------------------

TEST_P(DynamicsOnRobot, JwMatchesFiniteDifferenceBaseRotationOfSimulation) {
  Workspace ws(model());
  FreeFloatingState x;
  x.q = randomConfiguration(model(), rng_);
  x.dq = VectorXd::Zero(n());
  x.q_IB = Eigen::Quaterniond(randomRotation(rng_));
  const VectorXd a = randomNormal(n(), rng_, 0.5);
  const VectorXd tau = torquesForAcceleration(model(), ws, x.q, a);
  const double dt = 1e-3;
  const int steps = 400;
  const auto w0 = [&](const FreeFloatingState& s) -> Vector3d {
    return baseTwistMap(model(), ws, s.q).bottomRows<3>() * s.dq;
  };
  double max_error = 0.0, max_w = 0.0;
  Vector3d w_prev = w0(x);
  for (int k = 0; k < steps; ++k) {
    const Matrix3d R_prev = x.q_IB.toRotationMatrix();
    stepFreeFloating(model(), ws, x, tau, dt);
    const Vector3d w_next = w0(x);
    // Rotation increment per step, base frame: log(R_k^T R_k+1) / dt is the mean base angular
    // velocity over the step up to O(dt^2); so is the trapezoid of Jw dq at both ends.
    const Vector3d fd = logSO3(R_prev.transpose() * x.q_IB.toRotationMatrix()) / dt;
    max_error = std::max(max_error, (fd - 0.5 * (w_prev + w_next)).norm());
    max_w = std::max(max_w, w_next.norm());
    w_prev = w_next;
  }
  // The motion must actually rotate the base, or the check says nothing.
  EXPECT_GT(max_w, 1e-5);
  // O(dt^2) = 1e-6 times the (unit-order) second time derivatives of the motion, relative to
  // the peak rate; RK4's own error (dt^4) and rounding (eps / dt ~ 1e-13) are far smaller.
  EXPECT_LE(max_error, 1e-5 * max_w) << "max |w0| " << max_w;
}

// ---- Reaction Null-Space ----------------------------------------------------------------------

TEST_P(DynamicsOnRobot, RnsMotionLeavesTheAttitudeAlone) {
  Workspace ws(model());
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    const MatrixXd P = rnsProjector(model(), ws, q);
    const Matrix3Xd Hbar = ws.Hbar;
    EXPECT_EQ(ws.coupling_rank, expectedRank());
    ASSERT_EQ(P.rows(), n());
    // P is the orthogonal projector: symmetric and idempotent up to rounding. Entries are <= 1
    // and each entry of P P sums n products: rounding <= n eps ~ 4e-15 for n <= 20.
    EXPECT_LE((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LE((P * P - P).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_NEAR(P.trace(), n() - expectedRank(), 1e-12);
    // The singular values against a full SVD of Hbar (a second algorithm).
    const Eigen::VectorXd sv = Eigen::JacobiSVD<MatrixXd>(MatrixXd(Hbar)).singularValues();
    EXPECT_LE((ws.coupling_singular_values.head(sv.size()) - sv).norm(), 1e-12 * sv(0));

    // Any dq in the RNS leaves w0 at rounding level: |w0| < 1e-12 |dq| (PHYSICS.md sec. 5).
    // Reachable: Hbar P z is ~eps |Hbar| |z| for a backward-stable SVD, and Hw^-1 |Hbar| is
    // O(1) (the system's inertia is larger than the arm's share of it).
    const MatrixXd Jbm = baseTwistMap(model(), ws, q);
    for (int k = 0; k < 5; ++k) {
      const VectorXd dq = P * randomNormal(n(), rng_);
      if (n() == expectedRank()) continue;  // empty RNS: dq = 0
      EXPECT_LT(baseAngularVelocity(ws, dq).norm(), 1e-12 * dq.norm());
      EXPECT_LT((Jbm.bottomRows(3) * dq).norm(), 1e-12 * dq.norm());
    }
    // Jw (angular rows of Jbm) and -Hw^-1 Hbar are the same map: both solve zero momentum.
    const VectorXd z = randomNormal(n(), rng_);
    const Vector3d w_hbar = baseAngularVelocity(ws, z);
    EXPECT_LE((Jbm.bottomRows(3) * z - w_hbar).norm(), 1e-12 * (w_hbar.norm() + 1e-300) + 1e-15 * z.norm());

    // Basis: orthonormal, spans ker Hbar, dimension n - rank, and N N^T = P.
    const MatrixXd N = rnsBasis(model(), ws, q);
    ASSERT_EQ(N.cols(), n() - expectedRank());
    EXPECT_LE((N.transpose() * N - MatrixXd::Identity(N.cols(), N.cols())).cwiseAbs().maxCoeff(), 1e-13);
    // Backward-stable SVD: |Hbar N| <= c n eps |Hbar|, well below 1e-12 |Hbar| for n <= 20.
    EXPECT_LE((Hbar * N).norm(), 1e-12 * Hbar.norm());
    EXPECT_LE((N * N.transpose() - P).cwiseAbs().maxCoeff(), 1e-12);
    // A motion outside the RNS does disturb the attitude (the check above is not vacuous).
    const VectorXd out = z - P * z;
    EXPECT_GT(baseAngularVelocity(ws, out).norm(), 1e-6 * out.norm());
  }
}

// ---- conservation laws of the forward simulation ---------------------------------------------------

struct Record {
  double momentum_error = 0.0, momentum_scale = 0.0;
  double com_error = 0.0, base_travel = 0.0;
  double coast_energy_error = 0.0, coast_energy = 0.0;
};

// Push for push_steps with tau, then coast with zero torque; compare the inertial momentum with
// its initial value, the inertial CoM with its straight-line motion r_G(0) + t P / M, and the
// kinetic energy of the coasting phase with its value at the start of coasting.
Record simulate(const RobotModel& m, Workspace& ws, FreeFloatingState x, const VectorXd& tau, int push_steps,
                int coast_steps, double dt) {
  Record r;
  const Vector6d mu0 = inertialMomentum(m, ws, x);
  const Vector3d com0 = inertialCom(m, ws, x.basePose().linear(), x.p_IB, x.q);
  const Vector3d p0 = x.p_IB;
  const VectorXd zero = VectorXd::Zero(m.numJoints());
  for (int k = 1; k <= push_steps + coast_steps; ++k) {
    stepFreeFloating(m, ws, x, k <= push_steps ? tau : zero, dt);
    const Vector6d mu = inertialMomentum(m, ws, x);
    // Size of the momentum's separate contributions (arm and base), so that a zero total
    // momentum is still measured against something.
    r.momentum_scale = std::max(r.momentum_scale, (ws.Hb * x.nu0).norm() + (ws.Hbm * x.dq).norm());
    r.momentum_error = std::max(r.momentum_error, (mu - mu0).norm());
    const Vector3d com = inertialCom(m, ws, x.basePose().linear(), x.p_IB, x.q);
    r.com_error = std::max(r.com_error, (com - com0 - (k * dt) * mu0.head<3>() / m.totalMass()).norm());
    r.base_travel = std::max(r.base_travel, (x.p_IB - p0 - (k * dt) * mu0.head<3>() / m.totalMass()).norm());
    const double energy = kineticEnergy(m, ws, x);
    if (k == push_steps) r.coast_energy = energy;
    if (k > push_steps) r.coast_energy_error = std::max(r.coast_energy_error, std::abs(energy - r.coast_energy));
  }
  return r;
}

// Tolerances: RK4's global error is O(dt^4) = 1e-12 for dt = 1e-3 and unit-order time scales
// (torques chosen for ~0.5 rad/s^2); momentum, energy and CoM are not exact invariants of RK4
// (the state holds nu0 in base coordinates and a quaternion), so they drift at that level.
// 1e-9 relative leaves three orders of margin for the faster modes of the random trees while
// still catching any modelling error, which shows up at O(1).
TEST_P(DynamicsOnRobot, SimulationFromRestKeepsZeroMomentumFixedComAndEnergy) {
  Workspace ws(model());
  FreeFloatingState x;
  x.q = randomConfiguration(model(), rng_);
  x.dq = VectorXd::Zero(n());
  x.q_IB = Eigen::Quaterniond(randomRotation(rng_));
  x.p_IB = randomVector3(rng_);
  const VectorXd tau = torquesForAcceleration(model(), ws, x.q, randomNormal(n(), rng_, 0.5));
  const Record r = simulate(model(), ws, x, tau, 300, 300, 1e-3);
  ASSERT_GT(r.momentum_scale, 0.0);
  EXPECT_LE(r.momentum_error, 1e-9 * r.momentum_scale);
  // The base translates as the arm moves (PHYSICS.md sec. 1) while the CoM stays put.
  EXPECT_GT(r.base_travel, 1e-6);
  EXPECT_LE(r.com_error, 1e-9 * r.base_travel);
  ASSERT_GT(r.coast_energy, 0.0);
  EXPECT_LE(r.coast_energy_error, 1e-9 * r.coast_energy);
}

TEST_P(DynamicsOnRobot, SimulationWithMomentumConservesItAndMovesComStraight) {
  Workspace ws(model());
  FreeFloatingState x;
  x.q = randomConfiguration(model(), rng_);
  x.dq = randomNormal(n(), rng_, 0.3);
  x.nu0 = randomNormal(6, rng_, 0.1);
  x.q_IB = Eigen::Quaterniond(randomRotation(rng_));
  x.p_IB = randomVector3(rng_);
  const VectorXd tau = torquesForAcceleration(model(), ws, x.q, randomNormal(n(), rng_, 0.5));
  const Record r = simulate(model(), ws, x, tau, 300, 300, 1e-3);
  // Same RK4 argument as above.
  EXPECT_LE(r.momentum_error, 1e-9 * r.momentum_scale);
  EXPECT_LE(r.com_error, 1e-9 * (r.base_travel + 1e-3));
  EXPECT_LE(r.coast_energy_error, 1e-9 * r.coast_energy);
}

// ---- CoM-fixed base placement ---------------------------------------------------------------------

TEST_P(DynamicsOnRobot, BasePositionForComKeepsTheInertialComFixed) {
  Workspace ws(model());
  const Vector3d r_G = randomVector3(rng_, 2.0);
  const Matrix3d R1 = randomRotation(rng_);
  const VectorXd q1 = randomConfiguration(model(), rng_);
  forwardKinematics(model(), ws, q1);
  compositeInertias(model(), ws);
  const Vector3d p1 = basePositionForCom(ws, R1, r_G);
  // CoM summed body by body from the poses (not ws.com): rounding only, |r_G| + reach ~ 10 m.
  EXPECT_LE((inertialCom(model(), ws, R1, p1, q1) - r_G).norm(), 1e-13 * 10.0);
  for (int k = 0; k < 3; ++k) {  // move the arm (and let the base turn): the CoM stays put
    const VectorXd q2 = randomConfiguration(model(), rng_);
    const Matrix3d R2 = randomRotation(rng_);
    forwardKinematics(model(), ws, q2);
    compositeInertias(model(), ws);
    const Vector3d p2 = basePositionForCom(ws, R2, r_G);
    EXPECT_LE((inertialCom(model(), ws, R2, p2, q2) - r_G).norm(), 1e-13 * 10.0);
    EXPECT_GT((p2 - p1).norm(), 1e-6);  // the base does move
  }
}

// ---- Generalized Jacobian ---------------------------------------------------------------------------

TEST_P(DynamicsOnRobot, GeneralizedJacobianPredictsZeroMomentumMotion) {
  Workspace ws(model());
  for (int trial = 0; trial < 2; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    const VectorXd dq = randomNormal(n(), rng_);
    const Matrix3d R_IB = randomRotation(rng_);
    const Vector3d r_G = randomVector3(rng_);
    // Base rotation after time t of the zero-momentum motion q + s dq: integrate
    // dR/ds = R [w0(q + s dq)]x (midpoint rule with the exact exponential, 8 substeps). With a
    // fixed number of substeps the result is a smooth function of t whose first derivative at
    // 0 is exactly R_IB [w0(q)]x (any consistent method), so the stencil sees no
    // integration error at first order.
    const auto baseRotation = [&](double t) {
      Matrix3d R = R_IB;
      const int substeps = 8;
      for (int k = 0; k < substeps; ++k) {
        const double s = (k + 0.5) * t / substeps;
        const Vector3d w = baseTwistMap(model(), ws, q + s * dq).bottomRows<3>() * dq;
        R = R * expSO3((t / substeps) * w);
      }
      return R;
    };
    for (int frame = 0; frame < static_cast<int>(model().frames().size()); ++frame) {
      const auto framePose = [&](double t) {
        const Matrix3d R = baseRotation(t);
        const VectorXd qt = q + t * dq;
        forwardKinematics(model(), ws, qt);
        compositeInertias(model(), ws);
        Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
        X_IB.linear() = R;
        X_IB.translation() = basePositionForCom(ws, R, r_G);  // CoM fixed: no linear momentum
        return Eigen::Isometry3d(X_IB * framePoseInBase(model(), ws, frame));
      };
      const Eigen::Isometry3d now = framePose(0.0);
      const Vector3d v_fd =
          fivePointDerivative([&](double t) { return Vector3d(framePose(t).translation()); }, kStencilStep);
      const Vector3d w_fd = fivePointDerivative(
          [&](double t) { return logSO3(framePose(t).linear() * now.linear().transpose()); }, kStencilStep);
      const Matrix6Xd Jg = generalizedJacobian(model(), ws, q, frame);
      const Vector3d v = R_IB * (Jg.topRows<3>() * dq), w = R_IB * (Jg.bottomRows<3>() * dq);
      // Scale: the joint rates times a lever of a few metres, so near-zero frame velocities
      // (a frame on the base of a heavy spacecraft) are not judged relative to themselves.
      const double scale = dq.norm() * 5.0;
      // Stencil error ~1e-12 relative (see kStencilStep): 1e-9 leaves a wide margin.
      EXPECT_LE((v - v_fd).norm(), 1e-9 * scale) << model().frames()[frame].name;
      EXPECT_LE((w - w_fd).norm(), 1e-9 * scale) << model().frames()[frame].name;
    }
  }
}

// ---- frame invariance ----------------------------------------------------------------------------

// The same robot with an extra massless root frame R above the base link, X_RB = T: only the
// base-frame coordinates change. Joint-space inertia, RNS projector, coupling singular values and
// kinetic energy are invariant; Hbar, Hw, the CoM and Jg transform by T.
TEST_P(DynamicsOnRobot, QuantitiesAreInvariantUnderAChangeOfBaseFrame) {
  const std::string base = model().body(0).name;
  const Vector3d t(0.3, -0.2, 0.5);
  const Matrix3d R = (Eigen::AngleAxisd(1.1, Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.3, Vector3d::UnitY()) *
                      Eigen::AngleAxisd(0.4, Vector3d::UnitX())).toRotationMatrix();  // URDF rpy (0.4, -0.3, 1.1)
  std::string xml = urdf_;
  const std::size_t end = xml.rfind("</robot>");
  ASSERT_NE(end, std::string::npos);
  xml.insert(end, "<link name=\"rnsplan_extra_root\"/><joint name=\"rnsplan_extra_root_joint\" type=\"fixed\">"
                  "<parent link=\"rnsplan_extra_root\"/><child link=\"" + base + "\"/>"
                  "<origin xyz=\"0.3 -0.2 0.5\" rpy=\"0.4 -0.3 1.1\"/></joint>");
  const RobotModel other = loadUrdfString(xml, "rerooted.urdf");
  ASSERT_EQ(other.jointNames(), model().jointNames());
  Workspace a(model()), b(other);
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    const MatrixXd Ha = crba(model(), a, q), Hb = crba(other, b, q);
    const double s = Ha.cwiseAbs().maxCoeff();
    // Rounding of the re-expressed inertias: a few eps of |H| per operation.
    EXPECT_LE((Ha.bottomRightCorner(n(), n()) - Hb.bottomRightCorner(n(), n())).cwiseAbs().maxCoeff(), 1e-12 * s);
    EXPECT_NEAR(a.mass, b.mass, 1e-12 * a.mass);
    EXPECT_LE((b.com - (R * a.com + t)).norm(), 1e-12 * (a.com.norm() + 1.0));
    // Kinetic energy of the same motion: base twist of A (at A's origin O_A, A axes) seen at
    // R's origin O_R in R axes: w_R = R w_A, v_R = R (v_A + w_A x r) with r = O_R - O_A in A.
    const Vector3d v_a = randomVector3(rng_), w_a = randomVector3(rng_);
    const VectorXd dq = randomNormal(n(), rng_);
    const Vector3d r = -R.transpose() * t;
    const VectorXd xa = stacked(twist(v_a, w_a), dq), xb = stacked(twist(R * (v_a + w_a.cross(r)), R * w_a), dq);
    const double Ea = 0.5 * xa.dot(Ha * xa), Eb = 0.5 * xb.dot(Hb * xb);
    EXPECT_NEAR(Ea, Eb, 1e-11 * Ea);

    const MatrixXd Pa = rnsProjector(model(), a, q), Pb = rnsProjector(other, b, q);
    EXPECT_EQ(a.coupling_rank, b.coupling_rank);
    EXPECT_LE((Pa - Pb).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LE((a.coupling_singular_values - b.coupling_singular_values).norm(), 1e-12 * a.coupling_singular_values(0));
    EXPECT_LE((R * a.Hbar - b.Hbar).norm(), 1e-12 * a.Hbar.norm());
    EXPECT_LE((R * a.Hw * R.transpose() - b.Hw).norm(), 1e-12 * a.Hw.norm());

    const int fa = endEffectorFrame(model());
    const int fb = *other.findFrame(model().frames()[fa].name);
    const Matrix6Xd Ja = generalizedJacobian(model(), a, q, fa), Jb = generalizedJacobian(other, b, q, fb);
    Matrix6d RR = Matrix6d::Zero();
    RR.topLeftCorner<3, 3>() = R;
    RR.bottomRightCorner<3, 3>() = R;
    EXPECT_LE((RR * Ja - Jb).cwiseAbs().maxCoeff(), 1e-11 * (Ja.cwiseAbs().maxCoeff() + 1.0));
  }
}

// ---- Lie brackets of the RNS (dynamics/rns_brackets.hpp) ----------------------------------------

// The projector onto ker Hbar_J of the joint subset J at q, by a second algorithm (Eigen's
// complete orthogonal decomposition, not the SVD the library uses).
MatrixXd subsetProjector(const RobotModel& m, Workspace& ws, const VectorXd& q, const std::vector<int>& joints) {
  angularCoupling(m, ws, q);
  MatrixXd H(3, joints.size());
  for (std::size_t a = 0; a < joints.size(); ++a) H.col(a) = ws.Hbar.col(joints[a]);
  const MatrixXd pinv = Eigen::CompleteOrthogonalDecomposition<MatrixXd>(H).pseudoInverse();
  return MatrixXd::Identity(H.cols(), H.cols()) - pinv * H;
}

// All joints, and all but the first (fixed at its value): the planner's driven subsets.
std::vector<std::vector<int>> jointSubsets(int n) {
  std::vector<int> all(n);
  for (int j = 0; j < n; ++j) all[j] = j;
  return {all, std::vector<int>(all.begin() + 1, all.end())};
}

TEST_P(DynamicsOnRobot, CouplingDerivativesMatchFiniteDifferences) {
  Workspace ws(model());
  std::vector<Matrix3Xd> dHbar;
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = randomConfiguration(model(), rng_);
    angularCouplingDerivatives(model(), ws, q, dHbar);
    ASSERT_EQ(static_cast<int>(dHbar.size()), n());
    const double scale = ws.Hbar.cwiseAbs().maxCoeff();
    for (int k = 0; k < n(); ++k) {
      const MatrixXd fd = fivePointDerivative(
          [&](double t) { return MatrixXd(angularCoupling(model(), ws, q + t * VectorXd::Unit(n(), k))); }, kStencilStep);
      // Five-point stencil ~1e-12 relative (see kStencilStep) of the coupling's size (measured:
      // <= 1.2e-12 on these robots); 1e-9 leaves the margin the other stencil checks here use for
      // the long random chains (prismatic joints make the derivative per metre, at the same
      // relative precision).
      EXPECT_LE((fd - dHbar[k]).cwiseAbs().maxCoeff(), 1e-9 * (scale + fd.cwiseAbs().maxCoeff()))
          << "joint " << k << "\nfd\n" << fd << "\nanalytic\n" << dHbar[k];
    }
  }
}

// Brackets of the projector fields X_a = P_J(q') N_a against brackets built from finite
// differences of the fields (P_J from the complete orthogonal decomposition); the part across D
// against the pointwise identity Hbar [X, Y] = DHbar[Y] X - DHbar[X] Y with DHbar by finite
// differences (independent of dP and of the field extension). And the rank: every robot here is
// generic (random axes and inertias, or 3-D arms), so D + brackets span as much as the count
// allows, r + min(r_H, r(r-1)/2), and sigma_b > 0 exactly when that is all of R^m.
TEST_P(DynamicsOnRobot, RnsBracketsMatchFiniteDifferenceBrackets) {
  Workspace ws(model());
  for (const std::vector<int>& joints : jointSubsets(n())) {
    const int m = static_cast<int>(joints.size());
    for (int trial = 0; trial < 2; ++trial) {
      const VectorXd q = randomConfiguration(model(), rng_);
      const BracketAnalysis an = analyzeBrackets(model(), ws, q, joints);
      const int r = an.rns_dimension, r_H = m - r, pairs = r * (r - 1) / 2;
      ASSERT_EQ(an.basis.rows(), m);
      ASSERT_EQ(an.basis.cols(), r);
      const MatrixXd br = rnsBrackets(model(), ws, q, joints, an.basis);
      ASSERT_EQ(br.cols(), pairs);
      const MatrixXd P = subsetProjector(model(), ws, q, joints);
      // DX[a].col(k) = d (P_J N_a) / d q_{J_k}; DH[k] = d Hbar_J / d q_{J_k}.
      std::vector<MatrixXd> DX(r, MatrixXd(m, m)), DH(m);
      for (int k = 0; k < m; ++k) {
        const VectorXd e = VectorXd::Unit(n(), joints[k]);
        const MatrixXd dP =
            fivePointDerivative([&](double t) { return subsetProjector(model(), ws, q + t * e, joints); }, kStencilStep);
        for (int a = 0; a < r; ++a) DX[a].col(k) = dP * an.basis.col(a);
        DH[k] = fivePointDerivative(
            [&](double t) {
              angularCoupling(model(), ws, q + t * e);
              MatrixXd H(3, m);
              for (int a = 0; a < m; ++a) H.col(a) = ws.Hbar.col(joints[a]);
              return H;
            },
            kStencilStep);
      }
      angularCoupling(model(), ws, q);
      MatrixXd H(3, m);
      for (int a = 0; a < m; ++a) H.col(a) = ws.Hbar.col(joints[a]);
      const MatrixXd pinv = Eigen::CompleteOrthogonalDecomposition<MatrixXd>(H).pseudoInverse();
      int col = 0;
      for (int a = 0; a < r; ++a) {
        for (int b = a + 1; b < r; ++b, ++col) {
          const VectorXd fd = DX[b] * an.basis.col(a) - DX[a] * an.basis.col(b);
          MatrixXd DH_a = MatrixXd::Zero(3, m), DH_b = MatrixXd::Zero(3, m);
          for (int k = 0; k < m; ++k) {
            DH_a += an.basis(k, a) * DH[k];
            DH_b += an.basis(k, b) * DH[k];
          }
          const VectorXd across = pinv * (DH_b * an.basis.col(a) - DH_a * an.basis.col(b));
          // The stencil's ~1e-12 relative error of P and Hbar, amplified by the conditioning
          // of Hbar_J (dP ~ dHbar / sigma_min; measured <= 1e-10 of the brackets' size, ets7 and
          // servicer7 with cond(Hbar) ~ 1e2): 1e-7 covers random configurations up to cond ~1e5.
          const double size = br.cwiseAbs().maxCoeff() + fd.cwiseAbs().maxCoeff();
          EXPECT_LE((br.col(col) - fd).cwiseAbs().maxCoeff(), 1e-7 * size) << "pair " << a << "," << b;
          EXPECT_LE((an.across.col(col) - across).cwiseAbs().maxCoeff(), 1e-7 * size) << "pair " << a << "," << b;
        }
      }
      const int generic_span = r + std::min(r_H, pairs);
      EXPECT_EQ(an.span_rank, generic_span) << "m " << m << ", RNS dimension " << r;
      if (generic_span == m && r_H > 0) {
        EXPECT_GT(an.sigma_b, 0.0);
      }
      if (generic_span < m) {
        EXPECT_EQ(an.sigma_b, 0.0);
      }
    }
  }
}

// The physical meaning of a bracket (PHYSICS.md sec. 3): the joint loop eps X_a, eps X_b,
// -eps X_a, -eps X_b (each leg one unit of time along dq = X(q), integrated with RK4, so the
// attitude is held throughout) ends at q + eps^2 [X_a, X_b] + O(eps^3). The ratio
// L(eps) = displacement / eps^2 converges to the bracket at first order in eps.
TEST_P(DynamicsOnRobot, RnsLoopDisplacesByTheBracket) {
  Workspace ws(model());
  std::vector<int> joints(n());
  for (int j = 0; j < n(); ++j) joints[j] = j;
  const VectorXd q0 = randomConfiguration(model(), rng_);
  const BracketAnalysis an = analyzeBrackets(model(), ws, q0, joints);
  if (an.rns_dimension < 2) GTEST_SKIP() << "RNS dimension " << an.rns_dimension << ": no pair of fields";
  const VectorXd bracket = rnsBrackets(model(), ws, q0, joints, an.basis).col(0);
  const auto loop = [&](double eps) {
    VectorXd q = q0;
    const int steps = 20;
    const double h = 1.0 / steps;
    for (const auto& [a, sign] : {std::pair{0, 1.0}, {1, 1.0}, {0, -1.0}, {1, -1.0}}) {
      const VectorXd v = sign * eps * an.basis.col(a);
      const auto field = [&](const VectorXd& x) -> VectorXd { return subsetProjector(model(), ws, x, joints) * v; };
      for (int s = 0; s < steps; ++s) {
        const VectorXd k1 = field(q), k2 = field(q + 0.5 * h * k1), k3 = field(q + 0.5 * h * k2),
                       k4 = field(q + h * k3);
        q += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
    }
    return VectorXd((q - q0) / (eps * eps));
  };
  // L(eps) = [X, Y] + eps T3 + eps^2 T4 + ...: the error halves with eps, and the Richardson
  // combination 2 L(eps/2) - L(eps) removes the first-order term (T3 can be large against a
  // small bracket: a heavy base makes the brackets small). RK4 error (eps/20)^5 per step and
  // rounding ~1e-16 / eps^2 ~ 1e-11 are far below both.
  const double eps = 4e-3;
  const VectorXd L1 = loop(eps), L2 = loop(0.5 * eps);
  const double e1 = (L1 - bracket).norm(), e2 = (L2 - bracket).norm();
  EXPECT_LE(e2, 0.6 * e1 + 1e-9 * bracket.norm()) << "errors " << e1 << ", " << e2;
  EXPECT_LE((2.0 * L2 - L1 - bracket).norm(), 0.01 * bracket.norm())
      << "errors " << e1 << ", " << e2 << "; bracket " << bracket.transpose();
  EXPECT_GT(bracket.norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(RandomTrees, DynamicsOnRobot,
                         ::testing::Values("random1", "random2", "random3", "random4", "random5"));
INSTANTIATE_TEST_SUITE_P(ShippedRobots, DynamicsOnRobot, ::testing::ValuesIn(test::shippedRobotNames()));

// ---- hand-checked cases ---------------------------------------------------------------------------

// Two links, numbers chosen so the poses are known in closed form: j1 revolute about z at
// (1, 0, 0); j2 prismatic along its own x, at (0, 0.5, 0) in l1 and yawed +90 deg; tool 0.2 m
// further along l2's x. At q = (th, d): R_01 = Rz(th), p_01 = (1, 0, 0); R_02 = Rz(th + 90 deg),
// p_02 = p_01 + Rz(th) (0, 0.5, 0) + d (-sin th, cos th, 0); tool = p_02 + 0.2 (-sin th, cos th, 0).
TEST(Dynamics, ForwardKinematicsMatchesHandComposition) {
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>";
  const std::string xml =
      "<robot name=\"fk\"><link name=\"base\">" + inertial + "</link><link name=\"l1\">" + inertial +
      "</link><link name=\"l2\">" + inertial + "</link><link name=\"tool\"/>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><origin xyz=\"1 0 0\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"j2\" type=\"prismatic\"><parent link=\"l1\"/><child link=\"l2\"/>"
      "<origin xyz=\"0 0.5 0\" rpy=\"0 0 1.5707963267948966\"/><axis xyz=\"1 0 0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"t\" type=\"fixed\"><parent link=\"l2\"/><child link=\"tool\"/><origin xyz=\"0.2 0 0\"/></joint>"
      "</robot>";
  const RobotModel m = loadUrdfString(xml, "fk.urdf");
  Workspace ws(m);
  // Values of order 1 through a handful of products and sums: a few ulps, below 1e-14.
  for (const double th : {0.0, 0.7, -2.1}) {
    const double d = 0.3;
    forwardKinematics(m, ws, Eigen::Vector2d(th, d));
    const Vector3d along(-std::sin(th), std::cos(th), 0.0);
    const Vector3d p_joint2 = Vector3d(1, 0, 0) + 0.5 * along;
    EXPECT_LE((ws.p_0B[1] - Vector3d(1, 0, 0)).norm(), 1e-14);
    EXPECT_LE((ws.R_0B[1] - Eigen::AngleAxisd(th, Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-14);
    EXPECT_LE((ws.p_0B[2] - (p_joint2 + d * along)).norm(), 1e-14);
    EXPECT_LE((ws.R_0B[2] - Eigen::AngleAxisd(th + EIGEN_PI / 2, Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-14);
    const Eigen::Isometry3d tool = framePoseInBase(m, ws, *m.findFrame("tool"));
    EXPECT_LE((tool.translation() - (p_joint2 + (d + 0.2) * along)).norm(), 1e-14);
    // Motion subspaces about O: revolute [p x a; a] with p = (1, 0, 0), a = z; prismatic [a; 0].
    EXPECT_LE((Vector6d(ws.S.col(0)) - twist(Vector3d(0, -1, 0), Vector3d::UnitZ())).norm(), 1e-14);
    EXPECT_LE((Vector6d(ws.S.col(1)) - twist(along, Vector3d::Zero())).norm(), 1e-14);
  }
}

// Planar two-body system: base (mass m0, inertia I0 about its CoM, z) and one link (m1, I1 about
// its CoM) on a z-axis revolute joint. In base coordinates the base CoM is c0, the joint is at p
// with its frame yawed by alpha, and the link CoM is l along the link's x axis.
//
// Closed form. Planar, inertial frame: base angle th, joint angle phi, link angle
// psi = th + alpha + phi, u = (cos(alpha + phi), sin(alpha + phi)), s = p - c0. The vector from
// the base CoM to the link CoM is d = R(th) b with b = s + l u. Zero linear momentum keeps the
// system CoM G fixed: r0 = -(m1/M) d, r1 = (m0/M) d, so the orbital angular momentum about G is
// m0 r0 x r0' + m1 r1 x r1' = mu d x d' with mu = m0 m1 / M. With d' = R(th)(th' J b + b'),
// b' = l phi' J u (J = rotation by +90 deg) and x x Jy = x . y in the plane:
//   d x d' = th' |b|^2 + phi' l (l + s.u),   |b|^2 = |s|^2 + l^2 + 2 l s.u.
// Total angular momentum about G, zero from rest:
//   L = I0 th' + I1 (th' + phi') + mu [th' |b|^2 + phi' l (l + s.u)] = 0
//   =>  th' = -f(phi) phi',   f(phi) = [I1 + mu l (l + s.u)] / [I0 + I1 + mu (|s|^2 + l^2 + 2 l s.u)].
// The base angle after a joint motion phi_a -> phi_b is -integral f dphi (a function of the path
// only: one joint cannot produce the non-integrable "falling cat" effect).
class PlanarTwoBody : public ::testing::Test {
 protected:
  const double m0 = 40.0, I0 = 8.0, m1 = 6.0, I1 = 0.3, l = 0.5, alpha = 0.4;
  const Eigen::Vector2d c0{0.1, -0.2}, p{0.7, 0.3};

  std::string urdf() const {
    return "<robot name=\"two_body\"><link name=\"base\"><inertial><origin xyz=\"" + format17(c0.x()) + " " +
           format17(c0.y()) + " 0\"/><mass value=\"40\"/><inertia ixx=\"5\" ixy=\"0\" ixz=\"0\" iyy=\"6\" iyz=\"0\" "
           "izz=\"8\"/></inertial></link><link name=\"link\"><inertial><origin xyz=\"0.5 0 0\"/><mass value=\"6\"/>"
           "<inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.3\" iyz=\"0\" izz=\"0.3\"/></inertial></link>"
           "<joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"link\"/><origin xyz=\"" +
           format17(p.x()) + " " + format17(p.y()) + " 0\" rpy=\"0 0 0.4\"/><axis xyz=\"0 0 1\"/></joint></robot>";
  }

  double f(double phi) const {
    const double mu = m0 * m1 / (m0 + m1);
    const Eigen::Vector2d s = p - c0, u(std::cos(alpha + phi), std::sin(alpha + phi));
    return (I1 + mu * l * (l + s.dot(u))) / (I0 + I1 + mu * (s.squaredNorm() + l * l + 2.0 * l * s.dot(u)));
  }

  // -integral_a^b f: composite Simpson, 2000 intervals (error ~ h^4 |f''''| ~ 1e-14 here).
  double closedFormRotation(double a, double b) const {
    const int k = 2000;
    const double h = (b - a) / k;
    double sum = f(a) + f(b);
    for (int i = 1; i < k; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
    return -sum * h / 3.0;
  }
};

TEST_F(PlanarTwoBody, BaseRateMatchesClosedForm) {
  const RobotModel m = loadUrdfString(urdf(), "two_body.urdf");
  Workspace ws(m);
  for (const double phi : {0.0, 0.5, 1.7, -2.5, 3.0}) {
    const VectorXd q = VectorXd::Constant(1, phi), dq = VectorXd::Constant(1, 1.0);
    angularCoupling(m, ws, q);
    const Vector3d w0 = baseAngularVelocity(ws, dq);
    // Both are a handful of products of O(1-10) numbers: rounding ~1e-15 relative.
    EXPECT_NEAR(w0.z(), -f(phi), 1e-13) << "phi " << phi;
    EXPECT_LE(w0.head<2>().norm(), 1e-15);  // planar: no out-of-plane reaction
    const Vector3d w_jbm = baseTwistMap(m, ws, q).bottomRows<3>() * dq;
    EXPECT_NEAR(w_jbm.z(), -f(phi), 1e-13);
    // One joint, coupling rank 1: the RNS is empty, P = 0 (n < 3 edge case of the SVD).
    const MatrixXd P = rnsProjector(m, ws, q);
    EXPECT_EQ(ws.coupling_rank, 1);
    EXPECT_LE(P.cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(ws.coupling_singular_values(0), std::abs(f(phi)) * ws.Hw(2, 2), 1e-12);  // |Hbar| = |f| Hw_zz
    EXPECT_EQ(ws.coupling_singular_values(1), 0.0);
  }
}

TEST_F(PlanarTwoBody, IntegratedBaseAngleMatchesClosedForm) {
  const RobotModel m = loadUrdfString(urdf(), "two_body.urdf");
  Workspace ws(m);
  // (1) Full dynamics from rest under a constant joint torque; the base angle read from the
  // simulated quaternion must equal -integral f over the joint excursion that happened.
  FreeFloatingState x;
  x.q = VectorXd::Constant(1, 0.3);
  x.dq = VectorXd::Zero(1);
  const VectorXd tau = VectorXd::Constant(1, 1.0);
  for (int k = 0; k < 2000; ++k) stepFreeFloating(m, ws, x, tau, 1e-3);
  const double phi_end = x.q(0);
  ASSERT_GT(phi_end - 0.3, 1.0);  // a large joint motion
  const double theta = 2.0 * std::atan2(x.q_IB.z(), x.q_IB.w());
  EXPECT_LE(Vector2d(x.q_IB.x(), x.q_IB.y()).norm(), 1e-14);
  // RK4 (dt^4 ~ 1e-12 over 2 s) plus Simpson (1e-14): 1e-9 rad is generous, while the total
  // rotation is ~0.1 rad.
  EXPECT_NEAR(theta, closedFormRotation(0.3, phi_end), 1e-9);
  EXPECT_GT(std::abs(theta), 1e-2);

  // (2) Kinematic: integrate th' = w0(phi) phi' along a prescribed out-and-back path
  // phi(t) = 0.3 + 2 sin(pi t), t in [0, 1] (to 2.3 and back), with RK4 on the code's w0. The
  // net rotation is zero (one joint: the rotation depends on the end points only), and half way
  // it is -integral f from 0.3 to 2.3.
  const auto rate = [&](double t) {
    const double phi = 0.3 + 2.0 * std::sin(EIGEN_PI * t), dphi = 2.0 * EIGEN_PI * std::cos(EIGEN_PI * t);
    angularCoupling(m, ws, VectorXd::Constant(1, phi));
    return baseAngularVelocity(ws, VectorXd::Constant(1, dphi)).z();
  };
  double th = 0.0, th_half = 0.0;
  const int steps = 2000;
  const double h = 1.0 / steps;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    th += h / 6.0 * (rate(t) + 4.0 * rate(t + 0.5 * h) + rate(t + h));  // th' depends on t only
    if (k + 1 == steps / 2) th_half = th;
  }
  // Simpson's rule in t with h = 5e-4: error ~ h^4 |d4/dt4| ~ 1e-12.
  EXPECT_NEAR(th_half, closedFormRotation(0.3, 2.3), 1e-10);
  EXPECT_NEAR(th, 0.0, 1e-10);
}

// ---- fixed-joint merge against a hand-merged URDF ---------------------------------------------

// URDF A: base + a massive panel on a fixed joint (yawed 90 deg, inertial origin rolled), and one
// joint hanging from the panel. URDF B: the same robot with the panel's mass merged into the base
// by hand (parallel-axis theorem below) and the joint re-expressed in the base frame. The
// dynamics must be the same.
TEST(Dynamics, FixedJointMergeGivesTheSameDynamicsAsAHandMergedUrdf) {
  const auto rpy = [](double r, double pp, double y) {
    return (Eigen::AngleAxisd(y, Vector3d::UnitZ()) * Eigen::AngleAxisd(pp, Vector3d::UnitY()) *
            Eigen::AngleAxisd(r, Vector3d::UnitX())).toRotationMatrix();
  };
  const double yaw = EIGEN_PI / 2;
  const Vector3d t_panel(0.3, -0.7, 0.2);             // panel frame in base
  const Vector3d c_panel_local(0.1, -1.0, 0.05);      // panel CoM in panel frame
  const Matrix3d R_panel_inertial = rpy(0.3, 0.0, 0.0);
  const Vector3d I_panel_diag(4.0, 1.0, 4.5);         // about the CoM, panel-inertial axes
  const double m_base = 100.0, m_panel = 12.0;
  const Vector3d c_base(0.05, 0.02, -0.01);
  const Vector3d I_base_diag(30.0, 35.0, 40.0);
  const Vector3d t_joint_local(0.2, 0.1, 0.0);        // joint j2 origin in panel frame, yaw 0.1

  const std::string link1 =
      "<link name=\"l1\"><inertial><origin xyz=\"0.4 0 0\"/><mass value=\"5\"/><inertia ixx=\"0.05\" ixy=\"0\" "
      "ixz=\"0\" iyy=\"0.3\" iyz=\"0\" izz=\"0.3\"/></inertial></link>"
      "<link name=\"l2\"><inertial><origin xyz=\"0.3 0.1 0\"/><mass value=\"3\"/><inertia ixx=\"0.03\" ixy=\"0\" "
      "ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0.2\"/></inertial></link>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><origin xyz=\"0.6 0 0.1\" "
      "rpy=\"0.2 0.1 0\"/><axis xyz=\"0 0.6 0.8\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>";
  const std::string limit = "<axis xyz=\"1 0 0\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>";
  const auto vec = [](const Vector3d& v) { return format17(v.x()) + " " + format17(v.y()) + " " + format17(v.z()); };

  const std::string a =
      "<robot name=\"a\"><link name=\"base\"><inertial><origin xyz=\"" + vec(c_base) + "\"/><mass value=\"100\"/>"
      "<inertia ixx=\"30\" ixy=\"0\" ixz=\"0\" iyy=\"35\" iyz=\"0\" izz=\"40\"/></inertial></link>"
      "<link name=\"panel\"><inertial><origin xyz=\"" + vec(c_panel_local) + "\" rpy=\"0.3 0 0\"/><mass value=\"12\"/>"
      "<inertia ixx=\"4\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"4.5\"/></inertial></link>"
      "<joint name=\"panel_joint\" type=\"fixed\"><parent link=\"base\"/><child link=\"panel\"/><origin xyz=\"" +
      vec(t_panel) + "\" rpy=\"0 0 " + format17(yaw) + "\"/></joint>" + link1 +
      "<joint name=\"j2\" type=\"revolute\"><parent link=\"panel\"/><child link=\"l2\"/><origin xyz=\"" +
      vec(t_joint_local) + "\" rpy=\"0 0 0.1\"/>" + limit + "</joint></robot>";

  // Hand merge, in base coordinates.
  const Matrix3d Rz = rpy(0, 0, yaw);
  const Vector3d c_panel = t_panel + Rz * c_panel_local;
  const Matrix3d I_panel = (Rz * R_panel_inertial) * I_panel_diag.asDiagonal() * (Rz * R_panel_inertial).transpose();
  const double m = m_base + m_panel;
  const Vector3d c = (m_base * c_base + m_panel * c_panel) / m;
  const auto shift = [](double mass, const Vector3d& d) {
    return Matrix3d(mass * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose()));
  };
  const Matrix3d I = Matrix3d(I_base_diag.asDiagonal()) + shift(m_base, c_base - c) + I_panel + shift(m_panel, c_panel - c);
  const Vector3d t_joint = t_panel + Rz * t_joint_local;  // yaw composes: 90 deg + 0.1 rad
  const std::string b =
      "<robot name=\"b\"><link name=\"base\"><inertial><origin xyz=\"" + vec(c) + "\"/><mass value=\"" + format17(m) +
      "\"/><inertia ixx=\"" + format17(I(0, 0)) + "\" ixy=\"" + format17(I(0, 1)) + "\" ixz=\"" + format17(I(0, 2)) +
      "\" iyy=\"" + format17(I(1, 1)) + "\" iyz=\"" + format17(I(1, 2)) + "\" izz=\"" + format17(I(2, 2)) +
      "\"/></inertial></link>" + link1 + "<joint name=\"j2\" type=\"revolute\"><parent link=\"base\"/><child link=\"l2\"/>"
      "<origin xyz=\"" + vec(t_joint) + "\" rpy=\"0 0 " + format17(yaw + 0.1) + "\"/>" + limit + "</joint></robot>";

  const RobotModel ma = loadUrdfString(a, "a.urdf"), mb = loadUrdfString(b, "b.urdf");
  ASSERT_EQ(ma.numBodies(), 3);
  ASSERT_EQ(mb.numBodies(), 3);
  Workspace wa(ma), wb(mb);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = randomConfiguration(ma, rng);
    const MatrixXd Ha = crba(ma, wa, q), Hb = crba(mb, wb, q);
    // Same numbers through different roundings (17-digit text, rpy composition): ~1e-14 of |H|.
    EXPECT_LE((Ha - Hb).cwiseAbs().maxCoeff(), 1e-12 * Ha.cwiseAbs().maxCoeff()) << Ha << "\n\n" << Hb;
    const Matrix3Xd Hbar_a = angularCoupling(ma, wa, q), Hbar_b = angularCoupling(mb, wb, q);
    EXPECT_LE((Hbar_a - Hbar_b).norm(), 1e-12 * Hbar_a.norm());
    const int fa = *ma.findFrame("l2"), fb = *mb.findFrame("l2");
    const Matrix6Xd Ja = generalizedJacobian(ma, wa, q, fa), Jb = generalizedJacobian(mb, wb, q, fb);
    EXPECT_LE((Ja - Jb).cwiseAbs().maxCoeff(), 1e-12 * Ja.cwiseAbs().maxCoeff());
  }
}


// A rotor whose CoM sits 0.2 m off its (tilted) axis: rotorInertia adds m |c_perp|^2 to the
// axial inertia about the CoM, and must equal the joint's own diagonal entry of CRBA's H (a
// childless body: S^T I_O S with I_O the inertia about the joint origin). Hand value:
// a^T I_C a = 0.6^2 0.02 + 0.8^2 0.05 = 0.0392; c = (0.2, 0, 0) is perpendicular to a, so
// m |c_perp|^2 = 3 * 0.04 = 0.12: 0.1592 kg m^2 (the value `check` prints times the speed limit).
TEST(Dynamics, RotorInertiaHasTheParallelAxisTermAndMatchesCrba) {
  const std::string xml =
      "<robot name=\"offset_rotor\"><link name=\"base\"><inertial><mass value=\"100\"/><inertia ixx=\"20\" "
      "ixy=\"0\" ixz=\"0\" iyy=\"20\" iyz=\"0\" izz=\"20\"/></inertial></link>"
      "<link name=\"rotor\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"3\"/><inertia ixx=\"0.01\" "
      "ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.05\"/></inertial></link>"
      "<joint name=\"rw\" type=\"continuous\"><parent link=\"base\"/><child link=\"rotor\"/>"
      "<origin xyz=\"0.3 0.1 0\"/><axis xyz=\"0 0.6 0.8\"/><limit effort=\"0.2\" velocity=\"500\"/></joint></robot>";
  const RobotModel m = loadUrdfString(xml, "offset_rotor.urdf");
  EXPECT_NEAR(rotorInertia(m, 0), 0.1592, 1e-12);
  Workspace ws(m);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const MatrixXd H = crba(m, ws, randomConfiguration(m, rng));
    EXPECT_NEAR(H(6, 6), rotorInertia(m, 0), 1e-12);
  }
}


// ---- bracket rank of hand-made and planar cases -----------------------------------------------------

// planar3 (rank-1 coupling about z, RNS dimension 2 in R^3): one bracket, and it points across D
// (the planar "falling cat": a joint loop held in the RNS ends off its starting leaf), so the RNS
// is bracket-generating. With arm_j3 fixed, base + two links has a 1-D RNS in R^2: a line field
// is always integrable, so the reachable set is a curve (span 1 of 2).
TEST(Brackets, PlanarThreeLinkSpansAndTwoLinkIsALeaf) {
  const RobotModel model = test::loadShippedRobot("planar3");
  Workspace ws(model);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 4; ++trial) {
    const VectorXd q = trial == 0 ? VectorXd::Zero(3) : randomConfiguration(model, rng);
    const BracketAnalysis three = analyzeBrackets(model, ws, q, {0, 1, 2});
    EXPECT_EQ(three.rns_dimension, 2);
    EXPECT_EQ(three.span_rank, 3) << "q " << q.transpose();
    EXPECT_GT(three.sigma_b, 0.0);
    const BracketAnalysis two = analyzeBrackets(model, ws, q, {0, 1});
    EXPECT_EQ(two.rns_dimension, 1);
    EXPECT_EQ(two.span_rank, 1);
    EXPECT_EQ(two.sigma_b, 0.0);
    EXPECT_EQ(two.across.cols(), 0);
  }
}

// A base with five axisymmetric rotors (test::symmetricRotorsUrdf): turning a rotor moves no mass
// and changes no inertia, so Hbar is constant (columns I_axial a_k), dHbar = 0 and the 2-D RNS is
// integrable (its leaves are planes):
// brackets zero, span_rank 2 of 5, sigma_b = 0. Wheels alone cannot reach off that leaf.
TEST(Brackets, SymmetricRotorsGiveAnIntegrableRns) {
  const RobotModel m = loadUrdfString(test::symmetricRotorsUrdf(), "rotors.urdf");
  Workspace ws(m);
  std::mt19937 rng(5);
  std::vector<Matrix3Xd> dHbar;
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = randomConfiguration(m, rng);
    angularCouplingDerivatives(m, ws, q, dHbar);
    // Exactly zero in exact arithmetic; rounding of products of O(1) numbers.
    for (const Matrix3Xd& d : dHbar) EXPECT_LE(d.cwiseAbs().maxCoeff(), 1e-15);
    const BracketAnalysis an = analyzeBrackets(m, ws, q, {0, 1, 2, 3, 4});
    EXPECT_EQ(an.rns_dimension, 2);
    EXPECT_EQ(an.span_rank, 2);
    EXPECT_EQ(an.sigma_b, 0.0);
  }
}

TEST(Brackets, NoCouplingMeansNothingToCrossAndBadJointsThrow) {
  const RobotModel model = test::loadShippedRobot("planar3");
  Workspace ws(model);
  const VectorXd q = VectorXd::Zero(3);
  const BracketAnalysis none = analyzeBrackets(model, ws, q, {});
  EXPECT_EQ(none.n, 0);
  EXPECT_EQ(none.span_rank, 0);
  EXPECT_THROW(analyzeBrackets(model, ws, q, {0, 0}), std::invalid_argument);
  EXPECT_THROW(analyzeBrackets(model, ws, q, {3}), std::invalid_argument);
  EXPECT_THROW(rnsBrackets(model, ws, q, {0, 1, 2}, MatrixXd::Identity(2, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace rnsplan
