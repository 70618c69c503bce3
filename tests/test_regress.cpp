// Tests of `rnsplan regress` (src/cli/regress.cpp) through the built executable: verdicts and exit
// codes on small mission folders written into a temporary directory (copies of
// missions/planar3-reach.json with an absolute URDF path and a changed expect block), the JUnit
// XML, skipping of non-mission JSON, and that -j 2 gives the verdicts and trajectories of -j 1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::CliRun;
using test::runCli;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

class Regress : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("rnsplan_regress_" + test + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A copy of missions/planar3-reach.json (solves in well under a second) named `name`, written
  // to dir_/file, with `expect` replaced when given.
  fs::path writeMission(const std::string& file, const std::string& name, const json& expect = nullptr) const {
    json m = json::parse(readFile(fs::path(RNSPLAN_SOURCE_DIR) / "missions" / "planar3-reach.json"));
    m["name"] = name;
    m["robot"]["urdf"] = (fs::path(RNSPLAN_SOURCE_DIR) / "robots" / "planar3" / "planar3.urdf").string();
    if (!expect.is_null()) m["expect"] = expect;
    writeFile(dir_ / file, m.dump(2));
    return dir_ / file;
  }

  // "regress ARGS -o <temporary folder>": outputs stay out of the source tree.
  CliRun regress(const std::string& args, const std::string& out = "out") const {
    return runCli("regress " + args + " -o " + (dir_ / out).string());
  }

  fs::path dir_;
};

// The result column of each table row: mission name -> "PASS" or "FAIL ...".
std::map<std::string, std::string> verdicts(const std::string& table) {
  std::map<std::string, std::string> out;
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    const std::size_t pass = line.find("  PASS"), fail = line.find("  FAIL");
    const std::size_t at = std::min(pass, fail);
    if (at == std::string::npos || line.rfind("[", 0) == 0) continue;  // not a row; a progress line
    out[line.substr(0, line.find(' '))] = line.substr(at + 2);
  }
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Well-formedness of the XML that regress writes: one declaration, then properly nested
// elements with quoted attributes, and only the five predefined or numeric character references.
bool wellFormedXml(const std::string& xml, std::string& why) {
  std::vector<std::string> open;
  std::size_t i = 0;
  if (xml.rfind("<?xml ", 0) == 0) i = xml.find("?>") + 2;
  bool root_seen = false;
  while (i < xml.size()) {
    if (xml[i] == '&') {
      const std::size_t end = xml.find(';', i);
      const std::string ref = end == std::string::npos ? "" : xml.substr(i, end - i + 1);
      if (ref != "&amp;" && ref != "&lt;" && ref != "&gt;" && ref != "&quot;" && ref != "&apos;" &&
          ref.rfind("&#", 0) != 0)
        return why = "bad reference at " + std::to_string(i), false;
      i = end + 1;
      continue;
    }
    if (xml[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(xml[i])))
        return why = "text outside the root element at " + std::to_string(i), false;
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    for (char quote = 0; end < xml.size() && (quote || xml[end] != '>'); ++end) {
      if (quote && xml[end] == quote) quote = 0;
      else if (!quote && (xml[end] == '"' || xml[end] == '\'')) quote = xml[end];
      else if (xml[end] == '<') return why = "'<' inside a tag at " + std::to_string(end), false;
    }
    if (end >= xml.size()) return why = "unterminated tag at " + std::to_string(i), false;
    const std::string tag = xml.substr(i + 1, end - i - 1);
    const std::string name = tag.substr(tag[0] == '/', tag.find_first_of(" \t\n/", 1) - (tag[0] == '/'));
    if (tag[0] == '/') {
      if (open.empty() || open.back() != name) return why = "mismatched </" + name + ">", false;
      open.pop_back();
    } else {
      if (open.empty() && root_seen) return why = "a second root element <" + name + ">", false;
      root_seen = true;
      if (tag.back() != '/') open.push_back(name);
    }
    i = end + 1;
  }
  if (!open.empty()) return why = "<" + open.back() + "> not closed", false;
  return root_seen || (why = "no root element", false);
}

TEST_F(Regress, PassingMissionExitsZeroAndSaysPass) {
  writeMission("suite/reach.json", "reach-ok");
  const CliRun r = regress((dir_ / "suite").string());
  EXPECT_EQ(r.exit_code, 0) << r.output();
  EXPECT_EQ(verdicts(r.output())["reach-ok"], "PASS") << r.output();
  EXPECT_NE(r.output().find("1 mission: 1 passed, 0 failed"), std::string::npos) << r.output();
}

// --time-limit reaches every child plan: the same mission passes with a cap the plan accepts and
// fails with one that `plan --time-limit` refuses (below its 1 ms minimum).
TEST_F(Regress, TimeLimitIsPassedToEveryPlan) {
  const fs::path path = writeMission("capped.json", "capped", json{{"solved", true}});
  const CliRun lifted = regress(path.string() + " --time-limit 600", "out1");
  ASSERT_EQ(lifted.exit_code, 0) << lifted.output();
  EXPECT_EQ(verdicts(lifted.out)["capped"], "PASS") << lifted.out;
  const CliRun refused = regress(path.string() + " --time-limit 1e-6", "out2");
  EXPECT_EQ(refused.exit_code, 1) << refused.output();
  EXPECT_EQ(verdicts(refused.out)["capped"].rfind("FAIL invalid", 0), 0u) << refused.out;
}

