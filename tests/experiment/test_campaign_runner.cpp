// Campaigns end to end on test-only problem registries: listed problems with seeds (and the note on
// identical repeats of a deterministic optimiser), a bbob-like suite (instances as repetitions, start
// points from the seed, COCO statistics, exports, the round trip against ert.csv), the same outputs on
// 1 and 2 threads, and errors before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "common/expect_error.hpp"
#include "experiment/campaign_runner.hpp"
#include "experiment/coco_export.hpp"
#include "experiment/ioh_export.hpp"
#include "optim/registry.hpp"

namespace tmdopt::experiment {
namespace {

namespace fs = std::filesystem;
using namespace tmdopt::optim;
using test_tools::error_of;

nlohmann::json valid_campaign() {
  return nlohmann::json::parse(R"({
    "name": "t", "optimizers": ["random:batch_size=1", {"name": "random", "batch_size": 5}],
    "problems": ["bowl"], "seeds": [3, 4],
    "budget": {"max_evaluations": 300}, "target": {"absolute": 0.01}, "out": "x"})");
}

/// A stand-in for the bbob family with the same spec keys: a shifted sphere 10 |x - c|^2 + f_opt on
/// [-5, 5]^D with c and f_opt from (function, instance), thread-safe and with a known optimum.
class FakeBbob : public Problem {
 public:
  FakeBbob(int function, std::size_t dim, int instance) : f_(function), d_(dim), i_(instance) {}
  std::string name() const override { return "bbob:function=" + std::to_string(f_); }
  std::size_t dimension() const override { return d_; }
  Bounds bounds() const override { return {Point(d_, -5.0), Point(d_, 5.0)}; }
  double evaluate(const Point& x) const override {
    double s = 0;
    for (std::size_t k = 0; k < d_; ++k) s += (x[k] - centre(k)) * (x[k] - centre(k));
    return 10.0 * s + fopt();
  }
  std::optional<KnownOptimum> known_optimum() const override {
    Point c(d_);
    for (std::size_t k = 0; k < d_; ++k) c[k] = centre(k);
    return KnownOptimum{c, fopt()};
  }
  bool thread_safe() const override { return true; }

