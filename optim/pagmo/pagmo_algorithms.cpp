// The pagmo algorithms tmdopt registers as pagmo_<name>: for each one its option table (pagmo's defaults,
// one line of meaning each), the range checks (read off pagmo 2.18's constructors and evolve() checks,
// src/algorithms/*.cpp, so that a bad value is rejected naming the option before pagmo sees it), its
// population rule, how it counts generations and stops, and the factory of the pagmo object.
//
// Not registered, and why: ipopt (needs gradients), nlopt (pagmo's wrapper of NLopt, whose algorithms
// are registered directly as nlopt_*), mbh and cstrs_self_adaptive (meta-algorithms around another
// pagmo algorithm; tmdopt's own `restart` is the meta-optimiser here), nsga2, moead, moead_gen, maco,
// nspso (multi-objective), null_algorithm.
#include <algorithm>
#include <cmath>
#include <limits>

#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>

#include "optim/pagmo/pagmo_method.hpp"
#include "optim/pagmo/pagmo_options.hpp"

namespace tmdopt::optim::pagmo_detail {

namespace {

// ---------------------------------------------------------------------------------------------------------
// Range checks that name the option, the rule and the value.

class Checker {
 public:
  explicit Checker(std::string owner) : owner_(std::move(owner)) {}
  void closed(const char* key, double v, double lo, double hi) const {
    if (!(v >= lo && v <= hi)) fail(key, "be in [" + num(lo) + ", " + num(hi) + "]", num(v));
  }
  void open_closed(const char* key, double v, double lo, double hi) const {
    if (!(v > lo && v <= hi)) fail(key, "be in (" + num(lo) + ", " + num(hi) + "]", num(v));
  }
  void open(const char* key, double v, double lo, double hi) const {
    if (!(v > lo && v < hi)) fail(key, "be in (" + num(lo) + ", " + num(hi) + ")", num(v));
  }
  void at_least(const char* key, double v, double lo) const {
    if (!(v >= lo) || !std::isfinite(v)) fail(key, "be finite and >= " + num(lo), num(v));
  }
  void positive(const char* key, double v) const {
    if (!(v > 0) || !std::isfinite(v)) fail(key, "be finite and > 0", num(v));
  }
  void finite(const char* key, double v) const {
    if (!std::isfinite(v)) fail(key, "be finite", num(v));
  }
  /// -1 (pagmo's automatic value) or in (lo, hi] / [lo, hi].
  void auto_or(const char* key, double v, double lo, double hi, bool lo_open) const {
    if (v == -1) return;
    if (lo_open ? !(v > lo && v <= hi) : !(v >= lo && v <= hi))
      fail(key,
           std::string("be -1 (automatic) or in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + "]",
           num(v));
  }
  void count(const char* key, std::size_t v, std::size_t lo, std::size_t hi) const {
    if (v < lo || v > hi)
      fail(key, "be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
           std::to_string(v));
  }
  void fits_unsigned(const char* key, std::size_t v) const {
    count(key, v, 0, std::numeric_limits<unsigned>::max());
  }
  void one_of(const char* key, const std::string& v, std::initializer_list<const char*> allowed) const {
    std::string list;
    for (const char* a : allowed) {
      if (v == a) return;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    fail(key, "be one of " + list, "'" + v + "'");
  }
  [[noreturn]] void fail(const char* key, const std::string& rule, const std::string& got) const {
    throw InvalidOption(owner_ + ": option '" + key + "' must " + rule + ", got " + got);
  }
  const std::string& owner() const { return owner_; }

 private:
  static std::string num(double v) { return format_number(v); }
  std::string owner_;
};

// ---------------------------------------------------------------------------------------------------------
// One algorithm's definition, and the method built from it and a set of options.

template <class O>
struct Def {
  std::string name;  ///< "pagmo_cmaes"
  std::string summary;
  std::vector<OptionField<O>> fields;
  std::function<void(const O&, const Checker&)> validate;
  std::function<std::size_t(const O&, std::size_t n)> population;  ///< resolved; 1 for single-point methods
  std::function<std::size_t(const O&)> min_population;
  GenerationRule rule = GenerationRule::kUnlimited;
  OwnStop stop = OwnStop::kGenerations;
  std::function<std::size_t(const O&, std::size_t pop)> per_generation;  ///< 0 = varies
  bool bfe = false;
  std::function<void(const O&, unsigned gen, const Checker&)> check_generations;  ///< may be empty
  std::function<pagmo::algorithm(const O&, unsigned gen, unsigned seed, const pagmo::bfe&)> make;
};

template <class O>
class Method final : public PagmoMethod {
 public:
  Method(std::shared_ptr<const Def<O>> def, O options) : def_(std::move(def)), options_(std::move(options)) {
    const Checker c(def_->name);
    if constexpr (requires { options_.gen; }) c.fits_unsigned("gen", options_.gen);
    if constexpr (requires { options_.population; }) c.fits_unsigned("population", options_.population);
    def_->validate(options_, c);
    // pagmo's own constructor checks, as a backstop (their messages name the parameter in prose).
    try {
      (void)def_->make(options_, 1, 0, pagmo::bfe{});
    } catch (const std::invalid_argument& e) {
      throw InvalidOption(def_->name + ": pagmo rejected the options: " + e.what());
    }
  }
  std::string name() const override { return def_->name; }
  nlohmann::json options_json() const override { return table().to_json(options_); }
  std::size_t population(std::size_t n) const override { return def_->population(options_, n); }
  void check_problem(std::size_t n) const override {
    const std::size_t pop = population(n);
    const std::size_t min = def_->min_population(options_);
    if (pop < min)
      throw InvalidOption(def_->name + ": option 'population' must be >= " + std::to_string(min) +
                          " (pagmo's minimum for this algorithm and options), got " + std::to_string(pop));
  }
  std::size_t gen() const override {
    if constexpr (requires { options_.gen; })
      return options_.gen;
    else
      return 0;
  }
  GenerationRule generation_rule() const override { return def_->rule; }
  OwnStop own_stop() const override { return def_->stop; }
  std::size_t evaluations_per_generation(std::size_t pop) const override {
    return def_->per_generation ? def_->per_generation(options_, pop) : 0;
  }
  bool uses_bfe() const override { return def_->bfe; }
  void check_generations(unsigned generations) const override {
    if (def_->check_generations) def_->check_generations(options_, generations, Checker(def_->name));
  }
  pagmo::algorithm make(unsigned generations, unsigned seed, const pagmo::bfe& bfe) const override {
    return def_->make(options_, generations, seed, bfe);
  }
  OptionTable<O> table() const { return OptionTable<O>(def_->name, def_->fields); }

