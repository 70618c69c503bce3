// Findings about a valid mission that `check` and `plan` show the user before planning: what
// would let a plan pass silently through an obstacle, and numbers that look like degrees.
#pragma once

#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "planners/mission_planner.hpp"

namespace rnsplan::cli {

// Links with mass but no collision shape while the mission has obstacles (they would pass
// through them unchecked: a model with visuals only), then degreeLikeAngles.
std::vector<std::string> missionWarnings(const Mission& mission, const MissionScene& scene);

}  // namespace rnsplan::cli
