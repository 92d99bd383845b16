#include "experiment/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "base/json_text.hpp"
#include "experiment/bbob_suite.hpp"
#include "experiment/ert.hpp"
#include "experiment/simulated_restarts.hpp"
#include "experiment/strict_data.hpp"
#include "optim/campaign.hpp"
#include "optim/result.hpp"

namespace tmdopt::experiment {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

using InstanceKey = std::tuple<std::string, std::string, std::size_t, std::uint64_t>;
InstanceKey instance_key(const RunHistory& h) {
  return {h.suite, h.function, h.dimension, h.instance};
}

std::map<InstanceKey, double> references(const std::vector<RunHistory>& runs) {
  std::map<InstanceKey, double> ref;
  for (const auto& h : runs) {
    const auto k = instance_key(h);
    const double v = h.f_opt ? *h.f_opt : h.best_f;
    auto it = ref.find(k);
    if (it == ref.end())
      ref.emplace(k, v);
    else if (!h.f_opt && v < it->second)
      it->second = v;
  }
  return ref;
}

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// Restart ECDFs run on to this many decades past the budget.
constexpr double kRestartDecades = 2.0;

/// An ECDF on x = 0, 0.1, … up to x_max (the last point at x_max): the fraction of `trials` whose sorted
/// `solved` evaluations are <= D · 10^x.
void fill_curve(EcdfCurve& c, const std::vector<std::uint64_t>& solved, double x_max) {
  for (int k = 0;; ++k) {
    double x = k / 10.0;
    const bool last = x >= x_max - 1e-12;
    if (last) x = std::max(x_max, 0.0);
    const double b = static_cast<double>(c.dimension) * std::pow(10.0, x) * (1.0 + 1e-12);
    const auto n = std::upper_bound(solved.begin(), solved.end(), b,
                                    [](double v, std::uint64_t e) { return v < static_cast<double>(e); }) -
                   solved.begin();
    c.x.push_back(x);
    c.fraction.push_back(static_cast<double>(n) / static_cast<double>(c.trials));
    if (last) break;
  }
}

/// Budgets D·{1, 2, 5}·10^k <= budget, and the budget itself.
std::vector<std::uint64_t> fixed_budgets(std::size_t dimension, std::uint64_t budget) {
  std::vector<std::uint64_t> b;
  for (std::uint64_t decade = 1; decade * dimension <= budget; decade *= 10)
    for (std::uint64_t base : {1u, 2u, 5u})
      if (base * decade * dimension <= budget) b.push_back(base * decade * dimension);
  if (b.empty() || b.back() != budget) b.push_back(budget);
  return b;
}
}  // namespace

double reference_of(const RunHistory& h, const std::vector<RunHistory>& all) {
  if (h.f_opt) return *h.f_opt;
  double best = h.best_f;
  for (const auto& o : all)
    if (instance_key(o) == instance_key(h)) best = std::min(best, o.best_f);
  return best;
}