 private:
  std::shared_ptr<const Def<O>> def_;
  O options_;
};

template <class O>
PagmoEntry entry(Def<O> definition) {
  auto def = std::make_shared<const Def<O>>(std::move(definition));
  const OptionTable<O> table(def->name, def->fields);
  return {def->name, def->summary, table.describe(), [def, table](const nlohmann::json& params) {
            O options;
            table.apply(params, options);
            return std::unique_ptr<PagmoMethod>(std::make_unique<Method<O>>(def, std::move(options)));
          }};
}

unsigned u(std::size_t v) {
  return static_cast<unsigned>(v);
}

// The option lines shared by several algorithms.
template <class O>
OptionField<O> population_field(std::size_t O::*member, const std::string& rule) {
  return {"population", member, "individuals; " + rule + " (pagmo takes the population from the caller)"};
}
template <class O>
OptionField<O> gen_field(std::size_t O::*member) {
  return {"gen", member,
          "generations of the run's one evolve() call; 0 = no limit, the budget or the algorithm's own test "
          "ends the run (pagmo's default 1 is meant for repeated island evolve() calls)",
          kUnlimitedCount};
}
template <class O>
OptionField<O> scheduled_gen_field(std::size_t O::*member, const std::string& schedule) {
  return {"gen", member,
          "generations; " + schedule +
              " over them; 0 = as many as the evaluation budget left at the start "
              "allows (pagmo's default is 1)",
          kUnlimitedCount};
}
template <class O>
OptionField<O> ftol_field(double O::*member) {
  return {"ftol", member, "stop when |f_best - f_worst| of the population < ftol; >= 0"};
}
template <class O>
OptionField<O> xtol_field(double O::*member, const std::string& what) {
  return {"xtol", member, "stop when " + what + " < xtol; >= 0"};
}
std::size_t log_rule(std::size_t n) {
  return std::max<std::size_t>(
      5, 4 + static_cast<std::size_t>(std::floor(3 * std::log(static_cast<double>(n)))));
}
std::size_t at_least(std::size_t v, std::size_t min) {
  return std::max(v, min);
}

// ---------------------------------------------------------------------------------------------------------
// The algorithms, alphabetically.

PagmoEntry bee_colony_entry() {
  using O = PagmoBeeColonyOptions;
  Def<O> d;
  d.name = "pagmo_bee_colony";
  d.summary =
      "pagmo bee_colony: artificial bee colony (D. Karaboga, B. Basturk, J. Global Optim. 39:459-471, 2007)";
  d.fields = {population_field<O>(&O::population, "food sources, >= 2"),
              gen_field<O>(&O::gen),
              {"limit", &O::limit, "trials without improvement before a food source is abandoned; >= 1"}};
  d.validate = [](const O& o, const Checker& c) {
    c.count("limit", o.limit, 1, std::numeric_limits<unsigned>::max());
  };
  d.population = [](const O& o, std::size_t) { return o.population; };
  d.min_population = [](const O&) { return std::size_t{2}; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::bee_colony(gen, u(o.limit), seed));
  };
  return entry(std::move(d));
}

PagmoEntry cmaes_entry() {
  using O = PagmoCmaesOptions;
  Def<O> d;
  d.name = "pagmo_cmaes";
  d.summary =
      "pagmo cmaes: covariance matrix adaptation evolution strategy (N. Hansen, 'The CMA evolution strategy: "
      "a comparing review', Towards a New Evolutionary Computation, Springer 2006)";
  d.fields = {
      population_field<O>(&O::population, "0 = 4 + floor(3 ln n), at least 5 (Hansen's default lambda)"),
      gen_field<O>(&O::gen),
      {"cc", &O::cc, "cumulation constant of C's evolution path, in [0, 1]; -1 = (4+mueff/n)/(n+4+2mueff/n)"},
      {"cs", &O::cs, "cumulation constant of the step-size path, in [0, 1]; -1 = (mueff+2)/(n+mueff+5)"},
      {"c1", &O::c1, "rank-one learning rate of C, in [0, 1]; -1 = 2/((n+1.3)^2+mueff)"},
      {"cmu", &O::cmu, "rank-mu learning rate of C, in [0, 1]; -1 = 2(mueff-2+1/mueff)/((n+2)^2+mueff)"},
      {"sigma0", &O::sigma0, "initial step size relative to each variable's box width; > 0"},
      ftol_field<O>(&O::ftol),
      xtol_field<O>(&O::xtol, "the last sampled step |sigma B D z|"),
      {"force_bounds", &O::force_bounds,
       "clip sampled points to the box (pagmo's default false; false here projects them for the evaluation "
       "only)"}};
  d.validate = [](const O& o, const Checker& c) {
    c.auto_or("cc", o.cc, 0, 1, false);
    c.auto_or("cs", o.cs, 0, 1, false);
    c.auto_or("c1", o.c1, 0, 1, false);
    c.auto_or("cmu", o.cmu, 0, 1, false);
    c.positive("sigma0", o.sigma0);
    c.at_least("ftol", o.ftol, 0);
    c.at_least("xtol", o.xtol, 0);
  };
  d.population = [](const O& o, std::size_t n) { return o.population > 0 ? o.population : log_rule(n); };
  d.min_population = [](const O&) { return std::size_t{5}; };
  d.stop = OwnStop::kTolerances;
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::cmaes(gen, o.cc, o.cs, o.c1, o.cmu, o.sigma0, o.ftol, o.xtol,
                                         /*memory=*/false, o.force_bounds, seed));
  };
  return entry(std::move(d));
}

