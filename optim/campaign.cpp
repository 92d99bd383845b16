#include "optim/campaign.hpp"

#include "base/json_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <random>
#include <set>
#include <sstream>

#include "optim/json_io.hpp"

namespace tmdopt::optim {

namespace {
namespace fs = std::filesystem;

/// Strict reading of one JSON object: every key is read or rejected, errors name the key's path.
class StrictObject {
 public:
  StrictObject(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw InvalidOption(path_ + " must be a JSON object, got " + base::echo(j_));
  }
  std::string field(const std::string& key) const { return path_ + "." + key; }
  const nlohmann::json* optional(const std::string& key) {
    read_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const nlohmann::json& required(const std::string& key) {
    const nlohmann::json* v = optional(key);
    if (v == nullptr) throw InvalidOption(field(key) + " is required");
    return *v;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what, const nlohmann::json& v) const {
    throw InvalidOption(field(key) + " must be " + what + ", got " + base::echo(v));
  }
  std::string string(const std::string& key) {
    const auto& v = required(key);
    if (!v.is_string() || v.get<std::string>().empty()) fail(key, "a non-empty string", v);
    return v.get<std::string>();
  }
  std::uint64_t count(const std::string& key, std::uint64_t min) {
    const auto& v = required(key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < static_cast<std::int64_t>(min))
      fail(key, "an integer >= " + std::to_string(min), v);
    return v.get<std::uint64_t>();
  }
  bool boolean_or(const std::string& key, bool fallback) {
    const auto* v = optional(key);
    if (v == nullptr) return fallback;
    if (!v->is_boolean()) fail(key, "true or false", *v);
    return v->get<bool>();
  }
  double number(const std::string& key) {
    const auto& v = required(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "a finite number", v);
    return v.get<double>();
  }
  void finish() const {
    for (const auto& [key, value] : j_.items())
      if (read_.count(key) == 0) {
        std::string known;
        for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
        throw InvalidOption(field(key) + " is not a known key (known: " + known + ")");
      }
  }

 private:
  const nlohmann::json& j_;
  std::string path_;
  std::set<std::string> read_;
};

/// A list of specs: strings, or {"name": ..., options} objects turned into spec strings. No duplicates.
std::vector<std::string> read_specs(StrictObject& o, const std::string& key) {
  const auto& v = o.required(key);
  if (!v.is_array() || v.empty()) o.fail(key, "a non-empty array of specs", v);
  std::vector<std::string> specs;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string where = o.field(key) + "[" + std::to_string(i) + "]";
    std::string spec;
    try {
      spec = v[i].is_string() ? Spec::parse(v[i].get<std::string>()).to_string()
                              : Spec::from_json(v[i]).to_string();
    } catch (const InvalidOption& e) {
      throw InvalidOption(where + ": " + e.what());
    }
    if (std::find(specs.begin(), specs.end(), spec) != specs.end())
      throw InvalidOption(where + ": '" + spec + "' is listed twice");
    specs.push_back(spec);
  }
  return specs;
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? json_number(*v) : nlohmann::json(nullptr);
}

std::string plain_number(double v) {
  std::ostringstream s;
  s << v;  // 60 -> "60", 42.5 -> "42.5"
  return s.str();
}

std::string fmt(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}
}  // namespace

double CampaignTarget::for_problem(const std::string& problem,
                                   const std::optional<KnownOptimum>& known) const {
  if (!relative_to_known) return value;
  if (!known)
    throw InvalidOption("campaign.target.relative_to_known: problem '" + problem + "' has no known optimum");
  return known->f + value;
}

std::string CampaignTarget::describe() const {
  return relative_to_known ? "f <= f* + " + format_number(value) : "f <= " + format_number(value);
}

std::vector<std::uint64_t> parse_index_list(const nlohmann::json& v, const std::string& field,
                                            std::uint64_t min, std::uint64_t max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  auto bad = [&](const std::string& why) {
    throw InvalidOption(field + " must be a list like \"1-24\", \"1,3,5-7\" or [1, 2] of integers in " +
                        range + ", got " + v.dump() + " (" + why + ")");
  };
  std::vector<std::uint64_t> out;
  auto push = [&](std::uint64_t x) {
    if (x < min || x > max) bad(std::to_string(x) + " is out of range");
    if (std::find(out.begin(), out.end(), x) != out.end()) bad(std::to_string(x) + " is listed twice");
    out.push_back(x);
  };
  if (v.is_array()) {
    for (const auto& e : v) {
      if (!e.is_number_integer() || e.get<std::int64_t>() < 0) bad("not a non-negative integer");
      push(e.get<std::uint64_t>());
    }
  } else if (v.is_string()) {
    std::stringstream items(v.get<std::string>());
    std::string item;
    while (std::getline(items, item, ',')) {
      const auto dash = item.find('-');
      auto number = [&](const std::string& t) {
        if (t.empty() || t.find_first_not_of("0123456789 ") != std::string::npos)
          bad("'" + t + "' is no integer");
        return std::stoull(t);
      };
      if (dash == std::string::npos) {
        push(number(item));
      } else {
        const std::uint64_t a = number(item.substr(0, dash)), b = number(item.substr(dash + 1));
        if (b < a) bad("range " + item + " is empty");
        if (b - a > 100000) bad("range " + item + " is too long");
        for (std::uint64_t x = a; x <= b; ++x) push(x);
      }
    }
  } else {
    bad("neither a string nor an array");
  }
  if (out.empty()) bad("empty");
  return out;
}

namespace {
CampaignSuite read_suite(const nlohmann::json& j) {
  StrictObject o(j, "campaign.suite");
  CampaignSuite s;
  s.name = o.string("name");
  if (s.name == "bbob") {
    for (auto f : parse_index_list(o.required("functions"), o.field("functions"), 1, 24))
      s.functions.push_back(static_cast<int>(f));
    for (auto d : parse_index_list(o.required("dimensions"), o.field("dimensions"), 2, 10000))
      s.dimensions.push_back(static_cast<std::size_t>(d));
    s.instances = parse_index_list(o.required("instances"), o.field("instances"), 1, 1000000);
  } else if (s.name == "vbtmd") {
    if (o.optional("problem") != nullptr) s.problem = o.string("problem");
    s.instances = parse_index_list(o.required("instances"), o.field("instances"), 0, 1000000000);
    if (const auto* v = o.optional("speeds_kmh")) {
      if (!v->is_array() || v->empty())
        o.fail("speeds_kmh", "a non-empty array of speeds in (0, 300] km/h", *v);
      for (const auto& e : *v) {
        if (!e.is_number() || !(e.get<double>() > 0 && e.get<double>() <= 300))
          o.fail("speeds_kmh", "a non-empty array of speeds in (0, 300] km/h", *v);
        s.speeds_kmh.push_back(e.get<double>());
      }
    }
  } else {
    o.fail("name", "\"bbob\" or \"vbtmd\"", j.at("name"));
  }
  o.finish();
  return s;
}
}  // namespace

Campaign Campaign::from_json(const nlohmann::json& j) {
  StrictObject o(j, "campaign");
  Campaign c;
  c.name = o.string("name");
  c.optimizers = read_specs(o, "optimizers");
  if (o.optional("problems") != nullptr) c.problems = read_specs(o, "problems");
  if (const auto* s = o.optional("suite")) c.suite = read_suite(*s);
  if (c.problems.empty() && !c.suite)
    throw InvalidOption("campaign: give 'problems' (a list of specs), a 'suite', or both");
  const auto* seeds = o.optional("seeds");
  const auto* repeats = o.optional("repeats");
  if (c.problems.empty()) {
    if (seeds != nullptr || repeats != nullptr)
      throw InvalidOption(
          "campaign: 'seeds' and 'repeats' apply to listed problems; a suite's instances are "
          "its repetitions");
  } else if ((seeds == nullptr) == (repeats == nullptr)) {
    throw InvalidOption("campaign: give exactly one of 'seeds' (a list) and 'repeats' (a count)");
  }
  if (seeds != nullptr) {
    if (!seeds->is_array() || seeds->empty())
      o.fail("seeds", "a non-empty array of non-negative integers", *seeds);
    for (const auto& s : *seeds) {
      if (!s.is_number_integer() || s.get<std::int64_t>() < 0)
        o.fail("seeds", "a non-empty array of non-negative integers", *seeds);
      if (std::find(c.seeds.begin(), c.seeds.end(), s.get<std::uint64_t>()) != c.seeds.end())
        o.fail("seeds", "free of duplicates", *seeds);
      c.seeds.push_back(s.get<std::uint64_t>());
    }
  } else if (repeats != nullptr) {
    const std::uint64_t n = o.count("repeats", 1);
    for (std::uint64_t s = 1; s <= n; ++s) c.seeds.push_back(s);
  }
  {
    StrictObject b(o.required("budget"), "campaign.budget");
    const bool fixed = b.optional("max_evaluations") != nullptr;
    const bool per_dim = b.optional("evaluations_per_dim") != nullptr;
    if (fixed == per_dim)
      throw InvalidOption("campaign.budget: give exactly one of 'max_evaluations' and 'evaluations_per_dim'");
    if (fixed) c.max_evaluations = b.count("max_evaluations", 1);
    if (per_dim) c.evaluations_per_dim = b.count("evaluations_per_dim", 1);
    if (b.optional("max_wall_time_s") != nullptr) {
      c.max_wall_time_s = b.number("max_wall_time_s");
      if (!(c.max_wall_time_s > 0)) b.fail("max_wall_time_s", "> 0 seconds", c.max_wall_time_s);
    }
    b.finish();
  }
  if (const auto* target = o.optional("target")) {
    StrictObject t(*target, "campaign.target");
    const bool has_abs = t.optional("absolute") != nullptr;
    const bool has_rel = t.optional("relative_to_known") != nullptr;
    t.finish();
    if (has_abs == has_rel)
      throw InvalidOption("campaign.target: give exactly one of 'absolute' and 'relative_to_known'");
    c.target.relative_to_known = has_rel;
    c.target.value = t.number(has_rel ? "relative_to_known" : "absolute");
    if (has_rel && c.target.value < 0) t.fail("relative_to_known", ">= 0", c.target.value);
    c.has_target = true;
  } else if (!c.problems.empty()) {
    throw InvalidOption("campaign.target is required with listed problems");
  }
  c.out = o.string("out");
  c.keep_trace = o.boolean_or("keep_trace", false);
  c.stop_at_target = o.boolean_or("stop_at_target", true);
  c.cache = o.boolean_or("cache", false);
  if (const auto* start = o.optional("start")) {
    if (!start->is_string() || (*start != "problem" && *start != "random"))
      o.fail("start", "\"problem\" or \"random\"", *start);
    c.random_start = *start == "random";
  }
  c.run_files = o.boolean_or("run_files", true);
  if (o.optional("threads") != nullptr) {
    const std::uint64_t t = o.count("threads", 1);
    if (t > 1024) o.fail("threads", "in [1, 1024]", t);
    c.threads = static_cast<unsigned>(t);
  }
  if (o.optional("ecdf_points_per_decade") != nullptr) {
    const std::uint64_t p = o.count("ecdf_points_per_decade", 1);
    if (p > 100) o.fail("ecdf_points_per_decade", "in [1, 100]", p);
    c.ecdf_points_per_decade = static_cast<unsigned>(p);
  }
  if (const auto* e = o.optional("export")) {
    if (!e->is_array()) o.fail("export", "an array of \"coco\" and \"ioh\"", *e);
    for (const auto& x : *e) {
      if (!x.is_string() || (x != "coco" && x != "ioh"))
        o.fail("export", "an array of \"coco\" and \"ioh\"", *e);
      if (std::find(c.exports.begin(), c.exports.end(), x.get<std::string>()) == c.exports.end())
        c.exports.push_back(x.get<std::string>());
    }
    if (!c.exports.empty() && (!c.suite || c.suite->name != "bbob"))
      o.fail("export", "used with a bbob suite (COCO's and IOHprofiler's formats need function numbers)", *e);
  }
  if (const auto* b = o.optional("bootstrap")) {
    StrictObject bo(*b, "campaign.bootstrap");
    if (bo.optional("resamples") != nullptr) {
      const std::uint64_t r = bo.count("resamples", 1000);
      if (r > 1000000) bo.fail("resamples", "in [1000, 1000000]", r);
      c.bootstrap_resamples = static_cast<unsigned>(r);
    }
    if (bo.optional("seed") != nullptr) c.bootstrap_seed = bo.count("seed", 0);
    bo.finish();
  }
  o.finish();
  return c;
}

std::uint64_t Campaign::budget_for(std::size_t dimension) const {
  return max_evaluations > 0 ? max_evaluations : evaluations_per_dim * static_cast<std::uint64_t>(dimension);
}

std::vector<CampaignProblem> Campaign::expand() const {
  std::vector<CampaignProblem> out;
  for (const auto& spec : problems) {
    CampaignProblem p;
    p.spec = p.function = spec;
    out.push_back(std::move(p));
  }
  if (!suite) return out;
  if (suite->name == "bbob") {
    for (int f : suite->functions)
      for (std::size_t d : suite->dimensions)
        for (std::uint64_t i : suite->instances) {
          CampaignProblem p;
          p.spec = "bbob:function=" + std::to_string(f) + ",dim=" + std::to_string(d) +
                   ",instance=" + std::to_string(i);
          p.suite = "bbob";
          p.function = std::to_string(f);
          p.function_id = f;
          p.dimension = d;
          p.instance = i;
          p.instance_label = std::to_string(i);
          out.push_back(std::move(p));
        }
  } else {  // vbtmd: the base spec with one road seed (and speed) per instance
    const Spec base = Spec::parse(suite->problem);
    std::vector<std::optional<double>> speeds(suite->speeds_kmh.begin(), suite->speeds_kmh.end());
    if (speeds.empty()) speeds.emplace_back(std::nullopt);
    std::uint64_t index = 0;
    for (std::uint64_t seed : suite->instances)
      for (const auto& speed : speeds) {
        Spec s = base;
        s.params["seeds"] = nlohmann::json::array({seed});
        if (speed) s.params["speeds_kmh"] = nlohmann::json::array({*speed});
        CampaignProblem p;
        p.spec = s.to_string();
        p.suite = "vbtmd";
        p.function = base.to_string();
        p.instance = ++index;
        p.instance_label =
            "road seed " + std::to_string(seed) + (speed ? ", " + plain_number(*speed) + " km/h" : "");
        out.push_back(std::move(p));
      }
  }
  return out;
}

std::uint64_t fnv1a64(const std::string& text, std::uint64_t hash) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::uint64_t trace_fingerprint(const std::vector<TraceEntry>& trace) {
  std::string bytes(sizeof(double), '\0');
  std::uint64_t h = 14695981039346656037ull;
  for (const auto& e : trace) {
    std::memcpy(bytes.data(), &e.f, sizeof(double));
    h = fnv1a64(bytes, h);
  }
  return h;
}

std::vector<std::uint64_t> Campaign::seeds_for(const CampaignProblem& p) const {
  if (p.suite.empty()) return seeds;
  return {fnv1a64(p.suite + "|" + p.function + "|" + std::to_string(p.dimension) + "|" +
                  std::to_string(p.instance))};
}

nlohmann::json Campaign::to_json() const {
  nlohmann::json budget = max_evaluations > 0 ? nlohmann::json{{"max_evaluations", max_evaluations}}
                                              : nlohmann::json{{"evaluations_per_dim", evaluations_per_dim}};
  if (std::isfinite(max_wall_time_s)) budget["max_wall_time_s"] = max_wall_time_s;
  nlohmann::json j = {{"name", name}, {"optimizers", optimizers}, {"budget", budget}, {"out", out}};
  if (!problems.empty()) {
    j["problems"] = problems;
    j["seeds"] = seeds;
  }
  if (has_target) j["target"] = {{target.relative_to_known ? "relative_to_known" : "absolute", target.value}};
  if (suite) {
    nlohmann::json sj = {{"name", suite->name}, {"instances", suite->instances}};
    if (suite->name == "bbob") {
      sj["functions"] = suite->functions;
      sj["dimensions"] = suite->dimensions;
    } else {
      sj["problem"] = suite->problem;
      if (!suite->speeds_kmh.empty()) sj["speeds_kmh"] = suite->speeds_kmh;
    }
    j["suite"] = sj;
  }
  if (!exports.empty()) j["export"] = exports;
  j["bootstrap"] = {{"resamples", bootstrap_resamples}, {"seed", bootstrap_seed}};
  j.update(nlohmann::json{{"keep_trace", keep_trace},
                          {"stop_at_target", stop_at_target},
                          {"threads", threads},
                          {"cache", cache},
                          {"run_files", run_files},
                          {"ecdf_points_per_decade", ecdf_points_per_decade},
                          {"start", random_start ? "random" : "problem"}});
  return j;
}

nlohmann::json to_json(const RunSummary& r) {
  return {{"problem", r.problem},
          {"optimizer", r.optimizer},
          {"seed", r.seed},
          {"best_f", json_number(r.best_f)},
          {"evaluations", r.evaluations},
          {"unique_evaluations", r.unique_evaluations},
          {"failed_evaluations", r.failed_evaluations},
          {"termination", r.termination},
          {"wall_time_s", r.wall_time_s},
          {"target_f", json_number(r.target_f)},
          {"evaluations_to_target",
           r.evaluations_to_target ? nlohmann::json(*r.evaluations_to_target) : nlohmann::json(nullptr)},
          {"file", r.file},
          {"trace_hash", r.trace_hash}};
}

std::optional<std::uint64_t> evaluations_to_target(const std::vector<TraceEntry>& trace, double target_f) {
  for (std::size_t i = 0; i < trace.size(); ++i)
    if (trace[i].f <= target_f) return i + 1;
  return std::nullopt;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) throw InvalidInput("quantile of an empty sample");
  if (!(q >= 0.0 && q <= 1.0)) throw InvalidInput("quantile: q must be in [0, 1], got " + format_number(q));
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= values.size()) return values.back();
  const double a = values[lo], b = values[lo + 1];
  if (a == b) return a;  // also keeps inf, inf from becoming nan
  return a + (h - static_cast<double>(lo)) * (b - a);
}

