// Test helpers shared by the tests that run the rnsplan executable (RNSPLAN_CLI): one run with
// its exit code, output and peak memory, a run in the background (to signal it), and a fresh
// temporary folder per test.
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace rnsplan::test {

struct CliRun {
  int exit_code = -1;    // the exit status, or 128 + the signal that killed it (139: SIGSEGV)
  std::string out, err;  // stdout, stderr
  long peak_rss_kb = 0;  // the child's peak resident memory (getrusage), KiB
  std::string output() const { return out + err; }
};

// Runs `RNSPLAN_CLI args` through /bin/sh (args are shell words; redirections allowed).
CliRun runCli(const std::string& args);

// `RNSPLAN_CLI args` started like runCli, without waiting for it; `before` is a shell command
// run first in the same shell (e.g. "ulimit -f 8").
class BackgroundCli {
 public:
  explicit BackgroundCli(const std::string& args, const std::string& before = "");
  ~BackgroundCli();  // waits for the child if wait() was not called
  BackgroundCli(const BackgroundCli&) = delete;
  BackgroundCli& operator=(const BackgroundCli&) = delete;
  pid_t pid() const { return pid_; }
  // What the child has written to stderr so far.
  std::string errSoFar() const;
  CliRun wait();

 private:
  pid_t pid_ = -1;
  std::FILE* out_ = nullptr;
  std::FILE* err_ = nullptr;
};

// The bytes of the file at path ("" when it cannot be read).
std::string readFile(const std::filesystem::path& path);

// The first line of `text`, without its newline.
std::string firstLine(const std::string& text);

// A fresh folder rnsplan_<name>_<pid> under the system's temporary folder, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` (bytes as given) to path()/name and returns that path.
  std::string file(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace rnsplan::test
