// Resume and graceful stop through the built binary (issue 12, items 2 and 3): a small suite and a tiny
// study are killed (SIGKILL) at 10 seeded moments each and resumed with --resume; every output must equal
// the uninterrupted run's on the deterministic fields (wall-clock fields and provenance aside). Also:
// another configuration's folder is refused naming the difference, SIGTERM ends a suite with the exact
// resume command and a consistent journal, and a second process on a folder in use is refused.
#include "app/cli_runner.hpp"
#include "common/mini_study.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

namespace tmdopt::app {
namespace {

using Clock = std::chrono::steady_clock;

/// The keys that are wall-clock or process facts, not results.
const std::set<std::string> kVolatileKeys = {"provenance", "wall_time_s", "elapsed_s", "timing_s", "threads"};

nlohmann::json strip(const nlohmann::json& j) {
  if (j.is_object()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& [k, v] : j.items())
      if (!kVolatileKeys.count(k)) o[k] = strip(v);
    return o;
  }
  if (j.is_array()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& v : j) a.push_back(strip(v));
    return a;
  }
  return j;
}

/// A Markdown file without its wall-clock parts: the "wall (s)" column of every table, and the sentence
/// with the whole run's wall time.
std::string strip_markdown(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  long wall_column = -1;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      wall_column = -1;
      out += std::regex_replace(line, std::regex("Wall time of the whole study: .*"), "") + "\n";
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream cs(line);
    std::string cell;
    while (std::getline(cs, cell, '|')) cells.push_back(cell);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (cells[i] == " wall (s) ") wall_column = static_cast<long>(i);
    if (wall_column >= 0 && static_cast<std::size_t>(wall_column) < cells.size()) cells[wall_column] = "";
    for (const auto& c : cells) out += c + "|";
    out += "\n";
  }
  return out;
}

/// Every result file of `reference` (JSON, CSV, Markdown; the journal, manifest, lock and PNGs aside)
/// against the same file in `dir`. Returns the differing files.
std::vector<std::string> differing_outputs(const fs::path& reference, const fs::path& dir) {
  std::vector<std::string> bad;
  std::size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(reference)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    if (name.rfind("journal.sqlite", 0) == 0 || name == "manifest.json" || name == ".tmdopt.lock" ||
        ext == ".png")
      continue;
    const fs::path rel = fs::relative(e.path(), reference);
    const fs::path other = dir / rel;
    ++compared;
    if (!fs::exists(other)) {
      bad.push_back(rel.string() + " (missing)");
      continue;
    }
    const std::string a = read_text(e.path()), b = read_text(other);
    bool same = false;
    if (ext == ".json")
      same = strip(nlohmann::json::parse(a)) == strip(nlohmann::json::parse(b));
    else if (ext == ".md")
      same = strip_markdown(a) == strip_markdown(b);
    else
      same = a == b;
    if (!same) bad.push_back(rel.string());
  }
  if (compared < 5) bad.push_back("only " + std::to_string(compared) + " files compared");
  return bad;
}

void copy_outputs(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
}

