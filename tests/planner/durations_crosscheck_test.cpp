// Cross-checks of the search on problems with uncertain human durations (docs/planner.md D1, D2,
// D4): the checks crosscheck_test.cpp makes of the fixed model, on 300 small random vacuum-style
// problems whose human actions last one of two or three drawn points (seeded, so every run sees
// the same problems), some agendas with a forecast for their first action (`first_durations`) or
// an action already under way when the robot starts (`start` before robot-time). For every problem:
//   (a) brute force (no pruning) and the pruned search find the same value and cost, without and
//       (every third problem) with search control, which never raises the value;
//   (b) every policy passes the independent checker (planner/evaluator.h), which re-derives every
//       belief, drawn duration `d` included, from the reference semantics;
//   (c) Monte Carlo runs of the policy (planner/montecarlo.h, drawing each duration as the human
//       starts the action) agree with its value within 4 standard errors, and with its cost;
//   (d) the same problem with every duration fixed at its maximum (the distributions cleared)
//       passes (a) to (c) too.
// The generator is checked to exercise the new semantics: most policies hold beliefs that mix
// several drawn durations of the same remaining agenda, at the root and after the robot has acted
// (a duration drawn mid-plan), many branch, and on many the distributions change the optimum.
// Hand-made problems have their values worked out by hand below: a robot that may enter the
// kitchen only after the human has left it, after 5 or 10 minutes (from the start, or under way
// before the robot's clock starts), and the smallest problem on which the pruned search and brute
// force disagree under `require-agendas: not-completed` (Space::value_bound). The generator and the
// checks (a) to (c) are in durations_generator.h, shared with robot_durations_crosscheck_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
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

constexpr int kProblems = 300;

TEST(DurationsCrosscheck, TheGeneratorIsDeterministic) {
  const Generated a = random_problem(5), b = random_problem(5), c = random_problem(6);
  const auto pa = ground_generated(a), pb = ground_generated(b), pc = ground_generated(c);
  EXPECT_EQ(solve(*pa, false, true).policy, solve(*pb, false, true).policy);
  EXPECT_NE(pa->name, pc->name);
  EXPECT_EQ(a.first_durations, b.first_durations);
  EXPECT_EQ(a.starts, b.starts);
}

TEST(DurationsCrosscheck, TheGeneratedDistributionsAreGrounded) {
  // The spec's `{minutes: probability}` reaches Action::durations as written, its maximum as
  // Action::duration; the default horizon is human-time plus the sum of the maxima (D4).
  int uncertain = 0, defaults = 0;
  for (int i = 0; i < kProblems; ++i) {
    const Generated g = random_problem(static_cast<std::uint64_t>(7000 + i));
    const auto p = ground_generated(g);
    for (const ActionSpec& spec : g.builder.spec.human_actions) {
      ASSERT_TRUE(spec.distribution.has_value());
      const std::string stem = spec.signature.text.substr(0, spec.signature.text.find('('));
      for (const Action& a : p->human_actions) {
        if (a.name.substr(0, a.name.find('(')) != stem) continue;
        const DurationDistribution pts = duration_points(a);
        ASSERT_EQ(pts.size(), spec.distribution->points.size()) << a.name;
        for (std::size_t k = 0; k < pts.size(); ++k) {
          EXPECT_EQ(pts[k].minutes, spec.distribution->points[k].first.value) << a.name;
          EXPECT_NEAR(pts[k].probability, spec.distribution->points[k].second.value, 1e-12) << a.name;
        }
        EXPECT_EQ(a.duration, pts.back().minutes) << a.name;
        if (pts.size() > 1) ++uncertain;
      }
    }
    if (g.default_horizon) {
      ++defaults;
      EXPECT_EQ(p->horizon, p->longest_agenda_end());
      std::int64_t longest = 0;
      for (const Agenda& ag : p->agendas) {
        std::int64_t t = p->human_time;
        for (const std::int32_t a : ag.actions) t += p->human_actions[static_cast<std::size_t>(a)].duration;
        longest = std::max(longest, t);
      }
      EXPECT_EQ(p->horizon, longest);
    }
  }
  EXPECT_GT(uncertain, kProblems);
  EXPECT_GT(defaults, kProblems / 20);
}

