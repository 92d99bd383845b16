// `dycors`: the cubic RBF interpolant (exact at the data, exact for linear functions, incremental = from
// scratch), the symmetric Latin hypercube, convergence on sphere, Branin, Hartmann-3 and Hartmann-6 within
// small budgets, determinism (seed, threads), the exact budget cap, batches, restarts and its options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "common/expect_error.hpp"
#include "common/optimizer_test_tools.hpp"
#include "common/random_points.hpp"
#include "optim/dycors.hpp"
#include "optim/latin_hypercube.hpp"
#include "optim/rbf_interpolant.hpp"
#include "optim/registry.hpp"
#include "problems/builtin_problems.hpp"

namespace tmdopt::optim {
namespace {

std::vector<Point> random_points(std::size_t n, std::size_t d, std::uint64_t seed) {
  return test_tools::random_unit_points(n, d, seed);
}

double smooth(const Point& x) {
  return std::sin(3.0 * x[0]) + x[1] * x[1] - 0.5 * x[0] * x[2];
}

// ------------------------------------------------------------------------------------------------------
// The interpolant.

TEST(RbfInterpolant, InterpolatesTheDataExactly) {
  RbfInterpolant s(3);
  const auto xs = random_points(40, 3, 1);
  std::vector<double> fs;
  for (const auto& x : xs) fs.push_back(smooth(x));
  s.add_points(xs);
  s.fit(fs);
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(s.evaluate(xs[i]), fs[i], 1e-10) << "point " << i;
}

TEST(RbfInterpolant, ReproducesALinearFunctionEverywhere) {
  // f = 2 + x0 − 3 x1 + 0.5 x2 lies in the tail's space, so λ = 0 and s = f at every x, not only the data.
  const auto lin = [](const Point& x) { return 2.0 + x[0] - 3.0 * x[1] + 0.5 * x[2]; };
  RbfInterpolant s(3);
  const auto xs = random_points(12, 3, 2);
  std::vector<double> fs;
  for (const auto& x : xs) fs.push_back(lin(x));
  s.add_points(xs);
  s.fit(fs);
  for (const auto& x : random_points(50, 3, 3)) EXPECT_NEAR(s.evaluate(x), lin(x), 1e-10);
}

TEST(RbfInterpolant, KnownOneDimensionalInterpolant) {
  // Points 0, 1, 2 with values 0, 1, 0, s(x) = Σ λ_i |x − x_i|³ + c0 + c1 x. By symmetry about x = 1,
  // λ0 = λ2 = a, λ1 = b, c1 = 0; the side conditions Σλ = 0, Σλ x = 0 give b = −2a. Interpolation:
  // s(0) = b + 8a + c0 = 6a + c0 = 0 and s(1) = 2a + c0 = 1, so a = −1/4, b = 1/2, c0 = 3/2. Then
  // s(0.5) = a (0.125 + 3.375) + b 0.125 + c0 = 0.6875 and s(3) = a (27 + 1) + b 8 + c0 = −1.5.
  RbfInterpolant s(1);
  s.add_points({{0.0}, {1.0}, {2.0}});
  s.fit({0.0, 1.0, 0.0});
  EXPECT_NEAR(s.evaluate({0.5}), 0.6875, 1e-12);
  EXPECT_NEAR(s.evaluate({1.5}), 0.6875, 1e-12);
  EXPECT_NEAR(s.evaluate({3.0}), -1.5, 1e-12);
}

TEST(RbfInterpolant, IncrementalUpdatesEqualOneFactorisation) {
  const auto xs = random_points(60, 4, 4);
  std::vector<double> fs;
  for (const auto& x : xs) fs.push_back(smooth(x) + x[3]);
  RbfInterpolant grown(4), once(4);
  grown.add_points({xs.begin(), xs.begin() + 10});
  for (std::size_t i = 10; i < xs.size(); i += 5) grown.add_points({xs.begin() + i, xs.begin() + i + 5});
  once.add_points(xs);
  grown.fit(fs);
  once.fit(fs);
  EXPECT_EQ(once.refactorisations(), 1u);
  for (const auto& x : random_points(30, 4, 5)) EXPECT_NEAR(grown.evaluate(x), once.evaluate(x), 1e-9);
  double nearest = -1;
  grown.evaluate(xs[7], &nearest);
  EXPECT_EQ(nearest, 0.0);
}

TEST(RbfInterpolant, RejectsSingularData) {
  RbfInterpolant s(2);
  test_tools::expect_error_containing<InvalidInput>(
      [&] {
        s.add_points({{0, 0}, {1, 1}});
      },
      "need >= 3", "2 points in 2-D");
  // Three collinear points cannot fix a plane.
  test_tools::expect_error_containing<InvalidInput>(
      [&] {
        s.add_points({{0, 0}, {0.5, 0.5}, {1, 1}});
      },
      "not unisolvent", "collinear");
  EXPECT_EQ(s.size(), 0u);
  s.add_points({{0, 0}, {1, 0}, {0, 1}});
  test_tools::expect_error_containing<InvalidInput>(
      [&] {
        s.add_points({{1, 0}});
      },
      "repeats", "repeated point");
  EXPECT_EQ(s.size(), 3u);  // unchanged after the failed addition
  s.fit({1, 2, 3});
  EXPECT_NEAR(s.evaluate({0.5, 0.5}), 1 + 0.5 + 1.0, 1e-12);  // the plane through the three values
}

// ------------------------------------------------------------------------------------------------------
// The design.

TEST(SymmetricLatinHypercube, StratifiedAndSymmetric) {
  std::mt19937_64 rng(3);
  for (std::size_t n : {8u, 9u, 20u}) {
    const auto design = symmetric_latin_hypercube(n, 5, rng);
    ASSERT_EQ(design.size(), n);
    for (std::size_t j = 0; j < 5; ++j) {
      std::set<long> slabs;
      for (const auto& x : design) slabs.insert(std::lround(std::floor(x[j] * static_cast<double>(n))));
      EXPECT_EQ(slabs.size(), n) << "variable " << j << " not stratified, n = " << n;
      for (std::size_t k = 0; k < n; ++k) EXPECT_DOUBLE_EQ(design[k][j] + design[n - 1 - k][j], 1.0);
    }
  }
  EXPECT_THROW(symmetric_latin_hypercube(1, 2, rng), InvalidInput);
}

// ------------------------------------------------------------------------------------------------------
// The optimiser on problems with known optima, seeds 1-3 (budgets and tolerances are this test's claims;
// the worst of the three seeds measured at commit time: sphere 1.1e-3, Branin 3.1e-3, Hartmann-3 7.2e-3,
// Hartmann-6 2.1e-4 above f*).

std::unique_ptr<Problem> problem(const std::string& spec) {
  return problems::problem_registry().create(spec);
}

void expect_solves(const std::string& spec, std::uint64_t budget, double tol_f,
                   const std::string& optimizer = "dycors") {
  const auto p = problem(spec);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto r = test_tools::run_optimizer(optimizer, *p, budget, seed);
    test_tools::expect_within_budget(r, budget);
    test_tools::expect_reaches_optimum(r, *p->known_optimum(), -1.0, tol_f);
  }
}

TEST(Dycors, SolvesSphere3dIn60Evaluations) {
  expect_solves("sphere:dim=3,instance=1", 60, 2e-3);
}
TEST(Dycors, SolvesBraninIn60Evaluations) {
  expect_solves("branin", 60, 5e-3);
}
TEST(Dycors, SolvesHartmann3In60Evaluations) {
  expect_solves("hartmann3", 60, 1e-2);
}
TEST(Dycors, SolvesHartmann6In200Evaluations) {
  expect_solves("hartmann6", 200, 1e-3);
}
TEST(Dycors, BatchesOfFourSolveHartmann3In100Evaluations) {
  expect_solves("hartmann3", 100, 1e-2, "dycors:batch_size=4");
}

TEST(Dycors, SameSeedSameRunAndThreadIndependent) {
  const auto p = problem("hartmann3");
  const auto a = test_tools::run_optimizer("dycors:batch_size=3", *p, 80, 7);
  const auto b = test_tools::run_optimizer("dycors:batch_size=3", *p, 80, 7);
  test_tools::expect_same_trace(a, b);
  RunOptions two;
  two.harness.threads = 2;
  const auto c = test_tools::run_optimizer("dycors:batch_size=3", *p, 80, 7, two);
  test_tools::expect_same_trace(a, c);
  const auto d = test_tools::run_optimizer("dycors:batch_size=3", *p, 80, 8);
  EXPECT_NE(a.trace[0].x, d.trace[0].x);
}

TEST(Dycors, BudgetCapIsExactMidBatch) {
  // Initial design 8 points, then batches of 5: 8 + 5k never equals 31, so the cap falls inside a batch.
  const auto p = problem("hartmann3");
  const auto r = test_tools::run_optimizer("dycors:batch_size=5", *p, 31, 1);
  EXPECT_EQ(r.evaluations, 31u);
  EXPECT_EQ(r.termination, Termination::kMaxEvaluations);
  test_tools::expect_within_budget(r, 31);
}

TEST(Dycors, AsksTheDesignThenBatchesInsideTheBox) {
  const auto p = problem("branin");
  Dycors opt(DycorsOptions{.batch_size = 3});
  ProblemInfo info{2, p->bounds(), std::nullopt, {"x1", "x2"}, 5};
  opt.initialize(info);
  const auto design = opt.ask();
  ASSERT_EQ(design.size(), 6u);  // 2(d + 1)
  std::vector<double> fs;
  for (const auto& x : design) fs.push_back(p->evaluate(x));
  opt.tell(design, fs);
  for (int k = 0; k < 5; ++k) {
    const auto batch = opt.ask();
    ASSERT_EQ(batch.size(), 3u);
    std::vector<double> v;
    for (const auto& x : batch) {
      EXPECT_TRUE(p->bounds().contains(x));
      v.push_back(p->evaluate(x));
    }
    opt.tell(batch, v);
  }
  EXPECT_EQ(opt.iterations(), 6u);
}

TEST(Dycors, RestartsWhenStalledOrStops) {
  // On a constant function every batch fails, so σ halves every failure_tolerance batches; sigma_min is
  // 0.2/64, so the 7th halving (0.2/128 < 0.2/64) stalls the run: n0 = 6 design points + 2·7 = 14 batches.
  class Flat : public Problem {
   public:
    std::string name() const override { return "flat"; }
    std::size_t dimension() const override { return 2; }
    Bounds bounds() const override { return {{0, 0}, {1, 1}}; }
    double evaluate(const Point&) const override { return 1.0; }
  } flat;
  const auto stop = test_tools::run_optimizer("dycors:failure_tolerance=2,restart=false", flat, 1000, 1);
  EXPECT_EQ(stop.termination, Termination::kConverged) << stop.message;
  EXPECT_EQ(stop.evaluations, 6u + 14u) << stop.message;
  const auto again = test_tools::run_optimizer("dycors:failure_tolerance=2", flat, 50, 1);
  EXPECT_EQ(again.evaluations, 50u);
  // With restarts each run takes 20 points: 45 = 20 + 20 + 5 spans three runs.
  const auto own = test_tools::run_optimizer("dycors:failure_tolerance=2,max_evaluations=45", flat, 0, 1);
  EXPECT_EQ(own.termination, Termination::kCompleted);
  EXPECT_EQ(own.evaluations, 45u);
  EXPECT_NE(own.message.find("in 3 run(s)"), std::string::npos) << own.message;
}

TEST(Dycors, EndsEachWeightCycleWithTheSurrogatesMinimiser) {
  // f is linear, so after the design the model is f itself (the tail reproduces it, λ = 0; median_cap off,
  // which would bend it) and its minimiser over the box is the lower corner (−1, 0). With one weight, 0
  // (pure distance, far from the corner), the cycle is two steps: the first proposal (trace index n0 = 6)
  // scores candidates, the second (index 7) is the model's minimiser, exactly the corner. Without the
  // step it is not.
  class Plane : public Problem {
   public:
    std::string name() const override { return "plane"; }
    std::size_t dimension() const override { return 2; }
    Bounds bounds() const override { return {{-1, 0}, {2, 3}}; }
    double evaluate(const Point& x) const override { return x[0] + 2.0 * x[1]; }
  } plane;
  const auto with =
      test_tools::run_optimizer("dycors:median_cap=false,model_minimum=true,weights=[0]", plane, 12, 1);
  ASSERT_EQ(with.trace.size(), 12u);
  EXPECT_NEAR(with.trace[7].x[0], -1.0, 1e-9);
  EXPECT_NEAR(with.trace[7].x[1], 0.0, 1e-9);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_GT(with.trace[i].f, -1.0 + 1e-3) << "entry " << i;
  const auto without = test_tools::run_optimizer("dycors:median_cap=false,weights=[0]", plane, 12, 1);
  EXPECT_GT(without.trace[7].f, -1.0 + 1e-3);
  // The corner once evaluated, the next cycle's minimiser would repeat it: that step scores the candidates
  // instead (never a point within min_distance of the data).
  const auto longer =
      test_tools::run_optimizer("dycors:median_cap=false,model_minimum=true,weights=[0]", plane, 40, 1);
  std::size_t at_corner = 0;
  for (const auto& e : longer.trace) at_corner += e.f < -1.0 + 1e-9 ? 1 : 0;
  EXPECT_EQ(at_corner, 1u);
}

TEST(Dycors, GlobalStepProposesFarFromTheData) {
  // With weights = [0] the score is the distance alone, so each proposal is the candidate farthest from
  // the data. global_step draws the candidates over the whole box, so that proposal lies in a large hole of
  // the design; DYCORS's own candidates stay within a few σ = 0.01 of the best point, so theirs is close.
  const auto p = problem("branin");
  const auto nearest_to_earlier = [&](const Result& r, std::size_t k) {
    const auto bx = p->bounds();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < k; ++i) {
      double s2 = 0.0;
      for (std::size_t j = 0; j < 2; ++j) {
        const double w = bx.upper[j] - bx.lower[j];
        s2 += std::pow((r.trace[k].x[j] - r.trace[i].x[j]) / w, 2);
      }
      best = std::min(best, std::sqrt(s2));
    }
    return best;
  };
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const std::string small = "sigma_init=0.01,sigma_min=0.005,sigma_max=0.01,weights=[0]";
    const auto global = test_tools::run_optimizer("dycors:global_step=true," + small, *p, 7, seed);
    const auto local = test_tools::run_optimizer("dycors:" + small, *p, 7, seed);
    // Six design points in the unit square leave holes of radius > 0.2; 100 normal steps of σ = 0.01
    // (reflected) stay within 0.1 of the best point (measured on seeds 1-3: global 0.43-0.53, local
    // 0.031-0.036).
    EXPECT_GT(nearest_to_earlier(global, 6), 0.2) << "seed " << seed;
    EXPECT_LT(nearest_to_earlier(local, 6), 0.1) << "seed " << seed;
  }
}