PagmoEntry compass_search_entry() {
  using O = PagmoCompassSearchOptions;
  Def<O> d;
  d.name = "pagmo_compass_search";
  d.summary =
      "pagmo compass_search: compass (coordinate) search with step halving (T. G. Kolda, R. M. Lewis, "
      "V. Torczon, SIAM Review 45:385-482, 2003)";
  d.fields = {
      {"max_fevals", &O::max_fevals,
       "pagmo's own evaluation limit; 0 = none, the budget or the range test ends the run (pagmo's default "
       "1)",
       kUnlimitedCount},
      {"start_range", &O::start_range, "initial step as a fraction of each variable's box width, in (0, 1]"},
      {"stop_range", &O::stop_range, "stop when the step fraction falls below this, in (0, start_range)"},
      {"reduction_coeff", &O::reduction_coeff,
       "step reduction factor after a poll without improvement, in (0, 1)"}};
  d.validate = [](const O& o, const Checker& c) {
    c.fits_unsigned("max_fevals", o.max_fevals);
    c.open_closed("start_range", o.start_range, 0, 1);
    c.open("stop_range", o.stop_range, 0, o.start_range);
    c.open("reduction_coeff", o.reduction_coeff, 0, 1);
  };
  d.population = [](const O&, std::size_t) { return std::size_t{1}; };
  d.min_population = [](const O&) { return std::size_t{1}; };
  d.rule = GenerationRule::kNone;
  d.stop = OwnStop::kRange;
  d.make = [](const O& o, unsigned, unsigned, const pagmo::bfe&) {
    const unsigned max_fevals = o.max_fevals > 0 ? u(o.max_fevals) : std::numeric_limits<unsigned>::max();
    return pagmo::algorithm(
        pagmo::compass_search(max_fevals, o.start_range, o.stop_range, o.reduction_coeff));
  };
  return entry(std::move(d));
}

