#include "experiment/campaign_runner.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <set>
#include <stdexcept>

#include "experiment/coco_export.hpp"
#include "experiment/ioh_export.hpp"
#include "experiment/run_codec.hpp"
#include "journal/journal.hpp"
#include "optim/distributed_jobs.hpp"
#include "optim/json_io.hpp"
#include "optim/progress.hpp"
#include "optim/run_request.hpp"
#include "provenance/provenance.hpp"

namespace tmdopt::experiment {

namespace {
namespace fs = std::filesystem;
using optim::Campaign;
using optim::CampaignProblem;

/// Per-run lines are kept for small campaigns; a large one shows only the progress display.
constexpr std::size_t kMaxRunLines = 1000;

struct PreparedProblem {
  CampaignProblem meta;
  std::unique_ptr<optim::Problem> instance;
  std::optional<optim::KnownOptimum> known;
  std::size_t dimension = 0;
  std::optional<double> campaign_target;  // f of the campaign's single target (listed problems)
  std::optional<double> stop_f;           // the harness stops here (when stop_at_target)
};

struct Job {
  std::size_t problem = 0;
  std::size_t optimizer = 0;
  std::uint64_t seed = 0;
  std::string file;
};
}  // namespace

std::string optimizer_folder(const std::string& spec) {
  return optim::file_stem(spec);
}

CampaignReport run_campaign(const Campaign& campaign, const optim::Registry<optim::Problem>& problems,
                            const optim::Registry<optim::Optimizer>& optimizers, std::ostream& log,
                            unsigned threads_override, journal::Journal* journal,
                            const parallel::Communicator& ranks) {
  if (journal != nullptr && !ranks.is_root())
    throw std::logic_error("run_campaign: the journal is rank 0's (the others pass none)");
  // Everything that can be wrong is found before the first run.
  std::vector<PreparedProblem> prepared;
  for (auto& meta : campaign.expand()) {
    PreparedProblem p;
    p.instance = problems.create(meta.spec);
    p.dimension = p.instance->dimension();
    if (meta.dimension != 0 && meta.dimension != p.dimension)
      throw optim::InvalidOption("campaign: problem '" + meta.spec + "' has dimension " +
                                 std::to_string(p.dimension) + ", the suite asked for " +
                                 std::to_string(meta.dimension));
    meta.dimension = p.dimension;
    p.known = p.instance->known_optimum();
    if (meta.suite.empty() && campaign.has_target) {
      p.campaign_target = campaign.target.for_problem(meta.spec, p.known);
      if (campaign.stop_at_target) p.stop_f = p.campaign_target;
    } else if (meta.suite == "bbob" && campaign.stop_at_target) {
      if (!p.known)
        throw optim::InvalidOption("campaign: bbob problem '" + meta.spec + "' has no known optimum");
      p.stop_f = p.known->f + kCocoPrecision;  // COCO's final target
    }
    p.meta = std::move(meta);
    prepared.push_back(std::move(p));
  }
  for (const auto& spec : campaign.optimizers) optimizers.create(spec);
  const fs::path out(campaign.out);
  if (ranks.is_root())
    optim::ensure_writable_directory(campaign.run_files ? (out / "runs").string() : out.string());

  std::vector<Job> jobs;
  std::set<std::string> files;
  for (std::size_t pi = 0; pi < prepared.size(); ++pi)
    for (std::size_t oi = 0; oi < campaign.optimizers.size(); ++oi)
      for (auto seed : campaign.seeds_for(prepared[pi].meta)) {
        Job j{pi, oi, seed, ""};
        if (campaign.run_files) {
          j.file = "runs/" + optim::file_stem(prepared[pi].meta.spec) + "__" +
                   optim::file_stem(campaign.optimizers[oi]) + "__seed" + std::to_string(seed) + ".json";
          if (!files.insert(j.file).second)
            throw optim::InvalidOption("campaign: two runs would both be written to '" + j.file +
                                       "' (specs differ only in punctuation)");
        }
        jobs.push_back(std::move(j));
      }

  const unsigned threads = threads_override > 0 ? threads_override : campaign.threads;
  const bool bar = optim::is_terminal(log);
  optim::Progress progress(log, jobs.size(),
                           {.label = "tmdopt suite", .unit = "runs", .interval_s = 5.0, .bar = bar});
  const bool run_lines = !bar && jobs.size() <= kMaxRunLines;
  std::mutex log_mutex;
  std::size_t finished = 0;

  CampaignReport report;
  report.runs.resize(jobs.size());
  report.histories.resize(jobs.size());
  // With a journal (rank 0): each run's log, held from its run to its delivery (runs computed on rank 0;
  // another rank's runs are journaled when they reach rank 0, without their evaluations).
  std::vector<std::unique_ptr<journal::RunLog>> run_logs(jobs.size());
  const auto run_key = [&](std::size_t k) {
    const Job& job = jobs[k];
    return std::to_string(k) + "|" + prepared[job.problem].meta.spec + "|" +
           campaign.optimizers[job.optimizer] + "|seed " + std::to_string(job.seed);
  };
  // Rank 0, one finished run at a time (those the journal restores first, then its own as they end and
  // the other ranks' after each gather): the run's file (not for a run restored from the journal: its
  // file is there), its journal entry, its line or the progress display, and its slot in the report.
  const auto deliver = [&](std::size_t k, FinishedRun&& done, bool from_journal) {
    const PreparedProblem& p = prepared[jobs[k].problem];
    const optim::RunSummary& s = done.summary;
    if (campaign.run_files && !done.record.is_null())
      optim::write_json_atomic((out / s.file).string(), done.record);
    if (journal && !from_journal) {
      // Journaled as delivered, its file's content aside (the file is on disk; decode_run restores the
      // rest): through its log when rank 0 ran it, else (another rank's run) without its evaluations.
      done.record = nullptr;
      const std::string payload = encode_run(done);
      if (run_logs[k]) {
        journal->finish_run(*run_logs[k], payload, /*keep_evaluations=*/false);
        run_logs[k].reset();
      } else {
        journal->record_finished(run_key(k), payload);
      }
    }
    if (run_lines) {
      std::lock_guard<std::mutex> lock(log_mutex);
      ++finished;
      log << "[" << finished << "/" << jobs.size() << "] " << s.problem << " | " << s.optimizer << " | seed "
          << s.seed << ": best f " << optim::format_number(s.best_f) << ", " << s.evaluations
          << " evaluations (" << s.failed_evaluations << " failed), " << s.termination
          << (!p.campaign_target        ? std::string()
              : s.evaluations_to_target ? ", target at " + std::to_string(*s.evaluations_to_target)
                                        : std::string(", target not reached"))
          << "\n"
          << std::flush;
    } else {
      progress.add(1, std::numeric_limits<double>::quiet_NaN(), s.failed_evaluations);
    }
    report.runs[k] = std::move(done.summary);
    report.histories[k] = std::move(done.history);
  };
  // The journal (journal/journal.hpp): a finished run is restored from its recorded result, not run, and
  // delivered now; rank 0 reads which are, and every rank learns it (the runs left are what run_jobs
  // spreads). What is restored is what the campaign keeps of a run (its summary and history; its file is
  // on disk), exactly as it was delivered the first time — not the whole Result, whose trace would make a
  // bbob campaign's journal gigabytes.
  std::string finished_flags(jobs.size(), '\0');
  if (journal)
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const std::optional<std::string> recorded = journal->finished(run_key(k));
      if (!recorded || (campaign.run_files && !fs::exists(out / jobs[k].file)))
        continue;  // none, or file gone
      FinishedRun done;
      try {
        done = decode_run(*recorded);
      } catch (const std::exception& e) {
        throw journal::JournalError("journal: run '" + run_key(k) + "': unreadable record (" + e.what() +
                                    "); start again with --overwrite");
      }
      deliver(k, std::move(done), /*from_journal=*/true);
      finished_flags[k] = 1;
    }
  if (ranks.size() > 1) finished_flags = ranks.broadcast(finished_flags);
  if (finished_flags.size() != jobs.size())
    throw std::runtime_error("parallel: rank 0 has " + std::to_string(finished_flags.size()) +
                             " runs, this rank " + std::to_string(jobs.size()));
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (finished_flags[k] == 0) todo.push_back(k);

