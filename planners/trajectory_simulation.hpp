// Independent check of a trajectory (`rnsplan simulate`): the joint torques the trajectory
// needs are found by free-floating inverse dynamics, then the full free-floating forward
// dynamics (base and every joint, wheels included) is integrated under those torques (plus a
// joint servo that only corrects integration error, see (d)) from the mission's start state,
// and the outcome is measured against the mission's limits: base attitude error, momentum
// residual, the CSV's predicted base pose, joint tracking, task errors at the task ends,
// clearance along the simulated motion.
//
// Independence: nothing here uses the planner's propagation (rns_system, rns_planner, the RNS
// projector or the kinematic attitude formula w0 = -Hw^-1 Hbar dq); only the rigid-body
// dynamics of src/dynamics (RNEA, CRBA, forwardDynamics, RK4) and the collision queries.
//
// Method.
// (a) Reference motion: the samples' C2 interpolant (trajectory/sample_interpolation.hpp): on
//     each sample interval the quintic Hermite through (q, dq) at both samples and an
//     acceleration at each sample that both of its intervals share (the parabola through the
//     neighbouring rates). It reproduces the CSV's q and dq exactly at every sample and its
//     acceleration is continuous, so the torques of (b) have no steps at the samples (the
//     former cubic Hermite's acceleration jumped at every sample: wheel torques up to 1.15 x the
//     written ones there). The planner verifies its samples along the same interpolant, so a
//     disagreement between the two is physics, not interpolation.
// (b) Torques: at (q, dq, ddq) of the reference and zero momentum, nu0 = -Hb^-1 Hbm dq, the
//     base rows of [H][dnu0; ddq] + C = [0; tau] give Hb dnu0 = -Hbm ddq - C_b and RNEA the
//     joint rows tau (Featherstone 2008, sec. 9.3; Yoshida & Nenchev, Space Robotics, 2014).
// (c) Integration: stepFreeFloating (RK4) at a fixed step h <= min(interval / 10, 1 ms) that
//     divides every sample interval; the torque is held constant over each step at the value
//     of (b) at the step's midpoint (a zero-order hold at the integrator step, sampled at the
//     midpoint: second order in h; steps never straddle a sample).
//     Torques only at the samples (ddq by central differences of dq, torque interpolated
//     linearly) were tried and rejected: on planar3-reach they track the file to 3.5e-4 rad
//     only and show a spurious 3.8e-6 rad attitude error, against 1.4e-6 rad and 2.6e-8 rad
//     here (open loop, 1 ms).
// (d) Servo: a replay of torques alone is open-loop unstable for brisk motions (a free chain
//     has no restoring force; on a 2 rad/s joint loop of servicer7 the O(h^2) step error grows
//     about e^(4.4 t), to 3e-3 rad in 6 s), and then the simulated base reacts to a path that
//     is not the file's. A joint servo, as on the real arm, adds Mbar (w^2 e + 2 w e') to tau
//     (e = q_ref - q at the step's start, Mbar the zero-momentum joint-space inertia): it only
//     corrects the step error (its torque is ~1e-5 of tau on rnsplan's trajectories), and being
//     internal it changes neither momentum nor the physics of the base reaction. Servo off
//     (w = 0) gives the pure replay of (b).
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "collision/collision_query.hpp"
#include "mission/mission.hpp"
#include "model/robot_model.hpp"
#include "trajectory/csv_reader.hpp"

namespace rnsplan {

struct SimulationOptions {
  static constexpr double kDefaultServoBandwidth = 10.0;  // rad/s
  // Largest integrator step, s, > 0; 0 means min(sample interval / 10, 1 ms).
  double step_s = 0.0;
  // Natural frequency of the joint servo, rad/s; 0 replays the inverse-dynamics torques open
  // loop. Needs w h << 1 (h the step).
  double servo_bandwidth_rad_s = kDefaultServoBandwidth;
};

// The simulated goal error of one task at its end.
struct SimulatedTask {
  std::string name;
  double time_s = 0.0;  // trajectory time of the evaluation
  bool link_goal = false;
  bool has_orientation = false;     // link goal with rpy
  double position_error_m = 0.0;    // link goals: |p_IF - xyz|
  double orientation_error_rad = 0.0;  // link goals with rpy: angle of R_goal^T R_IF
  double joint_error_rad = 0.0;     // joint goals: max |q_j - goal_j| over the named joints
};

// One limit of the mission against the simulated value.
struct LimitCheck {
  std::string what;    // e.g. "attitude error max", "task \"stow\" joint error"
  std::string limit_source;  // the mission key, e.g. "reaction.attitude_tolerance_rad"
  double value = 0.0, limit = 0.0;
  bool at_most = true;  // the value must be <= limit (else >= limit)
  bool passed = true;
};

struct SimulationReport {
  std::size_t samples = 0;
  double duration_s = 0.0;
  double step_s = 0.0;       // largest integrator step used
  std::size_t steps = 0;     // integrator steps taken

