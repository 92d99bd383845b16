// The restart meta-optimiser: the nested spec grammar (inner=[spec], brackets nest), IPOP's population
// doubling, BIPOP's regime choice by the evaluations each regime used (the first run in neither) and its cap
// on a small run (half the latest large run's evaluations), random multistart for local
// methods, every restart and its stop reason in the result's details, and, as for every optimiser, the
// budget cap, same seed same trace and the same result on 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/expect_error.hpp"
#include "common/optimizer_test_tools.hpp"
#include "common/small_problems.hpp"
#include "optim/driver.hpp"
#include "optim/registry.hpp"
#include "optim/restart_optimizer.hpp"

namespace tmdopt::optim {
namespace {

using test_tools::expect_error_containing;
using test_tools::expect_same_trace;
using test_tools::expect_within_budget;
using test_tools::Rastrigin2;
using test_tools::run_optimizer;
using test_tools::SixHumpCamel;

const nlohmann::json& restarts_of(const Result& r) {
  return r.details.at("restarts");
}

// The restarts tile the run: each starts where the previous one ended, and together they are the run.
void expect_restarts_tile_the_run(const Result& r) {
  const nlohmann::json& rs = restarts_of(r);
  ASSERT_FALSE(rs.empty());
  std::uint64_t next = 0;
  for (std::size_t k = 0; k < rs.size(); ++k) {
    EXPECT_EQ(rs[k]["index"], k);
    EXPECT_EQ(rs[k]["first_evaluation"].get<std::uint64_t>(), next) << "restart " << k;
    next += rs[k]["evaluations"].get<std::uint64_t>();
    EXPECT_FALSE(rs[k]["message"].get<std::string>().empty());
  }
  EXPECT_EQ(next, r.evaluations);
}

TEST(Restart, NestedSpecsParse) {
  const Spec s = Spec::parse("restart:inner=[pagmo_cmaes:sigma0=0.3,ftol=1e-9],policy=ipop");
  EXPECT_EQ(s.name, "restart");
  EXPECT_EQ(s.params["inner"], "[pagmo_cmaes:sigma0=0.3,ftol=1e-9]");
  EXPECT_EQ(s.params["policy"], "ipop");
  const Spec inner = parse_inner_spec(s.params["inner"]);
  EXPECT_EQ(inner.name, "pagmo_cmaes");
  EXPECT_EQ(inner.params["sigma0"], 0.3);
  EXPECT_EQ(inner.params["ftol"], 1e-9);
  // Brackets nest: an inner array, and a restart inside a restart.
  const Spec arrays = parse_inner_spec(
      Spec::parse("restart:inner=[pagmo_de1220:allowed_variants=[2;3],population=9],policy=random")
          .params["inner"]);
  EXPECT_EQ(arrays.params["allowed_variants"], nlohmann::json::parse("[2, 3]"));
  EXPECT_EQ(arrays.params["population"], 9);
  auto nested = optimizer_registry().create(
      "restart:inner=[restart:inner=[nlopt_neldermead:xtol_rel=1e-4],policy=random,max_restarts=1],"
      "policy=random,max_restarts=2");
  // spec() writes the inner optimiser's full spec in brackets, and reads back to the same optimiser.
  auto again = optimizer_registry().create(nested->spec());
  EXPECT_EQ(again->spec(), nested->spec());
  auto ipop = optimizer_registry().create("restart:inner=pagmo_cmaes,policy=ipop");
  EXPECT_EQ(optimizer_registry().create(ipop->spec())->spec(), ipop->spec());
  EXPECT_EQ(ipop->options_json()["inner"].get<std::string>().substr(0, 13), "[pagmo_cmaes:");
  // JSON may give the inner optimiser as a spec object.
  const auto* e = optimizer_registry().find("restart");
  ASSERT_NE(e, nullptr);
  auto from_json = e->make(nlohmann::json::parse(R"({"inner": {"name": "pagmo_cmaes", "sigma0": 0.3}})"));
  EXPECT_EQ(parse_inner_spec(from_json->options_json()["inner"]).params["sigma0"], 0.3);
}

TEST(Restart, BadSpecsAreRejectedNamingTheProblem) {
  const auto make = [](const std::string& spec) { return [spec] { optimizer_registry().create(spec); }; };
  expect_error_containing(make("restart:inner=,policy=ipop"), "restart: option 'inner' is required",
                          "no inner");
  EXPECT_EQ(parse_inner_spec(optimizer_registry().create("restart")->options_json()["inner"]).name,
            "pagmo_cmaes");
  expect_error_containing(make("restart:inner=pagmo_cmaes,policy=lbfgs"),
                          "restart: option 'policy' must be one of ipop, bipop, random, got 'lbfgs'",
                          "policy");
  expect_error_containing(
      make("restart:inner=[pagmo_cmaes:sigma0=0.3"),
      "restart: option 'inner' opens a bracket it does not close: '[pagmo_cmaes:sigma0=0.3'",
      "unclosed bracket");
  // Without brackets the inner spec's second option lands on restart: the error says what to write.
  expect_error_containing(
      make("restart:inner=pagmo_cmaes:sigma0=0.3,ftol=1e-9,policy=ipop"),
      "an inner spec with options goes in brackets: restart:inner=[pagmo_cmaes:sigma0=0.3,...]",
      "unbracketed");
  expect_error_containing(make("restart:inner=[pagmo_cmaes:sigma0=-1]"), "pagmo_cmaes: option 'sigma0'",
                          "inner");
  expect_error_containing(make("restart:inner=nlopt_bobyqa,policy=ipop"),
                          "'nlopt_bobyqa' has no 'population' option (use policy=random)", "ipop on bobyqa");
  expect_error_containing(make("restart:inner=pagmo_xnes,policy=bipop"),
                          "policy 'bipop' scales the inner optimiser's sigma0, which is -1.0 (automatic)",
                          "xnes");
  expect_error_containing(make("restart:inner=pagmo_cmaes,pop_factor=1"),
                          "restart: option 'pop_factor' must be finite and > 1, got 1", "factor");
  const Rastrigin2 p;
  expect_error_containing([&] { run_optimizer("restart:inner=pagmo_cmaes", p, 0, 1); },
                          "restart: nothing would end this run", "no budget");
}

// IPOP-CMA-ES on Rastrigin: the population doubles with every restart (lambda_def = 4 + floor(3 ln 2) = 6),
// each restart from a new uniform start, and the last restart is the one the budget cut short. With seed
// 4 the runs with 6, 12 and 24 individuals each end in a local minimum (f = 0.995, at a unit point);
// the larger populations find the global one.
TEST(Restart, IpopDoublesThePopulation) {
  const Rastrigin2 p;
  const Result r = run_optimizer("restart:inner=pagmo_cmaes,policy=ipop", p, 6000, 4);
  expect_within_budget(r, 6000);
  EXPECT_EQ(r.evaluations, 6000u);
  EXPECT_EQ(r.termination, Termination::kMaxEvaluations);
  expect_restarts_tile_the_run(r);
  const nlohmann::json& rs = restarts_of(r);
  ASSERT_GE(rs.size(), 3u);
  for (std::size_t k = 0; k < rs.size(); ++k) {
    EXPECT_EQ(rs[k]["population"].get<std::size_t>(), 6u << k) << "restart " << k;
    EXPECT_EQ(rs[k]["regime"], k == 0 ? "first" : "large");
    if (k > 0) {
      EXPECT_TRUE(rs[k].contains("start"));
    }
    if (k + 1 < rs.size()) {
      EXPECT_EQ(rs[k]["termination"], "converged") << rs[k]["message"];
    }
  }
  EXPECT_EQ(rs.back()["termination"], "max_evaluations");
  EXPECT_EQ(r.iterations, rs.size());
  EXPECT_GT(rs[0]["best_f"].get<double>(), 0.9);
  EXPECT_LT(r.best_f, 1e-8) << "IPOP-CMA-ES on 2-D Rastrigin within 6000 evaluations";
}

// BIPOP: runs 0 and 1 in the large regime; from then on the regime that has used fewer evaluations runs
// next; small runs have lambda_def <= lambda_s <= lambda_l / 2 and sigma0 in (sigma_def / 100, sigma_def].
TEST(Restart, BipopAlternatesByTheBudgetEachRegimeUsed) {
  const Rastrigin2 p;
  const Result r = run_optimizer("restart:inner=[pagmo_cmaes:ftol=1e-8],policy=bipop", p, 6000, 9);
  expect_restarts_tile_the_run(r);
  const nlohmann::json& rs = restarts_of(r);
  ASSERT_GE(rs.size(), 4u);
  // The first run counts in neither regime (Hansen 2009); a small run is capped at half the evaluations
  // of the latest large run, through the inner `gen` (one generation fewer for the initial population).
  std::uint64_t large = 0, small = 0, last_large = 0;
  std::size_t large_runs = 0, small_runs = 0, capped_runs = 0;
  for (std::size_t k = 0; k < rs.size(); ++k) {
    const bool expect_small = k >= 2 && small < large;
    const std::string regime = rs[k]["regime"];
    EXPECT_EQ(regime, expect_small ? "small" : (k == 0 ? "first" : "large")) << "restart " << k;
    const std::size_t lambda = rs[k]["population"];
    const std::size_t lambda_l = std::size_t{6} << large_runs;
    if (expect_small) {
      EXPECT_GE(lambda, 6u);
      EXPECT_LE(lambda, lambda_l / 2);
      const double sigma = rs[k]["sigma0"];
      EXPECT_GT(sigma, 0.5 / 100);
      EXPECT_LE(sigma, 0.5);
      const double cap = std::max(1.0, std::floor(0.5 * static_cast<double>(last_large) / lambda) - 1.0);
      EXPECT_EQ(rs[k]["max_generations"].get<double>(), cap) << "restart " << k;
      // The inner run keeps to it: its initial population and at most `cap` generations of λ.
      // (cap + 1) λ = ⌊last_large / (2λ)⌋ λ <= last_large / 2 whenever the cap is not the floor of 1.
      const std::uint64_t used = rs[k]["evaluations"].get<std::uint64_t>();
      EXPECT_LE(used, static_cast<std::uint64_t>((cap + 1) * lambda)) << "restart " << k;
      if (cap > 1) {
        EXPECT_LE(used, last_large / 2) << "restart " << k;
      }
      if (used == static_cast<std::uint64_t>((cap + 1) * lambda)) ++capped_runs;
      small += used;
      ++small_runs;
    } else {
      EXPECT_EQ(lambda, lambda_l);
      EXPECT_FALSE(rs[k].contains("sigma0"));
      EXPECT_FALSE(rs[k].contains("max_generations"));
      if (k > 0) {
        large += rs[k]["evaluations"].get<std::uint64_t>();
        last_large = rs[k]["evaluations"].get<std::uint64_t>();
      }
      ++large_runs;
    }
  }
  EXPECT_GT(small_runs, 0u);
  EXPECT_GT(capped_runs, 0u);  // the cap does end small runs with this seed
  EXPECT_LT(r.best_f, 1e-6);
}

// Random multistart of a local method: Nelder-Mead from the centre of the camel box finds a local
// minimum; restarts from uniform points find the global one.
TEST(Restart, RandomMultistartOfALocalMethod) {
  const SixHumpCamel p;
  const Result r = run_optimizer("restart:inner=[nlopt_neldermead:xtol_rel=1e-6],policy=random", p, 1500, 2);
  expect_restarts_tile_the_run(r);
  const nlohmann::json& rs = restarts_of(r);
  ASSERT_GE(rs.size(), 5u);
  for (std::size_t k = 1; k < rs.size(); ++k) {
    const Point s = rs[k]["start"];
    EXPECT_TRUE(p.bounds().contains(s));
    EXPECT_NE(s, rs[k - 1].value("start", Point{}));
    EXPECT_EQ(rs[k]["regime"], "random");
    EXPECT_FALSE(rs[k].contains("population"));
  }
  EXPECT_LT(r.best_f - SixHumpCamel::kFStar, 1e-8);
  // max_restarts ends the run by itself.
  const Result two = run_optimizer(
      "restart:inner=[nlopt_neldermead:xtol_rel=1e-6],policy=random,max_restarts=2", p, 100000, 2);
  EXPECT_EQ(restarts_of(two).size(), 3u);
  EXPECT_EQ(two.termination, Termination::kMaxIterations) << two.message;
}

TEST(Restart, BudgetCapSeedAndThreads) {
  const Rastrigin2 p;
  for (const char* spec :
       {"restart:inner=pagmo_cmaes,policy=ipop", "restart:inner=[pagmo_cmaes:sigma0=0.3],policy=bipop",
        "restart:inner=pagmo_de,policy=ipop", "restart:inner=nlopt_sbplx,policy=random",
        "restart:inner=pagmo_compass_search,policy=random"}) {
    SCOPED_TRACE(spec);
    const Result a = run_optimizer(spec, p, 777, 5);
    expect_within_budget(a, 777);
    EXPECT_EQ(a.evaluations, 777u);
    expect_restarts_tile_the_run(a);
    expect_same_trace(a, run_optimizer(spec, p, 777, 5));
    RunOptions two;
    two.harness.threads = 2;
    expect_same_trace(a, run_optimizer(spec, p, 777, 5, two));
    // The first 300 evaluations of the capped run are those of the longer one.
    const Result b = run_optimizer(spec, p, 300, 5);
    for (std::size_t i = 0; i < b.trace.size(); ++i) ASSERT_EQ(b.trace[i].x, a.trace[i].x) << i;
  }
}

}  // namespace
}  // namespace tmdopt::optim
