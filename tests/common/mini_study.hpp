#pragma once
// The miniature study of the study tests (test_study_run.cpp) and the resume tests (test_resume.cpp):
// the reference case made small (2 vehicles, 10 modes, 0.01 s steps: ~10 ms a simulation) and every
// section of the study on coarse grids and budgets of 12-15 evaluations.

#include <string>

#include <nlohmann/json.hpp>

namespace tmdopt::test_tools {

/// The shipped reference case (`hongqi`, as JSON) made small.
inline nlohmann::json mini_case(nlohmann::json hongqi) {
  hongqi["traffic"]["motorcade"]["count"] = 2;
  hongqi["solver"] = {{"type", "fast"}, {"num_modes", 10}, {"time_step_s", 0.01}, {"tail_s", 0.5}};
  return hongqi;
}

/// The miniature study on the case file at `case_path`.
inline nlohmann::json mini_study(const std::string& case_path) {
  return {
      {"case", case_path},
      {"tmds", 3},
      {"mu0", 0.03},
      {"speed_sweep",
       {{"speeds_kmh", {40, 50, 60}},
        {"road_classes", {"C"}},
        {"seeds", {1}},
        {"design_class", "C"},
        {"envelope_points", 7}}},
      {"dh_method",
       {{"mu", {0.005, 0.05}},
        {"alpha", {0.6, 1.4}},
        {"zeta", {0.0, 0.3}},
        {"mu_points", 3},
        {"alpha_points", 3},
        {"zeta_points", 3}}},
      {"box", {{"mu", {0.003, 0.09}}, {"alpha", {0.6, 1.4}}, {"zeta", {0.0, 0.3}}}},
      {"surfaces", {{"mu_values", {0.03}}, {"points", {3, 3}}, {"ps_spec", "ps:step=[0.1;0.1],eps=0.05"}}},
      {"comparison",
       {{"budget", 12},
        {"methods",
         {{{"label", "ergodic search"}, {"spec", "grid:points=[2;2;2]"}, {"figure", "fig17"}},
          {{"label", "GA"},
           {"spec", "ga:population=4,generations=3"},
           {"seeds", {1, 2}},
           {"figure", "fig18"}},
          {{"label", "PS"},
           {"spec", "ps:step=[0.1;0.1;0.1],eps=0.05"},
           {"start_mu", 0.03},
           {"figure", "fig20a"}},
          {{"label", "VAPS"},
           {"spec", "vaps:eta=[0.1;0.1;0.1],eps=0.05"},
           {"start_mu", 0.03},
           {"figure", "fig20a"}}}},
        {"peers",
         {{{"label", "nlopt_bobyqa"}, {"spec", "nlopt_bobyqa"}, {"start_mu", 0.03}},
          {{"label", "random"}, {"spec", "random"}, {"seeds", {1, 2}}}}}}},
      {"independent",
       {{"budget", 15},
        {"methods",
         {{{"label", "PS 9"},
           {"spec", "ps:step=[0.1;0.1;0.1;0.1;0.1;0.1;0.1;0.1;0.1],eps=0.05"},
           {"start_mu", 0.03}},
          {{"label", "random 9"}, {"spec", "random"}, {"seeds", {1, 2}}}}}}}};
}

}  // namespace tmdopt::test_tools
