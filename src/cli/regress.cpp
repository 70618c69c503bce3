// `rnsplan regress PATH... [-j N] [--junit FILE] [--bench K [--bench-json FILE]] [-o DIR]`: the
// scenario regression suite and the planning benchmark. Finds the mission files (files named
// directly; folders searched recursively), plans each one in a child process `rnsplan plan`
// (this executable again, through /proc/self/exe; `rnsplan control` for a mission with a
// "control" section), at most N at once, and checks the mission's
// `expect` block against the child's report.json. Child processes, not threads: OMPL seeds one
// process-global RNG, so only separate processes keep parallel runs deterministic, and a crash
// stays contained in its own mission. With --bench K every mission is planned K times with seeds
// 1..K and summarized instead.
//
// Exit codes: regress 0 all pass, 1 any mission fails or is invalid; bench 0 every run finished
// (solved or not), 1 a mission is invalid or a run crashed; both 2 when a PATH does not exist, is
// a file but not a mission, or is a folder without missions, 4 when a report file cannot be
// written, and 130 when interrupted (SIGINT, SIGTERM, SIGHUP: forwarded to the running children,
// which write their reports; their missions are listed as interrupted).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/signals.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "trajectory/export.hpp"
#include "trajectory/output_folder.hpp"

extern char** environ;

namespace rnsplan::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Progress lines go to stderr when it is a terminal or when there are more runs than this.
constexpr std::size_t kQuietRunCount = 3;

struct RegressCliOptions {
  std::vector<std::string> paths;
  unsigned jobs = 1;
  std::string junit;
  unsigned bench = 0;
  std::string bench_json;
  std::string out_dir;
  std::optional<double> time_limit;  // --time-limit for every child
};

// ---- finding the missions ------------------------------------------------------------------

struct MissionFile {
  fs::path path;                  // as found: the PATH argument, then the folders below it
  std::string key;                // its output sub-folder, unique within the run
  std::string name;               // the mission's name; the file stem when it does not parse
  std::optional<Mission> mission; // absent when the file is not a valid mission
  std::string invalid;            // the parser's message when absent
};

// A mission file is a JSON object with an "rnsplan" key at the top (any value: the parser then
// rejects an unsupported version instead of the file being skipped). A file that is not JSON at
// all counts too, so that a mission with a syntax error fails instead of dropping out of the
// suite unnoticed; so does one that is unreadable or nested too deep to parse safely.
bool isMissionFile(const fs::path& path) {
  std::string text;
  try {
    text = readInputFile(path.string(), "mission file");
    checkJsonText(text, path.string());
  } catch (const InputError&) {
    return true;  // parseMissionFile says why
  } catch (const EnvironmentError&) {
    return true;
  }
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  return doc.is_discarded() || (doc.is_object() && doc.contains("rnsplan"));
}

// The candidates below `root`: every *.json that is not a folder (a FIFO, a device or a dangling
// link is a candidate, which then fails to parse with the reason), and every folder that cannot
// be read, with that reason in `unreadable`. Folders are walked with an explicit stack; links to
// folders are not followed (no cycles).
void findCandidates(const fs::path& root, std::vector<fs::path>& files,
                    std::vector<std::pair<fs::path, std::string>>& unreadable) {
  std::vector<fs::path> folders{root};
  while (!folders.empty()) {
    const fs::path folder = folders.back();
    folders.pop_back();
    std::error_code ec;
    fs::directory_iterator it(folder, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      std::error_code type_ec;
      if (it->is_directory(type_ec) && !it->is_symlink(type_ec))
        folders.push_back(it->path());
      else if (it->path().extension() == ".json" && isMissionFile(it->path()))
        files.push_back(it->path());
    }
    if (ec) unreadable.emplace_back(folder, ec.message());
  }
}

