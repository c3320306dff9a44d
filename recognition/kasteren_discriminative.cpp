// The softmax-emission hybrid on House A (recognition/kasteren_discriminative.h).
#include "recognition/kasteren_discriminative.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include <lbfgs.h>

namespace cohabit::recognition::kasteren {

namespace {

/// What liblbfgs's callback sees: the weighted training slices.
struct Objective {
  const SparseRows* x = nullptr;
  std::vector<std::size_t> rows;
  std::vector<int> label;
  std::vector<double> weight;  // per row, already divided by the total weight
  double l2 = 0.0;
  int stride = 0;  // columns + 1 (bias last)
  int iterations = 0;  // written by the progress callback
};

lbfgsfloatval_t evaluate(void* instance, const lbfgsfloatval_t* w, lbfgsfloatval_t* g, const int n,
                         const lbfgsfloatval_t /*step*/) {
  const Objective& o = *static_cast<const Objective*>(instance);
  std::fill(g, g + n, 0.0);
  double f = 0.0;
  std::array<double, kClasses> s{};
  for (std::size_t i = 0; i < o.rows.size(); ++i) {
    const std::size_t r = o.rows[i];
    const std::size_t b = o.x->row_start[r], e = o.x->row_start[r + 1];
    double top = -INFINITY;
    for (int c = 0; c < kClasses; ++c) {
      const double* wc = w + static_cast<std::ptrdiff_t>(c) * o.stride;
      double v = wc[o.stride - 1];
      for (std::size_t k = b; k < e; ++k) v += wc[o.x->column[k]];
      s[static_cast<std::size_t>(c)] = v;
      top = std::max(top, v);
    }
    double z = 0.0;
    for (const double v : s) z += std::exp(v - top);
    const double lse = top + std::log(z);
    const int y = o.label[i];
    f += o.weight[i] * (lse - s[static_cast<std::size_t>(y)]);
    for (int c = 0; c < kClasses; ++c) {
      const double d = o.weight[i] * (std::exp(s[static_cast<std::size_t>(c)] - lse) - (c == y ? 1.0 : 0.0));
      double* gc = g + static_cast<std::ptrdiff_t>(c) * o.stride;
      gc[o.stride - 1] += d;
      for (std::size_t k = b; k < e; ++k) gc[o.x->column[k]] += d;
    }
  }
  for (int c = 0; c < kClasses; ++c)
    for (int k = 0; k + 1 < o.stride; ++k) {
      const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(c) * o.stride + k;
      f += 0.5 * o.l2 * w[j] * w[j];
      g[j] += o.l2 * w[j];
    }
  return f;
}

struct LbfgsFree {
  void operator()(lbfgsfloatval_t* p) const { lbfgs_free(p); }
};

void check_options(const DiscriminativeOptions& o) {
  if (!(o.l2 >= 0.0 && std::isfinite(o.l2))) throw std::invalid_argument("l2 must be finite and >= 0");
  if (!(o.class_balance >= 0.0 && o.class_balance <= 1.0))
    throw std::invalid_argument("class_balance must be in [0, 1]");
  if (!(o.prior_power >= 0.0 && o.prior_power <= 1.0)) throw std::invalid_argument("prior_power must be in [0, 1]");
  if (o.recent_slices < 0 || o.recent_slices > 1440) throw std::invalid_argument("recent_slices must be in [0, 1440]");
  if (o.max_iterations < 1 || o.max_iterations > 100000)
    throw std::invalid_argument("max_iterations must be in [1, 100000]");
}

}  // namespace

void check_training_days(const Slices& slices, const std::vector<int>& days) {
  if (days.empty()) throw std::invalid_argument("a model needs at least one training day");
  std::vector<bool> seen(static_cast<std::size_t>(std::max(slices.days, 0)), false);
  for (const int d : days) {
    if (d < 0 || d >= slices.days || seen[static_cast<std::size_t>(d)])
      throw std::invalid_argument("training day " + std::to_string(d) + " is out of range or repeated");
    seen[static_cast<std::size_t>(d)] = true;
  }
}

std::string describe(const DiscriminativeOptions& o) {
  EvaluationOptions f = o.features;
  f.counting = {};
  f.emission_weight = 1.0;
  std::string s = "softmax " + describe(f);
  if (o.recent_slices > 0) s += "+recent" + std::to_string(o.recent_slices);
  char buf[96];
  std::snprintf(buf, sizeof buf, " l2=%g b=%g k=%g", o.l2, o.class_balance, o.prior_power);
  return s + buf;
}

SparseRows discriminative_features(const Slices& slices, const DiscriminativeOptions& options) {
  check_options(options);
  const FeatureMatrix base = feature_matrix(slices, options.features);
  const int sensors = static_cast<int>(slices.changepoint.cols());
  SparseRows x;
  x.columns = static_cast<int>(base.cols()) + (options.recent_slices > 0 ? sensors : 0);
  x.row_start.reserve(slices.size() + 1);
  std::vector<long> last_change(static_cast<std::size_t>(sensors), -1'000'000'000L);
  for (Eigen::Index t = 0; t < base.rows(); ++t) {
    x.row_start.push_back(x.column.size());
    for (Eigen::Index k = 0; k < base.cols(); ++k)
      if (base(t, k) != 0.0) x.column.push_back(static_cast<int>(k));
    if (options.recent_slices > 0)
      for (int k = 0; k < sensors; ++k) {
        if (slices.changepoint(t, k) != 0.0) last_change[static_cast<std::size_t>(k)] = static_cast<long>(t);
        if (static_cast<long>(t) - last_change[static_cast<std::size_t>(k)] < options.recent_slices)
          x.column.push_back(static_cast<int>(base.cols()) + k);
      }
  }
  x.row_start.push_back(x.column.size());
  return x;
}

SoftmaxModel train_softmax(const Slices& slices, const SparseRows& x, const std::vector<int>& training_days,
                           const DiscriminativeOptions& options) {
  check_options(options);
  check_training_days(slices, training_days);
  if (x.size() != slices.size()) throw std::invalid_argument("the features do not cover the slices");
  Objective o;
  o.x = &x;
  o.l2 = options.l2;
  o.stride = x.columns + 1;
  std::array<double, kClasses> count{};
  for (const int d : training_days)
    for (std::size_t t = slices.day_begin(d); t < slices.day_begin(d + 1); ++t) {
      o.rows.push_back(t);
      o.label.push_back(slices.labels[t]);
      count[static_cast<std::size_t>(slices.labels[t])] += 1.0;
    }
  // Class weights (mean count / count)^balance over the classes present; absent classes weigh 0.
  double present = 0.0, total = 0.0;
  for (const double c : count)
    if (c > 0.0) {
      present += 1.0;
      total += c;
    }
  std::array<double, kClasses> class_weight{};
  for (std::size_t c = 0; c < count.size(); ++c)
    class_weight[c] = count[c] > 0.0 ? std::pow(total / present / count[c], options.class_balance) : 0.0;
  double sum = 0.0;
  for (const int y : o.label) sum += class_weight[static_cast<std::size_t>(y)];
  o.weight.reserve(o.label.size());
  for (const int y : o.label) o.weight.push_back(class_weight[static_cast<std::size_t>(y)] / sum);

  const int n = kClasses * o.stride;
  std::unique_ptr<lbfgsfloatval_t, LbfgsFree> w(lbfgs_malloc(n));
  if (!w) throw std::bad_alloc();
  std::fill(w.get(), w.get() + n, 0.0);
  lbfgs_parameter_t param;
  lbfgs_parameter_init(&param);
  param.max_iterations = options.max_iterations;
  param.epsilon = 1e-5;
  param.past = 5;
  param.delta = 1e-7;
  lbfgsfloatval_t fx = 0.0;
  const auto progress = [](void* instance, const lbfgsfloatval_t*, const lbfgsfloatval_t*, const lbfgsfloatval_t,
                           const lbfgsfloatval_t, const lbfgsfloatval_t, const lbfgsfloatval_t, int, int k, int) -> int {
    static_cast<Objective*>(instance)->iterations = k;
    return 0;
  };
  const int ret = lbfgs(n, w.get(), &fx, evaluate, progress, &o, &param);
  // Running out of iterations, or a line search that cannot improve near the optimum, leaves the
  // best weights found; only errors before any progress (bad parameters, memory) are fatal.
  if (ret <= LBFGSERR_INVALID_ORTHANTWISE_END || ret == LBFGSERR_OUTOFMEMORY || !std::isfinite(fx))
    throw std::runtime_error("L-BFGS failed with status " + std::to_string(ret));
  SoftmaxModel m;
  m.weights.resize(kClasses, o.stride);
  for (int c = 0; c < kClasses; ++c)
    for (int k = 0; k < o.stride; ++k) m.weights(c, k) = w.get()[c * o.stride + k];
  m.class_prior.resize(kClasses);
  double wsum = 0.0;
  for (std::size_t c = 0; c < count.size(); ++c) wsum += class_weight[c] * count[c];
  for (std::size_t c = 0; c < count.size(); ++c)
    m.class_prior(static_cast<Eigen::Index>(c)) = class_weight[c] * count[c] / wsum;  // 0: never seen
  m.iterations = o.iterations;
  return m;
}

Eigen::MatrixXd hybrid_scores(const Slices& slices, const SparseRows& x, const SoftmaxModel& model, int d,
                              double prior_power) {
  const std::size_t first = slices.day_begin(d);
  const auto steps = static_cast<Eigen::Index>(slices.day_length(d));
  const Eigen::Index stride = model.weights.cols();
  if (stride != x.columns + 1) throw std::invalid_argument("the model and the features differ in width");
  // A class training never saw stays impossible: dividing its tiny posterior by a zero prior
  // would make it the most likely of all.
  constexpr double kImpossible = -1e30;
  const Eigen::VectorXd log_prior = model.class_prior.array().log().matrix();
  Eigen::MatrixXd out(steps, kClasses);
  for (Eigen::Index t = 0; t < steps; ++t) {
    const std::size_t r = first + static_cast<std::size_t>(t);
    double top = -INFINITY;
    for (int c = 0; c < kClasses; ++c) {
      double v = model.weights(c, stride - 1);
      for (std::size_t k = x.row_start[r]; k < x.row_start[r + 1]; ++k) v += model.weights(c, x.column[k]);
      out(t, c) = v;
      top = std::max(top, v);
    }
    double z = 0.0;
    for (int c = 0; c < kClasses; ++c) z += std::exp(out(t, c) - top);
    const double lse = top + std::log(z);
    for (int c = 0; c < kClasses; ++c)
      out(t, c) = model.class_prior(c) > 0.0 ? out(t, c) - lse - prior_power * log_prior(c) : kImpossible;
  }
  return out;
}

Evaluation leave_one_day_out(const Slices& slices, const DiscriminativeOptions& options, Inference inference) {
  if (inference == Inference::HsmmViterbi) throw std::invalid_argument("the hybrid infers by Viterbi or forward");
  if (slices.days < 2) throw std::invalid_argument("leave one day out needs at least two days");
  const SparseRows x = discriminative_features(slices, options);
  const DayCounts chain_counts(slices, EvaluationOptions{});
  EvaluationOptions described = options.features;
  described.inference = inference;
  return evaluate_folds(slices, described, [&](int day) {
    const std::vector<int> train = all_days_but(slices, day);
    // Every fold starts from zero: a start trained on other folds would have seen this test day.
    const SoftmaxModel m = train_softmax(slices, x, train, options);
    const BernoulliHmm chain = chain_counts.model(train, options.features.counting);
    return infer_weighted(chain.hmm, hybrid_scores(slices, x, m, day, options.prior_power), inference);
  });
}

std::vector<DiscriminativeOptions> discriminative_grid() {
  std::vector<DiscriminativeOptions> grid;
  for (const int recent : {0, 10})
    for (const double l2 : {1e-4, 1e-3})
      for (const double balance : {0.0, 0.5})
        for (const double k : {1.0, 0.5}) {
          DiscriminativeOptions o;
          o.features.representation = Representation::ChangePointLast;
          o.features.silence = true;
          o.recent_slices = recent;
          o.l2 = l2;
          o.class_balance = balance;
          o.prior_power = k;
          grid.push_back(o);
        }
  return grid;
}

DiscriminativeNestedEvaluation nested_discriminative(const Slices& slices, const DiscriminativeNestedOptions& options) {
  if (options.grid.empty()) throw std::invalid_argument("nested selection needs at least one candidate");
  if (options.inner_folds < 2) throw std::invalid_argument("nested selection needs at least two inner folds");
  if (slices.days < options.inner_folds + 1)
    throw std::invalid_argument("nested selection needs more days than inner folds");
  if (options.inference == Inference::HsmmViterbi) throw std::invalid_argument("the hybrid infers by Viterbi or forward");
  const DayCounts chain_counts(slices, EvaluationOptions{});
  // One feature table per distinct column choice; candidates differing in training share it.
  std::map<std::tuple<int, int, bool, bool, int>, SparseRows> tables;
  const auto key = [](const DiscriminativeOptions& o) {
    return std::tuple{static_cast<int>(o.features.representation), o.features.hour_bins, o.features.silence,
                      o.features.last_silence, o.recent_slices};
  };
  for (const DiscriminativeOptions& c : options.grid)
    if (tables.find(key(c)) == tables.end()) tables.emplace(key(c), discriminative_features(slices, c));

  DiscriminativeNestedEvaluation out;
  std::vector<Eigen::MatrixXi> confusions;
  std::vector<int> times_chosen(options.grid.size(), 0);
  for (int outer = 0; outer < slices.days; ++outer) {
    const std::vector<int> pool = all_days_but(slices, outer);
    // Blocks of consecutive training days, as even as the count allows.
    std::vector<std::vector<int>> blocks(static_cast<std::size_t>(options.inner_folds));
    for (std::size_t i = 0; i < pool.size(); ++i)
      blocks[i * blocks.size() / pool.size()].push_back(pool[i]);
    std::size_t best = 0;
    double best_score = -1.0;
    for (std::size_t k = 0; k < options.grid.size(); ++k) {
      const DiscriminativeOptions& cand = options.grid[k];
      const SparseRows& x = tables.at(key(cand));
      Eigen::MatrixXi pooled = Eigen::MatrixXi::Zero(kClasses, kClasses);
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        std::vector<int> train;
        for (std::size_t o = 0; o < blocks.size(); ++o)
          if (o != b) train.insert(train.end(), blocks[o].begin(), blocks[o].end());
        std::sort(train.begin(), train.end());
        if (options.observer) options.observer(outer, blocks[b].front(), train);
        const SoftmaxModel m = train_softmax(slices, x, train, cand);
        const BernoulliHmm chain = chain_counts.model(train, cand.features.counting);
        for (const int d : blocks[b]) {
          if (options.observer && d != blocks[b].front()) options.observer(outer, d, train);
          pooled += day_confusion(slices, d, infer_weighted(chain.hmm, hybrid_scores(slices, x, m, d, cand.prior_power), options.inference));
        }
      }
      const double score = selection_score(pooled, options.timeslice_weight);
      if (score > best_score) {
        best_score = score;
        best = k;
      }
    }
    const DiscriminativeOptions& chosen = options.grid[best];
    const SparseRows& x = tables.at(key(chosen));
    if (options.observer) options.observer(outer, outer, pool);
    const SoftmaxModel m = train_softmax(slices, x, pool, chosen);
    const BernoulliHmm chain = chain_counts.model(pool, chosen.features.counting);
    confusions.push_back(day_confusion(slices, outer, infer_weighted(chain.hmm, hybrid_scores(slices, x, m, outer, chosen.prior_power), options.inference)));
    FoldResult r;
    r.day = outer;
    out.evaluation.folds.push_back(r);
    out.chosen.push_back(chosen);
    out.inner_score.push_back(best_score);
    ++times_chosen[best];
  }
  const std::size_t mode = most_chosen(times_chosen);
  out.evaluation.options = options.grid[mode].features;
  out.evaluation.options.inference = options.inference;
  summarise(out.evaluation, confusions);
  return out;
}

}  // namespace cohabit::recognition::kasteren
