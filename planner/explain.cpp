// The diagnosis of planner/explain.h: where a solved search's value is lost.
#include "planner/explain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_map>

#include "planner/explain_parts.h"

namespace cohabit::planner {
namespace {

using explain_parts::Step;

constexpr Time kNever = std::numeric_limits<Time>::max();
constexpr std::uint32_t kUnknown = std::numeric_limits<std::uint32_t>::max();

/// The belief situations below the best value reachable from the root by admissible actions,
/// each expanded once: what the dead-end analysis works on.
struct Graph {
  struct Child {
    std::uint32_t node;  ///< kUnknown: beyond the diagnosis' budget
    ObservationId obs;
  };
  struct Choice {
    std::int32_t action;
    std::vector<Child> children;
  };
  enum class Kind : std::uint8_t { Open, Blocked, Escape };
  struct Node {
    BeliefId belief;
    Time rt = 0;
    Kind kind = Kind::Open;
    std::vector<Choice> choices;      ///< the admissible actions (Open)
    std::vector<bool> agendas;        ///< Blocked: per agenda, whether its branch forbids an action
    std::uint32_t parent = kUnknown;  ///< the node it was first reached from, by `step`
    Step step;
  };
  std::vector<Node> nodes;
  bool complete = true;
  std::size_t expanded = 0;  ///< nodes taken from the queue (fewer than `nodes` once out of time)
};

/// Per agenda index, whether some robot action fails in a situation of that agenda's branch.
std::vector<bool> blocking_agendas(Space& space, BeliefId b) {
  const Problem& p = space.problem();
  std::vector<bool> out(p.agendas.size(), false);
  std::vector<Space::Branch> branches;
  std::vector<std::int32_t> actions;
  space.actions_at(b, actions);
  for (const Weighted& w : space.belief(b)) {
    const Situation s = space.situation(w.situation);
    bool fails = false;
    for (std::size_t k = 0; k < actions.size() && !fails; ++k) {
      const ExpandStatus st = space.transition(s, actions[k], branches);
      fails = st == ExpandStatus::Violates || st == ExpandStatus::Pruned;
    }
    if (!fails) continue;
    for (const std::string& name : explain_parts::agendas_of(space, s))
      for (std::size_t i = 0; i < p.agendas.size(); ++i)
        if (p.agendas[i].name == name) out[i] = true;
  }
  return out;
}

/// What the diagnosis may still spend (ExplainOptions): a deadline (none when max_seconds is not
/// finite) and bytes beyond what the search held when the diagnosis began. The first limit
/// reached is kept in `stopped`; memory is measured every 64 checks (Space::bytes() walks lists).
class Allowance {
 public:
  Allowance(const ExplainOptions& o, Search& search)
      : options_(o), search_(search), held_(search.space().bytes()) {
    if (std::isfinite(o.max_seconds))
      at_ = std::chrono::steady_clock::now() +
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(o.max_seconds));
  }
  /// Whether a limit is reached; `own()` gives the bytes the caller holds besides the search's
  /// tables (called only when memory is measured: it may walk lists too).
  template <class Own>
  [[nodiscard]] bool spent(const Own& own) {
    if (stopped != StopReason::none) return true;
    if (at_ && std::chrono::steady_clock::now() >= *at_) stopped = StopReason::seconds;
    else if ((checks_++ & 63) == 0) {
      const std::size_t now = search_.space().bytes();
      if (now - std::min(held_, now) + own() >= options_.max_bytes) stopped = StopReason::bytes;
    }
    return stopped != StopReason::none;
  }
  StopReason stopped = StopReason::none;

