// The measuring harness: checks, counts, budgets, trace, cache and parallel batches (see harness.hpp).
//
// Counting rules (the numbers every Result reports):
//   evaluations         every point an optimiser asked for and got a value for, cache hits included;
//                       this is what Budget::max_evaluations limits, so a revisit costs the same with or
//                       without the cache.
//   unique_evaluations  evaluations actually computed by the problem (cache misses).
//   failed_evaluations  computed evaluations that threw or returned NaN/inf; the optimiser saw +inf.
// Only finite values are cached: a point that failed is computed again when revisited.
//
// Order: whatever the thread count, the trace, the best-so-far and the counts are updated in batch order,
// and a budget or target stop cuts the batch at the same index, so a run with threads = N gives the same
// values and trace as threads = 1 (elapsed_s aside). With threads > 1 the points past a target stop may
// have been computed already; they are discarded, not counted, exactly as if they had never been asked.
//
// Trace times: with a wall-time limit, each entry's elapsed_s is read from steady_clock right after its
// evaluation. Without one (the usual case), the same while evaluations are slow; while they are fast — the
// last group of evaluations averaged under 1 µs each, harness and optimiser time included — the clock is
// read only once per group of up to 64 evaluations (the group doubling from 1 while they stay fast, back
// to 1 as soon as a group is slow) and an entry gets the most recent read: elapsed_s is then never later
// than the true time and at most one group behind it (~64 µs when evaluations are fast; a slow
// evaluation that follows fast ones is stamped up to its own duration early, once, before the next read
// drops the group back to 1). The parallel path reads the clock for every evaluation.
//
// Overhead per evaluation: a steady_clock read (~33 ns on the development VM) per evaluation with a
// wall-time limit (two for a single-point evaluation), per group otherwise, one copy of x into the trace
// store (trace_store.hpp) when the trace is on, and with the cache on one hash of x, one probe and, on a
// miss, one insert that refers to the trace's copy of x (or, trace off, to a copy in the cache's own key
// store). Nothing is allocated per evaluation but, now and then, a storage chunk twice the size of the last
// (from the thread's chunk pool, chunk_pool.hpp, so consecutive runs reuse mapped pages) and the text of a
// failure.
#include "optim/harness.hpp"

#include <atomic>
#include <bit>
#include <cassert>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <map>
#include <thread>

#include "optim/signal_cleanup.hpp"

namespace tmdopt::optim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
constexpr std::uint64_t kExponentBits = 0x7FF0'0000'0000'0000ull;  // IEEE 754 binary64 exponent field
constexpr std::uint64_t kExponentOne = 0x0010'0000'0000'0000ull;   // 1 in the exponent field
// Trace times without a wall-time limit (trace_clock_s): while evaluations average under kFastEvaluationS
// (the ~33 ns clock read measured by bench_harness then costs over 3 %), the clock is read once per group of
// up to kMaxClockGroup.
constexpr double kFastEvaluationS = 1e-6;
constexpr std::uint32_t kMaxClockGroup = 64;
// A finite evaluation budget sizes the cache table up front, up to this many entries.
constexpr std::uint64_t kMaxCacheReserve = 4096;

// Orders pointers to points by the points they point to (batch-local duplicate detection).
struct PointPtrLess {
  bool operator()(const Point* a, const Point* b) const { return *a < *b; }
};
}  // namespace

struct Harness::Outcome {
  double f = 0.0;  ///< value as returned (before failure mapping)
  EvalStatus status = EvalStatus::kOk;
  bool cached = false;            ///< served from the cache
  bool started = false;           ///< parallel path: the evaluation was started before the wall-time limit
  double elapsed_s = 0.0;         ///< when the value was known
  std::uint64_t hash = 0;         ///< hash_point(x), set by lookup_cache (cache on)
  std::string error;              ///< exception text, or "returned nan"
  bool replayed = false;          ///< answered by the journal (HarnessOptions::log), not computed
  double replayed_elapsed_s = 0;  ///< the recorded trace time of a replayed evaluation
  double cost_s = 0.0;            ///< seconds the problem took (measured only with a journal)
};

StopRequested::StopRequested(int signal)
    : BudgetExhausted(Termination::kFailed, "stopped by " + signal_name(signal)), signal_(signal) {}

