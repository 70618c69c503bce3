// Tests of the mission format layer (src/mission/): parsing good missions, one message check per
// kind of bad input (file, JSON pointer and the key facts), the check against a robot, and the
// agreement of the parser with share/mission.schema.json (through tests/tools/validate_schema.py
// and Debian's python3-jsonschema), including every mission under missions/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/urdf_loader.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Joints in model order: arm_j1 (revolute, base), arm_j2 (prismatic), arm_j3 (continuous, not on
// the base), rw1 (continuous on the base: a wheel candidate). arm_ee is a frame on arm_l3.
const char* const kTinyUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base">
    <inertial><mass value="100"/><inertia ixx="10" iyy="10" izz="10" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
  <link name="rw1_rotor">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="rw1" type="continuous">
    <parent link="base"/><child link="rw1_rotor"/><axis xyz="0 0 1"/><limit effort="0.1" velocity="600"/>
  </joint>
  <link name="arm_l1">
    <inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision>
  </link>
  <joint name="arm_j1" type="revolute">
    <parent link="base"/><child link="arm_l1"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="arm_l2">
    <inertial><mass value="1"/><inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="arm_j2" type="prismatic">
    <parent link="arm_l1"/><child link="arm_l2"/><origin xyz="0.5 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="10" velocity="0.1"/>
  </joint>
  <link name="arm_l3">
    <inertial><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="arm_j3" type="continuous">
    <parent link="arm_l2"/><child link="arm_l3"/><origin xyz="0.2 0 0"/><axis xyz="1 0 0"/>
    <limit effort="5" velocity="2"/>
  </joint>
  <link name="arm_ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="arm_l3"/><child link="arm_ee"/><origin xyz="0.1 0 0"/>
  </joint>
</robot>
)";

// A valid mission using every section, for the tiny robot in the test folder.
const char* const kGoodMission = R"({
  "rnsplan": 1,
  "name": "tiny-reach",
  "description": "every section once",
  "robot": {
    "urdf": "tiny.urdf",
    "reaction_wheels": ["rw1"],
    "disabled_collisions": [["base", "arm_l1"]],
    "padding_m": 0.01
  },
  "start": {
    "joints": {"arm_j1": 0.5, "arm_j2": 0.1},
    "base_pose": {"xyz": [1, 2, 3], "rpy": [0, 0, 0.5]}
  },
  "environment": [
    {"name": "target", "box": [1.2, 1.0, 1.0], "pose": {"xyz": [3.0, 0, 0], "rpy": [0, 0, 0]}},
    {"name": "ball", "sphere": 0.3, "pose": {"xyz": [1.5, 1.0, 0.4]}},
    {"name": "boom", "cylinder": {"radius": 0.1, "length": 2.0}, "pose": {"xyz": [0, 2, 0]}},
    {"name": "panel", "mesh": {"file": "panel.stl", "scale": [2, 2, 1]}}
  ],
  "tasks": [
    {"name": "pre-grasp",
     "goal": {"link": "arm_ee", "xyz": [2.3, 0.2, 0.5], "rpy": [0, 1.57, 0]},
     "tolerance": {"position_m": 0.004, "orientation_rad": 0.03}},
    {"name": "stow", "goal": {"joints": {"arm_j1": 0.0, "arm_j2": 0.0}},
     "tolerance": {"joint_rad": 0.02}}
  ],
  "reaction": {"wheels": "assist", "attitude_tolerance_rad": 2e-6, "compensators": ["arm_j1"]},
  "limits": {"joint_velocity_scale": 0.5, "joint_acceleration_rad_s2": 2.0},
  "planner": {"algorithm": "sst", "time_limit_s": 5.0, "seed": 42, "max_propagations": 100000},
  "output": {"dt": 0.02},
  "expect": {"solved": true, "attitude_error_rad_max": 1e-6, "clearance_m_min": 0.01,
             "duration_s_max": 30, "wheel_speed_fraction_max": 0.5,
             "wheel_torque_fraction_max": 0.8, "planning_time_s_max": 20,
             "task_position_error_m_max": 0.005, "task_orientation_error_rad_max": 0.02}
})";

// The least a mission must say.
const char* const kMinimalMission = R"({
  "rnsplan": 1,
  "name": "minimal",
  "robot": {"urdf": "tiny.urdf"},
  "tasks": [{"name": "t", "goal": {"link": "arm_ee", "xyz": [1, 0, 0]}}]
})";

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

// Runs tests/tools/validate_schema.py on the files; file -> "valid" or "invalid<TAB>reason".
std::map<std::string, std::string> schemaVerdicts(const std::vector<std::string>& files) {
  const std::string root = RNSPLAN_SOURCE_DIR;
  // Debian's interpreter, which is the one python3-jsonschema installs into.
  std::string command = "/usr/bin/python3 " + shellQuote(root + "/tests/tools/validate_schema.py") + " " +
                        shellQuote(root + "/share/mission.schema.json");
  for (const std::string& f : files) command += " " + shellQuote(f);
  command += " 2>&1";
  std::map<std::string, std::string> verdicts;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return verdicts;
  }
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << command << "\n" << output
                       << "\n(the schema check needs python3-jsonschema: scripts/setup installs it)";
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) continue;
    const std::size_t tab2 = line.find('\t', tab + 1);
    const std::string file = line.substr(tab + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab - 1);
    verdicts[file] = line.substr(0, tab) + (tab2 == std::string::npos ? "" : line.substr(tab2));
  }
  return verdicts;
}

