// What `tmdopt optimize` does, without the shell: strict value parsing, the run request, the JSON record,
// atomic writes and unwritable outputs. The problem is a test-only registry entry.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "common/expect_error.hpp"
#include "optim/json_io.hpp"
#include "optim/parse_values.hpp"
#include "optim/run_request.hpp"

namespace tmdopt::optim {
namespace {

namespace fs = std::filesystem;

/// f(x) = sum (x_i - 1)^2 on [-2, 2]^dim, minimum 0 at (1, ..., 1).
class Bowl : public Problem {
 public:
  explicit Bowl(std::size_t dim) : dim_(dim) {}
  std::string name() const override { return "bowl:dim=" + std::to_string(dim_); }
  std::size_t dimension() const override { return dim_; }
  Bounds bounds() const override { return {Point(dim_, -2.0), Point(dim_, 2.0)}; }
  double evaluate(const Point& x) const override {
    double s = 0;
    for (double v : x) s += (v - 1) * (v - 1);
    return s;
  }
  std::optional<KnownOptimum> known_optimum() const override { return KnownOptimum{Point(dim_, 1.0), 0.0}; }
  std::vector<std::string> variable_names() const override {
    std::vector<std::string> n;
    for (std::size_t i = 0; i < dim_; ++i) n.push_back("v" + std::to_string(i));
    return n;
  }
  bool thread_safe() const override { return true; }

