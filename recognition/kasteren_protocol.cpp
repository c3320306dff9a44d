// The measuring protocol on House A: discretising into time slices and sensor representations,
// and leave-one-day-out evaluation (recognition/kasteren.h gives the choices and why: whole days,
// intervals occupy every slice they touch, the shortest activity wins, each test day unseen).
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "recognition/kasteren.h"

namespace cohabit::recognition::kasteren {

namespace {

constexpr std::int64_t kDay = 86400;

std::int64_t floor_to_day(std::int64_t t) { return (t >= 0 ? t : t - (kDay - 1)) / kDay * kDay; }

/// A sensor switching on or off, for the change point and last representations.
struct Change {
  std::int64_t time;
  int sensor;  // feature index
};

}  // namespace

std::string_view to_string(Representation r) {
  switch (r) {
    case Representation::Raw: return "raw";
    case Representation::ChangePoint: return "changepoint";
    case Representation::Last: return "last";
    case Representation::ChangePointLast: return "changepoint+last";
  }
  return "?";
}

std::optional<Representation> representation_from_string(std::string_view s) {
  for (const Representation r : all_representations())
    if (to_string(r) == s) return r;
  return std::nullopt;
}

const std::vector<Representation>& all_representations() {
  static const std::vector<Representation> all{Representation::Raw, Representation::ChangePoint, Representation::Last,
                                               Representation::ChangePointLast};
  return all;
}

std::string_view to_string(Protocol p) { return p == Protocol::Paper ? "paper" : "strict"; }

std::optional<Protocol> protocol_from_string(std::string_view s) {
  if (s == "strict") return Protocol::Strict;
  if (s == "paper") return Protocol::Paper;
  return std::nullopt;
}

int Slices::slice_of_day(std::size_t t) const {
  const std::int64_t at = start + static_cast<std::int64_t>(t) * slice_seconds;
  return static_cast<int>((at - floor_to_day(at)) / slice_seconds);
}

std::string Slices::day_name(int d) const {
  return format_date(start + static_cast<std::int64_t>(day_begin(d)) * slice_seconds);
}

Slices discretise(const HouseData& data, Protocol protocol, int slice_seconds) {
  return protocol == Protocol::Paper ? discretise_paper(data, slice_seconds) : discretise(data, slice_seconds);
}

FeatureMatrix Slices::features(Representation r) const {
  switch (r) {
    case Representation::Raw: return raw;
    case Representation::ChangePoint: return changepoint;
    case Representation::Last: return last;
    case Representation::ChangePointLast: {
      FeatureMatrix both(changepoint.rows(), changepoint.cols() + last.cols());
      both << changepoint, last;
      return both;
    }
  }
  throw std::invalid_argument("unknown representation");
}

Slices discretise(const HouseData& data, int slice_seconds) {
  if (slice_seconds <= 0 || kDay % slice_seconds != 0)
    throw std::invalid_argument("the slice length must divide a day, got " + std::to_string(slice_seconds) + " s");
  if (data.sensors.empty()) throw std::invalid_argument("no sensor data to discretise");
  std::int64_t first = data.sensors.front().start;
  std::int64_t last = data.sensors.front().end;
  for (const auto* rows : {&data.sensors, &data.activities})
    for (const Interval& iv : *rows) {
      first = std::min(first, iv.start);
      last = std::max(last, iv.end);
    }

  Slices s;
  s.slice_seconds = slice_seconds;
  s.slices_per_day = static_cast<int>(kDay / slice_seconds);
  s.start = floor_to_day(first);
  s.days = static_cast<int>((floor_to_day(last) - s.start) / kDay) + 1;
  const Eigen::Index total = Eigen::Index{s.days} * s.slices_per_day;
  for (int d = 0; d <= s.days; ++d) s.day_starts.push_back(static_cast<std::size_t>(d) * static_cast<std::size_t>(s.slices_per_day));
  const auto slice_of = [&](std::int64_t t) { return static_cast<Eigen::Index>((t - s.start) / slice_seconds); };
  // An interval occupies the slices from its start's to its last second's (end - 1), and at least
  // its start's: an event of 0 or 1 s still shows up once.
  const auto span = [&](const Interval& iv) {
    return std::pair{slice_of(iv.start), slice_of(std::max(iv.start, iv.end - 1))};
  };
  const auto sensors = static_cast<Eigen::Index>(kSensorIds.size());

  s.raw = FeatureMatrix::Zero(total, sensors);
  s.changepoint = FeatureMatrix::Zero(total, sensors);
  s.last = FeatureMatrix::Zero(total, sensors);
  std::vector<Change> changes;
  changes.reserve(2 * data.sensors.size());
  for (const Interval& iv : data.sensors) {
    const int k = sensor_index(iv.id);
    if (k < 0) throw std::invalid_argument("unknown sensor ID " + std::to_string(iv.id));
    const auto [from, to] = span(iv);
    s.raw.block(from, k, to - from + 1, 1).setOnes();
    s.changepoint(slice_of(iv.start), k) = 1.0;
    s.changepoint(slice_of(iv.end), k) = 1.0;
    changes.push_back({iv.start, k});
    changes.push_back({iv.end, k});
  }
  // Last: the sensor of the latest change up to the end of each slice (so a change inside the slice
  // counts, as it would for a robot reading the slice when it closes). Same-second ties go to the
  // higher feature index: arbitrary, but independent of the file's row order.
  std::sort(changes.begin(), changes.end(),
            [](const Change& a, const Change& b) { return std::tie(a.time, a.sensor) < std::tie(b.time, b.sensor); });
  std::size_t next = 0;
  int current = -1;
  s.changes.assign(static_cast<std::size_t>(total), {});
  for (Eigen::Index k = 0; k < total; ++k) {
    const std::int64_t slice_end = s.start + (k + 1) * slice_seconds;
    for (; next < changes.size() && changes[next].time < slice_end; ++next) {
      current = changes[next].sensor;
      s.changes[static_cast<std::size_t>(k)].push_back(current);
    }
    if (current >= 0) s.last(k, current) = 1.0;
  }

  // Labels: paint activities longest first, so shorter (nested) ones overwrite them.
  s.labels.assign(static_cast<std::size_t>(total), 0);
  std::vector<const Interval*> acts;
  for (const Interval& iv : data.activities) acts.push_back(&iv);
  std::stable_sort(acts.begin(), acts.end(),
                   [](const Interval* a, const Interval* b) { return a->end - a->start > b->end - b->start; });
  for (const Interval* iv : acts) {
    const int c = class_of_activity(iv->id);
    if (c < 0) throw std::invalid_argument("unknown activity ID " + std::to_string(iv->id));
    const auto [from, to] = span(*iv);
    std::fill(s.labels.begin() + from, s.labels.begin() + to + 1, c);
  }
  return s;
}

// ---- Leave-one-day-out evaluation ----------------------------------------------------------

std::string_view to_string(Inference i) {
  switch (i) {
    case Inference::Viterbi: return "viterbi";
    case Inference::Forward: return "forward";
    case Inference::HsmmViterbi: return "hsmm-viterbi";
  }
  return "?";
}

const std::vector<Inference>& all_inferences() {
  static const std::vector<Inference> all{Inference::Viterbi, Inference::Forward};
  return all;
}

std::vector<double> per_class_accuracy(const Eigen::MatrixXi& confusion) {
  std::vector<double> out(static_cast<std::size_t>(confusion.rows()), std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index c = 0; c < confusion.rows(); ++c) {
    const long annotated = confusion.row(c).sum();
    if (annotated > 0) out[static_cast<std::size_t>(c)] = static_cast<double>(confusion(c, c)) / static_cast<double>(annotated);
  }
  return out;
}

double class_accuracy(const Eigen::MatrixXi& confusion) {
  double sum = 0.0;
  int classes = 0;
  for (const double a : per_class_accuracy(confusion))
    if (!std::isnan(a)) {
      sum += a;
      ++classes;
    }
  return classes > 0 ? sum / classes : 0.0;
}

FeatureMatrix feature_matrix(const Slices& slices, const EvaluationOptions& options) {
  FeatureMatrix base = slices.features(options.representation);
  FeatureMatrix last_columns;  // slices.last, or last without options.last_without
  if (options.last_without != 0) {
    last_columns = last_without(slices, options.last_without);
    if (options.representation == Representation::Last) base = last_columns;
    if (options.representation == Representation::ChangePointLast) base.rightCols(last_columns.cols()) = last_columns;
  }
  const FeatureMatrix& last_of = options.last_without != 0 ? last_columns : slices.last;
  if (options.hour_bins < 0 || (options.hour_bins > 0 && slices.slices_per_day % options.hour_bins != 0))
    throw std::invalid_argument("hour bins must divide the " + std::to_string(slices.slices_per_day) +
                                " slices of a day, got " + std::to_string(options.hour_bins));
  const auto silence_bins = static_cast<Eigen::Index>(kSilenceBinStarts.size());
  const Eigen::Index silence_cols = options.silence ? silence_bins : 0;
  const Eigen::Index sensors = slices.last.cols();
  const Eigen::Index pair_cols = options.last_silence ? (sensors + 1) * silence_bins : 0;
  FeatureMatrix x = FeatureMatrix::Zero(base.rows(), base.cols() + options.hour_bins + silence_cols + pair_cols);
  x.leftCols(base.cols()) = base;
  if (options.hour_bins > 0) {
    const int per_bin = slices.slices_per_day / options.hour_bins;
    for (Eigen::Index t = 0; t < x.rows(); ++t)
      x(t, base.cols() + slices.slice_of_day(static_cast<std::size_t>(t)) / per_bin) = 1.0;
  }
  if (options.silence || options.last_silence) {
    const Eigen::Index col0 = base.cols() + options.hour_bins;
    const Eigen::Index pair0 = col0 + silence_cols;
    long quiet = kSilenceBinStarts.back();  // before the first change: as long a silence as can be
    for (Eigen::Index t = 0; t < x.rows(); ++t) {
      quiet = slices.changepoint.row(t).sum() > 0.0 ? 0 : quiet + 1;
      Eigen::Index bin = 0;
      while (bin + 1 < silence_bins && quiet >= kSilenceBinStarts[static_cast<std::size_t>(bin + 1)]) ++bin;
      if (options.silence) x(t, col0 + bin) = 1.0;
      if (options.last_silence) {
        Eigen::Index last = sensors;  // no sensor has changed yet
        last_of.row(t).maxCoeff(&last);
        if (last_of.row(t).sum() == 0.0) last = sensors;
        x(t, pair0 + last * silence_bins + bin) = 1.0;
      }
    }
  }
  return x;
}

FeatureMatrix last_without(const Slices& slices, int sensor_id) {
  const int left_out = sensor_index(sensor_id);
  if (left_out < 0) throw std::invalid_argument("last without sensor " + std::to_string(sensor_id) + ": not a House A sensor");
  if (slices.changes.size() != slices.size())
    throw std::invalid_argument("last without a sensor needs the slices' changes (Slices::changes)");
  FeatureMatrix out = FeatureMatrix::Zero(slices.last.rows(), slices.last.cols());
  int current = -1;
  for (std::size_t t = 0; t < slices.size(); ++t) {
    const std::vector<int>& c = slices.changes[t];
    for (auto it = c.rbegin(); it != c.rend(); ++it)
      if (*it != left_out) {
        current = *it;
        break;
      }
    if (current >= 0) out(static_cast<Eigen::Index>(t), current) = 1.0;
  }
  return out;
}

std::string describe(const EvaluationOptions& o) {
  std::string s(to_string(o.representation));
  if (o.hour_bins > 0) s += "+hour" + std::to_string(o.hour_bins);
  if (o.silence) s += "+silence";
  if (o.last_silence) s += "+lastxsilence";
  if (o.last_without != 0) s += " last-without-" + std::to_string(o.last_without);
  if (o.emission_weight != 1.0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " w=%g", o.emission_weight);
    s += buf;
  }
  const CountingOptions& c = o.counting;
  if (c.initial_pseudocount != 1.0 || c.transition_pseudocount != 1.0 || c.emission_pseudocount != 1.0) {
    char buf[96];
    if (c.initial_pseudocount == c.transition_pseudocount && c.transition_pseudocount == c.emission_pseudocount)
      std::snprintf(buf, sizeof buf, " a=%g", c.emission_pseudocount);
    else
      std::snprintf(buf, sizeof buf, " a=%g/%g/%g", c.initial_pseudocount, c.transition_pseudocount, c.emission_pseudocount);
    s += buf;
  }
  return s;
}

