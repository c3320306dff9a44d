// Injected faults: things that go wrong in the home at a set time, to see how the robot copes.
//
// A scenario's `faults:` section (docs/simulator.md, "Faults") becomes a list of FaultDefs; the
// Faults process (owned by HomeSim) schedules each at its time and undoes it when it is over:
//
//   block-door     the door's passage is closed: the Navigator routes around it (or finds no
//                  route) and a static edge across the opening stops whoever is already on the
//                  way through, for duration_ms;
//   kill-sensor    the sensor reports nothing (its last report stands) from at_ms, for good or
//                  until at_ms + duration_ms, when it reports its state again;
//   stall-wheels   the robot's wheels do not turn for duration_ms: a drive under way stops and
//                  fails ("wheels stalled"), a new one fails at once, a clean under way pauses;
//   human-lingers  the human stays duration_ms longer in an activity: the one she is at (or
//                  walking to) at at_ms, or, when `target` names one, the first activity of that
//                  name that is under way at or begins after at_ms.
//
// Every start and end is logged (who = "", kinds fault-start and fault-end, detail `fault` the
// kind's name, then the target and the times), so a run's log says what was done to it. Faults
// draw nothing at random and schedule nothing when there are none: a scenario without faults
// runs exactly as before.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/event_queue.h"
#include "sim/floor_plan.h"

namespace cohabit::sim {

class EventLog;
class Human;
class Navigator;
class Robot;
class Sensors;
struct SensorDef;
struct SimContext;
class World;

/// What goes wrong.
enum class FaultKind { block_door, kill_sensor, stall_wheels, human_lingers };

/// Every FaultKind, in declaration order.
inline constexpr std::array<FaultKind, 4> kFaultKinds = {FaultKind::block_door, FaultKind::kill_sensor,
                                                         FaultKind::stall_wheels, FaultKind::human_lingers};

/// "block-door", "kill-sensor", "stall-wheels" or "human-lingers".
[[nodiscard]] std::string_view to_string(FaultKind kind) noexcept;

/// The kind with that name, or nullopt.
[[nodiscard]] std::optional<FaultKind> fault_kind_from_string(std::string_view name) noexcept;

/// The latest start and the longest duration of a fault: a week (the longest run), so that
/// at_ms + duration_ms stays far inside the millisecond clock.
inline constexpr SimTime kMaxFaultMs = 7LL * 24 * 60 * 60'000;

/// One fault. Start from the defaults and set what differs, as with Box2D's definitions.
struct FaultDef {
  FaultKind kind = FaultKind::block_door;  ///< what goes wrong
  SimTime at_ms = 0;                       ///< when (simulated ms since the start)
  /// block-door, stall-wheels: how long; human-lingers: how much longer she stays;
  /// kill-sensor: how long it stays dead (0: for good).
  SimTime duration_ms = 10 * 60'000;
  /// block-door: the door; kill-sensor: the sensor; human-lingers: the activity ("": the current
  /// one); stall-wheels: unused.
  std::string target;
  int line = 0;  ///< source line of the fault's entry (0: none)
  int col = 0;   ///< source column (0: none)
};

/// "block-door kitchen-door at 20 min for 15 min", the way summaries name a fault.
[[nodiscard]] std::string describe(const FaultDef& fault);

/// Every problem with `faults` in a home with `plan` and `sensors`, in fault order, each at the
/// fault's line/col: a door or sensor the home lacks, a start or duration outside 0 .. kMaxFaultMs
/// (a duration of 0 only for kill-sensor, for good). Activities are the agenda's business and are
/// not checked here.
[[nodiscard]] std::vector<PlanError> validate_faults(const FloorPlan& plan, const std::vector<SensorDef>& sensors,
                                                     const std::vector<FaultDef>& faults);

/// What became of one fault.
struct FaultRecord {
  SimTime started_ms = -1;  ///< when it took effect (-1: not yet, or never)
  SimTime ended_ms = -1;    ///< when it was over (-1: not yet, or never: a sensor dead for good)
  std::string detail;       ///< human-lingers: the activity it lengthened
};

/// The faults of one home run, owned by HomeSim.
class Faults {
 public:
  /// Faults `defs` (validate_faults() must accept them: throws std::invalid_argument with the
  /// first problem otherwise) acting on the processes of one HomeSim; all must outlive it.
  Faults(SimContext ctx, Navigator& nav, Sensors& sensors, Robot& robot, Human& human, std::vector<FaultDef> defs,
         const std::vector<SensorDef>& sensor_defs);
  Faults(const Faults&) = delete;
  Faults& operator=(const Faults&) = delete;

  /// Starts the faults due now and schedules the others (nothing at all without faults). Call
  /// once, after the human started and before the sensors' first sample.
  void start();

  /// The faults, as given.
  [[nodiscard]] const std::vector<FaultDef>& defs() const noexcept { return defs_; }
  /// Per fault, what became of it so far.
  [[nodiscard]] const std::vector<FaultRecord>& records() const noexcept { return records_; }

 private:
  void begin(std::size_t i);
  void finish(std::size_t i);
  /// Ends human-lingers fault i once activity `index` is over.
  void watch_linger(std::size_t i, std::size_t index);
  /// Logs fault-start or fault-end of fault i.
  void log(std::size_t i, const char* kind);

  std::vector<FaultDef> defs_;
  std::vector<FaultRecord> records_;
  std::vector<int> passage_;  // block-door: the World's passage id while closed
  std::vector<int> door_;     // block-door: the door's index; kill-sensor: the sensor's
  const FloorPlan& plan_;
  EventQueue& queue_;
  World& world_;
  Navigator& nav_;
  Sensors& sensors_;
  Robot& robot_;
  Human& human_;
  EventLog& log_;
};

}  // namespace cohabit::sim
