#include "optim/result_codec.hpp"

#include <algorithm>

namespace tmdopt::optim {

using base::ByteReader;
using base::ByteWriter;

void put_json_cbor(ByteWriter& w, const nlohmann::json& j) {
  const std::vector<std::uint8_t> cbor =
      j.is_null() ? std::vector<std::uint8_t>{} : nlohmann::json::to_cbor(j);
  w.put_string(std::string(cbor.begin(), cbor.end()));
}

nlohmann::json get_json_cbor(ByteReader& in) {
  const std::string cbor = in.get_string();
  return cbor.empty() ? nlohmann::json() : nlohmann::json::from_cbor(cbor.begin(), cbor.end());
}

void put_result(ByteWriter& w, const Result& r) {
  w.put_string(r.optimizer);
  w.put_string(r.problem);
  w.put_doubles(r.best_x);
  w.put(r.best_f);
  w.put(r.evaluations);
  w.put(r.unique_evaluations);
  w.put(r.failed_evaluations);
  w.put(r.iterations);
  w.put(r.termination);
  w.put_string(r.message);
  w.put(r.wall_time_s);
  w.put(r.seed);
  w.put<std::uint64_t>(r.trace.size());
  for (const TraceEntry& e : r.trace) {
    w.put(e.index);
    w.put_doubles(e.x);
    w.put(e.f);
    w.put(e.best_f);
    w.put(e.elapsed_s);
    w.put(e.status);
    w.put(e.cached);
    w.put_string(e.error);
  }
  put_json_cbor(w, r.details);
}

Result get_result(ByteReader& in) {
  Result r;
  r.optimizer = in.get_string();
  r.problem = in.get_string();
  r.best_x = in.get_doubles();
  r.best_f = in.get<double>();
  r.evaluations = in.get<std::uint64_t>();
  r.unique_evaluations = in.get<std::uint64_t>();
  r.failed_evaluations = in.get<std::uint64_t>();
  r.iterations = in.get<std::uint64_t>();
  r.termination = in.get<Termination>();
  r.message = in.get_string();
  r.wall_time_s = in.get<double>();
  r.seed = in.get<std::uint64_t>();
  const auto n = in.get<std::uint64_t>();
  // The smallest entry (no coordinates, no error text): no reserve beyond what the bytes can hold, so a
  // bad count is a short read, not a huge allocation.
  constexpr std::size_t kMinEntryBytes = 3 * sizeof(std::uint64_t) /* index, x and error lengths */ +
                                         3 * sizeof(double) + sizeof(EvalStatus) + sizeof(std::uint8_t);
  r.trace.reserve(std::min<std::uint64_t>(n, in.remaining() / kMinEntryBytes));
  for (std::uint64_t k = 0; k < n; ++k) {
    TraceEntry e;
    e.index = in.get<std::uint64_t>();
    e.x = in.get_doubles();
    e.f = in.get<double>();
    e.best_f = in.get<double>();
    e.elapsed_s = in.get<double>();
    e.status = in.get<EvalStatus>();
    e.cached = in.get<std::uint8_t>() != 0;  // written as a bool's one byte; any other byte is no bool
    e.error = in.get_string();
    r.trace.push_back(std::move(e));
  }
  r.details = get_json_cbor(in);
  return r;
}

}  // namespace tmdopt::optim
