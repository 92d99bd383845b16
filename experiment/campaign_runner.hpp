#pragma once
// Runs a campaign (optim/campaign.hpp): every optimiser on every listed problem × seed and on every suite
// problem once, whole runs in parallel on `threads` threads (each run writes its own slot, so every
// output is the same on 1 and 2 threads), with one shared progress display (optim/progress.hpp). Then
// writes, under the campaign's "out" directory (all atomically):
//   summary.json, comparison.md     per-cell statistics of listed problems (single target, repeats marked
//                                   identical when a deterministic optimiser's seeds change nothing) and
//                                   the COCO statistics of every problem;
//   ecdf.json, ecdf.csv             the single-target ECDF (campaigns with a "target");
//   ert.csv, statistics.json        COCO's 51-target ERT with bootstrap intervals, runtime ECDFs per
//                                   dimension and group, fixed-budget medians (experiment/statistics.hpp);
//   runs/*.json                     one record per run (unless "run_files": false);
//   coco/<optimizer>/, ioh/<optimizer>/  with "export" (experiment/coco_export.hpp, ioh_export.hpp).

#include <iosfwd>
#include <string>
#include <vector>

#include "experiment/run_history.hpp"
#include "experiment/statistics.hpp"
#include "journal/journal.hpp"
#include "optim/campaign.hpp"
#include "optim/registry.hpp"

namespace tmdopt::experiment {

struct CampaignReport {
  std::vector<optim::RunSummary> runs;
  std::vector<RunHistory> histories;  ///< same order as runs
  std::vector<optim::CellStats> cells;
  optim::Ecdf ecdf;  ///< single-target ECDF (empty without a campaign target)
  Statistics statistics;
  std::string summary_path, comparison_path, ecdf_json_path, ecdf_csv_path, ert_csv_path, statistics_path;
  std::vector<std::string> exported;  ///< files written by the exporters
};

/// The folder (and COCO algId) of an optimiser spec: the spec with every character other than letters,
/// digits, '.', '-' turned into '_' ("vaps:eta=0.1" → "vaps_eta_0.1").
std::string optimizer_folder(const std::string& spec);

/// Checks every spec first (creating each problem and optimiser once, so unknown names and options fail
/// before anything runs) and that `out` is writable; then runs and writes everything listed above.
/// `threads_override` > 0 replaces the campaign's "threads". Progress goes to `log`. With a `journal`
/// (journal/journal.hpp), every run's evaluations and its finish are journaled; a run the journal holds as
/// finished (and whose run file, when kept, is there) is restored from it, an unfinished one is replayed.
CampaignReport run_campaign(const optim::Campaign& campaign, const optim::Registry<optim::Problem>& problems,
                            const optim::Registry<optim::Optimizer>& optimizers, std::ostream& log,
                            unsigned threads_override = 0, journal::Journal* journal = nullptr);

}  // namespace tmdopt::experiment
