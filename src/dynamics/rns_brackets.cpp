// Analytic d Hbar / d q from the composite inertias (one pass over ancestor pairs), the RNS of a
// joint subset from one SVD of Hbar_J, and the brackets of projector fields from dP.
#include "dynamics/rns_brackets.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dynamics/rns.hpp"

namespace rnsplan {
namespace {

// Relative threshold for the rank of the bracket map A. Its entries are bounded by
// 2 |dHbar| / sigma_min(Hbar_J) for unit fields (the across part is Hbar_J^+ (DHbar[Y] X -
// DHbar[X] Y)) and their rounding is ~eps cond(Hbar_J) of that bound: a structural zero (an
// integrable D such as symmetric rotors') stays below ~1e-13 of it. Genuine brackets are far
// smaller than the bound when the base is heavy: sigma_b is 5e-7 of it for ets7 and 4e-6 for
// servicer7 at random configurations (4e-4 .. 5e-2 for the random test trees), so the threshold
// sits between the two: 50x above the rounding at cond(Hbar_J) = 1e3, 5e4x below ets7.
constexpr double kBracketRankTolerance = 1e-11;

// The RNS of the moving subset at q and the derivatives of its coupling.
struct SubsetRns {
  int m = 0, rank = 0;
  Eigen::MatrixXd V;                // m x m right singular vectors of Hbar_J: row space first, then D
  Eigen::MatrixXd pinv;             // Hbar_J^+, m x 3
  Eigen::MatrixXd P;                // I - Hbar_J^+ Hbar_J
  std::vector<Eigen::MatrixXd> dH;  // d Hbar_J / d q_{joints[k]}, m of 3 x m
  double sigma_min = 0.0;           // smallest nonzero singular value of Hbar_J
  double dH_norm = 0.0;             // sqrt(sum_k |dH_k|_F^2)
};

// function: the public entry point, for the messages of its argument checks.
SubsetRns subsetRns(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q, const std::vector<int>& joints,
                    const char* function) {
  checkWorkspace(model, ws, function);
  checkJointVector(model, function, "q", q.size());
  const int n = model.numJoints();
  std::vector<bool> seen(n, false);
  for (int j : joints) {
    checkIndex(function, "an entry of joints", j, n, "the moving joints");
    if (seen[j])
      throw std::invalid_argument(std::string(function) + ": joints lists joint " + std::to_string(j) +
                                  " twice (each moving joint at most once)");
    seen[j] = true;
  }
  std::vector<Matrix3Xd> dHbar;
  angularCouplingDerivatives(model, ws, q, dHbar);
  SubsetRns s;
  s.m = static_cast<int>(joints.size());
  Eigen::MatrixXd H(3, s.m);
  for (int a = 0; a < s.m; ++a) H.col(a) = ws.Hbar.col(joints[a]);
  s.dH.assign(s.m, Eigen::MatrixXd(3, s.m));
  for (int k = 0; k < s.m; ++k) {
    for (int a = 0; a < s.m; ++a) s.dH[k].col(a) = dHbar[joints[k]].col(joints[a]);
    s.dH_norm += s.dH[k].squaredNorm();
  }
  s.dH_norm = std::sqrt(s.dH_norm);
  s.pinv = Eigen::MatrixXd::Zero(s.m, 3);
  s.P = Eigen::MatrixXd::Identity(s.m, s.m);
  if (s.m == 0) return s;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  while (s.rank < sv.size() && sv(s.rank) > kCouplingRankTolerance * sv(0)) ++s.rank;
  s.V = svd.matrixV();
  if (s.rank == 0) return s;
  s.sigma_min = sv(s.rank - 1);
  const auto C = s.V.leftCols(s.rank);
  s.pinv = C * sv.head(s.rank).cwiseInverse().asDiagonal() * svd.matrixU().leftCols(s.rank).transpose();
  s.P.noalias() -= C * C.transpose();
  return s;
}

// Columns [X_a, X_b], a < b, of the fields X_a = P basis.col(a), from
// dP_k x = -Hbar^+ dH_k P x - P dH_k^T Hbar^+T x (the constant-rank pseudoinverse derivative).
Eigen::MatrixXd bracketsOf(const SubsetRns& s, const Eigen::MatrixXd& basis) {
  checkArgumentSize("rnsBrackets", "basis.rows()", basis.rows(), s.m, "one row per entry of joints");
  const int p = static_cast<int>(basis.cols());
  const Eigen::MatrixXd X = s.P * basis;  // the fields at q
  // DX[a] (m x m): column k = dP_k basis.col(a) = d X_a / d q_k.
  std::vector<Eigen::MatrixXd> DX(p, Eigen::MatrixXd(s.m, s.m));
  Eigen::MatrixXd transposed_part(s.m, s.m);
  for (int a = 0; a < p; ++a) {
    const Eigen::Vector3d w = s.pinv.transpose() * basis.col(a);
    for (int k = 0; k < s.m; ++k) {
      DX[a].col(k) = -(s.pinv * (s.dH[k] * X.col(a)));
      transposed_part.col(k) = s.dH[k].transpose() * w;
    }
    DX[a].noalias() -= s.P * transposed_part;
  }
  Eigen::MatrixXd out(s.m, p * (p - 1) / 2);
  int col = 0;
  for (int a = 0; a < p; ++a)
    for (int b = a + 1; b < p; ++b) out.col(col++) = DX[b] * X.col(a) - DX[a] * X.col(b);
  return out;
}

}  // namespace

void angularCouplingDerivatives(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                std::vector<Matrix3Xd>& dHbar) {
  checkWorkspace(model, ws, "angularCouplingDerivatives");
  checkJointVector(model, "angularCouplingDerivatives", "q", q.size());
  const int n = model.numJoints();
  angularCoupling(model, ws, q);
  dHbar.resize(n);
  const Eigen::Vector3d& c = ws.com;
  // Hbar_j = n_O(h_j) - c x f(h_j) with h_j = [f; n_O] = composite_{j+1} S_j (ws.Hbm.col(j)).
  // The CoM moves with every joint: d c / d q_k = (linear momentum of subtree k+1 under S_k) /
  // mass = f(ws.Hbm.col(k)) / mass, which gives d Hbar_j / d q_k a term -dc_k x f(h_j) for every
  // pair (k, j). d h_j / d q_k itself is
  //   crf(S_k) h_j                                           k = j or k an ancestor of j (all of
  //                                                          subtree j+1 and S_j move with S_k);
  //   crf(S_k) (I_{k+1} S_j) - I_{k+1} crm(S_k) S_j          j an ancestor of k (only the subtree
  //                                                          k+1, inertia I_{k+1}, moves);
  //   0                                                      otherwise (disjoint branches);
  // from d I / d q_k = crf(S_k) I - I crm(S_k) for a moving body (Featherstone 2008, eq. 2.65).
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d dc = ws.mass > 0.0 ? Eigen::Vector3d(ws.Hbm.col(k).head<3>() / ws.mass)
                                             : Eigen::Vector3d::Zero();
    dHbar[k].resize(3, n);
    for (int j = 0; j < n; ++j) dHbar[k].col(j) = -dc.cross(Eigen::Vector3d(ws.Hbm.col(j).head<3>()));
  }
  const auto add = [&](int k, int j, const Vector6d& dh) {
    dHbar[k].col(j) += dh.tail<3>() - c.cross(Eigen::Vector3d(dh.head<3>()));
  };
  for (int j = 0; j < n; ++j) {
    const Vector6d h_j = ws.Hbm.col(j);
    for (int body = j + 1; body > 0; body = model.body(body).parent) {
      const int k = body - 1;
      add(k, j, crossForce(Vector6d(ws.S.col(k)), h_j));
    }
  }
  for (int k = 0; k < n; ++k) {
    const Vector6d S_k = ws.S.col(k);
    const RigidInertia& I_k = ws.composite[k + 1];
    for (int body = model.body(k + 1).parent; body > 0; body = model.body(body).parent) {
      const int j = body - 1;
      const Vector6d S_j = ws.S.col(j);
      add(k, j, crossForce(S_k, I_k * S_j) - I_k * crossMotion(S_k, S_j));
    }
  }
}

