// Cross-checks of the search on problems with several humans (docs/planner.md D5): 250 small
// random vacuum-style homes (seeded, so every run sees the same problems) with two humans most of
// the time and three sometimes, the objects of type `human`, each located by `human-in(human)`.
// Their actions are schemas taking the human as a parameter (`go(h: human, to: room)`, seen or
// not; `mess(h: human, r: room)`, `tidy(h: human, r: room)`, `idle`), their agendas are owned by
// them (`human: h`, 1 to 3 per human) or combined by `joint-agendas`, their durations fixed or of
// 2-3 points; the robot may share a room with none of them (or with the first only, and from some
// minute with none), may look where one of them is, and sometimes has to stop with every agenda
// completed. For every problem:
//   (a) brute force (no pruning) and the pruned search find the same value and cost, without and
//       (every third problem) with search control, which never raises the value;
//   (b) both policies pass the independent checker (planner/evaluator.h), which re-derives every
//       belief, each human's (ht, d, agenda) in the policy's `humans` lists included, from the
//       reference semantics (planner/reference.h);
//   (c) Monte Carlo runs of the policy (planner/montecarlo.h) agree with its value within 4
//       standard errors, and with its cost.
// The generator is checked to exercise D5: many policies tell situations apart only by what the
// second human (and the first, and the third) was seen to do, many acting differently on it; in
// many, two humans complete at the same minute, or a human at the very minute the robot's action
// ends, and in some the order of such a tie matters (the robot moves into a room at the minute its
// occupant walks out, admissible only because the human completes first; a clean ends with a
// human's mess of the room, and reads the dirt the mess left; two seen walks end together, their
// observations in declaration order); three-human and joint-agenda problems are frequent, and h2
// is sometimes declared before h1 (ties go by declaration, not by name). The same problems collapsed to one human would be other models and are
// not compared; but a second human who does nothing (no agendas, the implicit `none`, an explicit
// empty agenda, or joint agendas pairing each of the first human's with it), kept out of the
// robot's way, changes neither value nor cost nor the policy: that is checked on one-human
// problems written with one declared human, with the implicit human (no type `human`) and with
// the idle second human declared after or before the first. Under `require-agendas:
// not-completed` such a human's finished agenda makes every stop worth 0 (D4), and that is
// checked too.
//
// The generator reuses durations_generator.h's distributions and its checks (a) to (c), whose
// terminal-belief correction of Monte Carlo's expected score (durations_testing::run_value) asks
// whether every human's agenda is finished (Space::all_finished / any_finished). With
// CROSSCHECK_VERBOSE set every problem's line is printed; HUMANS_CROSSCHECK_YAML=i prints problem
// i as a problem file (`cohabit plan` reads it), as does every problem on which a check fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/durations_generator.h"
#include "tests/planner/problems.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using durations_testing::branches;
using durations_testing::check_problem;
using durations_testing::solve;
using durations_testing::duration_spec;
using durations_testing::expect_agrees;
using durations_testing::random_distribution;
using durations_testing::quoted;
using durations_testing::Result;
using durations_testing::yaml_number;
using fixtures::Builder;
using fixtures::number;
using fixtures::text;
using nlohmann::json;

constexpr int kProblems = 250;
constexpr std::uint64_t kSeed = 51000;

std::string str(std::int64_t v) { return std::to_string(v); }

// --- The problems, drawn ---------------------------------------------------------------------------

enum class Kind { Go, Mess, Idle, Tidy };

/// One human action of an agenda: go to, mess or tidy `room`, or idle.
struct Act {
  Kind kind = Kind::Idle;
  std::size_t room = 0;
};

/// Where a human who is out of the way stands: the location `out`, which the robot may not enter.
constexpr std::size_t kOut = static_cast<std::size_t>(-1);

struct AgendaDraw {
  std::string name;
  double probability = 1.0;  ///< unused with joint agendas
  std::vector<Act> acts;
};

struct HumanDraw {
  std::string name;
  std::size_t start = 0;  ///< a room index, or kOut
  std::vector<AgendaDraw> agendas;
  /// Whether its agendas say `human:` (always with several declared humans).
  bool named = true;
};

struct JointDraw {
  std::string name;
  double probability = 1.0;
  std::vector<std::size_t> pick;  ///< per human (Draw::humans order), an index into its agendas
};

/// A problem as drawn, before it is written with declared humans or with the implicit one.
struct Draw {
  std::string name;
  std::vector<std::string> rooms;
  bool out = false;  ///< a location `out` the robot may not move to
  std::vector<HumanDraw> humans;  ///< in declaration order
  std::vector<JointDraw> joint;   ///< empty: independent agendas
  DurationDistribution go, mess, idle, tidy_points;
  int go_seen = 1;  ///< 0 unseen, 1 seen, 2 seen when arriving in the first room
  bool mess_split = false, mess_seen = false, tidy = false;
  Time move = 1, clean = 2, wait = 1, look = 0;  ///< look 0: the robot cannot look
  DurationDistribution move_points;               ///< empty: the move's duration is fixed
  bool clean_slip = false;
  std::vector<int> dirt;
  bool uncertain_state = false;
  std::vector<int> weights;  ///< per room, docked, then company (when drawn)
  std::optional<std::size_t> company;  ///< a goal: somebody is in this room
  /// 0: never in a room with any human; 1: with the first (`guarded`) only; 2: with the first
  /// only, and from `late` on with none.
  int guard = 0;
  bool guard_short = false;  ///< write guard 0 as `not (robot-in = human-in(h))`
  std::string guarded;
  Time late = 0;
  std::optional<Time> docked_late;
  std::optional<std::size_t> visit;
  bool clocks = false;
  Time rt = 0, ht = 0;
  std::optional<Time> horizon;  ///< absent: the default horizon
  AgendaRequirement require = AgendaRequirement::Any;
};

const DurationDistribution& points_of(const Draw& d, Kind k) {
  switch (k) {
    case Kind::Go: return d.go;
    case Kind::Mess: return d.mess;
    case Kind::Tidy: return d.tidy_points;
    case Kind::Idle: break;
  }
  return d.idle;
}

/// The end of the longest agenda with every duration at its maximum, after human-time.
Time longest_agenda(const Draw& d) {
  Time longest = 0;
  for (const HumanDraw& h : d.humans)
    for (const AgendaDraw& a : h.agendas) {
      Time t = 0;
      for (const Act& x : a.acts) t += max_duration(points_of(d, x.kind));
      longest = std::max(longest, t);
    }
  return longest;
}

