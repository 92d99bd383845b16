#include "experiment/simulated_restarts.hpp"

#include <algorithm>
#include <stdexcept>

namespace tmdopt::experiment {

std::vector<std::uint64_t> simulated_runtimes(const std::vector<std::uint64_t>& hits,
                                              const std::vector<std::uint64_t>& lengths, std::size_t samples,
                                              std::mt19937_64& rng) {
  const std::size_t n = hits.size();
  if (n == 0 || lengths.size() != n)
    throw std::invalid_argument("simulated_runtimes: hits and lengths must have the same, non-zero size");
  if (std::none_of(hits.begin(), hits.end(), [](std::uint64_t e) { return e > 0; })) return {};
  const std::size_t total = (std::max<std::size_t>(samples, 1) + n - 1) / n * n;
  // a uniform run index from 53 random bits (the same on every standard library)
  const auto draw = [&] {
    return std::min(n - 1, static_cast<std::size_t>(static_cast<double>(rng() >> 11) * 0x1.0p-53 *
                                                    static_cast<double>(n)));
  };
  std::vector<std::uint64_t> out(total);
  for (std::size_t j = 0; j < total; ++j) {
    std::uint64_t sum = 0;
    std::size_t r = j % n;  // derandomized first pick
    while (hits[r] == 0) {
      sum += lengths[r];
      r = draw();
    }
    out[j] = sum + hits[r];
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace tmdopt::experiment
