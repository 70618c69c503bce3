// Excitation design (see excitation_design.hpp).
#include "identify/excitation_design.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <random>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/gjm.hpp"
#include "dynamics/kinematics.hpp"

namespace rnsplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Criterion weights: a penalty of 1 (a limit left by its own size, or 1 of the grid colliding)
// outweighs any realistic log10 condition number.
constexpr double kLimitWeight = 1e2, kCollisionWeight = 1e2;
// RK4 steps of the base attitude per grid interval (the attitude only places the base for the
// collision check; the written trajectory integrates per output sample).
constexpr int kAttitudeSteps = 4;

class Fourier {
 public:
  Fourier(const ExcitationSpec& spec) : spec_(spec), w_(2.0 * kPi / spec.duration_s), L_(spec.harmonics) {
    for (std::size_t j = 0; j < spec.moving.size(); ++j)
      if (spec.moving[j]) joints_.push_back(static_cast<int>(j));
  }
  int terms() const { return 2 * L_ - 1; }
  int size() const { return static_cast<int>(joints_.size()) * terms(); }

  // q, dq, ddq at t for coefficients x (|x| <= 1; term k of joint j scaled to the acceleration limit).
  void evaluate(const std::vector<double>& x, double t, Eigen::VectorXd& q, Eigen::VectorXd& dq,
                Eigen::VectorXd& ddq) const {
    q = spec_.q_start;
    dq.setZero(q.size());
    ddq.setZero(q.size());
    const double share = spec_.acceleration_limit / terms();
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const int j = joints_[i];
      const double* c = &x[i * static_cast<std::size_t>(terms())];
      for (int l = 1; l <= L_; ++l) {
        const double lw = l * w_;
        const double a = c[l - 1] * share / (lw * lw);  // peak acceleration |a| (lw)^2 = share
        q(j) += a * (1.0 - std::cos(lw * t));
        dq(j) += a * lw * std::sin(lw * t);
        ddq(j) += a * lw * lw * std::cos(lw * t);
        if (l == 1) continue;
        // peak acceleration |b| ((lw)^2 + l w^2) = share
        const double b = c[L_ + l - 2] * share / (lw * lw + l * w_ * w_);
        q(j) += b * (std::sin(lw * t) - l * std::sin(w_ * t));
        dq(j) += b * (lw * std::cos(lw * t) - l * w_ * std::cos(w_ * t));
        ddq(j) += b * (-lw * lw * std::sin(lw * t) + l * w_ * w_ * std::sin(w_ * t));
      }
    }
  }

 private:
  const ExcitationSpec& spec_;
  double w_;
  int L_;
  std::vector<int> joints_;
};

class Criterion {
 public:
  Criterion(const RobotModel& model, const CollisionWorld& world, const IdentificationProblem& problem,
            const IdentifiableSet& set, const ExcitationSpec& spec)
      : model_(model), world_(world), problem_(problem), set_(set), spec_(spec), fourier_(spec), ws_(model),
        cws_(world) {}

  const Fourier& fourier() const { return fourier_; }

  // Penalty for leaving the limits at t (0 inside), in units of the limit.
  double limitPenalty(const Eigen::VectorXd& q, const Eigen::VectorXd& dq) const {
    double p = 0.0;
    for (int j = 0; j < model_.numJoints(); ++j) {
      if (!spec_.moving[static_cast<std::size_t>(j)]) continue;
      const Body& b = model_.jointBody(j);
      const double range = std::isfinite(b.upper - b.lower) ? b.upper - b.lower : 2.0 * kPi;
      const double over = std::max(q(j) - (b.upper - spec_.position_margin), (b.lower + spec_.position_margin) - q(j));
      if (over > 0.0) p += over / range;
      const double v = spec_.velocity_limit[static_cast<std::size_t>(j)];
      if (v > 0.0 && std::abs(dq(j)) > v) p += std::abs(dq(j)) / v - 1.0;
    }
    return p;
  }

  // The criterion's parts at coefficients x: log10 condition number, limit penalty, colliding
  // grid instants (fraction).
  struct Value {
    double log_condition = 0.0, limits = 0.0, collisions = 0.0;
    double total() const { return log_condition + kLimitWeight * limits + kCollisionWeight * collisions; }
  };

