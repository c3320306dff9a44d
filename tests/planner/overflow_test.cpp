// Tests that arithmetic on the user's numbers never wraps (issue 14, item 2): constant sums and
// sums whose operands' ranges can leave the planner's 32-bit integers are errors at their place;
// range bounds, durations and clocks are bounded so that the planner's own time arithmetic stays
// exact; the human's clock is advanced in 64 bits.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner/reference.h"
#include "planner/space.h"
#include "tests/planner/spec_builder.h"

namespace cohabit::planner {
namespace {

using test::errors_of;
using test::ground_ok;
using test::household;
using test::N;
using test::SpecBuilder;
using test::T;
using Errors = std::vector<std::string>;

/// 1-based column of the `n`-th (from 0) occurrence of `part` in `text`, placed at column `col`.
int col_of(const std::string& text, const std::string& part, int n, int col) {
  std::size_t at = text.find(part);
  for (int i = 0; i < n; ++i) at = text.find(part, at + 1);
  return col + static_cast<int>(at);
}

const std::string kRange = ", outside -2147483648..2147483647, the planner's integers";

TEST(Overflow, AConstantSumThatLeavesTheIntegersIsAnErrorAtItsPlace) {
  // 4294967311 wraps to 15 in 32 bits: the duration used to be 15 minutes.
  const std::string d = "1000000000+1000000000+1000000000+1000000000+294967311";
  SpecBuilder b = household();
  b.robot_action("wait", T(d, 7, 14));
  const std::string down = "0 - 1000000000 - 1000000000 - 1000000000";
  b.goal("g", T("dirt(r1) = " + down, 8, 10), 1.0);
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:" + std::to_string(col_of(d, "1000000000", 2, 14)) +
                                  ": integer overflow: the sum up to here is 3000000000" + kRange,
                              "8:" + std::to_string(col_of("dirt(r1) = " + down, "1000000000", 2, 10)) +
                                  ": integer overflow: the sum up to here is -3000000000" + kRange,
                          }));
}

TEST(Overflow, ASumWhoseRangeCanLeaveTheIntegersIsAnError) {
  // dirt(r1) is 0..3: the sum can reach 3000000003. It used to wrap and make the goal true.
  const std::string g = "dirt(r1) + 1000000000 + 1000000000 + 1000000000 < 0";
  SpecBuilder b = household();
  b.goal("g", T(g, 7, 10), 1.0);
  // `time` is taken to range over -1e9..2e9 (planner/types.h).
  b.constraint("c", T("time + 200000000 > request-time", 8, 10));
  const std::string e = "dirt(r1) := dirt(r1) + 1000000000 + 1000000000 + 1000000000";
  SpecBuilder::effects(b.robot_action("grow", "1"), {T(e, 9, 5)});
  EXPECT_EQ(errors_of(b), (Errors{
                              "9:" + std::to_string(col_of(e, "1000000000", 2, 5)) +
                                  ": integer overflow: the sum up to here can reach 3000000003 (from the ranges of what "
                                  "it reads)" + kRange,
                              "7:" + std::to_string(col_of(g, "1000000000", 2, 10)) +
                                  ": integer overflow: the sum up to here can reach 3000000003 (from the ranges of what "
                                  "it reads)" + kRange,
                              "8:17: integer overflow: the sum up to here can reach 2200000000 (from the ranges of what "
                              "it reads)" + kRange,
                          }));
}

TEST(Overflow, NegationAndDefinitionsAreChecked) {
  SpecBuilder b = household();
  b.goal("neg", T("dirt(r1) = -(0 - 1000000000 - 1000000000 - 147483648)", 7, 10), 0.5);
  // A definition used twice in a sum doubles: hash-consing would hide it, the ranges do not.
  b.definition("big", "1000000000 + dirt(r1)");
  b.definition("thrice", T("big + big + big", 8, 3));
  b.goal("def", "thrice > 0", 0.5);
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:21: integer overflow: the negation is 2147483648" + kRange,
                              "8:15: integer overflow: the sum up to here can reach 3000000009 (from the ranges of what "
                              "it reads)" + kRange,
                          }));
}

TEST(Overflow, SumsThatFitAreExact) {
  SpecBuilder b = household();
  b.init("dirt(r1)", "3");
  b.goal("big", "dirt(r1) + 1000000000 + 1000000000 - 1000000000 - 1000000000 + 1000000000 - 3 = 1000000000", 0.5);
  b.goal("low", "0 - 1000000000 - 1000000000 - 147483648 < dirt(r1)", 0.5);
  const auto p = ground_ok(b);
  ASSERT_TRUE(p);
  for (const Goal& g : p->goals) EXPECT_TRUE(p->pool.holds(g.formula, p->initial_states[0].values, 0, *p)) << g.name;
}

