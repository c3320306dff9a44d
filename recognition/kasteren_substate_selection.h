// Honest choice of a class split (recognition/kasteren_substates.h): nested selection in two
// stages, neither of which sees the outer test day.
//
//   for each outer test day o (27 training days left):
//     stage 1: the counted configuration c*_o = nested selection over `features.grid`
//              (nested_leave_one_day_out, its inner leave-one-day-out on the 27 days)
//     stage 2: for each split s of `splits`, for each inner day i != o: train the substate model
//              with c*_o's features and split s on days {not o, not i}, infer i; pool the
//              confusion; s*_o = argmax of the same inner score (ties: first in the list)
//     train c*_o with s*_o on the 27 days; infer o
//
// Why two stages and not one grid of every (configuration, split) pair: the substate model costs
// EM (or at least counting over S states) per inner fold, the counted model one addition; the
// product of the 60-candidate "last without a sensor" grid and ten splits would cost 600 substate
// inner loops, the stages 60 counted ones and ten substate ones. Greedy selection may miss a pair
// the product would find; it never looks at o.
//
// The first split of the default list is one substate per class, which is exactly the counted
// model (tested), so stage 2 can always fall back to stage 1's model.
#pragma once

#include <string>
#include <vector>

#include "recognition/kasteren_selection.h"
#include "recognition/kasteren_substates.h"

namespace cohabit::recognition::kasteren {

/// The class splits stage 2 chooses from, fixed before measuring them under selection: one
/// substate per class, two for one class (each of the eight, in class order), two for every
/// class: 10 splits, the plain model first (ties go to it).
[[nodiscard]] std::vector<std::vector<int>> substate_split_grid();

/// Two-stage nested selection's settings.
struct NestedSubstateOptions {
  /// Stage 1: its grid, inference (also stage 2's and the outer fold's), inner score and
  /// observer (which stage 2's folds are reported to as well). HSMM candidates are refused.
  NestedOptions features;
  /// Stage 2's candidates, each kClasses counts in [1, 16].
  std::vector<std::vector<int>> splits = substate_split_grid();
  /// Constrained EM iterations of every substate model, 0 .. 1000 (0: the positional counts:
  /// each labelled run cut into equal parts, left to right).
  int iterations = 0;
};

/// The outcome: outer figures, and each outer fold's two choices.
struct NestedSubstateEvaluation {
  /// Outer folds only; options is stage 1's most chosen configuration.
  Evaluation evaluation;
  /// Stage 1 alone (its outer figures are those of nested_leave_one_day_out on the same grid).
  NestedEvaluation features;
  std::vector<std::vector<int>> split;  ///< per outer fold, the split it used
  std::vector<double> inner_score;      ///< per outer fold, the split's inner score
};

/// Two-stage nested leave-one-day-out over every day of `slices` (at least three days); throws
/// std::invalid_argument for an empty or bad split list or an HSMM candidate.
[[nodiscard]] NestedSubstateEvaluation nested_substates(const Slices& slices, const NestedSubstateOptions& options = {});

/// A short name for a split: "1 substate per class", "2 for idle", "2 for every class", or the
/// counts ("2,2,1,1,2,1,1,1").
[[nodiscard]] std::string describe_split(const std::vector<int>& split);

}  // namespace cohabit::recognition::kasteren
