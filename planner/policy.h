// A policy: the graph of belief situations a solved search reaches by following its best actions,
// renumbered 0..n-1 from the root, with writers for the readable plan and JSON (pictures of it are
// drawn in app/policy_picture.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/search.h"

namespace cohabit::planner {

/// One successor of a policy node's action.
struct PolicyEdge {
  ObservationId obs;
  double probability;
  std::int32_t target;  ///< policy node id
  /// The human actions observed complete on this edge, one per human observation of `obs`, in
  /// order (Space::edge_observed_actions: of the situations on this edge only, `nap or relax`
  /// where different actions emit the same literals in them).
  /// Read off the space for people; branching never depends on it.
  std::vector<std::string> observed = {};
  /// The robot's time at the target: when the node's action ended (the same for every edge of a
  /// node unless the action's duration is uncertain, D3).
  Time end = 0;
  /// With several robots (D6): the robots whose actions ended at the target, in declaration order.
  std::vector<std::string> ended = {};
};

struct PolicyNode {
  std::int32_t id = 0;
  BeliefId belief{0};
  std::int32_t action = -1;  ///< robot action index; -1 = terminal
  double value = 0;
  double cost = 0;
  std::vector<PolicyEdge> edges;
  [[nodiscard]] bool terminal() const { return action < 0; }
  /// success (value > 0) or failure (value 0) for terminal nodes.
  [[nodiscard]] bool success() const { return value > kValueEps; }
};

struct Policy {
  std::vector<PolicyNode> nodes;  ///< nodes[0] is the root
  [[nodiscard]] const PolicyNode& root() const { return nodes.front(); }
};

/// With several robots (D6): the robots idle at `b`, whose actions ended there, by name.
std::vector<std::string> ended_robots(const Space& space, BeliefId b);

/// The policy a finished (or stopped) search implies. Not const: naming the observed actions of
/// an edge re-applies its action in the search's space (memo tables only).
Policy extract_policy(Search& search);

/// The conditional plan, indented like the paper's Figure 8: one action per line, a branch per
/// observation sequence where the plan branches (naming the human actions seen to end, `relax
/// ended`), `goto n` where branches join again.
std::string format_plan(const Policy& policy, const Space& space);
/// What format_plan() says of an empty policy: the start is a dead end (a robot under way, D6),
/// with the actions under way and their ends. One line, no newline.
std::string no_policy_text(const Space& space);

struct Explanation;

/// The JSON document described in docs/planner.md; with `explanation` (planner/explain.h) not
/// silent, its "explanation" member says why the value is below the best conceivable.
std::string policy_json(const Policy& policy, const Search& search, const Explanation* explanation = nullptr);

/// The name of a policy node's action: the robot action, `success` or `failure`.
std::string action_name(const PolicyNode& node, const Space& space);

}  // namespace cohabit::planner
