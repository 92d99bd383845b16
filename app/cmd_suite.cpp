// tmdopt suite CAMPAIGN [--threads N] — optimisers × problems × seeds, or × a suite's instances, under one
// budget (optim/campaign.hpp, experiment/campaign_runner.hpp); writes one JSON per run, summary.json,
// comparison.md, ert.csv, statistics.json (and ecdf.json/csv with a single target, coco/ and ioh/ with
// "export") under the campaign's "out" directory, and the PNGs through scripts/plot_ecdf.py and
// scripts/plot_coco.py when /usr/bin/python3 has matplotlib.
// CAMPAIGN is a path or the name of a shipped campaign (configs/campaigns/<name>.json).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "experiment/campaign_runner.hpp"
#include "journal/journaled_folder.hpp"
#include "optim/child_process.hpp"
#include "optim/output_dir.hpp"
#include "optim/parse_values.hpp"
#include "optim/signal_cleanup.hpp"
#include "parallel/session.hpp"
#include "problems/builtin_problems.hpp"
#include "vbtmd/config_reader.hpp"

namespace tmdopt::app {

namespace {
namespace fs = std::filesystem;

constexpr const char* kPython = "/usr/bin/python3";

/// Runs scripts/<script_name> on `input` and `output` when /usr/bin/python3 and matplotlib are available;
/// says so when they are not (the data files are complete either way). The script runs as a child that
/// dies with us (optim/child_process.hpp); an interrupted plot ends the command with an error.
void plot(const std::string& script_name, const std::string& input, const std::string& output) {
  const fs::path script = fs::path(TMDOPT_CONFIG_DIR).parent_path() / "scripts" / script_name;
  if (!fs::exists(kPython) || !optim::run_child({kPython, "-c", "import matplotlib"}, /*quiet=*/true).ok()) {
    std::cerr << "tmdopt: no plot: " << kPython << " with matplotlib is not available (data in " << input
              << "; plot later with " << script.string() << ")\n";
    return;
  }
  if (!fs::exists(script)) {
    std::cerr << "tmdopt: no plot: " << script.string() << " not found\n";
    return;
  }
  std::cout << std::flush;  // keep our output ahead of the script's
  const optim::ChildOutcome rc = optim::run_child({kPython, script.string(), input, output});
  if (!rc.ok()) std::cerr << "tmdopt: plotting failed: " << script.string() << " " << rc.describe() << "\n";
}

/// --overwrite of another campaign's folder: its per-run files go, so that runs/ matches summary.json.
void remove_run_files(const std::string& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(out) / "runs", ec))
    if (e.path().extension() == ".json") fs::remove(e.path(), ec);
}

std::uint64_t failed_evaluations(const std::vector<optim::RunSummary>& runs) {
  std::uint64_t n = 0;
  for (const auto& r : runs) n += r.failed_evaluations;
  return n;
}

