// A plain, slow reference implementation of the planner's semantics, for checking the planner.
//
// Written from the semantics (the paper's "States, situations and actions", "Partial
// observability" and "Planning problem and policy", and docs/planner.md's D2 and D3 for uncertain
// human and robot durations and D5 for several humans, as this project reads them) and sharing no
// code with planner/space.h: states are plain value vectors, remaining agendas plain index
// vectors, and every successor is enumerated outcome by outcome and duration point by duration
// point (the robot's own first). Only the grounded Problem (with duration_points and
// initial_agendas) and its FormulaPool (holds / progress / eval) are used. planner/evaluator.h
// checks a policy with it and planner/montecarlo.h executes one with it.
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
// Conventions the semantics leave open, taken as the planner takes them: the initial state began
// at the earliest of rt0 and every human's ht0; `time` in an effect or observation is the time
// the action ends; an assignment whose target's arguments fall outside their types, or whose
// value is no value of a boolean or object variable, assigns nothing; a cost below 0 counts as 0.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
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

  const Problem& problem_;
  bool use_control_;
  bool timed_;  ///< an interaction constraint reads the clock
};

/// The key of the `observations` of a policy JSON edge. Throws nlohmann::json::exception when
/// malformed.
ObservationKey observation_key(const nlohmann::json& observations);

/// Text of an observation-sequence key: `[human-in = r1] []`.
std::string observation_text(const ObservationKey& key);

}  // namespace cohabit::planner
