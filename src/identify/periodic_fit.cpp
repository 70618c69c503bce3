// Denoising a periodic excitation record (see periodic_fit.hpp).
#include "identify/periodic_fit.hpp"

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

namespace rnsplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Step of the central difference d r / d q, rad (m): the momentum is smooth in q, and 1e-6
// balances truncation (h^2 ~ 1e-12) against rounding (1e-16 / h ~ 1e-10) of the residual.
constexpr double kJointStep = 1e-6;
// Floor of a channel's residual sd relative to its RMS: a noise-free channel fits to rounding,
// and its weight must stay finite.
constexpr double kResidualFloor = 1e-14;

double rms(const Eigen::VectorXd& v) { return v.size() > 0 ? v.norm() / std::sqrt(static_cast<double>(v.size())) : 0.0; }

}  // namespace

Eigen::RowVectorXd harmonicRow(double t, double period_s, int harmonics, bool derivative) {
  const double w = 2.0 * kPi / period_s;
  Eigen::RowVectorXd row(2 * harmonics + 1);
  row(0) = derivative ? 0.0 : 1.0;
  for (int l = 1; l <= harmonics; ++l) {
    const double a = l * w * t, lw = l * w;
    row(2 * l - 1) = derivative ? -lw * std::sin(a) : std::cos(a);
    row(2 * l) = derivative ? lw * std::cos(a) : std::sin(a);
  }
  return row;
}

PeriodicFit fitPeriodicJoints(const std::vector<MotionSample>& samples, double period_s, int harmonics) {
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    throw std::invalid_argument("fitPeriodicJoints: the period must be positive");
  if (harmonics < 1) throw std::invalid_argument("fitPeriodicJoints: at least one harmonic");
  const Eigen::Index N = static_cast<Eigen::Index>(samples.size());
  const Eigen::Index K = 2 * harmonics + 1;
  if (N < 2 * K) throw std::invalid_argument("fitPeriodicJoints: fewer samples than twice the coefficients");
  const Eigen::Index n = samples.front().q.size();
  PeriodicFit fit;
  fit.period_s = period_s;
  fit.harmonics = harmonics;
  fit.coefficients = Eigen::MatrixXd::Zero(K, n);
  fit.covariance.resize(static_cast<std::size_t>(n));
  fit.fitted.assign(static_cast<std::size_t>(n), false);
  fit.q_residual_sd = fit.dq_residual_sd = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd B(N, K), D(N, K);
  for (Eigen::Index k = 0; k < N; ++k) {
    B.row(k) = harmonicRow(samples[static_cast<std::size_t>(k)].t, period_s, harmonics, false);
    D.row(k) = harmonicRow(samples[static_cast<std::size_t>(k)].t, period_s, harmonics, true);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_q(B), qr_dq(D);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd q(N), dq(N);
    for (Eigen::Index k = 0; k < N; ++k) {
      q(k) = samples[static_cast<std::size_t>(k)].q(j);
      dq(k) = samples[static_cast<std::size_t>(k)].dq(j);
    }
    if (dq.cwiseAbs().maxCoeff() == 0.0) continue;  // at rest: nothing to fit, nothing noisy
    // Each channel's own residual sd sets its weight in the joint fit.
    const double sq = std::max(rms(q - B * qr_q.solve(q)), kResidualFloor * rms(q));
    const double sdq = std::max(rms(dq - D * qr_dq.solve(dq)), kResidualFloor * rms(dq));
    Eigen::MatrixXd A(2 * N, K);
    A << B / sq, D / sdq;
    Eigen::VectorXd y(2 * N);
    y << q / sq, dq / sdq;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    const Eigen::VectorXd c = qr.solve(y);
    const Eigen::VectorXd r = y - A * c;
    // (A^T A)^-1 scaled by the weighted residual's variance (about 1 when the weights are right).
    const double s2 = r.squaredNorm() / static_cast<double>(2 * N - K);
    const Eigen::MatrixXd AtA = A.transpose() * A;
    fit.covariance[static_cast<std::size_t>(j)] = s2 * AtA.ldlt().solve(Eigen::MatrixXd::Identity(K, K));
    fit.coefficients.col(j) = c;
    fit.fitted[static_cast<std::size_t>(j)] = true;
    fit.q_residual_sd(j) = rms(q - B * c);
    fit.dq_residual_sd(j) = rms(dq - D * c);
  }
  return fit;
}

std::vector<MotionSample> withFittedJoints(const PeriodicFit& fit, const std::vector<MotionSample>& samples) {
  std::vector<MotionSample> out = samples;
  for (MotionSample& s : out) {
    const Eigen::RowVectorXd b = harmonicRow(s.t, fit.period_s, fit.harmonics, false);
    const Eigen::RowVectorXd d = harmonicRow(s.t, fit.period_s, fit.harmonics, true);
    for (Eigen::Index j = 0; j < s.q.size(); ++j) {
      if (!fit.fitted[static_cast<std::size_t>(j)]) continue;
      s.q(j) = b.dot(fit.coefficients.col(j));
      s.dq(j) = d.dot(fit.coefficients.col(j));
    }
  }
  return out;
}