void run_suite(const std::string& campaign_file, const std::string& threads_text, bool overwrite, bool resume,
               bool plots) {
  journal::check_resume_flags(resume, overwrite);
  const optim::Campaign campaign = optim::Campaign::from_json(vbtmd::load_config(campaign_file, "campaigns"));
  unsigned threads = 0;
  if (!threads_text.empty()) {
    const std::uint64_t t = optim::parse_count("--threads", threads_text);
    if (t < 1 || t > 1024) throw optim::InvalidOption("--threads must be in [1, 1024], got " + threads_text);
    threads = static_cast<unsigned>(t);
  }
  const std::size_t problems_n = campaign.expand().size();
  std::cerr << "tmdopt: campaign '" << campaign.name << "': " << problems_n << " problems ("
            << campaign.problems.size() << " listed x " << campaign.seeds.size() << " seeds"
            << (campaign.suite ? ", suite " + campaign.suite->name : std::string()) << ") x "
            << campaign.optimizers.size() << " optimizers, budget "
            << (campaign.max_evaluations > 0 ? std::to_string(campaign.max_evaluations)
                                             : std::to_string(campaign.evaluations_per_dim) + " x D")
            << " evaluations"
            << (campaign.has_target ? ", target " + campaign.target.describe() : std::string())
            << ", COCO's 51 targets, " << (threads > 0 ? threads : campaign.threads) << " threads\n";
  // Under mpirun: whole runs spread over the ranks; rank 0 alone owns the folder, writes, and keeps the
  // journal, which the other ranks' runs reach in parts (the others return from run_campaign with nothing
  // to write). So --resume works under mpirun too, with any number of processes: the finished runs are
  // restored, the others run again (an interrupted run of another rank from its seed).
  const parallel::Communicator& ranks = parallel::world();
  std::optional<journal::JournaledFolder> folder;
  if (ranks.is_root()) {
    folder.emplace(journal::open_journaled_folder(campaign.out, "suite", campaign.to_json(), resume,
                                                  overwrite, std::cerr));
    if (folder->dir.previous() == optim::OutputDir::Previous::kReplaced) remove_run_files(campaign.out);
  }
  // SIGINT/SIGTERM: finish the evaluations in flight, then stop (one process; under mpirun a signal ends
  // the job, and the journal holds what reached rank 0).
  if (ranks.size() == 1) optim::enable_graceful_stop(optim::kGraceS);
  const experiment::CampaignReport report =
      experiment::run_campaign(campaign, problems::problem_registry(), optim::optimizer_registry(), std::cerr,
                               threads, folder ? folder->journal.get() : nullptr, ranks);
  if (!ranks.is_root()) return;
  std::ifstream md(report.comparison_path);
  std::cout << md.rdbuf() << "\n";
  std::cout << "wrote " << report.runs.size() << " runs: " << report.summary_path << ", "
            << report.comparison_path << ", " << report.ert_csv_path << ", " << report.statistics_path;
  if (!report.ecdf_json_path.empty())
    std::cout << ", " << report.ecdf_json_path << ", " << report.ecdf_csv_path;
  if (!report.exported.empty()) std::cout << ", " << report.exported.size() << " exported files";
  std::cout << "\n";
  const nlohmann::json finished = {{"runs", report.runs.size()},
                                   {"failed_evaluations", failed_evaluations(report.runs)}};
  folder->finish(finished);
  if (!plots) return;
  if (!report.ecdf_json_path.empty())
    plot("plot_ecdf.py", report.ecdf_json_path,
         (fs::path(report.ecdf_json_path).parent_path() / "ecdf.png").string());
  plot("plot_coco.py", report.statistics_path, campaign.out);
}
}  // namespace

void add_suite_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("suite", "Run a campaign: optimizers x problems x seeds, with comparison and ECDF");
  auto file = std::make_shared<std::string>();
  auto threads = std::make_shared<std::string>();
  cmd->add_option("campaign", *file, "campaign JSON file, or the name of one in configs/campaigns/")
      ->required();
  cmd->add_option(
      "--threads", *threads,
      "runs executed in parallel (overrides the campaign's \"threads\"; under mpirun, per process)");
  auto overwrite = std::make_shared<bool>(false);
  cmd->add_flag("--overwrite", *overwrite,
                "replace the results of a different campaign in the output folder (its runs/ files go)");
  auto resume = std::make_shared<bool>(false);
  cmd->add_flag("--resume", *resume,
                "continue an interrupted run in the output folder from its journal (finished runs restored, "
                "the interrupted ones replayed)");
  auto no_plots = std::make_shared<bool>(false);
  cmd->add_flag("--no-plots", *no_plots, "skip the PNG plots (scripts/plot_ecdf.py, scripts/plot_coco.py)");
  cmd->callback([file, threads, overwrite, resume, no_plots] {
    run_suite(*file, *threads, *overwrite, *resume, !*no_plots);
  });
}

}  // namespace tmdopt::app
