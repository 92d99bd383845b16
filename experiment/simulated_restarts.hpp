#pragma once
// COCO's simulated restarts (N. Hansen, A. Auger, D. Brockhoff, D. Tušar, T. Tušar, "COCO: Performance
// Assessment", arXiv:1605.03560; the platform: Hansen et al., Optimization Methods and Software 36(1),
// 2021; in cocopp: pproc.DataSet.evals_with_simulated_restarts): from the runs on one (function, dimension)
// and one target, a simulated runtime is drawn by picking runs uniformly with replacement, adding up the
// evaluations of the unsuccessful ones, until a successful run is picked, whose evaluations to the target are
// added last. Its expected value is the ERT of the runs. As in cocopp, the first pick is derandomized (sample
// j starts from run j mod n, so every run starts samples/n samples, samples a multiple of n) and the restarts
// are random (here from a seeded std::mt19937_64).

#include <cstdint>
#include <random>
#include <vector>

namespace tmdopt::experiment {

/// `samples` (rounded up to a multiple of hits.size()) simulated runtimes, sorted; hits[r] is run r's
/// evaluation of its first hit of the target (0 = not reached), lengths[r] its evaluations in all. Empty
/// when no run reached the target (no restart would ever succeed).
std::vector<std::uint64_t> simulated_runtimes(const std::vector<std::uint64_t>& hits,
                                              const std::vector<std::uint64_t>& lengths, std::size_t samples,
                                              std::mt19937_64& rng);

}  // namespace tmdopt::experiment
