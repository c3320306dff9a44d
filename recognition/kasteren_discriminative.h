// A discriminatively trained emission for the House A HMM: the hybrid of a per-slice multinomial
// logistic regression (softmax) and the counted chain.
//
//   feature_matrix(slices, features) (+ "recent" columns) --SparseRows--> active columns per slice
//     --train_softmax (L-BFGS, liblbfgs) on the training days--> SoftmaxModel: P(class | slice)
//     --hybrid_scores--> T x N scores log P(y | x_t) - prior_power * log P(y)  (a scaled likelihood)
//     --infer_weighted with the chain counted on the same days--> Viterbi path or forward argmax
//
// Why: naive Bayes multiplies the change-point, last, hour and silence factors as if they were
// independent given the class, and they are not (a sensor's change point and its "last" column
// move together, silence follows from the change points); the published CRF gains timeslice
// accuracy for that reason. A softmax over the same columns weighs each by what it adds, and the
// hybrid keeps the HMM's chain, so both Viterbi and forward filtering (what a robot has) work
// unchanged. A class-balancing weight on the training slices trades the long classes' slices for
// the short classes' recall, and prior_power below 1 trades back (docs/recognition.md, "A
// discriminative emission").
//
// Determinism: training starts from zero weights (or from the given ones) and L-BFGS is
// deterministic; no random draw is made.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recognition/kasteren.h"
#include "recognition/kasteren_selection.h"

namespace cohabit::recognition::kasteren {

/// Throws std::invalid_argument unless `days` are distinct days of `slices`, at least one.
void check_training_days(const Slices& slices, const std::vector<int>& days);

/// The settings of one discriminative configuration.
struct DiscriminativeOptions {
  /// The columns (representation, hour bins, silence, last x silence) and the chain's counting
  /// prior; `inference` and `emission_weight` are not used (the evaluation's inference is).
  EvaluationOptions features{};
  /// 0: none; otherwise 14 more columns, one per sensor: 1 when the sensor changed (on or off) in
  /// this slice or the `recent_slices - 1` before it (causal, known online).
  int recent_slices = 0;
  /// The L2 penalty on the weights (not the biases), per unit of training weight: the objective is
  /// mean weighted negative log-likelihood + l2 / 2 * |W|^2.
  double l2 = 1e-3;
  /// A training slice of class c weighs (mean class count / count of c)^class_balance: 0 is the
  /// plain likelihood (the long classes dominate), 1 gives every class the same total weight.
  double class_balance = 0.0;
  /// The emission score is log P(y | x) - prior_power * log P_w(y), P_w the weighted class
  /// frequencies of training: 1 is the proper scaled likelihood, below 1 leans to the classes the
  /// training weighted most.
  double prior_power = 1.0;
  int max_iterations = 200;  ///< L-BFGS iterations per training
};

/// A short name: "softmax changepoint+last+silence recent10 l2=0.001 b=0.5 k=1".
[[nodiscard]] std::string describe(const DiscriminativeOptions& options);

/// Binary features as the active column indices of each slice (CSR).
struct SparseRows {
  std::vector<std::size_t> row_start;  ///< size() + 1 entries
  std::vector<int> column;
  int columns = 0;
  [[nodiscard]] std::size_t size() const { return row_start.empty() ? 0 : row_start.size() - 1; }
};

/// The columns of `options` for every slice of `slices`.
[[nodiscard]] SparseRows discriminative_features(const Slices& slices, const DiscriminativeOptions& options);

/// Softmax weights: kClasses x (columns + 1), the last column the bias; and the weighted class
/// frequencies of its training slices (0 for a class they lack, which the hybrid then never infers).
struct SoftmaxModel {
  Eigen::MatrixXd weights;
  Eigen::VectorXd class_prior;
  int iterations = 0;  ///< L-BFGS iterations used
};

/// Fits the softmax on the slices of `training_days` by L-BFGS from zero weights.
/// Throws std::invalid_argument for a bad day or option, std::runtime_error if L-BFGS fails
/// before making progress.
[[nodiscard]] SoftmaxModel train_softmax(const Slices& slices, const SparseRows& x, const std::vector<int>& training_days,
                                         const DiscriminativeOptions& options);

/// Day `d`'s T x kClasses hybrid scores (see the header comment).
[[nodiscard]] Eigen::MatrixXd hybrid_scores(const Slices& slices, const SparseRows& x, const SoftmaxModel& model,
                                            int d, double prior_power);

/// Leave one day out with the hybrid: for each day, the softmax and the chain (DayCounts, the
/// features' counting prior) on the other days, the day inferred by `inference` (Viterbi or
/// forward). Every fold is trained from zero weights.
[[nodiscard]] Evaluation leave_one_day_out(const Slices& slices, const DiscriminativeOptions& options, Inference inference);

/// The candidates nested discriminative selection chooses from, fixed before measuring:
/// changepoint+last+silence with recent 0 or 10, L2 1e-4 or 1e-3, class balance 0 or 0.5,
/// prior power 1 or 0.5 (16).
[[nodiscard]] std::vector<DiscriminativeOptions> discriminative_grid();

/// Nested selection over `grid` with a cheaper inner loop than nested_leave_one_day_out: the
/// outer fold's 27 training days are cut into `inner_folds` blocks of consecutive days; each
/// candidate is trained on all blocks but one and scored on that one (selection_score with
/// `timeslice_weight`), pooled over the blocks; the winner is trained on all 27 days and infers the
/// held-out day. The observer sees every (outer, first evaluated day, training days) triple.
struct DiscriminativeNestedOptions {
  Inference inference = Inference::Viterbi;
  std::vector<DiscriminativeOptions> grid = discriminative_grid();
  int inner_folds = 3;
  double timeslice_weight = 0.5;
  FoldObserver observer;
};

/// The outcome of discriminative nested selection: outer figures and each fold's choice.
struct DiscriminativeNestedEvaluation {
  Evaluation evaluation;  ///< outer folds only; options.* are the features of the modal choice
  std::vector<DiscriminativeOptions> chosen;
  std::vector<double> inner_score;
};

/// Nested selection of a discriminative configuration (at least inner_folds + 1 days).
[[nodiscard]] DiscriminativeNestedEvaluation nested_discriminative(const Slices& slices,
                                                                   const DiscriminativeNestedOptions& options = {});

}  // namespace cohabit::recognition::kasteren
