#include "optim/signal_cleanup.hpp"

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace tmdopt::optim {

namespace {

constexpr std::size_t kSlots = 64;
constexpr std::size_t kPathBytes = 4096;

// A slot is claimed (state 1) while it is being filled, then published (state 2); the handler reads only
// published slots. Writers never reuse a slot before setting it back to 0.
struct TempSlot {
  std::atomic<int> state{0};
  char path[kPathBytes] = {};
};
std::array<TempSlot, kSlots> g_temp_slots;
std::array<std::atomic<pid_t>, kSlots> g_children{};

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

std::atomic<bool> g_graceful{false};
std::atomic<int> g_stop_signal{0};
std::atomic<unsigned> g_grace_s{0};

[[noreturn]] void cleanup_and_die(int sig) {
  for (auto& s : g_temp_slots)
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  for (auto& c : g_children) {
    const pid_t pid = c.load(std::memory_order_acquire);
    if (pid > 0) ::kill(pid, SIGTERM);
  }
  // Die of the signal itself, so that the parent shell sees it (128 + sig) and stops a script. Called from
  // a handler whose mask blocks `sig` (a second signal, or SIGALRM's handler), raise() alone would only
  // leave it pending and return into the handler; unblocking it delivers it now (sigprocmask(2) is
  // async-signal-safe). _exit is the fallback should the default action somehow not end the process.
  std::signal(sig, SIG_DFL);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, sig);
  std::raise(sig);
  ::sigprocmask(SIG_UNBLOCK, &only, nullptr);
  ::_exit(128 + sig);
}

void say(const char* text) {
  (void)!::write(STDERR_FILENO, text, std::strlen(text));  // strlen is async-signal-safe (POSIX.1-2016)
}

extern "C" void on_signal(int sig) {
  const int pending = g_stop_signal.load();
  if (sig == SIGALRM) {  // the grace period is over
    say("tmdopt: grace period over: abandoning the evaluations in flight\n");
    cleanup_and_die(pending != 0 ? pending : SIGTERM);
  }
  if (!g_graceful.load() || pending != 0) cleanup_and_die(pending != 0 ? pending : sig);
  g_stop_signal.store(sig);
  say("tmdopt: stop requested: finishing the evaluations in flight (a second signal stops at once)\n");
  ::alarm(g_grace_s.load());
}

}  // namespace

void install_signal_cleanup() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  for (int sig : kSignals) {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int other : kSignals) sigaddset(&sa.sa_mask, other);  // one cleanup at a time
    sigaddset(&sa.sa_mask, SIGALRM);
    sa.sa_flags = SA_RESTART;  // a graceful stop returns: system calls in progress go on
    struct sigaction old {};
    ::sigaction(sig, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring what the user asked to ignore
    ::sigaction(sig, &sa, nullptr);
  }
}

void enable_graceful_stop(unsigned grace_s) {
  g_grace_s.store(grace_s < 1 ? 1 : grace_s);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int other : kSignals) sigaddset(&sa.sa_mask, other);
  sigaddset(&sa.sa_mask, SIGALRM);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGALRM, &sa, nullptr);
  g_graceful.store(true);
}

int stop_signal() {
  return g_stop_signal.load(std::memory_order_relaxed);
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal);
  }
}

TempFileGuard::TempFileGuard(const std::string& path) {
  if (path.size() >= kPathBytes) return;
  for (std::size_t i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_temp_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_temp_slots[i].path, path.c_str(), path.size() + 1);
    g_temp_slots[i].state.store(2, std::memory_order_release);
    slot_ = static_cast<int>(i);
    return;
  }
}

TempFileGuard::~TempFileGuard() {
  if (slot_ >= 0) g_temp_slots[static_cast<std::size_t>(slot_)].state.store(0, std::memory_order_release);
}

ChildGuard::ChildGuard(pid_t pid) {
  for (std::size_t i = 0; i < kSlots; ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, pid)) {
      slot_ = static_cast<int>(i);
      return;
    }
  }
}

ChildGuard::~ChildGuard() {
  if (slot_ >= 0) g_children[static_cast<std::size_t>(slot_)].store(0, std::memory_order_release);
}

}  // namespace tmdopt::optim
