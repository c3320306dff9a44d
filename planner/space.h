// The belief-situation space of a problem: situations, belief situations and the paper's
// transition and observation functions, with every object interned once.
//
// Data flow: Space::initial_belief() builds b0 from the problem's initial states and agendas.
// Space::expand(b, a) applies robot action `a` to every situation of `b` (transition(): for each
// point of the robot's duration, the human actions that complete first, then the robot's
// outcome, checking the interaction constraints on every state of the way and progressing search
// control), groups the resulting situations by observation sequence and the robot's end time
// (one end with a fixed duration) and returns one successor belief per group with its
// probability. Stop values (success degrees) come from Space::stop_value(b).
//
// The search asks the same questions of the same states from many situations (15 million
// admissible expansions reach 3 million distinct beliefs in the table benchmark), so the space
// memoises: progression per (formula, state, time), and per (action, state) for the actions that
// read no clock, the precondition, the cost and each outcome's next state and observation
// (space_steps.cpp). Situations are indexed over their own array (IdIndex), not copied into rows.
//
// Beside each interned observation sequence the space keeps which actions emitted its
// observations (observation_sources), so that a policy can say "relax ended" where the sequence
// only says `[human-in = livingroom]`. This is metadata: successors are still grouped by what is
// observed, never by who emitted it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/flat_index.h"
#include "planner/id.h"
#include "planner/interner.h"
#include "planner/problem.h"

namespace cohabit::planner {

/// A remaining human agenda, interned as a suffix: 0 is the empty agenda.
using SuffixId = std::int32_t;

/// <state, rt, ht, d, remaining agenda>, plus what the constraints and search control still
/// demand. `d` is the drawn duration of the first remaining human action, begun at `ht` (0 when
/// the agenda is finished; with fixed durations always that action's one duration). `ic` must
/// hold of the timeline from the current state on; that state began at `since` (kept only when a
/// constraint mentions time, 0 otherwise). `sc` is search control already progressed through the
/// current state. With several humans (D5), ht, d and rest are the first human's and `others`
/// holds every other human's (ht, d, rest), in declaration order, as an interned row (0 with one
/// human: the fields and their meaning are then exactly the one-human model's).
struct Situation {
  StateId state{0};
  Time rt = 0;
  Time ht = 0;
  Time d = 0;
  SuffixId rest = 0;
  FormulaId ic = FormulaPool::kTrue;
  FormulaId sc = FormulaPool::kTrue;
  Time since = 0;
  std::int32_t others = 0;
  /// With several robots (D6): each robot's part (RobotPart), in declaration order, as an
  /// interned row; 0 with one robot. `rt` is then the node's time, the same for every robot.
  std::int32_t robots = 0;
  /// Field by field, so the situation index compares every field a situation gains.
  friend bool operator==(const Situation&, const Situation&) = default;
};

/// One human's part of a situation (D5): its current action began at ht and lasts d; `rest` remains.
struct HumanPart {
  Time ht = 0;
  Time d = 0;
  SuffixId rest = 0;
  friend bool operator==(const HumanPart&, const HumanPart&) = default;
};

/// One robot's part of a situation (D6): idle, stopped, or busy with `action` (an index into
/// Problem::robot_actions) begun at `start` and ending at `end`.
struct RobotPart {
  static constexpr std::int32_t kIdle = -1;
  static constexpr std::int32_t kStopped = -2;
  std::int32_t action = kIdle;  ///< kIdle, kStopped, or the busy robot's action
  Time start = 0;
  Time end = 0;
  [[nodiscard]] bool busy() const { return action >= 0; }
  friend bool operator==(const RobotPart&, const RobotPart&) = default;
};

/// One robot's option in a joint choice (D6): stop, an action index, or none (the robot is busy or stopped).
inline constexpr std::int32_t kChoiceStop = -1;
inline constexpr std::int32_t kChoiceNone = -2;

/// One literal of an observation: a state variable and the value seen.
struct Literal {
  SlotId slot;
  Value value;
  friend bool operator==(const Literal&, const Literal&) = default;
  friend auto operator<=>(const Literal&, const Literal&) = default;
};
/// An observation: a set of literals, sorted. An observation sequence: the non-empty observations
/// of the human actions completed during a robot action, in order, then the robot action's own.
using Observation = std::vector<Literal>;
using ObservationSequence = std::vector<Observation>;

/// One entry of a belief situation.
struct Weighted {
  SituationId situation;
  double probability;
};

/// Why an action cannot be taken in a belief situation.
enum class ExpandStatus : std::uint8_t {
  Ok,
  Horizon,       ///< the robot's time has reached the horizon
  Inapplicable,  ///< the precondition fails in some situation
  Violates,      ///< an interaction constraint fails on some reachable state
  Pruned,        ///< search control fails in some successor situation
};

/// One successor of (b, a): the observation sequence, its probability P(w|b,a) and the belief.
struct Edge {
  ObservationId obs;
  double probability;
  BeliefId target;
};

struct Expansion {
  ExpandStatus status = ExpandStatus::Ok;
  double cost = 0;  ///< expected immediate cost of the action
  std::vector<Edge> edges;
};

/// Options that change the semantics of expansion.
struct SpaceOptions {
  bool use_control = true;  ///< progress and apply the search-control formulas
  /// false: every observation is empty (a conformant planner: its policies never branch on what
  /// the robot sees, so each action has one successor belief).
  bool observe = true;
  /// The interaction constraint to check instead of the problem's conjunction of all of them
  /// (planner/explain.h checks one constraint at a time to say which one forbids an action).
  std::optional<FormulaId> constraint;
};

/// Where the last transition that returned ExpandStatus::Violates broke the constraint: the state
/// in which it went false, at what time, and the action whose end produced that state (or, with
/// `held`, the state that held until `time` when a constraint reading the clock failed on it).
struct ViolationPoint {
  Time time = 0;
  StateId state{0};
  std::int32_t action = -1;  ///< index into Problem::human_actions or, with `robot`, robot_actions
  bool robot = false;
  bool held = false;
};

class Space {
 public:
  explicit Space(const Problem& problem, SpaceOptions options = {});
  Space(const Space&) = delete;
  Space& operator=(const Space&) = delete;

