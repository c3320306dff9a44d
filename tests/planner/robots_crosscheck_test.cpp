// Cross-checks of the search on problems with several robots (docs/planner.md D6): 200 small
// random homes (seeded, so every run sees the same problems) with two robots most of the time and
// three sometimes, each robot of its own kind (a subtype of `robot`, `k1`, `k2`, `k3`; now and
// then two robots of one kind) with the kind's own schemas, so its own durations and costs:
// `move-k1(b: k1, to: location)`, `clean-k1(b: k1, r: room)` (a kind may not clean at all),
// `wait-k1(b: k1)` or one `wait(b: robot)` for every robot, and sometimes `look-k1(b: k1)` that
// senses where the first human is. Robot durations are fixed or of 2-3 points (D3 forms); one or
// two humans with short agendas (1-3 actions, fixed or 2-3-point durations), seen or not when
// they walk. No robot may share a room with a human (every human, or the first only), the robots
// often may not share a room with each other (but the dock), and sometimes a clock-reading
// constraint docks a robot from some minute on or closes a room to every robot, or one robot must
// eventually visit a room. Goals: each room clean and each robot docked, with weights. Horizons
// are small, so that brute force plans every problem in milliseconds. The problems are written as
// problem files and read through the real loader (a failing problem is printed as its file, which
// `cohabit plan` reads). For every problem:
//   (a) brute force (SearchOptions::prune off) and the pruned search find the same value and cost,
//       without and (every fourth problem) with search control, which never raises the value;
//   (b) both policies pass the independent checker (planner/evaluator.h: joint choices, every
//       situation's `robots`, edges grouped by (observations, t', robots ending) with `ended`);
//   (c) Monte Carlo runs of the policy (planner/montecarlo.h) agree with its value and cost within
//       4 standard errors;
//   (d) every fifth problem, the reference's own brute force (planner/reference.h ReferenceSolver,
//       no Space, no Search) finds the same value and cost at the root.
// The generator is checked to exercise D6, not one robot in disguise: the policies are counted
// that use two robots concurrently (a node with one robot busy and another starting an action),
// branch on observations, have a busy robot's end tie with another robot's (an edge whose `ended`
// names two robots, one busy since an earlier node), choose the all-stop while a robot is busy,
// and hold a busy robot of uncertain duration (a belief whose situations differ in that robot's
// end); the counts are asserted. That (b) can fail on D6's parts is checked too: a busy robot's
// end moved, a robot left out of an edge's `ended`, a stopped robot written idle and an action
// replaced by `stop`, in the generated policies, are each reported.
//
// One declared robot is the one-robot model (D6): 20 one-robot problems written with a declared
// robot (its actions naming it) and with no type `robot` give exactly the same value, cost,
// expanded count, plan text and policy JSON (robot names taken out of the action and variable
// names).
//
// The checks (a) to (c) are durations_generator.h's check_problem(). With CROSSCHECK_VERBOSE set
// every problem's line is printed; ROBOTS_CROSSCHECK_YAML=i prints problem i's file, as does every
// problem on which a check fails; ROBOTS_CROSSCHECK_PROBLEMS=n, ROBOTS_CROSSCHECK_SEED=s and
// ROBOTS_CROSSCHECK_RUNS=r explore other seeds or look closer with more Monte Carlo runs. Under
// AddressSanitizer a quarter of the problems and half the pairs are checked (the thresholds are
// fractions of the number).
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
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/reference.h"
#include "planner/search.h"
#include "tests/planner/durations_generator.h"
#include "tests/planner/policy_check_text.h"
#include "tests/planner/yaml_problem.h"

#if defined(__SANITIZE_ADDRESS__)
#define COHABIT_ROBOTS_CROSSCHECK_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define COHABIT_ROBOTS_CROSSCHECK_SANITIZED 1
#endif
#endif

