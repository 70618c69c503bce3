// Dynamic reactionless control of a robot on a flexible base, and its simulation (Wimböck,
// Nenchev, Albu-Schäffer, Hirzinger, IROS 2009, sec. III-IV; the model is
// dynamics/flexible_base.hpp). The joints split into a driven subsystem r (tracks a
// trajectory) and a compensating subsystem c (nulls the reaction):
//   compensating acceleration (7)/(10): ddq_c^d = -H_bc^+ (H_br ddq_r^d + c_b(q, dq^d)),
//   compensating rate: dq_c^d = -H_bc^+ H_br dq_r^d (velocity-level RNS, the rate (10) integrates to),
//   augmented PD (11): tau = [H(q) ddq^d + c(q, dq^d) + g(q)]_joints - K_d (dq - dq^d) - K_p (q - q^d),
// whose joint rows are (13)-(14), i.e. the torques (8)-(9) plus feedback; by default the
// compensating joints' PD enters (7) as its null-space term instead (see ReactionlessController),
// the decomposition of the error terms via the reaction null space of the paper's sec. VI. As on Justin, the
// velocity terms use the desired velocities (paper sec. V) and the compensating subsystem is
// regulated to its start configuration (q_c^d = q_c(0)). The paper asks for dq_c^d = 0 as the
// final state; during the motion rnsplan uses the RNS rate above, so that the damping does not
// oppose the feedforward motion (docs/justin.md shows both readings). K_d is configuration
// dependent, 2 zeta sqrt(K_p,j H_jj(q)) (a diagonal simplification of Justin's damping design),
// unless the mission gives it for a joint (control.gains.kd).
// The simulation integrates the true robot (a model error: its link masses differ from the
// controller's) with the controller evaluated at every RK4 stage.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/flexible_base.hpp"
#include "dynamics/workspace.hpp"
#include "mission/mission.hpp"
#include "trajectory/sample_interpolation.hpp"
#include "trajectory/trajectory.hpp"

