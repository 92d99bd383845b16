#include "study/method_run_codec.hpp"

#include <stdexcept>

#include "optim/result_codec.hpp"
#include "parallel/bytes.hpp"

namespace tmdopt::study {

using parallel::ByteReader;
using parallel::ByteWriter;

std::string encode_method_run(const MethodRun& run, const ResponseRecorder& recorder) {
  ByteWriter w;
  w.put_string(run.label);
  w.put_string(run.spec);
  w.put_string(run.figure);
  w.put(run.seed);
  optim::put_result(w, run.result);
  w.put_doubles(run.design);
  w.put(run.response);
  w.put(run.rates);
  for (const optim::TraceEntry& e : run.result.trace) {
    const auto r = recorder.recorded(e.x);
    w.put<std::uint8_t>(r ? 1 : 0);
    if (r) w.put(*r);
  }
  return w.take();
}

MethodRun decode_method_run(const std::string& bytes, const ResponseRecorder& recorder) {
  ByteReader in(bytes);
  MethodRun run;
  run.label = in.get_string();
  run.spec = in.get_string();
  run.figure = in.get_string();
  run.seed = in.get<std::uint64_t>();
  run.result = optim::get_result(in);
  run.design = in.get_doubles();
  run.response = in.get<problems::PeakResponse>();
  run.rates = in.get<DampingRates>();
  for (const optim::TraceEntry& e : run.result.trace)
    if (in.get<std::uint8_t>() != 0) recorder.remember(e.x, in.get<problems::PeakResponse>());
  if (!in.done()) throw std::runtime_error("study: a finished run's message has trailing bytes");
  return run;
}

}  // namespace tmdopt::study
