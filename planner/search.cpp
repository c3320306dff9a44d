#include "planner/search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cohabit::planner {

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::InProgress: return "in-progress";
    case SearchStatus::Optimal: return "optimal";
    case SearchStatus::Threshold: return "threshold";
    case SearchStatus::Budget: return "budget";
  }
  return "?";
}

Search::Search(const Problem& problem, SearchOptions options)
    : problem_(problem), options_(options), space_(problem, SpaceOptions{options.use_control, !options.conformant, std::nullopt}) {}

NodeInfo& Search::info(BeliefId b) {
  // Every belief the space has interned may become a node: size the table to the space.
  if (b.index() >= nodes_.size()) nodes_.resize(std::max(space_.belief_count(), b.index() + 1));
  return nodes_[b.index()];
}

void Search::initialize() {
  start_ = std::chrono::steady_clock::now();
  root_ = space_.initial_belief();
  threshold_pass_ = options_.success_threshold.has_value();
  status_ = SearchStatus::InProgress;
  push(root_);
}

void Search::push(BeliefId b) {
  if (stack_.size() == stack_.capacity() && !stack_.empty() &&
      bytes() + 2 * stack_.capacity() * sizeof(Frame) >= termination_.max_bytes) {
    // Growing the stack holds the old array and one twice as large at once: stop before that
    // passes the memory budget (the next step stops the search; the child is never entered).
    pending_stop_ = StopReason::bytes;
    return;
  }
  Frame f;
  f.belief = b;
  // Edge lists of finished frames, memory and all, so that the loop allocates nothing once warm.
  for (std::vector<Edge>* list : {&f.edges, &f.best_edges}) {
    if (spare_.empty()) break;
    *list = std::move(spare_.back());
    spare_.pop_back();
    list->clear();
  }
  // Stopping is always possible with one robot; it is the first option and wins every tie. With
  // several robots (D6) the node's joint choices are listed once, and a node where a robot is
  // busy has no terminal stop: until a choice is found admissible it is a dead end.
  if (problem_.several_robots()) {
    space_.choices(b, f.choices);
    if (space_.any_busy(b)) {
      f.best_value = -std::numeric_limits<double>::infinity();
      f.best_action = kDeadEnd;
    } else {
      f.best_value = space_.stop_value(b);
    }
  } else {
    f.best_value = space_.stop_value(b);
  }
  f.best_cost = 0;
  ++stats_.expanded;
  stack_.push_back(std::move(f));
}

bool Search::better(double v, double c, const Frame& f) const {
  if (std::isinf(v)) return false;  // a choice leading to a dead end (D6) is not admissible
  if (v > f.best_value + kValueEps) return true;
  return v >= f.best_value - kValueEps && c < f.best_cost - 1e-12;
}

void Search::finish_top(bool exact) {
  Frame& f = stack_.back();
  NodeInfo& n = info(f.belief);
  n.value = f.best_value;
  n.cost = f.best_cost;
  n.action = f.best_action;
  n.edges_begin = static_cast<std::uint32_t>(edges_.size());
  n.edges_count = static_cast<std::uint32_t>(f.best_edges.size());
  edges_.insert(edges_.end(), f.best_edges.begin(), f.best_edges.end());
  n.solved = true;
  n.exact = exact;
  for (std::vector<Edge>* list : {&f.edges, &f.best_edges})
    if (list->capacity() > 0) spare_.push_back(std::move(*list));
  stack_.pop_back();
}

std::size_t Search::bytes() const {
  // The stack counts too: with a far horizon the depth-first search goes millions of frames deep.
  return space_.bytes() + nodes_.capacity() * sizeof(NodeInfo) + edges_.capacity() * sizeof(Edge) +
         stack_.capacity() * sizeof(Frame) + edge_list_bytes_ + spare_.capacity() * sizeof(std::vector<Edge>);
}

double Search::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

StopReason Search::over_budget() {
  if (pending_stop_ != StopReason::none) return pending_stop_;
  if (termination_.nodes_reached(stats_.expanded)) return StopReason::nodes;
  if ((stats_.generated & 63) == 0) {
    const std::size_t now = bytes();
    stats_.peak_bytes = std::max(stats_.peak_bytes, now);
    return termination_.costly_reached(now, elapsed());
  }
  return StopReason::none;
}

void Search::stop_on_budget(StopReason why) {
  // Every frame keeps the best option it has fully evaluated; the action under evaluation is
  // dropped (its children are not all known).
  while (!stack_.empty()) finish_top(false);
  status_ = SearchStatus::Budget;
  stats_.stop_reason = why;
}

