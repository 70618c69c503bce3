// `rnsplan plot MISSION.json [DIR]`: figures of a plan (PNG and SVG in DIR/figures/). The numbers
// are computed here from the plan folder (plan_folder.hpp: the samples, the attitude error from
// the start attitude and the clearance at each drawn sample, limits from the URDF and the
// mission, the baselines of report.json); matplotlib draws them, through
// share/rnsplan/plot_plan.py run by /usr/bin/python3 (Debian's, with python3-matplotlib; the
// environment variable RNSPLAN_PYTHON names another interpreter). The figures are written into
// a private temporary folder, then moved into DIR/figures/ together (OutputFolder).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/plan_folder.hpp"
#include "collision/collision_query.hpp"
#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "trajectory/output_folder.hpp"

extern char** environ;

namespace rnsplan::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Drawn samples: enough for a smooth line at figure resolution, and a bounded clearance cost.
constexpr std::size_t kPlotSamples = 2000;
const std::vector<std::string> kFigures = {"joints", "attitude", "wheels", "clearance"};

struct PlotOptions {
  std::string mission;
  std::string dir;
};

json finiteOrNull(double v) { return std::isfinite(v) && v != 0.0 ? json(v) : json(nullptr); }

json plotData(const PlanFolder& plan) {
  const RobotModel& model = *plan.scene.model;
  const Trajectory& tr = plan.file.trajectory;
  const std::vector<std::size_t> drawn = drawnSamples(tr.samples.size(), kPlotSamples);
  const auto isWheel = [&](int j) {
    return std::find(plan.scene.wheels.begin(), plan.scene.wheels.end(), j) != plan.scene.wheels.end();
  };
  json data;
  data["mission"] = plan.mission.name;
  data["attitude_tolerance_rad"] = plan.mission.reaction.attitude_tolerance_rad;
  data["padding_m"] = plan.mission.robot.padding_m;
  data["wheel_mode"] = toString(plan.mission.reaction.wheels);
  CollisionWorkspace cws(*plan.scene.world);
  json t = json::array(), attitude = json::array(), clearance = json::array();
  for (std::size_t i : drawn) {
    t.push_back(tr.samples[i].t);
    attitude.push_back(attitudeError(plan, tr.samples[i]));
    const double c = sampleClearance(plan, cws, tr.samples[i]);
    clearance.push_back(std::isfinite(c) ? json(c) : json(nullptr));
  }
  data["t"] = t;
  data["attitude_error_rad"] = attitude;
  data["clearance_m"] = clearance;
  data["joints"] = json::array();
  for (int j = 0; j < model.numJoints(); ++j) {
    if (isWheel(j)) continue;
    const Body& b = model.jointBody(j);
    json q = json::array(), dq = json::array();
    for (std::size_t i : drawn) q.push_back(tr.samples[i].q(j)), dq.push_back(tr.samples[i].dq(j));
    data["joints"].push_back({{"name", model.jointName(j)},
                              {"lower", std::isfinite(b.lower) ? json(b.lower) : json(nullptr)},
                              {"upper", std::isfinite(b.upper) ? json(b.upper) : json(nullptr)},
                              {"velocity_limit", finiteOrNull(b.velocity_limit * plan.mission.limits.joint_velocity_scale)},
                              {"q", q},
                              {"dq", dq}});
  }
  data["wheels"] = json::array();
  for (int j : plan.scene.wheels) {
    const Body& b = model.jointBody(j);
    data["wheels"].push_back({{"name", model.jointName(j)},
                              {"speed_limit", finiteOrNull(b.velocity_limit)},
                              {"torque_limit", finiteOrNull(b.effort_limit)},
                              {"momentum_limit", finiteOrNull(rotorInertia(model, j) * b.velocity_limit)}});
  }
  const fs::path wheels_csv = fs::absolute(fs::path(plan.dir) / "wheels.csv");
  data["wheels_csv"] = !plan.scene.wheels.empty() && fs::is_regular_file(wheels_csv) ? json(wheels_csv.string()) : json(nullptr);
  // Task spans with their measured and baseline attitude errors from report.json (by name).
  data["tasks"] = json::array();
  for (const TaskSpan& span : tr.tasks) {
    json task{{"name", span.name}, {"start", span.start}, {"end", span.end}};
    if (plan.report.is_object() && plan.report.contains("tasks"))
      for (const json& r : plan.report["tasks"])
        if (r.value("name", "") == span.name && r.contains("baseline_attitude_error_rad"))
          task["baseline_attitude_error_rad"] = r["baseline_attitude_error_rad"];
    data["tasks"].push_back(task);
  }
  return data;
}

