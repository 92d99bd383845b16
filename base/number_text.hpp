#pragma once
// Numbers in messages: how a value is shown when an error names it.

#include <string>

namespace tmdopt::base {

/// As people write it, 6 significant digits (std::ostream's default): 40, 12.5, 1e+09.
std::string number_text(double v);

/// The shortest decimal that reads back to the same double (std::to_chars): 0.1, 1e+300, 5e-324.
std::string exact_number_text(double v);

}  // namespace tmdopt::base
