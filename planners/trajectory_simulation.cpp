// Trajectory simulation: inverse dynamics along the samples' C2 interpolant, RK4 forward
// dynamics under the resulting torques, measurement (see trajectory_simulation.hpp).
#include "planners/trajectory_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rnea.hpp"
#include "model/errors.hpp"
#include "trajectory/sample_limits.hpp"

namespace rnsplan {
namespace {

// Default integrator step: at most this long, and at least ten steps per sample interval.
constexpr double kDefaultMaxStep = 1e-3;
constexpr int kMinStepsPerInterval = 10;
// Most integrator steps one simulation takes (1e7 RK4 steps of a 7-joint arm: minutes). A 1e9 s
// gap between two rows, or --step 1e-300, is refused before integrating.
constexpr double kMaxSteps = 1e7;

// Largest integrator step in a sample interval of this length.
double maxStep(const SimulationOptions& options, double interval) {
  return options.step_s > 0.0 ? options.step_s : std::min(kDefaultMaxStep, interval / kMinStepsPerInterval);
}

// The first sample must be the mission's start state to this tolerance (rad, m; rad/s, m/s).
constexpr double kStartTolerance = 1e-6;
// Task ends may lie this far past the last sample (the planner rounds the sample count).
constexpr double kSpanEndSlack = 1e-6;
// Allowance of the limit checks on the samples for the CSV's decimal rounding (12 digits).
constexpr double kCsvRoundingSlack = 1e-9;
// The same for the jerk, whose quintic coefficients take q's rounding over dt^3: 12 digits of
// q ~ 1 rad at dt = 0.01 s move it by ~1e-4 rad/s^3 (3e-5 of a 2 rad/s^3 limit measured).
constexpr double kJerkRoundingSlack = 1e-3;

double rotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.inverse() * b).angle();
}

// " (name)", or nothing for an empty name.
std::string joinedName(const std::string& name) { return name.empty() ? "" : " (" + name + ")"; }

