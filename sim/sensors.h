// Synthetic PEIS-style sensors: what the home's sensors report, with noise.
//
// Four kinds, each placed on a target of the floor plan and driven by the
// simulated human (docs/simulator.md, "Sensors"):
//
//   motion     a PIR per room: on while the human walks in the room (or
//              stands idle or does an active activity there); while the human
//              rests (an activity whose place is a bed or couch) it fires on
//              only a fraction of samples (SensorDef::still_fraction), because
//              a PIR sees movement, not presence;
//   pressure   a mat under an item: on while the human performs an activity
//              whose place is the item, or stands within its footprint;
//   contact    on an item (fridge, cupboard): open for open_ms when an
//              activity at or using the item starts and again when it ends,
//              and while the robot's get-drink runs at it (a fridge); on a
//              door: on while the human's disc overlaps the door opening;
//   appliance  on while HomeState::appliance_on(target).
//
// That noiseless value is the sensor's truth. Each sensor samples it every
// period_ms; between samples the position-driven parts (walking, footprints,
// door openings) are latched after every physics step, so a person crossing
// a door in half a second is not lost between two samples (the physics clock
// is only observed, never scheduled: sensors add no physics steps).
//
// Noise (SensorNoise, given at noise scale 1; the scenario knob `noise`
// multiplies miss, false alarms and latency; 0 gives perfect sensors): a true
// "on" sample reads "off" with probability miss; a true "off" sample reads
// "on" with the probability that a Poisson process of false_alarms_per_hour
// fires within one period (a pulse one sample long); every change of the
// sampled value is reported latency_ms later (scheduled on the EventQueue).
//
// Every draw comes from the sensor's own stream, "sensors/<name>"
// (sim/rng.h), and the number of draws per sample is fixed (motion two,
// others one) whatever the truth, so sensors never change the human's or the
// robot's draws, nor each other's. Reported changes are kept as
// SensorReadings and logged as "sensor" events (who "", details name, on).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "sim/event_queue.h"
#include "sim/floor_plan.h"
#include "sim/geometry.h"
#include "sim/motion.h"
#include "sim/rng.h"

