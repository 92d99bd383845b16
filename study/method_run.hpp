#pragma once
// One optimiser run of the study, always through optim::minimize (the harness counts every evaluation and
// enforces the same hard budget for every method), and the damping rates of its best design (BRIEF §6;
// vbtmd/simulation_result.hpp): β = (D_max − D_z) / (D_max − D_0) (paper Eq 14 as we read it),
// displacement reduction (D_max − D_z) / D_max, acceleration reduction (A_max − A_z) / A_max.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "journal/journal.hpp"
#include "optim/driver.hpp"
#include "optim/progress.hpp"
#include "optim/result.hpp"
#include "problems/vbtmd_problem.hpp"
#include "study/response_recorder.hpp"
#include "vbtmd/simulation_result.hpp"

namespace tmdopt::study {

using vbtmd::DampingRates;
/// Damping rates of a design relative to the case without TMD (BRIEF §6), at one output point.
DampingRates damping_rates(const problems::PeakResponse& with, const problems::PeakResponse& without,
                           double static_peak_m);

/// The outcome of one run.
struct MethodRun {
  std::string label;   ///< row label
  std::string spec;    ///< optimiser spec as created
  std::string figure;  ///< figure it feeds, or ""
  std::uint64_t seed = 0;
  optim::Result result;             ///< harness counts, best point (of the search problem), trace
  optim::Point design;              ///< best point in the vbtmd problem's variables
  problems::PeakResponse response;  ///< responses of the design (first case; recorded during the run)
  DampingRates rates;
};
nlohmann::json to_json(const MethodRun& run, bool with_trace);

/// What to run.
struct MethodRequest {
  std::string label;
  std::string spec;
  std::string figure;
  std::uint64_t seed = 0;
  std::uint64_t budget = 0;           ///< hard evaluation budget (0 = none: the optimiser must stop itself)
  std::optional<optim::Point> start;  ///< start point in the search problem's variables
  unsigned threads = 1;
  /// The study's journal (journal/journal.hpp), or null: a finished run is restored from it, an unfinished
  /// one replayed; the run's key is its search problem, label, spec and seed.
  journal::Journal* journal = nullptr;
};

/// Runs `request` on `search` (the recorder itself or a view of it); `to_design` maps a point of
/// `search` to the vbtmd problem's variables (identity when search is the recorder). With a journal, the
/// run's evaluations carry their responses (study/response_log.hpp).
MethodRun run_method(const optim::Problem& search, const ResponseRecorder& recorder,
                     const std::function<optim::Point(const optim::Point&)>& to_design,
                     const MethodRequest& request, optim::Progress& progress);

}  // namespace tmdopt::study
