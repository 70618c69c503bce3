// Goal errors and their Jacobians (see task_goal.hpp).
#include "planners/task_goal.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/gjm.hpp"
#include "dynamics/kinematics.hpp"

namespace rnsplan {

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

TaskGoal::TaskGoal(const RnsSystem& system, const Mission::Task& task, const Eigen::Matrix3d& R_IB,
                   const Eigen::Vector3d& r_IG)
    : system_(system), tol_(task.tolerance), R_IB_(R_IB), r_IG_(r_IG) {
  const RobotModel& model = system.model();
  if (const auto* link = std::get_if<Mission::LinkGoal>(&task.goal)) {
    frame_ = model.findFrame(link->link);
    if (!frame_) throw std::invalid_argument("TaskGoal: unknown link " + link->link);
    link_ = link->link;
    p_goal_ = link->xyz;
    dimension_ = 3;
    if (link->rpy) {
      R_goal_ = poseToIsometry(Eigen::Vector3d::Zero(), *link->rpy).linear();
      dimension_ = 6;
    }
  } else {
    const auto& joints = std::get<Mission::JointGoal>(task.goal).joints;
    for (const auto& [name, value] : joints) {
      const std::optional<int> j = model.findJoint(name);
      int k = 0;
      while (k < system.numDriven() && (!j || system.driven()[k] != *j)) ++k;
      if (k == system.numDriven())
        throw std::invalid_argument("TaskGoal: joint " + name + " is not driven (a compensator or wheel)");
      goal_index_.push_back(k);
      goal_value_.push_back(value);
    }
    dimension_ = static_cast<int>(goal_index_.size());
  }
}

std::string TaskGoal::describe() const {
  if (frame_) return "link \"" + link_ + "\" " + (R_goal_ ? "pose (6-D)" : "position (3-D)");
  return std::to_string(dimension_) + "-joint goal";
}

Eigen::Isometry3d TaskGoal::linkPose(Workspace& ws, const Eigen::VectorXd& q) const {
  forwardKinematics(system_.model(), ws, q);
  compositeInertias(system_.model(), ws);
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
  X_IB.linear() = R_IB_;
  X_IB.translation() = basePositionForCom(ws, R_IB_, r_IG_);
  return X_IB * framePoseInBase(system_.model(), ws, *frame_);
}

GoalErrors TaskGoal::errors(Workspace& ws, const Eigen::VectorXd& q_full) const {
  GoalErrors err;
  if (frame_) {
    const Eigen::Isometry3d X_IF = linkPose(ws, q_full);
    err.position_m = (p_goal_ - X_IF.translation()).norm();
    err.normalized = err.position_m / tol_.position_m;
    if (R_goal_) {
      err.orientation_rad = Eigen::AngleAxisd(*R_goal_ * X_IF.linear().transpose()).angle();
      err.normalized = std::max(err.normalized, err.orientation_rad / tol_.orientation_rad);
    }
  } else {
    const Eigen::VectorXd q = system_.statePart(q_full);
    for (std::size_t i = 0; i < goal_index_.size(); ++i)
      err.joint_rad = std::max(err.joint_rad, std::abs(goal_value_[i] - q(goal_index_[i])));
    err.normalized = err.joint_rad / tol_.joint_rad;
  }
  return err;
}

void TaskGoal::normalizedResidual(Workspace& ws, const Eigen::VectorXd& q_full, Eigen::VectorXd& e) const {
  e.resize(dimension_);
  if (!frame_) {
    const Eigen::VectorXd q = system_.statePart(q_full);
    for (int i = 0; i < dimension_; ++i) e(i) = (goal_value_[i] - q(goal_index_[i])) / tol_.joint_rad;
    return;
  }
  const Eigen::Isometry3d X_IF = linkPose(ws, q_full);
  e.head<3>() = (p_goal_ - X_IF.translation()) / tol_.position_m;
  if (R_goal_) e.tail<3>() = rotationVector(*R_goal_ * X_IF.linear().transpose()) / tol_.orientation_rad;
}

bool TaskGoal::solveNear(RnsScratch& s, Eigen::VectorXd& x, std::uint64_t& work, int iterations, double accept) const {
  const int na = system_.numDriven();
  const Eigen::ArrayXd lo = system_.lower().head(na), hi = system_.upper().head(na);
  Eigen::VectorXd e, e_k;
  constexpr double h = 1e-7;  // rad: forward differences of a smooth map, error ~1e-7 relative
  for (int it = 0; it < iterations; ++it) {
    normalizedResidual(s.ws, system_.fullFromDriven(s, x), e);
    work += 1 + na / 4;
    if (e.lpNorm<Eigen::Infinity>() <= accept) return true;
    Eigen::MatrixXd J(e.size(), na);
    for (int k = 0; k < na; ++k) {
      Eigen::VectorXd xk = x;
      xk(k) += h;
      normalizedResidual(s.ws, system_.fullFromDriven(s, xk), e_k);
      J.col(k) = (e - e_k) / h;  // d(-e)/dq: the error decreases along J^T ...
    }
    Eigen::MatrixXd G = J * J.transpose();
    G.diagonal().array() += 1e-3 * std::max(1.0, G.trace() / G.rows());
    Eigen::VectorXd d = J.transpose() * G.ldlt().solve(e);
    const double longest = d.lpNorm<Eigen::Infinity>();
    if (longest > 0.3) d *= 0.3 / longest;  // rad: stay where the linearization holds
    x = (x + d).array().max(lo).min(hi).matrix();
  }
  return false;
}

int TaskGoal::effectiveDimension(Workspace& ws, const Eigen::VectorXd& q_full) const {
  Eigen::VectorXd e;
  Eigen::MatrixXd J;
  evaluate(ws, q_full, e, J);
  J = Eigen::MatrixXd(J.leftCols(system_.numDriven()));
  // Orientation rows are in rad per rad, position rows in m per rad: scale-free relative test.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  svd.setThreshold(1e-6);
  return static_cast<int>(svd.rank());
}

void TaskGoal::evaluate(Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& e,
                        Eigen::MatrixXd& J) const {
  const int ns = system_.stateSize();
  e.resize(dimension_);
  J.setZero(dimension_, ns);
  if (!frame_) {
    const Eigen::VectorXd qd = system_.statePart(q);
    for (int i = 0; i < dimension_; ++i) {
      e(i) = goal_value_[i] - qd(goal_index_[i]);
      J(i, goal_index_[i]) = 1.0;
    }
    return;
  }
  const Eigen::Isometry3d X_IF = linkPose(ws, q);
  const Matrix6Xd& Jg = generalizedJacobian(system_.model(), ws, q, *frame_);
  e.head<3>() = p_goal_ - X_IF.translation();
  for (int k = 0; k < ns; ++k) J.col(k).head<3>() = R_IB_ * Jg.col(system_.stateJoints()[k]).head<3>();
  if (R_goal_) {
    // Orientation error as a rotation vector in the inertial frame; its rate is the frame's
    // angular velocity for small errors (resolved-rate control).
    e.tail<3>() = rotationVector(*R_goal_ * X_IF.linear().transpose());
    for (int k = 0; k < ns; ++k) J.col(k).tail<3>() = R_IB_ * Jg.col(system_.stateJoints()[k]).tail<3>();
  }
}

}  // namespace rnsplan
