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

namespace {

// Standard deviation of the noise per channel: per joint for q and dq, per component for the
// twist and the position, per axis for the attitude's small rotation.
struct ChannelSd {
  Eigen::VectorXd q, dq;
  double v = 0.0, w = 0.0, p = 0.0, r = 0.0;
};

void addWhiteNoise(Trajectory& record, const ChannelSd& sd, std::uint32_t seed) {
  std::vector<TrajectorySample>& S = record.samples;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  // Components drawn one by one, in order (the order of a constructor's arguments is unspecified).
  const auto noise3 = [&](double s) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v(i) = normal(rng);
    return Eigen::Vector3d(v * s);
  };
  for (std::size_t k = 1; k < S.size(); ++k) {
    TrajectorySample& s = S[k];
    for (Eigen::Index j = 0; j < s.q.size(); ++j) {
      s.q(j) += sd.q(j) * normal(rng);
      s.dq(j) += sd.dq(j) * normal(rng);
    }
    s.v_B += noise3(sd.v);
    s.w_B += noise3(sd.w);
    s.p_IB += noise3(sd.p);
    s.q_IB = (s.q_IB * fromRotationVector(noise3(sd.r))).normalized();
  }
}

}  // namespace

void addMeasurementNoise(Trajectory& record, double relative, std::uint32_t seed) {
  const std::vector<TrajectorySample>& S = record.samples;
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
  // A vector's mean square spread evenly over its three components.
  ChannelSd sd{relative * q_ms.cwiseSqrt(), relative * dq_ms.cwiseSqrt(), relative * std::sqrt(v_ms / 3.0),
               relative * std::sqrt(w_ms / 3.0), relative * std::sqrt(p_ms / 3.0), relative * std::sqrt(r_ms / 3.0)};
  addWhiteNoise(record, sd, seed);
}

void addSensorNoise(Trajectory& record, const SensorNoise& noise, std::uint32_t seed) {
  if (record.samples.size() < 2) return;
  const Eigen::Index n = record.samples.front().q.size();
  const ChannelSd sd{Eigen::VectorXd::Constant(n, noise.q_rad), Eigen::VectorXd::Constant(n, noise.dq_rad_s),
                     noise.velocity_m_s, noise.rate_rad_s, noise.position_m, noise.attitude_rad};
  addWhiteNoise(record, sd, seed);
}

}  // namespace rnsplan