std::vector<MissionFile> findMissions(const std::vector<std::string>& paths) {
  std::vector<MissionFile> found;
  std::set<fs::path> seen;  // canonical paths: a file named twice runs once
  const auto add = [&](const fs::path& file, const fs::path& key, const std::string& invalid) {
    if (seen.insert(fs::weakly_canonical(file)).second)
      found.push_back(MissionFile{file, key.generic_string(), file.stem().string(), std::nullopt, invalid});
  };
  for (const std::string& arg : paths) {
    const fs::path root(arg);
    std::error_code ec;
    if (fs::is_directory(root, ec)) {
      std::vector<fs::path> files;
      std::vector<std::pair<fs::path, std::string>> unreadable;
      findCandidates(root, files, unreadable);
      if (files.empty() && unreadable.empty())
        throw InputError(arg, "", "no mission files in this folder (*.json with \"rnsplan\": 1 at the top level)");
      for (const fs::path& f : files) add(f, f.lexically_relative(root).replace_extension(), "");
      // A folder that cannot be read may hold missions: listed as invalid, not skipped.
      for (const auto& [folder, why] : unreadable)
        add(folder, folder.lexically_relative(root), folder.string() + ": cannot read the folder: " + why);
    } else if (fs::exists(fs::symlink_status(root, ec))) {
      if (!isMissionFile(root))
        throw InputError(arg, "", "not a mission file (a JSON object with \"rnsplan\": 1 at the top level)");
      add(root, root.stem(), "");
    } else {
      throw InputError(arg, "", "no such file or folder");
    }
  }
  std::sort(found.begin(), found.end(),
            [](const MissionFile& a, const MissionFile& b) { return a.path.generic_string() < b.path.generic_string(); });
  // Output sub-folders: the path below the PATH argument, made unique across arguments.
  std::set<std::string> keys;
  for (MissionFile& m : found) {
    const std::string base = m.key;
    for (int n = 2; !keys.insert(m.key).second; ++n) m.key = base + "-" + std::to_string(n);
  }
  for (MissionFile& m : found) {
    throwIfInterrupted();
    if (!m.invalid.empty()) continue;
    try {
      m.mission = parseMissionFile(m.path.string());
      m.name = m.mission->name;
    } catch (const InputError& e) {
      m.invalid = e.what();
    } catch (const EnvironmentError& e) {  // an unreadable file
      m.invalid = e.what();
    }
  }
  return found;
}

// ---- running `rnsplan plan` in child processes ---------------------------------------------

struct Run {
  std::size_t mission = 0;             // index into the mission list
  std::optional<std::uint32_t> seed;   // --seed for the child; absent: the mission's own
  fs::path dir;                        // the child's -o DIR
  std::optional<double> time_limit;    // --time-limit for the child; absent: the mission's own
};

struct RunResult {
  enum class Status { NotRun, Done, Invalid, Crashed, Interrupted };
  Status status = Status::NotRun;
  json report;          // Done: the child's report.json (exit 0 or 1)
  std::string message;  // Invalid: the child's error message; Crashed: what happened
};

std::string trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

std::string readAll(std::FILE* f) {
  std::string text;
  std::rewind(f);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  return text;
}

// The last non-empty line of a child's stderr, without the CLI's "error: " prefix.
std::string lastLine(const std::string& text) {
  std::string line = trimmed(text);
  line = line.substr(line.find_last_of('\n') == std::string::npos ? 0 : line.find_last_of('\n') + 1);
  for (const char* prefix : {"error: ", "internal error: "})
    if (line.rfind(prefix, 0) == 0) return line.substr(std::strlen(prefix));
  return line;
}

RunResult resultOf(int status, const std::string& err, const fs::path& dir) {
  RunResult r;
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const bool stopped = sig == SIGINT || sig == SIGTERM || sig == SIGHUP;
    r.status = stopped ? RunResult::Status::Interrupted : RunResult::Status::Crashed;
    r.message = "crashed (signal " + std::to_string(sig) + ", " + strsignal(sig) + ")";
    return r;
  }
  const int code = WEXITSTATUS(status);
  if (code == kExitOk || code == kExitFailed) {
    std::ifstream in(dir / "report.json", std::ios::binary);
    r.report = json::parse(in, nullptr, /*allow_exceptions=*/false);
    r.status = r.report.is_object() ? RunResult::Status::Done : RunResult::Status::Crashed;
    if (!r.report.is_object()) r.message = "crashed (exit " + std::to_string(code) + " without a readable report.json)";
  } else if (code == kExitInvalidInput) {
    r.status = RunResult::Status::Invalid;
    r.message = lastLine(err);
  } else if (code == kExitInterrupted) {
    r.status = RunResult::Status::Interrupted;
  } else if (code == kExitEnvironment) {
    r.status = RunResult::Status::Crashed;
    r.message = "cannot write its outputs: " + lastLine(err);
  } else {
    r.status = RunResult::Status::Crashed;
    const std::string last = lastLine(err);
    r.message = "crashed (exit " + std::to_string(code) + (last.empty() ? "" : ": " + last) + ")";
  }
  return r;
}