// Every test gets a folder holding tiny.urdf and panel.stl (the mesh obstacle's file).
class MissionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("rnsplan_test_mission_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    writeFile(dir_ / "tiny.urdf", kTinyUrdf);
    writeFile(dir_ / "panel.stl", "solid panel\nendsolid panel\n");
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  static std::string missionPath() { return (dir_ / "m.json").string(); }
  static json good() { return json::parse(kGoodMission); }
  static Mission parse(const json& doc) { return parseMissionJson(doc, missionPath()); }
  static RobotModel robot() { return loadUrdfString(kTinyUrdf, (dir_ / "tiny.urdf").string()); }

  // The message of the InputError that `f` throws; a test failure if it throws none.
  static std::string errorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
  }

  static std::string formatError(const json& doc) {
    return errorOf([&] { parse(doc); });
  }
  static std::string robotError(const json& doc) {
    const Mission m = parse(doc);
    const RobotModel model = robot();
    return errorOf([&] { validateMissionAgainstRobot(m, model); });
  }

  // Every message is one line that starts with the file and the pointer.
  static void expectMessage(const std::string& message, const std::string& pointer,
                            const std::vector<std::string>& facts) {
    EXPECT_EQ(message.rfind(missionPath() + ": " + pointer + ": ", 0), 0u)
        << "message does not start with file and pointer " << pointer << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const std::string& fact : facts)
      EXPECT_NE(message.find(fact), std::string::npos) << "missing \"" << fact << "\" in: " << message;
  }

  static fs::path dir_;
};

fs::path MissionTest::dir_;

