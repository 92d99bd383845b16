// What an output path may be (optim/json_io.hpp), who owns an output folder (optim/output_dir.hpp) and how
// a helper program ends (optim/child_process.hpp). Main renamed over whatever sat at --out (as root,
// /dev/null became a regular file), let two runs share a folder, and lost Ctrl-C during plotting.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/expect_error.hpp"
#include "optim/child_process.hpp"
#include "optim/json_io.hpp"
#include "optim/output_dir.hpp"

namespace tmdopt::optim {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("tmdopt_output_safety_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

using test_tools::error_of;

TEST(OutputTarget, RefusesEverythingButARegularFile) {
  EXPECT_NE(error_of([] { write_text_atomic("/dev/null", "x"); }).find("a character device"),
            std::string::npos);
  EXPECT_NE(error_of([] { ensure_writable("/dev/full"); }).find("a character device"), std::string::npos);
  EXPECT_NE(error_of([] { write_text_atomic(scratch().string(), "x"); }).find("a directory"),
            std::string::npos);
  const fs::path fifo = scratch() / "fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { write_text_atomic(fifo.string(), "x"); }).find("a FIFO"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputTarget, WritesThroughASymlinkAndKeepsTheFileMode) {
  const fs::path target = scratch() / "t.json", link = scratch() / "l.json";
  fs::remove(link);
  std::ofstream(target) << "old";
  ::chmod(target.c_str(), 0640);
  fs::create_symlink(target, link);
  EXPECT_EQ(resolve_output_target(link.string()), fs::canonical(target).string());
  write_text_atomic(link.string(), "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read(target), "new");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  const fs::path dangling = scratch() / "d.json";
  fs::remove(dangling);
  fs::create_symlink(scratch() / "nowhere" / "x", dangling);
  EXPECT_NE(error_of([&] { write_text_atomic(dangling.string(), "x"); }).find("dangling"), std::string::npos);
  for (const auto& e : fs::directory_iterator(scratch()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(OutputDir, OneRunAtATimeAndOneConfigurationPerFolder) {
  const fs::path dir = scratch() / "owned";
  fs::remove_all(dir);
  const nlohmann::json a = {{"budget", 10}}, b = {{"budget", 20}};
  {
    OutputDir first = OutputDir::claim(dir.string(), "suite", a, false);
    EXPECT_EQ(first.previous(), OutputDir::Previous::kNone);
    // The lock is per open file: a second claim, even from this process, is refused while it lives.
    const std::string e = error_of([&] { (void)OutputDir::claim(dir.string(), "suite", a, false); });
    EXPECT_NE(e.find("in use by another tmdopt run (pid " + std::to_string(::getpid())), std::string::npos)
        << e;
    first.finish({{"failed_evaluations", 0}});
  }
  const nlohmann::json m = nlohmann::json::parse(read(dir / "manifest.json"));
  EXPECT_EQ(m["state"], "complete");
  EXPECT_EQ(m["config_hash"], config_hash(a));
  EXPECT_EQ(OutputDir::claim(dir.string(), "suite", a, false).previous(), OutputDir::Previous::kSameConfig);
  const std::string e = error_of([&] { (void)OutputDir::claim(dir.string(), "suite", b, false); });
  EXPECT_NE(e.find(config_hash(a)), std::string::npos) << e;
  EXPECT_NE(e.find("--overwrite"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { (void)OutputDir::claim(dir.string(), "study", a, false); }),
            "(no error)");  // another command
  EXPECT_EQ(OutputDir::claim(dir.string(), "suite", b, true).previous(), OutputDir::Previous::kReplaced);
  EXPECT_EQ(nlohmann::json::parse(read(dir / "manifest.json"))["config_hash"], config_hash(b));
}

// A writer killed between its temp file and the rename leaves ".NAME.tmp-XXXXXX" behind (json_io.cpp);
// claiming the folder removes those, at any depth, and nothing else.
TEST(OutputDir, ClaimRemovesTheTempFilesOfAKilledWriter) {
  const fs::path dir = scratch() / "stale_temps";
  fs::remove_all(dir);
  fs::create_directories(dir / "runs" / "deep");
  const std::vector<fs::path> stale = {dir / ".summary.json.tmp-Ab3dE9", dir / "runs" / ".r1.json.tmp-kKu73C",
                                       dir / "runs" / "deep" / ".x.csv.tmp-000000"};
  const std::vector<fs::path> kept = {dir / "runs" / "r1.json", dir / ".hidden", dir / ".a.tmp-short",
                                      dir / "runs" / "x.json.tmp-Ab3dE9", dir / ".b.tmp-Ab3dE9x"};
  for (const auto& p : stale) std::ofstream(p) << "{";
  for (const auto& p : kept) std::ofstream(p) << "{}";
  { OutputDir d = OutputDir::claim(dir.string(), "suite", {{"k", 1}}, false); }
  for (const auto& p : stale) EXPECT_FALSE(fs::exists(p)) << p;
  for (const auto& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
}

TEST(OutputDir, TheHashIsFnv1aOfTheCanonicalDump) {
  // FNV-1a 64 of the 7 bytes {"a":1}, computed independently (Python, the published algorithm).
  EXPECT_EQ(config_hash({{"a", 1}}), "9c3e82dd6fcae8b1");
  EXPECT_EQ(config_hash(nlohmann::json::object()), config_hash(nlohmann::json::parse("{}")));
  EXPECT_EQ(config_hash({{"a", 1}, {"b", 2}}), config_hash(nlohmann::json::parse(R"({"b": 2, "a": 1})")));
  EXPECT_NE(config_hash({{"a", 1}}), config_hash({{"a", 2}}));
}

TEST(ChildProcess, ReportsHowTheChildEnded) {
  EXPECT_TRUE(run_child({"/bin/true"}).ok());
  const ChildOutcome f = run_child({"/bin/sh", "-c", "exit 3"});
  EXPECT_EQ(f.exit_code, 3);
  EXPECT_EQ(f.describe(), "exited with 3");
  EXPECT_TRUE(run_child({"/no/such/program"}, true).exec_failed);
  const ChildOutcome k = run_child({"/bin/sh", "-c", "kill -KILL $$"});
  EXPECT_EQ(k.signal, 9);
  // Interrupted by the user: the run must stop, not carry on as if plotting had merely failed.
  EXPECT_THROW(run_child({"/bin/sh", "-c", "kill -INT $$"}), std::runtime_error);
  EXPECT_THROW(run_child({"/bin/sh", "-c", "kill -TERM $$"}), std::runtime_error);
}

}  // namespace
}  // namespace tmdopt::optim
