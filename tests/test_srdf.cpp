// SRDF collision pairs and `rnsplan collisions` (issue 15, item 3): the SRDF round trip and its
// errors, the sampled classification on robots/sphere7 (whose arm_l5 and arm_l7 spheres overlap
// in every configuration, by a closed form checked here with forward kinematics), and the new
// user's path through the CLI: check refuses the start and names the command, the command writes
// the SRDF beside the URDF, check accepts and names it, and a plan passes simulate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "cli_run.hpp"
#include "collision/collision_query.hpp"
#include "collision/collision_setup.hpp"
#include "dynamics/kinematics.hpp"
#include "model/errors.hpp"
#include "model/srdf.hpp"
#include "model/urdf_loader.hpp"

namespace rnsplan {
namespace {

using test::runCli;
using test::TempDir;

const std::string kSphere7 = RNSPLAN_SOURCE_DIR "/robots/sphere7/sphere7.urdf";

std::string inputError(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Srdf, WrittenTextReadsBackTheSamePairsAndReasons) {
  const Srdf srdf{"arm", {{"a", "b", "Adjacent"}, {"c", "d", "Always"}, {"a", "d", "Never"}, {"b", "c", ""}}};
  const Srdf back = parseSrdf(srdfText(srdf, "a comment -- with dashes"), "x.srdf");
  EXPECT_EQ(back.robot_name, "arm");
  ASSERT_EQ(back.disabled.size(), srdf.disabled.size());
  for (std::size_t k = 0; k < srdf.disabled.size(); ++k) {
    EXPECT_EQ(back.disabled[k].link1, srdf.disabled[k].link1);
    EXPECT_EQ(back.disabled[k].link2, srdf.disabled[k].link2);
    EXPECT_EQ(back.disabled[k].reason, srdf.disabled[k].reason);
  }
}

TEST(Srdf, MoveItElementsAreIgnoredAndEnableTakesAPairOut) {
  const Srdf srdf = parseSrdf(R"(<?xml version="1.0"?>
<robot name="arm">
  <group name="manipulator"><chain base_link="a" tip_link="d"/></group>
  <virtual_joint name="v" type="floating" parent_frame="world" child_link="a"/>
  <disable_collisions link1="a" link2="b" reason="Adjacent"/>
  <disable_collisions link1="c" link2="d" reason="Never"/>
  <enable_collisions link1="d" link2="c"/>
</robot>)",
                              "x.srdf");
  ASSERT_EQ(srdf.disabled.size(), 1u);
  EXPECT_EQ(srdf.disabled[0].link1, "a");
}

TEST(Srdf, ErrorsNameTheFileTheLineAndTheFix) {
  EXPECT_EQ(inputError([] { parseSrdf("<robot name=\"a\">\n<disable_collisions link1=\"a\"/>\n</robot>", "x.srdf"); }),
            "x.srdf: line 2: <disable_collisions> needs the attributes link1 and link2 (the two link names)");
  EXPECT_NE(inputError([] { parseSrdf("<robot>\n<oops", "x.srdf"); }).find("x.srdf: line 2: not a valid SRDF"),
            std::string::npos);
  EXPECT_NE(inputError([] { parseSrdf("{\"json\": 1}", "x.srdf"); }).find("x.srdf"), std::string::npos);
  const RobotModel model = loadUrdfFile(kSphere7);
  const std::string unknown =
      inputError([&] { checkSrdfAgainstRobot(Srdf{"sphere7", {{"arm_l1", "arm_l9", ""}}}, model, "x.srdf"); });
  EXPECT_NE(unknown.find("x.srdf: <disable_collisions link1=\"arm_l1\" link2=\"arm_l9\">: robot \"sphere7\" has no "
                         "link \"arm_l9\"; its links: base"),
            std::string::npos)
      << unknown;
  const std::string other = inputError([&] { checkSrdfAgainstRobot(Srdf{"servicer7", {}}, model, "x.srdf"); });
  EXPECT_NE(other.find("the SRDF is for robot \"servicer7\""), std::string::npos) << other;
  EXPECT_NE(other.find("rnsplan collisions"), std::string::npos) << other;
}

// Centres of sphere7's wrist spheres (its URDF header): arm_l5 (0, 0, 0.12) in arm_l5, radius
// 0.07; arm_l7 (-0.05, 0, 0) in arm_l7, radius 0.07. Their distance is sqrt(0.03^2 + 0.1^2)
// whatever the joints, so they overlap by 0.14 - 0.104 m always: "Always" at every sample.
TEST(CollisionSetup, Sphere7WristSpheresAlwaysOverlapAndTheVerdictsHoldOnFreshSamples) {
  const RobotModel model = loadUrdfFile(kSphere7);
  Workspace ws(model);
  std::mt19937 random(7);
  Eigen::VectorXd q;
  const Frame &f5 = model.frames()[*model.findFrame("arm_l5")], &f7 = model.frames()[*model.findFrame("arm_l7")];
  for (int k = 0; k < 50; ++k) {
    sampleConfiguration(model, random, q);
    forwardKinematics(model, ws, q);
    const Eigen::Vector3d c5 = bodyPoseInBase(ws, f5.body) * f5.X_BF * Eigen::Vector3d(0, 0, 0.12);
    const Eigen::Vector3d c7 = bodyPoseInBase(ws, f7.body) * f7.X_BF * Eigen::Vector3d(-0.05, 0, 0);
    EXPECT_NEAR((c5 - c7).norm(), std::hypot(0.03, 0.1), 1e-12);
  }

  CollisionSetupOptions options;
  options.samples = 2000;
  const CollisionSetup setup = computeCollisionSetup(model, options);
  std::set<std::pair<std::string, std::string>> never, always;
  for (const LinkPairVerdict& v : setup.pairs) {
    const int a = model.frames()[*model.findFrame(v.link1)].body, b = model.frames()[*model.findFrame(v.link2)].body;
    if (v.reason == "Adjacent") {
      EXPECT_TRUE(a == b || model.body(a).parent == b || model.body(b).parent == a) << v.link1;
    }
    if (v.reason == "Always") always.insert({v.link1, v.link2});
    if (v.reason == "Never") never.insert({v.link1, v.link2});
  }
  EXPECT_EQ(always, (std::set<std::pair<std::string, std::string>>{{"arm_l5", "arm_l7"}}));
  EXPECT_FALSE(never.empty());
  // Another seed: no Never pair comes within half the margin (an independent set of samples).
  CollisionWorldOptions half;
  half.padding_m = options.never_margin_m / 2;
  const CollisionWorld world(model, {}, half);
  CollisionWorkspace cws(world);
  CollisionRequest request;
  request.environment = false;
  request.max_pairs = std::numeric_limits<std::size_t>::max();
  CollisionResult result;
  std::mt19937 other(99);
  for (int k = 0; k < 500; ++k) {
    sampleConfiguration(model, other, q);
    inCollision(world, cws, Eigen::Isometry3d::Identity(), q, request, result);
    for (const CollisionPair& p : result.pairs)
      EXPECT_FALSE(never.count({p.link, p.other}) || never.count({p.other, p.link})) << p.link << " - " << p.other;
  }
}

// A mission on a copy of sphere7 (no SRDF beside it): the servicer's reach past the target's panel.
std::string sphere7Mission(const TempDir& dir, const std::string& robot_extra = "") {
  std::filesystem::copy_file(kSphere7, dir.path() / "sphere7.urdf");
  return dir.file("m.json", R"({"rnsplan": 1, "name": "sphere7-reach",
  "robot": {"urdf": "sphere7.urdf", "reaction_wheels": ["rw1", "rw2", "rw3"], "padding_m": 0.01)" + robot_extra + R"(},
  "start": {"joints": {"arm_j2": 0.2}},
  "environment": [{"name": "target-body", "box": [1.0, 1.2, 1.2], "pose": {"xyz": [3.3, -0.1, 1.3]}},
                  {"name": "target-solar-panel", "box": [0.6, 2.4, 0.03], "pose": {"xyz": [3.1, 1.9, 1.3]}}],
  "tasks": [{"name": "reach-handle", "goal": {"link": "arm_ee", "xyz": [2.5, 0.0, 1.45]},
             "tolerance": {"position_m": 0.005}}],
  "reaction": {"wheels": "off", "attitude_tolerance_rad": 1e-6},
  "limits": {"joint_acceleration_rad_s2": 0.2},
  "planner": {"seed": 1}, "output": {"dt": 0.02}})");
}

