// The generator and checks shared by the crosschecks on uncertain durations:
// durations_crosscheck_test.cpp (human durations, docs/planner.md D1, D2, D4) and
// robot_durations_crosscheck_test.cpp (robot durations, D3, with or without human ones).
// random_problem(seed) is the human crosscheck's generator; random_problem(seed, true) draws the
// same problem and then, with further draws from the same generator (so the first path's problems
// are unchanged), gives robot actions 1- to 3-point distributions, fixes the human durations at
// their maxima in some problems and caps the horizon (add_robot_durations). check_problem() makes
// the crosschecks' checks (a) to (c) on one problem: brute force against pruned search, the
// independent evaluator, Monte Carlo.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/policy_check_text.h"
#include "tests/planner/problems.h"

namespace cohabit::planner::durations_testing {

using fixtures::Builder;
using nlohmann::json;

/// The spec of a distribution over the given (minutes, probability) points, as a loader fills it.
inline DurationSpec duration_spec(const DurationDistribution& points) {
  DurationSpec d;
  for (const DurationPoint& p : points) d.points.emplace_back(fixtures::number(p.minutes), fixtures::number(p.probability));
  d.loc = SourceLoc{"fixture.yaml", 1, 1};
  return d;
}

/// A random problem with uncertain durations, and what was drawn for it beyond the spec.
struct Generated {
  Builder builder{"unset"};
  /// Per agenda (by index), a forecast for its first action, set on the grounded problem (only the
  /// executor's monitor sets it, never a problem file).
  std::map<std::size_t, DurationDistribution> first_durations;
  /// Per agenda, a `start` (before robot-time), likewise.
  std::map<std::size_t, Time> starts;
  bool default_horizon = false;
  /// With robot durations: whether the human durations were fixed at their maxima (one point each,
  /// no forecasts), leaving the robot's as the only uncertain ones.
  bool fixed_humans = false;
};

/// A distribution of 1 to 3 points (2 or 3 with probability `p_uncertain`) in 1..max_minutes,
/// random probabilities summing to 1.
inline DurationDistribution random_distribution(std::mt19937_64& rng, int max_minutes, double p_uncertain) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int n = std::bernoulli_distribution(p_uncertain)(rng) ? uni(2, 3) : 1;
  std::set<Time> minutes;
  while (static_cast<int>(minutes.size()) < n) minutes.insert(uni(1, max_minutes));
  std::vector<int> w;
  int total = 0;
  for (std::size_t i = 0; i < minutes.size(); ++i) total += w.emplace_back(uni(1, 9));
  DurationDistribution out;
  std::size_t i = 0;
  for (const Time m : minutes) out.push_back({m, static_cast<double>(w[i++]) / total});
  return out;
}

/// The robot-durations path of random_problem(), drawing from its generator once it has drawn the
/// human crosscheck's problem: the move and the clean get with probability 0.6, the wait and the
/// look with 0.3 (the policies repeat them most), a distribution in 1..(the action's duration + 2),
/// of 2 or 3 points with probability 0.8 and else of one (the fixed model again, possibly at
/// another minute); the first robot action (the move) gets 2 or 3 points when no other did. With
/// probability 0.35 the human durations are fixed at their maxima (one-point distributions, the
/// forecasts dropped), so that only the robot's vary. The horizon is at most 6 to 14 minutes after
/// the clocks start (an explicit one replaces the default), which keeps brute force small: every
/// robot point multiplies the beliefs.
inline void add_robot_durations(Generated& g, std::mt19937_64& rng) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto coin = [&](double p) { return std::bernoulli_distribution(p)(rng); };
  ProblemSpec& spec = g.builder.spec;
  spec.name.replace(0, std::string("random-durations-").size(), "random-robot-durations-");
  bool uncertain = false;
  for (ActionSpec& a : spec.robot_actions) {
    const std::string& sig = a.signature.text;
    if (!coin(sig.starts_with("robot-move") || sig.starts_with("robot-clean") ? 0.6 : 0.3)) continue;
    const DurationDistribution d = random_distribution(rng, std::stoi(a.duration.text) + 2, 0.8);
    uncertain = uncertain || d.size() > 1;
    a.distribution = duration_spec(d);
  }
  if (!uncertain) spec.robot_actions.front().distribution = duration_spec(random_distribution(rng, 3, 1.0));
  if (coin(0.35)) {
    g.fixed_humans = true;
    for (ActionSpec& a : spec.human_actions) {
      Time longest = 0;
      for (const auto& [minutes, probability] : a.distribution->points)
        longest = std::max(longest, static_cast<Time>(minutes.value));
      a.distribution = duration_spec({{longest, 1.0}});
    }
    g.first_durations.clear();
  }
  const double start = std::max(spec.robot_time ? spec.robot_time->value : 0.0, spec.human_time ? spec.human_time->value : 0.0);
  const double cap = start + uni(6, 14);
  if (!spec.horizon || spec.horizon->value > cap) spec.horizon = fixtures::number(cap);
  g.default_horizon = false;
}

