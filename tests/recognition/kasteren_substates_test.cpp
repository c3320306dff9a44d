// Several hidden states per class (recognition/kasteren_substates.h): one substate per class is
// the plain counted HMM; the phases of an activity get their own substates; the test day never
// shapes its model; bad settings are refused; and, with the real data, the documented figures.
#include "recognition/kasteren_substates.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "tests/recognition/kasteren_dir.h"
#include "tests/recognition/phased_days.h"

namespace cohabit::recognition::kasteren {
namespace {

using testing::changepoint_only;
using testing::kBed;
using testing::phased_days;

TEST(Substates, OneSubstatePerClassIsThePlainCountedModel) {
  const Slices s = phased_days();
  SubstateOptions one;
  one.substates_per_class = 1;
  for (const Inference inf : {Inference::Viterbi, Inference::Forward}) {
    const Evaluation a = substate_leave_one_day_out(s, changepoint_only(inf), one);
    const Evaluation b = leave_one_day_out(s, changepoint_only(inf));
    EXPECT_EQ(a.confusion, b.confusion);
  }
  const FeatureMatrix x = feature_matrix(s, changepoint_only(Inference::Viterbi));
  const SubstateModel m = train_substates(s, x, {0, 1, 2}, {}, one);
  const BernoulliHmm plain = estimate_by_counting(
      {{&s.labels, 0, 24, &x}, {&s.labels, 24, 24, &x}, {&s.labels, 48, 24, &x}}, kClasses, {});
  EXPECT_TRUE(m.model.hmm.transition.isApprox(plain.hmm.transition, 1e-15));
  EXPECT_TRUE(m.model.hmm.initial.isApprox(plain.hmm.initial, 1e-15));
  EXPECT_TRUE(m.model.emission.on().isApprox(plain.emission.on(), 1e-15));
}

TEST(Substates, ThePhasesOfAnActivityGetTheirOwnSubstates) {
  const Slices s = phased_days();
  const FeatureMatrix x = feature_matrix(s, changepoint_only(Inference::Viterbi));
  SubstateOptions o;
  o.substates = {1, 2, 1, 1, 1, 1, 1, 1};  // leave: two substates, states 1 and 2
  for (const int iterations : {0, 10}) {
    o.iterations = iterations;
    const SubstateModel m = train_substates(s, x, {0, 1, 2, 3}, {}, o);
    ASSERT_EQ(m.class_of, (std::vector<int>{0, 1, 1, 2, 3, 4, 5, 6, 7}));
    const Eigen::MatrixXd& on = m.model.emission.on();
    // The first substate is the door's opening, the second its closing.
    EXPECT_GT(on(1, 0), 0.7) << iterations;
    EXPECT_LT(on(1, 1), 0.3) << iterations;
    EXPECT_GT(on(2, 1), 0.7) << iterations;
    EXPECT_LT(on(2, 0), 0.3) << iterations;
    // Left to right: the opening leads to the closing, never the reverse.
    EXPECT_GT(m.model.hmm.transition(1, 2), 0.2) << iterations;
    EXPECT_LT(m.model.hmm.transition(2, 1), 0.1) << iterations;
    // Nothing of idle's or the night's slices went into the absence's substates: with the
    // labels as constraints, their expected counts stay in their own class.
    EXPECT_LT(on(1, 2), 0.1) << iterations;
    EXPECT_LT(on(2, 2), 0.1) << iterations;
    // A class of one substate is its labelled slices and nothing else: its emission is the
    // counted one, though idle's late-night slices look like the night's.
    const BernoulliHmm counted = estimate_by_counting(
        {{&s.labels, 0, 24, &x}, {&s.labels, 24, 24, &x}, {&s.labels, 48, 24, &x}, {&s.labels, 72, 24, &x}}, kClasses, {});
    EXPECT_TRUE(on.row(0).isApprox(counted.emission.on().row(0), 1e-12)) << iterations;
    EXPECT_TRUE(on.row(5).isApprox(counted.emission.on().row(kBed), 1e-12)) << iterations;
    // A clean day decodes to its labels, offline and online.
    const FeatureMatrix day = x.middleRows(0, 24);
    const std::vector<int> truth(s.labels.begin(), s.labels.begin() + 24);
    EXPECT_EQ(infer_classes(m, day, Inference::Viterbi), truth) << iterations;
    EXPECT_EQ(infer_classes(m, day, Inference::Forward), truth) << iterations;
  }
}

TEST(Substates, TheTestDayNeverShapesItsModel) {
  Slices s = phased_days();
  const FeatureMatrix x = feature_matrix(s, changepoint_only(Inference::Viterbi));
  SubstateOptions o;
  o.substates = {2, 2, 1, 1, 2, 1, 1, 1};
  const SubstateModel before = train_substates(s, x, {0, 1, 2}, {}, o);
  // Day 3 relabelled and its features scrambled: the model trained without it is the same.
  for (std::size_t t = 72; t < 96; ++t) s.labels[t] = static_cast<int>(t % kClasses);
  FeatureMatrix y = x;
  y.middleRows(72, 24).setOnes();
  const SubstateModel after = train_substates(s, y, {0, 1, 2}, {}, o);
  EXPECT_TRUE(before.model.hmm.transition.isApprox(after.model.hmm.transition, 0.0));
  EXPECT_TRUE(before.model.emission.on().isApprox(after.model.emission.on(), 0.0));
}

TEST(Substates, BadSettingsAreRefused) {
  const Slices s = phased_days();
  const FeatureMatrix x = feature_matrix(s, changepoint_only(Inference::Viterbi));
  SubstateOptions o;
  o.substates = {2, 2};
  EXPECT_THROW((void)substate_counts(o), std::invalid_argument);
  o.substates = {};
  o.substates_per_class = 0;
  EXPECT_THROW((void)substate_counts(o), std::invalid_argument);
  o.substates_per_class = 17;
  EXPECT_THROW((void)substate_counts(o), std::invalid_argument);
  o.substates_per_class = 2;
  o.iterations = -1;
  EXPECT_THROW((void)substate_counts(o), std::invalid_argument);
  o.iterations = 10;
  EXPECT_THROW((void)train_substates(s, x, {0, 0}, {}, o), std::invalid_argument);
  EXPECT_THROW((void)train_substates(s, x, {4}, {}, o), std::invalid_argument);
  EXPECT_THROW((void)train_substates(s, x, {}, {}, o), std::invalid_argument);
  EXPECT_THROW((void)train_substates(s, x.topRows(24), {0}, {}, o), std::invalid_argument);
  const SubstateModel m = train_substates(s, x, {0, 1}, {}, o);
  EXPECT_THROW((void)infer_classes(m, x.topRows(24), Inference::HsmmViterbi), std::invalid_argument);
  EXPECT_EQ(describe(o), "substates 2");
  o.substates = {2, 2, 1, 1, 2, 1, 1, 1};
  o.iterations = 3;
  EXPECT_EQ(describe(o), "substates 2,2,1,1,2,1,1,1 em=3");
}

TEST(Substates, OnRealDataTheDocumentedFigures) {
  if (!testing::kasteren_present()) GTEST_SKIP() << testing::kasteren_missing();
  const Slices s = discretise(load_house_a(testing::kasteren_dir()), Protocol::Paper);
  EvaluationOptions f{Representation::ChangePointLast, Inference::Viterbi, {}};
  f.silence = true;
  SubstateOptions o;
  o.substates = {2, 2, 1, 1, 2, 1, 1, 1};
  const Evaluation ev = substate_leave_one_day_out(s, f, o);
  EXPECT_EQ(ev.confusion.sum(), 40004);
  // docs/recognition.md: 94.0% / 81.9% (the plain model with silence: 93.8% / 81.6%).
  EXPECT_NEAR(ev.timeslice_accuracy, 0.9397, 0.0005);
  EXPECT_NEAR(ev.class_accuracy, 0.8187, 0.0005);
}

}  // namespace
}  // namespace cohabit::recognition::kasteren
