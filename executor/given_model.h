// Layer-2 parameters written in a scenario, as the paper's recognizer was given its models.
//
//   scenario `recognizer: model:` --app/loader--> GivenActivityModel (names, numbers, file positions)
//     --check_given_model(layout)--> errors naming the file position of each unknown name
//     --needs_training--> train the rest by counting (executor/recognizer_training.h), or not at all
//     --apply_given_model(layout, learned?)--> the BernoulliHmm layer 2 runs
//     --(refine > 0) Baum-Welch on the training mornings' readings, labels unused--> refined
//
// Each part given replaces the learned one: the initial distribution, the chain (P(the same
// activity the next minute), the rest of the row spread evenly over the other activities) and the
// emission row of each activity listed. Training runs only when some part is left to learn; a
// model given whole needs no simulated day. Feature names are those of the layout's columns:
// `on:SENSOR`, `changed:SENSOR`, `room:ROOM`, `action:NAME` (feature_names).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "recognition/hmm_learning.h"

namespace cohabit::executor {

struct RecognizerLayout;

/// A name and a number as written, with where (line and column 0 when not from a file).
struct GivenValue {
  std::string name;
  double value = 0.0;
  int line = 0;
  int col = 0;
};

/// One activity's emission row: P(feature on in a minute) for the features listed.
struct GivenEmission {
  std::string activity;
  int line = 0;
  int col = 0;
  std::vector<GivenValue> on;
};

/// The parts of layer 2 a scenario gives (docs/recognition.md, "Layer-2 parameters in a scenario").
struct GivenActivityModel {
  /// P(activity at the first minute); unlisted activities get 0 when any is listed. Empty: learned
  /// (or uniform when nothing is learned).
  std::vector<GivenValue> initial;
  /// P(the same activity the next minute) for every activity...
  std::optional<double> stay_all;
  /// ... or per activity (overrides stay_all for those listed).
  std::vector<GivenValue> stay;
  /// P(on) of a feature an emission row does not list.
  double otherwise = 0.05;
  std::vector<GivenEmission> emissions;
  /// Baum-Welch iterations after the parts are put in, on the sensor readings of the training
  /// mornings with their labels unused (0: none): the written model adapted to the home as a robot
  /// could adapt it where nobody annotates anything.
  int refine = 0;

  /// Whether the scenario gives any part.
  [[nodiscard]] bool any() const {
    return !initial.empty() || stay_all || !stay.empty() || !emissions.empty() || refine > 0;
  }
};

/// The most Baum-Welch iterations `refine` may ask for.
inline constexpr int kMaxRefineIterations = 1000;

/// The names of the layout's feature columns, in column order (`instantaneous` = the rule layer's
/// action names, recognition::RuleLayer::names()).
[[nodiscard]] std::vector<std::string> feature_names(const RecognizerLayout& layout,
                                                     const std::vector<std::string>& instantaneous);

/// A problem with a given model: the message and where it was written.
struct GivenModelError {
  std::string message;
  int line = 0;
  int col = 0;
};

/// Unknown activities or features (with the nearest name), repeated ones, a stay given for some
/// activities only with no `stay` for the rest... everything apply_given_model would refuse.
[[nodiscard]] std::vector<GivenModelError> check_given_model(const GivenActivityModel& given,
                                                             const RecognizerLayout& layout);

/// Whether some part is left to learn: an activity without an emission row or without a stay.
[[nodiscard]] bool needs_training(const GivenActivityModel& given, const RecognizerLayout& layout);

/// The model layer 2 runs: `learned` (may be null only when !needs_training) with the given parts
/// put in. Throws std::invalid_argument for what check_given_model reports.
[[nodiscard]] recognition::BernoulliHmm apply_given_model(const GivenActivityModel& given, const RecognizerLayout& layout,
                                                          const recognition::BernoulliHmm* learned);

}  // namespace cohabit::executor