namespace rnsplan {

// One sample of a controlled run (all in the coordinates of flexibleBaseModel).
struct ControlSample {
  double t = 0.0;
  Eigen::VectorXd deflection;      // k, m or rad
  Eigen::VectorXd reaction;        // k: what the robot exerts on its support, K dxi + D dxi/dt
  double driven_error = 0.0;       // |q_r - q_r^d|, rad
  double compensating_error = 0.0; // |q_c - q_c(0)|, rad
  double condition = 0.0;          // cond(H_bc) of the controller's model; 0 without compensation
  Eigen::VectorXd tau;             // n actuated joints, N m
};

struct ControlRun {
  std::string name;  // "uncompensated", "compensated", "model-error"
  bool compensate = false;
  double mass_error = 0.0;  // fraction applied to the simulated links (alternating sign)
  std::vector<ControlSample> samples;
  // Per phase (the mission's phase ends, then the rest of the run): peak over the RK4 steps of
  // |reaction - its start value| on the measured coordinate (the first the mission lists).
  std::vector<double> phase_peak;
  double condition_max = 0.0;
};

struct ControlExperiment {
  std::vector<std::string> coordinates;  // flexible coordinates, chain order
  int measured = 0;                      // index in `coordinates` of the first the mission lists
  std::vector<std::string> joints;       // actuated joints, model order
  // Per flexible coordinate with the joints held rigid at the start: sqrt(K / H_ii) / 2 pi and
  // D / (2 sqrt(K H_ii)), H_ii the base inertia of the coordinate (its diagonal entry in H).
  std::vector<double> natural_frequency_hz, damping_ratio;
  std::vector<double> phase_ends;        // s
  std::vector<ControlRun> runs;
  // Peak |reaction| on the measured coordinate in the first phase: compensated /
  // uncompensated, and with the model error / uncompensated.
  double reaction_ratio = 0.0;
  double reaction_ratio_model_error = 0.0;  // NaN without a model-error run
  std::vector<std::string> warnings;        // cond(H_bc) beyond the mission's bound
};

// (7)/(10): the compensating joints' acceleration -H_bc^+ (H_br ddq_r + c_b(q, dq)) that makes
// the base rows of (1) zero for a base at rest (no gravity: the springs hold the static load).
// q, dq, ddq: the flexible model's coordinates (k deflections first); the entries of dq and
// ddq for the deflections and the compensating joints are ignored on input. On return dq
// holds the compensating rates, which c_b uses: -H_bc^+ H_br dq_r with rns_rate (the
// velocity-level reaction null space of the base at rest, Nenchev et al. 1999), else 0. compensating: indices of the
// compensating joints among the actuated ones (joint k + i of the model). Returns one
// acceleration per compensating joint; *condition (if given) receives cond(H_bc).
// zeta(dq, R), if given, is added: the arbitrary term of (7), one acceleration per compensating
// joint, evaluated with the compensating rates filled into dq; R = H_bc^+ H_bc, the projector on
// the directions that react on the base, lets it keep its null-space part (U - R) zeta_c, which
// leaves the base wrench unchanged, and choose what it keeps of the rest.
using NullSpaceTerm = std::function<Eigen::VectorXd(const Eigen::VectorXd& dq, const Eigen::MatrixXd& R)>;
Eigen::VectorXd compensatingAcceleration(const RobotModel& model, Workspace& ws, int k, const Eigen::VectorXd& q,
                                         Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                                         const std::vector<int>& compensating, bool rns_rate,
                                         double* condition = nullptr, const NullSpaceTerm& zeta = {});

// The driven subsystem's reference (n joints of `robot`, model order): the mission's third-order
// spline of some joints (the others at their start q0), or the C2 interpolant of a trajectory
// CSV's q and dq (trajectory/sample_interpolation.hpp, the one `simulate` follows; every driven
// joint; before its first sample and after its last it holds them). The compensating joints stay at q0.
class DrivenMotion {
 public:
  // Reads the CSV, if the mission names one: it needs the columns of every joint of `robot`, and
  // its first sample must be the start configuration of the driven joints (InputError otherwise).
  DrivenMotion(const Mission& mission, const RobotModel& robot, const Eigen::VectorXd& q0);
  void at(double t, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const;
  double end() const;  // when the motion ends, s

 private:
  const Mission::Control& control_;
  Eigen::VectorXd q0_;
  std::vector<bool> compensating_;
  std::vector<std::pair<int, double>> spline_;  // joint, displacement
  // The CSV's samples and the motion between them (on the heap: the interpolant refers to them).
  std::shared_ptr<const std::vector<TrajectorySample>> samples_;
  std::shared_ptr<const SampleInterpolant> csv_motion_;
};

// The controller of one run: its model (the nominal robot on the flexible base, k flexible
// coordinates first), the joint roles and gains of the mission. operator() is the TorqueLaw of
// stepFlexible; the last H_bc condition number is kept. With control.compensating_feedback
// "pd" the torque is (11) as written: the PD acts on every joint, and the compensating
// subsystem's feedback reacts on the base. With "rns" (the decomposition of the error terms via
// the reaction null space that the paper's conclusion proposes) the compensating PD torque
// becomes the acceleration zeta_c = H_cc^-1 tau_pd of (7): while the driven subsystem moves
// only its reaction-null-space component acts, with a damping of the reacting velocity error
// R (dq_c - dq_c^d) (no base reaction to first order: neither opposes the compensating
// motion), and after the motion its reacting component is phased in over control.return_s
// (smoothstep), so that the regulator still returns the subsystem to its start (the null-space
// part alone reduces only the error's null-space component, and the compensation moves the
// subsystem across it).
class ReactionlessController {
 public:
  // compensate false: no compensating acceleration, every joint under the PD of (11).
  ReactionlessController(const Mission& mission, const RobotModel& model, int k, const DrivenMotion& motion,
                         bool compensate);
  Eigen::VectorXd operator()(double t, const FlexibleState& x);  // n actuated torques
  // The weight of zeta_c's reacting component at time t: 0 during the motion, 1 from
  // control.return_s after its end; always 1 with the "pd" feedback.
  double reactingWeight(double t) const;

  double condition() const { return condition_; }
  const std::vector<int>& driven() const { return driven_; }
  const std::vector<int>& compensating() const { return compensating_; }

 private:
  const Mission& mission_;
  const RobotModel& model_;
  Workspace ws_;
  int k_, n_;
  const DrivenMotion& motion_;
  Eigen::VectorXd kp_;
  bool compensate_;
  std::vector<int> driven_, compensating_;
  double condition_ = 0.0;
};

// Link i's mass scale of the model error: 1 + e for even i, 1 - e for odd i (base first).
std::vector<double> alternatingMassScale(int bodies, double e);

// Runs the mission's experiment: uncompensated, compensated, and (when the mission gives a
// model error) compensated with the model error, each over control.duration_s from rest at the
// start configuration with the springs at their static deflection. `robot` is the URDF model
// (free-floating base). Samples every `sample_dt` s (a multiple of the step is used).
ControlExperiment runControlExperiment(const Mission& mission, const RobotModel& robot, double sample_dt);

}  // namespace rnsplan