Statistics compute_statistics(const std::vector<RunHistory>& runs, const StatisticsOptions& options) {
  if (options.resamples < 1) throw optim::InvalidInput("statistics: resamples must be >= 1, got 0");
  if (options.restart_samples < 1)
    throw optim::InvalidInput("statistics: restart_samples must be >= 1, got 0");
  const auto ref = references(runs);
  const auto& targets = coco_targets();
  Statistics out;

  // Problems (optimizer, suite, function, dimension) in order of first appearance, runs in campaign order.
  using ProblemKey = std::tuple<std::string, std::string, std::string, std::size_t>;
  std::vector<ProblemKey> order;
  std::map<ProblemKey, std::vector<const RunHistory*>> groups;
  std::set<std::string> suites;
  for (const auto& h : runs) {
    const ProblemKey k{h.optimizer, h.suite, h.function, h.dimension};
    if (groups.find(k) == groups.end()) order.push_back(k);
    groups[k].push_back(&h);
    suites.insert(h.suite);
  }
  for (const auto& s : suites) {
    bool all_known = true;
    for (const auto& h : runs)
      if (h.suite == s && !h.f_opt) all_known = false;
    const std::string name = s.empty() ? "listed problems" : "suite " + s;
    out.references.push_back(name + ": Δf = f − " +
                             (all_known ? std::string("f_opt, the problem's known optimum")
                                        : std::string("the best f seen for the instance over the whole "
                                                      "campaign (f_opt where the problem knows it)")));
  }

  // hits[problem][target][run]: evaluation of the first hit (0 = none)
  std::map<ProblemKey, std::vector<std::vector<std::uint64_t>>> hits;
  for (const auto& key : order) {
    const auto& g = groups[key];
    auto& h = hits[key];
    h.assign(targets.size(), std::vector<std::uint64_t>(g.size(), 0));
    for (std::size_t r = 0; r < g.size(); ++r) {
      const double f_ref = ref.at(instance_key(*g[r]));
      for (std::size_t t = 0; t < targets.size(); ++t) {
        const auto e = first_hit(*g[r], f_ref, targets[t]);
        h[t][r] = e ? *e : 0;
      }
    }
  }

  for (const auto& key : order) {
    const auto& g = groups[key];
    const auto& [optimizer, suite, function, dimension] = key;
    const auto indices =
        bootstrap_indices(g.size(), options.resamples,
                          optim::fnv1a64(std::to_string(options.seed) + "|" + optimizer + "|" + suite + "|" +
                                         function + "|" + std::to_string(dimension)));
    std::vector<Runtime> previous;
    Interval interval;
    for (std::size_t t = 0; t < targets.size(); ++t) {
      std::vector<Runtime> rt;
      std::size_t successes = 0;
      for (std::size_t r = 0; r < g.size(); ++r) {
        const std::uint64_t e = hits[key][t][r];
        rt.push_back({static_cast<double>(e > 0 ? e : g[r]->evaluations), e > 0});
        successes += e > 0 ? 1 : 0;
      }
      ErtRow row;
      row.optimizer = optimizer;
      row.suite = suite;
      row.function = function;
      row.function_id = g.front()->function_id;
      row.dimension = dimension;
      row.target = targets[t];
      row.ert = ert(rt);
      row.successes = successes;
      row.runs = g.size();
      const bool same = t > 0 && std::equal(rt.begin(), rt.end(), previous.begin(), previous.end(),
                                            [](const Runtime& a, const Runtime& b) {
                                              return a.evaluations == b.evaluations && a.success == b.success;
                                            });
      if (successes == 0)
        interval = {kInf, kInf};  // every resample is without a success
      else if (!same)
        interval = bootstrap_ert(rt, indices, options.confidence);
      row.ert_low = interval.low;
      row.ert_high = interval.high;
      previous = std::move(rt);
      out.ert.push_back(std::move(row));
    }

    FixedBudgetRow fb;
    fb.optimizer = optimizer;
    fb.suite = suite;
    fb.function = function;
    fb.function_id = g.front()->function_id;
    fb.dimension = dimension;
    std::uint64_t budget = 0;
    for (const auto* h : g) budget = std::max({budget, h->budget, h->evaluations});
    fb.budgets = fixed_budgets(dimension, budget);
    for (std::uint64_t b : fb.budgets) {
      std::vector<double> d;
      for (const auto* h : g) d.push_back(best_delta_at(*h, ref.at(instance_key(*h)), b));
      fb.median_delta_f.push_back(optim::quantile(d, 0.5));
    }
    out.fixed_budget.push_back(std::move(fb));
  }

  // ECDFs per (optimizer, suite, dimension) and group.
  using CurveKey = std::tuple<std::string, std::string, std::size_t>;
  std::vector<CurveKey> curves;
  for (const auto& [optimizer, suite, function, dimension] : order) {
    const CurveKey c{optimizer, suite, dimension};
    if (std::find(curves.begin(), curves.end(), c) == curves.end()) curves.push_back(c);
  }
  for (const auto& [optimizer, suite, dimension] : curves) {
    std::vector<std::string> group_keys = {"all"};
    if (suite == "bbob")
      for (int g = 0; g < 5; ++g) group_keys.push_back(bbob_group_key(g));
    for (const auto& group : group_keys) {
      std::vector<std::uint64_t> solved, simulated;  // hit evaluations; simulated runtimes
      std::size_t trials = 0, simulated_trials = 0;
      std::uint64_t budget = 0;
      for (const auto& key : order) {
        const auto& [o, s, f, d] = key;
        if (o != optimizer || s != suite || d != dimension) continue;
        if (group != "all" && bbob_group_key(bbob_group(groups[key].front()->function_id)) != group) continue;
        std::vector<std::uint64_t> lengths;
        for (const auto* h : groups[key]) {
          budget = std::max({budget, h->budget, h->evaluations});
          lengths.push_back(h->evaluations);
        }
        std::mt19937_64 rng(optim::fnv1a64("restarts|" + std::to_string(options.seed) + "|" + o + "|" + s +
                                           "|" + f + "|" + std::to_string(d)));
        for (const auto& per_target : hits[key]) {
          for (std::uint64_t e : per_target) {
            ++trials;
            if (e > 0) solved.push_back(e);
          }
          const auto sim = simulated_runtimes(per_target, lengths, options.restart_samples, rng);
          simulated.insert(simulated.end(), sim.begin(), sim.end());
          simulated_trials +=
              sim.empty() ? (options.restart_samples + lengths.size() - 1) / lengths.size() * lengths.size()
                          : sim.size();
        }
      }
      if (trials == 0) continue;
      std::sort(solved.begin(), solved.end());
      std::sort(simulated.begin(), simulated.end());
      EcdfCurve c;
      c.optimizer = optimizer;
      c.suite = suite;
      c.dimension = dimension;
      c.group = group;
      c.trials = trials;
      const double x_max = std::log10(static_cast<double>(std::max<std::uint64_t>(budget, 1)) /
                                      static_cast<double>(dimension));
      EcdfCurve r = c;
      r.trials = simulated_trials;
      fill_curve(c, solved, x_max);
      fill_curve(r, simulated, x_max + kRestartDecades);
      out.ecdf.push_back(std::move(c));
      out.ecdf_restarts.push_back(std::move(r));
    }
  }
  return out;
}

