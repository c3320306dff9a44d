// The paper's test run with six agendas (scenarios/peis-home/test-run.yaml): the recognizer
// narrows them, the monitor replans, and with either agenda Figure 8 shows (A1 relaxes, A2 reads)
// the robot cleans every room, docks and shares nothing with the human.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_cohabit.h"

namespace cohabit::scenarios {
namespace {

using app::testing::fresh_dir;
using app::testing::run_cohabit;
using app::testing::slurp;

void expect_clean_morning(const std::string& agenda) {
  const std::string out = fresh_dir("scenarios", "test-run-" + agenda);
  const auto r = run_cohabit("run scenarios/peis-home/test-run.yaml --agenda " + agenda + " --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["verdict"], "goals achieved, nothing shared with the human") << agenda;
  EXPECT_EQ(summary["success_degree"].get<double>(), 1.0) << agenda;
  EXPECT_GE(summary["replans"].get<int>(), 1) << agenda;  // the six agendas narrowed
  EXPECT_NE(r.output.find(" replan ("), std::string::npos) << r.output;
}

TEST(TestRun, A1CleansEveryRoomAndSharesNothing) { expect_clean_morning("A1"); }
TEST(TestRun, A2CleansEveryRoomAndSharesNothing) { expect_clean_morning("A2"); }

}  // namespace
}  // namespace cohabit::scenarios
