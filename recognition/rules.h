// Layer 1 of the activity recognizer: instantaneous actions from rules over sensors and places.
//
// The paper's recognizer (Cirillo, Karlsson & Saffiotti, ICAPS 2009, "Plan recognition module")
// starts with a rule-based layer: "the presence of the user in the kitchen and the fact that the
// fridge door is open let us infer that the human is using the fridge". Here:
//
//   sensor readings (one bool per named sensor, each time slice)
//     -> PlaceTracker: the room of the most recent motion firing (where the human is)
//     -> RuleLayer::evaluate(sensors, place): one flag per instantaneous action
//     -> layer 2 (recognition/hmm*), which turns the flags into activity evidence.
//
// Both classes are built from names (the scenario's sensor list, its rules) and check them once:
// every problem is collected in errors() instead of throwing at the first, so a scenario loader
// can report all of them. A rule with an error never fires. Neither class ever sees the
// simulator's ground truth, only sensor readings.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohabit::recognition {

/// One literal of a rule: sensor `sensor` reads `value` (true = on / open / pressed).
struct Condition {
  std::string sensor;
  bool value = true;
};

/// `action` holds in a slice when every condition in `all` holds and, if `place` is given, the
/// human is in that room. Several rules may name the same action: it holds when any of them does.
struct Rule {
  std::string action;
  std::vector<Condition> all;
  std::optional<std::string> place;
};

/// The rule base, compiled against a sensor list.
class RuleLayer {
 public:
  /// `sensors`: the sensor names, in the order of the reading vectors given to evaluate().
  RuleLayer(std::vector<std::string> sensors, std::vector<Rule> rules);

  /// Every problem found in the sensor list and the rules (empty: all good). Messages name the
  /// rule by position and action: `rule 2 (use-fridge): unknown sensor 'fridge-dor'`.
  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }
  [[nodiscard]] bool ok() const { return errors_.empty(); }

  /// The instantaneous actions, in order of first appearance in the rules; evaluate() returns one
  /// flag per name, at the same index.
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] const std::vector<std::string>& sensors() const { return sensors_; }
  /// The index of action `name` in names(), if any.
  [[nodiscard]] std::optional<std::size_t> index_of(std::string_view name) const;

  /// Which instantaneous actions hold given one slice's readings (`sensor_on[i]` for sensors()[i])
  /// and the human's place ("" when unknown: rules with a place then do not hold). Throws
  /// std::invalid_argument when `sensor_on` has the wrong size.
  [[nodiscard]] std::vector<bool> evaluate(const std::vector<bool>& sensor_on, std::string_view place) const;

 private:
  struct Literal {
    std::size_t sensor;
    bool value;
  };
  struct Compiled {
    std::size_t action;
    std::vector<Literal> all;
    std::optional<std::string> place;
  };

  std::vector<std::string> sensors_;
  std::vector<std::string> names_;
  std::vector<Compiled> rules_;  ///< the rules without errors
  std::vector<std::string> errors_;
};

/// A motion (presence) sensor and the room it watches.
struct MotionSensor {
  std::string sensor;
  std::string room;
};

/// When a firing elsewhere moves the tracked place. A false alarm is one short pulse; a person
/// arriving somewhere moves, and the room's sensor stays on or fires again within seconds.
struct PlaceConfirmation {
  /// Onsets in the new room needed to move there (1: the first one moves the place) ...
  int onsets = 1;
  /// ... all within this many milliseconds of update() time;
  std::int64_t window_ms = 0;
  /// or one onset whose sensor has stayed on this long (0: onsets only).
  std::int64_t held_ms = 0;
};

/// Tracks the human's room from motion sensors: the room of the most recent motion firing (a
/// sensor turning on), or, with a PlaceConfirmation of two onsets, of the most recent room that
/// fired twice within the window. Presence sensors go quiet while a person sits still, so the
/// place is kept until another room's sensor fires, not dropped when the sensor turns off.
class PlaceTracker {
 public:
  /// `sensors`: all sensor names, in reading-vector order (as for RuleLayer); `motion`: which of
  /// them are motion sensors and where. Unknown or repeated sensor names go to errors().
  PlaceTracker(std::vector<std::string> sensors, std::vector<MotionSensor> motion, PlaceConfirmation confirm = {});

  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }
  [[nodiscard]] bool ok() const { return errors_.empty(); }

  /// Takes one slice's readings and returns the current place ("" until a motion sensor fired).
  /// When several sensors turn on in the same slice, the first one (in `motion` order) watching
  /// a room other than the current one wins: the human moved, and a tie has to go somewhere
  /// deterministic. A sensor already on at the first slice counts as turning on. Throws
  /// std::invalid_argument when `sensor_on` has the wrong size.
  /// `now_ms` (non-decreasing) matters only with a confirmation of more than one onset; call
  /// again with unchanged readings and a later time to let a sensor held on confirm. The first
  /// place is taken at the first onset anywhere (nothing better is known).
  const std::string& update(const std::vector<bool>& sensor_on, std::int64_t now_ms = 0);

  /// The current place ("" when unknown).
  [[nodiscard]] const std::string& place() const { return place_; }

  /// Forgets the place and the previous readings.
  void reset();

 private:
  struct Watch {
    std::size_t sensor;
    std::string room;
  };

  std::size_t sensor_count_ = 0;
  std::vector<Watch> watches_;  ///< the valid entries of `motion`
  std::vector<bool> was_on_;    ///< per watch, its reading in the previous slice
  PlaceConfirmation confirm_;
  std::vector<std::vector<std::int64_t>> onsets_;  ///< per watch, its recent onset times
  std::vector<std::int64_t> on_since_;             ///< per watch, when it last turned on
  std::string place_;
  std::vector<std::string> errors_;
};

}  // namespace cohabit::recognition
