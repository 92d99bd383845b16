#include "problems/vbtmd_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "base/number_text.hpp"
#include "problems/den_hartog_view.hpp"
#include "problems/tmd_classical.hpp"
#include "vbtmd/tmd_report.hpp"

namespace tmdopt::problems {

namespace {
[[noreturn]] void bad(const std::string& field, const std::string& bound, double value) {
  throw optim::InvalidOption("vbtmd: option '" + field + "' must be " + bound + ", got " +
                             optim::format_number(value));
}
[[noreturn]] void bad_choice(const std::string& field, const std::string& choices, const std::string& value) {
  throw optim::InvalidOption("vbtmd: option '" + field + "' must be one of " + choices + ", got '" + value +
                             "'");
}
}  // namespace

void VbtmdOptions::validate() const {
  if (case_name.empty()) throw optim::InvalidOption("vbtmd: option 'case' must name a case, got ''");
  if (layout != "distributed" && layout != "independent")
    bad_choice("layout", "distributed, independent", layout);
  if (objective != "displacement" && objective != "acceleration" && objective != "mix")
    bad_choice("objective", "displacement, acceleration, mix", objective);
  if (robust != "none" && robust != "mean" && robust != "worst")
    bad_choice("robust", "none, mean, worst", robust);
  if (solver != "fast" && solver != "reference") bad_choice("solver", "fast, reference", solver);
  if (lost_contact != "fail" && lost_contact != "accept")
    bad_choice("lost_contact", "fail, accept", lost_contact);
  if (start != "paper" && start != "classical") bad_choice("start", "paper, classical", start);
  if (tmds > 64) bad("tmds", "<= 64", static_cast<double>(tmds));
  if (!(weight >= 0.0 && weight <= 1.0)) bad("weight", "in [0, 1]", weight);
  if (!(std::isfinite(mu_min) && mu_min > 0.0)) bad("mu_min", "> 0", mu_min);
  if (!(std::isfinite(mu_max) && mu_max > mu_min))
    bad("mu_max", "> mu_min = " + optim::format_number(mu_min), mu_max);
  // Physical ranges (tmd_classical.hpp): a TMD lighter than the modal mass, tuned near the mode, at most
  // critically damped (zeta_max = 1e300 gave 5e-8 mm: the Newmark step of a 1e300 dashpot is no result).
  if (mu_max > kMaxTmdMu)
    bad("mu_max", "<= " + std::to_string(static_cast<int>(kMaxTmdMu)) + " (the modal mass)", mu_max);
  if (!(std::isfinite(alpha_min) && alpha_min > 0.0)) bad("alpha_min", "> 0", alpha_min);
  if (!(std::isfinite(alpha_max) && alpha_max > alpha_min))
    bad("alpha_max", "> alpha_min = " + optim::format_number(alpha_min), alpha_max);
  if (alpha_max > kMaxTmdAlpha)
    bad("alpha_max", "<= " + std::to_string(static_cast<int>(kMaxTmdAlpha)) + " (a tuned damper)", alpha_max);
  if (!(std::isfinite(zeta_min) && zeta_min >= 0.0)) bad("zeta_min", ">= 0", zeta_min);
  if (!(std::isfinite(zeta_max) && zeta_max > zeta_min))
    bad("zeta_max", "> zeta_min = " + optim::format_number(zeta_min), zeta_max);
  if (zeta_max > kMaxTmdZeta)
    bad("zeta_max", "<= " + std::to_string(static_cast<int>(kMaxTmdZeta)) + " (critical damping)", zeta_max);
  if (!(mu0 >= mu_min && mu0 <= mu_max))
    bad("mu0",
        "in [mu_min, mu_max] = [" + optim::format_number(mu_min) + ", " + optim::format_number(mu_max) + "]",
        mu0);
  for (double s : seeds)
    if (!(s >= 0.0 && s == std::floor(s) && s < 1.8e19)) bad("seeds", "non-negative integers", s);
  for (double v : speeds_kmh)
    if (!(std::isfinite(v) && v > 0.0 && v <= 300.0)) bad("speeds_kmh", "in (0, 300] km/h", v);
  const std::size_t cases =
      std::max<std::size_t>(1, seeds.size()) * std::max<std::size_t>(1, speeds_kmh.size());
  if (robust == "none" && cases > 1)
    throw optim::InvalidOption("vbtmd: option 'robust' must be mean or worst with " + std::to_string(cases) +
                               " cases (seeds x speeds_kmh), got 'none'");
}

const optim::OptionTable<VbtmdOptions>& vbtmd_option_table() {
  static const optim::OptionTable<VbtmdOptions> table(
      "vbtmd",
      {
          {"case", &VbtmdOptions::case_name,
           "simulation case: shipped name (configs/cases/NAME.json) or path"},
          {"layout", &VbtmdOptions::layout,
           "distributed: n identical TMDs, variables {mu (total), alpha, zeta}; independent: (mu_k, alpha_k, "
           "zeta_k) per TMD, mu_k each TMD's own, in [mu_min/n, mu_max/n]"},
          {"tmds", &VbtmdOptions::tmds, "number of TMDs; 0 = the case's count"},
          {"objective", &VbtmdOptions::objective,
           "displacement (peak vertical displacement D_z, mm), acceleration (peak vertical acceleration A_z, "
           "m/s^2) or mix (w D/D_max + (1-w) A/A_max, each against the point's no-TMD peak), at option "
           "point"},
          {"weight", &VbtmdOptions::weight, "weight w of the displacement term of objective=mix, in [0, 1]"},
          {"point", &VbtmdOptions::point,
           "output point(s) of the objective: empty = the case's reference_point (hongqi: mid_main_span, "
           "centre line); NAME (hongqi: mid_main_span, mid_main_span_lane); max(A,B) = the worse point; "
           "sum(0.5*A,0.5*B) = weighted sum"},
          {"start", &VbtmdOptions::start,
           "Den Hartog start point: paper (zeta = sqrt(3mu/(8(1+mu)^3)), the paper's form, strictly the "
           "optimum "
           "for a damping ratio measured against the structure's frequency) or classical (zeta = "
           "sqrt(3mu/(8(1+mu))), the optimum in tmdopt's convention zeta = c/(2 m omega_TMD)); alpha = "
           "1/(1+mu) in both"},
          {"mu_min", &VbtmdOptions::mu_min, "lower bound of the TOTAL mass ratio (> 0)"},
          {"mu_max", &VbtmdOptions::mu_max, "upper bound of the total mass ratio"},
          {"alpha_min", &VbtmdOptions::alpha_min, "lower bound of the frequency ratio (> 0)"},
          {"alpha_max", &VbtmdOptions::alpha_max, "upper bound of the frequency ratio"},
          {"zeta_min", &VbtmdOptions::zeta_min,
           "lower bound of the damping ratio zeta = c/(2 m omega_TMD), relative to the TMD's own frequency "
           "(>= 0)"},
          {"zeta_max", &VbtmdOptions::zeta_max, "upper bound of the damping ratio"},
          {"mu0", &VbtmdOptions::mu0, "total mass ratio of the Den Hartog start point"},
          {"robust", &VbtmdOptions::robust, "none, mean or worst over the cases seeds x speeds_kmh"},
          {"seeds", &VbtmdOptions::seeds, "road seeds; empty = the case's seed"},
          {"speeds_kmh", &VbtmdOptions::speeds_kmh, "vehicle speeds (km/h); empty = the case's speed"},
          {"solver", &VbtmdOptions::solver, "coupled solver: fast or reference"},
          {"lost_contact", &VbtmdOptions::lost_contact,
           "fail: an evaluation where a wheel loses contact (force < 0) is a failed evaluation; accept: keep "
           "it"},
      });
  return table;
}

VbtmdProblem::VbtmdProblem(VbtmdOptions options, std::vector<std::shared_ptr<const TmdCaseModel>> cases,
                           std::string name)
    : options_(std::move(options)), cases_(std::move(cases)), name_(std::move(name)) {
  options_.validate();
  if (cases_.empty()) throw optim::InvalidOption("vbtmd: no simulation case");
  for (const auto& c : cases_)
    if (!c) throw optim::InvalidOption("vbtmd: null simulation case");
  if (options_.robust == "none" && cases_.size() > 1)
    throw optim::InvalidOption("vbtmd: option 'robust' must be mean or worst with " +
                               std::to_string(cases_.size()) + " cases, got 'none'");
  if (name_.empty()) name_ = "vbtmd:case=" + options_.case_name;
  n_ = options_.tmds == 0 ? cases_.front()->tmd_count() : static_cast<int>(options_.tmds);
  if (n_ < 1) throw optim::InvalidOption("vbtmd: the case installs no TMD; set option 'tmds' >= 1");
  independent_ = options_.layout == "independent";
  objective_ = options_.objective == "displacement"   ? VbtmdObjective::kDisplacement
               : options_.objective == "acceleration" ? VbtmdObjective::kAcceleration
                                                      : VbtmdObjective::kMix;
  robust_ = options_.robust == "mean"    ? RobustMode::kMean
            : options_.robust == "worst" ? RobustMode::kWorst
                                         : RobustMode::kNone;
  // Box: distributed {μ, α, ζ}; independent one triple per TMD with μ_k in the distributed range / n.
  const std::size_t groups = independent_ ? static_cast<std::size_t>(n_) : 1;
  const double mu_scale = independent_ ? 1.0 / n_ : 1.0;
  for (std::size_t g = 0; g < groups; ++g) {
    bounds_.lower.insert(bounds_.lower.end(),
                         {options_.mu_min * mu_scale, options_.alpha_min, options_.zeta_min});
    bounds_.upper.insert(bounds_.upper.end(),
                         {options_.mu_max * mu_scale, options_.alpha_max, options_.zeta_max});
  }
  {
    const TmdCaseModel& c = *cases_.front();
    points_ = parse_point_objective(options_.point, c.point_names(), c.reference_point());
    for (const auto& other : cases_)
      if (other->point_names() != c.point_names())
        throw optim::InvalidOption("vbtmd: every case must have the same output points");
  }
  const DenHartogPoint dh = den_hartog_point(options_.mu0, den_hartog_form(options_.start));
  if (!(dh.alpha >= options_.alpha_min && dh.alpha <= options_.alpha_max && dh.zeta >= options_.zeta_min &&
        dh.zeta <= options_.zeta_max))
    throw optim::InvalidOption("vbtmd: the Den Hartog point of mu0 = " + optim::format_number(options_.mu0) +
                               " (alpha " + optim::format_number(dh.alpha) + ", zeta " +
                               optim::format_number(dh.zeta) + ") lies outside the alpha/zeta bounds");
  start_ = point_of_design(options_.mu0, dh.alpha, dh.zeta);
}

std::size_t VbtmdProblem::dimension() const {
  return bounds_.dimension();
}

std::vector<std::string> VbtmdProblem::variable_names() const {
  if (!independent_) return {"mu", "alpha", "zeta"};
  std::vector<std::string> names;
  for (int k = 1; k <= n_; ++k) {
    const std::string s = std::to_string(k);
    names.insert(names.end(), {"mu_" + s, "alpha_" + s, "zeta_" + s});
  }
  return names;
}

bool VbtmdProblem::thread_safe() const {
  return std::all_of(cases_.begin(), cases_.end(), [](const auto& c) { return c->thread_safe(); });
}

optim::Point VbtmdProblem::point_of_design(double mu_total, double alpha, double zeta) const {
  if (!independent_) return {mu_total, alpha, zeta};
  optim::Point x;
  for (int k = 0; k < n_; ++k) x.insert(x.end(), {mu_total / n_, alpha, zeta});
  return x;
}

std::vector<vbtmd::Tmd> VbtmdProblem::tmds_of(const optim::Point& x) const {
  if (x.size() != dimension())
    throw optim::InvalidInput("vbtmd: expected " + std::to_string(dimension()) + " variables, got " +
                              std::to_string(x.size()));
  const TmdCaseModel& c = *cases_.front();
  const std::vector<double> offsets = c.layout().offsets_m(n_);
  std::vector<vbtmd::Tmd> tmds;
  for (int k = 0; k < n_; ++k) {
    // Distributed: every TMD gets μ/n of the total; independent: triple k is TMD k's own.
    const std::size_t g = independent_ ? 3 * static_cast<std::size_t>(k) : 0;
    const vbtmd::TmdRatios r{independent_ ? x[g] : x[0] / n_, x[g + 1], x[g + 2]};
    tmds.push_back(vbtmd::tmd_from_ratios(r, c.mode(), c.layout().s_m, offsets[static_cast<std::size_t>(k)]));
  }
  return tmds;
}

std::optional<optim::PointDescription> VbtmdProblem::describe(const optim::Point& x) const {
  const std::vector<vbtmd::Tmd> tmds = tmds_of(x);
  const vbtmd::ModeReference& mode = cases_.front()->mode();
  using base::number_text;
  optim::PointDescription d;
  nlohmann::json& j = d.json;
  j["layout"] = options_.layout;
  j["n"] = n_;
  j["controlled_mode"] = vbtmd::mode_json(mode);
  j["tmds"] = nlohmann::json::array();
  for (const vbtmd::Tmd& t : tmds) j["tmds"].push_back(vbtmd::tmd_json(t, mode));
  const std::string count = std::to_string(n_) + (n_ == 1 ? " TMD" : " TMDs");
  if (!independent_) {
    // The total is x's own μ (not a sum of the devices' ratios, which could differ in the last digit).
    j["mu_total"] = x[0];
    j["mu_each"] = x[0] / n_;
    j["alpha"] = x[1];
    j["zeta"] = x[2];
    d.text = count + ": mu total " + number_text(x[0]) + " (each " + number_text(x[0] / n_) + ", " +
             number_text(tmds.front().mass_kg) + " kg), alpha " + number_text(x[1]) + ", zeta " +
             number_text(x[2]);
    return d;
  }
  double mu_total = 0.0;
  std::string each, masses, alphas, zetas;
  for (std::size_t k = 0; k < tmds.size(); ++k) {
    const char* sep = k > 0 ? "/" : "";
    mu_total += x[3 * k];
    each += sep + number_text(x[3 * k]);
    masses += sep + number_text(tmds[k].mass_kg);
    alphas += sep + number_text(x[3 * k + 1]);
    zetas += sep + number_text(x[3 * k + 2]);
  }
  j["mu_total"] = mu_total;
  d.text = count + " (independent): mu total " + number_text(mu_total) + "; each TMD's own mu " + each +
           " (" + masses + " kg), alpha " + alphas + ", zeta " + zetas;
  return d;
}

std::vector<std::vector<PeakResponse>> VbtmdProblem::responses(const optim::Point& x) const {
  const std::vector<vbtmd::Tmd> tmds = tmds_of(x);
  std::vector<std::vector<PeakResponse>> out;
  out.reserve(cases_.size());
  for (const auto& c : cases_) out.push_back(c->respond_at_points(tmds));
  return out;
}

double VbtmdProblem::case_objective(const std::vector<PeakResponse>& at_points, const TmdCaseModel& c) const {
  std::vector<double> values(at_points.size(), 0.0);
  for (std::size_t i : points_.points) {
    const PeakResponse& r = at_points.at(i);
    switch (objective_) {
      case VbtmdObjective::kDisplacement:
        values[i] = r.displacement_m * 1e3;  // mm
        break;
      case VbtmdObjective::kAcceleration:
        values[i] = r.acceleration_m_s2;
        break;
      case VbtmdObjective::kMix: {
        const PeakResponse& u = c.untreated_at_points().at(i);
        values[i] = options_.weight * r.displacement_m / u.displacement_m +
                    (1.0 - options_.weight) * r.acceleration_m_s2 / u.acceleration_m_s2;
        break;
      }
    }
  }
  return points_.combine(values);
}

double VbtmdProblem::evaluate(const optim::Point& x) const {
  return objective_of(responses(x));
}

double VbtmdProblem::objective_of(const std::vector<std::vector<PeakResponse>>& rs) const {
  if (rs.size() != cases_.size())
    throw optim::InvalidInput("vbtmd: " + std::to_string(rs.size()) + " responses for " +
                              std::to_string(cases_.size()) + " cases");
  if (options_.lost_contact == "fail")
    for (std::size_t i = 0; i < rs.size(); ++i)
      if (!rs[i].empty() && rs[i].front().lost_contact)  // one simulation: the same flag at every point
        throw std::runtime_error("vbtmd: a wheel lost contact with the deck (contact force < 0) in case '" +
                                 cases_[i]->label() +
                                 "': the permanent-contact model does not hold there, so this evaluation "
                                 "failed (option lost_contact=accept keeps such values)");
  double sum = 0.0, worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const double f = case_objective(rs[i], *cases_[i]);
    sum += f;
    worst = std::max(worst, f);
  }
  return robust_ == RobustMode::kWorst ? worst : sum / static_cast<double>(rs.size());
}

}  // namespace tmdopt::problems
