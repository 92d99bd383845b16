#include "vbtmd/coupled_solver.hpp"

#include <sstream>

#include "vbtmd/config_reader.hpp"

namespace tmdopt::vbtmd {

SolverKind parse_solver_kind(const std::string& text, const std::string& field) {
  if (text == "fast") return SolverKind::Fast;
  if (text == "reference") return SolverKind::Reference;
  throw ConfigError(field + " must be \"fast\" or \"reference\", got \"" + text + "\"");
}

const char* to_string(SolverKind kind) {
  return kind == SolverKind::Fast ? "fast" : "reference";
}

void validate_tmds(const std::vector<Tmd>& tmds, const BridgeModel& bridge) {
  for (std::size_t i = 0; i < tmds.size(); ++i) {
    const std::string path = "tmds[" + std::to_string(i) + "]";
    tmds[i].validate(path);
    if (!(tmds[i].s_m >= 0 && tmds[i].s_m <= bridge.length_m())) {
      std::ostringstream os;
      os << path << ".s_m must be on the bridge, in [0, " << bridge.length_m() << "], got " << tmds[i].s_m;
      throw ConfigError(os.str());
    }
  }
}

SimulationResult simulate(const PreparedCase& prepared, const std::vector<Tmd>& tmds,
                          const SimulationOptions& options) {
  return options.solver == SolverKind::Fast ? simulate_fast(prepared, tmds, options)
                                            : simulate_reference(prepared, tmds, options);
}

TmdComparison simulate_with_and_without(const PreparedCase& prepared, const std::vector<Tmd>& tmds,
                                        const SimulationOptions& options) {
  TmdComparison c;
  c.without_tmd = simulate(prepared, {}, options);
  c.with_tmd = simulate(prepared, tmds, options);
  for (std::size_t o = 0; o < c.with_tmd.points.size(); ++o)
    c.rates.push_back(damping_rates(c.without_tmd.points[o], c.with_tmd.points[o]));
  return c;
}

void set_vehicle_equilibrium(const PreparedCase& prepared, int vehicle_dof_start, Eigen::VectorXd& d0) {
  const auto& vehicles = prepared.traffic().vehicles;
  for (int g0 = 0, vi = 0; vi < static_cast<int>(vehicles.size()); ++vi) {
    const VehicleModel& m = vehicles[vi].model;
    const int ncv = static_cast<int>(m.contacts.size());
    Eigen::VectorXd r(ncv);
    for (int i = 0; i < ncv; ++i) r(i) = prepared.road_m(0, g0 + i);
    g0 += ncv;
    if (m.num_dofs() > 0)
      d0.segment(vehicle_dof_start + prepared.vehicle_offsets()[vi], m.num_dofs()) = m.equilibrium_on(r);
  }
}

void label_result(const PreparedCase& prepared, SimulationResult& result) {
  const auto& contacts = prepared.contacts();
  for (std::size_t g = 0; g < contacts.size(); ++g) {
    result.contacts[g].vehicle = contacts[g].vehicle;
    result.contacts[g].contact = contacts[g].local;
  }
  const auto& outputs = prepared.outputs();
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    result.points[o].name = outputs[o].name;
    result.points[o].s_m = outputs[o].s_m;
    result.points[o].e_m = outputs[o].e_m;
  }
}

}  // namespace tmdopt::vbtmd
