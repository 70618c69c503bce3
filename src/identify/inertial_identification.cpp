// Inertial-parameter identification from momentum (see inertial_identification.hpp).
#include "identify/inertial_identification.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "dynamics/kinematics.hpp"

namespace rnsplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Rank threshold of the pivoted QR, relative to the largest pivot of unit-norm columns: random
// states give well-separated pivots (structural zeros come out near 1e-15).
constexpr double kRankThreshold = 1e-9;

// Columns scaled to unit norm (a zero column keeps scale 1).
Eigen::VectorXd columnScales(const Eigen::MatrixXd& W) {
  Eigen::VectorXd d = W.colwise().norm().transpose();
  for (Eigen::Index k = 0; k < d.size(); ++k)
    if (!(d(k) > 0.0)) d(k) = 1.0;
  return d;
}

double conditionOfUpper(const Eigen::MatrixXd& R) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R);
  const Eigen::VectorXd& s = svd.singularValues();
  if (s.size() == 0) return 1.0;
  return s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : std::numeric_limits<double>::infinity();
}

}  // namespace

IdentificationProblem identificationProblem(const RobotModel& model, const std::vector<int>& frames) {
  IdentificationProblem p;
  p.frames = frames;
  const int nb = model.numBodies();
  p.known.resize(kInertialParameters, nb);
  for (int b = 0; b < nb; ++b) p.known.col(b) = inertialParameters(model.body(b).inertia);
  std::vector<double> values;
  for (std::size_t l = 0; l < frames.size(); ++l) {
    const int f = frames[l];
    if (f < 0 || f >= static_cast<int>(model.frames().size()))
      throw std::invalid_argument("identificationProblem: frame index " + std::to_string(f) + " out of range");
    for (std::size_t k = 0; k < l; ++k)
      if (frames[k] == f) throw std::invalid_argument("identificationProblem: frame " + std::to_string(f) + " twice");
    const Frame& frame = model.frames()[f];
    p.link_to_body.push_back(parameterTransform(frame.X_BF));
    const InertialParameters phi = inertialParameters(frame.inertia);
    p.known.col(frame.body) -= p.link_to_body.back() * phi;
    // The base's mass fixes the scale of the homogeneous equation: it stays known.
    const bool base_link = frame.body == 0 && f == 0;
    if (base_link) p.known(0, 0) += phi(0);
    for (int k = base_link ? 1 : 0; k < kInertialParameters; ++k) {
      p.columns.emplace_back(static_cast<int>(l), k);
      p.column_names.push_back(frame.name + "." + inertialParameterName(k));
      values.push_back(phi(k));
    }
  }
  p.model_values = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  return p;
}

StackedRegressor stackRegressor(const RobotModel& model, Workspace& ws, const IdentificationProblem& problem,
                                const std::vector<MotionSample>& samples) {
  const Eigen::Index N = static_cast<Eigen::Index>(samples.size());
  const Eigen::Index c = static_cast<Eigen::Index>(problem.columns.size());
  const Eigen::Map<const Eigen::VectorXd> known(problem.known.data(), problem.known.size());
  StackedRegressor out;
  out.W.resize(6 * N, c);
  out.y.resize(6 * N);
  Eigen::MatrixXd Y;
  std::vector<Eigen::Matrix<double, 6, kInertialParameters>> link_rows(problem.frames.size());
  for (Eigen::Index s = 0; s < N; ++s) {
    const MotionSample& m = samples[static_cast<std::size_t>(s)];
    forwardKinematics(model, ws, m.q);
    momentumRegressor(model, ws, m.nu0, m.dq, Y);
    out.y.segment<6>(6 * s) = -Y * known;
    for (std::size_t l = 0; l < problem.frames.size(); ++l) {
      const int b = model.frames()[problem.frames[l]].body;
      link_rows[l] = Y.middleCols<kInertialParameters>(kInertialParameters * b) * problem.link_to_body[l];
    }
    for (Eigen::Index k = 0; k < c; ++k) {
      const auto& [l, j] = problem.columns[static_cast<std::size_t>(k)];
      out.W.block<6, 1>(6 * s, k) = link_rows[static_cast<std::size_t>(l)].col(j);
    }
  }
  return out;
}

