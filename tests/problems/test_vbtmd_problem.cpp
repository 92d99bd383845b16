// The vbtmd problem against direct simulations of the same TMD designs, on a small case built here
// (the reference bridge meshed with 4 m elements, 2 trucks, 10 modes, Δt = 0.01 s, 0.5 s tail) so that
// each simulation takes milliseconds; plus the μ ↔ mass conversion on the reference bridge itself.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "optim/registry.hpp"
#include "problems/builtin_problems.hpp"
#include "problems/den_hartog_view.hpp"
#include "problems/vbtmd_problem.hpp"
#include "problems/vbtmd_simulated_case.hpp"
#include "vbtmd/bridge_config.hpp"
#include "vbtmd/case_config.hpp"
#include "vbtmd/config_reader.hpp"
#include "vbtmd/modal_analysis.hpp"

namespace tmdopt::problems {
namespace {

nlohmann::json small_case_json() {
  nlohmann::json bridge = vbtmd::load_config("hongqi", "bridges");
  bridge["element_length_m"] = 4.0;
  nlohmann::json j = vbtmd::load_config("hongqi", "cases");
  j["name"] = "small";
  j["bridge"] = bridge;
  j["traffic"]["motorcade"]["count"] = 2;
  j["road"] = {{"class", "C"}, {"seed", 7u}};
  j["solver"] = {{"type", "fast"}, {"num_modes", 10}, {"time_step_s", 0.01}, {"tail_s", 0.5}};
  return j;
}

// The small case written once to a temp file (SimulatedCase reads cases by name or path).
const std::string& small_case_path() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::path(testing::TempDir()) / "tmdopt_small_case.json").string();
    std::ofstream(p) << small_case_json().dump(2);
    return p;
  }();
  return path;
}

VbtmdOptions small_options() {
  VbtmdOptions o;
  o.case_name = small_case_path();
  return o;
}

// Direct simulation of n identical TMDs of total mass ratio μ, without the problem's code: the peak
// displacement at the output point called `point`.
double direct_peak_displacement_m(double mu_total, double alpha, double zeta, int n,
                                  const std::string& point = "mid_main_span") {
  const vbtmd::CaseConfig cfg = vbtmd::parse_case_config(small_case_json());
  const auto prepared = vbtmd::prepare_case(cfg);
  const vbtmd::ModeReference mode = vbtmd::case_mode_reference(cfg, *prepared);
  const vbtmd::TmdDesign design{n, mu_total, alpha, zeta};
  const auto tmds = vbtmd::place_tmds(design, cfg.tmd_layout, mode);
  vbtmd::SimulationOptions so;
  so.record.histories = false;
  return vbtmd::simulate(*prepared, tmds, so).point(point).peak_displacement_m;
}

class VbtmdProblemTest : public testing::Test {
 protected:
  static void SetUpTestSuite() { problem_ = make_vbtmd_problem(small_options(), "vbtmd:small").release(); }
  static void TearDownTestSuite() {
    delete problem_;
    problem_ = nullptr;
  }
  static VbtmdProblem* problem_;
};
VbtmdProblem* VbtmdProblemTest::problem_ = nullptr;

TEST_F(VbtmdProblemTest, ObjectiveEqualsADirectSimulation) {
  const VbtmdProblem& p = *problem_;
  ASSERT_EQ(p.tmd_count(), 3);  // the case's design
  ASSERT_EQ(p.dimension(), 3u);
  for (const optim::Point& x : {optim::Point{0.03, 1.0, 0.05}, optim::Point{0.06, 0.9, 0.12}}) {
    const double direct_mm = 1e3 * direct_peak_displacement_m(x[0], x[1], x[2], 3);
    EXPECT_NEAR(p.evaluate(x), direct_mm, 1e-9 * direct_mm) << x[0];
  }
  // The physical TMDs: each 1/3 of the total mass, k = m (α ω_s)², c = 2 ζ m α ω_s, at s = 74 m, e = −8,
  // 0, 8.
  const auto tmds = p.tmds_of({0.03, 1.0, 0.05});
  const auto& mode = p.cases().front()->mode();
  ASSERT_EQ(tmds.size(), 3u);
  const double omega = 2 * M_PI * mode.frequency_hz;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(tmds[k].mass_kg, 0.01 * mode.modal_mass_kg, 1e-9 * mode.modal_mass_kg);
    EXPECT_NEAR(tmds[k].stiffness_n_m, tmds[k].mass_kg * omega * omega, 1e-6 * tmds[k].stiffness_n_m);
    EXPECT_NEAR(tmds[k].damping_n_s_m, 2 * 0.05 * tmds[k].mass_kg * omega, 1e-6 * tmds[k].damping_n_s_m);
    EXPECT_DOUBLE_EQ(tmds[k].s_m, 74.0);
    EXPECT_DOUBLE_EQ(tmds[k].e_m, -8.0 + 8.0 * k);
  }
}

