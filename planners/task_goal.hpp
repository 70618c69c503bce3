// A task's goal as the planners see it: the error of a configuration with respect to the goal
// (link position/orientation in the inertial frame, or named joint values), the test against
// the mission's tolerances, and the error's Jacobian for the local RNS task controller
// (resolved motion rate control with the Generalized Jacobian, Umetani & Yoshida 1989).
// The base is placed the free-floating way: attitude R_IB held, position from the fixed CoM.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "mission/mission.hpp"
#include "planners/rns_system.hpp"

namespace rnsplan {

struct GoalErrors {
  double position_m = 0.0;       // link goals
  double orientation_rad = 0.0;  // link goals with rpy
  double joint_rad = 0.0;        // joint goals: largest |error| over the named joints
  // max over the goal's components of error / tolerance: <= 1 inside the tolerance.
  double normalized = 0.0;
};

class TaskGoal : public TaskErrorModel {
 public:
  // R_IB: the held base attitude; r_IG: the fixed system CoM, both in the inertial frame.
  TaskGoal(const RnsSystem& system, const Mission::Task& task, const Eigen::Matrix3d& R_IB,
           const Eigen::Vector3d& r_IG);

  int dimension() const override { return dimension_; }
  void evaluate(Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& e,
                Eigen::MatrixXd& J) const override;

  // Number of independent goal directions the driven joints can move at q: the rank of J_a
  // (e.g. 2 for a position goal of a planar arm, whose link never leaves its plane).
  int effectiveDimension(Workspace& ws, const Eigen::VectorXd& q_full) const;

  GoalErrors errors(Workspace& ws, const Eigen::VectorXd& q_full) const;
  // The goal error at q as a vector in tolerance units (position / position_m, rotation vector /
  // orientation_rad, joint errors / joint_rad): the goal is satisfied when its norm per
  // component group is <= 1. The base placed as for errors(); for inverse kinematics.
  void normalizedResidual(Workspace& ws, const Eigen::VectorXd& q_full, Eigen::VectorXd& e) const;
  bool satisfied(const GoalErrors& err) const { return err.normalized <= 1.0; }
  // Inverse kinematics from the driven joints x_a (in place): damped least squares on the
  // normalized residual with a forward-difference Jacobian of the static map q -> goal error
  // (base attitude held, base placed by the fixed CoM), minimum-norm steps of at most 0.3 rad
  // kept inside the system's joint bounds, so a solution near x_a stays near it. True when every
  // residual component is within `accept` tolerances, within `iterations` steps; work grows by
  // the residual evaluations (1 + n_a / 4 per step, in RK4-step units of the searches).
  bool solveNear(RnsScratch& s, Eigen::VectorXd& x_a, std::uint64_t& work, int iterations = kIkIterations,
                 double accept = kIkAccept) const;
  // Defaults of solveNear: damped least-squares steps, and the error (in tolerances) at which a
  // solution is accepted.
  static constexpr int kIkIterations = 60;
  static constexpr double kIkAccept = 0.5;
  // A short description for messages, e.g. `link "arm_ee" position+orientation`.
  std::string describe() const;

 private:
  Eigen::Isometry3d linkPose(Workspace& ws, const Eigen::VectorXd& q) const;

  const RnsSystem& system_;
  Mission::Tolerance tol_;
  Eigen::Matrix3d R_IB_;
  Eigen::Vector3d r_IG_;
  int dimension_ = 0;
  // Link goal
  std::optional<int> frame_;
  std::string link_;
  Eigen::Vector3d p_goal_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix3d> R_goal_;
  // Joint goal: positions in the state vector (driven part) and targets
  std::vector<int> goal_index_;
  std::vector<double> goal_value_;
};

// Rotation vector (axis * angle, angle in [0, pi]) of R.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R);

}  // namespace rnsplan
