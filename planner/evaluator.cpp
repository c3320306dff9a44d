#include "planner/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "planner/evaluator_robots.h"
#include "planner/reference.h"

namespace cohabit::planner {
namespace {

using nlohmann::json;
/// A belief situation: situations sorted, each once, with their probabilities.
using Belief = std::vector<std::pair<RefSituation, double>>;
/// What tells a node's successors apart: the observation sequence and, when some robot duration
/// has several points, the robot's time at the successor (D3; 0 otherwise); with several robots
/// (D6) always the next node's time t' and the robots ending there.
using EdgeKey = RefEdgeKey;

Belief canonical(std::vector<std::pair<RefSituation, double>> entries) { return canonical_belief(std::move(entries)); }

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

bool differ(double a, double b) { return !(std::fabs(a - b) <= kCheckEps); }

class Checker {
 public:
  Checker(const Problem& problem, const json& doc, bool use_control, PolicyCheck& out)
      : problem_(problem),
        doc_(doc),
        model_(problem, use_control),
        use_control_(use_control),
        out_(out),
        with_humans_(!problem.humans.empty()),
        several_(problem.several_robots()),
        with_d_(has_uncertain_durations(problem.human_actions, problem.agendas)),
        with_end_(has_uncertain_robot_durations(problem.robot_actions)) {}

  void run() {
    for (std::size_t i = 0; i < problem_.robot_actions.size(); ++i)
      actions_.emplace(problem_.robot_actions[i].name, static_cast<std::int32_t>(i));
    if (doc_.contains("problem") && doc_.at("problem").get<std::string>() != problem_.name)
      report("the policy is for problem '" + doc_.at("problem").get<std::string>() + "', not '" + problem_.name + "'");
    for (const json& n : doc_.at("nodes")) {
      const int id = n.at("id").get<int>();
      if (!nodes_.emplace(id, &n).second) report("node id " + std::to_string(id) + " appears twice");
    }
    const int root = doc_.at("root").get<int>();
    if (root == -1 && nodes_.empty()) {
      // No policy: right only where b0 is a dead end, which the reference's own brute force
      // decides (only a robot under way at the start can make it one).
      out_.value = -std::numeric_limits<double>::infinity();
      if (problem_.under_way.empty()) {
        report("the policy is empty, but with every robot idle at the start b0's terminal stop is open");
        return;
      }
      try {
        ReferenceSolver solver(problem_, use_control_);
        if (solver.solve_root()) report("the policy is empty, but b0 has a value (it is no dead end)");
      } catch (const std::runtime_error& e) {
        report(std::string("the policy is empty and b0 too large to check it is a dead end: ") + e.what());
      }
      return;
    }
    if (!nodes_.count(root)) {
      report("the root node " + std::to_string(root) + " does not exist");
      return;
    }
    const Belief b0 = canonical(model_.initial());
    if (b0.empty()) {
      report("the problem has no initial situation");
      return;
    }
    const auto [value, cost] = visit(root, b0, 0);
    out_.value = value;
    out_.cost = cost;
    const json& r = *nodes_.at(root);
    if (differ(doc_.at("value").get<double>(), r.at("value").get<double>()) ||
        differ(doc_.at("cost").get<double>(), r.at("cost").get<double>()))
      report("the policy's value/cost " + num(doc_.at("value").get<double>()) + "/" + num(doc_.at("cost").get<double>()) +
             " are not its root's " + num(r.at("value").get<double>()) + "/" + num(r.at("cost").get<double>()));
    for (const auto& [id, n] : nodes_)
      if (!reached_.count(id)) report("node " + std::to_string(id) + " is not reachable from the root");
  }

  void report(std::string what) {
    out_.ok = false;
    if (out_.problems.size() < PolicyCheck::kMaxProblems) out_.problems.push_back(std::move(what));
  }

 private:
  std::string names(const std::vector<std::int32_t>& agenda) const {
    std::string out;
    for (std::int32_t a : agenda) {
      if (!out.empty()) out += ' ';
      out += problem_.human_actions[static_cast<std::size_t>(a)].name;
    }
    return out;
  }