TEST(Dycors, InvalidOptionsNameTheOption) {
  const auto& reg = optimizer_registry();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dycors:batch_size=0", "dycors: option 'batch_size' must be >= 1, got 0"},
      {"dycors:sigma_init=0", "option 'sigma_init' must be in (0, 1], got 0"},
      {"dycors:sigma_min=0.5", "option 'sigma_min' must be in (0, sigma_init = 0.2], got 0.5"},
      {"dycors:sigma_max=0.1", "option 'sigma_max' must be >= sigma_init = 0.2, got 0.1"},
      {"dycors:weights=[0.5;1.5]", "option 'weights' must be in [0, 1] each, got 1.5"},
      {"dycors:weights=[]", "option 'weights' must not be empty"},
      {"dycors:success_tolerance=0", "option 'success_tolerance' must be >= 1, got 0"},
      {"dycors:improvement=-1", "option 'improvement' must be >= 0, got -1"},
      {"dycors:min_distance=0", "option 'min_distance' must be > 0, got 0"},
      {"dycors:boundary=wrap", "option 'boundary' must be reflect or project, got 'wrap'"},
      {"dycors:bogus=1", "bogus"},
  };
  for (const auto& [spec, fragment] : cases)
    test_tools::expect_error_containing([&] { reg.create(spec); }, fragment, spec);
  // initial_points is checked against the problem's dimension.
  auto opt = reg.create("dycors:initial_points=3");
  ProblemInfo info{3, {{0, 0, 0}, {1, 1, 1}}, std::nullopt, {"a", "b", "c"}, 1};
  test_tools::expect_error_containing([&] { opt->initialize(info); },
                                      "option 'initial_points' must be 0 or >= d + 1 = 4",
                                      "initial_points=3");
}

TEST(Dycors, SpecRoundTripsAndIsListed) {
  const auto opt = optimizer_registry().create("dycors:batch_size=2");
  EXPECT_EQ(optimizer_registry().create(opt->spec())->options_json(), opt->options_json());
  const auto* entry = optimizer_registry().find("dycors");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->options.size(), 18u);
}

}  // namespace
}  // namespace tmdopt::optim