std::string numberText(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

class Simulator {
 public:
  Simulator(const Mission& mission, const RobotModel& model, const CollisionWorld& world, const TrajectoryFile& file,
            const SimulationOptions& options)
      : mission_(mission), model_(model), world_(world), file_(file), motion_(file.trajectory.samples),
        options_(options), ws_(model), cws_(world),
        zero_(Eigen::VectorXd::Zero(model.numJoints())), is_wheel_(model.numJoints(), false) {
    for (const std::string& name : mission.robot.reaction_wheels) {
      wheels_.push_back(*model.findJoint(name));  // validated with the mission
      is_wheel_[wheels_.back()] = true;
    }
  }

  SimulationReport run(const FreeFloatingState& start);

 private:
  void step(std::size_t interval, double t, double h);
  void measureSample(const TrajectorySample& s);
  void measureSampleLimits();
  void evaluateTask(std::size_t task, double t);
  void addChecks();

  const Mission& mission_;
  const RobotModel& model_;
  const CollisionWorld& world_;
  const TrajectoryFile& file_;
  const SampleInterpolant motion_;  // the motion between the file's samples
  SimulationOptions options_;
  Workspace ws_;
  CollisionWorkspace cws_;
  FreeFloatingState x_;
  Eigen::Quaterniond q_IB_start_;
  Eigen::VectorXd q_ref_, dq_ref_, ddq_ref_, tau_;
  Eigen::VectorXd zero_;  // n zeros
  std::vector<int> wheels_;     // the mission's reaction wheels, joint indices
  std::vector<bool> is_wheel_;  // per joint
  double linear_scale_ = 0.0, angular_scale_ = 0.0;
  double feedforward_max_ = 0.0;
  SimulationReport r_;
};

void Simulator::step(std::size_t interval, double t, double h) {
  motion_.evaluate(interval, t + 0.5 * h, q_ref_, dq_ref_, ddq_ref_);
  zeroMomentumInverseDynamics(model_, ws_, q_ref_, dq_ref_, ddq_ref_, tau_);
  feedforward_max_ = std::max(feedforward_max_, tau_.lpNorm<Eigen::Infinity>());
  const double w = options_.servo_bandwidth_rad_s;
  if (w > 0.0) {
    // Joint servo on the error at the step's start, through the joint-space inertia of the
    // free-floating system under zero momentum, Hm - Hbm^T Hb^-1 Hbm (Umetani & Yoshida
    // 1989): the error then obeys e'' + 2 w e' + w^2 e ~ 0 (critically damped).
    motion_.evaluate(interval, t, q_ref_, dq_ref_, ddq_ref_);
    const Eigen::VectorXd e = w * w * (q_ref_ - x_.q) + 2.0 * w * (dq_ref_ - x_.dq);
    const int n = model_.numJoints();
    crba(model_, ws_, x_.q);
    ws_.Hb_ldlt.compute(ws_.Hb);
    const Eigen::VectorXd servo =
        ws_.H.bottomRightCorner(n, n) * e - ws_.Hbm.transpose() * ws_.Hb_ldlt.solve(ws_.Hbm * e);
    r_.servo_torque_max = std::max(r_.servo_torque_max, servo.lpNorm<Eigen::Infinity>());
    tau_ += servo;
  }
  for (int j = 0; j < model_.numJoints(); ++j) {
    const double effort = model_.jointBody(j).effort_limit;
    if (effort > 0.0 && std::abs(tau_(j)) / effort > r_.torque_fraction_max) {
      r_.torque_fraction_max = std::abs(tau_(j)) / effort;
      r_.torque_fraction_joint = model_.jointName(j);
    }
  }
  stepFreeFloating(model_, ws_, x_, tau_, h);
  ++r_.steps;
  r_.step_s = std::max(r_.step_s, h);

  r_.attitude_error_rad_max = std::max(r_.attitude_error_rad_max, rotationAngle(q_IB_start_, x_.q_IB));
  // The bias pass of RNEA leaves every body's velocity in ws.v and inertia in ws.body_inertia.
  rnea(model_, ws_, x_.q, x_.nu0, x_.dq, Vector6d::Zero(), zero_);
  baseInertiaRows(model_, ws_);
  const Vector6d mu = momentumInInertialFrame(x_.basePose(), totalMomentum(ws_, x_.nu0, x_.dq));
  r_.momentum_linear_max = std::max(r_.momentum_linear_max, mu.head<3>().norm());
  r_.momentum_angular_max = std::max(r_.momentum_angular_max, mu.tail<3>().norm());
  // Scale: the momenta that cancel, body by body (linear, and angular about the system CoM).
  double linear = 0.0, angular = 0.0;
  for (int i = 0; i < model_.numBodies(); ++i) {
    const Vector6d body = ws_.body_inertia[i] * ws_.v[i];
    const Eigen::Vector3d p = body.head<3>();
    linear += p.norm();
    angular += (body.tail<3>() - ws_.com.cross(p)).norm();
  }
  linear_scale_ = std::max(linear_scale_, linear);
  angular_scale_ = std::max(angular_scale_, angular);
}

void Simulator::measureSampleLimits() {
  SampleLimitSpec spec;
  spec.is_wheel = is_wheel_;
  spec.velocity_scale = mission_.limits.joint_velocity_scale;
  spec.acceleration = mission_.limits.joint_acceleration_rad_s2;
  spec.jerk = mission_.limits.joint_jerk_rad_s3;
  const std::vector<TrajectorySample>& S = file_.trajectory.samples;
  const SampleLimits l = rnsplan::measureSampleLimits(model_, ws_, spec, motion_, 0, S.size() - 1);
  const auto name = [&](const LimitPeak& p) { return p.joint >= 0 ? model_.jointName(p.joint) : std::string(); };
  r_.joint_position_excess_max = l.position_excess.value, r_.joint_position_excess_joint = name(l.position_excess);
  r_.joint_velocity_fraction_max = l.velocity_fraction.value, r_.joint_velocity_fraction_joint = name(l.velocity_fraction);
  r_.joint_acceleration_fraction_max = l.acceleration_fraction.value;
  r_.joint_acceleration_fraction_joint = name(l.acceleration_fraction);
  r_.joint_jerk_fraction_max = l.jerk_fraction.value, r_.joint_jerk_fraction_joint = name(l.jerk_fraction);
  r_.joint_effort_fraction_max = l.effort_fraction.value, r_.joint_effort_fraction_joint = name(l.effort_fraction);
  r_.wheel_speed_fraction_max = l.wheel_speed_fraction.value, r_.wheel_speed_fraction_wheel = name(l.wheel_speed_fraction);
  r_.wheel_torque_fraction_max = l.wheel_torque_fraction.value;
  r_.wheel_torque_fraction_wheel = name(l.wheel_torque_fraction);
}

void Simulator::measureSample(const TrajectorySample& s) {
  TrajectorySample recorded{s.t, x_.q, x_.dq, x_.q_IB, x_.p_IB, x_.nu0.head<3>(), x_.nu0.tail<3>(), {}};  // no ddq: a record has none
  r_.record.samples.push_back(std::move(recorded));
  const Eigen::VectorXd dev = (x_.q - s.q).cwiseAbs();
  Eigen::Index worst = 0;
  if (dev.size() > 0 && dev.maxCoeff(&worst) > r_.tracking_error_max) {
    r_.tracking_error_max = dev(worst);
    r_.tracking_error_joint = model_.jointName(static_cast<int>(worst));
  }
  if (dev.size() > 0) r_.tracking_rate_error_max = std::max(r_.tracking_rate_error_max, (x_.dq - s.dq).cwiseAbs().maxCoeff());
  if (file_.has_base_pose) {
    r_.base_position_prediction_error_m_max = std::max(r_.base_position_prediction_error_m_max, (x_.p_IB - s.p_IB).norm());
    r_.base_attitude_prediction_error_rad_max =
        std::max(r_.base_attitude_prediction_error_rad_max, rotationAngle(s.q_IB, x_.q_IB));
  }
  ClearanceResult near;
  const double d = clearance(world_, cws_, x_.basePose(), x_.q, ClearanceRequest{}, near);
  if (d < r_.clearance_m_min) {
    r_.clearance_m_min = d;
    r_.clearance_time_s = s.t;
    r_.clearance_pair = near.pair;
  }
}

void Simulator::evaluateTask(std::size_t task, double t) {
  const Mission::Task& mt = mission_.tasks[task];
  SimulatedTask st;
  st.name = mt.name;
  st.time_s = t;
  forwardKinematics(model_, ws_, x_.q);
  if (const auto* goal = std::get_if<Mission::LinkGoal>(&mt.goal)) {
    st.link_goal = true;
    const Eigen::Isometry3d X_IF = x_.basePose() * framePoseInBase(model_, ws_, *model_.findFrame(goal->link));
    st.position_error_m = (X_IF.translation() - goal->xyz).norm();
    if (goal->rpy) {
      st.has_orientation = true;
      const Eigen::Matrix3d R_goal = poseToIsometry(Eigen::Vector3d::Zero(), *goal->rpy).linear();
      st.orientation_error_rad = Eigen::AngleAxisd(R_goal.transpose() * X_IF.linear()).angle();
    }
  } else {
    for (const auto& [name, value] : std::get<Mission::JointGoal>(mt.goal).joints)
      st.joint_error_rad = std::max(st.joint_error_rad, std::abs(x_.q(*model_.findJoint(name)) - value));
  }
  r_.tasks.push_back(st);
}

void Simulator::addChecks() {
  const auto add = [&](std::string what, std::string source, double value, double limit, bool at_most) {
    LimitCheck c{std::move(what), std::move(source), value, limit, at_most, at_most ? value <= limit : value >= limit};
    r_.checks.push_back(std::move(c));
  };
  const Mission::Expect& e = mission_.expect;
  add("attitude error max", "reaction.attitude_tolerance_rad", r_.attitude_error_rad_max,
      mission_.reaction.attitude_tolerance_rad, true);
  if (e.attitude_error_rad_max) add("attitude error max", "expect.attitude_error_rad_max", r_.attitude_error_rad_max, *e.attitude_error_rad_max, true);
  if (std::isfinite(r_.clearance_m_min)) {
    add("clearance min", "robot.padding_m", r_.clearance_m_min, mission_.robot.padding_m, false);
    if (e.clearance_m_min) add("clearance min", "expect.clearance_m_min", r_.clearance_m_min, *e.clearance_m_min, false);
  }
  // The CSV's 12 significant digits round a sample at a limit by up to ~1e-12 of it.
  add("joint position beyond the URDF limits" + joinedName(r_.joint_position_excess_joint), "<limit lower/upper>",
      r_.joint_position_excess_max, kCsvRoundingSlack, true);
  add("joint speed fraction max" + joinedName(r_.joint_velocity_fraction_joint),
      "<limit velocity> x limits.joint_velocity_scale", r_.joint_velocity_fraction_max, 1.0 + kCsvRoundingSlack, true);
  add("joint acceleration fraction max" + joinedName(r_.joint_acceleration_fraction_joint),
      "limits.joint_acceleration_rad_s2", r_.joint_acceleration_fraction_max, 1.0 + kCsvRoundingSlack, true);
  add("joint effort fraction max" + joinedName(r_.joint_effort_fraction_joint), "<limit effort>",
      r_.joint_effort_fraction_max, 1.0 + kCsvRoundingSlack, true);
  if (mission_.limits.jerk_explicit)
    add("joint jerk fraction max" + joinedName(r_.joint_jerk_fraction_joint), "limits.joint_jerk_rad_s3",
        r_.joint_jerk_fraction_max, 1.0 + kJerkRoundingSlack, true);
  if (!wheels_.empty()) {
    const std::string speed = "wheel speed fraction max" + joinedName(r_.wheel_speed_fraction_wheel);
    const std::string torque = "wheel torque fraction max" + joinedName(r_.wheel_torque_fraction_wheel);
    if (e.wheel_speed_fraction_max)
      add(speed, "expect.wheel_speed_fraction_max", r_.wheel_speed_fraction_max, *e.wheel_speed_fraction_max, true);
    if (e.wheel_torque_fraction_max)
      add(torque, "expect.wheel_torque_fraction_max", r_.wheel_torque_fraction_max, *e.wheel_torque_fraction_max, true);
  }
  double position_max = 0.0, orientation_max = 0.0;
  for (const SimulatedTask& st : r_.tasks) {
    const Mission::Tolerance& tol =
        std::find_if(mission_.tasks.begin(), mission_.tasks.end(), [&](const Mission::Task& t) { return t.name == st.name; })
            ->tolerance;
    const std::string task = "task \"" + st.name + "\" ";
    if (st.link_goal) {
      add(task + "position error", "tolerance.position_m", st.position_error_m, tol.position_m, true);
      if (st.has_orientation)
        add(task + "orientation error", "tolerance.orientation_rad", st.orientation_error_rad, tol.orientation_rad, true);
      position_max = std::max(position_max, st.position_error_m);
      orientation_max = std::max(orientation_max, st.orientation_error_rad);
    } else {
      add(task + "joint error", "tolerance.joint_rad", st.joint_error_rad, tol.joint_rad, true);
    }
  }
  if (e.task_position_error_m_max) add("task position error max", "expect.task_position_error_m_max", position_max, *e.task_position_error_m_max, true);
  if (e.task_orientation_error_rad_max)
    add("task orientation error max", "expect.task_orientation_error_rad_max", orientation_max, *e.task_orientation_error_rad_max, true);
}

SimulationReport Simulator::run(const FreeFloatingState& start) {
  const std::vector<TrajectorySample>& S = file_.trajectory.samples;
  const std::vector<TaskSpan>& spans = file_.trajectory.tasks;
  x_ = start;
  q_IB_start_ = start.q_IB;
  r_.samples = S.size();
  r_.record.joint_names = file_.trajectory.joint_names;
  r_.record.dt = file_.trajectory.dt;
  r_.servo_bandwidth_rad_s = options_.servo_bandwidth_rad_s;
  r_.duration_s = S.back().t - S.front().t;
  r_.has_base_prediction = file_.has_base_pose;
  r_.task_spans = !spans.empty();
  measureSample(S.front());

  // Task ends inside the trajectory, in order; without spans, the last task at the final sample.
  std::vector<std::pair<double, std::size_t>> ends;
  for (std::size_t i = 0; i < spans.size(); ++i) ends.emplace_back(std::clamp(spans[i].end, S.front().t, S.back().t), i);
  if (spans.empty()) ends.emplace_back(S.back().t, mission_.tasks.size() - 1);
  std::size_t next_end = 0;
  while (next_end < ends.size() && ends[next_end].first <= S.front().t) evaluateTask(ends[next_end++].second, S.front().t);

  for (std::size_t k = 0; k + 1 < S.size(); ++k) {
    const TrajectorySample &a = S[k], &b = S[k + 1];
    const double interval = b.t - a.t;
    const double max_step = maxStep(options_, interval);
    double t = a.t;
    // Segments end at task ends inside the interval and at its end.
    while (t < b.t) {
      const bool at_task_end = next_end < ends.size() && ends[next_end].first < b.t;
      const double stop = at_task_end ? ends[next_end].first : b.t;
      const double length = stop - t;
      if (length > 0.0) {
        const auto m = static_cast<std::size_t>(std::max(1.0, std::ceil(length / max_step - 1e-9)));
        for (std::size_t i = 0; i < m; ++i) step(k + 1, t + static_cast<double>(i) * (length / m), length / m);
      }
      t = stop;
      if (at_task_end) evaluateTask(ends[next_end++].second, stop);
    }
    measureSample(b);
    while (next_end < ends.size() && ends[next_end].first <= b.t) evaluateTask(ends[next_end++].second, b.t);
  }
  measureSampleLimits();
  r_.attitude_error_rad_final = rotationAngle(q_IB_start_, x_.q_IB);
  r_.q_IB_final = x_.q_IB;
  r_.p_IB_final = x_.p_IB;
  r_.servo_torque_relative = feedforward_max_ > 0.0 ? r_.servo_torque_max / feedforward_max_ : 0.0;
  r_.momentum_relative_max = std::max(linear_scale_ > 0.0 ? r_.momentum_linear_max / linear_scale_ : 0.0,
                                      angular_scale_ > 0.0 ? r_.momentum_angular_max / angular_scale_ : 0.0);
  addChecks();
  return r_;
}

}  // namespace