// Runs `rnsplan plan MISSION -o DIR --quiet [--seed S] [--time-limit T]` for every run, at most `parallel` at
// once, until all are done or a termination signal, which is forwarded to the running children
// (runs not started stay NotRun). on_done is called in the order the runs finish.
std::vector<RunResult> runAll(const std::vector<MissionFile>& missions, const std::vector<Run>& runs, unsigned parallel,
                              const std::function<void(std::size_t, const RunResult&)>& on_done) {
  struct Child {
    std::size_t run;
    std::FILE* err;
  };
  std::vector<RunResult> results(runs.size());
  std::map<pid_t, Child> children;
  std::size_t next = 0;
  reserveSignalForwarding(parallel);
  while (true) {
    while (!interruptFlag().load() && children.size() < parallel && next < runs.size()) {
      const Run& run = runs[next];
      std::error_code ec;
      fs::create_directories(run.dir, ec);
      if (ec) throw InputError(run.dir.string(), "", "cannot create the output folder: " + ec.message());
      fs::remove(run.dir / "report.json", ec);  // an earlier run's report must not pass for this one's

      std::string mission = missions[run.mission].path.string();
      if (mission.front() == '-') mission = "./" + mission;  // not an option to the child
      // A flexible-base control mission runs `rnsplan control` (no search: no seed, no time limit).
      const bool control = missions[run.mission].mission && missions[run.mission].mission->control;
      std::vector<std::string> args{"rnsplan", control ? "control" : "plan", mission, "-o", run.dir.string(), "--quiet"};
      if (run.seed && !control) args.insert(args.end(), {"--seed", std::to_string(*run.seed)});
      if (run.time_limit && !control) {
        char limit[32];
        std::snprintf(limit, sizeof limit, "%.17g", *run.time_limit);
        args.insert(args.end(), {"--time-limit", limit});
      }
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);

      std::FILE* err = std::tmpfile();
      if (!err)  // tmpfile() creates it in /tmp
        throw EnvironmentError("/tmp", std::string("cannot create a temporary file for a plan's messages: ") +
                                           std::strerror(errno));
      ::fcntl(::fileno(err), F_SETFD, FD_CLOEXEC);  // only this child's stderr, not its siblings'
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
      posix_spawn_file_actions_adddup2(&actions, ::fileno(err), STDERR_FILENO);
      pid_t pid = 0;
      // /proc/self/exe, not its target: it still runs this binary if the file is rebuilt meanwhile.
      const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
      posix_spawn_file_actions_destroy(&actions);
      if (rc != 0) {
        std::fclose(err);
        throw EnvironmentError("/proc/self/exe", std::string("cannot start rnsplan plan: ") + std::strerror(rc));
      }
      children.emplace(pid, Child{next++, err});
      forwardSignalsTo(pid);
    }
    if (children.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = children.find(pid);
    if (it == children.end()) continue;
    stopForwardingTo(pid);
    const Child child = it->second;
    children.erase(it);
    const std::string err = readAll(child.err);
    std::fclose(child.err);
    results[child.run] = resultOf(status, err, runs[child.run].dir);
    on_done(child.run, results[child.run]);
  }
  return results;
}

// ---- reading reports and checking expectations ---------------------------------------------

// What regress and bench read from a report.json.
struct Metrics {
  bool solved = false;
  std::string reason;        // why not solved: the first unsolved task's reason
  double planning_time_s = 0.0;  // sum over the tasks
  double duration_s = 0.0;       // sum over the tasks: the whole trajectory
  double attitude_error_rad = 0.0;
  double clearance_m = 0.0;      // +inf when nothing is near (null in the report)
  double wheel_speed_fraction = 0.0;
  double wheel_torque_fraction = 0.0;
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
  double reaction_ratio = 0.0;              // rnsplan control's report
  double reaction_ratio_model_error = 0.0;
};

double number(const json& j, const char* key, double if_null) {
  const auto it = j.find(key);
  if (it == j.end()) return std::numeric_limits<double>::quiet_NaN();
  return it->is_number() ? it->get<double>() : if_null;
}

