// End-to-end tests of `cohabit check` and `cohabit plan` on the shipped problems.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>
#include <string>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;

std::string temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("cohabit-cmd-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Commands, CheckPrintsTheVacuumExampleWithThePapersFormulas) {
  const auto r = run_cohabit("check scenarios/vacuum/example.yaml");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "robot-clean(kitchen)")) << r.output;
  EXPECT_TRUE(contains(r.output, "forall r: (not((robot-in=r)and(human-in=r)))")) << r.output;
  EXPECT_TRUE(contains(r.output, "[next ((dirt(r)=d) and (not (human-in=r)))]")) << r.output;
  EXPECT_TRUE(contains(r.output, "A1")) << r.output;
}

TEST(Commands, CheckPrintsTheMovingTableExample) {
  const auto r = run_cohabit("check scenarios/moving-table/example.yaml");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "always ((not(human-wants-drink=t)) or (time-elapsed-since-request<=10))"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "robot-deliver")) << r.output;
}

TEST(Commands, PlanPrintsPlanFiguresAndWritesJsonAndDot) {
  const std::string dir = temp_dir();
  const auto r = run_cohabit("plan scenarios/vacuum/example.yaml --json " + dir + "/p.json --dot " + dir + "/p.dot");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* line : {"\nvalue: ", "\ncost: ", "\nexpanded: ", "\nseconds: ", "\nstatus: optimal"})
    EXPECT_TRUE(contains(r.output, line)) << line << "\n" << r.output;
  EXPECT_TRUE(contains(r.output, "if [human-in = livingroom]")) << r.output;
  std::ifstream in(dir + "/p.json");
  ASSERT_TRUE(in.good());
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["root"], 0);
  EXPECT_EQ(doc["status"], "optimal");
  EXPECT_GT(doc["nodes"].size(), 3u);
  std::ifstream dot(dir + "/p.dot");
  std::string first;
  std::getline(dot, first);
  EXPECT_EQ(first, "digraph policy {");
}

TEST(Commands, PlanWithDomainKnowledge) {
  const auto r = run_cohabit("plan scenarios/moving-table/example.yaml --control domain");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "value: 1.000000")) << r.output;
}

TEST(Commands, PlanBudgetExitsThree) {
  const auto r = run_cohabit("plan scenarios/vacuum/example.yaml --max-nodes 10");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "status: budget")) << r.output;
}

TEST(Commands, PlanBadInputWritesNothing) {
  const std::string dir = temp_dir();
  std::ofstream(dir + "/bad.yaml") << "problem: bad\nfunctions:\n  x: bool\ngoals:\n"
                                      "  - {name: g, formula: \"x and\", weight: 1}\n";
  std::filesystem::remove(dir + "/bad.json");
  const auto r = run_cohabit("plan " + dir + "/bad.yaml --json " + dir + "/bad.json");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "bad.yaml:5:30: error: syntax error: expected a term or formula, found end of text"))
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.json"));
}

TEST(Commands, PlanRejectsBadOptions) {
  EXPECT_EQ(run_cohabit("plan scenarios/vacuum/example.yaml --control sometimes").code, 2);
  EXPECT_EQ(run_cohabit("plan scenarios/vacuum/example.yaml --succ 2").code, 2);
}

}  // namespace
}  // namespace cohabit::app