PagmoEntry de_entry() {
  using O = PagmoDeOptions;
  Def<O> d;
  d.name = "pagmo_de";
  d.summary = "pagmo de: differential evolution (R. Storn, K. Price, J. Global Optim. 11:341-359, 1997)";
  d.fields = {population_field<O>(&O::population, "0 = 10 n (Storn & Price 1997), at least 5"),
              gen_field<O>(&O::gen),
              {"F", &O::F, "weight of the difference vector, in [0, 1]"},
              {"CR", &O::CR, "crossover probability, in [0, 1]"},
              {"variant", &O::variant,
               "mutation variant 1..10: 1 best/1/exp, 2 rand/1/exp, 3 rand-to-best/1/exp, 4 best/2/exp, "
               "5 rand/2/exp, 6-10 the same with binomial crossover"},
              ftol_field<O>(&O::ftol),
              xtol_field<O>(&O::xtol, "the distance between the best and worst individuals")};
  d.validate = [](const O& o, const Checker& c) {
    c.closed("F", o.F, 0, 1);
    c.closed("CR", o.CR, 0, 1);
    c.count("variant", o.variant, 1, 10);
    c.at_least("ftol", o.ftol, 0);
    c.at_least("xtol", o.xtol, 0);
  };
  d.population = [](const O& o, std::size_t n) {
    return o.population > 0 ? o.population : at_least(10 * n, 5);
  };
  d.min_population = [](const O&) { return std::size_t{5}; };
  d.stop = OwnStop::kTolerances;
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::de(gen, o.F, o.CR, u(o.variant), o.ftol, o.xtol, seed));
  };
  return entry(std::move(d));
}

constexpr const char* kDeVariants18 =
    "1..18: 1-10 as for pagmo_de, 11-18 current-to-/rand-to-/best-based variants with binomial crossover "
    "(pagmo's sade.hpp lists them)";

PagmoEntry de1220_entry() {
  using O = PagmoDe1220Options;
  Def<O> d;
  d.name = "pagmo_de1220";
  d.summary =
      "pagmo de1220: pagmo's self-adaptive DE (pDE) adapting F, CR and the mutation variant (after J. Brest "
      "et al., IEEE Trans. Evol. Comput. 10:646-657, 2006)";
  d.fields = {
      population_field<O>(&O::population, "0 = 10 n, at least 7"),
      gen_field<O>(&O::gen),
      {"allowed_variants", &O::allowed_variants,
       std::string("mutation variants to adapt among, each in ") + kDeVariants18},
      {"variant_adptv", &O::variant_adptv, "self-adaptation of F and CR: 1 = jDE (Brest 2006), 2 = iDE"},
      ftol_field<O>(&O::ftol),
      xtol_field<O>(&O::xtol, "the distance between the best and worst individuals")};
  d.validate = [](const O& o, const Checker& c) {
    if (o.allowed_variants.empty()) c.fail("allowed_variants", "hold at least one variant", "[]");
    for (double v : o.allowed_variants)
      if (!(v >= 1 && v <= 18 && v == std::floor(v)))
        c.fail("allowed_variants", "hold integers in [1, 18]", format_number(v));
    c.count("variant_adptv", o.variant_adptv, 1, 2);
    c.at_least("ftol", o.ftol, 0);
    c.at_least("xtol", o.xtol, 0);
  };
  d.population = [](const O& o, std::size_t n) {
    return o.population > 0 ? o.population : at_least(10 * n, 7);
  };
  d.min_population = [](const O&) { return std::size_t{7}; };
  d.stop = OwnStop::kTolerances;
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    std::vector<unsigned> variants;
    for (double v : o.allowed_variants) variants.push_back(static_cast<unsigned>(v));
    return pagmo::algorithm(
        pagmo::de1220(gen, variants, u(o.variant_adptv), o.ftol, o.xtol, /*memory=*/false, seed));
  };
  return entry(std::move(d));
}

