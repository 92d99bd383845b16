#pragma once
// `restart` — runs any optimiser again and again until the budget ends, each time from a fresh seed (and,
// by default, a fresh uniform start point), under one of three policies:
//   ipop    restart k uses population λ_def · pop_factor^k (IPOP: A. Auger, N. Hansen, "A restart CMA
//           evolution strategy with increasing population size", IEEE CEC 2005, pp. 1769-1776; factor 2).
//           restart:inner=pagmo_cmaes,policy=ipop is the IPOP-CMA-ES that COCO/BBOB papers compare with.
//   bipop   two interlaced regimes (BIPOP: N. Hansen, "Benchmarking a BI-population CMA-ES on the
//           BBOB-2009 function testbed", GECCO 2009 workshop, pp. 2389-2396): the first run and the second
//           use λ_def and λ_def · pop_factor (the large regime, as IPOP); from the third on, the regime that
//           has used fewer evaluations so far runs next: large with λ_l = λ_def · pop_factor^(large runs so
//           far) and the inner's σ0, or small with λ_s = ⌊λ_def (½ λ_l / λ_def)^(u1²)⌋ and σ0 · 10^(−2 u2),
//           u1, u2 ~ U[0, 1) (σ0 only when the inner optimiser has a `sigma0` option). The first run counts
//           in neither regime's evaluations, and a small run is capped at half the evaluations of the
//           latest large run (Hansen 2009; as in DEAP's examples/es/cma_bipop.py, whose MAXITER of the small
//           regime is 0.5 · last large budget / λ_s): the cap is set as the inner optimiser's `gen` (its
//           generations, one fewer for its initial population), so it applies when the inner optimiser has a
//           `gen` option (pagmo_cmaes, pagmo_xnes, …); a smaller `gen` of the inner spec is kept.
//   random  the inner options unchanged: a new seed and a new uniform start point each time (multistart
//           for local methods).
// λ_def is the inner optimiser's own population on the problem (Optimizer::population_size), so ipop and
// bipop need an inner optimiser with a `population` option.
//
// The inner spec has its own ':' and ',' and is written in brackets:
//   restart:inner=[pagmo_cmaes:sigma0=0.3,ftol=1e-9],policy=ipop
// Brackets nest, as the `[a;b]` arrays of the spec grammar do (Spec::parse splits on ',' outside
// brackets), so an inner spec may hold arrays or another restart. A bare name needs none
// (restart:inner=pagmo_cmaes); in JSON, `inner` may also be a spec object {"name": ..., options...}.
//
// Every restart goes into the result's "details": index, regime, population, sigma0, max_generations
// (bipop's cap of a small run), seed, start point,
// first evaluation index, evaluations used, best f of the whole run when it ended, and the inner
// optimiser's stop reason and message (the budget's, for the restart the budget cut short).
// All restarts share the run's harness: the harness counts and caps, as for any optimiser.

#include <cstdint>
#include <string>
#include <vector>

#include "optim/loop_owning_optimizer.hpp"
#include "optim/registry.hpp"

namespace tmdopt::optim {

struct RestartOptions {
  /// The inner optimiser's spec, e.g. "pagmo_cmaes" or "[pagmo_cmaes:sigma0=0.3]"; not empty. The default
  /// with policy ipop makes `restart` alone the IPOP-CMA-ES.
  std::string inner = "pagmo_cmaes";
  /// ipop, bipop or random.
  std::string policy = "ipop";
  /// ipop/bipop: the large regime's population factor per restart, > 1 (Auger & Hansen 2005: 2).
  double pop_factor = 2.0;
  /// Restarts after the first run; 0 = restart until the harness budget ends the run.
  std::size_t max_restarts = 0;
  /// Every restart after the first starts from a new point uniform in the box (Auger & Hansen 2005); false
  /// keeps the problem's start point (only the seed changes).
  bool random_start = true;

  void validate() const;
};

/// One restart as the result records it.
struct RestartRecord {
  std::size_t index = 0;
  std::string regime;                 ///< "first", "large", "small" (bipop), "random"
  std::size_t population = 0;         ///< population set on the inner optimiser (0 = its own, unchanged)
  double sigma0 = 0.0;                ///< sigma0 set on the inner optimiser (0 = its own, unchanged)
  std::uint64_t max_generations = 0;  ///< bipop small run: `gen` set on the inner optimiser (0 = none)
  std::uint64_t seed = 0;             ///< the inner run's seed
  Point start;                        ///< its start point (empty = the problem's or none)
  std::uint64_t first_evaluation = 0;
  std::uint64_t evaluations = 0;
  double best_f = 0.0;  ///< best f of the whole run when this restart ended
  StopInfo stop;        ///< the inner optimiser's stop reason (or the budget's)
};

/// Each restart runs its inner optimiser's own run(): no ask/tell.
class RestartOptimizer : public LoopOwningOptimizer {
 public:
  /// Validates the options and the inner spec (InvalidOption naming the option).
  explicit RestartOptimizer(RestartOptions options);

  std::string spec() const override;
  nlohmann::json options_json() const override;
  void initialize(const ProblemInfo& info) override;
  /// Restarts run (the first run included).
  std::uint64_t iterations() const override { return records_.size(); }
  nlohmann::json run_details() const override;
  StopInfo run(Harness& harness, const ProblemInfo& info) override;

  const std::vector<RestartRecord>& restarts() const { return records_; }

 private:
  std::string no_ask_tell() const override;
  RestartOptions options_;
  Spec inner_;                  ///< the inner spec, parsed
  std::string inner_resolved_;  ///< the inner optimiser's own spec() (all its options)
  bool inner_has_sigma0_ = false;
  bool inner_has_gen_ = false;
  ProblemInfo info_;
  std::vector<RestartRecord> records_;
};

/// Parses the `inner` option: "[spec]" or a bare name; InvalidOption for an unbracketed spec with options
/// when that is ambiguous. Exposed for tests.
Spec parse_inner_spec(const std::string& text);

RegistryEntry<Optimizer> restart_entry();

}  // namespace tmdopt::optim