TEST_F(MissionTest, ParsesEverySectionOfAGoodMission) {
  const Mission m = parse(good());
  EXPECT_EQ(m.source, missionPath());
  EXPECT_EQ(m.name, "tiny-reach");
  EXPECT_EQ(m.description, "every section once");

  EXPECT_EQ(m.robot.urdf, "tiny.urdf");
  EXPECT_EQ(m.robot.urdf_path, (dir_ / "tiny.urdf").string());
  EXPECT_EQ(m.robot.reaction_wheels, std::vector<std::string>{"rw1"});
  ASSERT_EQ(m.robot.disabled_collisions.size(), 1u);
  EXPECT_EQ(m.robot.disabled_collisions[0], std::make_pair(std::string("base"), std::string("arm_l1")));
  EXPECT_EQ(m.robot.padding_m, 0.01);

  EXPECT_EQ(m.start.joints, (JointValues{{"arm_j1", 0.5}, {"arm_j2", 0.1}}));
  EXPECT_EQ(m.start.base_pose.xyz, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(m.start.base_pose.rpy, Eigen::Vector3d(0, 0, 0.5));

  ASSERT_EQ(m.environment.size(), 4u);
  EXPECT_EQ(m.environment[0].name, "target");
  EXPECT_EQ(m.environment[0].shape, Mission::Obstacle::Shape::Box);
  EXPECT_EQ(m.environment[0].box_size, Eigen::Vector3d(1.2, 1.0, 1.0));
  EXPECT_EQ(m.environment[0].pose.xyz, Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(m.environment[1].shape, Mission::Obstacle::Shape::Sphere);
  EXPECT_EQ(m.environment[1].radius, 0.3);
  EXPECT_EQ(m.environment[1].pose.rpy, Eigen::Vector3d::Zero());
  EXPECT_EQ(m.environment[2].shape, Mission::Obstacle::Shape::Cylinder);
  EXPECT_EQ(m.environment[2].radius, 0.1);
  EXPECT_EQ(m.environment[2].length, 2.0);
  EXPECT_EQ(m.environment[3].shape, Mission::Obstacle::Shape::Mesh);
  EXPECT_EQ(m.environment[3].mesh_path, (dir_ / "panel.stl").string());
  EXPECT_EQ(m.environment[3].mesh_scale, Eigen::Vector3d(2, 2, 1));
  EXPECT_EQ(m.environment[3].pose.xyz, Eigen::Vector3d::Zero());

  ASSERT_EQ(m.tasks.size(), 2u);
  EXPECT_EQ(m.tasks[0].name, "pre-grasp");
  const auto* link_goal = std::get_if<Mission::LinkGoal>(&m.tasks[0].goal);
  ASSERT_NE(link_goal, nullptr);
  EXPECT_EQ(link_goal->link, "arm_ee");
  EXPECT_EQ(link_goal->xyz, Eigen::Vector3d(2.3, 0.2, 0.5));
  ASSERT_TRUE(link_goal->rpy.has_value());
  EXPECT_EQ(*link_goal->rpy, Eigen::Vector3d(0, 1.57, 0));
  EXPECT_EQ(m.tasks[0].tolerance.position_m, 0.004);
  EXPECT_EQ(m.tasks[0].tolerance.orientation_rad, 0.03);
  EXPECT_EQ(m.tasks[0].tolerance.joint_rad, 0.01);  // default
  const auto* joint_goal = std::get_if<Mission::JointGoal>(&m.tasks[1].goal);
  ASSERT_NE(joint_goal, nullptr);
  EXPECT_EQ(joint_goal->joints, (JointValues{{"arm_j1", 0.0}, {"arm_j2", 0.0}}));
  EXPECT_EQ(m.tasks[1].tolerance.joint_rad, 0.02);

  EXPECT_EQ(m.reaction.wheels, WheelMode::Assist);
  EXPECT_EQ(m.reaction.attitude_tolerance_rad, 2e-6);
  EXPECT_EQ(m.reaction.compensators, std::vector<std::string>{"arm_j1"});
  EXPECT_EQ(m.limits.joint_velocity_scale, 0.5);
  EXPECT_EQ(m.limits.joint_acceleration_rad_s2, 2.0);
  EXPECT_EQ(m.planner.algorithm, PlannerAlgorithm::Sst);
  EXPECT_EQ(m.planner.time_limit_s, 5.0);
  EXPECT_EQ(m.planner.seed, 42u);
  EXPECT_EQ(m.planner.max_propagations, 100000u);
  EXPECT_EQ(m.output.dt, 0.02);

  EXPECT_EQ(m.expect.solved, true);
  EXPECT_EQ(m.expect.attitude_error_rad_max, 1e-6);
  EXPECT_EQ(m.expect.clearance_m_min, 0.01);
  EXPECT_EQ(m.expect.duration_s_max, 30.0);
  EXPECT_EQ(m.expect.wheel_speed_fraction_max, 0.5);
  EXPECT_EQ(m.expect.wheel_torque_fraction_max, 0.8);
  EXPECT_EQ(m.expect.planning_time_s_max, 20.0);
  EXPECT_EQ(m.expect.task_position_error_m_max, 0.005);
  EXPECT_EQ(m.expect.task_orientation_error_rad_max, 0.02);

  EXPECT_NO_THROW(validateMissionAgainstRobot(m, robot()));
}

TEST_F(MissionTest, MinimalMissionGetsTheDefaults) {
  const Mission m = parse(json::parse(kMinimalMission));
  EXPECT_FALSE(m.description);
  EXPECT_TRUE(m.robot.reaction_wheels.empty());
  EXPECT_TRUE(m.robot.disabled_collisions.empty());
  EXPECT_EQ(m.robot.padding_m, 0.0);
  EXPECT_TRUE(m.start.joints.empty());
  EXPECT_EQ(m.start.base_pose.xyz, Eigen::Vector3d::Zero());
  EXPECT_EQ(m.start.base_pose.rpy, Eigen::Vector3d::Zero());
  EXPECT_TRUE(m.environment.empty());
  ASSERT_EQ(m.tasks.size(), 1u);
  const auto& goal = std::get<Mission::LinkGoal>(m.tasks[0].goal);
  EXPECT_FALSE(goal.rpy) << "rpy omitted means a position-only goal";
  EXPECT_EQ(m.tasks[0].tolerance.position_m, 0.005);
  EXPECT_EQ(m.tasks[0].tolerance.orientation_rad, 0.02);
  EXPECT_EQ(m.tasks[0].tolerance.joint_rad, 0.01);
  EXPECT_EQ(m.reaction.wheels, WheelMode::Off);
  EXPECT_EQ(m.reaction.attitude_tolerance_rad, 1e-6);
  EXPECT_FALSE(m.reaction.compensators);
  EXPECT_EQ(m.limits.joint_velocity_scale, 1.0);
  EXPECT_EQ(m.limits.joint_acceleration_rad_s2, 1.0);
  EXPECT_EQ(m.planner.algorithm, PlannerAlgorithm::RrtConnect);
  EXPECT_EQ(m.planner.time_limit_s, 10.0);
  EXPECT_EQ(m.planner.seed, 1u);
  EXPECT_FALSE(m.planner.max_propagations);
  EXPECT_EQ(m.output.dt, 0.01);
  EXPECT_FALSE(m.expect.solved);
  EXPECT_FALSE(m.expect.attitude_error_rad_max);
  EXPECT_NO_THROW(validateMissionAgainstRobot(m, robot()));
}

TEST_F(MissionTest, IntegerValuedNumbersCountAsIntegers) {
  // As in JSON Schema: 7.0 is the integer 7; 1.0 is format version 1.
  json doc = json::parse(kMinimalMission);
  doc["rnsplan"] = 1.0;
  doc["planner"] = {{"seed", 7.0}, {"max_propagations", 5}};
  const Mission m = parse(doc);
  EXPECT_EQ(m.planner.seed, 7u);
  EXPECT_EQ(m.planner.max_propagations, 5u);
}

TEST_F(MissionTest, EnumNamesRoundTrip) {
  EXPECT_STREQ(toString(WheelMode::Off), "off");
  EXPECT_STREQ(toString(WheelMode::Assist), "assist");
  EXPECT_STREQ(toString(WheelMode::Only), "only");
  for (PlannerAlgorithm a : {PlannerAlgorithm::Rrt, PlannerAlgorithm::Sst, PlannerAlgorithm::Kpiece,
                             PlannerAlgorithm::Est, PlannerAlgorithm::Pdst, PlannerAlgorithm::RrtConnect}) {
    json doc = json::parse(kMinimalMission);
    doc["planner"] = {{"algorithm", toString(a)}};
    EXPECT_EQ(parse(doc).planner.algorithm, a) << toString(a);
  }
}

TEST_F(MissionTest, RelativePathsResolveAgainstTheMissionFolder) {
  fs::create_directories(dir_ / "missions");
  json doc = json::parse(kMinimalMission);
  doc["robot"]["urdf"] = "../tiny.urdf";
  const Mission m = parseMissionJson(doc, (dir_ / "missions" / "a.json").string());
  EXPECT_EQ(m.robot.urdf, "../tiny.urdf");
  EXPECT_EQ(fs::path(m.robot.urdf_path), (dir_ / "tiny.urdf").lexically_normal());
}

TEST(PoseToIsometry, UsesUrdfFixedAxisRollPitchYaw) {
  const double roll = 0.3, pitch = -0.7, yaw = 1.1;
  Eigen::Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll);
  Ry << std::cos(pitch), 0, std::sin(pitch), 0, 1, 0, -std::sin(pitch), 0, std::cos(pitch);
  Rz << std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1;
  const Eigen::Isometry3d X = poseToIsometry(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(roll, pitch, yaw));
  // Rounding only: a few products of unit-size entries.
  EXPECT_TRUE(X.linear().isApprox(Rz * Ry * Rx, 1e-14)) << X.linear();
  EXPECT_EQ(X.translation(), Eigen::Vector3d(1, 2, 3));
  // Pitch of +90 degrees turns the x axis onto -z (URDF, REP 103).
  const Eigen::Isometry3d P = poseToIsometry(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, M_PI / 2, 0));
  EXPECT_TRUE((P.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-14));
}