Eigen::MatrixXd fitCovariance(const RobotModel& model, Workspace& ws, const IdentifiableSet& set,
                              const IdentificationProblem& problem, const PeriodicFit& fit,
                              const std::vector<MotionSample>& samples, const ParameterEstimate& e) {
  const Eigen::Index N = static_cast<Eigen::Index>(samples.size());
  const Eigen::Index K = 2 * fit.harmonics + 1;
  const auto residual = [&](const std::vector<MotionSample>& s) {
    const StackedRegressor d = stackRegressor(model, ws, problem, s);
    return Eigen::VectorXd(d.W * e.phi - d.y);  // W phi = W_1 beta (dependent columns W_2 = W_1 K)
  };
  Eigen::MatrixXd W1(6 * N, set.rank);
  {
    const StackedRegressor d = stackRegressor(model, ws, problem, samples);
    for (int i = 0; i < set.rank; ++i) W1.col(i) = d.W.col(set.independent[static_cast<std::size_t>(i)]);
  }
  const Eigen::VectorXd r0 = residual(samples);
  const Eigen::MatrixXd WtW = W1.transpose() * W1;
  const Eigen::LDLT<Eigen::MatrixXd> normal(WtW);
  Eigen::MatrixXd added = Eigen::MatrixXd::Zero(set.rank, set.rank);
  for (Eigen::Index j = 0; j < fit.coefficients.cols(); ++j) {
    if (!fit.fitted[static_cast<std::size_t>(j)]) continue;
    std::vector<MotionSample> plus = samples, minus = samples, rate = samples;
    for (Eigen::Index k = 0; k < N; ++k) {
      plus[static_cast<std::size_t>(k)].q(j) += kJointStep;
      minus[static_cast<std::size_t>(k)].q(j) -= kJointStep;
      rate[static_cast<std::size_t>(k)].dq(j) += 1.0;
    }
    const Eigen::VectorXd dr_dq = (residual(plus) - residual(minus)) / (2.0 * kJointStep);
    const Eigen::VectorXd dr_ddq = residual(rate) - r0;
    // d r / d c_l = dr/dq B_kl + dr/ddq D_kl, sample by sample (six rows each).
    Eigen::MatrixXd dr_dc(6 * N, K);
    for (Eigen::Index k = 0; k < N; ++k) {
      const double t = samples[static_cast<std::size_t>(k)].t;
      dr_dc.middleRows<6>(6 * k) = dr_dq.segment<6>(6 * k) * harmonicRow(t, fit.period_s, fit.harmonics, false) +
                                   dr_ddq.segment<6>(6 * k) * harmonicRow(t, fit.period_s, fit.harmonics, true);
    }
    const Eigen::MatrixXd S = -normal.solve(W1.transpose() * dr_dc);  // rank x K
    added += S * fit.covariance[static_cast<std::size_t>(j)] * S.transpose();
  }
  return added;
}

Vector6d twistNoiseVariance(const std::vector<MotionSample>& samples) {
  Vector6d sum = Vector6d::Zero();
  if (samples.size() < 3) return sum;
  for (std::size_t k = 1; k + 1 < samples.size(); ++k)
    sum += (samples[k + 1].nu0 - 2.0 * samples[k].nu0 + samples[k - 1].nu0).cwiseAbs2();
  return sum / (6.0 * static_cast<double>(samples.size() - 2));
}

NormalEquationBias twistNoiseBias(const RobotModel& model, Workspace& ws, const IdentifiableSet& set,
                                  const IdentificationProblem& problem, const std::vector<MotionSample>& samples,
                                  const Vector6d& variance) {
  NormalEquationBias bias;
  bias.WtW = Eigen::MatrixXd::Zero(set.rank, set.rank);
  bias.Wty = Eigen::VectorXd::Zero(set.rank);
  for (int i = 0; i < 6; ++i) {
    std::vector<MotionSample> unit = samples;
    for (MotionSample& s : unit) {
      s.dq.setZero();
      s.nu0 = Vector6d::Unit(i);
    }
    const StackedRegressor g = stackRegressor(model, ws, problem, unit);
    Eigen::MatrixXd G1(g.W.rows(), set.rank);
    for (int c = 0; c < set.rank; ++c) G1.col(c) = g.W.col(set.independent[static_cast<std::size_t>(c)]);
    bias.WtW += variance(i) * G1.transpose() * G1;
    bias.Wty += variance(i) * G1.transpose() * g.y;
  }
  return bias;
}

ParameterEstimate estimateFromFittedRecord(const RobotModel& model, Workspace& ws, const IdentifiableSet& set,
                                           const IdentificationProblem& problem, const PeriodicFit& fit,
                                           const std::vector<MotionSample>& samples) {
  const std::vector<MotionSample> fitted = withFittedJoints(fit, samples);
  const NormalEquationBias bias = twistNoiseBias(model, ws, set, problem, fitted, twistNoiseVariance(samples));
  ParameterEstimate e = estimateParameters(set, problem, stackRegressor(model, ws, problem, fitted), bias);
  if (e.data_rank < set.rank) return e;
  e.beta_cov += fitCovariance(model, ws, set, problem, fit, fitted, e);
  e.beta_sd = e.beta_cov.diagonal().cwiseSqrt();
  return e;
}

}  // namespace rnsplan