Metrics metricsOf(const json& report) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Metrics m;
  m.solved = report.value("solved", false);
  m.reason = report.value("reason", "");
  for (const json& t : report.value("tasks", json::array())) {
    m.planning_time_s += number(t, "planning_time_s", nan);
    m.duration_s += number(t, "duration_s", nan);
    if (m.reason.empty() && !t.value("solved", false))
      m.reason = t.value("name", "") + ": " + t.value("reason", "not solved");
  }
  m.attitude_error_rad = number(report, "attitude_error_rad_max", nan);
  m.clearance_m = number(report, "clearance_m_min", std::numeric_limits<double>::infinity());
  m.wheel_speed_fraction = number(report, "wheel_speed_fraction_max", nan);
  m.wheel_torque_fraction = number(report, "wheel_torque_fraction_max", nan);
  m.position_error_m = number(report, "task_position_error_m_max", nan);
  m.orientation_error_rad = number(report, "task_orientation_error_rad_max", nan);
  m.reaction_ratio = number(report, "reaction_ratio", nan);
  m.reaction_ratio_model_error = number(report, "reaction_ratio_model_error", nan);
  return m;
}

// value and limit with just enough digits to tell them apart.
std::pair<std::string, std::string> distinct(double value, double limit) {
  char a[32], b[32];
  for (int digits = 3; digits <= 17; ++digits) {
    std::snprintf(a, sizeof a, "%.*g", digits, value);
    std::snprintf(b, sizeof b, "%.*g", digits, limit);
    if (std::strcmp(a, b) != 0) break;
  }
  return {a, b};
}

// The expectations the plan does not meet, each as "key: value > limit". A mission without
// expect.solved must solve; the numeric expectations are checked on solved plans only.
std::vector<std::string> unmetExpectations(const Mission::Expect& e, const Metrics& m) {
  std::vector<std::string> unmet;
  const bool want_solved = e.solved.value_or(true);
  if (m.solved != want_solved)
    unmet.push_back(m.solved ? "solved: yes, expected no" : "solved: no (" + m.reason + ")");
  if (!m.solved) return unmet;
  const auto atMost = [&](const char* key, const std::optional<double>& limit, double value) {
    if (limit && !(value <= *limit)) {
      const auto [v, l] = distinct(value, *limit);
      unmet.push_back(std::string(key) + ": " + v + " > " + l);
    }
  };
  atMost("attitude_error_rad_max", e.attitude_error_rad_max, m.attitude_error_rad);
  if (e.clearance_m_min && !(m.clearance_m >= *e.clearance_m_min)) {
    const auto [v, l] = distinct(m.clearance_m, *e.clearance_m_min);
    unmet.push_back("clearance_m_min: " + v + " < " + l);
  }
  atMost("duration_s_max", e.duration_s_max, m.duration_s);
  atMost("wheel_speed_fraction_max", e.wheel_speed_fraction_max, m.wheel_speed_fraction);
  atMost("wheel_torque_fraction_max", e.wheel_torque_fraction_max, m.wheel_torque_fraction);
  atMost("planning_time_s_max", e.planning_time_s_max, m.planning_time_s);
  atMost("task_position_error_m_max", e.task_position_error_m_max, m.position_error_m);
  atMost("task_orientation_error_rad_max", e.task_orientation_error_rad_max, m.orientation_error_rad);
  atMost("reaction_ratio_max", e.reaction_ratio_max, m.reaction_ratio);
  atMost("reaction_ratio_model_error_max", e.reaction_ratio_model_error_max, m.reaction_ratio_model_error);
  return unmet;
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string s;
  for (const std::string& p : parts) s += (s.empty() ? "" : sep) + p;
  return s;
}

// ---- the regression verdict and its reports ------------------------------------------------

struct Verdict {
  enum class Kind { Pass, Fail, Invalid, Crashed, Interrupted, NotRun };
  Kind kind = Kind::NotRun;
  std::string message;  // Fail: the unmet expectations; Invalid, Crashed: what went wrong
  std::optional<Metrics> metrics;
};

Verdict verdictOf(const MissionFile& m, const RunResult& r) {
  Verdict v;
  if (!m.mission) {
    v.kind = Verdict::Kind::Invalid;
    v.message = m.invalid;
    return v;
  }
  switch (r.status) {
    case RunResult::Status::NotRun:
      v.kind = Verdict::Kind::NotRun;
      v.message = "not run (interrupted)";
      break;
    case RunResult::Status::Interrupted:
      v.kind = Verdict::Kind::Interrupted;
      v.message = "interrupted while planning";
      break;
    case RunResult::Status::Invalid:
      v.kind = Verdict::Kind::Invalid;
      v.message = r.message;
      break;
    case RunResult::Status::Crashed:
      v.kind = Verdict::Kind::Crashed;
      v.message = r.message;
      break;
    case RunResult::Status::Done: {
      v.metrics = metricsOf(r.report);
      const std::vector<std::string> unmet = unmetExpectations(m.mission->expect, *v.metrics);
      v.kind = unmet.empty() ? Verdict::Kind::Pass : Verdict::Kind::Fail;
      v.message = join(unmet, "; ");
      break;
    }
  }
  return v;
}

