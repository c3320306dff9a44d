// Driving the physics world from the event queue, and what the processes share.
//
// Motion owns the physics clock: while some agent has a route it schedules
// World::step() every step_ms on the EventQueue, and when all have stopped it
// schedules nothing (docs/simulator.md, "The physics world"). Each move()
// carries the mover's callbacks: on_arrival when the World reports the agent
// arrived (or gave up, reached == false) and an optional on_step after every
// physics step the agent moved in (the robot drains its battery there).
// Robot-human contacts go to one contact handler. Times handed to callbacks
// are event-queue times (queue.now()), which is what the log records.
//
// SimContext bundles the references a process (sim/human.h, sim/robot.h)
// needs; resolve_place() turns a place name (a room, an item or "dock") into
// a point and a room.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/event_log.h"
#include "sim/event_queue.h"
#include "sim/floor_plan.h"
#include "sim/geometry.h"
#include "sim/home_state.h"
#include "sim/navigation.h"
#include "sim/world.h"

namespace cohabit::sim {

/// Called when a move ends (Arrival::time_ms is world time; use queue.now()).
using ArrivalHandler = std::function<void(const Arrival&)>;

/// Schedules physics steps only while something moves and routes arrivals.
class Motion {
 public:
  /// Drives `world` from `queue`; both must outlive this object.
  Motion(EventQueue& queue, World& world)
      : queue_(queue), world_(world), handlers_(world.robot_count() + 1), moved_(handlers_.size()) {}
  Motion(const Motion&) = delete;
  Motion& operator=(const Motion&) = delete;

  /// Sends `agent` along `waypoints` at `speed` (default: its own speed);
  /// `on_arrival` runs once when it arrives or gives up; `on_step`, if given,
  /// runs after every physics step while it moves. Replaces a current move of
  /// that agent without calling its handler.
  void move(Agent agent, std::vector<Vec2> waypoints, ArrivalHandler on_arrival,
            std::function<void()> on_step = {}, std::optional<double> speed = {});

  /// Stops `agent` at once; its handlers are dropped, none is called.
  void stop(Agent agent);

  /// Handler for robot-human contacts (called after the step they began in).
  void on_contact(std::function<void(const Contact&)> handler) { on_contact_ = std::move(handler); }

  /// Handler run after every physics step, after arrivals and contacts.
  void after_step(std::function<void()> handler) { after_step_ = std::move(handler); }

  /// Number of physics steps run so far.
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }

 private:
  struct Handlers {
    ArrivalHandler on_arrival;
    std::function<void()> on_step;
  };

  /// Schedules the next physics step unless one is pending.
  void ensure_ticking();

  /// One physics step and its aftermath.
  void tick();

  EventQueue& queue_;
  World& world_;
  /// The agent of World::slot() `slot`.
  static Agent agent_at(std::size_t slot) noexcept;

  std::vector<Handlers> handlers_;  // by World::slot()
  std::vector<char> moved_;         // by World::slot(): moving before this tick's step (no allocation per tick)
  std::function<void(const Contact&)> on_contact_;
  std::function<void()> after_step_;
  bool ticking_ = false;
  std::size_t steps_ = 0;
};

/// The references a process works with; all must outlive the process.
struct SimContext {
  const FloorPlan& plan;  ///< the home
  EventQueue& queue;      ///< the clock
  World& world;           ///< positions
  const Navigator& nav;   ///< routes
  Motion& motion;         ///< the physics clock
  HomeState& state;       ///< everything else
  EventLog& log;          ///< what happened
};

/// A place resolved to a point.
struct PlaceSpot {
  Vec2 at;       ///< where to stand
  int room = -1; ///< index of the room containing it (-1: none)
};

/// The point of place `name`: an item's position, a room's interior_point(),
/// or the dock's position for "dock"; nullopt for an unknown name.
[[nodiscard]] std::optional<PlaceSpot> resolve_place(const FloorPlan& plan, std::string_view name);

/// Where robot number `k` parks at the dock (several robots, each its own bay): bay 0 is the
/// dock's position; the others stand on rings of kDockBaySpacing, twice and three times that
/// around it, tried from square to the way into its room (the line from the dock to the room's
/// interior point) in 5-degree steps on either side, each kept when it is inside the room, 0.3 m
/// (a robot's radius and 13 cm) from every wall, and a robot's width and 2 cm from the way out
/// and from the bays before it: a robot leaving the dock passes every bay. nullopt without a
/// dock, or when the room has no place for bay k. Deterministic: the same plan, the same bays.
[[nodiscard]] std::optional<Vec2> dock_bay(const FloorPlan& plan, std::size_t k);

/// Metres between two robots' bays at the dock: two 0.17 m discs with room to spare.
inline constexpr double kDockBaySpacing = 0.4;

/// The name of the room containing `p`, or "" if none.
[[nodiscard]] std::string room_name_at(const FloorPlan& plan, Vec2 p);

}  // namespace cohabit::sim
