// Hostile and extreme input (issue 17, items 1-3 and 8): every input is generated here, in a
// temporary folder, and refused with exit 2 and one message whose first line names the file and
// the place, with no output file left; the library functions behind each refusal are tested
// directly too. Classes: URDF values urdfdom drops, URDF and mission numbers beyond the limits
// (src/model/limits.hpp), simulate's options and CSV values, deep JSON nesting, long URDF chains,
// degenerate STL meshes, inputs that are not regular files, 100 000 names, a trajectory too
// large to write, and lenient parsing (regress over what it cannot read included). The output
// side (items 4-6) is in test_hostile_output.cpp.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "collision/stl_mesh.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "model/srdf.hpp"
#include "model/urdf_loader.hpp"
#include "trajectory/csv_reader.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::CliRun;
using test::runCli;

const std::string kSource = RNSPLAN_SOURCE_DIR;
// Peak memory of one refused run (getrusage of the child): far above what validation needs
// (the too-large trajectory peaks at 20 MB in Release). AddressSanitizer adds its shadow memory
// and a quarantine of freed blocks (up to 256 MB by default), which grow with the run's length:
// 634 MB were measured for a 20-minute run, so its builds allow 2 GB, still far below the
// gigabytes of a runaway.
#if defined(__SANITIZE_ADDRESS__)
constexpr long kPeakMemoryKb = 2048 * 1024;
#else
constexpr long kPeakMemoryKb = 500 * 1024;
#endif

// The message of the InputError that `f` throws, or "no InputError".
template <typename F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

const std::string kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";

// A two-body robot: base, revolute joint j1 (origin `origin`, velocity limit `velocity`) and link
// "a" whose contents are `link_a`.
std::string twoBodyUrdf(const std::string& link_a, const std::string& origin = "0 0 0",
                        const std::string& velocity = "1") {
  return "<robot name=\"r\"><link name=\"base\">" + kInertial +
         "</link><joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><origin xyz=\"" +
         origin + "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"" + velocity +
         "\"/></joint><link name=\"a\">" + (link_a.empty() ? kInertial : link_a) + "</link></robot>";
}


std::string collision(const std::string& geometry) {
  return kInertial + "<collision><geometry>" + geometry + "</geometry></collision>";
}

// Binary STL of the given triangles (9 floats each).
std::string binaryStl(const std::vector<std::vector<float>>& triangles) {
  std::string data(80, ' ');
  const auto count = static_cast<std::uint32_t>(triangles.size());
  for (int b = 0; b < 4; ++b) data += static_cast<char>((count >> (8 * b)) & 0xFF);
  for (const std::vector<float>& t : triangles) {
    data += std::string(12, '\0');  // normal
    for (const float f : t) data.append(reinterpret_cast<const char*>(&f), sizeof f);
    data += std::string(2, '\0');  // attribute byte count
  }
  return data;
}

class Hostile : public ::testing::Test {
 protected:
  Hostile() : dir_(folderName()) {}

  // hostile_<test name>, '/' of parametrized names replaced.
  static std::string folderName() {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : name)
      if (c == '/') c = '_';
    return "hostile_" + name;
  }

  // missions/planar3-reach.json with an absolute URDF path, `patch` applied (RFC 6902 ops).
  std::string mission(const json& patch = json::array(), const std::string& file = "mission.json") const {
    std::ifstream in(kSource + "/missions/planar3-reach.json");
    json m = json::parse(in);
    m["robot"]["urdf"] = kSource + "/robots/planar3/planar3.urdf";
    return dir_.file(file, m.patch(patch).dump(2));
  }

  // `plan ARGS -o <out>` refused with exit 2 whose first line starts with `first`, and no file in
  // <out>; peak memory below kPeakMemoryKb. Returns the run.
  CliRun expectRefusedPlan(const std::string& args, const std::string& first) const {
    const fs::path out = dir_.path() / "out";
    const CliRun r = runCli("plan " + args + " -o " + out.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.output();
    EXPECT_EQ(test::firstLine(r.err).rfind(first, 0), 0u) << "expected: " << first << "\ngot: " << r.err;
    EXPECT_LT(r.peak_rss_kb, kPeakMemoryKb);
    std::error_code ec;
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out, ec)) << "plan left files in " << out;
    return r;
  }

  // `ARGS` (check, inspect, simulate: they write no files) refused with exit 2, first line `first`.
  void expectRefused(const std::string& args, const std::string& first) const {
    const CliRun r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << r.output();
    EXPECT_EQ(test::firstLine(r.err).rfind(first, 0), 0u) << "expected: " << first << "\ngot: " << r.err;
    EXPECT_LT(r.peak_rss_kb, kPeakMemoryKb);
    EXPECT_EQ(r.out, "");
  }

  // A planar3 CSV: header, then one row per entry of `rows` (t and the three q; dq zero).
  std::string csv(const std::vector<std::vector<std::string>>& rows, const std::string& prefix = "") const {
    std::string text = prefix + "t,q.arm_j1,q.arm_j2,q.arm_j3,dq.arm_j1,dq.arm_j2,dq.arm_j3\n";
    for (const auto& row : rows) text += row[0] + "," + row[1] + "," + row[2] + "," + row[3] + ",0,0,0\n";
    return dir_.file("trajectory.csv", text);
  }

  test::TempDir dir_;
};

