// The problem as written: what a loader hands to the planner before anything is resolved.
//
// A loader (app/loader for YAML) fills a ProblemSpec with the raw text of every name, formula,
// effect and term, each tagged with where it stands in its file. planner/grounding.h turns a
// ProblemSpec into a grounded Problem (planner/problem.h), parsing formula text itself and reporting
// every mistake through Diagnostics with the exact file:line:col. Nothing here is interpreted.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/termination.h"

namespace cohabit::planner {

/// Where a piece of text starts: file, 1-based line and column.
struct SourceLoc {
  std::string file;
  int line = 0;
  int col = 0;
};

/// A piece of source text (a name, formula, term, effect) with the location of its first character.
/// `col_step` is 1 when columns inside the text map one-to-one onto the file (a plain or
/// single-line quoted scalar); 0 when they cannot be mapped (block scalars): then every error inside
/// it is reported at `loc`.
struct Text {
  std::string text;
  SourceLoc loc;
  int col_step = 1;

  /// The location of character `offset` of the text.
  [[nodiscard]] SourceLoc at(std::size_t offset) const {
    SourceLoc l = loc;
    if (col_step != 0) l.col += static_cast<int>(offset);
    return l;
  }
};

/// A number read from the file, with its location.
struct Number {
  double value = 0.0;
  SourceLoc loc;
};

/// One error (or note) about the input.
struct Diagnostic {
  SourceLoc loc;
  std::string message;
};

/// A budget that stopped reading or grounding an input before it was done: no error in the
/// input, but no result either (the command line exits 3 naming it, app/budgets.h).
struct BudgetStop {
  StopReason reason = StopReason::none;
  std::string budget;  ///< describe() of the budget: "the memory budget (1.0 GiB)"
  std::string what;    ///< what was being done: "grounding robot action 'move'"
  SourceLoc loc;       ///< where in the input (file empty when nowhere in particular)
};

/// Collects every error of an input instead of stopping at the first.
class Diagnostics {
 public:
  /// Records an error at `loc`.
  void error(const SourceLoc& loc, std::string message) {
    items_.push_back({loc, std::move(message)});
  }
  /// Records that a budget stopped the work (the first one stays).
  void stopped(BudgetStop stop) {
    if (!stop_) stop_ = std::move(stop);
  }
  /// The budget that stopped the work, if one did.
  [[nodiscard]] const std::optional<BudgetStop>& budget_stop() const { return stop_; }
  /// True when no error was recorded and no budget stopped the work.
  [[nodiscard]] bool ok() const { return items_.empty() && !stop_; }
  /// The errors, in the order they were found.
  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
  /// Sorts the errors by file, line and column (stable), for output.
  void sort();
  /// `file:line:col: error: message`, one line each.
  [[nodiscard]] std::string format() const;

