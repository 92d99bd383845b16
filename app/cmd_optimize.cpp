// tmdopt optimize — one optimiser on one problem through the harness; prints a summary and writes the
// result record (optim/run_request.hpp) atomically as JSON.
//
// Values are taken as text and parsed strictly (optim/parse_values.hpp), so that a bad value is an
// InvalidOption: "tmdopt: error: --budget must be a non-negative integer, got 'ten'", exit code 2.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands.hpp"
#include "optim/json_io.hpp"
#include "optim/parse_values.hpp"
#include "optim/run_request.hpp"
#include "parallel/session.hpp"
#include "problems/builtin_problems.hpp"
#include "provenance/provenance.hpp"

namespace tmdopt::app {

namespace {
struct OptimizeArgs {
  std::string problem;
  std::string optimizer;
  std::string budget;
  std::string max_time;
  std::string target;
  std::string seed = "0";
  std::string threads;
  bool cache = false;
  bool no_trace = false;
  std::string start;
  bool start_given = false;
  std::string out;
};

unsigned default_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

optim::RunRequest make_request(const OptimizeArgs& a) {
  optim::RunRequest r;
  r.problem = a.problem;
  r.optimizer = a.optimizer;
  r.max_evaluations = optim::parse_count("--budget", a.budget);
  if (r.max_evaluations < 1) throw optim::InvalidOption("--budget must be >= 1, got 0");
  if (!a.max_time.empty()) {
    r.max_wall_time_s = optim::parse_real("--max-time", a.max_time);
    if (!(r.max_wall_time_s > 0))
      throw optim::InvalidOption("--max-time must be > 0 seconds, got '" + a.max_time + "'");
  }
  if (!a.target.empty()) r.target_f = optim::parse_real("--target", a.target);
  r.seed = optim::parse_count("--seed", a.seed);
  if (!a.threads.empty()) {
    const std::uint64_t t = optim::parse_count("--threads", a.threads);
    if (t < 1 || t > 1024)
      throw optim::InvalidOption("--threads must be in [1, 1024], got '" + a.threads + "'");
    r.threads = static_cast<unsigned>(t);
  } else {
    r.threads = default_threads();
  }
  r.cache = a.cache;
  r.record_trace = !a.no_trace;
  if (a.start_given) r.start = optim::parse_point("--start", a.start);  // --start "" is an error, not a no-op
  return r;
}

void run_optimize(const OptimizeArgs& args) {
  optim::RunRequest request = make_request(args);
  // Under mpirun every rank runs the same optimiser and the points of each batch are spread over the
  // ranks (optim/harness.hpp, HarnessOptions::ranks); rank 0 writes the result.
  const parallel::Communicator& ranks = parallel::world();
  request.ranks = &ranks;
  if (ranks.is_root()) optim::ensure_writable(args.out);  // fail before a long run, not after it
  // Progress to stderr, at most every 5 s.
  auto last = std::chrono::steady_clock::now();
  auto progress = [&last](const optim::Harness& h) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(5)) return;
    last = now;
    std::cerr << "tmdopt: " << h.evaluations() << " evaluations (" << h.failed_evaluations()
              << " failed), best f " << optim::format_number(h.best_f()) << ", "
              << optim::format_number(std::round(h.elapsed_s() * 10) / 10) << " s\n";
  };
  const optim::RunOutcome outcome =
      optim::execute(request, problems::problem_registry(), optim::optimizer_registry(), progress);
  nlohmann::json record = outcome.record;
  // The record already holds everything needed to repeat the run (specs, resolved options, budget, seed,
  // threads, cache, start); its configuration part is that, without the outcome.
  nlohmann::json config;
  for (const char* key :
       {"problem_spec", "optimizer_spec", "options_json", "budget", "seed", "threads", "cache", "start"})
    if (record.contains(key)) config[key] = record[key];
  config["record_trace"] = request.record_trace;
  record["provenance"] = provenance::make(config, request.threads, ranks.size());
  if (!ranks.is_root()) return;
  optim::write_json_atomic(args.out, record);
  std::cout << optim::format_summary(outcome) << "wrote         " << args.out << "\n";
}
}  // namespace

void add_optimize_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("optimize", "Run one optimiser on one problem and write the result as JSON");
  auto args = std::make_shared<OptimizeArgs>();
  cmd->add_option("--problem", args->problem, "problem spec, e.g. sdof_hinf:mu=0.03 (see tmdopt list)")
      ->required();
  cmd->add_option("--optimizer", args->optimizer,
                  "optimizer spec, e.g. random:batch_size=10 (see tmdopt list)")
      ->required();
  cmd->add_option("--budget", args->budget, "hard limit on evaluations requested (cache hits included), >= 1")
      ->required();
  cmd->add_option("--max-time", args->max_time, "hard wall-time limit in seconds (default: none)");
  cmd->add_option("--target", args->target, "stop once an evaluation reaches f <= TARGET");
  cmd->add_option("--seed", args->seed, "seed for every random choice of the optimizer (default 0)");
  cmd->add_option("--threads", args->threads,
                  "threads for batch evaluation of thread-safe problems (default: all cores; under mpirun, "
                  "per process)");
  cmd->add_flag("--cache", args->cache,
                "serve exactly repeated points from a cache (counted, not recomputed)");
  cmd->add_flag("--no-trace", args->no_trace, "do not record the per-evaluation trace");
  auto* start = cmd->add_option("--start", args->start, "start point x0,x1,... (default: the problem's own)");
  cmd->add_option("--out", args->out, "result JSON file (written atomically)")->required();
  cmd->callback([args, start] {
    args->start_given = start->count() > 0;
    run_optimize(*args);
  });
}

}  // namespace tmdopt::app
