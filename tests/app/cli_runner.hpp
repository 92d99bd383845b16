#pragma once
// Running the built tmdopt from a test: its exit code, stdout and stderr, a scratch directory per test
// process, and the error-convention check ("tmdopt: error: ..." once on stderr, exit 2, the fragments
// named). Shared by test_cli.cpp (the convention) and test_hostile.cpp (the hostile-input table).
// The binary's path comes from CMake: TMDOPT_CLI_PATH; shipped configs from TMDOPT_CONFIG_DIR.
// The helpers are inline: each includer uses only some of them, and an unused inline function is no
// -Wunused-function warning (test_evaluate.cpp uses neither shipped nor write_config).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/cli_run.hpp"

namespace tmdopt::app {
namespace {

namespace fs = std::filesystem;

using testing_tools::CliRun;
using testing_tools::read_text;
using testing_tools::shell_quote;

inline fs::path scratch_path() {
  return fs::temp_directory_path() / ("tmdopt_test_cli_" + std::to_string(::getpid()));
}

/// The scratch directory of this test process (created on first use, removed when the tests end).
inline fs::path scratch_dir() {
  const fs::path d = scratch_path();
  fs::create_directories(d);
  return d;
}

class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch_path()); }
};
[[maybe_unused]] ::testing::Environment* const kRemoveScratch =
    ::testing::AddGlobalTestEnvironment(new RemoveScratch);

/// Runs the built tmdopt with `args` (each passed as one word) and captures its exit code and output.
inline CliRun run_tmdopt(const std::vector<std::string>& args) {
  return testing_tools::run_cli(TMDOPT_CLI_PATH, args, scratch_dir());
}

inline std::string describe(const std::vector<std::string>& args, const CliRun& r) {
  std::string s = "tmdopt";
  for (const auto& a : args) s += " " + a;
  return s + "\n  exit " + std::to_string(r.exit_code) + "\n  stdout: " + r.out + "\n  stderr: " + r.err;
}

/// An --out path that the commands under test must never write (they stop at the parse error).
inline std::string never_written() {
  return (scratch_dir() / "never_written.json").string();
}

/// Expects exit code 2, exactly one "tmdopt: error: " line on stderr, holding every fragment.
inline void expect_error(const std::vector<std::string>& args, const std::vector<std::string>& fragments) {
  const CliRun r = run_tmdopt(args);
  EXPECT_EQ(r.exit_code, 2) << describe(args, r);
  EXPECT_EQ(r.err.rfind("tmdopt: error: ", 0), 0u) << describe(args, r);
  EXPECT_EQ(r.err.find("tmdopt: error: ", 1), std::string::npos) << "one error line\n" << describe(args, r);
  for (const auto& f : fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << f << "\n" << describe(args, r);
  EXPECT_FALSE(fs::exists(never_written())) << "nothing runs after an error\n" << describe(args, r);
}

/// A shipped config (comments allowed, as the config reader allows them).
inline nlohmann::json shipped(const std::string& kind, const std::string& name) {
  std::ifstream in(fs::path(TMDOPT_CONFIG_DIR) / kind / (name + ".json"));
  return nlohmann::json::parse(in, nullptr, true, /*ignore_comments=*/true);
}

/// Writes `j` to the scratch directory as `name` and returns its path.
inline std::string write_config(const std::string& name, const nlohmann::json& j) {
  const fs::path p = scratch_dir() / name;
  std::ofstream(p) << j.dump(2);
  return p.string();
}

}  // namespace
}  // namespace tmdopt::app
