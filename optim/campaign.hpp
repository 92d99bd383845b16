#pragma once
// Benchmark campaigns: optimisers × problems × seeds under one budget, and the statistics the field
// compares them by (after COCO/BBOB, Hansen et al., "COCO: a platform for comparing continuous optimizers
// in a black-box setting", Optim. Methods Softw. 36 (2021); and "Real-parameter black-box optimization
// benchmarking: experimental setup", 2010):
//   - per problem × optimiser: median, quartiles, min and max of the best f; success rate (runs reaching the
//     target); median evaluations to reach the target over successful runs; and the expected running time
//     ERT = (sum over all runs of evaluations spent until success or until the run ended) / successes;
//   - per optimiser: the empirical cumulative distribution (ECDF) of evaluations-to-target over every
//     (problem, seed) run, on a log-spaced grid of evaluation counts — the fraction of runs solved within b
//     evaluations, F(b) = #{runs with evaluations_to_target <= b} / #runs (unsolved runs never count).
//
// Campaign file (JSON; unknown keys are rejected with their path):
//   {"name": "quick_analytic",
//    "optimizers": ["random", "vaps:eta=0.1", {"name": "ga", "population": 30}],
//    "problems": ["sphere:dim=2", "rastrigin:dim=5,instance=1"],       (listed problems, and/or a suite:)
//    "suite": {"name": "bbob", "functions": "1-24", "dimensions": [2, 3, 5, 10, 20], "instances": "1-15"}
//           | {"name": "vbtmd", "problem": "vbtmd:case=hongqi", "instances": "1-5", "speeds_kmh": [40, 60]},
//    "seeds": [1, 2, 3]  |  "repeats": 5          (listed problems only; repeats n = seeds 1..n),
//    "budget": {"max_evaluations": 2000} | {"evaluations_per_dim": 1000}, optional "max_wall_time_s": 60,
//    "target": {"absolute": 1e-6}  |  {"relative_to_known": 1e-8}   (listed problems; target = f* + eps),
//    "out": "results/quick_analytic",
//    optional: "keep_trace": false, "stop_at_target": true, "threads": 1, "cache": false,
//              "ecdf_points_per_decade": 10,
//              "start": "problem" | "random"}
// start=random gives local methods a different start per seed: x0 ~ U(box) from random_start_point
// (optim/random_start.hpp) — the same x0 for every optimiser at the same seed (common random numbers),
// and a stream apart from the optimiser's own (which is seeded with the seed).
//              "ecdf_points_per_decade": 10, "export": ["coco", "ioh"], "run_files": true,
//              "bootstrap": {"resamples": 1000, "seed": 1}}
// A suite runs each optimiser once per instance (COCO: the instances are the repetitions), with a seed
// derived from (suite, function, dimension, instance) and a start point drawn uniformly in the box from
// that seed by the same random_start_point, so deterministic optimisers have distinct runs too.
// "threads" runs whole runs in parallel.

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/random_start.hpp"
#include "optim/registry.hpp"
#include "optim/result.hpp"

