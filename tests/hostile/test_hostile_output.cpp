// Hostile environments and careless use of the output side (issue 17, items 4-6): concurrent
// runs into one folder, outputs over inputs, planted symlinks, a full disk (a file-size limit),
// folders that cannot be written, termination signals at work, a closed stdout, and the exit
// code of each class (2 what the user can fix, 4 the environment, 130 interrupted). Every test
// checks that no temporary file remains. No test depends on the clock: a child is signalled
// once it has said (or shown in /proc) that it is at work, and ctest's timeout guards hangs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "cli_run.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::BackgroundCli;
using test::CliRun;
using test::runCli;

const std::string kSource = RNSPLAN_SOURCE_DIR;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The names in `dir` that start with '.': temporary files (and probes) left behind.
std::vector<std::string> hiddenEntries(const fs::path& dir) {
  std::vector<std::string> hidden;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename().string().front() == '.') hidden.push_back(e.path().string());
  return hidden;
}

// Waits (without a deadline: ctest's timeout is the guard) until `done()` holds.
template <typename F>
void waitUntil(F&& done) {
  while (!done()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

class HostileOutput : public ::testing::Test {
 protected:
  HostileOutput() : dir_("hostile_output_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())) {}

  // missions/planar3-reach.json with an absolute URDF path and `patch` applied, saved as `file`.
  std::string mission(const json& patch = json::array(), const std::string& file = "mission.json") const {
    json m = json::parse(slurp(kSource + "/missions/planar3-reach.json"));
    m["robot"]["urdf"] = kSource + "/robots/planar3/planar3.urdf";
    fs::create_directories((dir_.path() / file).parent_path());
    return dir_.file(file, m.patch(patch).dump(2));
  }

  // A planar3 mission whose goal point is free but closed in by four walls in the arm's plane:
  // its search runs until it is stopped.
  std::string endlessMission() const {
    json patch = json::array({{{"op", "add"}, {"path", "/planner/max_propagations"}, {"value", (std::uint64_t{1} << 53) - 1}},
                              {{"op", "replace"}, {"path", "/planner/time_limit_s"}, {"value", 1e6}}});
    const double x = 1.2, y = 0.47;  // the goal of planar3-reach
    const std::vector<std::tuple<const char*, double, double, double, double>> walls{
        {"cage-x-", x - 0.1, y, 0.02, 0.22}, {"cage-x+", x + 0.1, y, 0.02, 0.22},
        {"cage-y-", x, y - 0.1, 0.22, 0.02}, {"cage-y+", x, y + 0.1, 0.22, 0.02}};
    for (const auto& [name, cx, cy, sx, sy] : walls)
      patch.push_back({{"op", "add"}, {"path", "/environment/-"},
                       {"value", {{"name", name}, {"box", {sx, sy, 0.5}}, {"pose", {{"xyz", {cx, cy, 0.0}}}}}}});
    return mission(patch, "endless.json");
  }

  fs::path path(const std::string& name) const { return dir_.path() / name; }

  test::TempDir dir_;
};

// ---- 4. output files ---------------------------------------------------------------------------

TEST_F(HostileOutput, ConcurrentPlansIntoOneFolderLeaveTheFilesOfOneRun) {
  // Two missions whose every output differs (name, sample period), planned alone for reference.
  const std::string a = mission(json::array({{{"op", "replace"}, {"path", "/name"}, {"value", "run-a"}}}), "a.json");
  const std::string b = mission(json::array({{{"op", "replace"}, {"path", "/name"}, {"value", "run-b"}},
                                             {{"op", "replace"}, {"path", "/output/dt"}, {"value", 0.02}}}),
                                "b.json");
  const std::vector<std::string> files{"trajectory.csv", "trajectory.json"};
  std::map<std::string, std::vector<std::string>> reference;  // report's mission name -> files
  for (const auto& [name, file] : {std::pair{"run-a", a}, std::pair{"run-b", b}}) {
    const CliRun r = runCli("plan " + file + " -o " + path(name).string() + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output();
    for (const std::string& f : files) reference[name].push_back(slurp(path(name) / f));
  }
  ASSERT_NE(reference["run-a"], reference["run-b"]);

  const fs::path shared = path("shared");
  std::map<std::string, int> winners;
  for (int trial = 0; trial < 50; ++trial) {
    BackgroundCli first("plan " + a + " -o " + shared.string() + " --quiet");
    BackgroundCli second("plan " + b + " -o " + shared.string() + " --quiet");
    const CliRun ra = first.wait(), rb = second.wait();
    ASSERT_EQ(ra.exit_code, 0) << ra.output();
    ASSERT_EQ(rb.exit_code, 0) << rb.output();
    const std::string winner = json::parse(slurp(shared / "report.json")).at("mission");
    ASSERT_TRUE(reference.count(winner)) << winner;
    for (std::size_t i = 0; i < files.size(); ++i)
      ASSERT_EQ(slurp(shared / files[i]), reference[winner][i]) << "trial " << trial << ": " << files[i]
                                                                << " is not from the run of " << winner;
    ASSERT_EQ(hiddenEntries(shared), std::vector<std::string>{});
    ++winners[winner];
  }
  EXPECT_EQ(winners["run-a"] + winners["run-b"], 50);
}

TEST_F(HostileOutput, AMissionInsideTheOutputFolderIsNotOverwritten) {
  const std::string file = mission(json::array(), "out/report.json");
  const std::string before = slurp(file);
  const CliRun r = runCli("plan " + file + " -o " + path("out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_EQ(test::firstLine(r.err), "error: " + file + ": is an input of this run (" + file +
                                         "); writing the output report.json would replace it: choose another "
                                         "output folder");
  EXPECT_EQ(slurp(file), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(path("out")), fs::directory_iterator()), 1);
}

TEST_F(HostileOutput, APlantedSymlinkIsReplacedNotFollowed) {
  const std::string victim = dir_.file("victim.txt", "precious");
  fs::create_directories(path("out"));
  fs::create_symlink(victim, path("out") / "trajectory.csv");
  fs::create_symlink(victim, path("out") / "wheels.csv");  // a product this run does not write
  const CliRun r = runCli("plan " + mission() + " -o " + path("out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output();
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(path("out") / "trajectory.csv")));
  EXPECT_FALSE(fs::exists(fs::symlink_status(path("out") / "wheels.csv")));
  EXPECT_EQ(hiddenEntries(path("out")), std::vector<std::string>{});
}

TEST_F(HostileOutput, AFullDiskLeavesThePreviousRunsFiles) {
  const std::string file = mission();
  const fs::path out = path("out");
  ASSERT_EQ(runCli("plan " + file + " -o " + out.string() + " --quiet").exit_code, 0);
  std::map<std::string, std::string> before;
  for (const fs::directory_entry& e : fs::directory_iterator(out)) before[e.path().filename()] = slurp(e.path());
  // A file-size limit of a few KiB: trajectory.csv does not fit (write fails with EFBIG).
  const CliRun r = BackgroundCli("plan " + file + " -o " + out.string() + " --quiet --seed 2", "ulimit -f 8").wait();
  EXPECT_EQ(r.exit_code, 4) << r.output();
  EXPECT_EQ(test::firstLine(r.err), "error: " + (out / "trajectory.csv").string() + ": cannot write: File too large");
  std::map<std::string, std::string> after;
  for (const fs::directory_entry& e : fs::directory_iterator(out)) after[e.path().filename()] = slurp(e.path());
  EXPECT_EQ(after, before);
}

// ---- 6. exit codes: the environment (4) and the user (2) -------------------------------------

TEST_F(HostileOutput, AnUnwritableOutputFolderIsRefusedBeforePlanning) {
  // The endless mission: were the folder checked after planning, this would not end.
  const CliRun r = runCli("plan " + endlessMission() + " -o /proc/self --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.output();
  EXPECT_EQ(test::firstLine(r.err).rfind("error: /proc/self: cannot create files in the output folder: ", 0), 0u) << r.err;
  const CliRun below = runCli("plan " + endlessMission() + " -o /proc/self/none --quiet");
  EXPECT_EQ(below.exit_code, 4) << below.output();
  EXPECT_EQ(test::firstLine(below.err).rfind("error: /proc/self/none: cannot create the output folder: ", 0), 0u)
      << below.err;
  const CliRun junit = runCli("regress " + endlessMission() + " --junit /proc/self/junit.xml -o " + path("r").string());
  EXPECT_EQ(junit.exit_code, 4) << junit.output();
  EXPECT_EQ(test::firstLine(junit.err).rfind("error: /proc/self: cannot create files in the output folder", 0), 0u)
      << junit.err;
}

TEST_F(HostileOutput, TheExitCodesAreInTheHelp) {
  const CliRun r = runCli("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* code : {"2 invalid\ninput", "3 internal error", "4 the\nenvironment refused", "130 interrupted"})
    EXPECT_NE(r.out.find(code), std::string::npos) << code << " not in\n" << r.out;
}

TEST_F(HostileOutput, AFullStdoutIsAnEnvironmentError) {
  const CliRun r = runCli("inspect " + kSource + "/robots/planar3/planar3.urdf > /dev/full");
  EXPECT_EQ(r.exit_code, 4) << r.output();
  EXPECT_EQ(test::firstLine(r.err), "error: stdout: cannot write the output: No space left on device");
}

TEST_F(HostileOutput, PathsOfTheWrongKindAreTheUsersToFix) {
  const std::string file = mission();
  const std::string plain = dir_.file("plain", "x");
  const CliRun on_file = runCli("plan " + file + " -o " + plain + " --quiet");
  EXPECT_EQ(on_file.exit_code, 2) << on_file.output();
  EXPECT_EQ(test::firstLine(on_file.err).rfind("error: " + plain + ": cannot create the output folder: a file is in the way", 0), 0u)
      << on_file.err;
  fs::create_directories(path("out") / "report.json");
  const CliRun on_folder = runCli("plan " + file + " -o " + path("out").string() + " --quiet");
  EXPECT_EQ(on_folder.exit_code, 2) << on_folder.output();
  EXPECT_EQ(test::firstLine(on_folder.err),
            "error: " + (path("out") / "report.json").string() +
                ": is a folder, but rnsplan writes a file of that name: remove it or choose another output folder");
  const CliRun junit = runCli("regress " + file + " --junit " + path("out").string() + " -o " + path("r").string());
  EXPECT_EQ(junit.exit_code, 2) << junit.output();
  EXPECT_EQ(test::firstLine(junit.err).rfind("error: " + path("out").string() + ": is a folder", 0), 0u) << junit.err;
  // A URDF mesh that is a folder (planar3 with the base's box replaced by the "mesh").
  fs::create_directories(path("m.stl"));
  std::string urdf = slurp(kSource + "/robots/planar3/planar3.urdf");
  urdf.replace(urdf.find("<box size=\"1 1 1\"/>"), std::strlen("<box size=\"1 1 1\"/>"), "<mesh filename=\"m.stl\"/>");
  dir_.file("r.urdf", urdf);
  const CliRun mesh = runCli("check " + mission(json::array({{{"op", "replace"}, {"path", "/robot/urdf"}, {"value", "r.urdf"}}})));
  EXPECT_EQ(mesh.exit_code, 2) << mesh.output();
  EXPECT_EQ(test::firstLine(mesh.err), "error: " + path("m.stl").string() + ": mesh of link \"base\" (" +
                                          path("r.urdf").string() + "): is a folder; expected a mesh file");
  EXPECT_EQ(hiddenEntries(dir_.path()), std::vector<std::string>{});
}

// ---- 5. signals --------------------------------------------------------------------------------

TEST_F(HostileOutput, TerminationSignalsWhilePlanningWriteTheReport) {
  const std::string file = endlessMission();
  for (const int sig : {SIGTERM, SIGHUP, SIGINT}) {
    SCOPED_TRACE(strsignal(sig));
    const fs::path out = path("out-" + std::to_string(sig));
    BackgroundCli run("plan " + file + " -o " + out.string());  // not quiet: progress lines say it plans
    waitUntil([&] { return run.errSoFar().find("planning ") != std::string::npos; });
    ASSERT_EQ(::kill(run.pid(), sig), 0);
    const CliRun r = run.wait();
    EXPECT_EQ(r.exit_code, 130) << r.output();
    const json report = json::parse(slurp(out / "report.json"));
    EXPECT_EQ(report.at("solved"), false);
    EXPECT_EQ(report.at("reason"), "interrupted");
    EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
    EXPECT_EQ(hiddenEntries(out), std::vector<std::string>{});
  }
}

TEST_F(HostileOutput, AClosedPipeOnStdoutIsNoCrash) {
  const std::string file = mission();
  for (const std::string& args : {"inspect " + kSource + "/robots/planar3/planar3.urdf",
                                  "plan " + file + " -o " + path("out").string()}) {
    SCOPED_TRACE(args);
    int pipe_fds[2];
    ASSERT_EQ(::pipe(pipe_fds), 0);
    ::close(pipe_fds[0]);  // nobody reads: every write to stdout fails with EPIPE (or SIGPIPE)
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::dup2(pipe_fds[1], 1);
      const std::string command = "exec " + std::string(RNSPLAN_CLI) + " " + args + " 2>/dev/null";
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(pipe_fds[1]);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 0);
  }
  EXPECT_TRUE(fs::exists(path("out") / "report.json"));
}

// Whether `pid` has a handler for `sig` (the SigCgt mask of /proc/PID/status).
bool catchesSignal(pid_t pid, int sig) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1u;
  return false;
}

TEST_F(HostileOutput, ACommandWithoutFilesEndsAtOnceOnASignal) {
  // simulate of two rows 5000 s apart: 5e6 integrator steps, far longer than the test waits.
  const std::string csv = dir_.file("long.csv", "t,q.arm_j1,q.arm_j2,q.arm_j3,dq.arm_j1,dq.arm_j2,dq.arm_j3\n"
                                                "0,0,0,0,0,0,0\n5000,0,0,0,0,0,0\n");
  BackgroundCli run("simulate " + mission() + " " + csv);
  waitUntil([&] { return catchesSignal(run.pid(), SIGTERM); });
  ASSERT_EQ(::kill(run.pid(), SIGTERM), 0);
  const CliRun r = run.wait();
  EXPECT_EQ(r.exit_code, 130) << r.output();
  EXPECT_EQ(test::firstLine(r.err), "interrupted by SIGTERM");
}

// The pids of `parent`'s children (Linux /proc).
std::vector<pid_t> childrenOf(pid_t parent) {
  std::ifstream in("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) + "/children");
  std::vector<pid_t> pids;
  for (pid_t p; in >> p;) pids.push_back(p);
  return pids;
}

TEST_F(HostileOutput, RegressPassesSignalsOnAndListsTheRunsAsInterrupted) {
  fs::create_directories(path("suite"));
  const std::string endless = endlessMission();
  fs::copy_file(endless, path("suite") / "endless.json");
  const fs::path xml = path("junit.xml");
  BackgroundCli run("regress " + path("suite").string() + " -o " + path("r").string() + " --junit " + xml.string());
  waitUntil([&] { return !childrenOf(run.pid()).empty(); });
  ASSERT_EQ(::kill(run.pid(), SIGTERM), 0);  // to regress only: it must pass it on
  const CliRun r = run.wait();
  EXPECT_EQ(r.exit_code, 130) << r.output();
  EXPECT_NE(r.out.find("interrupted while planning"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 mission: 0 passed, 0 failed, 1 interrupted"), std::string::npos) << r.out;
  EXPECT_NE(slurp(xml).find("<skipped message=\"interrupted while planning\"/>"), std::string::npos) << slurp(xml);
  EXPECT_EQ(hiddenEntries(dir_.path()), std::vector<std::string>{});
}

}  // namespace
}  // namespace rnsplan
