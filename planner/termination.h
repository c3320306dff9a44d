// When a search must stop before it has finished: the budgets of one Search::solve() call.
//
// Data flow: a caller fills a Termination (Box2D-style definition struct: every field has a
// default that never stops the search, except the memory ceiling) and hands it to
// Search::solve(). The search asks Termination::reached() between units of work; the first
// budget that runs out is recorded as a StopReason in SearchStats, which callers name with
// to_string() / describe() ("the node budget (2000000 belief situations)").
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace cohabit::planner {

/// Which budget ended a search; `none` when it ran to its end.
enum class StopReason : std::uint8_t { none, nodes, bytes, seconds, cancelled };

/// "node budget", "memory budget", "time budget", "cancelled" ("none" for none).
const char* to_string(StopReason r);

/// The budgets of one search. A field left at its default does not stop the search; the memory
/// ceiling defaults to 4 GiB so that a runaway search ends with its best policy, not a crash.
struct Termination {
  /// Belief situations expanded. Deterministic: the same budget stops at the same node.
  std::uint64_t max_nodes = std::numeric_limits<std::uint64_t>::max();
  /// Bytes of search memory (the space's registries, the node table, the chosen edges).
  std::size_t max_bytes = std::size_t{4} << 30;
  /// Wall-clock seconds since solve() began.
  double max_seconds = std::numeric_limits<double>::infinity();
  /// When set, the search stops soon after another thread stores true here. Must outlive solve().
  const std::atomic<bool>* cancel = nullptr;

  /// A node budget of `n` belief situations, nothing else.
  static Termination nodes(std::uint64_t n);
  /// A wall-clock budget of `s` seconds, nothing else.
  static Termination seconds(double s);
  /// Both sets of budgets: the tighter of each, and whichever cancel flag is set (a's first).
  friend Termination operator|(Termination a, const Termination& b);

  /// The node budget alone: checked on every unit of work, so it stays deterministic.
  [[nodiscard]] bool nodes_reached(std::uint64_t expanded) const { return expanded >= max_nodes; }
  /// The other budgets, in the order memory, time, cancel; `none` while all hold. Reading the
  /// clock costs, so the search asks only now and then.
  [[nodiscard]] StopReason costly_reached(std::size_t bytes, double seconds) const;
};

/// The budget that ran out, with its size: "the node budget (5 belief situations)",
/// "the memory budget (1.0 MiB)", "the time budget (0.5 s)", "cancelled"; "" for none.
std::string describe(StopReason r, const Termination& t);

}  // namespace cohabit::planner
