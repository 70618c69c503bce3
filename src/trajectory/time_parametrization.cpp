// TOPP-RA time parametrization of a path piece (see time_parametrization.hpp).
#include "trajectory/time_parametrization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynamics/free_floating.hpp"

namespace rnsplan {
namespace {

std::size_t intervalOf(const PathPiece& p, double s, double& u) {
  const std::size_t last = p.q.size() - 2;
  const double x = std::clamp(s / p.ds, 0.0, static_cast<double>(last + 1));
  const std::size_t k = std::min(static_cast<std::size_t>(x), last);
  u = x - static_cast<double>(k);
  return k;
}

}  // namespace

Eigen::VectorXd PathPiece::onInterval(std::size_t k, double u, int order) const {
  // Cubic Hermite basis h00, h10, h01, h11 on [0, 1] and its derivatives.
  const double u2 = u * u, u3 = u2 * u;
  double h00, h10, h01, h11;
  if (order == 0) {
    h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  } else if (order == 1) {
    h00 = 6 * u2 - 6 * u, h10 = 3 * u2 - 4 * u + 1, h01 = -6 * u2 + 6 * u, h11 = 3 * u2 - 2 * u;
  } else {
    h00 = 12 * u - 6, h10 = 6 * u - 4, h01 = -12 * u + 6, h11 = 6 * u - 2;
  }
  const double scale = std::pow(ds, -order);  // d/ds = (1/ds) d/du
  return scale * (h00 * q[k] + h10 * ds * tangent[k] + h01 * q[k + 1] + h11 * ds * tangent[k + 1]);
}

Eigen::VectorXd PathPiece::at(double s) const {
  if (q.size() == 1) return q[0];
  double u = 0.0;
  const std::size_t k = intervalOf(*this, s, u);
  return onInterval(k, u, 0);
}

Eigen::VectorXd PathPiece::curvature(double s) const {
  if (q.size() == 1) return Eigen::VectorXd::Zero(q[0].size());
  double u = 0.0;
  const std::size_t k = intervalOf(*this, s, u);
  return onInterval(k, u, 2);
}

Eigen::VectorXd PathPiece::slope(double s) const {
  if (q.size() == 1) return Eigen::VectorXd::Zero(q[0].size());
  double u = 0.0;
  const std::size_t k = intervalOf(*this, s, u);
  return onInterval(k, u, 1);
}

namespace {

// One limit on stage interval i: alpha u_i + beta x_i <= gamma.
struct Row {
  double alpha, beta, gamma;
};

// Bounds of the path's own rate where no joint limit applies (a piece whose joints do not move
// along some interval): s_dot^2 and |s_ddot| in path units, far above any real motion.
constexpr double kUnboundedX = 1e12, kUnboundedU = 1e12;
// Share of the velocity and acceleration limits the rows use: between the five points of a
// stage interval where the rows hold, the Hermite slope and the acceleration (quadratics in
// the interval's parameter) depart from them by O(h^2) (observed up to 3e-5 of the limit on a
// steered piece's sharp last interval), and the written rates are projected onto the RNS.
constexpr double kLimitShare = 1.0 - 1e-3;
// Where the rows are imposed on each stage interval, in its own parameter. The acceleration is
// a quadratic in it there; with three points (ends, midpoint) it peaked 1.6 % above the limit
// between them on sharply bent intervals (q''' large), with five 0.02 %.
constexpr double kCollocation[] = {0.0, 0.25, 0.5, 0.75, 1.0};
// Largest joint motion between two stages, rad (m): a path interval that moves a joint with an
// acceleration limit more is
// split into equal stage intervals, so that the limits, imposed at five points of each, hold
// between them too to O(h^2) (a steered piece has few nodes far apart).
constexpr double kMaxStageStep = 0.01;
// Largest change of the tangent between two stages, relative to its size: where the Hermite
// path bends sharply (a steered piece's last interval), q'' changes fast and the acceleration,
// a quadratic on each stage interval, could peak between its points.
constexpr double kMaxStageTurn = 0.02;

// Position on the path of a stage: interval k of the nodes, at its parameter u in [0, 1].
struct Stage {
  std::size_t k;
  double u, s;
};

std::vector<Stage> stageGrid(const PathPiece& p, const TimingLimits& limits) {
  std::vector<Stage> stages;
  // Joints with an acceleration limit (not the wheels, whose angles run far and whose limits
  // are speed and torque).
  const Eigen::ArrayXd counted = limits.acceleration.array().isFinite().cast<double>();
  for (std::size_t k = 0; k + 1 < p.q.size(); ++k) {
    const double moved = ((p.q[k + 1] - p.q[k]).array().abs() * counted).maxCoeff();
    const double rate = std::max((p.tangent[k].array().abs() * counted).maxCoeff(),
                                 (p.tangent[k + 1].array().abs() * counted).maxCoeff());
    const double turned = rate > 0.0 ? ((p.tangent[k + 1] - p.tangent[k]).array().abs() * counted).maxCoeff() / rate : 0.0;
    const int m = std::max({1, static_cast<int>(std::ceil(moved / kMaxStageStep)),
                            static_cast<int>(std::ceil(turned / kMaxStageTurn))});
    for (int i = 0; i < m; ++i) stages.push_back({k, static_cast<double>(i) / m, p.ds * (static_cast<double>(k) + static_cast<double>(i) / m)});
  }
  stages.push_back({p.q.size() - 2, 1.0, p.length()});
  return stages;
}

// Every limit of the stage interval [a, b] (see the header), for the joints whose limit is
// finite.
void intervalRows(const PathPiece& p, const Stage& a, const Stage& b, const TimingLimits& limits, const RobotModel* model,
                  Workspace* ws, std::vector<Row>& rows, Eigen::VectorXd& tau_a, Eigen::VectorXd& tau_b) {
  rows.clear();
  rows.push_back({0.0, 1.0, kUnboundedX});
  rows.push_back({1.0, 0.0, kUnboundedU});
  rows.push_back({-1.0, 0.0, kUnboundedU});
  const double two_h = 2.0 * (b.s - a.s);
  const double u_end = b.k == a.k ? b.u : 1.0;  // b at the next node: the end of a's interval
  const Eigen::Index n = limits.velocity.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const auto both_signs = [&](double alpha, double beta, double gamma) {
    if (alpha == 0.0 && beta == 0.0) return;  // this joint does not move here
    rows.push_back({alpha, beta, gamma});
    rows.push_back({-alpha, -beta, gamma});
  };
  for (double e : kCollocation) {
    const double u = a.u + e * (u_end - a.u);
    const Eigen::VectorXd q = p.onInterval(a.k, u, 0), d1 = p.onInterval(a.k, u, 1), d2 = p.onInterval(a.k, u, 2);
    // x at the point is x_i + 2 h e u_i: a term beta x there adds 2 h e beta to alpha.
    for (Eigen::Index j = 0; j < n; ++j) {
      if (std::isfinite(limits.velocity(j)) && d1(j) != 0.0) {
        const double v = kLimitShare * limits.velocity(j), w = d1(j) * d1(j);
        rows.push_back({two_h * e * w, w, v * v});
      }
      if (std::isfinite(limits.acceleration(j))) both_signs(d1(j) + two_h * e * d2(j), d2(j), kLimitShare * limits.acceleration(j));
    }
    if (limits.effort.size() == 0 || !limits.effort.array().isFinite().any()) continue;
    zeroMomentumInverseDynamics(*model, *ws, q, zero, d1, tau_a);
    zeroMomentumInverseDynamics(*model, *ws, q, d1, d2, tau_b);
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::isfinite(limits.effort(j))) both_signs(tau_a(j) + two_h * e * tau_b(j), tau_b(j), limits.effort(j));
  }
}

// The interval [lo, hi] of x for which some u satisfies every row: u eliminated exactly
// (Fourier-Motzkin). A row with alpha > 0 bounds u from above, alpha < 0 from below; a pair of
// them (weights alpha_q and -alpha_p, both positive) leaves
// (beta_p alpha_q - beta_q alpha_p) x <= gamma_p alpha_q - gamma_q alpha_p.
void feasibleX(const std::vector<Row>& rows, double& lo, double& hi) {
  lo = 0.0, hi = INFINITY;
  const auto bound = [&](double c, double d) {
    if (c > 0.0) hi = std::min(hi, d / c);
    else if (c < 0.0) lo = std::max(lo, d / c);
  };
  for (const Row& r : rows)
    if (r.alpha == 0.0) bound(r.beta, r.gamma);
  for (const Row& p : rows) {
    if (p.alpha >= 0.0) continue;
    for (const Row& q : rows)
      if (q.alpha > 0.0) bound(p.beta * q.alpha - q.beta * p.alpha, p.gamma * q.alpha - q.gamma * p.alpha);
  }
}

// The largest u that satisfies every row at x.
double largestU(const std::vector<Row>& rows, double x) {
  double u = INFINITY;
  for (const Row& r : rows)
    if (r.alpha > 0.0) u = std::min(u, (r.gamma - r.beta * x) / r.alpha);
  return u;
}

// The limit rows of every stage interval of a piece, built once (the inverse dynamics is their
// cost); each timing round scales them.
struct PieceRows {
  std::vector<Stage> stages;
  std::vector<std::vector<Row>> rows;
};

PieceRows pieceRows(const PathPiece& p, const TimingLimits& limits, const RobotModel* model, Workspace* ws) {
  PieceRows out;
  out.stages = stageGrid(p, limits);
  out.rows.resize(out.stages.size() - 1);
  Eigen::VectorXd tau_a, tau_b;
  for (std::size_t i = 0; i + 1 < out.stages.size(); ++i)
    intervalRows(p, out.stages[i], out.stages[i + 1], limits, model, ws, out.rows[i], tau_a, tau_b);
  return out;
}

// TOPP-RA on the rows of `base`, every gamma of stage interval i multiplied by scale[i] (a
// factor lambda on every limit's square of speed: velocity^2, acceleration and effort all scale
// with s_dot^2 under a uniform slow-down).
TimedPiece topp(const PathPiece& path, const PieceRows& base, const std::vector<double>& scale) {
  TimedPiece out;
  out.path = path;
  const std::vector<Stage>& stages = base.stages;
  const std::size_t K = stages.size();
  std::vector<std::vector<Row>> rows = base.rows;
  for (std::size_t i = 0; i + 1 < K; ++i)
    for (Row& r : rows[i]) r.gamma *= scale[i];
  // Backward pass: the controllable set of stage i is the x from which some admissible u_i
  // reaches the controllable set of stage i+1, x_i+1 = x_i + 2 h_i u_i; the last stage is at
  // rest. Every row holds at (u, x) = (0, 0), so lo stays 0 and every set contains rest.
  std::vector<double> hi(K, 0.0);
  for (std::size_t i = K - 1; i-- > 0;) {
    const double two_h = 2.0 * (stages[i + 1].s - stages[i].s);
    std::vector<Row>& r = rows[i];
    r.push_back({two_h, 1.0, hi[i + 1]});
    r.push_back({-two_h, -1.0, 0.0});
    double lo = 0.0;
    feasibleX(r, lo, hi[i]);
    hi[i] = std::max(hi[i], 0.0);
  }
  // Forward pass from rest: the greedy largest u that keeps x_i+1 controllable (its row is in
  // rows[i]), clamped against rounding.
  std::vector<double> x(K, 0.0);
  for (std::size_t i = 0; i + 1 < K; ++i)
    x[i + 1] = std::clamp(x[i] + 2.0 * (stages[i + 1].s - stages[i].s) * largestU(rows[i], x[i]), 0.0, hi[i + 1]);
  x[K - 1] = 0.0;
  out.s.resize(K);
  out.s_dot.resize(K);
  out.t.assign(K, 0.0);
  for (std::size_t i = 0; i < K; ++i) out.s[i] = stages[i].s, out.s_dot[i] = std::sqrt(x[i]);
  for (std::size_t i = 0; i + 1 < K; ++i)
    out.t[i + 1] = out.t[i] + 2.0 * (out.s[i + 1] - out.s[i]) / (out.s_dot[i] + out.s_dot[i + 1]);
  return out;
}

// The TOPP-RA profile at time tau, at rest before 0 and after its end: s, s_dot, s_ddot and
// the integral of s over [0, tau] (s is quadratic in time on each stage interval).
struct RawState {
  double s, s_dot, s_ddot, integral;
};

RawState rawState(const TimedPiece& p, double tau) {
  if (tau <= 0.0) return {0.0, 0.0, 0.0, 0.0};
  const double end = p.t.back(), L = p.s.back();
  if (tau >= end) return {L, 0.0, 0.0, p.s_integral.back() + L * (tau - end)};
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(p.t.begin(), p.t.end(), tau) - p.t.begin()) - 1;
  const double u = (p.s_dot[i + 1] - p.s_dot[i]) / (p.t[i + 1] - p.t[i]), l = tau - p.t[i];
  return {p.s[i] + p.s_dot[i] * l + 0.5 * u * l * l, p.s_dot[i] + u * l, u,
          p.s_integral[i] + p.s[i] * l + 0.5 * p.s_dot[i] * l * l + u * l * l * l / 6.0};
}