TEST(DurationsCrosscheck, RandomProblems) {
  const auto t0 = std::chrono::steady_clock::now();
  int mixed = 0, mixed_later = 0, branching = 0, acting = 0, differs = 0, with_forecast = 0, under_way = 0;
  int mixed_run_value = 0;
  std::size_t nodes = 0;
  for (int i = 0; i < kProblems; ++i) {
    SCOPED_TRACE("random problem " + std::to_string(i) + " (seed " + std::to_string(7000 + i) + ")");
    const Generated g = random_problem(static_cast<std::uint64_t>(7000 + i));
    const auto p = ground_generated(g);
    ASSERT_TRUE(has_uncertain_durations(p->human_actions, p->agendas));
    with_forecast += g.first_durations.empty() ? 0 : 1;
    under_way += g.starts.empty() ? 0 : 1;

    const Result r = check_problem(*p, false, static_cast<std::uint64_t>(i), 1000);
    EXPECT_TRUE(writes_d(r.policy));
    // Search control only ever lowers the value (D4, as Semantics 8).
    if (i % 3 == 0) {
      const Result c = check_problem(*p, true, static_cast<std::uint64_t>(i) + 1000000, 300);
      EXPECT_LE(c.value, r.value + 1e-9);
    }

    // (d) The same problem with every duration fixed at its maximum.
    const auto fixed = ground_generated(g);
    fix_durations(*fixed);
    ASSERT_FALSE(has_uncertain_durations(fixed->human_actions, fixed->agendas));
    const Result f = [&] {
      SCOPED_TRACE("durations fixed at their maxima");
      return check_problem(*fixed, false, static_cast<std::uint64_t>(i) + 2000000, 300);
    }();
    EXPECT_FALSE(f.policy["nodes"][0]["belief"][0].contains("d"));

    if (mixes_durations(r.policy, false)) ++mixed;
    if (mixes_durations(r.policy, true)) ++mixed_later;
    if (branches(r.policy)) ++branching;
    if (r.policy["nodes"].size() > 1) ++acting;
    if (std::fabs(r.value - f.value) > 1e-9 || std::fabs(r.cost - f.cost) > 1e-9) ++differs;
    if (r.run_value > r.value + 1e-9) ++mixed_run_value;
    nodes += r.policy["nodes"].size();
    if (std::getenv("CROSSCHECK_VERBOSE"))
      std::printf("problem %d: value %.4f cost %.4f nodes %zu (fixed: %.4f %.4f)%s\n", i, r.value, r.cost,
                  r.policy["nodes"].size(), f.value, f.cost, mixes_durations(r.policy, true) ? " mixed-later" : "");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "durations crosscheck: %d problems in %.1f s; %d policies act, %d branch; beliefs mixing drawn "
      "durations in %d (after the root in %d); %d differ from the fixed-duration optimum; %d with a "
      "forecast, %d with an action under way; %d with a terminal belief only partly stoppable; %zu nodes\n",
      kProblems, seconds, acting, branching, mixed, mixed_later, differs, with_forecast, under_way, mixed_run_value, nodes);
  // The problems exercise the new semantics, not just the fixed model in disguise.
  EXPECT_GE(mixed, kProblems * 2 / 3);
  EXPECT_GE(mixed_later, kProblems / 3);
  EXPECT_GE(acting, kProblems / 2);
  EXPECT_GE(branching, kProblems / 4);
  EXPECT_GE(differs, kProblems / 5);
  EXPECT_GE(with_forecast, kProblems / 10);
  EXPECT_GE(under_way, kProblems / 10);
}

// --- Hand-made ---------------------------------------------------------------------------------