  optim::DistributedJobs<FinishedRun> work;
  work.count = todo.size();
  // Expected cost of a run: its evaluation budget times the dimension (a bbob evaluation and most
  // optimisers' work per evaluation grow with D); runs that stop at a target end sooner.
  for (std::size_t k : todo) {
    const std::size_t d = prepared[jobs[k].problem].dimension;
    work.cost.push_back(static_cast<double>(campaign.budget_for(d)) *
                        static_cast<double>(std::max<std::size_t>(d, 1)));
  }
  // Under mpirun the other ranks' runs reach rank 0 (its outputs and journal) in parts, so a killed job
  // loses at most the part in progress: about 2 runs per thread of every rank in a part, at most 64 parts
  // (each part waits for its slowest rank; optim/distributed_jobs.hpp). Every rank computes the same.
  if (ranks.size() > 1)
    work.rounds = std::clamp<std::size_t>(todo.size() / (std::size_t{2} * ranks.size() * threads), 1, 64);
  work.encode = encode_run;
  work.decode = decode_run;
  work.run = [&](std::size_t t) {
    const std::size_t k = todo[t];
    const Job& job = jobs[k];
    const PreparedProblem& p = prepared[job.problem];
    const std::string& ospec = campaign.optimizers[job.optimizer];
    optim::RunRequest req;
    req.problem = p.meta.spec;
    req.optimizer = ospec;
    req.max_evaluations = campaign.budget_for(p.dimension);
    req.max_wall_time_s = campaign.max_wall_time_s;
    req.target_f = p.stop_f;
    req.seed = job.seed;
    req.threads = 1;  // parallel across runs, not within one
    req.cache = campaign.cache;
    req.record_trace = true;  // the history is read from it; written to the run file only when kept
    req.trace_in_record = campaign.keep_trace;
    req.build_record = campaign.run_files;  // a trace as JSON costs more than a bbob run
    // a suite's runs (one per instance) and listed problems with "start": "random" start from the same
    // generator (optim/random_start.hpp), at the run's seed
    if (!p.meta.suite.empty() || campaign.random_start)
      req.start = optim::random_start_point(p.instance->bounds(), job.seed);
    // An unfinished run is replayed from its recorded evaluations (those rank 0 journaled) and goes on.
    // Only costly evaluations are journaled (journal.hpp, Evaluations::kCostly): an interrupted run of
    // cheap ones is computed again on resume.
    std::unique_ptr<journal::RunLog> run_log;
    if (journal) run_log = journal->begin_run(run_key(k), journal::Journal::Evaluations::kCostly);
    req.log = run_log.get();
    std::unique_ptr<optim::Problem> own;
    if (!p.instance->thread_safe() && threads > 1) own = problems.create(p.meta.spec);
    optim::RunOutcome outcome = optim::execute(req, own ? *own : *p.instance, *optimizers.create(ospec));
    const optim::Result& r = outcome.result;

    FinishedRun done;
    optim::RunSummary& s = done.summary;
    s.problem = req.problem;
    s.optimizer = ospec;
    s.seed = job.seed;
    s.best_f = r.best_f;
    s.evaluations = r.evaluations;
    s.unique_evaluations = r.unique_evaluations;
    s.failed_evaluations = r.failed_evaluations;
    s.termination = optim::to_string(r.termination);
    s.wall_time_s = r.wall_time_s;
    s.target_f = p.campaign_target ? *p.campaign_target : std::numeric_limits<double>::quiet_NaN();
    if (p.campaign_target)
      s.evaluations_to_target = optim::evaluations_to_target(r.trace, *p.campaign_target);
    s.file = job.file;
    s.trace_hash = optim::trace_fingerprint(r.trace);

    RunHistory& h = done.history;
    h.optimizer = ospec;
    h.suite = p.meta.suite;
    h.function = p.meta.function;
    h.function_id = p.meta.function_id;
    h.dimension = p.dimension;
    h.instance = p.meta.suite.empty() ? job.seed : p.meta.instance;
    h.seed = job.seed;
    if (p.known) h.f_opt = p.known->f;
    h.budget = req.max_evaluations;
    record_trace(h, r.trace);

    if (run_log) run_logs[k] = std::move(run_log);  // finished in deliver, once its run file is written
    if (campaign.run_files) {
      outcome.record["campaign"] = campaign.name;
      outcome.record["suite"] = p.meta.suite;
      outcome.record["instance"] = p.meta.instance_label;
      outcome.record["target_f"] = optim::json_number(s.target_f);
      outcome.record["evaluations_to_target"] =
          s.evaluations_to_target ? nlohmann::json(*s.evaluations_to_target) : nlohmann::json(nullptr);
      done.record = std::move(outcome.record);
    }
    return done;
  };
  work.deliver = [&](std::size_t t, FinishedRun&& done) { deliver(todo[t], std::move(done), false); };
  const optim::JobsTiming timing = optim::run_jobs(ranks, threads, work);
  if (!ranks.is_root()) return CampaignReport{};
  if (ranks.size() > 1)
    log << "tmdopt suite: " << timing.describe(todo.size(), threads)
        << (work.rounds > 1 ? ", in " + std::to_string(work.rounds) + " parts" : std::string()) << "\n";
  if (!run_lines) progress.finish();