// ---- 1. URDF values that urdfdom drops, and values beyond the limits -----------------------------

struct UrdfCase {
  const char* name;
  std::string urdf;
  std::string message;  // the start of the message after "t.urdf: "
};

void PrintTo(const UrdfCase& c, std::ostream* os) { *os << c.name; }

class HostileUrdf : public ::testing::TestWithParam<UrdfCase> {};

TEST_P(HostileUrdf, IsRefusedNamingTheElement) {
  const std::string e = inputError([] { loadUrdfString(GetParam().urdf, "t.urdf"); });
  EXPECT_EQ(e.rfind("t.urdf: " + GetParam().message, 0), 0u) << e;
}

const std::string kDropped = "urdfdom cannot read it (";
INSTANTIATE_TEST_SUITE_P(
    Values, HostileUrdf,
    ::testing::Values(
        UrdfCase{"MassNan", twoBodyUrdf("<inertial><mass value=\"nan\"/></inertial>"), "link \"a\": " + kDropped + "Inertial: mass [nan]"},
        UrdfCase{"MassInf", twoBodyUrdf("<inertial><mass value=\"inf\"/></inertial>"), "link \"a\": " + kDropped},
        UrdfCase{"MassWord", twoBodyUrdf("<inertial><mass value=\"heavy\"/></inertial>"), "link \"a\": " + kDropped},
        UrdfCase{"BoxNan", twoBodyUrdf(collision("<box size=\"nan 1 1\"/>")), "link \"a\": " + kDropped},
        UrdfCase{"CylinderInf", twoBodyUrdf(collision("<cylinder radius=\"inf\" length=\"1\"/>")), "link \"a\": " + kDropped},
        UrdfCase{"EmptyGeometry", twoBodyUrdf(collision("")), "link \"a\": " + kDropped + "Geometry tag contains no child"},
        UrdfCase{"MeshScaleNan", twoBodyUrdf(collision("<mesh filename=\"m.stl\" scale=\"nan 1 1\"/>")), "link \"a\": " + kDropped},
        UrdfCase{"MeshScaleNegative", twoBodyUrdf(collision("<mesh filename=\"m.stl\" scale=\"-1 1 1\"/>")),
                 "link \"a\" <collision> <mesh scale>: -1 is outside the allowed range, [1e-06, 10000]"},
        UrdfCase{"MeshScaleZero", twoBodyUrdf(collision("<mesh filename=\"m.stl\" scale=\"1 0 1\"/>")),
                 "link \"a\" <collision> <mesh scale>: 0 is outside"},
        UrdfCase{"BoxHuge", twoBodyUrdf(collision("<box size=\"1 1 1e160\"/>")),
                 "link \"a\" <collision> <box size>: 1e+160 m is outside the allowed range, [1e-06, 10000] m"},
        UrdfCase{"SphereTiny", twoBodyUrdf(collision("<sphere radius=\"1e-300\"/>")), "link \"a\" <collision> <sphere radius>: 1e-300 m"},
        UrdfCase{"JointOriginHuge", twoBodyUrdf("", "1e300 0 0"), "joint \"j1\" <origin> xyz: 1e+300 m is outside"},
        UrdfCase{"VelocityTiny", twoBodyUrdf("", "0 0 0", "1e-300"), "joint \"j1\" <limit velocity>: 1e-300 rad/s"},
        UrdfCase{"VelocitySlow", twoBodyUrdf("", "0 0 0", "1e-6"), "joint \"j1\" <limit velocity>: 1e-06 rad/s"},
        UrdfCase{"LimitsPrintedShort",
                 "<robot name=\"r\"><link name=\"base\">" + kInertial +
                     "</link><joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><axis "
                     "xyz=\"0 0 1\"/><limit lower=\"1e308\" upper=\"0\" effort=\"1\" velocity=\"1\"/></joint><link "
                     "name=\"a\">" + kInertial + "</link></robot>",
                 "joint \"j1\" <limit>: lower (1e+308) is above upper (0)"},
        UrdfCase{"JsonIsNotAUrdf", "{\"rnsplan\": 1}", "not a URDF: expected XML with a <robot> root element"},
        UrdfCase{"PasswdIsNotAUrdf", "root:x:0:0:root:/root:/bin/bash\n", "not a URDF: expected XML with a <robot> root"},
        UrdfCase{"OtherRootElement", "<launch/>", "not a URDF: expected a <robot> root element, found <launch>"}),
    [](const ::testing::TestParamInfo<UrdfCase>& info) { return info.param.name; });