PagmoEntry gaco_entry() {
  using O = PagmoGacoOptions;
  Def<O> d;
  d.name = "pagmo_gaco";
  d.summary =
      "pagmo gaco: extended ant colony optimisation with a Gaussian-kernel solution archive (M. Schlueter, "
      "J. A. Egea, J. R. Banga, Comput. Oper. Res. 36:2217-2229, 2009)";
  d.fields = {
      population_field<O>(&O::population, "ants per generation; 0 = ker (pagmo needs population >= ker)"),
      gen_field<O>(&O::gen),
      {"ker", &O::ker, "solution archive (kernel) size; >= 1"},
      {"q", &O::q, "convergence speed: weight on the best archive solutions; >= 0"},
      {"oracle", &O::oracle, "oracle parameter of the penalty method (acts on constraints only)"},
      {"acc", &O::acc, "accuracy of the penalty method: minimum distance of penalty values; >= 0"},
      {"threshold", &O::threshold, "generation after which q is set to 0.01; in [1, gen]", kUnlimitedCount},
      {"n_gen_mark", &O::n_gen_mark, "generations over which the kernels' standard deviations shrink; >= 1"},
      {"impstop", &O::impstop, "stop after this many generations without improvement; >= 1", kUnlimitedCount},
      {"evalstop", &O::evalstop, "stop after this many evaluations without improvement; >= 1",
       kUnlimitedCount},
      {"focus", &O::focus, "extra greed towards the best solution when sampling; >= 0"}};
  d.validate = [](const O& o, const Checker& c) {
    c.count("ker", o.ker, 1, std::numeric_limits<unsigned>::max());
    c.at_least("q", o.q, 0);
    c.finite("oracle", o.oracle);
    c.at_least("acc", o.acc, 0);
    c.count("threshold", o.threshold, 1, std::numeric_limits<unsigned>::max());
    c.count("n_gen_mark", o.n_gen_mark, 1, std::numeric_limits<unsigned>::max());
    c.count("impstop", o.impstop, 1, std::numeric_limits<unsigned>::max());
    c.count("evalstop", o.evalstop, 1, std::numeric_limits<unsigned>::max());
    c.at_least("focus", o.focus, 0);
    if (o.gen > 0 && o.threshold > o.gen)
      c.fail("threshold", "be in [1, gen] = [1, " + std::to_string(o.gen) + "]", std::to_string(o.threshold));
  };
  d.population = [](const O& o, std::size_t) { return o.population > 0 ? o.population : o.ker; };
  d.min_population = [](const O& o) { return o.ker; };
  d.stop = OwnStop::kGacoTests;
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.bfe = true;
  d.check_generations = [](const O& o, unsigned gen, const Checker& c) {
    if (o.threshold > gen)
      c.fail("threshold", "be in [1, gen] = [1, " + std::to_string(gen) + "] (gen resolved from the budget)",
             std::to_string(o.threshold));
  };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe& bfe) {
    // pagmo's constructor insists on threshold <= gen; the one-generation probe uses threshold 1.
    pagmo::gaco a(gen, u(o.ker), o.q, o.oracle, o.acc, gen == 1 ? 1u : u(o.threshold), u(o.n_gen_mark),
                  u(o.impstop), u(o.evalstop), o.focus, /*memory=*/false, seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(std::move(a));
  };
  return entry(std::move(d));
}

PagmoEntry gwo_entry() {
  using O = PagmoGwoOptions;
  Def<O> d;
  d.name = "pagmo_gwo";
  d.summary =
      "pagmo gwo: grey wolf optimiser (S. Mirjalili, S. M. Mirjalili, A. Lewis, Adv. Eng. Softw. 69:46-61, "
      "2014)";
  d.fields = {population_field<O>(&O::population, "wolves, >= 3"),
              scheduled_gen_field<O>(&O::gen, "a falls linearly from 2 to 0")};
  d.validate = [](const O&, const Checker&) {};
  d.population = [](const O& o, std::size_t) { return o.population; };
  d.min_population = [](const O&) { return std::size_t{3}; };
  d.rule = GenerationRule::kFromBudget;
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.make = [](const O&, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::gwo(gen, seed));
  };
  return entry(std::move(d));
}

PagmoEntry ihs_entry() {
  using O = PagmoIhsOptions;
  Def<O> d;
  d.name = "pagmo_ihs";
  d.summary =
      "pagmo ihs: improved harmony search (M. Mahdavi, M. Fesanghary, E. Damangir, Appl. Math. Comput. "
      "188:1567-1579, 2007)";
  d.fields = {
      population_field<O>(&O::population, "harmony memory size, >= 1"),
      scheduled_gen_field<O>(&O::gen,
                             "improvisations, one evaluation each; the pitch rate and the bandwidth move"),
      {"phmcr", &O::phmcr, "probability of drawing a component from the memory, in [0, 1]"},
      {"ppar_min", &O::ppar_min, "pitch adjustment rate at the first improvisation, in [0, ppar_max]"},
      {"ppar_max", &O::ppar_max, "pitch adjustment rate at the last improvisation, in [ppar_min, 1]"},
      {"bw_min", &O::bw_min, "bandwidth at the last improvisation, in (0, bw_max]"},
      {"bw_max", &O::bw_max, "bandwidth at the first improvisation, > 0"}};
  d.validate = [](const O& o, const Checker& c) {
    c.closed("phmcr", o.phmcr, 0, 1);
    c.closed("ppar_max", o.ppar_max, 0, 1);
    c.closed("ppar_min", o.ppar_min, 0, o.ppar_max);
    c.positive("bw_max", o.bw_max);
    c.open_closed("bw_min", o.bw_min, 0, o.bw_max);
  };
  d.population = [](const O& o, std::size_t) { return o.population; };
  d.min_population = [](const O&) { return std::size_t{1}; };
  d.rule = GenerationRule::kFromBudget;
  d.per_generation = [](const O&, std::size_t) { return std::size_t{1}; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::ihs(gen, o.phmcr, o.ppar_min, o.ppar_max, o.bw_min, o.bw_max, seed));
  };
  return entry(std::move(d));
}

