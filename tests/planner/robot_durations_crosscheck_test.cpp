// Cross-checks of the search on problems with uncertain ROBOT durations (docs/planner.md D3): a
// robot action with a duration distribution branches over its points, each unfolded with its own
// end, and the successors are grouped by (observation sequence, end time), so a policy may act
// differently on an early and a late end that look alike. The problems are those of
// durations_crosscheck_test.cpp (same seeds, same draws), with some robot actions (move, clean,
// wait, look) given 1- to 3-point distributions by further draws (durations_generator.h,
// add_robot_durations), in about a third of them the human durations fixed at their maxima so
// that only the robot's vary, and the horizon at most 6 to 14 minutes away. For every problem:
//   (a) brute force (no pruning) and the pruned search find the same value and cost, without and
//       (every third problem) with search control, which never raises the value;
//   (b) every policy passes the independent checker (planner/evaluator.h, which re-derives every
//       belief and end time from the reference semantics), and every edge of the policy ends a
//       point of its action's duration after the node's time;
//   (c) Monte Carlo runs of the policy (planner/montecarlo.h, drawing the robot's durations too and
//       following the edge of the drawn end) agree with its value within 4 standard errors, and
//       with its cost;
//   (d) the same problem with every robot duration fixed at its maximum (the distributions
//       cleared) passes (a) to (c) too, and its policies never tell two ends apart.
// The generator is checked to exercise D3: many policies have a node whose successors share their
// observations but not their end time (and on many of those the robot acts differently on the
// two), and on many the robot's distributions change the optimum.
// Hand-made problems have their values worked out by hand below: a dash that may take so long
// that it would enter the kitchen after the human (inadmissible: the robot pays for a safe move
// instead, or dashes when she comes late enough and moves back only after a slow dash), and a
// clean of 2 or 5 minutes after which the robot docks only if it ended early enough.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/durations_generator.h"
#include "tests/planner/policy_check_text.h"
#include "tests/planner/problems.h"