namespace cohabit::planner {
namespace {

using durations_testing::check_problem;
using testing::check_report;
using durations_testing::quoted;
using durations_testing::Result;
using durations_testing::yaml_number;
using nlohmann::json;

#if defined(COHABIT_ROBOTS_CROSSCHECK_SANITIZED)
constexpr int kScale = 4;
#else
constexpr int kScale = 1;
#endif
constexpr int kProblems = 200 / kScale;
constexpr int kPairs = 20 / (kScale > 1 ? 2 : 1);
constexpr std::uint64_t kSeed = 61000;

std::string str(std::int64_t v) { return std::to_string(v); }

/// How many random problems, and the first seed: kProblems from kSeed, unless
/// ROBOTS_CROSSCHECK_PROBLEMS / ROBOTS_CROSSCHECK_SEED say otherwise (to explore further seeds;
/// the counts' thresholds are fractions of the number).
int problem_count() {
  const char* n = std::getenv("ROBOTS_CROSSCHECK_PROBLEMS");
  return n != nullptr && std::atoi(n) > 0 ? std::atoi(n) : kProblems;
}
/// Monte Carlo runs per policy: `runs`, or ROBOTS_CROSSCHECK_RUNS (to look closer at a problem).
int mc_runs(int runs) {
  const char* r = std::getenv("ROBOTS_CROSSCHECK_RUNS");
  return r != nullptr && std::atoi(r) > 0 ? std::atoi(r) : runs;
}
std::uint64_t first_seed() {
  const char* s = std::getenv("ROBOTS_CROSSCHECK_SEED");
  return s != nullptr ? std::strtoull(s, nullptr, 10) : kSeed;
}

// --- The problems, drawn ---------------------------------------------------------------------------

/// A duration as drawn: one point (a fixed duration) or several, in increasing order.
using Points = DurationDistribution;

/// The YAML of a duration: `2`, or `{2: 0.5, 3: 0.5}`.
std::string yaml_duration(const Points& p) {
  if (p.size() == 1) return str(p.front().minutes);
  std::string out = "{";
  for (std::size_t i = 0; i < p.size(); ++i) out += (i ? ", " : "") + str(p[i].minutes) + ": " + yaml_number(p[i].probability);
  return out + "}";
}

/// Probabilities that read well in a problem file, by number of parts.
const std::vector<std::vector<double>>& splits(std::size_t n) {
  static const std::vector<std::vector<std::vector<double>>> kSplits = {
      {},
      {{1.0}},
      {{0.5, 0.5}, {0.6, 0.4}, {0.3, 0.7}, {0.25, 0.75}, {0.8, 0.2}},
      {{0.2, 0.3, 0.5}, {0.5, 0.25, 0.25}, {0.4, 0.4, 0.2}}};
  return kSplits.at(n);
}

/// A duration of 1 point in lo..hi, or (with probability `p_uncertain`) of 2 points, sometimes 3.
Points random_points(std::mt19937_64& rng, Time lo, Time hi, double p_uncertain) {
  auto uni = [&](Time a, Time b) { return std::uniform_int_distribution<Time>(a, b)(rng); };
  std::size_t n = std::bernoulli_distribution(p_uncertain)(rng) ? 2 : 1;
  if (n == 2 && hi - lo >= 2 && std::bernoulli_distribution(0.15)(rng)) n = 3;
  n = std::min<std::size_t>(n, static_cast<std::size_t>(hi - lo + 1));
  std::set<Time> minutes;
  while (minutes.size() < n) minutes.insert(uni(lo, hi));
  const auto& options = splits(n);
  const std::vector<double>& split = options[static_cast<std::size_t>(uni(0, static_cast<Time>(options.size()) - 1))];
  Points out;
  std::size_t i = 0;
  for (const Time m : minutes) out.push_back({m, split[i++]});
  return out;
}

/// A kind of robot (a subtype of `robot`) and its schemas' durations and costs.
struct KindDraw {
  std::string type;  ///< k1, k2, k3
  Points move, clean, wait;
  int move_cost = 1, clean_cost = 2;
  bool cleans = true;
  Time look = 0;       ///< 0: this kind cannot look
  bool slip = false;   ///< a clean may leave the dirt; the robot senses the room's dirt afterwards
};

struct RobotDraw {
  std::string name;
  std::size_t kind = 0;
  std::string start;  ///< dock or a room
};

enum class Kind { Go, Mess, Idle };

/// One human action of an agenda: go to or mess `room`, or idle.
struct Act {
  Kind kind = Kind::Idle;
  std::size_t room = 0;
};

struct AgendaDraw {
  std::string name;
  double probability = 1.0;
  std::vector<Act> acts;
};

struct HumanDraw {
  std::string name;
  std::size_t start = 0;  ///< a room
  std::vector<AgendaDraw> agendas;
};

/// A problem as drawn, before it is written with declared robots (or, with one robot, without).
struct Draw {
  std::string name;
  std::vector<std::string> rooms;
  std::vector<KindDraw> kinds;
  std::vector<RobotDraw> robots;  ///< in declaration order; robots of one kind are adjacent
  /// One `wait(b: robot)` for every robot (of these points) instead of one per kind.
  std::optional<Points> shared_wait;
  /// With one kind: its robots are objects of type `robot` itself, and its schemas take `b: robot`.
  bool plain = false;
  /// With one human: no type `human` (the implicit human, `human-in` a variable of its own).
  bool implicit_human = false;
  std::vector<HumanDraw> humans;
  Points go, mess, idle;
  bool go_seen = true, mess_split = false;
  std::vector<int> dirt;
  bool uncertain_dirt = false;  ///< the first room's dirt is 0 or 1
  std::vector<int> room_weights, docked_weights;
  /// 0: no robot with any human; 1: the same, written `at(b) != human-in(h)`; 2: with the first
  /// human only.
  int guard = 0;
  /// 0: robots may share rooms; 1: not but the dock (`implies`); 2: the same written with `or`.
  int apart = 0;
  std::optional<std::pair<std::size_t, Time>> docked_from;  ///< robot, minute: docked after it
  std::optional<std::pair<std::size_t, Time>> closed_from;  ///< room, minute: no robot after it
  std::optional<std::pair<std::size_t, std::size_t>> visit;  ///< robot, room: eventually there
  bool clocks = false;
  Time rt = 0, ht = 0;
  Time horizon = 0;
  AgendaRequirement require = AgendaRequirement::Any;
};

Time start_time(const Draw& d) { return std::max(d.rt, d.ht); }

bool uncertain_robots(const Draw& d) {
  for (const KindDraw& k : d.kinds)
    if (k.move.size() > 1 || (k.cleans && k.clean.size() > 1) || (!d.shared_wait && k.wait.size() > 1)) return true;
  return d.shared_wait && d.shared_wait->size() > 1;
}

bool uncertain_humans(const Draw& d) { return d.go.size() > 1 || d.mess.size() > 1 || d.idle.size() > 1; }

/// The problem of `seed` with `n_robots` robots (0: two, or three with probability 0.25).
Draw random_draw(std::uint64_t seed, int n_robots = 0) {
  std::mt19937_64 rng(seed);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto coin = [&](double p) { return std::bernoulli_distribution(p)(rng); };

  Draw d;
  d.name = "random-robots-" + str(static_cast<std::int64_t>(seed));
  if (n_robots == 0) n_robots = coin(0.25) ? 3 : 2;
  const bool three = n_robots == 3;
  const int n_humans = three ? 1 : coin(0.5) ? 2 : 1;
  const int n_rooms = n_humans == 1 && coin(three ? 0.5 : 0.3) ? 2 : 3;
  for (int i = 1; i <= n_rooms; ++i) d.rooms.push_back("r" + str(i));
  auto room = [&] { return static_cast<std::size_t>(uni(0, n_rooms - 1)); };

  // The kinds: one per robot, or (sometimes) the first two robots of one kind.
  const bool same_kind = n_robots > 1 && coin(0.15);
  const int n_kinds = same_kind ? n_robots - 1 : n_robots;
  for (int k = 0; k < n_kinds; ++k) {
    KindDraw kind;
    kind.type = "k" + str(k + 1);
    kind.move = random_points(rng, 1, 2, three ? 0.2 : 0.3);
    kind.clean = random_points(rng, 1, 4, three ? 0.35 : 0.55);
    kind.wait = random_points(rng, 1, 2, 0.15);
    kind.move_cost = uni(1, 2);
    kind.clean_cost = uni(1, 3);
    kind.cleans = k == 0 || coin(0.75);
    kind.look = !three && coin(0.3) ? uni(1, 2) : 0;
    kind.slip = kind.cleans && coin(0.2);
    d.kinds.push_back(std::move(kind));
  }
  if (coin(0.3)) d.shared_wait = random_points(rng, 1, 2, 0.2);
  d.plain = n_kinds == 1 && coin(0.5);
  std::vector<std::string> names{"b1", "b2", "b3"};
  names.resize(static_cast<std::size_t>(n_robots));
  // Sometimes b2 is declared before b1: ties go by declaration order, not by name.
  if (n_robots > 1 && coin(0.25)) std::swap(names[0], names[1]);
  for (int r = 0; r < n_robots; ++r)
    d.robots.push_back({names[static_cast<std::size_t>(r)], static_cast<std::size_t>(same_kind ? std::max(0, r - 1) : r), "dock"});

  // The humans' actions, fixed more often than not.
  d.go = random_points(rng, 1, 3, 0.35);
  d.mess = random_points(rng, 1, 3, 0.3);
  d.idle = random_points(rng, 1, 4, 0.35);
  d.go_seen = coin(0.7);
  d.mess_split = coin(0.3);
  for (int h = 0; h < n_humans; ++h) {
    HumanDraw human{"h" + str(h + 1), room(), {}};
    const int n_agendas = uni(1, 2);
    const auto& options = splits(static_cast<std::size_t>(n_agendas));
    const std::vector<double>& split = options[static_cast<std::size_t>(uni(0, static_cast<int>(options.size()) - 1))];
    for (int a = 0; a < n_agendas; ++a) {
      AgendaDraw agenda{std::string(1, static_cast<char>('A' + h)) + str(a + 1), split[static_cast<std::size_t>(a)], {}};
      const int len = uni(1, n_humans == 1 && !three ? 3 : 2);
      for (int j = 0; j < len; ++j) {
        const int r = uni(0, 9);
        agenda.acts.push_back({r < 5 ? Kind::Go : r < 7 ? Kind::Mess : Kind::Idle, room()});
      }
      human.agendas.push_back(std::move(agenda));
    }
    d.humans.push_back(std::move(human));
  }
  d.implicit_human = n_humans == 1 && coin(0.3);

  // Where the robots start: at the dock, or in a room where no human is (one robot per room).
  std::set<std::size_t> taken;
  for (const HumanDraw& h : d.humans) taken.insert(h.start);
  for (RobotDraw& r : d.robots)
    if (coin(0.4)) {
      const std::size_t at = room();
      if (!taken.count(at)) {
        r.start = d.rooms[at];
        taken.insert(at);
      }
    }

  // Some dirt: the last room always dirty.
  for (std::size_t i = 0; i < d.rooms.size(); ++i) d.dirt.push_back(i + 1 == d.rooms.size() || coin(0.7) ? uni(1, 2) : 0);
  d.uncertain_dirt = coin(0.2);
  for (std::size_t i = 0; i < d.rooms.size(); ++i) d.room_weights.push_back(uni(1, 4));
  for (std::size_t i = 0; i < d.robots.size(); ++i) d.docked_weights.push_back(uni(0, 2));

  const int guard = uni(0, 9);
  d.guard = guard < 5 ? 0 : guard < 8 ? 1 : 2;
  const int apart = uni(0, 9);
  d.apart = apart < 4 ? 0 : apart < 8 ? 1 : 2;
  if (coin(0.25)) {
    d.clocks = true;
    d.rt = uni(0, 2);
    d.ht = uni(0, 2);
  }
  const Time start = start_time(d);
  d.horizon = start + (three ? uni(4, 6) : uni(5, 9));
  if (coin(0.2)) d.docked_from = {static_cast<std::size_t>(uni(0, n_robots - 1)), d.horizon - uni(0, 2)};
  if (coin(0.15)) d.closed_from = {room(), start + uni(1, 3)};
  if (coin(0.1)) d.visit = {static_cast<std::size_t>(uni(0, n_robots - 1)), room()};
  const int req = uni(0, 19);
  d.require = req < 14 ? AgendaRequirement::Any : req < 19 ? AgendaRequirement::Completed : AgendaRequirement::NotCompleted;
  return d;
}

/// A human action instance as an agenda names it.
std::string instance(const Draw& d, const HumanDraw& h, const Act& a) {
  const std::string who = d.implicit_human ? "" : h.name + ", ";
  switch (a.kind) {
    case Kind::Go: return "go(" + who + d.rooms[a.room] + ")";
    case Kind::Mess: return "mess(" + who + d.rooms[a.room] + ")";
    case Kind::Idle: break;
  }
  return "idle";
}

std::string list(const std::vector<std::string>& items, bool quote = false) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + (quote ? quoted(items[i]) : items[i]);
  return out + "]";
}

/// The problem as a problem file: with its robots declared (objects of the kinds' types, which
/// `robot` includes; every robot action's first parameter the acting robot), or, with one robot,
/// `declared` false: no type `robot`, `at` a variable of its own, the same actions without the
/// robot parameter (the implicit robot). Both are named `name`.
std::string render(const Draw& d, bool declared = true, const std::string& name = "") {
  if (!declared && d.robots.size() != 1) throw std::logic_error("only one robot can be implicit");
  if (d.plain && d.kinds.size() != 1) throw std::logic_error("only one kind can be of type robot itself");
  std::ostringstream y;
  y << "problem: " << (name.empty() ? d.name : name) << "\n";
  // The acting robot's location, a robot's location, and a formula over every robot.
  auto at = [&](const std::string& b) { return declared ? "at(" + b + ")" : std::string("at"); };
  auto every = [&](const std::string& body_of_at_b) {
    return declared ? "forall b in robot: " + body_of_at_b : body_of_at_b;
  };
  const std::string at_b = at("b");
  // A human's location, and a formula over every human (given the location of `h`).
  const bool ih = d.implicit_human;
  if (ih && d.humans.size() != 1) throw std::logic_error("only one human can be implicit");
  auto hin = [&](const std::string& h) { return ih ? std::string("human-in") : "human-in(" + h + ")"; };
  auto every_human = [&](const std::string& body_of_human_in_h) {
    return ih ? body_of_human_in_h : "forall h in human: " + body_of_human_in_h;
  };
  const std::string hin_h = hin("h");

  y << "types:\n  room: {}\n  location: {includes: [room]}\n" << (ih ? "" : "  human: {}\n");
  if (declared && d.plain) y << "  robot: {}\n";
  if (declared && !d.plain) {
    std::vector<std::string> kinds;
    for (const KindDraw& k : d.kinds) {
      y << "  " << k.type << ": {}\n";
      kinds.push_back(k.type);
    }
    y << "  robot: {includes: " << list(kinds) << "}\n";
  }
  y << "objects:\n  room: " << list(d.rooms) << "\n  location: [dock]\n";
  std::vector<std::string> humans;
  for (const HumanDraw& h : d.humans) humans.push_back(h.name);
  if (!ih) y << "  human: " << list(humans) << "\n";
  if (declared)
    for (std::size_t r = 0; r < d.robots.size();) {
      std::vector<std::string> same;
      const std::size_t kind = d.robots[r].kind;
      for (; r < d.robots.size() && d.robots[r].kind == kind; ++r) same.push_back(d.robots[r].name);
      y << "  " << (d.plain ? "robot" : d.kinds[kind].type) << ": " << list(same) << "\n";
    }
  y << "functions:\n  " << (declared ? "at(robot)" : "at") << ": location\n  " << (ih ? "human-in" : "human-in(human)")
    << ": location\n"
    << "  dirt(room): int 0..9\n";

  y << "robot-actions:\n";
  auto robot_param = [&](const KindDraw& k, const std::string& rest) {
    if (!declared) return rest.empty() ? std::string() : "(" + rest + ")";
    return "(b: " + (d.plain ? std::string("robot") : k.type) + (rest.empty() ? "" : ", " + rest) + ")";
  };
  for (const KindDraw& k : d.kinds) {
    y << "  - action: " << quoted("move-" + k.type + robot_param(k, "to: location")) << "\n"
      << "    precondition: " << quoted("not (" + at_b + " = to)") << "\n"
      << "    duration: " << yaml_duration(k.move) << "\n    cost: " << k.move_cost << "\n"
      << "    effects: [" << quoted(at_b + " := to") << "]\n";
    if (k.cleans) {
      y << "  - action: " << quoted("clean-" + k.type + robot_param(k, "r: room")) << "\n"
        << "    precondition: " << quoted(at_b + " = r and dirt(r) > 0") << "\n"
        << "    duration: " << yaml_duration(k.clean) << "\n    cost: " << k.clean_cost << "\n";
      if (k.slip)
        y << "    outcomes:\n      - {probability: 0.75, effects: [\"dirt(r) := dirt(r) - 1\"]}\n"
          << "      - {probability: 0.25, effects: []}\n    observe: [\"sense dirt(r)\"]\n";
      else
        y << "    effects: [\"dirt(r) := dirt(r) - 1\"]\n";
    }
    if (!d.shared_wait)
      y << "  - action: " << quoted("wait-" + k.type + robot_param(k, "")) << "\n"
        << "    duration: " << yaml_duration(k.wait) << "\n    cost: 0\n";
    if (k.look > 0)
      y << "  - action: " << quoted("look-" + k.type + robot_param(k, "")) << "\n"
        << "    duration: " << k.look << "\n    cost: 0\n    observe: [\"sense " << hin("h1") << "\"]\n";
  }
  if (d.shared_wait)
    y << "  - action: " << quoted(declared ? "wait(b: robot)" : "wait") << "\n"
      << "    duration: " << yaml_duration(*d.shared_wait) << "\n    cost: 0\n";

  y << "human-actions:\n"
    << "  - action: " << quoted(ih ? "go(to: room)" : "go(h: human, to: room)") << "\n    duration: " << yaml_duration(d.go)
    << "\n    effects: [" << quoted(hin_h + " := to") << "]\n";
  if (d.go_seen) y << "    observe: [" << quoted(hin_h + " = to") << "]\n";
  y << "  - action: " << quoted(ih ? "mess(r: room)" : "mess(h: human, r: room)") << "\n    duration: " << yaml_duration(d.mess)
    << "\n";
  if (d.mess_split)
    y << "    outcomes:\n      - {probability: 0.5, effects: [\"dirt(r) := dirt(r) + 1\"]}\n"
      << "      - {probability: 0.5, effects: []}\n";
  else
    y << "    effects: [\"dirt(r) := dirt(r) + 1\"]\n";
  y << "  - action: idle\n    duration: " << yaml_duration(d.idle) << "\n";

  y << "agendas:\n";
  for (const HumanDraw& h : d.humans)
    for (const AgendaDraw& a : h.agendas) {
      std::vector<std::string> acts;
      for (const Act& x : a.acts) acts.push_back(instance(d, h, x));
      y << "  - {name: " << a.name << (ih ? "" : ", human: " + h.name) << ", probability: " << yaml_number(a.probability)
        << ", actions: " << list(acts, true) << "}\n";
    }

  y << "initial-state:\n";
  for (const RobotDraw& r : d.robots) y << "  " << at(r.name) << ": " << r.start << "\n";
  for (const HumanDraw& h : d.humans) y << "  " << hin(h.name) << ": " << d.rooms[h.start] << "\n";
  for (std::size_t i = d.uncertain_dirt ? 1 : 0; i < d.rooms.size(); ++i)
    y << "  dirt(" << d.rooms[i] << "): " << d.dirt[i] << "\n";
  if (d.uncertain_dirt)
    y << "initial-states:\n  - {probability: 0.5, state: {dirt(" << d.rooms[0] << "): 0}}\n"
      << "  - {probability: 0.5, state: {dirt(" << d.rooms[0] << "): 1}}\n";

  y << "constraints:\n";
  if (d.guard == 0)
    y << "  - {name: apart-from-humans, formula: "
      << quoted(every(every_human("forall r: not (" + at_b + " = r and " + hin_h + " = r)"))) << "}\n";
  if (d.guard == 1)
    y << "  - {name: apart-from-humans, formula: " << quoted(every(every_human(at_b + " != " + hin_h)))
      << "}\n";
  if (d.guard == 2)
    y << "  - {name: apart-from-h1, formula: " << quoted(every("forall r: not (" + at_b + " = r and " + hin("h1") + " = r)"))
      << "}\n";
  if (declared && d.apart == 1)
    y << "  - {name: robots-apart, formula: \"forall b, c in robot: (b != c and at(b) = at(c)) implies at(b) = dock\"}\n";
  if (declared && d.apart == 2)
    y << "  - {name: robots-apart, formula: \"forall b in robot: forall c in robot: b = c or at(b) != at(c) or at(b) = "
         "dock\"}\n";
  if (d.docked_from)
    y << "  - {name: docked-late, formula: "
      << quoted("always (time <= " + str(d.docked_from->second) + " or " + at(d.robots[d.docked_from->first].name) +
                " = dock)")
      << "}\n";
  if (d.closed_from)
    y << "  - {name: closed-late, formula: "
      << quoted(every("always (time <= " + str(d.closed_from->second) + " or " + at_b +
                      " != " + d.rooms[d.closed_from->first] + ")"))
      << "}\n";
  if (d.visit)
    y << "  - {name: visit, formula: "
      << quoted("eventually (" + at(d.robots[d.visit->first].name) + " = " + d.rooms[d.visit->second] + ")") << "}\n";

  int total = 0;
  for (const int w : d.room_weights) total += w;
  for (const int w : d.docked_weights) total += w;
  y << "goals:\n";
  for (std::size_t i = 0; i < d.rooms.size(); ++i)
    y << "  - {name: " << d.rooms[i] << "-clean, formula: \"dirt(" << d.rooms[i] << ") = 0\", weight: "
      << yaml_number(static_cast<double>(d.room_weights[i]) / total) << "}\n";
  for (std::size_t i = 0; i < d.robots.size(); ++i)
    if (d.docked_weights[i] > 0)
      y << "  - {name: " << d.robots[i].name << "-docked, formula: " << quoted(at(d.robots[i].name) + " = dock")
        << ", weight: " << yaml_number(static_cast<double>(d.docked_weights[i]) / total) << "}\n";

  // Search control (used every fourth problem): do not leave a dirty room dirty when nobody is in
  // it, after being there.
  y << "search-control:\n  - {name: clean-whenever-possible, formula: "
    << quoted(every("forall r: always (not ([(" + at_b + " = r) and (dirt(r) = d) and (d > 0)] and [next ((dirt(r) = d) "
                    "and (" + every_human("not (" + hin_h + " = r)") + "))]))"))
    << "}\n";
  if (d.clocks) y << "robot-time: " << d.rt << "\nhuman-time: " << d.ht << "\n";
  y << "horizon: " << d.horizon << "\n";
  if (d.require == AgendaRequirement::Completed) y << "require-agendas: completed\n";
  if (d.require == AgendaRequirement::NotCompleted) y << "require-agendas: not-completed\n";
  return y.str();
}

/// Prints problem `i`'s file when asked for it (ROBOTS_CROSSCHECK_YAML=i) or `failed`.
void maybe_print(const std::string& yaml, int i, bool failed, const char* what = "problem") {
  const char* wanted = std::getenv("ROBOTS_CROSSCHECK_YAML");
  if (!failed && (wanted == nullptr || std::atoi(wanted) != i)) return;
  std::printf("--- %s %d%s ---\n%s---\n", what, i, failed ? " (a check failed)" : "", yaml.c_str());
}

// --- What the policies show ------------------------------------------------------------------------

/// What a policy does with its robots, read off its JSON.
struct Shape {
  /// A node with some robot busy where another robot starts an action.
  bool concurrent = false;
  /// A node whose edges differ in what was seen (their non-empty observations), not only in who
  /// ended when; `acts_on_observations`: two such edges' targets act differently.
  bool observes = false;
  bool acts_on_observations = false;
  /// An edge whose `ended` names two or more robots (`busy_tie`: one of them busy since an
  /// earlier node, the other started at this one or also busy).
  bool tie = false;
  bool busy_tie = false;
  /// A node with some robot busy whose choice stops every idle robot.
  bool stop_while_busy = false;
  /// A belief with a busy robot whose end differs between its situations.
  bool uncertain_busy = false;
  /// A node whose edges differ in which robots ended or when (the robots' ends, not what they saw).
  bool ends_branch = false;
  /// Nodes where two or more robots start actions together.
  bool together = false;
};

/// The non-empty observations of an edge, in order (the empty robot observations left out).
json seen_of(const json& edge) {
  json out = json::array();
  for (const json& o : edge.at("observations"))
    if (!o.empty()) out.push_back(o);
  return out;
}

Shape shape_of(const json& policy) {
  Shape s;
  const json& nodes = policy.at("nodes");
  for (const json& n : nodes) {
    const json& edges = n.at("edges");
    if (edges.empty()) continue;
    const json& belief = n.at("belief");
    const json& first = belief.at(0);
    std::set<std::string> busy;
    std::vector<std::size_t> busy_index;
    for (std::size_t r = 0; r < first.at("robots").size(); ++r)
      if (first["robots"][r].at("state") == "busy") {
        busy.insert(first["robots"][r].at("name").get<std::string>());
        busy_index.push_back(r);
      }
    int starting = 0;
    for (const json& c : n.at("choice"))
      if (c.at("action") != "stop") ++starting;
    if (!busy.empty() && starting > 0) s.concurrent = true;
    if (!busy.empty() && starting == 0) s.stop_while_busy = true;
    if (starting >= 2) s.together = true;
    for (const std::size_t r : busy_index) {
      std::set<Time> ends;
      for (const json& x : belief) ends.insert(x.at("robots").at(r).at("end").get<Time>());
      if (ends.size() > 1) s.uncertain_busy = true;
    }
    std::map<std::string, std::set<std::string>> actions_by_seen;
    std::set<std::string> ending;
    for (const json& e : edges) {
      const json& target = nodes.at(e.at("target").get<std::size_t>());
      actions_by_seen[seen_of(e).dump()].insert(target.at("action").get<std::string>());
      ending.insert(e.at("ended").dump() + "@" + target.at("time").dump());
      const json& ended = e.at("ended");
      if (ended.size() >= 2) {
        s.tie = true;
        for (const json& name : ended)
          if (busy.count(name.get<std::string>())) s.busy_tie = true;
      }
    }
    if (actions_by_seen.size() > 1) {
      s.observes = true;
      std::set<std::string> all;
      for (const auto& [seen, actions] : actions_by_seen) all.insert(actions.begin(), actions.end());
      if (all.size() > 1) s.acts_on_observations = true;
    }
    if (ending.size() > 1) s.ends_branch = true;
  }
  return s;
}

// --- The tests -------------------------------------------------------------------------------------

TEST(RobotsCrosscheck, TheShapeCountersReadThePolicy) {
  // A hand-written policy: at t=0 b1 moves and b2 cleans; b1's move ends first (t=1, seen or not
  // that h1 walked); then b1 waits while b2 is busy (a concurrent node, whose belief holds b2's
  // clean ending at 2 or 3) and the two end together at t=2 (b2 busy since t=0) or b1 alone at
  // t=2 and b2 at 3; elsewhere b1 stops while b2 is busy.
  auto robots = [](const std::string& b1, const json& b2) {
    return json::array({json{{"name", "b1"}, {"state", b1}}, b2});
  };
  const json busy2 = json{{"name", "b2"}, {"state", "busy"}, {"action", "clean-k2(b2,r1)"}, {"start", 0}, {"end", 2}};
  json busy3 = busy2;
  busy3["end"] = 3;
  auto node = [](int id, const std::string& action, Time time, json choice, json belief, json edges) {
    return json{{"id", id},         {"action", action},         {"time", time}, {"choice", std::move(choice)},
                {"belief", std::move(belief)}, {"edges", std::move(edges)}};
  };
  auto edge = [](json observations, json ended, int target) {
    return json{{"observations", std::move(observations)}, {"ended", std::move(ended)}, {"target", target}, {"probability", 0.5}};
  };
  const json seen = json::array({json{{"variable", "human-in(h1)"}, {"value", "r2"}}});
  const json idle = robots("idle", json{{"name", "b2"}, {"state", "idle"}});
  const json policy{
      {"root", 0},
      {"nodes",
       json::array(
           {node(0, "move-k1(b1,r2) + clean-k2(b2,r1)", 0,
                 json::array({json{{"robot", "b1"}, {"action", "move-k1(b1,r2)"}}, json{{"robot", "b2"}, {"action", "clean-k2(b2,r1)"}}}),
                 json::array({json{{"robots", idle}}}),
                 json::array({edge(json::array({seen, json::array()}), json::array({"b1"}), 1),
                              edge(json::array({json::array()}), json::array({"b1"}), 2)})),
            node(1, "wait-k1(b1)", 1, json::array({json{{"robot", "b1"}, {"action", "wait-k1(b1)"}}}),
                 json::array({json{{"robots", robots("idle", busy2)}}, json{{"robots", robots("idle", busy3)}}}),
                 json::array({edge(json::array({json::array(), json::array()}), json::array({"b1", "b2"}), 3),
                              edge(json::array({json::array()}), json::array({"b1"}), 4)})),
            node(2, "stop(b1)", 1, json::array({json{{"robot", "b1"}, {"action", "stop"}}}),
                 json::array({json{{"robots", robots("idle", busy2)}}}),
                 json::array({edge(json::array({json::array()}), json::array({"b2"}), 3)})),
            node(3, "success", 2, json::array(), json::array({json{{"robots", idle}}}), json::array()),
            node(4, "success", 2, json::array(), json::array({json{{"robots", idle}}}), json::array())})}};
  const Shape s = shape_of(policy);
  EXPECT_TRUE(s.concurrent);
  EXPECT_TRUE(s.observes);
  EXPECT_TRUE(s.acts_on_observations);
  EXPECT_TRUE(s.tie);
  EXPECT_TRUE(s.busy_tie);
  EXPECT_TRUE(s.stop_while_busy);
  EXPECT_TRUE(s.uncertain_busy);
  EXPECT_TRUE(s.ends_branch);
  EXPECT_TRUE(s.together);
  // Without node 1's second situation, b2's end is certain; without node 2, nobody stops while busy.
  json other = policy;
  other["nodes"][1]["belief"].erase(1);
  other["nodes"][0]["edges"].erase(1);
  other["nodes"][2]["belief"] = json::array({json{{"robots", idle}}});
  const Shape t = shape_of(other);
  EXPECT_FALSE(t.uncertain_busy);
  EXPECT_FALSE(t.stop_while_busy);
  EXPECT_FALSE(t.observes);
  EXPECT_TRUE(t.busy_tie);
}

TEST(RobotsCrosscheck, TheGeneratorIsDeterministic) {
  EXPECT_EQ(render(random_draw(kSeed + 3)), render(random_draw(kSeed + 3)));
  EXPECT_NE(render(random_draw(kSeed + 3)), render(random_draw(kSeed + 4)));
}

TEST(RobotsCrosscheck, TheGeneratedRobotsAndTheirActionsAreGrounded) {
  // Problem::robots are the drawn robots in declaration order; every robot action belongs to the
  // robot that is its first argument, has its kind's duration (points and maximum) and cost.
  const int n = problem_count();
  int three = 0, uncertain = 0, human_uncertain = 0, two_humans = 0, differ = 0, same_kind = 0, swapped = 0;
  int implicit = 0, plain = 0;
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("random problem " + std::to_string(i));
    const Draw d = random_draw(first_seed() + static_cast<std::uint64_t>(i));
    const std::string yaml = render(d);
    const auto p = testing::problem_from_yaml(yaml);
    ASSERT_TRUE(p) << yaml;
    ASSERT_EQ(p->robots.size(), d.robots.size());
    for (std::size_t r = 0; r < d.robots.size(); ++r)
      EXPECT_EQ(p->objects[static_cast<std::size_t>(p->robots[r])], d.robots[r].name);
    std::vector<int> per_robot(d.robots.size(), 0);
    for (const Action& a : p->robot_actions) {
      ASSERT_GE(a.robot, 0);
      ASSERT_LT(static_cast<std::size_t>(a.robot), d.robots.size());
      const RobotDraw& robot = d.robots[static_cast<std::size_t>(a.robot)];
      const KindDraw& kind = d.kinds[robot.kind];
      ++per_robot[static_cast<std::size_t>(a.robot)];
      const std::size_t open = a.name.find('(');
      ASSERT_NE(open, std::string::npos) << a.name;
      EXPECT_EQ(a.name.substr(open + 1, robot.name.size()), robot.name) << a.name;
      const std::string schema = a.name.substr(0, open);
      const Points* points = schema == "move-" + kind.type    ? &kind.move
                             : schema == "clean-" + kind.type ? &kind.clean
                             : schema == "wait-" + kind.type  ? &kind.wait
                             : schema == "wait"               ? &*d.shared_wait
                                                              : nullptr;
      if (schema == "look-" + kind.type) {
        EXPECT_EQ(a.duration, kind.look);
        continue;
      }
      ASSERT_NE(points, nullptr) << a.name << " is no action of kind " << kind.type;
      EXPECT_EQ(a.duration, points->back().minutes) << a.name;
      if (points->size() > 1) {
        ASSERT_EQ(a.durations.size(), points->size()) << a.name;
        for (std::size_t k = 0; k < points->size(); ++k) {
          EXPECT_EQ(a.durations[k].minutes, (*points)[k].minutes);
          EXPECT_NEAR(a.durations[k].probability, (*points)[k].probability, 1e-12);
        }
      } else {
        EXPECT_TRUE(a.durations.empty()) << a.name;
      }
    }
    for (std::size_t r = 0; r < d.robots.size(); ++r) EXPECT_GT(per_robot[r], 0) << d.robots[r].name;
    EXPECT_EQ(p->humans.size(), d.implicit_human ? 0 : d.humans.size());
    implicit += d.implicit_human ? 1 : 0;
    plain += d.plain ? 1 : 0;
    EXPECT_EQ(p->horizon, d.horizon);
    three += d.robots.size() == 3 ? 1 : 0;
    uncertain += uncertain_robots(d) ? 1 : 0;
    human_uncertain += uncertain_humans(d) ? 1 : 0;
    two_humans += d.humans.size() == 2 ? 1 : 0;
    same_kind += d.kinds.size() < d.robots.size() ? 1 : 0;
    swapped += d.robots[0].name == "b2" ? 1 : 0;
    // The robots' move durations or costs differ (every robot of its own kind).
    bool differs = false;
    for (const KindDraw& k : d.kinds)
      differs = differs || k.move != d.kinds[0].move || k.move_cost != d.kinds[0].move_cost ||
                k.clean != d.kinds[0].clean || k.cleans != d.kinds[0].cleans;
    differ += differs ? 1 : 0;
  }
  std::printf("robots generator: %d problems, %d with three robots, %d with two humans, %d with uncertain robot "
              "durations, %d with uncertain human durations, %d whose robots' actions differ, %d with two robots of one "
              "kind (%d of them objects of type robot itself), %d with b2 declared first, %d with the implicit human\n",
              n, three, two_humans, uncertain, human_uncertain, differ, same_kind, plain, swapped, implicit);
  EXPECT_GE(three, n / 8);
  EXPECT_GE(two_humans, n / 4);
  EXPECT_GE(uncertain, n / 3);
  EXPECT_GE(human_uncertain, n / 3);
  EXPECT_GE(differ, n * 2 / 3);
  EXPECT_GE(same_kind, n / 20);
  EXPECT_GE(swapped, n / 8);
  EXPECT_GE(implicit, n / 10);
  EXPECT_GE(plain, 1);
}

