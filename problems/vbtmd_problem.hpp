#pragma once
// The vehicle–bridge–TMD design problem (Liu, Li & Yu, PLOS ONE 2019, doi 10.1371/journal.pone.0215773,
// sections 6.1–6.6): choose the ratios of the TMDs at mid main span to minimise the peak mid-span vertical
// displacement D_z of the bridge under the motorcade.
//
// Variables.
//   layout=distributed (default): x = {μ, α, ζ} for n identical TMDs (the paper's design), where
//     μ is the TOTAL mass ratio of the group: each TMD has mass (μ/n) M_s.  NOTE: the paper's 3-TMD
//     "μ = 0.01" is PER TMD, i.e. our μ = 0.03 (BRIEF §1);
//     α = ω_t / ω_s (every TMD), ζ = c / (2 m ω_t) (every TMD; relative to the TMD's own frequency).
//   layout=independent: x = {μ_1, α_1, ζ_1, …, μ_n, α_n, ζ_n}, one triple per TMD, μ_k TMD k's OWN mass ratio
//     (so n identical TMDs μ_k = μ/n give exactly the distributed design of total μ). The μ_k bounds are the
//     distributed bounds divided by n.
//   M_s is the modal mass of the controlled mode normalised to unit deck displacement at the case's
//   reference point, f_s its frequency (vbtmd/tmd.hpp: m = μ M_s, k = m (α ω_s)², c = 2 ζ m α ω_s).
//
// Default box (our choice, options mu_min … zeta_max; the paper's Eq 13 region is not in its text):
//   μ ∈ [0.001, 0.1] total (covers the paper's single-TMD sweep 0.001–0.05 and its 3-TMD designs at
//   0.01–0.02 per TMD), α ∈ [0.5, 1.5], ζ ∈ [0, 0.3] (the paper's 1-D sweeps use α ∈ [0.2, 2.2] and
//   ζ ∈ [0, 0.8]; a box that wide makes PS's relative steps coarse — widen it by option for the sweeps).
//
// Start point: the Den Hartog point at μ = mu0 (total; the group acts on the mode as one TMD of the total
// mass): α = 1/(1 + μ) and ζ in the form chosen by option start (see the ζ convention below; BRIEF §2).
//
// Objective (option objective), measured at the output point(s) named by option point (point_objective.hpp;
// default: the case's reference_point, for hongqi mid_main_span = centre line at mid main span):
//   displacement (default): the peak vertical displacement D_z in mm;   acceleration: A_z in m/s²;
//   mix: w D_z / D_max + (1 − w) A_z / A_max, normalised by that point's no-TMD values (w = option weight).
//   point=max(A,B) minimises the worse of two points, point=sum(0.5*A,0.5*B) a weighted sum.
// ζ convention: ζ = c / (2 m ω_t), relative to the TMD's OWN frequency ω_t = α ω_s (c = 2 ζ m α ω_s).
// The paper's Den Hartog form ζ = sqrt(3μ/(8(1+μ)³)) is, strictly, the classical optimum of the damping
// ratio measured against the STRUCTURE's frequency, c / (2 m ω_s); start=paper (default) uses it as our ζ,
// as the paper does; start=classical uses the classical optimum in our convention, sqrt(3μ/(8(1+μ)))
// (tmd_classical.hpp; it is the paper's value divided by α = 1/(1+μ)).
// Robust variants (option robust): with several road seeds (option seeds) and/or speeds (option
// speeds_kmh), one prepared case per (seed, speed) pair; robust=mean averages the objective over them,
// robust=worst takes the largest. robust=none requires a single case.
//
// Everything TMD-independent is prepared once, at construction, in the TmdCaseModel(s); evaluate() is
// deterministic (fixed road seeds: common random numbers for every optimiser) and thread-safe when the
// cases are.

#include <memory>
#include <string>
#include <vector>

#include "optim/options.hpp"
#include "optim/problem.hpp"
#include "optim/registry.hpp"
#include "problems/point_objective.hpp"
#include "problems/tmd_case_model.hpp"

namespace tmdopt::problems {

/// Options of `vbtmd` (and of `vbtmd_dh`, which uses the distributed layout).
struct VbtmdOptions {
  /// Simulation case: the name of a shipped case (configs/cases/NAME.json) or a path to a case file.
  std::string case_name = "hongqi";
  /// "distributed" (n identical TMDs, variables {μ, α, ζ}) or "independent" (3n variables).
  std::string layout = "distributed";
  /// Number of TMDs; 0 = the case's own count (3 for the reference case).
  std::size_t tmds = 0;
  /// "displacement" (D_z, mm), "acceleration" (A_z, m/s²) or "mix" (see weight).
  std::string objective = "displacement";
  /// Weight w of the displacement term in objective=mix, in [0, 1].
  double weight = 0.5;
  /// Output point(s) of the objective: "" = the case's reference_point; NAME; max(A,B,...);
  /// sum(wA*A,wB*B,...) (point_objective.hpp).
  std::string point = "";
  /// Den Hartog start: "paper" (ζ = sqrt(3μ/(8(1+μ)³))) or "classical" (ζ = sqrt(3μ/(8(1+μ)))).
  std::string start = "paper";
  /// Lower bound of the total mass ratio μ, > 0.
  double mu_min = 0.001;
  /// Upper bound of the total mass ratio μ, > mu_min.
  double mu_max = 0.1;
  /// Lower bound of the frequency ratio α, > 0.
  double alpha_min = 0.5;
  /// Upper bound of α, > alpha_min.
  double alpha_max = 1.5;
  /// Lower bound of the damping ratio ζ, >= 0.
  double zeta_min = 0.0;
  /// Upper bound of ζ, > zeta_min.
  double zeta_max = 0.3;
  /// Total mass ratio of the Den Hartog start point, inside [mu_min, mu_max].
  double mu0 = 0.03;
  /// "none", "mean" or "worst" over the cases given by seeds × speeds_kmh.
  std::string robust = "none";
  /// Road seeds (non-negative integers); empty = the case's own seed.
  std::vector<double> seeds = {};
  /// Vehicle speeds in km/h (> 0); empty = the case's own speed.
  std::vector<double> speeds_kmh = {};
  /// Coupled solver: "fast" (modal, condensed) or "reference" (full DOFs).
  std::string solver = "fast";
  /// A simulation in which a wheel loses contact (contact force < 0; e.g. class H road at 120 km/h):
  /// "fail" (default) makes the evaluation a failure (status "threw" with the reason; the optimiser
  /// sees +inf), since the permanent-contact model no longer holds and its peaks are not physical;
  /// "accept" keeps the value (the earlier behaviour), for studies of the model itself.
  std::string lost_contact = "fail";