// --- format errors: one case per kind, each with its pointer and key facts ---------------------

struct BadCase {
  const char* label;
  std::function<void(json&)> edit;
  std::string pointer;
  std::vector<std::string> facts;
};

void set(json& doc, const char* pointer, json value) { doc[json::json_pointer(pointer)] = std::move(value); }
void erase(json& doc, const char* parent, const char* key) { doc[json::json_pointer(parent)].erase(key); }

TEST_F(MissionTest, FormatErrorsNameThePointerAndTheFix) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<BadCase> cases = {
      {"unknown key", [](json& d) { set(d, "/planner/seeed", 3); }, "/planner/seeed",
       {"unknown key \"seeed\"", "did you mean \"seed\"?",
        "allowed keys: algorithm, time_limit_s, seed, max_propagations"}},
      {"unknown top-level key", [](json& d) { set(d, "/task", json::array()); }, "/task",
       {"unknown key \"task\"", "did you mean \"tasks\"?", "rnsplan, name, description, robot"}},
      {"wrong type: string for number", [](json& d) { set(d, "/planner/time_limit_s", "10"); },
       "/planner/time_limit_s", {"expected a number (s)", "got the string \"10\""}},
      {"wrong type: string for list", [](json& d) { set(d, "/robot/reaction_wheels", "rw1"); },
       "/robot/reaction_wheels", {"expected an array of joint names", "got the string \"rw1\""}},
      {"wrong type: object expected", [](json& d) { set(d, "/limits", 1.0); }, "/limits",
       {"expected an object", "got the number 1.0"}},
      {"wrong type: boolean", [](json& d) { set(d, "/expect/solved", "yes"); }, "/expect/solved",
       {"expected true or false"}},
      {"wrong length", [](json& d) { set(d, "/environment/0/box", {1, 2}); }, "/environment/0/box",
       {"expected an array of 3 numbers", "of 2"}},
      {"non-finite number", [inf](json& d) { set(d, "/output/dt", inf); }, "/output/dt",
       {"expected a finite number (s)", "inf"}},
      {"non-finite vector entry", [inf](json& d) { set(d, "/start/base_pose/xyz/1", -inf); },
       "/start/base_pose/xyz/1", {"finite number (m)", "-inf"}},
      {"negative position tolerance", [](json& d) { set(d, "/tasks/0/tolerance/position_m", -0.1); },
       "/tasks/0/tolerance/position_m", {"must be positive (m)", "-0.1"}},
      {"zero orientation tolerance", [](json& d) { set(d, "/tasks/0/tolerance/orientation_rad", 0); },
       "/tasks/0/tolerance/orientation_rad", {"must be positive (rad)", "got 0"}},
      {"negative joint tolerance", [](json& d) { set(d, "/tasks/1/tolerance/joint_rad", -1); },
       "/tasks/1/tolerance/joint_rad", {"must be positive (rad, m for prismatic joints)"}},
      {"negative padding", [](json& d) { set(d, "/robot/padding_m", -0.01); }, "/robot/padding_m",
       {"must not be negative (m)", "-0.01"}},
      {"negative dt", [](json& d) { set(d, "/output/dt", -0.01); }, "/output/dt", {"-0.01 s is outside the allowed range, [0.001, 10] s"}},
      {"negative expectation", [](json& d) { set(d, "/expect/clearance_m_min", -1); },
       "/expect/clearance_m_min", {"must not be negative (m)"}},
      {"velocity scale above 1", [](json& d) { set(d, "/limits/joint_velocity_scale", 1.5); },
       "/limits/joint_velocity_scale", {"1.5 is outside the allowed range, [0.0001, 1]"}},
      {"duplicate task names", [](json& d) { set(d, "/tasks/1/name", "pre-grasp"); }, "/tasks/1/name",
       {"task name \"pre-grasp\"", "already used by /tasks/0", "unique"}},
      {"duplicate obstacle names", [](json& d) { set(d, "/environment/2/name", "target"); },
       "/environment/2/name", {"obstacle name \"target\"", "already used by /environment/0"}},
      {"missing URDF file", [](json& d) { set(d, "/robot/urdf", "nowhere/robot.urdf"); }, "/robot/urdf",
       {"URDF file \"nowhere/robot.urdf\" not found", (dir_ / "nowhere/robot.urdf").string(),
        "relative to the mission file"}},
      {"missing mesh file", [](json& d) { set(d, "/environment/3/mesh/file", "gone.stl"); },
       "/environment/3/mesh/file", {"mesh file \"gone.stl\" not found"}},
      {"missing required urdf", [](json& d) { erase(d, "/robot", "urdf"); }, "/robot",
       {"missing required key \"urdf\"", "URDF file"}},
      {"missing required goal", [](json& d) { erase(d, "/tasks/1", "goal"); }, "/tasks/1",
       {"missing required key \"goal\""}},
      {"missing required cylinder length", [](json& d) { erase(d, "/environment/2/cylinder", "length"); },
       "/environment/2/cylinder", {"missing required key \"length\"", "m"}},
      {"empty task list", [](json& d) { set(d, "/tasks", json::array()); }, "/tasks",
       {"non-empty array of tasks"}},
      {"format version 2", [](json& d) { set(d, "/rnsplan", 2); }, "/rnsplan",
       {"unsupported mission format version 2", "reads format 1"}},
      {"format version as string", [](json& d) { set(d, "/rnsplan", "1"); }, "/rnsplan",
       {"unsupported mission format version \"1\""}},
      {"bad wheel mode", [](json& d) { set(d, "/reaction/wheels", "of"); }, "/reaction/wheels",
       {"\"of\" is not allowed", "did you mean \"off\"?", "one of off, assist, only"}},
      {"bad planner", [](json& d) { set(d, "/planner/algorithm", "rrtstar"); }, "/planner/algorithm",
       {"\"rrtstar\" is not allowed", "one of rrt, sst, kpiece, est, pdst"}},
      {"negative seed", [](json& d) { set(d, "/planner/seed", -1); }, "/planner/seed",
       {"expected an integer in [0, 4294967295]", "got -1"}},
      {"fractional seed", [](json& d) { set(d, "/planner/seed", 1.5); }, "/planner/seed",
       {"expected an integer", "got 1.5"}},
      {"seed too large", [](json& d) { set(d, "/planner/seed", 4294967296ull); }, "/planner/seed",
       {"expected an integer in [0, 4294967295]", "got 4294967296"}},
      {"zero propagation budget", [](json& d) { set(d, "/planner/max_propagations", 0); },
       "/planner/max_propagations", {"expected an integer in [1, "}},
      {"two shapes", [](json& d) { set(d, "/environment/1/box", {1, 1, 1}); }, "/environment/1",
       {"several shapes (box, sphere)", "exactly one of box"}},
      {"no shape", [](json& d) { erase(d, "/environment/1", "sphere"); }, "/environment/1",
       {"no shape", "exactly one of box"}},
      {"non-positive box edge", [](json& d) { set(d, "/environment/0/box/2", 0); }, "/environment/0/box/2",
       {"0 m is outside the allowed range, [1e-06, 10000] m"}},
      {"goal with joints and link", [](json& d) { set(d, "/tasks/0/goal/joints", {{"arm_j1", 0}}); },
       "/tasks/0/goal", {"both \"joints\" and \"link\""}},
      {"link goal without xyz", [](json& d) { erase(d, "/tasks/0/goal", "xyz"); }, "/tasks/0/goal",
       {"missing required key \"xyz\""}},
      {"xyz in a joint goal", [](json& d) { set(d, "/tasks/1/goal/xyz", {0, 0, 0}); }, "/tasks/1/goal/xyz",
       {"belongs to a link goal"}},
      {"empty joint goal", [](json& d) { set(d, "/tasks/1/goal/joints", json::object()); },
       "/tasks/1/goal/joints", {"at least one joint"}},
      {"wheels without wheels", [](json& d) { set(d, "/robot/reaction_wheels", json::array()); },
       "/reaction/wheels", {"\"assist\" needs reaction wheels", "/robot/reaction_wheels lists none"}},
      {"wheel listed twice", [](json& d) { set(d, "/robot/reaction_wheels", {"rw1", "rw1"}); },
       "/robot/reaction_wheels/1", {"\"rw1\" is listed twice"}},
      {"empty compensator list", [](json& d) { set(d, "/reaction/compensators", json::array()); },
       "/reaction/compensators", {"at least one joint name"}},
      {"name unfit for a folder", [](json& d) { set(d, "/name", "a/b"); }, "/name",
       {"\"a/b\" cannot name the output folder"}},
      {"pair of three links", [](json& d) { set(d, "/robot/disabled_collisions/0", {"a", "b", "c"}); },
       "/robot/disabled_collisions/0", {"pair of link names"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.label);
    json doc = good();
    c.edit(doc);
    expectMessage(formatError(doc), c.pointer, c.facts);
  }
}

