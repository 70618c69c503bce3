// The handler only touches lock-free atomics and calls async-signal-safe functions (write,
// kill, _exit); the child slots are allocated before the first child is registered.
#include "cli/signals.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include "cli/commands.hpp"

namespace rnsplan::cli {
namespace {

std::atomic<bool> g_interrupt{false};
std::atomic<bool> g_polled{false};
std::atomic<int> g_signal{0};
std::unique_ptr<std::atomic<pid_t>[]> g_children;
std::atomic<std::size_t> g_child_slots{0};

const char* signalName(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
  }
  return "a signal";
}

extern "C" void onTerminationSignal(int sig) {
  const int saved_errno = errno;
  g_signal.store(sig);
  g_interrupt.store(true);
  const std::size_t slots = g_child_slots.load();
  for (std::size_t i = 0; i < slots; ++i)
    if (const pid_t child = g_children[i].load(); child > 0) ::kill(child, sig);
  if (!g_polled.load()) {
    for (const char* text : {"interrupted by ", signalName(sig), "\n"})
      if (::write(STDERR_FILENO, text, std::strlen(text)) < 0) break;
    ::_exit(kExitInterrupted);
  }
  errno = saved_errno;
}

}  // namespace

void installSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onTerminationSignal;
  sigemptyset(&action.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, sig);  // one handler at a time
  action.sa_flags = SA_RESTART;
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    // Under nohup, SIGHUP stays ignored.
    if (sig == SIGHUP && ::sigaction(sig, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &action, nullptr);
  }
  ::signal(SIGPIPE, SIG_IGN);
  ::signal(SIGXFSZ, SIG_IGN);
}

void pollInterrupts() { g_polled.store(true); }

const std::atomic<bool>& interruptFlag() { return g_interrupt; }

void throwIfInterrupted() {
  if (g_interrupt.load()) throw Interrupted(std::string("interrupted by ") + signalName(g_signal.load()));
}

void reserveSignalForwarding(std::size_t count) {
  g_child_slots.store(0);
  g_children = std::make_unique<std::atomic<pid_t>[]>(count);
  for (std::size_t i = 0; i < count; ++i) g_children[i].store(0);
  g_child_slots.store(count);
}

void forwardSignalsTo(pid_t child) {
  for (std::size_t i = 0; i < g_child_slots.load(); ++i) {
    pid_t empty = 0;
    if (g_children[i].compare_exchange_strong(empty, child)) break;
  }
  // A signal that arrived before the child was registered reaches it here.
  if (g_interrupt.load()) ::kill(child, g_signal.load());
}

void stopForwardingTo(pid_t child) {
  for (std::size_t i = 0; i < g_child_slots.load(); ++i) {
    pid_t expected = child;
    if (g_children[i].compare_exchange_strong(expected, 0)) break;
  }
}

}  // namespace rnsplan::cli
