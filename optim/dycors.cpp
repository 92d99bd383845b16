#include "optim/dycors.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "optim/latin_hypercube.hpp"
#include "optim/surrogate_minimum.hpp"

namespace tmdopt::optim {

namespace {
constexpr const char* kName = "dycors";
/// Designs drawn before giving up on a unisolvent one (a random LHD of >= d + 1 points is almost surely
/// unisolvent; this only guards against a pathological option choice).
constexpr int kDesignTries = 100;
/// Lowest-predicted candidates from which the surrogate's minimiser is searched, besides the best point.
constexpr std::size_t kModelMinimumStarts = 3;

const OptionTable<DycorsOptions>& option_table() {
  static const OptionTable<DycorsOptions> table(
      kName,
      {{"initial_points", &DycorsOptions::initial_points,
        "points of each run's symmetric Latin hypercube design; 0 = 2(d+1), else >= d+1"},
       {"batch_size", &DycorsOptions::batch_size,
        "points proposed per ask after the design (q, evaluated together, in parallel when threads > 1); >= "
        "1"},
       {"candidates", &DycorsOptions::candidates,
        "candidate points scored per proposal; 0 = min(100 d, 5000)"},
       {"weights", &DycorsOptions::weights,
        "weights of the predicted value (vs distance) in the score, cycled per proposal; each in [0, 1]"},
       {"sigma_init", &DycorsOptions::sigma_init,
        "initial perturbation standard deviation, relative to each variable's box width; in (0, 1]"},
       {"sigma_min", &DycorsOptions::sigma_min,
        "a run has stalled (restart or stop) once sigma falls below this; in (0, sigma_init]"},
       {"sigma_max", &DycorsOptions::sigma_max, "largest sigma after successes; >= sigma_init"},
       {"success_tolerance", &DycorsOptions::success_tolerance,
        "consecutive improving batches that double sigma; >= 1"},
       {"failure_tolerance", &DycorsOptions::failure_tolerance,
        "consecutive non-improving batches that halve sigma; 0 = max(1, ceil(max(d, 5) / q))"},
       {"improvement", &DycorsOptions::improvement,
        "relative decrease of the run's best value that counts as a success; >= 0"},
       {"horizon", &DycorsOptions::horizon,
        "evaluations after the design over which the perturbation probability falls to one coordinate; "
        "0 = 100 d",
        kUnlimitedCount},
       {"min_distance", &DycorsOptions::min_distance,
        "candidates closer than this to an evaluated point (unit cube, Euclidean) are not proposed; > 0"},
       {"restart", &DycorsOptions::restart,
        "when sigma < sigma_min: true = new design and fresh model, false = stop (converged)"},
       {"boundary", &DycorsOptions::boundary,
        "a perturbed coordinate outside the box: reflect (mirror at the face) or project (onto the face)"},
       {"median_cap", &DycorsOptions::median_cap,
        "replace values above the median by the median before fitting (Regis & Shoemaker 2007)"},
       {"model_minimum", &DycorsOptions::model_minimum,
        "end each cycle of weights with the surrogate's own local minimiser (Gutmann 2001), when not within "
        "min_distance of the data"},
       {"global_step", &DycorsOptions::global_step,
        "an ask that opens a cycle of weights draws its candidates uniformly over the box, not around the "
        "best point (Regis & Shoemaker 2007, global MSRBF)"},
       {"max_evaluations", &DycorsOptions::max_evaluations,
        "own limit on points asked (then 'completed'); 0 = until the harness budget stops the run",
        kUnlimitedCount}});
  return table;
}

[[noreturn]] void bad(const std::string& key, const std::string& bound, double value) {
  throw InvalidOption(std::string(kName) + ": option '" + key + "' must be " + bound + ", got " +
                      format_number(value));
}

/// True when the points determine a linear polynomial: P = [1, u] has full column rank d + 1.
bool unisolvent(const std::vector<Point>& design, std::size_t d) {
  if (design.size() < d + 1) return false;
  Eigen::MatrixXd p(static_cast<Eigen::Index>(design.size()), static_cast<Eigen::Index>(d + 1));
  for (std::size_t i = 0; i < design.size(); ++i) {
    p(static_cast<Eigen::Index>(i), 0) = 1.0;
    for (std::size_t j = 0; j < d; ++j)
      p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j + 1)) = design[i][j];
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(p);
  lu.setThreshold(1e-8);
  return static_cast<std::size_t>(lu.rank()) == d + 1;
}

/// Brings t back into [0, 1]: by reflection at the faces (then clamps what a huge step left outside), or
/// by projection onto them.
double euclidean(const Point& a, const Point& b) {
  double s2 = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) s2 += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(s2);
}

