#include "optim/sweep_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optim/grid_lattice.hpp"
#include "optim/point_text.hpp"

namespace tmdopt::optim {

namespace {
constexpr const char* kName = "sweep";

std::vector<std::string> split_list(const std::string& text) {
  std::string body = text;
  if (body.size() >= 2 && body.front() == '[' && body.back() == ']') body = body.substr(1, body.size() - 2);
  std::vector<std::string> items;
  std::string cur;
  for (char c : body) {
    if (c == ';' || c == ',') {
      items.push_back(cur);
      cur.clear();
    } else if (c != ' ' && c != '\t') {
      cur += c;
    }
  }
  items.push_back(cur);
  return items;
}

std::string number_to_index_text(const nlohmann::json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  return v.dump();  // a non-integer number stays recognisably wrong ("1.5") and is rejected by initialize()
}

// Resolves one `order` entry: a variable name first, else a decimal index.
std::size_t resolve_variable(const std::string& entry, const std::vector<std::string>& names) {
  const auto it = std::find(names.begin(), names.end(), entry);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  const bool digits =
      !entry.empty() && std::all_of(entry.begin(), entry.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits && entry.size() < 10) {
    const std::size_t index = std::stoul(entry);
    if (index < names.size()) return index;
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InvalidOption(std::string(kName) + ": option 'order' entry '" + entry +
                      "' is neither a variable name (" + known + ") nor an index in [0, " +
                      std::to_string(names.size() - 1) + "]");
}
}  // namespace

void SweepOptions::validate() const {
  validate_points_option(kName, "points", points);
  if (passes < 1)
    throw InvalidOption(std::string(kName) + ": option 'passes' must be >= 1, got " + std::to_string(passes));
  if (ranges.size() % 2 != 0)
    throw InvalidOption(std::string(kName) + ": option 'ranges' must hold lower/upper pairs, got " +
                        std::to_string(ranges.size()) + " numbers");
  for (std::size_t i = 0; i + 1 < ranges.size(); i += 2) {
    const double lo = ranges[i], hi = ranges[i + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
      throw InvalidOption(std::string(kName) + ": option 'ranges' pair " + std::to_string(i / 2) +
                          " must be finite with lower < upper, got [" + format_number(lo) + ", " +
                          format_number(hi) + "]");
  }
  for (const auto& e : order)
    if (e.empty()) throw InvalidOption(std::string(kName) + ": option 'order' has an empty entry");
}

const OptionTable<SweepOptions>& sweep_option_table() {
  static const OptionTable<SweepOptions> table(
      kName,
      {{"order", &SweepOptions::order,
        "variables to sweep in order, by name or index, each at most once; empty = all in index order"},
       {"points", &SweepOptions::points,
        "grid points per sweep, endpoints included: one integer >= 2 for all variables or one per variable",
        kMaxCountOption},
       {"ranges", &SweepOptions::ranges,
        "sweep ranges replacing the box: [lower_0;upper_0;lower_1;upper_1;...], inside the box; empty = box"},
       {"passes", &SweepOptions::passes, "passes through the order, >= 1"}});
  return table;
}

nlohmann::json normalize_order_option(const nlohmann::json& value) {
  if (value.is_number()) return nlohmann::json::array({number_to_index_text(value)});
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    if (text.empty()) return nlohmann::json::array();
    return split_list(text);
  }
  if (value.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : value) out.push_back(e.is_number() ? nlohmann::json(number_to_index_text(e)) : e);
    return out;
  }
  return value;  // anything else is left for the table to reject with its own message
}

SweepSearch::SweepSearch(SweepOptions options) : options_(std::move(options)) {
  options_.validate();
}

std::string SweepSearch::spec() const {
  return Spec{kName, options_json()}.to_string();
}

nlohmann::json SweepSearch::options_json() const {
  return sweep_option_table().to_json(options_);
}

void SweepSearch::initialize(const ProblemInfo& info) {
  const Bounds& box = info.bounds;
  box.validate(kName);
  const std::size_t d = info.dimension;
  if (box.dimension() != d)
    throw InvalidInput(std::string(kName) + ": bounds have dimension " + std::to_string(box.dimension()) +
                       " but the problem has " + std::to_string(d));
  names_ = info.variable_names;
  if (names_.size() != d) {
    names_.resize(d);
    for (std::size_t i = 0; i < d; ++i) names_[i] = "x" + std::to_string(i);
  }

  // Order: resolved to indices, each at most once.
  sweep_order_.clear();
  if (options_.order.empty()) {
    for (std::size_t i = 0; i < d; ++i) sweep_order_.push_back(i);
  } else {
    for (const auto& entry : options_.order) {
      const std::size_t v = resolve_variable(entry, names_);
      if (std::find(sweep_order_.begin(), sweep_order_.end(), v) != sweep_order_.end())
        throw InvalidOption(std::string(kName) + ": option 'order' names variable '" + names_[v] +
                            "' (index " + std::to_string(v) + ") twice");
      sweep_order_.push_back(v);
    }
  }

  // One grid per variable, over the box or over the given range.
  const std::vector<std::size_t> counts = expand_points_option(kName, "points", options_.points, d);
  if (!options_.ranges.empty() && options_.ranges.size() != 2 * d)
    throw InvalidOption(std::string(kName) + ": option 'ranges' must have " + std::to_string(2 * d) +
                        " numbers (a lower/upper pair per variable), got " +
                        std::to_string(options_.ranges.size()));
  axes_.assign(d, {});
  for (std::size_t i = 0; i < d; ++i) {
    double lo = box.lower[i], hi = box.upper[i];
    if (!options_.ranges.empty()) {
      lo = options_.ranges[2 * i];
      hi = options_.ranges[2 * i + 1];
      if (lo < box.lower[i] || hi > box.upper[i])
        throw InvalidOption(std::string(kName) + ": option 'ranges' gives variable '" + names_[i] + "' [" +
                            format_number(lo) + ", " + format_number(hi) + "], outside the box [" +
                            format_number(box.lower[i]) + ", " + format_number(box.upper[i]) + "]");
    }
    axes_[i] = grid_axis(lo, hi, counts[i]);
  }

  // Start: the problem's recommended point, else the box centre.
  if (info.start) {
    if (info.start->size() != d || !box.contains(*info.start))
      throw InvalidInput(std::string(kName) + ": start point " + format_point(*info.start) +
                         " is not a point of the box");
    x_ = *info.start;
  } else {
    x_.resize(d);
    for (std::size_t i = 0; i < d; ++i) x_[i] = 0.5 * (box.lower[i] + box.upper[i]);
  }
  sweeps_done_ = 0;
  pending_ = false;
  best_f_ = std::numeric_limits<double>::infinity();
  initialized_ = true;
}

std::vector<Point> SweepSearch::ask() {
  if (!initialized_) throw std::logic_error(std::string(kName) + ": ask() before initialize()");
  if (pending_) throw std::logic_error(std::string(kName) + ": ask() twice without tell()");
  if (done()) return {};
  const std::size_t v = sweep_order_[sweeps_done_ % sweep_order_.size()];
  std::vector<Point> batch;
  batch.reserve(axes_[v].size());
  for (double value : axes_[v]) {
    Point x = x_;
    x[v] = value;
    batch.push_back(std::move(x));
  }
  pending_ = true;
  return batch;
}

void SweepSearch::tell(const std::vector<Point>& xs, const std::vector<double>& fs) {
  if (!pending_) throw std::logic_error(std::string(kName) + ": tell() without ask()");
  if (xs.size() != fs.size())
    throw InvalidInput(std::string(kName) + ": tell() got " + std::to_string(xs.size()) + " points but " +
                       std::to_string(fs.size()) + " values");
  const std::size_t v = sweep_order_[sweeps_done_ % sweep_order_.size()];
  double sweep_best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < fs.size(); ++k) {
    if (std::isfinite(fs[k]) && fs[k] < sweep_best) {  // strict: the first of equal values is kept
      sweep_best = fs[k];
      x_[v] = xs[k][v];
    }
  }
  best_f_ = std::min(best_f_, sweep_best);
  pending_ = false;
  ++sweeps_done_;
}

StopInfo SweepSearch::stop_info() const {
  if (!done())
    return {Termination::kFailed,
            std::string(kName) + ": not finished (" + std::to_string(sweeps_done_) + " sweeps done)"};
  return {Termination::kCompleted, std::to_string(options_.passes) + " pass(es) of " +
                                       std::to_string(sweep_order_.size()) + " sweep(s) done; final point " +
                                       format_point(x_) + ", best f seen = " + format_number(best_f_)};
}

RegistryEntry<Optimizer> sweep_entry() {
  return {kName,
          "single-variable method: 1-D grid sweeps, one variable at a time from the start point "
          "(Liu, Li & Yu 2019, sec. 6.1)",
          sweep_option_table().describe(), [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
            nlohmann::json normalized = params;
            if (normalized.is_object() && normalized.contains("order"))
              normalized["order"] = normalize_order_option(normalized["order"]);
            SweepOptions options;
            sweep_option_table().apply(normalized, options);
            return std::make_unique<SweepSearch>(std::move(options));
          }};
}

}  // namespace tmdopt::optim
