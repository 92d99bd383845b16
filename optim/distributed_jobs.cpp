#include "optim/distributed_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace tmdopt::optim {

namespace {
/// SplitMix64's output function (Steele, Lea & Flood, OOPSLA 2014): a fixed bijection of 64-bit integers.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
}  // namespace

std::vector<unsigned> assign_jobs(const std::vector<double>& cost, unsigned ranks) {
  if (ranks == 0) throw std::invalid_argument("assign_jobs: 0 ranks");
  for (std::size_t k = 0; k < cost.size(); ++k)
    if (!(cost[k] >= 0.0) || !std::isfinite(cost[k]))
      throw std::invalid_argument("assign_jobs: cost of job " + std::to_string(k) +
                                  " must be finite and >= 0");
  // Equal costs are taken in a fixed scrambled order, not by index: a campaign lists its runs problem by
  // problem with the optimisers in turn, and with a rank count that divides the optimiser count an index
  // order gives each rank the same optimisers throughout (measured: 6 optimisers on 2 ranks, one rank
  // busy 2.4 times as long as the other).
  std::vector<std::size_t> order(cost.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::uint64_t> scramble(cost.size());
  for (std::size_t k = 0; k < cost.size(); ++k) scramble[k] = splitmix64(k);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cost[a] != cost[b] ? cost[a] > cost[b] : scramble[a] < scramble[b];
  });
  // (assigned cost, assigned jobs) per rank: zero-cost jobs still spread one per rank in turn.
  std::vector<std::pair<double, std::size_t>> load(ranks, {0.0, 0});
  std::vector<unsigned> owner(cost.size(), 0);
  for (std::size_t k : order) {
    const auto r = static_cast<unsigned>(std::min_element(load.begin(), load.end()) - load.begin());
    owner[k] = r;
    load[r].first += cost[k];
    ++load[r].second;
  }
  return owner;
}

std::vector<std::size_t> part_bounds(const std::vector<std::size_t>& jobs, const std::vector<double>& cost,
                                     std::size_t parts) {
  if (parts == 0) throw std::invalid_argument("part_bounds: 0 parts");
  const auto cost_of = [&](std::size_t k) { return cost.empty() ? 1.0 : cost.at(k); };
  double total = 0.0;
  for (std::size_t k : jobs) total += cost_of(k);
  std::vector<std::size_t> b(parts + 1, jobs.size());
  b[0] = 0;
  double before = 0.0;
  std::size_t next = 1;  // the next part whose start is still to be found
  for (std::size_t i = 0; i < jobs.size() && next < parts; ++i) {
    const std::size_t part =
        total > 0.0 ? std::min(parts - 1, static_cast<std::size_t>(static_cast<double>(parts) * before / total))
                    : i * parts / jobs.size();
    while (next <= part) b[next++] = i;
    before += cost_of(jobs[i]);
  }
  return b;
}

double JobsTiming::imbalance() const {
  if (busy_s.empty()) return 0.0;
  const double most = *std::max_element(busy_s.begin(), busy_s.end());
  const double mean = std::accumulate(busy_s.begin(), busy_s.end(), 0.0) / static_cast<double>(busy_s.size());
  return most > 0.0 ? (most - mean) / most : 0.0;
}

std::string JobsTiming::describe(std::size_t jobs, unsigned threads) const {
  auto number = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return std::string(buf);
  };
  std::string busy;
  for (double b : busy_s) busy += (busy.empty() ? "" : ", ") + number(b);
  return std::to_string(jobs) + " jobs on " + std::to_string(busy_s.size()) + " rank(s) x " +
         std::to_string(threads) + " thread(s): busy " + busy + " s (imbalance " +
         number(100.0 * imbalance()) + " %), gather " + number(gather_s) + " s, deliver " +
         number(deliver_s) + " s";
}

}  // namespace tmdopt::optim