std::string ert_csv(const std::vector<ErtRow>& rows) {
  std::ostringstream s;
  s << "optimizer,suite,function,dimension,target_delta_f,ert,ert_low,ert_high,successes,runs\n";
  for (const auto& r : rows)
    s << optim::csv_field(r.optimizer) << "," << optim::csv_field(r.suite) << ","
      << optim::csv_field(r.function) << "," << r.dimension << "," << number(r.target) << "," << number(r.ert)
      << "," << number(r.ert_low) << "," << number(r.ert_high) << "," << r.successes << "," << r.runs << "\n";
  return s.str();
}

std::vector<ErtRow> read_ert_csv(const std::string& text) {
  std::vector<ErtRow> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::string cur;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else if (c == '"') {
          quoted = false;
        } else {
          cur += c;
        }
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        f.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    f.push_back(cur);
    const std::string where = "ert.csv line " + std::to_string(number);
    if (f.size() != 10)
      throw optim::InvalidInput(where + ": expected 10 fields, got " + std::to_string(f.size()) + ": " +
                                base::echo_text(line));
    ErtRow r;
    r.optimizer = f[0];
    r.suite = f[1];
    r.function = f[2];
    // Strictly: std::stoul/stod threw std::out_of_range on 99999999999999999999 and accepted "-1" and "2x".
    r.dimension = data_count(f[3], where + ", dimension", 1e6);
    auto num = [&](const std::string& t, const char* field) {
      return t == "inf" ? kInf : data_real(t, where + ", " + field);
    };
    r.target = num(f[4], "target_delta_f");
    r.ert = num(f[5], "ert");
    r.ert_low = num(f[6], "ert_low");
    r.ert_high = num(f[7], "ert_high");
    r.successes = data_count(f[8], where + ", successes", 9007199254740992.0);
    r.runs = data_count(f[9], where + ", runs", 9007199254740992.0);
    rows.push_back(std::move(r));
  }
  return rows;
}

