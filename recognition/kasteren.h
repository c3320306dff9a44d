// The van Kasteren House A data set (UbiComp 2008): parsing its two files, discretising them into
// the time slices an activity HMM (recognition/hmm.h) is trained and measured on, and the usual
// leave-one-day-out evaluation.
//
//   sensorData.txt, activitiesData.txt --load_house_a--> HouseData (intervals, seconds)
//     --discretise--> Slices: one label and three binary sensor vectors (raw, change point, last)
//     per 60 s slice, over whole days --Slices::features(representation)--> T x D FeatureMatrix
//     --leave_one_day_out--> per day: count an HMM on the other days, infer the day (Viterbi or
//     forward filtering) --> confusion matrix (annotated x inferred), timeslice and class accuracy
//
// Choices made here, and why (docs/recognition.md says the same):
// - Strict protocol (the default): days run midnight to midnight, from the first day with any
//   record to the last: 28 days of 1440 slices for House A. Leave-one-day-out then tests on
//   calendar days, and no slice is left out. The paper protocol (Protocol::Paper) follows the
//   authors' code instead; the conventions below are the strict ones.
// - An interval [start, end] occupies every slice from the one holding `start` to the one holding
//   the last second before `end` (at least the slice holding `start`), so no annotated activity,
//   however short, vanishes between two slices.
// - Where activities claim the same slice the shortest one wins: a toilet visit in the middle of a
//   night keeps its slices rather than disappearing into "go to bed". Slices no activity claims are
//   idle (class 0).
// - Times are the files' local clock; House A's four weeks lie before the 2008 DST change (30
//   March), so every day has 86 400 s.
// - In evaluation each test day is one sequence started from pi (which is counted from the training
//   days' first slices, i.e. from what the resident was doing at midnight), and is never seen in
//   training. Nested model selection (recognition/kasteren_selection.h) chooses extras and
//   pseudocounts inside each fold, on the training days only.
//   Timeslice accuracy pools the slices of all test days; class accuracy is the mean over classes
//   of the per-class recall of the pooled confusion matrix (both are also averaged per fold).
//
// Parse errors throw DataError carrying file, line, column and what was expected. This file uses
// the standard library and Eigen only.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "recognition/hmm.h"
#include "recognition/hmm_learning.h"
#include "recognition/hsmm.h"

namespace cohabit::recognition::kasteren {

/// A bad or missing data file: what() is `file:line:col: error: expected ...` (or `file: error:
/// ...` when no line applies).
class DataError : public std::runtime_error {
 public:
  /// `line` and `column` are 1-based; 0 when the error is about the file as a whole.
  DataError(std::string file, int line, int column, const std::string& message);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }

 private:
  std::string file_;
  int line_;
  int column_;
};

/// One row of either file: a sensor active, or an activity performed, from start to end.
struct Interval {
  std::int64_t start = 0;  ///< seconds since 1970-01-01 00:00:00 of the files' clock
  std::int64_t end = 0;    ///< not before start
  int id = 0;              ///< sensor or activity ID as in the file
  int line = 0;            ///< the row's line in its file (1-based)
};

/// Both files, parsed.
struct HouseData {
  std::vector<Interval> sensors;     ///< sensorData.txt rows, in file order
  std::vector<Interval> activities;  ///< activitiesData.txt rows, in file order
  /// The `Length: N` trailers; the loader rejects a file whose trailer is not its row count.
  int declared_sensor_rows = 0;
  int declared_activity_rows = 0;
};

/// The 14 House A sensor IDs in feature order (README's table).
inline constexpr std::array<int, 14> kSensorIds{1, 5, 6, 7, 8, 9, 12, 13, 14, 17, 18, 20, 23, 24};
/// The 7 annotated activity IDs; class k + 1 is kActivityIds[k], class 0 is idle.
inline constexpr std::array<int, 7> kActivityIds{1, 4, 5, 10, 13, 15, 17};
/// Number of classes: idle plus the 7 activities.
inline constexpr int kClasses = 8;

/// Class names in class order: "idle", "leave house", ..., "get drink".
[[nodiscard]] const std::vector<std::string>& class_names();
/// Sensor names in feature order: "Microwave", "Hall-Toilet door", ...
[[nodiscard]] const std::vector<std::string>& sensor_names();
/// The class of an activity ID (1..7), or -1 if the ID is not one of House A's.
[[nodiscard]] int class_of_activity(int id);
/// The feature index of a sensor ID (0..13), or -1.
[[nodiscard]] int sensor_index(int id);