/// (d): the reference's own brute force (no Space, no Search) finds `r`'s value and cost at b0;
/// false, nothing checked, when b0 reaches more beliefs than it takes.
bool reference_agrees(const Problem& p, const Result& r) {
  try {
    ReferenceSolver reference(p, false, 200000);
    const RefValue v = reference.solve_initial();
    EXPECT_NEAR(v.value, r.value, 1e-9) << "the reference's optimum";
    if (std::fabs(v.value - r.value) <= 1e-9) {
      EXPECT_NEAR(v.cost, r.cost, 1e-9) << "the reference's optimum";
    }
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

TEST(RobotsCrosscheck, RandomProblems) {
  const auto t0 = std::chrono::steady_clock::now();
  int acting = 0, concurrent = 0, together = 0, observes = 0, acts_on_observations = 0, tie = 0, busy_tie = 0;
  int stop_while_busy = 0, uncertain_busy = 0, ends_branch = 0, with_control = 0, referenced = 0, too_big = 0;
  int three = 0, three_concurrent = 0, two_humans = 0, uncertain = 0;
  std::size_t nodes = 0;
  const int n = problem_count();
  for (int i = 0; i < n; ++i) {
    const std::uint64_t seed = first_seed() + static_cast<std::uint64_t>(i);
    SCOPED_TRACE("random problem " + std::to_string(i) + " (seed " + std::to_string(seed) + ")");
    const bool failed_before = ::testing::Test::HasFailure();
    const auto t1 = std::chrono::steady_clock::now();
    const Draw d = random_draw(seed);
    const std::string yaml = render(d);
    const auto p = testing::problem_from_yaml(yaml);
    ASSERT_TRUE(p) << yaml;
    ASSERT_EQ(p->robots.size(), d.robots.size());

    // (a) to (c)
    Result brute;
    const Result r = check_problem(*p, false, seed, mc_runs(600), &brute);
    ASSERT_FALSE(r.policy["nodes"].empty());
    EXPECT_TRUE(r.policy["nodes"][0]["belief"][0].contains("robots"));
    if (i % 4 == 0) {
      ++with_control;
      const Result c = check_problem(*p, true, seed + 1000000, mc_runs(300));
      EXPECT_LE(c.value, r.value + 1e-9);
    }
    // (d) the reference's brute force, on some of the problems.
    if (i % 5 == 0) {
      if (reference_agrees(*p, r)) ++referenced;
      else ++too_big;  // more beliefs than the reference's brute force takes
    }

    const Shape s = shape_of(r.policy);
    acting += r.policy["nodes"].size() > 1 ? 1 : 0;
    concurrent += s.concurrent ? 1 : 0;
    together += s.together ? 1 : 0;
    observes += s.observes ? 1 : 0;
    acts_on_observations += s.acts_on_observations ? 1 : 0;
    tie += s.tie ? 1 : 0;
    busy_tie += s.busy_tie ? 1 : 0;
    stop_while_busy += s.stop_while_busy ? 1 : 0;
    uncertain_busy += s.uncertain_busy ? 1 : 0;
    ends_branch += s.ends_branch ? 1 : 0;
    three += d.robots.size() == 3 ? 1 : 0;
    three_concurrent += d.robots.size() == 3 && s.concurrent ? 1 : 0;
    two_humans += d.humans.size() == 2 ? 1 : 0;
    uncertain += uncertain_robots(d) ? 1 : 0;
    nodes += r.policy["nodes"].size();
    const bool failed = ::testing::Test::HasFailure() && !failed_before;
    maybe_print(yaml, i, failed);
    if (std::getenv("CROSSCHECK_VERBOSE"))
      std::printf("problem %d: %zu robots %zu humans value %.4f cost %.4f nodes %zu (brute %zu) %.3f s%s%s%s%s%s\n", i,
                  d.robots.size(), d.humans.size(), r.value, r.cost, r.policy["nodes"].size(),
                  brute.policy["nodes"].size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(),
                  s.concurrent ? " concurrent" : "", s.observes ? " observes" : "", s.busy_tie ? " busy-tie" : "",
                  s.stop_while_busy ? " stop-while-busy" : "", s.uncertain_busy ? " uncertain-busy" : "");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "robots crosscheck: %d problems in %.1f s (%d with three robots, %d with two humans, %d with uncertain robot "
      "durations; %d also with search control; %d against the reference's brute force, %d too big for it); %d policies "
      "act; %d use two robots concurrently (one busy, another starting; %d of the three-robot ones), %d start two "
      "actions at once; %d branch on observations (acting differently in %d), %d on which robots ended when; %d have "
      "two robots ending together (a busy robot's end tying another's in %d); %d choose the all-stop while a robot is "
      "busy; %d hold a busy robot of uncertain end; %zu nodes\n",
      n, seconds, three, two_humans, uncertain, with_control, referenced, too_big, acting, concurrent,
      three_concurrent, together, observes, acts_on_observations, ends_branch, tie, busy_tie, stop_while_busy,
      uncertain_busy, nodes);
  // The problems exercise D6, not one robot in disguise.
  EXPECT_GE(acting, n / 2);
  EXPECT_GE(concurrent, n / 8);
  EXPECT_GE(three_concurrent, std::max(1, n / 80));
  EXPECT_GE(together, n / 8);
  EXPECT_GE(observes, n / 5);
  EXPECT_GE(acts_on_observations, n / 8);
  EXPECT_GE(ends_branch, n / 5);
  EXPECT_GE(busy_tie, n / 10);
  EXPECT_GE(stop_while_busy, n / 10);
  EXPECT_GE(uncertain_busy, n / 40);
  EXPECT_GE(referenced, n / 5 - 1);
}

TEST(RobotsCrosscheck, TheEvaluatorSeesABrokenRobotsPart) {
  // (b) is no formality for D6: in the policies of the generated problems, a busy robot's end
  // moved by a minute, a robot left out of an edge's `ended`, a stopped robot written idle, or an
  // idle robot's action replaced by `stop`, are each reported.
  int ends = 0, ended = 0, stopped = 0, choices = 0;
  constexpr int kEach = 3;
  for (int i = 0; i < problem_count() && (ends < kEach || ended < kEach || stopped < kEach || choices < kEach); ++i) {
    SCOPED_TRACE("random problem " + std::to_string(i));
    const auto p = testing::problem_from_yaml(render(random_draw(first_seed() + static_cast<std::uint64_t>(i))));
    ASSERT_TRUE(p);
    const Result r = durations_testing::solve(*p, false, true);
    ASSERT_TRUE(r.check.ok) << check_report(r.check);
    auto expect_reported = [&](const json& broken, const char* what) {
      const PolicyCheck c = check_policy(*p, broken, false);
      EXPECT_FALSE(c.ok) << what << " is not reported";
    };
    const std::size_t n = r.policy["nodes"].size();
    bool done_end = ends >= kEach, done_ended = ended >= kEach, done_stopped = stopped >= kEach;
    bool done_choice = choices >= kEach;
    for (std::size_t k = 0; k < n; ++k) {
      const json& node = r.policy["nodes"][k];
      for (std::size_t x = 0; x < node["belief"].size(); ++x)
        for (std::size_t b = 0; b < node["belief"][x]["robots"].size(); ++b) {
          const json& robot = node["belief"][x]["robots"][b];
          if (!done_end && robot["state"] == "busy") {
            json broken = r.policy;
            broken["nodes"][k]["belief"][x]["robots"][b]["end"] = robot["end"].get<Time>() + 1;
            expect_reported(broken, "a busy robot's end moved");
            done_end = true;
            ++ends;
          }
          if (!done_stopped && robot["state"] == "stopped") {
            json broken = r.policy;
            broken["nodes"][k]["belief"][x]["robots"][b] = json{{"name", robot["name"]}, {"state", "idle"}};
            expect_reported(broken, "a stopped robot written idle");
            done_stopped = true;
            ++stopped;
          }
        }
      for (std::size_t e = 0; e < node["edges"].size(); ++e)
        if (!done_ended && node["edges"][e]["ended"].size() >= 2) {
          json broken = r.policy;
          broken["nodes"][k]["edges"][e]["ended"].erase(0);
          expect_reported(broken, "a robot left out of `ended`");
          done_ended = true;
          ++ended;
        }
      if (!done_choice && node.contains("choice"))
        for (std::size_t c = 0; c < node["choice"].size(); ++c)
          if (node["choice"][c]["action"] != "stop" && node["choice"].size() >= 2) {
            // The choice and its text both say `stop` for that robot: a consistent but other choice.
            json broken = r.policy;
            const std::string robot = node["choice"][c]["robot"].get<std::string>();
            const std::string action = node["choice"][c]["action"].get<std::string>();
            broken["nodes"][k]["choice"][c]["action"] = "stop";
            std::string text = node["action"].get<std::string>();
            text.replace(text.find(action), action.size(), "stop(" + robot + ")");
            broken["nodes"][k]["action"] = text;
            expect_reported(broken, "an action replaced by stop");
            done_choice = true;
            ++choices;
            break;
          }
    }
  }
  EXPECT_GE(ends, kEach);
  EXPECT_GE(ended, kEach);
  EXPECT_GE(stopped, kEach);
  EXPECT_GE(choices, kEach);
}

// --- Robots under way at the start ------------------------------------------------------------

/// `p` with robot `seed % robots` under way at robot-time: one of its actions (by `seed`), begun
/// `back` minutes before robot-time (robot-time moved on by `back`, the humans' clock with it), at
/// one of its duration's points; nullopt when that point ends by the new robot-time.
std::optional<RobotUnderWay> put_under_way(Problem& p, std::uint64_t seed, Time back) {
  const auto r = static_cast<std::int32_t>(seed % p.robots.size());
  std::vector<std::int32_t> own;
  for (std::size_t a = 0; a < p.robot_actions.size(); ++a)
    if (p.robot_actions[a].robot == r) own.push_back(static_cast<std::int32_t>(a));
  const std::int32_t a = own[(seed / 7) % own.size()];
  const Action& act = p.robot_actions[static_cast<std::size_t>(a)];
  const Time took = act.durations.empty() ? act.duration : act.durations[(seed / 3) % act.durations.size()].minutes;
  const Time start = p.robot_time;
  if (took <= back) return std::nullopt;
  p.robot_time += back;
  p.human_time += back;
  p.horizon += back;
  p.under_way = {{r, a, start, start + took}};
  return p.under_way.front();
}

TEST(RobotsCrosscheck, RobotsUnderWayAtTheStart) {
  // A plan made while a robot is half-way through its action (the monitor replanning a joint
  // run, docs/planner.md D6): the generated problems with one robot under way at robot-time,
  // begun then or a minute earlier. (a) to (c) as for the problems themselves, and the
  // reference's brute force on every other one; where no choice is admissible at b0 (the busy
  // robot's action cannot end without breaking a constraint), brute force and pruned search
  // both find no policy, the reference agrees and the evaluator accepts the empty policy.
  int solved = 0, dead = 0, earlier = 0, referenced = 0, busy_root = 0;
  const int n = problem_count() / 4;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t seed = first_seed() + static_cast<std::uint64_t>(i);
    SCOPED_TRACE("random problem " + std::to_string(i) + " (seed " + std::to_string(seed) + ") under way");
    auto p = testing::problem_from_yaml(render(random_draw(seed)));
    ASSERT_TRUE(p);
    const Time back = i % 3 == 2 ? 1 : 0;
    const std::optional<RobotUnderWay> u = put_under_way(*p, seed, back);
    if (!u) continue;
    ASSERT_EQ(p->under_way_error(), "");
    earlier += back > 0 ? 1 : 0;
    SearchOptions brute_options;
    brute_options.prune = false;
    Search brute(*p, brute_options), pruned(*p, {});
    ASSERT_EQ(brute.solve(), SearchStatus::Optimal);
    ASSERT_EQ(pruned.solve(), SearchStatus::Optimal);
    const bool brute_dead = brute.node(brute.root()).action == kDeadEnd;
    ASSERT_EQ(pruned.node(pruned.root()).action == kDeadEnd, brute_dead);
    if (brute_dead) {
      ++dead;
      const Policy none = extract_policy(pruned);
      EXPECT_TRUE(none.nodes.empty());
      const json doc = json::parse(policy_json(none, pruned));
      EXPECT_EQ(doc["root"], -1);
      const PolicyCheck c = check_policy(*p, doc, false);
      EXPECT_TRUE(c.ok) << check_report(c);
      ReferenceSolver reference(*p, false, 200000);
      EXPECT_FALSE(reference.solve_root().has_value()) << "the reference finds a value at b0";
      continue;
    }
    ++solved;
    const Result r = check_problem(*p, false, seed, mc_runs(300));
    const json& first = r.policy["nodes"][0]["belief"][0]["robots"][static_cast<std::size_t>(u->robot)];
    if (first["state"] == "busy" && first["end"] == u->end) ++busy_root;
    if (i % 2 == 0 && reference_agrees(*p, r)) ++referenced;
  }
  std::printf("under way: %d problems solved (%d begun a minute before robot-time), %d with no admissible choice at "
              "b0, %d checked by the reference's brute force\n",
              solved, earlier, dead, referenced);
  EXPECT_EQ(busy_root, solved);
  EXPECT_GE(solved, n / 2);
  EXPECT_GE(earlier, n / 8);
  EXPECT_GE(referenced, n / 5);
}

TEST(RobotsCrosscheck, AnUnderWayRobotIsChecked) {
  auto p = testing::problem_from_yaml(render(random_draw(first_seed())));
  ASSERT_TRUE(p);
  const Problem fresh = *p;
  ASSERT_TRUE(put_under_way(*p, first_seed(), 0).has_value());
  const RobotUnderWay good = p->under_way.front();
  EXPECT_EQ(p->under_way_error(), "");
  auto error_with = [&](RobotUnderWay u) {
    p->under_way = {u};
    return p->under_way_error();
  };
  RobotUnderWay u = good;
  u.robot = static_cast<std::int32_t>(p->robots.size());
  EXPECT_NE(error_with(u).find("no robot"), std::string::npos);
  u = good;
  u.robot = (good.robot + 1) % static_cast<std::int32_t>(p->robots.size());
  EXPECT_NE(error_with(u).find("another robot's action"), std::string::npos);
  u = good;
  u.start = p->robot_time + 1;
  u.end = good.end + 1;
  EXPECT_NE(error_with(u).find("must have begun by robot-time"), std::string::npos);
  u = good;
  u.end = u.start + p->robot_actions[static_cast<std::size_t>(u.action)].duration + 1;
  EXPECT_NE(error_with(u).find("is not one of its durations"), std::string::npos);
  p->under_way = {good, good};
  EXPECT_NE(p->under_way_error().find("under way twice"), std::string::npos);
  p->under_way = {good};
  p->robot_time = good.end;
  EXPECT_NE(p->under_way_error().find("must end after robot-time"), std::string::npos);
  EXPECT_THROW(Search(*p, {}).solve(), std::invalid_argument);
  EXPECT_EQ(fresh.under_way_error(), "");
}

// --- One declared robot ----------------------------------------------------------------------------

/// `s` with the robot's name `b1` taken out of action and variable names: `move-k1(b1,r2)` is
/// `move-k1(r2)`, `wait-k1(b1)` and `at(b1)` are `wait-k1` and `at`, as the implicit robot names them.
std::string without_robot(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"(b1,", "("}, {"(b1)", ""}}) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