  [[nodiscard]] const Problem& problem() const { return problem_; }

  /// b0; when an initial state already violates an interaction constraint, `why` (if given) says which.
  BeliefId initial_belief(std::string* why = nullptr);
  /// Applies robot action `action` (index into Problem::robot_actions) in `b`. With several
  /// robots (Problem::several_robots) `action` is a joint choice id from choices() instead, here
  /// and wherever a robot action is taken below.
  Expansion expand(BeliefId b, std::int32_t action);
  /// The same into `out`, reusing its edge list's memory (the search's loop allocates nothing).
  void expand(BeliefId b, std::int32_t action, Expansion& out);
  /// The success degree of stopping in `b`: sum_g P(g|b) V(g), 0 when the agenda requirement or a
  /// constraint's pending obligation fails.
  double stop_value(BeliefId b);
  /// The best value any policy could reach from `b` (an upper bound for pruning): the goal weight
  /// of every situation, less the goals that are false and that nothing left can make true.
  double value_bound(BeliefId b);
  /// A lower bound on the expected cost of any policy from `b` that reaches value_bound(b): every
  /// false goal that no remaining human action can fix needs a robot action that writes it (see
  /// GoalWriters). 0 when the problem's goals share writers in a way that makes the sum unsound.
  double cost_bound(BeliefId b);