void integrateProfile(TimedPiece& p) {
  p.s_integral.assign(p.t.size(), 0.0);
  for (std::size_t i = 0; i + 1 < p.t.size(); ++i) {
    const double l = p.t[i + 1] - p.t[i], u = (p.s_dot[i + 1] - p.s_dot[i]) / l;
    p.s_integral[i + 1] = p.s_integral[i] + p.s[i] * l + 0.5 * p.s_dot[i] * l * l + u * l * l * l / 6.0;
  }
}

// Window of the moving average that bounds the jerk (see the header): 2 a_j / j_max_j, the
// largest over the joints that have both limits; 0 when none has.
double smoothingWindow(const TimingLimits& limits) {
  double window = 0.0;
  for (Eigen::Index j = 0; j < limits.jerk.size(); ++j)
    if (std::isfinite(limits.acceleration(j)) && std::isfinite(limits.jerk(j)))
      window = std::max(window, 2.0 * limits.acceleration(j) / limits.jerk(j));
  return window;
}

// Where the followed profile exceeds kSmoothedShare of a limit (a grid of kCheckSteps points per
// smoothing window, at most kCheckStep apart: the averaged acceleration peaks narrowly where the
// path bends sharply), lowers the scale of the stage intervals it averages over, [t - T, t] of
// the raw profile, by the excess (squared for velocity, which scales with s_dot). Returns
// whether any was exceeded.
constexpr int kCheckSteps = 32;
constexpr double kCheckStep = 2e-3;
constexpr double kSmoothedShare = 1.0 - 5e-4;
bool lowerWhereExceeded(const TimedPiece& p, const TimingLimits& limits, const RobotModel* model, Workspace* ws,
                        std::vector<double>& scale) {
  const bool effort = limits.effort.size() != 0 && limits.effort.array().isFinite().any();
  std::vector<double> lower(scale.size(), 1.0);
  bool exceeded = false;
  Eigen::VectorXd q, dq, ddq, tau;
  const double h = std::min(p.window / kCheckSteps, kCheckStep);
  for (double t = 0.0; t < p.duration(); t += h) {
    p.evaluate(t, q, dq, ddq);
    const double velocity = dq.cwiseAbs().cwiseQuotient(limits.velocity).maxCoeff();
    double dynamic = ddq.cwiseAbs().cwiseQuotient(limits.acceleration).maxCoeff();
    if (effort) {
      zeroMomentumInverseDynamics(*model, *ws, q, dq, ddq, tau);
      dynamic = std::max(dynamic, tau.cwiseAbs().cwiseQuotient(limits.effort).maxCoeff());
    }
    if (velocity <= kSmoothedShare && dynamic <= kSmoothedShare) continue;
    exceeded = true;
    const double factor = std::min(std::min(1.0, std::pow(kSmoothedShare / velocity, 2)), kSmoothedShare / dynamic);
    const auto stage = [&](double time) {
      const auto it = std::upper_bound(p.t.begin(), p.t.end(), time);
      return std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - p.t.begin() - 1, 0)), scale.size() - 1);
    };
    for (std::size_t i = stage(t - p.window); i <= stage(t); ++i) lower[i] = std::min(lower[i], factor);
  }
  for (std::size_t i = 0; i < scale.size(); ++i) scale[i] *= lower[i];
  return exceeded;
}

