// `rnsplan plot` (issue 15, item 1): on a two-task plan with wheels (docs/first-plan), every
// figure is written as PNG and SVG, is non-empty and names its axes (matplotlib keeps SVG text as
// text); a folder without a plan, a missing interpreter and an interpreter without matplotlib
// are refused with the exit codes of the contract (2 input, 4 environment).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_run.hpp"

namespace rnsplan {
namespace {

using test::runCli;
using test::TempDir;
namespace fs = std::filesystem;

const std::string kMission = RNSPLAN_SOURCE_DIR "/docs/first-plan/arm3-reach.json";

TEST(PlotCli, EveryFigureIsWrittenAsPngAndSvgAndNamesItsAxes) {
  TempDir dir("plot");
  const std::string out = (dir.path() / "plan").string();
  ASSERT_EQ(runCli("plan " + kMission + " -o " + out + " -q").exit_code, 0);
  const auto plot = runCli("plot " + kMission + " " + out);
  ASSERT_EQ(plot.exit_code, 0) << plot.output();
  const std::map<std::string, std::vector<std::string>> axes = {
      {"joints", {"time [s]", "joint position [rad or m]", "joint rate [rad/s or m/s]", "j1", "reach", "stow"}},
      {"attitude", {"time [s]", "base attitude error [rad]", "reaction.attitude_tolerance_rad",
                    "joint-space baseline (report.json)"}},
      {"wheels", {"time [s]", "wheel speed [rad/s]", "wheel momentum [N m s]", "wheel torque [N m]", "rw1"}},
      {"clearance", {"time [s]", "clearance [m]", "robot.padding_m"}}};
  for (const auto& [figure, labels] : axes) {
    const std::string png = test::readFile(fs::path(out) / "figures" / (figure + ".png"));
    EXPECT_GT(png.size(), 10000u) << figure;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << figure;
    const std::string svg = test::readFile(fs::path(out) / "figures" / (figure + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << figure;
    for (const std::string& label : labels) EXPECT_NE(svg.find(">" + label + "<"), std::string::npos) << figure << ": " << label;
  }
  // No temporary file is left beside the figures.
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(out) / "figures")) files += entry.is_regular_file();
  EXPECT_EQ(files, 8u);
}

TEST(PlotCli, NoPlanNoPythonAndNoMatplotlibAreRefusedWithTheirExitCodes) {
  TempDir dir("plot_refused");
  const std::string out = (dir.path() / "plan").string();
  const auto empty = runCli("plot " + kMission + " " + dir.path().string());
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("no trajectory.csv in this folder: plan the mission into it first (rnsplan plan"),
            std::string::npos)
      << empty.err;
  ASSERT_EQ(runCli("plan " + kMission + " -o " + out + " -q").exit_code, 0);
  const auto with = [&](const std::string& python) {
    return test::BackgroundCli("plot " + kMission + " " + out, "export RNSPLAN_PYTHON=" + python).wait();
  };
  const auto no_python = with((dir.path() / "no-such-python").string());
  EXPECT_EQ(no_python.exit_code, 4);
  EXPECT_NE(no_python.err.find("no-such-python: no Python interpreter here"), std::string::npos) << no_python.err;
  // Debian's interpreter without its site packages (-S): no matplotlib.
  const std::string bare = dir.file("bare-python", "#!/bin/sh\nexec /usr/bin/python3 -I -S \"$@\"\n");
  fs::permissions(bare, fs::perms::owner_all);
  const auto no_matplotlib = with(bare);
  EXPECT_EQ(no_matplotlib.exit_code, 4);
  EXPECT_NE(no_matplotlib.err.find("matplotlib is not installed for this interpreter: install python3-matplotlib"),
            std::string::npos)
      << no_matplotlib.err;
  EXPECT_FALSE(fs::exists(fs::path(out) / "figures" / "joints.png"));
}

}  // namespace
}  // namespace rnsplan
