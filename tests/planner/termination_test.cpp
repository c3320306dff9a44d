// Tests of Search::solve(const Termination&): each budget stops the search and names itself in
// SearchStats::stop_reason, a cancel flag stored by another thread stops a search under way, a
// second solve() is refused, and whatever stopped it, the policy still passes the checker.
#include "planner/termination.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "planner/evaluator.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/problems.h"

namespace cohabit::planner {
namespace {

/// A problem whose brute-force search takes far longer than the test waits: the vacuum example
/// with a horizon of 400 minutes.
std::unique_ptr<Problem> large_problem() {
  fixtures::Builder b = fixtures::vacuum_example();
  b.horizon(400);
  return fixtures::ground_or_throw(b.spec);
}

/// Solves the example with `t`; expects the budget `why` to stop it and a valid policy.
void expect_stopped_by(const Termination& t, StopReason why) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  Search s(*p, SearchOptions{});
  EXPECT_EQ(s.solve(t), SearchStatus::Budget);
  EXPECT_EQ(s.stats().stop_reason, why) << to_string(s.stats().stop_reason);
  const PolicyCheck c = check_policy(extract_policy(s), s);
  EXPECT_TRUE(c.ok) << to_string(why);
}

TEST(Termination, EachBudgetStopsTheSearchAndNamesItself) {
  expect_stopped_by(Termination::nodes(3), StopReason::nodes);
  Termination memory;
  memory.max_bytes = 1;
  expect_stopped_by(memory, StopReason::bytes);
  expect_stopped_by(Termination::seconds(0), StopReason::seconds);
  const std::atomic<bool> cancelled{true};
  Termination cancel;
  cancel.cancel = &cancelled;
  expect_stopped_by(cancel, StopReason::cancelled);
}

TEST(Termination, NamesAndDescriptions) {
  EXPECT_STREQ(to_string(StopReason::nodes), "node budget");
  EXPECT_STREQ(to_string(StopReason::bytes), "memory budget");
  EXPECT_STREQ(to_string(StopReason::seconds), "time budget");
  EXPECT_STREQ(to_string(StopReason::cancelled), "cancelled");
  EXPECT_EQ(describe(StopReason::nodes, Termination::nodes(2'000'000)), "the node budget (2000000 belief situations)");
  EXPECT_EQ(describe(StopReason::seconds, Termination::seconds(0.5)), "the time budget (0.5 s)");
  EXPECT_EQ(describe(StopReason::none, Termination{}), "");
}

TEST(Termination, BudgetsCombineToTheTighterOfEach) {
  const std::atomic<bool> flag{false};
  Termination c;
  c.cancel = &flag;
  const Termination t = Termination::nodes(10) | Termination::seconds(2) | Termination::nodes(20) | c;
  EXPECT_EQ(t.max_nodes, 10u);
  EXPECT_EQ(t.max_seconds, 2.0);
  EXPECT_EQ(t.max_bytes, Termination{}.max_bytes);
  EXPECT_EQ(t.cancel, &flag);
}

TEST(Termination, UnstoppedSearchHasNoStopReason) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  Search s(*p, SearchOptions{});
  EXPECT_EQ(s.solve(), SearchStatus::Optimal);
  EXPECT_EQ(s.stats().stop_reason, StopReason::none);
}

TEST(Termination, NodeBudgetIsDeterministic) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  Search a(*p, SearchOptions{}), b(*p, SearchOptions{});
  a.solve(Termination::nodes(40));
  b.solve(Termination::nodes(40));
  EXPECT_EQ(a.stats().expanded, b.stats().expanded);
  EXPECT_EQ(a.node(a.root()).value, b.node(b.root()).value);
  EXPECT_EQ(a.node(a.root()).cost, b.node(b.root()).cost);
}

TEST(Termination, ACancelFlagSetByAnotherThreadStopsTheSearch) {
  // Deterministic on any machine: the flag is stored by another thread before the search starts
  // (a timed cancel races with a search that may finish first on a fast or idle machine), and
  // the search reads it at its first check.
  const auto p = large_problem();
  SearchOptions brute;
  brute.prune = false;
  std::atomic<bool> cancel{false};
  std::thread canceller([&] { cancel.store(true); });
  canceller.join();
  Termination t = Termination::seconds(60);  // a safety net, not the expected stop
  t.cancel = &cancel;
  Search s(*p, brute);
  const SearchStatus status = s.solve(t);
  EXPECT_EQ(status, SearchStatus::Budget);
  EXPECT_EQ(s.stats().stop_reason, StopReason::cancelled);
  EXPECT_TRUE(check_policy(extract_policy(s), s).ok);
  // Without the flag the same search runs to its end.
  Search full(*p, brute);
  EXPECT_NE(full.solve(Termination::seconds(60)), SearchStatus::Budget);
  EXPECT_GT(full.stats().expanded, s.stats().expanded);
}

TEST(Termination, SolveTwiceIsRejected) {
  const auto p = fixtures::ground_or_throw(fixtures::vacuum_example().spec);
  Search s(*p, SearchOptions{});
  s.solve(Termination::nodes(2));
  EXPECT_THROW(s.solve(), std::logic_error);
}

}  // namespace
}  // namespace cohabit::planner
