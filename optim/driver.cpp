// minimize(): checks the problem's shape and the start point, runs the optimiser through a Harness, and
// fills the Result from the harness (counts, best point, trace, time, budget stops) and from the
// optimiser (spec, iterations, its own stop reason when no budget limit ended the run).
#include "optim/driver.hpp"

#include <cmath>

namespace tmdopt::optim {

namespace {
ProblemInfo make_problem_info(const Problem& problem, const RunOptions& options) {
  const std::string what = "problem '" + problem.name() + "'";
  ProblemInfo info;
  info.dimension = problem.dimension();
  info.bounds = problem.bounds();
  info.bounds.validate(what);
  if (info.bounds.dimension() != info.dimension)
    throw InvalidInput(what + ": bounds have dimension " + std::to_string(info.bounds.dimension()) +
                       " but the problem has " + std::to_string(info.dimension));
  info.variable_names = problem.variable_names();
  if (info.variable_names.size() != info.dimension)
    throw InvalidInput(what + ": " + std::to_string(info.variable_names.size()) + " variable names for " +
                       std::to_string(info.dimension) + " variables");
  info.start = options.start ? options.start : problem.start_point();
  if (info.start) {
    const Point& s = *info.start;
    const std::string src = options.start ? "start point" : what + ": recommended start point";
    if (s.size() != info.dimension)
      throw InvalidInput(src + " has " + std::to_string(s.size()) + " coordinates, expected " +
                         std::to_string(info.dimension));
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!std::isfinite(s[i]) || s[i] < info.bounds.lower[i] || s[i] > info.bounds.upper[i])
        throw InvalidInput(src + ": " + info.variable_names[i] + " = " + format_number(s[i]) +
                           " is outside the bounds [" + format_number(info.bounds.lower[i]) + ", " +
                           format_number(info.bounds.upper[i]) + "]");
  }
  info.seed = options.seed;
  info.max_evaluations = options.harness.budget.max_evaluations;
  return info;
}
}  // namespace

Result minimize(const Problem& problem, Optimizer& optimizer, const RunOptions& options) {
  const ProblemInfo info = make_problem_info(problem, options);
  Harness harness(problem, options.harness);
  Result result;
  result.optimizer = optimizer.spec();
  result.problem = problem.name();
  result.seed = options.seed;

  StopInfo stop;
  try {
    stop = optimizer.run(harness, info);
  } catch (const StopRequested&) {
    throw;  // a graceful stop abandons the run: it has no result
  } catch (const BudgetExhausted&) {
    // The harness has recorded the reason; an optimiser that swallowed the exception is caught below.
  }
  // An optimiser that swallowed the stop (it catches what its library threw) still has no result.
  if (harness.stopped_by_signal() != 0) throw StopRequested(harness.stopped_by_signal());
  result.wall_time_s = harness.elapsed_s();

  if (const auto budget = harness.budget_stop()) {
    result.termination = *budget;
    result.message = harness.budget_message();
  } else {
    result.termination = stop.reason;
    result.message = stop.message;
  }
  result.iterations = optimizer.iterations();
  result.details = optimizer.run_details();
  result.best_x = harness.best_x();
  result.best_f = harness.best_f();
  result.evaluations = harness.evaluations();
  result.unique_evaluations = harness.unique_evaluations();
  result.failed_evaluations = harness.failed_evaluations();
  result.trace = harness.trace();
  return result;
}

}  // namespace tmdopt::optim
