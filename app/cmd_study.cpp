// tmdopt study — the paper's whole comparison study in one command (study/study_runner.hpp):
//   tmdopt study [--config FILE] [--quick] [--out DIR] [--threads N] [--no-plots]
// --config takes a study file or the name of a shipped one (configs/studies/NAME.json; default "paper");
// --quick is --config quick. Progress goes to stderr; results into DIR (default results/study, or
// build/study_quick with --quick: the coarse study never lands on the committed full one).
#include <iostream>
#include <optional>
#include <thread>

#include "app/commands.hpp"
#include "journal/journaled_folder.hpp"
#include "optim/output_dir.hpp"
#include "optim/parse_values.hpp"
#include "optim/signal_cleanup.hpp"
#include "optim/types.hpp"
#include "parallel/session.hpp"
#include "study/study_runner.hpp"

namespace tmdopt::app {

namespace {
struct StudyArgs {
  std::string config;
  bool quick = false;
  std::string out;  // empty: results/study, or build/study_quick with --quick
  std::string threads;
  bool no_plots = false;
  bool overwrite = false;
  bool resume = false;
};

void run_study_command(const StudyArgs& a) {
  journal::check_resume_flags(a.resume, a.overwrite);
  if (a.quick && !a.config.empty())
    throw optim::InvalidOption("--quick and --config '" + a.config + "' exclude each other");
  const std::string config_name = a.quick ? "quick" : (a.config.empty() ? "paper" : a.config);
  study::StudyOptions o;
  o.out_dir = !a.out.empty() ? a.out : (a.quick ? "build/study_quick" : "results/study");
  o.plot = !a.no_plots;
  if (a.threads.empty()) {
    const unsigned n = std::thread::hardware_concurrency();
    o.threads = n == 0 ? 1 : n;
  } else {
    const std::uint64_t t = optim::parse_count("--threads", a.threads);
    if (t < 1 || t > 1024)
      throw optim::InvalidOption("--threads must be in [1, 1024], got '" + a.threads + "'");
    o.threads = static_cast<unsigned>(t);
  }
  const study::StudyConfig config = study::load_study_config(config_name);
  std::cerr << "tmdopt study: config '" << config_name << "', output " << o.out_dir << ", " << o.threads
            << " thread(s)\n";
  // One run, one configuration per folder (optim/output_dir.hpp); threads and ranks do not change the
  // results. Under mpirun rank 0 alone owns the folder and writes. The journal (--resume) is kept by one
  // process only: with several ranks the runs are computed elsewhere than where they would be journaled.
  const parallel::Communicator& ranks = parallel::world();
  o.ranks = &ranks;
  if (ranks.size() > 1) {
    journal::check_resume_ranks("study", a.resume, ranks.size());
    std::optional<optim::OutputDir> out_dir;
    if (ranks.is_root())
      out_dir.emplace(optim::OutputDir::claim(o.out_dir, "study", config.to_json(), a.overwrite));
    study::run_study(config, o, std::cerr);
    if (out_dir) out_dir->finish();
    return;
  }
  journal::JournaledFolder folder =
      journal::open_journaled_folder(o.out_dir, "study", config.to_json(), a.resume, a.overwrite, std::cerr);
  o.journal = folder.journal.get();
  optim::enable_graceful_stop(optim::kGraceS);  // SIGINT/SIGTERM: finish the evaluations in flight, then stop
  study::run_study(config, o, std::cerr);
  folder.finish();
}
}  // namespace

void add_study_command(CLI::App& app) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "study",
      "the paper's comparison study end to end: speed sweep, DH method, ergodic/integer/GA/PS/VAPS, "
      "NLopt peers, Table 3 and Figs 10-23");
  cmd->add_option("--config", args->config, "study config: file or shipped name (default: paper)");
  cmd->add_flag("--quick", args->quick, "coarse grids and small budgets (configs/studies/quick.json)");
  cmd->add_option("--out", args->out,
                  "output directory (default: results/study; with --quick build/study_quick)");
  cmd->add_option("--threads", args->threads,
                  "threads for parallel batches (default: all cores; under mpirun, per process)");
  cmd->add_flag("--no-plots", args->no_plots, "skip scripts/plot_study.py");
  cmd->add_flag("--overwrite", args->overwrite,
                "write into a folder that holds the results of a different study configuration");
  cmd->add_flag(
      "--resume", args->resume,
      "continue an interrupted study in the output folder from its journal (finished runs restored, "
      "the interrupted one replayed)");
  cmd->callback([args] { run_study_command(*args); });
}

}  // namespace tmdopt::app
