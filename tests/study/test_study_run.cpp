// `tmdopt study` end to end on a miniature of the reference case (the same bridge; 2 trucks, 10 modes,
// Δt = 10 ms, short tail): every section runs, the outputs are written, the same config gives the same
// numbers on 1 and on 2 threads (run-level and batch parallelism change nothing), every run keeps its
// budget, and the Table 3 figures of a design equal an independent simulation of that design.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/mini_study.hpp"
#include "problems/vbtmd_problem.hpp"
#include "problems/vbtmd_simulated_case.hpp"
#include "study/study_config.hpp"
#include "study/study_runner.hpp"
#include "vbtmd/config_reader.hpp"

namespace tmdopt::study {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

Json read_json(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return Json::parse(in);
}

class StudyRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("tmdopt_study_run_" + std::to_string(::getpid()));
    fs::create_directories(root_);
    const Json c = test_tools::mini_case(vbtmd::load_config("hongqi", "cases"));
    case_path_ = (root_ / "mini_case.json").string();
    std::ofstream(case_path_) << c.dump(2);
    const Json study = test_tools::mini_study(case_path_);
    const StudyConfig config = parse_study_config(study);
    for (unsigned threads : {1u, 2u}) {
      StudyOptions o;
      o.out_dir = (root_ / ("threads" + std::to_string(threads))).string();
      o.threads = threads;
      o.plot = false;
      std::ostringstream log;
      run_study(config, o, log);
      logs_[threads - 1] = log.str();
    }
  }
  static void TearDownTestSuite() {
    if (!std::getenv("TMDOPT_KEEP_TEST_OUTPUT")) fs::remove_all(root_);
  }

  static inline fs::path root_;
  static inline std::string case_path_;
  static inline std::string logs_[2];
};

