// Cross-checks of the search on randomly generated vacuum-style problems (seeded, so every run sees
// the same 40 problems): a few rooms, one to three agendas of one to three human actions with random
// durations, observability and dirt effects; robot move / clean (sometimes unreliable, sometimes
// sensed) / wait; weighted goals; the never-together constraint (sometimes with one that reads the
// clock, or an `eventually` obligation) and the vacuum search-control rule; sometimes late clocks.
// For every problem:
//   (a) brute force (no pruning) and the pruned search find the same value and cost;
//   (b) with search control the value is never above the value without;
//   (c) every policy passes the independent checker (planner/evaluator.h), and Monte Carlo runs
//       agree with its value;
//   (d) with a success threshold the value returned is at least the threshold whenever the optimum
//       is, and the optimum itself otherwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/policy_check_text.h"
#include "tests/planner/problems.h"

namespace cohabit::planner {
namespace {

using testing::check_report;
using fixtures::Builder;

constexpr int kProblems = 40;

/// A random problem; the same seed gives the same problem.
Builder random_problem(std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto coin = [&](double p) { return std::bernoulli_distribution(p)(rng); };
  auto str = [](int v) { return std::to_string(v); };

  Builder b("random-" + str(static_cast<int>(seed)));
  const int n_rooms = uni(2, 4);
  std::vector<std::string> rooms;
  for (int i = 1; i <= n_rooms; ++i) rooms.push_back(std::string(1, 'r').append(str(i)));
  b.type("room").type("location", {"room"});
  b.objects("room", rooms).objects("location", {"dock"});
  b.function("robot-in", "location").function("human-in", "location").function("dirt(room)", "int 0..2");

  b.robot("robot-move(to: location)", str(uni(1, 3)), "not (robot-in = to)", "1", {"robot-in := to"});
  ActionSpec& clean = b.robot("robot-clean(r: room)", str(uni(3, 6)), "robot-in = r and dirt(r) > 0", "2");
  if (coin(0.4)) {
    Builder::outcome(clean, 0.75, {"dirt(r) := dirt(r) - 1"});
    Builder::outcome(clean, 0.25, {});
  } else {
    Builder::outcome(clean, 1.0, {"dirt(r) := dirt(r) - 1"});
  }
  if (coin(0.4)) Builder::observe(clean, "sense dirt(r)");
  b.robot("robot-wait", str(uni(2, 5)), "", "0");

  const int go_d = uni(1, 3), mess_d = uni(2, 5), idle_d = uni(2, 6);
  ActionSpec& go = b.human("go(to: room)", str(go_d), {"human-in := to"});
  const int seen = uni(0, 2);
  if (seen == 1) Builder::observe(go, "human-in = to");
  if (seen == 2) Builder::observe(go, "human-in = to", "human-in = r1");
  ActionSpec& mess = b.human("mess(r: room)", str(mess_d));
  if (coin(0.5)) {
    Builder::outcome(mess, 1.0, {"dirt(r) := dirt(r) + 1"});
  } else {
    Builder::outcome(mess, 0.5, {"dirt(r) := dirt(r) + 1"});
    Builder::outcome(mess, 0.5, {});
  }
  if (coin(0.3)) Builder::observe(mess, "sense dirt(r)");
  b.human("idle", str(idle_d));

  static const std::vector<std::vector<double>> kSplits = {{1.0}, {0.6, 0.4}, {0.5, 0.3, 0.2}};
  const auto& split = kSplits[static_cast<std::size_t>(uni(0, 2))];
  int longest = 0;
  for (std::size_t i = 0; i < split.size(); ++i) {
    std::vector<std::string> acts;
    const int len = uni(1, 3);
    int end = 0;
    for (int k = 0; k < len; ++k) {
      const std::string r = rooms[static_cast<std::size_t>(uni(0, n_rooms - 1))];
      const int kind = uni(0, 2);
      end += kind == 0 ? go_d : kind == 1 ? mess_d : idle_d;
      const std::string call = std::string(kind == 0 ? "go" : "mess").append("(").append(r).append(")");
      acts.push_back(kind == 2 ? std::string("idle") : call);
    }
    b.agenda(std::string(1, 'A').append(str(static_cast<int>(i) + 1)), split[i], acts);
    longest = std::max(longest, end);
  }

  b.init("robot-in", "dock").init("human-in", rooms[static_cast<std::size_t>(uni(0, n_rooms - 1))]);
  const bool uncertain = coin(0.3);
  // Some dirt to clean: the last room is always dirty.
  for (std::size_t i = uncertain ? 1 : 0; i < rooms.size(); ++i)
    b.init("dirt(" + rooms[i] + ")", str(uni(i + 1 == rooms.size() ? 1 : 0, 2)));
  if (uncertain) {
    b.initial(0.5, {{"dirt(r1)", "0"}});
    b.initial(0.5, {{"dirt(r1)", "1"}});
  }

  std::vector<int> w;
  int total = 0;
  for (std::size_t i = 0; i <= rooms.size(); ++i) total += w.emplace_back(uni(1, 4));
  for (std::size_t i = 0; i < rooms.size(); ++i)
    b.goal(rooms[i] + "-clean", "dirt(" + rooms[i] + ") = 0", static_cast<double>(w[i]) / total);
  b.goal("docked", "robot-in = dock", static_cast<double>(w.back()) / total);

  b.constraint("never-together", "forall r: not (robot-in = r and human-in = r)");
  // Sometimes the clocks start late, a constraint reads the clock (the robot must be docked from
  // some time on) or one has an obligation the policy must meet before it ends.
  int start = 0;
  if (coin(0.3)) {
    const int rt = uni(0, 3), ht = uni(0, 3);
    b.clocks(rt, ht);
    start = std::max(rt, ht);
  }
  const int horizon = start + longest + uni(8, 32);
  if (coin(0.25)) b.constraint("docked-late", "always (robot-in = dock or time <= " + str(horizon - uni(0, 8)) + ")");
  if (coin(0.15)) b.constraint("visit", "eventually (robot-in = " + rooms[static_cast<std::size_t>(uni(0, n_rooms - 1))] + ")");
  b.control("clean-whenever-possible",
            "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and [next ((dirt(r)=d) and (not "
            "(human-in=r)))]))");
  b.horizon(horizon);
  const int req = uni(0, 5);
  b.require(req < 3 ? AgendaRequirement::Any : req < 5 ? AgendaRequirement::Completed : AgendaRequirement::NotCompleted);
  return b;
}

struct Result {
  double value = 0;
  double cost = 0;
  SearchStatus status = SearchStatus::InProgress;
  PolicyCheck check;
  nlohmann::json policy;
};

Result solve(const Problem& p, bool control, bool prune, std::optional<double> threshold = std::nullopt) {
  SearchOptions o;
  o.use_control = control;
  o.prune = prune;
  o.success_threshold = threshold;
  Search s(p, o);
  Result r;
  r.status = s.solve();
  const Policy policy = extract_policy(s);
  r.value = policy.root().value;
  r.cost = policy.root().cost;
  r.policy = nlohmann::json::parse(policy_json(policy, s));
  r.check = check_policy(p, r.policy, control);
  return r;
}

TEST(CrosscheckTest, RandomProblems) {
  int nontrivial = 0, branching = 0;
  for (int i = 0; i < kProblems; ++i) {
    SCOPED_TRACE("random problem " + std::to_string(i));
    const auto p = fixtures::ground_or_throw(random_problem(static_cast<std::uint32_t>(1000 + i)).spec);
    double value[2] = {0, 0};
    for (const bool control : {false, true}) {
      SCOPED_TRACE(control ? "with search control" : "without search control");
      const Result brute = solve(*p, control, false);
      const Result pruned = solve(*p, control, true);
      // (a)
      EXPECT_EQ(brute.status, SearchStatus::Optimal);
      EXPECT_EQ(pruned.status, SearchStatus::Optimal);
      EXPECT_NEAR(brute.value, pruned.value, 1e-9);
      EXPECT_NEAR(brute.cost, pruned.cost, 1e-9);
      // (c)
      EXPECT_TRUE(brute.check.ok) << check_report(brute.check);
      EXPECT_TRUE(pruned.check.ok) << check_report(pruned.check);
      EXPECT_NEAR(pruned.check.value, pruned.value, 1e-9);
      EXPECT_NEAR(pruned.check.cost, pruned.cost, 1e-9);
      // Few runs may miss an outcome rarer than 1/runs altogether (then every run may score the
      // same): allow for that too.
      const int runs = 300;
      const MonteCarloResult mc = simulate_policy(*p, pruned.policy, static_cast<std::uint64_t>(i), runs);
      EXPECT_LE(std::fabs(mc.mean_value - pruned.value), 4 * std::max(mc.value_stderr, 1.0 / runs));
      value[control ? 1 : 0] = pruned.value;
      if (std::getenv("CROSSCHECK_VERBOSE"))
        std::printf("problem %d control %d: value %.4f cost %.4f nodes %zu\n", i, control, pruned.value, pruned.cost,
                    pruned.policy["nodes"].size());
      // (d)
      const double opt = pruned.value;
      for (const double thr : {0.5 * opt, opt, opt - 0.05, opt + 0.05}) {
        if (thr <= 0 || thr > 1) continue;
        SCOPED_TRACE("threshold " + std::to_string(thr));
        const Result t = solve(*p, control, true, thr);
        EXPECT_TRUE(t.check.ok) << check_report(t.check);
        if (opt >= thr - 1e-9) {
          EXPECT_GE(t.value, thr - 1e-9);
        } else {
          EXPECT_NEAR(t.value, opt, 1e-9);
          EXPECT_EQ(t.status, SearchStatus::Optimal);
        }
      }
      if (!control && pruned.policy["nodes"].size() > 1) ++nontrivial;
      if (!control)
        for (const auto& n : pruned.policy["nodes"])
          if (n["edges"].size() > 1) {
            ++branching;
            break;
          }
    }
    // (b)
    EXPECT_LE(value[1], value[0] + 1e-9);
  }
  // The generator makes problems worth checking: most policies act, many branch.
  EXPECT_GE(nontrivial, kProblems / 2);
  EXPECT_GE(branching, kProblems / 5);
  std::printf("crosscheck: %d of %d policies act, %d branch\n", nontrivial, kProblems, branching);
}

}  // namespace
}  // namespace cohabit::planner