double into_unit(double t, bool reflect) {
  if (reflect) {
    if (t < 0.0) t = -t;
    if (t > 1.0) t = 2.0 - t;
  }
  return std::clamp(t, 0.0, 1.0);
}

/// The values the model is fitted to: non-finite values (failed evaluations) and, with cap, values above
/// the median of the finite values become that median; all 0 when no value is finite.
std::vector<double> model_values(const std::vector<double>& raw, bool cap) {
  std::vector<double> finite;
  for (double f : raw)
    if (std::isfinite(f)) finite.push_back(f);
  if (finite.empty()) return std::vector<double>(raw.size(), 0.0);
  const std::size_t mid = finite.size() / 2;
  std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(mid), finite.end());
  double median = finite[mid];
  if (finite.size() % 2 == 0) {
    const double lower = *std::max_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(mid));
    median = 0.5 * (median + lower);
  }
  std::vector<double> out(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i)
    out[i] = !std::isfinite(raw[i]) ? median : (cap ? std::min(raw[i], median) : raw[i]);
  return out;
}
}  // namespace

void DycorsOptions::validate() const {
  if (batch_size < 1) bad("batch_size", ">= 1", static_cast<double>(batch_size));
  if (weights.empty()) throw InvalidOption(std::string(kName) + ": option 'weights' must not be empty");
  for (double w : weights)
    if (!(w >= 0.0 && w <= 1.0)) bad("weights", "in [0, 1] each", w);
  if (!(sigma_init > 0.0 && sigma_init <= 1.0)) bad("sigma_init", "in (0, 1]", sigma_init);
  if (!(sigma_min > 0.0 && sigma_min <= sigma_init))
    bad("sigma_min", "in (0, sigma_init = " + format_number(sigma_init) + "]", sigma_min);
  if (!(sigma_max >= sigma_init && std::isfinite(sigma_max)))
    bad("sigma_max", ">= sigma_init = " + format_number(sigma_init), sigma_max);
  if (success_tolerance < 1) bad("success_tolerance", ">= 1", static_cast<double>(success_tolerance));
  if (!(improvement >= 0.0 && std::isfinite(improvement))) bad("improvement", ">= 0", improvement);
  if (boundary != "reflect" && boundary != "project")
    throw InvalidOption(std::string(kName) + ": option 'boundary' must be reflect or project, got '" +
                        boundary + "'");
  if (!(min_distance > 0.0 && std::isfinite(min_distance))) bad("min_distance", "> 0", min_distance);
}

Dycors::Dycors(DycorsOptions options) : options_(std::move(options)) {
  options_.validate();
}

std::string Dycors::spec() const {
  return Spec{kName, options_json()}.to_string();
}

nlohmann::json Dycors::options_json() const {
  return option_table().to_json(options_);
}

