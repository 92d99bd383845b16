#include "optim/grid_lattice.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include "optim/options.hpp"

namespace tmdopt::optim {

namespace {
constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();
constexpr double kMaxPointsPerAxis = kMaxCountOption;  // the option tables' limit (options.hpp)

std::uint64_t saturating_product(const std::vector<std::size_t>& factors) {
  std::uint64_t p = 1;
  for (std::size_t f : factors) {
    if (f == 0) return 0;
    if (p > kSaturated / f) return kSaturated;
    p *= f;
  }
  return p;
}
}  // namespace

double grid_value(double lower, double upper, std::size_t n, std::size_t k) {
  assert(n >= 2 && k < n);
  if (k + 1 == n) return upper;  // exact endpoint, free of rounding in the step
  return lower + static_cast<double>(k) * ((upper - lower) / static_cast<double>(n - 1));
}

std::vector<double> grid_axis(double lower, double upper, std::size_t n) {
  std::vector<double> axis(n);
  for (std::size_t k = 0; k < n; ++k) axis[k] = grid_value(lower, upper, n, k);
  return axis;
}

void validate_points_option(const std::string& owner, const std::string& key,
                            const std::vector<double>& points) {
  if (points.empty()) throw InvalidOption(owner + ": option '" + key + "' must not be empty");
  for (double p : points) {
    if (!(p >= 2) || p > kMaxPointsPerAxis || p != std::floor(p))
      throw InvalidOption(owner + ": option '" + key + "' must hold integers in [2, 1000000], got " +
                          format_number(p));
  }
}

std::vector<std::size_t> expand_points_option(const std::string& owner, const std::string& key,
                                              const std::vector<double>& points, std::size_t dimension) {
  if (points.size() != 1 && points.size() != dimension)
    throw InvalidOption(owner + ": option '" + key + "' must have 1 or " + std::to_string(dimension) +
                        " entries (one per variable), got " + std::to_string(points.size()));
  std::vector<std::size_t> counts(dimension);
  for (std::size_t i = 0; i < dimension; ++i)
    counts[i] = static_cast<std::size_t>(points.size() == 1 ? points[0] : points[i]);
  return counts;
}

GridLattice::GridLattice(const Bounds& box, std::vector<std::size_t> counts)
    : box_(box), counts_(std::move(counts)) {
  assert(box_.dimension() == counts_.size());
}

std::uint64_t GridLattice::full_count() const {
  return saturating_product(counts_);
}

std::uint64_t GridLattice::boundary_count() const {
  const std::uint64_t full = full_count();
  if (full == kSaturated) return kSaturated;
  std::vector<std::size_t> inner(counts_.size());
  for (std::size_t i = 0; i < counts_.size(); ++i) inner[i] = counts_[i] - 2;
  return full - saturating_product(inner);  // inner product <= full product, so no saturation here
}

double GridLattice::full_count_approx() const {
  double p = 1;
  for (std::size_t n : counts_) p *= static_cast<double>(n);
  return p;
}

std::string GridLattice::shape() const {
  std::string s;
  for (std::size_t n : counts_) s += (s.empty() ? "" : "x") + std::to_string(n);
  return s;
}

Point GridLattice::point(const std::vector<std::size_t>& idx) const {
  assert(idx.size() == counts_.size());
  Point x(idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    x[i] = grid_value(box_.lower[i], box_.upper[i], counts_[i], idx[i]);
  return x;
}

bool GridLattice::on_boundary(const std::vector<std::size_t>& idx) const {
  for (std::size_t i = 0; i < idx.size(); ++i)
    if (idx[i] == 0 || idx[i] + 1 == counts_[i]) return true;
  return false;
}

bool GridLattice::next(std::vector<std::size_t>& idx) const {
  for (std::size_t i = 0; i < idx.size(); ++i) {
    if (++idx[i] < counts_[i]) return true;
    idx[i] = 0;  // carry into the next variable
  }
  return false;  // wrapped around: the last tuple has been passed
}

bool GridLattice::next_boundary(std::vector<std::size_t>& idx) const {
  if (!next(idx)) return false;
  if (!on_boundary(idx))
    idx[0] = counts_[0] - 1;  // only reachable with idx[0] == 1; jump over the interior run
  return true;
}

}  // namespace tmdopt::optim