  // --- Several robots (D6, space_robots.cpp) -------------------------------------------------
  /// The joint choices of `b` in the backup's tie order (robots in declaration order, the first
  /// varying slowest; each idle robot's `stop` first, then its actions in grounding order whose
  /// precondition holds in every situation, none at or after the horizon), without the terminal
  /// all-stop (stop_value) when no robot is busy. Only with several robots.
  void choices(BeliefId b, std::vector<std::int32_t>& out);
  /// A joint choice's option per robot (kChoiceStop, kChoiceNone or an action index).
  [[nodiscard]] std::span<const std::int32_t> choice(std::int32_t id) const { return joint_rows_.get(id); }
  /// The id in this space of the joint choice with options `row` (one per robot): another
  /// space's choice, for replaying a branch (ids are interned in the order choices are met).
  std::int32_t choice_id(std::span<const std::int32_t> row) { return joint_rows_.intern(row); }
  /// What a node of `b` may take: every robot action index, or with several robots choices(b).
  void actions_at(BeliefId b, std::vector<std::int32_t>& out);
  /// `vacuum-move(vac,r1) + stop(table)`: every idle robot's option, in declaration order.
  [[nodiscard]] std::string choice_text(std::int32_t id) const;
  /// The name of what a node does: the robot action, or with several robots the joint choice's text.
  [[nodiscard]] std::string action_text(std::int32_t action) const;
  /// Every robot's part of `s`, in declaration order (empty with one robot).
  [[nodiscard]] std::vector<RobotPart> robots(const Situation& s) const;
  /// Whether some robot is busy in `b` (then `b` has no terminal stop).
  [[nodiscard]] bool any_busy(BeliefId b) const;

  // --- Access --------------------------------------------------------------------------------
  [[nodiscard]] std::span<const Weighted> belief(BeliefId b) const;
  [[nodiscard]] const Situation& situation(SituationId s) const { return situations_[s.index()]; }
  [[nodiscard]] std::span<const Value> state(StateId s) const { return states_.get(s.value()); }
  [[nodiscard]] ObservationSequence observations(ObservationId o) const;
  /// Every human's part of `s`, in declaration order (one entry with one human).
  [[nodiscard]] std::vector<HumanPart> humans(const Situation& s) const;
  /// Whether every human's agenda is finished in `s`; whether some human's is.
  [[nodiscard]] bool all_finished(const Situation& s) const;
  [[nodiscard]] bool any_finished(const Situation& s) const;
  /// The remaining agenda's actions (indices into Problem::human_actions), in order.
  [[nodiscard]] std::vector<std::int32_t> remaining(SuffixId s) const;
  /// The robot's time in `b` (the same in every situation of a belief).
  [[nodiscard]] Time robot_time(BeliefId b) const;
  [[nodiscard]] std::size_t belief_count() const { return belief_offsets_.size() - 1; }
  [[nodiscard]] std::size_t situation_count() const { return situations_.size(); }
  /// Approximate bytes held by the registries.
  [[nodiscard]] std::size_t bytes() const;
  /// `[human-in = r1] [] ` style text for an observation sequence.
  [[nodiscard]] std::string observation_text(ObservationId o) const;
  /// Who emitted each observation of `o`, over every situation in which `o` arose so far: per
  /// observation, the sorted distinct names of the human actions whose end it reports, and for
  /// the last one (the robot action's own) the robot actions'. One entry per observation.
  [[nodiscard]] std::vector<std::vector<std::string>> observation_sources(ObservationId o) const;
  /// The human actions `o` reports ended, one entry per human observation, in order; an
  /// observation that different actions emit in different situations names them all:
  /// `nap or relax`.
  [[nodiscard]] std::vector<std::string> observed_actions(ObservationId o) const;
  /// How many of `o`'s observations are robots' own, at its end: 1, or with several robots (D6)
  /// one per robot whose action ended.
  [[nodiscard]] std::size_t robot_observations(ObservationId o) const;
  /// The same for one edge of a policy: the human actions whose ends `o` reports when robot
  /// action `action` is applied to belief `b`, over just the situations of `b` that produce `o`
  /// (observed_actions(o) names every action that ever emitted the same literals anywhere). It
  /// re-applies the action, so it interns nothing new for an edge the search already built.
  /// `ended`, when not negative, keeps only the branches on which the robot's action ended then (D3).
  [[nodiscard]] std::vector<std::string> edge_observed_actions(BeliefId b, std::int32_t action, ObservationId o,
                                                               Time ended = -1);
  /// `o` in the human's terms: `relax ended (human-in = livingroom)`, the robot's own observation
  /// as `robot-look(kitchen) saw human-in = kitchen`, parts joined by "; ", or `nothing observed`.
  /// `robot_action` (index into Problem::robot_actions), when given, names the robot action of the
  /// edge instead of every robot action that ever saw the same.
  [[nodiscard]] std::string observation_meaning(ObservationId o, std::int32_t robot_action = -1) const;

