#include "planner/montecarlo.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/reference.h"

namespace cohabit::planner {
namespace {

using nlohmann::json;

/// What picks a node's edge: the observation sequence and, when some robot duration has several
/// points, the end time, which is the target node's `time` (D3; 0 otherwise); with several robots
/// (D6) always the target's time and the robots ending there (the edge's `ended`).
using EdgeKey = RefEdgeKey;

/// A robot's entry in a node's joint choice (D6): not listed, `stop`, or an action.
inline constexpr std::int32_t kUnlisted = -2;

/// A policy node as the simulation needs it.
struct SimNode {
  std::int32_t action = -1;  ///< robot action index; -1 = terminal (one-robot model)
  bool terminal = false;
  std::string name;
  /// Several robots: per robot, the action the node's `choice` gives it, kRefStop or kUnlisted.
  std::vector<std::int32_t> choice;
  std::map<EdgeKey, int> edges;  ///< (observation sequence, end time, robots ending) -> target node id
};

/// A node's `choice` (D6) by robot: each listed robot's action or kRefStop, kUnlisted for the rest.
std::vector<std::int32_t> read_choice(const ReferenceModel& model, const std::map<std::string, std::int32_t>& actions,
                                      const json& list, int id) {
  const std::string where = "node " + std::to_string(id) + ": ";
  std::vector<std::int32_t> out(model.robot_count(), kUnlisted);
  for (const json& e : list) {
    const std::string robot = e.at("robot").get<std::string>(), name = e.at("action").get<std::string>();
    const std::int32_t r = model.robot_named(robot);
    if (r < 0) throw std::runtime_error(where + "'" + robot + "' in its choice is no robot");
    if (out[static_cast<std::size_t>(r)] != kUnlisted) throw std::runtime_error(where + "robot " + robot + " is listed twice");
    if (name == "stop") {
      out[static_cast<std::size_t>(r)] = kRefStop;
      continue;
    }
    const auto it = actions.find(name);
    if (it == actions.end()) throw std::runtime_error(where + "'" + name + "' is not a robot action");
    if (model.problem().robot_actions[static_cast<std::size_t>(it->second)].robot != r)
      throw std::runtime_error(where + "'" + name + "' is not an action of robot " + robot);
    out[static_cast<std::size_t>(r)] = it->second;
  }
  return out;
}

/// The policy's nodes; `with_end`: key edges by their target's time too (always with several
/// robots, and by the robots that ended as well).
std::map<int, SimNode> read_policy(const ReferenceModel& model, const json& policy, bool with_end) {
  const Problem& problem = model.problem();
  const bool several = problem.several_robots();
  std::map<std::string, std::int32_t> actions;
  for (std::size_t i = 0; i < problem.robot_actions.size(); ++i)
    actions.emplace(problem.robot_actions[i].name, static_cast<std::int32_t>(i));
  // An edge's end time is its target's time: read every node's first (fixed robot durations
  // need no time, and the JSON of those is read as it always was).
  std::map<int, Time> times;
  if (with_end || several)
    for (const json& n : policy.at("nodes")) times.emplace(n.at("id").get<int>(), n.at("time").get<Time>());
  std::map<int, SimNode> nodes;
  for (const json& n : policy.at("nodes")) {
    SimNode s;
    s.name = n.at("action").get<std::string>();
    s.terminal = s.name == "success" || s.name == "failure";
    const int id = n.at("id").get<int>();
    if (several) {
      if (!s.terminal) s.choice = read_choice(model, actions, n.at("choice"), id);
    } else if (!s.terminal) {
      auto it = actions.find(s.name);
      if (it == actions.end()) throw std::runtime_error("'" + s.name + "' is not a robot action");
      s.action = it->second;
    }
    for (const json& e : n.at("edges")) {
      const int target = e.at("target").get<int>();
      Time end = 0;
      if (with_end || several) {
        const auto t = times.find(target);
        if (t == times.end())
          throw std::runtime_error("node " + std::to_string(id) + ": an edge leads to node " + std::to_string(target) +
                                   ", which does not exist");
        end = t->second;
      }
      std::vector<std::int32_t> ended;
      if (several)
        for (const json& name : e.at("ended")) {
          const std::int32_t r = model.robot_named(name.get<std::string>());
          if (r < 0) throw std::runtime_error("node " + std::to_string(id) + ": an edge's \"ended\" names no robot");
          ended.push_back(r);
        }
      s.edges.emplace(EdgeKey{observation_key(e.at("observations")), end, std::move(ended)}, target);
    }
    nodes.emplace(id, std::move(s));
  }
  return nodes;
}

/// The joint choice node `n` makes in `truth` (D6): its `choice` must list exactly the robots
/// idle there.
RefChoice joint_choice(const ReferenceModel& model, const SimNode& n, const RefSituation& truth, const std::string& where) {
  RefChoice c(model.robot_count(), kRefStop);
  for (std::size_t r = 0; r < model.robot_count(); ++r) {
    const bool idle = truth.robots.at(r).state == RefRobotState::Idle;
    if (idle && n.choice[r] == kUnlisted)
      throw std::runtime_error(where + ": the choice does not say what idle robot " + model.robot_name(r) + " does");
    if (!idle && n.choice[r] != kUnlisted)
      throw std::runtime_error(where + ": the choice gives robot " + model.robot_name(r) + ", which is not idle, an option");
    if (idle) c[r] = n.choice[r];
  }
  if (model.ends_policy(truth, c)) throw std::runtime_error(where + ": every robot stops and none is busy, but the node is not terminal");
  return c;
}

/// Index drawn with probability proportional to `weights`.
std::size_t draw(const std::vector<double>& weights, std::mt19937_64& rng) {
  double total = 0;
  for (double w : weights) total += w;
  double u = std::uniform_real_distribution<double>(0.0, total)(rng);
  std::size_t last = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0) continue;
    last = i;
    if (u < weights[i]) return i;
    u -= weights[i];
  }
  return last;
}

}  // namespace