TEST(Overflow, RangeBoundsAreAsLargeAsLiterals) {
  SpecBuilder b = household();
  b.function("huge", T("int -9223372036854775808..9223372036854775807", 7, 10));
  b.function("past-long", T("int 0..99999999999999999999", 8, 10));
  b.function("just-over", T("int 0..1000000001", 9, 10));
  b.function("widest", "int -1000000000..1000000000");
  b.function("spaced", "int  -5 ..  +5 ");
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:10: range 'int -9223372036854775808..9223372036854775807' is too large: the bounds "
                              "must be within -1000000000..1000000000",
                              "8:10: range 'int 0..99999999999999999999' is too large: the bounds must be within "
                              "-1000000000..1000000000",
                              "9:10: range 'int 0..1000000001' is too large: the bounds must be within "
                              "-1000000000..1000000000",
                          }));
  SpecBuilder ok = household();
  ok.function("widest", "int -1000000000..1000000000").function("spaced", "int  -5 ..  +5 ");
  const auto p = ground_ok(ok);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->functions.back().range.lo, -5);
  EXPECT_EQ(p->functions.back().range.hi, 5);
  EXPECT_EQ(p->functions[p->functions.size() - 2].range.lo, -1000000000);
}

TEST(Overflow, DurationsAndClocksStayWithinTheLatestHorizon) {
  SpecBuilder b = household();
  b.robot_action("long", T("1000000000 + 1000000000", 7, 14));
  b.spec.horizon = N(2e9, 8, 10);
  b.spec.robot_time = N(5e9, 9, 13);
  b.spec.human_time = N(1000000001, 10, 13);
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:14: a duration must be at most 1000000000 minutes, got 2000000000",
                              "9:13: robot-time must be at most 1000000000 minutes, got 5000000000",
                              "10:13: human-time must be at most 1000000000 minutes, got 1000000001",
                              "8:10: horizon must be at most 1000000000 minutes, got 2000000000",
                          }));
}

TEST(Overflow, ADefaultHorizonPastTheLatestIsAnError) {
  SpecBuilder b = household();
  b.human_action("sleep", "1000000000");
  b.agenda(T("short", 7, 5), 0.5, {"sleep"});
  b.agenda(T("long", 8, 5), 0.5, {"sleep", "sleep", "sleep"});
  EXPECT_EQ(errors_of(b), (Errors{"8:5: agenda 'long' ends at minute 3000000000, after the latest horizon "
                                  "(1000000000): give a 'horizon' or shorten its actions"}));
  b.spec.horizon = N(100, 9, 10);
  const auto p = ground_ok(b);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->agendas[1].duration(p->human_actions), 3000000000);
  EXPECT_EQ(p->longest_agenda_end_exact(), 3000000000);
  EXPECT_EQ(p->longest_agenda_end(), 1000000000);  // clamped: a horizon set from it stays exact
}

/// Both clocks near 1e9, two human actions of 1e9 minutes, one robot action of 1e9 minutes: the
/// robot's action ends at 1999999999, the first human action with it; the second would end at
/// 2999999999, which is no Time: in 32 bits it wrapped below the robot's end and "completed".
SpecBuilder late_clocks() {
  SpecBuilder b = household();
  b.robot_action("wait", "1000000000");
  b.human_action("h1", "1000000000");
  b.human_action("h2", "1000000000");
  b.agenda("a", 1.0, {"h1", "h2"});
  b.spec.horizon = N(1e9, 7, 10);
  b.spec.robot_time = N(999999999, 8, 10);
  b.spec.human_time = N(999999999, 9, 10);
  b.goal("g", "robot-in = dock", 1.0);
  return b;
}

TEST(Overflow, TheHumansClockDoesNotWrapInTheReferenceModel) {
  const auto p = ground_ok(late_clocks());
  ASSERT_TRUE(p);
  const ReferenceModel model(*p, false);
  const auto b0 = model.initial();
  ASSERT_EQ(b0.size(), 1u);
  const auto branches = model.branches(b0[0].first, 0);
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_EQ(branches[0].next.rt, 1999999999);
  EXPECT_EQ(branches[0].next.ht, 1999999999);
  EXPECT_EQ(branches[0].next.agenda.size(), 1u);  // h2 is still to come
}

TEST(Overflow, TheHumansClockDoesNotWrapInTheSearchSpace) {
  const auto p = ground_ok(late_clocks());
  ASSERT_TRUE(p);
  Space space(*p);
  const BeliefId b0 = space.initial_belief();
  const Expansion ex = space.expand(b0, 0);
  ASSERT_EQ(ex.status, ExpandStatus::Ok);
  ASSERT_EQ(ex.edges.size(), 1u);
  const auto entries = space.belief(ex.edges[0].target);
  ASSERT_EQ(entries.size(), 1u);
  const Situation& s = space.situation(entries[0].situation);
  EXPECT_EQ(s.rt, 1999999999);
  EXPECT_EQ(s.ht, 1999999999);
  EXPECT_NE(s.rest, 0);  // h2 is still to come
}

}  // namespace
}  // namespace cohabit::planner
