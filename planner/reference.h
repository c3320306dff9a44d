// A plain, slow reference implementation of the planner's semantics, for checking the planner.
//
// Written from the semantics (the paper's "States, situations and actions", "Partial
// observability" and "Planning problem and policy", and docs/planner.md's D2 and D3 for uncertain
// human and robot durations, D5 for several humans and D6 for several robots, as this project
// reads them) and sharing no code with planner/space.h or planner/search.h: states are plain
// value vectors, remaining agendas plain index
// vectors, and every successor is enumerated outcome by outcome and duration point by duration
// point (the robot's own first). Only the grounded Problem (with duration_points and
// initial_agendas) and its FormulaPool (holds / progress / eval) are used. planner/evaluator.h
// checks a policy with it, planner/montecarlo.h executes one with it, and ReferenceSolver finds
// the optimum by brute force. The joint choices of several robots are in
// planner/reference_robots.cpp, the brute force in planner/reference_optimum.cpp.
//
// A situation is <s, rt, (ht_h, d_h, agenda_h) per human h>: d_h is the drawn duration of h's
// first remaining action, which started at ht_h (0 when h's agenda is finished), so that action
// ends at ht_h + d_h (docs/planner.md, D2). A problem that declares no humans has one implicit
// human, the paper's model; with several (D5) the humans are Problem::humans, in declaration
// order. b0 holds every initial state with every combination of agendas (Problem::
// initial_agendas(): the file's joint agendas, or the product of each human's agendas) and every
// combination of the points of the humans' first actions' durations (the first human's varying
// slowest; an agenda's `first_durations` when given, the monitor's conditioned forecast, else the
// action's own), with the product of their probabilities.
//
// What a robot action `a` started in a situation does (end e = rt + t_a): repeatedly, among the
// humans whose agenda is not finished, the one whose current action ends first (smallest
// ht_h + d_h; a tie goes to the human declared first) completes next if its end is at most e (a
// tie with the robot counts as the human first): it applies one of its outcomes and emits its
// observation at that minute; ht_h becomes that minute, the action leaves h's agenda and, when
// another remains, the timeline branches over that one's duration points (its own distribution:
// `first_durations` is only ever the first action's). Then a's outcome is applied to the state the
// humans left, a's own observation is taken and rt' = e. Outcome and duration probabilities
// multiply. Each of these state changes is one step of the situation's merged timeline, along
// which the interaction constraints are progressed. The observation sequence is the non-empty
// observations of the completed human actions in completion order, then a's own. With one human
// and every duration a single point this is the paper's model, d being the first remaining
// action's duration.
//
// Stopping (may_stop) with `require-agendas: completed` needs every human's agenda finished;
// with `not-completed`, none may be.
//
// A robot action's own duration t_a may have several points too (docs/planner.md D3): each point
// is a timeline of its own, unfolded as above with its own e, its probability multiplying the
// rest. So one situation's successors can differ in rt'. That is information, not noise: the
// robot knows when its own action ended, so whoever groups successors into beliefs (the
// evaluator, Monte Carlo) must group by end time as well as by observations, and every belief
// keeps one rt. Precondition and cost stay where the action starts: the robot commits to the
// action before it knows how long it will take.
//
// Several robots (docs/planner.md D6): with two or more objects of type `robot` a situation also
// holds, per robot in declaration order, whether it is idle, has stopped, or is busy with an
// action begun at `start` and ending at `end` (start + the drawn duration); rt is the node time
// t, the same in every situation of a belief. A decision assigns every idle robot one of its
// actions (those whose first argument it is, Action::robot) or `stop` (a joint choice, RefChoice;
// choices() lists them in the backup's tie order: robots in declaration order, the first varying
// slowest, each robot's `stop` first and then its actions in grounding order; an idle robot at
// t >= horizon can only stop). When no robot is busy the all-stop choice ends the policy and
// there is nothing to unfold. Otherwise choice_branches() draws the durations of the newly
// started actions (the first robot's points varying slowest), moves on to t', the earliest end
// among the busy robots in that branch, completes the humans as above with every human end <= t'
// (a human ending at t' first), then applies the outcome of every robot ending at t', in
// declaration order, each one step of the merged timeline (reading the state the previous step
// left, `time` = t') followed by its own observation (always one, possibly empty); those robots
// are idle at t' (RefBranch::ended), the robots that stopped stay stopped, the others stay busy.
// Successors are told apart by (observation sequence, t', robots ending): the robots know which of
// them finished. Precondition and cost read the node's state at t; a choice costs the sum of its
// started actions' costs. With no robot or one robot declared none of this applies: a situation
// has no `robots` and everything is the one-robot model above (one declared robot's actions
// merely name it).
//
// ReferenceSolver is a brute-force Bellman backup over these beliefs (and the one-robot model's),
// with no bound and no pruning: the value and cost the search's root must have (D6's dead ends
// included: a node with a busy robot and no admissible choice has no value, and a choice reaching
// one is inadmissible).
//
// Conventions of these functions where D6 leaves a choice open: sampling draws the started
// actions' durations in robot order, then the humans as sample() does, then the ending robots'
// outcomes in robot order; a belief's situations share their robots' states (the policy decided
// them or the robots saw them), so the choices and the all-stop test read its first situation.
//
// Conventions the semantics leave open, taken as the planner takes them: the initial state began
// at the earliest of rt0 and every human's ht0; `time` in an effect or observation is the time
// the action ends; an assignment whose target's arguments fall outside their types, or whose
// value is no value of a boolean or object variable, assigns nothing; a cost below 0 counts as 0.
#pragma once

