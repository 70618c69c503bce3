// Entry point of `rnsplan`: wires the subcommands and maps failures to exit codes.
#include <cstdlib>
#include <iostream>

#include "cli/commands.hpp"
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

int main(int argc, char** argv) {
  using namespace rnsplan::cli;
  CLI::App app{"rnsplan " RNSPLAN_VERSION
               " - reactionless motion planning for free-floating spacecraft manipulators.\n"
               "Plans arm motions whose reaction on the spacecraft lies in the Reaction Null-Space,\n"
               "so the base attitude is not disturbed. Robot: URDF; operation: JSON mission file."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rnsplan " RNSPLAN_VERSION);
  int exit_code = kExitOk;
  setupPlan(app, exit_code);
  setupCheck(app, exit_code);
  setupInspect(app, exit_code);
  setupSimulate(app, exit_code);
  setupRegress(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitInvalidInput;
  } catch (const rnsplan::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return exit_code;
}
