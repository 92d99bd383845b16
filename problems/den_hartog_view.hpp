#pragma once
// The 1-variable "Den Hartog view" of a {μ, α, ζ} TMD problem (Liu, Li & Yu 2019, section 6.1): the only
// variable is the mass ratio μ; α and ζ follow from the Den Hartog formula in the paper's form (BRIEF §2)
//   α(μ) = 1 / (1 + μ),   ζ(μ) = sqrt(3 μ / (8 (1 + μ)³))
// (the classical sqrt(3μ / (8(1+μ))) times α). With it the generic `sweep` optimiser does the paper's μ
// sweep; the α and ζ sweeps that follow are ordinary sweeps of the 3-variable problem.
//
// The inner problem must have exactly the variables {mu, alpha, zeta} (by name, in that order). The μ box
// is the inner problem's; α(μ), ζ(μ) are evaluated as given even where they leave the inner box.

#include <memory>
#include <string>

#include "optim/problem.hpp"

namespace tmdopt::problems {

/// α and ζ of the Den Hartog seed (BRIEF §2): α = 1/(1+μ) and
///   kPaper:     ζ = sqrt(3μ / (8 (1+μ)³)), the paper's form (the classical optimum of the damping ratio
///               measured against the structure's frequency, used as the ratio against the TMD's own);
///   kClassical: ζ = sqrt(3μ / (8 (1+μ))), the classical optimum of ζ = c/(2 m ω_t), tmdopt's convention.
struct DenHartogPoint {
  double alpha = 0.0;
  double zeta = 0.0;
};
enum class DenHartogForm { kPaper, kClassical };
DenHartogPoint den_hartog_point(double mu, DenHartogForm form = DenHartogForm::kPaper);
/// "paper" or "classical" (validated by the caller's options).
DenHartogForm den_hartog_form(const std::string& name);

class DenHartogView : public optim::Problem {
 public:
  /// Throws InvalidOption unless inner has the variables {mu, alpha, zeta}; `mu0` is the start point
  /// (inside the inner μ bounds).
  /// `name` is what name() returns (empty: "den_hartog_view(<inner name>)").
  DenHartogView(std::shared_ptr<const optim::Problem> inner, double mu0, std::string name = "",
                DenHartogForm form = DenHartogForm::kPaper);

  std::string name() const override;
  std::size_t dimension() const override { return 1; }
  optim::Bounds bounds() const override;
  double evaluate(const optim::Point& x) const override;
  std::optional<optim::Point> start_point() const override { return optim::Point{mu0_}; }
  std::vector<std::string> variable_names() const override { return {"mu"}; }
  bool thread_safe() const override { return inner_->thread_safe(); }
  /// The wrapped problem's description of inner_point(x).
  std::optional<optim::PointDescription> describe(const optim::Point& x) const override {
    return inner_->describe(inner_point(x));
  }

  /// The inner point {μ, α(μ), ζ(μ)} of x = {μ}.
  optim::Point inner_point(const optim::Point& x) const;
  const optim::Problem& inner() const { return *inner_; }

 private:
  std::shared_ptr<const optim::Problem> inner_;
  double mu0_;
  std::string name_;
  DenHartogForm form_;
};

}  // namespace tmdopt::problems
