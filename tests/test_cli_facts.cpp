// What `rnsplan check` and `rnsplan inspect` report about joint roles and the reach of the RNS,
// through the CLI binary: undeclared rotors (continuous joints on the base missing from
// robot.reaction_wheels) are named and driven; the bracket rank is printed and drives the notes
// and warnings (a goal larger than the RNS needs loops; an integrable RNS confines the robot to a
// leaf); inspect --json carries bracket_span_rank and bracket_sigma.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "dynamics/rns.hpp"
#include "model/urdf_loader.hpp"
#include "random_robot.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
const std::string kSource = RNSPLAN_SOURCE_DIR;

struct CliResult {
  int exit_code = -1;
  std::string out;
};

// A fresh folder per test (removed afterwards) holding the mission variants and the output.
class CliFacts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rnsplan_cli_facts_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliResult run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt";
    const std::string cmd = std::string(RNSPLAN_CLI) + " " + args + " >" + out.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
  }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // A shipped mission with an absolute robot path and the given edits.
  std::string mission(const std::string& name, const std::function<void(nlohmann::json&)>& edit) const {
    std::ifstream in(kSource + "/missions/" + name + ".json");
    nlohmann::json m = nlohmann::json::parse(in);
    m["robot"]["urdf"] = kSource + "/missions/" + m["robot"]["urdf"].get<std::string>();
    edit(m);
    return write(name + ".json", m.dump(2));
  }

  fs::path dir_;
};

// The line of `check` that starts with `label` (its label column), or "" when there is none.
std::string line(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(label, 0) == 0) return l;
  return "";
}

TEST_F(CliFacts, CheckNamesUndeclaredRotorsAndDrivesThem) {
  // servicer7's rw1..rw3 are continuous joints on the base; without robot.reaction_wheels they
  // are planned as arm joints.
  const std::string path = mission("servicer7-reach-handle", [](nlohmann::json& m) { m["robot"].erase("reaction_wheels"); });
  const CliResult r = run("check " + path);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: continuous joints on the base not declared as reaction wheels: rw1, rw2, rw3;"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("list them in robot.reaction_wheels"), std::string::npos) << r.out;
  const std::string driven = line(r.out, "driven ");
  for (const char* j : {"arm_j1", "arm_j7", "rw1", "rw2", "rw3"}) EXPECT_NE(driven.find(j), std::string::npos) << driven;
  EXPECT_EQ(line(r.out, "compensating "), "compensating none") << r.out;
}

TEST_F(CliFacts, CheckWithDeclaredWheelsShowsTheirRoleAndNoRotorWarning) {
  const std::string path = mission("servicer7-reach-handle", [](nlohmann::json&) {});
  const CliResult r = run("check " + path);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("not declared as reaction wheels"), std::string::npos) << r.out;
  const std::string driven = line(r.out, "driven ");
  EXPECT_NE(driven.find("arm_j1"), std::string::npos) << r.out;
  EXPECT_EQ(driven.find("rw"), std::string::npos) << driven;  // wheels off: held still, not driven
  EXPECT_NE(line(r.out, "wheels ").find("mode off (held still)"), std::string::npos) << r.out;

  const std::string only = mission("servicer7-wheels-only", [](nlohmann::json&) {});
  const CliResult w = run("check " + only);
  ASSERT_EQ(w.exit_code, 0) << w.out;
  EXPECT_EQ(line(w.out, "compensating "), "compensating rw1 rw2 rw3") << w.out;
}

