// The grounded planning problem: what the search reads.
//
// Built from a ProblemSpec by planner/grounding.h. Every state variable of every object tuple has
// a slot in a flat state vector; every action schema is instantiated for each parameter tuple;
// every formula is grounded in the problem's FormulaPool. After grounding nothing refers to names
// any more, except for printing.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "planner/duration.h"
#include "planner/formula.h"
#include "planner/spec.h"
#include "planner/types.h"

namespace cohabit::planner {

/// A finite set of objects; a type that includes others holds their objects too.
struct Type {
  std::string name;
  std::vector<ObjectId> objects;    ///< sorted
  std::vector<std::int32_t> index;  ///< per object id: its position in `objects`, or -1
};

/// What values a state variable can take.
struct Range {
  enum class Kind { Object, Bool, Int } kind = Kind::Int;
  TypeId type = -1;  ///< Kind::Object
  Value lo = 0;      ///< Kind::Int (Bool: 0..1)
  Value hi = 0;
  [[nodiscard]] bool contains(Value v, const std::vector<Type>& types) const;
};

/// A state-variable family `dirt(room)`: one slot per argument tuple, slots contiguous, first
/// argument most significant.
struct Function {
  std::string name;
  std::vector<TypeId> params;
  Range range;
  SlotId first_slot = 0;
  std::size_t slot_count = 1;
};

/// One grounded state variable.
struct Slot {
  std::int32_t function = 0;
  std::vector<ObjectId> args;
  std::string name;  ///< `dirt(r1)`
};

/// `f(args) := value`; `target` is a Slot or DynSlot term, `value` any term; both evaluated in
/// the state before the outcome and at the outcome's time.
struct Assignment {
  TermId target;
  TermId value;
};

struct Outcome {
  double probability = 1.0;
  std::vector<Assignment> effects;
};

/// An observation literal `slot = value`, emitted when `when` holds in the resulting state.
struct ObservationRule {
  TermId target;  ///< Slot or DynSlot
  TermId value;   ///< constant for a fixed literal, the target itself for `sense`
  FormulaId when = FormulaPool::kTrue;
};

/// A grounded action (robot or human).
struct Action {
  std::string name;  ///< `robot-clean(r1)`
  FormulaId precondition = FormulaPool::kTrue;
  /// The longest it can last (the only duration when it has one): what horizons and overflow
  /// checks add up.
  Time duration = 1;
  /// Its duration distribution (docs/planner.md D1); empty means the one point `duration`.
  /// Sorted by minutes; its largest point is `duration`.
  DurationDistribution durations;
  TermId cost = 0;  ///< a term evaluated in the start state
  std::vector<Outcome> outcomes;
  std::vector<ObservationRule> observations;
  /// The acting robot of a robot action: an index into Problem::robots (0 with the one implicit
  /// robot, D6); the action's first argument when robots are declared.
  std::int32_t robot = 0;
};

struct Agenda {
  std::string name;
  /// P(agenda) among its human's agendas; with joint agendas (D5), the marginal: the sum of the
  /// joint agendas that name it.
  double probability = 1.0;
  std::vector<std::int32_t> actions;  ///< indices into Problem::human_actions
  /// The human time at which the first action began (default: Problem::human_time). A monitor
  /// replanning mid-activity sets it per agenda: the first action is the one under way, begun
  /// that many minutes ago according to the recognizer.
  std::optional<Time> start;
  [[nodiscard]] Time start_or(Time human_time) const { return start.value_or(human_time); }
  /// The distribution of the first action's duration, when it differs from that action's own:
  /// the monitor's forecast for the activity under way, conditioned on how long it has lasted
  /// (D2). Empty: the action's own distribution.
  DurationDistribution first_durations;
  /// Whose agenda it is: an index into Problem::humans (0 with the one implicit human, D5).
  std::int32_t human = 0;
  /// The sum of its actions' longest durations (in 64 bits: many durations of up to kMaxMinutes);
  /// the first action's counts from `first_durations` when given.
  [[nodiscard]] std::int64_t duration(const std::vector<Action>& human) const;
};

/// The points of `a`'s duration: `a.durations`, or the one point `a.duration` when it has none.
[[nodiscard]] DurationDistribution duration_points(const Action& a);
/// Whether some human action or agenda has a duration of more than one point (then situations
/// differ in the drawn duration `d`, and outputs show it).
[[nodiscard]] bool has_uncertain_durations(const std::vector<Action>& human, const std::vector<Agenda>& agendas);
/// Whether some robot action has a duration of more than one point (D3: then the successors of
/// one node can differ in the robot's time, and outputs show each branch's end).
[[nodiscard]] bool has_uncertain_robot_durations(const std::vector<Action>& robot);

class Problem;
/// The minutes at which `agenda`'s action number `done` can begin (every way of drawing the
/// durations of the `done` actions before it, the first from `first_durations` when given),
/// sorted, each once: one minute with fixed durations. A situation whose remaining agenda is
/// the agenda's tail from `done` belongs to it only if its ht is one of them.
[[nodiscard]] std::vector<std::int64_t> action_starts(const Problem& problem, const Agenda& agenda, std::size_t done);

/// One combination of agendas, one per human (docs/planner.md D5), with its probability.
struct JointAgenda {
  std::string name;
  double probability = 1.0;
  std::vector<std::int32_t> agendas;  ///< per human (Problem::humans order): an index into Problem::agendas
};

struct InitialState {
  double probability = 1.0;
  std::vector<Value> values;  ///< one per slot
};

struct Goal {
  std::string name;
  FormulaId formula = FormulaPool::kTrue;
  double weight = 1.0;
  std::string text;  ///< as written
};

struct NamedFormula {
  std::string name;
  FormulaId formula = FormulaPool::kTrue;
  std::string text;
};

/// A robot busy at robot-time (D6, a plan made mid-action): its action began at `start` and
/// ends at `end`, when its outcome is drawn and applied as for any busy robot. Its cost was
/// paid when it began, so the plan's cost leaves it out.
struct RobotUnderWay {
  std::int32_t robot = 0;   ///< an index into Problem::robots
  std::int32_t action = 0;  ///< an index into Problem::robot_actions; that robot's action
  Time start = 0;           ///< when it began: at most robot-time
  Time end = 0;             ///< when it ends: after robot-time
  friend bool operator==(const RobotUnderWay&, const RobotUnderWay&) = default;
};

/// The grounded problem.
class Problem : public SlotResolver, public FormulaPool::Namer {
 public:
  std::string name;
  std::vector<Type> types;
  std::vector<std::string> objects;
  std::vector<TypeId> object_type;  ///< the most specific declared type of each object
  std::vector<Function> functions;
  std::vector<Slot> slots;
  std::vector<Action> robot_actions;
  std::vector<Action> human_actions;
  std::vector<Agenda> agendas;
  /// The humans (D5): the objects of type `human` in declaration order; empty = one implicit
  /// human, the paper's model.
  std::vector<ObjectId> humans;
  /// The robots (D6): the objects of type `robot` in declaration order; empty = one implicit
  /// robot, the paper's model. One declared robot is that model too.
  std::vector<ObjectId> robots;
  /// Robots busy at robot-time (several robots only; at most one entry per robot, any order):
  /// every other robot is idle then. Empty in a problem file's plan: every robot starts idle.
  std::vector<RobotUnderWay> under_way;
  /// The file's `joint-agendas` (D5); empty = each human's agendas are independent.
  std::vector<JointAgenda> joint_agendas;
  std::vector<InitialState> initial_states;
  std::vector<Goal> goals;
  std::vector<NamedFormula> constraints;
  std::vector<NamedFormula> search_control;
  /// The conjunction of all constraints / all search-control rules.
  FormulaId constraint = FormulaPool::kTrue;
  FormulaId control = FormulaPool::kTrue;
  std::optional<double> success_threshold;
  Time horizon = 0;  ///< robot actions may not start at rt >= horizon
  Time robot_time = 0;
  Time human_time = 0;
  AgendaRequirement require_agendas = AgendaRequirement::Any;