/// The kitchen: the human is cooking there, and when she is done she goes to the hall (the robot
/// sees her arrive there when `seen`) and eats, 20 minutes. The robot, docked, must clean the
/// kitchen (dirt 1) without ever being in the same room as her: move 1 minute (cost 1), clean 2
/// (cost 1), wait 1 (cost 0). Goals: kitchen clean 0.5, docked 0.5. `rt`: robot-time (human-time
/// is 0); `horizon`: no robot action may start at rt >= horizon.
Builder kitchen(bool seen, Time rt, Time horizon) {
  Builder b("kitchen");
  b.type("room").type("location", {"room"});
  b.objects("room", {"kitchen", "hall"}).objects("location", {"dock"});
  b.function("robot-in", "location").function("human-in", "location").function("dirt(room)", "int 0..1");
  b.robot("robot-move(to: location)", "1", "not (robot-in = to)", "1", {"robot-in := to"});
  b.robot("robot-clean(r: room)", "2", "robot-in = r and dirt(r) > 0", "1", {"dirt(r) := dirt(r) - 1"});
  b.robot("robot-wait", "1", "", "0");
  ActionSpec& cook = b.human("cook", "10", {"human-in := hall"});
  cook.distribution = duration_spec({{5, 0.5}, {10, 0.5}});
  if (seen) Builder::observe(cook, "human-in = hall");
  b.human("eat", "20");
  b.agenda("dinner", 1.0, {"cook", "eat"});
  b.init("robot-in", "dock").init("human-in", "kitchen").init("dirt(kitchen)", "1").init("dirt(hall)", "0");
  b.goal("kitchen-clean", "dirt(kitchen) = 0", 0.5);
  b.goal("docked", "robot-in = dock", 0.5);
  b.constraint("never-together", "forall r: not (robot-in = r and human-in = r)");
  b.clocks(static_cast<double>(rt), 0);
  b.horizon(static_cast<double>(horizon));
  return b;
}

/// The actions from the root on, taking at each node that branches the next of `edge_choice`'s
/// edge indices.
std::vector<std::string> actions_along(const json& policy, const std::vector<std::size_t>& edge_choice) {
  std::vector<std::string> out;
  std::size_t id = policy["root"].get<std::size_t>();
  std::size_t k = 0;
  while (true) {
    const json& n = policy["nodes"][id];
    out.push_back(n["action"].get<std::string>());
    if (n["edges"].empty()) break;
    const std::size_t e = n["edges"].size() == 1 ? 0 : edge_choice.at(k++);
    id = n["edges"][e]["target"].get<std::size_t>();
  }
  return out;
}

