// The paper protocol's slicing (recognition/kasteren_paper.cpp) on a hand-made two-day file that
// exercises each of its conventions, set against the strict protocol where they differ; and, when
// the real data is present, its span and the plain model's figures under it.
#include "recognition/kasteren.h"
#include "recognition/kasteren_published.h"
#include "recognition/kasteren_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/recognition/kasteren_dir.h"

namespace cohabit::recognition::kasteren {
namespace {

const char* kSensorHeader = "Start time\tEnd time\tID\tVal\r\n--------------------\t--------------------\t--\t---\r\n";
const char* kActivityHeader = "Start time\tEnd time\tID\r\n--------------------\t--------------------\t--\r\n";

/// Across the midnight of 24/25 Feb 2008. The first activity starts at 23:50:30, so slice k opens
/// at 23:50:30 + k min; the last one ends at 00:45:00 (offset 54.5 min, marked in slice 55).
///   activities, in file order:
///     23:50:30-00:05:10 bed        slices 0..15 (end at 14.67 min rounds up to 15)
///     23:55:45-23:57:00 toilet     slices 5..7, overwriting the night (a later row)
///     00:10:30-00:20:30 dinner     slices 20..30 (end exactly on a boundary: the slice it opens)
///     00:12:30-00:30:30 breakfast  slices 22..40: a later and longer row wins the overlap
///     00:40:30-00:45:00 drink      slices 50..55, the timeline's end
///   sensors:
///     23:40:00-23:52:00 bedroom door (24): on before the timeline (not marked), off in slice 2
///     23:56:35-23:56:36 toilet flush (14) and 23:57:20-23:57:25 toilet door (5): both in slice 6,
///       the door later in time, but "last" is the higher sensor number, the flush
///     00:10:40-00:12:30 fridge (8): on in slice 20, off exactly on the boundary of slice 22
///     00:44:00-01:00:00 washing machine (20): on in slice 53, off after the timeline
///     00:50:00-00:50:05 front door (12): entirely after the timeline, never marked
HouseData two_days() {
  const std::string sensors = std::string(kSensorHeader) + "24-Feb-2008 23:40:00\t24-Feb-2008 23:52:00\t24\t1\r\n" +
                              "24-Feb-2008 23:56:35\t24-Feb-2008 23:56:36\t14\t1\r\n" +
                              "24-Feb-2008 23:57:20\t24-Feb-2008 23:57:25\t5\t1\r\n" +
                              "25-Feb-2008 00:10:40\t25-Feb-2008 00:12:30\t8\t1\r\n" +
                              "25-Feb-2008 00:44:00\t25-Feb-2008 01:00:00\t20\t1\r\n" +
                              "25-Feb-2008 00:50:00\t25-Feb-2008 00:50:05\t12\t1\r\nLength: 6";
  const std::string acts = std::string(kActivityHeader) + "24-Feb-2008 23:50:30\t25-Feb-2008 00:05:10\t10\r\n" +
                           "24-Feb-2008 23:55:45\t24-Feb-2008 23:57:00\t4\r\n" +
                           "25-Feb-2008 00:10:30\t25-Feb-2008 00:20:30\t15\r\n" +
                           "25-Feb-2008 00:12:30\t25-Feb-2008 00:30:30\t13\r\n" +
                           "25-Feb-2008 00:40:30\t25-Feb-2008 00:45:00\t17\r\nLength: 5";
  HouseData d;
  d.sensors = parse_sensor_file(sensors, "s.txt");
  d.activities = parse_activity_file(acts, "a.txt");
  return d;
}

int cls(int activity_id) { return class_of_activity(activity_id); }

/// The "last" sensor's ID in slice t, or 0 when no sensor has changed yet.
int last_id(const Slices& s, Eigen::Index t) {
  for (Eigen::Index k = 0; k < s.last.cols(); ++k)
    if (s.last(t, k) != 0.0) return kSensorIds[static_cast<std::size_t>(k)];
  return 0;
}

TEST(KasterenPaper, TheTimelineRunsFromTheFirstActivitysStartToTheLastOnesEnd) {
  const Slices s = discretise_paper(two_days());
  EXPECT_EQ(format_time(s.start), "24-Feb-2008 23:50:30");
  EXPECT_EQ(s.size(), 56u);  // slice 55 holds the mark of the end at 54.5 min
  EXPECT_EQ(s.raw.rows(), 56);
  // Days are cut at the midnight the slices' starts cross: 23:59:30 is day 0, 00:00:30 day 1.
  ASSERT_EQ(s.days, 2);
  EXPECT_EQ(s.day_starts, (std::vector<std::size_t>{0, 10, 56}));
  EXPECT_EQ(s.day_name(0), "24-Feb-2008");
  EXPECT_EQ(s.day_name(1), "25-Feb-2008");
  // The hour-of-day feature reads the clock, not the slice index.
  EXPECT_EQ(s.slice_of_day(0), 1430);
  EXPECT_EQ(s.slice_of_day(10), 0);
  EXPECT_EQ(s.slices_per_day, 1440);
}

TEST(KasterenPaper, EndsRoundUpAndLaterRowsWin) {
  const Slices s = discretise_paper(two_days());
  std::vector<int> want(56, 0);
  for (int t = 0; t <= 15; ++t) want[t] = cls(10);
  for (int t = 5; t <= 7; ++t) want[t] = cls(4);    // 23:57:00 lies in slice 6: marked in 7
  for (int t = 20; t <= 30; ++t) want[t] = cls(15);  // 00:20:30 opens slice 30
  for (int t = 22; t <= 40; ++t) want[t] = cls(13);  // the later row, though longer
  for (int t = 50; t <= 55; ++t) want[t] = cls(17);
  EXPECT_EQ(s.labels, want);
  // The strict protocol lets the shorter dinner keep the overlap.
  const Slices strict = discretise(two_days());
  EXPECT_EQ(strict.labels[1440 + 15], cls(15));  // 25-Feb 00:15, day 1 of the strict grid
  EXPECT_EQ(s.labels[25], cls(13));              // slice 25 opens at 00:15:30
}

TEST(KasterenPaper, SensorsMarkStartsDownEndsUpAndNothingOutsideTheTimeline) {
  const Slices s = discretise_paper(two_days());
  const Eigen::Index door = sensor_index(24), flush = sensor_index(14), toilet = sensor_index(5);
  const Eigen::Index fridge = sensor_index(8), washer = sensor_index(20), front = sensor_index(12);
  // Bedroom door: on before the timeline is dropped, raw clipped to 0..2, off marked in slice 2.
  for (Eigen::Index t = 0; t < 56; ++t) {
    EXPECT_EQ(s.raw(t, door), t <= 2 ? 1.0 : 0.0) << t;
    EXPECT_EQ(s.changepoint(t, door), t == 2 ? 1.0 : 0.0) << t;
  }
  // The flush (23:56:35-36) and the toilet door (23:57:20-25) both switch on in slice 6 and off
  // in slice 7 (rounded up).
  for (const Eigen::Index k : {flush, toilet})
    for (Eigen::Index t = 0; t < 56; ++t) EXPECT_EQ(s.changepoint(t, k), t == 6 || t == 7 ? 1.0 : 0.0) << k << " " << t;
  // Fridge: on in 20 (00:10:30 + 10 s), off exactly at the start of slice 22: marked there.
  for (Eigen::Index t = 0; t < 56; ++t) {
    EXPECT_EQ(s.changepoint(t, fridge), t == 20 || t == 22 ? 1.0 : 0.0) << t;
    EXPECT_EQ(s.raw(t, fridge), t >= 20 && t <= 22 ? 1.0 : 0.0) << t;
  }
  // Washing machine: on in 53, raw to the timeline's end, its off never marked.
  for (Eigen::Index t = 0; t < 56; ++t) {
    EXPECT_EQ(s.changepoint(t, washer), t == 53 ? 1.0 : 0.0) << t;
    EXPECT_EQ(s.raw(t, washer), t >= 53 ? 1.0 : 0.0) << t;
  }
  EXPECT_EQ(s.changepoint.col(front).sum(), 0.0);
  EXPECT_EQ(s.raw.col(front).sum(), 0.0);
}

TEST(KasterenPaper, LastTakesTheHighestSensorNumberOfASlice) {
  const Slices s = discretise_paper(two_days());
  for (Eigen::Index t = 0; t < 56; ++t) {
    int want = 0;  // nothing changed inside the timeline yet
    if (t >= 2) want = 24;
    if (t >= 6) want = 14;  // not 5, which changed later in the same slice
    if (t >= 20) want = 8;
    if (t >= 53) want = 20;
    EXPECT_EQ(last_id(s, t), want) << t;
  }
  // The strict protocol takes the latest change in time: the toilet door, from 23:57:20.
  const Slices strict = discretise(two_days());
  EXPECT_EQ(last_id(strict, (23 * 60 + 57)), 5);
}

/// The ID of the sensor set in row t of a last-like matrix, or 0.
int id_in(const FeatureMatrix& m, Eigen::Index t) {
  for (Eigen::Index k = 0; k < m.cols(); ++k)
    if (m(t, k) != 0.0) return kSensorIds[static_cast<std::size_t>(k)];
  return 0;
}

TEST(KasterenPaper, LastWithoutASensorTakesTheNextChangeOfItsSliceOrKeepsThePrevious) {
  const Slices s = discretise_paper(two_days());
  ASSERT_EQ(s.changes.size(), s.size());
  EXPECT_EQ(s.changes[6], (std::vector<int>{sensor_index(5), sensor_index(14)}));  // rule 4's order
  const FeatureMatrix no_flush = last_without(s, 14);
  const FeatureMatrix no_fridge = last_without(s, 8);
  const FeatureMatrix no_bedroom = last_without(s, 24);
  for (Eigen::Index t = 0; t < 56; ++t) {
    const int last = last_id(s, t);
    // The flush shared slice 6 with the toilet door: without it, the door.
    EXPECT_EQ(id_in(no_flush, t), last == 14 ? 5 : last) << t;
    // The fridge was alone in its slices: without it, the flush before it stays last.
    EXPECT_EQ(id_in(no_fridge, t), last == 8 ? 14 : last) << t;
    // The bedroom door was the first change: without it, nothing until slice 6.
    EXPECT_EQ(id_in(no_bedroom, t), last == 24 ? 0 : last) << t;
  }
  // A sensor that never changes leaves last as it is.
  EXPECT_EQ(last_without(s, 1), s.last);
  // In the features: only the last columns change, and the (last, silence) pair follows them.
  EvaluationOptions o{Representation::ChangePointLast, Inference::Viterbi, {}};
  o.last_silence = true;
  const FeatureMatrix plain = feature_matrix(s, o);
  o.last_without = 14;
  const FeatureMatrix x = feature_matrix(s, o);
  EXPECT_EQ(x.leftCols(14), plain.leftCols(14));
  EXPECT_EQ(x.middleCols(14, 14), no_flush);
  EXPECT_EQ(x(6, 28 + static_cast<Eigen::Index>(sensor_index(5)) * 7 + 0), 1.0);  // (toilet door, a change now)
  EXPECT_EQ(describe(o), "changepoint+last+lastxsilence last-without-14");
  // The strict protocol keeps its changes in time order: the door after the flush.
  const Slices strict = discretise(two_days());
  const auto minute = static_cast<std::size_t>(23 * 60 + 56);
  EXPECT_EQ(strict.changes[minute], (std::vector<int>{sensor_index(14), sensor_index(14)}));
  EXPECT_EQ(strict.changes[minute + 1], (std::vector<int>{sensor_index(5), sensor_index(5)}));
  EXPECT_EQ(id_in(last_without(strict, 5), static_cast<Eigen::Index>(minute + 1)), 14);
  // Bad input.
  EXPECT_THROW((void)last_without(s, 2), std::invalid_argument);
  Slices by_hand = s;
  by_hand.changes.clear();
  EXPECT_THROW((void)last_without(by_hand, 14), std::invalid_argument);
  // The selection family: none first, then each sensor, 60 candidates with silence on.
  const std::vector<EvaluationOptions> grid = last_without_grid();
  ASSERT_EQ(grid.size(), 60u);
  EXPECT_EQ(grid.front().last_without, 0);
  for (const EvaluationOptions& c : grid) EXPECT_TRUE(c.silence);
}

TEST(KasterenPaper, PartialDaysGoThroughLeaveOneDayOut) {
  const Slices s = discretise(two_days(), Protocol::Paper);
  const Evaluation ev = leave_one_day_out(s, {Representation::ChangePointLast, Inference::Forward, {}});
  EXPECT_EQ(ev.confusion.sum(), 56);
  ASSERT_EQ(ev.folds.size(), 2u);
  EXPECT_EQ(ev.folds[0].slices, 10);
  EXPECT_EQ(ev.folds[1].slices, 46);
  EvaluationOptions hours;
  hours.hour_bins = 24;
  EXPECT_EQ(feature_matrix(s, hours)(0, 28 + 23), 1.0);  // 23:50:30 is in the 24th hour
  EXPECT_EQ(feature_matrix(s, hours)(10, 28), 1.0);      // 00:00:30 in the first
}

TEST(KasterenPaper, TheLastSensorSilencePairIsOneHot) {
  const Slices s = discretise_paper(two_days());
  EvaluationOptions o;
  o.last_silence = true;
  const FeatureMatrix x = feature_matrix(s, o);
  ASSERT_EQ(x.cols(), 28 + 15 * 7);
  for (Eigen::Index t = 0; t < x.rows(); ++t) EXPECT_EQ(x.row(t).tail(105).sum(), 1.0) << t;
  EXPECT_EQ(x(0, 28 + 14 * 7 + 6), 1.0);             // no sensor yet, the longest silence
  EXPECT_EQ(x(2, 28 + sensor_index(24) * 7 + 0), 1.0);  // the bedroom door changes in slice 2
  EXPECT_EQ(x(5, 28 + sensor_index(24) * 7 + 2), 1.0);  // three quiet slices later: bin 3..9
  EXPECT_EQ(describe(o), "changepoint+last+lastxsilence");
}

TEST(KasterenPaper, AZeroEmissionWeightLeavesOnlyTheChain) {
  const Slices s = discretise_paper(two_days());
  // Counted on day 0 (night, toilet, night): with no weight on the evidence, Viterbi follows the
  // chain alone and stays in the start state, the night, whose self-transition is the strongest.
  std::vector<LabelledSequence> train{{&s.labels, s.day_begin(0), s.day_length(0), &s.changepoint}};
  const BernoulliHmm m = estimate_by_counting(train, kClasses);
  const FeatureMatrix day = s.changepoint.middleRows(10, 46);
  EXPECT_EQ(infer_day(m, day, Inference::Viterbi, 0.0), std::vector<int>(46, cls(10)));
  EvaluationOptions weighted;
  weighted.emission_weight = 0.5;
  EXPECT_EQ(describe(weighted), "changepoint+last w=0.5");
}

TEST(KasterenPaper, TheSelectionScoreWeighsTimesliceAsAsked) {
  Eigen::MatrixXi c = Eigen::MatrixXi::Zero(kClasses, kClasses);
  c(0, 0) = 9;  // idle: all right
  c(1, 0) = 1;  // leave house: its one slice wrong
  EXPECT_DOUBLE_EQ(selection_score(c), 0.5 * (0.9 + 0.5));
  EXPECT_DOUBLE_EQ(selection_score(c, 1.0), 0.9);
  EXPECT_DOUBLE_EQ(selection_score(c, 0.0), 0.5);
  EXPECT_THROW((void)selection_score(c, 1.5), std::invalid_argument);
}

TEST(KasterenPaper, ProtocolNamesAndBadInput) {
  EXPECT_EQ(protocol_from_string("paper"), Protocol::Paper);
  EXPECT_EQ(protocol_from_string("strict"), Protocol::Strict);
  EXPECT_EQ(protocol_from_string("Paper"), std::nullopt);
  EXPECT_EQ(to_string(Protocol::Paper), "paper");
  HouseData none = two_days();
  none.activities.clear();
  EXPECT_THROW((void)discretise_paper(none), std::invalid_argument);
  EXPECT_THROW((void)discretise_paper(two_days(), 7), std::invalid_argument);
  HouseData huge = two_days();
  huge.activities.back().end = *parse_time("25-Feb-2108 00:00:00");  // a century of minutes
  EXPECT_THROW((void)discretise_paper(huge), std::invalid_argument);
}

TEST(KasterenPaper, RealDataSpanAndThePlainModel) {
  if (!testing::kasteren_present()) GTEST_SKIP() << testing::kasteren_missing();
  const Slices s = discretise_paper(load_house_a(testing::kasteren_dir()));
  EXPECT_EQ(format_time(s.start), "25-Feb-2008 00:22:46");
  EXPECT_EQ(s.days, 28);
  EXPECT_EQ(s.size(), 40004u);  // 23-Mar 19:04:58 is 40 002.2 min after the start: marked in slice 40 003
  const Evaluation ev = leave_one_day_out(s, {Representation::ChangePointLast, Inference::Viterbi, {}});
  EXPECT_EQ(ev.confusion.sum(), 40004);
  // An independent re-implementation with the authors' slicing gets 91.6 / 79.3 (issue 16).
  EXPECT_NEAR(ev.timeslice_accuracy, 0.916, 0.01);
  EXPECT_NEAR(ev.class_accuracy, 0.793, 0.015);
  // docs/recognition.md: with silence, and the toilet flush left out of last, 94.85 / 81.69
  // offline and 94.30 / 79.47 online (with the flush in last: 93.84 / 81.57, 93.25 / 79.55).
  EvaluationOptions o{Representation::ChangePointLast, Inference::Viterbi, {}};
  o.silence = true;
  o.last_without = 14;
  const Evaluation offline = leave_one_day_out(s, o);
  EXPECT_NEAR(offline.timeslice_accuracy, 0.9485, 0.0005);
  EXPECT_NEAR(offline.class_accuracy, 0.8169, 0.0005);
  o.inference = Inference::Forward;
  const Evaluation online = leave_one_day_out(s, o);
  EXPECT_NEAR(online.timeslice_accuracy, 0.9430, 0.0005);
  EXPECT_NEAR(online.class_accuracy, 0.7947, 0.0005);
}

}  // namespace
}  // namespace cohabit::recognition::kasteren
