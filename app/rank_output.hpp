#pragma once
// What each process of an MPI job prints. Rank 0 writes every output and every message; ranks > 0 print
// nothing (their stdout and stderr go to /dev/null from the start) — with one exception: an error of
// their own that rank 0 did not end the job for.

#include <string>

#include "parallel/communicator.hpp"

namespace tmdopt::app {

/// Ranks > 0: stdout and stderr to /dev/null (the original stderr kept for fail_job). Rank 0: nothing.
void quiet_other_ranks(const parallel::Communicator& ranks);

/// Reports `line` ("tmdopt: error: ...") and returns `code` in a one-process run. In an MPI job the other
/// ranks may be waiting for this one in a collective, so the job is ended (Communicator::abort): rank 0
/// prints the line and aborts at once; a rank > 0 first gives rank 0 a few seconds to end the job (it
/// normally meets the same error, a configuration error, and says it once), then prints its line with its
/// rank to the original stderr and aborts.
int fail_job(const parallel::Communicator& ranks, const std::string& line, int code);

}  // namespace tmdopt::app