bool uncertain_humans(const Draw& d) {
  for (const HumanDraw& h : d.humans)
    for (const AgendaDraw& a : h.agendas)
      for (const Act& x : a.acts)
        if (points_of(d, x.kind).size() > 1) return true;
  return false;
}

/// `n` random weights in 1..9, normalised.
std::vector<double> random_split(std::mt19937_64& rng, std::size_t n) {
  std::vector<int> w;
  int total = 0;
  for (std::size_t i = 0; i < n; ++i) total += w.emplace_back(std::uniform_int_distribution<int>(1, 9)(rng));
  std::vector<double> out;
  for (const int x : w) out.push_back(static_cast<double>(x) / total);
  return out;
}

/// The problem of `seed`, with `n_humans` humans (0: two, or three with probability 0.3). With
/// `out`, a location `out` the robot may not enter (for the problems extended by an idle human).
Draw random_draw(std::uint64_t seed, int n_humans = 0, bool out = false) {
  std::mt19937_64 rng(seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto coin = [&](double p) { return std::bernoulli_distribution(p)(rng); };

  Draw d;
  d.name = "random-humans-" + str(static_cast<std::int64_t>(seed));
  d.out = out;
  const int n_rooms = coin(0.75) ? 3 : 2;
  for (int i = 1; i <= n_rooms; ++i) d.rooms.push_back("r" + str(i));
  auto room = [&] { return static_cast<std::size_t>(uni(0, n_rooms - 1)); };
  if (n_humans == 0) n_humans = coin(0.3) ? 3 : 2;
  std::vector<std::string> names{"h1", "h2", "h3"};
  names.resize(static_cast<std::size_t>(n_humans));
  // Sometimes h2 is declared before h1: ties go by declaration order, not by name.
  if (n_humans > 1 && coin(0.25)) std::swap(names[0], names[1]);
  d.guarded = names[0];

  // Each human action's distribution: fixed (one point) more often than not, so that actions of
  // different humans end at the same minute; small, so that they end with the robot's too.
  d.go = random_distribution(rng, 4, 0.4);
  d.mess = random_distribution(rng, 5, 0.4);
  d.idle = random_distribution(rng, 6, 0.5);
  d.tidy_points = random_distribution(rng, 4, 0.3);
  const int seen = uni(0, 9);
  d.go_seen = seen < 2 ? 0 : seen < 7 ? 1 : 2;
  d.mess_split = coin(0.4);
  d.mess_seen = coin(0.3);
  d.tidy = coin(0.3);

  d.move = uni(1, 2);
  d.clean = uni(2, 3);
  d.wait = uni(1, 3);
  d.look = coin(0.45) ? uni(1, 2) : 0;
  d.clean_slip = coin(0.25);
  if (coin(0.15)) d.move_points = random_distribution(rng, 3, 1.0);

  auto act = [&] {
    const int r = uni(0, 9);
    const Kind k = r < 4 ? Kind::Go : r < 7 ? Kind::Mess : (r == 9 && d.tidy) ? Kind::Tidy : Kind::Idle;
    return Act{k, room()};
  };
  const bool joint = n_humans > 1 && coin(0.25);
  for (int k = 0; k < n_humans; ++k) {
    HumanDraw h{names[static_cast<std::size_t>(k)], room(), {}, true};
    const int n_agendas = n_humans == 3 ? uni(1, 2) : uni(1, 3);
    const std::vector<double> split = random_split(rng, static_cast<std::size_t>(n_agendas));
    for (int i = 0; i < n_agendas; ++i) {
      AgendaDraw a{std::string(1, static_cast<char>('A' + k)) + str(i + 1), split[static_cast<std::size_t>(i)], {}};
      const int len = n_humans == 3 ? uni(1, 2) : uni(1, 3);
      for (int j = 0; j < len; ++j) a.acts.push_back(act());
      h.agendas.push_back(std::move(a));
    }
    // Sometimes one of the agendas is to do nothing at all.
    if (n_agendas >= 2 && coin(0.1)) h.agendas.back().acts.clear();
    d.humans.push_back(std::move(h));
  }
  // Sometimes the second human's first agenda mirrors the first's (the same kinds of action, so
  // with fixed durations the same ends): ties between humans.
  if (n_humans > 1 && coin(0.35)) {
    std::vector<Act>& mirror = d.humans[1].agendas[0].acts;
    mirror = d.humans[0].agendas[0].acts;
    for (Act& a : mirror)
      if (coin(0.5)) a.room = room();
  }
  if (joint) {
    // 2 or 3 distinct combinations of one agenda per human.
    const int wanted = uni(2, 3);
    std::set<std::vector<std::size_t>> seen_picks;
    for (int tries = 0; tries < 20 && static_cast<int>(d.joint.size()) < wanted; ++tries) {
      std::vector<std::size_t> pick;
      for (const HumanDraw& h : d.humans)
        pick.push_back(static_cast<std::size_t>(uni(0, static_cast<int>(h.agendas.size()) - 1)));
      if (seen_picks.insert(pick).second) d.joint.push_back({"J" + str(static_cast<std::int64_t>(d.joint.size()) + 1), 0, pick});
    }
    const std::vector<double> split = random_split(rng, d.joint.size());
    for (std::size_t i = 0; i < d.joint.size(); ++i) d.joint[i].probability = split[i];
  }

  // Some dirt to clean: the last room is always dirty.
  for (std::size_t i = 0; i < d.rooms.size(); ++i) d.dirt.push_back(uni(i + 1 == d.rooms.size() ? 1 : 0, 2));
  d.uncertain_state = coin(0.2);
  for (std::size_t i = 0; i <= d.rooms.size(); ++i) d.weights.push_back(uni(1, 4));
  if (coin(0.3)) {
    d.company = room();
    d.weights.push_back(uni(1, 2));
  }

  const int guard = uni(0, 9);
  d.guard = guard < 7 ? 0 : guard < 9 ? 1 : 2;
  d.guard_short = coin(0.3);
  if (coin(0.25)) {
    d.clocks = true;
    d.rt = uni(0, 3);
    d.ht = uni(0, 3);
  }
  const Time start = std::max(d.rt, d.ht);
  const Time longest = longest_agenda(d);
  const Time horizon = start + std::min<Time>(longest, 9) + uni(1, 6);
  // The default horizon (D4: human-time plus the longest agenda, over every human) only where it
  // stays small.
  if (!(coin(0.15) && d.ht + longest <= start + 12)) d.horizon = horizon;
  const Time h = d.horizon.value_or(d.ht + longest);
  d.late = start + uni(1, 6);
  if (coin(0.2)) d.docked_late = h - uni(0, 5);
  if (coin(0.1)) d.visit = room();
  const int req = uni(0, 19);
  d.require = req < 10 ? AgendaRequirement::Any : req < 17 ? AgendaRequirement::Completed : AgendaRequirement::NotCompleted;
  return d;
}

/// A human action instance as an agenda names it.
std::string instance(const Draw& d, const HumanDraw& h, const Act& a, bool declared) {
  const std::string args = (declared ? h.name + ", " : std::string()) + d.rooms[a.room] + ")";
  switch (a.kind) {
    case Kind::Go: return "go(" + args;
    case Kind::Mess: return "mess(" + args;
    case Kind::Tidy: return "tidy(" + args;
    case Kind::Idle: break;
  }
  return "idle";
}

/// The problem written with its humans declared (objects of type `human`), or, with one human,
/// with the implicit one (no type `human`, `human-in` a variable of its own).
Builder render(const Draw& d, bool declared = true) {
  Builder b(declared ? d.name : d.name + "-implicit");
  const std::string hin = declared ? "human-in(h)" : "human-in";
  auto in = [&](const std::string& h) { return declared ? "human-in(" + h + ")" : std::string("human-in"); };
  const std::string nobody_in_r = declared ? "(forall h in human: not (human-in(h) = r))" : "(not (human-in = r))";

  b.type("room").type("location", {"room"});
  if (declared) b.type("human");
  b.objects("room", d.rooms);
  b.objects("location", d.out ? std::vector<std::string>{"dock", "out"} : std::vector<std::string>{"dock"});
  if (declared) {
    std::vector<std::string> names;
    for (const HumanDraw& h : d.humans) names.push_back(h.name);
    b.objects("human", names);
  }
  b.function("robot-in", "location").function(declared ? "human-in(human)" : "human-in", "location");
  b.function("dirt(room)", "int 0..2");

  ActionSpec& move = b.robot("robot-move(to: location)", str(d.move),
                             d.out ? "not (robot-in = to) and not (to = out)" : "not (robot-in = to)", "1",
                             {"robot-in := to"});
  if (!d.move_points.empty()) move.distribution = duration_spec(d.move_points);
  ActionSpec& clean = b.robot("robot-clean(r: room)", str(d.clean), "robot-in = r and dirt(r) > 0", "2");
  if (d.clean_slip) {
    Builder::outcome(clean, 0.75, {"dirt(r) := dirt(r) - 1"});
    Builder::outcome(clean, 0.25, {});
    Builder::observe(clean, "sense dirt(r)");
  } else {
    Builder::outcome(clean, 1.0, {"dirt(r) := dirt(r) - 1"});
  }
  b.robot("robot-wait", str(d.wait), "", "0");
  if (d.look > 0)
    Builder::observe(b.robot(declared ? "robot-look(h: human)" : "robot-look", str(d.look),
                             d.out ? "not (" + hin + " = out)" : "", "0"),
                     "sense " + hin);

  ActionSpec& go = b.human(declared ? "go(h: human, to: room)" : "go(to: room)", "1", {hin + " := to"});
  go.distribution = duration_spec(d.go);
  if (d.go_seen == 1) Builder::observe(go, hin + " = to");
  if (d.go_seen == 2) Builder::observe(go, hin + " = to", hin + " = " + d.rooms[0]);
  ActionSpec& mess = b.human(declared ? "mess(h: human, r: room)" : "mess(r: room)", "1");
  mess.distribution = duration_spec(d.mess);
  if (d.mess_split) {
    Builder::outcome(mess, 0.5, {"dirt(r) := dirt(r) + 1"});
    Builder::outcome(mess, 0.5, {});
  } else {
    Builder::outcome(mess, 1.0, {"dirt(r) := dirt(r) + 1"});
  }
  if (d.mess_seen) Builder::observe(mess, "sense dirt(r)");
  b.human("idle", "1").distribution = duration_spec(d.idle);
  if (d.tidy) b.human(declared ? "tidy(h: human, r: room)" : "tidy(r: room)", "1", {"dirt(r) := 0"}).distribution = duration_spec(d.tidy_points);

  for (const HumanDraw& h : d.humans)
    for (const AgendaDraw& a : h.agendas) {
      std::vector<std::string> acts;
      for (const Act& x : a.acts) acts.push_back(instance(d, h, x, declared));
      b.agenda(a.name, a.probability, acts);
      AgendaSpec& spec = b.spec.agendas.back();
      if (declared && h.named) spec.human = text(h.name);
      if (!d.joint.empty()) spec.probability.reset();
    }
  for (const JointDraw& j : d.joint) {
    JointAgendaSpec js{text(j.name), number(j.probability), {}, SourceLoc{"fixture.yaml", 1, 1}};
    for (std::size_t k = 0; k < d.humans.size(); ++k)
      js.agendas.emplace_back(text(d.humans[k].name), text(d.humans[k].agendas[j.pick[k]].name));
    b.spec.joint_agendas.push_back(std::move(js));
  }

  b.init("robot-in", "dock");
  for (const HumanDraw& h : d.humans) b.init(in(h.name), h.start == kOut ? "out" : d.rooms[h.start]);
  for (std::size_t i = d.uncertain_state ? 1 : 0; i < d.rooms.size(); ++i) b.init("dirt(" + d.rooms[i] + ")", str(d.dirt[i]));
  if (d.uncertain_state) {
    b.initial(0.5, {{"dirt(" + d.rooms[0] + ")", "0"}});
    b.initial(0.5, {{"dirt(" + d.rooms[0] + ")", "1"}});
  }

  int total = 0;
  for (const int w : d.weights) total += w;
  auto weight = [&](std::size_t i) { return static_cast<double>(d.weights[i]) / total; };
  for (std::size_t i = 0; i < d.rooms.size(); ++i) b.goal(d.rooms[i] + "-clean", "dirt(" + d.rooms[i] + ") = 0", weight(i));
  b.goal("docked", "robot-in = dock", weight(d.rooms.size()));
  if (d.company) {
    const std::string& r = d.rooms[*d.company];
    b.goal("company", declared ? "exists h in human: human-in(h) = " + r : "human-in = " + r, weight(d.rooms.size() + 1));
  }

  if (d.guard == 0) {
    if (d.guard_short) {
      b.constraint("never-together", declared ? "forall h in human: not (robot-in = human-in(h))" : "not (robot-in = human-in)");
    } else {
      b.constraint("never-together", declared ? "forall h in human: forall r: not (robot-in = r and human-in(h) = r)"
                                              : "forall r: not (robot-in = r and human-in = r)");
    }
  } else {
    b.constraint("never-with-" + d.guarded, "forall r: not (robot-in = r and " + in(d.guarded) + " = r)");
    if (d.guard == 2)
      b.constraint("late-apart", (declared ? "forall h in human: always (time <= " : "always (time <= ") + str(d.late) +
                                     " or not (robot-in = " + hin + "))");
  }
  if (d.docked_late) b.constraint("docked-late", "always (robot-in = dock or time <= " + str(*d.docked_late) + ")");
  if (d.visit) b.constraint("visit", "eventually (robot-in = " + d.rooms[*d.visit] + ")");
  b.control("clean-whenever-possible",
            "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and [next ((dirt(r)=d) and " + nobody_in_r +
                ")]))");
  if (d.clocks) b.clocks(d.rt, d.ht);
  if (d.horizon) b.horizon(*d.horizon);
  b.require(d.require);
  return b;
}

// --- A problem as a file ---------------------------------------------------------------------------

std::string quoted_list(const std::vector<Text>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + quoted(items[i].text);
  return out + "]";
}

void yaml_actions(std::ostringstream& os, const char* section, const std::vector<ActionSpec>& actions) {
  if (actions.empty()) return;
  os << section << ":\n";
  for (const ActionSpec& a : actions) {
    os << "  - action: " << quoted(a.signature.text) << "\n";
    if (a.precondition) os << "    precondition: " << quoted(a.precondition->text) << "\n";
    if (a.distribution) {
      os << "    duration: {";
      for (std::size_t i = 0; i < a.distribution->points.size(); ++i)
        os << (i ? ", " : "") << yaml_number(a.distribution->points[i].first.value) << ": "
           << yaml_number(a.distribution->points[i].second.value);
      os << "}\n";
    } else {
      os << "    duration: " << quoted(a.duration.text) << "\n";
    }
    if (a.cost) os << "    cost: " << quoted(a.cost->text) << "\n";
    if (!a.outcomes.empty()) {
      os << "    outcomes:\n";
      for (const OutcomeSpec& o : a.outcomes)
        os << "      - {probability: " << yaml_number(o.probability.value) << ", effects: " << quoted_list(o.effects) << "}\n";
    }
    if (!a.observations.empty()) {
      os << "    observe:\n";
      for (const ObservationSpec& o : a.observations) {
        os << "      - {literal: " << quoted(o.literal.text);
        if (o.when) os << ", when: " << quoted(o.when->text);
        os << "}\n";
      }
    }
  }
}

void yaml_formulas(std::ostringstream& os, const char* section, const std::vector<NamedFormulaSpec>& list) {
  if (list.empty()) return;
  os << section << ":\n";
  for (const NamedFormulaSpec& f : list) {
    os << "  - {name: " << f.name.text << ", formula: " << quoted(f.formula.text);
    if (f.weight) os << ", weight: " << yaml_number(f.weight->value);
    os << "}\n";
  }
}

/// The spec as a problem file the loader reads back (tested below), for reports.
std::string to_yaml(const ProblemSpec& spec) {
  std::ostringstream os;
  os << "problem: " << spec.name << "\n";
  os << "types:\n";
  for (const TypeSpec& t : spec.types) {
    os << "  " << t.name.text << ": {";
    if (!t.includes.empty()) {
      os << "includes: [";
      for (std::size_t i = 0; i < t.includes.size(); ++i) os << (i ? ", " : "") << t.includes[i].text;
      os << "]";
    }
    os << "}\n";
  }
  os << "objects:\n";
  for (const ObjectsSpec& o : spec.objects) {
    os << "  " << o.type.text << ": [";
    for (std::size_t i = 0; i < o.names.size(); ++i) os << (i ? ", " : "") << o.names[i].text;
    os << "]\n";
  }
  os << "functions:\n";
  for (const FunctionSpec& f : spec.functions) os << "  " << quoted(f.signature.text) << ": " << f.range.text << "\n";
  yaml_actions(os, "robot-actions", spec.robot_actions);
  yaml_actions(os, "human-actions", spec.human_actions);
  if (!spec.agendas.empty()) {
    os << "agendas:\n";
    for (const AgendaSpec& a : spec.agendas) {
      os << "  - {name: " << a.name.text;
      if (a.human) os << ", human: " << a.human->text;
      if (a.probability) os << ", probability: " << yaml_number(a.probability->value);
      os << ", actions: " << quoted_list(a.actions) << "}\n";
    }
  }
  if (!spec.joint_agendas.empty()) {
    os << "joint-agendas:\n";
    for (const JointAgendaSpec& j : spec.joint_agendas) {
      os << "  - {name: " << j.name.text << ", probability: " << yaml_number(j.probability.value) << ", agendas: {";
      for (std::size_t i = 0; i < j.agendas.size(); ++i)
        os << (i ? ", " : "") << j.agendas[i].first.text << ": " << j.agendas[i].second.text;
      os << "}}\n";
    }
  }
  os << "initial-state: {";
  for (std::size_t i = 0; i < spec.initial_state.size(); ++i)
    os << (i ? ", " : "") << quoted(spec.initial_state[i].first.text) << ": " << spec.initial_state[i].second.text;
  os << "}\n";
  if (!spec.initial_states.empty()) {
    os << "initial-states:\n";
    for (const InitialStateSpec& s : spec.initial_states) {
      os << "  - {probability: " << yaml_number(s.probability.value) << ", state: {";
      for (std::size_t i = 0; i < s.assignments.size(); ++i)
        os << (i ? ", " : "") << quoted(s.assignments[i].first.text) << ": " << s.assignments[i].second.text;
      os << "}}\n";
    }
  }
  yaml_formulas(os, "constraints", spec.constraints);
  yaml_formulas(os, "goals", spec.goals);
  yaml_formulas(os, "search-control", spec.search_control);
  if (spec.horizon) os << "horizon: " << yaml_number(spec.horizon->value) << "\n";
  if (spec.robot_time) os << "robot-time: " << yaml_number(spec.robot_time->value) << "\n";
  if (spec.human_time) os << "human-time: " << yaml_number(spec.human_time->value) << "\n";
  if (spec.require_agendas == AgendaRequirement::Completed) os << "require-agendas: completed\n";
  if (spec.require_agendas == AgendaRequirement::NotCompleted) os << "require-agendas: not-completed\n";
  return os.str();
}

// --- The checks ------------------------------------------------------------------------------------

// --- What the policies show ------------------------------------------------------------------------

/// Per observation of an edge but the robot's own (the last), the humans whose actions emitted it
/// (from `observed`: the action names, `go(h2, r1)`, `mess(h1, r2) or mess(h2, r2)`).
std::vector<std::set<std::string>> emitters(const json& edge, const std::set<std::string>& humans) {
  std::vector<std::set<std::string>> out;
  if (!edge.contains("observed")) return out;
  for (const json& o : edge["observed"]) {
    std::set<std::string> who;
    const std::string names = o.get<std::string>();
    std::size_t at = 0;
    while (at <= names.size()) {
      const std::size_t end = std::min(names.find(" or ", at), names.size());
      const std::string name = names.substr(at, end - at);
      const std::size_t open = name.find('(');
      if (open != std::string::npos) {
        const std::size_t comma = name.find_first_of(",)", open);
        const std::string arg = name.substr(open + 1, comma - open - 1);
        if (humans.count(arg)) who.insert(arg);
      }
      at = end + 4;
    }
    out.push_back(std::move(who));
  }
  return out;
}

/// Whether some node tells two successors apart only by what `human` was seen to do: with that
/// human's observations left out (those only its actions emit), two of its edges would be alike
/// (the same other observations, the same end). With `acting`, the two targets act differently.
bool branches_on(const json& policy, const std::set<std::string>& humans, const std::string& human, bool acting) {
  for (const json& n : policy["nodes"]) {
    if (n["edges"].size() < 2) continue;
    std::map<std::string, std::vector<const json*>> by_rest;
    for (const json& e : n["edges"]) {
      const std::vector<std::set<std::string>> who = emitters(e, humans);
      const json& obs = e["observations"];
      json rest = json::array();
      for (std::size_t i = 0; i < obs.size(); ++i) {
        const bool only_human = i + 1 < obs.size() && i < who.size() && who[i] == std::set<std::string>{human};
        if (!only_human) rest.push_back(obs[i]);
      }
      const json& target = policy["nodes"][e["target"].get<std::size_t>()];
      by_rest[rest.dump() + "@" + target["time"].dump()].push_back(&target);
    }
    for (const auto& [key, targets] : by_rest) {
      if (targets.size() < 2) continue;
      if (!acting) return true;
      for (const json* x : targets)
        if (x->at("action") != targets.front()->at("action")) return true;
    }
  }
  return false;
}

/// Ties in a policy's beliefs: two humans whose last actions ended at the same minute (equal ht
/// after human-time), three at once, or a human whose action ended when the robot's did (ht = rt
/// after human-time).
struct Ties {
  bool humans = false;
  bool three = false;
  bool robot = false;
};

Ties ties(const json& policy, Time human_time) {
  Ties t;
  for (const json& n : policy["nodes"])
    for (const json& s : n["belief"]) {
      std::map<Time, int> ended;
      for (const json& h : s["humans"]) {
        const Time ht = h["ht"].get<Time>();
        if (ht <= human_time) continue;
        ++ended[ht];
        if (ht == s["rt"].get<Time>()) t.robot = true;
      }
      for (const auto& [minute, count] : ended) {
        if (count >= 2) t.humans = true;
        if (count >= 3) t.three = true;
      }
    }
  return t;
}

/// `go(h1, r2)` as its name and arguments.
struct Call {
  std::string name;
  std::vector<std::string> args;
};

Call parse_call(const std::string& s) {
  Call c;
  const std::size_t open = s.find('(');
  c.name = s.substr(0, open);
  if (open == std::string::npos) return c;
  std::size_t at = open + 1;
  while (at < s.size()) {
    const std::size_t end = std::min(s.find_first_of(",)", at), s.size());
    c.args.push_back(s.substr(at, end - at));
    at = end + 1;
    while (at < s.size() && s[at] == ' ') ++at;
  }
  return c;
}

/// Ties on which the order of completion matters, read off the beliefs of the policy's nodes and
/// the ends of their edges: the robot moves into a room at the very minute a human walks out of it
/// (admissible only because the human completes first), the robot's clean ends when a human's
/// mess or tidy of that room does (the clean reads the dirt the human left), or two humans' walks,
/// always seen, end at the same minute within a robot action (their observations come in
/// declaration order).
struct OrderedTies {
  bool enter_as_leaves = false;
  bool clean_after_human = false;
  bool seen_together = false;
};

OrderedTies ordered_ties(const json& policy, bool go_always_seen) {
  OrderedTies t;
  for (const json& n : policy["nodes"]) {
    if (n["edges"].empty()) continue;
    std::set<Time> ends;
    for (const json& e : n["edges"]) ends.insert(policy["nodes"][e["target"].get<std::size_t>()]["time"].get<Time>());
    const Call robot = parse_call(n["action"].get<std::string>());
    for (const json& s : n["belief"]) {
      std::map<Time, int> walks_ending;
      for (const json& h : s["humans"]) {
        if (h["agenda"].empty()) continue;
        const Time end = h["ht"].get<Time>() + h["d"].get<Time>();
        const Call next = parse_call(h["agenda"][0].get<std::string>());
        const std::string where = s["state"].value("human-in(" + h["name"].get<std::string>() + ")", std::string());
        if (ends.count(end) && robot.args.size() == 1 && next.args.size() == 2) {
          if (robot.name == "robot-move" && next.name == "go" && where == robot.args[0] && next.args[1] != where)
            t.enter_as_leaves = true;
          if (robot.name == "robot-clean" && (next.name == "mess" || next.name == "tidy") && next.args[1] == robot.args[0])
            t.clean_after_human = true;
        }
        if (go_always_seen && next.name == "go" && end <= *ends.rbegin()) ++walks_ending[end];
      }
      for (const auto& [minute, count] : walks_ending)
        if (count >= 2) t.seen_together = true;
    }
  }
  return t;
}

std::set<std::string> human_names(const Draw& d) {
  std::set<std::string> out;
  for (const HumanDraw& h : d.humans) out.insert(h.name);
  return out;
}

/// Prints problem `i` as a problem file when asked for it (HUMANS_CROSSCHECK_YAML=i) or `failed`.
void maybe_print(const Builder& b, int i, bool failed) {
  const char* wanted = std::getenv("HUMANS_CROSSCHECK_YAML");
  if (!failed && (wanted == nullptr || std::atoi(wanted) != i)) return;
  std::printf("--- problem %d%s ---\n%s---\n", i, failed ? " (a check failed)" : "", to_yaml(b.spec).c_str());
}

// --- The generated problems ------------------------------------------------------------------------

TEST(HumansCrosscheck, TheCountersReadWhoWasSeen) {
  // A hand-written policy: the root waits and sees h2 walk to r1 (or not), and h1 walk to r2 on
  // both branches; then it moves to r2 or waits. Only h2's observation tells the branches apart.
  const json obs_h2 = json::array({json{{"variable", "human-in(h2)"}, {"value", "r1"}}});
  const json obs_h1 = json::array({json{{"variable", "human-in(h1)"}, {"value", "r2"}}});
  auto node = [](int id, const std::string& action, Time time, json edges) {
    return json{{"id", id}, {"action", action}, {"time", time}, {"belief", json::array()}, {"edges", std::move(edges)}};
  };
  auto edge = [](json observations, json observed, int target) {
    return json{{"observations", std::move(observations)}, {"observed", std::move(observed)}, {"target", target}};
  };
  const json policy{
      {"root", 0},
      {"nodes", json::array({node(0, "robot-wait", 0,
                                  json::array({edge(json::array({obs_h1, obs_h2, json::array()}),
                                                    json::array({"go(h1, r2)", "go(h2, r1)"}), 1),
                                               edge(json::array({obs_h1, json::array()}), json::array({"go(h1, r2)"}), 2)})),
                             node(1, "robot-move(r2)", 1, json::array()), node(2, "robot-wait", 1, json::array())})}};
  const std::set<std::string> names{"h1", "h2"};
  const auto who = emitters(policy["nodes"][0]["edges"][0], names);
  ASSERT_EQ(who.size(), 2u);
  EXPECT_EQ(who[0], std::set<std::string>{"h1"});
  EXPECT_EQ(who[1], std::set<std::string>{"h2"});
  EXPECT_EQ(emitters(json{{"observed", json::array({"mess(h1, r2) or mess(h2, r2)", "idle"})}}, names),
            (std::vector<std::set<std::string>>{{"h1", "h2"}, {}}));
  EXPECT_TRUE(branches_on(policy, names, "h2", false));
  EXPECT_TRUE(branches_on(policy, names, "h2", true));
  EXPECT_FALSE(branches_on(policy, names, "h1", false));
  const Call c = parse_call("go(h1, r2)");
  EXPECT_EQ(c.name, "go");
  EXPECT_EQ(c.args, (std::vector<std::string>{"h1", "r2"}));
  EXPECT_TRUE(parse_call("idle").args.empty());
}

TEST(HumansCrosscheck, TheGeneratorIsDeterministic) {
  const auto a = fixtures::ground_or_throw(render(random_draw(kSeed + 3)).spec);
  const auto b = fixtures::ground_or_throw(render(random_draw(kSeed + 3)).spec);
  EXPECT_EQ(solve(*a, false, true).policy, solve(*b, false, true).policy);
  EXPECT_EQ(to_yaml(render(random_draw(kSeed + 3)).spec), to_yaml(render(random_draw(kSeed + 3)).spec));
  EXPECT_NE(to_yaml(render(random_draw(kSeed + 3)).spec), to_yaml(render(random_draw(kSeed + 4)).spec));
}

TEST(HumansCrosscheck, TheGeneratedHumansAndAgendasAreGrounded) {
  // Problem::humans are the declared humans in declaration order; every agenda is its owner's;
  // the initial agenda combinations are the joint agendas as drawn, or the product of each
  // human's, with the probabilities drawn; the default horizon is the longest agenda of any human.
  int three = 0, joint = 0, swapped = 0, defaults = 0, uncertain = 0, empty = 0;
  for (int i = 0; i < kProblems; ++i) {
    SCOPED_TRACE("random problem " + std::to_string(i));
    const Draw d = random_draw(kSeed + static_cast<std::uint64_t>(i));
    const auto p = fixtures::ground_or_throw(render(d).spec);
    ASSERT_EQ(p->humans.size(), d.humans.size());
    for (std::size_t h = 0; h < d.humans.size(); ++h)
      EXPECT_EQ(p->objects[static_cast<std::size_t>(p->humans[h])], d.humans[h].name);
    std::map<std::string, std::pair<std::size_t, double>> drawn;  // agenda -> (human, probability)
    for (std::size_t h = 0; h < d.humans.size(); ++h)
      for (const AgendaDraw& a : d.humans[h].agendas) drawn[a.name] = {h, a.probability};
    ASSERT_EQ(p->agendas.size(), drawn.size());
    for (const Agenda& a : p->agendas) {
      ASSERT_TRUE(drawn.count(a.name)) << a.name;
      EXPECT_EQ(a.human, static_cast<std::int32_t>(drawn[a.name].first)) << a.name;
      if (d.joint.empty()) {
        EXPECT_NEAR(a.probability, drawn[a.name].second, 1e-12) << a.name;
      }
      if (a.actions.empty()) ++empty;
    }
    const std::vector<JointAgenda> combos = p->initial_agendas();
    double total = 0;
    for (const JointAgenda& j : combos) {
      ASSERT_EQ(j.agendas.size(), d.humans.size());
      for (std::size_t h = 0; h < d.humans.size(); ++h)
        EXPECT_EQ(p->agendas[static_cast<std::size_t>(j.agendas[h])].human, static_cast<std::int32_t>(h));
      total += j.probability;
    }
    EXPECT_NEAR(total, 1.0, 1e-9);
    if (d.joint.empty()) {
      std::size_t product = 1;
      for (const HumanDraw& h : d.humans) product *= h.agendas.size();
      EXPECT_EQ(combos.size(), product);
    } else {
      ASSERT_EQ(combos.size(), d.joint.size());
      for (std::size_t k = 0; k < combos.size(); ++k) {
        EXPECT_EQ(combos[k].name, d.joint[k].name);
        EXPECT_NEAR(combos[k].probability, d.joint[k].probability, 1e-12);
        for (std::size_t h = 0; h < d.humans.size(); ++h)
          EXPECT_EQ(p->agendas[static_cast<std::size_t>(combos[k].agendas[h])].name, d.humans[h].agendas[d.joint[k].pick[h]].name);
      }
    }
    if (!d.horizon) {
      ++defaults;
      EXPECT_EQ(p->horizon, d.ht + longest_agenda(d));
    }
    three += d.humans.size() == 3 ? 1 : 0;
    joint += d.joint.empty() ? 0 : 1;
    swapped += d.humans[0].name == "h2" ? 1 : 0;
    uncertain += uncertain_humans(d) ? 1 : 0;
  }
  std::printf("humans generator: %d problems, %d with three humans, %d with joint agendas, %d with h2 declared first, "
              "%d with uncertain human durations, %d on the default horizon, %d empty agendas\n",
              kProblems, three, joint, swapped, uncertain, defaults, empty);
  EXPECT_GE(three, kProblems / 5);
  EXPECT_GE(joint, kProblems / 8);
  EXPECT_GE(swapped, kProblems / 8);
  EXPECT_GE(uncertain, kProblems / 2);
  EXPECT_LE(uncertain, kProblems * 9 / 10);
  EXPECT_GE(defaults, kProblems / 20);
  EXPECT_GE(empty, 5);
}

TEST(HumansCrosscheck, TheWrittenProblemFileLoadsAsTheSameProblem) {
  // to_yaml() (the reports' problem files) through the real loader gives the same answer.
  for (int i = 0; i < 12; ++i) {
    SCOPED_TRACE("random problem " + std::to_string(i));
    const Builder b = render(random_draw(kSeed + static_cast<std::uint64_t>(i)));
    const auto direct = fixtures::ground_or_throw(b.spec);
    const auto loaded = testing::problem_from_yaml(to_yaml(b.spec));
    ASSERT_TRUE(loaded) << to_yaml(b.spec);
    const Result x = solve(*direct, false, true), y = solve(*loaded, false, true);
    EXPECT_EQ(x.value, y.value);
    EXPECT_EQ(x.cost, y.cost);
    EXPECT_EQ(x.policy["nodes"].size(), y.policy["nodes"].size());
  }
}

TEST(HumansCrosscheck, RandomProblems) {
  const auto t0 = std::chrono::steady_clock::now();
  int acting = 0, branching = 0, three = 0, joint = 0, uncertain = 0, with_control = 0;
  std::vector<int> on_human(3, 0);  // policies branching on the k-th declared human's observations
  int on_any = 0, acts_on_second = 0, on_third = 0;
  int tie_humans = 0, tie_three = 0, tie_robot = 0, tie_problems = 0;
  int enter_as_leaves = 0, clean_after_human = 0, seen_together = 0;
  int completed = 0, not_completed = 0;
  std::size_t nodes = 0;
  for (int i = 0; i < kProblems; ++i) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(i);
    SCOPED_TRACE("random problem " + std::to_string(i) + " (seed " + std::to_string(seed) + ")");
    const bool failed_before = ::testing::Test::HasFailure();
    const auto t1 = std::chrono::steady_clock::now();
    const Draw d = random_draw(seed);
    const Builder b = render(d);
    const auto p = fixtures::ground_or_throw(b.spec);
    ASSERT_EQ(p->humans.size(), d.humans.size());

    Result brute;
    const Result r = check_problem(*p, false, static_cast<std::uint64_t>(i), 600, &brute);
    ASSERT_FALSE(r.policy["nodes"].empty());
    EXPECT_TRUE(r.policy["nodes"][0]["belief"][0].contains("humans"));
    if (i % 3 == 0) {
      ++with_control;
      const Result c = check_problem(*p, true, static_cast<std::uint64_t>(i) + 1000000, 300);
      EXPECT_LE(c.value, r.value + 1e-9);
    }

    const std::set<std::string> names = human_names(d);
    bool any = false;
    for (std::size_t k = 0; k < d.humans.size(); ++k)
      if (branches_on(r.policy, names, d.humans[k].name, false)) {
        ++on_human[k];
        any = true;
      }
    on_any += any ? 1 : 0;
    if (d.humans.size() == 3 && branches_on(r.policy, names, d.humans[2].name, false)) ++on_third;
    if (branches_on(r.policy, names, d.humans[1].name, true)) ++acts_on_second;
    const Time ht0 = d.clocks ? d.ht : 0;
    Ties t = ties(r.policy, ht0);
    const Ties tb = ties(brute.policy, ht0);
    t.humans = t.humans || tb.humans;
    t.three = t.three || tb.three;
    t.robot = t.robot || tb.robot;
    tie_humans += t.humans ? 1 : 0;
    tie_three += t.three ? 1 : 0;
    tie_robot += t.robot ? 1 : 0;
    tie_problems += t.humans || t.robot ? 1 : 0;
    OrderedTies o = ordered_ties(r.policy, d.go_seen == 1);
    const OrderedTies ob = ordered_ties(brute.policy, d.go_seen == 1);
    enter_as_leaves += o.enter_as_leaves || ob.enter_as_leaves ? 1 : 0;
    clean_after_human += o.clean_after_human || ob.clean_after_human ? 1 : 0;
    seen_together += o.seen_together || ob.seen_together ? 1 : 0;
    if (branches(r.policy)) ++branching;
    if (r.policy["nodes"].size() > 1) ++acting;
    three += d.humans.size() == 3 ? 1 : 0;
    joint += d.joint.empty() ? 0 : 1;
    uncertain += uncertain_humans(d) ? 1 : 0;
    completed += d.require == AgendaRequirement::Completed ? 1 : 0;
    not_completed += d.require == AgendaRequirement::NotCompleted ? 1 : 0;
    nodes += r.policy["nodes"].size();
    const bool failed = ::testing::Test::HasFailure() && !failed_before;
    maybe_print(b, i, failed);
    if (std::getenv("CROSSCHECK_VERBOSE"))
      std::printf("problem %d: %zu humans%s value %.4f cost %.4f nodes %zu (brute %zu) %.3f s%s%s%s\n", i, d.humans.size(),
                  d.joint.empty() ? "" : " joint", r.value, r.cost, r.policy["nodes"].size(), brute.policy["nodes"].size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(), any ? " on-human" : "",
                  t.humans ? " tie-humans" : "", t.robot ? " tie-robot" : "");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "humans crosscheck: %d problems in %.1f s (%d with three humans, %d with joint agendas, %d with uncertain human "
      "durations, %d requiring the agendas completed, %d not completed; %d also with search control); %d policies act, "
      "%d branch; %d branch on a human's observations alone: on the first declared human's in %d, the second's in %d "
      "(acting differently in %d), the third's in %d; ties in %d: two humans ending at the same minute in %d (three in "
      "%d), a human ending with the robot's action in %d; ties whose order matters: the robot entering a room as a human "
      "leaves it in %d, a clean ending with a human's mess or tidy of the room in %d, two seen walks ending together in "
      "%d; %zu nodes\n",
      kProblems, seconds, three, joint, uncertain, completed, not_completed, with_control, acting, branching, on_any,
      on_human[0], on_human[1], acts_on_second, on_third, tie_problems, tie_humans, tie_three, tie_robot, enter_as_leaves, clean_after_human, seen_together,
      nodes);
  // The problems exercise D5, not one human in disguise.
  EXPECT_GE(acting, kProblems / 3);
  EXPECT_GE(branching, kProblems / 4);
  EXPECT_GE(on_human[0], kProblems / 10);
  EXPECT_GE(on_human[1], kProblems / 10);
  EXPECT_GE(acts_on_second, kProblems / 20);
  EXPECT_GE(on_third, 5);
  EXPECT_GE(tie_humans, kProblems / 10);
  EXPECT_GE(tie_robot, kProblems / 10);
  EXPECT_GE(enter_as_leaves, 5);
  EXPECT_GE(clean_after_human, 5);
  EXPECT_GE(seen_together, 5);
}