#include <compare>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "planner/problem.h"

namespace cohabit::planner {

/// One observed literal: a state variable and the value seen.
using RefLiteral = std::pair<SlotId, Value>;
/// An observation (sorted, no duplicates) and an observation sequence.
using RefObservation = std::vector<RefLiteral>;
using RefObservations = std::vector<RefObservation>;

/// An observation sequence by names, as policy JSON writes it: one list of (variable, value text)
/// per observation, each list sorted. Equal sequences have equal keys.
using ObservationKey = std::vector<std::vector<std::pair<std::string, std::string>>>;

/// One human's part of a situation beyond the first (D5): when its latest action ended (`ht`),
/// the drawn duration `d` of its first remaining action, begun at ht (0 when it has none), and its
/// remaining agenda.
struct RefHuman {
  Time ht = 0;
  Time d = 0;
  std::vector<std::int32_t> agenda;  ///< indices into Problem::human_actions
  friend auto operator<=>(const RefHuman&, const RefHuman&) = default;
  friend bool operator==(const RefHuman&, const RefHuman&) = default;
};

/// What a robot is doing in a situation of a problem with several robots (D6).
enum class RefRobotState : std::uint8_t { Idle, Busy, Stopped };

/// One robot's part of a situation (D6): idle, stopped, or busy with `action` (an index into
/// Problem::robot_actions) begun at `start` and ending at `end`; action, start and end are
/// -1, 0, 0 unless busy, so equal robots compare equal.
struct RefRobot {
  RefRobotState state = RefRobotState::Idle;
  std::int32_t action = -1;
  Time start = 0;
  Time end = 0;
  friend auto operator<=>(const RefRobot&, const RefRobot&) = default;
  friend bool operator==(const RefRobot&, const RefRobot&) = default;
};

/// A joint choice (D6): per robot in declaration order, the robot action an idle robot starts
/// (an index into Problem::robot_actions) or kRefStop; a robot that is not idle has kRefStop
/// and is left as it is. In the one-robot model a choice has one entry: kRefStop ends the
/// policy, an action index is that action.
using RefChoice = std::vector<std::int32_t>;
/// An idle robot's `stop` in a RefChoice.
inline constexpr std::int32_t kRefStop = -1;

/// A situation <state, rt, (ht, d, remaining agenda) per human>, with its constraint and
/// search-control bookkeeping: `ic` is what the interaction constraints demand of the timeline
/// from `state` on, `state` having begun at `since` (0 when no constraint reads the clock); `sc`
/// is search control progressed through the state of every node so far. The first human (the
/// only one when the problem declares none) is `ht`, `d`, `agenda`; humans 2..n are `others`,
/// in declaration order, empty with one human. ht_of(h), d_of(h) and agenda_of(h) read any.
struct RefSituation {
  std::vector<Value> state;
  Time rt = 0;
  Time ht = 0;
  /// The drawn duration of agenda.front(), begun at ht; 0 when the agenda is finished.
  Time d = 0;
  std::vector<std::int32_t> agenda;  ///< indices into Problem::human_actions
  std::vector<RefHuman> others;      ///< humans 2..n (D5)
  /// Per robot in declaration order when several are declared (D6); empty otherwise.
  std::vector<RefRobot> robots;
  FormulaId ic = FormulaPool::kTrue;
  Time since = 0;
  FormulaId sc = FormulaPool::kTrue;