namespace cohabit::sim {

class Human;
class Robot;

/// What a sensor measures.
enum class SensorKind { motion, pressure, contact, appliance };

/// Every SensorKind, in declaration order.
inline constexpr std::array<SensorKind, 4> kSensorKinds = {SensorKind::motion, SensorKind::pressure,
                                                           SensorKind::contact, SensorKind::appliance};

/// "motion", "pressure", "contact" or "appliance".
[[nodiscard]] std::string_view to_string(SensorKind kind) noexcept;

/// The kind with that name, or nullopt.
[[nodiscard]] std::optional<SensorKind> sensor_kind_from_string(std::string_view name) noexcept;

/// The documented ranges of the sensors' numbers (docs/simulator.md, "Sensors"), enforced by
/// validate_sensors() and the Sensors process, so that no product of them overflows the clock:
/// the noise knob at most kMaxNoise, false alarms at most kMaxFalseAlarmsPerHour, a latency or an
/// open time at most kMaxSensorDelayMs, a period from kMinSensorPeriodMs to kMaxSensorDelayMs,
/// and at most kMaxSensors sensors in a home.
inline constexpr double kMaxNoise = 100.0;
inline constexpr double kMaxFalseAlarmsPerHour = 3600.0;
inline constexpr SimTime kMaxSensorDelayMs = 3'600'000;
inline constexpr SimTime kMinSensorPeriodMs = 50;
inline constexpr std::size_t kMaxSensors = 1000;

/// The noise of one sensor at noise scale 1; the scenario knob multiplies miss, false alarms and
/// latency (not the period).
struct SensorNoise {
  double miss = 0.0;                   ///< probability a true "on" sample reads "off"
  double false_alarms_per_hour = 0.0;  ///< spurious "on" pulses while truly off
  SimTime latency_ms = 0;              ///< delay of every reported change
  SimTime period_ms = 1000;            ///< sampling period (not scaled)
};

/// The default noise of a kind at scale 1 (docs/simulator.md, "Sensors"): motion 0.15 / 2 per
/// hour / 2 s / 1 s, pressure 0.05 / 0.5 / 1 s / 1 s, contact 0.02 / 0.2 / 0.5 s / 1 s,
/// appliance 0.01 / 0.1 / 3 s / 2 s.
[[nodiscard]] SensorNoise default_noise(SensorKind kind) noexcept;

/// `noise` under knob `scale` (>= 0): miss x scale (at most 1), false alarms x scale, latency x
/// scale rounded to the millisecond, the period unchanged.
[[nodiscard]] SensorNoise scaled(const SensorNoise& noise, double scale) noexcept;

/// Default SensorDef::still_fraction.
inline constexpr double kDefaultStillFraction = 0.05;
/// Default SensorDef::open_ms.
inline constexpr SimTime kDefaultOpenMs = 20'000;

/// One sensor of the home.
struct SensorDef {
  std::string name;                       ///< unique among sensors, e.g. "pir-kitchen"
  SensorKind kind = SensorKind::motion;   ///< what it measures
  /// motion: a room; pressure, appliance: an item; contact: an item or a door.
  std::string target;
  SensorNoise noise;                      ///< at noise scale 1
  /// motion: chance that a sample sees the human while resting (an activity at a bed or couch).
  /// This is the PIR's physics, not noise: it holds at noise 0 too.
  double still_fraction = kDefaultStillFraction;
  /// contact on an item: how long it is open at the start and at the end of an activity there.
  SimTime open_ms = kDefaultOpenMs;
  int line = 0;  ///< source line of the sensor's entry (0: none)
  int col = 0;   ///< source column (0: none)
};

/// The name a sensor gets when none is written: pir-, mat-, contact- or appliance-<target>.
[[nodiscard]] std::string default_sensor_name(SensorKind kind, std::string_view target);

/// A sensor of `kind` on `target` with the derived name and the kind's default noise.
[[nodiscard]] SensorDef make_sensor(SensorKind kind, std::string target);

/// Every problem with `sensors` on `plan`, in sensor order, each with the sensor's line/col:
/// missing or duplicate names, a target the home lacks or of the wrong sort (motion: a room;
/// pressure, appliance: an item; contact: an item or a door), a miss or still fraction outside
/// [0, 1], false-alarm rates, latencies, open times and periods outside their ranges (above),
/// more than kMaxSensors sensors.
[[nodiscard]] std::vector<PlanError> validate_sensors(const FloorPlan& plan,
                                                      const std::vector<SensorDef>& sensors);

/// A reported change of one sensor's state.
struct SensorReading {
  SimTime time_ms = 0;  ///< when it was reported (queue time)
  int sensor = -1;      ///< index into Sensors::defs()
  bool on = false;      ///< the new reported state
};

/// The sensors of one home, owned by HomeSim and sampled by their own event on the EventQueue.
class Sensors {
 public:
  /// Sensors `defs` (validate_sensors() must accept them: throws std::invalid_argument with the
  /// first problem otherwise) reading the world, state and processes of `ctx`, with noise knob
  /// `noise` (>= 0, finite). Nothing is sampled until start().
  Sensors(SimContext ctx, RngStreams& rng, const Human& human, const Robot& robot,
          std::vector<SensorDef> defs, double noise);
  Sensors(const Sensors&) = delete;
  Sensors& operator=(const Sensors&) = delete;

  /// Watches another robot too (a home with several robots): a fridge's contact sensor fires
  /// while any watched robot takes the drink at it. Call before start().
  void also_watch(const Robot& robot) { robots_.push_back(&robot); }

  /// Takes the first sample of every sensor now and keeps sampling every period. Does nothing
  /// without sensors. Throws std::logic_error if already started.
  void start();

  /// Latches what happened during the physics step that just ended (HomeSim calls it after every
  /// step; it schedules nothing).
  void observe_step();

  /// Kills sensor `sensor` (an injected fault: it goes on sampling, drawing what it always
  /// draws, but reports nothing, so its last report stands) or brings it back, reporting its
  /// state at once if it differs from that last report.
  void set_dead(int sensor, bool dead);
  /// True while sensor `sensor` is dead.
  [[nodiscard]] bool dead(int sensor) const { return at(sensor).dead; }

