#pragma once
// `tmdopt study`: the paper's comparison study end to end (Liu, Li & Yu, PLOS ONE 2019, sections 5.3–7),
// on the reference case, every optimiser through optim::minimize with the same budget on the same
// problem instance. Writes into the output directory:
//   fig10_static_envelope … fig23_acceleration_spectra (.json and .csv), table3.md (Table 3 and the peer
//   table), study.json (config, no-TMD values, both tables' summaries, timing), methods.json (every run
//   with its trace), and PNG plots by scripts/plot_study.py when matplotlib is available.

#include <iosfwd>
#include <string>

#include "journal/journal.hpp"
#include "study/study_config.hpp"

namespace tmdopt::study {

struct StudyOptions {
  std::string out_dir = "results/study";  ///< created if needed
  unsigned threads = 1;                   ///< threads of the harness's parallel batches
  bool plot = true;                       ///< run scripts/plot_study.py at the end
  std::string plot_script;                ///< path of plot_study.py (empty = <source>/scripts/plot_study.py)
  /// The journal of the study's optimiser runs (journal/journal.hpp), or null. The sections without an
  /// optimiser (speed sweep, spectrum, time histories) are computed again on resume.
  journal::Journal* journal = nullptr;
};

/// Runs every section; progress on `log`. Throws on bad configuration or unwritable output.
void run_study(const StudyConfig& config, const StudyOptions& options, std::ostream& log);

}  // namespace tmdopt::study
