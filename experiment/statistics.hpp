#pragma once
// COCO's statistics of a campaign, as pure functions of the finished runs' histories:
//   - the reference f_ref of each (suite, function, dimension, instance): the known optimum f_opt when the
//     problem has one (bbob), else the best f seen for that instance over the whole campaign (vbtmd and
//     listed problems without an optimum) — every output says which;
//   - per (optimizer, suite, function, dimension) and each of the 51 targets Δf = f − f_ref ∈
//     {10^(2−k/5)}: ERT over the runs (instances) with a percentile-bootstrap interval (ert.hpp);
//   - runtime ECDFs: per optimizer, dimension and bbob function group (and all functions), the fraction of
//     (function, target, run) triples whose target was hit within b evaluations, against
//     x = log10(b / D) on a grid of 1/10 decade, up to the budget;
//   - the same ECDFs with COCO's simulated restarts (pprldmany; simulated_restarts.hpp): per (function,
//     target) `restart_samples` simulated runtimes drawn from the instances' runs, so the curves go on
//     past the budget (to 100 times it) as a restarted optimiser would; below the budget they differ
//     from the plain ECDF only where runs failed (a failed first pick restarts instead of counting as
//     never reaching the target);
//   - the fixed-budget view: per (optimizer, suite, function, dimension) the median over runs of the best
//     Δf reached within b = D·{1, 2, 5}·10^k evaluations, up to the budget.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/run_history.hpp"

namespace tmdopt::experiment {

struct StatisticsOptions {
  unsigned resamples = 1000;  ///< bootstrap resamples per (optimizer, problem); >= 1
  std::uint64_t seed = 1;     ///< bootstrap seed (mixed with the problem's key)
  double confidence = 0.95;   ///< interval level, in (0, 1)
  /// simulated runtimes per (function, target) for the restart ECDFs, rounded up to a multiple of the runs
  std::size_t restart_samples = 100;
};

/// One row of ert.csv.
struct ErtRow {
  std::string optimizer, suite, function;
  int function_id = 0;
  std::size_t dimension = 0;
  double target = 0.0;  ///< Δf target
  double ert = 0.0;     ///< +inf when no run hit the target
  double ert_low = 0.0, ert_high = 0.0;
  std::size_t successes = 0, runs = 0;
};

struct EcdfCurve {
  std::string optimizer, suite;
  std::size_t dimension = 0;
  std::string group;             ///< "f1-5" … "f20-24", or "all"
  std::size_t trials = 0;        ///< (function, target, run) triples
  std::vector<double> x;         ///< log10(evaluations / D)
  std::vector<double> fraction;  ///< fraction of trials hit within D · 10^x evaluations
};

struct FixedBudgetRow {
  std::string optimizer, suite, function;
  int function_id = 0;
  std::size_t dimension = 0;
  std::vector<std::uint64_t> budgets;
  std::vector<double> median_delta_f;  ///< median over runs of the best Δf within each budget
};

struct Statistics {
  std::vector<ErtRow> ert;
  std::vector<EcdfCurve> ecdf;
  std::vector<EcdfCurve> ecdf_restarts;  ///< with simulated restarts; trials = (function, target, sample)
  std::vector<FixedBudgetRow> fixed_budget;
  std::vector<std::string> references;  ///< one sentence per suite saying what f_ref is
};

/// The reference f_ref of a run: f_opt, or the best f of all runs on the same instance.
double reference_of(const RunHistory& h, const std::vector<RunHistory>& all);

Statistics compute_statistics(const std::vector<RunHistory>& runs, const StatisticsOptions& options);

/// ert.csv: optimizer,suite,function,dimension,target_delta_f,ert,ert_low,ert_high,successes,runs;
/// "inf" where no run (or no resample) reached the target; fields with commas or quotes quoted.
std::string ert_csv(const std::vector<ErtRow>& rows);
/// Parses ert_csv's output (for the round trip and the tests).
std::vector<ErtRow> read_ert_csv(const std::string& text);

nlohmann::json to_json(const Statistics& s);

/// The suite part of comparison.md: per suite and dimension, the fraction of (function, target, run)
/// triples each optimizer reached within its budget, per bbob group and over all functions.
std::string suite_markdown(const Statistics& s);

}  // namespace tmdopt::experiment