TEST_F(Hostile, UrdfWithADroppedMassIsRefusedByTheCli) {
  const std::string urdf = dir_.file("r.urdf", twoBodyUrdf("<inertial><mass value=\"nan\"/></inertial>"));
  expectRefused("inspect " + urdf, "error: " + urdf + ": link \"a\": urdfdom cannot read it (Inertial: mass [nan]");
}

TEST_F(Hostile, LongUrdfChainIsRefusedBeforeTheTreeWalk) {
  std::string urdf = "<robot name=\"chain\"><link name=\"l0\">" + kInertial + "</link>";
  for (int i = 1; i < 8000; ++i)
    urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) +
            "\"/><child link=\"l" + std::to_string(i) + "\"/></joint><link name=\"l" + std::to_string(i) + "\"/>";
  const std::string path = dir_.file("chain.urdf", urdf + "</robot>");
  expectRefused("inspect " + path, "error: " + path + ": 8000 links: rnsplan loads at most 1024");
}

// ---- 1. mission numbers beyond the limits ------------------------------------------------------

struct MissionCase {
  const char* name;
  const char* pointer;
  json value;
  std::string message;  // after "<file>: <pointer>: ", or after "<file>: <pointer>" when it starts with '/' 
};

void PrintTo(const MissionCase& c, std::ostream* os) { *os << c.name; }

class HostileMission : public Hostile, public ::testing::WithParamInterface<MissionCase> {};

