// One TMD design means one thing (issue 14): the same design — n TMDs of total mass ratio μ 0.03, α 1.0237,
// ζ 0.0134, the paper's DH-based design for n = 3 — given to `tmdopt simulate --tmd` (as mu and as mu_each),
// to a case file's tmds.design (as mu_total and as mu_each), to `tmdopt optimize --budget 1 --start` (the
// distributed layout, and the independent one with every TMD at μ/n) and to the study's Table 3
// (comparison.designs) gives the same D_z to round-off, for n = 1 and n = 3; vbtmd_dh's μ and Fig 16's
// surface μ are the total too.
// Every path runs the built binary, on a miniature of the reference case (2 trucks, 10 modes, Δt = 10 ms, the
// fast solver) so that the whole check takes seconds. A run with each TMD at μ 0.03 (three times the mass:
// the old reading of `--tmd n=3,mu=0.03`) must differ, so the test can tell the two readings apart.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/cli_run.hpp"

namespace tmdopt::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr double kMuTotal = 0.03, kAlpha = 1.0237, kZeta = 0.0134;

class OneDesign : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("tmdopt_test_one_design_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static Json read_json(const fs::path& p) {
    std::ifstream in(p);
    EXPECT_TRUE(in.good()) << p;
    return Json::parse(in);
  }
  static std::string write(const std::string& name, const Json& j) {
    std::ofstream((dir_ / name).string()) << j.dump(2);
    return (dir_ / name).string();
  }
  /// Runs tmdopt; fails the test (with its output) unless it exits 0.
  static void tmdopt(const std::vector<std::string>& args) {
    const testing_tools::CliRun r = testing_tools::run_cli(TMDOPT_CLI_PATH, args, dir_);
    std::string line = "tmdopt";
    for (const auto& a : args) line += " " + a;
    ASSERT_EQ(r.exit_code, 0) << line << "\nstdout: " << r.out << "\nstderr: " << r.err;
  }
  /// The miniature reference case, with `design` as its tmds.design (or none).
  static Json mini_case(const Json& design) {
    std::ifstream in(fs::path(TMDOPT_CONFIG_DIR) / "cases" / "hongqi.json");
    Json c = Json::parse(in, nullptr, true, /*ignore_comments=*/true);
    c["traffic"]["motorcade"]["count"] = 2;
    c["solver"] = {{"type", "fast"}, {"num_modes", 10}, {"time_step_s", 0.01}, {"tail_s", 0.5}};
    if (design.is_null())
      c["tmds"].erase("design");
    else
      c["tmds"]["design"] = design;
    return c;
  }
  static std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  /// D_z (mm) of `tmdopt simulate` with these arguments.
  static double simulate_mm(const std::string& tag, std::vector<std::string> args) {
    const std::string out = (dir_ / (tag + ".json")).string();
    args.insert(args.begin(), "simulate");
    args.insert(args.end(), {"--out", out});
    tmdopt(args);
    return 1e3 * read_json(out)["peak_displacement_m"].get<double>();
  }

  static fs::path dir_;
};
fs::path OneDesign::dir_;

