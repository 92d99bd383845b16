#pragma once
// The harness owns measurement (after pagmo2's problem::fitness and IOHexperimenter's problem wrapper):
// it checks every point, counts every evaluation, enforces a hard budget that no optimiser can exceed,
// records the trace, survives evaluations that throw or return NaN/inf, optionally caches repeated points,
// and evaluates a batch on a pool of threads when the problem is thread-safe (results and trace identical to
// a single-threaded run).

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "optim/chunked_rows.hpp"
#include "optim/evaluation_log.hpp"
#include "optim/point_cache.hpp"
#include "optim/problem.hpp"
#include "optim/result.hpp"
#include "optim/trace_store.hpp"

namespace tmdopt::optim {

struct Budget {
  /// Hard limit on evaluations requested (cache hits included, so every optimiser pays the same for a
  /// revisit whether or not the cache is on). 0 = no limit.
  std::uint64_t max_evaluations = 0;
  /// Hard limit on wall time in seconds, checked before every evaluation. inf = no limit.
  double max_wall_time_s = std::numeric_limits<double>::infinity();
  /// Stop as soon as an evaluation reaches f <= target. Unset = no target.
  std::optional<double> target_f;
};

struct HarnessOptions {
  Budget budget;
  bool record_trace = true;  ///< keep every evaluation in memory for the result
  bool cache = false;    ///< serve exactly repeated points from a cache (counted as requested, not unique)
  unsigned threads = 1;  ///< threads for batch evaluation (used only when problem.thread_safe())
  /// Called after each batch with the harness, for progress display. May be empty.
  std::function<void(const class Harness&)> on_progress;
  /// A journal of this run (optim/evaluation_log.hpp): recorded points are answered from it, computed
  /// ones recorded in it. Not owned; may be null.
  EvaluationLog* log = nullptr;
};

/// Thrown by evaluate() when a budget limit is hit; the driver catches it and ends the run.
class BudgetExhausted : public std::runtime_error {
 public:
  BudgetExhausted(Termination reason, const std::string& message)
      : std::runtime_error(message), reason_(reason) {}
  Termination reason() const { return reason_; }

 private:
  Termination reason_;
};

/// Thrown by evaluate() once a graceful stop was asked for (SIGINT/SIGTERM under enable_graceful_stop(),
/// optim/signal_cleanup.hpp): the run is abandoned, not finished. A BudgetExhausted, so that every
/// optimiser adapter lets it through as it does a budget stop; the driver rethrows it.
class StopRequested : public BudgetExhausted {
 public:
  explicit StopRequested(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

class Harness {
 public:
  Harness(const Problem& problem, HarnessOptions options);
  ~Harness();
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  /// Evaluates a batch in order. Every x must have the problem's dimension and finite coordinates
  /// (InvalidInput otherwise; out-of-bounds points are evaluated as given — optimisers keep inside the box).
  /// When the budget cannot cover the whole batch, evaluates the prefix it covers, records it, and throws
  /// BudgetExhausted. Failed evaluations come back as +inf.
  std::vector<double> evaluate(const std::vector<Point>& xs);
  /// Single-point form.
  double evaluate(const Point& x);

  const Problem& problem() const { return problem_; }
  const HarnessOptions& options() const { return options_; }
  std::uint64_t evaluations() const { return evaluations_; }
  std::uint64_t unique_evaluations() const { return unique_evaluations_; }
  std::uint64_t failed_evaluations() const { return failed_evaluations_; }
  double elapsed_s() const;
  /// Best finite value so far (+inf when none) and its point (empty when none).
  double best_f() const { return best_f_; }
  const Point& best_x() const { return best_x_; }
  /// Every evaluation so far, in order (empty when the trace is off). Converted from the compact trace
  /// store on demand — the entries added since the previous call only — so the reference stays valid
  /// until the next call after further evaluations. Like evaluate(), not to be called from two threads
  /// at once (it extends a cached view).
  const std::vector<TraceEntry>& trace() const;
  /// Set once a budget limit has been hit.
  std::optional<Termination> budget_stop() const { return budget_stop_; }
  const std::string& budget_message() const { return budget_message_; }
  /// The signal of the graceful stop that ended the run (StopRequested was thrown), or 0.
  int stopped_by_signal() const { return stopped_by_signal_; }

 private:
  struct Outcome;  // one evaluation's value, status and time before it is recorded (harness.cpp)
  void check_point(const Point& x, std::size_t index) const;
  void compute(const Point& x, Outcome& out) const;
  bool replay(const Point& x, Outcome& out);
  void check_stop();
  bool lookup_cache(const Point& x, Outcome& out) const;
  double record(const Point& x, Outcome& out);
  std::optional<Termination> limit_before_next(double now_s);
  double trace_clock_s();
  [[noreturn]] void stop_run();
  void evaluate_sequential(const std::vector<Point>& xs, std::vector<double>& fs);
  void evaluate_parallel(const std::vector<Point>& xs, std::vector<double>& fs);

  const Problem& problem_;
  std::size_t dimension_;  ///< problem_.dimension(), read once
  HarnessOptions options_;
  std::chrono::steady_clock::time_point start_;  ///< moved back by a replay to the recorded times
  std::uint64_t evaluations_ = 0;
  std::uint64_t unique_evaluations_ = 0;
  std::uint64_t failed_evaluations_ = 0;
  double best_f_ = std::numeric_limits<double>::infinity();
  Point best_x_;
  /// The trace (record_trace) as compact columns (trace_store.hpp), and its TraceEntry view for trace().
  std::optional<TraceStore> trace_;
  mutable std::vector<TraceEntry> trace_view_;
  /// The cache's keys and values when the trace is off, rows (x, f) of d + 1 doubles (with the trace on,
  /// the cache's keys are the trace's points and its values the trace's f).
  std::optional<ChunkedRows<double>> cache_keys_;
  std::optional<PointCache> cache_;
  /// trace_clock_s(): the last clock read (s since start_), evaluations since, and the current group size.
  double last_clock_s_ = 0.0;
  std::uint32_t since_clock_read_ = 0;
  std::uint32_t clock_group_ = 1;
  std::optional<Termination> budget_stop_;
  std::string budget_message_;
  int stopped_by_signal_ = 0;
  struct Pool;
  std::unique_ptr<Pool> pool_;
};

}  // namespace tmdopt::optim