namespace cohabit::planner {
namespace {

using testing::check_report;
using fixtures::Builder;
using nlohmann::json;

using namespace durations_testing;

constexpr int kProblems = 250;
/// The human crosscheck's first seed: problem i is its problem i with robot distributions added.
constexpr std::uint64_t kSeed = 7000;

/// Whether some node has two edges with the same observation sequence whose targets differ in
/// time: the policy tells apart two ends of the robot's own action (D3). With `acting`, the two
/// targets must also take different actions.
bool branches_on_end(const json& policy, bool acting) {
  for (const json& n : policy["nodes"]) {
    std::map<std::string, std::vector<const json*>> by_obs;
    for (const json& e : n["edges"])
      by_obs[e["observations"].dump()].push_back(&policy["nodes"][e["target"].get<std::size_t>()]);
    for (const auto& [obs, targets] : by_obs)
      for (const json* x : targets)
        for (const json* y : targets)
          if (x->at("time") != y->at("time") && (!acting || x->at("action") != y->at("action"))) return true;
  }
  return false;
}

/// (b) Every edge of the policy ends a point of its action's duration after its node's time.
void expect_ends_are_points(const Problem& p, const json& policy) {
  std::map<std::string, std::set<Time>> points;
  for (const Action& a : p.robot_actions)
    for (const DurationPoint& d : duration_points(a)) points[a.name].insert(d.minutes);
  for (const json& n : policy["nodes"]) {
    if (n["edges"].empty()) continue;
    const std::set<Time>& allowed = points.at(n["action"].get<std::string>());
    for (const json& e : n["edges"]) {
      const Time took = policy["nodes"][e["target"].get<std::size_t>()]["time"].get<Time>() - n["time"].get<Time>();
      EXPECT_TRUE(allowed.count(took)) << "node " << n["id"] << " (" << n["action"] << ") has an edge " << took
                                       << " minutes later";
    }
  }
}

TEST(RobotDurationsCrosscheck, TheGeneratorIsDeterministicAndExtendsTheHumanOne) {
  const Generated a = random_problem(5, true), b = random_problem(5, true);
  EXPECT_EQ(solve(*ground_generated(a), false, true).policy, solve(*ground_generated(b), false, true).policy);
  // The robot path draws the human crosscheck's problem first: the same agendas, initial state,
  // goals and constraints, the same robot actions up to their distributions.
  for (int i = 0; i < 40; ++i) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(i);
    const Generated h = random_problem(seed), r = random_problem(seed, true);
    const ProblemSpec &hs = h.builder.spec, &rs = r.builder.spec;
    EXPECT_EQ(rs.name, "random-robot-durations-" + std::to_string(seed));
    ASSERT_EQ(hs.agendas.size(), rs.agendas.size());
    for (std::size_t k = 0; k < hs.agendas.size(); ++k) {
      ASSERT_EQ(hs.agendas[k].actions.size(), rs.agendas[k].actions.size());
      for (std::size_t j = 0; j < hs.agendas[k].actions.size(); ++j)
        EXPECT_EQ(hs.agendas[k].actions[j].text, rs.agendas[k].actions[j].text);
    }
    ASSERT_EQ(hs.initial_state.size(), rs.initial_state.size());
    for (std::size_t k = 0; k < hs.initial_state.size(); ++k) {
      EXPECT_EQ(hs.initial_state[k].first.text, rs.initial_state[k].first.text);
      EXPECT_EQ(hs.initial_state[k].second.text, rs.initial_state[k].second.text);
    }
    // The horizon, explicit, no later than the human crosscheck's (when it has one).
    ASSERT_TRUE(rs.horizon.has_value());
    EXPECT_FALSE(r.default_horizon);
    if (hs.horizon) {
      EXPECT_LE(rs.horizon->value, hs.horizon->value);
    }
    EXPECT_EQ(hs.goals.size(), rs.goals.size());
    EXPECT_EQ(hs.constraints.size(), rs.constraints.size());
    ASSERT_EQ(hs.robot_actions.size(), rs.robot_actions.size());
    for (std::size_t k = 0; k < hs.robot_actions.size(); ++k) {
      EXPECT_EQ(hs.robot_actions[k].signature.text, rs.robot_actions[k].signature.text);
      EXPECT_EQ(hs.robot_actions[k].duration.text, rs.robot_actions[k].duration.text);
      EXPECT_FALSE(hs.robot_actions[k].distribution.has_value());
    }
    EXPECT_EQ(h.starts, r.starts);
    if (r.fixed_humans) {
      EXPECT_TRUE(r.first_durations.empty());
    } else {
      EXPECT_EQ(h.first_durations, r.first_durations);
    }
  }
}

TEST(RobotDurationsCrosscheck, TheGeneratedDistributionsAreGrounded) {
  // The spec's `{minutes: probability}` on a robot action reaches Action::durations as written (a
  // one-point distribution none: the fixed model), its maximum as Action::duration; fixed humans
  // have no uncertain duration left.
  int uncertain = 0, one_point = 0, fixed_humans = 0;
  for (int i = 0; i < kProblems; ++i) {
    const Generated g = random_problem(kSeed + static_cast<std::uint64_t>(i), true);
    const auto p = ground_generated(g);
    ASSERT_TRUE(has_uncertain_robot_durations(p->robot_actions));
    EXPECT_EQ(has_uncertain_durations(p->human_actions, p->agendas), !g.fixed_humans);
    fixed_humans += g.fixed_humans ? 1 : 0;
    for (const ActionSpec& spec : g.builder.spec.robot_actions) {
      if (!spec.distribution) continue;
      const std::string stem = spec.signature.text.substr(0, spec.signature.text.find('('));
      for (const Action& a : p->robot_actions) {
        if (a.name.substr(0, a.name.find('(')) != stem) continue;
        const DurationDistribution pts = duration_points(a);
        ASSERT_EQ(pts.size(), spec.distribution->points.size()) << a.name;
        EXPECT_EQ(a.durations.empty(), pts.size() == 1) << a.name;
        for (std::size_t k = 0; k < pts.size(); ++k) {
          EXPECT_EQ(pts[k].minutes, spec.distribution->points[k].first.value) << a.name;
          EXPECT_NEAR(pts[k].probability, spec.distribution->points[k].second.value, 1e-12) << a.name;
        }
        EXPECT_EQ(a.duration, pts.back().minutes) << a.name;
        (pts.size() > 1 ? uncertain : one_point) += 1;
      }
    }
  }
  EXPECT_GT(uncertain, kProblems);
  EXPECT_GT(one_point, kProblems / 10);
  EXPECT_GE(fixed_humans, kProblems / 5);
  EXPECT_LE(fixed_humans, kProblems / 2);
}

TEST(RobotDurationsCrosscheck, RandomProblems) {
  const auto t0 = std::chrono::steady_clock::now();
  int on_end = 0, acts_on_end = 0, on_end_fixed_humans = 0, branching = 0, acting = 0, differs = 0, fixed_humans = 0;
  std::size_t nodes = 0;
  for (int i = 0; i < kProblems; ++i) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(i);
    SCOPED_TRACE("random problem " + std::to_string(i) + " (seed " + std::to_string(seed) + ", robot durations)");
    const auto t1 = std::chrono::steady_clock::now();
    const Generated g = random_problem(seed, true);
    const auto p = ground_generated(g);
    ASSERT_TRUE(has_uncertain_robot_durations(p->robot_actions));
    fixed_humans += g.fixed_humans ? 1 : 0;

    const Result r = check_problem(*p, false, static_cast<std::uint64_t>(i), 1000);
    EXPECT_EQ(writes_d(r.policy), !g.fixed_humans);
    expect_ends_are_points(*p, r.policy);
    if (i % 3 == 0) {
      const Result c = check_problem(*p, true, static_cast<std::uint64_t>(i) + 1000000, 300);
      EXPECT_LE(c.value, r.value + 1e-9);
      expect_ends_are_points(*p, c.policy);
    }

    // (d) The same problem with every robot duration fixed at its maximum.
    const auto fixed = ground_generated(g);
    fix_robot_durations(*fixed);
    ASSERT_FALSE(has_uncertain_robot_durations(fixed->robot_actions));
    const Result f = [&] {
      SCOPED_TRACE("robot durations fixed at their maxima");
      return check_problem(*fixed, false, static_cast<std::uint64_t>(i) + 2000000, 300);
    }();
    EXPECT_FALSE(branches_on_end(f.policy, false));
    expect_ends_are_points(*fixed, f.policy);

    if (branches_on_end(r.policy, false)) {
      ++on_end;
      on_end_fixed_humans += g.fixed_humans ? 1 : 0;
    }
    if (branches_on_end(r.policy, true)) ++acts_on_end;
    if (branches(r.policy)) ++branching;
    if (r.policy["nodes"].size() > 1) ++acting;
    if (std::fabs(r.value - f.value) > 1e-9 || std::fabs(r.cost - f.cost) > 1e-9) ++differs;
    nodes += r.policy["nodes"].size();
    if (std::getenv("CROSSCHECK_VERBOSE"))
      std::printf("problem %d: value %.4f cost %.4f nodes %zu (robot fixed: %.4f %.4f) %.3f s%s%s\n", i, r.value,
                  r.cost, r.policy["nodes"].size(), f.value, f.cost,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(), branches_on_end(r.policy, false) ? " on-end" : "",
                  g.fixed_humans ? " fixed-humans" : "");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "robot durations crosscheck: %d problems in %.1f s (%d with the human durations fixed); %d policies act, %d "
      "branch; %d tell two ends of a robot action apart (%d with fixed humans), %d acting differently on them; %d "
      "differ from the optimum with robot durations at their maxima; %zu nodes\n",
      kProblems, seconds, fixed_humans, acting, branching, on_end, on_end_fixed_humans, acts_on_end, differs, nodes);
  // The problems exercise D3, not just the fixed robot in disguise.
  EXPECT_GE(on_end, kProblems / 4);
  EXPECT_GE(on_end_fixed_humans, kProblems / 20);
  EXPECT_GE(acts_on_end, kProblems / 8);
  EXPECT_GE(acting, kProblems / 2);
  EXPECT_GE(branching, kProblems / 3);
  EXPECT_GE(differs, kProblems / 5);
}

