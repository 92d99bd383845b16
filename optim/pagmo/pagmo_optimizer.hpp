#pragma once
// pagmo 2's single-objective, box-constrained, derivative-free algorithms as tmdopt optimisers
// `pagmo_<name>` (F. Biscani, D. Izzo, "A parallel global multiobjective framework for optimization:
// pagmo", JOSS 5(53):2338, 2020; Debian libpagmo-dev 2.18). The algorithms, their options with pagmo's
// defaults, and the ones left out are listed in pagmo_options.hpp and pagmo_algorithms.cpp.
//
// pagmo owns its loop (evolve() runs all generations), so PagmoOptimizer overrides Optimizer::run():
//   1. the initial population is drawn uniformly in the box from the run's seed (the start point, when
//      there is one, is its first individual; the single-point methods start at the box centre without
//      one) and evaluated through the harness as one batch;
//   2. pagmo sees a user-defined problem whose fitness() is Harness::evaluate() (pagmo_bridge.hpp), and
//      the algorithms that accept a batch evaluator (pso_gen, gaco: set_bfe) a user-defined bfe that hands
//      each generation to Harness::evaluate() as one batch, on the harness's threads; every other
//      algorithm evaluates one point at a time, as pagmo does;
//   3. evolve() runs once, to its own stop or the budget. pagmo is C++, so the harness's BudgetExhausted
//      unwinds through it cleanly (pagmo holds its state in RAII objects); run() rethrows it for the
//      driver, so a stop in the middle of a generation leaves exactly the evaluations the budget allowed.
//      Any other exception from pagmo or the problem path ends the run as kFailed with its message.
// Failed evaluations: the harness records them (+inf, status in the trace); pagmo sees a finite stand-in,
// the worst finite value so far plus the spread of the finite values (pagmo_bridge.hpp says why +inf
// would break the algorithms).
// Seeds: the population's and the algorithm's 32-bit seeds are streams 0 and 1 of the run's seed
// (optim/seed_streams.hpp); pagmo's global random_device is never used.
//
// Ask/tell: not available (pagmo owns the loop); ask() and tell() throw std::logic_error.

#include <cstdint>
#include <memory>
#include <string>

#include "optim/loop_owning_optimizer.hpp"

namespace tmdopt::optim {

template <class T>
class Registry;

namespace pagmo_detail {
class PagmoMethod;
}

class PagmoOptimizer : public LoopOwningOptimizer {
 public:
  explicit PagmoOptimizer(std::unique_ptr<pagmo_detail::PagmoMethod> method);
  ~PagmoOptimizer() override;

  std::string spec() const override;
  nlohmann::json options_json() const override;
  /// Checks the problem shape against the algorithm (population minimum) and resets.
  void initialize(const ProblemInfo& info) override;
  /// Objective evaluations of the last run that the harness answered (pagmo exposes no generation count
  /// without printing its log).
  std::uint64_t iterations() const override { return calls_; }
  std::size_t population_size(const ProblemInfo& info) const override;

  /// Runs the algorithm to its own stop or the harness budget. Throws InvalidOption before evaluating
  /// anything when nothing would end the run (gen = 0 with neither an evaluation nor a wall-time budget).
  StopInfo run(Harness& harness, const ProblemInfo& info) override;

 private:
  std::string no_ask_tell() const override;
  std::unique_ptr<pagmo_detail::PagmoMethod> method_;
  ProblemInfo info_;
  std::uint64_t calls_ = 0;
};

/// Registers every pagmo algorithm as "pagmo_<name>" (one family, one call in builtin_optimizers.cpp).
void add_pagmo_entries(Registry<Optimizer>& registry);

}  // namespace tmdopt::optim
