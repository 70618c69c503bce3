// See mission_warnings.hpp.
#include "cli/mission_warnings.hpp"

namespace rnsplan::cli {

std::vector<std::string> missionWarnings(const Mission& mission, const MissionScene& scene) {
  const RobotModel& model = *scene.model;
  std::vector<std::string> warnings;
  if (!mission.environment.empty()) {
    // A body is its URDF links merged by fixed joints, named by its root link. Massless frames
    // need no shape, and rotors on the base (wheel candidates) sit inside it.
    std::vector<std::string> bare;
    for (int i = 0; i < model.numBodies(); ++i) {
      const Body& b = model.body(i);
      if (b.shapes.empty() && b.inertia.mass > 0.0 && !(i > 0 && model.isWheelCandidate(i - 1))) bare.push_back(b.name);
    }
    if (!bare.empty())
      warnings.push_back(model.source() + ": links with mass but no <collision> shape: " + joinNames(bare) +
                         "; nothing keeps them out of the " + std::to_string(mission.environment.size()) +
                         " obstacle(s) (a model with visuals only?); add <collision> boxes, cylinders, spheres "
                         "or meshes to them");
  }
  const std::vector<std::string> angles = degreeLikeAngles(mission, model);
  warnings.insert(warnings.end(), angles.begin(), angles.end());
  return warnings;
}

}  // namespace rnsplan::cli