 private:
  std::vector<Diagnostic> items_;
  std::optional<BudgetStop> stop_;
};

/// `room: {}` or `location: {includes: [room]}`: a type; its objects are its own plus those of the
/// types it includes.
struct TypeSpec {
  Text name;
  std::vector<Text> includes;
};

/// `room: [r1, r2, r3]` in a problem's `objects`.
struct ObjectsSpec {
  Text type;
  std::vector<Text> names;
};

/// `dirt(room): int 0..9`: a state variable family; signature text and range text.
struct FunctionSpec {
  Text signature;  ///< `dirt(room)` or `robot-in`
  Text range;      ///< `location`, `bool`, `int 0..9`
};

/// `time-elapsed-since-request: "time - request-time"`: a named term or formula, expanded where used.
struct DefinitionSpec {
  Text name;  ///< may carry parameters: `near(r: room)`
  Text body;
};

/// One probabilistic outcome of an action: its probability and its assignments `f(x) := term`.
struct OutcomeSpec {
  Number probability;
  std::vector<Text> effects;
  SourceLoc loc;
};

/// One observation an action can produce: `human-in = r1` (a fixed literal) or `sense dirt(r)`
/// (the variable's value in the resulting state), optionally only `when` a formula holds there.
struct ObservationSpec {
  Text literal;
  std::optional<Text> when;
};

/// A duration distribution as written (docs/planner.md D1): `{20: 0.25, 30: 0.75}` gives
/// `points`, `{normal: 30, sigma: 6, points: 5}` gives `normal`, `sigma` and `count`.
struct DurationSpec {
  std::vector<std::pair<Number, Number>> points;  ///< (minutes, probability), in file order
  std::optional<Number> normal;                   ///< the mean, in minutes
  std::optional<Number> sigma;
  std::optional<Number> count;
  SourceLoc loc;
};

/// A robot action schema (`robot-clean(r: room)`) or a human action (no precondition).
struct ActionSpec {
  Text signature;
  std::optional<Text> precondition;  ///< robot actions only; absent = always applicable
  Text duration;                     ///< a term over the parameters, minutes, > 0
  /// A distribution instead of the term `duration` (which is then unused).
  std::optional<DurationSpec> distribution;
  std::optional<Text> cost;          ///< a term over parameters and state, >= 0; absent = 0
  std::vector<OutcomeSpec> outcomes; ///< empty = one outcome with no effects
  std::vector<ObservationSpec> observations;
  SourceLoc loc;
};

/// One candidate human agenda: a list of human action instances (`watch-tv`, `move(r2)`).
struct AgendaSpec {
  Text name;
  /// Absent only when the file gives `joint-agendas` (D5), which then carry the probabilities.
  std::optional<Number> probability;
  std::vector<Text> actions;
  SourceLoc loc;
  /// `human: h`, the object of type `human` whose agenda this is (D5); absent with one human.
  std::optional<Text> human;
};

/// One joint agenda (docs/planner.md D5): one agenda per human, with its probability.
struct JointAgendaSpec {
  Text name;
  Number probability;
  /// (human, agenda name) pairs as written.
  std::vector<std::pair<Text, Text>> agendas;
  SourceLoc loc;
};

/// One initial state with its probability; `assignments` are (`dirt(r1)`, `1`) pairs.
struct InitialStateSpec {
  Number probability;
  std::vector<std::pair<Text, Text>> assignments;
  SourceLoc loc;
};

/// A robot busy at robot-time (`robots-under-way`, D6): `{action: "vacuum-clean(v1,r1)", start:
/// 3, end: 13}`. The acting robot is the action's; `end` may be left out when the action has one
/// duration (it is then start + that duration).
struct RobotUnderWaySpec {
  Text action;
  Number start;
  std::optional<Number> end;
  SourceLoc loc;
};

/// A goal (with weight V(g)) or a constraint / search-control rule (weight unused).
struct NamedFormulaSpec {
  Text name;
  Text formula;
  std::optional<Number> weight;
  SourceLoc loc;
};

/// Whether success nodes need the human agendas finished.
enum class AgendaRequirement { Any, Completed, NotCompleted };

/// Everything a problem file (with its included domain files) says.
struct ProblemSpec {
  std::string name;
  SourceLoc loc;
  std::vector<TypeSpec> types;
  std::vector<ObjectsSpec> objects;
  std::vector<FunctionSpec> functions;
  std::vector<DefinitionSpec> definitions;
  std::vector<ActionSpec> robot_actions;
  std::vector<ActionSpec> human_actions;
  std::vector<AgendaSpec> agendas;
  /// `joint-agendas` (D5); empty = each human's agendas are independent.
  std::vector<JointAgendaSpec> joint_agendas;
  /// Assignments common to every initial state (`initial-state`).
  std::vector<std::pair<Text, Text>> initial_state;
  /// Alternatives layered over `initial_state` (`initial-states`); empty = the one common state.
  std::vector<InitialStateSpec> initial_states;
  std::vector<NamedFormulaSpec> goals;
  std::vector<NamedFormulaSpec> constraints;
  std::vector<NamedFormulaSpec> search_control;
  /// `robots-under-way` (D6): robots busy when the plan starts; empty = every robot idle.
  std::vector<RobotUnderWaySpec> robots_under_way;
  std::optional<Number> success_threshold;
  std::optional<Number> horizon;
  std::optional<Number> robot_time;  ///< rt of the initial situations, default 0
  std::optional<Number> human_time;  ///< ht of the initial situations, default 0
  AgendaRequirement require_agendas = AgendaRequirement::Any;
};

}  // namespace cohabit::planner