std::vector<int> infer_day(const BernoulliHmm& model, const FeatureMatrix& day, Inference inference,
                           double emission_weight) {
  if (inference == Inference::HsmmViterbi) throw std::invalid_argument("HSMM Viterbi needs the HSMM: use infer_day_hsmm");
  if (emission_weight == 1.0) {  // the plain HMM, through the same path as always
    const Eigen::MatrixXd l = model.emission.likelihoods(day);
    return inference == Inference::Viterbi ? viterbi(model.hmm, l).path : argmax_rows(forward(model.hmm, l).alpha);
  }
  return infer_weighted(model.hmm, emission_weight * model.emission.log_likelihoods(day), inference);
}

std::vector<int> infer_weighted(const Hmm& hmm, Eigen::MatrixXd log_likelihoods, Inference inference) {
  if (inference == Inference::Viterbi) return viterbi_log(hmm, log_likelihoods).path;
  if (inference != Inference::Forward) throw std::invalid_argument("only Viterbi and forward take weighted emissions");
  // Rows rescaled to a maximum of 1 before exp: only ratios within a row matter to the filter.
  const Eigen::VectorXd row_max = log_likelihoods.rowwise().maxCoeff();
  log_likelihoods.colwise() -= row_max;
  return argmax_rows(forward(hmm, log_likelihoods.array().exp().matrix()).alpha);
}