IdentifiableSet identifiableSet(const RobotModel& model, Workspace& ws, const IdentificationProblem& problem,
                                std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const int c = static_cast<int>(problem.columns.size());
  std::vector<MotionSample> states(static_cast<std::size_t>(c / 2 + 4));
  for (MotionSample& s : states) {
    s.q.resize(model.numJoints());
    s.dq.resize(model.numJoints());
    for (int j = 0; j < model.numJoints(); ++j) {
      const Body& b = model.jointBody(j);
      const bool bounded = std::isfinite(b.lower) && std::isfinite(b.upper);
      s.q(j) = std::uniform_real_distribution<double>(bounded ? b.lower : -kPi, bounded ? b.upper : kPi)(rng);
      s.dq(j) = normal(rng);
    }
    for (int k = 0; k < 6; ++k) s.nu0(k) = normal(rng);
  }
  const StackedRegressor random = stackRegressor(model, ws, problem, states);
  const Eigen::VectorXd d = columnScales(random.W);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(random.W * d.cwiseInverse().asDiagonal());
  qr.setThreshold(kRankThreshold);
  IdentifiableSet set;
  set.rank = static_cast<int>(qr.rank());
  const auto& perm = qr.colsPermutation().indices();
  for (int k = 0; k < c; ++k) (k < set.rank ? set.independent : set.dependent).push_back(perm(k));
  const Eigen::MatrixXd R = qr.matrixR().topRows(set.rank).template triangularView<Eigen::Upper>();
  const Eigen::MatrixXd R11 = R.leftCols(set.rank);
  const Eigen::MatrixXd R12 = R.rightCols(c - set.rank);
  // Scaled: W2 D2^-1 = W1 D1^-1 Ks; unscaled K = D1^-1 Ks D2.
  // (Eigen's triangular solve indexes element (0, 0) of an empty right-hand side: full rank skips it.)
  const Eigen::MatrixXd Ks = c > set.rank ? Eigen::MatrixXd(R11.triangularView<Eigen::Upper>().solve(R12))
                                          : Eigen::MatrixXd(set.rank, 0);
  set.K.resize(set.rank, c - set.rank);
  for (int i = 0; i < set.rank; ++i)
    for (int j = 0; j < c - set.rank; ++j)
      set.K(i, j) = Ks(i, j) * d(set.dependent[static_cast<std::size_t>(j)]) / d(set.independent[static_cast<std::size_t>(i)]);
  for (int j = 0; j < c - set.rank; ++j)
    if (Ks.col(j).cwiseAbs().maxCoeff() < kRankThreshold) set.without_effect.push_back(set.dependent[static_cast<std::size_t>(j)]);
  return set;
}

Eigen::MatrixXd independentColumns(const IdentifiableSet& set, const Eigen::MatrixXd& W) {
  Eigen::MatrixXd W1(W.rows(), set.rank);
  for (int i = 0; i < set.rank; ++i) W1.col(i) = W.col(set.independent[static_cast<std::size_t>(i)]);
  return W1;
}

Eigen::VectorXd baseParameters(const IdentifiableSet& set, const Eigen::VectorXd& phi) {
  Eigen::VectorXd phi1(set.rank), phi2(static_cast<Eigen::Index>(set.dependent.size()));
  for (int i = 0; i < set.rank; ++i) phi1(i) = phi(set.independent[static_cast<std::size_t>(i)]);
  for (std::size_t j = 0; j < set.dependent.size(); ++j) phi2(static_cast<Eigen::Index>(j)) = phi(set.dependent[j]);
  return phi1 + set.K * phi2;
}

std::string combinationName(const IdentifiableSet& set, const IdentificationProblem& problem, int i) {
  std::ostringstream os;
  os.precision(4);
  os << problem.column_names[static_cast<std::size_t>(set.independent[static_cast<std::size_t>(i)])];
  for (std::size_t j = 0; j < set.dependent.size(); ++j) {
    const double k = set.K(i, static_cast<Eigen::Index>(j));
    if (std::abs(k) <= 1e-12) continue;
    os << (k < 0 ? " - " : " + ");
    if (std::abs(std::abs(k) - 1.0) > 1e-12) os << std::abs(k) << " ";
    os << problem.column_names[static_cast<std::size_t>(set.dependent[j])];
  }
  return os.str();
}

double regressorConditionNumber(const IdentifiableSet& set, const StackedRegressor& data) {
  const Eigen::MatrixXd W1 = independentColumns(set, data.W);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(W1 * columnScales(W1).cwiseInverse().asDiagonal());
  return conditionOfUpper(qr.matrixQR().topRows(set.rank).triangularView<Eigen::Upper>());
}

