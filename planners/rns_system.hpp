// The driftless control system the planners search in (PHYSICS.md sec. 2 and 4; Nenchev,
// Yoshida, Umetani 1988; the driven/compensating split of the DLR Justin study). Joints play
// one of three roles:
//   driven a       moved by the steering laws;
//   compensating c reaction wheels and/or a compensating arm: dq_c = K dq_a with
//                  K = -Hbar_c^+ Hbar_a, plus a null-space term of Hbar_c that keeps the peak
//                  wheel speed low when wheels are redundant (a 4-wheel pyramid);
//   idle           everything else, fixed at its start value.
// The base stays still when Hbar_a dq_a + Hbar_c dq_c = 0, i.e. when dq_a lies in ker M with
// M = (I - Hbar_c Hbar_c^+) Hbar_a: with no compensators M = Hbar_a (pure Reaction
// Null-Space motion), with compensators spanning R^3 M = 0 (any arm motion). The planner's
// state is [q_a; q_c]; independent of OMPL (planners/rns_planner.hpp adapts it).
//
// Steering laws resolve redundancy in the metric W = diag(L_j^2 w_j) (L_j the joint's reach,
// so |dq|_W bounds Cartesian point speed; w_j grows near a joint limit, the weighted
// least-norm scheme of Chan & Dubey, IEEE T-RA 11(2), 1995). A control is a steering law, not
// a velocity: "move toward joint target t" (pseudo-velocity steering) or "converge to the task
// goal" (dq_a = P (J P)^+ e, damped). Both are normalized so that one unit of fictitious time
// moves no point of the robot by more than one metre (a Lipschitz bound from the tree's
// reach; wheel rotors, which spin in place inside the base, are left out), which makes
// collision checks at fixed step ends safe and the path's timing irrelevant: the real timing
// comes from trajectory/time_parametrization.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <functional>
#include <vector>

#include "dynamics/workspace.hpp"
#include "model/robot_model.hpp"

namespace rnsplan {

// The local error a task-space (or joint-space) controller drives to zero: e and its Jacobian
// J (m x state size) with respect to the state joints [q_a; q_c] (e' = -J dq).
struct TaskErrorModel {
  virtual ~TaskErrorModel() = default;
  virtual int dimension() const = 0;
  // Fills e and J at the full configuration q. ws is scratch owned by the caller's thread.
  virtual void evaluate(Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& e,
                        Eigen::MatrixXd& J) const = 0;
};

struct JointSplit {
  std::vector<int> driven;
  std::vector<int> compensating;
  std::vector<int> wheels;  // the compensating joints that are reaction wheels
  // Relative cost share of wheel motion in the weighted RNS of drivenField (only when every
  // compensating joint is a wheel): 0 = the arm nulls everything itself (pure RNS), INFINITY =
  // the wheels absorb everything, in between = "assist" (see drivenField).
  double wheel_share = 0.0;
};

// Per-thread scratch of an RnsSystem.
struct RnsScratch {
  explicit RnsScratch(const RobotModel& model) : ws(model) {}
  Workspace ws;
  Eigen::MatrixXd Hbar_a, Hbar_c, K, M, Mw, P, P_w, N_c;
  Eigen::VectorXd c_singular_values;
  int rank = 0;  // rank of M
  // drivenField buffers (sized once; the field does not allocate).
  Eigen::VectorXd q_full;
  Eigen::Vector3d Av;
  Matrix3Xd A, B, SA;
  Eigen::Matrix3d S;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> S_eigen;
};

class RnsSystem {
 public:
  // q_fixed: full configuration whose idle entries stay constant; lower/upper: bounds of the
  // state joints (driven, then compensating).
  RnsSystem(const RobotModel& model, JointSplit split, Eigen::VectorXd q_fixed, Eigen::VectorXd lower,
            Eigen::VectorXd upper);