bool SimulationReport::withinLimits() const {
  return std::all_of(checks.begin(), checks.end(), [](const LimitCheck& c) { return c.passed; });
}

void checkTaskSpans(const Mission& mission, const Trajectory& trajectory, const std::vector<TaskSpan>& spans,
                    const std::string& source) {
  std::vector<std::string> expected, found;
  for (const Mission::Task& t : mission.tasks) expected.push_back(t.name);
  for (const TaskSpan& s : spans) found.push_back(s.name);
  // A plan whose later task failed writes the tasks solved before it: a leading part.
  if (found.empty() || found.size() > expected.size() || !std::equal(found.begin(), found.end(), expected.begin()))
    throw InputError(source, "/tasks", "the task names (" + joinNames(found) + ") are not the mission's tasks (" +
                                           joinNames(expected) + ", in this order) or their first ones: is it the "
                                           "trajectory of " + mission.source + "?");
  const double t_end = trajectory.samples.back().t;
  for (std::size_t i = 0; i < spans.size(); ++i)
    if (spans[i].end > t_end + kSpanEndSlack || spans[i].start < trajectory.samples.front().t - kSpanEndSlack)
      throw InputError(source, "/tasks/" + std::to_string(i),
                       "task \"" + spans[i].name + "\" (" + numberText(spans[i].start) + " .. " +
                           numberText(spans[i].end) + " s) lies outside the trajectory's samples (" +
                           numberText(trajectory.samples.front().t) + " .. " + numberText(t_end) + " s)");
}

