// Fourier-control steering in the RNS by Levenberg-Marquardt on the endpoint map (see
// rns_steering.hpp).
#include "planners/rns_steering.hpp"

#include "dynamics/rns_brackets.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace rnsplan {
namespace {

// RK4 steps of the coarse grid on which the endpoint map is solved.
constexpr int kCoarseSteps = 20;
// Central-difference step of d f / d q, rad (or m): error ~h^2 |f'''| / 6 + eps / h ~1e-10 for
// a field smooth at the scale of a joint radian. Forward differences (error ~h |f''| ~1e-6) are
// not enough: the directions across the distribution have singular values of dF/dlambda down to
// ~1e-6 (weak brackets, small loops), and a Jacobian error of that size stalls Newton there.
constexpr double kFieldDifferenceStep = 1e-5;
// Coarse solve: converged when the endpoint is within this of the target (rad); the fine grid's
// chord steps then take it to kFinalTolerance.
constexpr double kCoarseTolerance = 1e-7;
constexpr double kFinalTolerance = 1e-10;
constexpr int kChordIterations = 8;
constexpr int kStallIterations = 6;

// Deterministic uniform numbers in [-1, 1) from a 64-bit state (splitmix64, Steele et al. 2014):
// the same on every platform, unlike the std distributions.
double nextUniform(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
}

std::uint64_t hashEndpoints(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes of both vectors
  for (const Eigen::VectorXd* v : {&a, &b})
    for (Eigen::Index i = 0; i < v->size(); ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, v->data() + i, sizeof bits);
      for (int k = 0; k < 8; ++k) h = (h ^ ((bits >> (8 * k)) & 0xFF)) * 1099511628211ull;
    }
  return h;
}

}  // namespace

bool RnsSteering::bracketSeed(RnsScratch& s, const Eigen::VectorXd& from, const Eigen::VectorXd& across,
                              Eigen::MatrixXd& lambda) const {
  // First-order bracket expansion (PHYSICS.md sec. 3; Sussmann 1993): the control
  // v = N (c + sum_k A_k cos w_k t + B_k sin w_k t), w_k = 2 pi k, sweeps the signed areas
  // S = sum_k (A_k B_k^T - B_k A_k^T) / (2 w_k) in the coordinates of the RNS basis N and moves q
  // across D by sum_{a<b} S_ab [X_a, X_b]. The areas: least squares with minimum norm; S is
  // split into rank-2 blocks sigma (y x^T - x y^T) (x the top eigenvector of S^T S, y = S x /
  // sigma), the largest on the first harmonic, with A = c y, B = c x, c = sqrt(2 w sigma).
  const BracketAnalysis b = analyzeBrackets(system_.model(), s.ws, system_.fullFromDriven(s, from), system_.driven());
  const int r = b.rns_dimension;
  if (r < 2 || b.across.cols() == 0) return false;
  const Eigen::VectorXd areas = b.across.completeOrthogonalDecomposition().solve(across);
  if (!areas.allFinite()) return false;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(r, r);
  for (int a = 0, k = 0; a < r; ++a)
    for (int c = a + 1; c < r; ++c, ++k) S(a, c) = areas(k), S(c, a) = -areas(k);
  for (int k = 1; k <= options_.harmonics; ++k) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S.transpose() * S);
    const Eigen::VectorXd x = eig.eigenvectors().col(r - 1);
    const double sigma = (S * x).norm();
    if (!(sigma > 0.0)) break;
    const Eigen::VectorXd y = S * x / sigma;
    const double c = std::sqrt(2.0 * 2.0 * M_PI * k * sigma);
    lambda.col(2 * k) = b.basis * (c * y);      // cosine
    lambda.col(2 * k - 1) = b.basis * (c * x);  // sine
    S -= sigma * (y * x.transpose() - x * y.transpose());
  }
  return lambda.allFinite();
}

SteeredPath SteeredPath::reversed() const {
  // The same curve run backwards: q'(t) = q(1 - t), so its rates change sign.
  SteeredPath r;
  r.nodes.assign(nodes.rbegin(), nodes.rend());
  for (auto it = rates.rbegin(); it != rates.rend(); ++it) r.rates.push_back(-*it);
  return r;
}

RnsSteering::RnsSteering(const RnsSystem& system, SteeringOptions options) : system_(system), options_(options) {}

void RnsSteering::basis(double t, Eigen::VectorXd& phi) const {
  phi.resize(2 * options_.harmonics + 1);
  phi(0) = 1.0;
  for (int k = 1; k <= options_.harmonics; ++k) {
    phi(2 * k - 1) = std::sin(2.0 * M_PI * k * t);
    phi(2 * k) = std::cos(2.0 * M_PI * k * t);
  }
}