 private:
  double centre(std::size_t k) const {
    return 0.5 * std::sin(static_cast<double>(f_ * 7 + i_ * 3 + static_cast<int>(k)));
  }
  double fopt() const { return 10.0 * f_ + 0.5 * i_; }
  int f_;
  std::size_t d_;
  int i_;
};
/// f(x) = (x - 0.3)^2 on [-1, 1], known optimum 0 at 0.3.
class Parabola : public Problem {
 public:
  std::string name() const override { return "parabola"; }
  std::size_t dimension() const override { return 1; }
  Bounds bounds() const override { return {{-1.0}, {1.0}}; }
  double evaluate(const Point& x) const override { return (x[0] - 0.3) * (x[0] - 0.3); }
  std::optional<KnownOptimum> known_optimum() const override { return KnownOptimum{{0.3}, 0.0}; }
};

Registry<Problem> test_problems() {
  Registry<Problem> r;
  r.add({"bowl", "test parabola", {}, [](const nlohmann::json& params) -> std::unique_ptr<Problem> {
           if (!params.empty()) throw InvalidOption("bowl: no options");
           return std::make_unique<Parabola>();
         }});
  r.add({"bbob", "test stand-in for bbob", {}, [](const nlohmann::json& params) -> std::unique_ptr<Problem> {
           auto get = [&](const char* k) { return static_cast<int>(params.at(k).get<double>()); };
           return std::make_unique<FakeBbob>(get("function"), static_cast<std::size_t>(get("dim")),
                                             get("instance"));
         }});
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path temp_dir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("tmdopt_test_runner_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

nlohmann::json suite_campaign(const fs::path& out) {
  auto j = nlohmann::json::parse(R"({
    "name": "s", "optimizers": ["random", "nlopt_neldermead", "ps", "nlopt_crs2_lm"],
    "suite": {"name": "bbob", "functions": "1-2", "dimensions": [2, 3], "instances": "1-3"},
    "budget": {"evaluations_per_dim": 60}, "export": ["coco", "ioh"], "run_files": false})");
  j["out"] = out.string();
  return j;
}

TEST(Campaign, RunsEndToEndAndWritesEveryFile) {
  const fs::path dir = fs::temp_directory_path() / ("tmdopt_test_suite_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto j = valid_campaign();
  j["out"] = dir.string();
  const Campaign c = Campaign::from_json(j);
  std::ostringstream progress;
  const CampaignReport rep = run_campaign(c, test_problems(), optimizer_registry(), progress);
  ASSERT_EQ(rep.runs.size(), 4u);
  // Target f <= 0.01 means |x - 0.3| <= 0.1, probability 0.1 per uniform sample: 300 samples all miss with
  // probability 0.9^300 = 2e-14.
  for (const auto& r : rep.runs) {
    ASSERT_TRUE(r.evaluations_to_target) << r.optimizer << " seed " << r.seed;
    EXPECT_EQ(r.evaluations, *r.evaluations_to_target);  // stop_at_target
    EXPECT_LE(r.best_f, 0.01);
    EXPECT_TRUE(fs::exists(dir / r.file)) << r.file;
  }
  // random draws the same sequence whatever its batch size, so both optimisers hit at the same evaluation.
  EXPECT_EQ(rep.runs[0].evaluations_to_target, rep.runs[2].evaluations_to_target);
  EXPECT_EQ(rep.runs[1].evaluations_to_target, rep.runs[3].evaluations_to_target);
  EXPECT_NE(progress.str().find("[4/4] bowl | random:batch_size=5 | seed 4"), std::string::npos)
      << progress.str();

  std::ifstream run_file(dir / rep.runs[0].file);
  const auto rj = nlohmann::json::parse(run_file);
  EXPECT_FALSE(rj.contains("trace"));
  EXPECT_EQ(rj["termination"], "target_reached");
  EXPECT_EQ(rj["evaluations_to_target"], *rep.runs[0].evaluations_to_target);
  std::ifstream summary(rep.summary_path);
  const auto sj = nlohmann::json::parse(summary);
  EXPECT_EQ(sj["runs"].size(), 4u);
  EXPECT_EQ(sj["cells"].size(), 2u);
  EXPECT_EQ(sj["cells"][0]["success_rate"], 1.0);
  std::ifstream ecdf(rep.ecdf_json_path);
  const auto ej = nlohmann::json::parse(ecdf);
  EXPECT_EQ(ej["evaluations"].back(), 300);
  EXPECT_EQ(ej["curves"][0]["fraction"].back(), 1.0);
  EXPECT_TRUE(fs::exists(rep.ecdf_csv_path));
  std::ifstream md(rep.comparison_path);
  const std::string table((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(table.find("| `random:batch_size=1` | 2 |"), std::string::npos) << table;
  fs::remove_all(dir);
}

TEST(Campaign, FailsBeforeRunningOnBadSpecsOrTargets) {
  const fs::path dir = fs::temp_directory_path() / ("tmdopt_test_suite_bad_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto j = valid_campaign();
  j["out"] = dir.string();
  j["optimizers"] = {"random", "nosuch"};
  std::ostringstream progress;
  EXPECT_NE(error_of([&] {
              run_campaign(Campaign::from_json(j), test_problems(), optimizer_registry(), progress);
            }).find("unknown optimizer 'nosuch'"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir)) << "nothing may be written before the specs are checked";
  EXPECT_TRUE(progress.str().empty());
}

TEST(Campaign, DeterministicRepeatsAreNamedIdentical) {
  const fs::path dir = temp_dir("repeats");
  auto j = valid_campaign();
  j["out"] = dir.string();
  j["optimizers"] = {"random", "nlopt_neldermead"};
  j["seeds"] = {1, 2, 3};
  j["target"] = {{"absolute", 1e-30}};  // never reached: every run spends its budget
  j["budget"] = {{"max_evaluations", 40}};
  std::ostringstream log;
  const CampaignReport rep = run_campaign(Campaign::from_json(j), test_problems(), optimizer_registry(), log);
  ASSERT_EQ(rep.cells.size(), 2u);
  EXPECT_FALSE(rep.cells[0].identical_repeats);  // random: the seed changes the samples
  EXPECT_TRUE(rep.cells[1].identical_repeats);   // Nelder-Mead from the problem's fixed start
  const std::string md = slurp(rep.comparison_path);
  EXPECT_NE(md.find("all 3 repeats of `nlopt_neldermead` are the same run"), std::string::npos) << md;
  EXPECT_EQ(md.find("repeats of `random`"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Campaign, SuiteRunsOncePerInstanceWithDistinctStarts) {
  const fs::path dir = temp_dir("suite");
  std::ostringstream log;
  const Campaign c = Campaign::from_json(suite_campaign(dir));
  const CampaignReport rep = run_campaign(c, test_problems(), optimizer_registry(), log);
  ASSERT_EQ(rep.runs.size(), 4u * 2u * 2u * 3u);  // optimizers x functions x dimensions x instances
  // budgets are 60 D; Nelder-Mead and PS are deterministic, yet their three instances differ (start
  // points are drawn from each run's seed)
  std::set<std::uint64_t> seeds, hashes;
  for (std::size_t k = 0; k < rep.runs.size(); ++k) {
    const auto& h = rep.histories[k];
    EXPECT_LE(rep.runs[k].evaluations, 60u * h.dimension);
    EXPECT_EQ(h.budget, 60u * h.dimension);
    EXPECT_TRUE(h.f_opt.has_value());
    seeds.insert(rep.runs[k].seed);
    if (h.optimizer == "nlopt_neldermead" && h.function == "1" && h.dimension == 2)
      hashes.insert(rep.runs[k].trace_hash);
    // the start is optim's one uniform generator at the run's seed: a local method's first evaluation
    // (the first .dat step) is f at that point
    if (h.optimizer == "nlopt_neldermead" || h.optimizer == "ps") {
      const auto problem = test_problems().create(rep.runs[k].problem);
      const Point x0 = random_start_point(problem->bounds(), rep.runs[k].seed);
      ASSERT_FALSE(h.steps.empty());
      EXPECT_EQ(h.steps.front().evaluation, 1u);
      EXPECT_EQ(h.steps.front().best_f, problem->evaluate(x0)) << rep.runs[k].problem << " " << h.optimizer;
    }
  }
  EXPECT_EQ(seeds.size(), 12u);  // one seed per (function, dimension, instance), shared by the optimizers
  EXPECT_EQ(hashes.size(), 3u);
  EXPECT_EQ(rep.statistics.ert.size(), 4u * 2u * 2u * 51u);
  // ert.csv holds the statistics; the COCO and IOH exports read back give the same ERTs
  const auto csv = read_ert_csv(slurp(rep.ert_csv_path));
  ASSERT_EQ(csv.size(), rep.statistics.ert.size());
  for (const std::string opt : {"random", "nlopt_neldermead", "ps", "nlopt_crs2_lm"}) {
    for (const auto& back :
         {read_coco((dir / "coco" / opt).string()), read_ioh((dir / "ioh" / opt).string())}) {
      const auto rows = compute_statistics(back, {}).ert;
      std::size_t matched = 0;
      for (const auto& r : rows)
        for (const auto& c : csv)
          if (c.optimizer == opt && c.function == r.function && c.dimension == r.dimension &&
              c.target == r.target) {
            EXPECT_EQ(c.ert, r.ert) << opt << " f" << r.function << " D" << r.dimension << " " << r.target;
            EXPECT_EQ(c.successes, r.successes);
            ++matched;
          }
      EXPECT_EQ(matched, 2u * 2u * 51u) << opt;
    }
  }
  EXPECT_TRUE(fs::exists(dir / "statistics.json"));
  EXPECT_FALSE(fs::exists(dir / "runs"));
  EXPECT_FALSE(fs::exists(dir / "ecdf.json"));  // no single target in a suite-only campaign
  const std::string md = slurp(rep.comparison_path);
  EXPECT_NE(md.find("## `bbob`, D = 3"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(Campaign, OutputsAreTheSameOnOneAndTwoThreads) {
  const fs::path one = temp_dir("t1"), two = temp_dir("t2");
  std::ostringstream log;
  auto j1 = suite_campaign(one), j2 = suite_campaign(two);
  j1["problems"] = {"bowl"};
  j2["problems"] = {"bowl"};
  for (auto* j : {&j1, &j2}) {
    (*j)["repeats"] = 2;
    (*j)["target"] = {{"absolute", 1e-3}};
    (*j)["run_files"] = true;
  }
  run_campaign(Campaign::from_json(j1), test_problems(), optimizer_registry(), log, 1);
  run_campaign(Campaign::from_json(j2), test_problems(), optimizer_registry(), log, 2);
  std::size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(one)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), one);
    const std::string name = rel.string();
    if (name == "summary.json" || name.rfind("runs/", 0) == 0) continue;  // wall times, thread count
    ASSERT_TRUE(fs::exists(two / rel)) << name;
    EXPECT_EQ(slurp(e.path()), slurp(two / rel)) << name;
    ++compared;
  }
  EXPECT_GT(compared, 40u);
  // summary.json and the run files differ only in times, the thread count and the provenance
  auto strip = [](nlohmann::json j) {
    j.erase("threads");
    j.erase("provenance");
    j["campaign"].erase("out");  // the two campaigns write to different folders
    for (auto& r : j["runs"]) r.erase("wall_time_s");
    return j;
  };
  EXPECT_EQ(strip(nlohmann::json::parse(slurp(one / "summary.json"))),
            strip(nlohmann::json::parse(slurp(two / "summary.json"))));
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Campaign, SuiteConfigurationErrorsNameTheField) {
  auto expect_error = [](nlohmann::json j, const std::string& fragment) {
    const std::string e = error_of([&] { Campaign::from_json(j); });
    EXPECT_NE(e.find(fragment), std::string::npos) << "got: " << e;
  };
  auto j = suite_campaign("x");
  j["suite"]["functions"] = "1-25";
  expect_error(j, "campaign.suite.functions must be a list");
  j = suite_campaign("x");
  j["suite"]["dimensions"] = {1};
  expect_error(j, "1 is out of range");
  j = suite_campaign("x");
  j["suite"]["instance"] = "1-3";
  expect_error(j, "campaign.suite.instance is not a known key");
  j = suite_campaign("x");
  j["suite"]["name"] = "cec";
  expect_error(j, "campaign.suite.name must be \"bbob\" or \"vbtmd\"");
  j = suite_campaign("x");
  j["repeats"] = 3;
  expect_error(j, "a suite's instances are its repetitions");
  j = suite_campaign("x");
  j["budget"] = {{"evaluations_per_dim", 10}, {"max_evaluations", 5}};
  expect_error(j, "exactly one of 'max_evaluations' and 'evaluations_per_dim'");
  j = suite_campaign("x");
  j["export"] = {"csv"};
  expect_error(j, "campaign.export must be an array of \"coco\" and \"ioh\"");
  j = suite_campaign("x");
  j["bootstrap"] = {{"resamples", 10}};
  expect_error(j, "campaign.bootstrap.resamples must be an integer >= 1000");
  const Campaign c = Campaign::from_json(suite_campaign("x"));
  EXPECT_EQ(c.expand().size(), 12u);
  EXPECT_EQ(c.expand()[0].spec, "bbob:function=1,dim=2,instance=1");
  EXPECT_EQ(c.budget_for(3), 180u);
  EXPECT_EQ(Campaign::from_json(c.to_json()).to_json(), c.to_json());
}

TEST(Campaign, VbtmdSuiteInstancesAreSeedsAndSpeeds) {
  auto j = nlohmann::json::parse(R"({"name": "v", "optimizers": ["random"],
    "suite": {"name": "vbtmd", "problem": "vbtmd:tmds=1", "instances": "7-8", "speeds_kmh": [40, 60]},
    "budget": {"max_evaluations": 10}, "out": "x"})");
  const auto problems = Campaign::from_json(j).expand();
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0].suite, "vbtmd");
  EXPECT_EQ(problems[0].function, "vbtmd:tmds=1");
  EXPECT_EQ(problems[1].instance_label, "road seed 7, 60 km/h");
  EXPECT_NE(problems[3].spec.find("seeds=[8]"), std::string::npos) << problems[3].spec;
  EXPECT_NE(problems[3].spec.find("speeds_kmh=[60"), std::string::npos) << problems[3].spec;
}

}  // namespace
}  // namespace tmdopt::experiment
