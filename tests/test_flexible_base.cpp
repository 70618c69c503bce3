// The flexible-base model and the reactionless controller (dynamics/flexible_base.hpp,
// planners/reactionless_control.hpp), each against an independent computation: the
// free-floating engine and momentum conservation, the closed-form damped oscillator, RNEA
// for the base wrench that CRBA's H_bc nulls; and `rnsplan control` end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "cli_run.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/flexible_base.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/urdf_loader.hpp"
#include "planners/reactionless_control.hpp"
#include "random_robot.hpp"

namespace rnsplan {
namespace {

FlexibleBaseSpec allSix(double stiffness, double damping) {
  FlexibleBaseSpec spec;
  for (int c = 0; c < 6; ++c) spec.springs.push_back({static_cast<BaseCoordinate>(c), stiffness, damping});
  return spec;
}

// With K_b = D_b = 0 on all six coordinates the flexible model is the free-floating robot in
// other coordinates: the same torques give the same joint motion and base pose as the
// free-floating engine (stepFreeFloating: base twist and quaternion), and the total momentum
// about the inertial origin (the root's rows of H times the rates) stays constant.
TEST(FlexibleBase, ZeroSpringsOnSixCoordinatesAreTheFreeFloatingRobot) {
  const RobotModel robot = loadUrdfString(test::randomRobot(7, {6, 1, 1, 0.0, 0.2}).urdf, "<random>");
  const int n = robot.numJoints();
  const Eigen::Vector3d xyz0(0.3, -0.2, 0.5), rpy0(0.2, -0.3, 0.4);
  const FlexibleBaseSpec spec = allSix(0.0, 0.0);
  const RobotModel flex = flexibleBaseModel(robot, spec, xyz0, rpy0);
  const std::vector<FlexibleBaseSpec::Spring> springs = flexibleCoordinates(spec);
  ASSERT_EQ(flex.numJoints(), n + 6);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q0(n), dq0(n), tau(n);
  for (int j = 0; j < n; ++j) q0(j) = 0.5 * u(rng), dq0(j) = 0.5 * u(rng), tau(j) = 0.2 * u(rng);

  FlexibleState x{Eigen::VectorXd::Zero(6 + n), Eigen::VectorXd::Zero(6 + n)};
  x.q.tail(n) = q0;
  x.dq.tail(n) = dq0;
  FreeFloatingState y;
  const Eigen::Isometry3d X0 = poseToIsometry(xyz0, rpy0);
  y.q_IB = Eigen::Quaterniond(X0.linear());
  y.p_IB = xyz0;
  y.q = q0;
  y.dq = dq0;

  Workspace wf(flex), wr(robot);
  const auto momentum = [&](const FlexibleState& s) {
    crba(flex, wf, s.q);
    return Vector6d(wf.Hbm * s.dq);  // root = inertial frame: [P; L about the inertial origin]
  };
  const Vector6d mu0 = momentum(x);
  const TorqueLaw law = [&](double, const FlexibleState&) { return tau; };
  const double h = 1e-3;
  for (int i = 0; i < 500; ++i) {
    stepFlexible(flex, wf, springs, Eigen::Vector3d::Zero(), law, i * h, h, x);
    stepFreeFloating(robot, wr, y, tau, h);
  }
  // Two RK4 discretizations of one ODE: O(h^4) apart over 0.5 s (~1e-12); 1e-8 leaves margin.
  EXPECT_LT((x.q.tail(n) - y.q).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((x.dq.tail(n) - y.dq).cwiseAbs().maxCoeff(), 1e-8);
  forwardKinematics(flex, wf, x.q);
  const Eigen::Isometry3d X_base = bodyPoseInBase(wf, 6);  // body 6: the robot's base
  EXPECT_LT((X_base.translation() - y.p_IB).norm(), 1e-8);
  EXPECT_LT(Eigen::AngleAxisd(X_base.linear().transpose() * y.q_IB.toRotationMatrix()).angle(), 1e-8);
  // Momentum: conserved by the ODE, kept by RK4 to its local error (the momentum is quadratic
  // in the state, not conserved exactly by RK4): 1e-9 of its size.
  EXPECT_GT(mu0.norm(), 1e-3);
  EXPECT_LT((momentum(x) - mu0).norm(), 1e-9 * mu0.norm() + 1e-12);
}

// One flexible roll coordinate under a rigid body: I theta'' + D theta' + K theta = 0 with I the
// body's inertia about the roll axis through the base origin, I_xx(CoM) + m (y^2 + z^2). An
// initial rate (an impulse) rings at omega_d = omega_n sqrt(1 - zeta^2), decaying by the
// logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2) per period; both measured from
// the simulated response (zero crossings, successive peaks).
TEST(FlexibleBase, ImpulseResponseHasTheChosenNaturalFrequencyAndDampingRatio) {
  const std::string urdf = R"(<robot name="block">
    <link name="base"><inertial><origin xyz="0.1 0.2 0.8"/><mass value="40"/>
      <inertia ixx="2" ixy="0" ixz="0" iyy="3" iyz="0" izz="1.5"/></inertial></link>
    <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 1"/>
      <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
    <link name="l1"><inertial><origin xyz="0 0 0"/><mass value="1e-3"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
  </robot>)";
  // The small body on j1 (1 g at the roll axis' height 1 m, joint held by a stiff servo) adds
  // 1e-3 kg m^2 to I; the test includes it in I.
  const RobotModel robot = loadUrdfString(urdf, "<block>");
  const double inertia = 2.0 + 40.0 * (0.2 * 0.2 + 0.8 * 0.8) + 1e-3 * 1.0 + 1e-6;
  const double f = 4.0, zeta = 0.07, omega = 2.0 * M_PI * f;
  const double K = inertia * omega * omega, D = 2.0 * zeta * std::sqrt(K * inertia);
  FlexibleBaseSpec spec;
  spec.springs.push_back({BaseCoordinate::Roll, K, D});
  const RobotModel flex = flexibleBaseModel(robot, spec, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const std::vector<FlexibleBaseSpec::Spring> springs = flexibleCoordinates(spec);
  Workspace ws(flex);
  FlexibleState x{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)};
  x.dq(0) = 0.01;  // rad/s
  // j1 is about z, so its coupling with roll is its inertia's product terms only: zero here.
  const TorqueLaw law = [](double, const FlexibleState& s) { return Eigen::VectorXd::Constant(1, -1e3 * s.q(1) - 10.0 * s.dq(1)); };
  const double h = 2e-4;
  std::vector<double> upward_crossings, peaks;
  double prev = 0.0, prev_rate = x.dq(0);
  for (int i = 1; i * h < 3.0; ++i) {
    stepFlexible(flex, ws, springs, Eigen::Vector3d::Zero(), law, (i - 1) * h, h, x);
    const double theta = x.q(0), rate = x.dq(0);
    if (prev < 0.0 && theta >= 0.0) upward_crossings.push_back((i - 1) * h + h * (-prev) / (theta - prev));
    if (prev_rate > 0.0 && rate <= 0.0) peaks.push_back(std::max(prev, theta));
    prev = theta;
    prev_rate = rate;
  }
  ASSERT_GE(upward_crossings.size(), 5u);
  ASSERT_GE(peaks.size(), 5u);
  const double period = (upward_crossings.back() - upward_crossings.front()) / (upward_crossings.size() - 1);
  const double delta = std::log(peaks.front() / peaks.back()) / (peaks.size() - 1);
  const double zeta_measured = delta / std::sqrt(4.0 * M_PI * M_PI + delta * delta);
  const double omega_n_measured = 2.0 * M_PI / period / std::sqrt(1.0 - zeta_measured * zeta_measured);
  EXPECT_NEAR(omega_n_measured / omega, 1.0, 0.02);
  EXPECT_NEAR(zeta_measured / zeta, 1.0, 0.05);
}

// Loads a mission of missions/ (the Justin experiment) with its robot.
struct JustinFixture {
  Mission mission;
  RobotModel robot;
  explicit JustinFixture(const std::string& name)
      : mission(parseMissionFile(std::string(RNSPLAN_SOURCE_DIR) + "/missions/" + name + ".json")),
        robot(loadMissionRobot(mission)) {
    validateMissionAgainstRobot(mission, robot);
  }
};

// (10) makes the base rows of the rigid model's equation of motion zero: checked with RNEA
// (an algorithm independent of the CRBA blocks H_br, H_bc that (10) inverts) at every sample
// of the driven spline, at configurations off the start (random deflections and compensating
// positions) and with the compensating rates (10) uses.
TEST(ReactionlessControl, CompensatingAccelerationNullsTheRigidBaseWrench) {
  for (const char* name : {"justin-left-arm-torso", "justin-left-arm"}) {
    SCOPED_TRACE(name);
    const JustinFixture f(name);
    const Mission::Control& c = *f.mission.control;
    FlexibleBaseSpec spec;
    for (std::size_t i = 0; i < f.mission.flexible_base->coordinates.size(); ++i) {
      const auto& names = baseCoordinateNames();
      const auto coordinate = std::find(names.begin(), names.end(), f.mission.flexible_base->coordinates[i]) - names.begin();
      spec.springs.push_back({static_cast<BaseCoordinate>(coordinate), 1.0, 0.0});
    }
    const RobotModel flex = flexibleBaseModel(f.robot, spec, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const int k = 2, n = f.robot.numJoints(), N = k + n;
    std::vector<int> compensating;
    for (const std::string& j : c.compensators) compensating.push_back(*f.robot.findJoint(j));
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    for (const auto& [joint, value] : f.mission.start.joints) q0(*f.robot.findJoint(joint)) = value;
    const DrivenMotion motion(f.mission, f.robot, q0);
    Workspace ws(flex);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double uncompensated = 0.0;
    for (int s = 0; s <= 50; ++s) {
      const double t = c.motion_start_s + c.motion_duration_s * s / 50.0;
      Eigen::VectorXd qj, dqj, ddqj;
      motion.at(t, qj, dqj, ddqj);
      Eigen::VectorXd q(N), dq = Eigen::VectorXd::Zero(N), ddq = Eigen::VectorXd::Zero(N);
      q << 0.01 * u(rng), 0.01 * u(rng), qj;
      for (int j : compensating) q(k + j) += 0.2 * u(rng);
      dq.tail(n) = dqj;
      ddq.tail(n) = ddqj;
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(N);
      uncompensated = std::max(uncompensated,
                               fixedRootInverseDynamics(flex, ws, q, dq, ddq, Eigen::Vector3d::Zero()).head(k).norm());
      const Eigen::VectorXd ddq_c = compensatingAcceleration(flex, ws, k, q, dq, ddq, compensating, true);
      for (std::size_t i = 0; i < compensating.size(); ++i) ddq(k + compensating[i]) = ddq_c(i);
      // The base at rest: the base rows of H ddq + c with no base motion (dq, ddq zero there).
      const Eigen::VectorXd wrench = fixedRootInverseDynamics(flex, ws, q, dq, ddq, Eigen::Vector3d::Zero()).head(k);
      EXPECT_LT(wrench.norm(), 1e-9) << "t = " << t;
    }
    EXPECT_GT(uncompensated, 10.0);  // the motion does load the base (N m)
  }
}

// The joint rows of the controller's torque at zero error equal (8)-(9) of the paper, built
// from the blocks of H: tau_r = H~_rr ddq_r + c~_r, tau_c = H~_rc^T ddq_r + c~_c (no gravity,
// velocities zero, so c = 0). A second, matrix-level computation of what RNEA gives.
TEST(ReactionlessControl, TorquesAreEquationsEightAndNine) {
  const JustinFixture f("justin-left-arm");
  const Mission::Control& c = *f.mission.control;
  FlexibleBaseSpec spec;
  spec.springs = {{BaseCoordinate::Roll, 1.0, 0.0}, {BaseCoordinate::Pitch, 1.0, 0.0}};
  const RobotModel flex = flexibleBaseModel(f.robot, spec, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const int k = 2, n = f.robot.numJoints(), N = k + n;
  std::vector<int> comp, driven;
  for (int j = 0; j < n; ++j)
    (std::count(c.compensators.begin(), c.compensators.end(), f.robot.jointName(j)) ? comp : driven).push_back(j);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
  for (const auto& [joint, value] : f.mission.start.joints) q0(*f.robot.findJoint(joint)) = value;
  Eigen::VectorXd qj, dqj, ddqj;
  DrivenMotion(f.mission, f.robot, q0).at(c.motion_start_s + 0.1 * c.motion_duration_s, qj, dqj, ddqj);
  Eigen::VectorXd q(N), dq = Eigen::VectorXd::Zero(N), ddq = Eigen::VectorXd::Zero(N);
  q << 0.0, 0.0, qj;
  ddq.tail(n) = ddqj;
  Workspace ws(flex);
  const Eigen::VectorXd ddq_c = compensatingAcceleration(flex, ws, k, q, dq, ddq, comp, true);
  for (std::size_t i = 0; i < comp.size(); ++i) ddq(k + comp[i]) = ddq_c(i);
  const Eigen::VectorXd tau = fixedRootInverseDynamics(flex, ws, q, dq, ddq, Eigen::Vector3d::Zero()).tail(n);

  const Eigen::MatrixXd H = crba(flex, ws, q).bottomRightCorner(N, N);
  const auto block = [&](const std::vector<int>& rows, const std::vector<int>& cols, bool base_rows) {
    Eigen::MatrixXd B(base_rows ? k : static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t b = 0; b < cols.size(); ++b)
      for (Eigen::Index a = 0; a < B.rows(); ++a) B(a, b) = H(base_rows ? a : k + rows[a], k + cols[b]);
    return B;
  };
  const Eigen::MatrixXd H_br = block({}, driven, true), H_bc = block({}, comp, true);
  const Eigen::MatrixXd pinv = H_bc.completeOrthogonalDecomposition().pseudoInverse();
  Eigen::VectorXd ddq_r(driven.size());
  for (std::size_t i = 0; i < driven.size(); ++i) ddq_r(i) = ddqj(driven[i]);
  const Eigen::VectorXd tau_r = (block(driven, driven, false) - block(driven, comp, false) * pinv * H_br) * ddq_r;
  const Eigen::VectorXd tau_c = (block(comp, driven, false) - block(comp, comp, false) * pinv * H_br) * ddq_r;
  for (std::size_t i = 0; i < driven.size(); ++i) EXPECT_NEAR(tau(driven[i]), tau_r(i), 1e-9 * (1.0 + tau_r.norm()));
  for (std::size_t i = 0; i < comp.size(); ++i) EXPECT_NEAR(tau(comp[i]), tau_c(i), 1e-9 * (1.0 + tau_c.norm()));
}

// The compensating feedback of "rns" does not react on the base to first order, where the plain
// PD of (11) does. The robot on a rigid base (the deflections held at zero, no gravity), the
// driven arm still, the left arm started off its reference by a few degrees and left to its
// regulator: the base wrench the support must supply (RNEA's base rows at the simulated
// accelerations, an algorithm independent of the controller's CRBA blocks) at every sample of
// 0.4 s. The plain PD loads the base in proportion to the error; the projected one leaves only
// the velocity terms (the controller's c_b uses the desired rates, zero here, not the measured
// ones), second order: halving the start error quarters the peak. Both regulators reduce the
// error (the projected one only its null-space part).
TEST(ReactionlessControl, ProjectedCompensatingFeedbackDoesNotReactOnTheRigidBase) {
  JustinFixture f("justin-left-arm");
  Mission& m = f.mission;
  m.gravity.setZero();
  m.control->motion = {{"right_j2", 0.0}};  // the driven arm holds its start during the "motion"
  m.control->motion_start_s = 0.0;
  m.control->motion_duration_s = 1.0;
  FlexibleBaseSpec spec;
  spec.springs = {{BaseCoordinate::Roll, 1.0, 0.0}, {BaseCoordinate::Pitch, 1.0, 0.0}};
  const RobotModel flex = flexibleBaseModel(f.robot, spec, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const int k = 2, n = f.robot.numJoints(), N = k + n;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
  for (const auto& [joint, value] : m.start.joints) q0(*f.robot.findJoint(joint)) = value;
  const DrivenMotion motion(m, f.robot, q0);
  const Eigen::VectorXd offset = (Eigen::VectorXd(7) << 0.04, -0.06, 0.03, 0.05, -0.04, 0.06, -0.03).finished();

  struct Result {
    double peak_wrench, start_error, end_error;
  };
  const auto regulate = [&](bool projected, double scale) {
    m.control->rns_feedback = projected;
    ReactionlessController controller(m, flex, k, motion, true);
    Workspace ws(flex);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(N);
    // Joint accelerations of the rigid base: H_m ddq = tau - (c + g)_m, deflection rows zero.
    const auto accel = [&](double t, const FlexibleState& x) {
      const Eigen::VectorXd tau = controller(t, x);
      const Eigen::MatrixXd H_m = crba(flex, ws, x.q).bottomRightCorner(n, n);
      const Eigen::VectorXd bias = fixedRootInverseDynamics(flex, ws, x.q, x.dq, zero, m.gravity).tail(n);
      Eigen::VectorXd ddq = zero;
      ddq.tail(n) = H_m.ldlt().solve(tau - bias);
      return ddq;
    };
    FlexibleState x{Eigen::VectorXd::Zero(N), Eigen::VectorXd::Zero(N)};
    x.q.tail(n) = q0;
    for (int i = 0; i < 7; ++i) x.q(k + *f.robot.findJoint("left_j" + std::to_string(i + 1))) += scale * offset(i);
    const auto error = [&] { return (x.q.tail(n) - q0).norm(); };
    Result r{0.0, error(), 0.0};
    const double h = 1e-3;
    for (int s = 0; s < 400; ++s) {
      const double t = s * h;
      // RK4 on (q, dq) with the deflections at rest.
      const auto add = [](const FlexibleState& a, const FlexibleState& d, double w) {
        return FlexibleState{a.q + w * d.q, a.dq + w * d.dq};
      };
      const FlexibleState k1{x.dq, accel(t, x)};
      const FlexibleState k2{x.dq + 0.5 * h * k1.dq, accel(t + 0.5 * h, add(x, k1, 0.5 * h))};
      const FlexibleState k3{x.dq + 0.5 * h * k2.dq, accel(t + 0.5 * h, add(x, k2, 0.5 * h))};
      const FlexibleState k4{x.dq + h * k3.dq, accel(t + h, add(x, k3, h))};
      x.q += h / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
      x.dq += h / 6.0 * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq);
      const Eigen::VectorXd ddq = accel(t + h, x);
      r.peak_wrench = std::max(r.peak_wrench, fixedRootInverseDynamics(flex, ws, x.q, x.dq, ddq, m.gravity).head(k).norm());
    }
    r.end_error = error();
    return r;
  };
  const Result pd = regulate(false, 1.0), pd_half = regulate(false, 0.5);
  const Result rns = regulate(true, 1.0), rns_half = regulate(true, 0.5);
  EXPECT_GT(pd.peak_wrench, 1.0);                   // a few N m: K_p of 30 N m/rad on errors of 0.05 rad
  EXPECT_NEAR(pd.peak_wrench / pd_half.peak_wrench, 2.0, 0.2);  // first order in the error
  EXPECT_LT(rns.peak_wrench, 0.1 * pd.peak_wrench);  // 5 % here: the second-order rest at 0.12 rad
  EXPECT_NEAR(rns.peak_wrench / rns_half.peak_wrench, 4.0, 0.4);  // second order
  EXPECT_LT(pd.end_error, 0.5 * pd.start_error);
  EXPECT_LT(rns.end_error, 0.8 * rns.start_error);
}

// A trajectory CSV as the driven motion: the mission's spline written as samples (q, dq every
// 5 ms) is one cubic per joint, which the CSV's C2 interpolant reproduces exactly (without ddq
// columns its acceleration at a sample is the parabola through three rates, exact for a cubic's
// quadratic rate), so the experiment gives the spline's peaks. A CSV not starting at the start configuration is
// refused.
TEST(ReactionlessControl, CsvMotionReproducesTheSpline) {
  const JustinFixture f("justin-left-arm-low-gain");
  Mission spline = f.mission;
  spline.control->duration_s = 0.7;  // the motion and a little settling, at a 1 ms step
  spline.control->step_s = 1e-3;
  spline.control->model_error_mass_fraction = 0.0;
  const int n = f.robot.numJoints();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
  for (const auto& [joint, value] : f.mission.start.joints) q0(*f.robot.findJoint(joint)) = value;
  Mission no_delay = spline;
  no_delay.control->motion_start_s = 0.0;
  const DrivenMotion motion(no_delay, f.robot, q0);
  std::ostringstream csv;
  csv.precision(17);
  csv << "t";
  for (const std::string& j : f.robot.jointNames()) csv << ",q." << j << ",dq." << j;
  csv << "\n";
  for (int i = 0; i <= 110; ++i) {
    Eigen::VectorXd q, dq, ddq;
    motion.at(0.005 * i, q, dq, ddq);
    csv << 0.005 * i;
    for (int j = 0; j < n; ++j) csv << "," << q(j) << "," << dq(j);
    csv << "\n";
  }
  test::TempDir tmp("csv_motion");
  Mission from_csv = spline;
  from_csv.control->motion.clear();
  from_csv.control->motion_csv_path = tmp.file("motion.csv", csv.str());
  const ControlExperiment a = runControlExperiment(spline, f.robot, 0.01);
  const ControlExperiment b = runControlExperiment(from_csv, f.robot, 0.01);
  ASSERT_EQ(a.runs.size(), 2u);
  ASSERT_EQ(b.runs.size(), 2u);
  EXPECT_EQ(a.phase_ends, b.phase_ends);
  for (std::size_t r = 0; r < 2; ++r)
    for (std::size_t p = 0; p < a.runs[r].phase_peak.size(); ++p)
      EXPECT_NEAR(a.runs[r].phase_peak[p], b.runs[r].phase_peak[p], 1e-6 * (1.0 + a.runs[r].phase_peak[p]));

  Mission bad = from_csv;
  bad.start.joints["left_j2"] = 0.6;  // the CSV starts left_j2 at 0.5236, but left_j2 compensates: fine
  EXPECT_NO_THROW(runControlExperiment(bad, f.robot, 0.01));
  bad = from_csv;
  bad.start.joints["right_j4"] = -0.3;  // a driven joint
  try {
    runControlExperiment(bad, f.robot, 0.01);
    ADD_FAILURE() << "a CSV that does not start at the start configuration was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("would jump"), std::string::npos) << e.what();
  }
}

// The paper's necessary condition: cond(H_bc) along the motion, warned about above the mission's
// bound. Set 1's torso columns give 11.3, set 2's arm alone about 1.2 (docs/justin.md).
TEST(ReactionlessControl, BadlyConditionedCouplingIsWarnedAbout) {
  JustinFixture f("justin-left-arm-torso");
  f.mission.control->duration_s = 0.4;  // through the acceleration phase, at a 2 ms step
  f.mission.control->step_s = 2e-3;
  f.mission.control->model_error_mass_fraction = 0.0;
  f.mission.control->condition_warning = 5.0;
  const ControlExperiment e = runControlExperiment(f.mission, f.robot, 0.01);
  ASSERT_EQ(e.warnings.size(), 1u);
  EXPECT_NE(e.warnings[0].find("cond(H_bc)"), std::string::npos) << e.warnings[0];
  EXPECT_GT(e.runs[1].condition_max, 5.0);
  f.mission.control->condition_warning = 100.0;
  EXPECT_TRUE(runControlExperiment(f.mission, f.robot, 0.01).warnings.empty());
}

TEST(ReactionlessControl, MissionKeysAreChecked) {
  const std::string dir = std::string(RNSPLAN_SOURCE_DIR) + "/missions/";
  nlohmann::json base = nlohmann::json::parse(std::ifstream(dir + "justin-left-arm.json"));
  const auto error = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json m = base;
    edit(m);
    try {
      const Mission mission = parseMissionJson(m, dir + "edited.json");
      const RobotModel robot = loadMissionRobot(mission);
      validateMissionAgainstRobot(mission, robot);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error([](nlohmann::json& m) { m["base"]["flexible"]["coordinates"][0] = "rol"; }).find("did you mean \"roll\""),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m["base"]["flexible"]["stiffness"] = {1.0}; }).find("/base/flexible/stiffness"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m.erase("base"); }).find("needs a flexible base"), std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m["base"]["flexible"]["stiffness"][1] = 0.0; }).find("would fall"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m["control"]["gains"]["kp"].erase("left_j3"); }).find("no P gain for joint \"left_j3\""),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m["control"]["compensators"].push_back("right_j2"); }).find("driven or compensating"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m["control"]["duration_s"] = 0.5; }).find("ends before the motion"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m["control"]["compensating_feedback"] = "null"; }).find("/control/compensating_feedback"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& m) { m["control"]["return_s"] = -0.1; }).find("/control/return_s"), std::string::npos);
  EXPECT_EQ(error([](nlohmann::json& m) { m["control"]["compensating_feedback"] = "pd"; }), "no error");
  EXPECT_NE(error([](nlohmann::json& m) { m["control"]["wobble"] = 1; }).find("unknown key \"wobble\""), std::string::npos);
  EXPECT_EQ(error([](nlohmann::json&) {}), "no error");
}

