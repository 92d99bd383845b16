#pragma once
// run_jobs: the one place where whole independent jobs (a campaign's runs, a study table's runs, the
// study's simulations) are spread over the ranks of an MPI job (parallel/communicator.hpp) and over the
// threads of each rank, and where their results come back to rank 0.
//
//   1. assign_jobs() gives each job a rank (longest first to the least-loaded rank; equal costs spread in
//      a fixed scrambled order). The assignment depends only on the costs and the number of ranks.
//   2. Every rank runs its jobs on `threads` threads (optim::parallel_for).
//   3. Rank 0 receives every result through `deliver(k, result)`: its own as each finishes (called under a
//      mutex, so one at a time, from its worker threads), the other ranks' after each gather (decoded, in
//      job order, from the calling thread). This is the gather point: whatever must see every finished
//      job on rank 0 (outputs, a journal) hangs on `deliver`. Other ranks deliver nothing. With
//      `rounds` R > 1 (several ranks only) each rank runs its jobs in R consecutive parts with a gather
//      after each, so the other ranks' results reach rank 0 while the job goes on (a journal on rank 0 then
//      holds every part gathered so far when the job is killed), at the cost of R waits for the slowest
//      rank of each part.
//   4. The returned JobsTiming says how long each rank computed, how long rank 0 waited in the gather and
//      how long it took to deliver the others' results: the imbalance and rank-0 I/O that limit scaling.
//   5. A job that throws does not stop the others of its part; when the part is done (and gathered), no
//      later part starts on any rank (rank 0 says so to all after each gather), rank 0 rethrows the failure
//      of the lowest-numbered failed job it knows of (another rank's as std::runtime_error with its
//      message), and every other rank its own first failure, if any. With one part (one rank, or R = 1)
//      every job runs.
// Each job must compute the same result wherever it runs (its own seed, its own harness): then the results,
// and everything made from them, are the same for any number of ranks and threads.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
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

/// Where a rank's jobs (`jobs`, in job order) are cut into `parts` consecutive parts of about equal cost:
/// job i goes to part ⌊parts · (cost of jobs before it) / (cost of all)⌋ (equal costs: ⌊parts · i / n⌋), so
/// that every rank's part r holds about the same share of its work and the parts end together. Returns
/// parts + 1 offsets into `jobs` (part r is [b[r], b[r+1])); `cost` is indexed by job (empty: all equal).
std::vector<std::size_t> part_bounds(const std::vector<std::size_t>& jobs, const std::vector<double>& cost,
                                     std::size_t parts);

template <class T>
struct DistributedJobs {
  std::size_t count = 0;
  std::vector<double> cost;                       ///< an estimate per job (any unit); empty: all equal
  std::function<T(std::size_t)> run;              ///< computes job k (any rank, any thread)
  std::function<std::string(const T&)> encode;    ///< a result as bytes, on the rank that ran it
  std::function<T(const std::string&)> decode;    ///< and back, on rank 0
  std::function<void(std::size_t, T&&)> deliver;  ///< rank 0: job k's result
  /// Parts each rank's share is run in, a gather after each (point 3); >= 1, used with several ranks.
  std::size_t rounds = 1;
};

