// Motion records for identification (see motion_record.hpp).
#include "identify/motion_record.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace rnsplan {
namespace {

Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

Eigen::Quaterniond fromRotationVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  return angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle)) : Eigen::Quaterniond::Identity();
}

}  // namespace

std::vector<MotionSample> motionSamples(const TrajectoryFile& file) {
  const std::vector<TrajectorySample>& S = file.trajectory.samples;
  std::vector<MotionSample> out;
  if (file.has_base_twist) {
    for (const TrajectorySample& s : S) {
      MotionSample m{s.q, s.dq, Vector6d::Zero(), s.t};
      m.nu0 << s.v_B, s.w_B;
      out.push_back(std::move(m));
    }
    return out;
  }
  if (!file.has_base_pose) throw std::invalid_argument("motionSamples: the record has neither base twist nor base pose");
  for (std::size_t k = 1; k + 1 < S.size(); ++k) {
    const TrajectorySample &a = S[k - 1], &s = S[k], &b = S[k + 1];
    const double span = b.t - a.t;
    MotionSample m{s.q, s.dq, Vector6d::Zero(), s.t};
    m.nu0.head<3>() = s.q_IB.conjugate() * (b.p_IB - a.p_IB) / span;
    m.nu0.tail<3>() = (rotationVector(s.q_IB.conjugate() * b.q_IB) - rotationVector(s.q_IB.conjugate() * a.q_IB)) / span;
    out.push_back(std::move(m));
  }
  return out;
}

void addMeasurementNoise(Trajectory& record, double relative, std::uint32_t seed) {
  std::vector<TrajectorySample>& S = record.samples;
  if (S.size() < 2 || relative <= 0.0) return;
  const Eigen::Index n = S.front().q.size();
  const double count = static_cast<double>(S.size());
  Eigen::VectorXd q_ms = Eigen::VectorXd::Zero(n), dq_ms = Eigen::VectorXd::Zero(n);
  double v_ms = 0.0, w_ms = 0.0, p_ms = 0.0, r_ms = 0.0;
  for (const TrajectorySample& s : S) {
    q_ms += s.q.cwiseAbs2() / count;
    dq_ms += s.dq.cwiseAbs2() / count;
    v_ms += s.v_B.squaredNorm() / count;
    w_ms += s.w_B.squaredNorm() / count;
    p_ms += (s.p_IB - S.front().p_IB).squaredNorm() / count;
    r_ms += std::pow(S.front().q_IB.angularDistance(s.q_IB), 2) / count;
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  // Components drawn one by one, in order (the order of a constructor's arguments is unspecified).
  const auto noise3 = [&](double ms) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v(i) = normal(rng);
    return Eigen::Vector3d(v * (relative * std::sqrt(ms / 3.0)));
  };
  for (std::size_t k = 1; k < S.size(); ++k) {
    TrajectorySample& s = S[k];
    for (Eigen::Index j = 0; j < n; ++j) {
      s.q(j) += relative * std::sqrt(q_ms(j)) * normal(rng);
      s.dq(j) += relative * std::sqrt(dq_ms(j)) * normal(rng);
    }
    s.v_B += noise3(v_ms);
    s.w_B += noise3(w_ms);
    s.p_IB += noise3(p_ms);
    s.q_IB = (s.q_IB * fromRotationVector(noise3(r_ms))).normalized();
  }
}

}  // namespace rnsplan
