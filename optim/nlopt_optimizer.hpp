#pragma once
// NLopt's derivative-free algorithms as tmdopt optimisers `nlopt_<algorithm>` (S. G. Johnson, "The NLopt
// nonlinear-optimization package", https://github.com/stevengj/nlopt, C API reference "NLopt Reference").
//
// NLopt is callback-driven, so NloptOptimizer overrides Optimizer::run() and routes every objective call
// through Harness::evaluate(): the harness counts, traces, caches and enforces the budget exactly as for
// the ask-tell optimisers. The callback is a C function pointer, so no exception may cross it (unwinding
// through C frames is undefined behaviour and would leak NLopt's allocations). The callback catches
// everything, stores it as a std::exception_ptr, calls nlopt_force_stop (which NLopt propagates to MLSL's
// local optimiser through force_stop_child) and returns +inf; after nlopt_optimize returns, run() rethrows a
// stored BudgetExhausted, so that the driver records the budget stop, and turns any other stored error into
// a StopInfo of kind kFailed carrying the message. This is the scheme of NLopt's own C++ wrapper
// (src/api/nlopt-in.hpp, `myfunc`), written here for the C API.
//
// Failed evaluations (the problem threw or returned NaN/inf) are recorded by the harness as +inf, and
// NLopt sees +inf, except Powell's model methods (BOBYQA, COBYLA, NEWUOA_BOUND, also as MLSL's local
// method): they interpolate the values and cannot digest +inf (with NLopt 2.7.1 NEWUOA_BOUND then loops
// forever without calling the objective and COBYLA proposes NaN points), so they see a finite penalty,
// the worst finite value so far plus the spread of the finite values. If the very first evaluation of such
// a method fails there is nothing to build on and the run ends as kFailed, saying so.
//
// Ask/tell: NLopt owns its loop, so ask() and tell() are not available; they throw std::logic_error.
// initialize() is real (it validates the options against the problem and resets the state) and done(),
// stop_info() and iterations() report the last run().
//
// Randomness: NLopt's random-number generator is library-global state, seeded only through nlopt_srand.
// run() calls nlopt_srand(ProblemInfo::seed) immediately before nlopt_optimize, so a stochastic NLopt
// algorithm (PRAXIS, DIRECT_L_RAND, CRS2, MLSL, ISRES, ESCH) gives the same trace for the same seed provided
// no other NLopt run draws from that generator meanwhile. Debian's NLopt 2.7.1 keeps the generator in
// thread-local storage (libnlopt.so.0 has a TLS segment; test ConcurrentRunsOnTwoThreadsAreIndependent),
// so concurrent runs on different threads do not disturb each other; with an NLopt built without
// thread-local storage they do, and NLopt runs must then be sequential to be reproducible.
// The population is always set explicitly (option `population`, or NLopt's documented default resolved
// here), so NLopt's deprecated global population setting never applies.

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlopt.h>
#include <nlohmann/json.hpp>

#include "optim/loop_owning_optimizer.hpp"
#include "optim/nlopt_algorithms.hpp"
#include "optim/options.hpp"

namespace tmdopt::optim {

template <class T>
class Registry;

/// Options shared by every nlopt_* optimiser. Each algorithm lists only the options it uses (an option an
/// algorithm ignores is rejected as unknown); see nlopt_option_table().
struct NloptOptions {
  /// Stop when a step changes every x[i] by less than xtol_rel * |x[i]| (NLopt's xtol_rel). 0 = off.
  double xtol_rel = 1e-8;
  /// Stop when an x step changes every x[i] by less than this, in the problem's units (xtol_abs). 0 = off.
  double xtol_abs = 0.0;
  /// Stop when a step changes f by less than ftol_rel * |f| (NLopt's ftol_rel). 0 = off.
  double ftol_rel = 0.0;
  /// Stop when a step changes f by less than this (NLopt's ftol_abs). 0 = off.
  double ftol_abs = 0.0;
  /// NLopt's own evaluation limit (termination max_iterations). 0 = none: the harness budget stops the run.
  std::size_t maxeval = 0;
  /// Initial step per variable as a fraction of the box width, in (0, 0.5]. 0 = NLopt's default step
  /// (a quarter of the box width, shrunk near a bound). Used by local methods and MLSL's local searches.
  double initial_step = 0.0;
  /// Population (CRS2, ISRES, ESCH parents; MLSL points sampled per iteration). 0 = NLopt's default:
  /// CRS2 10(n+1), ISRES 20(n+1), ESCH 40, MLSL 4.
  std::size_t population = 0;
  /// MLSL's local optimiser, by name: bobyqa, cobyla, newuoa_bound, neldermead, sbplx or praxis. It uses
  /// the tolerances above for each local search; MLSL itself stops only on a budget.
  std::string local = "bobyqa";

  /// Throws InvalidOption naming the option, its value and the bound broken ("nlopt_bobyqa: option
  /// 'xtol_rel' must be finite and >= 0, got -1").
  void validate(const std::string& owner) const;
};

/// The option table of one algorithm: the tolerances (unless it ignores them), maxeval, initial_step for
/// local methods and MLSL, population for population methods, local for MLSL.
OptionTable<NloptOptions> nlopt_option_table(const NloptAlgorithm& algorithm);

/// The StopInfo for an NLopt return code (other than a forced stop caused by the harness, which run()
/// rethrows as BudgetExhausted). Exposed for tests. `evaluations` is the harness count after the run and
/// `nlopt_message` NLopt's error message (nlopt_get_errmsg), possibly empty.
StopInfo nlopt_stop_info(nlopt_result code, const NloptOptions& options, std::uint64_t evaluations,
                         const std::string& nlopt_message);

/// Any NLopt algorithm of the table behind the optimiser contract (NLopt owns its loop: no ask/tell).
class NloptOptimizer : public LoopOwningOptimizer {
 public:
  /// Validates `options` (InvalidOption). The table entry must outlive the optimiser (entries of
  /// nlopt_algorithms() live for the program).
  NloptOptimizer(const NloptAlgorithm& algorithm, NloptOptions options);

  std::string spec() const override;
  nlohmann::json options_json() const override;

  /// Checks the problem shape against the algorithm (dimension, population, start point) and resets.
  void initialize(const ProblemInfo& info) override;
  /// NLopt exposes no iteration count; this is the number of objective calls of the last run
  /// that the harness answered (so it equals the run's evaluations).
  std::uint64_t iterations() const override { return calls_; }
  /// CRS2, ISRES, ESCH, MLSL: the `population` option with NLopt's default resolved; 0 for the others.
  std::size_t population_size(const ProblemInfo& info) const override;

  /// Runs NLopt to its own stop or the harness's budget. Throws InvalidOption before evaluating anything
  /// when nothing would end the run (a global method, or all tolerances 0, with neither maxeval nor a
  /// harness evaluation or wall-time budget).
  StopInfo run(Harness& harness, const ProblemInfo& info) override;

  const NloptAlgorithm& algorithm() const { return algorithm_; }
  const NloptOptions& options() const { return options_; }

 private:
  std::string owner() const { return "nlopt_" + algorithm_.name; }
  std::string no_ask_tell() const override;
  const NloptAlgorithm& algorithm_;
  NloptOptions options_;
  ProblemInfo info_;
  Point start_;
  std::uint64_t calls_ = 0;
};

/// Registers every algorithm of nlopt_algorithms() as "nlopt_<name>" (one family, one call in
/// builtin_optimizers.cpp).
void add_nlopt_entries(Registry<Optimizer>& registry);

}  // namespace tmdopt::optim