  std::string human_name(std::size_t h) const {
    return problem_.objects.at(static_cast<std::size_t>(problem_.humans.at(h)));
  }

  std::string describe(const RefSituation& s) const {
    std::string out = "{";
    out += problem_.state_to_string(s.state);
    out += " rt=" + std::to_string(s.rt);
    out += evaluator_robots_text(model_, s);
    if (with_humans_) {
      // Several humans (D5): each one's clock, drawn duration and remaining agenda.
      for (std::size_t h = 0; h < s.human_count(); ++h)
        out += " " + human_name(h) + ":{ht=" + std::to_string(s.ht_of(h)) + " d=" + std::to_string(s.d_of(h)) +
               " agenda=[" + names(s.agenda_of(h)) + "]}";
      return out + "}";
    }
    out += " ht=" + std::to_string(s.ht);
    if (with_d_) out += " d=" + std::to_string(s.d);
    out += " agenda=[" + names(s.agenda) + "]}";
    return out;
  }

  static json agenda_json(const Problem& problem, const std::vector<std::int32_t>& agenda) {
    json out = json::array();
    for (std::int32_t a : agenda) out.push_back(problem.human_actions[static_cast<std::size_t>(a)].name);
    return out;
  }

  /// The part of a situation policy JSON shows, as a canonical string: the drawn duration `d`
  /// only when durations are uncertain, as policy_json() writes it only then; with declared
  /// humans (D5), instead of `ht`, `d` and `agenda`, the list `humans` of {name, ht, d, agenda} in
  /// declaration order, `d` always.
  std::string visible(const RefSituation& s) const {
    json vars = json::object();
    for (std::size_t i = 0; i < problem_.slots.size(); ++i) {
      const Range& r = problem_.functions[problem_.slots[i].function].range;
      const Value v = s.state[i];
      if (r.kind == Range::Kind::Int) vars[problem_.slots[i].name] = v;
      else if (r.kind == Range::Kind::Bool) vars[problem_.slots[i].name] = v != 0;
      else vars[problem_.slots[i].name] = model_.value_text(static_cast<SlotId>(i), v);
    }
    if (with_humans_) {
      json humans = json::array();
      for (std::size_t h = 0; h < s.human_count(); ++h)
        humans.push_back(json{{"name", human_name(h)},
                              {"ht", s.ht_of(h)},
                              {"d", s.d_of(h)},
                              {"agenda", agenda_json(problem_, s.agenda_of(h))}});
      json k{{"state", vars}, {"rt", s.rt}, {"humans", humans}};
      if (several_) k["robots"] = evaluator_robots_json(model_, s);
      return k.dump();
    }
    json k{{"state", vars}, {"rt", s.rt}, {"ht", s.ht}, {"agenda", agenda_json(problem_, s.agenda)}};
    if (with_d_) k["d"] = s.d;
    if (several_) k["robots"] = evaluator_robots_json(model_, s);
    return k.dump();
  }

  /// What a belief's stated situations lack or get wrong in their form (not their content),
  /// counted for one report per kind.
  struct Form {
    std::size_t without_d = 0, without_humans = 0, without_robots = 0;
    std::set<std::string> robot_entries;  ///< what is malformed in `robots` entries, each once
  };

  /// A stated situation's key, as visible() makes a recomputed one's. Counts in `form` the
  /// situations (or, with humans, human entries) lacking a `d` that is required, those lacking
  /// the list `humans` that declared humans require, and those lacking the list `robots` that
  /// several robots require (D6); notes what is malformed in a `robots` list.
  json stated_key(const json& e, Form& form) const {
    json k = stated_people(e, form);
    if (several_) {
      if (!e.contains("robots") || !e.at("robots").is_array()) {
        ++form.without_robots;  // the key then matches no recomputed situation (theirs all have `robots`)
      } else {
        check_robots_form(model_, e.at("robots"), form.robot_entries);
        k["robots"] = e.at("robots");
      }
    }
    return k;
  }

