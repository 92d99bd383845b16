#pragma once
// A Result as bytes and back, exactly (every double bit for bit, the trace with its statuses and errors,
// the optimiser's details as CBOR): what a rank sends rank 0 for a finished run (optim/distributed_jobs.hpp).
// Not the journal's format (journal/result_codec.hpp): that one is kept on disk across builds, so it is
// versioned, writes enums at a fixed width and `details` as JSON text; this one lives for one message
// between ranks of one build and keeps every double of `details` through CBOR (JSON text would write inf
// and NaN as null). Same struct, two formats for two purposes: neither can serve the other unchanged.

#include "optim/result.hpp"
#include "parallel/bytes.hpp"

namespace tmdopt::optim {

/// A JSON value as CBOR (which keeps every double, inf and NaN included) in a length-led string; null as
/// the empty string. Shared with the other codecs of messages between ranks (experiment/run_codec.cpp).
void put_json_cbor(parallel::ByteWriter& w, const nlohmann::json& j);
nlohmann::json get_json_cbor(parallel::ByteReader& in);
void put_result(parallel::ByteWriter& w, const Result& r);
/// Throws std::runtime_error on a truncated message.
Result get_result(parallel::ByteReader& in);

}  // namespace tmdopt::optim
