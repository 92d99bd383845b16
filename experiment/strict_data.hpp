#pragma once
// The readers of exported folders (COCO's .info lines, IOHprofiler's "path") take data-file names from the
// files they read; a hostile folder could name /dev/zero (read forever), a FIFO (blocks) or a file
// elsewhere on the machine. Such a name must be relative, free of "..", and name a regular file inside
// the folder; numbers in those files are read strictly (a bare std::stoul would throw std::out_of_range,
// and a cast of 1e300 or NaN to an integer is undefined behaviour).

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "base/json_text.hpp"
#include "optim/types.hpp"

namespace tmdopt::experiment {

/// Largest count read back (evaluations, instances): exact in a double (2^53).
inline constexpr double kMaxDataCount = 9007199254740992.0;

/// folder / relative, after the checks above; InvalidInput naming `where` and the name otherwise.
inline std::filesystem::path data_file_in(const std::filesystem::path& folder, const std::string& relative,
                                          const std::string& where) {
  const std::filesystem::path rel(relative);
  bool inside = !relative.empty() && rel.is_relative();
  for (const auto& part : rel) inside = inside && part != "..";
  if (!inside)
    throw optim::InvalidInput(where + ": data file '" + base::echo_text(relative) +
                              "' must be a relative path inside the folder, without '..'");
  const std::filesystem::path p = folder / rel;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    throw optim::InvalidInput(where + ": data file '" + base::echo_text(p.string()) +
                              "' is missing or not a regular file");
  return p;
}

/// A finite real written in full (no trailing characters); InvalidInput naming `where` otherwise.
inline double data_real(const std::string& text, const std::string& where) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    throw optim::InvalidInput(where + ": '" + base::echo_text(text) + "' is not a finite number");
  return v;
}

/// A count (evaluations, an instance, a dimension, a function number): decimal digits only, at most
/// `max`; an integral real ("20.0", "1e+03", as some loggers write evaluations) when `allow_real`.
inline std::uint64_t data_count(const std::string& text, const std::string& where, double max,
                                bool allow_real = false) {
  double v = -1;
  bool digits = !text.empty() && text.size() <= 19;
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  if (digits) {
    v = static_cast<double>(std::strtoull(text.c_str(), nullptr, 10));
  } else if (allow_real) {
    char* end = nullptr;
    const double r = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size() && r == std::floor(r)) v = r;
  }
  if (!(v >= 0 && v <= max))
    throw optim::InvalidInput(where + ": '" + base::echo_text(text) + "' is not a count in [0, " +
                              optim::format_number(max) + "]");
  return static_cast<std::uint64_t>(v);
}

}  // namespace tmdopt::experiment