/// Parses `DD-Mon-YYYY HH:MM:SS` (English month abbreviations) into seconds since 1970.
[[nodiscard]] std::optional<std::int64_t> parse_time(std::string_view text);
/// Formats seconds since 1970 as `DD-Mon-YYYY HH:MM:SS`.
[[nodiscard]] std::string format_time(std::int64_t seconds);
/// Formats the date part only, `DD-Mon-YYYY`.
[[nodiscard]] std::string format_date(std::int64_t seconds);

/// Parses the text of sensorData.txt (`file` names it in errors); stores the trailer's N.
[[nodiscard]] std::vector<Interval> parse_sensor_file(std::string_view text, const std::string& file,
                                                      int* declared_rows = nullptr);
/// Parses the text of activitiesData.txt (`file` names it in errors); stores the trailer's N.
[[nodiscard]] std::vector<Interval> parse_activity_file(std::string_view text, const std::string& file,
                                                        int* declared_rows = nullptr);
/// Reads DIR/sensorData.txt and DIR/activitiesData.txt; DataError naming the path if one is
/// missing, unreadable or malformed.
[[nodiscard]] HouseData load_house_a(const std::string& dir);

/// How the sensors are presented to the HMM per slice (van Kasteren et al., section 4).
enum class Representation {
  Raw,             ///< 1 while the sensor is active during the slice
  ChangePoint,     ///< 1 in the slice where the sensor switches on or off
  Last,            ///< 1 for the sensor that changed last, until another one changes
  ChangePointLast  ///< change point and last side by side (28 features)
};
/// "raw", "changepoint", "last", "changepoint+last".
[[nodiscard]] std::string_view to_string(Representation r);
/// The inverse of to_string; nullopt for anything else.
[[nodiscard]] std::optional<Representation> representation_from_string(std::string_view s);
/// The four representations in the order above.
[[nodiscard]] const std::vector<Representation>& all_representations();

/// How the timeline is cut into slices and labelled.
enum class Protocol {
  /// Ours: whole calendar days from midnight, an interval occupies every slice it touches, the
  /// shortest of overlapping activities wins, same-second ties of "last" to the higher sensor.
  Strict,
  /// The authors' released code (the data's README): the timeline runs from the first activity's
  /// start to the last one's end, the grid starts there, ends (sensor off, activity end) are marked
  /// in the slice given by rounding up, later activity rows win, and of the sensors changing in one
  /// slice "last" takes the highest sensor number. Days are cut at the slices' calendar midnights,
  /// so the first and last day are partial.
  Paper
};
/// "strict", "paper".
[[nodiscard]] std::string_view to_string(Protocol p);
/// The inverse of to_string; nullopt for anything else.
[[nodiscard]] std::optional<Protocol> protocol_from_string(std::string_view s);

/// The discretised data set: labels and sensor representations of every slice of every day.
/// Days may differ in length (the paper protocol's first and last day are partial).
struct Slices {
  std::int64_t start = 0;   ///< start of slice 0: a midnight (strict) or the first activity's start (paper)
  int slice_seconds = 60;
  int slices_per_day = 0;   ///< slices in 24 hours (a whole day)
  int days = 0;
  /// days + 1 entries: day d holds slices [day_starts[d], day_starts[d + 1]).
  std::vector<std::size_t> day_starts;
  std::vector<int> labels;  ///< class per slice
  FeatureMatrix raw;        ///< slices x 14
  FeatureMatrix changepoint;
  FeatureMatrix last;
  /// Per slice, the feature indices of the sensors changing in it, in the protocol's "last"
  /// order (the last of them is the slice's `last`): what "last" without a sensor is computed
  /// from (EvaluationOptions::last_without). Empty for slices built by hand.
  std::vector<std::vector<int>> changes;

  /// The total number of slices.
  [[nodiscard]] std::size_t size() const { return labels.size(); }
  /// The first slice of day `d`.
  [[nodiscard]] std::size_t day_begin(int d) const { return day_starts.at(static_cast<std::size_t>(d)); }
  /// The number of slices of day `d`.
  [[nodiscard]] std::size_t day_length(int d) const { return day_begin(d + 1) - day_begin(d); }
  /// Which slice of its (whole) day slice `t` starts in, 0 .. slices_per_day - 1: the clock the
  /// hour-of-day feature reads, whatever the grid's offset from midnight.
  [[nodiscard]] int slice_of_day(std::size_t t) const;
  /// The feature matrix of a representation (a copy; changepoint+last is 28 columns wide).
  [[nodiscard]] FeatureMatrix features(Representation r) const;
  /// The date of day `d`, `DD-Mon-YYYY`.
  [[nodiscard]] std::string day_name(int d) const;
};

