#include "optim/random_start.hpp"

#include <algorithm>
#include <random>

namespace tmdopt::optim {

Point random_start_point(const Bounds& box, std::uint64_t seed) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(kRandomStartStream),
                    static_cast<std::uint32_t>(kRandomStartStream >> 32)};
  std::mt19937_64 rng(seq);
  constexpr double kBelowOne = 0x1.fffffffffffffp-1;  // std::nextafter(1.0, 0.0)
  Point x(box.dimension());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double u = std::min(static_cast<double>(rng()) * 0x1.0p-64, kBelowOne);  // 2^64 - 1 rounds to 1
    x[i] = u * (box.upper[i] - box.lower[i]) + box.lower[i];
  }
  return x;
}

}  // namespace tmdopt::optim
