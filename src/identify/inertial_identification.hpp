// Inertial-parameter identification of a free-floating robot from its recorded motion alone,
// without joint torques: the base-link (momentum) equations (PHYSICS.md sec. 5; the base-link
// approach of Ayusawa, Venture & Nakamura, "Identification of humanoid robots dynamics using
// floating-base motion dynamics", IROS 2008, integrated once in time: under zero momentum the
// momentum regressor Y(q, dq, nu0) of momentum_regressor.hpp gives Y phi = 0 at every sample;
// Naveen, Shah & Misra, arXiv:1809.00367).
//
// Unknowns are URDF links (a grasped payload, typically a fixed link on the tool, which the
// loader merges into the tool's body): each has its ten parameters in its own link frame, and
// the rest of its body stays known (the body's merged inertia minus the link's model value),
// so the estimate is the link's and can be written back into its <inertial>. Everything not
// named is known from the model. Split into known and unknown, Y phi = 0 becomes
// W phi_u = y = -Y_known phi_known; the known part fixes the scale of the homogeneous
// equation. When the base link itself is unknown, its mass stays known (the scale).
//
// Identifiable set (Gautier, "Numerical calculation of the base inertial parameters of
// robots", J. Robotic Systems 8(4) 1991): a pivoted QR of W stacked over random states
// (columns scaled to unit norm) gives its rank r, r independent columns phi_1 and the
// dependent ones phi_2 = columns with W_2 = W_1 K; only beta = phi_1 + K phi_2 is determined by
// any motion. Estimate: least squares W_1 beta = y over the record; covariance
// sigma^2 (W_1^T W_1)^-1 with sigma^2 = |y - W_1 beta|^2 / (rows - r) (ordinary least squares,
// Gautier & Khalil 1990; Swevers et al., IEEE T-RA 13(5) 1997, sec. II).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "identify/momentum_regressor.hpp"

