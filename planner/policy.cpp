#include "planner/policy.h"

#include "planner/explain.h"

#include <algorithm>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

namespace cohabit::planner {

std::vector<std::string> ended_robots(const Space& space, BeliefId b) {
  // The robots idle at a node are those whose actions ended there: an idle robot always chooses.
  std::vector<std::string> out;
  const Problem& p = space.problem();
  const std::vector<RobotPart> parts = space.robots(space.situation(space.belief(b).front().situation));
  for (std::size_t r = 0; r < parts.size(); ++r)
    if (parts[r].action == RobotPart::kIdle) out.push_back(p.objects[static_cast<std::size_t>(p.robots[r])]);
  return out;
}

Policy extract_policy(Search& search) {
  // Naming an edge's emitters re-applies its action (Space::edge_observed_actions), which only
  // touches the space's memo tables: the search's results are not changed by it.
  Space& space = search.space();
  Policy p;
  std::map<BeliefId, std::int32_t> ids;
  std::deque<BeliefId> queue;
  auto id_of = [&](BeliefId b) {
    auto it = ids.find(b);
    if (it != ids.end()) return it->second;
    const auto id = static_cast<std::int32_t>(p.nodes.size());
    ids.emplace(b, id);
    PolicyNode n;
    n.id = id;
    n.belief = b;
    p.nodes.push_back(n);
    queue.push_back(b);
    return id;
  };
  // A root with a robot under way and no admissible choice (D6) has no policy at all.
  if (search.node(search.root()).action == kDeadEnd) return p;
  id_of(search.root());
  while (!queue.empty()) {
    const BeliefId b = queue.front();
    queue.pop_front();
    const NodeInfo& info = search.node(b);
    const std::int32_t id = ids.at(b);
    std::vector<PolicyEdge> edges;
    for (const Edge& e : search.edges(b)) {
      const Time end = space.robot_time(e.target);
      edges.push_back({e.obs, e.probability, id_of(e.target), space.edge_observed_actions(b, info.action, e.obs, end), end,
                       ended_robots(space, e.target)});
    }
    PolicyNode& n = p.nodes[static_cast<std::size_t>(id)];
    n.action = info.action;
    n.value = info.value;
    n.cost = info.cost;
    n.edges = std::move(edges);
  }
  return p;
}

std::string action_name(const PolicyNode& node, const Space& space) {
  if (node.terminal()) return node.success() ? "success" : "failure";
  return space.action_text(node.action);
}

namespace {

std::string fixed(double v, int digits = 4) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

/// Something format_plan() still has to write: a line, or the chain of actions from a node.
struct Block {
  std::int32_t id = -1;  ///< the chain's first node, or -1 for a line
  int indent = 0;
  std::string line;
};

/// Queues one indented block per observation sequence of branch node `n`, in order.
void queue_branches(const Space& space, const PolicyNode& n, int indent, std::vector<Block>& todo) {
  const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
  // With an uncertain robot duration (D3) the branches also differ in when the action ended.
  const bool ends_differ = std::any_of(n.edges.begin(), n.edges.end(),
                                       [&](const PolicyEdge& e) { return e.end != n.edges.front().end; });
  for (auto e = n.edges.rbegin(); e != n.edges.rend(); ++e) {
    std::string seen;
    for (const std::string& who : e->observed) seen += (seen.empty() ? "; " : ", ") + who + " ended";
    std::string when = ends_differ ? ", ended at t=" + std::to_string(e->end) : "";
    // With several robots (D6) a branch also says whose actions ended.
    if (space.problem().several_robots()) {
      std::string who;
      for (const std::string& r : e->ended) who += (who.empty() ? "" : ", ") + r;
      when += ", ended: " + who;
    }
    todo.push_back({e->target, indent + 2, {}});
    todo.push_back({-1, 0, pad + "  if " + space.observation_text(e->obs) + when + "  (p=" + fixed(e->probability) + seen + "):\n"});
  }
}

/// Prints a chain of actions from `id`; at a branch, queues the blocks of its observation
/// sequences (a stack, not recursion: a policy may branch as often as it is deep).
void print_chain(const Policy& p, const Space& space, std::int32_t id, int indent, std::vector<bool>& printed,
                 std::string& out, std::vector<Block>& todo) {
  const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
  for (;;) {
    const PolicyNode& n = p.nodes[static_cast<std::size_t>(id)];
    if (printed[static_cast<std::size_t>(id)]) {
      out += pad + "goto " + std::to_string(id) + "\n";
      return;
    }
    printed[static_cast<std::size_t>(id)] = true;
    const Time rt = space.robot_time(n.belief);
    // A run of the same action along a single path prints as one line: `robot-wait x7`.
    std::int32_t last = id;
    int repeats = 1;
    while (!n.terminal() && p.nodes[static_cast<std::size_t>(last)].edges.size() == 1) {
      const std::int32_t nx = p.nodes[static_cast<std::size_t>(last)].edges[0].target;
      const PolicyNode& m = p.nodes[static_cast<std::size_t>(nx)];
      if (m.action != n.action || printed[static_cast<std::size_t>(nx)] || m.edges.size() != 1) break;
      printed[static_cast<std::size_t>(nx)] = true;
      last = nx;
      ++repeats;
    }
    std::string ids = std::to_string(id);
    std::string what = action_name(n, space);
    std::string when = "t=" + std::to_string(rt);
    if (repeats > 1) {
      ids += ".." + std::to_string(last);
      what += " x" + std::to_string(repeats);
      when += ".." + std::to_string(space.robot_time(p.nodes[static_cast<std::size_t>(last)].belief));
    }
    out += pad + ids + ": " + what + "  (" + when + ", value " + fixed(n.value) + ", cost " + fixed(n.cost) + ")\n";
    if (n.terminal()) return;
    const PolicyNode& tail = p.nodes[static_cast<std::size_t>(last)];
    if (tail.edges.size() == 1) {
      id = tail.edges[0].target;
      continue;
    }
    queue_branches(space, tail, indent, todo);
    return;
  }
}

}  // namespace

std::string no_policy_text(const Space& space) {
  // A robot under way leaves b0 no admissible joint choice (D6): there is nothing to follow.
  std::string busy;
  const Problem& prob = space.problem();
  for (const RobotUnderWay& u : prob.under_way)
    busy += (busy.empty() ? "" : ", ") + prob.robot_actions[static_cast<std::size_t>(u.action)].name + " (until t=" +
            std::to_string(u.end) + ")";
  return "no policy: at t=" + std::to_string(prob.robot_time) +
         " every joint choice breaks a constraint or leads to a dead end before the actions under way end: " + busy;
}

std::string format_plan(const Policy& policy, const Space& space) {
  if (policy.nodes.empty()) return no_policy_text(space) + "\n";
  std::string out;
  std::vector<bool> printed(policy.nodes.size(), false);
  std::vector<Block> todo{{0, 0, {}}};
  while (!todo.empty()) {
    Block b = std::move(todo.back());
    todo.pop_back();
    if (b.id < 0) out += b.line;
    else print_chain(policy, space, b.id, b.indent, printed, out, todo);
  }
  return out;
}

std::string policy_json(const Policy& policy, const Search& search, const Explanation* explanation) {
  using nlohmann::json;
  const Space& space = search.space();
  const Problem& prob = space.problem();
  json doc;
  doc["problem"] = prob.name;
  doc["status"] = to_string(search.status());
  // No policy (a robot under way leaves b0 no admissible choice, D6): root -1, no value or cost.
  doc["root"] = policy.nodes.empty() ? -1 : 0;
  doc["value"] = policy.nodes.empty() ? json() : json(policy.root().value);
  doc["cost"] = policy.nodes.empty() ? json() : json(policy.root().cost);
  doc["expanded"] = search.stats().expanded;
  // The drawn duration is written only when it can differ: fixed problems keep today's JSON.
  const bool show_d = has_uncertain_durations(prob.human_actions, prob.agendas);
  json nodes = json::array();
  for (const PolicyNode& n : policy.nodes) {
    json jn;
    jn["id"] = n.id;
    jn["action"] = action_name(n, space);
    if (prob.several_robots() && !n.terminal()) {
      // The joint choice (D6): every idle robot's option, in declaration order.
      json choice = json::array();
      const auto opts = space.choice(n.action);
      for (std::size_t r = 0; r < opts.size(); ++r)
        if (opts[r] != kChoiceNone)
          choice.push_back({{"robot", prob.objects[static_cast<std::size_t>(prob.robots[r])]},
                            {"action", opts[r] == kChoiceStop ? std::string("stop")
                                                              : prob.robot_actions[static_cast<std::size_t>(opts[r])].name}});
      jn["choice"] = choice;
    }
    jn["value"] = n.value;
    jn["cost"] = n.cost;
    jn["time"] = space.robot_time(n.belief);
    json belief = json::array();
    for (const Weighted& w : space.belief(n.belief)) {
      const Situation& s = space.situation(w.situation);
      json js;
      js["probability"] = w.probability;
      json vars = json::object();
      const auto values = space.state(s.state);
      for (std::size_t i = 0; i < prob.slots.size(); ++i) {
        const Range& r = prob.functions[prob.slots[i].function].range;
        if (r.kind == Range::Kind::Int) vars[prob.slots[i].name] = values[i];
        else if (r.kind == Range::Kind::Bool) vars[prob.slots[i].name] = values[i] != 0;
        else vars[prob.slots[i].name] = prob.objects[static_cast<std::size_t>(values[i])];
      }
      js["state"] = vars;
      js["rt"] = s.rt;
      auto agenda_of = [&](SuffixId rest) {
        json agenda = json::array();
        for (std::int32_t a : space.remaining(rest)) agenda.push_back(prob.human_actions[static_cast<std::size_t>(a)].name);
        return agenda;
      };
      if (prob.humans.empty()) {
        js["ht"] = s.ht;
        if (show_d) js["d"] = s.d;
        js["agenda"] = agenda_of(s.rest);
      } else {
        // Several humans (D5): one entry each, in declaration order.
        json humans = json::array();
        const std::vector<HumanPart> parts = space.humans(s);
        for (std::size_t h = 0; h < parts.size(); ++h)
          humans.push_back({{"name", prob.objects[static_cast<std::size_t>(prob.humans[h])]},
                            {"ht", parts[h].ht},
                            {"d", parts[h].d},
                            {"agenda", agenda_of(parts[h].rest)}});
        js["humans"] = humans;
      }
      if (prob.several_robots()) {
        // Several robots (D6): one entry each, in declaration order.
        json robots = json::array();
        const std::vector<RobotPart> parts = space.robots(s);
        for (std::size_t r = 0; r < parts.size(); ++r) {
          json jr{{"name", prob.objects[static_cast<std::size_t>(prob.robots[r])]}};
          jr["state"] = parts[r].busy() ? "busy" : parts[r].action == RobotPart::kStopped ? "stopped" : "idle";
          if (parts[r].busy()) {
            jr["action"] = prob.robot_actions[static_cast<std::size_t>(parts[r].action)].name;
            jr["start"] = parts[r].start;
            jr["end"] = parts[r].end;
          }
          robots.push_back(jr);
        }
        js["robots"] = robots;
      }
      belief.push_back(js);
    }
    jn["belief"] = belief;
    json edges = json::array();
    for (const PolicyEdge& e : n.edges) {
      json je;
      json seq = json::array();
      for (const Observation& o : space.observations(e.obs)) {
        json lits = json::array();
        for (const Literal& l : o)
          lits.push_back({{"variable", prob.slots[static_cast<std::size_t>(l.slot)].name},
                          {"value", prob.slot_value_name(l.slot, l.value)}});
        seq.push_back(lits);
      }
      je["observations"] = seq;
      je["observed"] = e.observed;
      if (prob.several_robots()) je["ended"] = e.ended;
      je["probability"] = e.probability;
      je["target"] = e.target;
      edges.push_back(je);
    }
    jn["edges"] = edges;
    nodes.push_back(jn);
  }
  doc["nodes"] = nodes;
  if (explanation && !explanation->silent()) doc["explanation"] = explanation_json(*explanation);
  return doc.dump(2) + "\n";
}

}  // namespace cohabit::planner