TEST_F(MissionTest, KeysWithSlashesAreEscapedInPointers) {
  json doc = good();
  doc["start"]["joints"]["arm/j~1"] = 0.0;
  const std::string message = robotError(doc);
  expectMessage(message, "/start/joints/arm~1j~01", {"no joint \"arm/j~1\""});
}

TEST_F(MissionTest, RootMustBeAnObjectWithVersionOne) {
  const std::string not_object = errorOf([] { parseMissionJson(json::array(), missionPath()); });
  EXPECT_EQ(not_object, missionPath() + ": expected a JSON object (a mission), got an array");
  json doc = good();
  doc.erase("rnsplan");
  EXPECT_EQ(formatError(doc), missionPath() + ": missing required key \"rnsplan\" (the mission format version: 1)");
  // The version is checked before the keys: a newer format is not reported as unknown keys.
  doc["rnsplan"] = 2;
  doc["new_section"] = json::object();
  expectMessage(formatError(doc), "/rnsplan", {"unsupported mission format version 2"});
}

// --- errors found against the robot ----------------------------------------------------------

TEST_F(MissionTest, RobotErrorsNameThePointerAndTheValidChoices) {
  const std::vector<BadCase> cases = {
      {"start joint above its limit", [](json& d) { set(d, "/start/joints/arm_j1", 2.0); },
       "/start/joints/arm_j1", {"2 rad is outside the limits [-1.5, 1.5] rad of joint \"arm_j1\""}},
      {"prismatic start below its limit", [](json& d) { set(d, "/start/joints/arm_j2", -0.05); },
       "/start/joints/arm_j2", {"-0.05 m is outside the limits [0, 0.3] m of joint \"arm_j2\""}},
      {"unknown start joint", [](json& d) { set(d, "/start/joints/arm_j9", 0.0); }, "/start/joints/arm_j9",
       {"no joint \"arm_j9\" in robot \"tiny\" (joints: arm_j1, arm_j2, arm_j3, rw1)"}},
      {"goal joint above its limit", [](json& d) { set(d, "/tasks/1/goal/joints/arm_j2", 0.31); },
       "/tasks/1/goal/joints/arm_j2", {"0.31 m is outside the limits [0, 0.3] m"}},
      {"unknown goal joint", [](json& d) { set(d, "/tasks/1/goal/joints/arm_j", 0.0); },
       "/tasks/1/goal/joints/arm_j", {"no joint \"arm_j\"", "joints: arm_j1"}},
      {"goal joint is a wheel", [](json& d) { set(d, "/tasks/1/goal/joints/rw1", 1.0); },
       "/tasks/1/goal/joints/rw1", {"\"rw1\" is a reaction wheel", "arm joints"}},
      {"unknown goal link", [](json& d) { set(d, "/tasks/0/goal/link", "arm_eee"); }, "/tasks/0/goal/link",
       {"no link \"arm_eee\" in robot \"tiny\"", "did you mean \"arm_ee\"?", "links: ", "base", "arm_l3"}},
      {"goal on the base link", [](json& d) { set(d, "/tasks/0/goal/link", "base"); }, "/tasks/0/goal/link",
       {"\"base\" is the base link or fixed to it", "name a link of an arm"}},
      {"goal on a wheel rotor", [](json& d) { set(d, "/tasks/0/goal/link", "rw1_rotor"); }, "/tasks/0/goal/link",
       {"\"rw1_rotor\" turns with reaction wheel \"rw1\""}},
      {"wheel that is revolute", [](json& d) { set(d, "/robot/reaction_wheels/0", "arm_j1"); },
       "/robot/reaction_wheels/0", {"\"arm_j1\"", "revolute", "continuous", "rw1"}},
      {"wheel not on the base", [](json& d) { set(d, "/robot/reaction_wheels/0", "arm_j3"); },
       "/robot/reaction_wheels/0", {"\"arm_j3\"", "base"}},
      {"unknown wheel", [](json& d) { set(d, "/robot/reaction_wheels/0", "rw9"); }, "/robot/reaction_wheels/0",
       {"\"rw9\"", "rw1"}},
      {"disabled collision with unknown link", [](json& d) { set(d, "/robot/disabled_collisions/0/1", "arm_l9"); },
       "/robot/disabled_collisions/0/1", {"no link \"arm_l9\"", "links: "}},
      {"compensator is a wheel", [](json& d) { set(d, "/reaction/compensators", {"arm_j1", "rw1"}); },
       "/reaction/compensators/1", {"\"rw1\" is a reaction wheel"}},
      {"unknown compensator", [](json& d) { set(d, "/reaction/compensators/0", "elbow"); },
       "/reaction/compensators/0", {"no joint \"elbow\"", "joints: "}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.label);
    json doc = good();
    c.edit(doc);
    expectMessage(robotError(doc), c.pointer, c.facts);
  }
}

