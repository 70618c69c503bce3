// Identification from a periodic excitation record (see periodic_fit.hpp).
#include "identify/periodic_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <array>
#include <cmath>
#include <limits>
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
// Added to a sample's residual covariance, relative to its mean eigenvalue: keeps it invertible
// when a twist component is noise-free, far below any real noise.
constexpr double kCovarianceRegularization = 1e-9;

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

namespace {

// Per sample, the lower-triangular L_k^-1 of C_k = L_k L_k^T (an identity for no whitening).
using Whitening = std::vector<Matrix6d>;

void whiten(const Whitening& white, StackedRegressor& d) {
  for (std::size_t k = 0; k < white.size(); ++k) {
    const Eigen::Index r = 6 * static_cast<Eigen::Index>(k);
    d.W.middleRows<6>(r) = white[k] * d.W.middleRows<6>(r);
    d.y.segment<6>(r) = white[k] * d.y.segment<6>(r);
  }
}

// The stacked regressor of each unit twist component (no joint rates) at the samples' q: the
// regressor is linear in the twist, W_k = W_k(q, dq, 0) + sum_i nu0_i G_ki.
std::array<StackedRegressor, 6> unitTwistRegressors(const RobotModel& model, Workspace& ws,
                                                   const IdentificationProblem& problem,
                                                   const std::vector<MotionSample>& samples) {
  std::array<StackedRegressor, 6> out;
  for (int i = 0; i < 6; ++i) {
    std::vector<MotionSample> unit = samples;
    for (MotionSample& s : unit) {
      s.dq.setZero();
      s.nu0 = Vector6d::Unit(i);
    }
    out[static_cast<std::size_t>(i)] = stackRegressor(model, ws, problem, unit);
  }
  return out;
}

// E[dW_1^T dW_1] and E[dW_1^T dy] of white twist noise of these variances (rows as whitened).
NormalEquationBias twistNoiseBias(const IdentifiableSet& set, const std::array<StackedRegressor, 6>& units,
                                  const Vector6d& variance) {
  NormalEquationBias bias;
  bias.WtW = Eigen::MatrixXd::Zero(set.rank, set.rank);
  bias.Wty = Eigen::VectorXd::Zero(set.rank);
  for (int i = 0; i < 6; ++i) {
    const StackedRegressor& g = units[static_cast<std::size_t>(i)];
    const Eigen::MatrixXd G1 = independentColumns(set, g.W);
    bias.WtW += variance(i) * G1.transpose() * G1;
    bias.Wty += variance(i) * G1.transpose() * g.y;
  }
  return bias;
}

// L_k^-1 of the covariance the twist noise gives sample k's momentum residual,
// C_k = A_k diag(variance) A_k^T with A_k = d mu / d nu0 = G_k phi - g_k at the estimate phi
// (the locked-system inertia). A small multiple of the identity keeps C_k invertible when some
// component is noise-free.
Whitening twistWhitening(const std::array<StackedRegressor, 6>& units, const Eigen::VectorXd& phi,
                         const Vector6d& variance) {
  const Eigen::Index N = units[0].y.size() / 6;
  Whitening white(static_cast<std::size_t>(N), Matrix6d::Identity());
  if (!(variance.maxCoeff() > 0.0)) return white;  // a constant twist: nothing to weight by
  std::array<Eigen::VectorXd, 6> response;
  for (int i = 0; i < 6; ++i)
    response[static_cast<std::size_t>(i)] = units[static_cast<std::size_t>(i)].W * phi - units[static_cast<std::size_t>(i)].y;
  for (Eigen::Index k = 0; k < N; ++k) {
    Matrix6d A;
    for (int i = 0; i < 6; ++i) A.col(i) = response[static_cast<std::size_t>(i)].segment<6>(6 * k);
    Matrix6d C = A * variance.asDiagonal() * A.transpose();
    C += kCovarianceRegularization * std::max(C.trace() / 6.0, std::numeric_limits<double>::min()) * Matrix6d::Identity();
    const Eigen::LLT<Matrix6d> llt(C);
    white[static_cast<std::size_t>(k)] = llt.matrixL().solve(Matrix6d::Identity());
  }
  return white;
}

// S C S^T: the covariance the fit's coefficient errors add to the estimate e made from the
// fitted samples (rows whitened by `white`).
Eigen::MatrixXd fitCovariance(const RobotModel& model, Workspace& ws, const IdentifiableSet& set,
                              const IdentificationProblem& problem, const PeriodicFit& fit,
                              const std::vector<MotionSample>& samples, const Whitening& white,
                              const ParameterEstimate& e) {
  const Eigen::Index N = static_cast<Eigen::Index>(samples.size());
  const Eigen::Index K = 2 * fit.harmonics + 1;
  const auto residual = [&](const std::vector<MotionSample>& s) {
    StackedRegressor d = stackRegressor(model, ws, problem, s);
    whiten(white, d);
    return Eigen::VectorXd(d.W * e.phi - d.y);  // W phi = W_1 beta (dependent columns W_2 = W_1 K)
  };
  StackedRegressor d = stackRegressor(model, ws, problem, samples);
  whiten(white, d);
  const Eigen::MatrixXd W1 = independentColumns(set, d.W);
  const Eigen::VectorXd r0 = d.W * e.phi - d.y;
  const Eigen::LDLT<Eigen::MatrixXd> normal(W1.transpose() * W1);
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

}  // namespace

Vector6d twistNoiseVariance(const std::vector<MotionSample>& samples) {
  Vector6d sum = Vector6d::Zero();
  if (samples.size() < 3) return sum;
  for (std::size_t k = 1; k + 1 < samples.size(); ++k)
    sum += (samples[k + 1].nu0 - 2.0 * samples[k].nu0 + samples[k - 1].nu0).cwiseAbs2();
  return sum / (6.0 * static_cast<double>(samples.size() - 2));
}

ParameterEstimate estimateFromFittedRecord(const RobotModel& model, Workspace& ws, const IdentifiableSet& set,
                                           const IdentificationProblem& problem, const PeriodicFit& fit,
                                           const std::vector<MotionSample>& samples) {
  const std::vector<MotionSample> fitted = withFittedJoints(fit, samples);
  const Vector6d variance = twistNoiseVariance(samples);
  std::array<StackedRegressor, 6> units = unitTwistRegressors(model, ws, problem, fitted);
  StackedRegressor data = stackRegressor(model, ws, problem, fitted);
  // First pass unweighted, for the phi the weights need.
  const ParameterEstimate first = estimateParameters(set, problem, data, twistNoiseBias(set, units, variance));
  if (first.data_rank < set.rank) return first;
  const Whitening white = twistWhitening(units, first.phi, variance);
  whiten(white, data);
  for (StackedRegressor& u : units) whiten(white, u);
  ParameterEstimate e = estimateParameters(set, problem, data, twistNoiseBias(set, units, variance));
  e.beta_cov += fitCovariance(model, ws, set, problem, fit, fitted, white, e);
  e.beta_sd = e.beta_cov.diagonal().cwiseSqrt();
  return e;
}

}  // namespace rnsplan
