#pragma once
// Bytes for the communicator: a writer that appends trivially copyable values and strings, and a reader
// that takes them back in the same order (same machine type on every rank: one build runs everywhere).
// A read past the end throws, so a malformed message is an error, not garbage.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace tmdopt::parallel {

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
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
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
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (n > bytes_.size() - at_)
      throw std::runtime_error("parallel: message of " + std::to_string(bytes_.size()) + " bytes ends at " +
                               std::to_string(at_) + ", " + std::to_string(n) + " more expected");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace tmdopt::parallel
