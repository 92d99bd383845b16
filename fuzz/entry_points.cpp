#include "fuzz/entry_points.hpp"

#include "base/json_text.hpp"
#include "fuzz/data_entry_points.hpp"
#include "fuzz/expect_clean.hpp"
#include "optim/campaign.hpp"
#include "optim/options.hpp"
#include "optim/parse_values.hpp"
#include "optim/registry.hpp"
#include "problems/builtin_problems.hpp"
#include "problems/vbtmd_problem.hpp"
#include "study/study_config.hpp"
#include "vbtmd/bridge_config.hpp"
#include "vbtmd/case_config.hpp"
#include "vbtmd/tmd.hpp"
#include "vbtmd/vehicle_config.hpp"

namespace tmdopt::fuzz {

namespace {

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

nlohmann::json json_of(const std::uint8_t* data, std::size_t size) {
  return base::parse_json_text(text_of(data, size), "fuzz input");
}

void run_json_text(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)base::echo(json_of(data, size)); });
}

void run_problem_spec(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] {
    const std::string text = text_of(data, size);
    const optim::Spec spec = optim::Spec::parse(text);
    if (spec.name == "vbtmd" || spec.name == "vbtmd_dh") {
      // Creating either simulates the case (seconds); its options are what comes from outside.
      (void)problems::parse_vbtmd_options(spec.name, spec.params);
      return;
    }
    (void)problems::problem_registry().create(text);
  });
}

void run_optimizer_spec(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)optim::optimizer_registry().create(text_of(data, size)); });
}

/// First byte chooses the parser of command-line values; the rest is the value.
void run_option_values(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string text = text_of(data + 1, size - 1);
  expect_clean([&] {
    switch (data[0] % 4) {
      case 0:
        (void)optim::parse_real("--value", text);
        break;
      case 1:
        (void)optim::parse_count("--value", text);
        break;
      case 2:
        (void)optim::parse_point("--start", text);
        break;
      default:
        (void)vbtmd::parse_tmd_design_spec(text, vbtmd::TmdDesign{});
        break;
    }
  });
}

void run_case_config(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)vbtmd::parse_case_config(json_of(data, size)); });
}

void run_bridge_config(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)vbtmd::parse_bridge_config(json_of(data, size)); });
}

void run_vehicle_config(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)vbtmd::parse_vehicle_config(json_of(data, size)); });
}

void run_campaign(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)optim::Campaign::from_json(json_of(data, size)); });
}

void run_study_config(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)study::parse_study_config(json_of(data, size)); });
}

}  // namespace

const std::vector<FuzzTarget>& fuzz_targets() {
  static const std::vector<FuzzTarget> targets = {
      {"json_text", run_json_text, "base::parse_json_text and echo (every config file)"},
      {"problem_spec", run_problem_spec, "--problem specs (problem registry, vbtmd options)"},
      {"optimizer_spec", run_optimizer_spec, "--optimizer specs (optimiser registry and option tables)"},
      {"option_values", run_option_values, "--budget/--seed/--start/--tmd values"},
      {"case_config", run_case_config, "case JSON (bridge, traffic, road, TMDs, solver, outputs)"},
      {"bridge_config", run_bridge_config, "bridge JSON"},
      {"vehicle_config", run_vehicle_config, "vehicle JSON"},
      {"campaign", run_campaign, "campaign JSON (tmdopt suite)"},
      {"study_config", run_study_config, "study JSON (tmdopt study)"},
      {"points_csv", run_points_csv, "points CSV (tmdopt evaluate --points, optim/point_csv)"},
      {"point_objective", run_point_objective, "vbtmd point= expressions (NAME, max(...), sum(w*A,...))"},
      {"ert_csv", run_ert_csv, "ert.csv (experiment/statistics read_ert_csv)"},
      {"coco_folder", run_coco_folder, "COCO bbob-new2 data: .info, .dat, .tdat (experiment read_coco)"},
      {"ioh_folder", run_ioh_folder, "IOHprofiler data: meta JSON and .dat (experiment read_ioh)"},
      {"manifest", run_manifest, "an output folder's manifest.json (optim::OutputDir::claim)"},
      {"load_spec", run_load_spec, "tmdopt static --load values (problems/static_load_spec)"},
  };
  return targets;
}

const FuzzTarget* find_fuzz_target(const std::string& name) {
  for (const auto& t : fuzz_targets())
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace tmdopt::fuzz