  // Listed problems: the per-cell statistics and the single-target ECDF of before.
  std::vector<optim::RunSummary> listed;
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (prepared[jobs[k].problem].meta.suite.empty()) listed.push_back(report.runs[k]);
  report.cells = optim::aggregate(listed);
  report.statistics = compute_statistics(
      report.histories,
      {.resamples = campaign.bootstrap_resamples, .seed = campaign.bootstrap_seed, .confidence = 0.95});

  report.summary_path = (out / "summary.json").string();
  report.comparison_path = (out / "comparison.md").string();
  report.ert_csv_path = (out / "ert.csv").string();
  report.statistics_path = (out / "statistics.json").string();
  nlohmann::json runs = nlohmann::json::array(), cells = nlohmann::json::array();
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    nlohmann::json rj = optim::to_json(report.runs[k]);
    const auto& p = prepared[jobs[k].problem].meta;
    rj["suite"] = p.suite;
    rj["function"] = p.function;
    rj["dimension"] = report.histories[k].dimension;
    rj["instance"] = p.instance_label;
    runs.push_back(std::move(rj));
  }
  for (const auto& c : report.cells) cells.push_back(optim::to_json(c));
  nlohmann::json summary = {{"campaign", campaign.to_json()},
                            {"threads", threads},
                            {"reference", report.statistics.references},
                            {"cells", cells},
                            {"runs", runs},
                            {"provenance", provenance::make(campaign.to_json(), threads, ranks.size())}};
  optim::write_json_atomic(report.summary_path, summary, 1);
  std::string md;
  if (!listed.empty())
    md = optim::comparison_markdown(campaign, report.cells);
  else
    md = "# Campaign `" + campaign.name + "`\n";
  md += suite_markdown(report.statistics);
  optim::write_text_atomic(report.comparison_path, md);
  optim::write_text_atomic(report.ert_csv_path, ert_csv(report.statistics.ert));
  nlohmann::json sj = to_json(report.statistics);
  sj["campaign"] = campaign.name;
  sj["optimizers"] = campaign.optimizers;
  sj["budget"] = campaign.max_evaluations > 0
                     ? nlohmann::json{{"max_evaluations", campaign.max_evaluations}}
                     : nlohmann::json{{"evaluations_per_dim", campaign.evaluations_per_dim}};
  optim::write_json_atomic(report.statistics_path, sj, 1);

  if (campaign.has_target && !listed.empty()) {
    std::uint64_t max_budget = 0;
    for (const auto& p : prepared)
      if (p.meta.suite.empty()) max_budget = std::max(max_budget, campaign.budget_for(p.dimension));
    report.ecdf = optim::compute_ecdf(listed, optim::log_grid(max_budget, campaign.ecdf_points_per_decade));
    report.ecdf_json_path = (out / "ecdf.json").string();
    report.ecdf_csv_path = (out / "ecdf.csv").string();
    nlohmann::json ecdf = optim::to_json(report.ecdf);
    ecdf["campaign"] = campaign.name;
    ecdf["target"] = campaign.target.describe();
    ecdf["problems"] = campaign.problems;
    ecdf["seeds"] = campaign.seeds;
    ecdf["max_evaluations"] = max_budget;
    optim::write_json_atomic(report.ecdf_json_path, ecdf);
    optim::write_text_atomic(report.ecdf_csv_path, optim::to_csv(report.ecdf));
  }

  std::vector<std::pair<std::string, std::string>> folders;
  for (const auto& o : campaign.optimizers) folders.emplace_back(o, optimizer_folder(o));
  for (const auto& e : campaign.exports) {
    const auto files = e == "coco" ? write_coco(report.histories, (out / "coco").string(), folders)
                                   : write_ioh(report.histories, (out / "ioh").string(), folders);
    report.exported.insert(report.exported.end(), files.begin(), files.end());
  }
  return report;
}

}  // namespace tmdopt::experiment