std::string resultText(const Verdict& v) {
  switch (v.kind) {
    case Verdict::Kind::Pass: return "PASS";
    case Verdict::Kind::Fail: return "FAIL " + v.message;
    case Verdict::Kind::Invalid: return "FAIL invalid: " + v.message;
    case Verdict::Kind::Crashed: return "FAIL " + v.message;
    case Verdict::Kind::Interrupted:
    case Verdict::Kind::NotRun: break;
  }
  return v.message;
}

int nameWidth(const std::vector<MissionFile>& missions) {
  std::size_t w = 7;
  for (const MissionFile& m : missions) w = std::max(w, m.name.size());
  return static_cast<int>(w);
}

void printRegressTable(const std::vector<MissionFile>& missions, const std::vector<Verdict>& verdicts) {
  const int w = nameWidth(missions);
  std::printf("%-*s  %-6s %9s %9s %13s %10s %7s  %s\n", w, "mission", "solved", "plan [s]", "dur [s]", "att.err [rad]",
              "clear. [m]", "wheels", "result");
  for (std::size_t i = 0; i < missions.size(); ++i) {
    const Verdict& v = verdicts[i];
    if (v.metrics && missions[i].mission->control) {
      // rnsplan control: no plan to measure; the result names the ratios its expect block bounds.
      std::printf("%-*s  %-6s %9s %9s %13s %10s %7s  %s (reaction ratio %.3g, with the model error %.3g)\n", w,
                  missions[i].name.c_str(), "-", "-", "-", "-", "-", "-", resultText(v).c_str(), v.metrics->reaction_ratio,
                  v.metrics->reaction_ratio_model_error);
    } else if (v.metrics) {
      // An unsolved plan has no trajectory to measure: only its planning time is shown.
      const Metrics& m = *v.metrics;
      char duration[16] = "-", attitude[16] = "-", clear[16] = "-", wheels[16] = "-";
      if (m.solved) {
        std::snprintf(duration, sizeof duration, "%.2f", m.duration_s);
        std::snprintf(attitude, sizeof attitude, "%.3g", m.attitude_error_rad);
        if (std::isfinite(m.clearance_m)) std::snprintf(clear, sizeof clear, "%.4f", m.clearance_m);
        if (!missions[i].mission->robot.reaction_wheels.empty())
          std::snprintf(wheels, sizeof wheels, "%.3f", m.wheel_speed_fraction);
      }
      std::printf("%-*s  %-6s %9.3f %9s %13s %10s %7s  %s\n", w, missions[i].name.c_str(), m.solved ? "yes" : "NO",
                  m.planning_time_s, duration, attitude, clear, wheels, resultText(v).c_str());
    } else {
      std::printf("%-*s  %-6s %9s %9s %13s %10s %7s  %s\n", w, missions[i].name.c_str(), "-", "-", "-", "-", "-", "-",
                  resultText(v).c_str());
    }
  }
}

// Text for XML attributes and character data: markup escaped, control characters (not allowed
// in XML 1.0) replaced, line breaks kept as character references.
std::string xmlEscaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += "&#10;"; break;
      case '\t': out += "&#9;"; break;
      default: out += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
    }
  }
  return out;
}

std::string junitXml(const std::vector<MissionFile>& missions, const std::vector<Verdict>& verdicts) {
  int failures = 0, errors = 0, skipped = 0;
  double total_time = 0.0;
  std::ostringstream cases;
  for (std::size_t i = 0; i < missions.size(); ++i) {
    const Verdict& v = verdicts[i];
    const double time = v.metrics ? v.metrics->planning_time_s : 0.0;
    total_time += time;
    const std::string folder = missions[i].path.parent_path().generic_string();
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", time);
    cases << "  <testcase classname=\"" << xmlEscaped(folder.empty() ? "." : folder) << "\" name=\""
          << xmlEscaped(missions[i].name) << "\" file=\"" << xmlEscaped(missions[i].path.generic_string())
          << "\" time=\"" << t << "\"";
    const std::string message = xmlEscaped(v.message);
    switch (v.kind) {
      case Verdict::Kind::Pass: cases << "/>\n"; continue;
      case Verdict::Kind::Fail:
        ++failures;
        cases << ">\n    <failure message=\"" << message << "\" type=\"expectation\">" << message << "</failure>\n";
        break;
      case Verdict::Kind::Invalid:
        ++errors;
        cases << ">\n    <error message=\"" << message << "\" type=\"invalid\">" << message << "</error>\n";
        break;
      case Verdict::Kind::Crashed:
        ++errors;
        cases << ">\n    <error message=\"" << message << "\" type=\"crashed\">" << message << "</error>\n";
        break;
      case Verdict::Kind::Interrupted:
      case Verdict::Kind::NotRun:
        ++skipped;
        cases << ">\n    <skipped message=\"" << message << "\"/>\n";
        break;
    }
    cases << "  </testcase>\n";
  }
  char t[32];
  std::snprintf(t, sizeof t, "%.3f", total_time);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuite name=\"rnsplan-regress\" tests=\"" << missions.size() << "\" failures=\"" << failures
      << "\" errors=\"" << errors << "\" skipped=\"" << skipped << "\" time=\"" << t << "\">\n"
      << cases.str() << "</testsuite>\n";
  return xml.str();
}

