#include "optim/vaps.hpp"

#include <algorithm>
#include <cmath>

#include "optim/box_geometry.hpp"

namespace tmdopt::optim {

namespace {
constexpr const char* kName = "vaps";

[[noreturn]] void bad_option(const std::string& key, const std::string& value, const std::string& bound) {
  throw_bad_option(kName, key, value, bound);
}
}  // namespace

void VapsOptions::validate() const {
  if (eta.empty()) bad_option("eta", "[]", "one value or one per variable");
  for (double e : eta)
    if (!(e > 0.0 && e <= 1.0)) bad_option("eta", format_vector(eta), "in (0, 1]");
  if (!(delta >= 1.0) || !std::isfinite(delta)) bad_option("delta", format_number(delta), "finite and >= 1");
  if (!(lambda > 1.0) || !std::isfinite(lambda))
    bad_option("lambda", format_number(lambda), "finite and > 1");
  if (!(beta > 0.0 && beta < 1.0)) bad_option("beta", format_number(beta), "in (0, 1)");
  if (!(eps > 0.0) || !std::isfinite(eps)) bad_option("eps", format_number(eps), "finite and > 0");
  if (step_basis != "span" && step_basis != "sum")
    bad_option("step_basis", "'" + step_basis + "'", "span or sum");
  if (!std::isfinite(rho_ref)) bad_option("rho_ref", format_number(rho_ref), "finite");
  if (!(delta_max >= delta) || !std::isfinite(delta_max))
    bad_option("delta_max", format_number(delta_max), "finite and >= delta (" + format_number(delta) + ")");
}

StepBasis VapsOptions::basis() const {
  return step_basis == "sum" ? StepBasis::kSum : StepBasis::kSpan;
}

const OptionTable<VapsOptions>& vaps_option_table() {
  static const OptionTable<VapsOptions> table(
      kName,
      {{"eta", &VapsOptions::eta,
        "eta: initial step coefficient (one value or one per variable), in (0, 1]; alpha_i = eta_i * b_i"},
       {"delta", &VapsOptions::delta, "delta: initial acceleration factor of the pattern move, >= 1"},
       {"lambda", &VapsOptions::lambda,
        "lambda: step increase coefficient (eta_i after a move along i, all eta after a successful cycle), > "
        "1"},
       {"beta", &VapsOptions::beta, "beta: step decrease coefficient after a failed cycle, in (0, 1)"},
       {"eps", &VapsOptions::eps,
        "epsilon: stop when every |alpha_i| < eps (absolute, variables' units), > 0"},
       {"step_basis", &VapsOptions::step_basis,
        "b_i in alpha_i = eta_i * b_i: span (R_i - L_i, our reading) or sum (L_i + R_i, the paper's print)"},
       {"rho_ref", &VapsOptions::rho_ref,
        "reference in rho = (f(x_k) - rho_ref) / (f(t_n+1) - rho_ref); 0 is the paper's ratio"},
       {"delta_max", &VapsOptions::delta_max, "upper clamp on delta (ours), >= delta"},
       {"max_iterations", &VapsOptions::max_iterations, "limit on Step-2 cycles; 0 = no limit",
        kUnlimitedCount}});
  return table;
}

Vaps::Vaps(VapsOptions options) : PatternSearchCore(kName, vaps_option_table(), std::move(options)) {
  basis_kind_ = options_.basis();
}

void Vaps::initialize(const ProblemInfo& info) {
  // Step 1.
  set_start(info);
  const std::size_t n = info.dimension;
  basis_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    basis_[i] =
        basis_kind_ == StepBasis::kSpan ? box_.upper[i] - box_.lower[i] : box_.lower[i] + box_.upper[i];
    if (basis_[i] == 0.0)
      throw InvalidOption("vaps: option 'step_basis' = 'sum' gives a zero step for variable " +
                          std::to_string(i) + " (L + R = " + format_number(box_.lower[i]) + " + " +
                          format_number(box_.upper[i]) + " = 0); use step_basis=span");
  }
  eta_ = per_variable(options_.eta, n, kName, "eta");
  alpha_.assign(n, 0.0);
  delta_ = options_.delta;
  rho_ = 1.0;
  k_ = 1;
  t1_ = base_;
  f_t1_ = std::numeric_limits<double>::infinity();
  rho_undefined_ = 0;
  reset_progress();
  phase_ = Phase::kStart;
}

std::vector<Point> Vaps::ask() {
  switch (phase_) {
    case Phase::kStart:
      return {base_};
    case Phase::kPatternPoint:
      return {t1_};
    case Phase::kExplore:
      return move_.ask();
    case Phase::kDone:
      return {};
  }
  return {};
}