// --- Hand-made ---------------------------------------------------------------------------------

/// The cup: she is in the hall and walks into the kitchen (`walk` minutes), then cooks there, 20
/// minutes. The robot, docked, may fetch the cup from the kitchen (`grab`, 1 minute, free) and come
/// back, never in a room with her: `dash(to)` lasts 1 or 5 minutes (0.5 each) at cost 1, `move(to)`
/// (with `with_move`) 1 minute at cost 3. Goals: the cup 0.6, docked 0.4. Horizon 20.
Builder cup(Time walk, bool with_move) {
  Builder b("cup");
  b.type("room").type("location", {"room"});
  b.objects("room", {"kitchen", "hall"}).objects("location", {"dock"});
  b.function("robot-in", "location").function("human-in", "location").function("has-cup", "bool");
  b.robot("dash(to: location)", "5", "not (robot-in = to)", "1", {"robot-in := to"}).distribution =
      duration_spec({{1, 0.5}, {5, 0.5}});
  if (with_move) b.robot("move(to: location)", "1", "not (robot-in = to)", "3", {"robot-in := to"});
  b.robot("grab", "1", "robot-in = kitchen and not has-cup", "0", {"has-cup := true"});
  b.human("walk", std::to_string(walk), {"human-in := kitchen"});
  b.human("cook", "20");
  b.agenda("dinner", 1.0, {"walk", "cook"});
  b.init("robot-in", "dock").init("human-in", "hall").init("has-cup", "false");
  b.goal("cup", "has-cup", 0.6);
  b.goal("docked", "robot-in = dock", 0.4);
  b.constraint("never-together", "forall r: not (robot-in = r and human-in = r)");
  b.horizon(20);
  return b;
}

