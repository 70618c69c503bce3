// See cli_run.hpp. fork + exec + wait4 instead of popen/system: wait4 returns the child's
// resource usage (peak memory), stdout and stderr are kept apart, and the pid can be signalled.
#include "cli_run.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace rnsplan::test {
namespace {

std::string readAll(std::FILE* file) {
  std::string text;
  std::rewind(file);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
  return text;
}

}  // namespace

BackgroundCli::BackgroundCli(const std::string& args, const std::string& before)
    : out_(std::tmpfile()), err_(std::tmpfile()) {
  if (!out_ || !err_) return;
  // exec: the shell becomes rnsplan, so that wait4 measures (and kill reaches) rnsplan itself.
  const std::string command = (before.empty() ? "" : before + "; ") + "exec " + std::string(RNSPLAN_CLI) + " " + args;
  pid_ = ::fork();
  if (pid_ == 0) {  // only async-signal-safe calls until exec
    ::dup2(::fileno(out_), 1);
    ::dup2(::fileno(err_), 2);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
}

BackgroundCli::~BackgroundCli() {
  if (pid_ > 0) wait();
  if (out_) std::fclose(out_);
  if (err_) std::fclose(err_);
}

std::string BackgroundCli::errSoFar() const {
  if (!err_) return "";
  std::string text;
  char buffer[4096];
  for (::ssize_t n, at = 0; (n = ::pread(::fileno(err_), buffer, sizeof buffer, at)) > 0; at += n)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

CliRun BackgroundCli::wait() {
  CliRun r;
  int status = 0;
  struct rusage usage {};
  if (pid_ > 0 && ::wait4(pid_, &status, 0, &usage) == pid_) {
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
    r.peak_rss_kb = usage.ru_maxrss;
  }
  pid_ = -1;
  if (out_) r.out = readAll(out_);
  if (err_) r.err = readAll(err_);
  return r;
}

CliRun runCli(const std::string& args) { return BackgroundCli(args).wait(); }

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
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