namespace rnsplan {

// One instant of a record: joint positions and rates (model order) and the base twist
// nu0 = [v0; w0] in the base frame (v0 the velocity of the base origin).
struct MotionSample {
  Eigen::VectorXd q, dq;
  Vector6d nu0 = Vector6d::Zero();
  double t = 0.0;  // s, the record's time (periodic_fit.hpp needs it)
};

struct IdentificationProblem {
  std::vector<int> frames;  // the unknown links, model.frames() indices, in the order given
  // The unknown columns: (position in frames, parameter k of momentum_regressor.hpp), with a
  // name "<link>.<parameter>" and the model's value (the prior; what a dependent parameter keeps).
  std::vector<std::pair<int, int>> columns;
  std::vector<std::string> column_names;
  Eigen::VectorXd model_values;
  // Known parameters per body (10 x nb, body frames): the model's, the unknown links removed;
  // the base's mass kept when the base link is unknown.
  Eigen::MatrixXd known;
  std::vector<ParameterTransform> link_to_body;  // T(X_BF) per unknown link
};

// Throws std::invalid_argument for a frame index out of range or repeated (callers name links).
IdentificationProblem identificationProblem(const RobotModel& model, const std::vector<int>& frames);

// W (6 N x columns) and y (6 N) stacked over the samples.
struct StackedRegressor {
  Eigen::MatrixXd W;
  Eigen::VectorXd y;
};
StackedRegressor stackRegressor(const RobotModel& model, Workspace& ws, const IdentificationProblem& problem,
                                const std::vector<MotionSample>& samples);

struct IdentifiableSet {
  int rank = 0;
  std::vector<int> independent;  // problem columns of phi_1, one per identifiable combination
  std::vector<int> dependent;    // problem columns of phi_2
  Eigen::MatrixXd K;             // rank x dependent: beta = phi_1 + K phi_2
  std::vector<int> without_effect;  // dependent columns that enter no combination (K column 0)
};

// Random states: q uniform within the limits ([-pi, pi] without), dq and nu0 standard normal
// (any twist: the structure of Y, not one motion's), enough for 3 rows per column; seeded.
IdentifiableSet identifiableSet(const RobotModel& model, Workspace& ws, const IdentificationProblem& problem,
                                std::uint32_t seed = 1);

// W_1: the columns of phi_1 (set.independent, in order) of a stacked regressor's W.
Eigen::MatrixXd independentColumns(const IdentifiableSet& set, const Eigen::MatrixXd& W);

// beta = phi_1 + K phi_2 of a full parameter vector (problem columns).
Eigen::VectorXd baseParameters(const IdentifiableSet& set, const Eigen::VectorXd& phi);

// "arm_l7.m" or "payload.Ixx + 0.25 payload.Iyy" (coefficients of K, |k| > 1e-12).
std::string combinationName(const IdentifiableSet& set, const IdentificationProblem& problem, int i);

struct ParameterEstimate {
  Eigen::VectorXd beta, beta_sd;  // per identifiable combination
  Eigen::MatrixXd beta_cov;       // their covariance sigma^2 (W_1^T W_1)^-1 (beta_sd its diagonal's root)
  Eigen::VectorXd phi;            // per problem column: phi_2 at the model's values, phi_1 = beta - K phi_2
  int rows = 0;
  int data_rank = 0;              // rank of the record's W_1 (== set.rank when the record excites all)
  double sigma = 0.0;             // residual standard deviation, N s / N m s
  double residual_rms = 0.0;
  double condition_number = 0.0;  // of the record's W_1 with unit-norm columns
};

// Expected noise terms of the normal equations, E[dW_1^T dW_1] and E[dW_1^T dy] (W_1's
// columns), that bias-compensated least squares removes (periodic_fit.hpp builds them).
struct NormalEquationBias {
  Eigen::MatrixXd WtW;  // empty: ordinary least squares
  Eigen::VectorXd Wty;
};

// Least squares over the record. When data_rank < set.rank the record does not excite every
// combination: beta and beta_sd are then not meaningful (the caller refuses the record). With a
// bias, beta solves (W_1^T W_1 - bias.WtW) beta = W_1^T y - bias.Wty instead (bias-compensated
// least squares, Stoica & Soderstrom, Int. J. Control 35(3) 1982); the covariance stays
// sigma^2 (W_1^T W_1)^-1 (first order).
ParameterEstimate estimateParameters(const IdentifiableSet& set, const IdentificationProblem& problem,
                                     const StackedRegressor& data, const NormalEquationBias& bias = {});

// Covariance of the problem's columns of e.phi (phi_1 = beta - K phi_2, the dependent phi_2
// fixed at the model's values: their rows and columns are zero).
Eigen::MatrixXd parameterCovariance(const IdentifiableSet& set, const ParameterEstimate& e);

// Standard deviations of one link's mass, com and inertia about the com (massProperties of phi)
// from the covariance of its ten parameters, to first order (the Jacobian of massProperties by
// central differences, steps 1e-6 of each parameter's scale).
struct MassPropertiesSd {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();
};
MassPropertiesSd massPropertiesSd(const InertialParameters& phi, const ParameterTransform& covariance);

// Condition number of W_1 (unit-norm columns) of a stacked regressor: the excitation measure.
double regressorConditionNumber(const IdentifiableSet& set, const StackedRegressor& data);

// Physical consistency of one link's estimate: m > 0, inertia about the com positive definite,
// principal moments satisfying the triangle inequality (I1 + I2 >= I3). Empty when consistent,
// else what fails.
std::string physicalConsistency(const InertialParameters& phi);

// The model with the named links' own inertias replaced (frame index, mass properties in the
// link frame) and their bodies' merged inertias recomputed: sum over the body's links of
// T(X_BF) phi_F.
RobotModel withLinkInertias(const RobotModel& model, const std::vector<std::pair<int, MassProperties>>& links);

}  // namespace rnsplan