/// Where the time of run_jobs went (rank 0's view; on other ranks busy_s holds only their own).
struct JobsTiming {
  std::vector<double> busy_s;  ///< per rank: the time it spent computing its parts (waits left out)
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
  const std::size_t n = jobs.count;
  const std::vector<unsigned> owner =
      assign_jobs(jobs.cost.empty() ? std::vector<double>(n, 1.0) : jobs.cost, comm.size());
  const bool root = comm.is_root();
  const std::size_t rounds = comm.size() > 1 ? std::max<std::size_t>(jobs.rounds, 1) : 1;
  // Every rank's jobs in job order and their parts (rank 0 checks what comes back against the others').
  std::vector<std::vector<std::size_t>> of_rank(comm.size());
  for (std::size_t k = 0; k < n; ++k) of_rank[owner[k]].push_back(k);
  std::vector<std::vector<std::size_t>> bounds(comm.size());
  for (unsigned r = 0; r < comm.size(); ++r)
    if (root || r == comm.rank()) bounds[r] = part_bounds(of_rank[r], jobs.cost, rounds);
  const std::vector<std::size_t>& mine = of_rank[comm.rank()];
  std::vector<std::string> encoded(root ? 0 : mine.size());
  std::vector<std::exception_ptr> failed(mine.size());
  std::mutex deliver_mutex;
  // The lowest-numbered failed job this rank knows of: its own (its jobs run in job order, so on other
  // ranks its first failure), and on rank 0 the other ranks' too, after each gather.
  std::size_t fail_k = n;
  std::exception_ptr fail;
  for (std::size_t round = 0; round < rounds; ++round) {
    // This rank's part: its jobs [begin, end) in job order (every rank has the same number of parts).
    const std::size_t begin = bounds[comm.rank()][round], end = bounds[comm.rank()][round + 1];
    const auto part_start = Clock::now();
    optim::parallel_for(end - begin, threads, [&](std::size_t j) {
      const std::size_t i = begin + j;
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
    timing.busy_s[comm.rank()] += seconds_since(part_start);
    for (std::size_t i = begin; i < end; ++i)
      if (failed[i] && mine[i] < fail_k) {
        fail_k = mine[i];
        fail = failed[i];
      }
    if (comm.size() == 1) break;
    // One message per rank and part: for each of its jobs of the part, the job number, whether it failed,
    // and the result's bytes (or the failure's text).
    parallel::ByteWriter w;
    w.put(timing.busy_s[comm.rank()]);
    if (!root)
      for (std::size_t i = begin; i < end; ++i) {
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
        std::string().swap(encoded[i]);
      }
    const auto gather_start = Clock::now();
    const std::vector<std::string> parts = comm.gather(w.take());
    timing.gather_s += seconds_since(gather_start);
    std::uint8_t stop = 0;
    if (root) {
      const auto deliver_start = Clock::now();
      std::vector<std::pair<std::size_t, std::string>> remote;
      for (std::size_t r = 1; r < parts.size(); ++r) {
        parallel::ByteReader in(parts[r]);
        timing.busy_s[r] = in.get<double>();
        while (!in.done()) {
          const auto k = in.get<std::uint64_t>();
          if (k >= n || owner[k] != r)
            throw std::runtime_error("parallel: rank " + std::to_string(r) + " returned job " +
                                     std::to_string(k) + ", which is not its");
          const bool remote_failed = in.get<std::uint8_t>() != 0;
          std::string bytes = in.get_string();
          if (remote_failed) {
            if (k < fail_k) {
              fail_k = k;
              fail = std::make_exception_ptr(std::runtime_error(bytes));
            }
          } else {
            remote.emplace_back(k, std::move(bytes));
          }
        }
      }
      // Every job of the part must have come back (the other ranks' parts are computed like this one's).
      std::size_t expected = 0;
      for (std::size_t r = 1; r < comm.size(); ++r) expected += bounds[r][round + 1] - bounds[r][round];
      if (!fail && remote.size() != expected)
        throw std::runtime_error("parallel: " + std::to_string(expected) + " jobs of part " +
                                 std::to_string(round + 1) + " were due from the other ranks, " +
                                 std::to_string(remote.size()) + " came back");
      std::sort(remote.begin(), remote.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      if (!fail)
        for (auto& [k, bytes] : remote) {
          jobs.deliver(k, jobs.decode(bytes));
          std::string().swap(bytes);
        }
      timing.deliver_s += seconds_since(deliver_start);
      stop = fail ? 1 : 0;
    }
    // Every rank learns whether the next part starts (a failure anywhere stops them all).
    if (round + 1 == rounds) break;
    const std::string verdict = comm.broadcast(std::string(1, static_cast<char>(stop)));
    if (!verdict.empty() && verdict[0] != 0) break;
  }
  if (fail) std::rethrow_exception(fail);
  return timing;
}

}  // namespace tmdopt::optim
