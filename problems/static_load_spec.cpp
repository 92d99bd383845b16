#include "problems/static_load_spec.hpp"

#include <cmath>
#include <sstream>

#include "base/json_text.hpp"
#include "base/number_text.hpp"
#include "optim/parse_values.hpp"
#include "optim/types.hpp"

namespace tmdopt::problems {

namespace {
std::string num(double v) { return base::number_text(v); }
}  // namespace

// "s=74,e=0,P=100e3" → PointLoad; every key once, s and P required.
vbtmd::PointLoad parse_static_load(const std::string& text, double length_m, double half_width_m) {
  vbtmd::PointLoad load;
  const std::string shown = base::echo_text(text);
  bool has_s = false, has_e = false, has_p = false;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw optim::InvalidOption("--load '" + shown + "': expected key=value items (s, e, P), got '" + base::echo_text(item) +
                                 "'");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    const std::string what = "--load " + key;
    bool* seen = key == "s" ? &has_s : key == "e" ? &has_e : key == "P" ? &has_p : nullptr;
    if (!seen)
      throw optim::InvalidOption("--load '" + shown + "': unknown key '" + base::echo_text(key) + "' (known: s, e, P)");
    if (*seen) throw optim::InvalidOption("--load '" + shown + "': key '" + key + "' given twice");
    *seen = true;
    const double x = optim::parse_real(what, value);
    (key == "s" ? load.s_m : key == "e" ? load.e_m : load.downward_force_n) = x;
  }
  if (!has_s || !has_p) throw optim::InvalidOption("--load '" + shown + "': s and P are required");
  if (!(load.s_m >= 0 && load.s_m <= length_m))
    throw optim::InvalidOption("--load '" + shown + "': s must be in [0, " + std::to_string(length_m) +
                               "] m, got " + std::to_string(load.s_m));
  if (!(std::abs(load.e_m) <= half_width_m))
    throw optim::InvalidOption("--load '" + shown + "': e must be on the deck, |e| <= --deck-half-width-m = " +
                               num(half_width_m) + " m, got " + num(load.e_m));
  if (!(std::abs(load.downward_force_n) <= kMaxStaticLoadN))
    throw optim::InvalidOption("--load '" + shown + "': P must be within +-" + num(kMaxStaticLoadN) +
                               " N (a linear static analysis of a girder), got " +
                               num(load.downward_force_n));
  return load;
}

}  // namespace tmdopt::problems
