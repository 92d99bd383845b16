// `grid` (ergodic search, Liu, Li & Yu 2019 sec. 6.2): exactly the n^d points with the right coordinates,
// in blocks, the exact optimum when it is a grid point, the max_points guard, options and the registry.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/expect_error.hpp"
#include "common/optimizer_test_tools.hpp"
#include "optim/grid_search.hpp"
#include "optim/registry.hpp"

namespace tmdopt::optim {
namespace {

/// f(x) = sum_i w_i (x_i - c_i)^2 + f0 on a given box; when c is a grid point, min over the grid = f0.
class Quadratic : public Problem {
 public:
  Quadratic(Bounds box, Point centre, double f0) : box_(std::move(box)), c_(std::move(centre)), f0_(f0) {}
  std::string name() const override { return "test_quadratic"; }
  std::size_t dimension() const override { return c_.size(); }
  Bounds bounds() const override { return box_; }
  double evaluate(const Point& x) const override {
    double f = f0_;
    for (std::size_t i = 0; i < x.size(); ++i)
      f += static_cast<double>(i + 1) * (x[i] - c_[i]) * (x[i] - c_[i]);
    return f;
  }

 private:
  Bounds box_;
  Point c_;
  double f0_;
};

TEST(GridSearch, VisitsExactlyEveryGridPointInOdometerOrderInBlocks) {
  // Box [-1, 2] x [0, 4] with 4 x 5 points: x0 in {-1, 0, 1, 2}, x1 in {0, 1, 2, 3, 4} (exact doubles).
  Quadratic p({{-1.0, 0.0}, {2.0, 4.0}}, {0.3, 0.7}, 0.0);
  const auto r = test_tools::run_optimizer("grid:points=[4;5],batch=7", p, 1000, 0);
  test_tools::expect_within_budget(r, 1000);
  EXPECT_EQ(r.termination, Termination::kCompleted) << r.message;
  ASSERT_EQ(r.evaluations, 20u);
  EXPECT_EQ(r.iterations, 3u);  // blocks of 7, 7, 6
  std::size_t k = 0;
  for (int j1 = 0; j1 < 5; ++j1)
    for (int j0 = 0; j0 < 4; ++j0, ++k) {
      EXPECT_EQ(r.trace[k].x, (Point{-1.0 + j0, 0.0 + j1})) << "entry " << k;
    }
}

TEST(GridSearch, CountsAndDistinctPointsIn3D) {
  Quadratic p({{0.0, -1.0, 10.0}, {1.0, 1.0, 20.0}}, {0.0, 0.0, 10.0}, 0.0);
  const auto r = test_tools::run_optimizer("grid:points=5", p, 1000, 0);
  ASSERT_EQ(r.evaluations, 125u);  // 5^3
  std::set<Point> seen;
  for (const auto& e : r.trace) {
    EXPECT_TRUE(p.bounds().contains(e.x));
    seen.insert(e.x);
  }
  EXPECT_EQ(seen.size(), 125u);
  // Endpoints are included exactly, and the spacing is (u - l)/(n - 1).
  std::set<double> x2;
  for (const auto& x : seen) x2.insert(x[2]);
  EXPECT_EQ(x2, (std::set<double>{10.0, 12.5, 15.0, 17.5, 20.0}));
}

TEST(GridSearch, FindsTheExactOptimumWhenItIsAGridPoint) {
  // Box [0, 2] x [-1, 3], 9 points each: spacing 0.25 and 0.5; c = (1.25, 2.5) is a grid point.
  Quadratic p({{0.0, -1.0}, {2.0, 3.0}}, {1.25, 2.5}, 0.5);
  const auto r = test_tools::run_optimizer("grid:points=9", p, 1000, 0);
  EXPECT_EQ(r.evaluations, 81u);
  EXPECT_EQ(r.best_f, 0.5);
  EXPECT_EQ(r.best_x, (Point{1.25, 2.5}));
  EXPECT_NE(r.message.find("81 points"), std::string::npos) << r.message;
}

TEST(GridSearch, BudgetStopsItPartWay) {
  Quadratic p({{-1.0, 0.0}, {2.0, 4.0}}, {0.3, 0.7}, 0.0);
  const auto r = test_tools::run_optimizer("grid:points=[4;5],batch=6", p, 10, 0);
  test_tools::expect_within_budget(r, 10);
  EXPECT_EQ(r.termination, Termination::kMaxEvaluations);
  EXPECT_EQ(r.evaluations, 10u);
}

TEST(GridSearch, RefusesAstronomicalGridsNamingTheirSize) {
  Quadratic p({{0, 0, 0}, {1, 1, 1}}, {0, 0, 0}, 0);
  try {
    test_tools::run_optimizer("grid:points=1000", p, 10, 0);
    FAIL() << "a 1e9-point grid was accepted";
  } catch (const InvalidOption& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("1000000000 points"), std::string::npos) << m;
    EXPECT_NE(m.find("'max_points' = 1000000"), std::string::npos) << m;
  }
  // Beyond 2^64 points: the size is reported approximately, never wrapped around.
  Quadratic big(Bounds{Point(10, 0.0), Point(10, 1.0)}, Point(10, 0.0), 0);
  try {
    test_tools::run_optimizer("grid:points=1000000", big, 10, 0);
    FAIL() << "a 1e60-point grid was accepted";
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("about 1e+60"), std::string::npos) << e.what();
  }
  // Raising the limit admits the grid.
  EXPECT_NO_THROW(test_tools::run_optimizer("grid:points=11,max_points=1331", p, 2000, 0));
  EXPECT_THROW(test_tools::run_optimizer("grid:points=11,max_points=1330", p, 2000, 0), InvalidOption);
}

