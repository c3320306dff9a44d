// Discrete-event simulation kernel.
//
// EventQueue holds callbacks scheduled at simulated times (SimTime, in
// milliseconds). Events run in order of (time, insertion sequence), so events
// at equal times run in the order they were scheduled. Running an event
// advances now() to its time; callbacks may schedule or cancel further events.
// Cancellation is lazy: a cancelled entry stays in the heap and is discarded
// when it reaches the top (or when the heap is compacted).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

namespace cohabit::sim {

/// Simulated time in milliseconds since the start of the simulation.
using SimTime = std::int64_t;

/// Identifies one scheduled event; used to cancel it. A default-constructed
/// handle refers to no event.
struct EventHandle {
  /// Sequence number of the event; 0 means "no event".
  std::uint64_t id = 0;

  /// True if this handle was returned by a schedule call.
  [[nodiscard]] constexpr bool valid() const noexcept { return id != 0; }

  friend constexpr bool operator==(EventHandle, EventHandle) noexcept = default;
};

/// Priority queue of timed callbacks ordered by (time, sequence number).
class EventQueue {
 public:
  /// Creates an empty queue with now() == 0.
  EventQueue() = default;

  /// Current simulated time: the time of the last event run, or the time
  /// passed to the last run_until(), whichever is later.
  [[nodiscard]] SimTime now() const noexcept { return now_; }

  /// Schedules `fn` to run `delay` ms after now().
  /// Throws std::logic_error if delay < 0 and std::invalid_argument if `fn`
  /// is empty.
  EventHandle schedule(SimTime delay, std::function<void()> fn);

  /// Schedules `fn` to run at absolute time `t`.
  /// Throws std::logic_error if t < now() and std::invalid_argument if `fn`
  /// is empty.
  EventHandle schedule_at(SimTime t, std::function<void()> fn);

  /// Cancels a pending event. Returns true if it was pending; false if it
  /// already ran, was already cancelled, or the handle is invalid.
  bool cancel(EventHandle handle);

  /// Runs the earliest pending event, advancing now() to its time.
  /// Returns false (and does nothing) when no event is pending.
  bool step();

  /// Runs every pending event with time <= t (including ones scheduled by
  /// those events), then sets now() to t. Throws std::logic_error if t < now().
  void run_until(SimTime t);

  /// Number of events scheduled and neither run nor cancelled.
  [[nodiscard]] std::size_t pending() const noexcept { return live_.size(); }

 private:
  struct Entry {
    SimTime time;
    std::uint64_t seq;
    std::function<void()> fn;
  };

  /// Heap comparator: true if `a` runs after `b` (std heaps are max-heaps).
  static bool runs_after(const Entry& a, const Entry& b) noexcept;

  /// Pops cancelled entries off the top of the heap.
  void drop_cancelled_top();

  /// Rebuilds the heap without cancelled entries once they dominate it.
  void maybe_compact();

  std::vector<Entry> heap_;
  std::unordered_set<std::uint64_t> live_;  // seqs of pending events
  SimTime now_ = 0;
  std::uint64_t next_seq_ = 1;
};

}  // namespace cohabit::sim
