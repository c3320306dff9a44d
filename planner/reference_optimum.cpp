// A brute-force optimum over the reference semantics (planner/reference.h): every admissible
// choice of every reachable belief, backed up with docs/planner.md's rule 7 and D6's dead ends.
// For checking the search's root value and cost on small problems; it shares no code with
// planner/search.h.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/reference.h"

namespace cohabit::planner {

RefBelief canonical_belief(std::vector<std::pair<RefSituation, double>> entries) {
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  RefBelief out;
  for (auto& [s, p] : entries) {
    if (!out.empty() && out.back().first == s) out.back().second += p;
    else out.emplace_back(std::move(s), p);
  }
  return out;
}

double stop_value(const ReferenceModel& model, const RefBelief& b) {
  double v = 0;
  for (const auto& [s, p] : b) {
    if (!model.may_stop(s)) return 0.0;
    v += p * model.goal_weight(s);
  }
  return v;
}

RefExpansion expand_choice(const ReferenceModel& model, const RefBelief& b, const RefChoice& c) {
  RefExpansion x;
  if (b.empty()) throw std::logic_error("an empty belief");
  const RefSituation& first = b.front().first;
  if (model.ends_policy(first, c)) return x;
  if (ReferenceModel::starts_any(c) && first.rt >= model.problem().horizon) {
    x.admissible = false;
    return x;
  }
  std::map<RefEdgeKey, std::pair<double, std::vector<std::pair<RefSituation, double>>>> groups;
  for (const auto& [s, p] : b) {
    if (!model.choice_applicable(s, c)) {
      x.admissible = false;
      return x;
    }
    x.cost += p * model.choice_cost(s, c);
    for (RefBranch& br : model.choice_branches(s, c)) {
      const double q = p * br.probability;
      if (q <= 0) continue;
      if (br.violates || br.pruned) {
        x.admissible = false;
        return x;
      }
      // The robots know when their actions ended and which did (D3, D6): the next node's time
      // and the robots ending there tell successors apart as the observations do.
      auto& g = groups[RefEdgeKey{model.key(br.observations), br.next.rt, br.ended}];
      g.first += q;
      g.second.emplace_back(std::move(br.next), q);
    }
  }
  for (auto& [k, g] : groups) {
    for (auto& entry : g.second) entry.second /= g.first;
    x.successors.push_back(RefSuccessor{k, g.first, canonical_belief(std::move(g.second))});
  }
  return x;
}

ReferenceSolver::ReferenceSolver(const Problem& problem, bool use_control, std::size_t max_beliefs)
    : model_(problem, use_control), max_beliefs_(max_beliefs) {}

ReferenceSolver::Key ReferenceSolver::key_of(const RefBelief& b) {
  Key k;
  for (const auto& [s, p] : b) {
    k.first.push_back(s);
    // Beliefs reached along different paths differ in their probabilities' last bits; the same
    // belief should be valued once (only a matter of time: a belief valued twice gets values that
    // differ by as little).
    k.second.push_back(std::llround(p * 1099511627776.0));  // 2^40
  }
  return k;
}

namespace {

/// Rule 7: value first; within 1e-9 of the best value, the cheaper by more than 1e-9; else the
/// earlier option stays.
bool better(double value, double cost, const std::optional<RefValue>& best) {
  if (!best) return true;
  if (value > best->value + 1e-9) return true;
  return value >= best->value - 1e-9 && cost < best->cost - 1e-9;
}

}  // namespace

std::optional<RefValue> ReferenceSolver::solve(const RefBelief& b) {
  // One frame per belief being valued: its options in tie order, the one being tried, and, once
  // that one is expanded, its successors valued so far. A frame is pushed for a successor not
  // yet valued, so the stack is as deep as the policy (time grows along every edge).
  struct Frame {
    Key key;
    RefBelief belief;
    std::vector<RefChoice> options;
    std::size_t option = 0;
    bool open = false;  ///< options[option] is expanded and its successors are being valued
    RefExpansion expansion;
    std::size_t successor = 0;
    double value = 0, cost = 0;
    std::optional<RefValue> best;
  };
  auto frame = [&](Key key, const RefBelief& belief) {
    if (belief.empty()) throw std::logic_error("an empty belief");
    Frame f;
    f.key = std::move(key);
    f.belief = belief;
    f.options = model_.choices(belief.front().first);
    return f;
  };
  Key k = key_of(b);
  if (const auto it = memo_.find(k); it != memo_.end()) return it->second;
  std::vector<Frame> stack;
  stack.push_back(frame(std::move(k), b));
  // What a successor is worth, delivered to the frame that waits for it: nullopt (a dead end)
  // makes the option inadmissible (D6).
  auto deliver = [](Frame& f, const std::optional<RefValue>& r) {
    if (!r) {
      f.open = false;
      ++f.option;
      return;
    }
    const double p = f.expansion.successors[f.successor].probability;
    f.value += p * r->value;
    f.cost += p * r->cost;
    ++f.successor;
  };
  for (;;) {
    Frame& f = stack.back();
    if (!f.open) {
      if (f.option == f.options.size()) {
        // Every option tried: the best, or none (a dead end: D6, some robot busy).
        const std::optional<RefValue> result = f.best;
        memo_.emplace(std::move(f.key), result);
        if (memo_.size() > max_beliefs_)
          throw std::runtime_error("the brute force valued more than " + std::to_string(max_beliefs_) + " beliefs");
        stack.pop_back();
        if (stack.empty()) return result;
        deliver(stack.back(), result);
        continue;
      }
      const RefChoice& c = f.options[f.option];
      const RefSituation& first = f.belief.front().first;
      if (model_.ends_policy(first, c)) {
        // The terminal stop, worth the stop value, costing nothing.
        const double v = stop_value(model_, f.belief);
        if (better(v, 0.0, f.best)) f.best = RefValue{v, 0.0, c, true};
        ++f.option;
        continue;
      }
      f.expansion = expand_choice(model_, f.belief, c);
      if (!f.expansion.admissible) {
        ++f.option;
        continue;
      }
      f.open = true;
      f.successor = 0;
      f.value = 0;
      f.cost = f.expansion.cost;
      continue;
    }
    if (f.successor == f.expansion.successors.size()) {
      if (better(f.value, f.cost, f.best)) f.best = RefValue{f.value, f.cost, f.options[f.option], false};
      f.open = false;
      ++f.option;
      continue;
    }
    const RefSuccessor& next = f.expansion.successors[f.successor];
    if (next.belief.front().first.rt <= f.belief.front().first.rt)
      throw std::logic_error("a successor no later than its node");
    Key next_key = key_of(next.belief);
    if (const auto it = memo_.find(next_key); it != memo_.end()) {
      deliver(f, it->second);
      continue;
    }
    Frame child = frame(std::move(next_key), next.belief);
    stack.push_back(std::move(child));  // invalidates f
  }
}

std::optional<RefValue> ReferenceSolver::solve_root() {
  const RefBelief b0 = canonical_belief(model_.initial());
  if (b0.empty()) throw std::runtime_error("the problem has no initial situation");
  const std::optional<RefValue> r = solve(b0);
  // With every robot idle the terminal stop is open at b0; only a robot under way can close it.
  if (!r && model_.problem().under_way.empty()) throw std::logic_error("b0 has no value, but its terminal stop is always open");
  return r;
}

RefValue ReferenceSolver::solve_initial() {
  const std::optional<RefValue> r = solve_root();
  if (!r) throw std::runtime_error("b0 is a dead end: a robot under way leaves no admissible choice");
  return *r;
}

}  // namespace cohabit::planner
