// COCO statistics on hand-made runs: ERT per target, the ECDF over (function, target, run) triples, the
// fixed-budget medians, the reference of problems without an optimum, and ert.csv round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "experiment/bbob_suite.hpp"
#include "experiment/statistics.hpp"

namespace tmdopt::experiment {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RunHistory run(std::uint64_t instance, std::vector<Step> steps, std::vector<Sample> samples,
               std::uint64_t evaluations) {
  RunHistory h;
  h.optimizer = "a";
  h.suite = "bbob";
  h.function = "1";
  h.function_id = 1;
  h.dimension = 2;
  h.instance = instance;
  h.f_opt = 0.0;
  h.evaluations = evaluations;
  h.budget = 20;
  h.best_f = steps.back().best_f;
  h.steps = std::move(steps);
  h.samples = std::move(samples);
  return h;
}

std::vector<RunHistory> two_runs() {
  // run 1: Δf 50 at evaluation 1, 1e-9 at 10, ends at 10 (stopped at the final target);
  // run 2: Δf 200 at 1, 0.5 at 5, ends at 20 (its budget).
  return {run(1, {{1, 50}, {10, 1e-9}}, {{1, 50, 50}, {2, 60, 50}, {4, 70, 50}, {10, 1e-9, 1e-9}}, 10),
          run(2, {{1, 200}, {5, 0.5}},
              {{1, 200, 200}, {2, 300, 200}, {4, 300, 200}, {10, 9, 0.5}, {20, 9, 0.5}}, 20)};
}

const ErtRow& row_at(const Statistics& s, double target) {
  for (const auto& r : s.ert)
    if (std::abs(r.target / target - 1.0) < 1e-9) return r;
  throw std::runtime_error("no row");
}

TEST(Statistics, ErtPerTargetByHand) {
  const Statistics s = compute_statistics(two_runs(), {});
  ASSERT_EQ(s.ert.size(), 51u);
  // Δf <= 100: hits at 1 and 5 → (1 + 5) / 2
  EXPECT_DOUBLE_EQ(row_at(s, 100).ert, 3.0);
  EXPECT_EQ(row_at(s, 100).successes, 2u);
  // Δf <= 1: hits at 10 and 5 → 7.5
  EXPECT_DOUBLE_EQ(row_at(s, 1).ert, 7.5);
  // Δf <= 0.1 and 1e-8: run 1 at 10, run 2 fails after 20 → 30
  EXPECT_DOUBLE_EQ(row_at(s, 0.1).ert, 30.0);
  EXPECT_DOUBLE_EQ(row_at(s, 1e-8).ert, 30.0);
  EXPECT_EQ(row_at(s, 1e-8).successes, 1u);
  EXPECT_EQ(row_at(s, 1e-8).runs, 2u);
  // Bootstrap of {hit 10, miss 20}: resample ERTs 10, 30, inf → 95% interval [10, inf].
  EXPECT_DOUBLE_EQ(row_at(s, 1e-8).ert_low, 10.0);
  EXPECT_EQ(row_at(s, 1e-8).ert_high, kInf);
  // All runs hit 100 at 1 and 5: resample ERTs lie in [1, 5], the interval brackets 3.
  EXPECT_GE(row_at(s, 100).ert_low, 1.0);
  EXPECT_LE(row_at(s, 100).ert_high, 5.0);
  EXPECT_LE(row_at(s, 100).ert_low, 3.0);
  EXPECT_GE(row_at(s, 100).ert_high, 3.0);
}

TEST(Statistics, EcdfCountsFunctionTargetRunTriples) {
  const Statistics s = compute_statistics(two_runs(), {});
  const EcdfCurve* all = nullptr;
  for (const auto& c : s.ecdf)
    if (c.group == "all") all = &c;
  ASSERT_NE(all, nullptr);
  EXPECT_EQ(all->trials, 102u);  // 51 targets x 2 runs
  ASSERT_FALSE(all->x.empty());
  EXPECT_DOUBLE_EQ(all->x.front(), 0.0);
  EXPECT_DOUBLE_EQ(all->x.back(), 1.0);  // log10(20 / 2)
  // x = 0 (2 evaluations): only run 1's Δf 50 <= 10^(2 - k/5) for k = 0, 1 → 2 / 102
  EXPECT_DOUBLE_EQ(all->fraction.front(), 2.0 / 102.0);
  // at the budget: run 1 all 51; run 2 the targets >= 0.5, k = 0..11 → 63 / 102
  EXPECT_DOUBLE_EQ(all->fraction.back(), 63.0 / 102.0);
  // f1 is separable: the group curve equals the all-functions curve; other groups have no runs
  int groups = 0;
  for (const auto& c : s.ecdf) {
    if (c.group == bbob_group_key(0)) {
      EXPECT_EQ(c.fraction, all->fraction);
    }
    ++groups;
  }
  EXPECT_EQ(groups, 2);
}

TEST(Statistics, FixedBudgetMedians) {
  const Statistics s = compute_statistics(two_runs(), {});
  ASSERT_EQ(s.fixed_budget.size(), 1u);
  const auto& f = s.fixed_budget[0];
  EXPECT_EQ(f.budgets, (std::vector<std::uint64_t>{2, 4, 10, 20}));  // D {1, 2, 5} 10^k <= 20
  // medians of two values are their means: at 2 (50, 200), 4 (50, 200), 10 (1e-9, 0.5), 20 (1e-9, 0.5)
  EXPECT_DOUBLE_EQ(f.median_delta_f[0], 125.0);
  EXPECT_DOUBLE_EQ(f.median_delta_f[1], 125.0);
  EXPECT_DOUBLE_EQ(f.median_delta_f[2], (1e-9 + 0.5) / 2);
  EXPECT_DOUBLE_EQ(f.median_delta_f[3], (1e-9 + 0.5) / 2);
}

TEST(Statistics, WithoutAnOptimumTheReferenceIsTheBestSeenPerInstance) {
  auto runs = two_runs();
  for (auto& r : runs) {
    r.suite = "vbtmd";
    r.f_opt.reset();
    r.instance = 1;
    for (auto& st : r.steps) st.best_f += 7.0;  // f = 7 + Δf above
    r.best_f += 7.0;
  }
  EXPECT_DOUBLE_EQ(reference_of(runs[1], runs), 7.0 + 1e-9);
  const Statistics s = compute_statistics(runs, {});
  // Δf <= 1e-8 relative to the best seen: only run 1 (at 10); run 2 ends at 20 → 30
  EXPECT_DOUBLE_EQ(row_at(s, 1e-8).ert, 30.0);
  ASSERT_EQ(s.references.size(), 1u);
  EXPECT_NE(s.references[0].find("best f seen for the instance over the whole campaign"), std::string::npos);
}

TEST(Statistics, ErtCsvRoundTripsAndHasTheDocumentedHeader) {
  const Statistics s = compute_statistics(two_runs(), {});
  const std::string csv = ert_csv(s.ert);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "optimizer,suite,function,dimension,target_delta_f,ert,ert_low,ert_high,successes,runs");
  EXPECT_NE(csv.find(",inf,"), std::string::npos);
  const auto back = read_ert_csv(csv);
  ASSERT_EQ(back.size(), s.ert.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].target, s.ert[i].target);
    EXPECT_EQ(back[i].ert, s.ert[i].ert);
    EXPECT_EQ(back[i].ert_low, s.ert[i].ert_low);
    EXPECT_EQ(back[i].ert_high, s.ert[i].ert_high);
    EXPECT_EQ(back[i].successes, s.ert[i].successes);
  }
}

TEST(Statistics, BootstrapIsSeeded) {
  const auto a = compute_statistics(two_runs(), {.resamples = 1000, .seed = 5});
  const auto b = compute_statistics(two_runs(), {.resamples = 1000, .seed = 5});
  EXPECT_EQ(ert_csv(a.ert), ert_csv(b.ert));
}

}  // namespace
}  // namespace tmdopt::experiment