/// A small persistent pool: `workers` threads plus the calling thread drain an index range of a task.
/// One task at a time (the harness is not re-entrant); tasks must not throw.
struct Harness::Pool {
  explicit Pool(unsigned workers) {
    threads_.reserve(workers);
    for (unsigned i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  /// Calls task(i) for every i in [0, count), spread over the workers and the caller; returns when all
  /// are done.
  void run(std::size_t count, const std::function<void(std::size_t)>& task) {
    if (count == 0) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = &task;
      count_ = count;
      next_.store(0);
      busy_ = static_cast<unsigned>(threads_.size());
      ++generation_;
    }
    wake_.notify_all();
    drain(task, count);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    task_ = nullptr;
  }

 private:
  void drain(const std::function<void(std::size_t)>& task, std::size_t count) {
    for (std::size_t i = next_.fetch_add(1); i < count; i = next_.fetch_add(1)) task(i);
  }
  void work() {
    std::uint64_t seen = 0;
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
      if (quit_) return;
      seen = generation_;
      const auto* task = task_;
      const std::size_t count = count_;
      lock.unlock();
      drain(*task, count);
      lock.lock();
      if (--busy_ == 0) done_.notify_all();
    }
  }

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};
  std::uint64_t generation_ = 0;
  unsigned busy_ = 0;
  bool quit_ = false;
};

Harness::Harness(const Problem& problem, HarnessOptions options)
    : problem_(problem),
      dimension_(problem.dimension()),
      options_(std::move(options)),
      start_(std::chrono::steady_clock::now()) {
  const Budget& b = options_.budget;
  if (!(b.max_wall_time_s > 0.0))
    throw InvalidOption("harness: budget 'max_wall_time_s' must be > 0 (inf = no limit), got " +
                        format_number(b.max_wall_time_s));
  if (b.target_f && !std::isfinite(*b.target_f))
    throw InvalidOption("harness: budget 'target_f' must be finite, got " + format_number(*b.target_f));
  if (options_.threads == 0) throw InvalidOption("harness: 'threads' must be >= 1, got 0");
  if (options_.threads > 1 && problem_.thread_safe()) pool_ = std::make_unique<Pool>(options_.threads - 1);
  const std::size_t d = dimension_;
  if (options_.record_trace) trace_.emplace(d);
  if (options_.cache) {
    if (!trace_) cache_keys_.emplace(d + 1);  // x, then f
    const std::uint64_t expected = b.max_evaluations > 0 ? std::min(b.max_evaluations, kMaxCacheReserve) : 0;
    cache_.emplace(trace_ ? trace_->points() : *cache_keys_, d, static_cast<std::size_t>(expected));
  }
}

Harness::~Harness() = default;