template <class O>
Def<O> pso_def(const std::string& name, const std::string& summary) {
  Def<O> d;
  d.name = name;
  d.summary = summary;
  d.fields = {
      population_field<O>(&O::population,
                          "swarm size; 0 = 10 + floor(2 sqrt(n)) (Clerc, SPSO 2007), at least 2"),
      gen_field<O>(&O::gen),
      {"omega", &O::omega, "inertia weight (variants 1-4) or constriction factor (5, 6), in [0, 1]"},
      {"eta1", &O::eta1, "acceleration towards the particle's own best, in [0, 4]"},
      {"eta2", &O::eta2, "acceleration towards the neighbourhood's best, in [0, 4]"},
      {"max_vel", &O::max_vel, "maximum velocity as a fraction of each variable's box width, in (0, 1]"},
      {"variant", &O::variant,
       "1..6: 1-4 inertia-weight variants, 5 canonical constriction PSO (Clerc & Kennedy 2002), 6 fully "
       "informed PSO (pagmo's pso.hpp lists them)"},
      {"neighb_type", &O::neighb_type,
       "swarm topology: 1 gbest, 2 lbest ring, 3 von Neumann, 4 adaptive random"},
      {"neighb_param", &O::neighb_param,
       "neighbourhood size: lbest neighbours (half on each side), adaptive-random links; >= 1"}};
  d.validate = [](const O& o, const Checker& c) {
    c.closed("omega", o.omega, 0, 1);
    c.closed("eta1", o.eta1, 0, 4);
    c.closed("eta2", o.eta2, 0, 4);
    c.open_closed("max_vel", o.max_vel, 0, 1);
    c.count("variant", o.variant, 1, 6);
    c.count("neighb_type", o.neighb_type, 1, 4);
    c.count("neighb_param", o.neighb_param, 1, std::numeric_limits<unsigned>::max());
  };
  d.population = [](const O& o, std::size_t n) {
    return o.population > 0
               ? o.population
               : 10 + static_cast<std::size_t>(std::floor(2 * std::sqrt(static_cast<double>(n))));
  };
  d.min_population = [](const O&) { return std::size_t{2}; };
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  return d;
}

PagmoEntry pso_entry() {
  using O = PagmoPsoOptions;
  Def<O> d =
      pso_def<O>("pagmo_pso",
                 "pagmo pso: particle swarm optimisation, particles moved and evaluated one by one (J. "
                 "Kennedy, R. Eberhart 1995; R. Poli, J. Kennedy, T. Blackwell, Swarm Intell. 1:33-57, "
                 "2007)");
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::pso(gen, o.omega, o.eta1, o.eta2, o.max_vel, u(o.variant),
                                       u(o.neighb_type), u(o.neighb_param), /*memory=*/false, seed));
  };
  return entry(std::move(d));
}

PagmoEntry pso_gen_entry() {
  using O = PagmoPsoGenOptions;
  Def<O> d =
      pso_def<O>("pagmo_pso_gen",
                 "pagmo pso_gen: generational particle swarm optimisation, the whole swarm moved, then "
                 "evaluated as one batch (Poli, Kennedy & Blackwell 2007)");
  d.bfe = true;
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe& bfe) {
    pagmo::pso_gen a(gen, o.omega, o.eta1, o.eta2, o.max_vel, u(o.variant), u(o.neighb_type),
                     u(o.neighb_param),
                     /*memory=*/false, seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(std::move(a));
  };
  return entry(std::move(d));
}

