// URDF -> RobotModel, through urdfdom. All validation of the robot description happens here;
// failures throw InputError naming the file, the element and the fix.
#pragma once

#include <map>
#include <string>

#include "model/robot_model.hpp"

namespace rnsplan {

struct UrdfLoadOptions {
  // Refuse (instead of warn about) inertias that violate the triangle inequality.
  bool strict = false;
  // Moving joints held at these positions (rad, m) and merged into their parent body as fixed
  // joints are. Names that are not moving joints of the URDF, and positions outside a joint's
  // limits, are refused, naming locked_joints_file and "<locked_joints_place>/<joint>".
  std::map<std::string, double> locked_joints;
  std::string locked_joints_file, locked_joints_place = "locked_joints";
};

RobotModel loadUrdfFile(const std::string& path, const UrdfLoadOptions& options = {});

// source names the text in messages (a file name, or e.g. "<generated>"); relative mesh paths
// are resolved against base_dir.
RobotModel loadUrdfString(const std::string& xml, const std::string& source,
                          const UrdfLoadOptions& options = {}, const std::string& base_dir = ".");

// Throws InputError unless every name is a joint that isWheelCandidate() accepts.
void validateWheels(const RobotModel& model, const std::vector<std::string>& wheel_names,
                    const std::string& file, const std::string& place);

}  // namespace rnsplan
