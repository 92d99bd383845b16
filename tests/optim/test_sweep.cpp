// `sweep` (the single-variable method, Liu, Li & Yu 2019 sec. 6.1): one batch per 1-D sweep, the grid-best
// value of a separable quadratic in one pass, the hand-computed passes on a coupled quadratic, order by name
// or index, explicit ranges, the start point, options and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/expect_error.hpp"
#include "common/optimizer_test_tools.hpp"
#include "optim/grid_lattice.hpp"
#include "optim/registry.hpp"
#include "optim/sweep_search.hpp"

namespace tmdopt::optim {
namespace {

/// A problem from a lambda, with optional names and start point.
class FunctionProblem : public Problem {
 public:
  FunctionProblem(Bounds box, std::function<double(const Point&)> f, std::vector<std::string> names = {},
                  std::optional<Point> start = std::nullopt)
      : box_(std::move(box)), f_(std::move(f)), names_(std::move(names)), start_(std::move(start)) {}
  std::string name() const override { return "test_function"; }
  std::size_t dimension() const override { return box_.dimension(); }
  Bounds bounds() const override { return box_; }
  double evaluate(const Point& x) const override { return f_(x); }
  std::optional<Point> start_point() const override { return start_; }
  std::vector<std::string> variable_names() const override {
    return names_.empty() ? Problem::variable_names() : names_;
  }

 private:
  Bounds box_;
  std::function<double(const Point&)> f_;
  std::vector<std::string> names_;
  std::optional<Point> start_;
};

double separable(const Point& x) {
  return (x[0] - 0.3) * (x[0] - 0.3) + 2 * (x[1] + 0.6) * (x[1] + 0.6) + 3 * (x[2] - 1.1) * (x[2] - 1.1);
}

TEST(SweepSearch, SeparableQuadraticReachesTheGridBestInOnePass) {
  // Box [-1,1] x [-1,1] x [0,2], 9 points: spacing 0.25 (exact). The grid best, by brute force over all
  // 9^3 points, is at (0.25, -0.5, 1.0); one pass of 3 sweeps from the centre reaches it.
  const Bounds box{{-1, -1, 0}, {1, 1, 2}};
  FunctionProblem p(box, separable);
  double brute = INFINITY;
  Point brute_x;
  const GridLattice lattice(box, {9, 9, 9});
  std::vector<std::size_t> idx(3, 0);
  do {
    const Point x = lattice.point(idx);
    if (separable(x) < brute) brute = separable(x), brute_x = x;
  } while (lattice.next(idx));
  ASSERT_EQ(brute_x, (Point{0.25, -0.5, 1.0}));

  SweepSearch sweep(SweepOptions{.points = {9}});
  const auto r = test_tools::run_optimizer(sweep, p, 1000, 0);
  EXPECT_EQ(r.termination, Termination::kCompleted) << r.message;
  EXPECT_EQ(r.evaluations, 27u);  // 3 sweeps of 9
  EXPECT_EQ(r.iterations, 3u);
  EXPECT_EQ(r.best_f, brute);
  EXPECT_EQ(r.best_x, brute_x);
  EXPECT_EQ(sweep.current(), brute_x);
  // The first sweep moves x0 with x1, x2 at the centre (0, 1).
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(r.trace[k].x, (Point{-1.0 + 0.25 * k, 0.0, 1.0}));
}

// f = x0^2 + x1^2 + 1.2 x0 x1 + x1 on [-2, 2]^2 with 5 points (grid {-2, -1, 0, 1, 2}), start (2, 2).
double coupled(const Point& x) {
  return x[0] * x[0] + x[1] * x[1] + 1.2 * x[0] * x[1] + x[1];
}

TEST(SweepSearch, CoupledQuadraticFollowsTheHandComputedPasses) {
  FunctionProblem p({{-2, -2}, {2, 2}}, coupled, {}, Point{2.0, 2.0});
  // Pass 1. Sweep x0 at x1 = 2: x0^2 + 2.4 x0 + 6 = 5.2, 4.6, 6, 9.4, 14.8 -> x0 = -1.
  //         Sweep x1 at x0 = -1: x1^2 - 0.2 x1 + 1 = 5.4, 2.2, 1, 1.8, 4.6 -> x1 = 0, f = 1.
  // (The grid minimum is -0.2 at (1, -1): one pass does not reach it on a coupled f.)
  SweepSearch one(SweepOptions{.points = {5}});
  const auto r1 = test_tools::run_optimizer(one, p, 1000, 0);
  ASSERT_EQ(r1.evaluations, 10u);
  const double expected_first[] = {5.2, 4.6, 6.0, 9.4, 14.8};
  const double expected_second[] = {5.4, 2.2, 1.0, 1.8, 4.6};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(r1.trace[k].x, (Point{-2.0 + k, 2.0}));
    EXPECT_NEAR(r1.trace[k].f, expected_first[k], 1e-12);
    EXPECT_EQ(r1.trace[5 + k].x, (Point{-1.0, -2.0 + k}));
    EXPECT_NEAR(r1.trace[5 + k].f, expected_second[k], 1e-12);
  }
  EXPECT_EQ(one.current(), (Point{-1.0, 0.0}));
  EXPECT_EQ(r1.best_f, 1.0);

