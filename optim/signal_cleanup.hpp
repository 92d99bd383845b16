#pragma once
// What a run leaves behind when it is interrupted: nothing. Temp files of atomic writes (json_io.hpp) and
// child processes (child_process.hpp) are registered here while they exist; on SIGINT, SIGTERM or SIGHUP
// the handler removes every registered temp file, sends SIGTERM to every registered child, and then lets
// the signal take its default course (the process dies of it, so the shell sees 130 for Ctrl-C).
//
// The registry is a fixed table of slots written with atomics only, so the handler touches nothing but
// async-signal-safe calls (unlink(2), kill(2), signal(2), raise(3), write(2), alarm(2)).
//
// Graceful stop (`tmdopt suite`, `tmdopt study`, which keep a journal): after enable_graceful_stop(), the
// first signal only records itself (stop_signal()), says so on stderr and arms alarm(grace_s); the harness
// reads stop_signal() before every evaluation and ends the run (StopRequested, optim/harness.hpp), so the
// evaluations in flight finish, the journal is committed and the command exits with 128 + signal and the
// line that resumes it. A second signal, or the grace period running out (SIGALRM), takes the immediate
// path above.

#include <sys/types.h>
#include <cstddef>
#include <string>

namespace tmdopt::optim {

/// Installs the handler for SIGINT, SIGTERM and SIGHUP (once; later calls do nothing). main() calls it.
void install_signal_cleanup();

/// Seconds a graceful stop waits for the evaluations in flight before abandoning them (suite, study).
inline constexpr unsigned kGraceS = 30;

/// Turns the first SIGINT/SIGTERM/SIGHUP into a stop request (see above); `grace_s` >= 1 seconds later, or
/// at a second signal, the process is cleaned up and dies of the first signal.
void enable_graceful_stop(unsigned grace_s);

/// The signal of a pending graceful stop, or 0.
int stop_signal();

/// "SIGINT", "SIGTERM", "SIGHUP", or "signal N".
std::string signal_name(int signal);

/// A temp file that the signal handler removes while this object lives. Paths longer than the slot
/// (4095 bytes) or more than 64 at once are simply not registered (the normal paths still remove them).
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::string& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

 private:
  int slot_ = -1;
};

/// A child process that the signal handler terminates while this object lives.
class ChildGuard {
 public:
  explicit ChildGuard(pid_t pid);
  ~ChildGuard();
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace tmdopt::optim
