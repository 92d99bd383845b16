#pragma once
// The harness's one hook for a journal (journal/ implements it; the harness knows nothing of storage).
//
// Replay: before computing a point, the harness asks replay(x); a recorded outcome answers it without
// calling the problem (the problem is deterministic in x, so a recorded value is the value). For a point
// computed more than once in a run (failures are not cached and are computed again), the k-th request
// for x gets the k-th recorded outcome. Every call happens on the harness's calling thread, in the
// harness's record order (batch order, whatever the thread count), so a replay answers the same requests
// with the same outcomes on 1 and N threads.
//
// Record: every evaluation the harness computed (not a cache hit, not a replayed one) is handed to
// record() in record order, before the harness counts it; commit() is called at the end of every batch
// and before every stop, before the batch's values reach the optimiser, and must make the recorded
// evaluations durable.

#include <optional>
#include <string>
#include <vector>

#include "optim/result.hpp"
#include "optim/types.hpp"

namespace tmdopt::optim {

/// One computed evaluation as a journal keeps it.
struct LoggedEvaluation {
  Point x;
  double f = 0.0;  ///< as the problem returned it (before the harness maps failures to +inf)
  EvalStatus status = EvalStatus::kOk;
  std::string error;       ///< the failure's text (empty when ok)
  double elapsed_s = 0.0;  ///< the trace's time of the evaluation: seconds since the run started
  double cost_s = 0.0;     ///< seconds the problem took to compute it
  /// What the problem's owner keeps beside the value (the study: the design's peak responses); the
  /// harness leaves it empty and ignores it.
  std::vector<double> aux;
};

class EvaluationLog {
 public:
  virtual ~EvaluationLog() = default;
  /// The recorded outcome of the next computation of `x` in this run, or nullopt (x is then computed).
  virtual std::optional<LoggedEvaluation> replay(const Point& x) = 0;
  /// A computed evaluation, in record order, before the harness counts it.
  virtual void record(const LoggedEvaluation& e) = 0;
  /// Makes every evaluation recorded so far durable.
  virtual void commit() = 0;
};

}  // namespace tmdopt::optim
