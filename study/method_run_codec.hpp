#pragma once
// A finished MethodRun as bytes, for the trip from the rank that ran it to rank 0 (the study's tables
// spread over the ranks of an MPI job, optim/distributed_jobs.hpp). With the run go the responses its
// recorder remembered at each point of its trace, so that rank 0's recorder can draw the acceleration
// along the path (Figs 19, 21, 24) exactly as if it had run it.

#include <string>

#include "study/method_run.hpp"
#include "study/response_recorder.hpp"

namespace tmdopt::study {

std::string encode_method_run(const MethodRun& run, const ResponseRecorder& recorder);
/// The run; the recorded responses go into `recorder` (ResponseRecorder::remember).
MethodRun decode_method_run(const std::string& bytes, const ResponseRecorder& recorder);

}  // namespace tmdopt::study