HsmmOptions hsmm_options(const CountingOptions& counting, int slices_per_day) {
  HsmmOptions o;
  o.max_duration = slices_per_day;
  o.initial_pseudocount = counting.initial_pseudocount;
  o.transition_pseudocount = counting.transition_pseudocount;
  o.duration_pseudocount = counting.transition_pseudocount;
  return o;
}

SegmentCounts count_day_segments(const Slices& slices, const std::vector<int>& training_days) {
  if (training_days.empty()) throw std::invalid_argument("an HSMM needs at least one training day");
  std::vector<int> days = training_days;
  std::sort(days.begin(), days.end());
  for (std::size_t k = 0; k < days.size(); ++k)
    if (days[k] < 0 || days[k] >= slices.days || (k > 0 && days[k] == days[k - 1]))
      throw std::invalid_argument("training day " + std::to_string(days[k]) + " is out of range or repeated");
  std::vector<std::vector<int>> runs;  // consecutive training days, joined
  for (std::size_t k = 0; k < days.size(); ++k) {
    if (k == 0 || days[k] != days[k - 1] + 1) runs.emplace_back();
    const auto from = slices.labels.begin() + static_cast<std::ptrdiff_t>(slices.day_begin(days[k]));
    runs.back().insert(runs.back().end(), from, from + static_cast<std::ptrdiff_t>(slices.day_length(days[k])));
  }
  SegmentCounts counts = count_segments(runs, kClasses);
  counts.first.setZero();
  for (const int d : days) counts.first(slices.labels[slices.day_begin(d)]) += 1.0;
  return counts;
}

