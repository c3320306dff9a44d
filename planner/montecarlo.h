// Monte Carlo execution of a policy, as a check of its value by sampling.
//
// simulate_policy() plays a policy (the JSON of policy_json()) against sampled true situations:
// each run draws an initial state, an agenda (with several humans, docs/planner.md D5, one
// agenda combination, joint or the product of each human's) and the duration of each human's
// first action from b0, then repeatedly takes the current node's action in the true situation
// (its own duration drawn from its distribution, D3, probabilistic outcomes sampled, the humans'
// actions completing in the order of their ends, a tie to the human declared first and before
// the robot, and the duration of each human action that starts drawn from its distribution, D2),
// computes the observation sequence that actually occurs (the completed human actions' in
// completion order, then the robot's) and follows the edge marked with it, until a terminal node.
// The run's success is the success degree of its final true situation (the sum of the weights of
// the goals holding there; 0 when the agenda requirement fails, for any human, or a constraint's
// obligation is still pending), its cost the sum of the costs of the actions taken. The policy's
// beliefs are not read, so its JSON for several humans is executed as any other.
//
// When some robot duration has several points, the edge followed must also end when the drawn
// duration did (its target's `time`): the robot knows when its own action ended, and a policy may
// act differently on an early and a late end seen alike. A one-point duration draws no random
// number, so a seed gives the very runs it gave before robot durations could be uncertain.
// With several robots (docs/planner.md D6) each node's `choice` is the joint choice taken in the
// true situation (it must give every robot idle there an option, and no other robot one): the
// started actions' durations are drawn, the humans complete, the robots ending at the next node
// apply their drawn outcomes in declaration order, and the edge followed is the one with the
// observations that occur, the target's `time` at that node's and `ended` naming the robots that
// finished; a run's cost is the sum of every started action's cost. A terminal node met while a
// robot is busy is an error.
// Uses the reference semantics of planner/reference.h, not the planner's Space.
//
// The mean success is an unbiased estimate of the policy's value, except where a terminal belief
// mixes situations that may stop with situations that may not (an agenda requirement or a pending
// obligation failing in some of them only): the planner values such a belief 0 as a whole, while a
// run still scores the situation it ends in, so there the mean can only be higher.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "planner/problem.h"

namespace cohabit::planner {

/// What simulate_policy() measured.
struct MonteCarloResult {
  double mean_value = 0;    ///< mean success degree of the runs
  double value_stderr = 0;  ///< standard error of mean_value (sample standard deviation / sqrt(runs))
  double mean_cost = 0;     ///< mean cost of the runs
  double cost_stderr = 0;   ///< standard error of mean_cost
  int runs = 0;
};

/// Runs `policy` `runs` times against `problem` with a std::mt19937_64 seeded from `seed`.
/// Throws std::runtime_error when the policy cannot be executed: no edge matches the observations
/// that occur (and, with uncertain robot durations, the end time), a node or action is unknown,
/// or the action is not admissible in the true situation (precondition, horizon, an interaction
/// constraint), or, with several robots, the node's choice does not fit the robots' states.
MonteCarloResult simulate_policy(const Problem& problem, const nlohmann::json& policy, std::uint64_t seed, int runs);

}  // namespace cohabit::planner