Eigen::MatrixXd rnsBrackets(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                            const std::vector<int>& joints, const Eigen::MatrixXd& basis) {
  return bracketsOf(subsetRns(model, ws, q, joints, "rnsBrackets"), basis);
}

BracketAnalysis analyzeBrackets(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                const std::vector<int>& joints) {
  const SubsetRns s = subsetRns(model, ws, q, joints, "analyzeBrackets");
  BracketAnalysis out;
  out.n = s.m;
  out.rns_dimension = s.m - s.rank;
  out.basis = s.m > 0 ? Eigen::MatrixXd(s.V.rightCols(out.rns_dimension)) : Eigen::MatrixXd(0, 0);
  const Eigen::MatrixXd brackets = bracketsOf(s, out.basis);
  const auto C = s.V.leftCols(s.rank);
  const Eigen::MatrixXd A = C.transpose() * brackets;  // r_H x r(r-1)/2
  out.across = C * A;
  if (s.rank == 0) {
    out.span_rank = s.m;
    out.sigma_b = INFINITY;
    return out;
  }
  int rank_A = 0;
  double smallest = 0.0;
  if (A.cols() > 0) {
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
    const double threshold = kBracketRankTolerance * 2.0 * s.dH_norm / s.sigma_min;
    while (rank_A < sv.size() && sv(rank_A) > threshold) ++rank_A;
    smallest = sv(sv.size() - 1);
  }
  out.span_rank = out.rns_dimension + rank_A;
  out.sigma_b = rank_A == s.rank ? smallest : 0.0;
  return out;
}

}  // namespace rnsplan
