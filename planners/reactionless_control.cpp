// The reactionless control law (Wimböck et al., IROS 2009, eqs. 7-11, 13-14) and the simulated
// experiment of `rnsplan control`.
#include "planners/reactionless_control.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics/crba.hpp"
#include "model/errors.hpp"
#include "model/limits.hpp"
#include "trajectory/csv_reader.hpp"

namespace rnsplan {
namespace {

FlexibleBaseSpec specOf(const Mission::FlexibleBase& base) {
  FlexibleBaseSpec spec;
  const std::vector<std::string>& names = baseCoordinateNames();
  for (std::size_t i = 0; i < base.coordinates.size(); ++i) {
    const auto c = std::find(names.begin(), names.end(), base.coordinates[i]) - names.begin();
    spec.springs.push_back({static_cast<BaseCoordinate>(c), base.stiffness[i], base.damping[i]});
  }
  return spec;
}

double norm(const Eigen::VectorXd& v, const std::vector<int>& joints, int k, const Eigen::VectorXd& ref) {
  double s = 0.0;
  for (int j : joints) s += std::pow(v(k + j) - ref(j), 2);
  return std::sqrt(s);
}

}  // namespace

ReactionlessController::ReactionlessController(const Mission& mission, const RobotModel& model, int k,
                                               const DrivenMotion& motion, bool compensate)
    : mission_(mission), model_(model), ws_(model), k_(k), n_(model.numJoints() - k), motion_(motion),
      compensate_(compensate) {
  kp_.resize(n_);
  for (int j = 0; j < n_; ++j) {
    const std::string& name = model.jointName(k + j);
    kp_(j) = mission.control->kp.at(name);
    const auto& comp = mission.control->compensators;
    (std::find(comp.begin(), comp.end(), name) != comp.end() ? compensating_ : driven_).push_back(j);
  }
}

double ReactionlessController::reactingWeight(double t) const {
  if (!mission_.control->rns_feedback) return 1.0;
  const double T = mission_.control->return_s;
  if (t < mission_.control->motion_start_s) return 1.0;  // holding the start against the model error
  if (!(T > 0.0)) return t < motion_.end() ? 0.0 : 1.0;
  const double s = std::clamp((t - motion_.end()) / T, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);  // smoothstep: the torque and its rate stay continuous
}

Eigen::VectorXd ReactionlessController::operator()(double t, const FlexibleState& x) {
  const int N = k_ + n_;
  Eigen::VectorXd q, dq, ddq;
  motion_.at(t, q, dq, ddq);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(N), dqd = Eigen::VectorXd::Zero(N), ddqd = Eigen::VectorXd::Zero(N);
  qd.tail(n_) = q;
  dqd.tail(n_) = dq;
  ddqd.tail(n_) = ddq;
  crba(model_, ws_, x.q);
  const Eigen::VectorXd inertia = ws_.H.diagonal().tail(N);  // H_jj, for K_d
  Eigen::VectorXd kd(n_);
  for (int j = 0; j < n_; ++j) {
    const auto given = mission_.control->kd.find(model_.jointName(k_ + j));
    kd(j) = given != mission_.control->kd.end()
                ? given->second
                : 2.0 * mission_.control->damping_ratio * std::sqrt(kp_(j) * inertia(k_ + j));
  }
  // The PD torque of joint j on its errors (the desired rate as filled in by then).
  const auto pd = [&](int j, const Eigen::VectorXd& rate) {
    return -kd(j) * (x.dq(k_ + j) - rate(k_ + j)) - kp_(j) * (x.q(k_ + j) - qd(k_ + j));
  };
  condition_ = 0.0;
  const bool project = compensate_ && mission_.control->rns_feedback;
  if (compensate_) {
    // zeta_c of (7) from the compensating PD torque tau_pd: the acceleration it would give with
    // the rest of the robot held, H_cc^-1 tau_pd. Kept: its reaction-null-space part, and its
    // reacting part with the weight w = reactingWeight(t); while w < 1, the damping of the
    // reacting velocity error R (dq_c - dq_c^d) (the base momentum the compensating joints should
    // not have) stands in for the rest, since it does not oppose the compensating motion.
    const Eigen::MatrixXd H = ws_.H.bottomRightCorner(N, N);
    const int m = static_cast<int>(compensating_.size());
    const NullSpaceTerm zeta = [&](const Eigen::VectorXd& rate, const Eigen::MatrixXd& R) {
      Eigen::MatrixXd H_cc(m, m);
      Eigen::VectorXd tau_c(m), rate_error(m), kd_c(m);
      for (int a = 0; a < m; ++a) {
        const int j = compensating_[a];
        tau_c(a) = pd(j, rate);
        rate_error(a) = x.dq(k_ + j) - rate(k_ + j);
        kd_c(a) = kd(j);
        for (int b = 0; b < m; ++b) H_cc(a, b) = H(k_ + j, k_ + compensating_[b]);
      }
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(H_cc);
      const Eigen::VectorXd z = ldlt.solve(tau_c);
      const Eigen::VectorXd damping = ldlt.solve(-kd_c.cwiseProduct(R * rate_error));
      const double w = reactingWeight(t);
      return Eigen::VectorXd(z - (1.0 - w) * (R * (z - damping)));
    };
    const Eigen::VectorXd ddq_c = compensatingAcceleration(model_, ws_, k_, x.q, dqd, ddqd, compensating_,
                                                           mission_.control->rns_rate, &condition_,
                                                           project ? zeta : NullSpaceTerm());
    for (int i = 0; i < m; ++i) ddqd(k_ + compensating_[i]) = ddq_c(i);
  }
  // (11), joint rows: feedforward by RNEA, then the PD on the joint errors (on the driven
  // joints only when the compensating feedback is in the acceleration (7) already).
  Eigen::VectorXd tau = fixedRootInverseDynamics(model_, ws_, x.q, dqd, ddqd, mission_.gravity).tail(n_);
  for (int j : driven_) tau(j) += pd(j, dqd);
  if (!project)
    for (int j : compensating_) tau(j) += pd(j, dqd);
  return tau;
}

Eigen::VectorXd compensatingAcceleration(const RobotModel& model, Workspace& ws, int k, const Eigen::VectorXd& q,
                                         Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                                         const std::vector<int>& compensating, bool rns_rate, double* condition,
                                         const NullSpaceTerm& zeta) {
  const int N = model.numJoints();
  crba(model, ws, q);
  const Eigen::MatrixXd H_b = ws.H.block(6, 6, k, N);  // the k base rows of H in (deflection, q)
  Eigen::MatrixXd H_bc(k, compensating.size());
  // The driven parts of dq and ddq: deflection and compensating entries cleared.
  Eigen::VectorXd dq_r = dq, ddq_r = ddq;
  dq_r.head(k).setZero();
  ddq_r.head(k).setZero();
  for (std::size_t i = 0; i < compensating.size(); ++i) {
    H_bc.col(i) = H_b.col(k + compensating[i]);
    dq_r(k + compensating[i]) = ddq_r(k + compensating[i]) = 0.0;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(H_bc, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (condition)
    *condition = s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : std::numeric_limits<double>::infinity();
  // Minimum-norm least squares = H_bc^+ (...), plus the term of zeta_c. The rate: the
  // velocity-level reaction null space of the base at rest, H_br dq_r + H_bc dq_c = 0.
  const Eigen::VectorXd dq_c = rns_rate ? Eigen::VectorXd(-svd.solve(H_b * dq_r))
                                        : Eigen::VectorXd(Eigen::VectorXd::Zero(compensating.size()));
  for (std::size_t i = 0; i < compensating.size(); ++i) dq(k + compensating[i]) = dq_c(i);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(N);
  const Eigen::VectorXd c_b = fixedRootInverseDynamics(model, ws, q, dq, zero, Eigen::Vector3d::Zero()).head(k);
  if (!zeta) return -svd.solve(H_b * ddq_r + c_b);
  const Eigen::MatrixXd range = svd.solve(H_bc);  // H_bc^+ H_bc
  return zeta(dq, range) - svd.solve(H_b * ddq_r + c_b);
}

DrivenMotion::DrivenMotion(const Mission& mission, const RobotModel& robot, const Eigen::VectorXd& q0)
    : control_(*mission.control), q0_(q0), compensating_(robot.numJoints(), false) {
  for (const std::string& name : control_.compensators) compensating_[*robot.findJoint(name)] = true;
  for (const auto& [name, delta] : control_.motion) spline_.emplace_back(*robot.findJoint(name), delta);
  if (control_.motion_csv_path.empty()) return;
  samples_ = std::make_shared<const std::vector<TrajectorySample>>(
      readTrajectoryCsv(control_.motion_csv_path, robot.jointNames()).trajectory.samples);
  csv_motion_ = std::make_shared<const SampleInterpolant>(*samples_);
  for (int j = 0; j < robot.numJoints(); ++j)
    if (!compensating_[j] && std::abs(samples_->front().q(j) - q0(j)) > 1e-6)
      throw InputError(mission.source, "/control/motion/csv",
                       "the CSV starts joint \"" + robot.jointName(j) + "\" at " + shortNumber(samples_->front().q(j)) +
                           ", the mission at " + shortNumber(q0(j)) + " (/start/joints): a driven joint would jump");
  if (!(control_.duration_s > end()))
    throw InputError(mission.source, "/control/duration_s", controlTooShort(control_.duration_s, end()));
}

double DrivenMotion::end() const {
  if (!samples_) return control_.motion_start_s + control_.motion_duration_s;
  return control_.motion_start_s + samples_->back().t - samples_->front().t;
}

void DrivenMotion::at(double t, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const {
  const int n = static_cast<int>(q0_.size());
  q = q0_;
  dq = Eigen::VectorXd::Zero(n);
  ddq = Eigen::VectorXd::Zero(n);
  if (!samples_) {
    const double T = control_.motion_duration_s;
    const double s = std::clamp((t - control_.motion_start_s) / T, 0.0, 1.0);
    const bool moving = s > 0.0 && s < 1.0;
    for (const auto& [j, delta] : spline_) {
      // Third-order (cubic) spline at rest at both ends: 3 s^2 - 2 s^3.
      q(j) += delta * s * s * (3.0 - 2.0 * s);
      if (moving) {
        dq(j) = delta * 6.0 * s * (1.0 - s) / T;
        ddq(j) = delta * (6.0 - 12.0 * s) / (T * T);
      }
    }
    return;
  }
  const std::vector<TrajectorySample>& S = *samples_;
  const double tc = t - control_.motion_start_s + S.front().t;
  Eigen::VectorXd qc, dqc, ddqc;
  if (tc <= S.front().t || tc >= S.back().t) {
    const TrajectorySample& s = tc <= S.front().t ? S.front() : S.back();
    qc = s.q;
    dqc = s.dq;
    ddqc = Eigen::VectorXd::Zero(n);
  } else {
    csv_motion_->evaluate(csv_motion_->intervalAt(tc), tc, qc, dqc, ddqc);
  }
  for (int j = 0; j < n; ++j)
    if (!compensating_[j]) q(j) = qc(j), dq(j) = dqc(j), ddq(j) = ddqc(j);
}

std::vector<double> alternatingMassScale(int bodies, double e) {
  std::vector<double> scale(bodies);
  for (int i = 0; i < bodies; ++i) scale[i] = i % 2 == 0 ? 1.0 + e : 1.0 - e;
  return scale;
}

ControlExperiment runControlExperiment(const Mission& mission, const RobotModel& robot, double sample_dt) {
  const Mission::Control& control = *mission.control;
  const FlexibleBaseSpec spec = specOf(*mission.flexible_base);
  const std::vector<FlexibleBaseSpec::Spring> springs = flexibleCoordinates(spec);
  const int k = static_cast<int>(springs.size()), n = robot.numJoints();
  const RobotModel nominal = flexibleBaseModel(robot, spec, mission.start.base_pose.xyz, mission.start.base_pose.rpy);

  ControlExperiment out;
  for (const auto& s : springs) out.coordinates.push_back(toString(s.coordinate));
  out.measured = static_cast<int>(std::find(out.coordinates.begin(), out.coordinates.end(),
                                            mission.flexible_base->coordinates.front()) -
                                  out.coordinates.begin());
  out.joints = robot.jointNames();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
  for (const auto& [name, value] : mission.start.joints) q0(*robot.findJoint(name)) = value;
  const DrivenMotion motion(mission, robot, q0);
  const double start = control.motion_start_s, end = motion.end();
  out.phase_ends = control.phases_s.empty() ? std::vector<double>{0.5 * (start + end), end} : control.phases_s;

  {
    Workspace ws(nominal);
    Eigen::VectorXd q(k + n);
    q << Eigen::VectorXd::Zero(k), q0;
    crba(nominal, ws, q);
    for (int i = 0; i < k; ++i) {
      const double inertia = ws.H(6 + i, 6 + i);
      out.natural_frequency_hz.push_back(std::sqrt(springs[i].stiffness / inertia) / (2.0 * M_PI));
      out.damping_ratio.push_back(springs[i].damping / (2.0 * std::sqrt(springs[i].stiffness * inertia)));
    }
  }
  std::vector<ControlRun> runs{{"uncompensated", false, 0.0, {}, {}, 0.0}, {"compensated", true, 0.0, {}, {}, 0.0}};
  if (control.model_error_mass_fraction > 0.0)
    runs.push_back({"model-error", true, control.model_error_mass_fraction, {}, {}, 0.0});
  const int steps = static_cast<int>(std::ceil(control.duration_s / control.step_s - 1e-9));
  const double h = control.duration_s / steps;
  const int every = std::max(1, static_cast<int>(std::lround(sample_dt / h)));

  for (ControlRun& run : runs) {
    const RobotModel plant = run.mass_error > 0.0
                                 ? flexibleBaseModel(scaledMassModel(robot, alternatingMassScale(robot.numBodies(), run.mass_error)),
                                                     spec, mission.start.base_pose.xyz, mission.start.base_pose.rpy)
                                 : nominal;
    Workspace ws(plant);
    ReactionlessController controller(mission, nominal, k, motion, run.compensate);
    const TorqueLaw law = [&](double t, const FlexibleState& x) { return controller(t, x); };
    FlexibleState x;
    x.q.resize(k + n);
    x.q << staticDeflection(plant, ws, springs, mission.gravity, q0), q0;
    x.dq = Eigen::VectorXd::Zero(k + n);
    const double reaction0 = -springForce(springs, x)(out.measured);
    run.phase_peak.assign(out.phase_ends.size() + 1, 0.0);
    for (int i = 0; i <= steps; ++i) {
      const double t = i * h;
      const Eigen::VectorXd reaction = -springForce(springs, x);
      const std::size_t phase =
          std::upper_bound(out.phase_ends.begin(), out.phase_ends.end(), t - 1e-12) - out.phase_ends.begin();
      run.phase_peak[phase] = std::max(run.phase_peak[phase], std::abs(reaction(out.measured) - reaction0));
      if (i % every == 0 || i == steps) {
        ControlSample s;
        s.t = t;
        s.deflection = x.q.head(k);
        s.reaction = reaction;
        s.tau = controller(t, x);
        s.condition = controller.condition();
        Eigen::VectorXd qd, dqd, ddqd;
        motion.at(t, qd, dqd, ddqd);
        s.driven_error = norm(x.q, controller.driven(), k, qd);
        s.compensating_error = norm(x.q, controller.compensating(), k, q0);
        run.condition_max = std::max(run.condition_max, s.condition);
        run.samples.push_back(std::move(s));
      }
      if (i < steps) stepFlexible(plant, ws, springs, mission.gravity, law, t, h, x);
    }
    if (run.condition_max > control.condition_warning)
      out.warnings.push_back(run.name + ": cond(H_bc) reaches " + std::to_string(run.condition_max) +
                             " (above /control/condition_warning " + std::to_string(control.condition_warning) +
                             "): the compensating subsystem is near a singular coupling, its accelerations grow");
  }
  out.runs = std::move(runs);
  const auto ratio = [&](std::size_t r) { return out.runs[r].phase_peak[0] / out.runs[0].phase_peak[0]; };
  out.reaction_ratio = ratio(1);
  out.reaction_ratio_model_error = out.runs.size() > 2 ? ratio(2) : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace rnsplan
