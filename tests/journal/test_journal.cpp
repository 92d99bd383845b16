// The journal (journal/journal.hpp): the result codec round trip, replay of an interrupted run (same
// result as an uninterrupted one, recorded points not computed again, recorded times kept), threads,
// failures replayed, and the identity check naming what differs.
#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>

#include "common/small_problems.hpp"
#include "journal/journal.hpp"
#include "journal/journaled_folder.hpp"
#include "journal/result_codec.hpp"
#include "optim/driver.hpp"
#include "optim/registry.hpp"
#include "optim/types.hpp"

namespace tmdopt::journal {
namespace {

namespace fs = std::filesystem;
using optim::Point;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("tmdopt_journal_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// ShiftedSphere3 that counts its evaluations and fails (throws) where x[0] > 4.
class CountingSphere : public test_tools::ShiftedSphere3 {
 public:
  double evaluate(const Point& x) const override {
    ++calls;
    if (x[0] > 4.0) throw std::runtime_error("x[0] > 4");
    return ShiftedSphere3::evaluate(x);
  }
  mutable std::atomic<int> calls{0};
};

JournalIdentity identity(int budget) {
  return journal_identity("suite", {{"budget", budget}, {"threads", 2}});
}

optim::Result run(const optim::Problem& p, const std::string& spec, std::uint64_t budget,
                  optim::EvaluationLog* log, unsigned threads = 1) {
  const auto opt = optim::optimizer_registry().create(spec);
  optim::RunOptions o;
  o.harness.budget.max_evaluations = budget;
  o.harness.log = log;
  o.harness.threads = threads;
  o.seed = 5;
  return optim::minimize(p, *opt, o);
}

void expect_same_run(const optim::Result& a, const optim::Result& b) {
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best_f, b.best_f);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.unique_evaluations, b.unique_evaluations);
  EXPECT_EQ(a.failed_evaluations, b.failed_evaluations);
  EXPECT_EQ(a.termination, b.termination);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].x, b.trace[i].x) << i;
    EXPECT_EQ(a.trace[i].f, b.trace[i].f) << i;
    EXPECT_EQ(a.trace[i].status, b.trace[i].status) << i;
    EXPECT_EQ(a.trace[i].error, b.trace[i].error) << i;
  }
}

TEST(ResultCodec, RoundTripIsExact) {
  optim::Result r;
  r.optimizer = "ps:step=[0.1;0.2]";
  r.problem = "sphere:dim=2";
  r.best_x = {0.1, -1.0 / 3.0};
  r.best_f = 1e-300;
  r.evaluations = 3;
  r.unique_evaluations = 2;
  r.failed_evaluations = 1;
  r.iterations = 7;
  r.termination = optim::Termination::kMaxEvaluations;
  r.message = "evaluation budget of 3 used up";
  r.wall_time_s = 0.125;
  r.seed = 42;
  const double inf = std::numeric_limits<double>::infinity();
  // details keep inf (a restart's best f before its first finite value): JSON text would write null
  r.details = {{"restarts", {{{"f", 0.1 + 0.2}, {"first_best_f", inf}}}}};
  r.trace = {{0, {0.1, 0.2}, 1.5, 1.5, 0.01, optim::EvalStatus::kOk, false, ""},
             {1, {4.5, 0.2}, inf, 1.5, 0.02, optim::EvalStatus::kThrew, false, "x[0] > 4"},
             {2, {0.1, 0.2}, 1.5, 1.5, 0.03, optim::EvalStatus::kOk, true, ""}};
  const optim::Result d = decode_result(encode_result(r));
  expect_same_run(r, d);
  EXPECT_EQ(d.optimizer, r.optimizer);
  EXPECT_EQ(d.message, r.message);
  EXPECT_EQ(d.details, r.details);
  EXPECT_EQ(d.details["restarts"][0]["f"].get<double>(), 0.1 + 0.2);  // 0.30000000000000004 kept
  EXPECT_EQ(d.details["restarts"][0]["first_best_f"].get<double>(), inf);
  EXPECT_EQ(d.wall_time_s, r.wall_time_s);
  EXPECT_EQ(d.seed, 42u);
  EXPECT_EQ(d.trace[2].cached, true);
  EXPECT_EQ(d.trace[1].elapsed_s, 0.02);
  EXPECT_THROW(decode_result(encode_result(r).substr(0, 40)), JournalError);
}