SimulationReport simulateTrajectory(const Mission& mission, const RobotModel& model, const CollisionWorld& world,
                                    const TrajectoryFile& file, const std::string& source,
                                    const SimulationOptions& options) {
  const Trajectory& tr = file.trajectory;
  if (tr.joint_names != model.jointNames())
    throw std::invalid_argument("simulateTrajectory: the trajectory's joints are not the model's, in model order");
  if (!(options.step_s >= 0.0) || !std::isfinite(options.step_s))
    throw std::invalid_argument("simulateTrajectory: step_s must be >= 0, got " + numberText(options.step_s));
  if (!(options.servo_bandwidth_rad_s >= 0.0) || !std::isfinite(options.servo_bandwidth_rad_s))
    throw std::invalid_argument("simulateTrajectory: servo_bandwidth_rad_s must be >= 0, got " +
                                numberText(options.servo_bandwidth_rad_s));
  // The steps run() takes, at most: each interval's, plus one segment per task end.
  double steps = static_cast<double>(mission.tasks.size());
  for (std::size_t k = 0; k + 1 < tr.samples.size(); ++k) {
    const double interval = tr.samples[k + 1].t - tr.samples[k].t;
    steps += std::ceil(interval / maxStep(options, interval));
  }
  if (steps > kMaxSteps)
    throw InputError(source, "", "simulating it needs " + numberText(static_cast<double>(steps)) +
                                     " integrator steps (" + numberText(tr.samples.back().t - tr.samples.front().t) +
                                     " s of samples); rnsplan takes at most " + numberText(kMaxSteps) +
                                     ": give a larger --step, or check the t column");

  FreeFloatingState start;
  start.q = Eigen::VectorXd::Zero(model.numJoints());
  for (const auto& [name, value] : mission.start.joints) start.q(*model.findJoint(name)) = value;
  start.dq = Eigen::VectorXd::Zero(model.numJoints());
  const Eigen::Isometry3d X_IB = poseToIsometry(mission.start.base_pose.xyz, mission.start.base_pose.rpy);
  start.q_IB = Eigen::Quaterniond(X_IB.linear());
  start.p_IB = X_IB.translation();

  const TrajectorySample& first = tr.samples.front();
  for (int j = 0; j < model.numJoints(); ++j) {
    if (std::abs(first.q(j) - start.q(j)) > kStartTolerance)
      throw InputError(source, "first sample, column q." + model.jointName(j),
                       numberText(first.q(j)) + " is not the mission's start value " + numberText(start.q(j)) +
                           " (start.joints of " + mission.source + "); a trajectory begins at the start state");
    if (std::abs(first.dq(j)) > kStartTolerance)
      throw InputError(source, "first sample, column dq." + model.jointName(j),
                       numberText(first.dq(j)) + " is not 0: missions start at rest");
  }
  return Simulator(mission, model, world, file, options).run(start);
}