PagmoEntry sade_entry() {
  using O = PagmoSadeOptions;
  Def<O> d;
  d.name = "pagmo_sade";
  d.summary =
      "pagmo sade: self-adaptive differential evolution, jDE (J. Brest et al., IEEE Trans. Evol. Comput. "
      "10:646-657, 2006) or iDE (S. M. Elsayed, R. A. Sarker, D. L. Essam, CEC 2011)";
  d.fields = {population_field<O>(&O::population, "0 = 10 n, at least 7"),
              gen_field<O>(&O::gen),
              {"variant", &O::variant, std::string("mutation variant ") + kDeVariants18},
              {"variant_adptv", &O::variant_adptv, "self-adaptation of F and CR: 1 = jDE, 2 = iDE"},
              ftol_field<O>(&O::ftol),
              xtol_field<O>(&O::xtol, "the distance between the best and worst individuals")};
  d.validate = [](const O& o, const Checker& c) {
    c.count("variant", o.variant, 1, 18);
    c.count("variant_adptv", o.variant_adptv, 1, 2);
    c.at_least("ftol", o.ftol, 0);
    c.at_least("xtol", o.xtol, 0);
  };
  d.population = [](const O& o, std::size_t n) {
    return o.population > 0 ? o.population : at_least(10 * n, 7);
  };
  d.min_population = [](const O&) { return std::size_t{7}; };
  d.stop = OwnStop::kTolerances;
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(
        pagmo::sade(gen, u(o.variant), u(o.variant_adptv), o.ftol, o.xtol, /*memory=*/false, seed));
  };
  return entry(std::move(d));
}

PagmoEntry sea_entry() {
  using O = PagmoSeaOptions;
  Def<O> d;
  d.name = "pagmo_sea";
  d.summary =
      "pagmo sea: (N+1)-ES simple evolutionary algorithm, one mutated offspring of the best per generation "
      "replacing the worst (P. S. Oliveto, J. He, X. Yao, Int. J. Autom. Comput. 4:281-293, 2007)";
  d.fields = {population_field<O>(&O::population, ">= 1"),
              {"gen", &O::gen,
               "generations, one evaluation each; 0 = no limit, the budget ends the run (pagmo's default 1)",
               kUnlimitedCount}};
  d.validate = [](const O&, const Checker&) {};
  d.population = [](const O& o, std::size_t) { return o.population; };
  d.min_population = [](const O&) { return std::size_t{1}; };
  d.per_generation = [](const O&, std::size_t) { return std::size_t{1}; };
  d.make = [](const O&, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::sea(gen, seed));
  };
  return entry(std::move(d));
}

PagmoEntry sga_entry() {
  using O = PagmoSgaOptions;
  Def<O> d;
  d.name = "pagmo_sga";
  d.summary =
      "pagmo sga: simple genetic algorithm with elitist reinsertion (Oliveto, He & Yao 2007; SBX after K. "
      "Deb, R. B. Agrawal, Complex Syst. 9:115-148, 1995)";
  d.fields = {
      population_field<O>(&O::population, ">= 2, even for sbx crossover"),
      gen_field<O>(&O::gen),
      {"cr", &O::cr, "crossover probability, in [0, 1]"},
      {"eta_c", &O::eta_c, "distribution index of sbx crossover, in [1, 100]"},
      {"m", &O::m, "mutation probability per gene, in [0, 1]"},
      {"param_m", &O::param_m,
       "polynomial mutation: distribution index in [1, 100]; gaussian, uniform: width as a fraction of "
       "the box, in [0, 1]"},
      {"param_s", &O::param_s, "tournament size, or individuals kept by truncated selection; >= 1"},
      {"crossover", &O::crossover, "exponential, binomial, single or sbx"},
      {"mutation", &O::mutation, "polynomial, gaussian or uniform"},
      {"selection", &O::selection, "tournament or truncated"}};
  d.validate = [](const O& o, const Checker& c) {
    c.closed("cr", o.cr, 0, 1);
    c.closed("eta_c", o.eta_c, 1, 100);
    c.closed("m", o.m, 0, 1);
    c.one_of("crossover", o.crossover, {"exponential", "binomial", "single", "sbx"});
    c.one_of("mutation", o.mutation, {"polynomial", "gaussian", "uniform"});
    c.one_of("selection", o.selection, {"tournament", "truncated"});
    if (o.mutation == "polynomial")
      c.closed("param_m", o.param_m, 1, 100);
    else
      c.closed("param_m", o.param_m, 0, 1);
    c.count("param_s", o.param_s, 1, std::numeric_limits<unsigned>::max());
    if (o.population > 0 && o.param_s >= o.population)
      c.fail("param_s", "be smaller than the population " + std::to_string(o.population),
             std::to_string(o.param_s));
    if (o.crossover == "sbx" && o.population % 2 != 0)
      c.fail("population", "be even for sbx crossover", std::to_string(o.population));
  };
  d.population = [](const O& o, std::size_t) { return o.population; };
  d.min_population = [](const O&) { return std::size_t{2}; };
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::sga(gen, o.cr, o.eta_c, o.m, o.param_m, u(o.param_s), o.crossover,
                                       o.mutation, o.selection, seed));
  };
  return entry(std::move(d));
}

