#include "optim/pagmo/pagmo_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <pagmo/population.hpp>

#include "optim/harness.hpp"
#include "optim/pagmo/pagmo_bridge.hpp"
#include "optim/pagmo/pagmo_method.hpp"
#include "optim/registry.hpp"
#include "optim/seed_streams.hpp"

namespace tmdopt::optim {

using pagmo_detail::GenerationRule;
using pagmo_detail::OwnStop;

namespace {

std::string after(std::uint64_t evaluations) {
  return " after " + std::to_string(evaluations) + (evaluations == 1 ? " evaluation" : " evaluations");
}

/// The initial points: the start point first when there is one, the rest uniform in the box; a
/// single-point method without a start point starts at the box centre (as NLopt's local methods do).
std::vector<Point> initial_points(const ProblemInfo& info, std::size_t count, std::uint64_t seed) {
  const std::size_t n = info.bounds.dimension();
  std::vector<Point> xs;
  xs.reserve(count);
  if (info.start) {
    xs.push_back(*info.start);
  } else if (count == 1) {
    Point c(n);
    for (std::size_t i = 0; i < n; ++i) c[i] = 0.5 * (info.bounds.lower[i] + info.bounds.upper[i]);
    xs.push_back(std::move(c));
  }
  std::mt19937_64 rng(seed);
  while (xs.size() < count) {
    Point x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = std::uniform_real_distribution<double>(info.bounds.lower[i], info.bounds.upper[i])(rng);
    xs.push_back(std::move(x));
  }
  return xs;
}

}  // namespace

PagmoOptimizer::PagmoOptimizer(std::unique_ptr<pagmo_detail::PagmoMethod> method)
    : method_(std::move(method)) {}

PagmoOptimizer::~PagmoOptimizer() = default;

std::string PagmoOptimizer::spec() const {
  return Spec{method_->name(), options_json()}.to_string();
}

nlohmann::json PagmoOptimizer::options_json() const {
  return method_->options_json();
}

void PagmoOptimizer::initialize(const ProblemInfo& info) {
  const std::string who = method_->name();
  info.bounds.validate(who + ": problem bounds");
  const std::size_t n = info.bounds.dimension();
  if (info.dimension != n)
    throw InvalidInput(who + ": problem dimension " + std::to_string(info.dimension) + " but bounds have " +
                       std::to_string(n) + " entries");
  method_->check_problem(n);
  if (info.start) {
    if (info.start->size() != n)
      throw InvalidInput(who + ": start point has " + std::to_string(info.start->size()) +
                         " coordinates, the problem has " + std::to_string(n));
    if (!info.bounds.contains(*info.start)) throw InvalidInput(who + ": start point lies outside the box");
  }
  info_ = info;
  clear_stop();
  calls_ = 0;
}

std::string PagmoOptimizer::no_ask_tell() const {
  return method_->name() + ": pagmo_* optimisers run through run(); ask/tell is not available";
}

std::size_t PagmoOptimizer::population_size(const ProblemInfo& info) const {
  if (method_->generation_rule() == GenerationRule::kNone) return 0;
  return method_->population(info.bounds.dimension());
}

StopInfo PagmoOptimizer::run(Harness& harness, const ProblemInfo& info) {
  initialize(info);
  const std::string who = method_->name();
  const std::size_t n = info_.bounds.dimension();
  const std::size_t pop_size = method_->population(n);
  const Budget& budget = harness.options().budget;

  // Generations of the one evolve() call.
  unsigned generations = std::numeric_limits<unsigned>::max();
  if (method_->generation_rule() != GenerationRule::kNone && method_->gen() > 0) {
    generations = static_cast<unsigned>(method_->gen());
  } else if (method_->generation_rule() == GenerationRule::kFromBudget) {
    if (budget.max_evaluations == 0)
      throw InvalidOption(who +
                          ": option 'gen' = 0 takes the generations from the evaluation budget, and "
                          "there is none: set 'gen' or give the harness an evaluation budget");
    const std::uint64_t used = harness.evaluations();
    const std::uint64_t left = budget.max_evaluations > used ? budget.max_evaluations - used : 0;
    const std::uint64_t per = method_->evaluations_per_generation(pop_size);
    const std::uint64_t g = left > pop_size ? (left - pop_size) / per : 0;
    generations =
        static_cast<unsigned>(std::clamp<std::uint64_t>(g, 1, std::numeric_limits<unsigned>::max()));
  } else {
    const bool bounded = budget.max_evaluations > 0 || std::isfinite(budget.max_wall_time_s);
    const bool self_limited = method_->own_stop() == OwnStop::kSchedule;
    if (!bounded && !self_limited)
      throw InvalidOption(who +
                          ": nothing would end this run: set option 'gen' (or 'max_fevals') or give "
                          "the harness an evaluation or wall-time budget");
  }
  method_->check_generations(generations);

  const unsigned pop_seed = derive_seed32(info_.seed, 0);
  const unsigned algo_seed = derive_seed32(info_.seed, 1);
  pagmo_detail::EvaluationRoute route(harness, info_.bounds, /*project=*/true);
  const auto finish_run = [&](StopInfo s) {
    calls_ = route.calls();
    return finish(std::move(s));
  };

  std::uint64_t initial_evaluations = 0;
  try {
    // 1. The initial population, one batch.
    const std::vector<Point> xs = initial_points(info_, pop_size, derive_seed(info_.seed, 2));
    const std::vector<double> fs = route.evaluate(xs);
    initial_evaluations = route.calls();
    pagmo::population pop(pagmo::problem(pagmo_detail::HarnessProblem(&route)), 0u, pop_seed);
    for (std::size_t k = 0; k < xs.size(); ++k) pop.push_back(xs[k], {fs[k]});
    // 2-3. One evolve() to the algorithm's own stop or the budget.
    const pagmo::algorithm algorithm =
        method_->make(generations, algo_seed, pagmo::bfe(pagmo_detail::HarnessBfe{}));
    (void)algorithm.evolve(pop);
  } catch (const BudgetExhausted& e) {
    finish_run({e.reason(), e.what()});
    throw;  // the driver records the budget stop
  } catch (const std::exception& e) {
    return finish_run(
        {Termination::kFailed, who + ": " + e.what() + " (stopped" + after(harness.evaluations()) + ")"});
  }

  // evolve() returned by itself: say why, with numbers.
  const std::uint64_t evolved = route.calls() - initial_evaluations;
  const std::uint64_t total = route.calls();
  const std::string gens = std::to_string(generations) + (generations == 1 ? " generation" : " generations");
  const std::size_t per = method_->evaluations_per_generation(pop_size);
  const bool generations_done = per > 0 ? evolved >= static_cast<std::uint64_t>(generations) * per : true;
  switch (method_->own_stop()) {
    case OwnStop::kSchedule:
      return finish_run({Termination::kCompleted, who + ": annealing schedule complete" + after(total)});
    case OwnStop::kRange:
      if (method_->options_json().value("max_fevals", 0) > 0 &&
          evolved >= method_->options_json().value("max_fevals", std::uint64_t{0}))
        return finish_run({Termination::kMaxIterations, who + ": pagmo's max_fevals " +
                                                            method_->options_json()["max_fevals"].dump() +
                                                            " reached" + after(total)});
      return finish_run({Termination::kConverged, who + ": step range fell below stop_range " +
                                                      method_->options_json()["stop_range"].dump() +
                                                      after(total)});
    case OwnStop::kTolerances:
      if (generations_done) break;
      return finish_run({Termination::kConverged,
                         who + ": the population met pagmo's ftol " + method_->options_json()["ftol"].dump() +
                             " or xtol " + method_->options_json()["xtol"].dump() + " test" + after(total)});
    case OwnStop::kGacoTests:
      if (generations_done) break;
      return finish_run({Termination::kStalled,
                         who + ": no improvement for impstop " + method_->options_json()["impstop"].dump() +
                             " generations or " + "evalstop " + method_->options_json()["evalstop"].dump() +
                             " evaluations" + after(total)});
    case OwnStop::kGenerations:
      break;
  }
  return finish_run({Termination::kMaxIterations, who + ": gen " + gens + " done" + after(total)});
}

void add_pagmo_entries(Registry<Optimizer>& registry) {
  for (pagmo_detail::PagmoEntry& p : pagmo_detail::pagmo_entries()) {
    RegistryEntry<Optimizer> e;
    e.name = p.name;
    e.summary = p.summary;
    e.options = p.options;
    e.make = [make = p.make](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
      return std::make_unique<PagmoOptimizer>(make(params));
    };
    registry.add(std::move(e));
  }
}

}  // namespace tmdopt::optim