void Vaps::tell(const std::vector<Point>& xs, const std::vector<double>& fs) {
  const std::vector<double> values = accept_values(xs, fs);
  switch (phase_) {
    case Phase::kStart:
      base_f_ = f_t1_ = values[0];
      begin_cycle();
      break;
    case Phase::kPatternPoint:
      f_t1_ = values[0];
      begin_cycle();
      break;
    case Phase::kExplore:
      move_.tell(values);
      break;
    case Phase::kDone:
      break;
  }
  // Settle every cycle that has finished (including cycles that needed no evaluation at all).
  while (phase_ == Phase::kExplore && move_.done()) finish_cycle();
}

void Vaps::begin_cycle() {
  // Step 2: α = η ⊙ b, δ = ρ δ kept in [1, delta_max], then the probes around t_1.
  for (std::size_t i = 0; i < alpha_.size(); ++i) alpha_[i] = eta_[i] * basis_[i];
  delta_ = std::clamp(rho_ * delta_, 1.0, options_.delta_max);
  move_.start(t1_, f_t1_, alpha_, ProbeOrder::kBothDirections, box_);
  phase_ = Phase::kExplore;
}

double Vaps::ratio(double f_old, double f_new) {
  // Reading 7: ρ = (f(x_k) - rho_ref) / (f(t_{n+1}) - rho_ref) where both shifts are positive.
  const double a = f_old - options_.rho_ref;
  const double b = f_new - options_.rho_ref;
  if (!(a > 0.0) || !(b > 0.0) || std::isinf(a)) {
    ++rho_undefined_;
    return 1.0;
  }
  return a / b;  // b = +inf gives 0
}

void Vaps::finish_cycle() {
  ++iterations_;
  const bool limit = options_.max_iterations > 0 && iterations_ >= options_.max_iterations;
  // The rest of Step 2: a move along i grows η_i (reading 3).
  for (std::size_t i = 0; i < eta_.size(); ++i)
    if (move_.moved()[i]) eta_[i] *= options_.lambda;
  const double f_new = move_.value();
  if (f_new < base_f_) {
    // Step 3: accept t_{n+1}, pattern move with the δ of this cycle, grow all η.
    rho_ = ratio(base_f_, f_new);
    const Point x_old = base_;
    base_ = move_.point();
    base_f_ = f_new;
    Point t(base_.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = base_[i] + delta_ * (base_[i] - x_old[i]);
    t1_ = project_to_box(std::move(t), box_);
    for (double& e : eta_) e *= options_.lambda;
    ++k_;
    if (limit) return stop(Termination::kMaxIterations, "");
    if (t1_ == base_) {
      f_t1_ = base_f_;  // the pattern point projected back onto x_{k+1}: nothing to evaluate
      begin_cycle();
    } else {
      phase_ = Phase::kPatternPoint;
    }
    return;
  }
  if (t1_ != base_) {
    // Step 4: the pattern point failed; ρ <= 1 shrinks δ at the next Step 2; restart from x_k.
    rho_ = ratio(base_f_, f_new);
    t1_ = base_;
    f_t1_ = base_f_;
    if (limit) return stop(Termination::kMaxIterations, "");
    return begin_cycle();
  }
  // Step 5.
  if (max_abs_alpha() < options_.eps) {
    std::string message = "max |alpha| " + format_number(max_abs_alpha()) + " < eps " +
                          format_number(options_.eps) + " after " + std::to_string(evaluations_) +
                          " evaluations";
    if (rho_undefined_ > 0)
      message += " (rho undefined in " + std::to_string(rho_undefined_) + " updates: f <= rho_ref " +
                 format_number(options_.rho_ref) + ")";
    return stop(Termination::kConverged, message);
  }
  for (double& e : eta_) e *= options_.beta;
  if (limit) return stop(Termination::kMaxIterations, "");
  begin_cycle();
}

void Vaps::stop(Termination reason, std::string message) {
  if (reason == Termination::kMaxIterations)
    message = "reached max_iterations " + std::to_string(options_.max_iterations) + " with max |alpha| " +
              format_number(max_abs_alpha()) + " (eps " + format_number(options_.eps) + ") after " +
              std::to_string(evaluations_) + " evaluations";
  stop_ = {reason, std::move(message)};
  phase_ = Phase::kDone;
}

RegistryEntry<Optimizer> vaps_entry() {
  return {kName,
          "variably-accelerated pattern search: both-direction probes, per-coordinate step growth, "
          "rho-rescaled acceleration (Liu, Li & Yu 2019, PLOS ONE, sec. 4.2; Hooke & Jeeves 1961)",
          vaps_option_table().describe(), [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
            VapsOptions o;
            vaps_option_table().apply(params, o);
            return std::make_unique<Vaps>(o);
          }};
}

}  // namespace tmdopt::optim