TEST_F(MissionTest, LimitsAreInclusive) {
  json doc = good();
  set(doc, "/start/joints/arm_j1", -1.5);
  set(doc, "/tasks/1/goal/joints/arm_j2", 0.3);
  EXPECT_NO_THROW(validateMissionAgainstRobot(parse(doc), robot()));
}

// --- errors found while reading the file -----------------------------------------------------

TEST_F(MissionTest, SyntaxErrorsGiveLineAndColumn) {
  const std::string path = (dir_ / "syntax.json").string();
  writeFile(path, "{\n  \"rnsplan\": 1,\n  \"name\": oops\n}\n");
  const std::string message = errorOf([&] { parseMissionFile(path); });
  EXPECT_EQ(message.rfind(path + ": line 3, column 11: invalid JSON: ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // The same place nlohmann itself names.
  std::string nlohmann_message;
  try {
    nlohmann_message = json::parse("{\n  \"rnsplan\": 1,\n  \"name\": oops\n}\n").dump();
  } catch (const json::parse_error& e) {
    nlohmann_message = e.what();
  }
  EXPECT_NE(nlohmann_message.find("line 3, column 11"), std::string::npos) << nlohmann_message;

  writeFile(path, "{\"rnsplan\": 1,\n\"name\": \"x\",");
  EXPECT_NE(errorOf([&] { parseMissionFile(path); }).find(path + ": line 2, column 13: invalid JSON: "),
            std::string::npos);
  writeFile(path, "");
  EXPECT_NE(errorOf([&] { parseMissionFile(path); }).find(path + ": line 1, column 1: invalid JSON: "),
            std::string::npos);
}

TEST_F(MissionTest, DuplicateKeysAreRejected) {
  const std::string path = (dir_ / "duplicate.json").string();
  writeFile(path, R"({"rnsplan": 1, "name": "d", "robot": {"urdf": "tiny.urdf", "urdf": "other.urdf"},
                      "tasks": []})");
  EXPECT_EQ(errorOf([&] { parseMissionFile(path); }),
            path + ": /robot/urdf: duplicate key \"urdf\" (each key may appear once)");
  writeFile(path, R"({"rnsplan": 1, "name": "d", "robot": {"urdf": "tiny.urdf"},
                      "tasks": [{"name": "a", "goal": {"joints": {"arm_j1": 0}}},
                                {"name": "b", "goal": {"joints": {"arm_j1": 0, "arm_j1": 1}}}]})");
  EXPECT_EQ(errorOf([&] { parseMissionFile(path); }),
            path + ": /tasks/1/goal/joints/arm_j1: duplicate key \"arm_j1\" (each key may appear once)");
}

