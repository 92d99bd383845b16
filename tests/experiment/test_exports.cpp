// COCO and IOHprofiler exports: every file against the documented layout (numbbo/coco logger_bbob.c,
// IOHexperimenter analyzer.hpp), and round trips: read the export back, recompute ERT, equal to the
// statistics of the runs that were written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "experiment/coco_export.hpp"
#include "experiment/ioh_export.hpp"
#include "experiment/statistics.hpp"

namespace tmdopt::experiment {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

/// Runs of two optimisers on bbob f1 and f3, D 2 and 5, instances 1-3: a random walk of f values above
/// f_opt, so some runs reach the final target and some do not.
std::vector<RunHistory> synthetic_runs() {
  std::vector<RunHistory> runs;
  std::mt19937_64 rng(11);
  for (const std::string opt : {"opt:a", "opt:b"})
    for (int f : {1, 3})
      for (std::size_t d : {2u, 5u})
        for (std::uint64_t i = 1; i <= 3; ++i) {
          RunHistory h;
          h.optimizer = opt;
          h.suite = "bbob";
          h.function = std::to_string(f);
          h.function_id = f;
          h.dimension = d;
          h.instance = i;
          h.f_opt = 79.48 + f + 0.1 * static_cast<double>(i);
          h.budget = 60 * d;
          std::vector<optim::TraceEntry> trace;
          double delta = 300.0;
          const double rate = (opt == "opt:a" ? 0.75 : 0.9) + 0.02 * static_cast<double>(i);
          for (std::uint64_t n = 0; n < h.budget; ++n) {
            optim::TraceEntry e;
            e.index = n;
            const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
            if (u < 0.5) delta *= rate;
            e.f = *h.f_opt + delta * (1.0 + 3.0 * u);
            trace.push_back(e);
            if (delta * (1.0 + 3.0 * u) <= 1e-8) break;  // a run that stops at the final target
          }
          record_trace(h, trace);
          runs.push_back(std::move(h));
        }
  return runs;
}

const std::vector<std::pair<std::string, std::string>> kFolders = {{"opt:a", "opt_a"}, {"opt:b", "opt_b"}};

void expect_same_ert(const std::vector<RunHistory>& written, const std::vector<RunHistory>& read_back,
                     const std::string& optimizer) {
  std::vector<RunHistory> mine;
  for (const auto& h : written)
    if (h.optimizer == optimizer) mine.push_back(h);
  const auto a = compute_statistics(mine, {}).ert;
  const auto b = compute_statistics(read_back, {}).ert;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 2u * 2u * 51u);
  std::size_t finite = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].function, b[k].function);
    EXPECT_EQ(a[k].dimension, b[k].dimension);
    EXPECT_EQ(a[k].target, b[k].target);
    EXPECT_EQ(a[k].ert, b[k].ert) << "f" << a[k].function << " D" << a[k].dimension << " target "
                                  << a[k].target;
    EXPECT_EQ(a[k].successes, b[k].successes);
    finite += std::isfinite(a[k].ert) ? 1 : 0;
  }
  EXPECT_GT(finite, 50u);       // the test compares real numbers,
  EXPECT_LT(finite, a.size());  // and unsolved targets too
}

class Exports : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tmdopt_test_exports_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    runs_ = synthetic_runs();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::vector<RunHistory> runs_;
};

TEST_F(Exports, CocoFilesFollowTheLoggersLayout) {
  const auto files = write_coco(runs_, (dir_ / "coco").string(), kFolders);
  // per optimiser and function: one .info, and .dat/.tdat/.rdat per dimension
  EXPECT_EQ(files.size(), 2u * 2u * (1u + 2u * 3u));
  const fs::path alg = dir_ / "coco" / "opt_a";
  const auto info = lines_of(alg / "bbobexp_f1_i1.info");
  ASSERT_EQ(info.size(), 6u);  // two dimensions, three lines each
  EXPECT_EQ(info[0],
            "suite = 'bbob', funcId = 1, DIM = 2, Precision = 1.000e-08, algId = 'opt_a', coco_version = '', "
            "logger = 'bbob', data_format = 'bbob-new2'");
  EXPECT_EQ(info[1], "% tmdopt optimizer opt:a");
  const std::regex data_line(R"(^data_f1/bbobexp_f1_DIM2_i1\.dat(, \d+:\d+\|[0-9]\.[0-9]e[-+][0-9]{2}){3}$)");
  EXPECT_TRUE(std::regex_match(info[2], data_line)) << info[2];
  EXPECT_EQ(info[3].substr(0, 40), "suite = 'bbob', funcId = 1, DIM = 5, Pre");
  EXPECT_EQ(info[5].substr(0, 31), "data_f1/bbobexp_f1_DIM5_i1.dat,");

  for (const std::string ext : {".dat", ".tdat", ".rdat"}) {
    const auto lines = lines_of(alg / "data_f1" / ("bbobexp_f1_DIM2_i1" + ext));
    ASSERT_FALSE(lines.empty()) << ext;
    const std::regex header(
        R"(^% f evaluations \| g evaluations \| best noise-free fitness - Fopt \([0-9]\.[0-9]{12}e\+01\) \+ sum g_i\+ \| measured fitness \| best measured fitness or single-digit g-values \| x1 \| x2\.\.\.$)");
    const std::regex row(
        R"(^\d+ 0 [-+]\d\.\d{16}e[-+]\d{2} [-+]\d\.\d{9}e[-+]\d{2} [-+]\d\.\d{9}e[-+]\d{2}$)");
    std::size_t headers = 0, rows = 0;
    for (const auto& l : lines) {
      if (l[0] == '%') {
        EXPECT_TRUE(std::regex_match(l, header)) << l;
        ++headers;
      } else {
        EXPECT_TRUE(std::regex_match(l, row)) << ext << ": " << l;
        ++rows;
      }
    }
    EXPECT_EQ(headers, 3u) << ext;  // one per run (instance)
    if (ext == ".rdat")
      EXPECT_EQ(rows, 0u);
    else
      EXPECT_GT(rows, 3u);
  }
  // the first .dat row of a run is evaluation 1; .tdat rows are at COCO's trigger counts
  const auto dat = lines_of(alg / "data_f1" / "bbobexp_f1_DIM2_i1.dat");
  EXPECT_EQ(dat[1].substr(0, 4), "1 0 ");
  const auto tdat = lines_of(alg / "data_f1" / "bbobexp_f1_DIM2_i1.tdat");
  EXPECT_EQ(tdat[1].substr(0, 4), "1 0 ");
  EXPECT_EQ(tdat[2].substr(0, 4), "2 0 ");
}