  /// One outcome of applying a robot action to one situation.
  struct Branch {
    double probability;
    Situation next;
    ObservationId observations;
  };
  /// The paper's Res_a and Obs_a for one situation: every (probability, successor, observation
  /// sequence), or a status saying why the action is not admissible there.
  ExpandStatus transition(const Situation& from, std::int32_t action, std::vector<Branch>& out);
  /// transition() of the interned situation `from_id` (none() when `from` is not interned).
  ExpandStatus transition(const Situation& from, SituationId from_id, std::int32_t action, std::vector<Branch>& out);
  /// Where the last transition() or expand() that found a violation found it.
  [[nodiscard]] const ViolationPoint& last_violation() const { return violation_; }

  /// progress(f, state, t), memoised.
  FormulaId progress(FormulaId f, StateId state, Time t);

 private:
  /// Has states_ hash and compare only the slots that can differ between states.
  void key_states_on_fluents();
  SituationId intern_situation(const Situation& s);
  /// Sorts and merges `entries` (in place) and interns the belief they make.
  BeliefId intern_belief(std::vector<Weighted>& entries);
  SuffixId suffix(std::span<const std::int32_t> actions);
  /// The humans after the first (D5), as rows of (ht, d, rest) triples: row 0 is the empty row.
  RowInterner<std::int32_t> others_rows_;
  /// The row `others` with human `who` (>= 1) replaced by `part`.
  std::int32_t with_other(std::int32_t others, std::size_t who, const HumanPart& part);
  /// `others`' entry for human `who` (>= 1).
  [[nodiscard]] HumanPart other(std::int32_t others, std::size_t who) const;
  std::vector<std::int32_t> others_scratch_;
  /// Several robots (D6): the robots' parts as rows of (action, start, end) triples (row 0 the
  /// empty row), and the joint choices as rows of one option per robot.
  RowInterner<std::int32_t> robots_rows_;
  RowInterner<std::int32_t> joint_rows_;
  [[nodiscard]] RobotPart robot_part(std::int32_t row, std::size_t r) const;
  /// Per robot, its actions' indices in grounding order.
  std::vector<std::vector<std::int32_t>> robot_actions_of_;
  /// One way the robots' actions can end (the one-robot model: one per point of its duration):
  /// its probability, the end t', the robot actions whose outcomes apply at t' in order
  /// (combo_steps_[first, last)), and the successor's robots row.
  struct Combo {
    double p;
    Time end;
    std::uint32_t first;
    std::uint32_t last;
    std::int32_t robots;
  };
  std::vector<Combo> combos_;
  std::vector<std::int32_t> combo_steps_;
  /// The combos of joint choice `choice` from `from`; false when an action's precondition fails.
  bool joint_combos(const Situation& from, std::int32_t choice);
  /// The expected cost of joint choice `choice` started in `from`.
  double joint_cost(const Situation& from, std::int32_t choice);
  /// Bit r set when robot r is idle in robots row `row`.
  [[nodiscard]] std::uint64_t idle_mask(std::int32_t row) const;
  void apply(const Outcome& outcome, std::span<const Value> before, Time t, std::vector<Value>& after) const;
  /// Records that the observations of `o` came from `actions` (one action index per observation).
  void note_sources(ObservationId o, std::span<const std::int32_t> actions);
  [[nodiscard]] std::string literals_text(const Observation& obs) const;
  /// Appends `a`'s observation in `state` to `out` as [count, slot, value, ...].
  void observe(const Action& a, std::span<const Value> state, Time t, std::vector<std::int32_t>& out);
  SlotId resolve_slot(TermId target, std::span<const Value> state, Time t) const;