  [[nodiscard]] std::size_t human_count() const { return 1 + others.size(); }
  [[nodiscard]] Time ht_of(std::size_t h) const { return h == 0 ? ht : others.at(h - 1).ht; }
  [[nodiscard]] Time d_of(std::size_t h) const { return h == 0 ? d : others.at(h - 1).d; }
  [[nodiscard]] const std::vector<std::int32_t>& agenda_of(std::size_t h) const {
    return h == 0 ? agenda : others.at(h - 1).agenda;
  }
  Time& ht_of(std::size_t h) { return h == 0 ? ht : others.at(h - 1).ht; }
  Time& d_of(std::size_t h) { return h == 0 ? d : others.at(h - 1).d; }
  std::vector<std::int32_t>& agenda_of(std::size_t h) { return h == 0 ? agenda : others.at(h - 1).agenda; }

  friend auto operator<=>(const RefSituation&, const RefSituation&) = default;
  friend bool operator==(const RefSituation&, const RefSituation&) = default;
};

/// One way a robot action can play out from one situation.
struct RefBranch {
  double probability = 1.0;
  RefSituation next;
  RefObservations observations;
  bool violates = false;  ///< an interaction constraint became false on the way
  bool pruned = false;    ///< search control became false in `next`
  /// Several robots (D6): the robots whose actions ended at next.rt, in declaration order (their
  /// observations are the last of `observations`, in that order). Empty in the one-robot model.
  std::vector<std::int32_t> ended = {};
};

/// The semantics of one problem.
class ReferenceModel {
 public:
  /// `use_control`: progress the problem's search-control formulas.
  ReferenceModel(const Problem& problem, bool use_control);

  [[nodiscard]] const Problem& problem() const { return problem_; }

  /// The situations of b0, unmerged: every initial state with every agenda combination of
  /// Problem::initial_agendas() and every combination of the humans' first duration points (the
  /// first human's varying slowest), in that order, probability > 0. With one human: every initial
  /// state with every agenda and every duration point of its first action.
  [[nodiscard]] std::vector<std::pair<RefSituation, double>> initial() const;
  /// Whether robot action `action`'s precondition holds where the robot would start it.
  [[nodiscard]] bool applicable(const RefSituation& s, std::int32_t action) const;
  /// The action's cost in the state where it starts (never below 0).
  [[nodiscard]] double cost(const RefSituation& s, std::int32_t action) const;
  /// Every way robot action `action` can play out from `s` (each combination of its own duration
  /// point, the outcomes of the actions that end, of every human, and the durations of the human
  /// actions that start), with its probability (> 0). A branch's `next.rt` is where its robot
  /// duration ended.
  [[nodiscard]] std::vector<RefBranch> branches(const RefSituation& s, std::int32_t action) const;
  /// One way robot action `action` plays out from `s`, its own duration, its outcomes and the
  /// durations of the human actions that start sampled with `rng` (a one-point duration draws
  /// nothing, so fixed durations consume the random numbers they always did).
  [[nodiscard]] RefBranch sample(const RefSituation& s, std::int32_t action, std::mt19937_64& rng) const;