// ---- the benchmark -------------------------------------------------------------------------

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Nearest-rank percentile: the smallest value with at least p of the values at or below it.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::max<std::size_t>(rank, 1) - 1];
}

struct BenchSummary {
  int runs = 0, solved = 0, crashed = 0;
  std::string invalid;  // the message when the mission is invalid
  double plan_median_s = 0.0, plan_p90_s = 0.0;          // over every finished run
  double attitude_median_rad = 0.0, duration_median_s = 0.0;  // over the solved runs
  json per_run = json::array();
};


BenchSummary summarize(const MissionFile& m, const std::vector<Run>& runs, const std::vector<RunResult>& results,
                       std::size_t index) {
  BenchSummary s;
  if (!m.mission) {
    s.invalid = m.invalid;
    return s;
  }
  std::vector<double> plan, attitude, duration;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].mission != index) continue;
    const RunResult& res = results[r];
    json entry{{"seed", *runs[r].seed}};
    if (res.status == RunResult::Status::Done) {
      const Metrics mt = metricsOf(res.report);
      ++s.runs;
      // A control mission runs no search and writes no plan: it has none of these numbers.
      if (!m.mission->control) plan.push_back(mt.planning_time_s);
      if (mt.solved) {
        ++s.solved;
        if (!m.mission->control) {
          attitude.push_back(mt.attitude_error_rad);
          duration.push_back(mt.duration_s);
        }
      }
      entry.update({{"solved", mt.solved},
                    {"planning_time_s", finiteOrNull(mt.planning_time_s)},
                    {"attitude_error_rad", finiteOrNull(mt.attitude_error_rad)},
                    {"duration_s", finiteOrNull(mt.duration_s)}});
      if (!mt.solved) entry["reason"] = mt.reason;
    } else if (res.status == RunResult::Status::Invalid) {
      s.invalid = res.message;
      entry["error"] = res.message;
    } else if (res.status == RunResult::Status::Crashed) {
      ++s.crashed;
      entry["error"] = res.message;
    } else {
      entry["error"] = "not run (interrupted)";
    }
    s.per_run.push_back(entry);
  }
  s.plan_median_s = median(plan);
  s.plan_p90_s = percentile(plan, 0.9);
  s.attitude_median_rad = median(attitude);
  s.duration_median_s = median(duration);
  return s;
}

void printBenchTable(const std::vector<MissionFile>& missions, const std::vector<BenchSummary>& summaries) {
  const int w = nameWidth(missions);
  std::printf("%-*s  %14s %13s %13s %17s %12s\n", w, "mission", "success", "plan med [s]", "plan p90 [s]",
              "att.err med [rad]", "dur med [s]");
  for (std::size_t i = 0; i < missions.size(); ++i) {
    const BenchSummary& s = summaries[i];
    if (!s.invalid.empty()) {
      std::printf("%-*s  invalid: %s\n", w, missions[i].name.c_str(), s.invalid.c_str());
      continue;
    }
    char success[32];
    std::snprintf(success, sizeof success, "%d/%d (%.0f%%)", s.solved, s.runs,
                  s.runs ? 100.0 * s.solved / s.runs : 0.0);
    // "-" where the runs give no number (a control mission; no solved run).
    const auto cell = [](double v, const char* format) {
      if (!std::isfinite(v)) return std::string("-");
      char text[32];
      std::snprintf(text, sizeof text, format, v);
      return std::string(text);
    };
    std::printf("%-*s  %14s %13s %13s %17s %12s", w, missions[i].name.c_str(), success,
                cell(s.plan_median_s, "%.3f").c_str(), cell(s.plan_p90_s, "%.3f").c_str(),
                cell(s.attitude_median_rad, "%.3g").c_str(), cell(s.duration_median_s, "%.2f").c_str());
    if (s.crashed) std::printf("  %d crashed", s.crashed);
    std::printf("\n");
  }
}