void Dycors::initialize(const ProblemInfo& info) {
  bounds_ = info.bounds;
  bounds_.validate(kName);
  dimension_ = bounds_.dimension();
  const std::size_t d = dimension_;
  n0_ = options_.initial_points == 0 ? 2 * (d + 1) : options_.initial_points;
  if (n0_ < d + 1)
    throw InvalidOption(
        std::string(kName) + ": option 'initial_points' must be 0 or >= d + 1 = " + std::to_string(d + 1) +
        " for " + std::to_string(d) + " variables, got " + std::to_string(options_.initial_points));
  n0_ = std::max<std::size_t>(n0_, 2);
  candidates_ = options_.candidates == 0 ? std::min<std::size_t>(100 * d, 5000) : options_.candidates;
  const std::size_t q = options_.batch_size;
  fail_tol_ = options_.failure_tolerance != 0
                  ? options_.failure_tolerance
                  : std::max<std::size_t>(1, (std::max<std::size_t>(d, 5) + q - 1) / q);
  horizon_ = options_.horizon == 0 ? 100 * d : options_.horizon;
  rng_.seed(info.seed);
  model_ = RbfInterpolant(d);
  asked_ = 0;
  batches_ = 0;
  runs_ = 0;
  stalled_ = false;
  overall_best_f_ = std::numeric_limits<double>::infinity();
  start_run();
}

void Dycors::start_run() {
  ++runs_;
  model_.clear();
  values_.clear();
  best_u_.assign(dimension_, 0.5);
  best_f_ = std::numeric_limits<double>::infinity();
  sigma_ = options_.sigma_init;
  successes_ = failures_ = 0;
  weight_index_ = 0;
  for (int t = 0; t < kDesignTries; ++t) {
    design_ = symmetric_latin_hypercube(n0_, dimension_, rng_);
    if (unisolvent(design_, dimension_)) return;
  }
  throw InvalidOption(std::string(kName) + ": no unisolvent initial design of " + std::to_string(n0_) +
                      " points in " + std::to_string(kDesignTries) + " draws; raise 'initial_points'");
}

Point Dycors::to_unit(const Point& x) const {
  Point u(dimension_);
  for (std::size_t j = 0; j < dimension_; ++j)
    u[j] = (x[j] - bounds_.lower[j]) / (bounds_.upper[j] - bounds_.lower[j]);
  return u;
}

Point Dycors::from_unit(const Point& u) const {
  Point x(dimension_);
  for (std::size_t j = 0; j < dimension_; ++j)
    x[j] = std::clamp(bounds_.lower[j] + u[j] * (bounds_.upper[j] - bounds_.lower[j]), bounds_.lower[j],
                      bounds_.upper[j]);
  return x;
}

double Dycors::perturbation_probability() const {
  // DYCORS Eq. (4): p0 [1 − ln(n − n0 + 1) / ln(N − n0)] with N − n0 = horizon; floor 0 (then the one
  // coordinate always perturbed remains).
  const double p0 = std::min(20.0 / static_cast<double>(dimension_), 1.0);
  const double k = static_cast<double>(values_.size() - std::min(values_.size(), n0_));
  const double h = static_cast<double>(std::max<std::size_t>(horizon_, 2));
  return std::max(0.0, p0 * (1.0 - std::log(k + 1.0) / std::log(h)));
}

std::vector<Point> Dycors::ask() {
  std::size_t cap = std::numeric_limits<std::size_t>::max();
  if (options_.max_evaluations > 0) cap = options_.max_evaluations - static_cast<std::size_t>(asked_);
  std::vector<Point> batch;
  if (!design_.empty()) {
    for (const Point& u : design_) batch.push_back(from_unit(u));
  } else {
    for (const Point& u : propose()) batch.push_back(from_unit(u));
  }
  if (batch.size() > cap) batch.resize(cap);
  asked_ += batch.size();
  return batch;
}

