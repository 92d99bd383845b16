#pragma once
// A Result as bytes and back, exactly (every double bit for bit, the trace with its statuses and errors,
// the optimiser's details as CBOR, which keeps inf and NaN): what a rank sends rank 0 for a finished run
// (optim/distributed_jobs.hpp), and, behind a format tag, what the journal keeps of one
// (journal/result_codec.hpp). The reader is base::ByteReader, so each caller's reader decides what a
// truncated input throws; a length read from the bytes never allocates more than the bytes can hold.

#include "optim/result.hpp"
#include "base/byte_buffer.hpp"

namespace tmdopt::optim {

/// A JSON value as CBOR (which keeps every double, inf and NaN included) in a length-led string; null as
/// the empty string. Shared with the other codecs of messages between ranks (experiment/run_codec.cpp).
void put_json_cbor(base::ByteWriter& w, const nlohmann::json& j);
nlohmann::json get_json_cbor(base::ByteReader& in);
void put_result(base::ByteWriter& w, const Result& r);
/// A truncated input is reported through the reader's handler; malformed CBOR throws nlohmann's error.
Result get_result(base::ByteReader& in);

}  // namespace tmdopt::optim