json benchJson(const std::vector<MissionFile>& missions, const std::vector<BenchSummary>& summaries, unsigned k) {
  json out{{"rnsplan_version", RNSPLAN_VERSION}, {"seeds", {{"first", 1}, {"last", k}}}, {"missions", json::array()}};
  for (std::size_t i = 0; i < missions.size(); ++i) {
    const BenchSummary& s = summaries[i];
    json m{{"name", missions[i].name}, {"file", missions[i].path.generic_string()}};
    if (!s.invalid.empty()) {
      m["invalid"] = s.invalid;
    } else {
      m.update({{"runs", s.runs},
                {"solved", s.solved},
                {"crashed", s.crashed},
                {"success_rate", s.runs ? static_cast<double>(s.solved) / s.runs : 0.0},
                {"planning_time_s_median", finiteOrNull(s.plan_median_s)},
                {"planning_time_s_p90", finiteOrNull(s.plan_p90_s)},
                {"attitude_error_rad_median", finiteOrNull(s.attitude_median_rad)},
                {"duration_s_median", finiteOrNull(s.duration_median_s)},
                {"per_run", s.per_run}});
    }
    out["missions"].push_back(m);
  }
  return out;
}

// ---- the command ---------------------------------------------------------------------------

std::string progressLine(const MissionFile& m, const Run& run, const RunResult& r, bool bench) {
  std::string line = m.name + (bench ? " seed " + std::to_string(*run.seed) : "") + ": ";
  if (r.status != RunResult::Status::Done) {
    const Verdict v = verdictOf(m, r);
    return line + resultText(v);
  }
  const Metrics mt = metricsOf(r.report);
  char t[32];
  std::snprintf(t, sizeof t, " (%.2f s planning)", mt.planning_time_s);
  if (bench) return line + (mt.solved ? "solved" : "not solved") + t;
  return line + resultText(verdictOf(m, r)) + t;
}

int runRegress(const RegressCliOptions& opt) {
  pollInterrupts();
  // The report files are checked before hours of planning.
  const std::unique_ptr<OutputFile> junit = opt.junit.empty() ? nullptr : std::make_unique<OutputFile>(opt.junit);
  const std::unique_ptr<OutputFile> bench_json =
      opt.bench_json.empty() ? nullptr : std::make_unique<OutputFile>(opt.bench_json);
  const std::vector<MissionFile> missions = findMissions(opt.paths);
  const bool bench = opt.bench > 0;

  fs::path out_dir(opt.out_dir);
  const bool temporary_out = opt.out_dir.empty();
  if (temporary_out) {
    std::error_code ec;
    fs::create_directories("out/regress", ec);
    std::string pattern = "out/regress/run-XXXXXX";
    if (ec || !::mkdtemp(pattern.data()))
      throw EnvironmentError("out/regress", "cannot create a temporary output folder: " +
                                                (ec ? ec.message() : std::string(std::strerror(errno))) +
                                                " (give one with -o DIR)");
    out_dir = pattern;
  } else {
    OutputFolder(out_dir.string(), {}, {});  // the children's folders go there: writable?
  }

  std::vector<Run> runs;
  for (std::size_t i = 0; i < missions.size(); ++i) {
    if (!missions[i].mission) continue;
    const fs::path dir = out_dir / missions[i].key;
    if (!bench) runs.push_back(Run{i, std::nullopt, dir, opt.time_limit});
    for (unsigned seed = 1; seed <= opt.bench; ++seed)
      runs.push_back(Run{i, seed, dir / ("seed-" + std::to_string(seed)), opt.time_limit});
  }

  const bool progress = ::isatty(STDERR_FILENO) || runs.size() > kQuietRunCount;
  std::size_t finished = 0;
  const auto on_done = [&](std::size_t r, const RunResult& result) {
    if (!progress) return;
    std::fprintf(stderr, "[%zu/%zu] %s\n", ++finished, runs.size(),
                 progressLine(missions[runs[r].mission], runs[r], result, bench).c_str());
  };
  const std::vector<RunResult> results = runAll(missions, runs, opt.jobs, on_done);

  int exit_code = kExitOk;
  if (bench) {
    std::vector<BenchSummary> summaries;
    for (std::size_t i = 0; i < missions.size(); ++i) {
      summaries.push_back(summarize(missions[i], runs, results, i));
      if (!summaries.back().invalid.empty() || summaries.back().crashed) exit_code = kExitFailed;
    }
    std::printf("benchmark: %u runs per mission, seeds 1..%u, at most %u at once\n", opt.bench, opt.bench, opt.jobs);
    printBenchTable(missions, summaries);
    if (bench_json) bench_json->commit(benchJson(missions, summaries, opt.bench).dump(2) + "\n");
  } else {
    std::vector<Verdict> verdicts(missions.size());
    std::vector<const RunResult*> by_mission(missions.size(), nullptr);
    for (std::size_t r = 0; r < runs.size(); ++r) by_mission[runs[r].mission] = &results[r];
    std::size_t passed = 0, interrupted = 0, not_run = 0;
    for (std::size_t i = 0; i < missions.size(); ++i) {
      verdicts[i] = verdictOf(missions[i], by_mission[i] ? *by_mission[i] : RunResult{});
      passed += verdicts[i].kind == Verdict::Kind::Pass;
      interrupted += verdicts[i].kind == Verdict::Kind::Interrupted;
      not_run += verdicts[i].kind == Verdict::Kind::NotRun;
      if (verdicts[i].kind != Verdict::Kind::Pass) exit_code = kExitFailed;
    }
    printRegressTable(missions, verdicts);
    std::printf("%zu mission%s: %zu passed, %zu failed", missions.size(), missions.size() == 1 ? "" : "s", passed,
                missions.size() - passed - interrupted - not_run);
    if (interrupted) std::printf(", %zu interrupted", interrupted);
    if (not_run) std::printf(", %zu not run (interrupted)", not_run);
    std::printf("\n");
    if (junit) junit->commit(junitXml(missions, verdicts));
  }
  if (interruptFlag().load()) exit_code = kExitInterrupted;

  std::error_code ec;
  if (temporary_out && exit_code == kExitOk)
    fs::remove_all(out_dir, ec);
  else
    std::fprintf(stderr, "plan outputs in %s\n", out_dir.string().c_str());
  return exit_code;
}

}  // namespace

