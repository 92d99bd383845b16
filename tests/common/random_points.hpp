#pragma once
// Points drawn uniformly in the unit cube from a seed, for the RBF model's tests.
#include <cstdint>
#include <random>
#include <vector>

#include "optim/types.hpp"

namespace tmdopt::test_tools {

inline std::vector<optim::Point> random_unit_points(std::size_t n, std::size_t d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<optim::Point> xs(n, optim::Point(d));
  for (auto& x : xs)
    for (double& t : x) t = u(rng);
  return xs;
}

}  // namespace tmdopt::test_tools