SearchStatus Search::step() {
  if (status_ != SearchStatus::InProgress) return status_;
  if (stack_.empty()) {
    const NodeInfo& r = node(root_);
    if (threshold_pass_ && r.value < *options_.success_threshold - kValueEps) {
      // Cut-off nodes may hide a better policy: search again, reusing only exact nodes.
      threshold_pass_ = false;
      for (NodeInfo& n : nodes_)
        if (!n.exact) n = NodeInfo{};
      push(root_);
      return status_;
    }
    status_ = r.exact ? SearchStatus::Optimal : SearchStatus::Threshold;
    stats_.seconds = elapsed();
    stats_.peak_bytes = std::max(stats_.peak_bytes, bytes());
    return status_;
  }
  if (const StopReason why = over_budget(); why != StopReason::none) {
    stop_on_budget(why);
    stats_.seconds = elapsed();
    return status_;
  }
  Frame& f = stack_.back();
  const bool cut = threshold_pass_ && f.best_value >= *options_.success_threshold - kValueEps;

  if (f.action >= 0 && !cut) {
    // Fold in solved children; descend into the first unsolved one.
    while (f.child < f.edges.size()) {
      const Edge& e = f.edges[f.child];
      const NodeInfo& c = info(e.target);
      if (!c.solved) {
        push(e.target);  // invalidates f
        return status_;
      }
      f.exact = f.exact && c.exact;
      f.value += e.probability * c.value;
      f.cost += e.probability * c.cost;
      if (options_.prune) {
        f.value_left -= e.probability * space_.value_bound(e.target);
        f.cost_left -= e.probability * space_.cost_bound(e.target);
      }
      ++f.child;
      if (options_.prune && f.child < f.edges.size()) {
        // What the action can still reach, and (if it can at most tie) what it must still cost.
        const double reach = f.value + std::max(0.0, f.value_left);
        const bool hopeless = reach < f.best_value - kValueEps ||
                              (reach <= f.best_value + kValueEps &&
                               f.cost + std::max(0.0, f.cost_left) >= f.best_cost - 1e-12);
        if (hopeless) {
          ++stats_.pruned_bound;
          f.action = -1;
          return status_;
        }
      }
    }
    if (better(f.value, f.cost, f)) {
      f.best_value = f.value;
      f.best_cost = f.cost;
      f.best_action = f.action;
      f.best_edges.swap(f.edges);  // the old best's memory is reused for the next action
    }
    f.action = -1;
    return status_;
  }

  // Choose the next admissible action, or finish the node.
  const bool joint = problem_.several_robots();
  const auto n_actions = static_cast<std::int32_t>(joint ? f.choices.size() : problem_.robot_actions.size());
  while (!cut && f.next_action < n_actions) {
    const std::int32_t a = joint ? f.choices[static_cast<std::size_t>(f.next_action++)] : f.next_action++;
    Expansion& ex = scratch_;
    const std::size_t had = ex.edges.capacity();
    space_.expand(f.belief, a, ex);
    edge_list_bytes_ += (ex.edges.capacity() - had) * sizeof(Edge);
    ++stats_.generated;
    if (ex.status == ExpandStatus::Horizon) {
      f.next_action = n_actions;
      break;
    }
    if (ex.status != ExpandStatus::Ok) continue;
    double value_left = 0, cost_left = 0;
    if (options_.prune) {
      for (const Edge& e : ex.edges) {
        value_left += e.probability * space_.value_bound(e.target);
        cost_left += e.probability * space_.cost_bound(e.target);
      }
      // Cannot beat the best option: it reaches less, or at most ties and costs at least as much.
      if (value_left < f.best_value - kValueEps ||
          (value_left <= f.best_value + kValueEps && ex.cost + cost_left >= f.best_cost - 1e-12)) {
        ++stats_.pruned_bound;
        continue;
      }
    }
    f.action = a;
    f.edges.swap(ex.edges);  // the frame's previous list becomes the next expansion's
    f.child = 0;
    f.value = 0;
    f.cost = ex.cost;
    f.value_left = value_left;
    f.cost_left = cost_left;
    return status_;
  }
  finish_top(f.exact && !cut);
  return status_;
}

SearchStatus Search::solve(const Termination& termination) {
  if (solved_once_) throw std::logic_error("Search::solve() called twice: make a new Search for another run");
  solved_once_ = true;
  termination_ = termination;
  initialize();
  while (step() == SearchStatus::InProgress) {
  }
  return status_;
}

}  // namespace cohabit::planner
