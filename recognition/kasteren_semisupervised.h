// Where Baum-Welch helps on House A: few annotated days, the rest of the training days unlabelled.
//
//   for each test day o (leave one day out):
//     labelled = the `labelled_days` days after o (cyclically), unlabelled = the other training days
//     count the HMM on the labelled days (DayCounts::model) --> "counted"
//     Baum-Welch from it on the features of all training days, no label used --> "refined"
//     infer o with both (Viterbi or forward filtering)
//
// The test day is never in either set. With every training day labelled the unlabelled set is
// empty and the two models are the same.
#pragma once

#include "recognition/kasteren.h"

namespace cohabit::recognition::kasteren {

/// The settings of the semi-supervised comparison.
struct SemiSupervisedOptions {
  EvaluationOptions features{};  ///< columns and counting prior (its inference is replaced)
  Inference inference = Inference::Viterbi;
  int labelled_days = 2;     ///< annotated training days per fold, 1 .. days - 1
  int iterations = 10;       ///< Baum-Welch iterations (the counting prior as its prior)
};

/// The counted and the refined model's outer figures.
struct SemiSupervisedEvaluation {
  Evaluation counted;
  Evaluation refined;
};

/// Leave one day out, each fold counted on its labelled days and refined on all its training days.
/// Throws std::invalid_argument for labelled_days or iterations out of range.
[[nodiscard]] SemiSupervisedEvaluation semi_supervised_leave_one_day_out(const Slices& slices,
                                                                         const SemiSupervisedOptions& options);

}  // namespace cohabit::recognition::kasteren