// --- A second human who does nothing ---------------------------------------------------------------

/// The policy's nodes as (action, time, value, cost, edge count), in order; `robot-look(h1)` is
/// the implicit human's `robot-look`.
std::vector<std::tuple<std::string, Time, double, double, std::size_t>> shape(const json& policy) {
  std::vector<std::tuple<std::string, Time, double, double, std::size_t>> out;
  for (const json& n : policy["nodes"]) {
    std::string action = n["action"].get<std::string>();
    if (action == "robot-look(h1)") action = "robot-look";
    out.emplace_back(action, n["time"].get<Time>(), n["value"].get<double>(), n["cost"].get<double>(), n["edges"].size());
  }
  return out;
}

TEST(HumansCrosscheck, AnIdleSecondHumanChangesNothing) {
  // A one-human problem (its human h1 in a room, the robot free to go anywhere but `out`) written
  // with one declared human, with the implicit human, and with a second human h2 standing `out`
  // of the way with nothing to do: no agendas (the implicit `none`), declared after h1; an
  // explicit empty agenda, declared before h1; or joint agendas pairing each of h1's with h2's
  // empty one. The robot looks only at humans who are not out. Same value, cost and policy; under
  // `not-completed` the idle human's finished agenda makes every stop worth 0 instead.
  constexpr int kPairs = 24;
  int acting = 0, not_completed = 0;
  for (int i = 0; i < kPairs; ++i) {
    const std::uint64_t seed = kSeed + 900000 + static_cast<std::uint64_t>(i);
    SCOPED_TRACE("idle-human problem " + std::to_string(i) + " (seed " + std::to_string(seed) + ")");
    Draw one = random_draw(seed, 1, true);
    if (i % 5 == 0) one.require = AgendaRequirement::NotCompleted;
    const bool failed_before = ::testing::Test::HasFailure();
    one.humans[0].named = i % 2 == 0;
    one.guarded = one.humans[0].name;

    Draw none = one;  // h2 with no agendas, declared second
    none.humans.front().named = true;
    none.humans.push_back(HumanDraw{"h2", kOut, {}, true});
    Draw empty_first = one;  // h2 with an empty agenda, declared first
    empty_first.humans.front().named = true;
    empty_first.humans.insert(empty_first.humans.begin(), HumanDraw{"h2", kOut, {AgendaDraw{"B1", 1.0, {}}}, true});
    Draw joint = one;  // joint agendas: each of h1's with h2's empty one
    joint.humans.front().named = true;
    joint.humans.push_back(HumanDraw{"h2", kOut, {AgendaDraw{"B1", 1.0, {}}}, true});
    for (std::size_t k = 0; k < one.humans[0].agendas.size(); ++k)
      joint.joint.push_back({"J" + str(static_cast<std::int64_t>(k) + 1), one.humans[0].agendas[k].probability, {k, 0}});

    const Builder declared = render(one), implicit = render(one, false);
    const auto p1 = fixtures::ground_or_throw(declared.spec);
    const auto p0 = fixtures::ground_or_throw(implicit.spec);
    ASSERT_EQ(p1->humans.size(), 1u);
    ASSERT_TRUE(p0->humans.empty());
    const Result base = check_problem(*p1, false, seed, 300);
    {
      SCOPED_TRACE("the implicit human");
      const Result r = check_problem(*p0, false, seed, 300);
      EXPECT_NEAR(r.value, base.value, 1e-9);
      EXPECT_NEAR(r.cost, base.cost, 1e-9);
      EXPECT_EQ(shape(r.policy), shape(base.policy));
    }
    acting += base.policy["nodes"].size() > 1 ? 1 : 0;
    const bool nc = one.require == AgendaRequirement::NotCompleted;
    not_completed += nc ? 1 : 0;
    for (const auto& [what, draw] : {std::pair<const char*, const Draw*>{"h2 without agendas, declared second", &none},
                                     {"h2 with an empty agenda, declared first", &empty_first},
                                     {"joint agendas with h2's empty one", &joint}}) {
      SCOPED_TRACE(what);
      const Builder b = render(*draw);
      const auto p2 = fixtures::ground_or_throw(b.spec);
      ASSERT_EQ(p2->humans.size(), 2u);
      const Result r = check_problem(*p2, false, seed, 300);
      if (nc) {
        EXPECT_NEAR(r.value, 0.0, 1e-12) << "the idle human's agenda is finished: no stop meets not-completed";
        EXPECT_EQ(r.policy["nodes"].size(), 1u);
      } else {
        EXPECT_NEAR(r.value, base.value, 1e-9);
        EXPECT_NEAR(r.cost, base.cost, 1e-9);
        EXPECT_EQ(shape(r.policy), shape(base.policy));
      }
      if (::testing::Test::HasFailure() && !failed_before)
        std::printf("--- %s ---\n%s--- its one-human problem ---\n%s---\n", what, to_yaml(b.spec).c_str(),
                    to_yaml(declared.spec).c_str());
    }
  }
  std::printf("idle second human: %d problems (%d under not-completed), %d policies act\n", kPairs, not_completed, acting);
  EXPECT_GE(acting, kPairs / 3);
}

}  // namespace
}  // namespace cohabit::planner