TEST_F(Exports, CocoRoundTripGivesTheSameErt) {
  write_coco(runs_, (dir_ / "coco").string(), kFolders);
  const auto a = read_coco((dir_ / "coco" / "opt_a").string());
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(a[0].optimizer, "opt_a");
  expect_same_ert(runs_, a, "opt:a");
  expect_same_ert(runs_, read_coco((dir_ / "coco" / "opt_b").string()), "opt:b");
}

TEST_F(Exports, IohFilesFollowTheAnalyzersLayout) {
  const auto files = write_ioh(runs_, (dir_ / "ioh").string(), kFolders);
  EXPECT_EQ(files.size(), 2u * 2u * (1u + 2u));
  const fs::path alg = dir_ / "ioh" / "opt_b";
  std::ifstream in(alg / "IOHprofiler_f3_Rastrigin.json");
  const auto meta = nlohmann::json::parse(in);
  EXPECT_EQ(meta["suite"], "BBOB");
  EXPECT_EQ(meta["function_id"], 3);
  EXPECT_EQ(meta["function_name"], "Rastrigin");
  EXPECT_EQ(meta["maximization"], false);
  EXPECT_EQ(meta["algorithm"]["name"], "opt_b");
  ASSERT_EQ(meta["scenarios"].size(), 2u);
  EXPECT_EQ(meta["scenarios"][1]["dimension"], 5);
  EXPECT_EQ(meta["scenarios"][1]["path"], "data_f3_Rastrigin/IOHprofiler_f3_DIM5.dat");
  ASSERT_EQ(meta["scenarios"][1]["runs"].size(), 3u);
  EXPECT_EQ(meta["scenarios"][1]["runs"][2]["instance"], 3);
  EXPECT_TRUE(meta["scenarios"][1]["runs"][2]["best"].contains("y"));
  const auto dat = lines_of(alg / "data_f3_Rastrigin" / "IOHprofiler_f3_DIM5.dat");
  ASSERT_FALSE(dat.empty());
  EXPECT_EQ(dat[0], "evaluations raw_y");
  std::size_t headers = 0;
  const std::regex row(R"(^\d+ \d\.\d{16}e[-+]\d{2}$)");
  for (const auto& l : dat) {
    if (l == "evaluations raw_y")
      ++headers;
    else
      EXPECT_TRUE(std::regex_match(l, row)) << l;
  }
  EXPECT_EQ(headers, 3u);
  // each run ends with a row at its last evaluation (IOHanalyzer's maxRT is the largest count in the file)
  std::vector<std::uint64_t> last_rows;
  for (const auto& l : dat)
    if (l == "evaluations raw_y")
      last_rows.push_back(0);
    else
      last_rows.back() = std::stoull(l.substr(0, l.find(' ')));
  ASSERT_EQ(last_rows.size(), 3u);
  for (std::size_t r = 0; r < 3; ++r)
    EXPECT_EQ(last_rows[r], meta["scenarios"][1]["runs"][r]["evals"].get<std::uint64_t>()) << "run " << r;
}

TEST_F(Exports, IohRoundTripGivesTheSameErt) {
  write_ioh(runs_, (dir_ / "ioh").string(), kFolders);
  expect_same_ert(runs_, read_ioh((dir_ / "ioh" / "opt_a").string()), "opt:a");
  expect_same_ert(runs_, read_ioh((dir_ / "ioh" / "opt_b").string()), "opt:b");
}

TEST_F(Exports, MalformedInputIsNamed) {
  write_coco(runs_, (dir_ / "coco").string(), kFolders);
  const fs::path info = dir_ / "coco" / "opt_a" / "bbobexp_f1_i1.info";
  std::string text;
  {
    std::ifstream in(info);
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  text.replace(text.find(", 1:"), 4, ", x:");
  {
    std::ofstream o(info);
    o << text;
  }
  try {
    read_coco((dir_ / "coco" / "opt_a").string());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bbobexp_f1_i1.info:3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tmdopt::experiment
