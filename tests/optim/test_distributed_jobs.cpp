// optim/distributed_jobs.hpp on one process (the multi-rank path runs under mpirun in tests/mpi, and here
// on two ranks as two threads): Graham's LPT assignment against hand-worked schedules, every job delivered
// exactly once, failures rethrown after every other job ran, parts (rounds) that bring rank 1's results to
// rank 0 part by part and stop every rank after a failed part; and the byte codecs (optim/result_codec.hpp,
// experiment/run_codec.hpp) round trips, inf and NaN included, with a truncated message refused.
#include <gtest/gtest.h>

#include <atomic>
#include <barrier>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "experiment/run_codec.hpp"
#include "optim/distributed_jobs.hpp"
#include "optim/result_codec.hpp"

namespace tmdopt::optim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::size_t> jobs_per_rank(const std::vector<unsigned>& owner, unsigned ranks) {
  std::vector<std::size_t> n(ranks, 0);
  for (unsigned r : owner) ++n.at(r);
  return n;
}

TEST(AssignJobs, EqualCostsSpreadEvenly) {
  EXPECT_EQ(jobs_per_rank(assign_jobs(std::vector<double>(7, 1.0), 3), 3),
            (std::vector<std::size_t>{3, 2, 2}));
  EXPECT_EQ(jobs_per_rank(assign_jobs(std::vector<double>(4, 0.0), 2), 2), (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(jobs_per_rank(assign_jobs({1, 1}, 4), 4), (std::vector<std::size_t>{1, 1, 0, 0}));  // more ranks
  EXPECT_EQ(assign_jobs({5, 5, 5}, 1), (std::vector<unsigned>{0, 0, 0}));
}

TEST(AssignJobs, NoPeriodOfTheJobListLinesUpWithTheRanks) {
  // 6 optimisers in turn over 100 problems, equal costs, 2 and 3 ranks: every rank gets a share of every
  // optimiser (an index order would give rank 0 only optimisers 0, 2, 4 on 2 ranks).
  for (unsigned ranks : {2u, 3u}) {
    const std::vector<unsigned> owner = assign_jobs(std::vector<double>(600, 1.0), ranks);
    for (std::size_t o = 0; o < 6; ++o)
      for (unsigned r = 0; r < ranks; ++r) {
        std::size_t n = 0;
        for (std::size_t p = 0; p < 100; ++p) n += owner[p * 6 + o] == r;
        EXPECT_GT(n, 100 / ranks / 2) << "optimiser " << o << " on rank " << r << " of " << ranks;
        EXPECT_LT(n, 100 / ranks * 3 / 2) << "optimiser " << o << " on rank " << r << " of " << ranks;
      }
  }
}

TEST(AssignJobs, LongestFirstToTheLeastLoadedRank) {
  // Costs 2, 7, 3, 5, 4 on 2 ranks. Order 7(1), 5(3), 4(4), 3(2), 2(0):
  // 7 → r0 {7}; 5 → r1 {5}; 4 → r1 {9}; 3 → r0 {10}; 2 → r1 {11}. Makespan 11 (the best: 21/2 rounded up).
  EXPECT_EQ(assign_jobs({2, 7, 3, 5, 4}, 2), (std::vector<unsigned>{1, 0, 0, 1, 1}));
  // One long job and five short ones on 3 ranks: the long one alone on rank 0, the others 3 and 2.
  const std::vector<unsigned> owner = assign_jobs({1, 1, 1, 1, 10, 1}, 3);
  EXPECT_EQ(owner[4], 0u);
  EXPECT_EQ(jobs_per_rank(owner, 3), (std::vector<std::size_t>{1, 3, 2}));
}

TEST(AssignJobs, RefusesBadCosts) {
  EXPECT_THROW(assign_jobs({1, -1}, 2), std::invalid_argument);
  EXPECT_THROW(assign_jobs({1, std::nan("")}, 2), std::invalid_argument);
  EXPECT_THROW(assign_jobs({1, kInf}, 2), std::invalid_argument);
  EXPECT_THROW(assign_jobs({1}, 0), std::invalid_argument);
}

TEST(PartBounds, PartsOfAboutEqualCost) {
  // Equal costs: n/parts jobs a part.
  EXPECT_EQ(part_bounds({3, 5, 8, 9}, {}, 2), (std::vector<std::size_t>{0, 2, 4}));
  // Costs 10, 1, 1, 8 (jobs 0..3): the first job alone is half the work, the other three the rest.
  EXPECT_EQ(part_bounds({0, 1, 2, 3}, {10, 1, 1, 8}, 2), (std::vector<std::size_t>{0, 1, 4}));
  // More parts than jobs: empty parts at the end, every rank still has `parts` of them.
  EXPECT_EQ(part_bounds({7}, {}, 3), (std::vector<std::size_t>{0, 1, 1, 1}));
  EXPECT_EQ(part_bounds({}, {}, 2), (std::vector<std::size_t>{0, 0, 0}));
  // Zero costs fall back to counts.
  EXPECT_EQ(part_bounds({0, 1, 2, 3}, {0, 0, 0, 0}, 2), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_THROW(part_bounds({0}, {}, 0), std::invalid_argument);
}

TEST(RunJobs, DeliversEveryJobOnceOnOneProcess) {
  for (unsigned threads : {1u, 3u}) {
    DistributedJobs<int> jobs;
    jobs.count = 50;
    jobs.run = [](std::size_t k) { return static_cast<int>(k * k); };
    jobs.encode = [](const int&) -> std::string {
      throw std::logic_error("one process: nothing is encoded");
    };
    jobs.decode = [](const std::string&) -> int {
      throw std::logic_error("one process: nothing is decoded");
    };
    std::vector<int> got(jobs.count, -1);
    std::multiset<std::size_t> seen;
    jobs.deliver = [&](std::size_t k, int&& v) {
      got[k] = v;
      seen.insert(k);
    };
    run_jobs(parallel::serial(), threads, jobs);
    ASSERT_EQ(seen.size(), jobs.count);
    for (std::size_t k = 0; k < jobs.count; ++k) {
      EXPECT_EQ(seen.count(k), 1u);
      EXPECT_EQ(got[k], static_cast<int>(k * k));
    }
  }
}

TEST(RunJobs, AFailedJobIsRethrownAfterTheOthersRan) {
  DistributedJobs<int> jobs;
  jobs.count = 10;
  jobs.run = [](std::size_t k) -> int {
    if (k == 3 || k == 7) throw std::out_of_range("job " + std::to_string(k) + " failed");
    return 1;
  };
  jobs.encode = [](const int&) { return std::string(); };
  jobs.decode = [](const std::string&) { return 0; };
  int delivered = 0;
  jobs.deliver = [&](std::size_t, int&&) { ++delivered; };
  try {
    run_jobs(parallel::serial(), 2, jobs);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {     // the type survives on the rank that ran it
    EXPECT_STREQ(e.what(), "job 3 failed");  // the lowest-numbered failure
  }
  EXPECT_EQ(delivered, 8);
}

// Two ranks as two threads of this process: the collectives meet at a barrier (the contract of
// parallel/communicator.hpp: every rank calls them in the same order).
class ThreadRanks {
 public:
  class Rank final : public parallel::Communicator {
   public:
    Rank(ThreadRanks& all, unsigned rank) : all_(all), rank_(rank) {}
    unsigned rank() const override { return rank_; }
    unsigned size() const override { return 2; }
    std::vector<std::string> gather(const std::string& mine) const override {
      all_.slot_[rank_] = mine;
      all_.barrier_.arrive_and_wait();
      std::vector<std::string> out;
      if (rank_ == 0) out = all_.slot_;
      all_.barrier_.arrive_and_wait();
      return out;
    }
    std::vector<std::string> all_gather(const std::string& mine) const override {
      all_.slot_[rank_] = mine;
      all_.barrier_.arrive_and_wait();
      std::vector<std::string> out = all_.slot_;
      all_.barrier_.arrive_and_wait();
      return out;
    }
    std::string broadcast(const std::string& from_root) const override {
      if (rank_ == 0) all_.slot_[0] = from_root;
      all_.barrier_.arrive_and_wait();
      std::string out = all_.slot_[0];
      all_.barrier_.arrive_and_wait();
      return out;
    }
    [[noreturn]] void abort(int) const override { std::abort(); }

   private:
    ThreadRanks& all_;
    unsigned rank_;
  };
  Rank& operator[](unsigned r) { return ranks_[r]; }

 private:
  std::vector<std::string> slot_ = std::vector<std::string>(2);
  std::barrier<> barrier_{2};
  Rank ranks_[2] = {Rank(*this, 0), Rank(*this, 1)};
};

// With parts (rounds), rank 1's results of part r reach rank 0 before rank 0 starts part r + 1: a
// journal there holds them while the job goes on. Every job is delivered once, in any case.
TEST(RunJobs, PartsBringTheOtherRanksResultsToRankZeroAsTheJobGoesOn) {
  ThreadRanks ranks;
  std::mutex m;
  std::vector<std::pair<char, std::size_t>> events;  // ('r', job) started on rank 0, ('d', job) delivered
  std::vector<unsigned> owner;
  DistributedJobs<int> jobs;
  jobs.count = 24;
  jobs.rounds = 4;
  jobs.run = [&](std::size_t k) {
    if (owner[k] == 0) {
      std::lock_guard<std::mutex> lock(m);
      events.emplace_back('r', k);
    }
    return static_cast<int>(k) + 100;
  };
  jobs.encode = [](const int& v) { return std::to_string(v); };
  jobs.decode = [](const std::string& b) { return std::stoi(b); };
  std::vector<int> got(jobs.count, -1);
  jobs.deliver = [&](std::size_t k, int&& v) {
    std::lock_guard<std::mutex> lock(m);
    got[k] = v;
    events.emplace_back('d', k);
  };
  owner = assign_jobs(std::vector<double>(jobs.count, 1.0), 2);
  std::vector<std::size_t> theirs;
  for (std::size_t k = 0; k < jobs.count; ++k)
    if (owner[k] == 1) theirs.push_back(k);
  std::thread other([&] { run_jobs(ranks[1], 1, jobs); });
  run_jobs(ranks[0], 1, jobs);
  other.join();
  for (std::size_t k = 0; k < jobs.count; ++k) EXPECT_EQ(got[k], static_cast<int>(k) + 100) << k;
  // Rank 1's part r is its jobs [r n/4, (r+1) n/4) in job order; all of them are delivered before rank 0
  // starts a job of its part r + 1, i.e. before its ((r+1) n0/4 + 1)-th started job.
  const std::size_t n0 = jobs.count - theirs.size();
  for (std::size_t r = 0; r + 1 < 4; ++r) {
    const std::size_t starts_before = n0 * (r + 1) / 4;
    std::size_t started = 0;
    std::set<std::size_t> delivered;
    for (const auto& [what, k] : events) {
      if (what == 'r' && ++started > starts_before) break;
      if (what == 'd') delivered.insert(k);
    }
    for (std::size_t i = theirs.size() * r / 4; i < theirs.size() * (r + 1) / 4; ++i)
      EXPECT_EQ(delivered.count(theirs[i]), 1u) << "rank 1's job " << theirs[i] << " of part " << r;
    // …and not later parts' (the parts are real: nothing of part r + 1 arrived yet)
    for (std::size_t i = theirs.size() * (r + 1) / 4; i < theirs.size(); ++i)
      EXPECT_EQ(delivered.count(theirs[i]), 0u) << "rank 1's job " << theirs[i] << " early";
  }
}

// A failure on rank 1 in part 0 stops both ranks after that part; rank 0 rethrows it by its message.
TEST(RunJobs, AFailureInAPartStopsTheLaterPartsOnEveryRank) {
  ThreadRanks ranks;
  const std::vector<unsigned> owner = assign_jobs(std::vector<double>(20, 1.0), 2);
  std::size_t first_of_rank1 = 20;
  for (std::size_t k = 0; k < 20 && first_of_rank1 == 20; ++k)
    if (owner[k] == 1) first_of_rank1 = k;
  std::atomic<int> ran{0};
  DistributedJobs<int> jobs;
  jobs.count = 20;
  jobs.rounds = 5;  // 2 jobs per rank and part
  jobs.run = [&](std::size_t k) -> int {
    ++ran;
    if (k == first_of_rank1) throw std::runtime_error("job " + std::to_string(k) + " failed");
    return 1;
  };
  jobs.encode = [](const int&) { return std::string("1"); };
  jobs.decode = [](const std::string&) { return 1; };
  int delivered = 0;
  jobs.deliver = [&](std::size_t, int&&) { ++delivered; };
  std::string rank1_error;
  std::thread other([&] {
    try {
      run_jobs(ranks[1], 1, jobs);
    } catch (const std::exception& e) {
      rank1_error = e.what();
    }
  });
  try {
    run_jobs(ranks[0], 1, jobs);
    ADD_FAILURE() << "no exception on rank 0";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "job " + std::to_string(first_of_rank1) + " failed");
  }
  other.join();
  EXPECT_EQ(rank1_error, "job " + std::to_string(first_of_rank1) + " failed");
  EXPECT_EQ(ran.load(), 4);  // part 0 only: 2 jobs on each rank
  EXPECT_EQ(delivered, 2);   // rank 0's own two (a failed part's remote results are not delivered)
}

Result sample_result() {
  Result r;
  r.optimizer = "random:batch_size=3";
  r.problem = "sphere:dim=2";
  r.best_x = {0.1, -0.2};
  r.best_f = 0.05;
  r.evaluations = 3;
  r.unique_evaluations = 2;
  r.failed_evaluations = 1;
  r.iterations = 1;
  r.termination = Termination::kMaxEvaluations;
  r.message = "evaluation budget of 3 used up";
  r.wall_time_s = 0.25;
  r.seed = 42;
  r.trace.push_back({0, {0.1, -0.2}, 0.05, 0.05, 0.001, EvalStatus::kOk, false, ""});
  r.trace.push_back({1, {0.1, -0.2}, 0.05, 0.05, 0.002, EvalStatus::kOk, true, ""});
  r.trace.push_back({2, {1e300, -0.0}, kInf, 0.05, 0.003, EvalStatus::kThrew, false, "boom"});
  r.details = {{"restarts", {{{"f", 1.5}}}}};
  return r;
}

TEST(ResultCodec, RoundTripIsExact) {
  const Result r = sample_result();
  parallel::ByteWriter w;
  put_result(w, r);
  parallel::ByteReader in(w.bytes());
  const Result b = get_result(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(to_json(b, true), to_json(r, true));
  EXPECT_EQ(b.termination, r.termination);
  EXPECT_TRUE(std::signbit(b.trace[2].x[1]));  // -0.0 kept bit for bit
  // A truncated message is an error, not garbage.
  const std::string cut = w.bytes().substr(0, w.bytes().size() - 5);
  parallel::ByteReader short_in(cut);
  EXPECT_THROW(get_result(short_in), std::runtime_error);
}

TEST(RunCodec, RoundTripIsExact) {
  experiment::FinishedRun run;
  run.summary.problem = "bbob:function=1,dim=2,instance=1";
  run.summary.optimizer = "random";
  run.summary.seed = 7;
  run.summary.best_f = 79.48;
  run.summary.evaluations = 200;
  run.summary.unique_evaluations = 200;
  run.summary.termination = "max_evaluations";
  run.summary.wall_time_s = 0.01;
  run.summary.target_f = std::numeric_limits<double>::quiet_NaN();
  run.summary.evaluations_to_target = 17;
  run.summary.file = "runs/a.json";
  run.summary.trace_hash = 0xfeedbeefull;
  run.history.optimizer = "random";
  run.history.suite = "bbob";
  run.history.function = "1";
  run.history.function_id = 1;
  run.history.dimension = 2;
  run.history.instance = 1;
  run.history.seed = 7;
  run.history.f_opt = 79.48;
  run.history.evaluations = 200;
  run.history.budget = 200;
  run.history.best_f = kInf;
  run.history.steps = {{1, 90.0}, {5, 80.0}};
  run.history.samples = {{1, 90.0, 90.0}, {2, kInf, 90.0}};
  run.record = {{"best_f", 79.5}, {"trace", {{{"f", 1.0}}}}};
  const experiment::FinishedRun b = experiment::decode_run(experiment::encode_run(run));
  EXPECT_EQ(to_json(b.summary).dump(), to_json(run.summary).dump());
  EXPECT_TRUE(std::isnan(b.summary.target_f));
  EXPECT_EQ(b.summary.evaluations_to_target, run.summary.evaluations_to_target);
  EXPECT_EQ(b.history.f_opt, run.history.f_opt);
  EXPECT_EQ(b.history.best_f, kInf);
  ASSERT_EQ(b.history.samples.size(), 2u);
  EXPECT_EQ(b.history.samples[1].f, kInf);
  EXPECT_EQ(b.history.steps[1].evaluation, 5u);
  EXPECT_EQ(b.history.function_id, 1);
  EXPECT_EQ(b.record, run.record);
  EXPECT_THROW(experiment::decode_run(experiment::encode_run(run) + "x"), std::runtime_error);
}

}  // namespace
}  // namespace tmdopt::optim