 private:
  std::size_t dim_;
};

/// The bowl that says what a point means (Problem::describe): its distance from the minimiser.
class DescribedBowl : public Bowl {
 public:
  using Bowl::Bowl;
  std::optional<PointDescription> describe(const Point& x) const override {
    const double d = std::sqrt(evaluate(x));
    return PointDescription{"at distance " + std::to_string(d) + " from the minimiser", {{"distance", d}}};
  }
};

Registry<Problem> test_problems() {
  Registry<Problem> r;
  r.add({"bowl", "test bowl", {}, [](const nlohmann::json& params) -> std::unique_ptr<Problem> {
           std::size_t dim = 2;
           for (const auto& [k, v] : params.items()) {
             if (k != "dim" || !v.is_number_integer()) throw InvalidOption("bowl: bad option '" + k + "'");
             dim = v.get<std::size_t>();
           }
           return std::make_unique<Bowl>(dim);
         }});
  return r;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tmdopt_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using test_tools::error_of;

TEST(ParseValues, AcceptsExactlyWellFormedValues) {
  EXPECT_EQ(parse_count("--budget", "500"), 500u);
  EXPECT_EQ(parse_count("--seed", " 18446744073709551615"), 18446744073709551615ull);
  EXPECT_EQ(error_of([] { parse_count("--budget", "-3"); }),
            "--budget must be a non-negative integer, got '-3'");
  EXPECT_THROW(parse_count("--budget", "1e3"), InvalidOption);
  EXPECT_THROW(parse_count("--budget", "10x"), InvalidOption);
  EXPECT_THROW(parse_count("--budget", ""), InvalidOption);
  EXPECT_THROW(parse_count("--seed", "18446744073709551616"), InvalidOption);  // overflow
  EXPECT_DOUBLE_EQ(parse_real("--target", "-1.5e-3"), -1.5e-3);
  EXPECT_THROW(parse_real("--target", "nan"), InvalidOption);
  EXPECT_THROW(parse_real("--target", "1e999"), InvalidOption);
  EXPECT_THROW(parse_real("--target", "0.1.2"), InvalidOption);
  EXPECT_EQ(parse_point("--start", "1,-2.5, 3"), (Point{1, -2.5, 3}));
  EXPECT_NE(error_of([] { parse_point("--start", "1,,3"); }).find("--start entry 1"), std::string::npos);
}

TEST(RunRequest, ValidateNamesTheField) {
  RunRequest r{.problem = "bowl", .optimizer = "random", .max_evaluations = 0};
  EXPECT_EQ(error_of([&] { r.validate(); }), "run: budget 'max_evaluations' must be >= 1, got 0");
  r.max_evaluations = 10;
  r.max_wall_time_s = -1;
  EXPECT_NE(error_of([&] { r.validate(); }).find("max_wall_time_s"), std::string::npos);
  r.max_wall_time_s = 1;
  r.threads = 0;
  EXPECT_NE(error_of([&] { r.validate(); }).find("threads"), std::string::npos);
}

TEST(RunRequest, ExecuteBuildsTheRecord) {
  const auto problems = test_problems();
  RunRequest req{
      .problem = "bowl:dim=3", .optimizer = "random:batch_size=4", .max_evaluations = 50, .seed = 9};
  const RunOutcome out = execute(req, problems, optimizer_registry());
  const nlohmann::json& j = out.record;
  EXPECT_EQ(j["evaluations"], 50);
  EXPECT_EQ(j["unique_evaluations"], 50);
  EXPECT_EQ(j["termination"], "max_evaluations");
  EXPECT_EQ(j["problem"], "bowl:dim=3");
  EXPECT_EQ(j["problem_spec"], "bowl:dim=3");
  EXPECT_EQ(j["optimizer"], "random:batch_size=4,max_evaluations=0");
  EXPECT_EQ(j["optimizer_spec"], "random:batch_size=4");
  EXPECT_EQ(j["options_json"]["batch_size"], 4);
  EXPECT_EQ(j["seed"], 9);
  EXPECT_EQ(j["budget"]["max_evaluations"], 50);
  EXPECT_EQ(j["budget"]["max_wall_time_s"], "inf");
  EXPECT_EQ(j["variable_names"], (std::vector<std::string>{"v0", "v1", "v2"}));
  EXPECT_EQ(j["known_optimum"]["f"], 0.0);
  ASSERT_EQ(j["trace"].size(), 50u);
  // Evaluations are numbered from 1 in every output (the trace, the study's CSV files).
  EXPECT_EQ(j["trace"].front()["evaluation"], 1);
  EXPECT_EQ(j["trace"].back()["evaluation"], 50);
  EXPECT_TRUE(j["wall_time_s"].is_number());
  // best f is the minimum over the trace, and best x evaluates to it.
  double best = 1e300;
  for (const auto& e : j["trace"]) best = std::min(best, e["f"].get<double>());
  EXPECT_EQ(j["best_f"].get<double>(), best);
  EXPECT_DOUBLE_EQ(Bowl(3).evaluate(j["best_x"].get<Point>()), best);
  // The summary names the variables and the termination.
  const std::string summary = format_summary(out);
  EXPECT_NE(summary.find("v2 = "), std::string::npos) << summary;
  EXPECT_NE(summary.find("50 requested, 50 unique"), std::string::npos) << summary;
  EXPECT_NE(summary.find("max_evaluations: evaluation budget of 50"), std::string::npos) << summary;

  // A problem that does not describe its points: the record says null, the summary has no such line.
  EXPECT_TRUE(j["best_x_description"].is_null());
  EXPECT_EQ(summary.find("that is"), std::string::npos) << summary;

  req.record_trace = false;
  EXPECT_FALSE(execute(req, problems, optimizer_registry()).record.contains("trace"));
}

TEST(RunRequest, TheRecordSaysWhatTheBestPointMeans) {
  const DescribedBowl bowl(2);
  auto random = optimizer_registry().create("random");
  const RunRequest req{.problem = "described_bowl", .optimizer = "random", .max_evaluations = 20, .seed = 3};
  const RunOutcome out = execute(req, bowl, *random);
  // The description is of best_x: its distance is sqrt(best f), not of any other point of the run.
  const double distance = std::sqrt(out.result.best_f);
  ASSERT_TRUE(out.best_x_description.has_value());
  EXPECT_DOUBLE_EQ(out.record["best_x_description"]["distance"].get<double>(), distance);
  EXPECT_NE(format_summary(out).find("  that is     at distance " + std::to_string(distance)),
            std::string::npos)
      << format_summary(out);
}

TEST(RunRequest, BadNamesAndStartPointsAreErrors) {
  const auto problems = test_problems();
  RunRequest req{.problem = "bowel", .optimizer = "random", .max_evaluations = 5};
  EXPECT_NE(error_of([&] { execute(req, problems, optimizer_registry()); }).find("unknown problem 'bowel'"),
            std::string::npos);
  req.problem = "bowl";
  req.optimizer = "randon";
  EXPECT_NE(
      error_of([&] { execute(req, problems, optimizer_registry()); }).find("unknown optimizer 'randon'"),
      std::string::npos);
  req.optimizer = "random:batch_size=0";
  EXPECT_THROW(execute(req, problems, optimizer_registry()), InvalidOption);
  req.optimizer = "random";
  req.start = Point{0, 3};
  EXPECT_NE(error_of([&] { execute(req, problems, optimizer_registry()); }).find("v1 = 3"),
            std::string::npos);
}

TEST(JsonIo, WritesAtomicallyAndRefusesUnwritablePaths) {
  const fs::path dir = temp_dir("json_io");
  const std::string path = (dir / "r.json").string();
  write_json_atomic(path, {{"a", 1}});
  write_json_atomic(path, {{"a", 2}});  // replaces
  std::ifstream in(path);
  EXPECT_EQ(nlohmann::json::parse(in)["a"], 2);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u) << "a temp file was left behind";

  EXPECT_NO_THROW(ensure_writable(path));
  const std::string missing = (dir / "no_such_dir" / "r.json").string();
  EXPECT_NE(error_of([&] { ensure_writable(missing); }).find("cannot write '" + missing + "'"),
            std::string::npos);
  EXPECT_THROW(write_json_atomic(missing, {}), OutputError);
  EXPECT_THROW(ensure_writable(dir.string()), OutputError);  // a directory
  EXPECT_THROW(ensure_writable(""), OutputError);

  ensure_writable_directory((dir / "a" / "b").string());
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
  EXPECT_THROW(ensure_writable_directory(path), OutputError);  // a file
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tmdopt::optim
