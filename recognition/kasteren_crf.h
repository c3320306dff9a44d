// A linear-chain conditional random field on House A, trained by L-BFGS (liblbfgs), the model
// van Kasteren et al. compare their HMM with (UbiComp 2008, Tables 3 and 6).
//
//   discriminative_features (kasteren_discriminative.h) --> active columns per slice
//     --train_crf on the training days (each day one sequence)--> CrfModel: node weights W (per
//       class and column, with a bias), transition weights T, start weights S
//     --crf_scores--> per slice and class W_y . x_t + b_y - bias_power * log P(y)
//     --Viterbi (offline) or forward filtering (online, the normalised forward messages)--> classes
//
// The objective is the conditional log-likelihood of the training days' label sequences with an
// L2 penalty on W and T, per training slice; its gradient is the expected minus the observed
// feature counts, by forward-backward in scaled probability space (one exp per slice and class).
// `bias_power` shifts the node scores at inference by a multiple of the training class
// frequencies' log: 0 is the CRF as trained, which, like the published one, favours the long
// classes; above 0 moves recall to the short classes. Measured on House A it costs far more
// timeslice than it buys class accuracy (docs/recognition.md), so the command uses 0.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "recognition/kasteren.h"
#include "recognition/kasteren_discriminative.h"

namespace cohabit::recognition::kasteren {

/// The CRF's settings: the columns (as for the softmax), the penalty and the inference bias.
struct CrfOptions {
  DiscriminativeOptions features{};  ///< features.features, recent_slices and max_iterations are used
  double l2 = 1e-3;                  ///< penalty l2 / 2 * (|W|^2 + |T|^2), per training slice
  double bias_power = 0.0;           ///< at inference: scores -= bias_power * log P_train(y)
};

/// A short name: "crf changepoint+last+silence l2=0.001 bias=0.5".
[[nodiscard]] std::string describe(const CrfOptions& options);

/// The CRF's weights.
struct CrfModel {
  Eigen::MatrixXd node;        ///< kClasses x (columns + 1), bias last
  Eigen::MatrixXd transition;  ///< kClasses x kClasses, T(from, to)
  Eigen::VectorXd start;       ///< kClasses
  Eigen::VectorXd class_prior; ///< training class frequencies (for bias_power)
  int iterations = 0;
};

/// Fits the CRF on `training_days` (each day one sequence) from zero weights. Throws
/// std::invalid_argument for a bad day or option.
[[nodiscard]] CrfModel train_crf(const Slices& slices, const SparseRows& x, const std::vector<int>& training_days,
                                 const CrfOptions& options);

/// The classes of day `d` by Viterbi or by forward filtering (argmax of the normalised forward
/// message at each slice: what is known up to it).
[[nodiscard]] std::vector<int> crf_infer(const Slices& slices, const SparseRows& x, const CrfModel& model, int d,
                                         Inference inference, double bias_power);

/// The training objective at `model`: the mean negative conditional log-likelihood of the labels
/// of `days` per slice plus l2 / 2 * (|W|^2 + |T|^2); with `gradient`, also its gradient, in the
/// same shape as `model` (for tests: it is checked against finite differences).
[[nodiscard]] double crf_objective(const Slices& slices, const SparseRows& x, const CrfModel& model,
                                   const std::vector<int>& days, double l2, CrfModel* gradient = nullptr);

/// Leave one day out with the CRF (every fold trained from zero weights).
[[nodiscard]] Evaluation crf_leave_one_day_out(const Slices& slices, const CrfOptions& options, Inference inference);

}  // namespace cohabit::recognition::kasteren
