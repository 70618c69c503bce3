// `rnsplan inspect (ROBOT.urdf | MISSION.json) [--q j=v,...] [--json] [--strict]`: model facts.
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
  bool strict = false;
};

int runInspect(const InspectOptions& opt) {
  UrdfLoadOptions load;
  load.strict = opt.strict;
  // A mission file names its robot and a start configuration; --q then overrides joints.
  const bool is_mission = std::filesystem::path(opt.input).extension() == ".json";
  std::optional<Mission> mission;
  if (is_mission) mission = parseMissionFile(opt.input);
  const RobotModel model = loadUrdfFile(is_mission ? mission->robot.urdf_path : opt.input, load);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.numJoints());
  if (mission) {
    validateMissionAgainstRobot(*mission, model);
    for (const auto& [name, value] : mission->start.joints) q(*model.findJoint(name)) = value;
  }
  const Eigen::VectorXd named = parseJointAssignments(model, opt.q, "--q");
  std::stringstream items(opt.q);
  for (std::string item; std::getline(items, item, ',');)
    if (const auto j = model.findJoint(item.substr(0, item.find('=')))) q(*j) = named(*j);
  const nlohmann::json facts = robotFacts(model, q);
  if (opt.json)
    std::cout << facts.dump(2) << "\n";
  else
    std::cout << robotFactsText(facts);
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
  sub->add_flag("--json", opt->json,
                "print JSON (joints, mass, com, coupling, rank, rns_dimension, rns_basis, bracket_span_rank,\n"
                "bracket_sigma (rad/rad^2, null when nothing lies across the RNS), ...)");
  sub->add_flag("--strict", opt->strict, "refuse inertias that violate the triangle inequality instead of warning");
  sub->callback([opt, &exit_code] { exit_code = runInspect(*opt); });
}

}  // namespace rnsplan::cli