// Most timing rounds of one piece (the first, then re-timings with lowered scales).
constexpr int kSmoothingRounds = 10;

TimedPiece timed(const PathPiece& path, const TimingLimits& limits, const RobotModel* model, Workspace* ws) {
  if (path.q.size() < 2) {
    TimedPiece out;
    out.path = path;
    out.s = out.s_dot = out.t = out.s_integral = {0.0};
    return out;
  }
  const double window = smoothingWindow(limits);
  const PieceRows base = pieceRows(path, limits, model, ws);
  std::vector<double> scale(base.rows.size(), 1.0);
  for (int round = 0;; ++round) {
    TimedPiece out = topp(path, base, scale);
    out.window = window;
    integrateProfile(out);
    // A profile that stops inside the path (zero admissible speed) has no finite duration to
    // check; the caller refuses it.
    if (window == 0.0 || round + 1 == kSmoothingRounds || !std::isfinite(out.duration()) ||
        !lowerWhereExceeded(out, limits, model, ws, scale))
      return out;
  }
}

}  // namespace

TimedPiece timeParametrize(PathPiece path, const TimingLimits& limits) {
  if (limits.effort.size() != 0)
    throw std::invalid_argument("timeParametrize: effort limits need the robot model (the other overload)");
  return timed(path, limits, nullptr, nullptr);
}

