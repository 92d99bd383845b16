#pragma once
// The problem contract (after pagmo2's problem and IOHexperimenter's single-objective problem):
// only dimension, bounds and evaluate are required; the rest has defaults.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/types.hpp"

namespace tmdopt::optim {

/// A known global optimum, for tests and for "evaluations to reach a target".
struct KnownOptimum {
  Point x;   ///< one minimiser
  double f;  ///< the minimum value
};

/// What a point means in a problem's own terms, for outputs: for a TMD problem, the devices it puts on the
/// bridge, their total and per-device mass ratios and their masses in kg, where the variables alone
/// ({mu, alpha, zeta}) leave the reader to know which μ is meant.
struct PointDescription {
  std::string text;     ///< one line for a terminal
  nlohmann::json json;  ///< the same for a result file (an object)
};

/// A box-constrained black-box minimisation problem.
///
/// evaluate() must be deterministic for a given x (random instances draw their randomness from a seed at
/// construction). Implementations may throw or return NaN/inf for a failed evaluation: the harness records
/// it and the optimiser sees a failed point. Problems never count their own evaluations: the harness does.
class Problem {
 public:
  virtual ~Problem() = default;

  /// Short identifier with its parameters, e.g. "rastrigin:dim=10,instance=2".
  virtual std::string name() const = 0;
  /// Number of variables.
  virtual std::size_t dimension() const = 0;
  /// Finite search box; bounds().dimension() == dimension().
  virtual Bounds bounds() const = 0;
  /// Objective value at x (x.size() == dimension(), inside bounds()).
  virtual double evaluate(const Point& x) const = 0;

  /// Evaluates a batch; the default loops over evaluate(). fs is resized to xs.size().
  virtual void evaluate_batch(const std::vector<Point>& xs, std::vector<double>& fs) const;
  /// A known optimum, when one is known.
  virtual std::optional<KnownOptimum> known_optimum() const { return std::nullopt; }
  /// A recommended start point (for the TMD problems, the Den Hartog point).
  virtual std::optional<Point> start_point() const { return std::nullopt; }
  /// Names of the variables, e.g. {"mu", "alpha", "zeta"}; default x0, x1, ...
  virtual std::vector<std::string> variable_names() const;
  /// True when evaluate() may be called concurrently from several threads on one instance.
  virtual bool thread_safe() const { return false; }
  /// What x means beyond variable_names() (PointDescription); none by default. Cheap: not an evaluation,
  /// never counted. Wrapping problems describe through the problem they wrap.
  virtual std::optional<PointDescription> describe(const Point& x) const;
};

}  // namespace tmdopt::optim
