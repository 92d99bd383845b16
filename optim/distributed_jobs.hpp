#pragma once
// run_jobs: the one place where whole independent jobs (a campaign's runs, a study table's runs, the
// study's simulations) are spread over the ranks of an MPI job (parallel/communicator.hpp) and over the
// threads of each rank, and where their results come back to rank 0.
//
//   1. assign_jobs() gives each job a rank (longest first to the least-loaded rank; equal costs spread in
//      a fixed scrambled order). The assignment depends only on the costs and the number of ranks.
//   2. Every rank runs its jobs on `threads` threads (optim::parallel_for).
//   3. Rank 0 receives every result through `deliver(k, result)`: its own as each finishes (called under a
//      mutex, so one at a time, from its worker threads), then the other ranks' after one gather
//      (decoded, in job order, from the calling thread). This is the gather point: whatever must see every
//      finished job on rank 0 (outputs, a journal) hangs on `deliver`. Other ranks deliver nothing.
//   4. The returned JobsTiming says how long each rank computed, how long rank 0 waited in the gather and
//      how long it took to deliver the others' results: the imbalance and rank-0 I/O that limit scaling.
//   5. A job that throws does not stop the others; when all are done (and gathered), rank 0 rethrows the
//      failure of the lowest-numbered failed job (another rank's as std::runtime_error with its message),
//      and every other rank its own first failure, if any.
// Each job must compute the same result wherever it runs (its own seed, its own harness): then the results,
// and everything made from them, are the same for any number of ranks and threads.

#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "optim/parallel_for.hpp"
#include "parallel/bytes.hpp"
#include "parallel/communicator.hpp"

namespace tmdopt::optim {

/// The rank of each of cost.size() jobs: jobs by decreasing cost (ties in a fixed scrambled order of their
/// indices, so that no period of the job list lines up with the ranks), each to the rank with the least
/// assigned cost so far (ties: fewer jobs, then lower rank) — Graham's LPT rule, whose longest rank is
/// within 4/3 of the best possible for exact costs (Graham, SIAM J. Appl. Math. 17(2), 1969). Equal costs
/// give every rank floor(n / ranks) or ceil(n / ranks) jobs. Costs must be >= 0 and finite
/// (std::invalid_argument otherwise).
std::vector<unsigned> assign_jobs(const std::vector<double>& cost, unsigned ranks);

template <class T>
struct DistributedJobs {
  std::size_t count = 0;
  std::vector<double> cost;                       ///< an estimate per job (any unit); empty: all equal
  std::function<T(std::size_t)> run;              ///< computes job k (any rank, any thread)
  std::function<std::string(const T&)> encode;    ///< a result as bytes, on the rank that ran it
  std::function<T(const std::string&)> decode;    ///< and back, on rank 0
  std::function<void(std::size_t, T&&)> deliver;  ///< rank 0: job k's result
};

/// Where the time of run_jobs went (rank 0's view; on other ranks busy_s holds only their own).
struct JobsTiming {
  std::vector<double> busy_s;  ///< per rank: from the start of its share to its last job's end
  double gather_s = 0.0;       ///< rank 0: waiting for and receiving the other ranks' results
  double deliver_s = 0.0;      ///< rank 0: decoding and delivering them (outputs written in deliver)
  /// (max busy − mean busy) / max busy: the fraction of the slowest rank's time the others sat idle.
  double imbalance() const;
  /// "12 jobs on 3 ranks x 2 threads: busy 1.2, 1.1, 1.3 s (imbalance 5 %), gather 0.01 s, deliver 0.02 s"
  std::string describe(std::size_t jobs, unsigned threads) const;
};

template <class T>
JobsTiming run_jobs(const parallel::Communicator& comm, unsigned threads, const DistributedJobs<T>& jobs) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  JobsTiming timing;
  timing.busy_s.assign(comm.size(), 0.0);
  const auto started = Clock::now();
  const std::size_t n = jobs.count;
  const std::vector<unsigned> owner =
      assign_jobs(jobs.cost.empty() ? std::vector<double>(n, 1.0) : jobs.cost, comm.size());
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < n; ++k)
    if (owner[k] == comm.rank()) mine.push_back(k);
  const bool root = comm.is_root();
  std::vector<std::string> encoded(root ? 0 : mine.size());
  std::vector<std::exception_ptr> failed(mine.size());
  std::mutex deliver_mutex;
  optim::parallel_for(mine.size(), threads, [&](std::size_t i) {
    try {
      T result = jobs.run(mine[i]);
      if (root) {
        std::lock_guard<std::mutex> lock(deliver_mutex);
        jobs.deliver(mine[i], std::move(result));
      } else {
        encoded[i] = jobs.encode(result);
      }
    } catch (...) {
      failed[i] = std::current_exception();
    }
  });
  timing.busy_s[comm.rank()] = seconds_since(started);
  auto first_failure = [&]() -> std::pair<std::size_t, std::exception_ptr> {
    for (std::size_t i = 0; i < mine.size(); ++i)
      if (failed[i]) return {mine[i], failed[i]};
    return {n, nullptr};
  };
  auto [fail_k, fail] = first_failure();
  if (comm.size() > 1) {
    // One message per rank: for each of its jobs, the job number, whether it failed, and the result's
    // bytes (or the failure's text).
    parallel::ByteWriter w;
    w.put(timing.busy_s[comm.rank()]);
    if (!root)
      for (std::size_t i = 0; i < mine.size(); ++i) {
        w.put<std::uint64_t>(mine[i]);
        w.put<std::uint8_t>(failed[i] ? 1 : 0);
        std::string text;
        if (failed[i]) try {
            std::rethrow_exception(failed[i]);
          } catch (const std::exception& e) {
            text = e.what();
          } catch (...) {
            text = "unknown exception";
          }
        w.put_string(failed[i] ? text : encoded[i]);
        encoded[i].clear();
      }
    const auto gather_start = Clock::now();
    const std::vector<std::string> parts = comm.gather(w.take());
    timing.gather_s = seconds_since(gather_start);
    const auto deliver_start = Clock::now();
    if (root) {
      std::vector<std::string> remote(n);
      std::vector<char> remote_failed(n, 0), present(n, 0);
      for (std::size_t r = 1; r < parts.size(); ++r) {
        parallel::ByteReader in(parts[r]);
        timing.busy_s[r] = in.get<double>();
        while (!in.done()) {
          const auto k = in.get<std::uint64_t>();
          if (k >= n || owner[k] != r)
            throw std::runtime_error("parallel: rank " + std::to_string(r) + " returned job " +
                                     std::to_string(k) + ", which is not its");
          remote_failed[k] = in.get<std::uint8_t>();
          remote[k] = in.get_string();
          present[k] = 1;
        }
      }
      for (std::size_t k = 0; k < n && k < fail_k; ++k) {
        if (owner[k] == 0) continue;
        if (!present[k])
          throw std::runtime_error("parallel: job " + std::to_string(k) + " never came back from rank " +
                                   std::to_string(owner[k]));
        if (remote_failed[k]) {
          fail_k = k;
          fail = std::make_exception_ptr(std::runtime_error(remote[k]));
          break;
        }
      }
      if (!fail)
        for (std::size_t k = 0; k < n; ++k)
          if (owner[k] != 0) {
            jobs.deliver(k, jobs.decode(remote[k]));
            std::string().swap(remote[k]);
          }
      timing.deliver_s = seconds_since(deliver_start);
    }
  }
  if (fail) std::rethrow_exception(fail);
  return timing;
}

}  // namespace tmdopt::optim
