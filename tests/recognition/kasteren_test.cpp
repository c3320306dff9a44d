// The van Kasteren House A reader and leave-one-day-out evaluation (recognition/kasteren.h):
// parsing and errors on small texts written here, discretisation rules on a hand-made day, and,
// when the real data is present, its counts and an end-to-end run.
#include "recognition/kasteren.h"
#include "recognition/kasteren_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tests/recognition/kasteren_dir.h"

namespace cohabit::recognition::kasteren {
namespace {

const char* kSensorHeader = "Start time\tEnd time\tID\tVal\r\n--------------------\t--------------------\t--\t---\r\n";
const char* kActivityHeader = "Start time\tEnd time\tID\r\n--------------------\t--------------------\t--\r\n";

std::string error_of(const std::string& text, bool sensors) {
  try {
    if (sensors) (void)parse_sensor_file(text, "s.txt");
    else (void)parse_activity_file(text, "a.txt");
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Kasteren, TimesParseAndFormat) {
  const auto t = parse_time("25-Feb-2008 00:22:46");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(*t % 86400, 22 * 60 + 46);
  EXPECT_EQ(format_time(*t), "25-Feb-2008 00:22:46");
  EXPECT_EQ(*parse_time("01-Mar-2008 00:00:00") - *parse_time("29-Feb-2008 00:00:00"), 86400);  // leap year
  EXPECT_EQ(format_date(*parse_time("23-Mar-2008 19:04:58")), "23-Mar-2008");
  for (const char* bad : {"30-Feb-2008 00:00:00", "25-Fev-2008 00:00:00", "25-Feb-2008 24:00:00", "25-02-2008 00:00:00",
                          "25-Feb-2008 0:00:00", ""})
    EXPECT_FALSE(parse_time(bad).has_value()) << bad;
}

TEST(Kasteren, ParsesRowsHeadersAndTheLengthTrailer) {
  const std::string text = std::string(kSensorHeader) + "25-Feb-2008 00:20:14\t25-Feb-2008 00:22:57\t24\t1\r\n" +
                           "25-Feb-2008 09:33:41\t25-Feb-2008 09:33:42\t1\t1\r\nLength: 2";
  int declared = 0;
  const std::vector<Interval> rows = parse_sensor_file(text, "s.txt", &declared);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(declared, 2);
  EXPECT_EQ(rows[0].id, 24);
  EXPECT_EQ(rows[0].end - rows[0].start, 2 * 60 + 43);
  EXPECT_EQ(rows[1].line, 4);
  // LF line ends are as good as CRLF.
  const std::string lf = std::string(kActivityHeader) + "25-Feb-2008 00:22:46\t25-Feb-2008 09:34:12\t10\nLength: 1\n";
  EXPECT_EQ(parse_activity_file(lf, "a.txt").size(), 1u);
}

TEST(Kasteren, ErrorsNameFileLineColumnAndWhatWasExpected) {
  const std::string s = kSensorHeader;
  EXPECT_EQ(error_of(s + "25-Feb-2008 00:20\t25-Feb-2008 00:22:57\t24\t1\r\nLength: 1", true),
            "s.txt:3:1: error: expected a start time `DD-Mon-YYYY HH:MM:SS`");
  EXPECT_EQ(error_of(s + "25-Feb-2008 00:20:14\t25-Feb-2008 00:22:57\t3\t1\r\nLength: 1", true),
            "s.txt:3:43: error: expected a House A sensor ID (1, 5, 6, 7, 8, 9, 12, 13, 14, 17, 18, 20, 23, 24), got 3");
  EXPECT_EQ(error_of(s + "25-Feb-2008 00:20:14\t25-Feb-2008 00:10:00\t24\t1\r\nLength: 1", true),
            "s.txt:3:22: error: expected an end time not before the start time");
  EXPECT_EQ(error_of(s + "25-Feb-2008 00:20:14\t25-Feb-2008 00:22:57\t24\t0\r\nLength: 1", true),
            "s.txt:3:46: error: expected the value 1");
  EXPECT_EQ(error_of(s + "25-Feb-2008 00:20:14\t25-Feb-2008 00:22:57\r\nLength: 1", true),
            "s.txt:3:42: error: expected a tab and then an ID");
  EXPECT_EQ(error_of(s + "25-Feb-2008 00:20:14\t25-Feb-2008 00:22:57\t24\t1\r\n", true),
            "s.txt:4:1: error: expected a last line `Length: N`");
  EXPECT_EQ(error_of("Start\tEnd\tID\r\n", false), "a.txt:1:1: error: expected the header `Start time<TAB>End time<TAB>ID`");
  EXPECT_EQ(error_of(std::string(kActivityHeader) + "25-Feb-2008 00:22:46\t25-Feb-2008 09:34:12\t11\r\nLength: 1", false),
            "a.txt:3:43: error: expected a House A activity ID (1, 4, 5, 10, 13, 15, 17), got 11");
  EXPECT_EQ(error_of(std::string(kActivityHeader) + "Length: x", false), "a.txt:3:8: error: expected the row count after `Length:`");
  // A trailer that disagrees with the rows: a row was lost or added.
  EXPECT_EQ(error_of(s + "25-Feb-2008 00:20:14\t25-Feb-2008 00:22:57\t24\t1\r\nLength: 2", true),
            "s.txt:4:8: error: expected `Length: 1` (the rows above), got 2: a row is missing or extra");
}

TEST(Kasteren, MissingFolderOrFileIsNamed) {
  try {
    (void)load_house_a("/nonexistent/kasteren");
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/kasteren: error: no such folder");
  }
}

/// One hand-made day, 25 Feb 2008 (times in minutes after midnight):
///   go to bed 00:10-08:00 with a toilet visit 03:00:20-03:00:50 inside it (nested: the toilet
///   must keep its slice); breakfast 08:30:30-08:32:10 (slices 510-512).
///   Sensors: bedroom door (24) 00:09:50-00:10:05 (slice 9, changes in slice 9 and 10),
///   toilet flush (14) 03:00:40-03:00:41, fridge (8) 08:30:40-08:31:20 (slices 510-511).
HouseData hand_made_day() {
  const std::string sensors = std::string(kSensorHeader) + "25-Feb-2008 00:09:50\t25-Feb-2008 00:10:05\t24\t1\r\n" +
                              "25-Feb-2008 03:00:40\t25-Feb-2008 03:00:41\t14\t1\r\n" +
                              "25-Feb-2008 08:30:40\t25-Feb-2008 08:31:20\t8\t1\r\nLength: 3";
  const std::string acts = std::string(kActivityHeader) + "25-Feb-2008 00:10:00\t25-Feb-2008 08:00:00\t10\r\n" +
                           "25-Feb-2008 03:00:20\t25-Feb-2008 03:00:50\t4\r\n" +
                           "25-Feb-2008 08:30:30\t25-Feb-2008 08:32:10\t13\r\nLength: 3";
  HouseData d;
  d.sensors = parse_sensor_file(sensors, "s.txt");
  d.activities = parse_activity_file(acts, "a.txt");
  return d;
}

TEST(Kasteren, DiscretisesWholeDaysWithTheDocumentedLabelRule) {
  const Slices s = discretise(hand_made_day());
  EXPECT_EQ(s.days, 1);
  EXPECT_EQ(s.size(), 1440u);
  EXPECT_EQ(s.day_name(0), "25-Feb-2008");
  EXPECT_EQ(s.labels[9], 0);                         // before bed: idle
  EXPECT_EQ(s.labels[10], class_of_activity(10));    // 00:10 opens the night
  EXPECT_EQ(s.labels[179], class_of_activity(10));
  EXPECT_EQ(s.labels[180], class_of_activity(4));    // the nested toilet visit wins its slice
  EXPECT_EQ(s.labels[181], class_of_activity(10));
  EXPECT_EQ(s.labels[479], class_of_activity(10));   // 07:59, the last slice before 08:00:00
  EXPECT_EQ(s.labels[480], 0);                       // the end second itself is not occupied
  EXPECT_EQ(s.labels[510], class_of_activity(13));
  EXPECT_EQ(s.labels[512], class_of_activity(13));   // 08:32:00-08:32:09 still counts
  EXPECT_EQ(s.labels[513], 0);
  EXPECT_EQ(class_names()[static_cast<std::size_t>(class_of_activity(13))], "prepare breakfast");

  const int door = sensor_index(24), flush = sensor_index(14), fridge = sensor_index(8);
  EXPECT_EQ(s.raw(9, door), 1.0);
  EXPECT_EQ(s.raw(10, door), 1.0);  // open until 00:10:05
  EXPECT_EQ(s.raw(11, door), 0.0);
  EXPECT_EQ(s.changepoint(9, door), 1.0);
  EXPECT_EQ(s.changepoint(10, door), 1.0);
  EXPECT_EQ(s.changepoint(11, door), 0.0);
  EXPECT_EQ(s.last.row(8).sum(), 0.0);  // nothing has changed yet
  EXPECT_EQ(s.last(9, door), 1.0);
  EXPECT_EQ(s.last(179, door), 1.0);    // the door stays last all night ...
  EXPECT_EQ(s.last(180, flush), 1.0);   // ... until the flush
  EXPECT_EQ(s.last(180, door), 0.0);
  EXPECT_EQ(s.last(509, flush), 1.0);
  EXPECT_EQ(s.last(510, fridge), 1.0);
  EXPECT_EQ(s.raw.col(fridge).sum(), 2.0);  // slices 510 and 511
  const FeatureMatrix both = s.features(Representation::ChangePointLast);
  EXPECT_EQ(both.cols(), 28);
  EXPECT_EQ(both(180, flush), 1.0);
  EXPECT_EQ(both(180, 14 + flush), 1.0);
  EXPECT_EQ(representation_from_string("changepoint+last"), Representation::ChangePointLast);
  EXPECT_FALSE(representation_from_string("cp").has_value());
}

TEST(Kasteren, RealDataHasTheDocumentedShape) {
  if (!testing::kasteren_present()) GTEST_SKIP() << testing::kasteren_missing();
  const HouseData data = load_house_a(testing::kasteren_dir());
  EXPECT_EQ(data.sensors.size(), 1319u);  // the row the public copy lost is restored (see its README)
  EXPECT_EQ(data.declared_sensor_rows, 1319);
  // The restored row: the bedroom door open all day on 25 Feb.
  const auto door = std::find_if(data.sensors.begin(), data.sensors.end(), [](const Interval& r) {
    return r.id == 24 && r.start == *parse_time("25-Feb-2008 09:33:47");
  });
  ASSERT_NE(door, data.sensors.end());
  EXPECT_EQ(door->end, *parse_time("25-Feb-2008 17:21:12"));
  EXPECT_EQ(door->line, 5);
  EXPECT_EQ(data.activities.size(), 245u);
  EXPECT_EQ(data.declared_activity_rows, 245);
  const Slices s = discretise(data);
  EXPECT_EQ(s.days, 28);  // 25 Feb - 23 Mar 2008
  EXPECT_EQ(s.size(), 28u * 1440u);
  EXPECT_EQ(s.day_name(0), "25-Feb-2008");
  EXPECT_EQ(s.day_name(27), "23-Mar-2008");
  EXPECT_EQ(s.labels[21], 0);                         // 00:21, before the first night
  EXPECT_EQ(s.labels[22], class_of_activity(10));     // go to bed from 00:22:46
  EXPECT_EQ(s.labels[9 * 60 + 37], class_of_activity(4));  // toilet 09:37:17-09:38:02
  std::vector<int> count(kClasses, 0);
  for (const int l : s.labels) ++count[static_cast<std::size_t>(l)];
  for (int c = 0; c < kClasses; ++c) EXPECT_GT(count[static_cast<std::size_t>(c)], 30) << class_names()[static_cast<std::size_t>(c)];
  EXPECT_GT(count[static_cast<std::size_t>(class_of_activity(1))], count[static_cast<std::size_t>(class_of_activity(4))]);
}

TEST(Kasteren, LeaveOneDayOutClearsSensibleFloors) {
  if (!testing::kasteren_present()) GTEST_SKIP() << testing::kasteren_missing();
  const Slices s = discretise(load_house_a(testing::kasteren_dir()));
  const Evaluation best = leave_one_day_out(s, {Representation::ChangePointLast, Inference::Viterbi, {}});
  EXPECT_EQ(best.folds.size(), 28u);
  EXPECT_EQ(best.confusion.sum(), 28 * 1440);
  EXPECT_GT(best.timeslice_accuracy, 0.85);
  EXPECT_GT(best.class_accuracy, 0.70);
  const Evaluation online = leave_one_day_out(s, {Representation::ChangePointLast, Inference::Forward, {}});
  EXPECT_GT(online.timeslice_accuracy, 0.85);
  EXPECT_GT(online.class_accuracy, 0.65);
  const Evaluation raw = leave_one_day_out(s, {Representation::Raw, Inference::Viterbi, {}});
  EXPECT_GT(raw.timeslice_accuracy, 0.40);
  EXPECT_LT(raw.timeslice_accuracy, best.timeslice_accuracy);  // the paper's finding: raw is worst
  EXPECT_LT(raw.class_accuracy, best.class_accuracy);
  for (const double a : best.per_class) EXPECT_FALSE(std::isnan(a));
}

TEST(Kasteren, HourAndSilenceFeaturesAreOneHotAndCausal) {
  const Slices s = discretise(hand_made_day());
  EvaluationOptions o{Representation::ChangePointLast, Inference::Viterbi, {}};
  o.hour_bins = 24;
  o.silence = true;
  const FeatureMatrix x = feature_matrix(s, o);
  ASSERT_EQ(x.cols(), 28 + 24 + 7);
  EXPECT_TRUE((x.middleCols(28, 24).rowwise().sum().array() == 1.0).all());
  EXPECT_TRUE((x.rightCols(7).rowwise().sum().array() == 1.0).all());
  EXPECT_EQ(x(0, 28 + 0), 1.0);                 // 00:00 is in hour 0
  EXPECT_EQ(x(8 * 60 + 30, 28 + 8), 1.0);       // 08:30 in hour 8
  const auto silence_bin = [&](Eigen::Index t) {
    Eigen::Index b = 0;
    x.rightCols(7).row(t).maxCoeff(&b);
    return b;
  };
  EXPECT_EQ(silence_bin(0), 6);    // nothing has changed yet: the longest silence
  EXPECT_EQ(silence_bin(9), 0);    // the bedroom door opens in slice 9
  EXPECT_EQ(silence_bin(10), 0);   // and closes in slice 10
  EXPECT_EQ(silence_bin(11), 1);   // 1 slice of quiet
  EXPECT_EQ(silence_bin(13), 2);   // 3 slices
  EXPECT_EQ(silence_bin(20), 3);   // 10
  EXPECT_EQ(silence_bin(40), 4);   // 30
  EXPECT_EQ(silence_bin(100), 5);  // 90
  EXPECT_EQ(silence_bin(179), 5);  // 169
  EXPECT_EQ(silence_bin(180), 0);  // the flush
  EXPECT_EQ(describe(o), "changepoint+last+hour24+silence");
  o.counting.initial_pseudocount = o.counting.transition_pseudocount = o.counting.emission_pseudocount = 0.1;
  EXPECT_EQ(describe(o), "changepoint+last+hour24+silence a=0.1");
  o.hour_bins = 7;  // does not divide 1440
  EXPECT_THROW((void)feature_matrix(s, o), std::invalid_argument);
}

/// Four days of the hand-made day's pattern in 1 h slices, enough for nested selection to run.
Slices four_days() {
  std::string sensors = kSensorHeader, acts = kActivityHeader;
  for (const char* day : {"25", "26", "27", "28"}) {
    const std::string d = std::string(day) + "-Feb-2008 ";
    sensors += d + "00:09:50\t" + d + "00:10:05\t24\t1\r\n" + d + "03:00:40\t" + d + "03:00:41\t14\t1\r\n" + d +
               "08:30:40\t" + d + "08:31:20\t8\t1\r\n" + d + "12:00:00\t" + d + "12:00:10\t12\t1\r\n";
    acts += d + "00:10:00\t" + d + "08:00:00\t10\r\n" + d + "08:30:30\t" + d + "09:32:10\t13\r\n" + d + "12:00:10\t" +
            d + "18:00:00\t1\r\n";
  }
  HouseData data;
  data.sensors = parse_sensor_file(sensors + "Length: 16", "s.txt");
  data.activities = parse_activity_file(acts + "Length: 12", "a.txt");
  return discretise(data, 3600);
}

TEST(Kasteren, NestedSelectionNeverSeesTheOuterTestDay) {
  const Slices s = four_days();
  ASSERT_EQ(s.days, 4);
  std::vector<int> calls(4, 0), finals(4, 0);
  bool leaked = false;
  NestedOptions o;
  o.grid = selection_grid({Representation::ChangePointLast, Representation::Last});
  o.observer = [&](int outer, int evaluated, const std::vector<int>& training) {
    ++calls[static_cast<std::size_t>(outer)];
    // The day held out by the outer fold, and the day being inferred, are never trained on.
    if (std::find(training.begin(), training.end(), outer) != training.end()) leaked = true;
    if (std::find(training.begin(), training.end(), evaluated) != training.end()) leaked = true;
    if (evaluated == outer) {
      ++finals[static_cast<std::size_t>(outer)];
      EXPECT_EQ(training.size(), 3u);  // the final model uses all the other days
    } else {
      EXPECT_EQ(training.size(), 2u);
    }
  };
  const NestedEvaluation ne = nested_leave_one_day_out(s, o);
  EXPECT_FALSE(leaked);
  for (int d = 0; d < 4; ++d) {
    EXPECT_EQ(finals[static_cast<std::size_t>(d)], 1);
    EXPECT_EQ(calls[static_cast<std::size_t>(d)], 40 * 3 + 1);  // 40 candidates x 3 inner days, then the outer
  }
  ASSERT_EQ(ne.chosen.size(), 4u);
  EXPECT_EQ(ne.evaluation.folds.size(), 4u);
  EXPECT_EQ(ne.evaluation.confusion.sum(), 4 * 24);
  EXPECT_EQ(default_selection_grid().size(), 20u);
}

TEST(Kasteren, DayCountsEqualCountingAfresh) {
  const Slices s = four_days();
  EvaluationOptions o{Representation::ChangePointLast, Inference::Viterbi, {}};
  o.hour_bins = 4;
  o.silence = true;
  const DayCounts dc(s, o);
  const FeatureMatrix x = feature_matrix(s, o);
  const std::vector<LabelledSequence> train{{&s.labels, 0, 24, &x}, {&s.labels, 48, 24, &x}};
  const BernoulliHmm a = estimate_by_counting(train, kClasses, o.counting);
  const BernoulliHmm b = dc.model({0, 2}, o.counting);
  EXPECT_TRUE(a.hmm.transition.isApprox(b.hmm.transition, 0.0));
  EXPECT_TRUE(a.emission.on().isApprox(b.emission.on(), 0.0));
  EXPECT_TRUE(dc.log_likelihoods(b.emission, 1).isApprox(b.emission.log_likelihoods(dc.day(1)), 1e-12));
  EXPECT_EQ(dc.infer(b, 1, Inference::Viterbi), infer_day(b, dc.day(1), Inference::Viterbi));
  EXPECT_EQ(dc.infer(b, 1, Inference::Forward), infer_day(b, dc.day(1), Inference::Forward));
  EXPECT_THROW((void)dc.model({0, 0}, o.counting), std::invalid_argument);
  EXPECT_THROW((void)dc.model({4}, o.counting), std::invalid_argument);
}

TEST(Kasteren, NestedSelectionOnRealDataBeatsThePlainModel) {
  if (!testing::kasteren_present()) GTEST_SKIP() << testing::kasteren_missing();
  const Slices s = discretise(load_house_a(testing::kasteren_dir()));
  // With one candidate there is nothing to choose: the plain leave-one-day-out, via summed counts.
  EvaluationOptions plain{Representation::ChangePointLast, Inference::Viterbi, {}};
  NestedOptions one;
  one.grid = {plain};
  EXPECT_EQ(nested_leave_one_day_out(s, one).evaluation.confusion, leave_one_day_out(s, plain).confusion);
  const NestedEvaluation ne = nested_leave_one_day_out(s, {});
  EXPECT_EQ(ne.evaluation.confusion.sum(), 28 * 1440);
  EXPECT_GT(ne.evaluation.timeslice_accuracy, 0.905);
  EXPECT_GT(ne.evaluation.class_accuracy, 0.79);
  for (const EvaluationOptions& c : ne.chosen) EXPECT_TRUE(c.silence);  // every fold's inner folds want it
}

TEST(Kasteren, DaySegmentsJoinConsecutiveTrainingDaysOnly) {
  // Three days of four slices: 1 1 0 0 | 0 2 2 1 | 1 1 1 0.
  Slices s;
  s.slices_per_day = 4;
  s.days = 3;
  s.day_starts = {0, 4, 8, 12};
  s.labels = {1, 1, 0, 0, 0, 2, 2, 1, 1, 1, 1, 0};
  // All three days form one run: complete segments 0x3 (across the first midnight), 2x2 and 1x4
  // (across the second); the first and last segments touch the ends and are not durations.
  SegmentCounts c = count_day_segments(s, {2, 0, 1});
  EXPECT_EQ(c.durations[0], std::vector<int>{3});
  EXPECT_EQ(c.durations[1], std::vector<int>{4});
  EXPECT_EQ(c.durations[2], std::vector<int>{2});
  EXPECT_EQ(c.first(1), 2.0);  // midnights of days 0 and 2 are "leave house", of day 1 idle
  EXPECT_EQ(c.first(0), 1.0);
  EXPECT_EQ(c.switches(1, 0), 2.0);
  EXPECT_EQ(c.switches(0, 2), 1.0);
  EXPECT_EQ(c.switches(2, 1), 1.0);
  EXPECT_EQ(c.switches.sum(), 4.0);
  // Leaving day 1 out: days 0 and 2 are not joined, nothing complete is left, and no switch is
  // counted across the gap (day 0 ends in 0, day 2 starts in 1).
  c = count_day_segments(s, {0, 2});
  for (const std::vector<int>& d : c.durations) EXPECT_TRUE(d.empty());
  EXPECT_EQ(c.switches(1, 0), 2.0);
  EXPECT_EQ(c.switches(0, 1), 0.0);
  EXPECT_EQ(c.switches.sum(), 2.0);
  EXPECT_THROW((void)count_day_segments(s, {0, 0}), std::invalid_argument);
  EXPECT_THROW((void)count_day_segments(s, {3}), std::invalid_argument);
  EXPECT_NO_THROW(count_hsmm(s, {0, 1, 2}, hsmm_options({}, 4)).validate());
  EXPECT_THROW((void)infer_day(BernoulliHmm{Hmm{}, BernoulliEmission(Eigen::MatrixXd::Constant(1, 1, 0.5))},
                               FeatureMatrix::Zero(1, 1), Inference::HsmmViterbi),
               std::invalid_argument);
  EXPECT_EQ(to_string(Inference::HsmmViterbi), "hsmm-viterbi");
}

TEST(Kasteren, ExplicitDurationsOnRealDataClearTheirFloors) {
  if (!testing::kasteren_present()) GTEST_SKIP() << testing::kasteren_missing();
  const Slices s = discretise(load_house_a(testing::kasteren_dir()));
  EvaluationOptions o{Representation::ChangePointLast, Inference::HsmmViterbi, {}};
  o.silence = true;
  const Evaluation ev = leave_one_day_out(s, o);
  EXPECT_EQ(ev.confusion.sum(), 28 * 1440);
  EXPECT_GT(ev.timeslice_accuracy, 0.915);  // measured 92.0%
  EXPECT_GT(ev.class_accuracy, 0.785);      // measured 79.5%
  // As a nested-selection candidate beside the HMM ones, decoded via the summed-count path: the
  // one-candidate grid reproduces the plain leave-one-day-out exactly.
  NestedOptions one;
  one.grid = {o};
  const NestedEvaluation ne = nested_leave_one_day_out(s, one);
  EXPECT_EQ(ne.evaluation.confusion, ev.confusion);
  EXPECT_EQ(ne.chosen.front().inference, Inference::HsmmViterbi);
}

TEST(Kasteren, ClassAccuracyIsTheMeanOfPerClassRecalls) {
  Eigen::MatrixXi c = Eigen::MatrixXi::Zero(3, 3);
  c << 8, 2, 0,   // class 0: 8 of 10
      0, 1, 1,    // class 1: 1 of 2
      0, 0, 0;    // class 2: absent, left out of the mean
  EXPECT_NEAR(class_accuracy(c), (0.8 + 0.5) / 2, 1e-12);
  EXPECT_TRUE(std::isnan(per_class_accuracy(c)[2]));
}

}  // namespace
}  // namespace cohabit::recognition::kasteren
