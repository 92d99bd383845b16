// COCO's simulated restarts on hand-made runs with known answers: the derandomized first pick, restarts
// adding whole failed runs, the mean equal to the ERT, and the restart ECDFs of compute_statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "experiment/simulated_restarts.hpp"
#include "experiment/statistics.hpp"

namespace tmdopt::experiment {
namespace {

TEST(SimulatedRestarts, AllRunsSuccessfulGiveTheirHitsInEqualShares) {
  std::mt19937_64 rng(1);
  const auto s = simulated_runtimes({30, 10, 20}, {30, 10, 20}, 7, rng);  // 7 -> 9, a multiple of 3
  EXPECT_EQ(s, (std::vector<std::uint64_t>{10, 10, 10, 20, 20, 20, 30, 30, 30}));
}

TEST(SimulatedRestarts, NoSuccessGivesNothing) {
  std::mt19937_64 rng(1);
  EXPECT_TRUE(simulated_runtimes({0, 0}, {100, 100}, 10, rng).empty());
  EXPECT_THROW(simulated_runtimes({0, 1}, {100}, 10, rng), std::invalid_argument);
}

// One run hits at 10, one fails after 100: half the samples start on the success (exactly 10); the other
// half are 100 K + 10 with K >= 1 failed picks, K - 1 geometric with p = 1/2 (mean 2, so 210). The mean
// of all is the ERT (10 + 100) / 1 = 110 (cocopp toolsstats.drawSP_from_dataset states the same).
TEST(SimulatedRestarts, FailedPicksAddWholeRunsAndTheMeanIsTheErt) {
  std::mt19937_64 rng(7);
  const std::size_t n = 20000;
  const auto s = simulated_runtimes({10, 0}, {10, 100}, n, rng);
  ASSERT_EQ(s.size(), n);
  EXPECT_EQ(std::count(s.begin(), s.end(), 10u), static_cast<long>(n / 2)) << "first picks";
  for (auto v : s) EXPECT_EQ(v % 100, 10u);
  const double mean = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(n);
  // sd of 100 K with K - 1 geometric(1/2): 100 sqrt(2) ~ 141 over n/2 samples, half of it in the mean
  EXPECT_NEAR(mean, 110.0, 5 * 0.5 * 141.5 / std::sqrt(n / 2.0));
}

// compute_statistics: a restart ECDF reaches past the budget, equals the plain one before the first
// failure can be restarted, and reaches 1 for a target every instance would reach by restarting.
TEST(SimulatedRestarts, RestartEcdfsRunPastTheBudget) {
  std::vector<RunHistory> runs;
  for (std::uint64_t i = 1; i <= 2; ++i) {
    RunHistory h;
    h.optimizer = "o";
    h.suite = "bbob";
    h.function = "1";
    h.function_id = 1;
    h.dimension = 2;
    h.instance = i;
    h.f_opt = 0.0;
    h.budget = 200;
    h.evaluations = i == 1 ? 20 : 200;                                     // run 1 stops at the final target
    h.steps = {{1, 1000.0}, {i == 1 ? 20u : 150u, i == 1 ? 1e-9 : 50.0}};  // run 2 ends at Δf = 50
    h.best_f = h.steps.back().best_f;
    runs.push_back(h);
  }
  StatisticsOptions o;
  o.resamples = 10;
  o.restart_samples = 1000;
  const Statistics st = compute_statistics(runs, o);
  const EcdfCurve* plain = nullptr;
  const EcdfCurve* restarted = nullptr;
  for (const auto& c : st.ecdf)
    if (c.group == "all") plain = &c;
  for (const auto& c : st.ecdf_restarts)
    if (c.group == "all") restarted = &c;
  ASSERT_NE(plain, nullptr);
  ASSERT_NE(restarted, nullptr);
  EXPECT_EQ(plain->trials, 51u * 2u);
  EXPECT_EQ(restarted->trials, 51u * 1000u);
  EXPECT_NEAR(plain->x.back(), 2.0, 1e-12);  // log10(200 / 2)
  EXPECT_NEAR(restarted->x.back(), 4.0, 1e-12);
  // plain at the budget: run 1 reaches all 51 targets, run 2 the 5 targets 100 ... 63.1 ... >= 50 (k <= 1)
  EXPECT_DOUBLE_EQ(plain->fraction.back(), (51.0 + 2.0) / 102.0);
  // with restarts every target is reached (run 1 reaches all), so the curve ends at 1
  EXPECT_DOUBLE_EQ(restarted->fraction.back(), 1.0);
  // at x = 1 (20 evaluations): no restart has happened yet (a failed pick costs 200), so the restart
  // fraction is the plain one
  EXPECT_NEAR(restarted->fraction[10], plain->fraction[10], 0.03);
}

}  // namespace
}  // namespace tmdopt::experiment
