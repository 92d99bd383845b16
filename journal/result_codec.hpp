#pragma once
// A finished run's Result as bytes for the journal, and back, exactly: a format tag ("RES1") and then
// optim/result_codec.hpp's encoding, the one the ranks of an MPI job send each other — every double by its
// bit pattern, the trace with its statuses and errors, `details` as CBOR (inf and NaN kept, which JSON
// text would write as null). A journal is only ever read by the code that wrote it (its identity names the
// version, the commit and, for a dirty tree, the executable: journal.hpp), so one encoding serves both;
// the tag only turns bytes of some other kind into a clear error. decode(encode(r)) == r field for field.

#include <string>

#include "optim/result.hpp"

namespace tmdopt::journal {

std::string encode_result(const optim::Result& r);
/// Throws JournalError for bytes that are not an encoded Result (truncated, another format, malformed).
optim::Result decode_result(const std::string& bytes);

}  // namespace tmdopt::journal