  const RobotModel& model() const { return model_; }
  const std::vector<int>& driven() const { return split_.driven; }
  const std::vector<int>& compensating() const { return split_.compensating; }
  const std::vector<int>& stateJoints() const { return state_joints_; }
  int numDriven() const { return static_cast<int>(split_.driven.size()); }
  int stateSize() const { return static_cast<int>(state_joints_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  Eigen::VectorXd fullConfiguration(const Eigen::VectorXd& state) const;
  Eigen::VectorXd statePart(const Eigen::VectorXd& q_full) const;
  // State rates -> full joint rates (idle joints 0).
  Eigen::VectorXd fullRates(const Eigen::VectorXd& dstate) const;

  // Upper bound on the speed (m per unit time) of any robot point, base translation from the
  // fixed CoM included, for state rates: sum_j |dq_j| L_j (wheels excluded, see above).
  double pointSpeedBound(const Eigen::VectorXd& dstate) const;

  // The coupling maps at q into s: K, M, the projector s.P onto ker M (n_a x n_a), s.rank =
  // rank M (SVD), and the singular values of Hbar_c.
  void couplingMaps(RnsScratch& s, const Eigen::VectorXd& q_full) const;
  // RNS dimension of the driven joints at q: n_a - rank M.
  int rnsDimension(RnsScratch& s, const Eigen::VectorXd& q_full) const;

  // State rates for reactionless driven rates dq_a (in ker M): [dq_a; K dq_a + null-space].
  // Needs couplingMaps at the same q.
  Eigen::VectorXd stateRates(const RnsScratch& s, const Eigen::VectorXd& dq_a) const;

  // The reactionless driven rate closest to v (Nenchev's RNS projector, weighted over arm and
  // wheels): minimizes |dq_a - v|^2 + |dq_w|^2 / eps subject to Hbar_a dq_a + Hbar_w dq_w = 0,
  // eps = wheel_share * tr(Hbar_a Hbar_a^T) / tr(Hbar_w Hbar_w^T) (a relative price, so that
  // wheel_share is unit-free). Solution: dq_a = v - A^T S^+ A v, A = Hbar_a,
  // S = A A^T + eps Hbar_w Hbar_w^T; eps = 0 is the plain projector I - A^+ A, eps = INFINITY
  // gives dq_a = v. The wheels' rates then follow from stateRates. x_a: driven joints (the
  // other state joints at their q_fixed values: wheel angles do not change Hbar). Pi, when
  // given, receives the n_a x n_a matrix of the map v -> dq_a. Allocation-free after the first
  // call with a given size.
  void drivenField(RnsScratch& s, const Eigen::VectorXd& x_a, const Eigen::VectorXd& v, Eigen::VectorXd& dq_a,
                   Eigen::MatrixXd* Pi = nullptr) const;
  double wheelShare() const { return split_.wheel_share; }
  // Full configuration for driven joints x_a, every other joint at q_fixed (into s.q_full).
  const Eigen::VectorXd& fullFromDriven(RnsScratch& s, const Eigen::VectorXd& x_a) const;
  // Base attitude change (rotation vector, rad) when the driven joints move along the straight
  // segment a -> b under zero momentum (integrateBaseAttitude: RK4, one step per `step` rad of the
  // largest joint change, at least 4); the steps taken go to *steps when given. What a
  // reactionless path between a and b must avoid: its joint loops make up for this turn.
  Eigen::Vector3d straightSegmentTurn(RnsScratch& s, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                      int* steps = nullptr, double step = kStraightTurnStep) const;
  static constexpr double kStraightTurnStep = 0.05;  // rad

  // Steering laws (unit-speed-normalized). gain: rate (1/time) of the final exponential
  // convergence, so the law slows down smoothly instead of chattering. Return state rates.
  Eigen::VectorXd towardTarget(RnsScratch& s, const Eigen::VectorXd& state, const Eigen::VectorXd& target_a,
                               double gain) const;
  Eigen::VectorXd towardTask(RnsScratch& s, const Eigen::VectorXd& state, const TaskErrorModel& task,
                             double gain) const;

  // One classical RK4 step of length h of dx = field(x).
  using VelocityField = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
  static Eigen::VectorXd rk4Step(const VelocityField& field, const Eigen::VectorXd& x, double h);

 private:
  Eigen::VectorXd normalize(const Eigen::VectorXd& dstate, double gain) const;
  Eigen::VectorXd inverseSqrtMetric(const Eigen::VectorXd& state) const;  // W^-1/2 over driven
  // Projector onto ker(M W^-1/2) in s.P_w; needs couplingMaps.
  const Eigen::MatrixXd& weightedProjector(RnsScratch& s, const Eigen::VectorXd& w_inv_sqrt) const;

  const RobotModel& model_;
  JointSplit split_;
  std::vector<int> state_joints_;
  std::vector<bool> is_wheel_;        // per compensating joint
  Eigen::VectorXd q_fixed_, lower_, upper_;
  Eigen::VectorXd speed_weight_;      // L_j per state joint (0 for wheels), m per unit rate
  Eigen::VectorXd wheel_speed_limit_; // per compensating joint; 0 when not a wheel
};

// Reach of each joint: the largest distance from joint j's origin to any collision shape or
// frame of its subtree, over all configurations (sum of link lengths along the tree), m.
std::vector<double> jointReach(const RobotModel& model);

}  // namespace rnsplan
