// tmdopt static — static deflections of a bridge under vertical point loads (vbtmd/static_analysis.hpp).
//   tmdopt static --bridge hongqi --load s=74,e=0,P=100e3 [--load ...] [--out FILE.json]
// A load is s (arc length, m), e (offset, m, positive outward; default 0) and P (downward force, N).
// Prints the vertical displacement (positive up) at each deck point of the config.
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "optim/json_io.hpp"
#include "optim/parse_values.hpp"
#include "optim/types.hpp"
#include "problems/static_load_spec.hpp"
#include "provenance/provenance.hpp"
#include "vbtmd/bridge_config.hpp"
#include "vbtmd/static_analysis.hpp"

namespace tmdopt::app {

namespace {

struct StaticArgs {
  std::string bridge;
  std::vector<std::string> loads;
  std::string out;
  std::string deck_half_width_m = "12.5";  ///< loads must lie on the deck (BRIEF §1: 25 m top width)
};

void run_static(const StaticArgs& a) {
  const vbtmd::BridgeConfig config = vbtmd::load_bridge_config(a.bridge);
  const vbtmd::BridgeModel model = vbtmd::build_bridge(config);
  std::vector<vbtmd::PointLoad> loads;
  const double half_width_m = optim::parse_real("--deck-half-width-m", a.deck_half_width_m);
  if (!(half_width_m > 0))
    throw optim::InvalidOption("--deck-half-width-m must be > 0, got '" + a.deck_half_width_m + "'");
  for (const auto& text : a.loads) loads.push_back(problems::parse_static_load(text, model.length_m(), half_width_m));
  const Eigen::VectorXd u = vbtmd::static_displacement(model, loads);
  std::cout << "bridge " << config.name << ": " << loads.size() << " load(s)\n";
  nlohmann::json j_loads = nlohmann::json::array(), j_points = nlohmann::json::array();
  for (const auto& l : loads) {
    std::cout << "  load s = " << l.s_m << " m, e = " << l.e_m << " m, P = " << l.downward_force_n
              << " N (down)\n";
    j_loads.push_back({{"s_m", l.s_m}, {"e_m", l.e_m}, {"downward_force_n", l.downward_force_n}});
  }
  std::cout << "vertical displacement (positive up) at the deck points:\n";
  for (const auto& p : config.deck_points) {
    const double w = model.vertical_row(p.s_m, p.e_m).dot(u);
    std::printf("  %-22s s = %8.3f m  e = %7.3f m  w = %+.6e m (%+.4f mm)\n", p.name.c_str(), p.s_m, p.e_m, w,
                w * 1e3);
    j_points.push_back({{"name", p.name}, {"s_m", p.s_m}, {"e_m", p.e_m}, {"vertical_displacement_m", w}});
  }
  if (!a.out.empty()) {
    nlohmann::json j = {{"bridge", config.name}, {"loads", j_loads}, {"deck_points", j_points}};
    j["provenance"] = provenance::make({{"command", "static"}, {"bridge", a.bridge}, {"loads", j_loads}}, 1);
    optim::write_json_atomic(a.out, j);
    std::cout << "wrote " << a.out << "\n";
  }
}

}  // namespace

void add_static_command(CLI::App& app) {
  auto args = std::make_shared<StaticArgs>();
  auto* cmd = app.add_subcommand("static", "Static deflections of a bridge under vertical point loads");
  cmd->add_option("--bridge", args->bridge, "bridge config: a shipped name (hongqi) or a JSON path")
      ->required();
  cmd->add_option("--load", args->loads, "a load s=ARC_M,e=OFFSET_M,P=DOWNWARD_N (repeatable)")->required();
  cmd->add_option("--out", args->out, "write the deflections as JSON to this file (atomically)");
  cmd->add_option("--deck-half-width-m", args->deck_half_width_m,
                  "half the deck width; every load's |e| must be within it (default 12.5)");
  cmd->callback([args] { run_static(*args); });
}

}  // namespace tmdopt::app