// An interrupted run (its journal holds the first 9 evaluations, uncommitted ones lost) resumed with the
// full budget: the 9 are answered by the journal, the rest computed, and the result is the uninterrupted
// run's, failures and recorded times included.
TEST(Journal, ReplaysAnInterruptedRunToTheUninterruptedResult) {
  for (const std::string spec : {"random", "ps:step=[0.5;0.5;0.5]"}) {
    for (unsigned threads : {1u, 2u}) {
      const fs::path dir = scratch("replay");
      CountingSphere reference_problem;
      const optim::Result reference = run(reference_problem, spec, 40, nullptr, threads);
      ASSERT_EQ(reference.evaluations, 40u);
      std::vector<double> first_times;
      {
        Journal j(dir.string(), identity(40), Journal::Mode::kFresh);
        EXPECT_FALSE(j.finished("run"));
        auto log = j.begin_run("run");
        CountingSphere p;
        const optim::Result part = run(p, spec, 9, log.get(), threads);  // the killed process
        for (const auto& e : part.trace) first_times.push_back(e.elapsed_s);
      }
      Journal j(dir.string(), identity(40), Journal::Mode::kResume);
      EXPECT_TRUE(j.resumed());
      EXPECT_EQ(j.finished_at_open(), 0u);
      ASSERT_FALSE(j.finished("run"));
      auto log = j.begin_run("run");
      const std::size_t recorded = log->recorded();
      EXPECT_GT(recorded, 0u);
      EXPECT_LE(recorded, 9u);
      CountingSphere p;
      const optim::Result resumed = run(p, spec, 40, log.get(), threads);
      expect_same_run(reference, resumed);
      EXPECT_EQ(static_cast<std::size_t>(p.calls.load()), reference.unique_evaluations - recorded) << spec;
      EXPECT_EQ(log->replayed(), recorded);
      for (std::size_t i = 0; i < first_times.size() && i < recorded; ++i)
        EXPECT_EQ(resumed.trace[i].elapsed_s, first_times[i]) << "recorded time of evaluation " << i;
      j.finish_run(*log, encode_result(resumed), false);
      EXPECT_TRUE(j.evaluations("run").empty());  // a finished run's rows go (its result holds the trace)
    }
  }
}

/// A log of `n` evaluations that each cost `cost_s`, committed as one batch, then reopened.
std::size_t journaled_after(const fs::path& dir, Journal::Evaluations which, double cost_s, std::size_t n) {
  {
    Journal j(dir.string(), identity(10), Journal::Mode::kFresh);
    auto log = j.begin_run("run", which);
    for (std::size_t i = 0; i < n; ++i) {
      optim::LoggedEvaluation e;
      e.x = {static_cast<double>(i), 0.0, 0.0};
      e.f = static_cast<double>(i);
      e.cost_s = cost_s;
      log->record(e);
    }
    log->commit();
    optim::LoggedEvaluation later;  // a later batch follows the first one's decision
    later.x = {9.0, 9.0, 9.0};
    log->record(later);
    log->commit();
  }
  Journal j(dir.string(), identity(10), Journal::Mode::kResume);
  return j.begin_run("run")->recorded();
}

// Evaluations::kCostly: a run whose first batch costs under kMinJournaledCostS per evaluation journals none
// of its evaluations (recomputing them is faster than reading them back); at or above, every one, as kAll.
TEST(Journal, CheapEvaluationsAreNotJournaledWhenOnlyCostlyOnesAreAskedFor) {
  const fs::path dir = scratch("costly");
  const double limit = Journal::kMinJournaledCostS;
  EXPECT_EQ(journaled_after(dir, Journal::Evaluations::kCostly, 1e-6, 4), 0u);           // a bbob evaluation
  EXPECT_EQ(journaled_after(dir, Journal::Evaluations::kCostly, 0.999 * limit, 4), 0u);  // just under
  EXPECT_EQ(journaled_after(dir, Journal::Evaluations::kCostly, limit, 4), 5u);          // at the limit
  EXPECT_EQ(journaled_after(dir, Journal::Evaluations::kCostly, 0.05, 4), 5u);           // a simulation
  EXPECT_EQ(journaled_after(dir, Journal::Evaluations::kAll, 1e-6, 4), 5u);              // the study's rule
}

// Under mpirun a study keeps no journal: --resume there is refused with advice that works, on one process
// not. (A suite keeps its journal under mpirun: tests/mpi/check_ranks.py suite_resume.)
TEST(Journal, ResumeUnderSeveralRanksIsRefusedNamingWhatToDo) {
  EXPECT_NO_THROW(check_resume_ranks("suite", true, 1));
  EXPECT_NO_THROW(check_resume_ranks("study", false, 3));
  try {
    check_resume_ranks("study", true, 2);
    ADD_FAILURE() << "no error";
  } catch (const optim::InvalidOption& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("got 2 processes"), std::string::npos) << m;
    EXPECT_NE(m.find("--overwrite"), std::string::npos) << m;
    EXPECT_NE(m.find("`tmdopt study ... --resume`"), std::string::npos) << m;
  }
}

