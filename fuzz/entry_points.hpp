#pragma once
// The parsers of outside input, as fuzz entry points: each takes arbitrary bytes, hands them to one parser
// and accepts only the project's own errors (ConfigError, InvalidOption, InvalidInput, JsonTextError —
// each a clear "tmdopt: error: ..." with exit 2; fuzz/expect_clean.hpp). Anything else escaping (a bare
// std::invalid_argument from std::stoi, a nlohmann type_error, std::bad_alloc, a crash, undefined
// behaviour, a leak) is a defect, found by the libFuzzer harnesses (fuzz/harness/, preset "fuzz",
// scripts/fuzz.sh) and kept as a regression input in fuzz/regressions/<target>/, which
// tests/fuzz/test_fuzz_regressions.cpp replays in every build.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tmdopt::fuzz {

struct FuzzTarget {
  const char* name;  ///< also the fuzzer's name (fuzz_<name>) and its folders under fuzz/
  void (*run)(const std::uint8_t* data, std::size_t size);
  const char* what;  ///< the parser it exercises
};

/// Every entry point, in a fixed order.
const std::vector<FuzzTarget>& fuzz_targets();
/// The entry point called `name`, or nullptr.
const FuzzTarget* find_fuzz_target(const std::string& name);

}  // namespace tmdopt::fuzz