 private:
  const ExplainOptions& options_;
  Search& search_;
  std::size_t held_;
  std::uint32_t checks_ = 0;
  std::optional<std::chrono::steady_clock::time_point> at_;
};

Graph explore(Search& search, double best, std::size_t cap, Allowance& allowance) {
  Space& space = search.space();
  const Problem& p = space.problem();
  Graph g;
  std::unordered_map<std::uint32_t, std::uint32_t> index;
  std::deque<std::uint32_t> queue;
  const auto add = [&](BeliefId b, std::uint32_t parent, Step step) -> std::uint32_t {
    if (const auto it = index.find(b.value()); it != index.end()) return it->second;
    if (g.nodes.size() >= cap) {
      g.complete = false;
      return kUnknown;
    }
    const auto n = static_cast<std::uint32_t>(g.nodes.size());
    g.nodes.push_back({b, space.robot_time(b), Graph::Kind::Open, {}, {}, parent, step});
    index.emplace(b.value(), n);
    queue.push_back(n);
    return n;
  };
  add(search.root(), kUnknown, {});
  std::vector<std::int32_t> actions;
  std::size_t children = 0;
  while (!queue.empty()) {
    // The graph's own memory, roughly: its nodes, their children, the index and the queue.
    if (allowance.spent([&] { return g.nodes.size() * (sizeof(Graph::Node) + 48) + children * sizeof(Graph::Child); })) {
      // Out of time or memory: what is still queued is taken as the robot's escape, as beyond the cap.
      for (const std::uint32_t open : queue) g.nodes[open].kind = Graph::Kind::Escape;
      g.complete = false;
      break;
    }
    const std::uint32_t n = queue.front();
    queue.pop_front();
    ++g.expanded;
    const BeliefId b = g.nodes[n].belief;
    // Where the search found the best value, or the horizon ends the robot's actions, the robot
    // is not stuck: no dead end lies there.
    if ((search.solved(b) && search.node(b).value >= best - kValueEps) || g.nodes[n].rt >= p.horizon) {
      g.nodes[n].kind = Graph::Kind::Escape;
      continue;
    }
    std::vector<Graph::Choice> choices;
    space.actions_at(b, actions);
    for (const std::int32_t a : actions) {
      Expansion ex = space.expand(b, a);
      if (ex.status != ExpandStatus::Ok) continue;
      Graph::Choice c{a, {}};
      for (const Edge& e : ex.edges) c.children.push_back({add(e.target, n, {a, e.obs, g.nodes[n].rt}), e.obs});
      children += c.children.size();
      choices.push_back(std::move(c));
    }
    if (choices.empty()) {
      g.nodes[n].kind = Graph::Kind::Blocked;
      g.nodes[n].agendas = blocking_agendas(space, b);
    }
    g.nodes[n].choices = std::move(choices);
  }
  return g;
}

/// The latest minute by which the robot, escaping as long as it can while every branch goes
/// against it, reaches a dead end that `counts` (kNever: it can avoid them), and the branch to it.
struct Forced {
  Time minute = kNever;
  std::vector<Step> path;
  std::uint32_t end = kUnknown;
};

/// The earliest dead end in which agenda `a`'s branch forbids some action, among those the graph
/// reaches by any robot choices, and the branch the exploration first reached it by.
Forced first_dead_end(const Graph& g, std::size_t a) {
  Forced f;
  for (std::uint32_t i = 0; i < g.nodes.size(); ++i) {
    const Graph::Node& n = g.nodes[i];
    if (n.kind == Graph::Kind::Blocked && n.agendas[a] && n.rt < f.minute) {
      f.minute = n.rt;
      f.end = i;
    }
  }
  for (std::uint32_t at = f.end; at != kUnknown && g.nodes[at].parent != kUnknown; at = g.nodes[at].parent)
    f.path.push_back(g.nodes[at].step);
  std::reverse(f.path.begin(), f.path.end());
  return f;
}

template <class Counts>
Forced forced_dead_end(const Graph& g, const Counts& counts) {
  const std::size_t n = g.nodes.size();
  std::vector<Time> when(n, kNever);
  std::vector<std::int32_t> choice(n, -1);
  std::vector<std::int32_t> child(n, -1);
  // Every action takes positive time: children come later, so reverse time order is bottom-up.
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return g.nodes[a].rt > g.nodes[b].rt; });
  for (const std::uint32_t i : order) {
    const Graph::Node& node = g.nodes[i];
    if (node.kind == Graph::Kind::Blocked) {
      if (counts(node)) when[i] = node.rt;
      continue;
    }
    if (node.kind != Graph::Kind::Open) continue;
    Time best = std::numeric_limits<Time>::min();
    for (std::size_t c = 0; c < node.choices.size() && best != kNever; ++c) {
      Time worst = kNever;
      std::int32_t worst_child = -1;
      for (std::size_t k = 0; k < node.choices[c].children.size(); ++k) {
        const std::uint32_t target = node.choices[c].children[k].node;
        const Time t = target == kUnknown ? kNever : when[target];
        if (t < worst) {
          worst = t;
          worst_child = static_cast<std::int32_t>(k);
        }
      }
      if (worst > best) {
        best = worst;
        choice[i] = static_cast<std::int32_t>(c);
        child[i] = worst_child;
      }
    }
    when[i] = best;
  }
  Forced f;
  if (n == 0 || when[0] == kNever) return f;
  f.minute = when[0];
  std::uint32_t at = 0;
  while (g.nodes[at].kind == Graph::Kind::Open) {
    const Graph::Choice& c = g.nodes[at].choices[static_cast<std::size_t>(choice[at])];
    const Graph::Child& k = c.children[static_cast<std::size_t>(child[at])];
    f.path.push_back({c.action, k.obs, g.nodes[at].rt});
    at = k.node;
  }
  f.end = at;
  return f;
}

