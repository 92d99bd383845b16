#pragma once
// One optimiser on one problem, named by spec strings — what `tmdopt optimize` runs, and every cell of a
// `tmdopt suite` campaign. Creates both from their registries, runs minimize(), and builds the JSON record
// that is written to disk (the Result plus everything needed to repeat the run).

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/driver.hpp"
#include "optim/registry.hpp"

namespace tmdopt::optim {

struct RunRequest {
  std::string problem;                ///< problem spec, e.g. "rastrigin:dim=10,instance=2"
  std::string optimizer;              ///< optimiser spec, e.g. "vaps:eta=0.1"
  std::uint64_t max_evaluations = 0;  ///< hard evaluation budget (requested evaluations); >= 1
  double max_wall_time_s = std::numeric_limits<double>::infinity();  ///< hard wall-time budget; > 0
  std::optional<double> target_f{};                                  ///< stop once f <= target_f
  std::uint64_t seed = 0;                                            ///< handed to the optimiser
  unsigned threads = 1;          ///< batch evaluation threads (thread-safe problems only); >= 1
  bool cache = false;            ///< serve repeated points from the harness cache
  bool record_trace = true;      ///< keep the trace in the result and the record
  bool trace_in_record = true;   ///< with record_trace: also write the trace into the JSON record
  bool build_record = true;      ///< build the JSON record at all (a campaign without run files skips it)
  std::optional<Point> start{};  ///< start point override (else the problem's own)
  EvaluationLog* log = nullptr;  ///< the run's journal (HarnessOptions::log); not owned, may be null
  /// The ranks of an MPI job that share this one run (HarnessOptions::ranks), or null: this process alone.
  /// Not part of the record: ranks change where the points are computed, never the result.
  const parallel::Communicator* ranks = nullptr;

  /// Throws InvalidOption naming the field, its value and the bound broken.
  void validate() const;
};

struct RunOutcome {
  Result result;
  std::vector<std::string> variable_names;             ///< the problem's variable names
  std::optional<KnownOptimum> known_optimum;           ///< the problem's, when known
  std::optional<PointDescription> best_x_description;  ///< what best_x means (Problem::describe), if told
  nlohmann::json record;                               ///< the JSON written by `tmdopt optimize --out`
};

/// Creates the problem and the optimiser (InvalidOption for unknown names or options), runs minimize() and
/// builds the record. `on_progress` is called after each batch (may be empty).
RunOutcome execute(const RunRequest& request, const Registry<Problem>& problems,
                   const Registry<Optimizer>& optimizers,
                   std::function<void(const Harness&)> on_progress = {});

/// The same with the problem and the optimiser already created (a campaign builds each problem once and
/// runs every optimiser and seed on that one instance). `request.problem` and `request.optimizer` are
/// recorded as the specs given.
RunOutcome execute(const RunRequest& request, const Problem& problem, Optimizer& optimizer,
                   std::function<void(const Harness&)> on_progress = {});

/// Memory that one evaluation's trace entry costs until the record is written: the TraceEntry, its JSON
/// object (a map node per key) and its text, measured roughly on this build (about 900 bytes at d = 3).
inline double trace_bytes_per_evaluation(std::size_t dimension) {
  return 800.0 + 40.0 * static_cast<double>(dimension);
}
/// Largest trace memory a run may plan for (bytes).
inline constexpr double kMaxTraceBytes = 4e9;
/// Throws InvalidOption, before the run, when a trace of `max_evaluations` would exceed kMaxTraceBytes
/// (a 1e8-evaluation trace exhausted memory while the result was written, and the run was lost).
void check_trace_memory(std::uint64_t max_evaluations, std::size_t dimension);

/// A few lines for the terminal: best f, best x with variable names, counts, termination, wall time.
std::string format_summary(const RunOutcome& outcome);

// json_number(v) (finite numbers as numbers, the others as "inf", "-inf", "nan") is in result.hpp.

}  // namespace tmdopt::optim