  /// The state, rt and humans of a stated situation's key.
  json stated_people(const json& e, Form& form) const {
    std::size_t& without_d = form.without_d;
    if (with_humans_) {
      json k{{"state", e.at("state")}, {"rt", e.at("rt")}};
      if (!e.contains("humans") || !e.at("humans").is_array()) {
        ++form.without_humans;
        return k;  // matches no recomputed situation (their keys all have `humans`)
      }
      json humans = json::array();
      for (const json& h : e.at("humans")) {
        json one{{"name", h.at("name")}, {"ht", h.at("ht")}, {"agenda", h.at("agenda")}};
        if (h.contains("d")) one["d"] = h.at("d");
        else ++without_d;
        humans.push_back(std::move(one));
      }
      k["humans"] = std::move(humans);
      return k;
    }
    json k{{"state", e.at("state")}, {"rt", e.at("rt")}, {"ht", e.at("ht")}, {"agenda", e.at("agenda")}};
    if (with_d_) {
      // Without its d a situation matches none recomputed (their keys all have one, a number).
      if (e.contains("d")) k["d"] = e.at("d");
      else ++without_d;
    }
    return k;
  }

  void compare_belief(const json& node, const Belief& b, const std::string& where) {
    std::map<std::string, double> stated, derived;
    Form form;
    for (const json& e : node.at("belief")) stated[stated_key(e, form).dump()] += e.at("probability").get<double>();
    const std::size_t without_d = form.without_d, without_humans = form.without_humans;
    if (form.without_robots > 0)
      report(where + ": " + std::to_string(form.without_robots) +
             " situation(s) without the list \"robots\", which several robots require (docs/planner.md D6)");
    for (const std::string& what : form.robot_entries) report(where + ": \"robots\" has " + what);
    if (without_humans > 0)
      report(where + ": " + std::to_string(without_humans) +
             " situation(s) without the list \"humans\", which declared humans require (docs/planner.md D5)");
    if (without_d > 0)
      report(where + ": " + std::to_string(without_d) +
             (with_humans_ ? " human(s) in \"humans\" without the drawn duration \"d\", which every entry has (D5)"
                           : " situation(s) without the drawn duration \"d\", which uncertain human durations require"));
    for (const auto& [s, p] : b) derived[visible(s)] += p;
    std::size_t wrong = 0;
    std::string first;
    for (const auto& [k, p] : derived) {
      auto it = stated.find(k);
      const double q = it == stated.end() ? 0.0 : it->second;
      if (differ(p, q) && wrong++ == 0) first = k + " has probability " + num(q) + ", recomputed " + num(p);
    }
    for (const auto& [k, q] : stated)
      if (!derived.count(k) && wrong++ == 0) first = k + " (probability " + num(q) + ") is not a possible situation";
    if (wrong > 0)
      report(where + ": the belief differs from the recomputed one in " + std::to_string(wrong) + " situation(s); " + first);
  }

  double stop_value(const Belief& b) const {
    double v = 0;
    for (const auto& [s, p] : b) {
      if (!model_.may_stop(s)) return 0.0;
      v += p * model_.goal_weight(s);
    }
    return v;
  }

  /// One node reached with one belief: its own checks, then its successors one by one.
  struct Visit {
    int id = 0;
    Belief belief;
    int depth = 0;
    std::string where;
    double stop = 0, value = 0, cost = 0;
    bool done = false;  ///< value and cost are final
    /// The successors by observation sequence and end time (probability, situations), and the
    /// stated edges.
    std::vector<std::pair<EdgeKey, std::pair<double, Belief>>> groups;
    std::map<EdgeKey, const json*> stated;
    std::size_t next = 0;  ///< the group to check next
    double pending = 0;    ///< the probability of the successor being visited
  };

