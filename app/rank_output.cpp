#include "app/rank_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

namespace tmdopt::app {

namespace {
int g_saved_stderr = -1;  // ranks > 0: the stderr they were started with
/// How long a rank > 0 waits for rank 0 to end the job before it reports its own error.
constexpr std::chrono::seconds kRootGrace{5};
}  // namespace

void quiet_other_ranks(const parallel::Communicator& ranks) {
  if (ranks.is_root()) return;
  std::cout.flush();
  std::cerr.flush();
  g_saved_stderr = ::dup(STDERR_FILENO);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  ::dup2(null, STDOUT_FILENO);
  ::dup2(null, STDERR_FILENO);
  ::close(null);
}

int fail_job(const parallel::Communicator& ranks, const std::string& line, int code) {
  if (ranks.size() == 1) {
    std::cerr << line << "\n";
    return code;
  }
  if (ranks.is_root()) {
    std::cerr << line << "\n" << std::flush;
    ranks.abort(code);
  }
  std::this_thread::sleep_for(kRootGrace);
  const std::string text = line + " (rank " + std::to_string(ranks.rank()) + ")\n";
  if (g_saved_stderr >= 0) {
    const ssize_t written = ::write(g_saved_stderr, text.data(), text.size());
    (void)written;  // nothing more to do if even this fails
  }
  ranks.abort(code);
  return code;  // not reached (abort ends every process); GCC does not see [[noreturn]] through the virtual
}

}  // namespace tmdopt::app