/// Starts the built tmdopt with `args` (its output to files in `dir`); returns its pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string out = (dir / "spawned_out.txt").string(), err = (dir / "spawned_err.txt").string();
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
    std::vector<char*> argv{const_cast<char*>(TMDOPT_CLI_PATH)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(TMDOPT_CLI_PATH, argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

bool wait_until(const std::function<bool()>& ready, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class Resume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = scratch_dir() / "resume";
    fs::create_directories(root_);
    case_ = write_config("resume_mini_case.json", test_tools::mini_case(shipped("cases", "hongqi")));
  }

  /// A campaign of 3 optimisers × `seeds` seeds on the small vbtmd case, budget 15 (~10 ms per evaluation).
  static std::string write_campaign(const std::string& name, int seeds, int budget) {
    nlohmann::json s = nlohmann::json::array();
    for (int k = 1; k <= seeds; ++k) s.push_back(k);
    const nlohmann::json campaign = {{"name", name},
                                     {"optimizers", {"random", "ps", "nlopt_bobyqa"}},
                                     {"problems", {"vbtmd:case=" + case_ + ",tmds=1"}},
                                     {"seeds", s},
                                     {"budget", {{"max_evaluations", budget}}},
                                     {"target", {{"absolute", 0.0}}},
                                     {"out", (root_ / (name + "_out")).string()}};
    return write_config(name + ".json", campaign);
  }

  /// The miniature study of test_study_run.cpp (tests/common/mini_study.hpp): ~1 s.
  static std::string write_study() { return write_config("mini_study.json", test_tools::mini_study(case_)); }

  /// Runs `args` uninterrupted into `out` (copied to `reference`), then 10 times: the same with
  /// --overwrite, SIGKILL after a seeded fraction of the uninterrupted wall time, and --resume on one
  /// thread; every output must equal the reference's.
  static void kill_and_resume(std::vector<std::string> args, const fs::path& out, std::uint64_t seed) {
    const fs::path reference = root_ / (out.filename().string() + "_reference");
    std::vector<std::string> first = args;
    first.insert(first.end(), {"--threads", "2"});
    const auto t0 = Clock::now();
    const CliRun r = run_tmdopt(first);
    const double full_s = seconds_since(t0);
    ASSERT_EQ(r.exit_code, 0) << describe(first, r);
    copy_outputs(out, reference);
    std::vector<std::string> again = first, resume = args;
    again.push_back("--overwrite");
    resume.insert(resume.end(), {"--threads", "1", "--resume"});
    std::mt19937_64 rng(seed);
    int mid_run = 0;
    for (int i = 0; i < 10; ++i) {
      const double delay_s = std::uniform_real_distribution<double>(0.0, 1.0)(rng) * full_s;
      const pid_t pid = spawn(again, scratch_dir());
      std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
      ::kill(pid, SIGKILL);
      const int status = wait_for(pid);
      const bool killed = WIFSIGNALED(status);
      const CliRun resumed = run_tmdopt(resume);
      ASSERT_EQ(resumed.exit_code, 0) << "kill " << i << " after " << delay_s << " s\n"
                                      << describe(resume, resumed);
      if (killed && resumed.err.find("resuming from") != std::string::npos &&
          resumed.err.find(": 0 finished runs to restore, 0 recorded") == std::string::npos)
        ++mid_run;
      const auto bad = differing_outputs(reference, out);
      EXPECT_TRUE(bad.empty()) << "kill " << i << " after " << delay_s << " s of " << full_s
                               << " s: differs: " << ::testing::PrintToString(bad) << "\n"
                               << resumed.err;
    }
    // How many kills found work in the journal (timing: printed, not asserted).
    std::cout << out.filename().string() << ": " << mid_run << " of 10 kills left a partial journal (run "
              << full_s << " s)\n";
  }

  static inline fs::path root_;
  static inline std::string case_;
};

TEST_F(Resume, KilledSuiteResumesToTheUninterruptedOutputs) {
  const std::string campaign = write_campaign("kill_suite", 2, 15);
  kill_and_resume({"suite", campaign, "--no-plots"}, root_ / "kill_suite_out", 20261217);
}

TEST_F(Resume, KilledStudyResumesToTheUninterruptedOutputs) {
  const std::string study = write_study();
  const fs::path out = root_ / "kill_study_out";
  kill_and_resume({"study", "--config", study, "--out", out.string(), "--no-plots"}, out, 12);
}

TEST_F(Resume, AnotherConfigurationIsRefusedNamingTheDifference) {
  const std::string a = write_campaign("other_config", 1, 15);
  const CliRun first = run_tmdopt({"suite", a, "--no-plots"});
  ASSERT_EQ(first.exit_code, 0) << describe({"suite", a}, first);
  const std::string b = write_campaign("other_config", 1, 16);  // same folder, budget 16
  const CliRun r = run_tmdopt({"suite", b, "--no-plots", "--resume"});
  EXPECT_EQ(r.exit_code, 2) << describe({"suite", b, "--resume"}, r);
  EXPECT_NE(r.err.find("/budget/max_evaluations: 15 → 16"), std::string::npos) << r.err;
  expect_error({"suite", b, "--resume", "--overwrite"}, {"--resume and --overwrite exclude each other"});
}

TEST_F(Resume, SigtermStopsWithTheResumeCommandAndAConsistentJournal) {
  const std::string campaign = write_campaign("sigterm", 8, 15);
  const fs::path out = root_ / "sigterm_out";
  const CliRun full = run_tmdopt({"suite", campaign, "--no-plots"});
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const fs::path reference = root_ / "sigterm_reference";
  copy_outputs(out, reference);
  const pid_t pid = spawn({"suite", campaign, "--no-plots", "--overwrite", "--threads", "2"}, scratch_dir());
  // Signal once the first run has finished (its file is written before it is journaled as finished).
  const bool started = wait_until(
      [&] {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(out / "runs", ec))
          if (fs::last_write_time(e.path(), ec) > fs::last_write_time(reference / "summary.json", ec))
            return true;
        return false;
      },
      60);
  ::kill(pid, SIGTERM);
  const int status = wait_for(pid);
  ASSERT_TRUE(started);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const std::string err = read_text(scratch_dir() / "spawned_err.txt");
  const std::string line =
      std::string(TMDOPT_CLI_PATH) + " suite " + campaign + " --no-plots --threads 2 --resume";
  EXPECT_NE(err.find("stopped by SIGTERM"), std::string::npos) << err;
  ASSERT_NE(err.find("resume with:\n  " + line + "\n"), std::string::npos) << err;
  // The journal's finished runs are exactly the run files written (each written before it is journaled).
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(out / "runs"))
    files += fs::last_write_time(e.path()) > fs::last_write_time(reference / "summary.json");
  const int rc = std::system((line + " >" + shell_quote((scratch_dir() / "r_out.txt").string()) + " 2>" +
                              shell_quote((scratch_dir() / "r_err.txt").string()))
                                 .c_str());
  const std::string resumed = read_text(scratch_dir() / "r_err.txt");
  ASSERT_EQ(rc, 0) << resumed;
  EXPECT_NE(resumed.find(": " + std::to_string(files) + " finished runs to restore"), std::string::npos)
      << files << " run files\n"
      << resumed;
  EXPECT_LT(files, 24u);  // the stop came before the end
  const auto bad = differing_outputs(reference, out);
  EXPECT_TRUE(bad.empty()) << ::testing::PrintToString(bad);
}

