// The subcommands of `rnsplan`. Each has an options struct filled by CLI11, a setup function
// that declares its options, and a run function returning the process exit code
// (SPEC.md: 0 ok, 1 not solved / outside limits, 2 invalid input, 3 internal error; README:
// 4 the environment refused an operation, 130 interrupted).
#pragma once

#include <CLI/CLI.hpp>

namespace rnsplan::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitInvalidInput = 2;
constexpr int kExitInternalError = 3;
constexpr int kExitEnvironment = 4;  // disk full, permission denied, a folder or stdout not writable
constexpr int kExitInterrupted = 130;  // SIGINT, SIGTERM, SIGHUP

// A CLI11 check: a finite number in [lo, hi]. CLI11's PositiveNumber lets "nan" through (every
// comparison with NaN is false), which the run functions then fail on as an internal error.
CLI::Validator finiteIn(double lo, double hi);

// Each setup adds its subcommand to app; when that subcommand runs, exit_code receives the
// result of its run function.
void setupInspect(CLI::App& app, int& exit_code);
void setupPlan(CLI::App& app, int& exit_code);
void setupCheck(CLI::App& app, int& exit_code);
void setupSimulate(CLI::App& app, int& exit_code);
void setupRegress(CLI::App& app, int& exit_code);
void setupIdentify(CLI::App& app, int& exit_code);
void setupControl(CLI::App& app, int& exit_code);
void setupCollisions(CLI::App& app, int& exit_code);
void setupPlot(CLI::App& app, int& exit_code);
void setupReplay(CLI::App& app, int& exit_code);

}  // namespace rnsplan::cli
