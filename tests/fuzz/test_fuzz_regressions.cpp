// Every input the fuzzers keep (fuzz/regressions/<target>/: the crashes found and fixed), every seed
// (fuzz/seeds/<target>/) and every shipped config goes through its fuzz entry point in the ordinary build:
// only the project's own errors may come out (the entry points swallow std::invalid_argument), so a
// regression of a fixed crash fails here without libFuzzer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/entry_points.hpp"

namespace tmdopt::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t replay(const FuzzTarget& t, const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::vector<std::uint8_t> data = bytes_of(e.path());
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(t.run(data.data(), data.size()));
    ++n;
  }
  return n;
}

TEST(FuzzRegressions, EveryKeptInputAndSeedParsesOrFailsCleanly) {
  const fs::path root(TMDOPT_SOURCE_DIR);
  std::size_t total = 0;
  for (const FuzzTarget& t : fuzz_targets()) {
    total += replay(t, root / "fuzz" / "regressions" / t.name);
    total += replay(t, root / "fuzz" / "seeds" / t.name);
  }
  // The shipped configs are valid inputs of their parsers.
  for (const auto& [target, kind] :
       std::vector<std::pair<std::string, std::string>>{{"case_config", "cases"},
                                                        {"bridge_config", "bridges"},
                                                        {"vehicle_config", "vehicles"},
                                                        {"campaign", "campaigns"},
                                                        {"study_config", "studies"},
                                                        {"json_text", "cases"}})
    total += replay(*find_fuzz_target(target), root / "configs" / kind);
  EXPECT_GE(total, 45u);  // the seeds alone are 37 files, the shipped configs 12
}

TEST(FuzzRegressions, EveryTargetIsNamedAndFound) {
  ASSERT_EQ(fuzz_targets().size(), 16u);
  for (const FuzzTarget& t : fuzz_targets()) EXPECT_EQ(find_fuzz_target(t.name), &t);
  EXPECT_EQ(find_fuzz_target("no_such_target"), nullptr);
}

}  // namespace
}  // namespace tmdopt::fuzz
