// Why a plan fails: a diagnosis of a solved search whose root value is below the best
// conceivable (every goal's weight), in the problem's own terms.
//
// Data flow: explain(search) reads the search's node table and its space, and classifies:
//   1. the initial situation violates a constraint (which, in which agendas, the state);
//   2. a dead end the robot cannot avoid: the earliest minute from which, whatever the robot does,
//      some branch reaches a belief situation in which every robot action is inadmissible (and
//      the same per agenda: its first blocking point), with each action's reason: the constraint,
//      the agenda and human action of the branch, the minute and the state it breaks in;
//   3. goals no admissible plan makes true: unreachable within the horizon, or reachable only
//      through situations the constraints forbid.
// The dead-end analysis re-expands the belief situations the search left below the best value
// (the space's memo tables make that a fraction of the search), at most
// ExplainOptions::max_beliefs of them within its time and memory limits, and takes the robot's
// best escape and nature's worst branch over that graph in reverse time order (no recursion). To name the constraint it replays
// the branch in a space that checks one constraint at a time. docs/planner.md, "Why a plan fails".
#pragma once

#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/search.h"

namespace cohabit::planner {

/// One constraint breaking in one situation.
struct Breach {
  std::string constraint;            ///< its name as written
  std::vector<std::string> agendas;  ///< the agendas whose branch the situation is
  std::string under_way;             ///< the human action under way in it ("" once the agenda is over)
  std::string trigger;               ///< the action whose end made the state ("": the state as it was)
  bool by_robot = false;             ///< `trigger` is a robot action
  Time minute = 0;                   ///< when it breaks
  std::string state;                 ///< the variables the constraint reads: `robot-in=dock human-in=hall`
};

/// Why one robot action is not admissible at a dead end.
struct ActionBlock {
  std::string action;
  ExpandStatus status = ExpandStatus::Violates;
  std::vector<Breach> breaches;      ///< Violates: every (constraint, situation) that forbids it
  std::vector<std::string> agendas;  ///< Inapplicable / Pruned: the agendas of the situations it fails in
};

/// A belief situation in which no robot action is admissible, and the branch that leads there.
struct DeadEnd {
  BeliefId belief{0};                ///< where, in the search's space
  Time minute = 0;                   ///< the robot's time there
  std::vector<std::string> path;     ///< from the root: `robot-wait at 0, then [go(hall) ended]` steps
  std::vector<ActionBlock> actions;  ///< every robot action applicable in some situation there
  std::size_t inapplicable = 0;      ///< robot actions whose precondition fails in every situation there
  double stop_value = 0;             ///< what stopping there is worth
  /// False where a robot is busy (D6): there is no terminal stop there, only joint choices.
  bool can_stop = true;
  std::string stop_why;              ///< why stopping is worth less than the best
  /// The agendas whose branches forbid the actions, by how many actions each forbids, most first.
  [[nodiscard]] std::vector<std::string> agendas() const;
};

/// A goal no admissible plan achieves in every branch.
struct LostGoal {
  enum class Why {
    Horizon,      ///< no sequence of robot actions makes it true before the horizon
    Constraints,  ///< only sequences through situations some constraint forbids make it true
    Plan,         ///< reachable, but the best plan leaves it false in some branches
  };
  std::string goal;
  double lost = 0;  ///< its weight times the probability it is false where the plan ends
  Why why = Why::Plan;
};

struct Explanation {
  double value = 0;  ///< the root's value
  double best = 0;   ///< the best conceivable: every goal's weight
  Time horizon = 0;
  std::vector<Breach> initial;                 ///< constraints the initial situation violates
  std::optional<DeadEnd> dead_end;             ///< the earliest dead end the robot cannot avoid
  std::vector<std::pair<std::string, DeadEnd>> per_agenda;  ///< each agenda's first such dead end
  std::vector<LostGoal> goals;                 ///< when there is no dead end: the goals lost
  std::size_t examined = 0;                    ///< belief situations the diagnosis expanded
  bool complete = true;                        ///< false: a limit of ExplainOptions cut the diagnosis short
  /// StopReason::seconds or ::bytes when max_seconds or max_bytes cut it short (complete is
  /// false then too); none when only max_beliefs did, or nothing.
  StopReason stopped_by = StopReason::none;
  double limit = 0;  ///< that limit: max_seconds, or max_bytes as bytes
  /// Nothing to explain: the value is the best conceivable.
  [[nodiscard]] bool silent() const { return initial.empty() && !dead_end && goals.empty(); }
};

struct ExplainOptions {
  /// At most this many belief situations are re-expanded (and as many for the constraint-free
  /// reachability check of lost goals); beyond them the robot is assumed to escape.
  std::size_t max_beliefs = 20000;
  /// Wall-clock seconds the whole diagnosis may take. A re-expansion costs what the search paid
  /// for that belief, so after a search that ran out of time the diagnosis could take as long
  /// again or longer; past the limit it stops as at max_beliefs.
  double max_seconds = std::numeric_limits<double>::infinity();
  /// Bytes the diagnosis may add to what the search holds (its re-expansions grow the search's
  /// space; its own graph and the goal checks' spaces count too), measured as the search's are.
  std::size_t max_bytes = std::numeric_limits<std::size_t>::max();
};

/// The diagnosis' options under a search's budget: what is left of its time after
/// `spent_seconds` and of its memory after `spent_bytes`, but at least a tenth of each, so that
/// a search that spent it all is still explained (the command then ends within about 1.1 times
/// its budgets); no time limit without a time budget.
[[nodiscard]] ExplainOptions explain_within(const Termination& budget, double spent_seconds, std::size_t spent_bytes);

/// The diagnosis of a solved search (see the top of this file); silent() when the root's value is
/// the best conceivable. Not const: it re-expands belief situations in the search's space.
[[nodiscard]] Explanation explain(Search& search, const ExplainOptions& options = {});

/// The short reason, a line per cause (`the initial situation violates ...`); empty when silent.
[[nodiscard]] std::vector<std::string> explanation_summary(const Explanation& e);
/// The longer detail: per cause, per agenda, per dead end every action's reason and the branch.
[[nodiscard]] std::string explanation_detail(const Explanation& e);
/// The diagnosis as JSON (docs/policy.schema.json, "explanation"): null when silent.
[[nodiscard]] nlohmann::json explanation_json(const Explanation& e);

}  // namespace cohabit::planner
