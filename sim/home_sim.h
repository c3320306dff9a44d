// A whole simulated home: the clock, the world, the human and the robots.
//
// HomeSim owns one of everything: the EventQueue (the clock), the World (the
// Box2D home), the Navigator, the Motion driver (which schedules the 50 ms
// physics step only while something moves), the HomeState, the EventLog, the
// RngStreams (seeded from the scenario seed), the Human (with the agenda) and
// a Robot per robot body of the world (one unless WorldDef::more_robots adds
// others, each with its own name, figures and battery). Nothing runs until
// start(); then run_until() advances the clock. Commands are given to robot()
// or robot(k) directly, or from their callbacks.
//
// The Sensors (sim/sensors.h) are built from the definition too; they sample
// on their own event, observe every physics step without scheduling any, and
// draw from their own streams, so the human's and the robot's events are the
// same with and without them.
//
// It also keeps the run's summary: metres travelled by each agent,
// robot-human contacts (each logged as a "contact" event, who = ""; with
// several robots it names the robot), the battery, and the simulated
// milliseconds some robot and the human spent in the same room. Rooms only change during physics steps, so the shared time
// is accounted after every step and at every query: exact to one step.
//
// Determinism: the same plan, definition, seed and commands give the same
// event log, byte for byte (EventLog::hash()).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/event_log.h"
#include "sim/event_queue.h"
#include "sim/faults.h"
#include "sim/floor_plan.h"
#include "sim/home_state.h"
#include "sim/human.h"
#include "sim/motion.h"
#include "sim/navigation.h"
#include "sim/rng.h"
#include "sim/robot.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace cohabit::sim {

/// Everything a HomeSim is built from besides the plan.
struct HomeSimDef {
  std::uint64_t seed = 0;                ///< scenario seed for every RNG stream
  std::optional<WorldDef> world;         ///< default: default_world_def(plan)
  NavigatorDef navigator;                ///< route clearance
  std::vector<Activity> agenda;          ///< the human's day
  DurationModel durations;               ///< how actual durations are drawn
  RobotDef robot;                        ///< the (first) robot's figures
  /// Several robots: the figures of each robot after the first, one per WorldDef::more_robots
  /// (of `world`, which must then be given); missing ones are `robot`'s.
  std::vector<RobotDef> more_robots;
  /// The robots' names in the log, the first robot's first; default "robot" for the first and
  /// "robot 2", "robot 3", ... for the others (sim::to_string(Agent)). Names must differ.
  std::vector<std::string> robot_names;
  std::optional<HomeState> initial_state;  ///< default: HomeState::for_plan(plan)
  std::vector<SensorDef> sensors;        ///< the home's sensors (validate_sensors() must accept them)
  double noise = 0.0;                    ///< sensor noise knob: 0 perfect, 1 the SensorNoise as given
  std::vector<FaultDef> faults;          ///< injected faults (validate_faults() must accept them)
};

/// One simulated home run.
class HomeSim {
 public:
  /// Builds everything for `plan` (which validate() should accept). Throws std::invalid_argument
  /// for sensors validate_sensors() rejects, faults validate_faults() rejects, a noise knob
  /// that is negative or not finite, more figures or names than robots, or two robots of one
  /// name. The initial state's more_batteries is filled up with full batteries to the robots.
  HomeSim(FloorPlan plan, HomeSimDef def);
  HomeSim(const HomeSim&) = delete;
  HomeSim& operator=(const HomeSim&) = delete;

  /// Starts the human's agenda, the sensors' sampling and the faults' clocks now (logs
  /// "sim-start"). Call once.
  void start();

  /// Runs every event up to and including time `t`, then sets the clock to t.
  void run_until(SimTime t);

  /// Current simulated time.
  [[nodiscard]] SimTime now() const noexcept { return queue_.now(); }

  /// The home.
  [[nodiscard]] const FloorPlan& plan() const noexcept { return plan_; }
  /// The clock.
  [[nodiscard]] EventQueue& queue() noexcept { return queue_; }
  /// The physics world.
  [[nodiscard]] World& world() noexcept { return *world_; }
  /// The route planner.
  [[nodiscard]] const Navigator& navigator() const noexcept { return nav_; }
  /// The non-geometric state.
  [[nodiscard]] HomeState& state() noexcept { return state_; }
  /// The event log.
  [[nodiscard]] const EventLog& log() const noexcept { return log_; }
  /// The event log, for processes outside sim/ (the executor) to record into.
  [[nodiscard]] EventLog& log() noexcept { return log_; }
  /// The random streams.
  [[nodiscard]] RngStreams& rng() noexcept { return rng_; }
  /// The human.
  [[nodiscard]] Human& human() noexcept { return *human_; }
  /// The (first) robot.
  [[nodiscard]] Robot& robot() noexcept { return *robots_.front(); }
  /// Robot `k` (0 is robot()); throws std::out_of_range past robot_count().
  [[nodiscard]] Robot& robot(std::size_t k) { return *robots_.at(k); }
  /// The number of robots.
  [[nodiscard]] std::size_t robot_count() const noexcept { return robots_.size(); }
  /// Where robot `k` parks at the dock (sim::dock_bay, found once when the home is built);
  /// nullopt without a dock or past robot_count().
  [[nodiscard]] std::optional<Vec2> dock_bay(std::size_t k) const noexcept {
    return k < bays_.size() ? bays_[k] : std::nullopt;
  }
  /// The sensors.
  [[nodiscard]] Sensors& sensors() noexcept { return *sensors_; }
  /// The sensors.
  [[nodiscard]] const Sensors& sensors() const noexcept { return *sensors_; }
  /// The injected faults.
  [[nodiscard]] const Faults& faults() const noexcept { return *faults_; }

  /// Metres the agent has moved (pushes included).
  [[nodiscard]] double distance_travelled(Agent agent) const noexcept {
    return world_->distance_travelled(agent);
  }
  /// Robot-human contacts so far.
  [[nodiscard]] std::size_t contacts() const noexcept { return world_->contact_count(); }
  /// The robot's battery, 0..1.
  [[nodiscard]] double battery() const noexcept { return state_.battery; }
  /// Simulated ms some robot and the human have been in the same room.
  [[nodiscard]] SimTime shared_room_ms();
  /// shared_room_ms() in minutes.
  [[nodiscard]] double shared_room_minutes() { return static_cast<double>(shared_room_ms()) / 60000.0; }

 private:
  /// Accounts the shared-room time since the last update.
  void update_shared();

  FloorPlan plan_;
  EventQueue queue_;
  std::unique_ptr<World> world_;
  Navigator nav_;
  std::unique_ptr<Motion> motion_;
  HomeState state_;
  EventLog log_;
  RngStreams rng_;
  std::unique_ptr<Human> human_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<std::optional<Vec2>> bays_;  // dock_bay(k): a ring search over the walls, done once
  std::unique_ptr<Sensors> sensors_;
  std::unique_ptr<Faults> faults_;
  bool started_ = false;
  SimTime shared_ms_ = 0;
  SimTime shared_since_ = 0;  // time of the last update
  bool sharing_ = false;      // same room at the last update
};

}  // namespace cohabit::sim