TEST_F(VbtmdProblemTest, StartIsTheDenHartogPointInThePapersForm) {
  const optim::Point s = *problem_->start_point();  // mu0 = 0.03 by default
  EXPECT_DOUBLE_EQ(s[0], 0.03);
  EXPECT_NEAR(s[1], 0.9709, 5e-5);
  EXPECT_NEAR(s[2], 0.1015, 5e-5);
  EXPECT_EQ(problem_->variable_names(), (std::vector<std::string>{"mu", "alpha", "zeta"}));
  EXPECT_TRUE(problem_->thread_safe());
}

TEST_F(VbtmdProblemTest, VanishingTmdMassGivesTheNoTmdResponse) {
  const double none_mm = 1e3 * problem_->cases().front()->untreated().displacement_m;
  const double tiny = problem_->evaluate({1e-8, 1.0, 0.05});
  EXPECT_NEAR(tiny, none_mm, 1e-5 * none_mm);
  // …and a real TMD changes it by far more than that tolerance (the check above can fail).
  EXPECT_GT(std::abs(problem_->evaluate({0.05, 0.97, 0.1}) - none_mm), 1e-3 * none_mm);
}

TEST_F(VbtmdProblemTest, IndependentLayoutWithIdenticalTmdsEqualsTheDistributedOne) {
  VbtmdOptions o = small_options();
  o.layout = "independent";
  const VbtmdProblem ind(o, problem_->cases());
  ASSERT_EQ(ind.dimension(), 9u);
  EXPECT_EQ(ind.variable_names()[3], "mu_2");
  EXPECT_DOUBLE_EQ(ind.bounds().upper[0], o.mu_max / 3);
  const optim::Point x = ind.point_of_design(0.045, 1.02, 0.08);
  EXPECT_EQ(x, (optim::Point{0.015, 1.02, 0.08, 0.015, 1.02, 0.08, 0.015, 1.02, 0.08}));
  EXPECT_DOUBLE_EQ(ind.evaluate(x), problem_->evaluate({0.045, 1.02, 0.08}));
  // Its start point is the same design as the distributed start.
  const optim::Point s = *ind.start_point();
  EXPECT_DOUBLE_EQ(s[0] * 3, 0.03);
  EXPECT_DOUBLE_EQ(s[7], problem_->start_point()->at(1));
  // Different TMDs give a different response (the layout is not ignored).
  optim::Point y = x;
  y[1] = 0.8;
  EXPECT_NE(ind.evaluate(y), ind.evaluate(x));
}

TEST_F(VbtmdProblemTest, AccelerationAndMixObjectives) {
  const optim::Point x{0.03, 1.0, 0.05};
  const PeakResponse r = problem_->responses(x).front().at(problem_->reported_point());
  const PeakResponse& u = problem_->cases().front()->untreated();
  VbtmdOptions o = small_options();
  o.objective = "acceleration";
  EXPECT_DOUBLE_EQ(VbtmdProblem(o, problem_->cases()).evaluate(x), r.acceleration_m_s2);
  o.objective = "mix";
  o.weight = 0.25;
  EXPECT_NEAR(VbtmdProblem(o, problem_->cases()).evaluate(x),
              0.25 * r.displacement_m / u.displacement_m + 0.75 * r.acceleration_m_s2 / u.acceleration_m_s2,
              1e-14);
}

