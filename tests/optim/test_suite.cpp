// Campaigns: validation errors, quantiles, per-cell statistics, the ECDF grid and curve against hand
// computations, and a small end-to-end campaign on a test-only problem registry.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "common/expect_error.hpp"
#include "optim/campaign.hpp"

namespace tmdopt::optim {
namespace {

namespace fs = std::filesystem;

using test_tools::error_of;

nlohmann::json valid_campaign() {
  return nlohmann::json::parse(R"({
    "name": "t", "optimizers": ["random:batch_size=1", {"name": "random", "batch_size": 5}],
    "problems": ["bowl"], "seeds": [3, 4],
    "budget": {"max_evaluations": 300}, "target": {"absolute": 0.01}, "out": "x"})");
}

RunSummary run(const std::string& p, const std::string& o, double best, std::uint64_t evals,
               std::optional<std::uint64_t> hit) {
  RunSummary r;
  r.problem = p;
  r.optimizer = o;
  r.best_f = best;
  r.evaluations = evals;
  r.evaluations_to_target = hit;
  return r;
}

TEST(Campaign, ReadsAValidCampaign) {
  const Campaign c = Campaign::from_json(valid_campaign());
  EXPECT_EQ(c.optimizers, (std::vector<std::string>{"random:batch_size=1", "random:batch_size=5"}));
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{3, 4}));
  EXPECT_EQ(c.max_evaluations, 300u);
  EXPECT_FALSE(c.target.relative_to_known);
  EXPECT_DOUBLE_EQ(c.target.value, 0.01);
  EXPECT_TRUE(c.stop_at_target);
  EXPECT_FALSE(c.keep_trace);
  EXPECT_EQ(Campaign::from_json(c.to_json()).to_json(), c.to_json());  // round trip

  auto j = valid_campaign();
  j.erase("seeds");
  j["repeats"] = 3;
  j["target"] = {{"relative_to_known", 1e-8}};
  const Campaign r = Campaign::from_json(j);
  EXPECT_EQ(r.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_TRUE(r.target.relative_to_known);
  EXPECT_DOUBLE_EQ(r.target.for_problem("p", KnownOptimum{{0}, -2.0}), -2.0 + 1e-8);
  EXPECT_NE(error_of([&] { r.target.for_problem("nameless", std::nullopt); }).find("'nameless'"),
            std::string::npos);
}

TEST(Campaign, ValidationErrorsNameThePath) {
  auto expect_error = [](nlohmann::json j, const std::string& fragment) {
    const std::string e = error_of([&] { Campaign::from_json(j); });
    EXPECT_NE(e.find(fragment), std::string::npos) << "got: " << e;
  };
  auto j = valid_campaign();
  j["budgett"] = 1;
  expect_error(j, "campaign.budgett is not a known key");
  j = valid_campaign();
  j["budget"]["max_evals"] = 1;
  expect_error(j, "campaign.budget.max_evals is not a known key");
  j = valid_campaign();
  j["budget"]["max_evaluations"] = 0;
  expect_error(j, "campaign.budget.max_evaluations must be an integer >= 1, got 0");
  j = valid_campaign();
  j.erase("out");
  expect_error(j, "campaign.out is required");
  j = valid_campaign();
  j["repeats"] = 2;
  expect_error(j, "exactly one of 'seeds'");
  j = valid_campaign();
  j["seeds"] = {1, 1};
  expect_error(j, "campaign.seeds must be free of duplicates");
  j = valid_campaign();
  j["target"] = {{"absolute", 1}, {"relative_to_known", 1}};
  expect_error(j, "campaign.target: give exactly one");
  j = valid_campaign();
  j["target"] = {{"relative", 1}};
  expect_error(j, "campaign.target.relative is not a known key");
  j = valid_campaign();
  j["problems"] = {"bowl", "bowl"};
  expect_error(j, "campaign.problems[1]: 'bowl' is listed twice");
  j = valid_campaign();
  j["optimizers"] = nlohmann::json::array();
  expect_error(j, "campaign.optimizers must be a non-empty array");
  j = valid_campaign();
  j["optimizers"] = {"random:batch_size"};
  expect_error(j, "campaign.optimizers[0]: spec");
  expect_error(nlohmann::json::array(), "campaign must be a JSON object");
}

