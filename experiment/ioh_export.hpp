#pragma once
// Runs on COCO's bbob suite in IOHprofiler's format for IOHanalyzer (IOHexperimenter's analyzer logger,
// include/ioh/logger/analyzer.hpp, v2: one JSON per function, one data file per dimension). Per optimiser
// folder <dir>/<algorithm>/:
//   IOHprofiler_f<F>_<Name>.json  {"version", "suite": "BBOB", "function_id": F, "function_name": Name,
//       "maximization": false, "algorithm": {"name", "info"}, "attributes": ["evaluations", "raw_y"],
//       "scenarios": [{"dimension": D, "path": "data_f<F>_<Name>/IOHprofiler_f<F>_DIM<D>.dat",
//                      "runs": [{"instance", "evals", "best": {"evals", "y", "x": []}}]}]}
//   data_f<F>_<Name>/IOHprofiler_f<F>_DIM<D>.dat  per run a header line "evaluations raw_y", then one row
//       "<evaluations> <best Δf so far>" per logged improvement (the target-triggered steps of
//       run_history.hpp, which include every first hit of COCO's targets), and a closing row at the run's
//       last evaluation when that was no improvement. raw_y is Δf = f − f_opt, as IOHexperimenter logs
//       bbob problems; best.y is the final Δf and best.x is empty (no points kept).
// The closing row is what IOHanalyzer needs for COCO's ERT: its reader (R/readFiles.R, read_IOH_v1plus)
// sets a data set's maxRT to the largest evaluation count in the .dat file, not to the runs' "evals", and
// its ERT (R/stats.R, SP) charges every unsuccessful run that maxRT. With the closing rows maxRT is the
// longest run, so IOHanalyzer's ERT equals ert.csv wherever the unsuccessful runs of a (function, D,
// target) all used the same number of evaluations (the budget); a run that stopped earlier on its own
// (a local method's tolerance) is charged its own length by COCO and ert.csv, the longest run's by
// IOHanalyzer — checked with IOHanalyzer 0.1.8.11 (scripts/check_coco_tools.sh).

#include <string>
#include <vector>

#include "experiment/run_history.hpp"

namespace tmdopt::experiment {

/// Writes every bbob run of `runs` under <dir>/<folder of its optimizer>/. Returns the files written.
std::vector<std::string> write_ioh(const std::vector<RunHistory>& runs, const std::string& dir,
                                   const std::vector<std::pair<std::string, std::string>>& folders);

/// Reads a folder written by write_ioh back (f_opt = 0, best_f = Δf; no samples). InvalidInput naming
/// the file on malformed input.
std::vector<RunHistory> read_ioh(const std::string& algorithm_dir);

}  // namespace tmdopt::experiment
