// Honest model selection on van Kasteren House A: nested leave-one-day-out.
//
// The plain protocol (recognition/kasteren.h) measures one configuration fixed in advance. To
// choose among configurations (extra features, pseudocounts, representations) without ever
// looking at a test day, each outer fold runs its own inner leave-one-day-out over its 27 training
// days, picks the configuration with the best inner score, trains it on all 27 days and only then
// infers the held-out day:
//
//   for each outer test day o:
//     for each candidate c, for each inner day i != o: count c on days {not o, not i}, infer i
//     choose c* = argmax inner score (ties: first in the grid); count c* on days {not o}; infer o
//
// Only the outer results are reported. Training is by summed per-day counts (DayCounts), so a
// model on any subset of days costs one addition per day; the results equal counting afresh.
// A FoldObserver sees every (outer day, evaluated day, training days) triple, which is how the
// tests check that no outer test day ever enters its own selection.
#pragma once

#include <functional>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "recognition/hmm_learning.h"
#include "recognition/kasteren.h"

namespace cohabit::recognition::kasteren {

/// One feature configuration's counts per day, from which models on any set of days are summed.
class DayCounts {
 public:
  /// Builds feature_matrix(slices, options) and counts every day of it (options.counting and
  /// options.inference are not used here).
  DayCounts(const Slices& slices, const EvaluationOptions& options);

  /// The model counted on `training_days` (each in [0, days), none twice) with `counting`.
  [[nodiscard]] BernoulliHmm model(const std::vector<int>& training_days, const CountingOptions& counting) const;
  /// Day `d`'s rows of the feature matrix.
  [[nodiscard]] FeatureMatrix day(int d) const;
  /// Day `d`'s T x N log-likelihoods under `emission`, summed over the day's nonzero features only
  /// (the features are sparse, so this is much cheaper than the dense product; equal up to rounding
  /// to emission.log_likelihoods(day(d))).
  [[nodiscard]] Eigen::MatrixXd log_likelihoods(const BernoulliEmission& emission, int d) const;
  /// Infers day `d` with `model`: viterbi_log on log_likelihoods, or the argmax of forward filtering
  /// (throws for Inference::HsmmViterbi, which needs infer_hsmm).
  [[nodiscard]] std::vector<int> infer(const BernoulliHmm& model, int d, Inference inference,
                                      double emission_weight = 1.0) const;
  /// Infers day `d` by HSMM Viterbi with `model`'s emissions and `chain` (as infer_day_hsmm).
  [[nodiscard]] std::vector<int> infer_hsmm(const BernoulliHmm& model, const Hsmm& chain, int d) const;
  /// The number of days.
  [[nodiscard]] int days() const { return static_cast<int>(per_day_.size()); }