  /// Throws InvalidOption naming the field, its value and the bound broken.
  void validate() const;
};

/// The option table of `vbtmd`.
const optim::OptionTable<VbtmdOptions>& vbtmd_option_table();

/// How the prepared cases are combined.
enum class RobustMode { kNone, kMean, kWorst };
/// What is minimised.
enum class VbtmdObjective { kDisplacement, kAcceleration, kMix };

/// The TMD design problem on one or more prepared cases (see the file comment).
class VbtmdProblem : public optim::Problem {
 public:
  /// Cases already prepared (the registry builds them from options.case_name, seeds and speeds_kmh).
  /// Throws InvalidOption for bad options, no case, or robust=none with several cases.
  VbtmdProblem(VbtmdOptions options, std::vector<std::shared_ptr<const TmdCaseModel>> cases,
               std::string name = "");

  std::string name() const override { return name_; }
  std::size_t dimension() const override;
  optim::Bounds bounds() const override { return bounds_; }
  double evaluate(const optim::Point& x) const override;
  std::optional<optim::Point> start_point() const override { return start_; }
  std::vector<std::string> variable_names() const override;
  bool thread_safe() const override;
  /// The TMDs of x as placed on the bridge (first case's mode and layout): n, the layout, mu_total (all
  /// TMDs together: x's μ, or Σ μ_k), for the distributed layout mu_each = μ/n and α, ζ, and every
  /// device's position, mass in kg, k, c and own ratios (vbtmd/tmd_report.hpp); the controlled mode.
  std::optional<optim::PointDescription> describe(const optim::Point& x) const override;

  /// The physical TMDs of point x (on the first case's mode and layout).
  std::vector<vbtmd::Tmd> tmds_of(const optim::Point& x) const;
  /// Peak responses at x: [case][output point], points in the case's order.
  std::vector<std::vector<PeakResponse>> responses(const optim::Point& x) const;
  /// The objective from the responses of every case (point combination, then robust aggregation);
  /// evaluate(x) = objective_of(responses(x)).
  double objective_of(const std::vector<std::vector<PeakResponse>>& responses) const;
  /// The objective of one case's responses at its points (before robust aggregation).
  double case_objective(const std::vector<PeakResponse>& at_points, const TmdCaseModel& c) const;
  /// The objective's point selection, and the output point whose response reports a design (the first
  /// point it names; the case's reference point by default).
  const PointObjective& point_objective() const { return points_; }
  std::size_t reported_point() const { return points_.reported_point(); }

  /// The point of the distributed design {total μ, α, ζ} in this problem's layout.
  optim::Point point_of_design(double mu_total, double alpha, double zeta) const;

  const VbtmdOptions& options() const { return options_; }
  const std::vector<std::shared_ptr<const TmdCaseModel>>& cases() const { return cases_; }
  int tmd_count() const { return n_; }

 private:
  VbtmdOptions options_;
  std::vector<std::shared_ptr<const TmdCaseModel>> cases_;
  std::string name_;
  int n_ = 0;
  bool independent_ = false;
  VbtmdObjective objective_ = VbtmdObjective::kDisplacement;
  RobustMode robust_ = RobustMode::kNone;
  PointObjective points_;
  optim::Bounds bounds_;
  optim::Point start_;
};

/// Registry entries: "vbtmd" and "vbtmd_dh" (the 1-variable Den Hartog view, den_hartog_view.hpp).
optim::RegistryEntry<optim::Problem> vbtmd_entry();
optim::RegistryEntry<optim::Problem> vbtmd_dh_entry();

/// The options of a "vbtmd" or "vbtmd_dh" spec (family = its name), checked as creating it would check them
/// (unknown keys, ranges, vbtmd_dh's layout) but without simulating anything: what --problem accepts.
/// Throws optim::InvalidOption naming the option and the value.
VbtmdOptions parse_vbtmd_options(const std::string& family, const nlohmann::json& params);

/// Builds the problem from options: prepares one simulated case per (seed, speed) pair.
std::unique_ptr<VbtmdProblem> make_vbtmd_problem(const VbtmdOptions& options, const std::string& name);

}  // namespace tmdopt::problems