Hsmm count_hsmm(const Slices& slices, const std::vector<int>& training_days, const HsmmOptions& options) {
  return estimate_hsmm(count_day_segments(slices, training_days), options);
}

std::vector<int> infer_day_hsmm(const BernoulliHmm& model, const Hsmm& chain, const FeatureMatrix& day) {
  return hsmm_viterbi_log(chain, model.emission.log_likelihoods(day)).path;
}

void summarise(Evaluation& ev, const std::vector<Eigen::MatrixXi>& fold_confusions) {
  if (fold_confusions.size() != ev.folds.size()) throw std::invalid_argument("one confusion matrix per fold needed");
  ev.confusion = Eigen::MatrixXi::Zero(kClasses, kClasses);
  for (const Eigen::MatrixXi& c : fold_confusions) ev.confusion += c;
  ev.timeslice_accuracy = static_cast<double>(ev.confusion.trace()) / static_cast<double>(ev.confusion.sum());
  ev.per_class = per_class_accuracy(ev.confusion);
  ev.class_accuracy = class_accuracy(ev.confusion);
  ev.fold_mean_timeslice = ev.fold_mean_class = 0.0;
  for (std::size_t k = 0; k < ev.folds.size(); ++k) {
    FoldResult& r = ev.folds[k];
    r.correct = fold_confusions[k].trace();
    r.slices = fold_confusions[k].sum();
    r.timeslice_accuracy = static_cast<double>(r.correct) / static_cast<double>(r.slices);
    r.class_accuracy = class_accuracy(fold_confusions[k]);
    ev.fold_mean_timeslice += r.timeslice_accuracy / static_cast<double>(ev.folds.size());
    ev.fold_mean_class += r.class_accuracy / static_cast<double>(ev.folds.size());
  }
}