 private:
  const Slices* slices_;
  FeatureMatrix x_;
  std::vector<BernoulliCounts> per_day_;
  std::vector<std::size_t> row_start_;  // CSR of x_'s nonzeros: slice t's are active_[row_start_[t] ..
  std::vector<int> active_;             // row_start_[t + 1])
};

/// What decides a configuration's feature matrix (not its counting or inference): representation,
/// hour bins, silence, (last, silence) pair, the sensor left out of last.
using FeatureKey = std::tuple<int, int, bool, bool, int>;
/// The feature key of `options`: candidates with equal keys share their feature matrix.
[[nodiscard]] FeatureKey feature_key(const EvaluationOptions& options);

/// Called for every fold evaluated: the outer test day, the day being inferred (an inner day, or
/// `outer` itself for the final inference) and the days the model was counted on.
using FoldObserver = std::function<void(int outer, int evaluated, const std::vector<int>& training)>;

/// The candidates for each of `representations` (in that order): hour bins 0, 4, 6, 12 or 24,
/// without and with the silence feature, pseudocount 1 or 0.1 (initial, transition and emission
/// alike); 20 per representation, simplest first (ties go to the first).
[[nodiscard]] std::vector<EvaluationOptions> selection_grid(const std::vector<Representation>& representations);
/// "last" with one sensor left out, or none (EvaluationOptions::last_without): changepoint+last
/// with silence (every fold of House A chooses it), hour bins 0 or 24, pseudocount 1 or 0.1, and
/// none or each of the 14 sensors left out of last: 60 candidates, the full last first (ties go
/// to it). Which sensor, if any, is for the inner folds to say.
[[nodiscard]] std::vector<EvaluationOptions> last_without_grid();
/// The explicit-duration candidates: changepoint+last with silence, hour bins 0 or 24, pseudocount 1
/// or 0.1, each with Inference::HsmmViterbi (4 candidates: the HSMM decodes cost about 20 times an
/// HMM Viterbi, so the hour-bin menu is cut to none or the hour of day, fixed before measuring).
[[nodiscard]] std::vector<EvaluationOptions> hsmm_selection_grid();

/// selection_grid({changepoint+last}), the paper's representation: the 20 candidates nested
/// selection chooses from by default, fixed before any measurement. (With last as well, 40
/// candidates, no fold of House A chooses last, so the figures are the same at twice the cost.)
[[nodiscard]] std::vector<EvaluationOptions> default_selection_grid();

/// What the inner folds maximise: by default the mean of timeslice and class accuracy of their
/// pooled confusion matrix (both figures matter; class accuracy alone would trade thousands of
/// long-activity slices for a few short ones); `timeslice_weight` w gives w * timeslice +
/// (1 - w) * class instead (w in [0, 1]).
[[nodiscard]] double selection_score(const Eigen::MatrixXi& confusion, double timeslice_weight = 0.5);

/// The candidate chosen by the most outer folds (the first of those tied): what nested selection
/// reports as "the" configuration, though each fold used its own choice.
[[nodiscard]] std::size_t most_chosen(const std::vector<int>& times_chosen);

/// Infers `day` with candidate `candidate` trained on `training` (an inner fold of nested selection).
using CandidateInfer = std::function<std::vector<int>(std::size_t candidate, const std::vector<int>& training, int day)>;

/// The inner loop of every nested selection: candidates 0 .. candidates - 1 are each scored on the
/// outer fold's training days `pool` by leaving one of them out at a time (`infer` trains on the
/// rest and infers it), the pooled confusion scored by selection_score(timeslice_weight). Returns
/// the first best candidate and its score; `observer` (if set) sees each (outer, inner, training).
[[nodiscard]] std::pair<std::size_t, double> best_by_inner_folds(const Slices& slices, int outer, const std::vector<int>& pool,
                                                                 std::size_t candidates, double timeslice_weight,
                                                                 const FoldObserver& observer, const CandidateInfer& infer);

/// Nested selection's settings.
struct NestedOptions {
  Inference inference = Inference::Viterbi;              ///< used inside and outside
  /// The candidates. Their inference is ignored (`inference` above is used) except for
  /// Inference::HsmmViterbi: such a candidate is decoded as an HSMM counted on the same days.
  std::vector<EvaluationOptions> grid = default_selection_grid();
  FoldObserver observer;                                 ///< optional
  /// The inner score's weight on timeslice accuracy (selection_score): 0.5 balances the two
  /// figures; 1 chases timeslice accuracy alone, as a comparison with figures that favour the
  /// long activities needs.
  double timeslice_weight = 0.5;
};

/// The outcome: outer figures as for one configuration, and what each fold chose.
struct NestedEvaluation {
  /// Outer folds only; options is the configuration chosen most often (ties: first in the grid).
  Evaluation evaluation;
  std::vector<EvaluationOptions> chosen;  ///< per outer fold, the configuration it used
  std::vector<double> inner_score;        ///< per outer fold, the winner's inner score
};

/// Nested leave-one-day-out over every day of `slices` (at least three days).
[[nodiscard]] NestedEvaluation nested_leave_one_day_out(const Slices& slices, const NestedOptions& options = {});

}  // namespace cohabit::recognition::kasteren
