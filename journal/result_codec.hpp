#pragma once
// A finished run's Result as bytes for the journal, and back, exactly: every double by its bit pattern
// (inf and NaN included), the trace column by column, `details` as its JSON text (nlohmann writes the
// shortest text that reads back as the same double). decode(encode(r)) == r field for field.

#include <string>

#include "optim/result.hpp"

namespace tmdopt::journal {

std::string encode_result(const optim::Result& r);
/// Throws JournalError for bytes that are not an encoded Result (truncated, another format version).
optim::Result decode_result(const std::string& bytes);

}  // namespace tmdopt::journal
