// `rnsplan check MISSION.json`: validates mission, URDF and start state, prints a summary: joint
// roles (driven, compensating, wheels; undeclared rotors), the RNS and its brackets (PHYSICS.md
// sec. 3: reachability comes from the bracket rank, not from the RNS dimension), wheels,
// obstacles, tasks (with where each goal link is at the start), notes and warnings.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <variant>

#include "cli/commands.hpp"
#include "cli/mission_warnings.hpp"
#include "cli/robot_facts.hpp"
#include "collision/collision_query.hpp"
#include "dynamics/rns.hpp"
#include "dynamics/rns_brackets.hpp"
#include "mission/mission.hpp"
#include "model/limits.hpp"
#include "planners/mission_planner.hpp"

namespace rnsplan::cli {
namespace {

// Straight-path base turn (rad) above which a goal off the RNS leaf is called costly. Measured
// (rnsplan_make_missions --seed 11 --count 3, walk-joints on servicer7, chain7 and ets7, default
// budget): below 0.01 rad 6 of 8 solved, the one above (0.0106) not; tool goals at uniformly drawn
// configurations turn it by 0.13-0.25 rad at their IK solutions and almost all fail.
constexpr double kCostlyTurn = 0.01;

struct CheckOptions {
  std::string mission;
};

std::string jointList(const RobotModel& model, const std::vector<int>& joints) {
  std::string out;
  for (int j : joints) out += (out.empty() ? "" : " ") + model.jointName(j);
  return out.empty() ? "none" : out;
}

// The self pairs the collision checks leave out, and where they come from: the SRDF (counted by
// reason, and named but for the Adjacent and Never ones, which are routine) and
// /robot/disabled_collisions.
std::string disabledPairsText(const Mission& mission, const MissionScene& scene) {
  std::string out;
  if (!scene.srdf_path.empty()) {
    std::map<std::string, int> reasons;
    for (const DisabledCollision& d : scene.srdf_disabled) ++reasons[d.reason.empty() ? "no reason" : d.reason];
    out = scene.srdf_path + ": " + std::to_string(scene.srdf_disabled.size()) + " link pairs not checked";
    std::string by;
    for (const auto& [reason, count] : reasons) by += (by.empty() ? "" : ", ") + std::to_string(count) + " " + reason;
    if (!by.empty()) out += " (" + by + ")";
    std::string named;
    for (const DisabledCollision& d : scene.srdf_disabled)
      if (d.reason != "Adjacent" && d.reason != "Never")
        named += (named.empty() ? "" : ", ") + d.link1 + " - " + d.link2 + (d.reason.empty() ? "" : " (" + d.reason + ")");
    if (!named.empty()) out += "; in contact by design: " + named;
  } else {
    out = "no SRDF (none named in robot.srdf, none at " + srdfPathForUrdf(mission.robot.urdf_path) + ")";
  }
  if (!mission.robot.disabled_collisions.empty())
    out += "; /robot/disabled_collisions: " + std::to_string(mission.robot.disabled_collisions.size()) + " link pairs";
  return out;
}

// What the wheels do in each mode (mission_planner.hpp: taskSystem, planMission).
const char* wheelRole(WheelMode mode) {
  switch (mode) {
    case WheelMode::Off: return "held still";
    case WheelMode::Assist: return "take the part of the reaction the arm leaves (weighted as expensive)";
    case WheelMode::Only: return "compensate";
  }
  return "";
}

int runCheck(const CheckOptions& opt) {
  Mission mission = parseMissionFile(opt.mission);
  const MissionScene scene = loadMissionScene(mission);
  checkGoalsReachable(mission, scene);
  const RobotModel& model = *scene.model;
  std::vector<std::string> warnings = model.warnings();
  std::vector<std::string> notes = wrapContinuousJointGoals(mission, model);
  for (const std::string& w : missionWarnings(mission, scene)) warnings.push_back(w);

  Workspace ws(model);
  angularCoupling(model, ws, scene.q_start);
  const RnsSystem sys = taskSystem(model, scene, mission.reaction.wheels == WheelMode::Only, scene.q_start);
  RnsScratch scratch(model);
  const int rns_dim = sys.rnsDimension(scratch, scene.q_start);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(scratch.Hbar_a).singularValues();

  std::printf("mission      %s (%s)\n", mission.name.c_str(), mission.source.c_str());
  if (mission.description) std::printf("             %s\n", mission.description->c_str());
  std::printf("robot        %s: %d moving joints (%zu driven), mass %.2f kg\n", model.name().c_str(),
              model.numJoints(), static_cast<std::size_t>(sys.numDriven()), ws.mass);
  std::printf("driven       %s\n", jointList(model, sys.driven()).c_str());
  if (!mission.robot.locked_joints.empty()) {
    std::printf("locked      ");
    for (const auto& [name, value] : mission.robot.locked_joints) std::printf(" %s=%g", name.c_str(), value);
    std::printf(" (fixed: merged into their parent bodies)\n");
  }
  std::printf("compensating %s\n", jointList(model, sys.compensating()).c_str());
  std::printf("RNS at start dimension %d (driven coupling singular values", rns_dim);
  for (Eigen::Index i = 0; i < sv.size(); ++i) std::printf(" %.4g", sv(i));
  std::printf(" kg m^2)\n");
  // The distribution the planner moves in: ker of the coupling of all its state joints (driven
  // and compensating; the compensating rates are one choice inside that kernel).
  const BracketAnalysis brackets = analyzeBrackets(model, ws, scene.q_start, sys.stateJoints());
  const bool brackets_span = brackets.span_rank == brackets.n;
  std::printf("RNS reach    %s (driven and compensating joints)\n",
              bracketSpanText(brackets.span_rank, brackets.n, brackets.sigma_b).c_str());
  // With wheels "only", the wheels take every reaction: the driven joints' own coupling is moot.
  if (const auto w = couplingRankWarning(sv, "the driven joints'", "at the start");
      w && mission.reaction.wheels != WheelMode::Only)
    warnings.push_back(*w);
  std::printf("wheels       %s", scene.wheels.empty() ? "none\n" : "");
  for (int j : scene.wheels) {
    const Body& b = model.jointBody(j);
    const double I = rotorInertia(model, j);
    std::printf("%s: %.3g N m s at %.0f rad/s, %.3g N m; ", model.jointName(j).c_str(), I * b.velocity_limit,
                b.velocity_limit, b.effort_limit);
  }
  if (!scene.wheels.empty())
    std::printf("mode %s (%s)\n", toString(mission.reaction.wheels), wheelRole(mission.reaction.wheels));
  std::vector<std::string> undeclared;
  for (int j = 0; j < model.numJoints(); ++j)
    if (model.isWheelCandidate(j) && std::find(scene.wheels.begin(), scene.wheels.end(), j) == scene.wheels.end())
      undeclared.push_back(model.jointName(j));
  if (!undeclared.empty())
    warnings.push_back("continuous joints on the base not declared as reaction wheels: " + joinNames(undeclared) +
                       "; they will be moved as arm joints (a declared wheel is held still with reaction.wheels "
                       "off and compensates with assist or only) - list them in robot.reaction_wheels");
  if (!scene.compensators.empty())
    std::printf("compensators %zu joints, cond(Hbar_c) %.3g at the start\n", scene.compensators.size(),
                scene.compensator_condition);
  if (mission.flexible_base) {
    std::string springs;
    const Mission::FlexibleBase& b = *mission.flexible_base;
    for (std::size_t i = 0; i < b.coordinates.size(); ++i)
      springs += (i ? ", " : "") + b.coordinates[i] + " K " + shortNumber(b.stiffness[i]) + " D " + shortNumber(b.damping[i]);
    std::printf("base         on springs: %s; gravity (%g, %g, %g) m/s^2\n", springs.c_str(), mission.gravity.x(),
                mission.gravity.y(), mission.gravity.z());
  }
  if (mission.control)
    std::printf("control      rnsplan control: %zu compensating joints (%s), the rest driven\n",
                mission.control->compensators.size(), joinNames(mission.control->compensators).c_str());
  std::printf("obstacles    %zu:", mission.environment.size());
  for (const auto& o : mission.environment) std::printf(" %s", o.name.c_str());
  std::printf("\n");

  std::printf("collisions   %s\n", disabledPairsText(mission, scene).c_str());

  CollisionWorkspace cws(*scene.world);
  ClearanceResult near;
  clearance(*scene.world, cws, scene.X_IB_start, scene.q_start, ClearanceRequest{}, near);
  if (std::isfinite(near.distance))
    std::printf("start        clearance %.4f m (padding %.4f m), closest: %s - %s\n", near.distance,
                mission.robot.padding_m, near.pair.link.c_str(), near.pair.other.c_str());

  std::printf("tasks        %zu (goal links at the start: inertial frame, base placed by the fixed CoM)\n",
              mission.tasks.size());
  const nlohmann::json goal_links = goalLinkPositions(mission, model, scene.q_start, scene.X_IB_start);
  // With the attitude held by the arm alone (wheels off, no compensators), what holding it costs
  // for each task: the nearest goal configuration (inverse kinematics from where the previous
  // task's ended, the start first) and the base turn of the straight joint path to it, which the
  // path's joint loops must make up for.
  const bool arm_holds_attitude = mission.reaction.wheels == WheelMode::Off && scene.compensators.empty();
  Eigen::VectorXd x_from = sys.statePart(scene.q_start).head(sys.numDriven());
  for (std::size_t t = 0, link_goal = 0; t < mission.tasks.size(); ++t) {
    const Mission::Task& task = mission.tasks[t];
    const TaskGoal goal(sys, task, scene.X_IB_start.linear(), scene.r_IG);
    const int dim = goal.effectiveDimension(scratch.ws, scene.q_start);
    std::printf("  %-22s %s, %d independent directions\n", task.name.c_str(), goal.describe().c_str(), dim);
    if (std::holds_alternative<Mission::LinkGoal>(task.goal))
      std::printf("  %-22s %s\n", "", goalLinkText(goal_links[link_goal++]).c_str());
    if (std::holds_alternative<Mission::LinkGoal>(task.goal) && dim < goal.dimension())
      warnings.push_back("task \"" + task.name + "\": at the start pose the joints move the goal link in only " +
                         std::to_string(dim) + " of the goal's " + std::to_string(goal.dimension()) +
                         " directions (a singular pose, or a structure such as a planar arm's that never spans "
                         "them; then the goal must lie on what the arm reaches)");
    // A goal of no more dimensions than the RNS can be tracked by null-space task control
    // (a leaf of D meets its goal set); a larger one, a full configuration say, lies off the leaf
    // and needs loops, the longer the more its straight joint path turns the base.
    // Every task's nearest goal configuration is where the next one is measured from.
    Eigen::VectorXd x_goal = x_from;
    std::uint64_t ik_work = 0;
    const bool x_goal_found = arm_holds_attitude && goal.solveNear(scratch, x_goal, ik_work);
    if (x_goal_found && dim > rns_dim) {
      const double turn = sys.straightSegmentTurn(scratch, x_from, x_goal).norm();
      std::printf("  %-22s the straight joint path to the nearest goal configuration turns the base %.3g rad\n", "",
                  turn);
      if (turn > mission.reaction.attitude_tolerance_rad) {
        char cost[400];
        std::snprintf(cost, sizeof cost,
                      "goal dimension %d exceeds the RNS dimension %d: the path needs joint loops that make up for "
                      "the %.3g rad by which the straight joint path to the nearest goal configuration turns the "
                      "base (tolerance %.3g rad)",
                      dim, rns_dim, turn, mission.reaction.attitude_tolerance_rad);
        notes.push_back("task \"" + task.name + "\": " + cost +
                        (turn > kCostlyTurn ? "; costly: expect a long or failed search, or let reaction wheels "
                                              "help (reaction.wheels \"assist\"), or set a nearer or looser goal"
                                            : ""));
      }
    }
    if (x_goal_found) x_from = x_goal;
    if (!brackets_span)
      warnings.push_back("task \"" + task.name + "\": the RNS and its first-level brackets span only " +
                         std::to_string(brackets.span_rank) + " of " + std::to_string(brackets.n) +
                         " joint directions at the start: where that persists (an integrable RNS) reactionless "
                         "motion stays on a leaf and goals off the reachable leaf cannot be reached; at an "
                         "isolated singular pose it ends once the joints move away");
  }
  for (const std::string& note : notes) std::printf("note: %s\n", note.c_str());
  for (const std::string& w : warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("valid\n");
  return kExitOk;
}

}  // namespace

void setupCheck(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Validate a mission without planning: the file format, the URDF, names and limits, wheels,\n"
      "the start state (inside limits, collision-free with the padding) and that every goal is\n"
      "reachable in principle. Prints the robot, which joints are driven and which compensate, its\n"
      "RNS dimension and bracket rank (sigma_b), wheels, obstacles, tasks, notes and warnings.\n"
      "Exit: 0 valid; 2 invalid (one message naming the file, the place and the fix).");
  sub->add_option("mission", opt->mission, "mission file (JSON, format 1)")->required();
  sub->callback([opt, &exit_code] { exit_code = runCheck(*opt); });
}

}  // namespace rnsplan::cli