  // Joint choices (D6). With several robots declared they are what a node decides; in the
  // one-robot model they are the robot's `stop` and its actions, so that one solver serves both.

  /// How many robots act: at least 1 (the implicit one).
  [[nodiscard]] std::size_t robot_count() const { return by_robot_.size(); }
  /// Whether the situations carry robots (two or more declared, D6).
  [[nodiscard]] bool several_robots() const { return problem_.several_robots(); }
  /// Robot `r`'s name (`robot` for the implicit one).
  [[nodiscard]] std::string robot_name(std::size_t r) const;
  /// Robot `r` by name, or -1.
  [[nodiscard]] std::int32_t robot_named(const std::string& name) const;
  /// Robot `r`'s actions (indices into Problem::robot_actions), in grounding order.
  [[nodiscard]] const std::vector<std::int32_t>& actions_of(std::size_t r) const { return by_robot_.at(r); }
  /// Whether some robot is busy in `s` (never in the one-robot model).
  [[nodiscard]] bool busy(const RefSituation& s) const;
  /// The joint choices open in `s`, in the backup's tie order: robots in declaration order, the
  /// first varying slowest, each idle robot's options `stop` first and then its actions in
  /// grounding order; an idle robot at rt >= horizon has only `stop`; robots not idle have
  /// kRefStop. The all-stop choice is the first. Preconditions are not read (see
  /// choice_applicable): a belief's situations share their choices, not their states.
  [[nodiscard]] std::vector<RefChoice> choices(const RefSituation& s) const;
  /// Whether `c` ends the policy in `s`: no robot is busy and every idle robot stops.
  [[nodiscard]] bool ends_policy(const RefSituation& s, const RefChoice& c) const;
  /// Whether the precondition of every action `c` starts holds in `s` (the horizon is not read).
  [[nodiscard]] bool choice_applicable(const RefSituation& s, const RefChoice& c) const;
  /// Whether `c` starts some action (in the one-robot model: is not `stop`).
  [[nodiscard]] static bool starts_any(const RefChoice& c);
  /// The sum of the costs of the actions `c` starts, each in `s`'s state (each at least 0).
  [[nodiscard]] double choice_cost(const RefSituation& s, const RefChoice& c) const;
  /// Every way `c` plays out from `s` up to the next node (with several robots: t', the earliest
  /// end of a busy robot; the durations of the actions `c` starts, the first robot's points
  /// varying slowest, the humans' completions, the outcomes of the robots ending at t' in
  /// declaration order), probability > 0. In the one-robot model: branches(s, c[0]). Throws
  /// std::logic_error when `c` ends the policy (there is nothing to unfold).
  [[nodiscard]] std::vector<RefBranch> choice_branches(const RefSituation& s, const RefChoice& c) const;
  /// One way `c` plays out from `s`, drawn with `rng`: the started actions' durations (in robot
  /// order, a one-point duration drawing nothing), the humans as sample() draws them, then the
  /// outcomes of the robots ending at t' in declaration order. In the one-robot model:
  /// sample(s, c[0], rng).
  [[nodiscard]] RefBranch choice_sample(const RefSituation& s, const RefChoice& c, std::mt19937_64& rng) const;
  /// `c` as policy JSON writes a node's action: each idle robot's option in declaration order
  /// joined by ` + `, a stop as `stop(ROBOT)` (`vacuum-move(vac,r1) + stop(table)`); in the
  /// one-robot model the action's name, or `stop`.
  [[nodiscard]] std::string choice_text(const RefSituation& s, const RefChoice& c) const;

