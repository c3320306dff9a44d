// Two-stage nested selection of a class split (recognition/kasteren_substate_selection.h): with
// one candidate per stage it is plain leave-one-day-out of that pair; each fold takes the split
// its inner folds score best (derived again through the public API); with only the plain split it
// is stage 1; no outer test day is ever seen by its own selection, in either stage; the split
// list is what the header says; bad settings are refused before any work.
#include "recognition/kasteren_substate_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tests/recognition/phased_days.h"

namespace cohabit::recognition::kasteren {
namespace {

using testing::changepoint_only;
using testing::kLeave;
using testing::phased_days;

/// Stage 1's candidates on the phased days: change points with pseudocount 1 or 0.1.
std::vector<EvaluationOptions> two_pseudocounts() {
  EvaluationOptions a = changepoint_only(Inference::Viterbi);
  EvaluationOptions b = a;
  b.counting = {0.1, 0.1, 0.1};
  return {a, b};
}

std::vector<int> two_for(int k) {
  std::vector<int> split(kClasses, 1);
  split[static_cast<std::size_t>(k)] = 2;
  return split;
}

TEST(SubstateSelection, OneCandidateEachIsPlainLeaveOneDayOutOfThatPair) {
  const Slices s = phased_days(5);
  for (const Inference inf : {Inference::Viterbi, Inference::Forward})
    for (const int iterations : {0, 3}) {
      NestedSubstateOptions o;
      o.features.inference = inf;
      o.features.grid = {changepoint_only(inf)};
      o.splits = {two_for(kLeave)};
      o.iterations = iterations;
      const NestedSubstateEvaluation ne = nested_substates(s, o);
      SubstateOptions so;
      so.substates = two_for(kLeave);
      so.iterations = iterations;
      const Evaluation direct = substate_leave_one_day_out(s, changepoint_only(inf), so);
      EXPECT_EQ(ne.evaluation.confusion, direct.confusion) << iterations;
      EXPECT_EQ(ne.evaluation.folds.size(), 5u);
      EXPECT_EQ(ne.split, std::vector<std::vector<int>>(5, two_for(kLeave)));
    }
}

/// Phased days with noise: a fixed LCG moves a few activity boundaries and adds stray sensor
/// changes, so that the splits decode differently and the folds disagree.
Slices noisy_phased_days(int days) {
  Slices s = phased_days(days);
  std::uint32_t x = 12345;
  const auto next = [&] { return (x = x * 1664525u + 1013904223u) >> 8; };
  for (std::size_t t = 0; t < s.size(); ++t) {
    if (next() % 9 == 0) s.changepoint(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(next() % 4)) = 1.0;
    if (next() % 11 == 0 && t > 0) s.labels[t] = s.labels[t - 1];
  }
  return s;
}

/// Days `keep` of `s` (change points and labels only) as a Slices of their own.
Slices only_days(const Slices& s, const std::vector<int>& keep) {
  Slices out;
  out.start = s.start;
  out.slice_seconds = s.slice_seconds;
  out.slices_per_day = s.slices_per_day;
  out.days = static_cast<int>(keep.size());
  out.day_starts.push_back(0);
  std::vector<Eigen::Index> rows;
  for (const int d : keep) {
    for (std::size_t t = s.day_begin(d); t < s.day_begin(d + 1); ++t) {
      rows.push_back(static_cast<Eigen::Index>(t));
      out.labels.push_back(s.labels[t]);
    }
    out.day_starts.push_back(out.labels.size());
  }
  out.changepoint = s.changepoint(rows, Eigen::all);
  out.raw = FeatureMatrix::Zero(out.changepoint.rows(), 14);
  out.last = out.raw;
  return out;
}

TEST(SubstateSelection, EachFoldTakesTheSplitItsInnerFoldsScoreBest) {
  // An independent derivation of stage 2 through the public API: each outer fold's inner score of
  // a split is leave one day out on its training days alone; the fold takes the first best.
  const Slices s = noisy_phased_days(6);
  const std::vector<std::vector<int>> splits = substate_split_grid();
  int not_first = 0;  // folds, both inferences, whose best split is not the first
  for (const Inference inf : {Inference::Viterbi, Inference::Forward}) {
    NestedSubstateOptions o;
    o.features.inference = inf;
    o.features.grid = {changepoint_only(inf)};
    o.splits = splits;
    const NestedSubstateEvaluation ne = nested_substates(s, o);
    Eigen::MatrixXi outer_confusion = Eigen::MatrixXi::Zero(kClasses, kClasses);
    for (int outer = 0; outer < s.days; ++outer) {
      std::vector<int> pool;
      for (int d = 0; d < s.days; ++d)
        if (d != outer) pool.push_back(d);
      const Slices inner = only_days(s, pool);
      std::size_t best = 0;
      double best_score = -1.0;
      for (std::size_t k = 0; k < splits.size(); ++k) {
        SubstateOptions so;
        so.substates = splits[k];
        so.iterations = 0;
        const double score = selection_score(substate_leave_one_day_out(inner, changepoint_only(inf), so).confusion);
        if (score > best_score) {
          best_score = score;
          best = k;
        }
      }
      EXPECT_EQ(ne.split[static_cast<std::size_t>(outer)], splits[best]) << outer;
      EXPECT_DOUBLE_EQ(ne.inner_score[static_cast<std::size_t>(outer)], best_score) << outer;
      not_first += best != 0;
      SubstateOptions so;
      so.substates = splits[best];
      so.iterations = 0;
      const FeatureMatrix x = feature_matrix(s, changepoint_only(inf));
      const SubstateModel m = train_substates(s, x, pool, {}, so);
      const auto first = static_cast<Eigen::Index>(s.day_begin(outer));
      const std::vector<int> y = infer_classes(m, x.middleRows(first, 24), inf);
      for (int t = 0; t < 24; ++t) ++outer_confusion(s.labels[static_cast<std::size_t>(first + t)], y[static_cast<std::size_t>(t)]);
    }
    EXPECT_EQ(ne.evaluation.confusion, outer_confusion);
  }
  EXPECT_GT(not_first, 0) << "the data should make some fold prefer a split";
}

TEST(SubstateSelection, WithOnlyThePlainSplitItIsStageOne) {
  const Slices s = phased_days(5);
  for (const Inference inf : {Inference::Viterbi, Inference::Forward}) {
    NestedSubstateOptions o;
    o.features.inference = inf;
    o.features.grid = two_pseudocounts();
    o.splits = {std::vector<int>(kClasses, 1)};
    const NestedSubstateEvaluation ne = nested_substates(s, o);
    EXPECT_EQ(ne.evaluation.confusion, ne.features.evaluation.confusion);
    // And stage 1 is nested_leave_one_day_out on the same grid.
    EXPECT_EQ(ne.features.evaluation.confusion, nested_leave_one_day_out(s, o.features).evaluation.confusion);
  }
}

TEST(SubstateSelection, NoOuterDayIsSeenByItsOwnSelectionInEitherStage) {
  const Slices s = phased_days(5);
  NestedSubstateOptions o;
  o.features.grid = two_pseudocounts();
  o.splits = {std::vector<int>(kClasses, 1), two_for(kLeave), std::vector<int>(kClasses, 2)};
  int calls = 0;
  o.features.observer = [&](int outer, int evaluated, const std::vector<int>& training) {
    ++calls;
    EXPECT_EQ(std::count(training.begin(), training.end(), outer), 0) << outer;
    EXPECT_EQ(std::count(training.begin(), training.end(), evaluated), 0) << outer << " " << evaluated;
    EXPECT_EQ(training.size(), evaluated == outer ? 4u : 3u);
  };
  const NestedSubstateEvaluation ne = nested_substates(s, o);
  // Stage 1: 2 candidates x 5 outer x 4 inner + 5 final; stage 2: 3 splits x 5 x 4 + 5 final.
  EXPECT_EQ(calls, (2 * 5 * 4 + 5) + (3 * 5 * 4 + 5));
  EXPECT_EQ(ne.split.size(), 5u);
  EXPECT_EQ(ne.inner_score.size(), 5u);
  for (const double score : ne.inner_score) {
    EXPECT_GE(score, 0.0);
    EXPECT_LE(score, 1.0);
  }
}

TEST(SubstateSelection, TheSplitListAndItsNames) {
  const std::vector<std::vector<int>> grid = substate_split_grid();
  ASSERT_EQ(grid.size(), 10u);
  EXPECT_EQ(grid.front(), std::vector<int>(kClasses, 1));  // the plain model first: ties go to it
  for (int k = 0; k < kClasses; ++k) EXPECT_EQ(grid[static_cast<std::size_t>(k) + 1], two_for(k));
  EXPECT_EQ(grid.back(), std::vector<int>(kClasses, 2));
  EXPECT_EQ(describe_split(grid.front()), "1 substate per class");
  EXPECT_EQ(describe_split(two_for(0)), "2 for idle");
  EXPECT_EQ(describe_split(two_for(kLeave)), "2 for leave house");
  EXPECT_EQ(describe_split(grid.back()), "2 for every class");
  EXPECT_EQ(describe_split({2, 2, 1, 1, 2, 1, 1, 1}), "2,2,1,1,2,1,1,1");
}

TEST(SubstateSelection, BadSettingsAreRefused) {
  const Slices s = phased_days(5);
  NestedSubstateOptions o;
  o.features.grid = two_pseudocounts();
  o.splits = {};
  EXPECT_THROW((void)nested_substates(s, o), std::invalid_argument);
  o.splits = {{2, 2}};
  EXPECT_THROW((void)nested_substates(s, o), std::invalid_argument);
  o.splits = {two_for(0)};
  o.iterations = -1;
  EXPECT_THROW((void)nested_substates(s, o), std::invalid_argument);
  o.iterations = 0;
  o.features.grid.back().inference = Inference::HsmmViterbi;
  EXPECT_THROW((void)nested_substates(s, o), std::invalid_argument);
  o.features.grid = two_pseudocounts();
  o.features.inference = Inference::HsmmViterbi;
  EXPECT_THROW((void)nested_substates(s, o), std::invalid_argument);
  o.features.inference = Inference::Viterbi;
  EXPECT_THROW((void)nested_substates(phased_days(2), o), std::invalid_argument);
  EXPECT_NO_THROW((void)nested_substates(phased_days(3), o));
}

}  // namespace
}  // namespace cohabit::recognition::kasteren
