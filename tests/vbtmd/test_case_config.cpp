// Case files: the shipped reference case parses to BRIEF's numbers; invalid cases fail naming the field.
#include <gtest/gtest.h>

#include "vbtmd/case_config.hpp"
#include "vbtmd/config_reader.hpp"

namespace tmdopt::vbtmd {
namespace {

nlohmann::json small_case() {
  return nlohmann::json::parse(R"({
    "name": "small",
    "bridge": "hongqi",
    "traffic": {"motorcade": {"vehicle": "truck2axle", "count": 2, "spacing_m": 20, "speed_kmh": 50,
                              "lane_offset_m": 10.5}},
    "road": {"class": "C", "seed": 3},
    "tmds": {"layout": {"s_m": 74, "e_min_m": -8, "e_max_m": 8},
             "design": {"n": 3, "mu_total": 0.03, "alpha": 1.0, "zeta": 0.02}},
    "solver": {"type": "fast", "num_modes": 10, "time_step_s": 0.01, "tail_s": 1.0}
  })");
}

void expect_error(const nlohmann::json& j, const std::string& fragment) {
  try {
    parse_case_config(j);
    FAIL() << "expected ConfigError containing '" << fragment << "'";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CaseConfig, ShippedReferenceCaseHoldsTheBriefsNumbers) {
  const CaseConfig c = load_case_config("hongqi");
  EXPECT_EQ(c.traffic.vehicles.size(), 10u);
  EXPECT_DOUBLE_EQ(c.traffic.vehicles[0].speed_m_s, 50 / 3.6);
  EXPECT_DOUBLE_EQ(c.traffic.vehicles[3].lane_offset_m, 10.5);
  EXPECT_NEAR(c.traffic.vehicles[0].start_position_m - c.traffic.vehicles[1].start_position_m, 20.0, 1e-9);
  EXPECT_EQ(c.road.road_class, RoadClass::C);
  EXPECT_FALSE(c.road.smooth);
  ASSERT_TRUE(c.tmd_design.has_value());
  EXPECT_EQ(c.tmd_design->n, 3);
  EXPECT_DOUBLE_EQ(c.tmd_design->mu_total, 0.03);  // the paper's each μ 0.01, three TMDs
  EXPECT_DOUBLE_EQ(c.tmd_design->mu_each(), 0.01);
  EXPECT_EQ(c.tmd_layout.offsets_m(3), (std::vector<double>{-8, 0, 8}));
  EXPECT_DOUBLE_EQ(c.tmd_layout.s_m, 74.0);
  ASSERT_GE(c.outputs.size(), 2u);
  EXPECT_EQ(c.outputs[0].name, "mid_main_span");
  EXPECT_DOUBLE_EQ(c.outputs[1].e_m, 10.5);
  EXPECT_EQ(c.reference_point, "mid_main_span");  // named in the file, not implied by the order
  EXPECT_EQ(reference_point_index(c), 0u);
}

TEST(CaseConfig, ReferencePointIsNamedAndChecked) {
  auto j = small_case();
  j["outputs"] = nlohmann::json::parse(R"([{"name": "mid_main_span", "s_m": 74, "e_m": 0},
                                           {"name": "mid_main_span_lane", "s_m": 74, "e_m": 10.5}])");
  j["reference_point"] = "mid_main_span_lane";
  EXPECT_EQ(reference_point_index(parse_case_config(j)), 1u);
  j.erase("reference_point");  // default: the first output
  EXPECT_EQ(parse_case_config(j).reference_point, j["outputs"][0]["name"].get<std::string>());
  j["reference_point"] = "deck_edge";
  expect_error(j,
               "case.reference_point must name an output point (mid_main_span, mid_main_span_lane), got "
               "'deck_edge'");
}

TEST(CaseConfig, StepCountsAgree) {
  // The JSON's num_steps is the number of time steps, as the prepared case (and `tmdopt simulate`) say;
  // the histories hold one sample more (t_0 = 0).
  const CaseConfig c = parse_case_config(small_case());
  const auto pc = prepare_case(c);
  const SimulationResult r = simulate(*pc, {});
  EXPECT_EQ(r.num_steps, pc->num_steps());
  EXPECT_EQ(r.time_s.size(), static_cast<std::size_t>(pc->num_steps()) + 1);
  EXPECT_EQ(to_json(r)["num_steps"], pc->num_steps());
}

TEST(CaseConfig, MuEachIsPerTmdAndMuTotalIsTheGroup) {
  auto j = small_case();
  const CaseConfig total = parse_case_config(j);
  j["tmds"]["design"].erase("mu_total");
  j["tmds"]["design"]["mu_each"] = 0.01;
  const CaseConfig each = parse_case_config(j);
  ASSERT_TRUE(total.tmd_design && each.tmd_design);
  EXPECT_DOUBLE_EQ(total.tmd_design->mu_total, 0.03);
  EXPECT_DOUBLE_EQ(each.tmd_design->mu_total, 0.03);
  EXPECT_DOUBLE_EQ(each.tmd_design->each().mu, 0.01);
}

TEST(CaseConfig, SmallCaseRunsWithAndWithoutTmds) {
  const CaseConfig c = parse_case_config(small_case());
  const auto pc = prepare_case(c);
  const std::vector<Tmd> tmds = case_tmds(c, *pc);
  ASSERT_EQ(tmds.size(), 3u);
  // μ = 0.01 of the first mode's modal mass at mid main span (≈ 598 t, BRIEF §1).
  EXPECT_NEAR(tmds[0].mass_kg, 0.01 * 598e3, 0.02 * 5980);
  const TmdComparison r = simulate_with_and_without(*pc, tmds);
  EXPECT_GT(r.without_tmd.points[0].peak_displacement_m,
            r.without_tmd.points[0].peak_static_displacement_m * 0.9);
  EXPECT_LT(r.with_tmd.points[0].peak_displacement_m, r.without_tmd.points[0].peak_displacement_m * 1.05);
  EXPECT_EQ(r.rates.size(), r.with_tmd.points.size());
  EXPECT_FALSE(r.with_tmd.lost_contact);
}

TEST(CaseConfig, InvalidCasesNameTheFieldAndValue) {
  {
    auto j = small_case();
    j["solver"]["time_step_s"] = 0.5;
    expect_error(j, "solver.time_step_s must be in [1e-05, 0.05], got 0.5");
  }
  {
    auto j = small_case();
    j["traffic"]["motorcade"]["lane_offset_m"] = 12.0;  // wheel at 12.9 m > 12.5 m
    expect_error(j, "off the deck");
  }
  {
    auto j = small_case();
    j["tmds"]["layout"]["s_m"] = 160.0;
    expect_error(j, "tmds.layout.s_m must be on the bridge");
  }
  {  // the old per-TMD key is refused, not read as the total (issue 14)
    auto j = small_case();
    j["tmds"]["design"].erase("mu_total");
    j["tmds"]["design"]["mu"] = 0.01;
    expect_error(j, "tmds.design.mu is no longer accepted: it meant each TMD's mass ratio");
  }
  {
    auto j = small_case();
    j["tmds"]["design"]["mu_each"] = 0.01;
    expect_error(j, "tmds.design.mu_total and mu_each are both given: give exactly one");
    j["tmds"]["design"].erase("mu_total");
    j["tmds"]["design"].erase("mu_each");
    expect_error(j, "tmds.design.mu_total is missing: give the design's mass as mu_total");
  }
  {
    auto j = small_case();
    j["tmds"].erase("design");
    j["tmds"]["devices"] =
        nlohmann::json::parse(R"([{"s_m": 74, "e_m": 0, "mu": 0.01, "alpha": 1, "zeta": 0}])");
    expect_error(j, "tmds.devices[0].mu is not accepted for a device: write its own mass ratio as mu_each");
    j["tmds"]["devices"][0].erase("mu");
    j["tmds"]["devices"][0]["mu_total"] = 0.01;  // a device has no total: the same refusal, with the reason
    expect_error(
        j, "tmds.devices[0].mu_total is not accepted for a device: write its own mass ratio as mu_each");
  }
  {
    auto j = small_case();
    j["tmds"].erase("design");
    j["tmds"]["devices"] = nlohmann::json::parse(
        R"([{"s_m": 74, "e_m": 0, "mass_kg": 6000, "stiffness_n_m": -1e6, "damping_n_s_m": 1e3}])");
    expect_error(j, "tmds.devices[0].stiffness_n_m must be > 0, got -1e+06");
  }
  {
    auto j = small_case();
    j["traffic"]["motorcade"]["vehicle"] =
        nlohmann::json::parse(R"({"type": "sprung_mass", "mass_kg": 5750, "stiffness_n_m": -1595e3})");
    expect_error(j, "stiffness_n_m must be > 0");
  }
  {
    auto j = small_case();
    j["solver"]["time_stp_s"] = 0.01;
    expect_error(j, "solver.time_stp_s is not a known key");
  }
  {
    auto j = small_case();
    j["colour"] = "red";
    expect_error(j, "case.colour is not a known key");
  }
  {
    auto j = small_case();
    j["solver"]["type"] = "slow";
    expect_error(j, "solver.type must be \"fast\" or \"reference\", got \"slow\"");
  }
  EXPECT_THROW(load_case_config("no_such_case"), ConfigError);
}

TEST(CaseConfig, SpeedOverrideAppliesToEveryVehicle) {
  auto j = small_case();
  override_case_speed(j, 90);
  const CaseConfig c = parse_case_config(j);
  for (const auto& v : c.traffic.vehicles) EXPECT_DOUBLE_EQ(v.speed_m_s, 25.0);
  EXPECT_THROW(override_case_speed(j, -5), ConfigError);
}

}  // namespace
}  // namespace tmdopt::vbtmd
