// Size options are refused up front (issue 13): `ga:population=10000000000` ended in std::bad_alloc and
// `ga:population=100000000` drew points for minutes on a budget of 100. Every integer option of every
// optimiser and problem has a limit (kMaxCountOption unless its field names another), `tmdopt list` shows
// it, and a value above it is an InvalidOption naming the owner, the option, the value and the limit.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "optim/options.hpp"
#include "optim/registry.hpp"
#include "problems/builtin_problems.hpp"

namespace tmdopt::optim {
namespace {

struct Counts {
  std::size_t population = 20;
  int offset = 0;
  std::size_t max_evaluations = 0;
  double scale = 1.0;
  std::vector<double> points = {11};
};

const OptionTable<Counts>& counts_table() {
  static const OptionTable<Counts> t(
      "demo", {{"population", &Counts::population, "individuals"},
               {"offset", &Counts::offset, "a signed count"},
               {"max_evaluations", &Counts::max_evaluations, "a limit", kUnlimitedCount},
               {"scale", &Counts::scale, "a real without a limit"},
               {"points", &Counts::points, "grid counts as reals", 100.0}});
  return t;
}

std::string refusal(const std::string& spec) {
  Counts c;
  try {
    counts_table().apply(Spec::parse(spec).params, c);
  } catch (const InvalidOption& e) {
    return e.what();
  }
  return "";
}

TEST(OptionLimits, IntegersAreCappedAtAMillionUnlessTheFieldSaysOtherwise) {
  Counts c;
  counts_table().apply(
      Spec::parse("x:population=1000000,offset=-1000000,max_evaluations=1000000000000000").params, c);
  EXPECT_EQ(c.population, 1000000u);
  EXPECT_EQ(c.offset, -1000000);
  EXPECT_EQ(refusal("x:max_evaluations=1000000000000000"), "");
  EXPECT_EQ(
      refusal("x:population=1000001"),
      "demo: option 'population' = 1000001 is above its limit 1000000 (a count this large would exhaust "
      "memory or time before the first result)");
  // An int no longer wraps: 4294967298 would have been stored as 2.
  EXPECT_NE(refusal("x:offset=4294967298").find("'offset' = 4294967298 is above its limit 1000000"),
            std::string::npos);
  EXPECT_NE(refusal("x:offset=-2000000").find("below its limit -1000000"), std::string::npos);
  EXPECT_NE(refusal("x:max_evaluations=18014398509481984").find("above its limit 9007199254740992"),
            std::string::npos);
  // 2^64 and beyond arrive as reals: still refused by the type check, not wrapped.
  EXPECT_NE(refusal("x:population=100000000000000000000").find("'population'"), std::string::npos);
}

TEST(OptionLimits, RealsAreCappedOnlyWhereTheFieldSaysSoEveryArrayEntryChecked) {
  EXPECT_EQ(refusal("x:scale=1e300"), "");
  EXPECT_EQ(refusal("x:points=[3;100]"), "");
  EXPECT_NE(refusal("x:points=[3;101]").find("'points' = [3,101] is above its limit 100"), std::string::npos);
  EXPECT_NE(refusal("x:points=1e10").find("above its limit 100"), std::string::npos);
}

TEST(OptionLimits, ListingsCarryTheLimit) {
  const auto info = counts_table().describe();
  ASSERT_EQ(info.size(), 5u);
  EXPECT_EQ(info[0].max, kMaxCountOption);
  EXPECT_EQ(info[1].max, kMaxCountOption);
  EXPECT_EQ(info[2].max, kUnlimitedCount);
  EXPECT_FALSE(info[3].max.has_value());
  EXPECT_EQ(info[4].max, 100.0);
}

/// Every integer option of every entry of `registry` refuses twice its limit, naming it, before creating
/// anything (a vbtmd problem would simulate its case first otherwise).
template <class T>
void expect_every_count_capped(const Registry<T>& registry, std::size_t& checked) {
  for (const auto& e : registry.entries()) {
    for (const OptionInfo& o : e.options) {
      if (o.type != "uint" && o.type != "int") continue;
      SCOPED_TRACE(e.name + ":" + o.key);
      ASSERT_TRUE(o.max.has_value());
      EXPECT_LE(*o.max, kUnlimitedCount);
      const std::string value = std::to_string(static_cast<std::uint64_t>(2 * *o.max));
      const std::string spec = e.name + ":" + o.key + "=" + value;
      try {
        (void)registry.create(spec);
        ADD_FAILURE() << spec << " was accepted";
      } catch (const InvalidOption& ex) {
        const std::string m = ex.what();
        // The owner named is the entry's option table (vbtmd_dh shares vbtmd's).
        EXPECT_NE(m.find(": option '" + o.key + "' = " + value + " is above its limit " +
                         detail::format_limit(*o.max)),
                  std::string::npos)
            << m;
      }
      ++checked;
    }
  }
}

TEST(OptionLimits, EveryOptimizerAndProblemCountIsCapped) {
  std::size_t checked = 0;
  expect_every_count_capped(optimizer_registry(), checked);
  expect_every_count_capped(problems::problem_registry(), checked);
  EXPECT_GT(checked, 100u);  // population, gen, points, dim, instance, ... across ~60 entries
}

}  // namespace
}  // namespace tmdopt::optim