  // Rotation angle of the simulated base attitude from the start attitude, over every step.
  double attitude_error_rad_max = 0.0, attitude_error_rad_final = 0.0;
  // Simulated base pose at the final sample, inertial frame.
  Eigen::Quaterniond q_IB_final = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_IB_final = Eigen::Vector3d::Zero();
  // Total momentum in the inertial frame (exactly zero at the start), max over every step:
  // |P| (N s), |L| about the inertial origin (N m s), and relative: max of |P| / P_scale and
  // |L| / L_scale, the scales being the largest sums over the bodies of |p_i| and of |L_i|
  // (angular about the system CoM): the momenta that must cancel for the total to vanish.
  double momentum_linear_max = 0.0, momentum_angular_max = 0.0, momentum_relative_max = 0.0;
  // Predicted (CSV) against simulated base pose over the samples; only with base columns.
  bool has_base_prediction = false;
  double base_position_prediction_error_m_max = 0.0;
  double base_attitude_prediction_error_rad_max = 0.0;
  // Joint tracking over the samples: max |q_sim - q_csv| (rad or m), max |dq_sim - dq_csv|.
  double tracking_error_max = 0.0, tracking_rate_error_max = 0.0;
  std::string tracking_error_joint;
  // The servo: its bandwidth (0: open loop), its largest torque |tau_servo|_inf (N m, N) and
  // that relative to the largest inverse-dynamics torque: small when the replay is faithful.
  double servo_bandwidth_rad_s = 0.0;
  double servo_torque_max = 0.0, servo_torque_relative = 0.0;
  // Peak |tau_j| / effort limit over the integrator steps (joints with an effort limit).
  double torque_fraction_max = 0.0;
  std::string torque_fraction_joint;
  // The trajectory's own samples against the limits, measured as `plan` measures them before it
  // calls a task solved (trajectory/sample_limits.hpp): the largest distance of a q outside
  // [lower, upper] (rad or m), the largest |dq| / velocity limit (x limits.joint_velocity_scale
  // for arm joints; wheels at their own limit), each interval's mean acceleration against
  // limits.joint_acceleration_rad_s2 and the interpolant's largest jerk against
  // limits.joint_jerk_rad_s3 (arm joints; a check only where the mission sets the jerk limit),
  // the joint forces at each sample (inverse dynamics under the interpolant's acceleration
  // there) against every URDF effort limit; the wheels' speed and torque fractions, the same
  // figures for the mission's wheels only (the torque peaks along the interpolant between
  // samples are in torque_fraction_max).
  double joint_position_excess_max = 0.0;
  std::string joint_position_excess_joint;
  double joint_velocity_fraction_max = 0.0;
  std::string joint_velocity_fraction_joint;
  double joint_acceleration_fraction_max = 0.0;
  std::string joint_acceleration_fraction_joint;
  double joint_jerk_fraction_max = 0.0;
  std::string joint_jerk_fraction_joint;
  double joint_effort_fraction_max = 0.0;
  std::string joint_effort_fraction_joint;
  double wheel_speed_fraction_max = 0.0, wheel_torque_fraction_max = 0.0;
  std::string wheel_speed_fraction_wheel, wheel_torque_fraction_wheel;
  // Minimum clearance over the samples (simulated base pose), m; +infinity without pairs.
  double clearance_m_min = std::numeric_limits<double>::infinity();
  double clearance_time_s = 0.0;
  CollisionPair clearance_pair;

  // The simulated motion at the CSV's sample times: q, dq, base pose, base twist (v_B, w_B, base
  // frame): what sensors on the real robot would record (`simulate --record`, `identify`).
  Trajectory record;

  // From the trajectory's task spans; without them only the last task, at the final sample.
  bool task_spans = false;
  std::vector<SimulatedTask> tasks;
  std::vector<LimitCheck> checks;

  bool withinLimits() const;
};

// Checks task spans (trajectory.json's "tasks") against the mission and the trajectory: the
// mission's task names in order (all, or the first ones: the solved part of an unsolved plan),
// ends within the trajectory's time. Throws InputError naming source.
void checkTaskSpans(const Mission& mission, const Trajectory& trajectory, const std::vector<TaskSpan>& spans,
                    const std::string& source);

// Simulates file.trajectory (task ends from trajectory.tasks when not empty) for the mission;
// model and world are the mission's (loadMissionScene). The first sample must be the mission's
// start state (joints within 1e-6 of start.joints, at rest within 1e-6): InputError naming
// source otherwise.
SimulationReport simulateTrajectory(const Mission& mission, const RobotModel& model, const CollisionWorld& world,
                                    const TrajectoryFile& file, const std::string& source,
                                    const SimulationOptions& options = {});

// The report as JSON: every field above, "checks" as a list, "within_limits".
nlohmann::json simulationReportJson(const SimulationReport& report);

}  // namespace rnsplan