  /// An outcome of `act` drawn with its probability.
  static const Outcome& draw_outcome(const Action& act, std::mt19937_64& rng);
  /// A point of `points` drawn with its probability; one point draws nothing from `rng`, so that
  /// runs of a problem with fixed durations see the random numbers they always did.
  static DurationPoint draw_point(const DurationDistribution& points, std::mt19937_64& rng);

  /// Sum of the weights of the goals holding in `s`'s state.
  [[nodiscard]] double goal_weight(const RefSituation& s) const;
  /// Whether the policy may end in `s`: the agenda requirement is met (`completed`: every human's
  /// agenda finished; `not-completed`: none finished) and no constraint still has an obligation
  /// pending.
  [[nodiscard]] bool may_stop(const RefSituation& s) const;

  /// The key of an observation sequence, by variable and value names.
  [[nodiscard]] ObservationKey key(const RefObservations& obs) const;
  /// A state variable's value by name (`r1`, `true`, `3`).
  [[nodiscard]] std::string value_text(SlotId slot, Value v) const;

  /// The outcome's assignments applied to `before` at time `t`, all reading `before`.
  [[nodiscard]] std::vector<Value> apply(const Outcome& outcome, const std::vector<Value>& before, Time t) const;
  /// What `action` shows in the state it resulted in, at time `t`.
  [[nodiscard]] RefObservation observe(const Action& action, const std::vector<Value>& state, Time t) const;
  /// Moves `s` on to state `next`, begun at `t`, progressing the constraints; false on violation.
  bool advance(RefSituation& s, std::vector<Value> next, Time t) const;

 private:
  /// The human whose current action completes next in `s` while a robot action ending at `end`
  /// runs: among the humans with an unfinished agenda the one with the smallest ht + d (a tie goes
  /// to the human declared first), if that end is at most `end` (a tie counts as the human
  /// first); -1 when none completes before the robot.
  [[nodiscard]] std::int32_t completing(const RefSituation& s, Time end) const;
  /// Human action `action` (an agenda entry).
  [[nodiscard]] const Action& human(std::int32_t action) const;
  SlotId target_slot(TermId target, const std::vector<Value>& state, Time t) const;
  /// Appends to `out` the branches of robot action `a` from `s` when it lasts `point`.
  void unfold(const RefSituation& s, const Action& a, const DurationPoint& point, std::vector<RefBranch>& out) const;
  void finish(RefBranch& b, Time end) const;
  /// Completes, in every branch of `cur`, the human actions ending at most at `end` (see
  /// completing()), branching over their outcomes and their successors' duration points.
  void complete_humans(std::vector<RefBranch>& cur, Time end) const;
  /// The same for one drawn branch.
  void sample_humans(RefBranch& b, Time end, std::mt19937_64& rng) const;
  /// Robot action `a` applying `outcome` at `t`: one step of the timeline and its observation,
  /// always appended (D6; the one-robot model's own observation is the same step).
  void robot_step(RefBranch& b, const Action& a, const Outcome& outcome, Time t) const;
  /// `s` with `c` decided: the idle robots that stop are stopped (D6).
  [[nodiscard]] RefSituation decided(const RefSituation& s, const RefChoice& c) const;
  /// Unfolds `b` (every robot decided, the started ones' ends drawn) up to the next node.
  void unfold_joint(RefBranch b, std::vector<RefBranch>& out) const;
  /// The earliest end of a busy robot in `s` (D6); throws std::logic_error when none is busy.
  [[nodiscard]] Time next_end(const RefSituation& s) const;
  /// A robot action drawn when a robot starts it at `t`: busy until t + `minutes` (64-bit, checked).
  [[nodiscard]] static RefRobot started(std::int32_t action, Time t, Time minutes);

