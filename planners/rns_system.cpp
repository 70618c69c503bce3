// RNS steering laws and their integration (see rns_system.hpp).
#include "planners/rns_system.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/free_floating.hpp"
#include "dynamics/rns.hpp"

namespace rnsplan {
namespace {

// Weighted least-norm metric (inverseSqrtMetric, after Chan & Dubey 1995): a joint's weight
// rises over the outer kLimitZone..1 of its half range from the middle (kLimitZoneWidth =
// 1 - kLimitZone, written out so the quotient is the same double), quadratically, to
// 1 + kLimitPenalty at the limit, so the laws slow a joint ~10x there and the others take over.
constexpr double kLimitZone = 0.8;
constexpr double kLimitZoneWidth = 0.2;
constexpr double kLimitPenalty = 100.0;
// Smallest reach L_j used in the metric, m: a joint with (almost) nothing beyond it would
// otherwise get an unbounded inverse weight.
constexpr double kMinSpeedWeight = 1e-3;
// Damping of the task laws' least squares, relative to the mean eigenvalue of A A^T (Nakamura &
// Hanafusa 1986): the gain sigma / (sigma^2 + mu) of a direction with singular value sigma is at
// most 1 / (2 sqrt(mu)), 50 times that of a mean direction, and a well-conditioned solution
// changes by ~1e-4 relative.
constexpr double kTaskDamping = 1e-4;

}  // namespace

std::vector<double> jointReach(const RobotModel& model) {
  // reach[b]: largest distance from body b's origin to anything in its subtree, bounded by
  // the triangle inequality along the tree, so it holds for every configuration.
  std::vector<double> reach(model.numBodies(), 0.0);
  for (int b = model.numBodies() - 1; b >= 0; --b) {
    const Body& body = model.body(b);
    double r = body.inertia.com.norm();
    for (const CollisionShape& s : body.shapes) {
      double radius = s.radius;
      if (s.kind == CollisionShape::Kind::Box) radius = 0.5 * s.box_size.norm();
      if (s.kind == CollisionShape::Kind::Cylinder) radius = std::hypot(s.radius, 0.5 * s.length);
      if (s.kind == CollisionShape::Kind::Mesh) radius = INFINITY;  // refined by the collision layer's bounds
      r = std::max(r, s.X_BG.translation().norm() + radius);
    }
    for (const Frame& f : model.frames())
      if (f.body == b) r = std::max(r, f.X_BF.translation().norm());
    for (int c : body.children) r = std::max(r, model.body(c).X_PJ.translation().norm() + reach[c]);
    reach[b] = r;
  }
  std::vector<double> out(model.numJoints());
  for (int j = 0; j < model.numJoints(); ++j) out[j] = reach[j + 1];
  return out;
}

RnsSystem::RnsSystem(const RobotModel& model, JointSplit split, Eigen::VectorXd q_fixed, Eigen::VectorXd lower,
                     Eigen::VectorXd upper)
    : model_(model),
      split_(std::move(split)),
      q_fixed_(std::move(q_fixed)),
      lower_(std::move(lower)),
      upper_(std::move(upper)) {
  state_joints_ = split_.driven;
  state_joints_.insert(state_joints_.end(), split_.compensating.begin(), split_.compensating.end());
  const std::vector<double> reach = jointReach(model);
  // Subtree mass fraction: moving joint j shifts the system CoM, hence the base, by at most
  // (m_subtree / M) times the subtree's own displacement (the CoM stays fixed).
  std::vector<double> subtree(model.numBodies(), 0.0);
  for (int b = model.numBodies() - 1; b >= 0; --b) {
    subtree[b] += model.body(b).inertia.mass;
    if (b > 0) subtree[model.body(b).parent] += subtree[b];
  }
  speed_weight_.setZero(stateSize());
  wheel_speed_limit_.setZero(static_cast<Eigen::Index>(split_.compensating.size()));
  for (int k = 0; k < stateSize(); ++k) {
    const int j = state_joints_[k];
    const bool wheel = std::find(split_.wheels.begin(), split_.wheels.end(), j) != split_.wheels.end();
    if (k >= numDriven()) {
      is_wheel_.push_back(wheel);
      if (wheel) wheel_speed_limit_(k - numDriven()) = std::max(model.jointBody(j).velocity_limit, 1e-9);
    }
    if (wheel) continue;
    const bool prismatic = model.jointBody(j).joint_type == JointType::Prismatic;
    const double own = prismatic ? 1.0 : reach[j];
    // Revolute: a point at distance r from the axis moves with |dq| r; prismatic: |dq|.
    speed_weight_(k) = std::max(own, kMinSpeedWeight) * (1.0 + subtree[j + 1] / model.totalMass());
  }
}

Eigen::VectorXd RnsSystem::fullConfiguration(const Eigen::VectorXd& state) const {
  Eigen::VectorXd q = q_fixed_;
  for (int k = 0; k < stateSize(); ++k) q(state_joints_[k]) = state(k);
  return q;
}

Eigen::VectorXd RnsSystem::statePart(const Eigen::VectorXd& q_full) const {
  Eigen::VectorXd x(stateSize());
  for (int k = 0; k < stateSize(); ++k) x(k) = q_full(state_joints_[k]);
  return x;
}

Eigen::VectorXd RnsSystem::fullRates(const Eigen::VectorXd& dstate) const {
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(model_.numJoints());
  for (int k = 0; k < stateSize(); ++k) dq(state_joints_[k]) = dstate(k);
  return dq;
}

double RnsSystem::pointSpeedBound(const Eigen::VectorXd& dstate) const {
  return dstate.cwiseAbs().dot(speed_weight_);
}

void RnsSystem::couplingMaps(RnsScratch& s, const Eigen::VectorXd& q_full) const {
  angularCoupling(model_, s.ws, q_full);
  const int na = numDriven(), nc = stateSize() - na;
  s.Hbar_a.resize(3, na);
  for (int k = 0; k < na; ++k) s.Hbar_a.col(k) = s.ws.Hbar.col(split_.driven[k]);
  if (nc > 0) {
    s.Hbar_c.resize(3, nc);
    for (int k = 0; k < nc; ++k) s.Hbar_c.col(k) = s.ws.Hbar.col(split_.compensating[k]);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(s.Hbar_c, Eigen::ComputeFullU | Eigen::ComputeFullV);
    s.c_singular_values = svd.singularValues();
    int rc = 0;
    while (rc < s.c_singular_values.size() && s.c_singular_values(rc) > kCouplingRankTolerance * s.c_singular_values(0)) ++rc;
    const auto U = svd.matrixU().leftCols(rc);
    const auto V = svd.matrixV().leftCols(rc);
    // K = -Hbar_c^+ Hbar_a; M = Hbar_a + Hbar_c K = (I - U U^T) Hbar_a.
    s.K = -(V * svd.singularValues().head(rc).cwiseInverse().asDiagonal() * U.transpose()) * s.Hbar_a;
    s.M = s.Hbar_a - U * (U.transpose() * s.Hbar_a);
    s.N_c = svd.matrixV().rightCols(nc - rc);
  } else {
    s.K.resize(0, na);
    s.M = s.Hbar_a;
    s.N_c.resize(0, 0);
    s.c_singular_values.resize(0);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(s.M, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  // M is zero when the compensators span R^3: the scale of the test is Hbar_a's.
  const double scale = s.Hbar_a.norm();
  s.rank = 0;
  while (s.rank < sv.size() && sv(s.rank) > kCouplingRankTolerance * scale) ++s.rank;
  const auto V = svd.matrixV().leftCols(s.rank);
  s.P.setIdentity(na, na);
  s.P.noalias() -= V * V.transpose();
}

int RnsSystem::rnsDimension(RnsScratch& s, const Eigen::VectorXd& q_full) const {
  couplingMaps(s, q_full);
  return numDriven() - s.rank;
}

Eigen::VectorXd RnsSystem::stateRates(const RnsScratch& s, const Eigen::VectorXd& dq_a) const {
  const int na = numDriven(), nc = stateSize() - na;
  Eigen::VectorXd out(stateSize());
  out.head(na) = dq_a;
  if (nc == 0) return out;
  Eigen::VectorXd dq_c = s.K * dq_a;
  // Redundant wheels (one null direction n of Hbar_c): the zeta minimizing the peak speed
  // fraction max_i |dq_c,i + n_i zeta| / v_i. The maximum of these lines is convex and
  // piecewise linear in zeta, so its minimum lies where two of them cross.
  const bool all_wheels = std::all_of(is_wheel_.begin(), is_wheel_.end(), [](bool w) { return w; });
  if (all_wheels && s.N_c.cols() == 1) {
    const Eigen::VectorXd a = dq_c.cwiseQuotient(wheel_speed_limit_);
    const Eigen::VectorXd b = s.N_c.col(0).cwiseQuotient(wheel_speed_limit_);
    const auto peak = [&](double z) { return (a + z * b).cwiseAbs().maxCoeff(); };
    double best_z = 0.0, best = peak(0.0);
    for (int i = 0; i < nc; ++i)
      for (int k = i + 1; k < nc; ++k)
        for (double sign : {1.0, -1.0}) {
          const double den = b(i) - sign * b(k);
          if (std::abs(den) < 1e-15) continue;
          const double z = (sign * a(k) - a(i)) / den;
          const double p = peak(z);
          if (p < best) best = p, best_z = z;
        }
    dq_c += best_z * s.N_c.col(0);
  }
  out.tail(nc) = dq_c;
  return out;
}

const Eigen::VectorXd& RnsSystem::fullFromDriven(RnsScratch& s, const Eigen::VectorXd& x_a) const {
  s.q_full = q_fixed_;
  for (int k = 0; k < numDriven(); ++k) s.q_full(split_.driven[k]) = x_a(k);
  return s.q_full;
}

Eigen::Vector3d RnsSystem::straightSegmentTurn(RnsScratch& s, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                               int* steps, double step) const {
  const Eigen::VectorXd qa = fullFromDriven(s, a), qb = fullFromDriven(s, b);
  const int n_steps = std::max(4, static_cast<int>(std::ceil((b - a).lpNorm<Eigen::Infinity>() / step)));
  if (steps) *steps = n_steps;
  const JointPath path = [&](double u, Eigen::VectorXd& q, Eigen::VectorXd& dq) {
    dq = qb - qa;
    q = qa + u * dq;
  };
  const Eigen::AngleAxisd turn(integrateBaseAttitude(model_, s.ws, path, 0.0, 1.0, n_steps, Eigen::Quaterniond::Identity()));
  return turn.angle() * turn.axis();
}

void RnsSystem::drivenField(RnsScratch& s, const Eigen::VectorXd& x_a, const Eigen::VectorXd& v, Eigen::VectorXd& dq_a,
                            Eigen::MatrixXd* Pi) const {
  const int na = numDriven(), nw = stateSize() - na;
  if (split_.wheel_share == INFINITY && nw > 0) {  // the wheels absorb every reaction
    dq_a = v;
    if (Pi) Pi->setIdentity(na, na);
    return;
  }
  angularCoupling(model_, s.ws, fullFromDriven(s, x_a));
  s.A.resize(3, na);
  for (int k = 0; k < na; ++k) s.A.col(k) = s.ws.Hbar.col(split_.driven[k]);
  s.S.noalias() = s.A * s.A.transpose();
  if (split_.wheel_share > 0.0 && nw > 0) {
    s.B.resize(3, nw);
    for (int k = 0; k < nw; ++k) s.B.col(k) = s.ws.Hbar.col(split_.compensating[k]);
    const Eigen::Matrix3d BBt = s.B * s.B.transpose();
    s.S += (split_.wheel_share * s.S.trace() / std::max(BBt.trace(), 1e-300)) * BBt;
  }
  // S^+ from its eigen-decomposition: eigenvalues below kRelative * lambda_max are structural
  // zeros (a planar arm: rank 1) or beyond what the decomposition resolves (~1e-16 lambda_max).
  constexpr double kRelative = 1e-12;
  s.S_eigen.compute(s.S);
  const Eigen::Vector3d lambda = s.S_eigen.eigenvalues();
  Eigen::Vector3d inv = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    if (lambda(i) > kRelative * lambda(2)) inv(i) = 1.0 / lambda(i);
  const Eigen::Matrix3d S_pinv = s.S_eigen.eigenvectors() * inv.asDiagonal() * s.S_eigen.eigenvectors().transpose();
  s.Av.noalias() = S_pinv * (s.A * v);
  dq_a = v;
  dq_a.noalias() -= s.A.transpose() * s.Av;
  if (Pi) {
    s.SA.noalias() = S_pinv * s.A;
    Pi->setIdentity(na, na);
    Pi->noalias() -= s.A.transpose() * s.SA;
  }
}

Eigen::VectorXd RnsSystem::normalize(const Eigen::VectorXd& dstate, double gain) const {
  const double speed = pointSpeedBound(dstate);
  if (speed <= 0.0) return dstate;
  // Exponential convergence at `gain`, capped at unit point speed.
  return dstate * std::min(gain, 1.0 / speed);
}

Eigen::VectorXd RnsSystem::inverseSqrtMetric(const Eigen::VectorXd& state) const {
  Eigen::VectorXd w(numDriven());
  for (int k = 0; k < numDriven(); ++k) {
    const double mid = 0.5 * (lower_(k) + upper_(k)), half = 0.5 * (upper_(k) - lower_(k));
    const double x = half > 0.0 ? std::abs(state(k) - mid) / half : 0.0;
    const double p = x > kLimitZone ? std::pow(std::min(x - kLimitZone, kLimitZoneWidth) / kLimitZoneWidth, 2) : 0.0;
    w(k) = 1.0 / (std::max(speed_weight_(k), kMinSpeedWeight) * std::sqrt(1.0 + kLimitPenalty * p));
  }
  return w;
}

const Eigen::MatrixXd& RnsSystem::weightedProjector(RnsScratch& s, const Eigen::VectorXd& w) const {
  s.Mw = s.M * w.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(s.Mw, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double scale = (s.Hbar_a * w.asDiagonal()).norm();
  int rank = 0;
  while (rank < sv.size() && sv(rank) > kCouplingRankTolerance * scale) ++rank;
  const auto V = svd.matrixV().leftCols(rank);
  s.P_w.setIdentity(numDriven(), numDriven());
  s.P_w.noalias() -= V * V.transpose();
  return s.P_w;
}

Eigen::VectorXd RnsSystem::towardTarget(RnsScratch& s, const Eigen::VectorXd& state, const Eigen::VectorXd& target_a,
                                        double gain) const {
  // The W-closest reactionless rate to the direction of the target:
  // dq_a = W^-1/2 P_w W^1/2 (target - q_a).
  couplingMaps(s, fullConfiguration(state));
  const Eigen::VectorXd w = inverseSqrtMetric(state);
  const Eigen::MatrixXd& P = weightedProjector(s, w);
  const Eigen::VectorXd y = P * (target_a - state.head(numDriven())).cwiseQuotient(w);
  return normalize(stateRates(s, y.cwiseProduct(w)), gain);
}

Eigen::VectorXd RnsSystem::towardTask(RnsScratch& s, const Eigen::VectorXd& state, const TaskErrorModel& task,
                                      double gain) const {
  const Eigen::VectorXd q_full = fullConfiguration(state);
  Eigen::VectorXd e;
  Eigen::MatrixXd J;
  task.evaluate(s.ws, q_full, e, J);
  couplingMaps(s, q_full);
  const int na = numDriven();
  // The compensators move with the driven joints: J_eff = J_a + J_c K.
  Eigen::MatrixXd J_eff = J.leftCols(na);
  if (stateSize() > na) J_eff += J.rightCols(stateSize() - na) * s.K;
  if (split_.wheel_share > 0.0 && std::isfinite(split_.wheel_share)) {
    // Assist: the task rate through the weighted arm + wheel field, dq_a = Pi z with
    // J_eff Pi z = e (damped, minimum |z|), so the arm still nulls what it can.
    Eigen::MatrixXd Pi;
    Eigen::VectorXd unused;
    drivenField(s, state.head(na), Eigen::VectorXd::Zero(na), unused, &Pi);
    const Eigen::MatrixXd A = J_eff * Pi;
    Eigen::MatrixXd G = A * A.transpose();
    G.diagonal().array() += kTaskDamping * std::max(G.trace() / std::max<Eigen::Index>(1, G.rows()), 1e-12);
    return normalize(stateRates(s, Pi * (A.transpose() * G.ldlt().solve(e))), gain);
  }
  const Eigen::VectorXd w = inverseSqrtMetric(state);
  const Eigen::MatrixXd& P = weightedProjector(s, w);
  // In y = W^1/2 dq_a: y = P_w (J W^-1/2 P_w)^+ e, damped least squares (Nakamura & Hanafusa
  // 1986) so singular task directions stay bounded; with A = J W^-1/2 P_w, P_w A^T = A^T.
  const Eigen::MatrixXd A = (J_eff * w.asDiagonal()) * P;
  Eigen::MatrixXd G = A * A.transpose();
  const double scale = std::max(G.trace() / std::max<Eigen::Index>(1, G.rows()), 1e-12);
  G.diagonal().array() += kTaskDamping * scale;
  const Eigen::VectorXd y = A.transpose() * G.ldlt().solve(e);
  return normalize(stateRates(s, y.cwiseProduct(w)), gain);
}

Eigen::VectorXd RnsSystem::rk4Step(const VelocityField& field, const Eigen::VectorXd& q, double h) {
  const Eigen::VectorXd k1 = field(q);
  const Eigen::VectorXd k2 = field(q + 0.5 * h * k1);
  const Eigen::VectorXd k3 = field(q + 0.5 * h * k2);
  const Eigen::VectorXd k4 = field(q + h * k3);
  return q + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace rnsplan