nlohmann::json to_json(const CellStats& c) {
  return {{"problem", c.problem},
          {"optimizer", c.optimizer},
          {"runs", c.runs},
          {"failed_evaluations", c.failed_evaluations},
          {"best_f_median", json_number(c.best_f_median)},
          {"best_f_q1", json_number(c.best_f_q1)},
          {"best_f_q3", json_number(c.best_f_q3)},
          {"best_f_min", json_number(c.best_f_min)},
          {"best_f_max", json_number(c.best_f_max)},
          {"successes", c.successes},
          {"success_rate", c.success_rate},
          {"median_evaluations_to_target", optional_json(c.median_evaluations_to_target)},
          {"ert", optional_json(c.ert)},
          {"identical_repeats", c.identical_repeats}};
}

std::vector<CellStats> aggregate(const std::vector<RunSummary>& runs) {
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<const RunSummary*>> groups;
  for (const auto& r : runs) {
    const auto key = std::make_pair(r.problem, r.optimizer);
    if (groups.find(key) == groups.end()) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::vector<CellStats> cells;
  for (const auto& key : order) {
    const auto& group = groups[key];
    CellStats c;
    c.problem = key.first;
    c.optimizer = key.second;
    c.runs = group.size();
    std::vector<double> best, hits;
    double spent = 0.0;  // evaluations until success, or until the run ended
    for (const RunSummary* r : group) {
      best.push_back(r->best_f);
      c.failed_evaluations += r->failed_evaluations;
      if (r->evaluations_to_target) {
        hits.push_back(static_cast<double>(*r->evaluations_to_target));
        spent += static_cast<double>(*r->evaluations_to_target);
      } else {
        spent += static_cast<double>(r->evaluations);
      }
    }
    c.identical_repeats =
        group.size() >= 2 && std::all_of(group.begin(), group.end(), [&](const RunSummary* r) {
          return r->trace_hash == group.front()->trace_hash && r->evaluations == group.front()->evaluations;
        });
    c.best_f_median = quantile(best, 0.5);
    c.best_f_q1 = quantile(best, 0.25);
    c.best_f_q3 = quantile(best, 0.75);
    c.best_f_min = *std::min_element(best.begin(), best.end());
    c.best_f_max = *std::max_element(best.begin(), best.end());
    c.successes = hits.size();
    c.success_rate = static_cast<double>(hits.size()) / static_cast<double>(c.runs);
    if (!hits.empty()) {
      c.median_evaluations_to_target = quantile(hits, 0.5);
      c.ert = spent / static_cast<double>(hits.size());
    }
    cells.push_back(std::move(c));
  }
  return cells;
}

std::vector<std::uint64_t> log_grid(std::uint64_t max_evaluations, unsigned points_per_decade) {
  if (max_evaluations < 1) throw InvalidInput("log_grid: max_evaluations must be >= 1, got 0");
  if (points_per_decade < 1) throw InvalidInput("log_grid: points_per_decade must be >= 1, got 0");
  std::vector<std::uint64_t> grid;
  for (unsigned k = 0;; ++k) {
    // +1e-9 guards floor(10^(k/p)) against 10^1 evaluating to 9.999...
    const double b = std::floor(std::pow(10.0, static_cast<double>(k) / points_per_decade) + 1e-9);
    if (b >= static_cast<double>(max_evaluations)) break;
    const auto v = static_cast<std::uint64_t>(b);
    if (grid.empty() || grid.back() != v) grid.push_back(v);
  }
  grid.push_back(max_evaluations);
  return grid;
}

Ecdf compute_ecdf(const std::vector<RunSummary>& runs, const std::vector<std::uint64_t>& grid) {
  Ecdf e;
  e.grid = grid;
  std::vector<std::vector<std::uint64_t>> hits;  // per optimiser: evaluations-to-target of solved runs
  for (const auto& r : runs) {
    auto it = std::find(e.optimizers.begin(), e.optimizers.end(), r.optimizer);
    std::size_t o = static_cast<std::size_t>(it - e.optimizers.begin());
    if (it == e.optimizers.end()) {
      e.optimizers.push_back(r.optimizer);
      e.runs.push_back(0);
      hits.emplace_back();
    }
    ++e.runs[o];
    if (r.evaluations_to_target) hits[o].push_back(*r.evaluations_to_target);
  }
  for (std::size_t o = 0; o < e.optimizers.size(); ++o) {
    std::vector<double> f;
    for (std::uint64_t b : grid) {
      const auto solved =
          std::count_if(hits[o].begin(), hits[o].end(), [b](std::uint64_t h) { return h <= b; });
      f.push_back(static_cast<double>(solved) / static_cast<double>(e.runs[o]));
    }
    e.fraction.push_back(std::move(f));
  }
  return e;
}

nlohmann::json to_json(const Ecdf& e) {
  nlohmann::json curves = nlohmann::json::array();
  for (std::size_t o = 0; o < e.optimizers.size(); ++o)
    curves.push_back({{"optimizer", e.optimizers[o]}, {"runs", e.runs[o]}, {"fraction", e.fraction[o]}});
  return {{"evaluations", e.grid}, {"curves", curves}};
}

std::string file_stem(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw InvalidInput(what + ": cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string to_csv(const Ecdf& e) {
  const auto quote = csv_field;
  std::ostringstream s;
  s << "evaluations";
  for (const auto& o : e.optimizers) s << "," << quote(o);
  s << "\n";
  for (std::size_t k = 0; k < e.grid.size(); ++k) {
    s << e.grid[k];
    for (const auto& f : e.fraction) s << "," << format_number(f[k]);
    s << "\n";
  }
  return s.str();
}

std::string comparison_markdown(const Campaign& campaign, const std::vector<CellStats>& cells) {
  std::ostringstream s;
  s << "# Campaign `" << campaign.name << "`\n\n";
  if (campaign.max_evaluations > 0)
    s << "Budget " << campaign.max_evaluations << " evaluations";
  else
    s << "Budget " << campaign.evaluations_per_dim << " x D evaluations";
  if (std::isfinite(campaign.max_wall_time_s))
    s << " and " << format_number(campaign.max_wall_time_s) << " s";
  s << " per run; target " << campaign.target.describe()
    << (campaign.stop_at_target ? " (runs stop there)" : "") << "; seeds";
  for (auto seed : campaign.seeds) s << " " << seed;
  s << ".\n\n";
  s << "best f: median [q1, q3] (min – max) over seeds. Evals to target: median over successful runs. "
       "ERT: evaluations spent by all runs (until success or the end) / successes.\n";
  for (const auto& problem : campaign.problems) {
    s << "\n## `" << problem << "`\n\n";
    s << "| optimizer | runs | best f median | IQR [q1, q3] | min – max | success | evals to target | ERT "
         "| failed evals |\n";
    s << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& c : cells) {
      if (c.problem != problem) continue;
      s << "| `" << c.optimizer << "` | " << c.runs << " | " << fmt(c.best_f_median) << " | ["
        << fmt(c.best_f_q1) << ", " << fmt(c.best_f_q3) << "] | " << fmt(c.best_f_min) << " – "
        << fmt(c.best_f_max) << " | " << c.successes << "/" << c.runs << " | "
        << (c.median_evaluations_to_target ? fmt(*c.median_evaluations_to_target) : "—") << " | "
        << (c.ert ? fmt(*c.ert) : "—") << " | " << c.failed_evaluations << " |\n";
      if (c.identical_repeats)
        s << "| ↳ all " << c.runs << " repeats of `" << c.optimizer
          << "` are the same run (identical f sequences: the seed changes nothing for it) | | | | | | | | "
             "|\n";
    }
  }
  return s.str();
}

}  // namespace tmdopt::optim
