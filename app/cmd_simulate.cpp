// tmdopt simulate — one vehicle–bridge–TMD simulation of a case; prints the peaks, writes JSON.
//
//   tmdopt simulate --case hongqi [--tmd n=3,mu=0.03,alpha=1.0,zeta=0.05] [--no-tmd]
//                   [--solver fast|reference] [--speed-kmh 90] [--out result.json]
// --tmd's mu is the TOTAL mass ratio of the n TMDs (each mu/n), as in every other interface; mu_each=
// gives it per TMD. With TMDs (the case's design, or --tmd), the run without TMDs is made too and the
// damping rates of BRIEF §6 are reported at every output point (the case's reference point named). The
// JSON gives the design (mu_total, mu_each), each device's mass in kg and own ratio mu_each, and mu_total
// of all devices, and when the traffic is on the deck.
#include <iomanip>
#include <iostream>
#include <optional>

#include "app/commands.hpp"
#include "optim/json_io.hpp"
#include "optim/parse_values.hpp"
#include "provenance/provenance.hpp"
#include "vbtmd/case_config.hpp"
#include "vbtmd/config_reader.hpp"
#include "vbtmd/coupled_solver.hpp"
#include "vbtmd/tmd_report.hpp"
#include "vbtmd/traffic_occupancy.hpp"

