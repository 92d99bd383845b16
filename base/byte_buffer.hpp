#pragma once
// Plain values as bytes and back: a writer that appends trivially copyable values, strings and double
// vectors (each string and vector led by its length as a std::uint64_t), and a reader that takes them back
// in the same order. Host byte order: the bytes are read by the same build (a communicator's ranks) or on
// the machine, or at least the architecture, that wrote them (a journal's blobs).
//
// A read past the end never returns garbage: the reader calls the ShortRead handler its owner gave it,
// which throws in the owner's words (journal/byte_stream.hpp: JournalError; parallel/bytes.hpp:
// std::runtime_error). Used by journal/ and parallel/, which add only that handler.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace tmdopt::base {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  /// The length, then the doubles bit for bit (the same bytes as putting each double in turn).
  void put_doubles(const std::vector<double>& v) {
    put<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

/// Where a reader stood when a read would have passed the end: the bytes' size, the read position, the
/// bytes wanted (saturated at SIZE_MAX for an absurd length) and the owner's name for what is read.
struct ShortRead {
  std::size_t size = 0;
  std::size_t at = 0;
  std::size_t wanted = 0;
  const char* what = "";
};
/// Throws; never returns (a handler that returns ends the program rather than read past the end).
using ShortReadHandler = void (*)(const ShortRead&);

class ByteReader {
 public:
  /// Reads `bytes`, which must outlive the reader.
  ByteReader(const std::string& bytes, ShortReadHandler on_short, const char* what)
      : bytes_(bytes), on_short_(on_short), what_(what) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::vector<double> get_doubles() {
    const auto n = get<std::uint64_t>();
    constexpr std::uint64_t kMaxCount = std::numeric_limits<std::size_t>::max() / sizeof(double);
    if (n >
        (bytes_.size() - at_) / sizeof(double))  // checked before allocating: a bad length is no huge vector
      short_read(n > kMaxCount ? std::numeric_limits<std::size_t>::max() : n * sizeof(double));
    std::vector<double> v(n);
    if (n > 0)
      std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(double));  // data() may be null when empty
    at_ += n * sizeof(double);
    return v;
  }
  bool done() const { return at_ == bytes_.size(); }
  /// Bytes not read yet.
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) short_read(n);
  }
  [[noreturn]] void short_read(std::uint64_t wanted) const {
    on_short_({bytes_.size(), at_, static_cast<std::size_t>(wanted), what_});
    std::abort();
  }
  const std::string& bytes_;
  ShortReadHandler on_short_;
  const char* what_;
  std::size_t at_ = 0;
};

}  // namespace tmdopt::base
