// Writing a URDF back with changed link inertias: the text of the robot's file with the
// <inertial> of the named links replaced, everything else as it was (element order, other
// attributes, comments), so that `rnsplan identify` can hand back an updated robot.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/robot_model.hpp"

namespace rnsplan {

// The URDF at `path` with each named link's <inertial> replaced by one with its origin at the
// com (link axes), the mass, and the inertia about the com. Relative mesh file names are
// rewritten relative to `output_dir`, where the text will be written. Throws InputError
// naming `path` when it is not a URDF or lacks a named link.
std::string urdfWithLinkInertias(const std::string& path, const std::vector<std::pair<std::string, MassProperties>>& links,
                                 const std::string& output_dir);

}  // namespace rnsplan