TEST(DurationsHandMade, TheRobotWaitsAndBranchesOnSeeingHerLeave) {
  // Horizon 9: robot actions start at rt <= 8. Cooking lasts 5 or 10 minutes (0.5 each); the robot
  // may be in the kitchen only from the minute she leaves it (a tie counts as the human first).
  //   - Seen leaving at 5 (the wait from 4 to 5 ends as she does): move in 5-6, clean 6-8, dock
  //     8-9 (starts at 8 < 9): both goals, 1, at cost 3.
  //   - Not seen at 5: she leaves at 10, the move in would start at 9 >= 9: stay docked (stopping
  //     is the first option among equals), 0.5, cost 0.
  //   Moving in earlier is not admissible: in the situation d = 10 she is still there. Waiting in
  //   the hall is not either: she walks into it at 5 or 10.
  // Value 0.5 * 1 + 0.5 * 0.5 = 0.75, cost 0.5 * 3 = 1.5.
  const auto p = fixtures::ground_or_throw(kitchen(true, 0, 9).spec);
  ASSERT_TRUE(has_uncertain_durations(p->human_actions, p->agendas));
  for (const bool prune : {true, false}) {
    SCOPED_TRACE(prune ? "pruned" : "brute force");
    const Result r = solve(*p, false, prune);
    EXPECT_EQ(r.status, SearchStatus::Optimal);
    EXPECT_NEAR(r.value, 0.75, 1e-12);
    EXPECT_NEAR(r.cost, 1.5, 1e-12);
    EXPECT_TRUE(r.check.ok) << check_report(r.check);
    // b0: cooking drawn 5 or 10, begun at 0.
    const json& root = r.policy["nodes"][0];
    ASSERT_EQ(root["belief"].size(), 2u);
    std::set<std::pair<Time, double>> d;
    for (const json& s : root["belief"]) d.insert({s["d"].get<Time>(), s["probability"].get<double>()});
    EXPECT_EQ(d, (std::set<std::pair<Time, double>>{{5, 0.5}, {10, 0.5}}));
    EXPECT_TRUE(writes_d(r.policy));
    // The plan: wait until 5, then branch on whether she was seen to go to the hall.
    ASSERT_TRUE(branches(r.policy));
    const json* fork = &root;
    int waits = 0;
    while (fork->at("edges").size() == 1) {
      EXPECT_EQ(fork->at("action"), "robot-wait");
      ++waits;
      fork = &r.policy["nodes"][fork->at("edges")[0]["target"].get<std::size_t>()];
    }
    EXPECT_EQ(waits, 4);
    EXPECT_EQ(fork->at("time"), 4);
    EXPECT_EQ(fork->at("action"), "robot-wait");
    ASSERT_EQ(fork->at("edges").size(), 2u);
    for (const json& e : fork->at("edges")) {
      EXPECT_NEAR(e["probability"].get<double>(), 0.5, 1e-12);
      const json& next = r.policy["nodes"][e["target"].get<std::size_t>()];
      ASSERT_EQ(next["belief"].size(), 1u);
      const json& s = next["belief"][0];
      if (e["observations"][0].empty()) {  // [] : still cooking, she leaves at 10
        EXPECT_EQ(s["d"], 10);
        EXPECT_EQ(next["action"], "success");
        EXPECT_NEAR(next["value"].get<double>(), 0.5, 1e-12);
      } else {  // [human-in = hall] [] : she left at 5 and eats until 25
        EXPECT_EQ(e["observations"][0][0]["value"], "hall");
        EXPECT_EQ(s["ht"], 5);
        EXPECT_EQ(s["d"], 20);
        EXPECT_EQ(next["action"], "robot-move(kitchen)");
        EXPECT_NEAR(next["value"].get<double>(), 1.0, 1e-12);
        EXPECT_NEAR(next["cost"].get<double>(), 3.0, 1e-12);
      }
    }
    const MonteCarloResult mc = simulate_policy(*p, r.policy, 99, 4000);
    expect_agrees(mc.mean_value, mc.value_stderr, 0.75, 4000, "value");
    expect_agrees(mc.mean_cost, mc.cost_stderr, 1.5, 4000, "cost");
  }
  // The same robot without seeing her, or planning blind: it can never be sure she has left
  // before 10, so it never enters: 0.5 (docked), cost 0.
  const auto unseen = fixtures::ground_or_throw(kitchen(false, 0, 9).spec);
  const Result u = solve(*unseen, false, true);
  EXPECT_NEAR(u.value, 0.5, 1e-12);
  EXPECT_NEAR(u.cost, 0.0, 1e-12);
  EXPECT_TRUE(u.check.ok) << check_report(u.check);
  const Result blind = solve(*p, false, true, /*conformant=*/true);
  EXPECT_NEAR(blind.value, 0.5, 1e-12);
  // With cooking fixed at its maximum (10), likewise 0.5; fixed at 5 (drawn with certainty), 1 at
  // cost 3: the distribution's answer lies between, as it should.
  auto at_max = fixtures::ground_or_throw(kitchen(true, 0, 9).spec);
  fix_durations(*at_max);
  EXPECT_NEAR(solve(*at_max, false, true).value, 0.5, 1e-12);
  auto at_min = fixtures::ground_or_throw(kitchen(true, 0, 9).spec);
  at_min->agendas[0].first_durations = {{5, 1.0}};
  const Result m = solve(*at_min, false, true);
  EXPECT_NEAR(m.value, 1.0, 1e-12);
  EXPECT_NEAR(m.cost, 3.0, 1e-12);
  EXPECT_TRUE(m.check.ok) << check_report(m.check);
  // A horizon of 12 leaves time for the late case too: after 10, move in 9-10, clean 10-12 (starts
  // at 10 < 12), but docking would start at 12: 0.5 either way, so it stays docked. With 13 it
  // docks at 12: 1 in both branches, cost 3.
  EXPECT_NEAR(solve(*fixtures::ground_or_throw(kitchen(true, 0, 12).spec), false, true).value, 0.75, 1e-12);
  const Result late = solve(*fixtures::ground_or_throw(kitchen(true, 0, 13).spec), false, true);
  EXPECT_NEAR(late.value, 1.0, 1e-12);
  EXPECT_NEAR(late.cost, 3.0, 1e-12);
  // ... and then even the blind robot succeeds: wait until 9 and go in as she leaves at 10 at the
  // latest.
  auto late_blind = fixtures::ground_or_throw(kitchen(false, 0, 13).spec);
  const Result lb = solve(*late_blind, false, true);
  EXPECT_NEAR(lb.value, 1.0, 1e-12);
  EXPECT_NEAR(lb.cost, 3.0, 1e-12);
  EXPECT_TRUE(lb.check.ok) << check_report(lb.check);
}