  // Pass 2. Sweep x0 at x1 = 0: x0^2 -> x0 = 0 (f = 0). Sweep x1 at x0 = 0: x1^2 + x1 = 2, 0, 0, 2, 6:
  // a tie between -1 and 0, and the first of equal values is kept -> x1 = -1, f = 0.
  SweepSearch two(SweepOptions{.points = {5}, .passes = 2});
  const auto r2 = test_tools::run_optimizer(two, p, 1000, 0);
  EXPECT_EQ(r2.evaluations, 20u);
  EXPECT_EQ(two.current(), (Point{0.0, -1.0}));
  EXPECT_EQ(r2.best_f, 0.0);
  EXPECT_EQ(r2.iterations, 4u);
}

TEST(SweepSearch, OrderByNameOrIndexAndExplicitRanges) {
  // Variables (mu, alpha, zeta); sweep zeta over [0, 0.8] (the paper's range, 5 points) then alpha over
  // [0.5, 1.5] (3 points); mu is not swept and stays at the start.
  const Bounds box{{0.001, 0.2, 0.0}, {0.05, 2.2, 1.0}};
  auto f = [](const Point& x) { return (x[1] - 1.0) * (x[1] - 1.0) + (x[2] - 0.35) * (x[2] - 0.35) + x[0]; };
  FunctionProblem p(box, f, {"mu", "alpha", "zeta"}, Point{0.03, 0.9709, 0.1015});
  for (const std::string spec : {"sweep:order=[zeta;alpha],points=[2;3;5],ranges=[0.001;0.05;0.5;1.5;0;0.8]",
                                 "sweep:order=[2;1],points=[2;3;5],ranges=[0.001;0.05;0.5;1.5;0;0.8]"}) {
    const auto r = test_tools::run_optimizer(spec, p, 1000, 0);
    ASSERT_EQ(r.evaluations, 8u) << spec;
    // zeta sweep at (mu, alpha) = start: zeta in {0, 0.2, 0.4, 0.6, 0.8}; best 0.4 (|0.4 - 0.35| smallest).
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(r.trace[k].x[0], 0.03);
      EXPECT_EQ(r.trace[k].x[1], 0.9709);
      EXPECT_NEAR(r.trace[k].x[2], 0.2 * k, 1e-15);
    }
    // alpha sweep at zeta = 0.4: alpha in {0.5, 1.0, 1.5}; best 1.0.
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(r.trace[5 + k].x[1], 0.5 + 0.5 * k);
      EXPECT_NEAR(r.trace[5 + k].x[2], 0.4, 1e-15);
    }
    EXPECT_EQ(r.best_x[0], 0.03);
    EXPECT_EQ(r.best_x[1], 1.0);
    EXPECT_NEAR(r.best_f, 0.03 + 0.05 * 0.05, 1e-15);
  }
}