namespace tmdopt::optim {

/// The value a run must reach to count as solved.
struct CampaignTarget {
  bool relative_to_known = false;  ///< false: f <= value; true: f <= f* + value (needs a known optimum)
  double value = 0.0;              ///< the absolute target, or the precision eps >= 0 above f*
  /// The target f for a problem with this known optimum; throws InvalidOption for a relative target on a
  /// problem without a known optimum (naming the problem).
  double for_problem(const std::string& problem, const std::optional<KnownOptimum>& known) const;
  std::string describe() const;  ///< "f <= 1e-06" or "f <= f* + 1e-08"
};

/// A suite a campaign enumerates (after COCO's coco_suite.c: a suite only lists (function, dimension,
/// instance); targets and recording belong to the observer, here the statistics of experiment/).
struct CampaignSuite {
  std::string name;                      ///< "bbob" or "vbtmd"
  std::vector<int> functions;            ///< bbob: function numbers in [1, 24]
  std::vector<std::size_t> dimensions;   ///< bbob: D >= 2
  std::vector<std::uint64_t> instances;  ///< bbob: instance numbers >= 1; vbtmd: road-roughness seeds
  std::string problem = "vbtmd";         ///< vbtmd: the problem spec whose road seed (and speed) vary
  std::vector<double> speeds_kmh;        ///< vbtmd: optional speeds; every (seed, speed) is an instance
};

/// One problem of a campaign: a listed spec, or one (function, dimension, instance) of a suite.
struct CampaignProblem {
  std::string spec;            ///< the problem spec to create
  std::string suite;           ///< "bbob", "vbtmd", or "" for a listed problem
  std::string function;        ///< "1".."24" (bbob), the base spec (vbtmd), the spec (listed)
  int function_id = 0;         ///< bbob function number; 0 otherwise
  std::size_t dimension = 0;   ///< bbob: the suite's D; 0 = ask the problem
  std::uint64_t instance = 0;  ///< bbob instance / vbtmd instance index (1-based); 0 for listed problems
  std::string instance_label;  ///< "3", "seed 7, 40 km/h"
};

struct Campaign {
  std::string name;
  std::vector<std::string> optimizers;    ///< optimiser specs (objects are turned into spec strings)
  std::vector<std::string> problems;      ///< listed problem specs (may be empty when a suite is given)
  std::optional<CampaignSuite> suite;     ///< a suite of problems (instances are the repetitions)
  std::vector<std::uint64_t> seeds;       ///< optimiser seeds; every listed problem × optimiser runs each
  std::uint64_t max_evaluations = 0;      ///< the hard evaluation budget of every run (0: per dimension)
  std::uint64_t evaluations_per_dim = 0;  ///< budget = this × D when max_evaluations is 0
  double max_wall_time_s = std::numeric_limits<double>::infinity();  ///< per run; > 0
  CampaignTarget target;                 ///< the single target of listed problems' statistics
  bool has_target = false;               ///< false: a suite-only campaign (COCO's 51 targets only)
  std::string out;                       ///< output directory
  bool keep_trace = false;               ///< keep each run's trace in its JSON file
  bool stop_at_target = true;            ///< the harness stops a run once it reaches the target
  unsigned threads = 1;                  ///< runs executed in parallel (whole runs; outputs identical)
  bool cache = false;                    ///< harness cache on every run
  unsigned ecdf_points_per_decade = 10;  ///< ECDF grid density
  bool random_start = false;             ///< "start": "random" (true) or "problem" (the problem's own)
  std::vector<std::string> exports;      ///< "coco", "ioh": data for COCO's and IOHprofiler's tools
  bool run_files = true;                 ///< write runs/<problem>__<optimizer>__seed<s>.json per run
  unsigned bootstrap_resamples = 1000;   ///< percentile-bootstrap resamples of ERT (>= 1000)
  std::uint64_t bootstrap_seed = 1;      ///< seed of the bootstrap (outputs are deterministic)

  /// The hard evaluation budget of a run on a problem of dimension D.
  std::uint64_t budget_for(std::size_t dimension) const;
  /// Listed problems, then the suite's (function, dimension, instance) in that nesting order.
  std::vector<CampaignProblem> expand() const;
  /// The optimiser seeds of a problem: the campaign's seeds for a listed problem; for a suite problem one
  /// seed derived from (suite, function, dimension, instance) — FNV-1a 64 of "suite|function|D|instance".
  std::vector<std::uint64_t> seeds_for(const CampaignProblem& p) const;