TEST(DurationsHandMade, AnActivityUnderWayMayHaveEndedBeforeTheRobotStarts) {
  // The monitor replans at robot-time 6: she began cooking at 0 and is forecast to be done at 5 or
  // 10 (0.5 each), so in one situation she has left already, unseen so far. Horizon 12. Entering
  // at once (6-7) is not admissible (d = 10: she is there). The first wait (6-7) completes the
  // cooking drawn 5 at its minute, 5, and shows it:
  //   - seen: move in 7-8, clean 8-10, dock 10-11 (starts at 10 < 12): 1, cost 3;
  //   - not seen (d = 10): move in 9-10, clean 10-12, but docking would start at 12: 0.5 either
  //     way, so it stays docked at cost 0.
  // Value 0.5 * 1 + 0.5 * 0.5 = 0.75, cost 1.5.
  auto p = fixtures::ground_or_throw(kitchen(true, 6, 12).spec);
  p->agendas[0].start = 0;
  p->agendas[0].first_durations = {{5, 0.5}, {10, 0.5}};
  for (const bool prune : {true, false}) {
    SCOPED_TRACE(prune ? "pruned" : "brute force");
    const Result r = solve(*p, false, prune);
    EXPECT_NEAR(r.value, 0.75, 1e-12);
    EXPECT_NEAR(r.cost, 1.5, 1e-12);
    EXPECT_TRUE(r.check.ok) << check_report(r.check);
    EXPECT_EQ(actions_along(r.policy, {0}).front(), "robot-wait");
    const json& root = r.policy["nodes"][0];
    ASSERT_EQ(root["edges"].size(), 2u);
    for (const json& e : root["edges"]) {
      const json& s = r.policy["nodes"][e["target"].get<std::size_t>()]["belief"][0];
      if (e["observations"][0].empty()) {
        EXPECT_EQ(s["ht"], 0);
        EXPECT_EQ(s["d"], 10);
      } else {
        EXPECT_EQ(s["ht"], 5);  // she left at 5, before the robot's clock started
        EXPECT_EQ(s["d"], 20);
        EXPECT_EQ(s["rt"], 7);
      }
    }
    const MonteCarloResult mc = simulate_policy(*p, r.policy, 5, 4000);
    expect_agrees(mc.mean_value, mc.value_stderr, 0.75, 4000, "value");
  }
}

