// The simulation's event log: what happened, when, to whom.
//
// Every process (the human, the robot, the physics contacts) records Events
// here: a simulated time, a kind ("activity-start", "robot-command-end", ...),
// who it concerns ("human", "robot") and ordered key/value details. Details
// are strings; numbers are formatted by the helpers below (integers in
// decimal, doubles in the shortest form that reads back exactly, via
// std::to_chars), so the same run always gives the same bytes.
//
// The log is written as JSON Lines, one object per event, keys in a fixed
// order ("t", "kind", "who", then the details in the order added), every
// detail value a JSON string:
//
//   {"t":120350,"kind":"activity-end","who":"human","name":"cook","observable":"true"}
//
// The JSON is written by hand (sim links only Box2D) with full string
// escaping. hash() is 64-bit FNV-1a over those bytes: two runs that log the
// same events have the same hash, which is what determinism tests compare.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/event_queue.h"
#include "sim/geometry.h"  // format_number()

namespace cohabit::sim {

/// `value` as a JSON string literal, quotes included: ", \ and control
/// characters escaped (\n, \t, ... or \u00XX); other bytes (UTF-8) kept.
[[nodiscard]] std::string json_quote(std::string_view value);

/// Something that happened in the simulation.
struct Event {
  SimTime time = 0;   ///< simulated milliseconds
  std::string kind;   ///< what happened, e.g. "human-arrive"
  std::string who;    ///< "human", "robot", or "" for the home itself
  /// Further facts, in order, as strings.
  std::vector<std::pair<std::string, std::string>> details;

  /// Appends a string detail; returns *this for chaining.
  Event& with(std::string key, std::string value);
  /// Appends a string detail (a literal must not turn into a bool).
  Event& with(std::string key, const char* value);
  /// Appends a double detail, formatted by format_number() (sim/geometry.h).
  Event& with(std::string key, double value);
  /// Appends an integer detail in decimal.
  Event& with(std::string key, std::int64_t value);
  /// Appends an integer detail in decimal.
  Event& with(std::string key, int value) { return with(std::move(key), std::int64_t{value}); }
  /// Appends "true" or "false".
  Event& with(std::string key, bool value);

  /// The value of detail `key`, or "" if there is none.
  [[nodiscard]] std::string detail(std::string_view key) const;

  /// The event as one JSON object, without a newline.
  [[nodiscard]] std::string to_json() const;
};

/// Append-only record of events, in the order recorded.
class EventLog {
 public:
  /// Appends `event` and returns a reference to the stored copy.
  Event& record(Event event);

  /// Appends an event with no details yet and returns it, so details can be
  /// chained: `log.record(t, "activity-start", "human").with("name", n);`.
  /// The reference is valid until the next record().
  Event& record(SimTime time, std::string kind, std::string who);

  /// Every event, in order.
  [[nodiscard]] const std::vector<Event>& events() const noexcept { return events_; }

  /// The events of one kind, in order (copies).
  [[nodiscard]] std::vector<Event> of_kind(std::string_view kind) const;

  /// Number of events.
  [[nodiscard]] std::size_t size() const noexcept { return events_.size(); }

  /// The whole log as JSON Lines (one object and a '\n' per event).
  [[nodiscard]] std::string to_jsonl() const;

  /// Writes to_jsonl() to `out`.
  void write_jsonl(std::ostream& out) const;

  /// 64-bit FNV-1a hash of to_jsonl().
  [[nodiscard]] std::uint64_t hash() const;

 private:
  std::vector<Event> events_;
};

}  // namespace cohabit::sim
