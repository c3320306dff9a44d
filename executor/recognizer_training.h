// Learning the activity HMM of a home from labelled simulated days.
//
// The paper's recognizer was given its models; ours learns them the way van Kasteren et al. learn
// theirs from an annotated house, by counting: the scenario's home, sensors and noise level are
// simulated for a few mornings per candidate agenda (the human alone, the robot on its dock,
// durations drawn around the nominal ones, seeds of their own so that no training day is the run
// being recognized), each planner minute is labelled with the activity the simulated human was
// at, and the HMM's transitions and Bernoulli emissions are counted from those slices with
// pseudocounts (recognition/hmm_learning.h). The slices go through the same SliceFeatures as at
// run time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "executor/home_recognizer.h"
#include "executor/shared_cache.h"
#include "executor/scenario_setup.h"
#include "planner/problem.h"
#include "recognition/hmm_learning.h"
#include "sim/floor_plan.h"
#include "sim/human.h"

namespace cohabit::executor {

/// The label of a slice: the activity the simulated human spent most of it at (the truth, for
/// training and scoring only). Labelling by the activity at the slice's end would tag the last
/// minute of every activity with the next one, a systematic error the recognizer cannot avoid.
class SliceTruth {
 public:
  /// Counts the last `ms` milliseconds for what `human` is doing now ("" once the agenda is done).
  void note(const sim::Human& human, sim::SimTime ms);
  /// The slice's label ("" when the human was mostly done), and a fresh slice.
  std::string take();

 private:
  std::vector<std::pair<std::string, sim::SimTime>> time_;  // per activity, in order seen
};

/// What the trainer learned from.
struct TrainingReport {
  std::size_t days = 0;    ///< simulated mornings
  std::size_t slices = 0;  ///< labelled minutes
};

/// The activities of `layout` the home cannot tell apart: groups (of layout indices, each of two
/// or more, in order) of human actions with the same place, appliance and drink request, whose
/// sensor readings the simulator draws from the same distribution. Training ties their emissions.
std::vector<std::vector<std::size_t>> sensed_alike(const RecognizerLayout& layout, const ScenarioDef& scenario);

/// The simulated training mornings: per day, the label and the features of each minute.
struct TrainingDays {
  std::vector<std::vector<int>> labels;              ///< per day, layout activity indices
  std::vector<recognition::FeatureMatrix> features;  ///< per day, SliceFeatures rows
  std::size_t slices = 0;
};

/// Simulates config.training_days mornings per agenda of `problem` (the human alone, durations
/// drawn around the nominal ones, seeds from scenario.training_seed, else scenario.seed) and
/// labels each minute with the activity the human spent most of it at.
TrainingDays simulate_training_days(const planner::Problem& problem, const sim::FloorPlan& plan,
                                    const ScenarioDef& scenario, const RecognizerLayout& layout);

/// Learns the activity HMM of `layout` for `scenario` in `plan` from config.training_days
/// simulated mornings per agenda of `problem`, the emissions of activities sensed_alike() tied.
/// Deterministic: seeds derive from scenario.training_seed (else scenario.seed).
recognition::BernoulliHmm train_activity_hmm(const planner::Problem& problem, const sim::FloorPlan& plan,
                                             const ScenarioDef& scenario, const RecognizerLayout& layout,
                                             TrainingReport* report = nullptr);

/// A trained activity HMM and what it was learned from.
struct TrainedRecognizer {
  recognition::BernoulliHmm model;
  TrainingReport report;
};

/// Trained recognizers shared by the runs of one scenario, keyed by training_key().
using TrainingCache = SharedCache<TrainedRecognizer>;

/// What training depends on beyond the scenario object: its training seed and noise level.
[[nodiscard]] std::string training_key(const ScenarioDef& scenario);

}  // namespace cohabit::executor
