// The human-aware planner's search: the best admissible policy over belief situations.
//
// A memoised depth-first AND-OR evaluation of the Bellman equations over the acyclic (in robot
// time) graph of belief situations. Each node may stop (worth its success degree) or take an
// admissible robot action (worth the expectation over its observation branches). Values are
// compared first, costs second (within kValueEps of the best value, the cheaper option wins).
//
// Data flow: Search(problem, options) fixes what is searched; solve(termination) runs it once.
// Inside, solve() is a private initialize()/step() loop, Fast Downward style: step() does one unit
// of work and says whether the search is still running, so the Termination's budgets (nodes,
// bytes, seconds, a cancel flag) are checked between steps; a stopped search still yields the best
// policy found so far, and SearchStats::stop_reason says which budget stopped it.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "planner/space.h"
#include "planner/termination.h"

namespace cohabit::planner {

/// How a search ended.
enum class SearchStatus {
  InProgress,
  Optimal,    ///< the best value, and the lowest cost among policies of that value
  Threshold,  ///< a policy with value >= the success threshold (cost not minimised)
  Budget,     ///< a budget ran out: the best policy found so far
};

const char* to_string(SearchStatus s);

/// Two values closer than this count as equal, and the cost decides.
inline constexpr double kValueEps = 1e-9;

struct SearchOptions {
  /// Apply the problem's search-control formulas (domain knowledge).
  bool use_control = false;
  /// Stop as soon as a policy of at least this value is proved (the paper's `succ`).
  std::optional<double> success_threshold;
  /// Prune with bounds that cannot change the result (off = the paper's brute force).
  bool prune = true;
  /// Plan as if every observation were empty: the policy may not branch on what it sees.
  bool conformant = false;
};

/// NodeInfo::action of a node with a busy robot and no admissible joint choice (D6): its value
/// is -infinity, and no choice leading to it is taken.
inline constexpr std::int32_t kDeadEnd = -2;

/// What the search knows about one belief situation.
struct NodeInfo {
  double value = 0;
  double cost = 0;
  /// -1: stop here; kDeadEnd: no admissible choice (several robots only, D6). With several
  /// robots a joint choice id (Space::choice) instead of a robot action index.
  std::int32_t action = -1;
  std::uint32_t edges_begin = 0;  ///< the edges of `action`, in Search::edges()
  std::uint32_t edges_count = 0;
  bool solved = false;
  bool exact = true;  ///< false when a threshold or budget cut the node's search short
};

struct SearchStats {
  std::uint64_t expanded = 0;     ///< belief situations whose actions were generated
  std::uint64_t generated = 0;    ///< (belief, action) expansions computed
  std::uint64_t pruned_bound = 0; ///< actions abandoned by the value/cost bounds
  double seconds = 0;
  std::size_t peak_bytes = 0;
  StopReason stop_reason = StopReason::none;  ///< the budget that ended the search (status Budget)
};

class Search {
 public:
  Search(const Problem& problem, SearchOptions options);

  /// Runs the search until it ends or `termination` stops it (then: Budget, with the best policy
  /// found so far, and stats().stop_reason naming the budget). A Search solves once: a second
  /// call throws std::logic_error, since the node table and the stats would mix two runs.
  SearchStatus solve(const Termination& termination = {});

  [[nodiscard]] BeliefId root() const { return root_; }
  [[nodiscard]] const NodeInfo& node(BeliefId b) const { return nodes_[b.index()]; }
  /// Whether the search solved `b` (false for a belief interned after the search, or never reached).
  [[nodiscard]] bool solved(BeliefId b) const { return b.index() < nodes_.size() && nodes_[b.index()].solved; }
  /// The successors of a solved node's chosen action.
  [[nodiscard]] std::span<const Edge> edges(BeliefId b) const {
    const NodeInfo& n = node(b);
    return {edges_.data() + n.edges_begin, n.edges_count};
  }
  [[nodiscard]] Space& space() { return space_; }
  [[nodiscard]] const Space& space() const { return space_; }
  [[nodiscard]] const SearchStats& stats() const { return stats_; }
  [[nodiscard]] SearchStatus status() const { return status_; }
  [[nodiscard]] const SearchOptions& options() const { return options_; }
  /// The budgets solve() was given.
  [[nodiscard]] const Termination& termination() const { return termination_; }

 private:
  struct Frame {
    BeliefId belief;
    std::int32_t next_action = 0;
    std::vector<std::int32_t> choices;  ///< several robots (D6): the node's joint choices
    double best_value = 0;
    double best_cost = 0;
    std::int32_t best_action = -1;
    std::vector<Edge> best_edges;
    // The action being evaluated: its successors, how far through them, what they add up to.
    std::int32_t action = -1;
    std::vector<Edge> edges;
    std::size_t child = 0;
    double value = 0;
    double cost = 0;
    double value_left = 0;  ///< sum over the children not yet folded in of p * value_bound
    double cost_left = 0;   ///< and of p * cost_bound
    bool exact = true;  ///< no child used so far was cut short
  };

  /// Sets up the root.
  void initialize();
  /// One unit of work; returns InProgress until the search ends.
  SearchStatus step();
  NodeInfo& info(BeliefId b);
  void push(BeliefId b);
  void finish_top(bool exact);
  bool better(double v, double c, const Frame& f) const;
  [[nodiscard]] std::size_t bytes() const;
  [[nodiscard]] double elapsed() const;
  StopReason over_budget();
  void stop_on_budget(StopReason why);

  const Problem& problem_;
  SearchOptions options_;
  Termination termination_;
  Space space_;
  std::vector<NodeInfo> nodes_;
  std::vector<Edge> edges_;  // every solved node's chosen edges, back to back
  std::vector<Frame> stack_;
  /// The heap bytes of every edge list the search holds (the frames', the spares', the scratch
  /// expansion's): a search as deep as its horizon holds millions. Lists change hands by swapping,
  /// so only an expansion that outgrows its list changes the sum.
  std::size_t edge_list_bytes_ = 0;
  Expansion scratch_;                    ///< every expansion is computed into this one
  std::vector<std::vector<Edge>> spare_; ///< edge lists of finished frames, for the next ones
  /// A budget push() found spent (growing the stack would pass it); the next step stops on it.
  StopReason pending_stop_ = StopReason::none;
  BeliefId root_ = BeliefId::none();
  SearchStatus status_ = SearchStatus::InProgress;
  SearchStats stats_;
  std::chrono::steady_clock::time_point start_;
  bool threshold_pass_ = false;
  bool solved_once_ = false;
};

}  // namespace cohabit::planner