/// The actions of the policy's nodes, by time, along every path.
std::set<std::pair<Time, std::string>> timed_actions(const json& policy) {
  std::set<std::pair<Time, std::string>> out;
  for (const json& n : policy["nodes"]) out.insert({n["time"].get<Time>(), n["action"].get<std::string>()});
  return out;
}

TEST(RobotDurationsHandMade, TheSlowPointWouldMeetHerSoTheRobotPaysForTheSafeMove) {
  // She enters the kitchen at 4. A dash in ends at 1 or 5: at 5 she has been there since 4, so on
  // that point's timeline the constraint fails, and the dash is not admissible at all. A dash out
  // of the kitchen from 2 (after move in 0-1, grab 1-2) ends at 3 or 7: at 4 the robot would still
  // be there on the slow point. So: move in 0-1, grab 1-2, move out 2-3 (docked before she comes):
  // both goals, 1, at cost 3 + 0 + 3 = 6.
  const auto p = fixtures::ground_or_throw(cup(4, true).spec);
  ASSERT_TRUE(has_uncertain_robot_durations(p->robot_actions));
  ASSERT_FALSE(has_uncertain_durations(p->human_actions, p->agendas));
  for (const bool prune : {true, false}) {
    SCOPED_TRACE(prune ? "pruned" : "brute force");
    const Result r = solve(*p, false, prune);
    EXPECT_EQ(r.status, SearchStatus::Optimal);
    EXPECT_NEAR(r.value, 1.0, 1e-12);
    EXPECT_NEAR(r.cost, 6.0, 1e-12);
    EXPECT_TRUE(r.check.ok) << check_report(r.check);
    EXPECT_EQ(timed_actions(r.policy),
              (std::set<std::pair<Time, std::string>>{{0, "move(kitchen)"}, {1, "grab"}, {2, "move(dock)"}, {3, "success"}}));
    const MonteCarloResult mc = simulate_policy(*p, r.policy, 17, 2000);
    expect_agrees(mc.mean_value, mc.value_stderr, 1.0, 2000, "value");
    expect_agrees(mc.mean_cost, mc.cost_stderr, 6.0, 2000, "cost");
  }
  // With the dash alone the robot can never fetch the cup: it stays docked, 0.4 at cost 0.
  const Result dash_only = solve(*fixtures::ground_or_throw(cup(4, false).spec), false, true);
  EXPECT_NEAR(dash_only.value, 0.4, 1e-12);
  EXPECT_NEAR(dash_only.cost, 0.0, 1e-12);
  EXPECT_EQ(dash_only.policy["nodes"].size(), 1u);
  EXPECT_TRUE(dash_only.check.ok) << check_report(dash_only.check);
  EXPECT_NEAR(solve(*fixtures::ground_or_throw(cup(4, false).spec), false, false).value, 0.4, 1e-12);
  // Dashes fixed at their maximum (5) are no use either: the same 1 at cost 6.
  auto at_max = fixtures::ground_or_throw(cup(4, true).spec);
  fix_robot_durations(*at_max);
  const Result m = solve(*at_max, false, true);
  EXPECT_NEAR(m.value, 1.0, 1e-12);
  EXPECT_NEAR(m.cost, 6.0, 1e-12);
}