Eigen::VectorXd RnsSteering::integrate(RnsScratch& s, const Eigen::VectorXd& x0, const Eigen::MatrixXd& lambda,
                                       int steps, Eigen::MatrixXd* Z, SteeredPath* path) const {
  const int na = system_.numDriven();
  const int nb = static_cast<int>(lambda.cols());
  const double h = 1.0 / steps;
  // Buffers sized on the first step: the steps themselves do not allocate.
  Eigen::VectorXd x = x0, fk, xk, xt, phi, v;
  Eigen::MatrixXd Pi, Ax;
  // Field and, with dZ, the variational right-hand side at (x, Zx, t).
  const auto stage = [&](const Eigen::VectorXd& xs, const Eigen::MatrixXd* Zs, double t, Eigen::VectorXd& dx,
                         Eigen::MatrixXd* dZ) {
    basis(t, phi);
    v.noalias() = lambda * phi;
    system_.drivenField(s, xs, v, dx, dZ ? &Pi : nullptr);
    if (!dZ) return;
    Ax.resize(na, na);
    for (int k = 0; k < na; ++k) {
      xk = xs;
      xk(k) += kFieldDifferenceStep;
      system_.drivenField(s, xk, v, fk);
      Ax.col(k) = fk;
      xk(k) -= 2.0 * kFieldDifferenceStep;
      system_.drivenField(s, xk, v, fk);
      Ax.col(k) = (Ax.col(k) - fk) / (2.0 * kFieldDifferenceStep);
    }
    dZ->noalias() = Ax * *Zs;
    for (int m = 0; m < nb; ++m) dZ->middleCols(m * na, na) += phi(m) * Pi;
  };
  if (Z) Z->setZero(na, na * nb);
  if (path) {
    path->nodes.clear();
    path->rates.clear();
  }
  Eigen::VectorXd k1, k2, k3, k4;
  Eigen::MatrixXd Z1, Z2, Z3, Z4, Zt;
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    if (Z) {
      Z1.resize(na, na * nb), Z2.resize(na, na * nb), Z3.resize(na, na * nb), Z4.resize(na, na * nb);
      stage(x, Z, t, k1, &Z1);
      Zt = *Z + 0.5 * h * Z1;
      xt = x + 0.5 * h * k1;
      stage(xt, &Zt, t + 0.5 * h, k2, &Z2);
      Zt = *Z + 0.5 * h * Z2;
      xt = x + 0.5 * h * k2;
      stage(xt, &Zt, t + 0.5 * h, k3, &Z3);
      Zt = *Z + h * Z3;
      xt = x + h * k3;
      stage(xt, &Zt, t + h, k4, &Z4);
      *Z += (h / 6.0) * (Z1 + 2.0 * Z2 + 2.0 * Z3 + Z4);
    } else {
      stage(x, nullptr, t, k1, nullptr);
      xt = x + 0.5 * h * k1;
      stage(xt, nullptr, t + 0.5 * h, k2, nullptr);
      xt = x + 0.5 * h * k2;
      stage(xt, nullptr, t + 0.5 * h, k3, nullptr);
      xt = x + h * k3;
      stage(xt, nullptr, t + h, k4, nullptr);
    }
    if (path) {
      path->nodes.push_back(x);
      path->rates.push_back(k1);
    }
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  if (path) {
    path->nodes.push_back(x);
    stage(x, nullptr, 1.0, k1, nullptr);
    path->rates.push_back(k1);
  }
  return x;
}