ParameterEstimate estimateParameters(const IdentifiableSet& set, const IdentificationProblem& problem,
                                     const StackedRegressor& data, const NormalEquationBias& bias) {
  ParameterEstimate e;
  const int r = set.rank;
  e.rows = static_cast<int>(data.W.rows());
  const Eigen::MatrixXd W1 = independentColumns(set, data.W);
  const Eigen::VectorXd d = columnScales(W1);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W1 * d.cwiseInverse().asDiagonal());
  qr.setThreshold(kRankThreshold);
  e.data_rank = static_cast<int>(qr.rank());
  const Eigen::MatrixXd R = qr.matrixR().topRows(r).triangularView<Eigen::Upper>();
  e.condition_number = conditionOfUpper(R);
  e.beta = d.cwiseInverse().asDiagonal() * qr.solve(data.y);
  if (bias.WtW.size() > 0 && e.data_rank == r) {
    // In the unit-norm column scaling, as the QR above.
    const auto Dinv = d.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd N = Dinv * (W1.transpose() * W1 - bias.WtW) * Dinv;
    e.beta = Dinv * N.ldlt().solve(Dinv * (W1.transpose() * data.y - bias.Wty));
  }
  const Eigen::VectorXd residual = data.y - W1 * e.beta;
  const int dof = std::max(1, e.rows - r);
  e.sigma = residual.norm() / std::sqrt(static_cast<double>(dof));
  e.residual_rms = e.rows > 0 ? residual.norm() / std::sqrt(static_cast<double>(e.rows)) : 0.0;
  // (W1^T W1)^-1 = D^-1 P R^-1 R^-T P^T D^-1 from the scaled QR W1 D^-1 P = Q R.
  const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(r, r));
  const Eigen::MatrixXd cov_permuted = Rinv * Rinv.transpose();
  const auto& perm = qr.colsPermutation().indices();
  e.beta_cov.resize(r, r);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j)
      e.beta_cov(perm(i), perm(j)) = e.sigma * e.sigma * cov_permuted(i, j) / (d(perm(i)) * d(perm(j)));
  e.beta_sd = e.beta_cov.diagonal().cwiseSqrt();
  e.phi = problem.model_values;
  for (int i = 0; i < r; ++i) {
    double v = e.beta(i);
    for (std::size_t j = 0; j < set.dependent.size(); ++j)
      v -= set.K(i, static_cast<Eigen::Index>(j)) * problem.model_values(set.dependent[j]);
    e.phi(set.independent[static_cast<std::size_t>(i)]) = v;
  }
  return e;
}

Eigen::MatrixXd parameterCovariance(const IdentifiableSet& set, const ParameterEstimate& e) {
  const Eigen::Index c = e.phi.size();
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(c, c);
  for (int i = 0; i < set.rank; ++i)
    for (int j = 0; j < set.rank; ++j)
      cov(set.independent[static_cast<std::size_t>(i)], set.independent[static_cast<std::size_t>(j)]) = e.beta_cov(i, j);
  return cov;
}

MassPropertiesSd massPropertiesSd(const InertialParameters& phi, const ParameterTransform& covariance) {
  // J (13 x 10): d(mass, com, inertia_com (row-major 3 x 3)) / d phi.
  const auto flat = [](const InertialParameters& p) {
    const MassProperties mp = massProperties(p);
    Eigen::Matrix<double, 13, 1> v;
    v(0) = p(0);
    v.segment<3>(1) = mp.com;
    for (int r = 0; r < 3; ++r) v.segment<3>(4 + 3 * r) = mp.inertia_com.row(r).transpose();
    return v;
  };
  Eigen::Matrix<double, 13, kInertialParameters> J;
  const double scale = std::max(phi.cwiseAbs().maxCoeff(), 1e-12);
  for (int k = 0; k < kInertialParameters; ++k) {
    const double h = 1e-6 * scale;
    InertialParameters plus = phi, minus = phi;
    plus(k) += h;
    minus(k) -= h;
    J.col(k) = (flat(plus) - flat(minus)) / (2.0 * h);
  }
  const Eigen::Matrix<double, 13, 1> var = (J * covariance * J.transpose()).diagonal().cwiseMax(0.0);
  MassPropertiesSd sd;
  sd.mass = std::sqrt(var(0));
  sd.com = var.segment<3>(1).cwiseSqrt();
  for (int r = 0; r < 3; ++r) sd.inertia_com.row(r) = var.segment<3>(4 + 3 * r).cwiseSqrt().transpose();
  return sd;
}

std::string physicalConsistency(const InertialParameters& phi) {
  std::ostringstream os;
  if (!(phi(0) > 0.0)) {
    os << "mass " << phi(0) << " kg is not positive";
    return os.str();
  }
  const MassProperties mp = massProperties(phi);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(mp.inertia_com, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d I = eig.eigenvalues();  // ascending
  if (!(I(0) > 0.0)) {
    os << "inertia about the com is not positive definite (principal moments " << I(0) << ", " << I(1) << ", "
       << I(2) << " kg m^2)";
  } else if (I(0) + I(1) < I(2) * (1.0 - 1e-9)) {
    os << "principal moments " << I(0) << " + " << I(1) << " < " << I(2) << " kg m^2 break the triangle inequality";
  }
  return os.str();
}

RobotModel withLinkInertias(const RobotModel& model, const std::vector<std::pair<int, MassProperties>>& links) {
  std::vector<Frame> frames = model.frames();
  for (const auto& [f, mp] : links) frames.at(static_cast<std::size_t>(f)).inertia = mp;
  std::vector<InertialParameters> merged(static_cast<std::size_t>(model.numBodies()), InertialParameters::Zero());
  for (const Frame& f : frames) merged[static_cast<std::size_t>(f.body)] += parameterTransform(f.X_BF) * inertialParameters(f.inertia);
  std::vector<Body> bodies = model.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) bodies[b].inertia = massProperties(merged[b]);
  return RobotModel(model.name(), model.source(), std::move(bodies), std::move(frames), model.warnings());
}

}  // namespace rnsplan