TEST(RobotDurationsHandMade, TheRobotDashesAndMovesBackOnlyAfterASlowDash) {
  // She enters the kitchen at 8. Dash in (cost 1), ending at 1 or 5 (0.5 each), then grab:
  //   - at 1: grab 1-2, dash out 2-3 or 2-7, before 8 either way: cost 1;
  //   - at 5: grab 5-6; a dash out could end at 11, after she came, so it is not admissible:
  //     move out 6-7, cost 3.
  // Both goals on every path: value 1, cost 1 + 0.5 * 1 + 0.5 * 3 = 3. Moving in (cost 3) and
  // dashing out (from 2, ending at 3 or 7) costs 4, dashing both ways is not admissible.
  // The two ends of the first dash look alike (no observation): only the end time tells them apart.
  const auto p = fixtures::ground_or_throw(cup(8, true).spec);
  for (const bool prune : {true, false}) {
    SCOPED_TRACE(prune ? "pruned" : "brute force");
    const Result r = solve(*p, false, prune);
    EXPECT_EQ(r.status, SearchStatus::Optimal);
    EXPECT_NEAR(r.value, 1.0, 1e-12);
    EXPECT_NEAR(r.cost, 3.0, 1e-12);
    EXPECT_TRUE(r.check.ok) << check_report(r.check);
    EXPECT_TRUE(branches_on_end(r.policy, false));  // the targets both grab: they differ after
    const json& nodes = r.policy["nodes"];
    const json& root = nodes[r.policy["root"].get<std::size_t>()];
    EXPECT_EQ(root["action"], "dash(kitchen)");
    ASSERT_EQ(root["edges"].size(), 2u);
    EXPECT_EQ(root["edges"][0]["observations"], root["edges"][1]["observations"]);
    std::map<Time, std::string> after_grab;  // the time of the grab's end -> the way out
    for (const json& e : root["edges"]) {
      EXPECT_NEAR(e["probability"].get<double>(), 0.5, 1e-12);
      const json& in = nodes[e["target"].get<std::size_t>()];
      EXPECT_EQ(in["action"], "grab");
      ASSERT_EQ(in["edges"].size(), 1u);
      const json& out = nodes[in["edges"][0]["target"].get<std::size_t>()];
      after_grab[out["time"].get<Time>()] = out["action"].get<std::string>();
      EXPECT_NEAR(out["value"].get<double>(), 1.0, 1e-12);
    }
    EXPECT_EQ(after_grab, (std::map<Time, std::string>{{2, "dash(dock)"}, {6, "move(dock)"}}));
    const MonteCarloResult mc = simulate_policy(*p, r.policy, 23, 4000);
    expect_agrees(mc.mean_value, mc.value_stderr, 1.0, 4000, "value");
    expect_agrees(mc.mean_cost, mc.cost_stderr, 3.0, 4000, "cost");
  }
  // With dashes fixed at 5: dash in 0-5, grab, move out 6-7 (or move in, grab, dash out 2-7): cost 4.
  auto at_max = fixtures::ground_or_throw(cup(8, true).spec);
  fix_robot_durations(*at_max);
  for (const bool prune : {true, false}) {
    const Result m = solve(*at_max, false, prune);
    EXPECT_NEAR(m.value, 1.0, 1e-12);
    EXPECT_NEAR(m.cost, 4.0, 1e-12);
    EXPECT_TRUE(m.check.ok) << check_report(m.check);
    EXPECT_FALSE(branches_on_end(m.policy, false));
  }
}