bool RnsSteering::steer(RnsScratch& s, const Eigen::VectorXd& from, const Eigen::VectorXd& to, SteeredPath& out,
                        std::uint64_t& work, bool closure) const {
  const int na = system_.numDriven();
  const int nb = 2 * options_.harmonics + 1;
  const std::uint64_t variational_cost = static_cast<std::uint64_t>(kCoarseSteps) * (1 + 2 * na);
  const Eigen::VectorXd delta = to - from;
  if (delta.lpNorm<Eigen::Infinity>() == 0.0) {
    out.nodes = {from, to};
    out.rates = {Eigen::VectorXd::Zero(na), Eigen::VectorXd::Zero(na)};
    return true;
  }
  // Size of the seed's harmonics: loops of amplitude a sweep areas ~a^2, and moving a distance
  // d across the distribution costs an area ~d / sigma_b: a ~ sqrt(d_perp).
  Eigen::VectorXd along;
  Eigen::MatrixXd Pi;
  system_.drivenField(s, from, delta, along, &Pi);
  const double across = (delta - along).norm();
  const double amplitude = 0.5 * std::sqrt(across) + 0.05 * delta.norm();
  std::uint64_t rng = hashEndpoints(from, to);

  // The pseudo-random harmonics, then, for a closure in the pure RNS, the loops of the bracket
  // expansion (first-order: for a wide gap its loops can be far too large or small, and a
  // failed solve costs a full Levenberg-Marquardt run, so only where the search needs this one
  // connection); the brackets are analysed only once the other seeds have failed.
  const bool bracket_attempt = closure && system_.stateSize() == na && system_.wheelShare() == 0.0;
  for (int attempt = 0; attempt < options_.attempts + (bracket_attempt ? 1 : 0); ++attempt) {
    Eigen::MatrixXd lambda(na, nb);
    if (attempt == options_.attempts) {
      lambda.setZero();
      lambda.col(0) = delta;
      if (!bracketSeed(s, from, delta - along, lambda)) break;
    } else {
      lambda.col(0) = delta;
      for (int m = 1; m < nb; ++m)
        for (int i = 0; i < na; ++i) lambda(i, m) = amplitude * nextUniform(rng);
    }
    Eigen::MatrixXd Z, Z_trial;
    Eigen::VectorXd r = integrate(s, from, lambda, kCoarseSteps, &Z, nullptr) - to;
    work += variational_cost;
    double mu = 1e-3 * Z.squaredNorm() / na, nu = 2.0;
    bool converged = false;
    const double r0 = r.norm();
    for (int it = 0; it < options_.max_iterations && !converged; ++it) {
      if (r.lpNorm<Eigen::Infinity>() < kCoarseTolerance) {
        converged = true;
        break;
      }
      // A residual still above a third of the first after kStallIterations means the target is
      // too far across the distribution for loops this size.
      if (it == kStallIterations && r.norm() > r0 / 3.0) break;
      // Damped minimum-norm step: delta_lambda = Z^T (Z Z^T + mu I)^-1 r.
      Eigen::MatrixXd G = Z * Z.transpose();
      G.diagonal().array() += mu;
      const Eigen::VectorXd d = Z.transpose() * G.ldlt().solve(r);
      const Eigen::MatrixXd trial = lambda - Eigen::Map<const Eigen::MatrixXd>(d.data(), na, nb);
      const Eigen::VectorXd r_trial = integrate(s, from, trial, kCoarseSteps, &Z_trial, nullptr) - to;
      work += variational_cost;
      // Gain ratio of the actual to the predicted decrease, and Nielsen's damping update
      // (Madsen, Nielsen & Tingleff, Methods for non-linear least squares problems, 2004, 3.2):
      // smoother than fixed factors, which make the damping alternate in the narrow curved
      // valleys that weak bracket directions produce.
      const Eigen::VectorXd predicted = r - Z * d;
      const double gain = (r.squaredNorm() - r_trial.squaredNorm()) / std::max(r.squaredNorm() - predicted.squaredNorm(), 1e-300);
      if (r_trial.allFinite() && gain > 0.0) {
        lambda = trial, r = r_trial, Z.swap(Z_trial);
        mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3));
        mu = std::max(mu, 1e-15 * Z.squaredNorm());
        nu = 2.0;
      } else {
        mu *= nu;
        nu *= 2.0;
      }
    }
    if (!converged) continue;

    // Fine grid: every step moves no point by more than options_.step.
    SteeredPath coarse;
    integrate(s, from, lambda, kCoarseSteps, nullptr, &coarse);
    work += kCoarseSteps;
    double length = 0.0;
    Eigen::VectorXd dstate = Eigen::VectorXd::Zero(system_.stateSize());
    for (std::size_t k = 1; k < coarse.nodes.size(); ++k) {
      dstate.head(na) = coarse.nodes[k] - coarse.nodes[k - 1];
      length += system_.pointSpeedBound(dstate);
    }
    int fine = std::max(kCoarseSteps, static_cast<int>(std::ceil(1.25 * length / options_.step)));
    const Eigen::LDLT<Eigen::MatrixXd> chord(Z * Z.transpose() + 1e-12 * Z.squaredNorm() / na *
                                                                      Eigen::MatrixXd::Identity(na, na));
    // The coarse nodes' chords underestimate a loopy path's length: when a fine step still moves
    // a point by more than options_.step, the grid is refined in proportion and polished again.
    for (int sizing = 0; sizing < 3; ++sizing) {
      if (fine > options_.max_fine_steps) return false;
      bool polished = false;
      for (int it = 0; it < kChordIterations && !polished; ++it) {
        r = integrate(s, from, lambda, fine, nullptr, &out) - to;
        work += fine;
        if (!r.allFinite()) break;
        polished = r.lpNorm<Eigen::Infinity>() < kFinalTolerance;
        if (polished) break;
        const Eigen::VectorXd d = Z.transpose() * chord.solve(r);
        lambda -= Eigen::Map<const Eigen::MatrixXd>(d.data(), na, nb);
      }
      if (!polished) break;
      double longest = 0.0;
      for (std::size_t k = 1; k < out.nodes.size(); ++k) {
        dstate.head(na) = out.nodes[k] - out.nodes[k - 1];
        longest = std::max(longest, system_.pointSpeedBound(dstate));
      }
      if (longest <= options_.step) {
        out.nodes.back() = to;  // the residual is below kFinalTolerance: make the join exact
        return true;
      }
      fine = static_cast<int>(std::ceil(1.1 * fine * longest / options_.step));
    }
  }
  return false;
}

}  // namespace rnsplan