// Every path for n TMDs of total kMuTotal; returns nothing, asserts the D_z agree.
void check_one_design(int n) {
  const std::string sn = std::to_string(n);
  const std::string ratios = "alpha=" + OneDesign::number(kAlpha) + ",zeta=" + OneDesign::number(kZeta);
  // 1. simulate --tmd on a case without a design: mu (the total) and mu_each (per TMD).
  const std::string bare = OneDesign::write("bare" + sn + ".json", OneDesign::mini_case(nullptr));
  const double d_tmd =
      OneDesign::simulate_mm("tmd" + sn, {"--case", bare, "--tmd", "n=" + sn + ",mu=0.03," + ratios});
  const double d_tmd_each = OneDesign::simulate_mm(
      "tmd_each" + sn,
      {"--case", bare, "--tmd", "n=" + sn + ",mu_each=" + OneDesign::number(kMuTotal / n) + "," + ratios});
  // 2. the case file's design, as mu_total and as mu_each.
  const Json by_total = {{"n", n}, {"mu_total", kMuTotal}, {"alpha", kAlpha}, {"zeta", kZeta}};
  const Json by_each = {{"n", n}, {"mu_each", kMuTotal / n}, {"alpha", kAlpha}, {"zeta", kZeta}};
  const double d_case = OneDesign::simulate_mm(
      "case" + sn, {"--case", OneDesign::write("total" + sn + ".json", OneDesign::mini_case(by_total))});
  const double d_case_each = OneDesign::simulate_mm(
      "case_each" + sn, {"--case", OneDesign::write("each" + sn + ".json", OneDesign::mini_case(by_each))});
  // 3. optimize with budget 1 from the design: the problem's x = {μ total, α, ζ}.
  const std::string opt = (OneDesign::dir_ / ("optimize" + sn + ".json")).string();
  OneDesign::tmdopt(
      {"optimize", "--problem", "vbtmd:case=" + bare + ",tmds=" + sn, "--optimizer", "ps", "--budget", "1",
       "--start",
       OneDesign::number(kMuTotal) + "," + OneDesign::number(kAlpha) + "," + OneDesign::number(kZeta),
       "--out", opt});
  const Json opt_json = OneDesign::read_json(opt);
  const double d_opt = opt_json["best_f"].get<double>();
  // …and its record says what the point means: μ total and each TMD's, as simulate's JSON does.
  const Json& described = opt_json["best_x_description"];
  EXPECT_DOUBLE_EQ(described["mu_total"].get<double>(), kMuTotal);
  EXPECT_DOUBLE_EQ(described["mu_each"].get<double>(), kMuTotal / n);
  // 3b. the independent layout with every TMD at μ/n: x = {μ/n, α, ζ} per TMD, the same design.
  std::string each_start;
  for (int k = 0; k < n; ++k)
    each_start += (k > 0 ? "," : "") + OneDesign::number(kMuTotal / n) + "," + OneDesign::number(kAlpha) +
                  "," + OneDesign::number(kZeta);
  const std::string ind = (OneDesign::dir_ / ("independent" + sn + ".json")).string();
  OneDesign::tmdopt({"optimize", "--problem", "vbtmd:case=" + bare + ",tmds=" + sn + ",layout=independent",
                     "--optimizer", "ps", "--budget", "1", "--start", each_start, "--out", ind});
  const Json ind_json = OneDesign::read_json(ind);
  const double d_ind = ind_json["best_f"].get<double>();
  EXPECT_NEAR(ind_json["best_x_description"]["mu_total"].get<double>(), kMuTotal, 1e-15);
  // 3c. vbtmd_dh's one variable is the total too: at μ it is simulate's design of μ total at the Den
  // Hartog point of the total, α = 1/(1 + μ), ζ = sqrt(3μ / (8 (1 + μ)³)) (the paper's form).
  const std::string dh = (OneDesign::dir_ / ("dh" + sn + ".json")).string();
  OneDesign::tmdopt({"optimize", "--problem", "vbtmd_dh:case=" + bare + ",tmds=" + sn, "--optimizer", "ps",
                     "--budget", "1", "--start", OneDesign::number(kMuTotal), "--out", dh});
  const double dh_alpha = 1.0 / (1.0 + kMuTotal);
  const double dh_zeta = std::sqrt(3.0 * kMuTotal / (8.0 * std::pow(1.0 + kMuTotal, 3)));
  const double d_dh_sim = OneDesign::simulate_mm(
      "dh_sim" + sn,
      {"--case", bare, "--tmd",
       "n=" + sn + ",mu=0.03,alpha=" + OneDesign::number(dh_alpha) + ",zeta=" + OneDesign::number(dh_zeta)});
  EXPECT_NEAR(OneDesign::read_json(dh)["best_f"].get<double>(), d_dh_sim, 1e-9 * d_dh_sim);
  // 4. the study's Table 3 row of the design (a minimal study: every section, one or two points each).
  const Json study = {
      {"case", bare},
      {"tmds", n},
      {"mu0", kMuTotal},
      {"speed_sweep",
       {{"speeds_kmh", {40, 50}},
        {"road_classes", {"C"}},
        {"seeds", {1}},
        {"design_class", "C"},
        {"envelope_points", 3}}},
      {"dh_method",
       {{"mu", {0.01, 0.05}},
        {"alpha", {0.8, 1.2}},
        {"zeta", {0.0, 0.2}},
        {"mu_points", 2},
        {"alpha_points", 2},
        {"zeta_points", 2}}},
      {"box", {{"mu", {0.003, 0.09}}, {"alpha", {0.6, 1.4}}, {"zeta", {0.0, 0.3}}}},
      {"surfaces", {{"mu_values", {kMuTotal}}, {"points", {2, 2}}, {"ps_spec", "ps:step=[0.1;0.1],eps=0.5"}}},
      {"comparison",
       {{"budget", 1},
        {"designs", {{{"label", "the design"}, {"mu_total", kMuTotal}, {"alpha", kAlpha}, {"zeta", kZeta}}}},
        {"methods", {{{"label", "PS"}, {"spec", "ps"}, {"start_mu", kMuTotal}}}}}}};
  const fs::path study_dir = OneDesign::dir_ / ("study" + sn);
  OneDesign::tmdopt({"study", "--config", OneDesign::write("study" + sn + ".json", study), "--out",
                     study_dir.string(), "--threads", "1", "--no-plots"});
  double d_study = NAN;
  const Json table3 = OneDesign::read_json(study_dir / "study.json")["table3"];
  for (const Json& g : table3)
    if (g["label"] == "the design") {
      d_study = g["peak_displacement_mm"]["median"].get<double>();
      EXPECT_DOUBLE_EQ(g["mu_total"].get<double>(), kMuTotal);
      EXPECT_DOUBLE_EQ(g["mu_each"].get<double>(), kMuTotal / n);
    }
  // 4b. Fig 16's surface at μ total: its corner (α, ζ) = the box's lower corner is simulate's design of that
  // total with those ratios (the surface's μ is the total too; its mu_each is μ/n).
  const Json fig16 = OneDesign::read_json(study_dir / "fig16_surfaces.json")["surfaces"].at(0);
  EXPECT_DOUBLE_EQ(fig16["mu_total"].get<double>(), kMuTotal);
  EXPECT_DOUBLE_EQ(fig16["mu_each"].get<double>(), kMuTotal / n);
  const double a0 = fig16["alpha"][0].get<double>(), z0 = fig16["zeta"][0].get<double>();
  const double d_surface_sim = OneDesign::simulate_mm(
      "surface" + sn,
      {"--case", bare, "--tmd",
       "n=" + sn + ",mu=0.03,alpha=" + OneDesign::number(a0) + ",zeta=" + OneDesign::number(z0)});
  EXPECT_NEAR(fig16["peak_displacement_mm"][0][0].get<double>(), d_surface_sim, 1e-9 * d_surface_sim);
  // One design, one D_z: the fast solver's arithmetic is the same on every path, so to round-off.
  const double tol = 1e-9 * d_tmd;
  EXPECT_GT(d_tmd, 0.0);
  EXPECT_NEAR(d_tmd_each, d_tmd, tol);
  EXPECT_NEAR(d_case, d_tmd, tol);
  EXPECT_NEAR(d_case_each, d_tmd, tol);
  EXPECT_NEAR(d_opt, d_tmd, tol);
  EXPECT_NEAR(d_ind, d_tmd, tol);
  EXPECT_NEAR(d_study, d_tmd, tol);
  // The simulate JSON states the mass both ways and per device in kg.
  const Json sim = OneDesign::read_json(OneDesign::dir_ / ("tmd" + sn + ".json"));
  EXPECT_DOUBLE_EQ(sim["design"]["mu_total"].get<double>(), kMuTotal);
  EXPECT_DOUBLE_EQ(sim["design"]["mu_each"].get<double>(), kMuTotal / n);
  ASSERT_EQ(sim["tmds"].size(), static_cast<std::size_t>(n));
  EXPECT_NEAR(sim["mu_total"].get<double>(), kMuTotal, 1e-12);
  const double modal_mass_kg = sim["controlled_mode"]["modal_mass_kg"].get<double>();
  for (const Json& t : sim["tmds"])
    EXPECT_NEAR(t["mass_kg"].get<double>(), kMuTotal / n * modal_mass_kg, 1e-6);
  // optimize's description puts the same devices on the bridge as simulate does.
  ASSERT_EQ(described["tmds"].size(), sim["tmds"].size());
  for (std::size_t k = 0; k < sim["tmds"].size(); ++k)
    for (const char* key : {"mass_kg", "stiffness_n_m", "damping_n_s_m", "e_m"})
      EXPECT_NEAR(described["tmds"][k][key].get<double>(), sim["tmds"][k][key].get<double>(),
                  1e-12 * std::max(1.0, std::abs(sim["tmds"][k][key].get<double>())))
          << key;
  // With three TMDs, reading mu per TMD (the old meaning) is three times the mass and another D_z.
  if (n > 1) {
    const double d_triple = OneDesign::simulate_mm(
        "triple" + sn,
        {"--case", bare, "--tmd", "n=" + sn + ",mu_each=" + OneDesign::number(kMuTotal) + "," + ratios});
    EXPECT_GT(std::abs(d_triple - d_tmd), 1e-3 * d_tmd) << d_triple << " vs " << d_tmd;
  }
}

TEST_F(OneDesign, OneTmdGivesOneDzOnEveryPath) {
  check_one_design(1);
}
TEST_F(OneDesign, ThreeTmdsGiveOneDzOnEveryPath) {
  check_one_design(3);
}

}  // namespace
}  // namespace tmdopt::app