TEST_F(StudyRun, WritesEveryOutput) {
  for (const char* f :
       {"table3.md", "study.json", "methods.json", "fig10_static_envelope.json", "fig11_impact_factor.csv",
        "fig12_spectrum.json", "fig13_dh_mu.json", "fig16_surfaces.json", "fig17_integer_programming.json",
        "fig18_ga.json", "fig20_ps_vaps.json", "fig22_time_histories.csv", "fig23_acceleration_spectra.json",
        "fig24_independent.json", "fig24_independent.csv"})
    EXPECT_TRUE(fs::exists(root_ / "threads1" / f)) << f;
  EXPECT_NE(logs_[0].find("evaluations"), std::string::npos) << "progress lines: " << logs_[0];
  const std::string md = [] {
    std::ifstream in(root_ / "threads1" / "table3.md");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  for (const char* row : {"| ergodic search |", "| GA |", "| PS |", "| VAPS |", "| nlopt_bobyqa |",
                          "| random |", "| PS 9 |", "| random 9 |", "independent TMDs (9 variables"})
    EXPECT_NE(md.find(row), std::string::npos) << row;
}

TEST_F(StudyRun, SameNumbersOnOneAndTwoThreads) {
  const Json a = read_json(root_ / "threads1" / "methods.json");
  const Json b = read_json(root_ / "threads2" / "methods.json");
  ASSERT_EQ(a["runs"].size(), b["runs"].size());
  ASSERT_GE(a["runs"].size(), 8u);
  for (std::size_t i = 0; i < a["runs"].size(); ++i) {
    const Json& ra = a["runs"][i];
    const Json& rb = b["runs"][i];
    EXPECT_EQ(ra["label"], rb["label"]);
    EXPECT_EQ(ra["seed"], rb["seed"]);
    EXPECT_EQ(ra["evaluations"], rb["evaluations"]) << ra["label"];
    EXPECT_EQ(ra["unique_evaluations"], rb["unique_evaluations"]) << ra["label"];
    EXPECT_EQ(ra["best_x"], rb["best_x"]) << ra["label"];
    EXPECT_EQ(ra["best_f"], rb["best_f"]) << ra["label"];
    ASSERT_EQ(ra["trace"].size(), rb["trace"].size()) << ra["label"];
    for (std::size_t k = 0; k < ra["trace"].size(); ++k) EXPECT_EQ(ra["trace"][k]["f"], rb["trace"][k]["f"]);
  }
  for (const char* f : {"fig11_impact_factor.json", "fig13_dh_mu.json", "fig16_surfaces.json"})
    EXPECT_EQ(read_json(root_ / "threads1" / f), read_json(root_ / "threads2" / f)) << f;
}

TEST_F(StudyRun, EveryRunKeepsTheBudget) {
  const Json s = read_json(root_ / "threads1" / "study.json");
  const Json m = read_json(root_ / "threads1" / "methods.json");
  for (const Json& r : m["runs"]) {
    const std::string label = r["label"];
    if (label.rfind("DH", 0) == 0) continue;                                         // sweeps stop themselves
    const std::uint64_t budget = label.find(" 9") != std::string::npos ? 15u : 12u;  // independent: 15
    EXPECT_LE(r["evaluations"].get<std::uint64_t>(), budget) << label;
    EXPECT_GE(r["evaluations"].get<std::uint64_t>(), 1u) << r["label"];
    EXPECT_LE(r["unique_evaluations"], r["evaluations"]) << r["label"];
  }
  // The 2×2×2 grid: exactly 8 evaluations, all distinct.
  for (const Json& r : m["runs"])
    if (r["label"] == "ergodic search") {
      EXPECT_EQ(r["evaluations"], 8);
      EXPECT_EQ(r["unique_evaluations"], 8);
    }
  EXPECT_EQ(s["config"]["comparison"]["budget"], 12);
  EXPECT_EQ(s["config"]["independent"]["budget"], 15);
  int independent = 0;
  for (const Json& r : m["runs"])
    if (r["label"].get<std::string>().find(" 9") != std::string::npos) {
      EXPECT_LE(r["evaluations"].get<std::uint64_t>(), 15u) << r["label"];
      EXPECT_EQ(r["design"].size(), 9u) << r["label"];
      ++independent;
    }
  EXPECT_EQ(independent, 3);
}

TEST_F(StudyRun, TableFiguresEqualAnIndependentSimulationOfTheDesign) {
  const auto c = problems::SimulatedCase::make(case_path_, {});
  problems::VbtmdOptions o;
  o.case_name = case_path_;
  o.tmds = 3;
  o.mu_min = 0.003;
  o.mu_max = 0.09;
  o.alpha_min = 0.6;
  o.alpha_max = 1.4;
  o.zeta_min = 0.0;
  o.zeta_max = 0.3;
  const problems::VbtmdProblem p(o, {c});
  o.layout = "independent";
  const problems::VbtmdProblem p9(o, {c});
  const Json s = read_json(root_ / "threads1" / "study.json");
  EXPECT_DOUBLE_EQ(s["untreated"]["peak_displacement_mm"].get<double>(), 1e3 * c->untreated().displacement_m);
  EXPECT_EQ(s["untreated"]["point"], "mid_main_span");
  int checked = 0;
  const Json m = read_json(root_ / "threads1" / "methods.json");
  for (const Json& r : m["runs"]) {
    const optim::Point design = r["design"].get<optim::Point>();
    const problems::PeakResponse direct = c->respond((design.size() == 9 ? p9 : p).tmds_of(design));
    EXPECT_NEAR(r["peak_displacement_mm"].get<double>(), 1e3 * direct.displacement_m, 1e-12) << r["label"];
    EXPECT_NEAR(r["peak_acceleration_m_s2"].get<double>(), direct.acceleration_m_s2, 1e-12) << r["label"];
    // The objective is D_z in mm: the run's best f is the design's peak.
    EXPECT_NEAR(r["best_f"].get<double>(), 1e3 * direct.displacement_m, 1e-12) << r["label"];
    // β = (D_max − D_z) / (D_max − D_0) (BRIEF §6).
    const double dmax = c->untreated().displacement_m, d0 = c->static_peak_displacement_m();
    EXPECT_NEAR(r["displacement_beta"].get<double>(), (dmax - direct.displacement_m) / (dmax - d0), 1e-12)
        << r["label"];
    EXPECT_NEAR(r["displacement_reduction"].get<double>(), (dmax - direct.displacement_m) / dmax, 1e-12)
        << r["label"];
    ++checked;
  }
  EXPECT_EQ(checked, 12);  // the DH row, 5 method runs, 3 peer runs, 3 independent-TMD runs
}

// The independent-TMD runs search 9 variables, (μ_k, α_k, ζ_k) per TMD with μ_k in box.mu / 3; PS starts
// from the distributed DH design: all three TMDs at μ_k = μ0 / 3 = 0.01 with the Den Hartog α, ζ of the
// total μ0 = 0.03 (BRIEF §2: α = 1 / (1 + μ), ζ = sqrt(3μ / (8 (1 + μ)^3))).
TEST_F(StudyRun, IndependentTmdsStartFromTheDistributedDhDesign) {
  const Json m = read_json(root_ / "threads1" / "methods.json");
  const double mu = 0.03, alpha = 1.0 / (1.0 + mu),
               zeta = std::sqrt(3.0 * mu / (8.0 * std::pow(1.0 + mu, 3)));
  int seen = 0;
  for (const Json& r : m["runs"]) {
    if (r["label"] != "PS 9") continue;
    const Json& x0 = r["trace"][0]["x"];
    ASSERT_EQ(x0.size(), 9u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(x0[3 * k].get<double>(), 0.01, 1e-15) << k;
      EXPECT_NEAR(x0[3 * k + 1].get<double>(), alpha, 1e-12) << k;
      EXPECT_NEAR(x0[3 * k + 2].get<double>(), zeta, 1e-12) << k;
    }
    // The best design is no worse than the start (pattern search only moves on improvement).
    EXPECT_LE(r["best_f"].get<double>(), r["trace"][0]["f"].get<double>());
    ++seen;
  }
  EXPECT_EQ(seen, 1);
  const Json s = read_json(root_ / "threads1" / "study.json");
  ASSERT_EQ(s["independent"].size(), 2u);
  for (const Json& g : s["independent"]) {
    double total = 0;
    for (std::size_t k = 0; k < 9; k += 3) total += g["design"][k].get<double>();
    EXPECT_NEAR(g["mu_total"].get<double>(), total, 1e-15) << g["label"];
    EXPECT_GE(total, 0.003 - 1e-12);
    EXPECT_LE(total, 0.09 + 1e-12);
  }
}

TEST_F(StudyRun, SpectrumSeparatesTheDynamicPartFromTheQuasiStaticPassage) {
  const Json j = read_json(root_ / "threads1" / "fig12_spectrum.json");
  ASSERT_EQ(j["displacement_amplitude_mm"].size(), j["dynamic_displacement_amplitude_mm"].size());
  // The total response, dominated by the slow passage of the trucks, peaks below 0.5 Hz; the dynamic
  // part w − w_sta has its content at the modes, most of it at the first vertical bending mode (the
  // symmetric mode with its antinode at mid main span: BRIEF §1's controlled mode).
  EXPECT_LT(j["total_peak_frequency_hz"].get<double>(), 0.5);
  EXPECT_GT(j["peak_frequency_hz"].get<double>(), 0.5);
  EXPECT_EQ(j["controlled_mode"]["index"], 1);
  EXPECT_EQ(j["controlled_mode"]["type"], "vertical_bending");
  EXPECT_NEAR(j["controlled_mode"]["frequency_hz"].get<double>(), 2.665, 0.005 * 2.665);
  EXPECT_EQ(j["speed_kmh"][0], 50.0);
}

}  // namespace
}  // namespace tmdopt::study