// A private temporary folder, removed with this object.
struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "rnsplan_plot_XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw EnvironmentError(pattern, std::string("cannot create a temporary folder: ") + std::strerror(errno));
    path = pattern;
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Runs python script data out_dir with stderr into err_file; the exit status (or 128 + signal).
int runPython(const std::string& python, const std::string& script, const std::string& data, const std::string& out_dir,
              const std::string& err_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args{python, script, data, out_dir};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = ::posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw EnvironmentError(python, std::string("cannot run the plotting interpreter: ") + std::strerror(error));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const std::size_t nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

int runPlot(const PlotOptions& opt) {
  const PlanFolder plan = readPlanFolder(opt.mission, opt.dir);
  const char* env = std::getenv("RNSPLAN_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (::access(python.c_str(), X_OK) != 0)
    throw EnvironmentError(python, "no Python interpreter here: rnsplan plot draws with matplotlib under Debian's "
                                   "/usr/bin/python3 (install python3-matplotlib; scripts/setup does)");
  const std::string script = shareFile("plot_plan.py");
  const std::string figures_dir = (fs::path(plan.dir) / "figures").string();
  std::vector<std::string> products;
  for (const std::string& f : kFigures) products.push_back(f + ".png"), products.push_back(f + ".svg");
  OutputFolder out(figures_dir, products, {opt.mission});

  ScratchFolder scratch;
  const std::string data_file = (scratch.path / "plot-data.json").string();
  {
    std::ofstream data(data_file);
    data << plotData(plan).dump();
    if (!data.flush()) throw EnvironmentError(data_file, "cannot write the plot data");
  }
  const std::string err_file = (scratch.path / "stderr.txt").string();
  const int status = runPython(python, script, data_file, scratch.path.string(), err_file);
  std::ifstream err_in(err_file);
  std::stringstream err;
  err << err_in.rdbuf();
  if (status == 3)
    throw EnvironmentError(python, "matplotlib is not installed for this interpreter: install python3-matplotlib "
                                   "(scripts/setup does) (" + lastLine(err.str()) + ")");
  if (status != 0)
    throw std::runtime_error(script + " failed with exit status " + std::to_string(status) + ": " + lastLine(err.str()));
  for (const std::string& name : products)
    out.write(name, readInputFile((scratch.path / name).string(), "figure"));
  out.commit();
  std::printf("figures      %s/{", figures_dir.c_str());
  for (std::size_t k = 0; k < kFigures.size(); ++k) std::printf("%s%s", k ? "," : "", kFigures[k].c_str());
  std::printf("}.{png,svg} (%zu of %zu samples drawn)\n", drawnSamples(plan.file.trajectory.samples.size(), kPlotSamples).size(),
              plan.file.trajectory.samples.size());
  return kExitOk;
}

}  // namespace

void setupPlot(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "Draw figures of a plan from the files `plan` wrote into DIR, as PNG and SVG in DIR/figures/:\n"
      "joints (positions and rates against the URDF limits), attitude (the base attitude error\n"
      "from the start attitude, log scale, against reaction.attitude_tolerance_rad and each task's\n"
      "joint-space baseline from report.json), wheels (speed, momentum, torque against their limits),\n"
      "clearance (closest checked pair against robot.padding_m); task boundaries are marked.\n"
      "Drawn by matplotlib under /usr/bin/python3 (Debian python3-matplotlib; RNSPLAN_PYTHON names\n"
      "another interpreter).\n"
      "Exit: 0 written; 2 invalid input (no plan in DIR); 4 no Python or matplotlib, or DIR/figures\n"
      "cannot be written.");
  sub->add_option("mission", opt->mission, "mission file the plan was made for (JSON, format 1)")->required();
  sub->add_option("dir", opt->dir, "the plan's output folder (default out/<mission name>/, as plan writes)");
  sub->callback([opt, &exit_code] { exit_code = runPlot(*opt); });
}

}  // namespace rnsplan::cli