std::vector<Point> Dycors::propose() {
  const std::size_t d = dimension_;
  const double p = perturbation_probability();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, d - 1);
  const bool reflect = options_.boundary == "reflect";

  const std::size_t cycle = options_.weights.size() + (options_.model_minimum ? 1 : 0);
  // Candidates around the best point (DYCORS §3.2), each with its prediction and nearest distance; for an
  // ask that opens a cycle of weights, with global_step, uniform over the whole box instead (the global
  // candidate set of Regis & Shoemaker 2007 §3, "Global Metric Stochastic RBF"): DYCORS's own candidates
  // never leave a σ-neighbourhood of the best point, so without it a run sees no other basin until it
  // restarts.
  const bool global = options_.global_step && weight_index_ % cycle == 0;
  std::vector<Point> cand(candidates_, best_u_);
  for (Point& c : cand) {
    if (global) {
      for (double& t : c) t = unit(rng_);
      continue;
    }
    bool any = false;
    for (std::size_t j = 0; j < d; ++j)
      if (unit(rng_) < p) {
        c[j] = into_unit(c[j] + sigma_ * normal(rng_), reflect);
        any = true;
      }
    if (!any) {
      const std::size_t j = pick(rng_);
      c[j] = into_unit(c[j] + sigma_ * normal(rng_), reflect);
    }
  }
  std::vector<double> predicted(cand.size()), nearest(cand.size());
  for (std::size_t i = 0; i < cand.size(); ++i) predicted[i] = model_.evaluate(cand[i], &nearest[i]);

  std::vector<Point> chosen;
  std::vector<bool> used(cand.size(), false);
  const double max_weight = *std::max_element(options_.weights.begin(), options_.weights.end());
  for (std::size_t b = 0; b < options_.batch_size; ++b) {
    double s_lo = std::numeric_limits<double>::infinity(), s_hi = -s_lo;
    double d_lo = s_lo, d_hi = -s_lo;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      if (used[i] || nearest[i] < options_.min_distance) continue;
      s_lo = std::min(s_lo, predicted[i]), s_hi = std::max(s_hi, predicted[i]);
      d_lo = std::min(d_lo, nearest[i]), d_hi = std::max(d_hi, nearest[i]);
    }
    if (!(s_lo <= s_hi)) break;  // every candidate too close to the data or already chosen
    const std::size_t step = weight_index_ % cycle;
    ++weight_index_;
    if (step == options_.weights.size()) {
      // The cycle's last step: the surrogate's own minimiser (Gutmann 2001 §4; surrogate_minimum.hpp),
      // searched from the best point and the lowest-predicted candidates; taken when it is at least
      // min_distance from the data and from the batch so far, else this step scores the candidates with
      // the largest weight instead.
      if (const auto m = model_minimum(cand, predicted, used, chosen)) {
        chosen.push_back(*m);
        for (std::size_t i = 0; i < cand.size(); ++i)
          nearest[i] = std::min(nearest[i], euclidean(cand[i], *m));
        continue;
      }
    }
    const double w = step < options_.weights.size() ? options_.weights[step] : max_weight;
    std::size_t best = cand.size();
    double best_score = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < cand.size(); ++i) {
      if (used[i] || nearest[i] < options_.min_distance) continue;
      const double vr = s_hi > s_lo ? (predicted[i] - s_lo) / (s_hi - s_lo) : 1.0;
      const double vd = d_hi > d_lo ? (d_hi - nearest[i]) / (d_hi - d_lo) : 1.0;
      const double score = w * vr + (1.0 - w) * vd;
      if (score < best_score) best_score = score, best = i;
    }
    used[best] = true;
    chosen.push_back(cand[best]);
    for (std::size_t i = 0; i < cand.size(); ++i)
      nearest[i] = std::min(nearest[i], euclidean(cand[i], cand[best]));
  }
  // Every candidate within min_distance of the data: the neighbourhood is exhausted at this σ. Propose
  // uniform points instead (they are far from the data with probability 1) and count a failure, so that σ
  // shrinks towards a restart.
  while (chosen.size() < options_.batch_size) {
    Point u(d);
    for (double& t : u) t = unit(rng_);
    chosen.push_back(u);
  }
  return chosen;
}