TEST_F(CliFacts, CheckNotesThatAGoalLargerThanTheRnsNeedsLoops) {
  // ETS-VII's 6-DOF arm, wheels off: RNS dimension 3 for a 6-D pose goal. Its RNS is
  // bracket-generating (PHYSICS.md sec. 3), so this is a note about cost, not a warning.
  const std::string path = mission("ets7-reach-target", [](nlohmann::json& m) { m["tasks"][0]["goal"]["rpy"] = {0.0, 0.0, 0.0}; });
  const CliResult r = run("check " + path);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("note: task"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("goal dimension 6 exceeds the RNS dimension 3: the path needs joint loops that make up for"),
            std::string::npos)
      << r.out;
  EXPECT_NE(line(r.out, "RNS reach ").find("brackets span 6 of 6, sigma_b = "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("reachable leaf"), std::string::npos) << r.out;
}

// The first-order base turn of servicer7's straight joint segment that moves `joint` by `delta`
// about the segment's midpoint (the other joints as given, the rest 0): w0 = -Hw^-1 Hbar dq from
// the coupling at the midpoint, second-order terms ~1e-6 relative.
double servicer7StraightTurn(const std::map<std::string, double>& midpoint, const std::string& joint, double delta) {
  const RobotModel model = loadUrdfFile(kSource + "/robots/servicer7/servicer7.urdf");
  Workspace ws(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.numJoints()), dq = q;
  for (const auto& [name, value] : midpoint) q(*model.findJoint(name)) = value;
  dq(*model.findJoint(joint)) = delta;
  angularCoupling(model, ws, q);
  return baseAngularVelocity(ws, dq).norm();
}

TEST_F(CliFacts, CheckGivesTheBaseTurnThatTheLoopsOfAFullJointGoalMustMakeUpFor) {
  // servicer7, wheels off: a full configuration 2 mrad of arm_j1 away from the start. The
  // straight joint path turns the base by w0 = -Hw^-1 Hbar dq to first order (the closed form
  // from the coupling at the segment's midpoint, second-order terms ~1e-6 relative). The
  // inverse kinematics stops within half a tolerance (1e-5 rad: ~1e-3 of the 2 mrad) and check
  // prints three significant digits (up to 5e-3 relative): the bound is their sum, rounded.
  const auto full_goal = [](double j1) {
    return [j1](nlohmann::json& m) {
      nlohmann::json joints = nlohmann::json::object();
      for (int k = 1; k <= 7; ++k) joints["arm_j" + std::to_string(k)] = k == 2 ? 0.2 : 0.0;
      joints["arm_j1"] = j1;
      m["tasks"][0]["goal"] = {{"joints", joints}};
      m["tasks"][0]["tolerance"] = {{"joint_rad", 1e-5}};
    };
  };
  const CliResult r = run("check " + mission("servicer7-reach-handle", full_goal(0.002)));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string label = "the straight joint path to the nearest goal configuration turns the base ";
  const std::size_t at = r.out.find(label);
  ASSERT_NE(at, std::string::npos) << r.out;
  const double printed = std::stod(r.out.substr(at + label.size()));
  const double expected = servicer7StraightTurn({{"arm_j2", 0.2}, {"arm_j1", 0.001}}, "arm_j1", 0.002);
  EXPECT_NEAR(printed, expected, 6e-3 * expected) << r.out;
  EXPECT_NE(r.out.find("goal dimension 7 exceeds the RNS dimension 4"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("costly"), std::string::npos) << r.out;  // 2e-5 rad: a short loop

  // Far away the turn is large and the note says it is costly; with the wheels assisting, the
  // arm does not hold the attitude alone and there is no such note.
  const CliResult far = run("check " + mission("servicer7-reach-handle", full_goal(1.5)));
  ASSERT_EQ(far.exit_code, 0) << far.out;
  EXPECT_NE(far.out.find("costly: expect a long or failed search"), std::string::npos) << far.out;
  const CliResult assist = run("check " + mission("servicer7-reach-handle", [&](nlohmann::json& m) {
    full_goal(1.5)(m);
    m["reaction"]["wheels"] = "assist";
  }));
  ASSERT_EQ(assist.exit_code, 0) << assist.out;
  EXPECT_EQ(assist.out.find(label), std::string::npos) << assist.out;
}

TEST_F(CliFacts, CheckMeasuresEachTaskFromThePreviousTasksNearestGoalConfiguration) {
  // servicer7, wheels off: task 1 a one-joint goal (arm_j1 = 0.5, trackable: no note), task 2
  // a full configuration 2 mrad of arm_j4 beyond it. Task 2's straight path starts where task 1's
  // inverse kinematics ended (arm_j1 = 0.5), so its turn is the closed form of that 2 mrad
  // segment (bound as in the test above), not of the path from the start, which also swings
  // arm_j1 by 0.5 rad and turns the base two orders of magnitude more.
  const CliResult r = run("check " + mission("servicer7-reach-handle", [](nlohmann::json& m) {
    nlohmann::json first = m["tasks"][0], second = m["tasks"][0];
    first["name"] = "swing";
    first["goal"] = {{"joints", {{"arm_j1", 0.5}}}};
    first["tolerance"] = {{"joint_rad", 1e-5}};
    nlohmann::json joints = nlohmann::json::object();
    for (int k = 1; k <= 7; ++k) joints["arm_j" + std::to_string(k)] = k == 2 ? 0.2 : 0.0;
    joints["arm_j1"] = 0.5;
    joints["arm_j4"] = 0.002;
    second["name"] = "nudge";
    second["goal"] = {{"joints", joints}};
    second["tolerance"] = {{"joint_rad", 1e-5}};
    m["tasks"] = {first, second};
  }));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string label = "the straight joint path to the nearest goal configuration turns the base ";
  const std::size_t at = r.out.find(label);
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_GT(at, r.out.find("  nudge ")) << r.out;  // the 7-D task's line, not the trackable one's
  const double printed = std::stod(r.out.substr(at + label.size()));
  const double expected =
      servicer7StraightTurn({{"arm_j2", 0.2}, {"arm_j1", 0.5}, {"arm_j4", 0.001}}, "arm_j4", 0.002);
  EXPECT_NEAR(printed, expected, 6e-3 * expected) << r.out;
}

TEST_F(CliFacts, IntegrableRnsIsAWarningAndInspectReportsTheRank) {
  // Five symmetric rotors on a box: Hbar constant, RNS of dimension 2 integrable (closed form,
  // see tests/random_robot.hpp), so the first-level brackets span 2 of 5 and sigma_b = 0.
  const std::string urdf = write("rotors.urdf", test::symmetricRotorsUrdf());
  nlohmann::json m = {{"rnsplan", 1},
                      {"name", "rotors"},
                      {"robot", {{"urdf", urdf}}},
                      {"start", {{"joints", nlohmann::json::object()}}},
                      {"environment", nlohmann::json::array()},
                      {"tasks", {{{"name", "spin"}, {"goal", {{"joints", {{"w0", 1.0}}}}}}}},
                      {"reaction", {{"wheels", "off"}}}};
  const CliResult r = run("check " + write("rotors.json", m.dump(2)));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(line(r.out, "RNS reach ").find("brackets span 2 of 5, sigma_b = 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warning: task \"spin\": the RNS and its first-level brackets span only 2 of 5"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("goals off the reachable leaf cannot be reached"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("w0, w1, w2, w3, w4"), std::string::npos) << r.out;  // undeclared rotors

  const CliResult inspect = run("inspect " + urdf + " --json");
  ASSERT_EQ(inspect.exit_code, 0) << inspect.out;
  const nlohmann::json facts = nlohmann::json::parse(inspect.out);
  EXPECT_EQ(facts["rns_dimension"].get<int>(), 2);
  EXPECT_EQ(facts["bracket_span_rank"].get<int>(), 2);
  EXPECT_EQ(facts["bracket_sigma"].get<double>(), 0.0);
}

TEST_F(CliFacts, InspectOfAShippedArmReportsABracketGeneratingRns) {
  // A 7-DOF arm on a base with three wheels, all joints moving: RNS dimension 7 and 21 brackets
  // for 3 directions across it; a generic 3-D robot spans them all, with sigma_b > 0.
  const CliResult r = run("inspect " + kSource + "/robots/servicer7/servicer7.urdf --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json facts = nlohmann::json::parse(r.out);
  EXPECT_EQ(facts["bracket_span_rank"].get<int>(), facts["dof"].get<int>());
  EXPECT_GT(facts["bracket_sigma"].get<double>(), 0.0);
  const CliResult text = run("inspect " + kSource + "/robots/servicer7/servicer7.urdf");
  EXPECT_NE(text.out.find("RNS          dimension 7, brackets span 10 of 10, sigma_b = "), std::string::npos) << text.out;
}

}  // namespace
}  // namespace rnsplan
