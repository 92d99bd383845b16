// Registry entries of the vehicle–bridge–TMD problem and its Den Hartog view, and the factory that
// prepares the simulated cases (one per road seed × speed).
#include <memory>

#include "problems/den_hartog_view.hpp"
#include "problems/vbtmd_problem.hpp"
#include "problems/vbtmd_simulated_case.hpp"

namespace tmdopt::problems {

std::unique_ptr<VbtmdProblem> make_vbtmd_problem(const VbtmdOptions& options, const std::string& name) {
  options.validate();
  std::vector<std::optional<std::uint64_t>> seeds;
  for (double s : options.seeds) seeds.emplace_back(static_cast<std::uint64_t>(s));
  if (seeds.empty()) seeds.emplace_back(std::nullopt);
  std::vector<std::optional<double>> speeds(options.speeds_kmh.begin(), options.speeds_kmh.end());
  if (speeds.empty()) speeds.emplace_back(std::nullopt);
  std::vector<std::shared_ptr<const TmdCaseModel>> cases;
  std::shared_ptr<const vbtmd::ModalBasis> basis;  // one modal analysis for every case of the same bridge
  for (const auto& seed : seeds)
    for (const auto& speed : speeds) {
      CaseOverrides o;
      o.road_seed = seed;
      o.speed_kmh = speed;
      o.solver = options.solver;
      auto c = SimulatedCase::make(options.case_name, o, basis);
      basis = c->modal_basis();
      cases.push_back(std::move(c));
    }
  return std::make_unique<VbtmdProblem>(options, std::move(cases), name);
}

VbtmdOptions parse_vbtmd_options(const std::string& family, const nlohmann::json& params) {
  VbtmdOptions o;
  vbtmd_option_table().apply(params, o);
  o.validate();
  if (family == "vbtmd_dh" && o.layout != "distributed")
    throw optim::InvalidOption("vbtmd_dh: option 'layout' must be 'distributed', got '" + o.layout + "'");
  return o;
}

namespace {
std::string spec_name(const std::string& family, const nlohmann::json& params) {
  optim::Spec s;
  s.name = family;
  s.params = params;
  return s.to_string();
}
}  // namespace

optim::RegistryEntry<optim::Problem> vbtmd_entry() {
  return {
      "vbtmd",
      "vehicle-bridge-TMD design (Liu, Li & Yu, PLOS ONE 2019): minimise the peak vertical displacement (mm; "
      "or acceleration, option objective) of the curved box girder under the motorcade at the output "
      "point(s) "
      "of option point (default: the case's reference_point; hongqi: mid_main_span, the centre line at mid "
      "main span); {mu total, alpha, zeta} of n identical TMDs or 3n independent. zeta = c/(2 m omega_TMD), "
      "relative to the TMD's own frequency omega_TMD = alpha omega_s; the start point is Den Hartog's "
      "(option "
      "start)",
      vbtmd_option_table().describe(), [](const nlohmann::json& params) -> std::unique_ptr<optim::Problem> {
        return make_vbtmd_problem(parse_vbtmd_options("vbtmd", params), spec_name("vbtmd", params));
      }};
}

optim::RegistryEntry<optim::Problem> vbtmd_dh_entry() {
  return {"vbtmd_dh",
          "vbtmd seen through the Den Hartog formula (paper 6.1): one variable mu (total); alpha = 1/(1+mu), "
          "zeta = sqrt(3 mu / (8 (1+mu)^3)) (start=paper, the paper's form) or sqrt(3 mu / (8 (1+mu))) "
          "(start=classical)",
          vbtmd_option_table().describe(),
          [](const nlohmann::json& params) -> std::unique_ptr<optim::Problem> {
            const VbtmdOptions o = parse_vbtmd_options("vbtmd_dh", params);
            const double mu0 = o.mu0;
            std::shared_ptr<const optim::Problem> inner = make_vbtmd_problem(o, spec_name("vbtmd", params));
            return std::make_unique<DenHartogView>(inner, mu0, spec_name("vbtmd_dh", params),
                                                   den_hartog_form(o.start));
          }};
}

}  // namespace tmdopt::problems
