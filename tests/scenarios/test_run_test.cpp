// The paper's test run with six agendas (scenarios/peis-home/test-run.yaml): the recognizer
// narrows them to Figure 8's A1 and A2, the monitor replans with those two, and the policy then
// branches on the observed end of RELAX: with A1 (the news, 60 minutes) it is seen complete and
// the robot heads for the living room; with A2 (a film, 100 minutes) it is not, and the robot
// waits. Either way every room is cleaned, the robot docks and nothing is shared.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::scenarios {
namespace {

using app::testing::fresh_dir;
using app::testing::run_cohabit;
using app::testing::slurp;
using nlohmann::json;

struct TestRunResult {
  std::string output;
  json summary;
  std::vector<json> events;
};

TestRunResult run_test_run(const std::string& agenda) {
  const std::string out = fresh_dir("scenarios", "test-run-" + agenda);
  const auto r = run_cohabit("run scenarios/peis-home/test-run.yaml --agenda " + agenda + " --no-frames --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  TestRunResult run{r.output, json::parse(slurp(out + "/summary.json")), {}};
  std::ifstream in(out + "/events.jsonl");
  for (std::string line; std::getline(in, line);) run.events.push_back(json::parse(line));
  return run;
}

/// The action of the first `policy-node` after event `i` (what a decision led to), "(replan)"
/// when a replan came first.
std::string next_action(const TestRunResult& run, std::size_t i) {
  for (std::size_t k = i + 1; k < run.events.size(); ++k)
    if (run.events[k]["kind"] == "policy-node" || run.events[k]["kind"] == "replan")
      return run.events[k]["kind"] == "replan" ? "(replan)" : run.events[k]["action"].get<std::string>();
  return "";
}

void expect_clean_morning(const TestRunResult& run, const std::string& agenda) {
  EXPECT_EQ(run.summary["verdict"], "goals achieved, nothing shared with the human") << agenda;
  EXPECT_EQ(run.summary["success_degree"].get<double>(), 1.0) << agenda;
  EXPECT_EQ(run.summary["shared_room_minutes"].get<double>(), 0.0) << agenda;
  EXPECT_EQ(run.summary["constraint_violation_seconds"], 0) << agenda;
  // The six agendas narrowed to Figure 8's two, and the monitor replanned with just those.
  EXPECT_NE(run.output.find("replan (decision): A1 0.50, A2 0.50"), std::string::npos) << run.output;
}

TEST(TestRun, TheRelaxBranchMattersA1SeesItCompleteA2DoesNot) {
  const TestRunResult a1 = run_test_run("A1");
  const TestRunResult a2 = run_test_run("A2");
  expect_clean_morning(a1, "A1");
  expect_clean_morning(a2, "A2");

  // A1: the branch taken on the observed end of relax, printed in the human's terms.
  std::size_t taken = a1.events.size();
  for (std::size_t i = 0; i < a1.events.size(); ++i) {
    const json& e = a1.events[i];
    if (e["kind"] == "policy-edge" && e["branch"] == "true" && e.value("observed", "").find("relax") != std::string::npos) {
      taken = i;
      break;
    }
  }
  ASSERT_LT(taken, a1.events.size()) << "A1 never branched on relax:\n" << a1.output;
  const json& b = a1.events[taken];
  EXPECT_NE(a1.output.find("branch " + b["edge"].get<std::string>() + ": relax"), std::string::npos) << a1.output;
  EXPECT_NE(a1.output.find("10:"), std::string::npos) << "times of day (clock: 08:00)\n" << a1.output;

  // A2: the same node of the same policy at the same moment (the runs are identical until
  // A1's news ends), the other edge: nothing observed.
  std::size_t other = a2.events.size();
  for (std::size_t i = 0; i < a2.events.size(); ++i) {
    const json& e = a2.events[i];
    if (e["kind"] == "policy-edge" && e["t"] == b["t"] && e["node"] == b["node"]) other = i;
  }
  ASSERT_LT(other, a2.events.size()) << "A2 did not reach A1's branch node:\n" << a2.output;
  const json& a = a2.events[other];
  EXPECT_EQ(a["branch"], "true");
  EXPECT_NE(a["edge"], b["edge"]);
  EXPECT_EQ(a["observations"], "[]");

  // The two branches' next robot actions differ: what the robot does depends on RELAX.
  const std::string after_b = next_action(a1, taken);
  const std::string after_a = next_action(a2, other);
  EXPECT_EQ(after_b, "robot-move(livingroom)") << a1.output;
  EXPECT_EQ(after_a, "robot-wait") << a2.output;
  EXPECT_NE(after_a, after_b);
}

}  // namespace
}  // namespace cohabit::scenarios
