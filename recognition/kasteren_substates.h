// Activities as several hidden states each: an HMM whose class k is K_k substates, trained on
// the annotated days by EM with the labels as constraints, decoded back to classes.
//
//   training days' labels --initial_assignment--> each labelled run of class k cut into K_k equal
//     parts, part j = substate j (left to right) --counted--> a first model on S = sum K_k states
//   --constrained EM, `iterations` times--> E-step: forward-backward over the S states with every
//     substate of a class other than the slice's label given likelihood 0 (the label says which
//     class, never which substate); M-step: the expected counts plus the counting prior
//   test day --Viterbi over S states--> class of each state (offline)
//            --forward filtering, P(class) = sum over its substates--> argmax (online)
//
// Why: the plain model gives every activity one naive-Bayes emission and a geometric duration.
// An absence opens with the front door, then is hours of silence, then the door again; a night is
// the bedroom door, hours of quiet, the toilet door now and then. One emission must average those
// phases, and is confident of none; a few substates can each fit one phase (a mixture of
// naive-Bayes emissions per class, which also models the correlations naive Bayes cannot), and a
// left-to-right start gives a class a duration made of phases rather than one geometric draw.
// With one substate per class the model, its training and its decoding are exactly the plain
// counted HMM's (EM then has nothing to estimate), which the tests check.
//
// Everything is deterministic: the initial assignment is positional, no random start.
#pragma once

#include <string>
#include <vector>

#include "recognition/hmm_learning.h"
#include "recognition/kasteren.h"

namespace cohabit::recognition::kasteren {

/// How the classes are split and trained.
struct SubstateOptions {
  /// Substates per class, kClasses entries each in [1, 16]; empty means `substates_per_class` for
  /// every class.
  std::vector<int> substates;
  int substates_per_class = 2;  ///< used when `substates` is empty
  int iterations = 10;          ///< constrained EM iterations, 0 .. 1000 (0: the positional counts)
};

/// A trained substate model: an HMM over S states and the class of each.
struct SubstateModel {
  BernoulliHmm model;          ///< S states
  std::vector<int> class_of;   ///< S entries, the class of each state, non-decreasing
};

/// The substate counts in force: `options.substates` or the uniform split; throws
/// std::invalid_argument for a wrong length or a count out of range.
[[nodiscard]] std::vector<int> substate_counts(const SubstateOptions& options);

/// Trains on `training_days` of `slices` (each in [0, days), none twice) with the feature matrix
/// `x` (all slices' rows, e.g. feature_matrix(slices, features)) and `counting` as the prior of
/// every M-step.
[[nodiscard]] SubstateModel train_substates(const Slices& slices, const FeatureMatrix& x,
                                            const std::vector<int>& training_days, const CountingOptions& counting,
                                            const SubstateOptions& options);

/// A short name for a row: "substates 2" (uniform) or "substates 2,2,1,1,2,1,1,1", with the EM
/// iterations when not 10.
[[nodiscard]] std::string describe(const SubstateOptions& options);

/// The classes of one day's rows `day` (Viterbi or forward filtering; throws for HsmmViterbi).
[[nodiscard]] std::vector<int> infer_classes(const SubstateModel& model, const FeatureMatrix& day, Inference inference);

/// Leave one day out with the substate model: `features` gives the columns, the counting prior
/// and the inference (Viterbi or forward).
[[nodiscard]] Evaluation substate_leave_one_day_out(const Slices& slices, const EvaluationOptions& features,
                                                    const SubstateOptions& options);

}  // namespace cohabit::recognition::kasteren