// A process killed while it created its journal leaves a database without the schema: resuming it starts
// a new journal (nothing to restore) and closes the first connection properly (under ASan a leaked
// connection fails this test: Resume.KilledSuite… found it in CI, kill 7 at 0.39 s).
TEST(Journal, AJournalWithoutItsSchemaIsStartedAgain) {
  const fs::path dir = scratch("no_schema");
  {
    Database half(
        (dir / Journal::kFileName).string());  // the file exists, the schema's transaction never ran
    half.exec("PRAGMA user_version = 1");
  }
  ASSERT_TRUE(fs::exists(dir / Journal::kFileName));
  Journal j(dir.string(), identity(10), Journal::Mode::kResume);
  EXPECT_FALSE(j.resumed());
  EXPECT_EQ(j.finished_at_open(), 0u);
  EXPECT_FALSE(j.finished("0|a|b|seed 1").has_value());
}

TEST(Journal, FinishedRunIsRestoredAndItsKeyAskedOnce) {
  const fs::path dir = scratch("finished");
  CountingSphere p;
  optim::Result r;
  {
    Journal j(dir.string(), identity(30), Journal::Mode::kFresh);
    ASSERT_FALSE(j.finished("a"));
    auto log = j.begin_run("a");
    r = run(p, "random", 30, log.get());
    j.finish_run(*log, encode_result(r), true);
    EXPECT_EQ(j.evaluations("a").size(), r.unique_evaluations);  // kept: the study's responses need them
  }
  Journal j(dir.string(), identity(30), Journal::Mode::kResume);
  EXPECT_EQ(j.finished_at_open(), 1u);
  const auto payload = j.finished("a");
  ASSERT_TRUE(payload);
  const optim::Result back = decode_result(*payload);
  expect_same_run(r, back);
  for (std::size_t i = 0; i < r.trace.size(); ++i) EXPECT_EQ(back.trace[i].elapsed_s, r.trace[i].elapsed_s);
  EXPECT_THROW(j.finished("a"), JournalError);  // two runs with one key would share a record
  // A fresh journal forgets it.
  Journal fresh(dir.string(), identity(30), Journal::Mode::kFresh);
  EXPECT_FALSE(fresh.finished("a"));
}

TEST(Journal, ReplayThatAsksOtherPointsIsAnError) {
  const fs::path dir = scratch("diverged");
  {
    Journal j(dir.string(), identity(30), Journal::Mode::kFresh);
    j.finished("r");
    auto log = j.begin_run("r");
    CountingSphere p;
    run(p, "random", 10, log.get());
  }
  Journal j(dir.string(), identity(30), Journal::Mode::kResume);
  j.finished("r");
  auto log = j.begin_run("r");
  CountingSphere p;
  const auto opt = optim::optimizer_registry().create("random");
  optim::RunOptions o;
  o.harness.budget.max_evaluations = 30;
  o.harness.log = log.get();
  o.seed = 6;  // another seed: other points
  const optim::Result r = optim::minimize(p, *opt, o);
  try {
    j.finish_run(*log, encode_result(r), false);
    FAIL() << "a replay that never asked the recorded points was accepted";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("10 of its 10 recorded evaluations were never asked for"),
              std::string::npos)
        << e.what();
  }
}

TEST(Journal, AnotherConfigurationOrCodeIsRefusedNamingTheDifference) {
  const fs::path dir = scratch("identity");
  { Journal j(dir.string(), identity(30), Journal::Mode::kFresh); }
  // Threads are not part of the identity.
  JournalIdentity other_threads = journal_identity("suite", {{"budget", 30}, {"threads", 1}});
  EXPECT_NO_THROW(Journal(dir.string(), other_threads, Journal::Mode::kResume));
  try {
    Journal j(dir.string(), identity(31), Journal::Mode::kResume);
    FAIL() << "another configuration's journal was resumed";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("/budget: 30 → 31"), std::string::npos) << e.what();
  }
  JournalIdentity other_code = identity(30);
  other_code.code["git_commit"] = "0123456789abcdef0123456789abcdef01234567";
  try {
    Journal j(dir.string(), other_code, Journal::Mode::kResume);
    FAIL() << "another code version's journal was resumed";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("other code: /git_commit"), std::string::npos) << e.what();
  }
  try {
    Journal j(dir.string(), journal_identity("study", {{"budget", 30}}), Journal::Mode::kResume);
    FAIL() << "another command's journal was resumed";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("'tmdopt suite', not 'tmdopt study'"), std::string::npos)
        << e.what();
  }
  // Resuming where there is no journal starts one.
  const fs::path empty = scratch("empty");
  Journal j(empty.string(), identity(30), Journal::Mode::kResume);
  EXPECT_FALSE(j.resumed());
}

}  // namespace
}  // namespace tmdopt::journal