TEST_F(Resume, SecondProcessOnAFolderInUseIsRefused) {
  const std::string campaign = write_campaign("two_processes", 8, 15);
  const fs::path out = root_ / "two_processes_out";
  const pid_t pid = spawn({"suite", campaign, "--no-plots"}, scratch_dir());
  ASSERT_TRUE(wait_until([&] { return fs::exists(out / "journal.sqlite"); }, 60));
  for (const std::vector<std::string>& args : {std::vector<std::string>{"suite", campaign, "--no-plots"},
                                               {"suite", campaign, "--no-plots", "--resume"}}) {
    const CliRun second = run_tmdopt(args);
    EXPECT_EQ(second.exit_code, 2) << describe(args, second);
    EXPECT_NE(second.err.find("is in use by another tmdopt run (pid " + std::to_string(pid) + ")"),
              std::string::npos)
        << second.err;
  }
  ::kill(pid, SIGKILL);
  wait_for(pid);
  // The folder of the killed run is not silently restarted: --resume or --overwrite.
  const CliRun plain = run_tmdopt({"suite", campaign, "--no-plots"});
  EXPECT_EQ(plain.exit_code, 2) << plain.err;
  EXPECT_NE(plain.err.find("holds an interrupted 'suite' run"), std::string::npos) << plain.err;
  EXPECT_EQ(run_tmdopt({"suite", campaign, "--no-plots", "--resume"}).exit_code, 0);
}

}  // namespace
}  // namespace tmdopt::app
