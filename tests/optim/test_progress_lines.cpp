// The plain-line rendering of optim::Progress (logs and pipes): what a line says, with and without a stage.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "optim/progress.hpp"

namespace tmdopt::optim {
namespace {

TEST(ProgressLines, AStageIsBracketedAndNoStageLeavesNoEmptyBrackets) {
  std::ostringstream out;
  {
    Progress p(out, 10, {.label = "tmdopt suite", .unit = "runs", .interval_s = 1e9, .bar = false});
    p.finish();  // no stage yet (a campaign's progress has none)
  }
  const std::string plain = out.str();
  EXPECT_EQ(plain.rfind("tmdopt suite: 0/10 runs (0 failed evaluations), ", 0), 0u) << plain;
  EXPECT_EQ(plain.find("[]"), std::string::npos) << plain;

  std::ostringstream staged;
  {
    Progress p(staged, 40, {.label = "tmdopt study", .unit = "evaluations", .interval_s = 1e9, .bar = false});
    p.begin("speed sweep");
    p.add(7, 1.5, 2);
    p.finish();
  }
  const std::string text = staged.str();
  EXPECT_NE(text.find("tmdopt study: [speed sweep] 0/40 evaluations (0 failed evaluations)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("tmdopt study: [speed sweep] 7/40 evaluations, best 1.5 (2 failed evaluations)"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace tmdopt::optim
