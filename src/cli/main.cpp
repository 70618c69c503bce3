// Entry point of `rnsplan`: wires the subcommands, installs the signal handlers and maps
// failures to exit codes (commands.hpp), stdout write errors included.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>

#include "cli/commands.hpp"
#include "cli/signals.hpp"
#include "model/errors.hpp"
#include "model/limits.hpp"

CLI::Validator rnsplan::cli::finiteIn(double lo, double hi) {
  const std::string range = "[" + rnsplan::shortNumber(lo) + ", " + rnsplan::shortNumber(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(v >= lo && v <= hi)) return text + " is not a number in " + range;
        return "";
      },
      "in " + range);
}

namespace {

// exit_code, unless what was printed could not be written: a full disk or a broken device
// behind stdout is exit 4. A reader that closed its pipe (`rnsplan plan ... | head -1`) read
// what it wanted: the command's own code stands.
int afterFlushingStdout(int exit_code) {
  errno = 0;
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return exit_code;
  const int error = errno;
  if (error == EPIPE) return exit_code;
  std::cerr << "error: stdout: cannot write the output: " << (error ? std::strerror(error) : "write error") << "\n";
  return rnsplan::cli::kExitEnvironment;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rnsplan::cli;
  installSignalHandlers();
  CLI::App app{"rnsplan " RNSPLAN_VERSION
               " - reactionless motion planning for free-floating spacecraft manipulators.\n"
               "Plans arm motions whose reaction on the spacecraft lies in the Reaction Null-Space,\n"
               "so the base attitude is not disturbed. Robot: URDF; operation: JSON mission file.\n"
               "Exit codes: 0 success; 1 not solved, outside limits or a failing regression; 2 invalid\n"
               "input (the message names the file, the place and the fix); 3 internal error; 4 the\n"
               "environment refused (disk full, permission denied, a folder or stdout not writable: the\n"
               "message names the path); 130 interrupted (SIGINT, SIGTERM, SIGHUP)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rnsplan " RNSPLAN_VERSION);
  int exit_code = kExitOk;
  setupPlan(app, exit_code);
  setupCheck(app, exit_code);
  setupInspect(app, exit_code);
  setupSimulate(app, exit_code);
  setupRegress(app, exit_code);
  setupIdentify(app, exit_code);
  setupControl(app, exit_code);
  setupCollisions(app, exit_code);
  setupPlot(app, exit_code);
  setupReplay(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitInvalidInput;
  } catch (const rnsplan::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return afterFlushingStdout(kExitInvalidInput);
  } catch (const rnsplan::EnvironmentError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return afterFlushingStdout(kExitEnvironment);
  } catch (const Interrupted& e) {
    std::cerr << e.what() << "\n";
    return afterFlushingStdout(kExitInterrupted);
  } catch (const std::bad_alloc&) {  // the machine's memory, not a bug (the limits keep valid input far below it)
    std::cerr << "error: out of memory\n";
    return kExitEnvironment;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return afterFlushingStdout(exit_code);
}
