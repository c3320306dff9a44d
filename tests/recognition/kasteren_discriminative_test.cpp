// The discriminative models and the semi-supervised comparison on House A's data structures
// (recognition/kasteren_discriminative.h, kasteren_crf.h, kasteren_semisupervised.h), on small
// hand-made day sets whose answers are known: the CRF's gradient against finite differences,
// training that recovers separable labels online and offline, the test day kept out of every
// training set, and Baum-Welch left out when every training day is annotated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "recognition/kasteren.h"
#include "recognition/kasteren_crf.h"
#include "recognition/kasteren_discriminative.h"
#include "recognition/kasteren_semisupervised.h"

namespace cohabit::recognition::kasteren {
namespace {

/// `days` days of `per_day` slices cycling through classes 0, 1, 2 in blocks of 10 slices; sensor
/// c + 1 changes at each block's first slice and is "last" through the block, so change point +
/// last tells the classes apart. With `noise`, that many slices per day get a stray change point.
Slices toy(int days, int per_day = 60, int noise = 0) {
  Slices s;
  s.slices_per_day = per_day;
  s.days = days;
  const auto n = static_cast<Eigen::Index>(days * per_day);
  s.raw = FeatureMatrix::Zero(n, 14);
  s.changepoint = FeatureMatrix::Zero(n, 14);
  s.last = FeatureMatrix::Zero(n, 14);
  std::mt19937_64 rng(7);
  for (int d = 0; d <= days; ++d) s.day_starts.push_back(static_cast<std::size_t>(d * per_day));
  for (Eigen::Index t = 0; t < n; ++t) {
    const int c = static_cast<int>((t / 10) % 3);
    s.labels.push_back(c);
    s.raw(t, c + 1) = 1.0;
    s.last(t, c + 1) = 1.0;
    if (t % 10 == 0) s.changepoint(t, c + 1) = 1.0;
  }
  for (int d = 0; d < days; ++d)
    for (int k = 0; k < noise; ++k)
      s.changepoint(static_cast<Eigen::Index>(d * per_day) + static_cast<Eigen::Index>(rng() % per_day), 10) = 1.0;
  return s;
}

TEST(Crf, GradientMatchesFiniteDifferences) {
  const Slices s = toy(3, 40, 5);
  CrfOptions o;
  const SparseRows x = discriminative_features(s, o.features);
  // A model away from zero, so that every part of the gradient is exercised.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  CrfModel m;
  m.node = Eigen::MatrixXd::NullaryExpr(kClasses, x.columns + 1, [&] { return u(rng); });
  m.transition = Eigen::MatrixXd::NullaryExpr(kClasses, kClasses, [&] { return u(rng); });
  m.start = Eigen::VectorXd::NullaryExpr(kClasses, [&] { return u(rng); });
  const std::vector<int> days{0, 2};
  CrfModel g;
  (void)crf_objective(s, x, m, days, 0.01, &g);
  const double h = 1e-6;
  const auto check = [&](double& w, double analytic) {
    const double keep = w;
    w = keep + h;
    const double up = crf_objective(s, x, m, days, 0.01);
    w = keep - h;
    const double down = crf_objective(s, x, m, days, 0.01);
    w = keep;
    EXPECT_NEAR((up - down) / (2 * h), analytic, 1e-6);
  };
  for (int c = 0; c < kClasses; ++c) {
    check(m.node(c, 2), g.node(c, 2));              // a change-point column
    check(m.node(c, 14 + 1), g.node(c, 14 + 1));    // a last column
    check(m.node(c, x.columns), g.node(c, x.columns));  // the bias
    check(m.start(c), g.start(c));
    for (int b = 0; b < kClasses; ++b) check(m.transition(c, b), g.transition(c, b));
  }
}

TEST(Crf, TrainingRecoversSeparableLabelsOfAnUnseenDayBothWays) {
  const Slices s = toy(4, 60, 2);
  CrfOptions o;
  o.l2 = 1e-3;
  const SparseRows x = discriminative_features(s, o.features);
  const CrfModel m = train_crf(s, x, {0, 1, 2}, o);
  // Zero weights give -log 8 per slice; training must do much better.
  const CrfModel zero{Eigen::MatrixXd::Zero(kClasses, x.columns + 1), Eigen::MatrixXd::Zero(kClasses, kClasses),
                      Eigen::VectorXd::Zero(kClasses), Eigen::VectorXd::Constant(kClasses, 1.0 / kClasses), 0};
  EXPECT_NEAR(crf_objective(s, x, zero, {3}, 0.0), std::log(8.0), 1e-9);
  EXPECT_LT(crf_objective(s, x, m, {3}, 0.0), 0.2);
  for (const Inference inf : {Inference::Viterbi, Inference::Forward}) {
    const std::vector<int> got = crf_infer(s, x, m, 3, inf, 0.0);
    const std::vector<int> want(s.labels.begin() + 180, s.labels.end());
    EXPECT_EQ(got, want) << to_string(inf);
  }
  EXPECT_THROW((void)train_crf(s, x, {0, 0}, o), std::invalid_argument);
  EXPECT_THROW((void)crf_infer(s, x, m, 3, Inference::HsmmViterbi, 0.0), std::invalid_argument);
}

TEST(Crf, LeaveOneDayOutOnSeparableDaysIsExact) {
  const Slices s = toy(3, 30);
  CrfOptions o;
  const Evaluation ev = crf_leave_one_day_out(s, o, Inference::Viterbi);
  EXPECT_DOUBLE_EQ(ev.timeslice_accuracy, 1.0);
  EXPECT_EQ(ev.folds.size(), 3u);
}

TEST(Softmax, RecencyColumnsAreCausal) {
  const Slices s = toy(1, 30);
  DiscriminativeOptions o;
  o.recent_slices = 3;
  const SparseRows x = discriminative_features(s, o);
  const FeatureMatrix base = feature_matrix(s, o.features);
  ASSERT_EQ(x.columns, base.cols() + 14);
  const auto has = [&](std::size_t t, int col) {
    return std::find(x.column.begin() + static_cast<std::ptrdiff_t>(x.row_start[t]),
                     x.column.begin() + static_cast<std::ptrdiff_t>(x.row_start[t + 1]), col) !=
           x.column.begin() + static_cast<std::ptrdiff_t>(x.row_start[t + 1]);
  };
  const int recent1 = static_cast<int>(base.cols()) + 1;  // sensor 1 changed at slices 0 and 30
  EXPECT_TRUE(has(0, recent1));
  EXPECT_TRUE(has(2, recent1));
  EXPECT_FALSE(has(3, recent1));
  const int recent2 = static_cast<int>(base.cols()) + 2;  // sensor 2 first changes at slice 10
  EXPECT_FALSE(has(9, recent2));
  EXPECT_TRUE(has(10, recent2));
}

TEST(Softmax, TheHybridRecoversSeparableLabelsAndBalancingWeighsTheClasses) {
  const Slices s = toy(4, 60, 2);
  DiscriminativeOptions o;
  o.l2 = 1e-4;
  const SparseRows x = discriminative_features(s, o);
  const SoftmaxModel plain = train_softmax(s, x, {0, 1, 2}, o);
  EXPECT_GT(plain.iterations, 0);
  EXPECT_NEAR(plain.class_prior.sum(), 1.0, 1e-9);
  EXPECT_NEAR(plain.class_prior(0), 1.0 / 3.0, 1e-6);
  EXPECT_EQ(plain.class_prior(5), 0.0);  // never seen: never inferred
  EXPECT_LT(hybrid_scores(s, x, plain, 3, 1.0).col(5).maxCoeff(), -1e20);
  for (const Inference inf : {Inference::Viterbi, Inference::Forward}) {
    const Evaluation ev = leave_one_day_out(s, o, inf);
    EXPECT_GT(ev.timeslice_accuracy, 0.95) << to_string(inf);
  }
  // Balanced weights on balanced classes change nothing of the prior.
  o.class_balance = 1.0;
  const SoftmaxModel balanced = train_softmax(s, x, {0, 1, 2}, o);
  EXPECT_NEAR(balanced.class_prior(1), 1.0 / 3.0, 1e-6);
  o.class_balance = 2.0;
  EXPECT_THROW((void)train_softmax(s, x, {0, 1, 2}, o), std::invalid_argument);
}

TEST(Softmax, NestedSelectionNeverTrainsOnItsOuterTestDay) {
  const Slices s = toy(4, 30);
  DiscriminativeNestedOptions o;
  o.grid.resize(2);  // two candidates of the default grid keep the test quick
  o.inner_folds = 3;
  int calls = 0;
  o.observer = [&](int outer, int evaluated, const std::vector<int>& training) {
    ++calls;
    EXPECT_EQ(std::find(training.begin(), training.end(), outer), training.end());
    if (evaluated != outer) {
      EXPECT_EQ(std::find(training.begin(), training.end(), evaluated), training.end());
    }
  };
  const DiscriminativeNestedEvaluation ev = nested_discriminative(s, o);
  EXPECT_EQ(ev.chosen.size(), 4u);
  // Per outer fold: 3 inner days (one per block) per candidate, and the outer inference.
  EXPECT_EQ(calls, 4 * (2 * 3 + 1));
  EXPECT_DOUBLE_EQ(ev.evaluation.timeslice_accuracy, 1.0);
}

TEST(SemiSupervised, BaumWelchIsSkippedWhenEveryTrainingDayIsAnnotated) {
  const Slices s = toy(4, 60, 3);
  SemiSupervisedOptions o;
  o.labelled_days = 3;
  const SemiSupervisedEvaluation all = semi_supervised_leave_one_day_out(s, o);
  EXPECT_EQ(all.counted.confusion, all.refined.confusion);
  EXPECT_EQ(all.counted.confusion, leave_one_day_out(s, o.features).confusion);
  o.labelled_days = 1;
  const SemiSupervisedEvaluation one = semi_supervised_leave_one_day_out(s, o);
  EXPECT_EQ(one.counted.folds.size(), 4u);
  EXPECT_EQ(one.refined.confusion.sum(), static_cast<int>(s.size()));
  o.labelled_days = 4;
  EXPECT_THROW((void)semi_supervised_leave_one_day_out(s, o), std::invalid_argument);
  o.labelled_days = 0;
  EXPECT_THROW((void)semi_supervised_leave_one_day_out(s, o), std::invalid_argument);
}

}  // namespace
}  // namespace cohabit::recognition::kasteren