  const Problem& problem_;
  SpaceOptions options_;
  FormulaId constraint_ = FormulaPool::kTrue;  // what the situations' `ic` starts as
  ViolationPoint violation_;
  bool ic_timed_ = false;
  RowInterner<Value> states_;
  IdIndex situation_index_;  // over situations_ itself
  std::vector<Situation> situations_;
  RowInterner<std::int64_t> belief_rows_;
  std::vector<Weighted> belief_entries_;       // every belief's entries, back to back
  std::vector<std::uint32_t> belief_offsets_;  // belief b is [offsets[b], offsets[b+1])
  RowInterner<std::int32_t> obs_rows_;
  // Per observation sequence: (observation index, emitting action index) pairs, sorted, distinct.
  // Action indices, not names, so that recording costs a few integers per new pair.
  struct Source {
    std::int32_t entry;
    std::int32_t action;
    friend auto operator<=>(const Source&, const Source&) = default;
  };
  std::vector<std::vector<Source>> obs_sources_;
  // Suffix trie: (first action, rest) -> id.
  std::unordered_map<std::int64_t, SuffixId> suffix_index_;
  std::vector<std::pair<std::int32_t, SuffixId>> suffixes_;
  struct ProgressKey {
    FormulaId f;
    StateId s;
    Time t;
    friend bool operator==(const ProgressKey&, const ProgressKey&) = default;
  };
  struct ProgressHash {
    std::size_t operator()(const ProgressKey& k) const {
      return (static_cast<std::size_t>(k.f) * 0x9E3779B97F4A7C15ull) ^ (k.s.index() << 20) ^
             static_cast<std::size_t>(k.t);
    }
  };
  std::unordered_map<ProgressKey, FormulaId, ProgressHash> progress_memo_;
  /// Per situation, its constraint progressed through its own state from `since` (filled when
  /// first needed): the first step of every action tried there starts with it.
  static constexpr FormulaId kUnknownFormula = -1;
  std::vector<FormulaId> entry_progress_;
  /// Per situation, the belief that is that situation with probability 1, once interned.
  std::vector<BeliefId> sure_belief_;
  FormulaId entry_progress(const Situation& from, SituationId id);
  std::vector<double> stop_cache_;
  std::vector<double> value_bound_cache_;
  std::vector<double> cost_bound_cache_;

  /// For each goal: which robot actions and which human actions can change a state variable it
  /// reads, and the cheapest such robot action's (constant) cost.
  struct GoalWriters {
    double min_robot_cost = 0;
    bool robot_can_fix = false;
    std::vector<bool> human;  ///< per human action
  };
  std::vector<GoalWriters> goal_writers_;
  bool goal_costs_additive_ = false;
  void analyse_goals();
  /// Per situation: (unreachable goal weight, cost lower bound).
  std::pair<double, double> situation_bounds(const Situation& s);