  const Problem& problem_;
  bool use_control_;
  bool timed_;  ///< an interaction constraint reads the clock
  /// Per robot (one entry for the implicit robot), its actions in grounding order.
  std::vector<std::vector<std::int32_t>> by_robot_;
};

/// A belief situation of the reference: situations sorted, each once, with their probabilities.
using RefBelief = std::vector<std::pair<RefSituation, double>>;
/// `entries` sorted, equal situations merged (probabilities added).
RefBelief canonical_belief(std::vector<std::pair<RefSituation, double>> entries);

/// What tells the successors of a node apart: the observation sequence, the next node's time
/// (the robot's end, D3; t', D6) and, with several robots, the robots ending there (D6).
struct RefEdgeKey {
  ObservationKey observations;
  Time time = 0;
  std::vector<std::int32_t> ended;
  friend auto operator<=>(const RefEdgeKey&, const RefEdgeKey&) = default;
  friend bool operator==(const RefEdgeKey&, const RefEdgeKey&) = default;
};

/// One successor belief of a choice in a belief.
struct RefSuccessor {
  RefEdgeKey key;
  double probability = 0;  ///< P(key | belief, choice)
  RefBelief belief;        ///< normalised
};

/// A choice tried in a belief.
struct RefExpansion {
  /// Every started action's precondition holds in every situation, none starts at rt >= horizon,
  /// no constraint fails on any branch and search control prunes none.
  bool admissible = true;
  double cost = 0;                       ///< the choice's expected cost in the belief
  std::vector<RefSuccessor> successors;  ///< by key; empty when the choice ends the policy
};

/// Expands `c` in `b` (its situations share their robots' states, as a belief's do).
RefExpansion expand_choice(const ReferenceModel& model, const RefBelief& b, const RefChoice& c);

/// The stop value of a belief (D4): the expected goal weight, 0 unless every situation may stop.
double stop_value(const ReferenceModel& model, const RefBelief& b);

/// A belief's backed-up value and expected cost, and the choice that attains them.
struct RefValue {
  double value = 0;
  double cost = 0;
  RefChoice choice;  ///< the best choice, in tie order; the all-stop when the policy ends there
  bool ends = false; ///< the best choice ends the policy (the terminal stop)
};

/// The optimal value of beliefs over the reference semantics by brute force: every admissible
/// choice of every reachable belief, Bellman backup (value first; among options within 1e-9 of
/// the best value the cheaper by more than 1e-9 wins; otherwise the first in tie order, the
/// terminal stop first). No bounds, no pruning, no recursion (an explicit stack); beliefs
/// reached twice (situations equal, probabilities within 2^-40) are valued once.
class ReferenceSolver {
 public:
  /// `use_control`: progress search control (a choice it makes false in a successor is
  /// inadmissible). `max_beliefs`: past that many distinct beliefs solve() throws
  /// std::runtime_error (the brute force is for small problems).
  ReferenceSolver(const Problem& problem, bool use_control, std::size_t max_beliefs = 1'000'000);
  /// The value of `b`, or nullopt for a dead end (D6: some robot busy, no admissible choice).
  std::optional<RefValue> solve(const RefBelief& b);
  /// The value of b0, or nullopt for a dead end (possible only with a robot under way at the
  /// start, Problem::under_way: with every robot idle the terminal stop is open).
  std::optional<RefValue> solve_root();
  /// The value of b0; std::runtime_error when it is a dead end (see solve_root()).
  RefValue solve_initial();
  [[nodiscard]] const ReferenceModel& model() const { return model_; }
  /// Distinct beliefs valued so far.
  [[nodiscard]] std::size_t beliefs() const { return memo_.size(); }

 private:
  using Key = std::pair<std::vector<RefSituation>, std::vector<std::int64_t>>;
  static Key key_of(const RefBelief& b);
  ReferenceModel model_;
  std::size_t max_beliefs_;
  std::map<Key, std::optional<RefValue>> memo_;
};

/// The key of the `observations` of a policy JSON edge. Throws nlohmann::json::exception when
/// malformed.
ObservationKey observation_key(const nlohmann::json& observations);

/// Text of an observation-sequence key: `[human-in = r1] []`.
std::string observation_text(const ObservationKey& key);

}  // namespace cohabit::planner