// The CLI end to end on the low-gain experiment: three CSVs with the documented columns and a
// report whose ratios are those of its phase peaks; plan refuses the mission (it has no tasks).
TEST(ControlCli, WritesTheThreeRunsAndTheRatios) {
  test::TempDir tmp("control");
  const std::string mission = std::string(RNSPLAN_SOURCE_DIR) + "/missions/justin-left-arm-low-gain.json";
  // The mission through the end of its motion at a 1 ms step (fast enough under the sanitizers).
  nlohmann::json shorter = nlohmann::json::parse(std::ifstream(mission));
  shorter["robot"]["urdf"] = std::string(RNSPLAN_SOURCE_DIR) + "/robots/justin/justin.urdf";
  shorter["control"]["duration_s"] = 0.7;
  shorter["control"]["step_s"] = 1e-3;
  shorter["output"]["dt"] = 0.01;
  const test::CliRun run = test::runCli("control " + tmp.file("short.json", shorter.dump()) + " -o " + tmp.path().string());
  ASSERT_EQ(run.exit_code, 0) << run.output();
  EXPECT_NE(run.out.find("natural frequency 4 Hz"), std::string::npos) << run.out;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(tmp.path() / "report.json"));
  ASSERT_EQ(report["runs"].size(), 3u);
  const double p0 = report["runs"][0]["phase_peak_reaction"][0], p1 = report["runs"][1]["phase_peak_reaction"][0];
  EXPECT_NEAR(report["reaction_ratio"].get<double>(), p1 / p0, 1e-12);
  EXPECT_LT(report["reaction_ratio"].get<double>(), 0.1);
  EXPECT_EQ(report["compensating_feedback"], "rns");  // the default, which the mission leaves out
  for (const char* file : {"uncompensated.csv", "compensated.csv", "model-error.csv"}) {
    std::ifstream in(tmp.path() / file);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("t,deflection.pitch,deflection.roll,reaction.pitch,reaction.roll,error.driven,", 0), 0u)
        << header;
  }
  const test::CliRun plan = test::runCli("plan " + mission + " -o " + tmp.path().string() + "/plan");
  EXPECT_EQ(plan.exit_code, 2);
  EXPECT_NE(plan.err.find("rnsplan control"), std::string::npos) << plan.err;

  // regress runs `control` for it and checks the ratio: a bound below the measured one fails.
  nlohmann::json strict = shorter;
  strict["control"]["duration_s"] = 0.65;  // just past the motion
  strict["control"]["phases_s"] = {0.35};
  strict["control"]["model_error"]["mass_fraction"] = 0.0;
  strict["expect"] = {{"reaction_ratio_max", 0.001}};
  const std::string strict_file = tmp.file("strict.json", strict.dump());
  const test::CliRun regress = test::runCli("regress " + strict_file + " -o " + tmp.path().string() + "/runs");
  EXPECT_EQ(regress.exit_code, 1) << regress.output();
  EXPECT_NE(regress.out.find("reaction_ratio_max: "), std::string::npos) << regress.output();

  // regress --bench runs it once per seed; a control run has no planning time, attitude error or
  // plan duration: the table says "-" and the JSON null, not 0 or nan.
  nlohmann::json unbounded = shorter;
  unbounded.erase("expect");
  const std::string bench_file = tmp.file("bench.json", unbounded.dump());
  const std::string figures = tmp.path().string() + "/figures.json";
  const test::CliRun bench = test::runCli("regress " + bench_file + " --bench 2 --bench-json " + figures + " -o " +
                                          tmp.path().string() + "/bench");
  ASSERT_EQ(bench.exit_code, 0) << bench.output();
  const std::size_t row = bench.out.rfind(shorter["name"].get<std::string>());
  ASSERT_NE(row, std::string::npos) << bench.out;
  std::istringstream cells(bench.out.substr(row, bench.out.find('\n', row) - row));
  std::vector<std::string> words{std::istream_iterator<std::string>(cells), std::istream_iterator<std::string>()};
  ASSERT_EQ(words.size(), 7u) << bench.out;  // name, "2/2", "(100%)", four figures
  EXPECT_EQ(words[1], "2/2");
  for (std::size_t k = 3; k < 7; ++k) EXPECT_EQ(words[k], "-") << bench.out;
  const nlohmann::json json = nlohmann::json::parse(std::ifstream(figures));
  EXPECT_TRUE(json["missions"][0]["planning_time_s_median"].is_null()) << json.dump(2);
  EXPECT_TRUE(json["missions"][0]["duration_s_median"].is_null()) << json.dump(2);
}

}  // namespace
}  // namespace rnsplan
