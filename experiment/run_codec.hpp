#pragma once
// A finished campaign run as bytes, for the trip from the rank that ran it to rank 0
// (optim/distributed_jobs.hpp): its summary, its history and its JSON record (CBOR, which keeps every
// double, inf and NaN included). Every field goes through exactly: decode(encode(r)) == r.

#include <string>

#include <nlohmann/json.hpp>

#include "experiment/run_history.hpp"
#include "optim/campaign.hpp"

namespace tmdopt::experiment {

struct FinishedRun {
  optim::RunSummary summary;
  RunHistory history;
  nlohmann::json record;  ///< the run file's content (null when the campaign keeps no run files)
};

std::string encode_run(const FinishedRun& run);
/// Throws std::runtime_error on a truncated or malformed message.
FinishedRun decode_run(const std::string& bytes);

}  // namespace tmdopt::experiment
