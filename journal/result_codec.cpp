#include "journal/result_codec.hpp"

#include <algorithm>

#include "journal/byte_stream.hpp"

namespace tmdopt::journal {

namespace {
constexpr std::uint32_t kFormat = 0x52455331;  // "RES1"
}

std::string encode_result(const optim::Result& r) {
  ByteWriter w;
  w.put(kFormat);
  w.put_string(r.optimizer);
  w.put_string(r.problem);
  w.put_doubles(r.best_x);
  w.put(r.best_f);
  w.put(r.evaluations);
  w.put(r.unique_evaluations);
  w.put(r.failed_evaluations);
  w.put(r.iterations);
  w.put(static_cast<std::int32_t>(r.termination));
  w.put_string(r.message);
  w.put(r.wall_time_s);
  w.put(r.seed);
  w.put_string(r.details.dump());
  w.put<std::uint64_t>(r.trace.size());
  for (const optim::TraceEntry& e : r.trace) {
    w.put(e.index);
    w.put_doubles(e.x);
    w.put(e.f);
    w.put(e.best_f);
    w.put(e.elapsed_s);
    w.put(static_cast<std::uint8_t>(e.status));
    w.put(static_cast<std::uint8_t>(e.cached));
    w.put_string(e.error);
  }
  return w.take();
}

optim::Result decode_result(const std::string& bytes) {
  ByteReader in(bytes, "run result");
  if (in.get<std::uint32_t>() != kFormat)
    throw JournalError("journal: a run result in an unknown format (written by another tmdopt version)");
  optim::Result r;
  r.optimizer = in.get_string();
  r.problem = in.get_string();
  r.best_x = in.get_doubles();
  r.best_f = in.get<double>();
  r.evaluations = in.get<std::uint64_t>();
  r.unique_evaluations = in.get<std::uint64_t>();
  r.failed_evaluations = in.get<std::uint64_t>();
  r.iterations = in.get<std::uint64_t>();
  r.termination = static_cast<optim::Termination>(in.get<std::int32_t>());
  r.message = in.get_string();
  r.wall_time_s = in.get<double>();
  r.seed = in.get<std::uint64_t>();
  r.details = nlohmann::json::parse(in.get_string());
  const auto n = in.get<std::uint64_t>();
  r.trace.reserve(std::min<std::uint64_t>(n, bytes.size() / 48));  // no huge reserve from bad bytes
  for (std::uint64_t k = 0; k < n; ++k) {
    optim::TraceEntry e;
    e.index = in.get<std::uint64_t>();
    e.x = in.get_doubles();
    e.f = in.get<double>();
    e.best_f = in.get<double>();
    e.elapsed_s = in.get<double>();
    e.status = static_cast<optim::EvalStatus>(in.get<std::uint8_t>());
    e.cached = in.get<std::uint8_t>() != 0;
    e.error = in.get_string();
    r.trace.push_back(std::move(e));
  }
  if (!in.done()) throw JournalError("journal: a run result with trailing bytes");
  return r;
}

}  // namespace tmdopt::journal
