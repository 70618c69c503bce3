// Termination signals for every subcommand. SIGINT, SIGTERM and SIGHUP (Ctrl-C, `timeout`, CI
// cancellation, a closed terminal) end a command with exit 130 and "interrupted by SIGTERM" on
// stderr. A command that writes files (plan, regress) polls instead: the signal sets a flag that
// the planners check while they search and the command checks between its phases
// (throwIfInterrupted), so that it still writes its report where it can and is never stopped
// between a temporary file and its rename. SIGPIPE and SIGXFSZ are ignored: a closed stdout and a
// file-size limit become write errors (EPIPE, EFBIG) that the writers report. regress registers
// its children, to which the signal is forwarded. A SIGHUP ignored at start (nohup) stays ignored.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace rnsplan::cli {

// Installs the handlers (main, before anything else runs): a signal ends the process at once.
void installSignalHandlers();
// From now on a signal only sets interruptFlag().
void pollInterrupts();
const std::atomic<bool>& interruptFlag();

// Thrown by throwIfInterrupted; main prints it and exits 130.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Throws Interrupted ("interrupted by SIGTERM") when a signal has arrived.
void throwIfInterrupted();

// regress: room for `count` children (call before the first forwardSignalsTo); a signal is sent
// on to every registered child.
void reserveSignalForwarding(std::size_t count);
void forwardSignalsTo(pid_t child);
void stopForwardingTo(pid_t child);

}  // namespace rnsplan::cli