namespace tmdopt::app {

namespace {

struct SimulateArgs {
  std::string case_name = "hongqi";
  std::string tmd_spec;
  bool no_tmd = false;
  std::string solver;
  std::string speed_kmh;  ///< empty = the case's speed; else > 0 (0 is no speed to override with)
  std::string out;
  bool contact_forces = false;
  bool speed_given = false;  ///< --speed-kmh was given (also as --speed-kmh "", which is an error)
};

void print_point(const vbtmd::PointResponse& p) {
  std::cout << "  " << std::left << std::setw(22) << p.name << std::right << std::setprecision(5)
            << " D = " << p.peak_displacement_m * 1e3 << " mm, A = " << p.peak_acceleration_m_s2
            << " m/s², D_0 = " << p.peak_static_displacement_m * 1e3 << " mm, IM = " << p.impact_factor()
            << "\n";
}

// The top-level peak keys of a result's JSON are the reference point's (to_json writes the first point's).
nlohmann::json with_reference_peaks(nlohmann::json j, const vbtmd::SimulationResult& r,
                                    std::size_t reference) {
  const vbtmd::PointResponse& p = r.points.at(reference);
  j["reference_point"] = p.name;
  j["peak_displacement_m"] = p.peak_displacement_m;
  j["peak_acceleration_m_s2"] = p.peak_acceleration_m_s2;
  j["static_peak_displacement_m"] = p.peak_static_displacement_m;
  j["impact_factor"] = p.impact_factor();
  return j;
}

void run(const SimulateArgs& args) {
  nlohmann::json case_json = vbtmd::load_config(args.case_name, "cases");
  if (args.speed_given)
    vbtmd::override_case_speed(case_json, optim::parse_real("--speed-kmh", args.speed_kmh));
  const vbtmd::CaseConfig config = vbtmd::parse_case_config(case_json, "case");
  if (!args.out.empty()) optim::ensure_writable(args.out);
  std::optional<vbtmd::TmdDesign> design;
  if (!args.tmd_spec.empty()) {
    if (args.no_tmd) throw vbtmd::ConfigError("--tmd and --no-tmd are exclusive");
    // Without a design in the case: 3 TMDs of total μ 0.03 at the Den Hartog point of that total.
    const vbtmd::TmdRatios dh = vbtmd::den_hartog_ratios(0.03);
    const vbtmd::TmdDesign defaults =
        config.tmd_design.value_or(vbtmd::TmdDesign{3, 0.03, dh.alpha, dh.zeta});
    design = vbtmd::parse_tmd_design_spec(args.tmd_spec, defaults);
  }
  const auto prepared = vbtmd::prepare_case(config);
  const std::vector<vbtmd::Tmd> tmds =
      args.no_tmd ? std::vector<vbtmd::Tmd>{} : vbtmd::case_tmds(config, *prepared, design);
  vbtmd::SimulationOptions options;
  options.solver = args.solver.empty() ? config.solver : vbtmd::parse_solver_kind(args.solver, "--solver");
  options.record.contact_forces = args.contact_forces;

  nlohmann::json out;
  out["case"] = config.name;
  out["solver"] = vbtmd::to_string(options.solver);
  out["num_modes"] = prepared->num_modes();
  out["time_step_s"] = prepared->time_step_s();
  out["tmds"] = nlohmann::json::array();
  const vbtmd::ModeReference mode = vbtmd::case_mode_reference(config, *prepared);
  out["controlled_mode"] = vbtmd::mode_json(mode);
  out["controlled_mode"]["mode"] = config.tmd_layout.mode;
  const std::optional<vbtmd::TmdDesign>& used = design ? design : config.tmd_design;
  if (!args.no_tmd && used && config.tmd_devices.empty())
    out["design"] = {{"n", used->n},
                     {"mu_total", used->mu_total},
                     {"mu_each", used->mu_each()},
                     {"alpha", used->alpha},
                     {"zeta", used->zeta}};
  double mu_total = 0;
  for (const auto& t : tmds) {
    out["tmds"].push_back(vbtmd::tmd_json(t, mode));
    mu_total += out["tmds"].back()["mu_each"].get<double>();
  }
  const std::size_t reference = vbtmd::reference_point_index(config);
  out["reference_point"] = config.reference_point;
  const vbtmd::TrafficOccupancy occupancy =
      vbtmd::traffic_occupancy(prepared->traffic(), prepared->geometry());
  out["traffic"] = {{"vehicles", prepared->traffic().vehicles.size()},
                    {"first_entry_time_s", occupancy.first_entry_time_s},
                    {"last_exit_time_s", occupancy.last_exit_time_s},
                    {"max_vehicles_on_deck", occupancy.max_vehicles_on_deck}};
  out["mu_total"] = mu_total;
  std::cout << "case " << config.name << ": " << prepared->traffic().vehicles.size() << " vehicles, "
            << prepared->num_steps() << " steps of " << prepared->time_step_s() << " s, solver "
            << vbtmd::to_string(options.solver) << " (" << prepared->num_modes() << " modes), " << tmds.size()
            << (tmds.size() == 1 ? " TMD" : " TMDs");
  if (!tmds.empty()) {
    std::cout << ": mu total " << mu_total << ", masses";
    for (const auto& t : tmds) std::cout << " " << t.mass_kg;
    std::cout << " kg";
  }
  std::cout << "\n";
  if (out.contains("design")) std::cout << "design: " << vbtmd::describe(*used) << "\n";
  std::cout << "traffic: first wheel on the deck at " << occupancy.first_entry_time_s
            << " s, last wheel off at " << occupancy.last_exit_time_s << " s, at most "
            << occupancy.max_vehicles_on_deck << " vehicles on the deck at once\n";
  if (tmds.empty()) {
    const vbtmd::SimulationResult r = vbtmd::simulate(*prepared, tmds, options);
    std::cout << "without TMD (" << r.wall_time_s << " s):\n";
    for (const auto& p : r.points) print_point(p);
    if (r.lost_contact) std::cout << "  warning: a wheel lost contact (contact force < 0)\n";
    out.update(with_reference_peaks(vbtmd::to_json(r), r, reference));
  } else {
    const vbtmd::TmdComparison c = vbtmd::simulate_with_and_without(*prepared, tmds, options);
    std::cout << "without TMD (" << c.without_tmd.wall_time_s << " s):\n";
    for (const auto& p : c.without_tmd.points) print_point(p);
    std::cout << "with " << tmds.size() << (tmds.size() == 1 ? " TMD (" : " TMDs (") << c.with_tmd.wall_time_s
              << " s):\n";
    for (const auto& p : c.with_tmd.points) print_point(p);
    std::cout << "damping rates (reference point: " << config.reference_point
              << "): beta = (D_max - D_z)/(D_max - D_0), D reduction = (D_max - D_z)/D_max, A reduction = "
                 "(A_max - A_z)/A_max\n";
    for (std::size_t o = 0; o < c.rates.size(); ++o) {
      const vbtmd::DampingRates& d = c.rates[o];
      std::cout << "  " << std::left << std::setw(22) << c.with_tmd.points[o].name << std::right
                << " beta = " << d.displacement_beta << ", D reduction = " << d.displacement_reduction
                << ", A reduction = " << d.acceleration_reduction << "\n";
    }
    if (c.with_tmd.lost_contact || c.without_tmd.lost_contact)
      std::cout << "  warning: a wheel lost contact (contact force < 0)\n";
    out.update(with_reference_peaks(vbtmd::to_json(c.with_tmd), c.with_tmd, reference));
    out["without_tmd"] = with_reference_peaks(vbtmd::to_json(c.without_tmd), c.without_tmd, reference);
    out["damping_rates"] = nlohmann::json::array();
    for (std::size_t o = 0; o < c.rates.size(); ++o) {
      nlohmann::json rj = vbtmd::to_json(c.rates[o]);
      rj["point"] = c.with_tmd.points[o].name;
      out["damping_rates"].push_back(rj);
    }
  }
  if (!args.out.empty()) {
    out["provenance"] = provenance::make({{"command", "simulate"},
                                          {"case", case_json},
                                          {"tmd", args.tmd_spec},
                                          {"no_tmd", args.no_tmd},
                                          {"solver", vbtmd::to_string(options.solver)},
                                          {"contact_forces", args.contact_forces}},
                                         1);
    optim::write_json_atomic(args.out, out);
    std::cout << "wrote " << args.out << "\n";
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd =
      app.add_subcommand("simulate", "Simulate a vehicle-bridge-TMD case and print the peak responses");
  cmd->add_option("--case", args->case_name, "case file or shipped case name")->capture_default_str();
  cmd->add_option(
      "--tmd", args->tmd_spec,
      "TMD design n=..,mu=..,alpha=..,zeta=.. on the case's layout; mu = TOTAL mass ratio of the n TMDs "
      "(mu_each=.. per TMD); keys left out keep the case's design (hongqi: n=3, mu 0.03, alpha 1.0237, zeta "
      "0.0134), or without one 3 TMDs of mu 0.03 at its Den Hartog point");
  cmd->add_flag("--no-tmd", args->no_tmd, "simulate without TMDs");
  cmd->add_option("--solver", args->solver, "fast or reference (default: the case's)");
  auto* speed = cmd->add_option("--speed-kmh", args->speed_kmh, "override every vehicle's speed (km/h), > 0");
  cmd->add_option("--out", args->out, "write the result JSON here (atomically)");
  cmd->add_flag("--contact-forces", args->contact_forces, "include full contact force histories in the JSON");
  cmd->callback([args, speed] {
    args->speed_given = speed->count() > 0;
    run(*args);
  });
}

}  // namespace tmdopt::app