/// A nap of 2 or 10 minutes (0.5 each; with `fixed`, two agendas instead, a nap of 2 and one of
/// 10, 0.5 each), unseen; the robot can do the chores (3 minutes, cost 1) and, once they are done,
/// look whether the human is awake (1 minute, cost 0, `sense awake`). Goal: the chores done. The policy must end
/// while the agenda is still under way (`require-agendas: not-completed`).
std::unique_ptr<Problem> nap(bool fixed) {
  Builder b(fixed ? "nap-fixed" : "nap");
  b.function("awake", "bool").function("chores", "bool");
  b.robot("do-chores", "3", "not chores", "1", {"chores := true"});
  Builder::observe(b.robot("look", "1", "chores", "0"), "sense awake");
  if (fixed) {
    b.human("short-nap", "2", {"awake := true"});
    b.human("long-nap", "10", {"awake := true"});
    b.agenda("short", 0.5, {"short-nap"});
    b.agenda("long", 0.5, {"long-nap"});
  } else {
    b.human("nap", "10", {"awake := true"}).distribution = duration_spec({{2, 0.5}, {10, 0.5}});
    b.agenda("nap", 1.0, {"nap"});
  }
  b.init("awake", "false").init("chores", "false");
  b.goal("chores-done", "chores", 1.0);
  b.horizon(20);
  b.require(AgendaRequirement::NotCompleted);
  return fixtures::ground_or_throw(b.spec);
}

TEST(DurationsHandMade, NotCompletedCanStillBeMetAfterAnObservationSplitsTheBelief) {
  // Found by RandomProblems (seeds 7131, 7213, and 7235 with its durations fixed), minimised here.
  // With the nap drawn 2 the agenda is finished by the time any chores are done (at 3 or later),
  // so that situation can only be worth 0. With 10: do the chores 0-3 (unseen: the belief at 3
  // holds both, one finished, and stopping there is worth 0, D4), look 3-4: `awake = false` (0.5)
  // is the 10-minute nap, under way, chores done: stop, 1; `awake = true` (0.5): 0. Nothing else
  // tells the two apart (the robot can look only once the chores are done), and stopping at once
  // is worth 0 (no chores).
  // Value 0.5 * 1 = 0.5, cost 1 (the chores in both branches; looking is free).
  // The brute-force search and the evaluator agree. The pruned search returns 0: Space::value_bound
  // gives a belief 0 as a whole under `not-completed` as soon as one of its situations is finished,
  // which is no upper bound once an observation can split that situation off (here the look), so
  // the chores are pruned at the root (value_left 0 against stopping's 0, and dearer). The bound
  // of such a belief is the sum over its unfinished situations only. The fixed model is affected
  // as well (two agendas of different lengths); uncertain durations make such beliefs common.
  for (const bool fixed : {false, true}) {
    SCOPED_TRACE(fixed ? "two agendas, fixed durations" : "one agenda, a nap of 2 or 10");
    const auto p = nap(fixed);
    const Result brute = solve(*p, false, false);
    EXPECT_NEAR(brute.value, 0.5, 1e-12);
    EXPECT_NEAR(brute.cost, 1.0, 1e-12);
    EXPECT_TRUE(brute.check.ok) << check_report(brute.check);
    // do-chores, look, then stop either way: `awake = false` is worth 1, `awake = true` 0.
    const json& nodes = brute.policy["nodes"];
    EXPECT_EQ(nodes[0]["action"], "do-chores");
    ASSERT_EQ(nodes[0]["edges"].size(), 1u);
    const json& looked = nodes[nodes[0]["edges"][0]["target"].get<std::size_t>()];
    EXPECT_EQ(looked["action"], "look");
    EXPECT_EQ(looked["value"], 0.5);
    ASSERT_EQ(looked["edges"].size(), 2u);
    for (const json& e : looked["edges"]) {
      const json& end = nodes[e["target"].get<std::size_t>()];
      const bool awake = e["observations"][0][0]["value"] == "true";
      EXPECT_EQ(end["action"], awake ? "failure" : "success");
      EXPECT_EQ(end["value"], awake ? 0.0 : 1.0);
    }
    const Result pruned = solve(*p, false, true);
    EXPECT_NEAR(pruned.value, 0.5, 1e-12) << "the pruned search's value_bound is no bound under not-completed";
    EXPECT_NEAR(pruned.cost, 1.0, 1e-12);
    EXPECT_TRUE(pruned.check.ok) << check_report(pruned.check);
  }
}

}  // namespace
}  // namespace cohabit::planner