TEST_P(HostileMission, IsRefusedWithTheRangeAndNoOutput) {
  const MissionCase& c = GetParam();
  const std::string path = mission(json::array({{{"op", "add"}, {"path", c.pointer}, {"value", c.value}}}));
  expectRefusedPlan(path, "error: " + path + ": " + c.pointer + (c.message[0] == '/' ? "" : ": ") + c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Bounds, HostileMission,
    ::testing::Values(
        MissionCase{"PaddingTiny", "/robot/padding_m", 1e-300, "1e-300 m is outside the allowed range, [0.0001, 1] m (0 or"},
        MissionCase{"PaddingPico", "/robot/padding_m", 1e-12, "1e-12 m is outside"},
        MissionCase{"DtHuge", "/output/dt", 1e300, "1e+300 s is outside the allowed range, [0.001, 10] s"},
        MissionCase{"DtTiny", "/output/dt", 1e-300, "1e-300 s is outside"},
        MissionCase{"DtTenMicroseconds", "/output/dt", 1e-5, "1e-05 s is outside"},
        MissionCase{"AccelerationTiny", "/limits/joint_acceleration_rad_s2", 1e-300,
                    "1e-300 rad/s^2 (m/s^2 for prismatic joints) is outside the allowed range, at least 0.0001"},
        MissionCase{"VelocityScaleTiny", "/limits/joint_velocity_scale", 1e-300, "1e-300 is outside"},
        MissionCase{"ScaledSpeedTooSlow", "/limits/joint_velocity_scale", 1e-4,
                    "0.0001 scales the velocity limit 0.5 of joint \"arm_j1\" to 5e-05; a scaled limit must be at least 0.0001"},
        MissionCase{"ObstacleHuge", "/environment/0/sphere", 1e160, "1e+160 m is outside the allowed range, [1e-06, 10000] m"},
        MissionCase{"BasePoseFar", "/start/base_pose", {{"xyz", {1e300, 0, 0}}}, "/xyz/0: 1e+300 m is outside"},
        MissionCase{"GoalAngleHuge", "/tasks/0/goal/rpy", {0, 0, 1e9}, "/2: 1e+09 rad is outside"},
        MissionCase{"JointHuge", "/start/joints/arm_j1", 1e300, "1e+300 rad (m for prismatic joints) is outside"}),
    [](const ::testing::TestParamInfo<MissionCase>& info) { return info.param.name; });

TEST_F(Hostile, LimitsAtTheirBoundsAreAccepted) {
  const std::string path = mission(json::array({{{"op", "replace"}, {"path", "/output/dt"}, {"value", 1e-3}},
                                                {{"op", "replace"}, {"path", "/robot/padding_m"}, {"value", 1e-4}},
                                                {{"op", "replace"}, {"path", "/limits/joint_acceleration_rad_s2"},
                                                 {"value", 1e-4}}}));
  const CliRun r = runCli("check " + path);
  EXPECT_EQ(r.exit_code, 0) << r.output();
  EXPECT_EQ(parseMissionFile(mission(json::array({{{"op", "replace"}, {"path", "/robot/padding_m"}, {"value", 0}}})))
                .robot.padding_m,
            0.0);
}

TEST_F(Hostile, TrajectoryTooLargeToWriteIsRefusedBeforeItsSamples) {
  // A 500th of the joint speeds at 1 kHz: 2.8e6 samples of 14 numbers (0.6 GB before the bound).
  const std::string path = mission(json::array({{{"op", "replace"}, {"path", "/limits/joint_velocity_scale"}, {"value", 2e-3}},
                                                {{"op", "replace"}, {"path", "/output/dt"}, {"value", 1e-3}}}));
  const CliRun r = expectRefusedPlan(path, "error: " + path + ": /output/dt: the plan lasts ");
  EXPECT_NE(r.err.find("numbers, more than the 2e+07 rnsplan writes (~0.4 GB of CSV); set output.dt to at least "),
            std::string::npos)
      << r.err;
}

// ---- 1. simulate: options and CSV values -------------------------------------------------------

TEST_F(Hostile, SimulateOptionsOutsideTheirRangeAreInvalid) {
  const std::string args = "simulate " + mission() + " " + csv({{"0", "0", "0", "0"}, {"0.1", "0", "0", "0"}});
  for (const std::string option : {"--step nan", "--step 1e-300", "--servo nan", "--servo 1e300"}) {
    SCOPED_TRACE(option);
    const std::size_t space = option.find(' ');
    expectRefused(args + " " + option,
                  option.substr(0, space) + ": " + option.substr(space + 1) + " is not a number in [");
  }
  expectRefused(args + " --step 0.01 --servo 500", "error: --servo: 500 rad/s at --step 0.01 s: w h = 5 must be at most 1");
}

TEST_F(Hostile, PlanTimeLimitMustBeAFiniteNumber) {
  expectRefusedPlan(mission() + " --time-limit nan", "--time-limit: nan is not a number in [0.001, 1e+06]");
}

TEST_F(Hostile, SimulateRefusesMoreStepsThanItsBound) {
  const std::string path = csv({{"0", "0", "0", "0"}, {"1e6", "0", "0", "0"}});
  expectRefused("simulate " + mission() + " " + path, "error: " + path + ": simulating it needs 1000000001 integrator steps");
}

TEST_F(Hostile, CsvValuesThatWouldReachFclAreRefused) {
  const std::vector<std::string> joints{"arm_j1", "arm_j2", "arm_j3"};
  const std::string header = "t,q.arm_j1,q.arm_j2,q.arm_j3,dq.arm_j1,dq.arm_j2,dq.arm_j3\n0,0,0,0,0,0,0\n";
  EXPECT_EQ(inputError([&] { parseTrajectoryCsv(header + "0.1,1e308,0,0,0,0,0\n", "c.csv", joints); }),
            "c.csv: line 3, column q.arm_j1: 1e+308 rad (m for prismatic joints) is outside the allowed range, "
            "[-10000, 10000] rad (m for prismatic joints) (beyond 1e4 sin and cos lose 12 digits of an angle)");
  EXPECT_EQ(inputError([&] { parseTrajectoryCsv(header + "0.1,0,0,0,0,1e300,0\n", "c.csv", joints); })
                .rfind("c.csv: line 3, column dq.arm_j2: 1e+300 rad/s", 0),
            0u);
  EXPECT_EQ(inputError([&] { parseTrajectoryCsv(header + "1e-300,0,0,0,0,0,0\n", "c.csv", joints); }),
            "c.csv: line 3, column t: t = 1e-300 s is only 1e-300 s after the previous row; samples must be at "
            "least 1e-06 s apart (the finest integrator step)");
  const std::string path = csv({{"0", "0", "0", "0"}, {"1e-300", "0", "0", "0"}});
  expectRefused("simulate " + mission() + " " + path, "error: " + path + ": line 3, column t: t = 1e-300 s");
}

// ---- 3. size: 100 000 obstacles and tasks (their names are checked by hashing) ----------------------

TEST_F(Hostile, HundredThousandNamesAreCheckedAndTheDuplicateNamesItsFirstUse) {
  constexpr int kCount = 100000;
  json obstacles = json::array(), tasks = json::array();
  for (int i = 0; i < kCount; ++i) {
    obstacles.push_back({{"name", "o" + std::to_string(i)}, {"sphere", 0.01}, {"pose", {{"xyz", {100.0 + i, 0, 0}}}}});
    tasks.push_back({{"name", "t" + std::to_string(i)}, {"goal", {{"joints", {{"arm_j1", 0.01 * (i % 2)}}}}},
                     {"tolerance", {{"joint_rad", 0.01}}}});
  }
  const std::string unique = mission(json::array({{{"op", "replace"}, {"path", "/environment"}, {"value", obstacles}},
                                                  {{"op", "replace"}, {"path", "/tasks"}, {"value", tasks}}}));
  const Mission m = parseMissionFile(unique);
  EXPECT_EQ(m.environment.size(), static_cast<std::size_t>(kCount));
  EXPECT_EQ(m.tasks.size(), static_cast<std::size_t>(kCount));
  obstacles.back()["name"] = "o0";
  tasks.back()["name"] = "t1";
  const std::string twice_obstacle =
      mission(json::array({{{"op", "replace"}, {"path", "/environment"}, {"value", obstacles}}}), "obstacle.json");
  EXPECT_EQ(inputError([&] { parseMissionFile(twice_obstacle); }),
            twice_obstacle + ": /environment/99999/name: obstacle name \"o0\" is already used by /environment/0; names "
                             "must be unique");
  const std::string twice_task = mission(json::array({{{"op", "replace"}, {"path", "/tasks"}, {"value", tasks}}}), "task.json");
  EXPECT_EQ(inputError([&] { parseMissionFile(twice_task); }),
            twice_task + ": /tasks/99999/name: task name \"t1\" is already used by /tasks/1; names must be unique");
}

// ---- 2. crashes: nesting, STL meshes -----------------------------------------------------------

TEST_F(Hostile, DeeplyNestedMissionIsRefusedBeforeParsing) {
  const std::string path = dir_.file("deep.json", std::string(70000, '[') + std::string(70000, ']'));
  expectRefusedPlan(path, "error: " + path + ": line 1, column 65: arrays and objects nested deeper than 64 levels");
  // regress lists it as invalid in its table instead of crashing.
  fs::create_directories(dir_.path() / "suite");
  fs::copy_file(path, dir_.path() / "suite" / "deep.json");
  const CliRun suite = runCli("regress " + (dir_.path() / "suite").string() + " -o " + (dir_.path() / "regress").string());
  EXPECT_EQ(suite.exit_code, 1) << suite.output();
  EXPECT_NE(suite.output().find("invalid: "), std::string::npos) << suite.output();
  // Brackets inside strings do not count.
  EXPECT_EQ(inputError([] { checkJsonText("{\"a\": \"" + std::string(100, '[') + "\"}", "s.json"); }), "no InputError");
}

// TinyXML parses recursively: 100 000 nested elements overflowed its stack (SIGSEGV) in the URDF
// loader and the SRDF reader alike.
TEST_F(Hostile, DeeplyNestedUrdfAndSrdfAreRefusedBeforeParsing) {
  std::string nested;
  for (int k = 0; k < 100000; ++k) nested += "<a>";
  for (int k = 0; k < 100000; ++k) nested += "</a>";
  const std::string urdf = dir_.file("deep.urdf", "<robot name=\"x\">\n" + nested + "</robot>");
  const CliRun inspect = runCli("inspect " + urdf);
  EXPECT_EQ(inspect.exit_code, 2) << inspect.output();
  EXPECT_EQ(inspect.err, "error: " + urdf + ": line 2, column 190: elements nested deeper than 64 levels (a URDF needs "
                                            "5, an SRDF 3)\n");
  EXPECT_EQ(inputError([&] { parseSrdf("<robot name=\"x\">" + nested + "</robot>", "deep.srdf"); }),
            "deep.srdf: line 1, column 206: elements nested deeper than 64 levels (a URDF needs 5, an SRDF 3)");
  // Comments, CDATA, declarations, quoted '>' and self-closed elements open no level.
  std::string flat = "<?xml version=\"1.0\"?><!DOCTYPE robot><robot name=\"a>b\">";
  for (int k = 0; k < 1000; ++k) flat += "<!-- <a> --><![CDATA[<a>]]><disable_collisions link1=\"a\" link2=\"b\"/>";
  EXPECT_EQ(inputError([&] { parseSrdf(flat + "</robot>", "flat.srdf"); }), "no InputError");
}

TEST_F(Hostile, DegenerateOrHugeStlMeshesAreRefused) {
  const std::string flat = dir_.file("line.stl", binaryStl({{0, 0, 0, 1, 1, 1, 2, 2, 2}, {0, 0, 0, 0, 0, 0, 1, 0, 0}}));
  EXPECT_EQ(inputError([&] { readStl(flat); }).rfind(flat + ": every triangle of the STL file has zero area", 0), 0u);
  const std::string huge = dir_.file("huge.stl", binaryStl({{0, 0, 0, 3e38f, 0, 0, 0, 1, 0}}));
  EXPECT_EQ(inputError([&] { readStl(huge); }).rfind(huge + ": the STL file has a vertex coordinate of 3e+38", 0), 0u);
  const std::string good = dir_.file("good.stl", binaryStl({{0, 0, 0, 1, 0, 0, 0, 1, 0}}));
  EXPECT_EQ(readStl(good).vertices.size(), 3u);
  // Through a mission obstacle, before FCL sees it.
  const std::string path = mission(json::array(
      {{{"op", "replace"}, {"path", "/environment/0"}, {"value", {{"name", "m"}, {"mesh", {{"file", "line.stl"}}}}}}}));
  expectRefusedPlan(path, "error: " + flat + ": ");
  const std::string scaled = mission(json::array({{{"op", "replace"}, {"path", "/environment/0"},
                                                   {"value", {{"name", "m"}, {"mesh", {{"file", "good.stl"}, {"scale", {1, 0, 1}}}}}}}}));
  expectRefusedPlan(scaled, "error: " + scaled + ": /environment/0/mesh/scale/1: 0 is outside");
}

// ---- 2. inputs that are not regular files ------------------------------------------------------

TEST_F(Hostile, InputsMustBeRegularFilesOfBoundedSize) {
  const std::string fifo = (dir_.path() / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  const std::string big = (dir_.path() / "big.json").string();
  std::ofstream(big).put('{');
  fs::resize_file(big, kMaxInputFileBytes + 1);  // sparse: no disk space used
  EXPECT_EQ(inputError([&] { readInputFile(fifo, "mission file"); }),
            fifo + ": not a regular file (a device, FIFO or socket); expected a mission file");
  EXPECT_EQ(inputError([&] { readInputFile(dir_.path().string(), "URDF file"); }),
            dir_.path().string() + ": is a folder; expected a URDF file");
  EXPECT_EQ(inputError([&] { readInputFile(big, "mission file"); }),
            big + ": the mission file has 67108865 bytes; rnsplan reads input files of at most 64 MiB");
  EXPECT_EQ(inputError([&] { readInputFile(fifo + ".none", "mesh file"); }),
            fifo + ".none: cannot read the mesh file: no such file (check the path)");

  expectRefusedPlan("/dev/zero", "error: /dev/zero: not a regular file (a device, FIFO or socket)");
  expectRefusedPlan(fifo, "error: " + fifo + ": not a regular file");
  expectRefusedPlan(big, "error: " + big + ": the mission file has 67108865 bytes");
  expectRefused("inspect /dev/urandom", "error: /dev/urandom: not a regular file");
  expectRefused("simulate " + mission() + " /dev/zero", "error: /dev/zero: not a regular file");
  expectRefused("simulate " + mission() + " " + fifo, "error: " + fifo + ": not a regular file");
  // A folder named as the URDF or a mesh in a mission: "is a folder", not "not found".
  fs::create_directories(dir_.path() / "robot.urdf");
  const std::string path = mission(json::array({{{"op", "replace"}, {"path", "/robot/urdf"}, {"value", "robot.urdf"}}}));
  expectRefusedPlan(path, "error: " + path + ": /robot/urdf: URDF file \"robot.urdf\" is a folder");
}

// ---- 8. lenient or misleading input ------------------------------------------------------------

TEST_F(Hostile, TrailingNulAfterTheMissionIsRefused) {
  std::ifstream in(mission());
  std::stringstream text;
  text << in.rdbuf();
  const std::string path = dir_.file("nul.json", text.str() + std::string(1, '\0'));
  expectRefusedPlan(path, "error: " + path + ": line ");
  EXPECT_NE(inputError([&] { parseMissionFile(path); }).find("contains a NUL byte"), std::string::npos);
}

TEST_F(Hostile, ByteOrderMarkIsAcceptedInCsvsAsInMissions) {
  const std::string bom = "\xEF\xBB\xBF";
  std::ifstream in(mission());
  std::stringstream text;
  text << in.rdbuf();
  const std::string path = dir_.file("bom.json", bom + text.str());
  const std::string trajectory = csv({{"0", "0", "0", "0"}, {"0.1", "0", "0", "0"}}, bom);
  // Read and simulated (exit 1: the motionless trajectory does not reach the task's goal).
  const CliRun r = runCli("simulate " + path + " " + trajectory);
  EXPECT_EQ(r.exit_code, 1) << r.output();
  EXPECT_NE(r.out.find("OUTSIDE the mission's limits: task \"fold-in\" position error"), std::string::npos) << r.out;
}

TEST_F(Hostile, JointGivenTwiceToInspectIsRefused) {
  expectRefused("inspect " + kSource + "/robots/planar3/planar3.urdf --q arm_j1=0.1,arm_j1=0.2",
                "error: --q: \"arm_j1=0.2\": joint \"arm_j1\" is given twice");
}

TEST_F(Hostile, RegressListsMissionsItCannotReadInsteadOfSkippingThem) {
  const fs::path suite = dir_.path() / "suite";
  fs::create_directories(suite / "locked");
  fs::copy_file(mission(), suite / "ok.json");
  const std::string fifo = (suite / "fifo.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  fs::create_symlink(dir_.path() / "none.json", suite / "dangling.json");
  fs::copy_file(mission(), suite / "locked" / "hidden.json");
  fs::permissions(suite / "locked", fs::perms::none);
  const CliRun r = runCli("regress " + suite.string() + " -o " + (dir_.path() / "regress").string());
  fs::permissions(suite / "locked", fs::perms::owner_all);
  EXPECT_EQ(r.exit_code, 1) << r.output();
  EXPECT_NE(r.out.find("FAIL invalid: " + fifo + ": not a regular file (a device, FIFO or socket)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("FAIL invalid: " + (suite / "dangling.json").string() + ": cannot read the mission file: no such file"),
            std::string::npos)
      << r.out;
  // Root reads every folder; anyone else is told about the one it cannot read.
  const std::string locked = "FAIL invalid: " + (suite / "locked").string() + ": cannot read the folder: Permission denied";
  EXPECT_EQ(r.out.find(locked) != std::string::npos, ::geteuid() != 0) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
}

TEST_F(Hostile, LongValuesAreShortenedInMessages) {
  const std::string path = mission(
      json::array({{{"op", "replace"}, {"path", "/reaction/wheels"}, {"value", std::string(100000, 'x')}}}));
  const CliRun r = runCli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 400);
}

}  // namespace
}  // namespace rnsplan
