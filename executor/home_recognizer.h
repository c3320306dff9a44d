// The layered recognizer on the simulated home's sensors: what the robot knows of the human.
//
// Data flow, once per planner minute (a slice):
//   sim::Sensors readings (the reported, noisy changes; never the truth)
//     -> per-sensor slice features: on at some moment of the slice, changed during it
//     -> layer 1 (recognition/rules.h): the room from the motion sensors, instantaneous actions
//     -> feature vector [sensor on | sensor changed | room one-hot | instantaneous actions]
//     -> layer 2 (recognition/hmm.h): Bernoulli emission likelihoods of every activity; the
//        forward filter gives P(activity | readings so far)
//     -> layer 3 (recognition/agenda.h): the same likelihoods into the agenda recognizer:
//        P(agenda), forecasts, and the completion events the policy controller branches on.
// The activities are the planner's human actions that appear in the problem's agendas; the
// agendas are the problem's, with their probabilities as priors.
//
// The HMM's parameters are learned by counting from labelled traces (executor/recognizer_training.h),
// so this class only runs a model; it keeps the feature layout the model was trained with.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "planner/problem.h"
#include "recognition/agenda.h"
#include "recognition/hmm.h"
#include "recognition/hmm_learning.h"
#include "recognition/rules.h"
#include "sim/sensors.h"

namespace cohabit::executor {

/// What the recognizer is built from besides the learned model.
struct RecognizerLayout {
  std::vector<std::string> sensors;              ///< sensor names, in sim::Sensors order
  std::vector<recognition::MotionSensor> motion;  ///< the motion sensors and their rooms
  std::vector<std::string> rooms;                ///< the rooms of the room one-hot, in order
  std::vector<recognition::Rule> rules;          ///< layer 1
  std::vector<std::string> activities;           ///< the HMM's states (planner human action names)
  recognition::AgendaLibrary agendas;            ///< the problem's agendas over those activities

  /// Length of the feature vector: 2 per sensor, 1 per room, 1 per instantaneous action.
  [[nodiscard]] std::size_t features(std::size_t instantaneous_actions) const {
    return 2 * sensors.size() + rooms.size() + instantaneous_actions;
  }
};

/// The layout for `problem`'s agendas on `sensors` (motion sensors watch their target room) and
/// the scenario's rules. Throws std::invalid_argument for a rule naming an unknown sensor.
RecognizerLayout make_layout(const planner::Problem& problem, const std::vector<sim::SensorDef>& sensors,
                             const std::vector<std::string>& rooms, std::vector<recognition::Rule> rules);

/// Turns the stream of sensor readings into one feature vector per slice (no model needed: the
/// trainer and the recognizer share it, so they see exactly the same features).
class SliceFeatures {
 public:
  explicit SliceFeatures(const RecognizerLayout& layout);
  /// The features of the slice that ends at `slice_end_ms`, from `readings` (the full reading
  /// history; the object remembers how far it has read).
  Eigen::RowVectorXd next(const std::vector<sim::SensorReading>& readings, sim::SimTime slice_end_ms);
  /// The room layer 1 places the human in ("" until a motion sensor fired).
  [[nodiscard]] const std::string& place() const { return tracker_.place(); }
  /// The instantaneous actions that held in the last slice.
  [[nodiscard]] const std::vector<bool>& actions() const { return actions_; }
  [[nodiscard]] const recognition::RuleLayer& rules() const { return rules_; }

 private:
  const RecognizerLayout& layout_;
  recognition::RuleLayer rules_;
  recognition::PlaceTracker tracker_;
  std::vector<bool> on_;  // reported state now, per sensor
  std::size_t cursor_ = 0;
  std::vector<bool> actions_;
};

/// One slice's output.
struct RecognizerSlice {
  double minute = 0;                                   ///< the slice's end, planner minutes
  Eigen::VectorXd activity;                            ///< layer 2: P(activity | readings), layout order
  /// Layer 3's view of the activity: P(activity | readings, the agendas), summed over the agendas'
  /// steps; sharper than layer 2 where the order of the day tells activities apart that the
  /// sensors cannot (breakfast and lunch at the same table). Zero while every agenda is done.
  Eigen::VectorXd agenda_activity;
  std::vector<recognition::AgendaProbability> agendas;  ///< P(agenda | readings), library order
  std::vector<recognition::CompletionEvent> completions;  ///< detected in this slice
  std::string place;                                   ///< layer 1's room
};

/// The three layers run online, one slice per call.
class HomeRecognizer {
 public:
  /// `layout` must outlive the recognizer; `model` was trained on SliceFeatures of that layout.
  HomeRecognizer(const RecognizerLayout& layout, recognition::BernoulliHmm model,
                 recognition::AgendaOptions agenda_options, double start_minute);
  /// Reads the slice ending at `slice_end_ms` and runs the layers.
  RecognizerSlice update(const std::vector<sim::SensorReading>& readings, sim::SimTime slice_end_ms);
  [[nodiscard]] const recognition::AgendaRecognizer& agendas() const { return agendas_; }
  [[nodiscard]] const RecognizerLayout& layout() const { return layout_; }
  /// The layer-2 model it runs (trained, or shared from a TrainingCache).
  [[nodiscard]] const recognition::BernoulliHmm& model() const { return model_; }

 private:
  const RecognizerLayout& layout_;
  SliceFeatures features_;
  recognition::BernoulliHmm model_;
  recognition::ForwardFilter filter_;
  recognition::AgendaRecognizer agendas_;
};

}  // namespace cohabit::executor