  /// Formulas and terms live here; mutable because progression interns new formulas.
  mutable FormulaPool pool;

  // SlotResolver
  SlotId slot_of(std::int32_t fn, std::span<const Value> args) const override;
  std::size_t arity(std::int32_t fn) const override;
  // Namer
  std::string slot_name(SlotId s) const override { return slots[s].name; }
  std::string function_name(std::int32_t fn) const override { return functions[fn].name; }
  std::string value_name(TermId other, Value v) const override;
  std::string argument_name(std::int32_t fn, std::size_t i, Value v) const override;

  /// How many humans the situations carry: at least 1 (the implicit one).
  [[nodiscard]] std::size_t human_count() const { return humans.empty() ? 1 : humans.size(); }
  /// How many robots act: at least 1 (the implicit one).
  [[nodiscard]] std::size_t robot_count() const { return robots.empty() ? 1 : robots.size(); }
  /// Whether joint choices of several robots are planned (D6): two or more robots declared.
  [[nodiscard]] bool several_robots() const { return robots.size() > 1; }
  /// What is wrong with `under_way` ("" when nothing): an entry without several robots, for an
  /// unknown robot or action, an action of another robot, a robot twice, a start after
  /// robot-time or an end not after it (or more than the action's longest duration after its start).
  [[nodiscard]] std::string under_way_error() const;
  /// The agenda combinations the initial belief ranges over (D5): the file's joint agendas, or
  /// else the product of each human's agendas (the first human varying slowest, each human's in
  /// file order; probabilities multiplied, names joined by "+"); with one human each agenda alone,
  /// in file order.
  [[nodiscard]] std::vector<JointAgenda> initial_agendas() const;
  /// The name of value `v` of slot `s` (`r1`, `true`, `3`).
  [[nodiscard]] std::string slot_value_name(SlotId s, Value v) const;
  /// `dirt(r1)=1 robot-in=dock ...`
  [[nodiscard]] std::string state_to_string(std::span<const Value> state) const;
  [[nodiscard]] std::string formula_text(FormulaId f) const { return pool.to_string(f, *this); }
  /// The range of the slot or function a term reads, or nullptr for arithmetic/time/constants.
  [[nodiscard]] const Range* range_of_term(TermId t) const;
  /// The end of the longest agenda (human_time + its duration), but at most kMaxMinutes, the
  /// latest horizon (so that a horizon set from it keeps the planner's clocks exact).
  [[nodiscard]] Time longest_agenda_end() const;
  /// The end of the longest agenda, however late.
  [[nodiscard]] std::int64_t longest_agenda_end_exact() const;
  /// Approximate bytes held, from the sizes of its tables (each action and slot counted as large
  /// as the last one): what grounding's memory budget reads. O(1).
  [[nodiscard]] std::size_t bytes_estimate() const;
};

}  // namespace cohabit::planner
