#pragma once
// A Result as bytes and back, exactly (every double bit for bit, the trace with its statuses and errors,
// the optimiser's details as CBOR): what a rank sends rank 0 for a finished run (optim/distributed_jobs.hpp).

#include "optim/result.hpp"
#include "parallel/bytes.hpp"

namespace tmdopt::optim {

void put_point(parallel::ByteWriter& w, const Point& x);
Point get_point(parallel::ByteReader& in);
void put_result(parallel::ByteWriter& w, const Result& r);
/// Throws std::runtime_error on a truncated message.
Result get_result(parallel::ByteReader& in);

}  // namespace tmdopt::optim