TEST(GridSearch, PointsZeroFitsTheGridToTheBudget) {
  // Budget 100 in 2-D: 10 x 10 = 100 points (11^2 = 121 would not fit); in 3-D 4^3 = 64 (5^3 = 125).
  Quadratic p2({{0, 0}, {1, 1}}, {0.3, 0.3}, 0), p3({{0, 0, 0}, {1, 1, 1}}, {0, 0, 0}, 0);
  const auto r2 = test_tools::run_optimizer("grid:points=0", p2, 100, 0);
  EXPECT_EQ(r2.evaluations, 100u);
  EXPECT_EQ(r2.termination, Termination::kCompleted) << r2.message;
  const auto r3 = test_tools::run_optimizer("grid:points=0", p3, 100, 0);
  EXPECT_EQ(r3.evaluations, 64u);
  // boundary_grid in 2-D: n^2 - (n-2)^2 = 4n - 4 <= 100 gives n = 26, 100 boundary points.
  const auto b2 = test_tools::run_optimizer("boundary_grid:points=0", p2, 100, 0);
  EXPECT_EQ(b2.evaluations, 100u);
  EXPECT_EQ(b2.termination, Termination::kCompleted) << b2.message;
  // 20-D, budget 50: even 2^20 exceeds it; n = 2, max_points does not apply, the budget stops the run.
  Quadratic p20(Bounds{Point(20, 0.0), Point(20, 1.0)}, Point(20, 0.0), 0);
  const auto r20 = test_tools::run_optimizer("grid:points=0", p20, 50, 0);
  EXPECT_EQ(r20.evaluations, 50u);
  EXPECT_EQ(r20.termination, Termination::kMaxEvaluations);
}

void expect_invalid(const std::string& spec, const std::string& needle) {
  test_tools::expect_error_containing([&] { optimizer_registry().create(spec); }, needle, spec);
}

TEST(GridSearch, InvalidOptionsNameTheOptionAndValue) {
  expect_invalid("grid:points=1", "'points' must hold integers in [2, 1000000], got 1");
  expect_invalid("grid:points=[3;2.5]", "got 2.5");
  expect_invalid("grid:batch=0", "'batch' must be >= 1, got 0");
  expect_invalid("grid:max_points=0", "'max_points' must be >= 1, got 0");
  expect_invalid("grid:pionts=3", "unknown option 'pionts'");
  // A per-variable list of the wrong length is refused when the problem's dimension is known.
  Quadratic p({{0, 0}, {1, 1}}, {0, 0}, 0);
  try {
    test_tools::run_optimizer("grid:points=[3;4;5]", p, 10, 0);
    FAIL();
  } catch (const InvalidOption& e) {
    EXPECT_NE(std::string(e.what()).find("must have 1 or 2 entries"), std::string::npos) << e.what();
  }
}

TEST(GridSearch, SpecRoundTripsThroughTheRegistry) {
  const auto a = optimizer_registry().create("grid:points=[3;4],batch=5");
  const auto b = optimizer_registry().create(a->spec());
  EXPECT_EQ(a->options_json(), b->options_json());
  EXPECT_EQ(a->options_json()["points"], nlohmann::json::parse("[3.0, 4.0]"));
  EXPECT_EQ(a->options_json()["batch"], 5);
  const auto* entry = optimizer_registry().find("grid");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->options.size(), 3u);
}

}  // namespace
}  // namespace tmdopt::optim