TEST(SweepSearch, StartsAtTheBoxCentreWithoutAStartPoint) {
  FunctionProblem p({{0, 10}, {4, 20}}, [](const Point& x) { return x[0] + x[1]; });
  const auto r = test_tools::run_optimizer("sweep:points=3,order=1", p, 100, 0);
  ASSERT_EQ(r.evaluations, 3u);
  EXPECT_EQ(r.trace[0].x, (Point{2.0, 10.0}));
  EXPECT_EQ(r.trace[2].x, (Point{2.0, 20.0}));
  EXPECT_EQ(r.best_f, 12.0);
}

TEST(SweepSearch, FailedValuesAreNeverChosen) {
  // f fails (NaN) for x0 < 0.5: the sweep keeps the best finite value.
  FunctionProblem p({{0, 0}, {1, 1}}, [](const Point& x) { return x[0] < 0.5 ? NAN : -x[0] * x[1]; });
  SweepSearch s(SweepOptions{.order = {"0"}, .points = {3}});
  const auto r = test_tools::run_optimizer(s, p, 100, 0);
  EXPECT_EQ(r.failed_evaluations, 1u);
  EXPECT_EQ(s.current(), (Point{1.0, 0.5}));
}

void expect_invalid(const std::function<void()>& make, const std::string& needle) {
  test_tools::expect_error_containing(make, needle, "sweep");
}

TEST(SweepSearch, InvalidOptionsNameTheOptionAndValue) {
  const auto& reg = optimizer_registry();
  expect_invalid([&] { reg.create("sweep:points=1"); }, "'points' must hold integers in [2, 1000000], got 1");
  expect_invalid([&] { reg.create("sweep:passes=0"); }, "'passes' must be >= 1, got 0");
  expect_invalid([&] { reg.create("sweep:ranges=[0;1;2]"); }, "'ranges' must hold lower/upper pairs, got 3");
  expect_invalid([&] { reg.create("sweep:ranges=[1;0]"); }, "got [1, 0]");
  FunctionProblem p({{0, 0}, {1, 1}}, [](const Point& x) { return x[0]; }, {"mu", "alpha"});
  expect_invalid([&] { test_tools::run_optimizer("sweep:order=[alpha;beta]", p, 10, 0); },
                 "'order' entry 'beta' is neither a variable name (mu, alpha) nor an index in [0, 1]");
  expect_invalid([&] { test_tools::run_optimizer("sweep:order=[1;alpha]", p, 10, 0); },
                 "names variable 'alpha' (index 1) twice");
  expect_invalid([&] { test_tools::run_optimizer("sweep:order=2", p, 10, 0); }, "entry '2'");
  expect_invalid([&] { test_tools::run_optimizer("sweep:ranges=[0;1;0;2]", p, 10, 0); },
                 "gives variable 'alpha' [0, 2], outside the box [0, 1]");
  expect_invalid([&] { test_tools::run_optimizer("sweep:ranges=[0;1]", p, 10, 0); }, "must have 4 numbers");
  expect_invalid([&] { test_tools::run_optimizer("sweep:points=[3;4;5]", p, 10, 0); }, "must have 1 or 2");
}

TEST(SweepSearch, SpecRoundTripsThroughTheRegistry) {
  const auto a = optimizer_registry().create("sweep:order=[zeta;alpha],points=[3;4;5],passes=2");
  const auto b = optimizer_registry().create(a->spec());
  EXPECT_EQ(a->options_json(), b->options_json());
  EXPECT_EQ(a->options_json()["order"], nlohmann::json::parse(R"(["zeta", "alpha"])"));
  const auto c = optimizer_registry().create("sweep:order=[2;1]");
  EXPECT_EQ(c->options_json()["order"], nlohmann::json::parse(R"(["2", "1"])"));
}

}  // namespace
}  // namespace tmdopt::optim
