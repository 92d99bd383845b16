// tmdopt evaluate — the problem's value at given points, no optimiser: --x v1,v2,... (one point) or
// --points FILE.csv (optim/point_csv.hpp: one point per line, '#' lines skipped). The points go through
// the harness (one thread, no budget), so failures are recorded with the same statuses as in a run.
// Writes JSON (atomically to --out, else to stdout): problem, dimension, f and status (input order; f is
// null where the evaluation failed), x_description when the problem says what its points mean (a TMD
// design's devices, total and per-device mass ratios, masses in kg), and known_best_f, known_best_x when
// the problem knows its optimum.
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "optim/harness.hpp"
#include "optim/json_io.hpp"
#include "optim/parse_values.hpp"
#include "optim/point_csv.hpp"
#include "problems/builtin_problems.hpp"

namespace tmdopt::app {

namespace {

struct EvaluateArgs {
  std::string problem;
  std::string x;
  std::string points;
  std::string out;
};

std::vector<optim::Point> points_of(const EvaluateArgs& args, const optim::Problem& problem) {
  if (args.x.empty() == args.points.empty())
    throw optim::InvalidOption("evaluate: give exactly one of --x and --points");
  if (!args.points.empty()) return optim::read_points_csv(args.points, problem.dimension());
  optim::Point x = optim::parse_point("--x", args.x);
  if (x.size() != problem.dimension())
    throw optim::InvalidInput("--x has " + std::to_string(x.size()) + " values, problem '" + problem.name() +
                              "' has dimension " + std::to_string(problem.dimension()));
  return {std::move(x)};
}

nlohmann::json evaluate_points(const optim::Problem& problem, const std::vector<optim::Point>& xs) {
  optim::HarnessOptions options;
  options.record_trace = true;
  optim::Harness harness(problem, options);
  harness.evaluate(xs);
  nlohmann::json f = nlohmann::json::array(), status = nlohmann::json::array();
  for (const auto& e : harness.trace()) {
    f.push_back(e.status == optim::EvalStatus::kOk ? nlohmann::json(e.f) : nlohmann::json(nullptr));
    status.push_back(optim::to_string(e.status));
  }
  nlohmann::json out = {{"problem", problem.name()},
                        {"dimension", problem.dimension()},
                        {"points", xs.size()},
                        {"f", f},
                        {"status", status}};
  // What each point means, when the problem says (a TMD problem: the devices, mu_total and mu_each, kg).
  nlohmann::json described = nlohmann::json::array();
  bool any = false;
  for (const auto& x : xs) {
    const auto d = problem.describe(x);
    described.push_back(d ? d->json : nlohmann::json(nullptr));
    any = any || d.has_value();
  }
  if (any) out["x_description"] = std::move(described);
  if (const auto opt = problem.known_optimum()) {
    out["known_best_f"] = opt->f;
    out["known_best_x"] = opt->x;
  }
  return out;
}

void run_evaluate(const EvaluateArgs& args) {
  const auto problem = problems::problem_registry().create(args.problem);
  const std::vector<optim::Point> xs = points_of(args, *problem);
  if (!args.out.empty()) optim::ensure_writable(args.out);
  const nlohmann::json out = evaluate_points(*problem, xs);
  if (args.out.empty()) {
    std::cout << out.dump(2) << "\n";
  } else {
    optim::write_json_atomic(args.out, out);
    std::cout << "evaluated " << xs.size() << " point" << (xs.size() == 1 ? "" : "s") << " of "
              << problem->name() << "\nwrote     " << args.out << "\n";
  }
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("evaluate", "Evaluate a problem at given points (no optimiser) and write JSON");
  auto args = std::make_shared<EvaluateArgs>();
  cmd->add_option("--problem", args->problem,
                  "problem spec, e.g. bbob:function=3,dim=5,instance=1 (see tmdopt list)")
      ->required();
  cmd->add_option("--x", args->x, "one point, comma-separated: v1,v2,...");
  cmd->add_option(
      "--points", args->points,
      "CSV file: one point per line, comma-separated; blank lines and lines starting with # skipped");
  cmd->add_option("--out", args->out, "result JSON file (written atomically; default: print to stdout)");
  cmd->callback([args] { run_evaluate(*args); });
}

}  // namespace tmdopt::app
