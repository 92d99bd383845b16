// The paper's efficiency comparison as benchmarks (issue 6; Liu, Li & Yu 2019, section 6.6 and Table 3):
// each optimiser run to its own stopping rule, through the harness (cache on, as in the study; hard budget
// kBudget, the study's), on
//   - the vehicle–bridge–TMD problem: vbtmd on the reference case with the study's box (3 identical TMDs,
//     μ total ∈ [0.003, 0.09], α ∈ [0.6, 1.4], ζ ∈ [0, 0.3]), from the Den Hartog point at μ = 0.03;
//   - the classical SDOF TMD problems sdof_hinf and sdof_h2 at μ = 0.03 (exact objectives);
//   - analytic functions with known optima: branin (2-D), hartmann3 (3-D), rosenbrock (3-D).
// One benchmark iteration = one whole run (Iterations(1): a vbtmd run is seconds). Counters come from the
// harness, never from the optimiser: evaluations (requested), unique (computed), best_f, gap (best_f − the
// known minimum, where known), stop (0 its own rule: converged, completed, or its iteration limit; 1 budget,
// 2 other: see the label); the wall time beside them is the paper's "calculation time". Runs are
// deterministic (seed 1).
//
// Reproduce: build/bin/bench_efficiency --benchmark_out=results/bench/bench_efficiency.json
//   --benchmark_out_format=json   (about 3 min on one core; --benchmark_filter=sdof|branin for seconds)
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "bench_context.hpp"
#include "optim/driver.hpp"
#include "optim/registry.hpp"
#include "problems/builtin_problems.hpp"

namespace tmdopt::optim {
namespace {

constexpr std::uint64_t kBudget = 600;  // the study's hard budget per run (configs/studies/paper.json)
constexpr std::uint64_t kSeed = 1;

struct ProblemCase {
  const char* label;
  const char* spec;
};

// The study's Table 3 instance, and the cheap problems.
const ProblemCase kProblems[] = {
    {"vbtmd",
     "vbtmd:case=hongqi,tmds=3,mu_min=0.003,mu_max=0.09,alpha_min=0.6,alpha_max=1.4,zeta_min=0,"
     "zeta_max=0.3,mu0=0.03"},
    {"sdof_hinf", "sdof_hinf:mu=0.03"},
    {"sdof_h2", "sdof_h2:mu=0.03"},
    {"branin", "branin"},
    {"hartmann3", "hartmann3"},
    {"rosenbrock3", "rosenbrock:dim=3"},
};

// The paper's methods (its coarse grids as in the study: 6 × 9 × 9 is replaced by 5 points per variable so
// that the 2-D and 3-D problems share one spec), NLopt and pagmo peers and the surrogate method, each to its
// own stopping rule. Steps are fractions of the box; eps is absolute in the variables' units.
const char* const kOptimizers[] = {
    "grid:points=5",
    "boundary_grid:points=5",
    "ga:population=20,generations=25",
    "ps:step=[0.1],eps=0.001",
    "vaps:eta=[0.1],eps=0.001",
    "nlopt_bobyqa",
    "nlopt_neldermead",
    "nlopt_direct_l",
    "random",
    // The field's peers (issue 11): CMA-ES with IPOP restarts, DE and PSO from pagmo2, and the surrogate
    // method. None has a stopping rule of its own on these problems: each runs to the budget.
    "restart:inner=[pagmo_cmaes],policy=ipop",
    "pagmo_de",
    "pagmo_pso",
    "dycors",
};

const Problem& problem_of(const ProblemCase& c) {
  // One instance per problem for the whole process: vbtmd's preparation (modal analysis, road profile)
  // is done once, outside the timed runs, as in the study.
  static std::vector<std::unique_ptr<Problem>> cache(std::size(kProblems));
  const std::size_t i = static_cast<std::size_t>(&c - kProblems);
  if (!cache[i]) cache[i] = problems::problem_registry().create(c.spec);
  return *cache[i];
}

void run_to_stop(benchmark::State& state, const ProblemCase* pc, const char* optimizer_spec) {
  const Problem& problem = problem_of(*pc);
  Result r;
  for (auto _ : state) {
    const std::unique_ptr<Optimizer> optimizer = optimizer_registry().create(optimizer_spec);
    RunOptions o;
    o.harness.budget.max_evaluations = kBudget;
    o.harness.cache = true;
    o.harness.threads = 1;
    o.seed = kSeed;
    r = minimize(problem, *optimizer, o);
  }
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
  state.counters["unique"] = static_cast<double>(r.unique_evaluations);
  state.counters["best_f"] = r.best_f;
  if (const auto known = problem.known_optimum()) state.counters["gap"] = r.best_f - known->f;
  const bool converged = r.termination == Termination::kConverged ||
                         r.termination == Termination::kCompleted ||
                         r.termination == Termination::kMaxIterations;  // GA: its generations
  state.counters["stop"] = converged ? 0.0 : r.termination == Termination::kMaxEvaluations ? 1.0 : 2.0;
  state.SetLabel(to_string(r.termination));
}

void register_all() {
  for (const ProblemCase& p : kProblems)
    for (const char* o : kOptimizers)
      benchmark::RegisterBenchmark((std::string(p.label) + "/" + o).c_str(), run_to_stop, &p, o)
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
}

}  // namespace
}  // namespace tmdopt::optim

int main(int argc, char** argv) {
  benchmark::AddCustomContext("budget_per_run", std::to_string(tmdopt::optim::kBudget));
  return tmdopt::bench::run_suite(argc, argv, tmdopt::optim::register_all);
}