TEST_F(Regress, UnmeetableExpectationFailsAndIsNamed) {
  writeMission("suite/reach.json", "reach-too-close", json{{"solved", true}, {"clearance_m_min", 100}});
  const CliRun r = regress((dir_ / "suite").string());
  EXPECT_EQ(r.exit_code, 1) << r.output();
  const std::string verdict = verdicts(r.output())["reach-too-close"];
  EXPECT_EQ(verdict.rfind("FAIL clearance_m_min: ", 0), 0u) << r.output();
  EXPECT_NE(verdict.find(" < 100"), std::string::npos) << r.output();
}

TEST_F(Regress, JUnitXmlHasOneTestcasePerMissionAndAFailure) {
  writeMission("suite/a-pass.json", "reach-ok");
  writeMission("suite/b-fail.json", "reach-quick", json{{"duration_s_max", 0.5}});
  const fs::path xml_file = dir_ / "junit.xml";
  const CliRun r = regress((dir_ / "suite").string() + " --junit " + xml_file.string());
  EXPECT_EQ(r.exit_code, 1) << r.output();
  const std::string xml = readFile(xml_file);
  std::string why;
  EXPECT_TRUE(wellFormedXml(xml, why)) << why << "\n" << xml;
  EXPECT_NE(xml.find("<testsuite name=\"rnsplan-regress\""), std::string::npos) << xml;
  EXPECT_EQ(count(xml, "<testcase "), 2u) << xml;
  EXPECT_EQ(count(xml, "<failure "), 1u) << xml;
  EXPECT_EQ(count(xml, "<error "), 0u) << xml;
  EXPECT_NE(xml.find("name=\"reach-quick\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("message=\"duration_s_max: "), std::string::npos) << xml;
  EXPECT_NE(xml.find("classname=\"" + (dir_ / "suite").generic_string() + "\""), std::string::npos) << xml;
}

TEST_F(Regress, InvalidMissionIsAnErrorInTheSuite) {
  writeMission("suite/a-pass.json", "reach-ok");
  json bad = json::parse(readFile(writeMission("suite/b-bad.json", "reach-bad")));
  bad["tasks"][0]["goal"]["link"] = "no_such_link";
  writeFile(dir_ / "suite" / "b-bad.json", bad.dump(2));
  const fs::path xml_file = dir_ / "junit.xml";
  const CliRun r = regress((dir_ / "suite").string() + " --junit " + xml_file.string());
  EXPECT_EQ(r.exit_code, 1) << r.output();
  EXPECT_EQ(verdicts(r.output())["reach-ok"], "PASS") << r.output();
  EXPECT_NE(verdicts(r.output())["reach-bad"].find("invalid: "), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("no_such_link"), std::string::npos) << r.output();
  const std::string xml = readFile(xml_file);
  std::string why;
  EXPECT_TRUE(wellFormedXml(xml, why)) << why << "\n" << xml;
  EXPECT_EQ(count(xml, "<error "), 1u) << xml;
}

TEST_F(Regress, NonMissionJsonInAFolderIsSkipped) {
  writeMission("suite/reach.json", "reach-ok");
  writeFile(dir_ / "suite" / "nested" / "settings.json", R"({"editor": {"tab": 2}})");
  writeFile(dir_ / "suite" / "list.json", "[1, 2, 3]");
  writeFile(dir_ / "suite" / "notes.txt", "not JSON at all");
  const CliRun r = regress((dir_ / "suite").string());
  EXPECT_EQ(r.exit_code, 0) << r.output();
  EXPECT_EQ(verdicts(r.output()).size(), 1u) << r.output();
  EXPECT_NE(r.output().find("1 mission: 1 passed"), std::string::npos) << r.output();
}

TEST_F(Regress, BadPathsAreInvalidInput) {
  const CliRun missing = regress((dir_ / "no-such-folder").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output();
  EXPECT_NE(missing.output().find("no such file or folder"), std::string::npos) << missing.output();

  writeFile(dir_ / "empty" / "settings.json", R"({"editor": 1})");
  const CliRun empty = regress((dir_ / "empty").string());
  EXPECT_EQ(empty.exit_code, 2) << empty.output();
  EXPECT_NE(empty.output().find("no mission files"), std::string::npos) << empty.output();

  const CliRun not_mission = regress((dir_ / "empty" / "settings.json").string());
  EXPECT_EQ(not_mission.exit_code, 2) << not_mission.output();
  EXPECT_NE(not_mission.output().find("not a mission file"), std::string::npos) << not_mission.output();
}

TEST_F(Regress, ParallelRunsGiveTheSameVerdictsAndTrajectories) {
  writeMission("suite/a.json", "reach-a");
  writeMission("suite/b.json", "reach-b", json{{"clearance_m_min", 100}});
  json seeded = json::parse(readFile(writeMission("suite/c.json", "reach-c")));
  seeded["planner"]["seed"] = 7;
  writeFile(dir_ / "suite" / "c.json", seeded.dump(2));
  const CliRun serial = regress((dir_ / "suite").string() + " -j 1", "out1");
  const CliRun parallel = regress((dir_ / "suite").string() + " -j 2", "out2");
  EXPECT_EQ(serial.exit_code, 1) << serial.output();
  EXPECT_EQ(parallel.exit_code, serial.exit_code) << parallel.output();
  const auto v1 = verdicts(serial.output()), v2 = verdicts(parallel.output());
  EXPECT_EQ(v1.size(), 3u) << serial.output();
  EXPECT_EQ(v1, v2) << serial.output() << "\n" << parallel.output();
  for (const char* m : {"a", "b", "c"}) {
    SCOPED_TRACE(m);
    const std::string csv = readFile(dir_ / "out1" / m / "trajectory.csv");
    EXPECT_FALSE(csv.empty());
    EXPECT_EQ(csv, readFile(dir_ / "out2" / m / "trajectory.csv"));
  }
}

}  // namespace
}  // namespace rnsplan
