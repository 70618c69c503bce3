// The C2 interpolant of a trajectory's samples (see sample_interpolation.hpp).
#include "trajectory/sample_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rnsplan {
namespace {

// Coefficients c0 .. c5 of the quintic q(u) = sum c_k u^k, u = (t - t_a) / h in [0, 1], with
// q, dq/dt, d2q/dt2 given at both ends.
struct Quintic {
  Eigen::VectorXd c[6];
  double h;
};

Quintic quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, const Eigen::VectorXd& a0,
                const Eigen::VectorXd& q1, const Eigen::VectorXd& v1, const Eigen::VectorXd& a1, double h) {
  Quintic p;
  p.h = h;
  const Eigen::VectorXd d = q1 - q0, hv0 = h * v0, hv1 = h * v1, ha0 = h * h * a0, ha1 = h * h * a1;
  p.c[0] = q0;
  p.c[1] = hv0;
  p.c[2] = 0.5 * ha0;
  p.c[3] = 10.0 * d - 6.0 * hv0 - 4.0 * hv1 - 1.5 * ha0 + 0.5 * ha1;
  p.c[4] = -15.0 * d + 8.0 * hv0 + 7.0 * hv1 + 1.5 * ha0 - ha1;
  p.c[5] = 6.0 * d - 3.0 * hv0 - 3.0 * hv1 - 0.5 * ha0 + 0.5 * ha1;
  return p;
}

// d^order q / dt^order at u, order 0 .. 3, into r (Horner's scheme, in place).
void derivative(const Quintic& p, double u, int order, Eigen::VectorXd& r) {
  r.setZero(p.c[0].size());
  for (int k = 5; k >= order; --k) {
    double falling = 1.0;  // k (k - 1) ... (k - order + 1)
    for (int m = 0; m < order; ++m) falling *= k - m;
    r = r * u + falling * p.c[k];
  }
  r /= std::pow(p.h, order);
}

}  // namespace

SampleInterpolant::SampleInterpolant(const std::vector<TrajectorySample>& samples) : samples_(samples) {
  const std::size_t N = samples.size();
  if (N == 0) throw std::invalid_argument("SampleInterpolant: no samples");
  ddq_.resize(N);
  if (carriesAccelerations(samples)) {
    for (std::size_t i = 0; i < N; ++i) ddq_[i] = samples[i].ddq;
    return;
  }
  if (N == 1) {
    ddq_[0] = Eigen::VectorXd::Zero(samples[0].dq.size());
    return;
  }
  if (N == 2) {
    ddq_[0] = ddq_[1] = (samples[1].dq - samples[0].dq) / (samples[1].t - samples[0].t);
    return;
  }
  // Derivative at t of the parabola through the rates of samples a, b, c: the Lagrange form
  // differentiated, sum of dq_k l_k'(t).
  const auto parabolaSlope = [&](std::size_t a, std::size_t b, std::size_t c, double t) {
    const TrajectorySample &A = samples[a], &B = samples[b], &C = samples[c];
    return Eigen::VectorXd(A.dq * ((2 * t - B.t - C.t) / ((A.t - B.t) * (A.t - C.t))) +
                           B.dq * ((2 * t - A.t - C.t) / ((B.t - A.t) * (B.t - C.t))) +
                           C.dq * ((2 * t - A.t - B.t) / ((C.t - A.t) * (C.t - B.t))));
  };
  ddq_[0] = parabolaSlope(0, 1, 2, samples[0].t);
  for (std::size_t i = 1; i + 1 < N; ++i) ddq_[i] = parabolaSlope(i - 1, i, i + 1, samples[i].t);
  ddq_[N - 1] = parabolaSlope(N - 3, N - 2, N - 1, samples[N - 1].t);
}

std::size_t SampleInterpolant::intervalAt(double t) const {
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](double v, const TrajectorySample& s) { return v < s.t; });
  return std::clamp<std::size_t>(static_cast<std::size_t>(it - samples_.begin()), 1, samples_.size() - 1);
}

void SampleInterpolant::evaluate(std::size_t i, double t, Eigen::VectorXd& q, Eigen::VectorXd& dq,
                                 Eigen::VectorXd& ddq) const {
  const TrajectorySample &a = samples_[i - 1], &b = samples_[i];
  const Quintic p = quintic(a.q, a.dq, ddq_[i - 1], b.q, b.dq, ddq_[i], b.t - a.t);
  const double u = std::clamp((t - a.t) / p.h, 0.0, 1.0);
  derivative(p, u, 0, q);
  derivative(p, u, 1, dq);
  derivative(p, u, 2, ddq);
}

Eigen::VectorXd SampleInterpolant::position(double t) const {
  if (t <= samples_.front().t) return samples_.front().q;
  if (t >= samples_.back().t) return samples_.back().q;
  Eigen::VectorXd q, dq, ddq;
  evaluate(intervalAt(t), t, q, dq, ddq);
  return q;
}

Eigen::VectorXd SampleInterpolant::jerkMax(std::size_t i) const {
  const TrajectorySample &a = samples_[i - 1], &b = samples_[i];
  const Quintic p = quintic(a.q, a.dq, ddq_[i - 1], b.q, b.dq, ddq_[i], b.t - a.t);
  // j(u) = (6 c3 + 24 c4 u + 60 c5 u^2) / h^3: the ends and the vertex when it lies inside.
  Eigen::VectorXd j0, j1;
  derivative(p, 0.0, 3, j0);
  derivative(p, 1.0, 3, j1);
  Eigen::VectorXd m = j0.cwiseAbs().cwiseMax(j1.cwiseAbs());
  const double h3 = p.h * p.h * p.h;
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    const double A = 60.0 * p.c[5](k), B = 24.0 * p.c[4](k);
    const double u = A != 0.0 ? -B / (2.0 * A) : -1.0;
    if (u > 0.0 && u < 1.0) m(k) = std::max(m(k), std::abs(6.0 * p.c[3](k) + B * u + A * u * u) / h3);
  }
  return m;
}

Eigen::VectorXd SampleInterpolant::rateBound(std::size_t i, double t0, double t1) const {
  Eigen::VectorXd q0, v0, a0, q1, v1, a1;
  evaluate(i, t0, q0, v0, a0);
  evaluate(i, t1, q1, v1, a1);
  // The same quintic on [t0, t1] in Bezier form, control points P0 .. P5; its rate is
  // (5 / h) sum_k (P_k+1 - P_k) B_k^4, so |dq| <= (5 / h) max_k |P_k+1 - P_k| per joint.
  const double h = t1 - t0;
  if (!(h > 0.0)) return v0.cwiseAbs();
  const Eigen::VectorXd P1 = q0 + h / 5.0 * v0, P2 = q0 + 2.0 * h / 5.0 * v0 + h * h / 20.0 * a0;
  const Eigen::VectorXd P4 = q1 - h / 5.0 * v1, P3 = q1 - 2.0 * h / 5.0 * v1 + h * h / 20.0 * a1;
  return (5.0 / h) * (P1 - q0)
                         .cwiseAbs()
                         .cwiseMax((P2 - P1).cwiseAbs())
                         .cwiseMax((P3 - P2).cwiseAbs())
                         .cwiseMax((P4 - P3).cwiseAbs())
                         .cwiseMax((q1 - P4).cwiseAbs());
}

}  // namespace rnsplan