TimedPiece timeParametrize(PathPiece path, const TimingLimits& limits, const RobotModel& model, Workspace& ws) {
  return timed(path, limits, &model, &ws);
}

void TimedPiece::profile(double tau, double& s_now, double& sd, double& sdd) const {
  const RawState b = rawState(*this, tau);
  if (window <= 0.0) {
    s_now = b.s, sd = b.s_dot, sdd = b.s_ddot;
  } else {
    // Moving average of s over [tau - window, tau]: its rate is the mean of s_dot there, its
    // acceleration the difference of s_dot across the window over the window.
    const RawState a = rawState(*this, tau - window);
    s_now = (b.integral - a.integral) / window, sd = (b.s - a.s) / window, sdd = (b.s_dot - a.s_dot) / window;
  }
  s_now = std::clamp(s_now, 0.0, path.length());
}

void TimedPiece::evaluate(double tau, Eigen::VectorXd& q, Eigen::VectorXd& dq) const {
  if (t.size() < 2 || tau <= 0.0 || tau >= duration()) {
    q = (t.size() < 2 || tau <= 0.0) ? path.q.front() : path.q.back();
    dq = Eigen::VectorXd::Zero(q.size());
    return;
  }
  double s_now, sd, sdd;
  profile(tau, s_now, sd, sdd);
  q = path.at(s_now);
  dq = path.slope(s_now) * sd;
}

void TimedPiece::evaluate(double tau, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const {
  evaluate(tau, q, dq);
  if (t.size() < 2 || tau <= 0.0 || tau >= duration()) {
    ddq = Eigen::VectorXd::Zero(q.size());
    return;
  }
  double s_now, sd, sdd;
  profile(tau, s_now, sd, sdd);
  ddq = path.curvature(s_now) * (sd * sd) + path.slope(s_now) * sdd;
}

}  // namespace rnsplan