/// Whether goal `goal` holds in some situation of some belief situation reachable from the root of
/// `space` by admissible actions (at most `cap` of them expanded); nullopt when the cap or the
/// allowance cut it short.
std::optional<bool> goal_reachable(Space& space, const Goal& goal, std::size_t cap, Allowance& allowance) {
  const Problem& p = space.problem();
  std::unordered_map<std::uint32_t, bool> seen;
  std::deque<BeliefId> queue{space.initial_belief()};
  seen.emplace(queue.front().value(), true);
  bool cut = false;
  std::vector<std::int32_t> actions;
  while (!queue.empty()) {
    if (allowance.spent([&] { return space.bytes() + seen.size() * 40 + queue.size() * sizeof(BeliefId); })) return std::nullopt;
    const BeliefId b = queue.front();
    queue.pop_front();
    for (const Weighted& w : space.belief(b))
      if (p.pool.holds(goal.formula, space.state(space.situation(w.situation).state), space.robot_time(b), p)) return true;
    space.actions_at(b, actions);
    for (const std::int32_t a : actions) {
      const Expansion ex = space.expand(b, a);
      if (ex.status != ExpandStatus::Ok) continue;
      for (const Edge& e : ex.edges) {
        if (seen.size() >= cap) {
          cut = true;
          continue;
        }
        if (seen.emplace(e.target.value(), true).second) queue.push_back(e.target);
      }
    }
  }
  if (cut) return std::nullopt;
  return false;
}

/// The goals the policy leaves false where it ends, weighted by the probability of those ends.
std::vector<LostGoal> lost_goals(Search& search) {
  Space& space = search.space();
  const Problem& p = space.problem();
  std::vector<LostGoal> out(p.goals.size());
  for (std::size_t g = 0; g < p.goals.size(); ++g) out[g].goal = p.goals[g].name;
  // Each node's probability, collected before it is visited: edges go forward in robot time.
  using Item = std::pair<Time, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::unordered_map<std::uint32_t, double> mass;
  mass[search.root().value()] = 1.0;
  queue.push({space.robot_time(search.root()), search.root().value()});
  while (!queue.empty()) {
    const BeliefId b{static_cast<std::int32_t>(queue.top().second)};
    queue.pop();
    const double pb = mass[b.value()];
    if (!search.solved(b)) continue;
    if (search.node(b).action >= 0) {
      for (const Edge& e : search.edges(b)) {
        const auto [it, fresh] = mass.emplace(e.target.value(), 0.0);
        it->second += pb * e.probability;
        if (fresh) queue.push({space.robot_time(e.target), e.target.value()});
      }
      continue;
    }
    for (std::size_t g = 0; g < p.goals.size(); ++g)
      for (const Weighted& w : space.belief(b))
        if (!p.pool.holds(p.goals[g].formula, space.state(space.situation(w.situation).state), space.robot_time(b), p))
          out[g].lost += pb * w.probability * p.goals[g].weight;
  }
  std::erase_if(out, [](const LostGoal& g) { return g.lost <= kValueEps; });
  return out;
}

}  // namespace

