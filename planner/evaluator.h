// An independent checker of the policies the planner writes.
//
// check_policy() reads the JSON of planner/policy.h's policy_json() and re-derives everything from
// the grounded Problem alone, with the reference semantics of planner/reference.h (no Space, no
// Search): starting from b0 it recomputes the belief situation of every node from its parent's
// belief and action, and checks that
//   - the node's stated belief is the recomputed one (states, rt, ht, remaining agendas,
//     probabilities within kCheckEps; and, when some human duration has several points, the drawn
//     duration `d` of every situation, which the JSON must then give: docs/planner.md D2) and its
//     time is the robot's time there. When the problem declares humans (D5) a situation gives,
//     instead of `ht`, `d` and `agenda`, the list `humans: [{name, ht, d, agenda}]`, one entry per
//     human in declaration order, each with its `d` whatever the durations; every field of every
//     entry is compared, and a situation without the list, or an entry without `d`, is reported;
//   - a non-terminal node's action is a robot action, starts before the horizon, has its
//     precondition in every situation, violates no interaction constraint in any outcome and, with
//     search control on, is not pruned by it;
//   - its edges are exactly the recomputed observation sequences, with their probabilities (none
//     missing, none extra), and terminal nodes (`success` / `failure`) have none;
//   - when some robot duration has several points (docs/planner.md D3), the successors are
//     grouped by (observation sequence, end time) instead, and an edge's end time is its target
//     node's `time`. The robot knows when its own action ended, so two successors seen alike but
//     ending at different minutes are different beliefs, and a policy that merged them, or sent
//     one to a node of the wrong time, would act on a belief that mixes robot times. The JSON
//     format is unchanged by this: with one point per robot action every successor ends at the
//     same minute, so the grouping and every report are those of the fixed model;
//   - with several robots (docs/planner.md D6, "Outputs for several robots") a node's `choice`,
//     a list of {robot, action} with one entry per idle robot in declaration order (action `stop`
//     or one of that robot's actions), is its joint choice, and its `action` must be that choice
//     written out (`move(vac,r1) + stop(table)`); every situation has `robots: [{name, state,
//     action, start, end}]` (action, start and end only for a busy robot), compared like the
//     rest of the belief, its form checked entry by entry; every started action has its
//     precondition everywhere and starts before the horizon; the successors are grouped by
//     (observation sequence, t', robots ending), an edge's `ended` naming those robots and its
//     target's `time` being t'; a terminal node (`success` / `failure`) only where no robot is
//     busy, and an all-stop choice with no robot busy is the terminal one (it must be written
//     so); a node is compared with stopping only where it could stop (no robot busy);
//   - the values and costs, recomputed bottom-up (Bellman backup of the policy's own choices), are
//     the stated ones, no node that acts is worth less than stopping there, and every node is
//     reachable from the root.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/policy.h"
#include "planner/problem.h"

namespace cohabit::planner {

/// Tolerance of every comparison of probabilities, values and costs.
inline constexpr double kCheckEps = 1e-9;

/// What check_policy() found.
struct PolicyCheck {
  bool ok = true;                     ///< no problem found
  std::vector<std::string> problems;  ///< readable, one per problem (at most kMaxProblems)
  double value = 0;                   ///< the root's value, recomputed
  double cost = 0;                    ///< the root's expected cost, recomputed
  std::size_t visits = 0;             ///< (node, belief) pairs checked
  static constexpr std::size_t kMaxProblems = 200;
};

/// Checks policy JSON (as policy_json() writes it) against `problem`; `use_control` says whether
/// the planner applied the problem's search-control formulas.
PolicyCheck check_policy(const Problem& problem, const nlohmann::json& policy, bool use_control);

/// Checks a policy extracted from `search`, through its JSON.
PolicyCheck check_policy(const Policy& policy, const Search& search);

}  // namespace cohabit::planner
