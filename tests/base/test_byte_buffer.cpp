// base/byte_buffer.hpp, the one byte writer/reader under journal/byte_stream.hpp and parallel/bytes.hpp:
// exact round trips (every double bit for bit, empty strings and vectors), the layout (a length as 8
// bytes, then the payload), and a read past the end refused in each owner's words.

#include "base/byte_buffer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/expect_error.hpp"
#include "journal/byte_stream.hpp"
#include "parallel/bytes.hpp"

namespace tmdopt::base {
namespace {

[[noreturn]] void throw_short(const ShortRead& s) {
  throw std::out_of_range(std::string(s.what) + " size " + std::to_string(s.size) + " at " +
                          std::to_string(s.at) + " wanted " + std::to_string(s.wanted));
}

TEST(ByteBuffer, RoundTripIsExact) {
  const double nan = std::bit_cast<double>(std::uint64_t{0x7ff8000000000123});
  const std::vector<double> xs = {1.5, -0.0, std::numeric_limits<double>::infinity(), nan, 5e-324};
  ByteWriter w;
  w.put<std::int32_t>(-7);
  w.put_string("");
  w.put_string(std::string("a\0b", 3));
  w.put_doubles(xs);
  w.put_doubles({});
  w.put(true);
  const std::string bytes = w.take();
  // 4 + (8) + (8 + 3) + (8 + 5*8) + (8) + 1
  ASSERT_EQ(bytes.size(), 4u + 8u + 11u + 48u + 8u + 1u);
  ByteReader in(bytes, &throw_short, "test");
  EXPECT_EQ(in.get<std::int32_t>(), -7);
  EXPECT_EQ(in.get_string(), "");
  EXPECT_EQ(in.get_string(), std::string("a\0b", 3));
  const std::vector<double> back = in.get_doubles();
  ASSERT_EQ(back.size(), xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[i]), std::bit_cast<std::uint64_t>(xs[i])) << i;
  EXPECT_TRUE(in.get_doubles().empty());
  EXPECT_FALSE(in.done());
  EXPECT_TRUE(in.get<bool>());
  EXPECT_TRUE(in.done());
}

TEST(ByteBuffer, DoublesAreTheLengthThenEachDouble) {
  const std::vector<double> xs = {0.25, -3.0};
  ByteWriter one, each;
  one.put_doubles(xs);
  each.put<std::uint64_t>(xs.size());
  for (double x : xs) each.put(x);
  EXPECT_EQ(one.bytes(), each.bytes());
}

TEST(ByteBuffer, ReadPastTheEndCallsTheHandler) {
  ByteWriter w;
  w.put<std::uint64_t>(3);  // a string of 3 bytes, of which 1 follows
  w.put('x');
  const std::string bytes = w.take();
  EXPECT_EQ(test_tools::error_of([&] { ByteReader(bytes, &throw_short, "cut").get_string(); }),
            "cut size 9 at 8 wanted 3");
  // An absurd vector length is refused before anything is allocated, the wanted bytes saturated.
  ByteWriter huge;
  huge.put(std::numeric_limits<std::uint64_t>::max());
  const std::string hb = huge.take();
  EXPECT_EQ(test_tools::error_of([&] { ByteReader(hb, &throw_short, "huge").get_doubles(); }),
            "huge size 8 at 8 wanted " + std::to_string(SIZE_MAX));
}

TEST(ByteBuffer, OwnersSayItInTheirWords) {
  const std::string two = "ab";
  const auto journal_read = [&] { journal::ByteReader(two, "run result").get<std::uint32_t>(); };
  EXPECT_THROW(journal_read(), journal::JournalError);
  EXPECT_EQ(test_tools::error_of(journal_read), "journal: truncated run result (2 bytes)");
  const auto message_read = [&] { parallel::ByteReader(two).get<std::uint32_t>(); };
  EXPECT_THROW(message_read(), std::runtime_error);
  EXPECT_EQ(test_tools::error_of(message_read), "parallel: message of 2 bytes ends at 0, 4 more expected");
}

}  // namespace
}  // namespace tmdopt::base