TEST(Campaign, RandomStartPointsPerSeed) {
  auto j = valid_campaign();
  EXPECT_FALSE(Campaign::from_json(j).random_start);
  j["start"] = "random";
  const Campaign c = Campaign::from_json(j);
  EXPECT_TRUE(c.random_start);
  EXPECT_EQ(Campaign::from_json(c.to_json()).to_json(), c.to_json());
  j["start"] = "centre";
  EXPECT_NE(error_of([&] { Campaign::from_json(j); }).find(R"(campaign.start must be "problem" or "random")"),
            std::string::npos)
      << error_of([&] { Campaign::from_json(j); });
  // In the box, repeatable, different per seed, and not the optimiser's own first draw from the seed.
  const Bounds box{{-1.0, 10.0}, {1.0, 20.0}};
  const Point a = random_start_point(box, 3);
  EXPECT_TRUE(box.contains(a));
  EXPECT_EQ(a, random_start_point(box, 3));
  EXPECT_NE(a, random_start_point(box, 4));
  std::mt19937_64 own(3);
  EXPECT_NE(a[0], std::uniform_real_distribution<double>(-1.0, 1.0)(own));
  // The formula written out equals libstdc++'s uniform_real_distribution on the same engine bit for bit
  // (the draw results/expensive was made with), and a few values are pinned for every library.
#ifdef __GLIBCXX__
  for (std::uint64_t s = 0; s < 500; ++s) {
    std::seed_seq seq{static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(s >> 32),
                      static_cast<std::uint32_t>(kRandomStartStream),
                      static_cast<std::uint32_t>(kRandomStartStream >> 32)};
    std::mt19937_64 rng(seq);
    const double x0 = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    const double x1 = std::uniform_real_distribution<double>(10.0, 20.0)(rng);
    EXPECT_EQ(random_start_point(box, s), (Point{x0, x1})) << "seed " << s;
  }
#endif
  EXPECT_EQ(random_start_point(box, 3), (Point{0.039690680070456619, 15.321467623594877}));
  // Over many seeds the starts are uniform: the mean of x1 over 2000 seeds is 15 within 5 standard errors.
  double sum = 0;
  for (std::uint64_t s = 0; s < 2000; ++s) sum += random_start_point(box, s)[1];
  EXPECT_NEAR(sum / 2000, 15.0, 5 * 10 / std::sqrt(12.0 * 2000));
}