  /// The recomputed (value, cost) of node `id` reached with belief `b`. A depth-first walk with
  /// an explicit stack: a policy is as deep as its horizon over its shortest action.
  std::pair<double, double> visit(int id, const Belief& b, int depth) {
    std::vector<Visit> stack;
    stack.push_back(start(id, b, depth));
    for (;;) {
      Visit& v = stack.back();
      if (!v.done) {
        if (v.next < v.groups.size()) {
          step(v, stack);
        } else {
          finish(v);
        }
        continue;
      }
      const std::pair<double, double> result{v.value, v.cost};
      remember(v.id, v.belief, result);
      stack.pop_back();
      if (stack.empty()) return result;
      Visit& parent = stack.back();
      parent.value += parent.pending * result.first;
      parent.cost += parent.pending * result.second;
    }
  }

  /// The node's own checks; a node that acts also gets its successors grouped.
  Visit start(int id, const Belief& b, int depth) {
    Visit v;
    v.id = id;
    v.belief = b;
    v.depth = depth;
    ++out_.visits;
    reached_.insert(id);
    const json& node = *nodes_.at(id);
    const std::string action = node.at("action").get<std::string>();
    v.where = "node " + std::to_string(id) + " (" + action + ")";
    compare_belief(node, b, v.where);
    const Time rt = b.front().first.rt;
    if (node.at("time").get<Time>() != rt)
      report(v.where + ": time " + std::to_string(node.at("time").get<Time>()) + ", but the robot's time is " +
             std::to_string(rt));
    v.stop = stop_value(b);
    const json& edges = node.at("edges");
    if (several_) return start_joint(std::move(v), node, action, edges);
    if (action == "success" || action == "failure") {
      if (!edges.empty()) report(v.where + ": a terminal node has " + std::to_string(edges.size()) + " edge(s)");
      v.value = v.stop;
      if ((action == "success") != (v.value > kCheckEps))
        report(v.where + ": marked " + action + " with value " + num(v.value));
      return v;  // finish() compares the value and cost with the node's
    }
    const auto act = actions_.find(action);
    if (act == actions_.end()) {
      report(v.where + ": '" + action + "' is not a robot action");
    } else if (rt >= problem_.horizon) {
      report(v.where + ": starts at t=" + std::to_string(rt) + ", not before the horizon " +
             std::to_string(problem_.horizon));
    } else if (depth > 100000) {
      // Only a malformed policy, with a cycle, gets here: time grows along every edge.
      report(v.where + ": the policy is too deep");
    } else {
      expand(act->second, v, edges);
      return v;
    }
    v.done = true;  // worth nothing, and nothing more to say about it
    return v;
  }

  /// The rest of start() with several robots (D6): the node's joint choice, read from its
  /// `choice` and compared with its `action` text; a terminal node only where no robot is busy.
  Visit start_joint(Visit v, const json& node, const std::string& action, const json& edges) {
    const RefSituation& s0 = v.belief.front().first;  // a belief's robots share their states
    const Time rt = s0.rt;
    const bool terminal = action == "success" || action == "failure";
    std::optional<RefChoice> choice;
    if (node.contains("choice")) {
      std::string error;
      choice = read_joint_choice(model_, actions_, node.at("choice"), s0, error);
      if (!choice) report(v.where + ": " + error);
    }
    else if (!terminal) report(v.where + ": no \"choice\", the joint choice as a list, which several robots require (D6)");
    if (terminal) {
      if (!edges.empty()) report(v.where + ": a terminal node has " + std::to_string(edges.size()) + " edge(s)");
      for (std::size_t r = 0; r < s0.robots.size(); ++r)
        if (s0.robots[r].state == RefRobotState::Busy)
          report(v.where + ": the policy ends while robot " + model_.robot_name(r) +
                 " is busy (only a node where no robot is busy may stop, D6)");
      if (choice && ReferenceModel::starts_any(*choice))
        report(v.where + ": a terminal node's choice '" + model_.choice_text(s0, *choice) + "' starts an action");
      v.value = v.stop;
      if ((action == "success") != (v.value > kCheckEps))
        report(v.where + ": marked " + action + " with value " + num(v.value));
      return v;
    }
    v.done = true;  // unless it is expanded below: worth nothing, and nothing more to say about it
    if (!choice) return v;
    const std::string text = model_.choice_text(s0, *choice);
    if (text != action) report(v.where + ": the action is not its choice written out, '" + text + "'");
    if (model_.ends_policy(s0, *choice)) {
      report(v.where + ": every idle robot stops and none is busy, which ends the policy: the node should be success or "
                       "failure");
    } else if (ReferenceModel::starts_any(*choice) && rt >= problem_.horizon) {
      report(v.where + ": starts " + text + " at t=" + std::to_string(rt) + ", not before the horizon " +
             std::to_string(problem_.horizon));
    } else if (v.depth > 100000) {
      report(v.where + ": the policy is too deep");
    } else {
      v.done = false;
      expand_joint(*choice, v, edges);
    }
    return v;
  }