  /// Reads and checks a campaign; InvalidOption naming the key's path ("campaign.budget.max_evaluations")
  /// and the value for unknown keys, wrong types, missing keys and out-of-range values.
  static Campaign from_json(const nlohmann::json& j);
  nlohmann::json to_json() const;
};

/// One run of a campaign, as summarised for the statistics.
struct RunSummary {
  std::string problem;    ///< problem spec, as in the campaign (or built by the suite)
  std::string optimizer;  ///< optimiser spec, as in the campaign
  std::uint64_t seed = 0;
  double best_f = 0.0;
  std::uint64_t evaluations = 0;
  std::uint64_t unique_evaluations = 0;
  std::uint64_t failed_evaluations = 0;  ///< NaN/inf or throwing evaluations (the harness's count)
  std::string termination;
  double wall_time_s = 0.0;
  double target_f = 0.0;
  std::optional<std::uint64_t> evaluations_to_target;  ///< unset when the target was not reached
  std::string file;              ///< the run's JSON file, relative to the out dir ("" when run files are off)
  std::uint64_t trace_hash = 0;  ///< FNV-1a 64 of the run's f values (identical repeats have equal hashes)
};
nlohmann::json to_json(const RunSummary& r);

/// 1 + the index of the first trace entry with f <= target_f (evaluations requested until then), or unset.
std::optional<std::uint64_t> evaluations_to_target(const std::vector<TraceEntry>& trace, double target_f);

/// Sample quantile with linear interpolation between order statistics (Hyndman & Fan 1996, type 7, the
/// numpy/R default): h = (n - 1) q, Q = x_(floor h) + (h - floor h) (x_(floor h + 1) - x_(floor h)), 0-based.
/// Throws InvalidInput for an empty sample or q outside [0, 1].
double quantile(std::vector<double> values, double q);

/// Statistics of one problem × optimiser cell.
struct CellStats {
  std::string problem;
  std::string optimizer;
  std::size_t runs = 0;
  std::uint64_t failed_evaluations = 0;  ///< summed over the cell's runs
  double best_f_median = 0.0;
  double best_f_q1 = 0.0;  ///< first quartile (the IQR is q3 - q1)
  double best_f_q3 = 0.0;
  double best_f_min = 0.0;
  double best_f_max = 0.0;
  std::size_t successes = 0;
  double success_rate = 0.0;
  std::optional<double> median_evaluations_to_target;  ///< over successful runs; unset when none
  std::optional<double> ert;                           ///< expected running time; unset when no success
  bool identical_repeats = false;  ///< >= 2 runs and every run's f sequence the same (a deterministic method)
};
nlohmann::json to_json(const CellStats& c);

/// Groups runs by (problem, optimizer) in order of first appearance and computes each cell's statistics.
std::vector<CellStats> aggregate(const std::vector<RunSummary>& runs);

/// ECDF of evaluations-to-target per optimiser over all its (problem, seed) runs.
struct Ecdf {
  std::vector<std::uint64_t> grid;            ///< evaluation counts b
  std::vector<std::string> optimizers;        ///< in order of first appearance
  std::vector<std::size_t> runs;              ///< runs per optimiser
  std::vector<std::vector<double>> fraction;  ///< fraction[o][k] = F_o(grid[k])
};

/// The distinct integers floor(10^(k / points_per_decade)), k = 0, 1, ..., up to max_evaluations, which
/// is always the last point. Throws InvalidInput for max_evaluations < 1 or points_per_decade < 1.
std::vector<std::uint64_t> log_grid(std::uint64_t max_evaluations, unsigned points_per_decade);
Ecdf compute_ecdf(const std::vector<RunSummary>& runs, const std::vector<std::uint64_t>& grid);
nlohmann::json to_json(const Ecdf& e);
/// CSV: header "evaluations,<optimizer 1>,...", one row per grid point; fields with commas or quotes quoted.
std::string to_csv(const Ecdf& e);

/// The comparison table: per problem, one row per optimiser.
std::string comparison_markdown(const Campaign& campaign, const std::vector<CellStats>& cells);

/// A spec as a file or folder name: every character other than letters, digits, '.', '-' becomes '_'.
std::string file_stem(const std::string& spec);
/// A CSV field: quoted (with doubled quotes) when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& s);
/// The whole text of a file; InvalidInput "<what>: cannot read '<path>'" when it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what);

/// FNV-1a 64 of the bytes of each value, in order (run fingerprints, derived seeds).
std::uint64_t fnv1a64(const std::string& text, std::uint64_t hash = 14695981039346656037ull);
std::uint64_t trace_fingerprint(const std::vector<TraceEntry>& trace);

/// "1-24", "1,3,5-7" or a JSON array of integers → the list (ascending as written, no duplicates);
/// InvalidOption naming `field` otherwise.
std::vector<std::uint64_t> parse_index_list(const nlohmann::json& v, const std::string& field,
                                            std::uint64_t min, std::uint64_t max);

}  // namespace tmdopt::optim