TEST_F(MissionTest, OverflowingNumbersAreNotFinite) {
  // JSON has no NaN or inf literal, but 1e999 does not fit a double (nlohmann throws
  // out_of_range while parsing); the message still names the value's pointer.
  const std::string path = (dir_ / "overflow.json").string();
  const std::string text = json::parse(kMinimalMission).dump();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {", \"output\": {\"dt\": 1e999}", "/output/dt"},
      {", \"start\": {\"base_pose\": {\"xyz\": [0, -1e999, 0]}}", "/start/base_pose/xyz/1"},
      {", \"start\": {\"joints\": {\"arm_j1\": 1e400}}", "/start/joints/arm_j1"},
  };
  for (const auto& [insert, pointer] : cases) {
    writeFile(path, std::string(text).insert(text.size() - 1, insert));
    const std::string message = errorOf([&] { parseMissionFile(path); });
    EXPECT_EQ(message.rfind(path + ": " + pointer + ": expected a finite number", 0), 0u) << message;
    EXPECT_NE(message.find("too large for a double"), std::string::npos) << message;
  }
}

TEST_F(MissionTest, MissingOrUnreadableMissionFile) {
  const std::string missing = (dir_ / "absent.json").string();
  EXPECT_EQ(errorOf([&] { parseMissionFile(missing); }), missing + ": cannot read the mission file: no such file (check the path)");
  EXPECT_NE(errorOf([&] { parseMissionFile(dir_.string()); }).find("is a folder"), std::string::npos);
}

TEST_F(MissionTest, ParsesAFileWrittenToDisk) {
  const std::string path = (dir_ / "good.json").string();
  writeFile(path, kGoodMission);
  const Mission m = parseMissionFile(path);
  EXPECT_EQ(m.source, path);
  EXPECT_EQ(m.name, "tiny-reach");
}

// --- the parser and share/mission.schema.json agree ----------------------------------------

struct SchemaCase {
  const char* label;
  std::function<void(json&)> edit;
};

