#include "base/number_text.hpp"

#include <array>
#include <charconv>
#include <sstream>

namespace tmdopt::base {

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string exact_number_text(double v) {
  std::array<char, 32> buf{};  // the longest double, -2.2250738585072014e-308, is 24 characters
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

}  // namespace tmdopt::base
