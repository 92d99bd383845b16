#pragma once
// The journal's blobs as bytes: base/byte_buffer.hpp's writer and reader, with a read past the end thrown
// as a JournalError that names what was being read ("journal: truncated run result (123 bytes)").

#include <string>

#include "base/byte_buffer.hpp"
#include "journal/sqlite_db.hpp"

namespace tmdopt::journal {

using base::ByteWriter;

class ByteReader : public base::ByteReader {
 public:
  /// `what` names the blob in the error (a string literal: the reader keeps the pointer).
  ByteReader(const std::string& bytes, const char* what) : base::ByteReader(bytes, &truncated, what) {}

 private:
  [[noreturn]] static void truncated(const base::ShortRead& s) {
    throw JournalError(std::string("journal: truncated ") + s.what + " (" + std::to_string(s.size) +
                       " bytes)");
  }
};

}  // namespace tmdopt::journal
