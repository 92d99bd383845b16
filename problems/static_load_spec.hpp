#pragma once
// The text of one static point load, as `tmdopt static --load` takes it: "s=74,e=0,P=100e3".
//   s  arc length along the centre line, m, in [0, bridge length]   (required)
//   e  offset from the centre line, m, positive outward, |e| <= the deck's half width   (default 0)
//   P  downward force, N, |P| <= 1e9 N   (required)
// Every key at most once; anything else is an optim::InvalidOption naming the text, the key and the value.

#include <string>

#include "vbtmd/static_analysis.hpp"

namespace tmdopt::problems {

/// Largest point load accepted (1e9 N = 100 000 t): far beyond any vehicle, well inside double precision.
inline constexpr double kMaxStaticLoadN = 1e9;

/// Parses and checks one load against a bridge of arc length `length_m` and a deck of half width
/// `half_width_m` (both m).
vbtmd::PointLoad parse_static_load(const std::string& text, double length_m, double half_width_m);

}  // namespace tmdopt::problems
