// Hostile but fair input, run against the built tmdopt (issue 13): a table of bad inputs, each with the
// exit code it must give and the fragments (the field, the value, what to change) its message must name;
// then the cases that need a look at the file system afterwards (devices and links at --out, the output
// folder's lock and manifest, signals). Every case here was reproduced on the main of 17 Dec 2026, where
// it crashed, destroyed a file, ran out of memory or passed silently.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>

#include <chrono>
#include <functional>
#include <thread>

#include "app/cli_runner.hpp"

namespace tmdopt::app {
namespace {

nlohmann::json hongqi_bridge() {
  return shipped("bridges", "hongqi");
}

/// The reference case with `edit` applied, written to the scratch folder.
std::string case_file(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = shipped("cases", "hongqi");
  edit(j);
  return write_config(name, j);
}

std::string bridge_file(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = hongqi_bridge();
  edit(j);
  return write_config(name, j);
}

std::string text_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

/// A 30 m single-span bridge (the reference section) and a case of one truck on it with no "tmds" key.
std::string short_bridge_case() {
  nlohmann::json b = hongqi_bridge();
  b["name"] = "short";
  b["spans_m"] = {30};
  b["supports"] = nlohmann::json::array(
      {{{"restrain", {"u", "v", "w", "theta_x"}}}, {{"restrain", {"v", "w", "theta_x"}}}});
  b["deck_points"] = nlohmann::json::array({{{"name", "mid"}, {"s_m", 15}, {"e_m", 0}}});
  b["reference_point"] = "mid";
  nlohmann::json c = {
      {"name", "short"},
      {"bridge", b},
      {"traffic",
       {{"vehicles",
         {{{"vehicle", "truck2axle"}, {"lane_offset_m", 3.5}, {"speed_kmh", 60}, {"entry_time_s", 0.2}}}}}},
      {"solver", {{"num_modes", 6}, {"time_step_s", 0.005}, {"tail_s", 0.5}}}};
  return write_config("short_case.json", c);
}

struct HostileCase {
  std::string what;                                ///< the defect, in a few words
  std::function<std::vector<std::string>()> args;  ///< built lazily (some write a scratch file)
  int exit_code;
  std::vector<std::string> fragments;  ///< every one must appear on stderr
};

std::vector<HostileCase> hostile_cases() {
  const auto opt = [](std::vector<std::string> extra) {
    std::vector<std::string> a = {"optimize", "--problem", "sphere", "--optimizer", "ps", "--budget", "10"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  return {
      {"--out is a character device",
       [=] {
         return opt({"--out", "/dev/null"});
       },
       2,
       {"/dev/null", "character device", "regular files"}},
      {"--out is a directory",
       [=] {
         return opt({"--out", scratch_dir().string()});
       },
       2,
       {"a directory"}},
      {"JSON nested 100 000 deep",
       [] {
         return std::vector<std::string>{
             "simulate", "--case",
             text_file("deep.json", std::string(100000, '[') + std::string(100000, ']'))};
       },
       2,
       {"deep.json", "nesting deeper than 64"}},
      {"a duplicate JSON key",
       [] {
         return std::vector<std::string>{"simulate", "--case",
                                         text_file("dup.json", R"({"name": "a", "name": "b"})")};
       },
       2,
       {"dup.json", "duplicate key \"name\""}},
      {"a number overflow names file and field",
       [] {
         return std::vector<std::string>{
             "simulate", "--case",
             text_file("overflow.json", R"({"name": "x", "deck_half_width_m": 1e400})")};
       },
       2,
       {"overflow.json", "number overflow", "deck_half_width_m"}},
      {"a 100 kB value is echoed in bounded length",
       [] {
         return std::vector<std::string>{"simulate", "--case", case_file("long.json", [](nlohmann::json& j) {
                                           j["bridge"] = std::string(100000, 'x');
                                         })};
       },
       2,
       {"bridge", "... (100000 bytes)"}},
      {"supports without any vertical restraint",
       [] {
         return std::vector<std::string>{"static", "--bridge",
                                         bridge_file("no_w.json",
                                                     [](nlohmann::json& j) {
                                                       for (auto& s : j["supports"])
                                                         s["restrain"] = {"u", "v", "theta_x"};
                                                     }),
                                         "--load", "s=74,P=1e5"};
       },
       2,
       {"mechanism", "\"w\"", "0 of 4 bearing lines"}},
      {"a single bearing line",
       [] {
         return std::vector<std::string>{"modal", "--bridge",
                                         bridge_file("one_line.json",
                                                     [](nlohmann::json& j) {
                                                       for (std::size_t i = 1; i < j["supports"].size(); ++i)
                                                         j["supports"][i]["restrain"] =
                                                             nlohmann::json::array();
                                                     }),
                                         "--modes", "3"};
       },
       2,
       {"mechanism", "\"w\"", "1 of 4 bearing lines"}},
      {"a mechanism inside a case, for simulate",
       [] {
         return std::vector<std::string>{"simulate", "--case",
                                         case_file("mech_case.json", [](nlohmann::json& j) {
                                           nlohmann::json b = hongqi_bridge();
                                           for (auto& s : b["supports"])
                                             s["restrain"] = {"u", "v", "theta_x"};
                                           j["bridge"] = b;
                                         })};
       },
       2,
       {"mechanism", "\"w\""}},
      {"element_length_m: 0.001",
       [] {
         return std::vector<std::string>{
             "modal", "--bridge",
             bridge_file("fine.json", [](nlohmann::json& j) { j["element_length_m"] = 0.001; }), "--modes",
             "3"};
       },
       2,
       {"element_length_m", "148000 elements", "make element_length_m >= "}},
      {"--speed-kmh 0.01 (24 GB)",
       [] {
         return std::vector<std::string>{"simulate", "--speed-kmh", "0.01"};
       },
       2,
       {"time steps", "GB", "--speed-kmh", "solver.time_step_s"}},
      {"--speed-kmh 0",
       [] {
         return std::vector<std::string>{"simulate", "--speed-kmh", "0"};
       },
       2,
       {"--speed-kmh must be > 0"}},
      {"--speed-kmh ''",
       [] {
         return std::vector<std::string>{"simulate", "--speed-kmh", ""};
       },
       2,
       {"--speed-kmh"}},
      {"a 1e8-evaluation trace",
       [=] {
         return std::vector<std::string>{"optimize", "--problem", "sphere", "--optimizer",  "ps",
                                         "--budget", "100000000", "--out",  never_written()};
       },
       2,
       {"budget 100000000", "GB", "--no-trace"}},
      {"sdof_hinf:alpha_max=1e308",
       [] {
         return std::vector<std::string>{"optimize",    "--problem", "sdof_hinf:alpha_max=1e308",
                                         "--optimizer", "ps",        "--budget",
                                         "10",          "--out",     never_written()};
       },
       2,
       {"alpha_max", "1e+308", "<= 10"}},
      {"vbtmd:zeta_max=1e300",
       [] {
         return std::vector<std::string>{"optimize",    "--problem", "vbtmd:zeta_max=1e300",
                                         "--optimizer", "ps",        "--budget",
                                         "10",          "--out",     never_written()};
       },
       2,
       {"zeta_max", "1e+300", "<= 1"}},
      {"vbtmd:mu_max=5",
       [] {
         return std::vector<std::string>{"optimize", "--problem", "vbtmd:mu_max=5", "--optimizer",  "ps",
                                         "--budget", "10",        "--out",          never_written()};
       },
       2,
       {"mu_max", "<= 1"}},
      {"static P=1e308",
       [] {
         return std::vector<std::string>{"static", "--bridge", "hongqi", "--load", "s=74,P=1e308"};
       },
       2,
       {"--load", "P must be within"}},
      {"a load off the deck",
       [] {
         return std::vector<std::string>{"static", "--bridge", "hongqi", "--load", "s=74,e=40,P=1e5"};
       },
       2,
       {"--load", "e must be on the deck", "40"}},
      {"--start ''",
       [=] {
         return opt({"--start", "", "--out", never_written()});
       },
       2,
       {"--start"}},
      {"an unknown optimiser in a study config",
       [] {
         nlohmann::json j = shipped("studies", "quick");
         j["comparison"]["methods"][0]["spec"] = "no_such_optimizer";
         return std::vector<std::string>{"study", "--config", write_config("bad_study.json", j), "--out",
                                         (scratch_dir() / "bad_study_out").string()};
       },
       2,
       {"comparison.methods[0].spec", "no_such_optimizer"}},
      // Size options of any optimiser or problem are refused before anything is allocated (was
      // std::bad_alloc for ga, minutes of drawing points for random and dycors).
      {"ga:population=10000000000",
       [=] {
         return std::vector<std::string>{
             "optimize", "--problem", "sphere", "--optimizer",  "ga:population=10000000000",
             "--budget", "100",       "--out",  never_written()};
       },
       2,
       {"ga: option 'population' = 10000000000", "above its limit 1000000"}},
      {"random:batch_size=100000000",
       [=] {
         return std::vector<std::string>{
             "optimize", "--problem", "sphere", "--optimizer",  "random:batch_size=100000000",
             "--budget", "100",       "--out",  never_written()};
       },
       2,
       {"random: option 'batch_size' = 100000000", "above its limit 1000000"}},
      {"dycors:initial_points=1000000000",
       [=] {
         return std::vector<std::string>{
             "optimize", "--problem", "sphere", "--optimizer",  "dycors:initial_points=1000000000",
             "--budget", "100",       "--out",  never_written()};
       },
       2,
       {"dycors: option 'initial_points' = 1000000000", "above its limit 1000000"}},
      {"sweep:points=[3;100000000] (a grid count given as a real)",
       [=] {
         return std::vector<std::string>{
             "optimize", "--problem", "sphere", "--optimizer",  "sweep:points=[3;100000000]",
             "--budget", "100",       "--out",  never_written()};
       },
       2,
       {"sweep: option 'points' = [3,100000000]", "above its limit 1000000"}},
      {"a dangling symlink at --out",
       [=] {
         const fs::path link = scratch_dir() / "dangling.json";
         fs::remove(link);
         fs::create_symlink(scratch_dir() / "no_such_dir" / "x.json", link);
         return opt({"--out", link.string()});
       },
       2,
       {"dangling.json", "symbolic link"}},
  };
}

TEST(Hostile, EveryBadInputGivesItsExitCodeAndNamesTheField) {
  for (const HostileCase& c : hostile_cases()) {
    SCOPED_TRACE(c.what);
    const std::vector<std::string> args = c.args();
    const CliRun r = run_tmdopt(args);
    EXPECT_EQ(r.exit_code, c.exit_code) << describe(args, r);
    if (c.exit_code == 2) {
      EXPECT_EQ(r.err.rfind("tmdopt: error: ", 0), 0u) << describe(args, r);
      EXPECT_LT(r.err.size(), 1200u) << "messages echo values in bounded length\n" << describe(args, r);
    }
    for (const auto& f : c.fragments)
      EXPECT_NE(r.err.find(f), std::string::npos) << f << "\n" << describe(args, r);
  }
  // Nothing was replaced: /dev/null is still a character device.
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_FALSE(fs::exists(never_written()));
}

TEST(Hostile, AFifoAtOutIsRefusedAndStaysAFifo) {
  const fs::path fifo = scratch_dir() / "fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::vector<std::string> args = {"optimize", "--problem", "sphere", "--optimizer", "ps",
                                         "--budget", "10",        "--out",  fifo.string()};
  const CliRun r = run_tmdopt(args);
  EXPECT_EQ(r.exit_code, 2) << describe(args, r);
  EXPECT_NE(r.err.find("a FIFO"), std::string::npos) << describe(args, r);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(Hostile, ASymlinkAtOutIsWrittenThroughAndStaysALink) {
  const fs::path target = scratch_dir() / "target.json", link = scratch_dir() / "link.json";
  fs::remove(link);
  std::ofstream(target) << "old\n";
  fs::create_symlink(target, link);
  const std::vector<std::string> args = {"optimize", "--problem", "sphere", "--optimizer", "ps",
                                         "--budget", "10",        "--out",  link.string()};
  const CliRun r = run_tmdopt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_TRUE(fs::is_symlink(link));
  const nlohmann::json j = nlohmann::json::parse(read_text(target));
  EXPECT_EQ(j["evaluations"], 10);
  for (const auto& e : fs::directory_iterator(scratch_dir()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Hostile, ACaseWithoutTmdsOnA30mBridgeRunsWithNoTmd) {
  const std::vector<std::string> args = {"simulate", "--case", short_bridge_case(), "--no-tmd"};
  const CliRun r = run_tmdopt(args);
  EXPECT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_EQ(r.err.find("74"), std::string::npos) << describe(args, r);
}

TEST(Hostile, LostWheelContactIsAFailedEvaluationAndCounted) {
  // Class H road at 120 km/h: every contact loses contact. Two evaluations, both failed and counted.
  const std::string c = case_file("rough.json", [](nlohmann::json& j) {
    j["road"] = {{"class", "H"}, {"seed", 1}};
    j["traffic"]["motorcade"]["speed_kmh"] = 120;
    j["traffic"]["motorcade"]["count"] = 1;
  });
  const std::string out = (scratch_dir() / "rough_result.json").string();
  const std::vector<std::string> args = {"optimize", "--problem", "vbtmd:case=" + c, "--optimizer", "random",
                                         "--budget", "2",         "--threads",       "1",           "--out",
                                         out};
  const CliRun r = run_tmdopt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  const nlohmann::json j = nlohmann::json::parse(read_text(out));
  EXPECT_EQ(j["failed_evaluations"], 2) << j.dump();
  ASSERT_EQ(j["trace"].size(), 2u);
  EXPECT_EQ(j["trace"][0]["status"], "threw");
  EXPECT_NE(j["trace"][0]["error"].get<std::string>().find("lost contact"), std::string::npos);
  EXPECT_NE(r.out.find("2 failed"), std::string::npos) << describe(args, r);
}

nlohmann::json tiny_campaign(const std::string& out, int budget) {
  return {{"name", "tiny"},
          {"optimizers", {"random"}},
          {"problems", {"sphere:dim=2"}},
          {"seeds", {1}},
          {"budget", {{"max_evaluations", budget}}},
          {"target", {{"absolute", 0.0}}},
          {"out", out}};
}

TEST(Hostile, AnOutputFolderIsOwnedByOneConfigurationAndOneRun) {
  const std::string dir = (scratch_dir() / "suite_out").string();
  fs::remove_all(dir);
  const std::string a = write_config("campaign_a.json", tiny_campaign(dir, 20));
  const std::string b = write_config("campaign_b.json", tiny_campaign(dir, 30));
  // --no-plots: ownership does not depend on the plots, which took 24-50 s of this test (matplotlib).
  const CliRun first = run_tmdopt({"suite", a, "--no-plots"});
  ASSERT_EQ(first.exit_code, 0) << describe({"suite", a}, first);
  EXPECT_EQ(nlohmann::json::parse(read_text(fs::path(dir) / "manifest.json"))["state"], "complete");
  EXPECT_FALSE(fs::exists(fs::path(dir) / "ecdf.png"));
  // (The same configuration may rerun there: tests/optim/test_output_safety.cpp.)
  const CliRun other = run_tmdopt({"suite", b, "--no-plots"});
  EXPECT_EQ(other.exit_code, 2) << describe({"suite", b}, other);
  EXPECT_NE(other.err.find("--overwrite"), std::string::npos) << describe({"suite", b}, other);
  EXPECT_EQ(run_tmdopt({"suite", b, "--overwrite", "--no-plots"}).exit_code, 0);
  const nlohmann::json summary = nlohmann::json::parse(read_text(fs::path(dir) / "summary.json"));
  EXPECT_EQ(summary["runs"][0]["evaluations"], 30);
  EXPECT_EQ(summary["runs"][0]["failed_evaluations"], 0);
  EXPECT_NE(read_text(fs::path(dir) / "comparison.md").find("failed evals"), std::string::npos);

  // A second run while the folder is locked (here by this test) is refused at once.
  const int fd = ::open((fs::path(dir) / ".tmdopt.lock").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const CliRun locked = run_tmdopt({"suite", b, "--no-plots"});
  EXPECT_EQ(locked.exit_code, 2) << describe({"suite", b}, locked);
  EXPECT_NE(locked.err.find("in use by another tmdopt run"), std::string::npos)
      << describe({"suite", b}, locked);
  ::close(fd);
}

TEST(Hostile, SigtermEndsARunWithTheSignalAndNoTempFiles) {
  const fs::path dir = scratch_dir() / "signal";
  fs::create_directories(dir);
  const std::string cmd =
      shell_quote(TMDOPT_CLI_PATH) +
      " optimize --problem rastrigin:dim=20 --optimizer random --budget 100000000 --no-trace"
      " --out " +
      shell_quote((dir / "r.json").string()) +
      " >/dev/null 2>&1 & pid=$!;"
      " sleep 0.5; kill -TERM $pid; wait $pid; exit $?";
  const int status = std::system(("/bin/sh -c " + shell_quote(cmd)).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);  // died of the signal, as the shell reports it
  for (const auto& e : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << e.path();
}

}  // namespace
}  // namespace tmdopt::app
