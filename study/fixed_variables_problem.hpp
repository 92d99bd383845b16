#pragma once
// A view of a problem with some variables held fixed (paper Fig 16: "μ value was unchanged during the
// optimization process"): the free variables keep their bounds and names; evaluate() fills in the fixed
// values and calls the inner problem. Generic: no physics.

#include <memory>
#include <optional>
#include <vector>

#include "optim/problem.hpp"

namespace tmdopt::study {

class FixedVariablesProblem : public optim::Problem {
 public:
  /// fixed[i] set = variable i held at that value; at least one variable must stay free.
  /// Throws InvalidOption for a size mismatch or a fixed value outside the inner bounds.
  FixedVariablesProblem(std::shared_ptr<const optim::Problem> inner,
                        std::vector<std::optional<double>> fixed);

  std::string name() const override;
  std::size_t dimension() const override { return free_.size(); }
  optim::Bounds bounds() const override;
  double evaluate(const optim::Point& x) const override;
  std::optional<optim::Point> start_point() const override;
  std::vector<std::string> variable_names() const override;
  bool thread_safe() const override { return inner_->thread_safe(); }
  /// The wrapped problem's description of full_point(x).
  std::optional<optim::PointDescription> describe(const optim::Point& x) const override {
    return inner_->describe(full_point(x));
  }

  /// The inner point of a free-variable point.
  optim::Point full_point(const optim::Point& x) const;
  /// The free coordinates of an inner point.
  optim::Point free_part(const optim::Point& full) const;

 private:
  std::shared_ptr<const optim::Problem> inner_;
  std::vector<std::optional<double>> fixed_;
  std::vector<std::size_t> free_;  // inner indices of the free variables
};

}  // namespace tmdopt::study