struct Planned {
  double value = 0, cost = 0;
  std::uint64_t expanded = 0;
  std::string plan;
  json doc;
};

Planned plan(const Problem& p) {
  Search search(p, {});
  EXPECT_EQ(search.solve(), SearchStatus::Optimal);
  const Policy policy = extract_policy(search);
  return {policy.root().value, policy.root().cost, search.stats().expanded, format_plan(policy, search.space()),
          json::parse(policy_json(policy, search))};
}

TEST(RobotsCrosscheck, OneDeclaredRobotIsTheImplicitRobot) {
  // One-robot problems written with the robot declared (`b1`, of kind k1 or with `wait(b:
  // robot)`) and with no type `robot`: the same value, cost and expanded count exactly, the same
  // plan text and policy JSON up to the robot's name in actions and variables. Both pass (a) to (c).
  int acting = 0, branching = 0, uncertain = 0;
  for (int i = 0; i < kPairs; ++i) {
    const std::uint64_t seed = kSeed + 500000 + static_cast<std::uint64_t>(i);
    SCOPED_TRACE("one-robot problem " + std::to_string(i) + " (seed " + std::to_string(seed) + ")");
    const bool failed_before = ::testing::Test::HasFailure();
    Draw d = random_draw(seed, 1);
    // A little more time: one robot does less in it.
    d.horizon += 2;
    if (d.docked_from) d.docked_from->second += 2;
    const std::string declared = render(d, true), implicit = render(d, false, d.name);
    const auto p1 = testing::problem_from_yaml(declared);
    const auto p0 = testing::problem_from_yaml(implicit);
    ASSERT_TRUE(p1 && p0);
    ASSERT_EQ(p1->robots.size(), 1u);
    ASSERT_TRUE(p0->robots.empty());
    ASSERT_FALSE(p1->several_robots());
    const Planned one = plan(*p1), none = plan(*p0);
    EXPECT_EQ(one.value, none.value);
    EXPECT_EQ(one.cost, none.cost);
    EXPECT_EQ(one.expanded, none.expanded);
    EXPECT_EQ(without_robot(one.plan), none.plan);
    EXPECT_EQ(json::parse(without_robot(one.doc.dump())), none.doc);
    EXPECT_FALSE(one.doc["nodes"][0]["belief"][0].contains("robots"));
    EXPECT_FALSE(one.doc["nodes"][0].contains("choice"));
    {
      SCOPED_TRACE("the declared robot");
      const Result r = check_problem(*p1, false, seed, 300);
      EXPECT_NEAR(r.value, one.value, 1e-9);
    }
    {
      SCOPED_TRACE("the implicit robot");
      check_problem(*p0, false, seed, 300);
    }
    acting += one.doc["nodes"].size() > 1 ? 1 : 0;
    branching += durations_testing::branches(one.doc) ? 1 : 0;
    uncertain += uncertain_robots(d) ? 1 : 0;
    if (::testing::Test::HasFailure() && !failed_before) {
      maybe_print(declared, i, true, "one-robot problem, declared");
      std::printf("--- its implicit-robot twin ---\n%s---\n", implicit.c_str());
    }
  }
  std::printf("one declared robot: %d pairs, %d policies act, %d branch, %d with uncertain robot durations\n", kPairs,
              acting, branching, uncertain);
  EXPECT_GE(acting, kPairs / 2);
  EXPECT_GE(branching, kPairs / 5);
}

}  // namespace
}  // namespace cohabit::planner
