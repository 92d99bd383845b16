#pragma once
// `dycors` — surrogate-assisted global optimisation of expensive black boxes: a cubic radial basis function
// model (rbf_interpolant.hpp; Gutmann 2001, J. Global Optim. 19) searched by the DYCORS stochastic
// candidate strategy (Regis & Shoemaker 2013, "Combining radial basis function surrogates and dynamic
// coordinate search in high-dimensional expensive black-box optimization", Eng. Optim. 45(5): 529–555,
// built on the Metric Stochastic RBF method of Regis & Shoemaker 2007, "A stochastic radial basis function
// method for the global optimization of expensive functions", INFORMS J. Computing 19(4): 497–509).
//
// All work is in the unit cube u = (x − lower) / (upper − lower). One run (between restarts):
//  1. Initial design: a symmetric Latin hypercube (latin_hypercube.hpp) of n0 = 2(d + 1) points unless set,
//     redrawn until it is unisolvent for the linear tail; asked as one batch.
//  2. Each later ask: fit s to the run's data, with values above the median replaced by the median
//     (Regis & Shoemaker 2007 §3.2: keeps large values from flattening the model near the minimum; failed
//     evaluations, +inf, count as the median). Draw m candidates around the run's best point u*: each
//     coordinate is perturbed with probability
//         p(n) = p0 [1 − ln(n − n0 + 1) / ln(N − n0)],   p0 = min(20/d, 1)     (DYCORS, §3.2 Eq. 4)
//     (n evaluations of this run so far, N = n0 + horizon; at least one coordinate, drawn uniformly, is
//     always perturbed) by σ·N(0, 1), and brought back into the cube by reflection at the faces or
//     projection onto them (option boundary).
//     With global_step, an ask that opens a cycle of weights draws the m candidates uniformly over the cube
//     instead (the global candidate set of Regis & Shoemaker 2007's Global MSRBF).
//  3. Score each candidate c with the predicted value and the distance Δ(c) to the evaluated points,
//         V_R = (s(c) − s_min) / (s_max − s_min),   V_D = (Δ_max − Δ(c)) / (Δ_max − Δ_min),
//         W = w V_R + (1 − w) V_D                                           (Regis & Shoemaker 2007 §3.1)
//     and take the lowest W, with w cycling through `weights` from one proposal to the next. Candidates
//     closer than min_distance to a known point are excluded. A batch of q points is chosen one after
//     another, each chosen point counting as evaluated for the distances of the next (one ask = q points,
//     evaluated in parallel by the harness). With model_minimum, each cycle of weights ends with one more
//     step: the model's own minimiser over the cube (surrogate_minimum.hpp; Gutmann 2001 §4), when it is
//     at least min_distance from the data. Both are off by default (the published DYCORS); on vbtmd
//     neither measurably helped (results/expensive/README.md) and on Hartmann-3 they cost convergence.
//  4. Step adaptation (DYCORS §3.2, counted per batch): a batch that improves the run's best by more than
//     improvement·|f*| is a success, otherwise a failure; after success_tolerance consecutive successes
//     σ ← min(2σ, sigma_max), after failure_tolerance consecutive failures σ ← σ/2.
//  5. When σ < sigma_min the run has stalled: with restart=true, a new run starts from a new design (the
//     model forgets the old data, as in Regis & Shoemaker 2007 §3.3; the harness keeps the best point);
//     otherwise the optimiser stops (converged).
// The start point, if any, is not used: this is a global method.
//
// Cost per proposal: the model update O(n² q) and the candidate scoring O(m n d) for n points
// (rbf_interpolant.hpp); bench/bench_rbf.cpp measures both at n = 1000.

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "optim/optimizer.hpp"
#include "optim/rbf_interpolant.hpp"
#include "optim/registry.hpp"

