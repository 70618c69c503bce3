// `rnsplan inspect (ROBOT.urdf | MISSION.json) [--q j=v,...] [--frames] [--json] [--strict]`:
// model facts. Positions are in the inertial frame with the base placed by the fixed CoM: the
// CoM stays where it is in the reference state (a mission's start state; for a bare URDF, every
// joint at 0 with the base at the origin) while the joints move to q, the attitude held.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/robot_facts.hpp"
#include "mission/mission.hpp"
#include "model/urdf_loader.hpp"

namespace rnsplan::cli {
namespace {

struct InspectOptions {
  std::string input;
  std::string q;
  bool json = false;
  bool frames = false;
  bool strict = false;
};

int runInspect(const InspectOptions& opt) {
  UrdfLoadOptions load;
  load.strict = opt.strict;
  // A mission file names its robot and a start configuration; --q then overrides joints.
  const bool is_mission = std::filesystem::path(opt.input).extension() == ".json";
  std::optional<Mission> mission;
  if (is_mission) mission = parseMissionFile(opt.input);
  const RobotModel model = mission ? loadMissionRobot(*mission, opt.strict) : loadUrdfFile(opt.input, load);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.numJoints());
  Eigen::Isometry3d X_IB_ref = Eigen::Isometry3d::Identity();
  if (mission) {
    validateMissionAgainstRobot(*mission, model);
    for (const auto& [name, value] : mission->start.joints) q(*model.findJoint(name)) = value;
    X_IB_ref = poseToIsometry(mission->start.base_pose.xyz, mission->start.base_pose.rpy);
  }
  const Eigen::VectorXd q_ref = q;
  const Eigen::VectorXd named = parseJointAssignments(model, opt.q, "--q");
  std::stringstream items(opt.q);
  for (std::string item; std::getline(items, item, ',');)
    if (const auto j = model.findJoint(item.substr(0, item.find('=')))) q(*j) = named(*j);
  nlohmann::json facts = robotFacts(model, q);
  const Eigen::Isometry3d X_IB = baseAtFixedCom(model, q_ref, X_IB_ref, q);
  facts["base_pose"] = {{"xyz", std::vector<double>(X_IB.translation().data(), X_IB.translation().data() + 3)}};
  const Eigen::Vector3d rpy = rollPitchYaw(X_IB.linear());
  facts["base_pose"]["rpy"] = std::vector<double>(rpy.data(), rpy.data() + 3);
  if (mission) facts["goal_links"] = goalLinkPositions(*mission, model, q, X_IB);
  if (opt.frames) facts["frames"] = framePoses(model, q, X_IB);
  if (opt.json) {
    std::cout << facts.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << robotFactsText(facts);
  if (mission)
    for (const auto& g : facts["goal_links"])
      std::cout << "goal         task \"" << g["task"].get<std::string>() << "\": " << goalLinkText(g) << "\n";
  if (opt.frames) std::cout << framePosesText(facts["frames"]);
  return kExitOk;
}

}  // namespace

void setupInspect(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<InspectOptions>();
  CLI::App* sub = app.add_subcommand(
      "inspect",
      "Print model facts at a configuration: mass, CoM (base frame), joint order, the 3 x n angular\n"
      "coupling matrix Hbar, its rank and singular values, the Reaction Null-Space basis, the rank\n"
      "of the RNS and its Lie brackets (every joint moving) with sigma_b, and conditioning.\n"
      "Joint order is the order of every vector and matrix row rnsplan prints.");
  sub->add_option("input", opt->input, "robot URDF file, or a mission file (its robot at its start state)")->required();
  sub->add_option("--q", opt->q,
                  "configuration as joint=value,... (rad or m; unnamed joints are 0, or the mission's start)");
  sub->add_flag("--frames", opt->frames,
                "also print the pose of every URDF link in the inertial frame (xyz m, rpy rad), the base\n"
                "placed so that the CoM stays where the mission's start state (URDF: all joints 0, base at\n"
                "the origin) has it");
  sub->add_flag("--json", opt->json,
                "print JSON (joints, mass, com, coupling, rank, rns_dimension, rns_basis, bracket_span_rank,\n"
                "bracket_sigma (rad/rad^2, null when nothing lies across the RNS), base_pose, goal_links\n"
                "(mission: each link goal's link position and distance), frames (with --frames), ...)");
  sub->add_flag("--strict", opt->strict, "refuse inertias that violate the triangle inequality instead of warning");
  sub->callback([opt, &exit_code] { exit_code = runInspect(*opt); });
}

}  // namespace rnsplan::cli