  /// Checks joint choice `c` in the visit's belief and groups its successors by (observation
  /// sequence, t', robots ending) (D6).
  void expand_joint(const RefChoice& c, Visit& v, const json& edges) {
    group_outcomes(v, [&](const RefSituation& s) {
      Outcomes o{{}, model_.choice_cost(s, c), model_.choice_branches(s, c)};
      for (const std::int32_t a : c)
        if (a != kRefStop && !model_.applicable(s, a)) {
          o.failed = "the precondition of " + problem_.robot_actions[static_cast<std::size_t>(a)].name + " fails in " +
                     describe(s);
          break;
        }
      return o;
    });
    read_edges(v, edges);
  }

  /// What one situation of a belief makes of a step: the first precondition that fails there
  /// (empty when none does), the step's cost and its branches.
  struct Outcomes {
    std::string failed;
    double cost = 0;
    std::vector<RefBranch> branches;
  };

  /// Groups the branches `outcomes_of` gives every situation of the visit's belief by edge key
  /// into v.groups, adding up the cost; reports the first failed precondition, the first branch
  /// that breaks a constraint and the first that search control prunes. One robot or several:
  /// only the key differs (the end time with uncertain robot durations, D3; the time and the
  /// robots ending with several robots, D6).
  template <class OutcomesOf>
  void group_outcomes(Visit& v, OutcomesOf outcomes_of) {
    std::map<EdgeKey, std::pair<double, Belief>> groups;
    bool inapplicable = false, violates = false, pruned = false;
    for (const auto& [s, p] : v.belief) {
      Outcomes o = outcomes_of(s);
      if (!o.failed.empty() && !inapplicable) {
        inapplicable = true;
        report(v.where + ": " + o.failed);
      }
      v.cost += p * o.cost;
      for (RefBranch& br : o.branches) {
        const double q = p * br.probability;
        if (q <= 0) continue;
        if (br.violates && !violates) {
          violates = true;
          report(v.where + ": violates an interaction constraint from " + describe(s) + " (reaching " + describe(br.next) + ")");
        }
        if (br.pruned && !pruned) {
          pruned = true;
          report(v.where + ": pruned by search control from " + describe(s) + " (reaching " + describe(br.next) + ")");
        }
        const Time t = several_ || with_end_ ? br.next.rt : 0;
        auto& g = groups[EdgeKey{model_.key(br.observations), t, several_ ? br.ended : std::vector<std::int32_t>{}}];
        g.first += q;
        g.second.emplace_back(std::move(br.next), q);
      }
    }
    v.groups.assign(std::make_move_iterator(groups.begin()), std::make_move_iterator(groups.end()));
  }