namespace tmdopt::optim {

struct DycorsOptions {
  /// Points of the initial symmetric Latin hypercube design of each run; 0 = 2(d + 1). Otherwise >= d + 1.
  std::size_t initial_points = 0;
  /// Points proposed per ask after the design (q; evaluated together, in parallel when threads > 1); >= 1.
  std::size_t batch_size = 1;
  /// Candidate points scored per proposal (m); 0 = min(100 d, 5000).
  std::size_t candidates = 0;
  /// Weights w of the predicted value in the score, cycled from one proposal to the next; each in [0, 1].
  std::vector<double> weights = {0.3, 0.5, 0.8, 0.95};
  /// Initial perturbation σ, relative to the box width of each variable; in (0, 1].
  double sigma_init = 0.2;
  /// The run has stalled (restart or stop) once σ falls below this, relative; in (0, sigma_init].
  double sigma_min = 0.2 / 64.0;
  /// Largest σ after successes, relative; >= sigma_init.
  double sigma_max = 0.2;
  /// Consecutive successful batches that double σ; >= 1.
  std::size_t success_tolerance = 3;
  /// Consecutive failed batches that halve σ; 0 = max(1, ceil(max(d, 5) / q)).
  std::size_t failure_tolerance = 0;
  /// Relative decrease of the run's best value that counts as a success; >= 0.
  double improvement = 1e-3;
  /// Evaluations after the initial design over which the perturbation probability falls (N − n0);
  /// 0 = 100 d. After it the probability stays at its floor (one coordinate per candidate).
  std::size_t horizon = 0;
  /// Candidates closer than this (Euclidean, in the unit cube) to an evaluated point are not proposed; > 0.
  double min_distance = 1e-3;
  /// Start a new run (new design, fresh model) when σ < sigma_min; false: stop (converged).
  bool restart = true;
  /// How a perturbed coordinate that leaves [0, 1] is brought back: "reflect" (mirror at the face, as in
  /// Regis & Shoemaker 2013) or "project" (onto the face, so optima on a bound are proposed exactly).
  std::string boundary = "reflect";
  /// Replace values above the median by the median before fitting (Regis & Shoemaker 2007).
  bool median_cap = true;
  /// End each cycle of `weights` with one more step: the surrogate's local minimiser over the box
  /// (surrogate_minimum.hpp; Gutmann 2001 §4), when it is at least min_distance from the data (else the
  /// step scores the candidates with the largest weight).
  bool model_minimum = false;
  /// An ask that opens a cycle of `weights` draws its m candidates uniformly over the box instead of around
  /// the best point (the global candidate set of Regis & Shoemaker 2007's Global MSRBF); its first weight
  /// then scores far and unexplored points.
  bool global_step = false;
  /// The optimiser's own limit on points asked (then 'completed'); 0 = until the harness budget.
  std::size_t max_evaluations = 0;

  /// Throws InvalidOption naming the option, its value and the bound broken.
  void validate() const;
};

class Dycors : public Optimizer {
 public:
  explicit Dycors(DycorsOptions options = {});

  std::string spec() const override;
  nlohmann::json options_json() const override;
  void initialize(const ProblemInfo& info) override;
  std::vector<Point> ask() override;
  void tell(const std::vector<Point>& xs, const std::vector<double>& fs) override;
  bool done() const override;
  StopInfo stop_info() const override;
  std::uint64_t iterations() const override { return batches_; }

  const DycorsOptions& options() const { return options_; }
  /// Runs started so far (1 + restarts).
  std::uint64_t runs() const { return runs_; }
  /// The current perturbation σ (relative).
  double sigma() const { return sigma_; }

 private:
  void start_run();              ///< new design, fresh model, σ = sigma_init
  std::vector<Point> propose();  ///< q candidates chosen by the weighted score
  double perturbation_probability() const;
  /// The surrogate's minimiser from the best point and the lowest-predicted unused candidates; none when it
  /// lies within min_distance of the data or of `chosen`.
  std::optional<Point> model_minimum(const std::vector<Point>& cand, const std::vector<double>& predicted,
                                     const std::vector<bool>& used, const std::vector<Point>& chosen) const;
  Point to_unit(const Point& x) const;
  Point from_unit(const Point& u) const;

  DycorsOptions options_;
  Bounds bounds_;
  std::size_t dimension_ = 0;
  std::size_t n0_ = 0;          ///< initial design size in force
  std::size_t candidates_ = 0;  ///< m in force
  std::size_t fail_tol_ = 0;    ///< failure tolerance in force
  std::size_t horizon_ = 0;     ///< horizon in force
  std::mt19937_64 rng_;

  RbfInterpolant model_;
  std::vector<Point> design_;   ///< the initial design of the current run, asked once
  std::vector<double> values_;  ///< raw values of this run's points (in model order)
  Point best_u_;                ///< best point of this run (unit cube)
  double best_f_ = 0.0;         ///< its value (+inf while none finite)
  double sigma_ = 0.0;
  std::size_t successes_ = 0, failures_ = 0;
  std::size_t weight_index_ = 0;

  std::uint64_t asked_ = 0;                                          ///< points asked in total
  std::uint64_t batches_ = 0;                                        ///< batches told in total
  std::uint64_t runs_ = 0;                                           ///< runs started (1 + restarts)
  bool stalled_ = false;                                             ///< σ < sigma_min with restart=false
  double overall_best_f_ = std::numeric_limits<double>::infinity();  ///< for the stop message only
};

/// Registry entry for "dycors" (name, summary, documented options, factory).
RegistryEntry<Optimizer> dycors_entry();

}  // namespace tmdopt::optim