MonteCarloResult simulate_policy(const Problem& problem, const nlohmann::json& policy, std::uint64_t seed, int runs) {
  const ReferenceModel model(problem, false);
  const bool with_end = has_uncertain_robot_durations(problem.robot_actions);
  std::map<int, SimNode> nodes;
  int root = 0;
  try {
    nodes = read_policy(model, policy, with_end);
    root = policy.at("root").get<int>();
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed policy JSON: ") + e.what());
  }
  const auto b0 = model.initial();
  if (b0.empty()) throw std::runtime_error("the problem has no initial situation");
  std::vector<double> weights;
  for (const auto& entry : b0) weights.push_back(entry.second);

  std::mt19937_64 rng(seed);
  // Welford's running mean and sum of squared deviations (exactly 0 for constant samples).
  struct Running {
    double mean = 0, m2 = 0;
    int n = 0;
    void add(double x) {
      ++n;
      const double d = x - mean;
      mean += d / n;
      m2 += d * (x - mean);
    }
    [[nodiscard]] double stderr_of_mean() const { return n < 2 ? 0.0 : std::sqrt(std::max(0.0, m2 / (n - 1)) / n); }
  } value, cost_stats;
  for (int run = 0; run < runs; ++run) {
    // b0 lists every (state, agenda, first duration) with its probability (with several humans,
    // D5: every agenda combination and every human's first duration): one draw picks them all.
    RefSituation truth = b0[draw(weights, rng)].first;
    int id = root;
    double cost = 0;
    for (;;) {
      auto it = nodes.find(id);
      if (it == nodes.end()) throw std::runtime_error("node " + std::to_string(id) + " does not exist");
      const SimNode& n = it->second;
      const std::string where = "node " + std::to_string(id) + " (" + n.name + ")";
      if (problem.several_robots()) {
        if (n.terminal) {
          if (model.busy(truth)) throw std::runtime_error(where + ": the policy ends while a robot is busy");
          break;
        }
        const RefChoice c = joint_choice(model, n, truth, where);
        if (ReferenceModel::starts_any(c) && truth.rt >= problem.horizon)
          throw std::runtime_error(where + ": starts at or after the horizon");
        if (!model.choice_applicable(truth, c))
          throw std::runtime_error(where + ": a precondition fails in " + problem.state_to_string(truth.state));
        cost += model.choice_cost(truth, c);
        // Samples the started actions' durations, the humans and the outcomes of the robots
        // ending at the next node.
        RefBranch b = model.choice_sample(truth, c, rng);
        if (b.violates) throw std::runtime_error(where + ": an interaction constraint is violated");
        EdgeKey key{model.key(b.observations), b.next.rt, b.ended};
        auto e = n.edges.find(key);
        if (e == n.edges.end()) {
          std::string ended;
          for (const std::int32_t r : b.ended) ended += " " + model.robot_name(static_cast<std::size_t>(r));
          throw std::runtime_error(where + ": no edge matches the observations " + observation_text(key.observations) +
                                   " at t=" + std::to_string(key.time) + " (ended:" + ended + ")");
        }
        truth = std::move(b.next);
        id = e->second;
        continue;
      }
      if (n.terminal) break;
      if (truth.rt >= problem.horizon) throw std::runtime_error(where + ": starts at or after the horizon");
      if (!model.applicable(truth, n.action))
        throw std::runtime_error(where + ": the precondition fails in " + problem.state_to_string(truth.state));
      cost += model.cost(truth, n.action);
      // Samples the robot's own duration, the outcomes and the durations of the human actions that
      // start during the action.
      RefBranch b = model.sample(truth, n.action, rng);
      if (b.violates) throw std::runtime_error(where + ": an interaction constraint is violated");
      const EdgeKey key{model.key(b.observations), with_end ? b.next.rt : 0, {}};
      auto e = n.edges.find(key);
      if (e == n.edges.end())
        throw std::runtime_error(where + ": no edge matches the observations " + observation_text(key.observations) +
                                 (with_end ? " ending at t=" + std::to_string(key.time) : std::string()));
      truth = std::move(b.next);
      id = e->second;
    }
    value.add(model.may_stop(truth) ? model.goal_weight(truth) : 0.0);
    cost_stats.add(cost);
  }
  MonteCarloResult r;
  r.runs = value.n;
  r.mean_value = value.mean;
  r.mean_cost = cost_stats.mean;
  r.value_stderr = value.stderr_of_mean();
  r.cost_stderr = cost_stats.stderr_of_mean();
  return r;
}

}  // namespace cohabit::planner