double Harness::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Harness::check_point(const Point& x, std::size_t index) const {
  // Fast path, one vectorisable pass: a double is ±inf or NaN iff its 11 exponent bits are all ones, i.e.
  // iff adding 1 to the exponent field carries into the sign bit.
  if (x.size() == dimension_) {
    std::uint64_t carry = 0;
    for (double v : x) carry |= (std::bit_cast<std::uint64_t>(v) & kExponentBits) + kExponentOne;
    if ((carry >> 63) == 0) return;
  }
  if (x.size() != problem_.dimension())
    throw InvalidInput("harness: point " + std::to_string(index) + " of the batch has " +
                       std::to_string(x.size()) + " coordinates, problem '" + problem_.name() + "' has " +
                       std::to_string(problem_.dimension()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw InvalidInput("harness: point " + std::to_string(index) + " of the batch has x[" +
                         std::to_string(i) + "] = " + format_number(x[i]) + " (coordinates must be finite)");
}

void Harness::compute(const Point& x, Outcome& out) const {
  const bool timed = options_.log != nullptr;
  const auto t0 = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  try {
    out.f = problem_.evaluate(x);
    if (!std::isfinite(out.f)) {
      out.status = EvalStatus::kNonFinite;
      out.error = "evaluation returned " + format_number(out.f);
    }
  } catch (const std::exception& e) {
    out.f = kInf;
    out.status = EvalStatus::kThrew;
    out.error = e.what();
  } catch (...) {
    out.f = kInf;
    out.status = EvalStatus::kThrew;
    out.error = "unknown exception";
  }
  if (timed) out.cost_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool Harness::replay(const Point& x, Outcome& out) {
  if (!options_.log) return false;
  std::optional<LoggedEvaluation> r = options_.log->replay(x);
  if (!r) return false;
  out.f = r->f;
  out.status = r->status;
  out.error = std::move(r->error);
  out.cost_s = r->cost_s;
  out.replayed = true;
  out.replayed_elapsed_s = r->elapsed_s;
  out.started = true;
  return true;
}

void Harness::check_stop() {
  if (const int sig = stop_signal(); sig != 0) {
    if (options_.log) options_.log->commit();
    stopped_by_signal_ = sig;
    throw StopRequested(sig);
  }
}

const std::vector<TraceEntry>& Harness::trace() const {
  if (trace_) trace_->extend(trace_view_);
  return trace_view_;
}

bool Harness::lookup_cache(const Point& x, Outcome& out) const {
  out.hash = hash_point(x.data(), x.size());
  const std::uint32_t row = cache_->find(x.data(), out.hash);
  if (row == PointCache::kNoRow) return false;
  out.f = trace_ ? trace_->f(row) : (*cache_keys_)[row][dimension_];
  out.cached = true;
  out.started = true;
  return true;
}

double Harness::record(const Point& x, Outcome& out) {
  if (out.replayed) {
    // The recorded time stands, and the clock goes on from it (a resumed run's times continue).
    out.elapsed_s = out.replayed_elapsed_s;
    start_ =
        std::chrono::steady_clock::now() - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(out.elapsed_s));
    last_clock_s_ = out.elapsed_s;
    since_clock_read_ = 0;
  } else if (options_.log && !out.cached) {  // durable (at the batch's commit) before it is counted
    options_.log->record({x, out.f, out.status, out.error, out.elapsed_s, out.cost_s, {}});
  }
  const std::uint64_t index = evaluations_++;
  if (!out.cached) ++unique_evaluations_;
  double f = out.f;
  const bool computed_ok = out.status == EvalStatus::kOk && !out.cached;
  if (out.status != EvalStatus::kOk) {
    ++failed_evaluations_;
    f = kInf;
  }
  if (f < best_f_) {
    best_f_ = f;
    best_x_ = x;
  }
  std::size_t row = kNone;
  if (trace_) row = trace_->append(x.data(), f, out.elapsed_s, out.status, out.cached, std::move(out.error));
  if (cache_ && computed_ok) {  // failures are not cached: a revisit computes them again
    if (!trace_) {
      double* key = cache_keys_->append();
      std::copy_n(x.data(), dimension_, key);
      key[dimension_] = f;
      row = cache_keys_->size() - 1;
    }
    cache_->insert(out.hash, row);
  }
  const auto& target = options_.budget.target_f;
  if (target && f <= *target) {
    budget_stop_ = Termination::kTargetReached;
    budget_message_ = "target f <= " + format_number(*target) + " reached: f = " + format_number(f) +
                      " at evaluation " + std::to_string(index + 1) + " (" +
                      std::to_string(unique_evaluations_) + " computed)";
  }
  return f;
}

std::optional<Termination> Harness::limit_before_next(double now_s) {
  const Budget& b = options_.budget;
  if (b.max_evaluations > 0 && evaluations_ >= b.max_evaluations) {
    budget_stop_ = Termination::kMaxEvaluations;
    budget_message_ = "evaluation budget of " + std::to_string(b.max_evaluations) + " used up (" +
                      std::to_string(unique_evaluations_) + " computed, best f " + format_number(best_f_) +
                      ")";
  } else if (now_s >= b.max_wall_time_s) {
    budget_stop_ = Termination::kMaxWallTime;
    budget_message_ = "wall-time budget of " + format_number(b.max_wall_time_s) + " s used up after " +
                      format_number(now_s) + " s and " + std::to_string(evaluations_) +
                      " evaluations (best f " + format_number(best_f_) + ")";
  }
  return budget_stop_;
}

void Harness::stop_run() {
  assert(budget_stop_);
  if (options_.log) options_.log->commit();
  if (options_.on_progress) options_.on_progress(*this);
  throw BudgetExhausted(*budget_stop_, budget_message_);
}

std::vector<double> Harness::evaluate(const std::vector<Point>& xs) {
  check_stop();
  if (budget_stop_) throw BudgetExhausted(*budget_stop_, budget_message_);
  for (std::size_t i = 0; i < xs.size(); ++i) check_point(xs[i], i);
  std::vector<double> fs;
  fs.reserve(xs.size());
  if (pool_ && xs.size() > 1)
    evaluate_parallel(xs, fs);
  else
    evaluate_sequential(xs, fs);
  if (options_.log) options_.log->commit();
  if (options_.on_progress) options_.on_progress(*this);
  return fs;
}

double Harness::trace_clock_s() {
  if (++since_clock_read_ < clock_group_) return last_clock_s_;
  const double now_s = elapsed_s();
  const double mean_s = (now_s - last_clock_s_) / static_cast<double>(since_clock_read_);
  clock_group_ = mean_s < kFastEvaluationS ? std::min(2 * clock_group_, kMaxClockGroup) : 1;
  since_clock_read_ = 0;
  last_clock_s_ = now_s;
  return now_s;
}

double Harness::evaluate(const Point& x) {
  check_stop();
  if (budget_stop_) throw BudgetExhausted(*budget_stop_, budget_message_);
  check_point(x, 0);
  // With a wall-time limit the clock is read before the evaluation (the check) and after it (the trace's
  // time); without one, only for the trace, and grouped while evaluations are fast (trace_clock_s).
  const bool wall_limit = std::isfinite(options_.budget.max_wall_time_s);
  if (limit_before_next(wall_limit ? elapsed_s() : 0.0)) stop_run();
  Outcome out;
  if (!(options_.cache && lookup_cache(x, out)) && !replay(x, out)) compute(x, out);
  if (wall_limit)
    out.elapsed_s = elapsed_s();
  else if (trace_)
    out.elapsed_s = trace_clock_s();
  const double f = record(x, out);
  if (options_.log) options_.log->commit();
  if (budget_stop_) stop_run();
  if (options_.on_progress) options_.on_progress(*this);
  return f;
}

void Harness::evaluate_sequential(const std::vector<Point>& xs, std::vector<double>& fs) {
  // With a wall-time limit, one clock read per evaluation: the time after one is the check before the
  // next and the trace's time. Without one, reads for the trace only (trace_clock_s).
  const bool wall_limit = std::isfinite(options_.budget.max_wall_time_s);
  double now_s = wall_limit ? elapsed_s() : 0.0;
  for (const Point& x : xs) {
    check_stop();
    if (limit_before_next(now_s)) stop_run();
    Outcome out;
    if (!(options_.cache && lookup_cache(x, out)) && !replay(x, out)) compute(x, out);
    if (wall_limit)
      now_s = elapsed_s();
    else if (trace_)
      now_s = trace_clock_s();
    out.elapsed_s = now_s;
    fs.push_back(record(x, out));
    if (budget_stop_) stop_run();
  }
}

void Harness::evaluate_parallel(const std::vector<Point>& xs, std::vector<double>& fs) {
  const Budget& b = options_.budget;
  const double start_s = elapsed_s();
  if (limit_before_next(start_s)) stop_run();
  // The prefix the evaluation budget covers.
  std::size_t m = xs.size();
  if (b.max_evaluations > 0) m = std::min<std::uint64_t>(m, b.max_evaluations - evaluations_);

  // Plan: cache hits are served now; repeats of a point earlier in the batch wait for it (as they would
  // with threads = 1, where the first one fills the cache); the rest is computed in parallel.
  std::vector<Outcome> out(m);
  std::vector<std::size_t> repeat_of(m, kNone);
  std::vector<std::size_t> todo;
  todo.reserve(m);
  std::map<const Point*, std::size_t, PointPtrLess> first_in_batch;
  for (std::size_t i = 0; i < m; ++i) {
    if (options_.cache) {
      if (lookup_cache(xs[i], out[i])) {
        out[i].elapsed_s = start_s;
        continue;
      }
      const auto [it, inserted] = first_in_batch.emplace(&xs[i], i);
      if (!inserted) {
        repeat_of[i] = it->second;
        continue;
      }
    }
    if (replay(xs[i], out[i])) continue;  // in batch order, on this thread (evaluation_log.hpp)
    todo.push_back(i);
  }
  const double max_wall_s = b.max_wall_time_s;
  pool_->run(todo.size(), [&](std::size_t k) {
    Outcome& o = out[todo[k]];
    if (elapsed_s() >= max_wall_s) return;  // the wall-time limit is checked before each evaluation
    if (stop_signal() != 0) return;         // so is a graceful stop
    o.started = true;
    compute(xs[todo[k]], o);
    o.elapsed_s = elapsed_s();
  });

  // Record in batch order, stopping where a single-threaded run would have stopped.
  for (std::size_t i = 0; i < m; ++i) {
    Outcome& o = out[i];
    if (repeat_of[i] != kNone) {
      const Outcome& first = out[repeat_of[i]];
      if (first.status == EvalStatus::kOk) {
        o.f = first.f;
        o.cached = true;
        o.started = true;
        o.elapsed_s = first.elapsed_s;
      } else {  // failures are not cached: computed again, as with threads = 1
        check_stop();
        if (limit_before_next(elapsed_s())) stop_run();
        if (!replay(xs[i], o)) {
          o.started = true;
          compute(xs[i], o);
          o.elapsed_s = elapsed_s();
        }
      }
    }
    if (!o.started) {
      check_stop();
      limit_before_next(std::max(elapsed_s(), max_wall_s));
      stop_run();
    }
    fs.push_back(record(xs[i], o));
    if (budget_stop_) stop_run();
  }
  if (m < xs.size()) {
    limit_before_next(elapsed_s());
    stop_run();
  }
}

}  // namespace tmdopt::optim