/// The human crosscheck's problem of `seed`; with `robot_durations`, with robot distributions
/// added by add_robot_durations() (draws only that path makes, after every other).
inline Generated random_problem(std::uint64_t seed, bool robot_durations = false) {
  std::mt19937_64 rng(seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto coin = [&](double p) { return std::bernoulli_distribution(p)(rng); };
  auto str = [](std::int64_t v) { return std::to_string(v); };

  Generated g;
  Builder& b = g.builder;
  b = Builder("random-durations-" + str(static_cast<std::int64_t>(seed)));
  const int n_rooms = uni(2, 3);
  std::vector<std::string> rooms;
  for (int i = 1; i <= n_rooms; ++i) rooms.push_back("r" + str(i));
  auto room = [&] { return rooms[static_cast<std::size_t>(uni(0, n_rooms - 1))]; };
  b.type("room").type("location", {"room"});
  b.objects("room", rooms).objects("location", {"dock"});
  b.function("robot-in", "location").function("human-in", "location").function("dirt(room)", "int 0..2");

  b.robot("robot-move(to: location)", str(uni(1, 2)), "not (robot-in = to)", "1", {"robot-in := to"});
  ActionSpec& clean = b.robot("robot-clean(r: room)", str(uni(2, 4)), "robot-in = r and dirt(r) > 0", "2");
  if (coin(0.3)) {
    Builder::outcome(clean, 0.75, {"dirt(r) := dirt(r) - 1"});
    Builder::outcome(clean, 0.25, {});
    Builder::observe(clean, "sense dirt(r)");
  } else {
    Builder::outcome(clean, 1.0, {"dirt(r) := dirt(r) - 1"});
  }
  b.robot("robot-wait", str(uni(1, 3)), "", "0");
  // Sometimes the robot can look where the human is: waiting then pays, and policies branch on it.
  if (coin(0.4)) Builder::observe(b.robot("robot-look", str(uni(1, 2)), "", "0"), "sense human-in");

  // The human's actions, each with its own distribution (2 or 3 points most of the time).
  const DurationDistribution go_d = random_distribution(rng, 6, 0.6);
  const DurationDistribution mess_d = random_distribution(rng, 8, 0.7);
  const DurationDistribution idle_d = random_distribution(rng, 10, 0.7);
  ActionSpec& go = b.human("go(to: room)", "1", {"human-in := to"});
  go.distribution = duration_spec(go_d);
  const int seen = uni(0, 2);
  if (seen == 1) Builder::observe(go, "human-in = to");
  if (seen == 2) Builder::observe(go, "human-in = to", "human-in = r1");
  ActionSpec& mess = b.human("mess(r: room)", "1");
  mess.distribution = duration_spec(mess_d);
  if (coin(0.5)) {
    Builder::outcome(mess, 1.0, {"dirt(r) := dirt(r) + 1"});
  } else {
    Builder::outcome(mess, 0.5, {"dirt(r) := dirt(r) + 1"});
    Builder::outcome(mess, 0.5, {});
  }
  if (coin(0.3)) Builder::observe(mess, "sense dirt(r)");
  b.human("idle", "1").distribution = duration_spec(idle_d);

  static const std::vector<std::vector<double>> kSplits = {{1.0}, {0.6, 0.4}, {0.5, 0.3, 0.2}};
  const auto& split = kSplits[static_cast<std::size_t>(uni(0, 2))];
  Time longest = 0;
  bool any_uncertain = false;
  for (std::size_t i = 0; i < split.size(); ++i) {
    std::vector<std::string> acts;
    const int len = uni(2, 4);
    Time end = 0;
    for (int k = 0; k < len; ++k) {
      const int kind = uni(0, 2);
      end += max_duration(kind == 0 ? go_d : kind == 1 ? mess_d : idle_d);
      acts.push_back(kind == 0 ? "go(" + room() + ")" : kind == 1 ? "mess(" + room() + ")" : std::string("idle"));
    }
    b.agenda("A" + str(static_cast<std::int64_t>(i) + 1), split[i], acts);
    for (const std::string& a : acts)
      if ((a.starts_with("go") ? go_d : a.starts_with("mess") ? mess_d : idle_d).size() > 1) any_uncertain = true;
    // The monitor's forecast for the first action, under way (its maximum counts in `longest`);
    // always one when no action of any agenda so far has an uncertain duration.
    const bool last = i + 1 == split.size();
    if (coin(0.2) || (last && !any_uncertain)) {
      const DurationDistribution f = random_distribution(rng, 10, last && !any_uncertain ? 1.0 : 0.8);
      const std::string& first = acts.front();
      const Time own = max_duration(first.starts_with("go") ? go_d : first.starts_with("mess") ? mess_d : idle_d);
      end += max_duration(f) - own;
      g.first_durations[i] = f;
    }
    longest = std::max(longest, end);
  }

  b.init("robot-in", "dock").init("human-in", room());
  const bool uncertain_state = coin(0.3);
  // Some dirt to clean: the last room is always dirty.
  for (std::size_t i = uncertain_state ? 1 : 0; i < rooms.size(); ++i)
    b.init("dirt(" + rooms[i] + ")", str(uni(i + 1 == rooms.size() ? 1 : 0, 2)));
  if (uncertain_state) {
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
  // Sometimes the clocks start late, and some agenda's first action began before the robot's
  // clock (under way, D2): its drawn end may even fall before robot-time.
  Time rt = 0, ht = 0;
  if (coin(0.3)) {
    rt = uni(0, 4);
    ht = uni(0, 4);
    b.clocks(rt, ht);
  }
  for (std::size_t i = 0; i < split.size(); ++i)
    if (coin(0.2)) g.starts[i] = rt - uni(1, 6);
  const Time start = std::max(rt, ht);
  // The default horizon (D4: human-time plus the sum of the maxima) only where it is that of the
  // grounded problem as the monitor's additions leave it.
  g.default_horizon = g.first_durations.empty() && g.starts.empty() && coin(0.25);
  const Time horizon = start + std::min<Time>(longest, 14) + uni(2, 12);
  if (!g.default_horizon) b.horizon(static_cast<double>(horizon));
  if (coin(0.2)) b.constraint("docked-late", "always (robot-in = dock or time <= " + str(horizon - uni(0, 6)) + ")");
  if (coin(0.1)) b.constraint("visit", "eventually (robot-in = " + room() + ")");
  b.control("clean-whenever-possible",
            "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and [next ((dirt(r)=d) and (not "
            "(human-in=r)))]))");
  const int req = uni(0, 5);
  b.require(req < 3 ? AgendaRequirement::Any : req < 5 ? AgendaRequirement::Completed : AgendaRequirement::NotCompleted);
  if (robot_durations) add_robot_durations(g, rng);
  return g;
}

/// Grounds a generated problem and adds what only the monitor sets.
inline std::unique_ptr<Problem> ground_generated(const Generated& g) {
  auto p = fixtures::ground_or_throw(g.builder.spec);
  for (const auto& [i, f] : g.first_durations) p->agendas[i].first_durations = f;
  for (const auto& [i, s] : g.starts) p->agendas[i].start = s;
  return p;
}

/// The problem with every human duration fixed at its maximum (the distributions cleared).
inline void fix_durations(Problem& p) {
  for (Action& a : p.human_actions) a.durations.clear();
  for (Agenda& ag : p.agendas) ag.first_durations.clear();
}

/// The problem with every robot duration fixed at its maximum (the distributions cleared).
inline void fix_robot_durations(Problem& p) {
  for (Action& a : p.robot_actions) a.durations.clear();
}

struct Result {
  double value = 0;
  double cost = 0;
  SearchStatus status = SearchStatus::InProgress;
  PolicyCheck check;
  json policy;
  /// What a Monte Carlo run scores on average: the value, plus, on terminal beliefs that the
  /// planner values 0 as a whole because some of their situations may not stop (planner/
  /// montecarlo.h), what the situations that may stop are worth. Computed from the search's
  /// beliefs, which (b) checks.
  double run_value = 0;
};

/// Whether the policy may end in `s`: every human's agenda finished (`completed`), none
/// (`not-completed`, D5: of any human), no pending `eventually`.
inline bool may_stop(const Problem& p, const Space& space, const Situation& s) {
  if (p.require_agendas == AgendaRequirement::Completed && !space.all_finished(s)) return false;
  if (p.require_agendas == AgendaRequirement::NotCompleted && space.any_finished(s)) return false;
  return p.pool.holds_at_end(p.pool.progress(s.ic, space.state(s.state), s.since, p));
}

inline double run_value(const Problem& p, const Policy& policy, const Space& space) {
  // Reach probabilities, in order of time (every edge goes forward in robot time).
  std::vector<std::size_t> order(policy.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return space.robot_time(policy.nodes[x].belief) < space.robot_time(policy.nodes[y].belief);
  });
  std::vector<double> reach(policy.nodes.size(), 0.0);
  reach[0] = 1.0;
  double total = 0;
  for (const std::size_t i : order) {
    const PolicyNode& n = policy.nodes[i];
    for (const PolicyEdge& e : n.edges) reach[static_cast<std::size_t>(e.target)] += reach[i] * e.probability;
    if (!n.terminal()) continue;
    double score = 0;
    for (const Weighted& w : space.belief(n.belief)) {
      const Situation& s = space.situation(w.situation);
      if (!may_stop(p, space, s)) continue;
      for (const Goal& goal : p.goals)
        if (p.pool.holds(goal.formula, space.state(s.state), s.rt, p)) score += w.probability * goal.weight;
    }
    total += reach[i] * score;
  }
  return total;
}

inline Result solve(const Problem& p, bool control, bool prune, bool conformant = false) {
  SearchOptions o;
  o.use_control = control;
  o.prune = prune;
  o.conformant = conformant;
  Search s(p, o);
  Result r;
  r.status = s.solve();
  const Policy policy = extract_policy(s);
  r.value = policy.root().value;
  r.cost = policy.root().cost;
  r.policy = json::parse(policy_json(policy, s));
  if (!conformant) r.check = check_policy(p, r.policy, control);
  r.run_value = run_value(p, policy, s.space());
  return r;
}

/// `mean` agrees with `expected` within 4 standard errors, exactly when every run scored the same.
/// Few runs may miss an outcome rarer than 1/runs altogether (then every run may score the same):
/// allow for that too, as crosscheck_test does.
inline void expect_agrees(double mean, double se, double expected, int runs, const char* what) {
  EXPECT_LE(std::fabs(mean - expected), 4 * std::max(se, 1.0 / runs) + 1e-9)
      << what << ": mean " << mean << " +- " << se << " over " << runs << " runs, expected " << expected;
}

/// Whether some belief of the policy holds two situations with the same remaining agenda begun at
/// the same minute but different drawn durations; `beyond_root` looks at the root's descendants only.
inline bool mixes_durations(const json& policy, bool beyond_root) {
  for (const json& n : policy["nodes"]) {
    if (beyond_root && n["id"] == policy["root"]) continue;
    std::map<std::pair<std::string, Time>, std::set<Time>> d;
    for (const json& s : n["belief"]) {
      if (s["agenda"].empty()) continue;
      d[{s["agenda"].dump(), s["ht"].get<Time>()}].insert(s["d"].get<Time>());
    }
    for (const auto& [k, ds] : d)
      if (ds.size() > 1) return true;
  }
  return false;
}

inline bool writes_d(const json& policy) {
  for (const json& n : policy["nodes"])
    for (const json& s : n["belief"])
      if (!s.contains("d")) return false;
  return true;
}

inline bool branches(const json& policy) {
  return std::any_of(policy["nodes"].begin(), policy["nodes"].end(), [](const json& n) { return n["edges"].size() > 1; });
}

/// (a) to (c) on one problem; returns the pruned search's result (and brute force's in `brute_out`).
inline Result check_problem(const Problem& p, bool control, std::uint64_t seed, int runs, Result* brute_out = nullptr) {
  SCOPED_TRACE(control ? "with search control" : "without search control");
  const Result brute = solve(p, control, false);
  const Result pruned = solve(p, control, true);
  // (a)
  EXPECT_EQ(brute.status, SearchStatus::Optimal);
  EXPECT_EQ(pruned.status, SearchStatus::Optimal);
  EXPECT_NEAR(brute.value, pruned.value, 1e-9);
  if (std::fabs(brute.value - pruned.value) <= 1e-9) {
    EXPECT_NEAR(brute.cost, pruned.cost, 1e-9);
  }
  // (b)
  EXPECT_TRUE(brute.check.ok) << testing::check_report(brute.check);
  EXPECT_TRUE(pruned.check.ok) << testing::check_report(pruned.check);
  EXPECT_NEAR(pruned.check.value, pruned.value, 1e-9);
  EXPECT_NEAR(pruned.check.cost, pruned.cost, 1e-9);
  EXPECT_NEAR(brute.check.value, brute.value, 1e-9);
  EXPECT_NEAR(brute.check.cost, brute.cost, 1e-9);
  // (c)
  EXPECT_GE(pruned.run_value, pruned.value - 1e-9);
  try {
    const MonteCarloResult mc = simulate_policy(p, pruned.policy, seed, runs);
    EXPECT_EQ(mc.runs, runs);
    expect_agrees(mc.mean_value, mc.value_stderr, pruned.run_value, runs, "value");
    expect_agrees(mc.mean_cost, mc.cost_stderr, pruned.cost, runs, "cost");
  } catch (const std::exception& e) {
    ADD_FAILURE() << "Monte Carlo cannot run the pruned search's policy: " << e.what();
  }
  if (brute_out != nullptr) *brute_out = brute;
  return pruned;
}

/// `v` as YAML: a whole number without a point, else the shortest text that reads back as `v`
/// (a generated problem's file must give the grounder exactly the probabilities drawn).
inline std::string yaml_number(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<std::int64_t>(v));
  for (int precision = 1; precision <= 17; ++precision) {
    std::ostringstream os;
    os.precision(precision);
    os << v;
    if (std::stod(os.str()) == v) return os.str();
  }
  return std::to_string(v);
}

/// `s` in double quotes, as YAML reads a name with commas or brackets.
inline std::string quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace cohabit::planner::durations_testing