TEST(Statistics, QuantileType7ByHand) {
  // n = 5: h = 4q -> q1 at x(1) = 2, median x(2) = 3, q3 x(3) = 4.
  EXPECT_DOUBLE_EQ(quantile({10, 1, 4, 3, 2}, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(quantile({10, 1, 4, 3, 2}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({10, 1, 4, 3, 2}, 0.75), 4.0);
  // n = 4: h = 0.75 -> 1 + 0.75 (2 - 1) = 1.75; median 2.5; q3 h = 2.25 -> 3.25.
  EXPECT_DOUBLE_EQ(quantile({4, 3, 2, 1}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile({4, 3, 2, 1}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 3, 2, 1}, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.3), 7.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(quantile({1, inf, inf}, 0.75), inf);
  EXPECT_THROW(quantile({}, 0.5), InvalidInput);
  EXPECT_THROW(quantile({1}, 1.5), InvalidInput);
}

TEST(Statistics, AggregateByHand) {
  const std::vector<RunSummary> runs = {
      run("p", "a", 0.5, 10, 10), run("p", "a", 3.0, 100, std::nullopt),
      run("p", "a", 0.1, 30, 30), run("p", "b", 9.0, 100, std::nullopt),
      run("q", "a", 1.0, 7, 7),
  };
  const auto cells = aggregate(runs);
  ASSERT_EQ(cells.size(), 3u);
  const CellStats& pa = cells[0];
  EXPECT_EQ(pa.problem, "p");
  EXPECT_EQ(pa.optimizer, "a");
  EXPECT_EQ(pa.runs, 3u);
  EXPECT_DOUBLE_EQ(pa.best_f_median, 0.5);
  EXPECT_DOUBLE_EQ(pa.best_f_q1, 0.3);   // h = 0.5 between 0.1 and 0.5
  EXPECT_DOUBLE_EQ(pa.best_f_q3, 1.75);  // h = 1.5 between 0.5 and 3
  EXPECT_DOUBLE_EQ(pa.best_f_min, 0.1);
  EXPECT_DOUBLE_EQ(pa.best_f_max, 3.0);
  EXPECT_EQ(pa.successes, 2u);
  EXPECT_DOUBLE_EQ(pa.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(*pa.median_evaluations_to_target, 20.0);
  EXPECT_DOUBLE_EQ(*pa.ert, (10.0 + 100.0 + 30.0) / 2.0);  // ERT = 70
  EXPECT_EQ(cells[1].optimizer, "b");
  EXPECT_EQ(cells[1].successes, 0u);
  EXPECT_FALSE(cells[1].ert);
  EXPECT_FALSE(cells[1].median_evaluations_to_target);
  EXPECT_EQ(cells[2].problem, "q");
}

TEST(Ecdf, LogGridByHand) {
  EXPECT_EQ(log_grid(100, 1), (std::vector<std::uint64_t>{1, 10, 100}));
  EXPECT_EQ(log_grid(1000, 1), (std::vector<std::uint64_t>{1, 10, 100, 1000}));
  EXPECT_EQ(log_grid(50, 1), (std::vector<std::uint64_t>{1, 10, 50}));
  // floor(10^(k/10)): 1 1 1 1 2 3 3 5 6 7 10 12 15 19 25 31 39 50 63 79, then 100.
  EXPECT_EQ(log_grid(100, 10),
            (std::vector<std::uint64_t>{1, 2, 3, 5, 6, 7, 10, 12, 15, 19, 25, 31, 39, 50, 63, 79, 100}));
  EXPECT_EQ(log_grid(1, 10), (std::vector<std::uint64_t>{1}));
  EXPECT_THROW(log_grid(0, 10), InvalidInput);
}

TEST(Ecdf, CurveByHand) {
  // Optimiser a: four (problem, seed) runs solved at 3, 10, never, 50. Optimiser b: one run solved at 1.
  const std::vector<RunSummary> runs = {
      run("p", "a", 0, 3, 3),   run("p", "a", 0, 10, 10), run("q", "a", 1, 100, std::nullopt),
      run("q", "a", 0, 50, 50), run("p", "b", 0, 1, 1),   run("q", "b", 5, 100, std::nullopt)};
  const Ecdf e = compute_ecdf(runs, {1, 2, 5, 10, 20, 50, 100});
  ASSERT_EQ(e.optimizers, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(e.runs, (std::vector<std::size_t>{4, 2}));
  EXPECT_EQ(e.fraction[0], (std::vector<double>{0, 0, 0.25, 0.5, 0.5, 0.75, 0.75}));
  EXPECT_EQ(e.fraction[1], (std::vector<double>{0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}));
  const Ecdf small =
      compute_ecdf({run("p", "x:a=1,b=2", 0, 2, 2), run("p", "x:a=1,b=2", 0, 9, std::nullopt)}, {1, 2});
  EXPECT_EQ(to_csv(small), "evaluations,\"x:a=1,b=2\"\n1,0\n2,0.5\n");
}

TEST(Ecdf, EvaluationsToTargetFromTrace) {
  std::vector<TraceEntry> t(4);
  const double f[] = {5, 2, 0.5, 0.1};
  for (int i = 0; i < 4; ++i) t[i].f = f[i];
  EXPECT_EQ(evaluations_to_target(t, 0.5), 3u);
  EXPECT_EQ(evaluations_to_target(t, 5), 1u);
  EXPECT_FALSE(evaluations_to_target(t, 0.01));
}

}  // namespace
}  // namespace tmdopt::optim
