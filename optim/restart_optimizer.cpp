#include "optim/restart_optimizer.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "optim/harness.hpp"
#include "optim/result.hpp"
#include "optim/seed_streams.hpp"

namespace tmdopt::optim {

namespace {

constexpr const char* kName = "restart";

const OptionTable<RestartOptions>& option_table() {
  static const OptionTable<RestartOptions> table(
      kName,
      {{"inner", &RestartOptions::inner,
        "the inner optimiser's spec, in brackets when it has options: inner=[pagmo_cmaes:sigma0=0.3]"},
       {"policy", &RestartOptions::policy,
        "ipop (population x pop_factor each restart), bipop (interlaced large and small populations, "
        "Hansen 2009) or random (same options, new seed and start)"},
       {"pop_factor", &RestartOptions::pop_factor, "ipop/bipop: population factor per large restart; > 1"},
       {"max_restarts", &RestartOptions::max_restarts,
        "restarts after the first run; 0 = until the harness budget ends the run", kUnlimitedCount},
       {"random_start", &RestartOptions::random_start,
        "each restart after the first starts from a new uniform point in the box; false keeps the start"}});
  return table;
}

std::string after(std::uint64_t evaluations) {
  return " after " + std::to_string(evaluations) + (evaluations == 1 ? " evaluation" : " evaluations");
}

bool has_option(const std::string& optimizer, const char* key) {
  const RegistryEntry<Optimizer>* e = optimizer_registry().find(optimizer);
  if (e == nullptr) return false;
  for (const OptionInfo& o : e->options)
    if (o.key == key) return true;
  return false;
}

}  // namespace

Spec parse_inner_spec(const std::string& text) {
  std::string s = text;
  if (!s.empty() && s.front() == '[') {
    if (s.back() != ']')
      throw InvalidOption(std::string(kName) + ": option 'inner' opens a bracket it does not close: '" +
                          text + "'");
    s = s.substr(1, s.size() - 2);
  }
  if (s.empty())
    throw InvalidOption(std::string(kName) + ": option 'inner' is required (e.g. inner=pagmo_cmaes)");
  return Spec::parse(s);
}

void RestartOptions::validate() const {
  const std::string who = kName;
  if (inner.empty()) throw InvalidOption(who + ": option 'inner' is required (e.g. inner=pagmo_cmaes)");
  if (policy != "ipop" && policy != "bipop" && policy != "random")
    throw InvalidOption(who + ": option 'policy' must be one of ipop, bipop, random, got '" + policy + "'");
  if (!(pop_factor > 1) || !std::isfinite(pop_factor))
    throw InvalidOption(who + ": option 'pop_factor' must be finite and > 1, got " +
                        format_number(pop_factor));
}

RestartOptimizer::RestartOptimizer(RestartOptions options) : options_(std::move(options)) {
  options_.validate();
  inner_ = parse_inner_spec(options_.inner);
  const auto inner = optimizer_registry().create(inner_);  // validates the inner spec
  inner_resolved_ = inner->spec();
  if (options_.policy != "random" && !has_option(inner_.name, "population"))
    throw InvalidOption(std::string(kName) + ": policy '" + options_.policy +
                        "' scales the inner optimiser's population, and '" + inner_.name +
                        "' has no 'population' option (use policy=random)");
  inner_has_sigma0_ = has_option(inner_.name, "sigma0");
  inner_has_gen_ = has_option(inner_.name, "gen");
  if (options_.policy == "bipop" && inner_has_sigma0_) {
    const nlohmann::json s = inner->options_json().value("sigma0", nlohmann::json(0.0));
    if (!s.is_number() || !(s.get<double>() > 0))
      throw InvalidOption(std::string(kName) +
                          ": policy 'bipop' scales the inner optimiser's sigma0, which is " + s.dump() +
                          " (automatic); set it explicitly, e.g. inner=[" + inner_.name + ":sigma0=0.5]");
  }
}

std::string RestartOptimizer::spec() const {
  return Spec{kName, options_json()}.to_string();
}

nlohmann::json RestartOptimizer::options_json() const {
  RestartOptions o = options_;
  o.inner = "[" + inner_resolved_ + "]";
  return option_table().to_json(o);
}

void RestartOptimizer::initialize(const ProblemInfo& info) {
  info_ = info;
  clear_stop();
  records_.clear();
}

std::string RestartOptimizer::no_ask_tell() const {
  return "restart: runs its inner optimiser's run() each restart; ask/tell is not available";
}

nlohmann::json RestartOptimizer::run_details() const {
  nlohmann::json restarts = nlohmann::json::array();
  for (const RestartRecord& r : records_) {
    nlohmann::json j = {{"index", r.index},
                        {"regime", r.regime},
                        {"seed", r.seed},
                        {"first_evaluation", r.first_evaluation},
                        {"evaluations", r.evaluations},
                        {"best_f", json_number(r.best_f)},
                        {"termination", to_string(r.stop.reason)},
                        {"message", r.stop.message}};
    if (r.population > 0) j["population"] = r.population;
    if (r.sigma0 > 0) j["sigma0"] = r.sigma0;
    if (r.max_generations > 0) j["max_generations"] = r.max_generations;
    if (!r.start.empty()) j["start"] = r.start;
    restarts.push_back(std::move(j));
  }
  return {{"policy", options_.policy}, {"inner", inner_resolved_}, {"restarts", std::move(restarts)}};
}

StopInfo RestartOptimizer::run(Harness& harness, const ProblemInfo& info) {
  initialize(info);
  const Budget& budget = harness.options().budget;
  if (options_.max_restarts == 0 && budget.max_evaluations == 0 && !std::isfinite(budget.max_wall_time_s))
    throw InvalidOption(std::string(kName) +
                        ": nothing would end this run: set option 'max_restarts' or give the harness an "
                        "evaluation or wall-time budget");

  const bool scaled = options_.policy != "random";
  std::size_t lambda_def = 0;
  double sigma_def = 0.0;
  {
    const auto base = optimizer_registry().create(inner_);
    if (scaled) {
      lambda_def = base->population_size(info_);
      if (lambda_def == 0)
        throw InvalidOption(std::string(kName) + ": policy '" + options_.policy + "': '" + inner_.name +
                            "' reports no population on this problem");
    }
    if (options_.policy == "bipop" && inner_has_sigma0_)
      sigma_def = base->options_json()["sigma0"].get<double>();
  }

  std::mt19937_64 rng(derive_seed(info_.seed, 0));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // bipop: evaluations used by each regime (the first run counts in neither: Hansen 2009, as DEAP's
  // examples/es/cma_bipop.py implements it), and those of the latest large run, which cap a small one.
  std::uint64_t budget_large = 0, budget_small = 0, last_large = 0;
  std::size_t large_runs = 0;

  for (std::size_t k = 0; options_.max_restarts == 0 || k <= options_.max_restarts; ++k) {
    RestartRecord rec;
    rec.index = k;
    rec.seed = derive_seed(info_.seed, k + 1);
    nlohmann::json params = inner_.params;
    bool small = false;
    if (options_.policy == "ipop") {
      rec.regime = k == 0 ? "first" : "large";
      rec.population = static_cast<std::size_t>(std::floor(
          static_cast<double>(lambda_def) * std::pow(options_.pop_factor, static_cast<double>(k))));
    } else if (options_.policy == "bipop") {
      const double lambda_l =
          static_cast<double>(lambda_def) * std::pow(options_.pop_factor, static_cast<double>(large_runs));
      small = k >= 2 && budget_small < budget_large;
      if (small) {
        const double u1 = unit(rng), u2 = unit(rng);
        rec.regime = "small";
        rec.population = static_cast<std::size_t>(
            std::floor(static_cast<double>(lambda_def) *
                       std::pow(0.5 * lambda_l / static_cast<double>(lambda_def), u1 * u1)));
        if (inner_has_sigma0_) rec.sigma0 = sigma_def * std::pow(10.0, -2.0 * u2);
        // Hansen's cap on a small run: at most half the evaluations of the latest large run, as a
        // generation limit 0.5 · last_large / λ_s (DEAP's MAXITER of regime 2). The inner run evaluates
        // its initial population before its first generation, so one generation fewer; at least one.
        if (inner_has_gen_) {
          const double generations =
              std::floor(0.5 * static_cast<double>(last_large) / static_cast<double>(rec.population)) - 1.0;
          rec.max_generations = static_cast<std::uint64_t>(std::max(1.0, generations));
          const std::uint64_t own = params.value("gen", std::uint64_t{0});
          if (own > 0) rec.max_generations = std::min(rec.max_generations, own);
        }
      } else {
        rec.regime = k == 0 ? "first" : "large";
        rec.population = static_cast<std::size_t>(std::floor(lambda_l));
        ++large_runs;
      }
    } else {
      rec.regime = k == 0 ? "first" : "random";
    }
    if (rec.population > 0) params["population"] = rec.population;
    if (rec.sigma0 > 0) params["sigma0"] = rec.sigma0;
    if (rec.max_generations > 0) params["gen"] = rec.max_generations;

    ProblemInfo run_info = info_;
    run_info.seed = rec.seed;
    if (k > 0 && options_.random_start) {
      Point x(info_.bounds.dimension());
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = info_.bounds.lower[i] + (info_.bounds.upper[i] - info_.bounds.lower[i]) * unit(rng);
      run_info.start = x;
      rec.start = std::move(x);
    }
    rec.first_evaluation = harness.evaluations();
    const auto close = [&](StopInfo s) {
      rec.evaluations = harness.evaluations() - rec.first_evaluation;
      rec.best_f = harness.best_f();
      rec.stop = std::move(s);
      if (small) {
        budget_small += rec.evaluations;
      } else if (k > 0) {
        budget_large += rec.evaluations;
        last_large = rec.evaluations;
      }
      records_.push_back(rec);
    };
    try {
      const auto inner = optimizer_registry().create(Spec{inner_.name, params});
      close(inner->run(harness, run_info));
    } catch (const BudgetExhausted& e) {
      close({e.reason(), e.what()});
      finish(records_.back().stop);
      throw;  // the driver records the budget stop
    } catch (const std::exception& e) {
      if (k == 0) throw;  // a configuration error shows on the first run
      close({Termination::kFailed, e.what()});
      return finish({Termination::kFailed, std::string(kName) + ": restart " + std::to_string(k) +
                                               " failed: " + e.what() + after(harness.evaluations())});
    }
    if (records_.back().evaluations == 0) {
      return finish({Termination::kStalled, std::string(kName) + ": restart " + std::to_string(k) +
                                                " evaluated nothing (" + records_.back().stop.message +
                                                "); restarting again would repeat it" +
                                                after(harness.evaluations())});
    }
  }
  return finish({Termination::kMaxIterations,
                 std::string(kName) + ": max_restarts " + std::to_string(options_.max_restarts) +
                     " done, best f " + format_number(harness.best_f()) + after(harness.evaluations())});
}

RegistryEntry<Optimizer> restart_entry() {
  return {
      kName,
      "restarts any optimiser until the budget ends: IPOP (Auger & Hansen, CEC 2005), BIPOP (Hansen, GECCO "
      "2009) or random multistart; every restart and its stop reason in the result",
      option_table().describe(), [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
        nlohmann::json p = params;
        // JSON may give the inner optimiser as a spec object; spec strings give it as text.
        if (p.is_object() && p.contains("inner") && p["inner"].is_object())
          p["inner"] = "[" + Spec::from_json(p["inner"]).to_string() + "]";
        RestartOptions options;
        try {
          option_table().apply(p, options);
        } catch (const InvalidOption& e) {
          const std::string inner = p.is_object() ? p.value("inner", std::string()) : std::string();
          if (!inner.empty() && inner.front() != '[' && inner.find(':') != std::string::npos)
            throw InvalidOption(std::string(e.what()) + "; an inner spec with options goes in brackets: " +
                                "restart:inner=[" + inner + ",...],policy=...");
          throw;
        }
        return std::make_unique<RestartOptimizer>(options);
      }};
}

}  // namespace tmdopt::optim