Eigen::MatrixXi day_confusion(const Slices& slices, int d, const std::vector<int>& inferred) {
  Eigen::MatrixXi c = Eigen::MatrixXi::Zero(kClasses, kClasses);
  const std::size_t first = slices.day_begin(d);
  for (std::size_t t = 0; t < inferred.size(); ++t) ++c(slices.labels[first + t], inferred[t]);
  return c;
}

std::vector<int> all_days_but(const Slices& slices, int left_out) {
  std::vector<int> days;
  for (int d = 0; d < slices.days; ++d)
    if (d != left_out) days.push_back(d);
  return days;
}

Evaluation evaluate_folds(const Slices& slices, const EvaluationOptions& options,
                          const std::function<std::vector<int>(int day)>& infer) {
  if (slices.days < 2) throw std::invalid_argument("leave-one-day-out needs at least two days");
  Evaluation ev;
  ev.options = options;
  std::vector<Eigen::MatrixXi> confusions;
  for (int test = 0; test < slices.days; ++test) {
    const Eigen::MatrixXi fold = day_confusion(slices, test, infer(test));
    FoldResult r;
    r.day = test;
    ev.folds.push_back(r);
    confusions.push_back(fold);
  }
  summarise(ev, confusions);
  return ev;
}

Evaluation leave_one_day_out(const Slices& slices, const EvaluationOptions& options) {
  if (slices.days < 2) throw std::invalid_argument("leave-one-day-out needs at least two days");
  const FeatureMatrix x = feature_matrix(slices, options);
  return evaluate_folds(slices, options, [&](int test) {
    std::vector<LabelledSequence> train;
    for (int d = 0; d < slices.days; ++d)
      if (d != test) train.push_back({&slices.labels, slices.day_begin(d), slices.day_length(d), &x});
    const BernoulliHmm model = estimate_by_counting(train, kClasses, options.counting);

    const std::size_t per_day = slices.day_length(test);
    const auto first = static_cast<Eigen::Index>(slices.day_begin(test));
    const FeatureMatrix day = x.middleRows(first, static_cast<Eigen::Index>(per_day));
    if (options.inference != Inference::HsmmViterbi) return infer_day(model, day, options.inference, options.emission_weight);
    const Hsmm chain = count_hsmm(slices, all_days_but(slices, test), hsmm_options(options.counting, slices.slices_per_day));
    return infer_day_hsmm(model, chain, day);
  });
}

}  // namespace cohabit::recognition::kasteren
