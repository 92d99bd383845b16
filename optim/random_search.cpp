#include "optim/random_search.hpp"

#include <algorithm>

namespace tmdopt::optim {

namespace {
constexpr const char* kName = "random";

/// Public names of the options (spec strings, JSON, `tmdopt list`).
const OptionTable<RandomSearchOptions>& option_table() {
  static const OptionTable<RandomSearchOptions> table(
      kName, {{"batch_size", &RandomSearchOptions::batch_size,
               "points drawn per batch (evaluated together, in parallel when threads > 1); >= 1"},
              {"max_evaluations", &RandomSearchOptions::max_evaluations,
               "own limit on points sampled (then 'completed'); 0 = until the harness budget stops the run",
               kUnlimitedCount}});
  return table;
}
}  // namespace

void RandomSearchOptions::validate() const {
  if (batch_size < 1)
    throw InvalidOption(std::string(kName) + ": option 'batch_size' must be >= 1, got " +
                        std::to_string(batch_size));
}

RandomSearch::RandomSearch(RandomSearchOptions options) : options_(std::move(options)) {
  options_.validate();
}

std::string RandomSearch::spec() const {
  return Spec{kName, options_json()}.to_string();
}

nlohmann::json RandomSearch::options_json() const {
  return option_table().to_json(options_);
}

void RandomSearch::initialize(const ProblemInfo& info) {
  bounds_ = info.bounds;
  rng_.seed(info.seed);
  sampled_ = 0;
  batches_ = 0;
  best_f_ = std::numeric_limits<double>::infinity();
}

std::vector<Point> RandomSearch::ask() {
  std::size_t n = options_.batch_size;
  if (options_.max_evaluations > 0) n = std::min<std::uint64_t>(n, options_.max_evaluations - sampled_);
  std::vector<Point> batch(n, Point(bounds_.dimension()));
  for (Point& x : batch)
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = std::uniform_real_distribution<double>(bounds_.lower[i], bounds_.upper[i])(rng_);
  return batch;
}

void RandomSearch::tell(const std::vector<Point>& xs, const std::vector<double>& fs) {
  sampled_ += xs.size();
  ++batches_;
  for (double f : fs) best_f_ = std::min(best_f_, f);
}

bool RandomSearch::done() const {
  return options_.max_evaluations > 0 && sampled_ >= options_.max_evaluations;
}

StopInfo RandomSearch::stop_info() const {
  return {Termination::kCompleted, "sampled all " + std::to_string(sampled_) + " points in " +
                                       std::to_string(batches_) + " batches, best f " +
                                       format_number(best_f_)};
}

RegistryEntry<Optimizer> random_search_entry() {
  return {kName, "uniform random search in the box, the baseline (Brooks 1958)", option_table().describe(),
          [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
            RandomSearchOptions options;
            option_table().apply(params, options);
            return std::make_unique<RandomSearch>(options);
          }};
}

}  // namespace tmdopt::optim
