#pragma once
// Bytes for the communicator: base/byte_buffer.hpp's writer and reader (same machine type on every rank:
// one build runs everywhere), with a read past the end thrown as std::runtime_error, so a malformed
// message is an error, not garbage.

#include <stdexcept>
#include <string>

#include "base/byte_buffer.hpp"

namespace tmdopt::parallel {

using base::ByteWriter;

class ByteReader : public base::ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : base::ByteReader(bytes, &short_message, "message") {}

 private:
  [[noreturn]] static void short_message(const base::ShortRead& s) {
    throw std::runtime_error("parallel: message of " + std::to_string(s.size) + " bytes ends at " +
                             std::to_string(s.at) + ", " + std::to_string(s.wanted) + " more expected");
  }
};

}  // namespace tmdopt::parallel
