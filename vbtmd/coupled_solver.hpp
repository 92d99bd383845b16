#pragma once
// The two coupled vehicle–bridge–TMD solvers behind one call (Liu, Li & Yu 2019, eq. (7)).
//
// Unknowns x = [bridge; vehicle DOFs of every vehicle in order; TMD DOFs], all from static equilibrium.
// With N_g the deck row of contact g (on the deck at step n), κ, m its tyre and rigid mass, W its static
// load, r its road elevation (vehicle_model.hpp), and N_t the deck row under TMD t:
//   M  = blockdiag(M_b + Σ_g m_g N_gᵀN_g,  M_v…,  m_t…)
//   K  = [K_b + Σ_g k_g N_gᵀN_g + Σ_t k_t N_tᵀN_t,  −k_g N_gᵀ e_jᵀ,  −k_t N_tᵀ;  sym.,  K_v…,  0;  sym., 0,
//   k_t] C  = the same with c for k (plus C_b Rayleigh, C_v), f  = [Σ_g N_gᵀ (−W_g − k_g r_g − c_g ṙ_g) +
//   F_centrifugal;  Σ_g (k_g r_g + c_g ṙ_g) e_j;  0]
// (tyre terms of contacts off the deck stay in K_v, C_v, f_v: the wheel rides the road alone).
//
// * reference: the bridge in its physical DOFs; M, C, K assembled sparse at every step and
//   M + γΔt C + βΔt² K factorised by SimplicialLDLT (the symbolic analysis is redone only when the
//   sparsity pattern changes, i.e. when a wheel moves onto another element).
// * fast: the bridge in N mass-normalised modes (u = Φ η, Φᵀ K Φ = Ω², Φᵀ C Φ from Rayleigh), rows
//   φ_g = Φᵀ N_gᵀ precomputed (PreparedCase). Each step the vehicle and TMD unknowns are condensed
//   exactly onto η: with A_v = M_v + γΔt C_v + βΔt² K_v (constant), P_v = A_v⁻¹, κ_g = βΔt² k_g + γΔt c_g,
//   τ_t likewise for the TMDs, the Schur complement is
//     S = I + γΔt Φᵀ C Φ + βΔt² Ω² + Σ_v Φ_v H_v Φ_vᵀ + Σ_t τ_t m_t/(m_t + τ_t) ψ_t ψ_tᵀ,
//     H_v = diag(m_g + κ_g) − diag(κ) P_v[j_g, j_h] diag(κ)   (g, h the vehicle's contacts on the deck),
//   an N×N solve per step (preconditioned conjugate gradients, dense Cholesky if they do not converge);
//   the vehicle and TMD accelerations follow by back-substitution.
// Both advance with the same NewmarkIntegrator (newmark.hpp). simulate() is const on the PreparedCase
// and keeps all scratch local: safe to call concurrently on one shared case.

#include <string>
#include <vector>

#include "vbtmd/newmark.hpp"
#include "vbtmd/prepared_case.hpp"
#include "vbtmd/simulation_result.hpp"
#include "vbtmd/tmd.hpp"

namespace tmdopt::vbtmd {

enum class SolverKind { Fast, Reference };
/// "fast" / "reference"; throws ConfigError naming `field` otherwise.
SolverKind parse_solver_kind(const std::string& text, const std::string& field = "solver.type");
const char* to_string(SolverKind kind);

/// Options of one simulation.
struct SimulationOptions {
  SolverKind solver = SolverKind::Fast;  ///< which solver
  RecordOptions record{};                ///< what to keep
  NewmarkParameters newmark{};           ///< β, γ (average acceleration by default)
};

/// One simulation of a prepared case with the given TMDs (may be empty). TMDs must lie on the deck.
SimulationResult simulate(const PreparedCase& prepared, const std::vector<Tmd>& tmds,
                          const SimulationOptions& options = {});
SimulationResult simulate_fast(const PreparedCase& prepared, const std::vector<Tmd>& tmds,
                               const SimulationOptions& options);
SimulationResult simulate_reference(const PreparedCase& prepared, const std::vector<Tmd>& tmds,
                                    const SimulationOptions& options);

/// The run with TMDs, the run without, and the damping rates per output point.
struct TmdComparison {
  SimulationResult without_tmd;
  SimulationResult with_tmd;
  std::vector<DampingRates> rates;  ///< one per output point
};
TmdComparison simulate_with_and_without(const PreparedCase& prepared, const std::vector<Tmd>& tmds,
                                        const SimulationOptions& options = {});

/// Checks every TMD is on the deck (0 ≤ s ≤ L) and physically valid; ConfigError naming tmds[i].
void validate_tmds(const std::vector<Tmd>& tmds, const BridgeModel& bridge);

/// Writes each vehicle's static equilibrium on its contacts' road elevation at step 0 into the vehicle
/// block of a coupled displacement vector d0 whose vehicle DOFs start at `vehicle_dof_start` (the number of
/// bridge unknowns: modes for the fast solver, physical DOFs for the reference solver). Bridge at rest.
void set_vehicle_equilibrium(const PreparedCase& prepared, int vehicle_dof_start, Eigen::VectorXd& d0);

/// Labels a result that ResultRecorder has sized: each contact with its vehicle and the contact's index
/// on that vehicle, each output point with its name and place (s_m, e_m), from `prepared` (both solvers).
void label_result(const PreparedCase& prepared, SimulationResult& result);

}  // namespace tmdopt::vbtmd
