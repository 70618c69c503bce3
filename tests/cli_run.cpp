// See cli_run.hpp. fork + exec + wait4 instead of popen/system: wait4 returns the child's
// resource usage (peak memory), and stdout and stderr are kept apart.
#include "cli_run.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace rnsplan::test {
namespace {

std::string readAll(std::FILE* file) {
  std::string text;
  std::rewind(file);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
  std::fclose(file);
  return text;
}

}  // namespace

CliRun runCli(const std::string& args) {
  CliRun r;
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  if (!out || !err) return r;
  // exec: the shell becomes rnsplan, so that wait4 measures rnsplan itself.
  const std::string command = "exec " + std::string(RNSPLAN_CLI) + " " + args;
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    ::dup2(::fileno(out), 1);
    ::dup2(::fileno(err), 2);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (pid > 0 && ::wait4(pid, &status, 0, &usage) == pid) {
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
    r.peak_rss_kb = usage.ru_maxrss;
  }
  r.out = readAll(out);
  r.err = readAll(err);
  return r;
}

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

TempDir::TempDir(const std::string& name)
    : path_(std::filesystem::temp_directory_path() / ("rnsplan_" + name + "_" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::file(const std::string& name, const std::string& text) const {
  const std::filesystem::path p = path_ / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

}  // namespace rnsplan::test
