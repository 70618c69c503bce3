// Model facts at one configuration (mass, CoM, joints, coupling, RNS and its brackets,
// conditioning, link poses), as JSON for `inspect --json` and as readable text for `inspect`
// and `check`.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "mission/mission.hpp"
#include "model/robot_model.hpp"

namespace rnsplan::cli {

// Ratio sigma_min / sigma_max of the coupling's singular values below which it is reported as
// nearly rank-deficient (the RNS then turns abruptly near this configuration).
constexpr double kNearSingularRatio = 1e-3;

// The warning for coupling singular values sv (descending, kg m^2) of `whose` ("the driven
// joints'") at `where` ("at the start"), or nullopt when the coupling is well conditioned.
std::optional<std::string> couplingRankWarning(const Eigen::VectorXd& sv, const std::string& whose,
                                               const std::string& where);

// Facts at q; their "warnings" hold the loader's and couplingRankWarning's.
nlohmann::json robotFacts(const RobotModel& model, const Eigen::VectorXd& q);

// The base pose that keeps the system CoM where it is in the reference state (q_ref with the
// base at X_IB_ref) when the joints are at q, the attitude held (free_floating.hpp).
Eigen::Isometry3d baseAtFixedCom(const RobotModel& model, const Eigen::VectorXd& q_ref,
                                 const Eigen::Isometry3d& X_IB_ref, const Eigen::VectorXd& q);

// URDF fixed-axis roll-pitch-yaw of a rotation (inverse of poseToIsometry; pitch in
// [-pi/2, pi/2]).
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R);

// Every URDF link frame (model.frames() order) in the inertial frame at q, the base at X_IB:
// [{"link", "body", "xyz" (m), "rpy" (rad)}].
nlohmann::json framePoses(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_IB);
// One line per link: name, xyz, rpy.
std::string framePosesText(const nlohmann::json& frames);

// Where each link goal's link is at q with the base at X_IB, one entry per task with a link
// goal: [{"task", "link", "xyz" (inertial, m), "goal" (m), "distance_m"}].
nlohmann::json goalLinkPositions(const Mission& mission, const RobotModel& model, const Eigen::VectorXd& q,
                                 const Eigen::Isometry3d& X_IB);
// "arm_ee at [1.2, 0.3, 0.5] m, 0.523 m from the goal [2.3, 0.2, 0.5]" for one entry.
std::string goalLinkText(const nlohmann::json& entry);

std::string robotFactsText(const nlohmann::json& facts);

// "brackets span 7 of 7, sigma_b = 0.0123 rad/rad^2" (BracketAnalysis fields; sigma_b +inf or
// NaN, JSON's null, when nothing lies across the RNS).
std::string bracketSpanText(int span_rank, int joints, double sigma_b);

// Parses "j1=0.3,j2=-1" into a configuration (unnamed joints 0), checking names, numbers and
// limits. Errors name `source` (the option) and list the valid joints.
Eigen::VectorXd parseJointAssignments(const RobotModel& model, const std::string& text,
                                      const std::string& source);

}  // namespace rnsplan::cli
