// Excitation design for inertial identification (`rnsplan identify --design`): a joint
// trajectory that makes the momentum regressor well conditioned, so that the record it
// produces determines the identifiable combinations with small standard deviations.
//
// Trajectory: a finite Fourier series per moving joint with base frequency w = 2 pi / T
// (Swevers, Ganseman, Tukel, De Schutter & Van Brussel, "Optimal robot excitation and
// identification", IEEE T-RA 13(5) 1997, eq. 5), restricted to the terms that start and end
// at rest at the start configuration, so that `simulate` accepts it and the robot ends where it
// began: q_j(t) = q0_j + sum_{l=1..L} a_jl (1 - cos(l w t)) + sum_{l=2..L} b_jl (sin(l w t) - l sin(w t)).
// Each coefficient is scaled so that |x| <= 1 keeps every joint within its acceleration limit
// (sum of the terms' peaks), which bounds velocity and position too.
// Criterion: the condition number of the stacked regressor W_1 (identifiable columns, unit-norm)
// at `grid` instants, the base twist from zero momentum (nu0 = Jbm dq) with the model as
// believed (Swevers 1997, sec. IV, the condition number criterion), plus penalties for leaving
// the joint position or velocity limits and for a colliding grid instant (the base placed by
// its integrated attitude and the fixed CoM). Optimizer: NLopt's Subplex (LN_SBPLX, Rowan 1990),
// derivative-free, from a seeded random feasible start, which is also the random trajectory
// the result is compared with.
#pragma once

#include <cstdint>
#include <vector>

#include "collision/collision_query.hpp"
#include "identify/inertial_identification.hpp"
#include "trajectory/trajectory.hpp"

namespace rnsplan {

struct ExcitationSpec {
  Eigen::VectorXd q_start;                                  // full configuration at t = 0
  Eigen::Isometry3d X_IB_start = Eigen::Isometry3d::Identity();
  Eigen::Vector3d r_IG = Eigen::Vector3d::Zero();           // fixed system CoM, inertial frame
  std::vector<bool> moving;                                 // per joint: the design moves it (wheels stay)
  std::vector<double> velocity_limit;                       // per joint, rad/s (m/s); 0 = none
  double acceleration_limit = 1.0;                          // rad/s^2 (m/s^2), every moving joint
  double duration_s = 20.0;                                 // T, one period
  int harmonics = 3;                                        // L
  double dt = 0.01;                                         // sample period (T / round(T / dt), >= 2 intervals)
  int grid = 40;                                            // regressor instants
  int evaluations = 300;                                    // optimizer budget (criterion evaluations)
  double position_margin = 0.05;                            // kept from every position limit, rad (m)
  std::uint32_t seed = 1;
};

struct ExcitationDesign {
  Trajectory trajectory;            // samples at dt from 0 to T, at rest at both ends; base pose predicted
  double condition_number = 0.0;    // of the design, on the grid
  double random_condition_number = 0.0;  // of the random start, same length and grid
  int evaluations = 0;
  bool feasible = false;            // every sample within the limits and collision-free
  std::string infeasibility;        // what fails when not feasible
};

ExcitationDesign designExcitation(const RobotModel& model, const CollisionWorld& world,
                                  const IdentificationProblem& problem, const IdentifiableSet& set,
                                  const ExcitationSpec& spec);

}  // namespace rnsplan
