// Nested leave-one-day-out on House A (recognition/kasteren_selection.h).
#include "recognition/kasteren_selection.h"

#include <map>
#include <utility>
#include <stdexcept>
#include <string>
#include <tuple>

namespace cohabit::recognition::kasteren {

FeatureKey feature_key(const EvaluationOptions& o) {
  return {static_cast<int>(o.representation), o.hour_bins, o.silence, o.last_silence, o.last_without};
}

DayCounts::DayCounts(const Slices& slices, const EvaluationOptions& options)
    : slices_(&slices), x_(feature_matrix(slices, options)) {
  per_day_.reserve(static_cast<std::size_t>(slices.days));
  for (int d = 0; d < slices.days; ++d)
    per_day_.push_back(count_sequence({&slices.labels, slices.day_begin(d), slices.day_length(d), &x_}, kClasses));
  row_start_.reserve(static_cast<std::size_t>(x_.rows()) + 1);
  for (Eigen::Index t = 0; t < x_.rows(); ++t) {
    row_start_.push_back(active_.size());
    for (Eigen::Index k = 0; k < x_.cols(); ++k)
      if (x_(t, k) != 0.0) active_.push_back(static_cast<int>(k));
  }
  row_start_.push_back(active_.size());
}

Eigen::MatrixXd DayCounts::log_likelihoods(const BernoulliEmission& emission, int d) const {
  if (static_cast<Eigen::Index>(emission.features()) != x_.cols())
    throw std::invalid_argument("the emission model has " + std::to_string(emission.features()) + " features, the data " +
                                std::to_string(x_.cols()));
  // log P(x | i) = sum_k log(1 - p_ik) + sum over the ones of [log p_ik - log(1 - p_ik)].
  const Eigen::ArrayXXd on = emission.on().array();
  const Eigen::MatrixXd gain = (on.log() - (1.0 - on).log()).matrix();  // N x D
  const Eigen::VectorXd base = (1.0 - on).log().rowwise().sum().matrix();
  const auto steps = static_cast<Eigen::Index>(slices_->day_length(d));
  const std::size_t first = slices_->day_begin(d);
  Eigen::MatrixXd ll(steps, gain.rows());
  const Eigen::Index n = gain.rows();
  for (Eigen::Index t = 0; t < steps; ++t) {
    const std::size_t row = first + static_cast<std::size_t>(t);
    for (Eigen::Index i = 0; i < n; ++i) {
      double l = base(i);
      for (std::size_t k = row_start_[row]; k < row_start_[row + 1]; ++k) l += gain(i, active_[k]);
      ll(t, i) = l;
    }
  }
  return ll;
}

std::vector<int> DayCounts::infer_hsmm(const BernoulliHmm& model, const Hsmm& chain, int d) const {
  return hsmm_viterbi_log(chain, log_likelihoods(model.emission, d)).path;
}

std::vector<int> DayCounts::infer(const BernoulliHmm& model, int d, Inference inference, double emission_weight) const {
  if (inference == Inference::HsmmViterbi) throw std::invalid_argument("HSMM Viterbi needs the HSMM: use infer_hsmm");
  Eigen::MatrixXd ll = log_likelihoods(model.emission, d);
  if (emission_weight != 1.0) ll *= emission_weight;
  return infer_weighted(model.hmm, std::move(ll), inference);
}

BernoulliHmm DayCounts::model(const std::vector<int>& training_days, const CountingOptions& counting) const {
  if (training_days.empty()) throw std::invalid_argument("a model needs at least one training day");
  BernoulliCounts sum(kClasses, static_cast<std::size_t>(x_.cols()));
  std::vector<bool> seen(per_day_.size(), false);
  for (const int d : training_days) {
    if (d < 0 || d >= days() || seen[static_cast<std::size_t>(d)])
      throw std::invalid_argument("training day " + std::to_string(d) + " is out of range or repeated");
    seen[static_cast<std::size_t>(d)] = true;
    sum += per_day_[static_cast<std::size_t>(d)];
  }
  return estimate_from_counts(sum, counting);
}

FeatureMatrix DayCounts::day(int d) const {
  return x_.middleRows(static_cast<Eigen::Index>(slices_->day_begin(d)), static_cast<Eigen::Index>(slices_->day_length(d)));
}

std::vector<EvaluationOptions> selection_grid(const std::vector<Representation>& representations) {
  std::vector<EvaluationOptions> grid;
  for (const Representation r : representations)
    for (const double a : {1.0, 0.1})
      for (const bool silence : {false, true})
        for (const int hours : {0, 4, 6, 12, 24}) {
          EvaluationOptions o;
          o.representation = r;
          o.counting.initial_pseudocount = o.counting.transition_pseudocount = o.counting.emission_pseudocount = a;
          o.hour_bins = hours;
          o.silence = silence;
          grid.push_back(o);
        }
  return grid;
}

std::vector<EvaluationOptions> last_without_grid() {
  std::vector<EvaluationOptions> grid;
  std::vector<int> left_out{0};
  left_out.insert(left_out.end(), kSensorIds.begin(), kSensorIds.end());
  for (const int sensor : left_out)
    for (const double a : {1.0, 0.1})
      for (const int hours : {0, 24}) {
        EvaluationOptions o;
        o.representation = Representation::ChangePointLast;
        o.counting.initial_pseudocount = o.counting.transition_pseudocount = o.counting.emission_pseudocount = a;
        o.hour_bins = hours;
        o.silence = true;
        o.last_without = sensor;
        grid.push_back(o);
      }
  return grid;
}

std::vector<EvaluationOptions> hsmm_selection_grid() {
  std::vector<EvaluationOptions> grid;
  for (const double a : {1.0, 0.1})
    for (const int hours : {0, 24}) {
      EvaluationOptions o;
      o.representation = Representation::ChangePointLast;
      o.inference = Inference::HsmmViterbi;
      o.counting.initial_pseudocount = o.counting.transition_pseudocount = o.counting.emission_pseudocount = a;
      o.hour_bins = hours;
      o.silence = true;
      grid.push_back(o);
    }
  return grid;
}

std::vector<EvaluationOptions> default_selection_grid() { return selection_grid({Representation::ChangePointLast}); }

double selection_score(const Eigen::MatrixXi& confusion, double timeslice_weight) {
  if (!(timeslice_weight >= 0.0 && timeslice_weight <= 1.0))
    throw std::invalid_argument("the timeslice weight must be in [0, 1], got " + std::to_string(timeslice_weight));
  const double timeslice = static_cast<double>(confusion.trace()) / static_cast<double>(confusion.sum());
  return timeslice_weight * timeslice + (1.0 - timeslice_weight) * class_accuracy(confusion);
}

std::size_t most_chosen(const std::vector<int>& times_chosen) {
  std::size_t mode = 0;
  for (std::size_t k = 1; k < times_chosen.size(); ++k)
    if (times_chosen[k] > times_chosen[mode]) mode = k;
  return mode;
}

std::pair<std::size_t, double> best_by_inner_folds(const Slices& slices, int outer, const std::vector<int>& pool,
                                                   std::size_t candidates, double timeslice_weight,
                                                   const FoldObserver& observer, const CandidateInfer& infer) {
  std::size_t best = 0;
  double best_score = -1.0;
  for (std::size_t k = 0; k < candidates; ++k) {
    Eigen::MatrixXi pooled = Eigen::MatrixXi::Zero(kClasses, kClasses);
    for (const int inner : pool) {
      std::vector<int> train;
      train.reserve(pool.size() - 1);
      for (const int d : pool)
        if (d != inner) train.push_back(d);
      if (observer) observer(outer, inner, train);
      pooled += day_confusion(slices, inner, infer(k, train, inner));
    }
    const double score = selection_score(pooled, timeslice_weight);
    if (score > best_score) {
      best_score = score;
      best = k;
    }
  }
  return {best, best_score};
}

NestedEvaluation nested_leave_one_day_out(const Slices& slices, const NestedOptions& options) {
  if (slices.days < 3) throw std::invalid_argument("nested leave-one-day-out needs at least three days");
  if (options.grid.empty()) throw std::invalid_argument("nested selection needs at least one candidate");
  // One DayCounts per distinct feature configuration; candidates differing in pseudocounts share it.
  std::map<FeatureKey, DayCounts> counts;
  for (const EvaluationOptions& c : options.grid)
    if (counts.find(feature_key(c)) == counts.end()) counts.emplace(feature_key(c), DayCounts(slices, c));

  // HSMM chains by (training days, transition pseudocount): every HSMM candidate of a fold
  // shares them (the features do not enter the chain).
  std::map<std::pair<std::vector<int>, double>, Hsmm> chains;
  const auto chain = [&](const std::vector<int>& days, const CountingOptions& counting) -> const Hsmm& {
    const auto key = std::pair{days, counting.transition_pseudocount};
    auto it = chains.find(key);
    if (it == chains.end())
      it = chains.emplace(key, count_hsmm(slices, days, hsmm_options(counting, slices.slices_per_day))).first;
    return it->second;
  };
  const auto infer = [&](const DayCounts& dc, const EvaluationOptions& cand, const std::vector<int>& train, int day) {
    const BernoulliHmm m = dc.model(train, cand.counting);
    if (cand.inference == Inference::HsmmViterbi) return dc.infer_hsmm(m, chain(train, cand.counting), day);
    return dc.infer(m, day, options.inference, cand.emission_weight);
  };

  NestedEvaluation out;
  std::vector<Eigen::MatrixXi> confusions;
  std::vector<int> times_chosen(options.grid.size(), 0);
  for (int outer = 0; outer < slices.days; ++outer) {
    chains.clear();  // no training set recurs across outer folds; keep memory to one fold's chains
    const std::vector<int> pool = all_days_but(slices, outer);  // all that selection may see
    const auto [best, best_score] = best_by_inner_folds(
        slices, outer, pool, options.grid.size(), options.timeslice_weight, options.observer,
        [&](std::size_t k, const std::vector<int>& train, int inner) {
          const EvaluationOptions& cand = options.grid[k];
          return infer(counts.at(feature_key(cand)), cand, train, inner);
        });
    EvaluationOptions chosen = options.grid[best];
    if (chosen.inference != Inference::HsmmViterbi) chosen.inference = options.inference;
    const DayCounts& dc = counts.at(feature_key(chosen));
    if (options.observer) options.observer(outer, outer, pool);
    confusions.push_back(day_confusion(slices, outer, infer(dc, chosen, pool, outer)));
    FoldResult r;
    r.day = outer;
    out.evaluation.folds.push_back(r);
    out.chosen.push_back(chosen);
    out.inner_score.push_back(best_score);
    ++times_chosen[best];
  }
  const std::size_t mode = most_chosen(times_chosen);
  out.evaluation.options = options.grid[mode];
  if (out.evaluation.options.inference != Inference::HsmmViterbi) out.evaluation.options.inference = options.inference;
  summarise(out.evaluation, confusions);
  return out;
}

}  // namespace cohabit::recognition::kasteren
