#include "executor/scenario_reach.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <unordered_map>
#include <vector>

#include "planner/space.h"

namespace cohabit::executor {

namespace {

using planner::BeliefId;
using planner::ExpandStatus;
using planner::Time;

/// One belief situation of the AND-OR search: each option is an admissible robot action, its
/// successors (one per observation sequence) all of which must be solved for it to count.
struct Node {
  BeliefId belief;
  std::size_t completed = 0;  ///< human actions over in every situation of the belief
  Time rt = 0;
  bool solved = false;
  std::vector<std::vector<std::size_t>> options;
  std::vector<std::size_t> parents;
};

class Reach {
 public:
  explicit Reach(std::vector<Node>& nodes) : nodes_(nodes) {}

  /// Marks `i` solved and every ancestor that some option now solves (a worklist: the depth of
  /// the graph is the input's).
  void solve(std::size_t i) {
    std::vector<std::size_t> todo{i};
    while (!todo.empty()) {
      const std::size_t j = todo.back();
      todo.pop_back();
      if (nodes_[j].solved) continue;
      nodes_[j].solved = true;
      for (const std::size_t p : nodes_[j].parents)
        if (!nodes_[p].solved && any_option_solved(p)) todo.push_back(p);
    }
  }

  [[nodiscard]] bool option_solved(const std::vector<std::size_t>& kids) const {
    return std::all_of(kids.begin(), kids.end(), [&](std::size_t k) { return nodes_[k].solved; });
  }

  [[nodiscard]] bool any_option_solved(std::size_t i) const {
    return std::any_of(nodes_[i].options.begin(), nodes_[i].options.end(),
                       [&](const std::vector<std::size_t>& kids) { return option_solved(kids); });
  }

 private:
  std::vector<Node>& nodes_;
};

}  // namespace

namespace {

/// The search for agenda `ag` alone: safe, cornered (survived left 0), initial_violation or undecided.
AgendaReach search(const planner::Problem& problem, const planner::Agenda& ag, std::size_t max_beliefs) {
  AgendaReach out;
  out.agenda = ag.name;
  out.actions = ag.actions.size();

  // The agenda alone, certain; one more robot action, standing still until the agenda's end.
  planner::Problem p = problem;
  p.agendas = {ag};
  p.agendas.front().probability = 1.0;
  const std::int64_t end = static_cast<std::int64_t>(ag.start_or(problem.human_time)) + ag.duration(problem.human_actions);
  const std::int64_t stay = std::clamp<std::int64_t>(end - problem.robot_time + 1, 1, planner::kMaxMinutes);
  planner::Action still;
  still.name = "(stand still)";
  still.duration = static_cast<Time>(stay);
  still.cost = p.pool.constant(0);
  still.outcomes.emplace_back();
  const auto still_index = static_cast<std::int32_t>(p.robot_actions.size());
  p.robot_actions.push_back(std::move(still));
  // Standing still is allowed past the horizon (the robot stays where it stopped); the problem's
  // own actions keep the problem's horizon, checked below.
  p.horizon = std::numeric_limits<Time>::max();

  planner::SpaceOptions options;
  options.use_control = false;
  planner::Space space(p, options);
  std::string why;
  const BeliefId b0 = space.initial_belief(&why);
  if (!why.empty()) {
    out.verdict = AgendaReach::Verdict::initial_violation;
    out.why = why;
    out.beliefs = space.belief_count();
    return out;
  }

  std::vector<Node> nodes;
  std::unordered_map<std::int32_t, std::size_t> index;
  std::deque<std::size_t> frontier;
  const auto node_of = [&](BeliefId b) {
    const auto [it, fresh] = index.emplace(b.value(), nodes.size());
    if (fresh) {
      Node n;
      n.belief = b;
      n.rt = space.robot_time(b);
      std::size_t left = 0;
      for (const planner::Weighted& w : space.belief(b))
        left = std::max(left, space.remaining(space.situation(w.situation).rest).size());
      n.completed = out.actions - std::min(left, out.actions);
      nodes.push_back(std::move(n));
      frontier.push_back(it->second);
    }
    return it->second;
  };
  Reach reach(nodes);
  node_of(b0);
  bool budget = false;
  std::size_t expansions = 0;  // a problem of many robot actions runs out here before the beliefs
  while (!frontier.empty() && !nodes.front().solved) {
    if (space.belief_count() > max_beliefs || expansions > kMaxReachExpansions) {
      budget = true;
      break;
    }
    const std::size_t i = frontier.front();
    frontier.pop_front();
    if (nodes[i].solved) continue;
    const BeliefId b = nodes[i].belief;
    const Time rt = nodes[i].rt;
    bool safe = nodes[i].completed == out.actions;
    if (!safe && static_cast<std::int64_t>(rt) + stay <= planner::kMaxTimeValue) {
      ++expansions;
      safe = space.expand(b, still_index).status == ExpandStatus::Ok;
    }
    if (safe) {
      reach.solve(i);
      continue;
    }
    if (rt >= problem.horizon) continue;
    for (std::int32_t a = 0; a < still_index; ++a) {
      ++expansions;
      const planner::Expansion e = space.expand(b, a);
      if (e.status != ExpandStatus::Ok) continue;
      std::vector<std::size_t> kids;
      for (const planner::Edge& edge : e.edges) kids.push_back(node_of(edge.target));
      for (const std::size_t k : kids) nodes[k].parents.push_back(i);
      const bool solved = reach.option_solved(kids);
      nodes[i].options.push_back(std::move(kids));
      if (solved) {
        reach.solve(i);
        break;
      }
    }
  }
  out.beliefs = space.belief_count();
  if (nodes.front().solved) {
    out.verdict = AgendaReach::Verdict::safe;
  } else if (budget) {
    out.verdict = AgendaReach::Verdict::undecided;
  } else {
    out.verdict = AgendaReach::Verdict::cornered;
  }
  return out;
}

}  // namespace

AgendaReach agenda_reach(const planner::Problem& problem, std::size_t agenda, std::size_t max_beliefs) {
  const planner::Agenda& ag = problem.agendas.at(agenda);
  AgendaReach out = search(problem, ag, max_beliefs);
  if (out.verdict != AgendaReach::Verdict::cornered) return out;
  // How far can the robot get? The agenda cut after its first k actions (the human then stays as
  // she is) is safe for k = 0 (the initial state holds) and not for the whole; a strategy for a
  // longer cut is one for a shorter, so the last safe cut is found by bisection.
  std::size_t lo = 0;
  std::size_t hi = ag.actions.size();  // lo safe, hi cornered
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    planner::Agenda cut = ag;
    cut.actions.resize(mid);
    const AgendaReach r = search(problem, cut, max_beliefs);
    out.beliefs += r.beliefs;
    if (r.verdict == AgendaReach::Verdict::safe) lo = mid;
    else if (r.verdict == AgendaReach::Verdict::cornered) hi = mid;
    else break;  // undecided: keep what is known
  }
  out.survived = lo;
  return out;
}

}  // namespace cohabit::executor
