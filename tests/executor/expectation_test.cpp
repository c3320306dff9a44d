// Judging an episode against a scenario's expectations (executor/expectation.h): every operator
// on numbers with the stated tolerance, words and branches by equality, figures a run does not
// measure, what measure() reads of an EpisodeResult, and the branches read from a run's log.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "executor/expectation.h"

namespace cohabit::executor {
namespace {

Bound bound(const std::string& figure, CompareOp op, const std::string& text) {
  Bound b;
  b.figure = figure;
  b.op = op;
  b.text = text;
  b.number = std::strtod(text.c_str(), nullptr);
  return b;
}

Measured number(double v) {
  Measured m;
  m.number = v;
  return m;
}

Measured words(std::vector<std::string> w) {
  Measured m;
  m.words = std::move(w);
  return m;
}

TEST(Expectation, EveryOperatorOnNumbers) {
  struct Row {
    CompareOp op;
    double measured;
    bool passed;
  };
  const std::vector<Row> rows = {
      {CompareOp::ge, 1.0, true},  {CompareOp::ge, 0.999, true},  {CompareOp::ge, 0.998, false},
      {CompareOp::le, 0.999, true}, {CompareOp::le, 1.0, false},  {CompareOp::eq, 0.999, true},
      {CompareOp::eq, 1.0, false},  {CompareOp::ne, 1.0, true},   {CompareOp::ne, 0.999, false},
      {CompareOp::gt, 1.0, true},   {CompareOp::gt, 0.999, false}, {CompareOp::lt, 0.5, true},
      {CompareOp::lt, 0.999, false}};
  for (const Row& r : rows) {
    const Verdict v = judge(bound("success-degree", r.op, "0.999"), number(r.measured));
    EXPECT_EQ(v.passed, r.passed) << r.measured << " " << to_string(r.op) << " 0.999";
    EXPECT_EQ(v.bound, std::string(to_string(r.op)) + " 0.999");
  }
}

TEST(Expectation, NumbersWithinTheToleranceCountAsEqual) {
  // 0.1 + 0.2 is not 0.3 in doubles; within 1e-9 of the bound it counts as equal.
  EXPECT_TRUE(judge(bound("success-degree", CompareOp::eq, "0.3"), number(0.1 + 0.2)).passed);
  EXPECT_TRUE(judge(bound("success-degree", CompareOp::le, "0.3"), number(0.1 + 0.2)).passed);
  EXPECT_FALSE(judge(bound("success-degree", CompareOp::gt, "0.3"), number(0.1 + 0.2)).passed);
  EXPECT_FALSE(judge(bound("shared-room-minutes", CompareOp::gt, "0"), number(1e-12)).passed);
  EXPECT_TRUE(judge(bound("shared-room-minutes", CompareOp::gt, "0"), number(1e-6)).passed);
  // Relative to large bounds: 1e-9 of 1e6 is 1e-3.
  EXPECT_TRUE(judge(bound("robot-distance-m", CompareOp::eq, "1000000"), number(1000000.0005)).passed);
  EXPECT_FALSE(judge(bound("robot-distance-m", CompareOp::eq, "1000000"), number(1000000.01)).passed);
}

TEST(Expectation, MeasuredFiguresAreShownWithTheBoundsDecimals) {
  EXPECT_EQ(judge(bound("success-degree", CompareOp::ge, "0.999"), number(1.0)).measured, "1.000");
  EXPECT_EQ(judge(bound("success-degree", CompareOp::ge, "0.99995"), number(0.99996)).measured, "0.99996");
  EXPECT_EQ(judge(bound("replans", CompareOp::ge, "1"), number(3)).measured, "3");
  EXPECT_EQ(judge(bound("shared-room-minutes", CompareOp::eq, "0"), number(12.25)).measured, "12.250");
}

TEST(Expectation, WordsAndBranchesByEquality) {
  EXPECT_TRUE(judge(bound("outcome", CompareOp::eq, "success"), words({"success"})).passed);
  EXPECT_FALSE(judge(bound("outcome", CompareOp::eq, "success"), words({"retreated"})).passed);
  EXPECT_TRUE(judge(bound("outcome", CompareOp::ne, "success"), words({"retreated"})).passed);
  const Measured taken = words({"nothing-observed", "relax-complete", "go(hall)-complete"});
  const Verdict v = judge(bound("branch-taken", CompareOp::eq, "relax-complete"), taken);
  EXPECT_TRUE(v.passed);
  EXPECT_EQ(v.measured, "nothing-observed,relax-complete,go(hall)-complete");
  EXPECT_FALSE(judge(bound("branch-taken", CompareOp::ne, "relax-complete"), taken).passed);
  EXPECT_FALSE(judge(bound("branch-taken", CompareOp::eq, "cook-complete"), taken).passed);
  const Verdict none = judge(bound("branch-taken", CompareOp::eq, "relax-complete"), words({}));
  EXPECT_FALSE(none.passed);
  EXPECT_EQ(none.measured, "none");
  EXPECT_TRUE(judge(bound("branch-taken", CompareOp::ne, "relax-complete"), words({})).passed);
}

TEST(Expectation, AFigureNotMeasuredFailsEveryBound) {
  Measured unknown;
  unknown.known = false;
  for (const CompareOp op : {CompareOp::ge, CompareOp::ne, CompareOp::lt}) {
    const Verdict v = judge(bound("activity-accuracy", op, "0.5"), unknown);
    EXPECT_FALSE(v.passed);
    EXPECT_EQ(v.measured, "not measured");
  }
}

TEST(Expectation, MeasureReadsTheEpisodeResult) {
  EpisodeResult r;
  r.outcome = RunOutcome::retreated;
  r.success_degree = 0.75;
  r.goals = {{"a", 0.5, true}, {"b", 0.25, true}, {"c", 0.25, false}};
  r.shared_room_minutes = 2.5;
  r.constraint_violation_seconds = 150;
  r.replan_count = 3;
  r.planning_status = planner::SearchStatus::Optimal;
  EXPECT_EQ(measure(r, {}, "outcome").words, std::vector<std::string>{"retreated"});
  EXPECT_DOUBLE_EQ(measure(r, {}, "success-degree").number, 0.75);
  EXPECT_DOUBLE_EQ(measure(r, {}, "goals-achieved").number, 2);
  EXPECT_DOUBLE_EQ(measure(r, {}, "shared-room-minutes").number, 2.5);
  EXPECT_DOUBLE_EQ(measure(r, {}, "constraint-violation-seconds").number, 150);
  EXPECT_DOUBLE_EQ(measure(r, {}, "replans").number, 3);
  EXPECT_EQ(measure(r, {}, "planning-status").words, std::vector<std::string>{"optimal"});
  EXPECT_EQ(measure(r, {"relax-complete"}, "branch-taken").words, std::vector<std::string>{"relax-complete"});
  // No recognizer: its figures are not measured.
  EXPECT_FALSE(measure(r, {}, "activity-accuracy").known);
  EXPECT_FALSE(measure(r, {}, "agenda-delay-minutes").known);
  r.recognition = RecognitionScore{};
  r.recognition->slices = 10;
  r.recognition->activity_correct = 9;
  EXPECT_DOUBLE_EQ(measure(r, {}, "activity-accuracy").number, 0.9);
  EXPECT_FALSE(measure(r, {}, "agenda-delay-minutes").known);  // the agendas never parted
  // Every figure of the list can be measured; a name not in it is a bug of the caller.
  for (const FigureInfo& f : expect_figures()) EXPECT_NO_THROW((void)measure(r, {}, f.name)) << f.name;
  EXPECT_THROW((void)measure(r, {}, "no-such-figure"), std::invalid_argument);
}

TEST(Expectation, BranchesTakenComeFromThePolicyEdgesThatBranched) {
  sim::EventLog log;
  log.record(1000, "policy-edge", "robot").with("node", 1).with("branch", false);
  log.record(2000, "policy-edge", "robot").with("node", 2).with("branch", true).with("edge", "a");
  log.record(3000, "policy-edge", "robot").with("node", 3).with("branch", true).with("edge", "b").with("observed", "relax, go(hall)");
  log.record(4000, "policy-node", "robot").with("action", "robot-wait");
  EXPECT_EQ(branches_taken(log), (std::vector<std::string>{"nothing-observed", "relax-complete", "go(hall)-complete"}));
}

}  // namespace
}  // namespace cohabit::executor
