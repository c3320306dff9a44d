// `cohabit plan` says why a plan is below the best conceivable value (issue 15): the short reason
// always, in stdout and in --json; the detail with --explain; nothing at the best value.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PlanExplain, InitialViolationIsPrintedAndInTheJson) {
  const std::string dir = testing::fresh_dir("plan-explain", "initial");
  std::filesystem::create_directories(dir);
  const std::string json = dir + "/policy.json";
  const auto r = run_cohabit("plan tests/data/explain/initial-violation.yaml --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "status: optimal")) << r.output;
  EXPECT_TRUE(contains(r.output, "why: the initial situation violates the-dock-is-in-the-hall in agendas early, late"))
      << r.output;
  const auto doc = nlohmann::json::parse(testing::slurp(json));
  ASSERT_TRUE(doc.contains("explanation"));
  EXPECT_EQ(doc["explanation"]["initial_violations"][0]["constraint"], "the-dock-is-in-the-hall");
}

TEST(PlanExplain, DeadEndIsPrintedAndExplainGivesTheDetail) {
  const auto r = run_cohabit("plan tests/data/explain/dead-end.yaml");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "why: by minute 0, whatever the robot does, some branch leaves it no admissible action"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "go(hall) ends at minute 1")) << r.output;
  EXPECT_FALSE(contains(r.output, "explanation:")) << r.output;
  const auto detailed = run_cohabit("plan tests/data/explain/dead-end.yaml --explain");
  ASSERT_EQ(detailed.code, 0) << detailed.output;
  EXPECT_TRUE(contains(detailed.output, "agenda early's first blocking point")) << detailed.output;
  EXPECT_TRUE(contains(detailed.output, "robot-wait: in agenda early (go(hall) under way), go(hall) ends at minute 1"))
      << detailed.output;
}

TEST(PlanExplain, BestValuePrintsNoReason) {
  const auto r = run_cohabit("plan scenarios/vacuum/example.yaml --explain");
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(contains(r.output, "value: 1.000000")) << r.output;
  EXPECT_FALSE(contains(r.output, "why:")) << r.output;
  EXPECT_FALSE(contains(r.output, "explanation:")) << r.output;
}

}  // namespace
}  // namespace cohabit::app