  /// The sensors, as given.
  [[nodiscard]] const std::vector<SensorDef>& defs() const noexcept { return defs_; }
  /// Number of sensors.
  [[nodiscard]] std::size_t size() const noexcept { return defs_.size(); }
  /// Index of the sensor called `name`, or -1.
  [[nodiscard]] int index(std::string_view name) const noexcept;
  /// The noise knob.
  [[nodiscard]] double noise_scale() const noexcept { return scale_; }
  /// The noise applied to sensor `sensor`: its SensorNoise under the knob.
  [[nodiscard]] const SensorNoise& effective_noise(int sensor) const { return at(sensor).noise; }

  /// What the sensor reports now (noisy, delayed).
  [[nodiscard]] bool reported(int sensor) const { return at(sensor).reported; }
  /// The noiseless value at the sensor's last sample (for tests and rendering only; a
  /// recognizer must not use it).
  [[nodiscard]] bool truth(int sensor) const { return at(sensor).truth; }
  /// Reported changes since the last call, in time order.
  [[nodiscard]] std::vector<SensorReading> take_readings();
  /// Every reported change so far, in time order.
  [[nodiscard]] const std::vector<SensorReading>& readings() const noexcept { return readings_; }
  /// Where to draw it: the room's centroid (or an interior point), the item, the door's centre.
  [[nodiscard]] Vec2 position(int sensor) const { return at(sensor).position; }
  /// Samples taken so far, all sensors together.
  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }

 private:
  struct Live {
    SensorNoise noise;            // under the knob
    double false_alarm_p = 0.0;   // chance of a false alarm within one period
    std::mt19937_64* rng = nullptr;
    int room = -1;                // motion: the room
    int item = -1;                // pressure, contact, appliance: the item
    Segment door;                 // contact on a door: the opening
    bool on_door = false;
    Rect footprint;               // pressure: the item's footprint
    Vec2 position;
    SimTime next_due = 0;         // time of the next sample
    SimTime open_until = -1;      // contact on an item: open until then
    bool latched = false;         // position-driven truth seen since the last sample
    bool truth = false;           // at the last sample
    bool sampled = false;         // noisy value at the last sample (reported latency later)
    bool reported = false;
    bool dead = false;            // an injected fault: reports nothing
  };
  Vec2 cached_here_{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  int cached_room_ = -1;

  [[nodiscard]] const Live& at(int sensor) const;
  /// Resolves the target of sensor i into live_[i].
  void resolve(std::size_t i);
  /// One sampling event: every sensor due now, then the next event.
  void tick();
  /// room_at() of the human's position, remembered for the last position asked: every sensor
  /// of every sample and every motion step asks, and she mostly stands still.
  int human_room(Vec2 here);
  /// Samples sensor i now.
  void sample(std::size_t i);
  /// The truth of sensor i now; draws its motion stillness.
  bool truth_now(std::size_t i);
  /// The part of sensor i's truth that depends on where the human is (`here`, in `room`, walking
  /// or not); latched between samples.
  [[nodiscard]] bool position_truth(std::size_t i, Vec2 here, int room, bool moving) const;
  /// Opens contacts at activity starts and ends seen since the last look.
  void watch_activities();
  /// Reports that sensor i is now `on`.
  void report(std::size_t i, bool on);

  SimContext ctx_;
  const Human& human_;
  std::vector<const Robot*> robots_;  // the first robot, then those also_watch() added
  std::vector<SensorDef> defs_;
  double scale_;
  std::vector<Live> live_;
  std::vector<SensorReading> readings_;
  std::size_t taken_ = 0;      // readings handed out by take_readings()
  std::size_t samples_ = 0;
  bool started_ = false;
  std::vector<bool> resting_;    // per agenda activity: done at a bed or couch
  std::size_t last_index_ = 0;   // the human's activity index at the last look
  bool last_performing_ = false;
};

}  // namespace cohabit::sim
