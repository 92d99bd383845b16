#include "experiment/run_codec.hpp"

#include <stdexcept>

#include "optim/result_codec.hpp"
#include "parallel/bytes.hpp"

namespace tmdopt::experiment {

namespace {
using parallel::ByteReader;
using parallel::ByteWriter;

template <class T>
void put_optional(ByteWriter& w, const std::optional<T>& v) {
  w.put<std::uint8_t>(v ? 1 : 0);
  w.put<T>(v ? *v : T{});
}
template <class T>
std::optional<T> get_optional(ByteReader& in) {
  const bool has = in.get<std::uint8_t>() != 0;
  const T v = in.get<T>();
  return has ? std::optional<T>(v) : std::nullopt;
}
}  // namespace

std::string encode_run(const FinishedRun& run) {
  ByteWriter w;
  const optim::RunSummary& s = run.summary;
  w.put_string(s.problem);
  w.put_string(s.optimizer);
  w.put(s.seed);
  w.put(s.best_f);
  w.put(s.evaluations);
  w.put(s.unique_evaluations);
  w.put(s.failed_evaluations);
  w.put_string(s.termination);
  w.put(s.wall_time_s);
  w.put(s.target_f);
  put_optional(w, s.evaluations_to_target);
  w.put_string(s.file);
  w.put(s.trace_hash);
  const RunHistory& h = run.history;
  w.put_string(h.optimizer);
  w.put_string(h.suite);
  w.put_string(h.function);
  w.put(h.function_id);
  w.put<std::uint64_t>(h.dimension);
  w.put(h.instance);
  w.put(h.seed);
  put_optional(w, h.f_opt);
  w.put(h.evaluations);
  w.put(h.budget);
  w.put(h.best_f);
  w.put<std::uint64_t>(h.steps.size());
  for (const Step& st : h.steps) w.put(st);
  w.put<std::uint64_t>(h.samples.size());
  for (const Sample& sa : h.samples) w.put(sa);
  optim::put_json_cbor(w, run.record);
  return w.take();
}

FinishedRun decode_run(const std::string& bytes) {
  ByteReader in(bytes);
  FinishedRun run;
  optim::RunSummary& s = run.summary;
  s.problem = in.get_string();
  s.optimizer = in.get_string();
  s.seed = in.get<std::uint64_t>();
  s.best_f = in.get<double>();
  s.evaluations = in.get<std::uint64_t>();
  s.unique_evaluations = in.get<std::uint64_t>();
  s.failed_evaluations = in.get<std::uint64_t>();
  s.termination = in.get_string();
  s.wall_time_s = in.get<double>();
  s.target_f = in.get<double>();
  s.evaluations_to_target = get_optional<std::uint64_t>(in);
  s.file = in.get_string();
  s.trace_hash = in.get<std::uint64_t>();
  RunHistory& h = run.history;
  h.optimizer = in.get_string();
  h.suite = in.get_string();
  h.function = in.get_string();
  h.function_id = in.get<int>();
  h.dimension = static_cast<std::size_t>(in.get<std::uint64_t>());
  h.instance = in.get<std::uint64_t>();
  h.seed = in.get<std::uint64_t>();
  h.f_opt = get_optional<double>(in);
  h.evaluations = in.get<std::uint64_t>();
  h.budget = in.get<std::uint64_t>();
  h.best_f = in.get<double>();
  h.steps.resize(in.get<std::uint64_t>());
  for (Step& st : h.steps) st = in.get<Step>();
  h.samples.resize(in.get<std::uint64_t>());
  for (Sample& sa : h.samples) sa = in.get<Sample>();
  run.record = optim::get_json_cbor(in);
  if (!in.done()) throw std::runtime_error("experiment: a finished run's message has trailing bytes");
  return run;
}

}  // namespace tmdopt::experiment
