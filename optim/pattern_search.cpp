#include "optim/pattern_search.hpp"

#include <algorithm>
#include <cmath>

#include "optim/box_geometry.hpp"

namespace tmdopt::optim {

namespace {
constexpr const char* kName = "ps";

[[noreturn]] void bad_option(const std::string& key, const std::string& value, const std::string& bound) {
  throw_bad_option(kName, key, value, bound);
}
}  // namespace

void PatternSearchOptions::validate() const {
  if (step.empty()) bad_option("step", "[]", "one value or one per variable");
  for (double s : step)
    if (!(s > 0.0 && s <= 1.0)) bad_option("step", format_vector(step), "in (0, 1] (fraction of box width)");
  if (!(shrink > 0.0 && shrink < 1.0)) bad_option("shrink", format_number(shrink), "in (0, 1)");
  if (!(eps > 0.0) || !std::isfinite(eps)) bad_option("eps", format_number(eps), "finite and > 0");
}

const OptionTable<PatternSearchOptions>& pattern_search_option_table() {
  static const OptionTable<PatternSearchOptions> table(
      kName, {{"step", &PatternSearchOptions::step,
               "initial step per variable as a fraction of its box width (one value or one per variable), in "
               "(0, 1]"},
              {"shrink", &PatternSearchOptions::shrink,
               "factor applied to every step when an exploration around the base fails, in (0, 1)"},
              {"eps", &PatternSearchOptions::eps,
               "stop when every step < eps (absolute, variables' units) after a failed exploration, > 0"},
              {"max_iterations", &PatternSearchOptions::max_iterations,
               "limit on exploratory moves (sweeps over all coordinates); 0 = no limit", kUnlimitedCount}});
  return table;
}

PatternSearch::PatternSearch(PatternSearchOptions options)
    : PatternSearchCore(kName, pattern_search_option_table(), std::move(options)) {}

void PatternSearch::initialize(const ProblemInfo& info) {
  set_start(info);
  const std::vector<double> fraction = per_variable(options_.step, info.dimension, kName, "step");
  steps_.resize(info.dimension);
  for (std::size_t i = 0; i < steps_.size(); ++i) steps_[i] = fraction[i] * (box_.upper[i] - box_.lower[i]);
  pattern_.clear();
  reset_progress();
  phase_ = Phase::kStart;
}

std::vector<Point> PatternSearch::ask() {
  switch (phase_) {
    case Phase::kStart:
      return {base_};
    case Phase::kPatternPoint:
      return {pattern_};
    case Phase::kExploreBase:
    case Phase::kExplorePattern:
      return move_.ask();
    case Phase::kDone:
      return {};
  }
  return {};
}

void PatternSearch::tell(const std::vector<Point>& xs, const std::vector<double>& fs) {
  const std::vector<double> values = accept_values(xs, fs);
  switch (phase_) {
    case Phase::kStart:
      base_f_ = values[0];
      explore(base_, base_f_, Phase::kExploreBase);
      break;
    case Phase::kPatternPoint:
      explore(pattern_, values[0], Phase::kExplorePattern);
      break;
    case Phase::kExploreBase:
    case Phase::kExplorePattern:
      move_.tell(values);
      break;
    case Phase::kDone:
      break;
  }
  // Settle every sweep that has finished (including sweeps that needed no evaluation at all).
  while ((phase_ == Phase::kExploreBase || phase_ == Phase::kExplorePattern) && move_.done()) finish_sweep();
}

void PatternSearch::explore(const Point& around, double value, Phase phase) {
  move_.start(around, value, steps_, ProbeOrder::kPlusThenMinus, box_);
  phase_ = phase;
}

void PatternSearch::finish_sweep() {
  ++iterations_;
  const bool limit = options_.max_iterations > 0 && iterations_ >= options_.max_iterations;
  if (move_.value() < base_f_) {
    // Step 2: a new base point, then the pattern move from it.
    const Point old_base = base_;
    base_ = move_.point();
    base_f_ = move_.value();
    if (phase_ == Phase::kExplorePattern && !moved_half_a_step(old_base, base_)) {
      // The accepted pattern moved less than half a step in every coordinate: a displacement made of
      // projection or rounding residue. Keep the better point but do not extend the pattern (see header).
      if (limit) return stop(Termination::kMaxIterations, "");
      return explore(base_, base_f_, Phase::kExploreBase);
    }
    Point p(base_.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = base_[i] + (base_[i] - old_base[i]);
    pattern_ = project_to_box(std::move(p), box_);
    if (limit) return stop(Termination::kMaxIterations, "");
    if (pattern_ == base_)
      explore(base_, base_f_, Phase::kExploreBase);  // the pattern point is the base: nothing to evaluate
    else
      phase_ = Phase::kPatternPoint;
    return;
  }
  if (phase_ == Phase::kExplorePattern) {
    // The pattern failed: back to the base with the same steps.
    if (limit) return stop(Termination::kMaxIterations, "");
    return explore(base_, base_f_, Phase::kExploreBase);
  }
  // Step 3: the exploration around the base failed.
  if (max_step() < options_.eps)
    return stop(Termination::kConverged, "max step " + format_number(max_step()) + " < eps " +
                                             format_number(options_.eps) + " after " +
                                             std::to_string(evaluations_) + " evaluations");
  for (double& s : steps_) s *= options_.shrink;
  if (limit) return stop(Termination::kMaxIterations, "");
  explore(base_, base_f_, Phase::kExploreBase);
}

void PatternSearch::stop(Termination reason, std::string message) {
  if (reason == Termination::kMaxIterations)
    message = "reached max_iterations " + std::to_string(options_.max_iterations) + " with max step " +
              format_number(max_step()) + " (eps " + format_number(options_.eps) + ") after " +
              std::to_string(evaluations_) + " evaluations";
  stop_ = {reason, std::move(message)};
  phase_ = Phase::kDone;
}

bool PatternSearch::moved_half_a_step(const Point& from, const Point& to) const {
  for (std::size_t i = 0; i < from.size(); ++i)
    if (std::abs(to[i] - from[i]) > 0.5 * steps_[i]) return true;
  return false;
}

RegistryEntry<Optimizer> ps_entry() {
  return {kName,
          "traditional pattern search: Hooke-Jeeves exploratory and pattern moves, step shrink on failure "
          "(Hooke & Jeeves 1961, J. ACM 8(2):212-229)",
          pattern_search_option_table().describe(),
          [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
            PatternSearchOptions o;
            pattern_search_option_table().apply(params, o);
            return std::make_unique<PatternSearch>(o);
          }};
}

}  // namespace tmdopt::optim