TEST(CollisionsCli, OverlappingSpheresAreRefusedThenTheWrittenSrdfLetsTheMissionPlanAndSimulate) {
  TempDir dir("collisions_cli");
  const std::string mission = sphere7Mission(dir);
  const std::string urdf = (dir.path() / "sphere7.urdf").string(), srdf = (dir.path() / "sphere7.srdf").string();
  const auto refused = runCli("check " + mission);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("start state is in collision"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("link \"arm_l5\" and link \"arm_l7\""), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("`rnsplan collisions " + urdf + " -o " + srdf + "`"), std::string::npos) << refused.err;

  const auto written = runCli("collisions " + urdf + " -o " + srdf + " --samples 1000");
  ASSERT_EQ(written.exit_code, 0) << written.output();
  EXPECT_NE(written.out.find("arm_l5                   arm_l7                   Always    1.000"), std::string::npos)
      << written.out;
  const Srdf read = readSrdf(srdf);
  EXPECT_EQ(read.robot_name, "sphere7");
  // Without -o the same SRDF goes to stdout (same seed, same samples).
  EXPECT_EQ(runCli("collisions " + urdf + " --samples 1000").out, test::readFile(srdf));

  const auto accepted = runCli("check " + mission);
  ASSERT_EQ(accepted.exit_code, 0) << accepted.output();
  EXPECT_NE(accepted.out.find("collisions   " + srdf + ": " + std::to_string(read.disabled.size()) +
                              " link pairs not checked ("),
            std::string::npos)
      << accepted.out;
  EXPECT_NE(accepted.out.find(" 1 Always"), std::string::npos) << accepted.out;
  EXPECT_NE(accepted.out.find("in contact by design: arm_l5 - arm_l7 (Always)\n"), std::string::npos) << accepted.out;

  const std::string out = (dir.path() / "out").string();
  const auto plan = runCli("plan " + mission + " -o " + out + " -q");
  ASSERT_EQ(plan.exit_code, 0) << plan.output();
  const auto simulated = runCli("simulate " + mission + " " + out + "/trajectory.csv");
  EXPECT_EQ(simulated.exit_code, 0) << simulated.output();
  EXPECT_NE(simulated.out.find("within the mission's limits"), std::string::npos) << simulated.out;
}

TEST(CollisionsCli, TheMissionNamesAnSrdfElsewhereAndBadOnesAreRefused) {
  TempDir dir("collisions_named");
  const std::string urdf = (dir.path() / "sphere7.urdf").string();
  const std::string mission = sphere7Mission(dir, R"(, "srdf": "setup/pairs.srdf")");
  const auto missing = runCli("check " + mission);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/robot/srdf: SRDF file \"setup/pairs.srdf\" not found"), std::string::npos) << missing.err;
  std::filesystem::create_directory(dir.path() / "setup");
  ASSERT_EQ(runCli("collisions " + urdf + " --samples 200 -o " + (dir.path() / "setup/pairs.srdf").string()).exit_code, 0);
  const auto accepted = runCli("check " + mission);
  EXPECT_EQ(accepted.exit_code, 0) << accepted.output();
  EXPECT_NE(accepted.out.find("setup/pairs.srdf: "), std::string::npos) << accepted.out;
  dir.file("setup/pairs.srdf", "<robot name=\"sphere7\"><disable_collisions link1=\"arm_l5\" link2=\"wrist\"/></robot>");
  const auto bad = runCli("check " + mission);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("has no link \"wrist\""), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace rnsplan
