#include "optim/nlopt_optimizer.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "optim/harness.hpp"
#include "optim/registry.hpp"

namespace tmdopt::optim {

// ---------------------------------------------------------------------------------------------------------
// Options

namespace {

void require_tolerance(const std::string& owner, const char* key, double v) {
  if (!std::isfinite(v) || v < 0)
    throw InvalidOption(owner + ": option '" + key + "' must be finite and >= 0, got " + format_number(v));
}

}  // namespace

void NloptOptions::validate(const std::string& owner) const {
  require_tolerance(owner, "xtol_rel", xtol_rel);
  require_tolerance(owner, "xtol_abs", xtol_abs);
  require_tolerance(owner, "ftol_rel", ftol_rel);
  require_tolerance(owner, "ftol_abs", ftol_abs);
  // nlopt_set_maxeval and nlopt_set_population take int / unsigned (and MLSL casts the population to int).
  if (maxeval > static_cast<std::size_t>(INT_MAX))
    throw InvalidOption(owner + ": option 'maxeval' must be <= " + std::to_string(INT_MAX) + ", got " +
                        std::to_string(maxeval));
  if (population > static_cast<std::size_t>(INT_MAX))
    throw InvalidOption(owner + ": option 'population' must be <= " + std::to_string(INT_MAX) + ", got " +
                        std::to_string(population));
  // BOBYQA needs the box to be at least twice the initial step wide in every variable, hence 0.5.
  if (!std::isfinite(initial_step) || initial_step < 0 || initial_step > 0.5)
    throw InvalidOption(owner + ": option 'initial_step' must be 0 (NLopt's default) or in (0, 0.5], got " +
                        format_number(initial_step));
  const NloptAlgorithm* l = find_nlopt_algorithm(local);
  if (l == nullptr || !l->local)
    throw InvalidOption(owner + ": option 'local' must be one of " + nlopt_local_algorithm_names() +
                        ", got '" + local + "'");
}

OptionTable<NloptOptions> nlopt_option_table(const NloptAlgorithm& algorithm) {
  using O = NloptOptions;
  std::vector<OptionField<O>> fields;
  if (algorithm.uses_tolerances) {
    const std::string scope = algorithm.needs_local ? " (each local search)" : "";
    fields.push_back(
        {"xtol_rel", &O::xtol_rel,
         "stop when a step changes every x[i] by < xtol_rel*|x[i]|" + scope + "; >= 0, 0 = off"});
    fields.push_back(
        {"xtol_abs", &O::xtol_abs,
         "stop when a step changes every x[i] by < xtol_abs (problem units)" + scope + "; >= 0, 0 = off"});
    fields.push_back({"ftol_rel", &O::ftol_rel,
                      "stop when a step changes f by < ftol_rel*|f|" + scope + "; >= 0, 0 = off"});
    fields.push_back(
        {"ftol_abs", &O::ftol_abs, "stop when a step changes f by < ftol_abs" + scope + "; >= 0, 0 = off"});
  }
  fields.push_back({"maxeval", &O::maxeval,
                    "NLopt's own evaluation limit (termination max_iterations); 0 = none, the harness budget "
                    "stops the run",
                    kUnlimitedCount});
  if (algorithm.local || algorithm.needs_local)
    fields.push_back({"initial_step", &O::initial_step,
                      "initial step as a fraction of each variable's box width, in (0, 0.5]; 0 = NLopt's "
                      "default (a quarter of the width, shrunk near a bound)"});
  if (algorithm.uses_population)
    fields.push_back({"population", &O::population,
                      "population (MLSL: points sampled per iteration); 0 = NLopt's default (CRS2 10(n+1), "
                      "ISRES 20(n+1), ESCH 40, MLSL 4)"});
  if (algorithm.needs_local)
    fields.push_back(
        {"local", &O::local, "local optimiser of each search: " + nlopt_local_algorithm_names()});
  return OptionTable<NloptOptions>("nlopt_" + algorithm.name, std::move(fields));
}

// ---------------------------------------------------------------------------------------------------------
// Return codes → StopInfo

namespace {

std::string after(std::uint64_t evaluations) {
  return " after " + std::to_string(evaluations) + (evaluations == 1 ? " evaluation" : " evaluations");
}

// "xtol_rel 1e-08" / "xtol_rel 1e-08 / xtol_abs 1e-06" (only the tolerances that are on).
std::string tolerance_text(const char* rel_name, double rel, const char* abs_name, double abs) {
  std::string s;
  if (rel > 0) s += std::string(rel_name) + " " + format_number(rel);
  if (abs > 0) s += (s.empty() ? "" : " / ") + std::string(abs_name) + " " + format_number(abs);
  return s.empty() ? std::string(rel_name).substr(0, 4) + " (NLopt's internal tolerance)" : s;
}

std::string code_name(nlopt_result code) {
  const char* s = nlopt_result_to_string(code);
  return s != nullptr ? std::string("NLOPT_") + s : "NLopt code " + std::to_string(static_cast<int>(code));
}

}  // namespace

StopInfo nlopt_stop_info(nlopt_result code, const NloptOptions& o, std::uint64_t evaluations,
                         const std::string& nlopt_message) {
  const std::string detail = nlopt_message.empty() ? "" : ": " + nlopt_message;
  switch (code) {
    case NLOPT_SUCCESS:
      return {Termination::kConverged, "NLopt reported success" + after(evaluations)};
    case NLOPT_STOPVAL_REACHED:
      return {Termination::kConverged, "NLopt stopval reached" + after(evaluations)};
    case NLOPT_FTOL_REACHED:
      return {Termination::kConverged, tolerance_text("ftol_rel", o.ftol_rel, "ftol_abs", o.ftol_abs) +
                                           " reached" + after(evaluations)};
    case NLOPT_XTOL_REACHED:
      return {Termination::kConverged, tolerance_text("xtol_rel", o.xtol_rel, "xtol_abs", o.xtol_abs) +
                                           " reached" + after(evaluations)};
    case NLOPT_MAXEVAL_REACHED:
      return {Termination::kMaxIterations,
              "NLopt maxeval " + std::to_string(o.maxeval) + " reached" + after(evaluations)};
    case NLOPT_MAXTIME_REACHED:  // tmdopt never sets NLopt's maxtime: the harness owns wall time
      return {Termination::kMaxWallTime, "NLopt maxtime reached" + after(evaluations)};
    case NLOPT_ROUNDOFF_LIMITED:
      return {Termination::kStalled, "NLopt: progress limited by roundoff" + after(evaluations) + detail};
    case NLOPT_FORCED_STOP:
      return {Termination::kFailed, "NLopt forced stop without a recorded cause" + after(evaluations)};
    default:
      return {Termination::kFailed, code_name(code) + detail + after(evaluations)};
  }
}

// ---------------------------------------------------------------------------------------------------------
// The callback

namespace {

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using OptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

/// Everything the C callback touches, owned by one run() call (no globals).
struct CallbackContext {
  Harness* harness = nullptr;
  nlopt_opt opt = nullptr;  ///< the top-level NLopt object: force_stop propagates to MLSL's local one
  const Bounds* bounds = nullptr;
  Point x;                          ///< the point handed to the harness (sized once, reused)
  std::exception_ptr error;         ///< first exception caught; once set, nothing more is evaluated
  std::uint64_t calls = 0;          ///< calls the harness answered with a value
  bool finite_failures = false;     ///< hand NLopt a finite penalty instead of +inf for a failed evaluation
  double best_finite = HUGE_VAL;    ///< best finite value so far
  double worst_finite = -HUGE_VAL;  ///< worst finite value so far
};

// The value a model method sees for a failed evaluation: the worst finite value so far plus the spread
// of the finite values (max(|worst|, 1) while they are all equal), i.e. clearly worse than anything seen,
// in the problem's own scale, and finite so that the interpolation model stays finite.
double failure_penalty(const CallbackContext& ctx) {
  double spread = ctx.worst_finite - ctx.best_finite;
  if (!(spread > 0)) spread = std::max(std::abs(ctx.worst_finite), 1.0);
  return ctx.worst_finite + spread;
}

// The value handed back once the run is stopping (budget or target reached, an error): NLopt discards it
// (nlopt_optimize returns NLOPT_FORCED_STOP), but some methods compute with it before they test the stop
// flag. NEWUOA_BOUND puts it into its quadratic model and solves the next trust-region step with MMA on a
// fresh nlopt_opt of its own (newuoa.c, trsapp/bigden: nlopt_create(NLOPT_LD_MMA)), which neither
// nlopt_force_stop nor maxtime reaches; with +inf the model turns NaN and MMA's dual loop never ends
// (mma.c: inner_done = dd.gval >= fcur is false for NaN; NLopt issue #117) and never calls the objective
// again. Found on bbob f1, D = 2, instance 4: evaluation 6 hits the target, +inf went back, NLopt 2.7.1
// spun forever. A finite value (the best one seen) keeps every method's arithmetic finite.
double stopping_value(const CallbackContext& ctx) {
  const double best = ctx.harness->best_f();  // includes the evaluation that triggered the stop
  if (std::isfinite(best)) return best;
  return std::isfinite(ctx.best_finite) ? ctx.best_finite : 0.0;
}

// NLopt's objective (nlopt_func). noexcept and catching everything: no exception may unwind through
// NLopt's C frames (NLopt reference, "Forced termination": call nlopt_force_stop from the objective and
// return; nlopt_optimize then returns NLOPT_FORCED_STOP).
double nlopt_objective(unsigned n, const double* x, double* gradient, void* data) noexcept {
  auto& ctx = *static_cast<CallbackContext*>(data);
  if (ctx.error) return stopping_value(ctx);  // stopping: NLopt may call again before it checks the flag
  try {
    if (gradient != nullptr)
      throw std::logic_error("NLopt asked for a gradient; only derivative-free algorithms are registered");
    if (n != ctx.x.size())
      throw std::logic_error("NLopt called the objective with dimension " + std::to_string(n) +
                             ", expected " + std::to_string(ctx.x.size()));
    // NLopt's methods keep inside the box up to rounding (COBYLA treats bounds as constraints); project
    // onto the box so that the problem never sees an out-of-box point. NaN passes through unchanged and
    // the harness rejects it (InvalidInput → kFailed).
    for (unsigned i = 0; i < n; ++i)
      ctx.x[i] = std::isnan(x[i]) ? x[i] : std::clamp(x[i], ctx.bounds->lower[i], ctx.bounds->upper[i]);
    // +inf for a failed evaluation; throws BudgetExhausted at the limit.
    const double f = ctx.harness->evaluate(ctx.x);
    ++ctx.calls;
    if (std::isfinite(f)) {
      ctx.best_finite = std::min(ctx.best_finite, f);
      ctx.worst_finite = std::max(ctx.worst_finite, f);
      return f;
    }
    if (!ctx.finite_failures) return f;
    if (!std::isfinite(ctx.worst_finite))
      throw std::runtime_error("evaluation " + std::to_string(ctx.calls - 1) +
                               " failed before any finite value was seen; this method's interpolation "
                               "model needs a finite value to start from");
    return failure_penalty(ctx);
  } catch (...) {
    ctx.error = std::current_exception();
    nlopt_force_stop(ctx.opt);
    return stopping_value(ctx);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// The optimiser

NloptOptimizer::NloptOptimizer(const NloptAlgorithm& algorithm, NloptOptions options)
    : algorithm_(algorithm), options_(std::move(options)) {
  options_.validate(owner());
}

std::string NloptOptimizer::spec() const {
  Spec s;
  s.name = owner();
  s.params = options_json();
  return s.to_string();
}

nlohmann::json NloptOptimizer::options_json() const {
  return nlopt_option_table(algorithm_).to_json(options_);
}

void NloptOptimizer::initialize(const ProblemInfo& info) {
  info.bounds.validate(owner() + ": problem bounds");
  const std::size_t n = info.bounds.dimension();
  if (info.dimension != n)
    throw InvalidInput(owner() + ": problem dimension " + std::to_string(info.dimension) +
                       " but bounds have " + std::to_string(n) + " entries");
  if (n < algorithm_.min_dimension)
    throw InvalidOption(owner() + ": needs a problem of dimension >= " +
                        std::to_string(algorithm_.min_dimension) + ", got " + std::to_string(n));
  if (algorithm_.needs_local) {
    const NloptAlgorithm& l = *find_nlopt_algorithm(options_.local);
    if (n < l.min_dimension)
      throw InvalidOption(owner() + ": option 'local' = '" + l.name + "' needs a problem of dimension >= " +
                          std::to_string(l.min_dimension) + ", got " + std::to_string(n));
  }
  // CRS2 keeps a population of at least n+1 points (crs.c rejects fewer).
  if (algorithm_.id == NLOPT_GN_CRS2_LM && options_.population > 0 && options_.population < n + 1)
    throw InvalidOption(owner() + ": option 'population' must be >= dimension + 1 = " +
                        std::to_string(n + 1) + ", got " + std::to_string(options_.population));
  if (info.start) {
    if (info.start->size() != n)
      throw InvalidInput(owner() + ": start point has " + std::to_string(info.start->size()) +
                         " coordinates, the problem has " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
      if (!(info.start->at(i) >= info.bounds.lower[i] && info.start->at(i) <= info.bounds.upper[i]))
        throw InvalidInput(owner() + ": start point x[" + std::to_string(i) +
                           "] = " + format_number(info.start->at(i)) + " lies outside the box [" +
                           format_number(info.bounds.lower[i]) + ", " + format_number(info.bounds.upper[i]) +
                           "] (NLopt requires x0 inside the bounds)");
    start_ = *info.start;
  } else {
    start_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) start_[i] = 0.5 * (info.bounds.lower[i] + info.bounds.upper[i]);
  }
  info_ = info;
  clear_stop();
  calls_ = 0;
}

std::string NloptOptimizer::no_ask_tell() const {
  return owner() + ": nlopt_* optimisers run through run(); ask/tell is not available";
}

namespace {

// NLopt's default population for each population method (read off crs.c, isres.c, esch.c, mlsl.c of
// NLopt 2.7), resolved here so that it is always set explicitly.
unsigned default_population(nlopt_algorithm id, std::size_t n) {
  switch (id) {
    case NLOPT_GN_CRS2_LM:
      return static_cast<unsigned>(10 * (n + 1));
    case NLOPT_GN_ISRES:
      return static_cast<unsigned>(20 * (n + 1));
    case NLOPT_GN_ESCH:
      return 40;
    case NLOPT_G_MLSL:
    case NLOPT_G_MLSL_LDS:
      return 4;
    default:
      return 0;
  }
}

void check(nlopt_result code, nlopt_opt opt, const std::string& owner, const std::string& what) {
  if (code >= 0) return;
  const char* msg = nlopt_get_errmsg(opt);
  throw InvalidOption(owner + ": NLopt rejected " + what + " (" + code_name(code) +
                      (msg ? std::string(": ") + msg : "") + ")");
}

void set_tolerances(nlopt_opt opt, const NloptOptions& o, const std::string& owner) {
  check(nlopt_set_xtol_rel(opt, o.xtol_rel), opt, owner, "xtol_rel");
  check(nlopt_set_xtol_abs1(opt, o.xtol_abs), opt, owner, "xtol_abs");
  check(nlopt_set_ftol_rel(opt, o.ftol_rel), opt, owner, "ftol_rel");
  check(nlopt_set_ftol_abs(opt, o.ftol_abs), opt, owner, "ftol_abs");
}

}  // namespace

std::size_t NloptOptimizer::population_size(const ProblemInfo& info) const {
  if (!algorithm_.uses_population) return 0;
  return options_.population > 0 ? options_.population
                                 : default_population(algorithm_.id, info.bounds.dimension());
}

StopInfo NloptOptimizer::run(Harness& harness, const ProblemInfo& info) {
  initialize(info);
  const std::size_t n = info_.bounds.dimension();
  const NloptOptions& o = options_;

  // Refuse a run that nothing would end: global methods stop only on a budget in practice (ESCH, ISRES
  // and MLSL have no convergence test; DIRECT's xtol on rectangle sizes takes astronomically long).
  const Budget& budget = harness.options().budget;
  const bool harness_bounded = budget.max_evaluations > 0 || std::isfinite(budget.max_wall_time_s);
  const bool tolerances_on = o.xtol_rel > 0 || o.xtol_abs > 0 || o.ftol_rel > 0 || o.ftol_abs > 0;
  if (!harness_bounded && o.maxeval == 0 && !(algorithm_.local && tolerances_on))
    throw InvalidOption(
        owner() +
        ": nothing would end this run: set option 'maxeval' or give the harness an "
        "evaluation or wall-time budget" +
        (algorithm_.local ? " (all tolerances are 0)" : " (a global method stops on a budget)"));

  OptHandle opt(nlopt_create(algorithm_.id, static_cast<unsigned>(n)));
  if (!opt) throw std::runtime_error(owner() + ": nlopt_create failed");
  const std::string who = owner();
  check(nlopt_set_lower_bounds(opt.get(), info_.bounds.lower.data()), opt.get(), who, "the lower bounds");
  check(nlopt_set_upper_bounds(opt.get(), info_.bounds.upper.data()), opt.get(), who, "the upper bounds");

  CallbackContext ctx;
  ctx.harness = &harness;
  ctx.opt = opt.get();
  ctx.bounds = &info_.bounds;
  ctx.x.assign(n, 0.0);
  ctx.finite_failures = algorithm_.needs_finite_values ||
                        (algorithm_.needs_local && find_nlopt_algorithm(o.local)->needs_finite_values);
  check(nlopt_set_min_objective(opt.get(), nlopt_objective, &ctx), opt.get(), who, "the objective");

  set_tolerances(opt.get(), o, who);
  check(nlopt_set_maxeval(opt.get(), static_cast<int>(o.maxeval)), opt.get(), who, "maxeval");
  Point dx;
  if (o.initial_step > 0) {
    dx.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      dx[i] = o.initial_step * (info_.bounds.upper[i] - info_.bounds.lower[i]);
    check(nlopt_set_initial_step(opt.get(), dx.data()), opt.get(), who, "initial_step");
  }
  if (algorithm_.uses_population) {
    const unsigned pop =
        o.population > 0 ? static_cast<unsigned>(o.population) : default_population(algorithm_.id, n);
    check(nlopt_set_population(opt.get(), pop), opt.get(), who, "population");
  }
  if (algorithm_.needs_local) {
    // MLSL runs a copy of this optimiser for each local search, with these tolerances, limited to the
    // evaluations left (mlsl.c, nlopt_optimize_limited); NLopt copies it in nlopt_set_local_optimizer.
    const NloptAlgorithm& l = *find_nlopt_algorithm(o.local);
    OptHandle local(nlopt_create(l.id, static_cast<unsigned>(n)));
    if (!local) throw std::runtime_error(owner() + ": nlopt_create failed for the local optimiser");
    set_tolerances(local.get(), o, who + " (local " + l.name + ")");
    if (!dx.empty())
      check(nlopt_set_initial_step(local.get(), dx.data()), local.get(), who, "the local initial_step");
    check(nlopt_set_local_optimizer(opt.get(), local.get()), opt.get(), who, "the local optimiser");
  }

  Point x = start_;
  double f = HUGE_VAL;
  nlopt_srand(static_cast<unsigned long>(info_.seed));  // NLopt's RNG is global: seed right before the run
  const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);
  calls_ = ctx.calls;

  if (ctx.error) {
    try {
      std::rethrow_exception(ctx.error);
    } catch (const BudgetExhausted& e) {
      finish({e.reason(), e.what()});
      throw;  // the driver records the budget stop
    } catch (const std::exception& e) {
      return finish(
          {Termination::kFailed, who + ": " + e.what() + " (stopped" + after(harness.evaluations()) + ")"});
    } catch (...) {
      return finish({Termination::kFailed, who + ": unknown exception in the objective (stopped" +
                                               after(harness.evaluations()) + ")"});
    }
  }
  const char* msg = nlopt_get_errmsg(opt.get());
  return finish(nlopt_stop_info(code, o, harness.evaluations(), msg != nullptr ? msg : ""));
}

// ---------------------------------------------------------------------------------------------------------
// Registration

void add_nlopt_entries(Registry<Optimizer>& registry) {
  for (const NloptAlgorithm& a : nlopt_algorithms()) {
    OptionTable<NloptOptions> table = nlopt_option_table(a);
    RegistryEntry<Optimizer> e;
    e.name = "nlopt_" + a.name;
    e.summary = a.summary;
    e.options = table.describe();
    e.make = [&a, table](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
      NloptOptions o;
      table.apply(params, o);
      return std::make_unique<NloptOptimizer>(a, std::move(o));
    };
    registry.add(std::move(e));
  }
}

}  // namespace tmdopt::optim
