// Model facts at one configuration (mass, CoM, joints, coupling, RNS and its brackets,
// conditioning), as JSON for `inspect --json` and as readable text for `inspect` and `check`.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "model/robot_model.hpp"

namespace rnsplan::cli {

nlohmann::json robotFacts(const RobotModel& model, const Eigen::VectorXd& q);

std::string robotFactsText(const nlohmann::json& facts);

// "brackets span 7 of 7, sigma_b = 0.0123 rad/rad^2" (BracketAnalysis fields; sigma_b +inf or
// NaN, JSON's null, when nothing lies across the RNS).
std::string bracketSpanText(int span_rank, int joints, double sigma_b);

// Parses "j1=0.3,j2=-1" into a configuration (unnamed joints 0), checking names, numbers and
// limits. Errors name `source` (the option) and list the valid joints.
Eigen::VectorXd parseJointAssignments(const RobotModel& model, const std::string& text,
                                      const std::string& source);

}  // namespace rnsplan::cli