std::vector<std::string> DeadEnd::agendas() const {
  std::vector<std::pair<std::string, int>> count;
  for (const ActionBlock& a : actions) {
    std::vector<std::string> names = a.agendas;
    for (const Breach& b : a.breaches) names.insert(names.end(), b.agendas.begin(), b.agendas.end());
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const std::string& n : names) {
      auto it = std::find_if(count.begin(), count.end(), [&](const auto& c) { return c.first == n; });
      if (it == count.end()) count.emplace_back(n, 1);
      else ++it->second;
    }
  }
  std::stable_sort(count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> out;
  for (const auto& c : count) out.push_back(c.first);
  return out;
}

ExplainOptions explain_within(const Termination& budget, double spent_seconds, std::size_t spent_bytes) {
  ExplainOptions o;
  if (std::isfinite(budget.max_seconds)) o.max_seconds = std::max(budget.max_seconds - spent_seconds, budget.max_seconds / 10);
  const std::size_t left = budget.max_bytes > spent_bytes ? budget.max_bytes - spent_bytes : 0;
  o.max_bytes = std::max(left, budget.max_bytes / 10);
  return o;
}

Explanation explain(Search& search, const ExplainOptions& options) {
  Space& space = search.space();
  const Problem& p = space.problem();
  Explanation e;
  for (const Goal& g : p.goals) e.best += g.weight;
  e.value = search.node(search.root()).value;
  e.horizon = p.horizon;
  if (e.value >= e.best - kValueEps) return e;

  e.initial = explain_parts::initial_breaches(space, search.root());
  if (!e.initial.empty()) return e;  // every action starts from a forbidden situation: nothing else is reached

  Allowance allowance(options, search);
  const auto note_stop = [&] {
    e.stopped_by = allowance.stopped;
    if (allowance.stopped == StopReason::seconds) e.limit = options.max_seconds;
    if (allowance.stopped == StopReason::bytes) e.limit = static_cast<double>(options.max_bytes);
  };
  const Graph g = explore(search, e.best, options.max_beliefs, allowance);
  // Cut short by the allowance, the nodes still queued were reached but never looked at.
  e.examined = allowance.stopped != StopReason::none ? g.expanded : g.nodes.size();
  e.complete = g.complete;
  note_stop();
  const Forced all = forced_dead_end(g, [](const Graph::Node&) { return true; });
  if (all.end != kUnknown) {
    e.dead_end = explain_parts::describe_dead_end(search, g.nodes[all.end].belief, all.path);
    for (std::size_t a = 0; a < p.agendas.size(); ++a) {
      const Forced mine = first_dead_end(g, a);
      if (mine.end == kUnknown) continue;
      e.per_agenda.emplace_back(p.agendas[a].name,
                                explain_parts::describe_dead_end(search, g.nodes[mine.end].belief, mine.path));
    }
    return e;
  }

  e.goals = lost_goals(search);
  // The reachability checks below are skipped once the allowance is spent: each lost goal keeps
  // the default reason (the plan gives it up), which is what it is when nothing more is known.
  for (LostGoal& lost : e.goals) {
    if (allowance.stopped != StopReason::none) {
      e.complete = false;
      break;
    }
    const Goal& goal = *std::find_if(p.goals.begin(), p.goals.end(), [&](const Goal& x) { return x.name == lost.goal; });
    SpaceOptions with{search.options().use_control, !search.options().conformant, std::nullopt};
    Space constrained(p, with);
    const std::optional<bool> reachable = goal_reachable(constrained, goal, options.max_beliefs, allowance);
    note_stop();
    if (!reachable) {
      e.complete = false;
      continue;
    }
    if (*reachable) continue;  // reachable: the plan gives it up for something worth more
    SpaceOptions free{search.options().use_control, !search.options().conformant, FormulaPool::kTrue};
    Space unconstrained(p, free);
    const std::optional<bool> without = goal_reachable(unconstrained, goal, options.max_beliefs, allowance);
    note_stop();
    if (!without) e.complete = false;
    lost.why = without.value_or(false) ? LostGoal::Why::Constraints : LostGoal::Why::Horizon;
  }
  return e;
}

}  // namespace cohabit::planner
