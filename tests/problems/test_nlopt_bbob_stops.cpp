// NLopt methods stopped by the harness on bbob instances end: the adapter hands NLopt a finite value once
// it stops a run (optim/nlopt_optimizer.cpp, stopping_value). Before, it returned +inf, and NLopt's
// NEWUOA_BOUND put that into its quadratic model: the next trust-region step (MMA on a model of NaN,
// newuoa.c / mma.c, NLopt issue #117) looped forever without calling the objective, so no budget could end
// the run (results/bbob left nlopt_newuoa_bound, nlopt_mlsl and nlopt_mlsl_lds out for it). With the old
// adapter the first test never returns (ctest's timeout for this executable reports it).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "optim/driver.hpp"
#include "optim/registry.hpp"
#include "problems/builtin_problems.hpp"

namespace tmdopt {
namespace {

using optim::Point;

optim::Result run(const std::string& problem_spec, const std::string& optimizer_spec, const Point& start,
                  std::uint64_t budget, std::uint64_t seed, double target_offset) {
  const auto problem = problems::problem_registry().create(problem_spec);
  const auto optimizer = optim::optimizer_registry().create(optimizer_spec);
  optim::RunOptions ro;
  ro.harness.budget.max_evaluations = budget;
  ro.harness.budget.target_f = problem->known_optimum()->f + target_offset;
  ro.seed = seed;
  ro.start = start;
  return optim::minimize(*problem, *optimizer, ro);
}

// The run of results/bbob (100 D, 2 threads, first campaign) that never ended: f1, D = 2, instance 4, from
// its uniform start. f1 is a quadratic, so NEWUOA's model is exact after 2n + 1 = 5 points and evaluation 6
// lands on x_opt: the harness stops the run at COCO's final target f_opt + 1e-8 right there.
TEST(NloptOnBbob, NewuoaBoundStopsAtTheTargetOnF1Instance4) {
  const optim::Result r =
      run("bbob:function=1,dim=2,instance=4", "nlopt_newuoa_bound",
          {-2.5404634483432362, -0.11729613967814156}, 200, 10240929551359544765ull, 1e-8);
  EXPECT_EQ(r.termination, optim::Termination::kTargetReached) << r.message;
  EXPECT_EQ(r.evaluations, 6u);
  EXPECT_NEAR(r.best_f, -152.04, 1e-8);
}

// Every budget stop along that run and along runs of the three former hangs on f1-f24 ends with exactly the
// budget used (a stop at any evaluation hands NLopt the stand-in, including in MLSL's local searches).
TEST(NloptOnBbob, BudgetStopsEndEveryRun) {
  int ended = 0;
  for (const char* opt : {"nlopt_newuoa_bound", "nlopt_mlsl", "nlopt_mlsl_lds"})
    for (int f : {1, 2, 7, 8, 10, 15, 21}) {
      const std::string spec = "bbob:function=" + std::to_string(f) + ",dim=3,instance=2";
      for (std::uint64_t budget : {7u, 13u, 31u, 60u}) {
        const optim::Result r = run(spec, opt, {1.25, -3.5, 0.5}, budget, 5, -1e300);  // target unreachable
        // the budget used up, or NLopt's own tolerance first (a local search that converged)
        if (r.termination == optim::Termination::kMaxEvaluations)
          EXPECT_EQ(r.evaluations, budget) << opt << " " << spec;
        else
          EXPECT_EQ(r.termination, optim::Termination::kConverged) << opt << " " << spec << ": " << r.message;
        ++ended;
      }
    }
  EXPECT_EQ(ended, 3 * 7 * 4);
}

}  // namespace
}  // namespace tmdopt
