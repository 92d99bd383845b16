// The tmdopt binary's error convention, checked by running it: every bad command line and every bad config
// ends with "tmdopt: error: <what>" on stderr and exit code 2, the message naming the option or the field
// path; --help prints the help on stdout and exits 0. (The binary's path comes from CMake: TMDOPT_CLI_PATH.)
#include "app/cli_runner.hpp"
#include "parallel/session.hpp"

namespace tmdopt::app {
namespace {

TEST(Cli, HelpPrintsTheUsageAndExitsZero) {
  const CliRun top = run_tmdopt({"--help"});
  EXPECT_EQ(top.exit_code, 0) << describe({"--help"}, top);
  EXPECT_EQ(top.err, "") << describe({"--help"}, top);
  for (const char* command : {"optimize", "simulate", "modal", "static", "suite", "study"})
    EXPECT_NE(top.out.find(command), std::string::npos) << command << " missing from\n" << top.out;
  const CliRun sub = run_tmdopt({"optimize", "--help"});
  EXPECT_EQ(sub.exit_code, 0) << describe({"optimize", "--help"}, sub);
  EXPECT_EQ(sub.err, "") << describe({"optimize", "--help"}, sub);
  for (const char* option : {"--problem", "--optimizer", "--budget", "--out"})
    EXPECT_NE(sub.out.find(option), std::string::npos) << option << " missing from\n" << sub.out;
}

TEST(Cli, HelpSaysHowToRunOnSeveralProcessesOrHowToGetMpi) {
  const CliRun top = run_tmdopt({"--help"});
  EXPECT_EQ(top.exit_code, 0) << describe({"--help"}, top);
  const char* expected = parallel::mpi_built()
                             ? "mpirun -np N tmdopt suite|study|optimize"
                             : "not in this build. Install Open MPI (apt-get install libopenmpi-dev";
  EXPECT_NE(top.out.find(expected), std::string::npos) << top.out;
}

TEST(Cli, AnUnknownFlagIsNamedAndExitsTwo) {
  expect_error({"optimize", "--problem", "sphere", "--optimizer", "random", "--budget", "5", "--out",
                never_written(), "--bogus-flag"},
               {"--bogus-flag"});
  expect_error({"frobnicate"}, {"frobnicate"});
}

TEST(Cli, AMissingRequiredOptionIsNamedAndExitsTwo) {
  expect_error({"optimize", "--problem", "sphere", "--optimizer", "random", "--out", never_written()},
               {"--budget"});
  expect_error({"modal"}, {"--bridge"});
  expect_error({}, {"subcommand"});
}

TEST(Cli, ABadValueIsNamedAndExitsTwo) {
  // Converted by CLI11 (a double) and by the project's parsers (a count): the same convention either way.
  expect_error({"simulate", "--speed-kmh", "fast"}, {"--speed-kmh", "fast"});
  expect_error({"optimize", "--problem", "sphere", "--optimizer", "random", "--budget", "ten", "--out",
                never_written()},
               {"--budget", "ten"});
}

TEST(Cli, BadBridgeConfigsNameTheFieldPath) {
  nlohmann::json unknown = shipped("bridges", "hongqi");
  unknown["section"]["area_mm2"] = 1.0;
  expect_error({"modal", "--bridge", write_config("bridge_unknown.json", unknown)}, {"section.area_mm2"});
  nlohmann::json negative = shipped("bridges", "hongqi");
  negative["section"]["area_m2"] = -0.5;
  expect_error({"modal", "--bridge", write_config("bridge_negative.json", negative)},
               {"section.area_m2", "-0.5"});
}

TEST(Cli, BadCaseAndVehicleConfigsNameTheFieldPath) {
  nlohmann::json unknown = shipped("cases", "hongqi");
  unknown["traffic"]["motorcade"]["speed_kph"] = 50;
  expect_error({"simulate", "--case", write_config("case_unknown.json", unknown)},
               {"case.traffic.motorcade.speed_kph"});
  nlohmann::json truck = shipped("vehicles", "truck2axle");
  truck["rear_axle"]["tyre_stiffness_n_m"] = -1.6e6;
  nlohmann::json with_truck = shipped("cases", "hongqi");
  with_truck["traffic"]["motorcade"]["vehicle"] = write_config("truck_negative.json", truck);
  expect_error({"simulate", "--case", write_config("case_truck.json", with_truck)},
               {"rear_axle.tyre_stiffness_n_m", "got -1600000"});
}

TEST(Cli, BadCampaignAndStudyConfigsNameTheFieldPath) {
  nlohmann::json campaign = shipped("campaigns", "quick_analytic");
  campaign["budget"]["max_evaluation"] = 10;
  expect_error({"suite", write_config("campaign_unknown.json", campaign)},
               {"campaign.budget.max_evaluation"});
  nlohmann::json no_repeats = shipped("campaigns", "quick_analytic");
  no_repeats["repeats"] = 0;
  expect_error({"suite", write_config("campaign_zero.json", no_repeats)}, {"campaign.repeats", "got 0"});
  // The study is checked before anything runs (its output directory stays empty).
  const std::string out = (scratch_dir() / "study").string();
  nlohmann::json study = shipped("studies", "quick");
  study["box"]["muu"] = {0.01, 0.02};
  expect_error({"study", "--config", write_config("study_unknown.json", study), "--out", out, "--no-plots"},
               {"study.box.muu"});
  nlohmann::json bad_mu = shipped("studies", "quick");
  bad_mu["mu0"] = -1;
  expect_error({"study", "--config", write_config("study_mu.json", bad_mu), "--out", out, "--no-plots"},
               {"study.mu0", "got -1"});
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, AnOldPerTmdMuIsRefusedNotReinterpreted) {
  // Case files before issue 14 wrote the design's mu per TMD; the key is refused with the reason.
  nlohmann::json old_case = shipped("cases", "hongqi");
  old_case["tmds"]["design"].erase("mu_total");
  old_case["tmds"]["design"]["mu"] = 0.01;
  expect_error({"simulate", "--case", write_config("old_case.json", old_case), "--out", never_written()},
               {"tmds.design.mu is no longer accepted", "mu_total", "mu_each", "got 0.01"});
  expect_error({"simulate", "--tmd", "n=3,mu=0.03,mu_each=0.01", "--out", never_written()},
               {"--tmd", "mu_each"});
  nlohmann::json study = shipped("studies", "quick");
  study["comparison"]["designs"] = {{{"label", "old"}, {"mu", 0.01}, {"alpha", 1.0237}, {"zeta", 0.0134}}};
  expect_error({"study", "--config", write_config("study_design_mu.json", study), "--out",
                (scratch_dir() / "study_never").string(), "--no-plots"},
               {"study.comparison.designs[0].mu", "mu_total", "mu_each"});
}

TEST(Cli, VersionPrintsVersionAndCommit) {
  const CliRun r = run_tmdopt({"--version"});
  EXPECT_EQ(r.exit_code, 0) << describe({"--version"}, r);
  EXPECT_EQ(r.out.rfind("tmdopt ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("(commit "), std::string::npos) << r.out;
}

TEST(Cli, ResultFilesCarryProvenance) {
  const std::string out = (scratch_dir() / "provenance_optimize.json").string();
  const std::vector<std::string> args = {
      "optimize", "--problem", "sphere:dim=2", "--optimizer", "random", "--budget", "5",
      "--seed",   "4",         "--threads",    "1",           "--out",  out};
  const CliRun r = run_tmdopt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("provenance"));
  const nlohmann::json& p = j["provenance"];
  EXPECT_EQ(p["threads"], 1);
  EXPECT_EQ(p["ranks"], 1);
  EXPECT_EQ(p["config"]["problem_spec"], "sphere:dim=2");
  EXPECT_EQ(p["config"]["optimizer_spec"], "random");
  EXPECT_EQ(p["config"]["seed"], 4);
  EXPECT_EQ(p["config"]["budget"]["max_evaluations"], 5);
  EXPECT_TRUE(p["config"].contains("options_json"));  // every default of the optimiser filled in
  const std::string hash = p["config_hash"];
  EXPECT_EQ(hash.rfind("fnv1a64:", 0), 0u) << hash;
  // The same configuration on another thread count hashes the same apart from "threads".
  const std::string out2 = (scratch_dir() / "provenance_optimize2.json").string();
  std::vector<std::string> args2 = args;
  args2.back() = out2;
  args2[args2.size() - 3] = "2";  // --threads 2
  ASSERT_EQ(run_tmdopt(args2).exit_code, 0);
  std::ifstream in2(out2);
  const nlohmann::json p2 = nlohmann::json::parse(in2)["provenance"];
  EXPECT_EQ(p2["threads"], 2);
  EXPECT_FALSE(p2["config"].contains("threads"));
  EXPECT_EQ(p2["config_hash"], hash);
}

}  // namespace
}  // namespace tmdopt::app
