#include "optim/run_request.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tmdopt::optim {

void RunRequest::validate() const {
  if (problem.empty()) throw InvalidOption("run: 'problem' spec is empty");
  if (optimizer.empty()) throw InvalidOption("run: 'optimizer' spec is empty");
  if (max_evaluations < 1) throw InvalidOption("run: budget 'max_evaluations' must be >= 1, got 0");
  if (!(max_wall_time_s > 0.0))
    throw InvalidOption("run: budget 'max_wall_time_s' must be > 0, got " + format_number(max_wall_time_s));
  if (target_f && !std::isfinite(*target_f))
    throw InvalidOption("run: 'target_f' must be finite, got " + format_number(*target_f));
  if (threads < 1) throw InvalidOption("run: 'threads' must be >= 1, got 0");
}

RunOutcome execute(const RunRequest& request, const Registry<Problem>& problems,
                   const Registry<Optimizer>& optimizers, std::function<void(const Harness&)> on_progress) {
  request.validate();
  const auto problem = problems.create(request.problem);
  const auto optimizer = optimizers.create(request.optimizer);
  return execute(request, *problem, *optimizer, std::move(on_progress));
}

void check_trace_memory(std::uint64_t max_evaluations, std::size_t dimension) {
  const double bytes = static_cast<double>(max_evaluations) * trace_bytes_per_evaluation(dimension);
  if (bytes <= kMaxTraceBytes) return;
  std::ostringstream os;
  os << "budget " << max_evaluations << " evaluations with the trace on would need about "
     << std::setprecision(3) << bytes / 1e9 << " GB to record and write (" << dimension
     << " variables; limit " << kMaxTraceBytes / 1e9
     << " GB): lower the budget (--budget, budget.max_evaluations) to at most "
     << static_cast<std::uint64_t>(kMaxTraceBytes / trace_bytes_per_evaluation(dimension))
     << ", or switch the trace off (--no-trace)";
  throw InvalidOption(os.str());
}

RunOutcome execute(const RunRequest& request, const Problem& problem, Optimizer& optimizer,
                   std::function<void(const Harness&)> on_progress) {
  request.validate();
  // Before the run, not after it: a trace that cannot be written would lose the finished run.
  if (request.record_trace) check_trace_memory(request.max_evaluations, problem.dimension());
  RunOptions options;
  options.harness.budget.max_evaluations = request.max_evaluations;
  options.harness.budget.max_wall_time_s = request.max_wall_time_s;
  options.harness.budget.target_f = request.target_f;
  options.harness.record_trace = request.record_trace;
  options.harness.cache = request.cache;
  options.harness.threads = request.threads;
  options.harness.log = request.log;
  options.harness.ranks = request.ranks;
  options.harness.on_progress = std::move(on_progress);
  options.seed = request.seed;
  options.start = request.start;

  RunOutcome out;
  out.result = minimize(problem, optimizer, options);
  out.variable_names = problem.variable_names();
  out.known_optimum = problem.known_optimum();
  if (!out.result.best_x.empty()) out.best_x_description = problem.describe(out.result.best_x);

  if (!request.build_record) return out;
  nlohmann::json& j = out.record;
  j = to_json(out.result, request.record_trace && request.trace_in_record);
  j["problem_spec"] = request.problem;
  j["optimizer_spec"] = request.optimizer;
  j["options_json"] = optimizer.options_json();
  j["dimension"] = problem.dimension();
  j["variable_names"] = out.variable_names;
  j["best_x_description"] = out.best_x_description ? out.best_x_description->json : nlohmann::json(nullptr);
  const Bounds bounds = problem.bounds();
  j["bounds"] = {{"lower", bounds.lower}, {"upper", bounds.upper}};
  j["known_optimum"] = out.known_optimum ? nlohmann::json{{"x", out.known_optimum->x},
                                                          {"f", json_number(out.known_optimum->f)}}
                                         : nlohmann::json(nullptr);
  j["budget"] = {
      {"max_evaluations", request.max_evaluations},
      {"max_wall_time_s", json_number(request.max_wall_time_s)},
      {"target_f", request.target_f ? nlohmann::json(*request.target_f) : nlohmann::json(nullptr)}};
  j["threads"] = request.threads;
  j["cache"] = request.cache;
  j["start"] = request.start ? nlohmann::json(*request.start) : nlohmann::json(nullptr);
  return out;
}

std::string format_summary(const RunOutcome& outcome) {
  const Result& r = outcome.result;
  std::ostringstream s;
  s << "problem       " << r.problem << "\n";
  s << "optimizer     " << r.optimizer << "\n";
  s << "seed          " << r.seed << "\n";
  s << "best f        " << format_number(r.best_f);
  if (outcome.known_optimum) s << "   (known f* " << format_number(outcome.known_optimum->f) << ")";
  s << "\n";
  s << "best x        ";
  if (r.best_x.empty()) s << "(no finite evaluation)";
  for (std::size_t i = 0; i < r.best_x.size(); ++i) {
    const std::string name =
        i < outcome.variable_names.size() ? outcome.variable_names[i] : "x" + std::to_string(i);
    s << (i > 0 ? ", " : "") << name << " = " << format_number(r.best_x[i]);
  }
  s << "\n";
  if (outcome.best_x_description) s << "  that is     " << outcome.best_x_description->text << "\n";
  s << "evaluations   " << r.evaluations << " requested, " << r.unique_evaluations << " unique, "
    << r.failed_evaluations << " failed; " << r.iterations << " iterations\n";
  s << "termination   " << to_string(r.termination) << (r.message.empty() ? "" : ": " + r.message) << "\n";
  s << "wall time     " << format_number(std::round(r.wall_time_s * 1e4) / 1e4) << " s\n";
  return s.str();
}

}  // namespace tmdopt::optim
