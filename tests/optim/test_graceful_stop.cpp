// The graceful stop of optim/signal_cleanup.hpp in a child process (fork), where a signal can be taken
// for real: the first SIGTERM only records itself; a second one, or the grace period running out while an
// "evaluation" is still in flight, takes the immediate path — registered temp files removed, the process
// dead of the first signal (so a shell sees 128 + 15). Nothing here asserts a duration: the child that
// outlives its grace period is stopped by the alarm whatever the machine's speed (it would otherwise sleep
// for 600 s, and the test's CTest timeout would report it).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "optim/signal_cleanup.hpp"

namespace tmdopt::optim {
namespace {

namespace fs = std::filesystem;

struct ChildEnd {
  bool signalled = false;
  int signal = 0;
  int exit_code = -1;
};

/// Runs `body` in a forked child with the handler installed and graceful stop enabled (grace 1 s); the
/// child's stderr goes to `err_path`.
template <class Body>
ChildEnd run_child(const std::string& err_path, Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(err_path.c_str(), "w", stderr)) ::_exit(126);
    install_signal_cleanup();
    enable_graceful_stop(1);
    ::_exit(body());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ChildEnd end;
  end.signalled = WIFSIGNALED(status);
  if (end.signalled) end.signal = WTERMSIG(status);
  if (WIFEXITED(status)) end.exit_code = WEXITSTATUS(status);
  return end;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class GracefulStop : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tmdopt-graceful-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(GracefulStop, TheFirstSignalIsOnlyRecorded) {
  const fs::path err = dir_ / "err.txt";
  const ChildEnd end = run_child(err.string(), [] {
    std::raise(SIGTERM);
    // Still alive: the harness would now end the run; here the child reports what it saw and leaves
    // before the alarm.
    ::alarm(0);
    return stop_signal() == SIGTERM ? 7 : 1;
  });
  EXPECT_FALSE(end.signalled);
  EXPECT_EQ(end.exit_code, 7);
  EXPECT_NE(read_all(err).find("stop requested"), std::string::npos) << read_all(err);
}

TEST_F(GracefulStop, TheGracePeriodRunningOutAbandonsTheWorkAndCleansUp) {
  const fs::path err = dir_ / "err.txt", temp = dir_ / ".out.json.tmp-grace";
  std::ofstream(temp) << "partial";
  const ChildEnd end = run_child(err.string(), [&] {
    const TempFileGuard guard(temp.string());
    std::raise(SIGTERM);
    // An evaluation that does not finish within the grace period (1 s): the alarm's handler ends the
    // process in the middle of it.
    for (int i = 0; i < 600; ++i) ::sleep(1);
    return 3;  // never reached
  });
  EXPECT_TRUE(end.signalled);
  EXPECT_EQ(end.signal, SIGTERM);  // dies of the first signal, not of the alarm
  EXPECT_FALSE(fs::exists(temp));  // the registered temp file is gone
  // Once each: the immediate path does not return into the handler (it used to, and said "stop
  // requested" a second time before the pending signal ended the process).
  const std::string text = read_all(err);
  EXPECT_EQ(count_of(text, "stop requested"), 1u) << text;
  EXPECT_EQ(count_of(text, "grace period over"), 1u) << text;
}

TEST_F(GracefulStop, ASecondSignalStopsAtOnce) {
  const fs::path err = dir_ / "err.txt", temp = dir_ / ".out.json.tmp-second";
  std::ofstream(temp) << "partial";
  const ChildEnd end = run_child(err.string(), [&] {
    const TempFileGuard guard(temp.string());
    std::raise(SIGINT);
    std::raise(SIGTERM);  // the second signal: immediate path, dying of the first (SIGINT)
    return 4;             // never reached
  });
  EXPECT_TRUE(end.signalled);
  EXPECT_EQ(end.signal, SIGINT);
  EXPECT_FALSE(fs::exists(temp));
  const std::string text = read_all(err);
  EXPECT_EQ(count_of(text, "stop requested"), 1u) << text;
  EXPECT_EQ(count_of(text, "grace period over"), 0u) << text;
}

}  // namespace
}  // namespace tmdopt::optim