/// Discretises the data into slices of `slice_seconds` (which must divide a day) over whole days
/// (Protocol::Strict).
[[nodiscard]] Slices discretise(const HouseData& data, int slice_seconds = 60);
/// Discretises by the authors' conventions (Protocol::Paper; recognition/kasteren_paper.cpp).
/// Throws std::invalid_argument without activity rows or for a slice length that does not divide a day.
[[nodiscard]] Slices discretise_paper(const HouseData& data, int slice_seconds = 60);
/// discretise or discretise_paper.
[[nodiscard]] Slices discretise(const HouseData& data, Protocol protocol, int slice_seconds = 60);

// ---- Leave-one-day-out evaluation ----------------------------------------------------------

/// How the test day's activities are inferred.
enum class Inference {
  Viterbi,  ///< the most probable path given the whole day (offline analysis)
  Forward,  ///< the most probable state given the slices so far (what a robot has, online)
  /// Offline, explicit durations: the same emissions, but the chain is an HSMM counted from the
  /// training days' segments (count_hsmm), decoded by hsmm_viterbi_log over the day.
  HsmmViterbi
};
/// "viterbi", "forward", "hsmm-viterbi".
[[nodiscard]] std::string_view to_string(Inference i);
/// The two HMM inferences, Viterbi and forward (not HsmmViterbi, which the command lists apart).
[[nodiscard]] const std::vector<Inference>& all_inferences();

/// One configuration to measure: a sensor representation, optionally with features of the clock
/// and of the sensor stream's quiet appended, an inference and the counting prior. Both extras are
/// causal (a robot knows them at the end of every slice) and one-hot, so they enter the naive-Bayes
/// emission as a categorical factor per state.
struct EvaluationOptions {
  Representation representation = Representation::ChangePointLast;
  Inference inference = Inference::Viterbi;
  CountingOptions counting{};  ///< pseudocounts of the supervised estimate
  /// 0: none; otherwise the day is cut into this many equal bins (it must divide the slices of a
  /// day) and the slice's bin is appended one-hot: a time-of-day-dependent emission.
  int hour_bins = 0;
  /// Append, one-hot, how long the home has been quiet: the slices since the latest change of any
  /// sensor up to this slice's end, binned by kSilenceBinStarts (a duration cue that the
  /// geometric durations of an HMM lack: ten minutes of silence after cooking is idle, seven
  /// hours is a night).
  bool silence = false;
  /// Append, one-hot, the pair (last sensor, silence bin): 15 x 7 columns, "no sensor yet" being
  /// the 15th. Naive Bayes multiplies the last-sensor and silence factors as if independent; the
  /// pair lets "bedroom door, quiet for hours" (a night) differ from "bedroom door, quiet for ten
  /// minutes" (dressing) per activity, which no product of the two can express.
  bool last_silence = false;
  /// The exponent on the emission likelihoods at inference (1: the HMM as counted). Naive Bayes
  /// over 28 or more correlated features (a sensor's change point and last columns move together)
  /// is overconfident per slice; a weight below 1 lets the counted chain smooth over slivers.
  double emission_weight = 1.0;
  /// A sensor ID (House A numbering) left out of "last" (0: none): where it is a slice's last
  /// change, the protocol's next one in that slice is, else the previous slice's. A toilet flush
  /// says she used the toilet, not where she went next, yet under the paper protocol it outranks
  /// the door she leaves by in the same slice (the higher sensor number) and stays "last" through
  /// hours of quiet. Needs Slices::changes; throws std::invalid_argument for an unknown sensor.
  int last_without = 0;
};

/// "last" with sensor `sensor_id` left out (EvaluationOptions::last_without), slices x 14.
[[nodiscard]] FeatureMatrix last_without(const Slices& slices, int sensor_id);

/// The first slice count of each silence bin (0 = a change in this slice); the last bin is open.
/// Roughly a factor 3 apart, fixed before any measurement.
inline constexpr std::array<int, 7> kSilenceBinStarts{0, 1, 3, 10, 30, 90, 270};

/// The feature matrix of a configuration: the representation's columns, then hour_bins one-hot
/// columns, then kSilenceBinStarts.size() one-hot silence columns (if chosen), then the 15 x 7
/// (last sensor, silence bin) columns (if chosen). Silence counts across
/// midnight (the previous day's last change is known online); before the first change ever it is
/// in the last bin.
[[nodiscard]] FeatureMatrix feature_matrix(const Slices& slices, const EvaluationOptions& options);
/// A short name: "changepoint+last", "changepoint+last+hour24+silence", with " a=0.1" when the
/// pseudocounts are not all 1.
[[nodiscard]] std::string describe(const EvaluationOptions& options);

