// Hbar from composite inertias in O(n) (no joint-space block of H is needed), projector from a
// QR of Hbar^T and its 3 x 3 factor, basis from the full SVD of Hbar.
#include "dynamics/rns.hpp"

#include <Eigen/Jacobi>
#include <algorithm>
#include "dynamics/crba.hpp"
#include "dynamics/kinematics.hpp"

namespace rnsplan {
namespace {

// sigma_min^2 / sigma_max^2 above which rank 3 is certain from the eigenvalues of R^T R (their
// rounding is ~1e-16 of sigma_max^2); sigma_min then carries an error below ~eps sigma_max /
// (2 sqrt(1e-8)) ~ 1e-12 sigma_max.
constexpr double kFullRankGramRatio = 1e-8;

}  // namespace

const Matrix3Xd& angularCoupling(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q) {
  checkWorkspace(model, ws, "angularCoupling");
  checkJointVector(model, "angularCoupling", "q", q.size());
  forwardKinematics(model, ws, q);
  compositeInertias(model, ws);
  baseInertiaRows(model, ws);
  // Angular momentum about the CoM G from the momentum [f; n_O] about O: n_G = n_O - c x f.
  const Eigen::Vector3d& c = ws.com;
  for (int j = 0; j < model.numJoints(); ++j)
    ws.Hbar.col(j) = ws.Hbm.col(j).tail<3>() - c.cross(Eigen::Vector3d(ws.Hbm.col(j).head<3>()));
  ws.Hw = ws.composite[0].inertiaAboutCom();
  return ws.Hbar;
}

const Eigen::MatrixXd& rnsProjector(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q) {
  checkWorkspace(model, ws, "rnsProjector");
  checkJointVector(model, "rnsProjector", "q", q.size());
  angularCoupling(model, ws, q);
  ws.coupling_singular_values.setZero();
  ws.coupling_rank = 0;
  const int n = model.numJoints();
  if (n == 0) return ws.P;  // no joint, no null space: P is 0 x 0
  // Hbar^T = Q R (Golub & Van Loan 5.2), R upper trapezoidal with m = min(n, 3) rows, padded to
  // 3 x 3. Hbar and R have the same singular values, and Q maps R's row space onto Hbar's. With
  // fewer than three joints Hbar^T itself is that factor (Q = I), and Eigen's QR of a wide
  // matrix would allocate.
  const int m = std::min(n, 3);
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  if (n < 3) {
    R.topRows(n) = ws.Hbar.transpose();
  } else {
    ws.coupling_qr.compute(ws.Hbar.transpose());
    R = ws.coupling_qr.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  }
  // The eigenvalues of R^T R are sigma^2 to an absolute ~eps sigma_max^2 (Eigen's iterative
  // symmetric solver): when the smallest is clearly above that, Hbar has full rank 3 and Q's
  // three columns span its row space. Otherwise the SVD of R decides the rank and gives the
  // singular vectors.
  ws.coupling_gram_eigen.compute(R.transpose() * R, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = ws.coupling_gram_eigen.eigenvalues().reverse().cwiseMax(0.0);
  ws.row_space.setZero(n, 3);
  if (m == 3 && lambda(2) > kFullRankGramRatio * lambda(0)) {
    ws.coupling_singular_values = lambda.cwiseSqrt();
    ws.coupling_rank = 3;
    ws.row_space.topRows<3>().setIdentity();
  } else {
    ws.coupling_r_svd.compute(R, Eigen::ComputeFullU);
    ws.coupling_singular_values = ws.coupling_r_svd.singularValues();
    const double threshold = kCouplingRankTolerance * ws.coupling_singular_values(0);
    while (ws.coupling_rank < m && ws.coupling_singular_values(ws.coupling_rank) > threshold) ++ws.coupling_rank;
    // Left singular vectors of R with a nonzero singular value lie in its first m coordinates.
    ws.row_space.topRows(m) = ws.coupling_r_svd.matrixU().topRows(m);
  }
  if (n >= 3) ws.row_space.applyOnTheLeft(ws.coupling_qr.householderQ());
  const auto V = ws.row_space.leftCols(ws.coupling_rank);
  ws.P.setIdentity();
  ws.P.noalias() -= V.lazyProduct(V.transpose());  // coefficient-wise: n x n from rank <= 3
  return ws.P;
}

Eigen::MatrixXd rnsBasis(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q) {
  checkWorkspace(model, ws, "rnsBasis");
  checkJointVector(model, "rnsBasis", "q", q.size());
  rnsProjector(model, ws, q);
  if (model.numJoints() == 0) return Eigen::MatrixXd(0, 0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> full(Eigen::MatrixXd(ws.Hbar), Eigen::ComputeFullV);
  return full.matrixV().rightCols(model.numJoints() - ws.coupling_rank);
}

Eigen::Vector3d baseAngularVelocity(const Workspace& ws, const Eigen::VectorXd& dq) {
  checkArgumentSize("baseAngularVelocity", "dq", dq.size(), ws.n, "one entry per moving joint of the workspace's robot");
  return -ws.Hw.ldlt().solve(ws.Hbar * dq);
}

}  // namespace rnsplan
