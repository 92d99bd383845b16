#include "optim/surrogate_minimum.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>

#include <nlopt.h>

namespace tmdopt::optim {

namespace {
struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};

/// s and ∇s for NLopt. The model is fitted and the point inside the cube, so nothing here throws.
double model_value(unsigned n, const double* x, double* gradient, void* data) noexcept {
  const auto& model = *static_cast<const RbfInterpolant*>(data);
  const Point u(x, x + n);
  if (gradient) {
    const Point g = model.gradient(u);
    for (unsigned j = 0; j < n; ++j) gradient[j] = g[j];
  }
  return model.evaluate(u);
}
}  // namespace

SurrogateMinimum minimize_surrogate(const RbfInterpolant& model, const std::vector<Point>& starts,
                                    int max_model_evaluations) {
  if (starts.empty()) throw InvalidInput("surrogate minimum: no start point");
  const auto d = static_cast<unsigned>(model.dimension());
  SurrogateMinimum best{starts.front(), model.evaluate(starts.front())};
  const std::vector<double> lower(d, 0.0), upper(d, 1.0);
  for (const Point& start : starts) {
    const double f0 = model.evaluate(start);
    if (f0 < best.value) best = {start, f0};
    std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter> opt(nlopt_create(NLOPT_LD_LBFGS, d));
    if (!opt) throw InvalidInput("surrogate minimum: NLopt could not create LD_LBFGS");
    nlopt_set_lower_bounds(opt.get(), lower.data());
    nlopt_set_upper_bounds(opt.get(), upper.data());
    nlopt_set_min_objective(opt.get(), model_value, const_cast<RbfInterpolant*>(&model));
    nlopt_set_xtol_abs1(opt.get(), 1e-9);
    nlopt_set_ftol_rel(opt.get(), 1e-14);
    nlopt_set_maxeval(opt.get(), max_model_evaluations);
    Point x = start;
    double f = f0;
    const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);
    // A failed search (NLOPT_FAILURE, round-off) leaves x at its last iterate, which is still a point of
    // the cube; it is taken only when it is lower, like any other.
    (void)code;
    for (double& t : x) t = std::clamp(t, 0.0, 1.0);
    f = model.evaluate(x);
    if (std::isfinite(f) && f < best.value) best = {x, f};
  }
  return best;
}

}  // namespace tmdopt::optim
