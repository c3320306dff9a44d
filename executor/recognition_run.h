// The recognizer in a `cohabit run`: fed minute by minute, measured against the ground truth.
//
// RecognitionRun owns the recognizer of one run (trained first, executor/recognizer_training.h)
// and, every planner minute, hands it the sensor readings of that minute (sim::Sensors; never
// the simulator's truth) and, with RecognizerConfig::Kind::hmm, passes its completion events to
// the controller (an ActivityEndListener) as the observations the policy branches on. With the oracle the
// controller keeps the human's own activity ends and the recognizer only runs alongside, so a
// run can be scored either way.
//
// Beside the recognizer, and without telling it anything, it reads the truth (the human's
// activity, room and agenda) to score it: one CSV row per minute (recognition.csv) and the
// figures of summary.json: activity accuracy, the minute from which the true agenda stays the
// most probable one, and that minute's delay after the human set out on the first activity that
// tells the true agenda from the others.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "executor/home_recognizer.h"
#include "executor/robot_controller.h"
#include "executor/recognizer_training.h"
#include "executor/scenario_setup.h"
#include "planner/problem.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// How well the recognizer did over a run.
struct RecognitionScore {
  std::size_t slices = 0;              ///< minutes scored (while the human's agenda ran)
  std::size_t activity_correct = 0;    ///< of those, the recognizer's (layer 3) activity was right
  std::size_t hmm_activity_correct = 0;  ///< of those, layer 2's most probable activity was right
  [[nodiscard]] double activity_accuracy() const { return fraction(activity_correct); }
  [[nodiscard]] double hmm_activity_accuracy() const { return fraction(hmm_activity_correct); }
  [[nodiscard]] double fraction(std::size_t n) const {
    return slices == 0 ? 0.0 : static_cast<double>(n) / static_cast<double>(slices);
  }
  /// The minute in which the human set out on the first activity of the true agenda that no
  /// other agenda has at that step: from then on the sensors can tell them apart (nullopt: the
  /// problem has one agenda, the truth is a prefix of another, or the human never got there).
  std::optional<double> divergence_minute;
  /// The minute from which the true agenda is the strictly most probable one to the end.
  std::optional<double> identified_minute;
  /// identified_minute - divergence_minute (negative: the recognizer bet on the true agenda
  /// before the evidence could tell, e.g. from durations, and kept it).
  [[nodiscard]] std::optional<double> delay_minutes() const {
    if (!identified_minute || !divergence_minute) return std::nullopt;
    return *identified_minute - *divergence_minute;
  }
  std::size_t completions = 0;  ///< completion events detected
  TrainingReport training;      ///< what the HMM was learned from
};

/// The recognizer of one run.
class RecognitionRun {
 public:
  /// Trains the recognizer for the scenario. `controller` (may be null) receives the completion
  /// events when the scenario's recognizer is hmm. Throws std::invalid_argument for rules or
  /// agendas the recognizer cannot use.
  /// `training` (may be null) shares the trained HMM between the runs of one scenario.
  RecognitionRun(const planner::Problem& problem, const sim::FloorPlan& plan, const ScenarioDef& scenario,
                 sim::HomeSim& sim, ActivityEndListener* controller, TrainingCache* training = nullptr);

  /// Call after every step of the simulation (`dt` ms just simulated, steps of at most a minute
  /// that meet every minute's end): samples the truth for the score and, when sim.now() ends a
  /// planner minute, runs the recognizer on it.
  void after_step(sim::SimTime dt);

  /// The CSV (header and one row per minute so far).
  [[nodiscard]] std::string csv() const;
  /// The score so far.
  [[nodiscard]] RecognitionScore score() const;
  /// The last slice's agenda posteriors (name, probability), for the frames' side panel.
  [[nodiscard]] const std::vector<recognition::AgendaProbability>& agendas() const { return last_.agendas; }
  /// The recognizer itself (its agenda layer gives the monitor its forecasts).
  [[nodiscard]] const HomeRecognizer& recognizer() const { return *recognizer_; }
  /// The room layer 1 places the human in ("" until a motion sensor fired).
  [[nodiscard]] const std::string& place() const { return last_.place; }
  /// The room followed reading by reading up to this very moment, not to the last slice's end:
  /// the guard that keeps the robot out of her room must not act on a place up to a minute old
  /// (she may have stepped into the hall the robot is about to drive into). Unlike place(), a
  /// move needs kLiveConfirmation (two motion onsets in the new room within 30 s), so a
  /// single false alarm sends no robot away and starts no replan.
  [[nodiscard]] const std::string& live_place() const;
  /// The last slice's most probable activity by layer 3 ("" before the first slice or when
  /// every agenda is over).
  [[nodiscard]] std::string activity() const;
  /// The last slice's most probable activity by layer 2 ("" before the first slice).
  [[nodiscard]] std::string hmm_activity() const;

 private:
  /// Runs one slice (sim.now() ends a planner minute).
  void at_minute();

  const planner::Problem& problem_;
  const sim::FloorPlan& plan_;
  const ScenarioDef& scenario_;
  sim::HomeSim& sim_;
  ActivityEndListener* controller_;
  RecognizerLayout layout_;
  RecognitionScore score_;
  std::unique_ptr<HomeRecognizer> recognizer_;
  RecognizerSlice last_;
  std::string csv_;
  SliceTruth truth_;
  std::vector<bool> true_is_map_;  // per slice: the true agenda strictly most probable
  std::optional<std::size_t> diverging_step_;  // agenda step at which the truth parts from the rest
  // live_place(): its own tracker over the same readings, advanced on demand (a cache of a
  // deterministic function of the readings so far, hence mutable).
  mutable std::unique_ptr<recognition::PlaceTracker> live_;
  mutable std::vector<bool> live_on_;
  mutable std::size_t live_cursor_ = 0;
};

}  // namespace cohabit::executor
