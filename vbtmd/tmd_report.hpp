#pragma once
// A TMD as the outputs report it (tmdopt simulate's JSON, the vbtmd problem's description of a point):
// where it stands, its physical m, k, c, and its own ratios against the controlled mode (tmd.hpp):
//   mu_each = m / M_s (that device's own mass ratio; the design's μ is the total, Σ mu_each),
//   alpha = ω_t / ω_s,  zeta = c / (2 m ω_t).

#include <vector>

#include <nlohmann/json.hpp>

#include "vbtmd/tmd.hpp"

namespace tmdopt::vbtmd {

/// {s_m, e_m, mass_kg, stiffness_n_m, damping_n_s_m, mu_each, alpha, zeta} of one device.
nlohmann::json tmd_json(const Tmd& tmd, const ModeReference& mode);

/// {frequency_hz, modal_mass_kg} of the mode the ratios refer to.
nlohmann::json mode_json(const ModeReference& mode);

}  // namespace tmdopt::vbtmd