/// One fold: test day `day`.
struct FoldResult {
  int day = 0;
  long slices = 0;
  long correct = 0;
  double timeslice_accuracy = 0.0;
  double class_accuracy = 0.0;  ///< over the classes that occur on that day
};

/// The outcome of leave-one-day-out over all days.
struct Evaluation {
  EvaluationOptions options;
  /// kClasses x kClasses slice counts over all test days: row = annotated, column = inferred.
  Eigen::MatrixXi confusion;
  double timeslice_accuracy = 0.0;  ///< correct slices / all slices, pooled over the folds
  double class_accuracy = 0.0;      ///< mean over classes of per_class (classes that occur)
  std::vector<double> per_class;    ///< per class: correct / annotated slices (NaN if none)
  std::vector<FoldResult> folds;
  double fold_mean_timeslice = 0.0;  ///< the two accuracies averaged over folds instead of pooled
  double fold_mean_class = 0.0;
};

/// Per-class recall of a confusion matrix (NaN for a class with no annotated slice).
[[nodiscard]] std::vector<double> per_class_accuracy(const Eigen::MatrixXi& confusion);
/// The mean of the per-class recalls over the classes that occur.
[[nodiscard]] double class_accuracy(const Eigen::MatrixXi& confusion);

/// Leave-one-day-out over every day of `slices` for one configuration.
[[nodiscard]] Evaluation leave_one_day_out(const Slices& slices, const EvaluationOptions& options = {});

/// The HSMM settings used with a configuration's counting prior: the initial and transition
/// pseudocounts as given, the duration pseudocount (weight of the uniform floor) equal to the
/// transition pseudocount, durations capped at one day of slices.
[[nodiscard]] HsmmOptions hsmm_options(const CountingOptions& counting, int slices_per_day = 1440);

/// The semi-Markov chain counted on `training_days` (each in [0, days), none twice): pi from the
/// label at each training day's midnight, switches and complete segment durations from runs of
/// consecutive training days joined end to end (a night crossing midnight stays one segment; a
/// segment cut by a left-out day or by the data's ends is not counted as a duration, its switches
/// are).
[[nodiscard]] Hsmm count_hsmm(const Slices& slices, const std::vector<int>& training_days, const HsmmOptions& options);
/// The segment counts count_hsmm estimates from (same rules; throws for a bad or repeated day).
[[nodiscard]] SegmentCounts count_day_segments(const Slices& slices, const std::vector<int>& training_days);

/// Infers one day's classes with `model` (Viterbi path or per-slice argmax of forward filtering);
/// `day_features` are the day's rows of feature_matrix. Each day is one sequence started from the
/// model's pi (counted from the training days' midnights). Throws for Inference::HsmmViterbi.
[[nodiscard]] std::vector<int> infer_day(const BernoulliHmm& model, const FeatureMatrix& day_features, Inference inference,
                                         double emission_weight = 1.0);
/// Viterbi path or per-step argmax of forward filtering on (already weighted) T x N emission
/// log-likelihoods; the shared tail of infer_day and DayCounts::infer.
[[nodiscard]] std::vector<int> infer_weighted(const Hmm& hmm, Eigen::MatrixXd log_likelihoods, Inference inference);
/// Infers one day's classes by HSMM Viterbi: `model`'s emissions, `chain`'s durations and
/// switches, the day left- and right-censored (it is cut out of a longer stretch).
[[nodiscard]] std::vector<int> infer_day_hsmm(const BernoulliHmm& model, const Hsmm& chain, const FeatureMatrix& day_features);

/// Fills a confusion matrix, the pooled and fold-mean figures of `ev` from its folds' confusion
/// matrices (`fold_confusions[k]` belongs to ev.folds[k]).
void summarise(Evaluation& ev, const std::vector<Eigen::MatrixXi>& fold_confusions);

/// The kClasses x kClasses confusion (annotated x inferred) of day `d` for `inferred`.
[[nodiscard]] Eigen::MatrixXi day_confusion(const Slices& slices, int d, const std::vector<int>& inferred);
/// Every day of `slices` but `left_out`, in order: a leave-one-day-out fold's training days.
[[nodiscard]] std::vector<int> all_days_but(const Slices& slices, int left_out);
/// Leave one day out with any model: `infer(d)` trains on every day but d and returns day d's
/// inferred classes; the result is summarised with `options` as its configuration. The fold loop
/// every model shares (the counted HMM, substates, the softmax hybrid, the CRF).
[[nodiscard]] Evaluation evaluate_folds(const Slices& slices, const EvaluationOptions& options,
                                        const std::function<std::vector<int>(int day)>& infer);

}  // namespace cohabit::recognition::kasteren
