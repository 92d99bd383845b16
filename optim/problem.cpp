#include "optim/problem.hpp"

namespace tmdopt::optim {

void Problem::evaluate_batch(const std::vector<Point>& xs, std::vector<double>& fs) const {
  fs.resize(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) fs[i] = evaluate(xs[i]);
}

std::vector<std::string> Problem::variable_names() const {
  std::vector<std::string> names(dimension());
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = std::string("x").append(std::to_string(i));
  return names;
}

std::optional<PointDescription> Problem::describe(const Point& /*x*/) const {
  return std::nullopt;
}

}  // namespace tmdopt::optim