TEST_F(VbtmdProblemTest, RobustMeanAndWorstOverRoadSeeds) {
  VbtmdOptions o = small_options();
  o.seeds = {7, 8};
  o.robust = "mean";
  const auto mean = make_vbtmd_problem(o, "robust");
  ASSERT_EQ(mean->cases().size(), 2u);
  const optim::Point x{0.03, 1.0, 0.05};
  std::vector<PeakResponse> rs;
  for (const auto& at_points : mean->responses(x)) rs.push_back(at_points.at(mean->reported_point()));
  EXPECT_DOUBLE_EQ(rs[0].displacement_m,
                   problem_->responses(x).front().at(0).displacement_m);  // seed 7 = the case's
  EXPECT_NE(rs[0].displacement_m, rs[1].displacement_m);
  EXPECT_NEAR(mean->evaluate(x), 1e3 * 0.5 * (rs[0].displacement_m + rs[1].displacement_m), 1e-12);
  o.robust = "worst";
  const VbtmdProblem worst(o, mean->cases());
  EXPECT_DOUBLE_EQ(worst.evaluate(x), 1e3 * std::max(rs[0].displacement_m, rs[1].displacement_m));
}

TEST_F(VbtmdProblemTest, ObjectivePointByNameAndAggregates) {
  // Default: the case's reference_point (mid_main_span, the centre line), not whichever output is first.
  const TmdCaseModel& c = *problem_->cases().front();
  ASSERT_EQ(c.point_names(), (std::vector<std::string>{"mid_main_span", "mid_main_span_lane"}));
  EXPECT_EQ(c.reference_point(), 0u);
  const optim::Point x{0.03, 1.0, 0.05};
  const double centre_mm = 1e3 * direct_peak_displacement_m(x[0], x[1], x[2], 3, "mid_main_span");
  const double lane_mm = 1e3 * direct_peak_displacement_m(x[0], x[1], x[2], 3, "mid_main_span_lane");
  ASSERT_GT(std::abs(lane_mm - centre_mm), 1e-3 * centre_mm);  // the points differ: the checks can fail
  EXPECT_NEAR(problem_->evaluate(x), centre_mm, 1e-9 * centre_mm);
  auto with_point = [&](const std::string& point) {
    VbtmdOptions o = small_options();
    o.point = point;
    return VbtmdProblem(o, problem_->cases());
  };
  const VbtmdProblem lane = with_point("mid_main_span_lane");
  EXPECT_NEAR(lane.evaluate(x), lane_mm, 1e-9 * lane_mm);
  EXPECT_EQ(lane.reported_point(), 1u);
  EXPECT_NEAR(with_point("max(mid_main_span,mid_main_span_lane)").evaluate(x), std::max(centre_mm, lane_mm),
              1e-9 * lane_mm);
  EXPECT_NEAR(with_point("sum(0.25*mid_main_span;0.75*mid_main_span_lane)").evaluate(x),
              0.25 * centre_mm + 0.75 * lane_mm, 1e-9 * lane_mm);
  // Through a spec string: the ',' inside max(...) is not an option separator.
  const auto p = problem_registry().create("vbtmd:case=" + small_case_path() +
                                           ",point=max(mid_main_span,mid_main_span_lane),mu0=0.03");
  EXPECT_NEAR(p->evaluate(x), std::max(centre_mm, lane_mm), 1e-9 * lane_mm);
  // Bad selections name the option, the text and the known points.
  for (const std::string bad : {"deck_edge", "max(mid_main_span,mid_main_span)", "sum(-1*mid_main_span)",
                                "max(2*mid_main_span)", "min(mid_main_span)", "max()"}) {
    try {
      with_point(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const optim::InvalidOption& e) {
      EXPECT_NE(std::string(e.what()).find("'point'"), std::string::npos) << e.what();
    }
  }
}

TEST_F(VbtmdProblemTest, ClassicalDenHartogStart) {
  VbtmdOptions o = small_options();
  o.start = "classical";
  const optim::Point s = *VbtmdProblem(o, problem_->cases()).start_point();
  // ζ = sqrt(3μ/(8(1+μ))) at μ = 0.03 (Den Hartog 1956): 0.10435; the paper's form is this × α = 1/1.03.
  EXPECT_NEAR(s[2], std::sqrt(0.09 / (8 * 1.03)), 1e-15);
  EXPECT_NEAR(problem_->start_point()->at(2) / s[2], 1 / 1.03, 1e-14);
  EXPECT_DOUBLE_EQ(s[1], 1 / 1.03);
  o.start = "modern";
  EXPECT_THROW(VbtmdProblem(o, problem_->cases()), optim::InvalidOption);
  const DenHartogPoint dh = den_hartog_point(0.02, DenHartogForm::kClassical);
  const DenHartogView view(std::shared_ptr<const optim::Problem>(problem_, [](const optim::Problem*) {}),
                           0.03, "", DenHartogForm::kClassical);
  EXPECT_EQ(view.inner_point({0.02}), (optim::Point{0.02, dh.alpha, dh.zeta}));
}

TEST_F(VbtmdProblemTest, DenHartogViewThroughTheRegistry) {
  const DenHartogView view(std::shared_ptr<const optim::Problem>(problem_, [](const optim::Problem*) {}),
                           0.03);
  const DenHartogPoint dh = den_hartog_point(0.02);
  EXPECT_DOUBLE_EQ(view.evaluate({0.02}), problem_->evaluate({0.02, dh.alpha, dh.zeta}));
}

// describe(): what a point means, for outputs (issue 14: mu is the total; outputs give it per TMD and in kg).
TEST_F(VbtmdProblemTest, DescribeGivesTheTotalEachTmdsMassAndItsKilograms) {
  const auto& mode = problem_->cases().front()->mode();
  const auto d = problem_->describe({0.03, 1.0237, 0.0134});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->json["n"], 3);
  EXPECT_DOUBLE_EQ(d->json["mu_total"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(d->json["mu_each"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(d->json["controlled_mode"]["modal_mass_kg"].get<double>(), mode.modal_mass_kg);
  ASSERT_EQ(d->json["tmds"].size(), 3u);
  const double omega_t = 1.0237 * 2 * M_PI * mode.frequency_hz;
  for (const auto& t : d->json["tmds"]) {
    // m = (μ/n) M_s, c = 2 ζ m ω_t: the paper's "each μ 0.01" design (BRIEF §1), not three times it.
    EXPECT_NEAR(t["mass_kg"].get<double>(), 0.01 * mode.modal_mass_kg, 1e-9 * mode.modal_mass_kg);
    EXPECT_NEAR(t["damping_n_s_m"].get<double>(), 2 * 0.0134 * 0.01 * mode.modal_mass_kg * omega_t,
                1e-9 * t["damping_n_s_m"].get<double>());
    EXPECT_NEAR(t["mu_each"].get<double>(), 0.01, 1e-14);
    EXPECT_NEAR(t["alpha"].get<double>(), 1.0237, 1e-12);
    EXPECT_NEAR(t["zeta"].get<double>(), 0.0134, 1e-12);
  }
  EXPECT_NE(d->text.find("mu total 0.03 (each 0.01,"), std::string::npos) << d->text;
  // Independent TMDs: the total is the sum of their own ratios, each device its own mass.
  VbtmdOptions o = small_options();
  o.layout = "independent";
  const VbtmdProblem ind(o, problem_->cases());
  const auto di = ind.describe({0.02, 1.0, 0.05, 0.005, 0.9, 0.1, 0.01, 1.1, 0.0});
  ASSERT_TRUE(di.has_value());
  EXPECT_DOUBLE_EQ(di->json["mu_total"].get<double>(), 0.035);
  EXPECT_FALSE(di->json.contains("mu_each"));
  EXPECT_NEAR(di->json["tmds"][1]["mass_kg"].get<double>(), 0.005 * mode.modal_mass_kg, 1e-6);
  EXPECT_NEAR(di->json["tmds"][2]["alpha"].get<double>(), 1.1, 1e-12);
  EXPECT_NE(di->text.find("mu total 0.035; each TMD's own mu 0.02/0.005/0.01"), std::string::npos)
      << di->text;
  // The Den Hartog view describes its inner point: μ total 0.03, α = 1/(1 + μ).
  const DenHartogView view(std::shared_ptr<const optim::Problem>(problem_, [](const optim::Problem*) {}),
                           0.03);
  const auto dv = view.describe({0.03});
  ASSERT_TRUE(dv.has_value());
  EXPECT_DOUBLE_EQ(dv->json["mu_total"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(dv->json["alpha"].get<double>(), den_hartog_point(0.03).alpha);
}

TEST(VbtmdOptions, BadOptionsAreRejected) {
  auto rejects = [](const std::string& spec, const std::string& fragment) {
    VbtmdOptions o;
    try {
      vbtmd_option_table().apply(optim::Spec::parse(spec).params, o);
      o.validate();
      ADD_FAILURE() << spec << " accepted";
    } catch (const optim::InvalidOption& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  rejects("vbtmd:layout=mixed", "layout");
  rejects("vbtmd:objective=energy", "objective");
  rejects("vbtmd:mu_min=0.05,mu_max=0.01", "mu_max");
  rejects("vbtmd:alpha_min=-1", "alpha_min");
  rejects("vbtmd:zeta_min=-0.1", "zeta_min");
  rejects("vbtmd:mu0=0.5", "mu0");
  rejects("vbtmd:weight=1.5", "weight");
  rejects("vbtmd:seeds=[1;2]", "robust");
  rejects("vbtmd:seeds=[1.5]", "seeds");
  rejects("vbtmd:speeds_kmh=[-10],robust=mean", "speeds_kmh");
  rejects("vbtmd:solver=exact", "solver");
  rejects("vbtmd:robust=median", "robust");
  rejects("vbtmd:colour=red", "colour");
  // The DH point of mu0 must lie inside the α, ζ box.
  VbtmdOptions o;
  o.zeta_max = 0.05;
  EXPECT_THROW(VbtmdProblem(o, {}), optim::InvalidOption);
  EXPECT_THROW(problem_registry().create("vbtmd:case=no_such_case"), vbtmd::ConfigError);
  EXPECT_THROW(problem_registry().create("vbtmd_dh:layout=independent"), optim::InvalidOption);
  // What --problem accepts is checked without simulating: the same verdicts as creating the problem.
  const auto params = [](const std::string& text) { return optim::Spec::parse(text).params; };
  EXPECT_THROW(parse_vbtmd_options("vbtmd_dh", params("vbtmd_dh:layout=independent")), optim::InvalidOption);
  EXPECT_EQ(parse_vbtmd_options("vbtmd", params("vbtmd:layout=independent")).layout, "independent");
  EXPECT_EQ(parse_vbtmd_options("vbtmd_dh", params("vbtmd_dh:tmds=5")).tmds, 5u);
  EXPECT_THROW(parse_vbtmd_options("vbtmd", params("vbtmd:colour=red")), optim::InvalidOption);
}

TEST(VbtmdMassRatio, ReproducesThePapersMassOnTheReferenceBridge) {
  // BRIEF §1: μ = 0.03 ↔ m = 17 950 kg, i.e. M_s ≈ 598 t (mode 1, unit displacement at mid main span).
  const vbtmd::BridgeModel bridge = vbtmd::build_bridge(vbtmd::load_bridge_config("hongqi"));
  const vbtmd::ModalBasis basis = vbtmd::modal_analysis(bridge, 2);
  const vbtmd::ModeReference mode{basis.frequencies_hz(0), vbtmd::modal_mass_at(bridge, basis, 0, 74.0, 0.0)};
  const vbtmd::Tmd one = vbtmd::tmd_from_ratios({0.03, 1.0237, 0.0401}, mode, 74.0, 0.0);
  EXPECT_NEAR(one.mass_kg, 17950.0, 0.02 * 17950.0);
  EXPECT_NEAR(one.stiffness_n_m, 5285e3, 0.02 * 5285e3);    // paper: k = 5285 kN/m
  EXPECT_NEAR(one.damping_n_s_m, 24.62e3, 0.02 * 24.62e3);  // paper: c = 24.62 kN·s/m
}

}  // namespace
}  // namespace tmdopt::problems