TEST_F(MissionTest, ParserAndSchemaAgree) {
  const auto none = [](json&) {};
  // Accepted by both.
  const std::vector<SchemaCase> good_cases = {
      {"every section", none},
      {"integral float seed", [](json& d) { set(d, "/planner/seed", 3.0); }},
      {"format version 1.0", [](json& d) { set(d, "/rnsplan", 1.0); }},
      {"schema reference", [](json& d) { set(d, "/$schema", "../share/mission.schema.json"); }},
      {"empty sections", [](json& d) {
         for (const char* key : {"start", "reaction", "limits", "planner", "output", "expect"}) d[key] = json::object();
         d["robot"].erase("reaction_wheels");
         d["environment"] = json::array();
       }},
      {"wheels only", [](json& d) { set(d, "/reaction/wheels", "only"); }},
      {"velocity scale exactly 1", [](json& d) { set(d, "/limits/joint_velocity_scale", 1); }},
      {"zero padding and zero expectations", [](json& d) {
         set(d, "/robot/padding_m", 0);
         set(d, "/expect/clearance_m_min", 0);
       }},
      {"largest seed", [](json& d) { set(d, "/planner/seed", 4294967295ull); }},
      {"locked joints", [](json& d) { set(d, "/robot/locked_joints", {{"arm_j7", 0.5}}); }},
  };
  // Rejected by both.
  const std::vector<SchemaCase> bad_cases = {
      {"unknown root key", [](json& d) { set(d, "/nmae", "x"); }},
      {"unknown nested key", [](json& d) { set(d, "/tasks/0/tolerance/position", 0.1); }},
      {"unknown pose key", [](json& d) { set(d, "/start/base_pose/quat", {1, 0, 0, 0}); }},
      {"version 2", [](json& d) { set(d, "/rnsplan", 2); }},
      {"version true", [](json& d) { set(d, "/rnsplan", true); }},
      {"missing name", [](json& d) { d.erase("name"); }},
      {"missing robot", [](json& d) { d.erase("robot"); }},
      {"missing tasks", [](json& d) { d.erase("tasks"); }},
      {"empty tasks", [](json& d) { set(d, "/tasks", json::array()); }},
      {"missing goal", [](json& d) { erase(d, "/tasks/0", "goal"); }},
      {"goal with both kinds", [](json& d) { set(d, "/tasks/1/goal/link", "arm_ee"); }},
      {"goal with neither kind", [](json& d) { set(d, "/tasks/1/goal", json::object()); }},
      {"empty joint goal", [](json& d) { set(d, "/tasks/1/goal/joints", json::object()); }},
      {"string joint value", [](json& d) { set(d, "/start/joints/arm_j1", "0.5"); }},
      {"string locked joint value", [](json& d) { set(d, "/robot/locked_joints", {{"arm_j7", "0.5"}}); }},
      {"rpy of 2", [](json& d) { set(d, "/tasks/0/goal/rpy", {0, 1}); }},
      {"negative tolerance", [](json& d) { set(d, "/tasks/0/tolerance/position_m", -0.1); }},
      {"zero tolerance", [](json& d) { set(d, "/tasks/1/tolerance/joint_rad", 0); }},
      {"negative padding", [](json& d) { set(d, "/robot/padding_m", -1); }},
      {"zero dt", [](json& d) { set(d, "/output/dt", 0); }},
      {"bad wheel mode", [](json& d) { set(d, "/reaction/wheels", "on"); }},
      {"assist without wheels", [](json& d) { d["robot"].erase("reaction_wheels"); }},
      {"only with empty wheels", [](json& d) {
         set(d, "/reaction/wheels", "only");
         set(d, "/robot/reaction_wheels", json::array());
       }},
      {"repeated wheel", [](json& d) { set(d, "/robot/reaction_wheels", {"rw1", "rw1"}); }},
      {"empty compensators", [](json& d) { set(d, "/reaction/compensators", json::array()); }},
      {"bad algorithm", [](json& d) { set(d, "/planner/algorithm", "prm"); }},
      {"negative seed", [](json& d) { set(d, "/planner/seed", -1); }},
      {"fractional seed", [](json& d) { set(d, "/planner/seed", 0.5); }},
      {"seed above 32 bits", [](json& d) { set(d, "/planner/seed", 4294967296ull); }},
      {"zero propagations", [](json& d) { set(d, "/planner/max_propagations", 0); }},
      {"zero time limit", [](json& d) { set(d, "/planner/time_limit_s", 0); }},
      {"velocity scale 0", [](json& d) { set(d, "/limits/joint_velocity_scale", 0); }},
      {"velocity scale 1.01", [](json& d) { set(d, "/limits/joint_velocity_scale", 1.01); }},
      {"negative acceleration", [](json& d) { set(d, "/limits/joint_acceleration_rad_s2", -2); }},
      {"two shapes", [](json& d) { set(d, "/environment/1/box", {1, 1, 1}); }},
      {"no shape", [](json& d) { erase(d, "/environment/1", "sphere"); }},
      {"zero sphere", [](json& d) { set(d, "/environment/1/sphere", 0); }},
      {"cylinder without radius", [](json& d) { erase(d, "/environment/2/cylinder", "radius"); }},
      {"mesh without file", [](json& d) { erase(d, "/environment/3/mesh", "file"); }},
      {"obstacle without name", [](json& d) { erase(d, "/environment/0", "name"); }},
      {"disabled collision single", [](json& d) { set(d, "/robot/disabled_collisions/0", {"base"}); }},
      {"expect solved as string", [](json& d) { set(d, "/expect/solved", "true"); }},
      {"negative expectation", [](json& d) { set(d, "/expect/duration_s_max", -1); }},
      {"unknown expectation", [](json& d) { set(d, "/expect/solve", true); }},
      {"name with space", [](json& d) { set(d, "/name", "my mission"); }},
      {"empty task name", [](json& d) { set(d, "/tasks/0/name", ""); }},
      {"description not a string", [](json& d) { set(d, "/description", 3); }},
  };
  // What a JSON Schema cannot say: the schema accepts these, the parser must reject them.
  const std::vector<SchemaCase> parser_only_cases = {
      {"duplicate task names", [](json& d) { set(d, "/tasks/1/name", "pre-grasp"); }},
      {"duplicate obstacle names", [](json& d) { set(d, "/environment/1/name", "target"); }},
      {"missing URDF file", [](json& d) { set(d, "/robot/urdf", "missing.urdf"); }},
  };

  struct Written {
    std::string label, path;
    bool valid;
    bool parser_only;
  };
  std::vector<Written> written;
  const auto write = [&](const std::vector<SchemaCase>& cases, bool valid, bool parser_only) {
    for (const SchemaCase& c : cases) {
      json doc = good();
      c.edit(doc);
      const std::string path = (dir_ / ("schema_case_" + std::to_string(written.size()) + ".json")).string();
      writeFile(path, doc.dump(2));
      written.push_back({c.label, path, valid, parser_only});
    }
  };
  write(good_cases, true, false);
  write(bad_cases, false, false);
  write(parser_only_cases, false, true);

  std::vector<std::string> paths;
  for (const Written& w : written) paths.push_back(w.path);
  const std::map<std::string, std::string> verdicts = schemaVerdicts(paths);
  ASSERT_EQ(verdicts.size(), written.size());

  for (const Written& w : written) {
    SCOPED_TRACE(w.label);
    const std::string& schema = verdicts.at(w.path);
    const bool schema_valid = schema == "valid";
    std::string parser_message;
    try {
      parseMissionFile(w.path);
    } catch (const InputError& e) {
      parser_message = e.what();
    }
    const bool parser_valid = parser_message.empty();
    EXPECT_EQ(parser_valid, w.valid) << "parser: " << (parser_valid ? "accepted" : parser_message);
    EXPECT_EQ(schema_valid, w.parser_only || w.valid) << "schema: " << schema;
  }
}

// Every mission in the repository is valid for the schema, the parser and its robot.
TEST(RepositoryMissions, PassSchemaParserAndRobotChecks) {
  const fs::path folder = fs::path(RNSPLAN_SOURCE_DIR) / "missions";
  std::vector<std::string> files;
  if (fs::is_directory(folder))
    for (const auto& entry : fs::recursive_directory_iterator(folder))
      if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  // The repository ships 18 missions (missions/, missions/scaling/, missions/digital-twin/): a
  // missing folder or a lost file fails here instead of checking nothing.
  EXPECT_GE(files.size(), 18u) << folder;
  const std::map<std::string, std::string> verdicts = schemaVerdicts(files);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const auto verdict = verdicts.find(file);
    ASSERT_NE(verdict, verdicts.end());
    EXPECT_EQ(verdict->second, "valid");
    try {
      const Mission m = parseMissionFile(file);
      validateMissionAgainstRobot(m, loadUrdfFile(m.robot.urdf_path));
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

}  // namespace
}  // namespace rnsplan