std::optional<Point> Dycors::model_minimum(const std::vector<Point>& cand,
                                           const std::vector<double>& predicted,
                                           const std::vector<bool>& used,
                                           const std::vector<Point>& chosen) const {
  // Starts: the run's best point and the kStarts lowest-predicted unused candidates.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (!used[i]) order.push_back(i);
  const std::size_t k = std::min<std::size_t>(kModelMinimumStarts, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                    [&](std::size_t a, std::size_t b) { return predicted[a] < predicted[b]; });
  std::vector<Point> starts{best_u_};
  for (std::size_t i = 0; i < k; ++i) starts.push_back(cand[order[i]]);
  const SurrogateMinimum m = minimize_surrogate(model_, starts);
  double nearest = 0.0;
  model_.evaluate(m.u, &nearest);
  for (const Point& c : chosen) nearest = std::min(nearest, euclidean(m.u, c));
  if (nearest < options_.min_distance) return std::nullopt;
  return m.u;
}

void Dycors::tell(const std::vector<Point>& xs, const std::vector<double>& fs) {
  ++batches_;
  std::vector<Point> us;
  us.reserve(xs.size());
  for (const Point& x : xs) us.push_back(to_unit(x));
  const bool initial = !design_.empty();
  design_.clear();
  const double before = best_f_;
  double batch_best = std::numeric_limits<double>::infinity();
  std::size_t batch_arg = 0;
  for (std::size_t i = 0; i < fs.size(); ++i)
    if (fs[i] < batch_best) batch_best = fs[i], batch_arg = i;
  overall_best_f_ = std::min(overall_best_f_, batch_best);
  try {
    model_.add_points(us);
    values_.insert(values_.end(), fs.begin(), fs.end());
  } catch (const InvalidInput&) {
    // A point (nearly) repeating the data would make the system singular: add the others one by one and
    // leave it out of the model (the harness has recorded it either way).
    for (std::size_t i = 0; i < us.size(); ++i) try {
        model_.add_points({us[i]});
        values_.push_back(fs[i]);
      } catch (const InvalidInput&) {
      }
  }
  if (model_.size() == 0) {  // nothing usable (cannot happen with a unisolvent design): start afresh
    start_run();
    return;
  }
  model_.fit(model_values(values_, options_.median_cap));
  if (batch_best < best_f_) best_f_ = batch_best, best_u_ = us[batch_arg];
  if (initial) return;

  const bool success =
      std::isfinite(batch_best) &&
      (!std::isfinite(before) || batch_best < before - options_.improvement * std::abs(before));
  if (success) {
    ++successes_, failures_ = 0;
  } else {
    ++failures_, successes_ = 0;
  }
  if (successes_ >= options_.success_tolerance)
    sigma_ = std::min(2.0 * sigma_, options_.sigma_max), successes_ = 0;
  if (failures_ >= fail_tol_) sigma_ /= 2.0, failures_ = 0;
  if (sigma_ < options_.sigma_min) {
    if (options_.restart)
      start_run();
    else
      stalled_ = true;
  }
}

bool Dycors::done() const {
  return stalled_ || (options_.max_evaluations > 0 && asked_ >= options_.max_evaluations);
}

StopInfo Dycors::stop_info() const {
  const std::string tail = " after " + std::to_string(asked_) + " evaluations in " + std::to_string(runs_) +
                           " run(s), best f " + format_number(overall_best_f_);
  if (stalled_)
    return {Termination::kConverged,
            "sigma " + format_number(sigma_) + " < sigma_min " + format_number(options_.sigma_min) + tail};
  return {Termination::kCompleted, "asked all " + std::to_string(asked_) + " points" + tail};
}

RegistryEntry<Optimizer> dycors_entry() {
  return {
      kName,
      "cubic RBF surrogate (linear tail) with DYCORS candidate search, batches and restarts (Gutmann 2001; "
      "Regis & Shoemaker 2007, 2013)",
      option_table().describe(), [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
        DycorsOptions options;
        option_table().apply(params, options);
        return std::make_unique<Dycors>(options);
      }};
}

}  // namespace tmdopt::optim