void setupRegress(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RegressCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "regress",
      "Scenario regression: plan every mission file found and check its \"expect\" block.\n"
      "PATHs are mission files or folders, searched recursively for *.json files whose top-level\n"
      "object has \"rnsplan\": 1 (other JSON is skipped). Each mission is planned by a child\n"
      "`rnsplan plan` (a mission with a \"control\" section: `rnsplan control`; at most N at once;\n"
      "results do not depend on N). Prints a table, one row\n"
      "per mission, PASS or FAIL with the unmet expectations.\n"
      "With --bench K: plans each mission K times with seeds 1..K and prints success rate,\n"
      "median and 90th-percentile planning time, median attitude error and path duration.\n"
      "Exit: 0 all pass (bench: every run finished); 1 a mission fails, is invalid, or crashed;\n"
      "2 a PATH does not exist, is not a mission, or holds none; 4 a report file or -o DIR cannot\n"
      "be written (checked before planning); 130 interrupted (the signal is passed on to the\n"
      "running plans, which are listed as interrupted).");
  sub->add_option("paths", opt->paths, "mission files and folders")->required();
  sub->add_option("-j,--jobs", opt->jobs, "plan up to N missions at once (default 1)")->check(CLI::PositiveNumber);
  auto* junit = sub->add_option("--junit", opt->junit, "also write the results as JUnit XML to FILE");
  auto* bench = sub->add_option("--bench", opt->bench, "benchmark: plan each mission K times, seeds 1..K")
                    ->check(CLI::PositiveNumber);
  sub->add_option("--bench-json", opt->bench_json, "with --bench: also write the figures as JSON to FILE")->needs(bench);
  junit->excludes(bench);
  sub->add_option("--time-limit", opt->time_limit,
                  "safety cap per task in seconds for every plan, overrides the missions' planner.time_limit_s "
                  "(a large cap lets only the work budgets end searches, so results do not depend on the "
                  "machine's speed)")
      ->check(CLI::PositiveNumber);
  sub->add_option("-o,--output", opt->out_dir,
                  "keep every plan's outputs in DIR/<mission>/ (default: a temporary folder under out/regress/, "
                  "removed when all pass)");
  sub->callback([opt, &exit_code] { exit_code = runRegress(*opt); });
}

}  // namespace rnsplan::cli