nlohmann::json simulationReportJson(const SimulationReport& r) {
  using nlohmann::json;
  json j;
  j["within_limits"] = r.withinLimits();
  j["samples"] = r.samples;
  j["duration_s"] = r.duration_s;
  j["step_s"] = r.step_s;
  j["steps"] = r.steps;
  j["attitude_error_rad_max"] = r.attitude_error_rad_max;
  j["attitude_error_rad_final"] = r.attitude_error_rad_final;
  const Eigen::Quaterniond& q = r.q_IB_final;
  j["base_final"] = {{"xyz", {r.p_IB_final.x(), r.p_IB_final.y(), r.p_IB_final.z()}},
                     {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
  j["momentum_linear_max"] = r.momentum_linear_max;
  j["momentum_angular_max"] = r.momentum_angular_max;
  j["momentum_relative_max"] = r.momentum_relative_max;
  if (r.has_base_prediction) {
    j["base_position_prediction_error_m_max"] = r.base_position_prediction_error_m_max;
    j["base_attitude_prediction_error_rad_max"] = r.base_attitude_prediction_error_rad_max;
  }
  j["tracking_error_max"] = r.tracking_error_max;
  j["tracking_error_joint"] = r.tracking_error_joint;
  j["tracking_rate_error_max"] = r.tracking_rate_error_max;
  j["servo_bandwidth_rad_s"] = r.servo_bandwidth_rad_s;
  j["servo_torque_max"] = r.servo_torque_max;
  j["servo_torque_relative"] = r.servo_torque_relative;
  j["joint_position_excess_max"] = r.joint_position_excess_max;
  j["joint_position_excess_joint"] = r.joint_position_excess_joint;
  j["joint_velocity_fraction_max"] = r.joint_velocity_fraction_max;
  j["joint_velocity_fraction_joint"] = r.joint_velocity_fraction_joint;
  j["wheel_speed_fraction_max"] = r.wheel_speed_fraction_max;
  j["wheel_speed_fraction_wheel"] = r.wheel_speed_fraction_wheel;
  j["wheel_torque_fraction_max"] = r.wheel_torque_fraction_max;
  j["wheel_torque_fraction_wheel"] = r.wheel_torque_fraction_wheel;
  j["joint_acceleration_fraction_max"] = r.joint_acceleration_fraction_max;
  j["joint_acceleration_fraction_joint"] = r.joint_acceleration_fraction_joint;
  j["joint_jerk_fraction_max"] = r.joint_jerk_fraction_max;
  j["joint_jerk_fraction_joint"] = r.joint_jerk_fraction_joint;
  j["joint_effort_fraction_max"] = r.joint_effort_fraction_max;
  j["joint_effort_fraction_joint"] = r.joint_effort_fraction_joint;
  j["torque_fraction_max"] = r.torque_fraction_max;
  j["torque_fraction_joint"] = r.torque_fraction_joint;
  if (std::isfinite(r.clearance_m_min)) {
    j["clearance_m_min"] = r.clearance_m_min;
    j["clearance_time_s"] = r.clearance_time_s;
    j["clearance_pair"] = {r.clearance_pair.link, r.clearance_pair.other};
  }
  j["task_spans"] = r.task_spans;
  json tasks = json::array();
  for (const SimulatedTask& t : r.tasks) {
    json tj{{"name", t.name}, {"time_s", t.time_s}};
    if (t.link_goal) {
      tj["position_error_m"] = t.position_error_m;
      if (t.has_orientation) tj["orientation_error_rad"] = t.orientation_error_rad;
    } else {
      tj["joint_error_rad"] = t.joint_error_rad;
    }
    tasks.push_back(tj);
  }
  j["tasks"] = tasks;
  json checks = json::array();
  for (const LimitCheck& c : r.checks)
    checks.push_back({{"what", c.what}, {"limit_source", c.limit_source}, {"value", c.value}, {"limit", c.limit},
                      {"at_most", c.at_most}, {"passed", c.passed}});
  j["checks"] = checks;
  return j;
}

}  // namespace rnsplan