nlohmann::json to_json(const Statistics& s) {
  using optim::json_number;
  nlohmann::json ecdf = nlohmann::json::array(), restarts = nlohmann::json::array(),
                 fixed = nlohmann::json::array(), ert = nlohmann::json::array();
  for (const auto* curves : {&s.ecdf, &s.ecdf_restarts})
    for (const auto& c : *curves)
      (curves == &s.ecdf ? ecdf : restarts)
          .push_back({{"optimizer", c.optimizer},
                      {"suite", c.suite},
                      {"dimension", c.dimension},
                      {"group", c.group},
                      {"trials", c.trials},
                      {"x_log10_evaluations_per_dim", c.x},
                      {"fraction", c.fraction}});
  for (const auto& f : s.fixed_budget) {
    nlohmann::json m = nlohmann::json::array();
    for (double v : f.median_delta_f) m.push_back(json_number(v));
    fixed.push_back({{"optimizer", f.optimizer},
                     {"suite", f.suite},
                     {"function", f.function},
                     {"dimension", f.dimension},
                     {"budgets", f.budgets},
                     {"median_delta_f", m}});
  }
  for (const auto& r : s.ert)
    ert.push_back({{"optimizer", r.optimizer},
                   {"suite", r.suite},
                   {"function", r.function},
                   {"dimension", r.dimension},
                   {"target_delta_f", r.target},
                   {"ert", json_number(r.ert)},
                   {"ert_low", json_number(r.ert_low)},
                   {"ert_high", json_number(r.ert_high)},
                   {"successes", r.successes},
                   {"runs", r.runs}});
  std::vector<double> targets = coco_targets();
  return {{"targets_delta_f", targets},
          {"reference", s.references},
          {"ert_definition",
           "ERT = evaluations summed over all runs (a successful run until its first hit of the target, an "
           "unsuccessful one to its end) / successes; interval: percentile bootstrap of the runs"},
          {"ecdf_definition",
           "fraction of (function, target, run) triples whose target was hit within D * 10^x evaluations"},
          {"ecdf", ecdf},
          {"ecdf_simulated_restarts_definition",
           "COCO's simulated restarts (Hansen et al., COCO: Performance Assessment, arXiv:1605.03560): per "
           "(function, target) a multiple of the runs of simulated runtimes, each the evaluations of runs "
           "picked uniformly with replacement (the first derandomized) until one reached the target, that "
           "run's evaluations to the target last; fraction of (function, target, simulated runtime) triples "
           "within D * 10^x evaluations, x up to 100 times the budget"},
          {"ecdf_simulated_restarts", restarts},
          {"fixed_budget", fixed},
          {"ert", ert}};
}

std::string suite_markdown(const Statistics& s) {
  std::ostringstream out;
  std::vector<std::pair<std::string, std::size_t>> blocks;  // (suite, dimension)
  for (const auto& c : s.ecdf) {
    const auto b = std::make_pair(c.suite, c.dimension);
    if (std::find(blocks.begin(), blocks.end(), b) == blocks.end()) blocks.push_back(b);
  }
  out << "\n# COCO statistics\n\n";
  for (const auto& r : s.references) out << "- Reference: " << r << ".\n";
  out << "- Fraction of (function, target, run) triples reached within the budget, over COCO's 51 targets "
         "Δf ∈ {10^(2−k/5)}; ERT with bootstrap intervals per function and target in `ert.csv`.\n";
  for (const auto& [suite, dim] : blocks) {
    std::vector<std::string> groups;
    for (const auto& c : s.ecdf)
      if (c.suite == suite && c.dimension == dim &&
          std::find(groups.begin(), groups.end(), c.group) == groups.end())
        groups.push_back(c.group);
    std::rotate(groups.begin(), groups.begin() + 1, groups.end());  // "all" last
    out << "\n## " << (suite.empty() ? std::string("listed problems") : "`" + suite + "`") << ", D = " << dim
        << "\n\n| optimizer |";
    for (const auto& g : groups) out << " " << g << " |";
    out << "\n|---|";
    for (std::size_t i = 0; i < groups.size(); ++i) out << "---|";
    out << "\n";
    std::vector<std::string> optimizers;
    for (const auto& c : s.ecdf)
      if (c.suite == suite && c.dimension == dim &&
          std::find(optimizers.begin(), optimizers.end(), c.optimizer) == optimizers.end())
        optimizers.push_back(c.optimizer);
    for (const auto& o : optimizers) {
      out << "| `" << o << "` |";
      for (const auto& g : groups)
        for (const auto& c : s.ecdf)
          if (c.suite == suite && c.dimension == dim && c.optimizer == o && c.group == g) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%.3f", c.fraction.back());
            out << " " << buf << " |";
          }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace tmdopt::experiment
