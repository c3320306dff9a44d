// Several hidden states per activity, trained by label-constrained EM
// (recognition/kasteren_substates.h).
#include "recognition/kasteren_substates.h"

#include <stdexcept>
#include <string>

#include "recognition/kasteren_discriminative.h"

namespace cohabit::recognition::kasteren {

namespace {

struct Layout {
  std::vector<int> first;     // kClasses + 1 offsets: class k is states [first[k], first[k + 1])
  std::vector<int> class_of;  // per state
};

Layout layout_of(const std::vector<int>& counts) {
  Layout l;
  l.first.push_back(0);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    for (int j = 0; j < counts[k]; ++j) l.class_of.push_back(static_cast<int>(k));
    l.first.push_back(l.first.back() + counts[k]);
  }
  return l;
}

/// The positional start: each run of one label within a day is cut into its class's K equal
/// parts, left to right.
std::vector<int> initial_assignment(const Slices& slices, const std::vector<int>& days, const Layout& l) {
  std::vector<int> states(slices.size(), 0);
  for (const int d : days) {
    const std::size_t begin = slices.day_begin(d), end = begin + slices.day_length(d);
    for (std::size_t run = begin; run < end;) {
      const int c = slices.labels[run];
      std::size_t stop = run;
      while (stop < end && slices.labels[stop] == c) ++stop;
      const auto length = stop - run;
      const auto k = static_cast<std::size_t>(l.first[static_cast<std::size_t>(c) + 1] - l.first[static_cast<std::size_t>(c)]);
      for (std::size_t t = run; t < stop; ++t)
        states[t] = l.first[static_cast<std::size_t>(c)] + static_cast<int>((t - run) * k / length);
      run = stop;
    }
  }
  return states;
}

/// One day's likelihoods with every state outside the slice's labelled class set to 0, each row
/// rescaled to a maximum of 1 over the states allowed.
Eigen::MatrixXd constrained_likelihoods(const BernoulliEmission& emission, const FeatureMatrix& day,
                                        const std::vector<int>& labels, std::size_t first, const Layout& l) {
  Eigen::MatrixXd ll = emission.log_likelihoods(day);
  for (Eigen::Index t = 0; t < ll.rows(); ++t) {
    const auto c = static_cast<std::size_t>(labels[first + static_cast<std::size_t>(t)]);
    const Eigen::Index lo = l.first[c], n = l.first[c + 1] - l.first[c];
    const double top = ll.row(t).segment(lo, n).maxCoeff();
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(ll.cols());
    row.segment(lo, n) = (ll.row(t).segment(lo, n).array() - top).exp().matrix();
    ll.row(t) = row;
  }
  return ll;
}

}  // namespace

std::vector<int> substate_counts(const SubstateOptions& o) {
  std::vector<int> counts = o.substates.empty() ? std::vector<int>(kClasses, o.substates_per_class) : o.substates;
  if (counts.size() != static_cast<std::size_t>(kClasses))
    throw std::invalid_argument("substates: expected " + std::to_string(kClasses) + " counts, one per class, got " +
                                std::to_string(counts.size()));
  for (const int k : counts)
    if (k < 1 || k > 16) throw std::invalid_argument("substates: expected 1 to 16 per class, got " + std::to_string(k));
  if (o.iterations < 0 || o.iterations > 1000)
    throw std::invalid_argument("substates: expected 0 to 1000 EM iterations, got " + std::to_string(o.iterations));
  return counts;
}

std::string describe(const SubstateOptions& o) {
  std::string s = "substates ";
  if (o.substates.empty()) {
    s += std::to_string(o.substates_per_class);
  } else {
    for (std::size_t k = 0; k < o.substates.size(); ++k) s += (k > 0 ? "," : "") + std::to_string(o.substates[k]);
  }
  if (o.iterations != 10) s += " em=" + std::to_string(o.iterations);
  return s;
}

SubstateModel train_substates(const Slices& slices, const FeatureMatrix& x, const std::vector<int>& days,
                              const CountingOptions& counting, const SubstateOptions& options) {
  check_training_days(slices, days);
  if (static_cast<std::size_t>(x.rows()) != slices.size())
    throw std::invalid_argument("the feature matrix has " + std::to_string(x.rows()) + " rows, the slices " +
                                std::to_string(slices.size()));
  const Layout l = layout_of(substate_counts(options));
  const auto n = l.class_of.size();
  const std::vector<int> start = initial_assignment(slices, days, l);
  BernoulliCounts hard(n, static_cast<std::size_t>(x.cols()));
  for (const int d : days) hard += count_sequence({&start, slices.day_begin(d), slices.day_length(d), &x}, n);
  SubstateModel out{estimate_from_counts(hard, counting), l.class_of};
  if (n == static_cast<std::size_t>(kClasses)) return out;  // one state per class: the labels are the states

  for (int it = 0; it < options.iterations; ++it) {
    BernoulliCounts expected(n, static_cast<std::size_t>(x.cols()));
    for (const int d : days) {
      const auto first = slices.day_begin(d);
      const FeatureMatrix day = x.middleRows(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(slices.day_length(d)));
      const PosteriorResult post =
          forward_backward(out.model.hmm, constrained_likelihoods(out.model.emission, day, slices.labels, first, l));
      expected.first += post.gamma.row(0).transpose();
      expected.pairs += post.expected_transitions;
      expected.steps += post.gamma.colwise().sum().transpose();
      expected.ones += post.gamma.transpose() * day;
    }
    out.model = estimate_from_counts(expected, counting);
  }
  return out;
}

std::vector<int> infer_classes(const SubstateModel& m, const FeatureMatrix& day, Inference inference) {
  std::vector<int> classes;
  if (inference == Inference::Viterbi) {
    for (const int s : viterbi_log(m.model.hmm, m.model.emission.log_likelihoods(day)).path)
      classes.push_back(m.class_of[static_cast<std::size_t>(s)]);
    return classes;
  }
  if (inference != Inference::Forward) throw std::invalid_argument("the substate model decodes by Viterbi or forward filtering");
  Eigen::MatrixXd ll = m.model.emission.log_likelihoods(day);
  const Eigen::VectorXd top = ll.rowwise().maxCoeff();
  ll.colwise() -= top;
  const Eigen::MatrixXd alpha = forward(m.model.hmm, ll.array().exp().matrix()).alpha;
  Eigen::MatrixXd per_class = Eigen::MatrixXd::Zero(alpha.rows(), kClasses);
  for (std::size_t s = 0; s < m.class_of.size(); ++s) per_class.col(m.class_of[s]) += alpha.col(static_cast<Eigen::Index>(s));
  return argmax_rows(per_class);
}

Evaluation substate_leave_one_day_out(const Slices& slices, const EvaluationOptions& features, const SubstateOptions& options) {
  if (slices.days < 2) throw std::invalid_argument("leave-one-day-out needs at least two days");
  const FeatureMatrix x = feature_matrix(slices, features);
  return evaluate_folds(slices, features, [&](int test) {
    const SubstateModel model = train_substates(slices, x, all_days_but(slices, test), features.counting, options);
    const auto first = static_cast<Eigen::Index>(slices.day_begin(test));
    const auto length = static_cast<Eigen::Index>(slices.day_length(test));
    return infer_classes(model, x.middleRows(first, length), features.inference);
  });
}

}  // namespace cohabit::recognition::kasteren