  // --- The step memo (space_steps.cpp) -------------------------------------------------------
  // What an action does to a state depends on the state alone when none of its effects,
  // observations, precondition or cost reads the clock, and the search asks the same (action,
  // state) again and again from different situations: the memo keeps, per (action, state), the
  // precondition, the cost and per outcome the next state and the observation literals, each
  // filled the first time it is needed (so states are interned in the order they were without it).
  struct StepEntry {
    std::uint32_t first_outcome = 0;  // into step_outcomes_, one record per outcome of the action
    std::int8_t applicable = -1;      // robot actions: -1 not yet evaluated, 0 or 1
    bool cost_known = false;
    double cost = 0;
  };
  struct OutcomeRecord {
    StateId next;  // none(): not computed yet
    std::uint32_t obs_begin = 0;  // its observation, as observe() writes it: step_obs_[obs_begin, +size)
    std::uint32_t obs_size = 0;
    /// The interned observation sequence that is this observation alone (a robot outcome after
    /// no human observation), once interned: none() until then.
    ObservationId alone;
  };
  /// Whether (action, state) may be memoised: the action reads no clock.
  [[nodiscard]] bool step_memoisable(std::int32_t index, bool robot) const {
    return step_time_free_[static_cast<std::size_t>(robot ? index : index + robot_count_)] != 0;
  }
  void analyse_steps();
  /// The memo entry of (action, state), created empty when new (only for memoisable actions).
  std::uint32_t step_entry(std::int32_t index, bool robot, StateId state);
  /// The cost of robot action `action` started in `from` (at least 0), from memo entry `entry`
  /// of (action, from.state) when the action is memoisable, computed when `entry` is kNoEntry.
  double action_cost(std::int32_t action, const Situation& from, std::uint32_t entry);
  static constexpr std::uint32_t kNoEntry = 0xffffffffU;
  /// The entry of (robot action, start state) the last transition() looked up, or kNoEntry: the
  /// cost and the robot's own step read it instead of looking it up again.
  std::uint32_t from_entry_ = kNoEntry;
  /// The index in step_outcomes_ of the entry's record for outcome k, computed (apply, intern,
  /// observe at time t) when missing.
  std::uint32_t step_outcome(std::uint32_t entry, const Action& act, std::size_t k, StateId state, Time t);
  std::int32_t robot_count_ = 0;
  std::vector<std::uint8_t> step_time_free_;  // per action: robot actions, then human actions
  FlatMap64 step_index_;                  // human actions: (action, state) -> entry
  std::vector<std::uint32_t> step_rows_;  // robot actions: per state, its row in step_slots_ or kNoEntry
  std::vector<std::uint32_t> step_slots_; // per row, one entry index (or kNoEntry) per robot action
  std::vector<StepEntry> step_entries_;
  std::vector<OutcomeRecord> step_outcomes_;
  std::vector<std::int32_t> step_obs_;

  // Scratch space reused by every expansion, so expanding allocates nothing in the steady state.
  struct Partial {
    double p;
    Time ht;  // this timeline's human: its current action began at ht and lasts d; rest remains
    Time d;
    SuffixId rest;
    StateId state;
    FormulaId ic;
    Time since;
    std::uint32_t obs_begin;  // this timeline's observations: obs_arena_[obs_begin, obs_end)
    std::uint32_t obs_end;
    std::uint32_t src_begin;  // the action that emitted each: src_arena_[src_begin, src_end)
    std::uint32_t src_end;
    std::uint32_t record;  // the robot's outcome record when it alone is the observation, else kNoEntry
    std::int32_t others;   // the other humans (D5), as Situation::others
  };
  std::vector<Partial> cur_, next_;
  /// Per human action, its duration points (one for a fixed duration); the empty agenda's is {0: 1}.
  std::vector<DurationDistribution> human_points_;
  /// Per robot action, its duration points (D3; one for a fixed duration).
  std::vector<DurationDistribution> robot_points_;
  const DurationDistribution no_points_{DurationPoint{0, 1.0}};
  std::vector<std::int32_t> obs_arena_;
  std::vector<std::int32_t> src_arena_;
  std::vector<Literal> literals_;
  std::vector<Value> scratch_state_;
  std::vector<Branch> branches_;
  /// Per branch of the last transition(), its emitters: src_arena_[first, second).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> branch_sources_;
  struct Pending {
    std::uint32_t group;
    Weighted entry;
  };
  std::vector<Pending> pending_;
  struct Group {
    ObservationId obs;
    Time end;  // the robot's time at the successor
    std::uint64_t ended;  // with several robots: which robots' actions ended then (D6)
    double probability;
  };
  std::vector<Group> groups_;
  std::vector<Weighted> entries_;
  std::vector<std::int64_t> belief_row_;
  std::vector<std::uint32_t> order_;
};

/// The human actions `o` reports ended, joined by ", " (`relax, cook`; empty when none): for a
/// log line that says what the robot learnt on a branch.
[[nodiscard]] std::string observed_actions_text(const Space& space, ObservationId o);

}  // namespace cohabit::planner
