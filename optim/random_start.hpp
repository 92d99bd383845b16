#pragma once
// The one uniform start point generator: every campaign start drawn at random comes from here — suite runs
// (bbob, vbtmd: one start per instance, from the run's seed) and listed problems with "start": "random".
//
//   rng = std::mt19937_64(seed_seq{seed_lo, seed_hi, kRandomStartStream_lo, kRandomStartStream_hi})
//   x[i] = lower[i] + (upper[i] - lower[i]) * u_i,   u_i = rng() / 2^64 rounded to double, < 1
//
// u_i is written out (not std::uniform_real_distribution, whose algorithm the standard leaves to the
// library) so the starts are the same with every standard library; with libstdc++ they equal
// uniform_real_distribution<double>(lower, upper)(rng) bit for bit (its generate_canonical<double, 53>
// takes one 64-bit draw and divides it by 2^64, clamping 1 to the largest double below it), the draw
// results/expensive was made with. The stream tag keeps x0 apart from the optimiser's own draws, which
// are seeded with the same seed.

#include <cstdint>

#include "optim/types.hpp"

namespace tmdopt::optim {

/// The stream tag of random start points ("start" in ASCII).
inline constexpr std::uint64_t kRandomStartStream = 0x7374617274;

/// The start point of seed `seed`, uniform in `box` (see above).
Point random_start_point(const Bounds& box, std::uint64_t seed);

}  // namespace tmdopt::optim
