#include "journal/result_codec.hpp"

#include <nlohmann/json.hpp>

#include "journal/byte_stream.hpp"
#include "optim/result_codec.hpp"

namespace tmdopt::journal {

namespace {
constexpr std::uint32_t kFormat = 0x52455331;  // "RES1"
}

std::string encode_result(const optim::Result& r) {
  ByteWriter w;
  w.put(kFormat);
  optim::put_result(w, r);
  return w.take();
}

optim::Result decode_result(const std::string& bytes) {
  ByteReader in(bytes, "run result");
  if (in.get<std::uint32_t>() != kFormat)
    throw JournalError("journal: a run result in an unknown format (written by another tmdopt version)");
  optim::Result r;
  try {
    r = optim::get_result(in);
  } catch (const nlohmann::json::exception& e) {
    throw JournalError(std::string("journal: a run result with malformed details (") + e.what() + ")");
  }
  if (!in.done()) throw JournalError("journal: a run result with trailing bytes");
  return r;
}

}  // namespace tmdopt::journal