  Value evaluate(const std::vector<double>& x) {
    Value v;
    const int M = spec_.grid;
    const double h = spec_.duration_s / M;
    std::vector<MotionSample> samples(static_cast<std::size_t>(M));
    Eigen::VectorXd ddq;
    Eigen::Quaterniond q_IB(spec_.X_IB_start.linear());
    const JointPath path = [&](double s, Eigen::VectorXd& q, Eigen::VectorXd& dq) {
      Eigen::VectorXd unused;
      fourier_.evaluate(x, s, q, dq, unused);
    };
    int colliding = 0;
    for (int k = 0; k < M; ++k) {
      const double t = (k + 0.5) * h;
      q_IB = integrateBaseAttitude(model_, ws_, path, k == 0 ? 0.0 : t - h, t, kAttitudeSteps, q_IB);
      MotionSample& s = samples[static_cast<std::size_t>(k)];
      fourier_.evaluate(x, t, s.q, s.dq, ddq);
      v.limits += limitPenalty(s.q, s.dq) / M;
      // the half-step ends between grid instants carry their own limit check
      Eigen::VectorXd q_end, dq_end;
      fourier_.evaluate(x, t + 0.5 * h, q_end, dq_end, ddq);
      v.limits += limitPenalty(q_end, dq_end) / M;
      s.nu0 = baseTwistMap(model_, ws_, s.q) * s.dq;
      if (inCollision(world_, cws_, FreeFloatingBase{q_IB.toRotationMatrix(), spec_.r_IG}, s.q)) ++colliding;
    }
    v.collisions = static_cast<double>(colliding) / M;
    v.log_condition = std::log10(regressorConditionNumber(set_, stackRegressor(model_, ws_, problem_, samples)));
    if (!std::isfinite(v.log_condition)) v.log_condition = 20.0;
    return v;
  }

 private:
  const RobotModel& model_;
  const CollisionWorld& world_;
  const IdentificationProblem& problem_;
  const IdentifiableSet& set_;
  const ExcitationSpec& spec_;
  Fourier fourier_;
  Workspace ws_;
  CollisionWorkspace cws_;
};

double objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  return static_cast<Criterion*>(data)->evaluate(x).total();
}

}  // namespace

ExcitationDesign designExcitation(const RobotModel& model, const CollisionWorld& world,
                                  const IdentificationProblem& problem, const IdentifiableSet& set,
                                  const ExcitationSpec& spec) {
  Criterion criterion(model, world, problem, set, spec);
  const int m = criterion.fourier().size();
  ExcitationDesign design;
  if (m == 0) throw std::invalid_argument("designExcitation: no joint to move");

  // Random start: uniform coefficients, halved until the grid is within the limits and free.
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(m));
  for (double& c : x) c = uniform(rng);
  Criterion::Value start = criterion.evaluate(x);
  for (int halving = 0; halving < 20 && (start.limits > 0.0 || start.collisions > 0.0); ++halving) {
    for (double& c : x) c *= 0.5;
    start = criterion.evaluate(x);
  }
  design.random_condition_number = std::pow(10.0, start.log_condition);

  nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(m));
  opt.set_lower_bounds(std::vector<double>(static_cast<std::size_t>(m), -1.0));
  opt.set_upper_bounds(std::vector<double>(static_cast<std::size_t>(m), 1.0));
  opt.set_min_objective(objective, &criterion);
  opt.set_maxeval(spec.evaluations);
  opt.set_xtol_rel(1e-4);
  double best = start.total();
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    // x holds the best point found: good enough for a design
  }
  design.evaluations = opt.get_numevals();
  const Criterion::Value result = criterion.evaluate(x);
  design.condition_number = std::pow(10.0, result.log_condition);

  // The trajectory at dt, base attitude integrated sample to sample, base position from the CoM.
  Trajectory& tr = design.trajectory;
  tr.joint_names = model.jointNames();
  const int samples = std::max(2, static_cast<int>(std::round(spec.duration_s / spec.dt)));
  const double dt = spec.duration_s / samples;
  tr.dt = dt;
  Workspace ws(model);
  CollisionWorkspace cws(world);
  Eigen::Quaterniond q_IB(spec.X_IB_start.linear());
  const JointPath path = [&](double s, Eigen::VectorXd& q, Eigen::VectorXd& dq) {
    Eigen::VectorXd unused;
    criterion.fourier().evaluate(x, s, q, dq, unused);
  };
  design.feasible = true;
  for (int k = 0; k <= samples; ++k) {
    const double t = k == samples ? spec.duration_s : k * dt;
    if (k > 0) q_IB = integrateBaseAttitude(model, ws, path, tr.samples.back().t, t, 2, q_IB);
    TrajectorySample s;
    s.t = t;
    Eigen::VectorXd ddq;
    criterion.fourier().evaluate(x, t, s.q, s.dq, ddq);
    if (k == 0 || k == samples) s.dq.setZero();  // exactly at rest (rounding of the sines)
    s.q_IB = q_IB.normalized();
    forwardKinematics(model, ws, s.q);
    compositeInertias(model, ws);
    s.p_IB = basePositionForCom(ws, s.q_IB.toRotationMatrix(), spec.r_IG);
    if (design.feasible && criterion.limitPenalty(s.q, s.dq) > 0.0) {
      design.feasible = false;
      design.infeasibility = "a joint leaves its position or velocity limit at t = " + std::to_string(t) + " s";
    }
    if (design.feasible && inCollision(world, cws, FreeFloatingBase{s.q_IB.toRotationMatrix(), spec.r_IG}, s.q)) {
      design.feasible = false;
      design.infeasibility = "the robot collides at t = " + std::to_string(t) + " s";
    }
    tr.samples.push_back(std::move(s));
  }
  return design;
}

}  // namespace rnsplan