/// The kitchen again: she cooks there for 6 minutes, then goes to the hall and eats, 20. The robot,
/// docked, must clean the kitchen (dirt 1) never in a room with her: move 1 minute (cost 1), clean
/// 2 or 5 minutes (0.5 each; cost 1), wait 1 (cost 0). Goals: kitchen clean 0.5, docked 0.5.
/// Horizon 10: no robot action may start at 10 or later.
Builder slow_clean() {
  Builder b("slow-clean");
  b.type("room").type("location", {"room"});
  b.objects("room", {"kitchen", "hall"}).objects("location", {"dock"});
  b.function("robot-in", "location").function("human-in", "location").function("dirt(room)", "int 0..1");
  b.robot("robot-move(to: location)", "1", "not (robot-in = to)", "1", {"robot-in := to"});
  b.robot("robot-clean(r: room)", "5", "robot-in = r and dirt(r) > 0", "1", {"dirt(r) := dirt(r) - 1"}).distribution =
      duration_spec({{2, 0.5}, {5, 0.5}});
  b.robot("robot-wait", "1", "", "0");
  b.human("cook", "6", {"human-in := hall"});
  b.human("eat", "20");
  b.agenda("dinner", 1.0, {"cook", "eat"});
  b.init("robot-in", "dock").init("human-in", "kitchen").init("dirt(kitchen)", "1").init("dirt(hall)", "0");
  b.goal("kitchen-clean", "dirt(kitchen) = 0", 0.5);
  b.goal("docked", "robot-in = dock", 0.5);
  b.constraint("never-together", "forall r: not (robot-in = r and human-in = r)");
  b.horizon(10);
  return b;
}

TEST(RobotDurationsHandMade, TheRobotDocksOnlyWhenItsCleanEndedEarly) {
  // She leaves the kitchen at 6: the robot may be in it from 6 (a tie counts as the human first),
  // so the clean starts at 6 at the earliest and ends at 8 or 11 (0.5 each):
  //   - at 8 (or 9, starting a minute later): dock (starts before 10): both goals, 1;
  //   - at 11 (12): no action may start any more: the kitchen is clean, 0.5.
  // Value 0.5 * 1 + 0.5 * 0.5 = 0.75 against 0.5 for staying docked; cost 1 + 1 + 0.5 * 1 = 2.5.
  const auto p = fixtures::ground_or_throw(slow_clean().spec);
  for (const bool prune : {true, false}) {
    SCOPED_TRACE(prune ? "pruned" : "brute force");
    const Result r = solve(*p, false, prune);
    EXPECT_EQ(r.status, SearchStatus::Optimal);
    EXPECT_NEAR(r.value, 0.75, 1e-12);
    EXPECT_NEAR(r.cost, 2.5, 1e-12);
    EXPECT_TRUE(r.check.ok) << check_report(r.check);
    EXPECT_TRUE(branches_on_end(r.policy, true));
    int cleans = 0;
    for (const json& n : r.policy["nodes"]) {
      if (n["action"] != "robot-clean(kitchen)") continue;
      ++cleans;
      const Time start = n["time"].get<Time>();
      EXPECT_GE(start, 6);
      ASSERT_EQ(n["edges"].size(), 2u);
      EXPECT_EQ(n["edges"][0]["observations"], n["edges"][1]["observations"]);
      for (const json& e : n["edges"]) {
        EXPECT_NEAR(e["probability"].get<double>(), 0.5, 1e-12);
        const json& next = r.policy["nodes"][e["target"].get<std::size_t>()];
        const Time end = next["time"].get<Time>();
        EXPECT_TRUE(end == start + 2 || end == start + 5) << end;
        if (end == start + 2) {
          EXPECT_EQ(next["action"], "robot-move(dock)");
          EXPECT_NEAR(next["value"].get<double>(), 1.0, 1e-12);
        } else {
          EXPECT_TRUE(next["edges"].empty());
          EXPECT_NEAR(next["value"].get<double>(), 0.5, 1e-12);
        }
      }
    }
    EXPECT_EQ(cleans, 1);
    const MonteCarloResult mc = simulate_policy(*p, r.policy, 31, 4000);
    expect_agrees(mc.mean_value, mc.value_stderr, 0.75, 4000, "value");
    expect_agrees(mc.mean_cost, mc.cost_stderr, 2.5, 4000, "cost");
  }
  // With the clean fixed at 5 it always ends at 11 or later: cleaning is worth 0.5, no more than
  // staying docked, which costs nothing.
  auto at_max = fixtures::ground_or_throw(slow_clean().spec);
  fix_robot_durations(*at_max);
  const Result m = solve(*at_max, false, false);
  EXPECT_NEAR(m.value, 0.5, 1e-12);
  EXPECT_NEAR(m.cost, 0.0, 1e-12);
  EXPECT_NEAR(solve(*at_max, false, true).value, 0.5, 1e-12);
}

}  // namespace
}  // namespace cohabit::planner
