// The RBF model's gradient (against central differences of the model itself) and the surrogate's
// minimiser (surrogate_minimum.hpp): exact on a model that is linear, close to the minimiser of a fitted
// quadratic, never worse than its starts, deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/random_points.hpp"
#include "optim/rbf_interpolant.hpp"
#include "optim/surrogate_minimum.hpp"

namespace tmdopt::optim {
namespace {

std::vector<Point> random_points(std::size_t n, std::size_t d, std::uint64_t seed) {
  return test_tools::random_unit_points(n, d, seed);
}

RbfInterpolant fitted(const std::vector<Point>& xs, double (*f)(const Point&)) {
  RbfInterpolant s(xs.front().size());
  s.add_points(xs);
  std::vector<double> fs;
  for (const auto& x : xs) fs.push_back(f(x));
  s.fit(fs);
  return s;
}

double bowl(const Point& x) {  // minimum 0 at (0.3, 0.7)
  return (x[0] - 0.3) * (x[0] - 0.3) + 2.0 * (x[1] - 0.7) * (x[1] - 0.7);
}

TEST(RbfGradient, MatchesCentralDifferencesOfTheModel) {
  const auto xs = random_points(30, 3, 11);
  const auto s = fitted(xs, [](const Point& x) { return std::sin(4.0 * x[0]) * x[1] + std::exp(x[2]); });
  const double h = 1e-6;
  for (const auto& x : random_points(20, 3, 12)) {
    const Point g = s.gradient(x);
    for (std::size_t j = 0; j < 3; ++j) {
      Point a = x, b = x;
      a[j] += h, b[j] -= h;
      EXPECT_NEAR(g[j], (s.evaluate(a) - s.evaluate(b)) / (2 * h), 1e-6) << "component " << j;
    }
  }
  // At a data point the kernel terms vanish with r, so the gradient is still defined (no 0/0).
  for (double g : s.gradient(xs[3])) EXPECT_TRUE(std::isfinite(g));
}

TEST(SurrogateMinimum, LinearModelGoesExactlyToTheCorner) {
  // f lies in the linear tail's space, so s = f everywhere and its minimum over the cube is the corner
  // (1, 0) with s = 2 − 1 = 1, from any start.
  const auto s = fitted(random_points(10, 2, 3), [](const Point& x) { return 2.0 - x[0] + 3.0 * x[1]; });
  const auto m = minimize_surrogate(s, {{0.5, 0.5}, {0.9, 0.1}});
  EXPECT_NEAR(m.u[0], 1.0, 1e-9);
  EXPECT_NEAR(m.u[1], 0.0, 1e-9);
  EXPECT_NEAR(m.value, 1.0, 1e-9);
}

TEST(SurrogateMinimum, FindsTheMinimiserOfAFittedQuadratic) {
  const auto s = fitted(random_points(60, 2, 5), bowl);
  const auto m = minimize_surrogate(s, {{0.9, 0.1}});
  // The interpolant of 60 points reproduces the bowl to ~1e-3 (measured: |u − u*| = 3e-3).
  EXPECT_NEAR(m.u[0], 0.3, 1e-2);
  EXPECT_NEAR(m.u[1], 0.7, 1e-2);
  EXPECT_LT(m.value, s.evaluate({0.9, 0.1}));
  EXPECT_LE(m.value, s.evaluate({0.3, 0.7}) + 1e-12);  // a local minimiser: no worse than the true one
  const auto again = minimize_surrogate(s, {{0.9, 0.1}});
  EXPECT_EQ(m.u, again.u);  // deterministic
}

TEST(SurrogateMinimum, NeverWorseThanItsStartsAndRejectsNone) {
  const auto s =
      fitted(random_points(25, 3, 8), [](const Point& x) { return std::cos(7 * x[0]) + x[1] * x[2]; });
  const auto starts = random_points(4, 3, 9);
  const auto m = minimize_surrogate(s, starts);
  for (const auto& x : starts) EXPECT_LE(m.value, s.evaluate(x));
  for (double t : m.u) EXPECT_TRUE(t >= 0.0 && t <= 1.0);
  EXPECT_NEAR(m.value, s.evaluate(m.u), 1e-12);
  EXPECT_THROW(minimize_surrogate(s, {}), InvalidInput);
}

}  // namespace
}  // namespace tmdopt::optim
