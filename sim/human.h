// The human: lives out an agenda of activities in the home.
//
// An agenda is a list of Activities, done in order. For each one the human
// walks (physically, through the World, along a Navigator route at the
// human's speed) to the activity's place (a room's interior point, or an item's
// position moved off the walls so that she stands clear of them, sim::clear_of_outline()),
// then performs it for its duration and applies its effects:
//
//   - at the start: the activity becomes HomeState::human_activity, its
//     appliance (if any) is switched on, and a drink request, if it has one,
//     raises HomeState::human_wants_drink;
//   - at the end: the activity's dirt is added to the room it happened in,
//     the appliance is switched off, human_activity is cleared, and the
//     on_activity_end callback runs (the executor will turn observable
//     completions into observations).
//
// With Activity::walk_within_duration the walk counts within the duration (the
// activity ends `duration` after the walk began), which keeps the human on a
// planner's timeline; by default the full duration is spent at the place.
//
// Durations follow a DurationModel: exact (as written), or normal around the
// written duration with a relative sigma (at most kMaxRelativeSigma), drawn from
// the "human" RNG stream and clamped to at least one second and at most
// kMaxActivityMs. Every draw is made when the human is
// built, in agenda order, so they do not depend on walking times.
//
// If the robot blocks the way (the World reports reached == false) the human
// waits a second and re-plans, up to three times, then performs the activity
// where it stands. A door closed by an injected fault (sim/faults.h) that
// leaves her no route makes her wait for it, looking again every 10 s
// (human-blocked with `door-closed`); linger() makes an activity last longer. Events logged (who = "human"): human-walk-start,
// human-blocked, human-arrive, activity-start, activity-end, agenda-done.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/event_queue.h"
#include "sim/motion.h"
#include "sim/rng.h"

namespace cohabit::sim {

/// One entry of the human's agenda.
struct Activity {
  std::string name;          ///< e.g. "cook", "watch-tv"
  std::string place;         ///< a room or item name
  SimTime duration = 0;      ///< milliseconds, as planned
  double dirt = 0;           ///< added to the room where it happens, at its end
  bool drink_request = false;  ///< the human asks for a drink when it starts
  std::string appliance;     ///< item switched on during the activity ("" : none)
  bool observable = false;   ///< whether sensors see it (for the executor)
  /// If true the walk to `place` counts within `duration`: the activity ends `duration` after
  /// the walk began (at once on arrival if the walk took longer), as a planner's action does.
  bool walk_within_duration = false;
  /// When not empty, how long it is planned to last is uncertain: one of these (milliseconds,
  /// probability), drawn once per run from the "human" stream (the planner's distribution,
  /// docs/planner.md D1); the DurationModel then applies around the drawn one. Empty: `duration`.
  std::vector<std::pair<SimTime, double>> choices = {};
};

/// The widest relative spread of activity durations a model may have (a scenario's `sigma:`,
/// `cohabit run --sigma`): beyond it a draw is noise, not a duration.
inline constexpr double kMaxRelativeSigma = 10.0;

/// The longest activity, written or drawn (about 31 700 years): an agenda of thousands of them
/// still ends within what the millisecond clock holds. Longer draws are clamped to it.
inline constexpr SimTime kMaxActivityMs = 1'000'000'000'000'000;

/// How actual activity durations relate to the agenda's.
struct DurationModel {
  /// exact: as written; normal: N(d, (sigma * d)^2), at least 1 s.
  enum class Kind { exact, normal };
  Kind kind = Kind::exact;      ///< which model
  double relative_sigma = 0.1;  ///< standard deviation as a fraction of the duration
};

/// Beyond her radius, how far from the walls the human stands at an item, metres: a wall has a
/// thickness (0.09 m on the map) that her disc should not overlap, and she uses a sink from in
/// front of it, not from inside the wall.
inline constexpr double kWallStandOff = 0.15;

/// Where a human of `radius` stands for an activity at `place`: resolve_place(), an item's
/// position moved into its room until it is radius + kWallStandOff from every wall
/// (clear_of_outline(); as it was in a room too narrow for that). nullopt for an unknown place.
[[nodiscard]] std::optional<PlaceSpot> standing_spot(const FloorPlan& plan, std::string_view place, double radius);

/// Called when an activity ends, with the queue time.
using ActivityEndHandler = std::function<void(const Activity&, SimTime)>;

/// The human process.
class Human {
 public:
  /// A human who will do `agenda`; draws come from `rng.stream("human")`.
  /// Nothing happens until start().
  Human(SimContext ctx, RngStreams& rng, std::vector<Activity> agenda,
        DurationModel durations = {});

  /// Begins the agenda now (at queue.now()). Throws std::logic_error if
  /// already started.
  void start();

  /// Sets the callback run at every activity end.
  void on_activity_end(ActivityEndHandler handler) { on_end_ = std::move(handler); }

  /// The agenda.
  [[nodiscard]] const std::vector<Activity>& agenda() const noexcept { return agenda_; }

  /// Per activity of the agenda, how long it will really last (ms, the walk to it included when
  /// Activity::walk_within_duration): the truth an oracle is told, never a recognizer.
  [[nodiscard]] const std::vector<SimTime>& true_durations() const noexcept { return drawn_; }

  /// Index of the current activity (walking to it or doing it);
  /// agenda().size() once done.
  [[nodiscard]] std::size_t current() const noexcept { return index_; }

  /// True once every activity has ended.
  [[nodiscard]] bool done() const noexcept { return started_ && index_ >= agenda_.size(); }

  /// True while performing (not walking to) an activity.
  [[nodiscard]] bool performing() const noexcept { return performing_; }

  /// The current activity (walking to it or doing it) lasts `extra_ms` longer (an injected
  /// fault); returns when it now ends (-1 while walking: it begins later; then it is counted
  /// from its start). Throws std::logic_error once the agenda is done.
  SimTime linger(SimTime extra_ms);
  /// When the activity being performed ends (meaningful while performing()).
  [[nodiscard]] SimTime activity_end_ms() const noexcept { return end_ms_; }

 private:
  /// Walks to activity index_ (or finishes the agenda).
  void begin_next();

  /// Plans and starts the walk to the current activity's place.
  void walk();

  /// The World reported the end of a walk.
  void arrived(const Arrival& a);

  /// Starts performing the current activity where the human stands.
  void perform(bool reached);

  /// Ends the current activity and moves on.
  void finish(SimTime actual);

  /// The actual duration of `a` under the duration model.
  SimTime draw_duration(const Activity& a);
  std::vector<SimTime> drawn_;  // per activity: its duration, drawn at construction

  SimContext ctx_;
  std::mt19937_64& rng_;
  std::vector<Activity> agenda_;
  DurationModel durations_;
  ActivityEndHandler on_end_;
  std::size_t index_ = 0;
  bool started_ = false;
  bool performing_ = false;
  int attempts_ = 0;
  PlaceSpot target_;
  std::string room_;  // where the current activity happens
  SimTime walk_start_ = 0;  // when the walk to the current activity began
  SimTime extra_ms_ = 0;    // lingering added to the current activity
  EventHandle end_event_;   // the end of the activity being performed
  SimTime end_ms_ = 0;      // when it is due
  SimTime actual_ms_ = 0;   // how long it lasts
};

}  // namespace cohabit::sim