  /// Reads the node's stated edges into v.stated by the same key as group_outcomes (an edge's
  /// time is its target's: the JSON gives it none of its own), reporting an edge to a missing
  /// node, a missing or wrong `ended` (D6) and two edges for one key.
  void read_edges(Visit& v, const json& edges) {
    for (const json& e : edges) {
      EdgeKey k{observation_key(e.at("observations")), 0, {}};
      const int target = e.at("target").get<int>();
      if (several_ || with_end_) {
        const auto t = nodes_.find(target);
        if (t == nodes_.end()) {
          report(v.where + ": edge " + observation_text(k.observations) + " leads to node " + std::to_string(target) +
                 ", which does not exist");
          continue;
        }
        k.time = t->second->at("time").get<Time>();
      }
      if (several_ && !read_ended(v, e, target, k.ended)) continue;
      const std::string text = label(k);
      if (!v.stated.emplace(std::move(k), &e).second) report(v.where + ": two edges for " + text);
    }
  }

  /// An edge's list `ended` (D6) into robot indices; false, after reporting, when it is missing
  /// or names no robot.
  bool read_ended(const Visit& v, const json& e, int target, std::vector<std::int32_t>& ended) {
    const std::string edge = "edge " + observation_text(observation_key(e.at("observations"))) + " to node " +
                             std::to_string(target);
    if (!e.contains("ended") || !e.at("ended").is_array()) {
      report(v.where + ": " + edge + " has no list \"ended\" of the robots whose actions ended, which several robots require (D6)");
      return false;
    }
    for (const json& name : e.at("ended")) {
      const std::int32_t r = name.is_string() ? model_.robot_named(name.get<std::string>()) : -1;
      if (r < 0) {
        report(v.where + ": " + edge + " names " + name.dump() + " in \"ended\", which is no robot");
        return false;
      }
      ended.push_back(r);
    }
    return true;
  }

  /// An edge as the reports name it: its observation sequence, and its end time when it can vary
  /// (with several robots, D6: its time and the robots ending there, always).
  std::string label(const EdgeKey& k) const {
    std::string out = observation_text(k.observations);
    if (several_) {
      out += " at t=" + std::to_string(k.time) + " (ended:";
      for (const std::int32_t r : k.ended) out += " " + model_.robot_name(static_cast<std::size_t>(r));
      return out + ")";
    }
    if (with_end_) out += " ending at t=" + std::to_string(k.time);
    return out;
  }

  /// Checks robot action `a` in the visit's belief and groups its outcomes by observation sequence
  /// (and end time, D3).
  void expand(std::int32_t a, Visit& v, const json& edges) {
    group_outcomes(v, [&](const RefSituation& s) {
      return Outcomes{model_.applicable(s, a) ? std::string() : "the precondition fails in " + describe(s),
                      model_.cost(s, a), model_.branches(s, a)};
    });
    read_edges(v, edges);
  }

  /// Checks the edge of the next group and visits its target (pushing it when not memoised).
  void step(Visit& v, std::vector<Visit>& stack) {
    auto& [k, g] = v.groups[v.next++];
    auto& [total, entries] = g;
    auto it = v.stated.find(k);
    if (it == v.stated.end()) {
      report(v.where + ": no edge for the observation sequence " + label(k) + " (p=" + num(total) + ")");
      return;
    }
    const json& e = *it->second;
    if (differ(e.at("probability").get<double>(), total))
      report(v.where + ": edge " + label(k) + " has probability " + num(e.at("probability").get<double>()) +
             ", recomputed " + num(total));
    const int target = e.at("target").get<int>();
    if (!nodes_.count(target)) {
      report(v.where + ": edge " + label(k) + " leads to node " + std::to_string(target) + ", which does not exist");
      return;
    }
    for (auto& entry : entries) entry.second /= total;
    Belief next = canonical(std::move(entries));
    if (const auto m = recall(target, next)) {
      v.value += total * m->first;
      v.cost += total * m->second;
      return;
    }
    v.pending = total;
    const int depth = v.depth + 1;
    stack.push_back(start(target, next, depth));  // invalidates v
  }

