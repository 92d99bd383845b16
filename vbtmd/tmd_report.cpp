#include "vbtmd/tmd_report.hpp"

namespace tmdopt::vbtmd {

nlohmann::json tmd_json(const Tmd& t, const ModeReference& mode) {
  const TmdRatios r = ratios_of(t, mode);
  return {{"s_m", t.s_m},
          {"e_m", t.e_m},
          {"mass_kg", t.mass_kg},
          {"stiffness_n_m", t.stiffness_n_m},
          {"damping_n_s_m", t.damping_n_s_m},
          {"mu_each", r.mu},
          {"alpha", r.alpha},
          {"zeta", r.zeta}};
}

nlohmann::json mode_json(const ModeReference& mode) {
  return {{"frequency_hz", mode.frequency_hz}, {"modal_mass_kg", mode.modal_mass_kg}};
}

}  // namespace tmdopt::vbtmd