PagmoEntry simulated_annealing_entry() {
  using O = PagmoSimulatedAnnealingOptions;
  Def<O> d;
  d.name = "pagmo_simulated_annealing";
  d.summary =
      "pagmo simulated_annealing: Corana's adaptive-step simulated annealing (A. Corana et al., ACM TOMS "
      "13:262-280, 1987)";
  d.fields = {
      {"Ts", &O::Ts, "starting temperature, > 0"},
      {"Tf", &O::Tf, "final temperature, in (0, Ts)"},
      {"n_T_adj", &O::n_T_adj, "temperature adjustments (geometric from Ts to Tf); >= 1"},
      {"n_range_adj", &O::n_range_adj, "step-range adjustments per temperature; >= 1"},
      {"bin_size", &O::bin_size, "moves per variable between range adjustments; >= 1"},
      {"start_range", &O::start_range, "initial step range as a fraction of the box width, in (0, 1]"}};
  d.validate = [](const O& o, const Checker& c) {
    c.positive("Ts", o.Ts);
    c.open("Tf", o.Tf, 0, o.Ts);
    c.count("n_T_adj", o.n_T_adj, 1, std::numeric_limits<unsigned>::max());
    c.count("n_range_adj", o.n_range_adj, 1, std::numeric_limits<unsigned>::max());
    c.count("bin_size", o.bin_size, 1, std::numeric_limits<unsigned>::max());
    c.open_closed("start_range", o.start_range, 0, 1);
  };
  d.population = [](const O&, std::size_t) { return std::size_t{1}; };
  d.min_population = [](const O&) { return std::size_t{1}; };
  d.rule = GenerationRule::kNone;
  d.stop = OwnStop::kSchedule;
  d.make = [](const O& o, unsigned, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::simulated_annealing(o.Ts, o.Tf, u(o.n_T_adj), u(o.n_range_adj),
                                                       u(o.bin_size), o.start_range, seed));
  };
  return entry(std::move(d));
}

PagmoEntry xnes_entry() {
  using O = PagmoXnesOptions;
  Def<O> d;
  d.name = "pagmo_xnes";
  d.summary =
      "pagmo xnes: exponential natural evolution strategy (T. Glasmachers, T. Schaul, Y. Sun, D. Wierstra, "
      "J. Schmidhuber, GECCO 2010)";
  d.fields = {
      population_field<O>(&O::population, "0 = 4 + floor(3 ln n), at least 5"),
      gen_field<O>(&O::gen),
      {"eta_mu", &O::eta_mu, "learning rate of the mean, in (0, 1]; -1 = 1"},
      {"eta_sigma", &O::eta_sigma, "learning rate of the step size, in (0, 1]; -1 = 0.6(3+ln n)/(n sqrt(n))"},
      {"eta_b", &O::eta_b, "learning rate of the shape matrix, in (0, 1]; -1 = 0.6(3+ln n)/(n sqrt(n))"},
      {"sigma0", &O::sigma0, "initial step relative to each variable's box width, in (0, 1]; -1 = 0.5"},
      ftol_field<O>(&O::ftol),
      xtol_field<O>(&O::xtol, "the last sampled step"),
      {"force_bounds", &O::force_bounds,
       "clip sampled points to the box (pagmo's default false; false here projects them for the evaluation "
       "only)"}};
  d.validate = [](const O& o, const Checker& c) {
    c.auto_or("eta_mu", o.eta_mu, 0, 1, true);
    c.auto_or("eta_sigma", o.eta_sigma, 0, 1, true);
    c.auto_or("eta_b", o.eta_b, 0, 1, true);
    c.auto_or("sigma0", o.sigma0, 0, 1, true);
    c.at_least("ftol", o.ftol, 0);
    c.at_least("xtol", o.xtol, 0);
  };
  d.population = [](const O& o, std::size_t n) { return o.population > 0 ? o.population : log_rule(n); };
  d.min_population = [](const O&) { return std::size_t{5}; };
  d.stop = OwnStop::kTolerances;
  d.per_generation = [](const O&, std::size_t pop) { return pop; };
  d.make = [](const O& o, unsigned gen, unsigned seed, const pagmo::bfe&) {
    return pagmo::algorithm(pagmo::xnes(gen, o.eta_mu, o.eta_sigma, o.eta_b, o.sigma0, o.ftol, o.xtol,
                                        /*memory=*/false, o.force_bounds, seed));
  };
  return entry(std::move(d));
}

}  // namespace

std::vector<PagmoEntry> pagmo_entries() {
  return {bee_colony_entry(),
          cmaes_entry(),
          compass_search_entry(),
          de_entry(),
          de1220_entry(),
          gaco_entry(),
          gwo_entry(),
          ihs_entry(),
          pso_entry(),
          pso_gen_entry(),
          sade_entry(),
          sea_entry(),
          sga_entry(),
          simulated_annealing_entry(),
          xnes_entry()};
}

}  // namespace tmdopt::optim::pagmo_detail