  /// After the successors: the edges no outcome explains, and the node's value and cost.
  void finish(Visit& v) {
    v.done = true;
    const json& node = *nodes_.at(v.id);
    for (const auto& stated : v.stated) {
      // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
      const auto& k = stated.first;
      const bool possible = std::any_of(v.groups.begin(), v.groups.end(), [&](const auto& g) { return g.first == k; });
      if (!possible)
        report(v.where + ": edge " + label(k) + " is not a possible observation sequence" +
               (several_ ? ", time and robots ending" : with_end_ ? " and end time" : ""));
    }
    const std::string action = node.at("action").get<std::string>();
    // The terminal stop is an option only where no robot is busy (D6); a node with a busy robot
    // is not compared with a stop it does not have.
    const bool may_end = !model_.busy(v.belief.front().first);
    if (action != "success" && action != "failure" && may_end && v.value < v.stop - kCheckEps)
      report(v.where + ": worth " + num(v.value) + ", less than stopping (" + num(v.stop) + ")");
    if (differ(node.at("value").get<double>(), v.value))
      report(v.where + ": value " + num(node.at("value").get<double>()) + ", recomputed " + num(v.value));
    if (differ(node.at("cost").get<double>(), v.cost))
      report(v.where + ": cost " + num(node.at("cost").get<double>()) + ", recomputed " + num(v.cost));
  }

  const Problem& problem_;
  const json& doc_;
  ReferenceModel model_;
  bool use_control_;
  PolicyCheck& out_;
  std::map<int, const json*> nodes_;
  std::map<std::string, std::int32_t> actions_;
  std::set<int> reached_;
  // Per (node, situations), the probability vectors already visited with their (value, cost).
  // Not keyed on the probabilities themselves: the same belief reached along different orders
  // of robot durations (D3) differs in their last bits, and an exact key re-walked every path
  // (a 31-node policy took a million visits).
  struct Known {
    std::vector<double> probabilities;
    std::pair<double, double> result;
  };
  std::map<std::pair<int, std::vector<RefSituation>>, std::vector<Known>> memo_;
  static std::pair<std::pair<int, std::vector<RefSituation>>, std::vector<double>> memo_key(int id, const Belief& b) {
    std::vector<RefSituation> sits;
    std::vector<double> probs;
    for (const auto& [s, p] : b) {
      sits.push_back(s);
      probs.push_back(p);
    }
    return {{id, std::move(sits)}, std::move(probs)};
  }
  void remember(int id, const Belief& b, std::pair<double, double> result) {
    auto [key, probs] = memo_key(id, b);
    memo_[std::move(key)].push_back({std::move(probs), result});
  }
  std::optional<std::pair<double, double>> recall(int id, const Belief& b) const {
    const auto [key, probs] = memo_key(id, b);
    const auto it = memo_.find(key);
    if (it == memo_.end()) return std::nullopt;
    for (const Known& k : it->second) {
      bool same = true;
      for (std::size_t i = 0; i < probs.size() && same; ++i) same = std::fabs(k.probabilities[i] - probs[i]) <= 1e-12;
      if (same) return k.result;
    }
    return std::nullopt;
  }
  /// The problem declares humans (D5): the JSON shows each situation's humans as a list.
  bool with_humans_;
  /// Two or more robots (D6): nodes make joint choices (`choice`), situations list `robots`,
  /// edges name the robots that `ended`.
  bool several_;
  /// Some human duration has several points: situations differ in `d`, and the JSON shows it
  /// (with one human; with declared humans every entry of `humans` has its `d`).
  bool with_d_;
  /// Some robot duration has several points: edges differ in their target's time as well (D3).
  bool with_end_;
};

}  // namespace

PolicyCheck check_policy(const Problem& problem, const nlohmann::json& policy, bool use_control) {
  PolicyCheck out;
  Checker checker(problem, policy, use_control, out);
  try {
    checker.run();
  } catch (const nlohmann::json::exception& e) {
    checker.report(std::string("malformed policy JSON: ") + e.what());
  }
  return out;
}

PolicyCheck check_policy(const Policy& policy, const Search& search) {
  return check_policy(search.space().problem(), nlohmann::json::parse(policy_json(policy, search)), search.options().use_control);
}

}  // namespace cohabit::planner
