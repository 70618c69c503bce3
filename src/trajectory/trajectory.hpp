// The planned trajectory as written to disk: uniform samples of every moving joint with the
// base pose the plan predicts, and the task boundaries.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace rnsplan {

struct TrajectorySample {
  double t = 0.0;                 // s
  Eigen::VectorXd q, dq;          // every moving joint, model order (rad, rad/s; m, m/s)
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();  // base attitude, inertial frame
  Eigen::Vector3d p_IB = Eigen::Vector3d::Zero();            // base origin, inertial frame, m
  // Base twist in the base frame (velocity of the base origin, angular velocity), read from a
  // record's optional base.vx .. base.wz columns (zero when absent; plans do not write them).
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();  // rad/s
};

struct TaskSpan {
  std::string name;
  double start = 0.0, end = 0.0;  // s
};

struct Trajectory {
  std::vector<std::string> joint_names;  // model order
  double dt = 0.01;
  std::vector<TrajectorySample> samples;  // t = 0, dt, 2 dt, ...; the last at rest
  std::vector<TaskSpan> tasks;
};

// Cubic Hermite interpolant of (q, dq) between samples a and b at time t in [a.t, b.t], with its
// first and second time derivatives (simulate's reference motion; control's CSV motion).
inline void hermite(const TrajectorySample& a, const TrajectorySample& b, double t, Eigen::VectorXd& q,
                    Eigen::VectorXd& dq, Eigen::VectorXd& ddq) {
  const double h = b.t - a.t, u = (t - a.t) / h, u2 = u * u, u3 = u2 * u;
  q = (2 * u3 - 3 * u2 + 1) * a.q + (u3 - 2 * u2 + u) * h * a.dq + (-2 * u3 + 3 * u2) * b.q + (u3 - u2) * h * b.dq;
  dq = (6 * u2 - 6 * u) / h * (a.q - b.q) + (3 * u2 - 4 * u + 1) * a.dq + (3 * u2 - 2 * u) * b.dq;
  ddq = (12 * u - 6) / (h * h) * (a.q - b.q) + (6 * u - 4) / h * a.dq + (6 * u - 2) / h * b.dq;
}

// Per-wheel schedule derived from the samples: speed (rad/s), momentum I_axial * speed
// (N m s), torque I_axial * d(speed)/dt (N m, central differences).
struct WheelSchedule {
  std::vector<std::string> wheels;
  std::vector<double> t;
  std::vector<Eigen::VectorXd> speed, momentum, torque;
};

}  // namespace rnsplan
