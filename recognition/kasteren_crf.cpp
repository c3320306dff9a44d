// The linear-chain CRF on House A (recognition/kasteren_crf.h).
#include "recognition/kasteren_crf.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <lbfgs.h>

namespace cohabit::recognition::kasteren {

namespace {

constexpr int K = kClasses;

/// The parameter vector's layout: node weights (K x stride), transitions (K x K), start (K).
struct Layout {
  int stride = 0;
  [[nodiscard]] int node(int c, int k) const { return c * stride + k; }
  [[nodiscard]] int transition(int a, int b) const { return K * stride + a * K + b; }
  [[nodiscard]] int start(int c) const { return K * stride + K * K + c; }
  [[nodiscard]] int size() const { return K * stride + K * K + K; }
};

/// Node scores of day `d` (T x K) from raw weights, shifted by `shift` per class.
Eigen::MatrixXd node_scores(const Slices& slices, const SparseRows& x, const double* w, const Layout& l, int d,
                            const Eigen::VectorXd* shift) {
  const std::size_t first = slices.day_begin(d);
  const auto steps = static_cast<Eigen::Index>(slices.day_length(d));
  Eigen::MatrixXd s(steps, K);
  for (Eigen::Index t = 0; t < steps; ++t) {
    const std::size_t r = first + static_cast<std::size_t>(t);
    for (int c = 0; c < K; ++c) {
      double v = w[l.node(c, l.stride - 1)];
      for (std::size_t k = x.row_start[r]; k < x.row_start[r + 1]; ++k) v += w[l.node(c, x.column[k])];
      s(t, c) = v - (shift ? (*shift)(c) : 0.0);
    }
  }
  return s;
}

struct Objective {
  const Slices* slices = nullptr;
  const SparseRows* x = nullptr;
  std::vector<int> days;
  Layout layout;
  double l2 = 0.0;
  double slices_total = 1.0;
  int iterations = 0;
};

/// Adds one day's negative log-likelihood to the return value and its gradient to `g`.
double day_objective(const Objective& o, const double* w, double* g, int d) {
  const Layout& l = o.layout;
  const Eigen::MatrixXd s = node_scores(*o.slices, *o.x, w, l, d, nullptr);
  const Eigen::Index steps = s.rows();
  const std::size_t first = o.slices->day_begin(d);
  const auto label = [&](Eigen::Index t) { return o.slices->labels[first + static_cast<std::size_t>(t)]; };
  Eigen::Matrix<double, K, K> psi;
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b) psi(a, b) = std::exp(w[l.transition(a, b)]);
  // Scaled potentials and forward messages.
  Eigen::MatrixXd phi(steps, K), alpha(steps, K);
  Eigen::VectorXd c(steps);
  double log_z = 0.0;
  for (Eigen::Index t = 0; t < steps; ++t) {
    double m = s.row(t).maxCoeff();
    if (t == 0) {
      double ms = -INFINITY;
      for (int y = 0; y < K; ++y) ms = std::max(ms, s(0, y) + w[l.start(y)]);
      m = ms;
      for (int y = 0; y < K; ++y) phi(0, y) = std::exp(s(0, y) + w[l.start(y)] - m);
      alpha.row(0) = phi.row(0);
    } else {
      for (int y = 0; y < K; ++y) phi(t, y) = std::exp(s(t, y) - m);
      alpha.row(t) = (alpha.row(t - 1) * psi).cwiseProduct(phi.row(t));
    }
    c(t) = alpha.row(t).sum();
    alpha.row(t) /= c(t);
    log_z += m + std::log(c(t));
  }
  Eigen::MatrixXd beta(steps, K);
  beta.row(steps - 1).setOnes();
  for (Eigen::Index t = steps - 1; t > 0; --t)
    beta.row(t - 1) = (psi * (phi.row(t).cwiseProduct(beta.row(t))).transpose()).transpose() / c(t);
  double score = w[l.start(label(0))] + s(0, label(0));
  for (Eigen::Index t = 1; t < steps; ++t) score += s(t, label(t)) + w[l.transition(label(t - 1), label(t))];
  // Gradient: expected minus observed counts.
  const double scale = 1.0 / o.slices_total;
  for (Eigen::Index t = 0; t < steps; ++t) {
    const std::size_t r = first + static_cast<std::size_t>(t);
    for (int y = 0; y < K; ++y) {
      const double mu = alpha(t, y) * beta(t, y) - (label(t) == y ? 1.0 : 0.0);
      const double v = mu * scale;
      g[l.node(y, l.stride - 1)] += v;
      for (std::size_t k = o.x->row_start[r]; k < o.x->row_start[r + 1]; ++k) g[l.node(y, o.x->column[k])] += v;
      if (t == 0) g[l.start(y)] += v;
    }
    if (t > 0) {
      for (int a = 0; a < K; ++a)
        for (int b = 0; b < K; ++b)
          g[l.transition(a, b)] += scale * alpha(t - 1, a) * psi(a, b) * phi(t, b) * beta(t, b) / c(t);
      g[l.transition(label(t - 1), label(t))] -= scale;
    }
  }
  return (log_z - score) * scale;
}

lbfgsfloatval_t evaluate(void* instance, const lbfgsfloatval_t* w, lbfgsfloatval_t* g, const int n,
                         const lbfgsfloatval_t /*step*/) {
  const Objective& o = *static_cast<const Objective*>(instance);
  std::fill(g, g + n, 0.0);
  double f = 0.0;
  for (const int d : o.days) f += day_objective(o, w, g, d);
  const Layout& l = o.layout;
  for (int c = 0; c < K; ++c)
    for (int k = 0; k + 1 < l.stride; ++k) {
      const int j = l.node(c, k);
      f += 0.5 * o.l2 * w[j] * w[j];
      g[j] += o.l2 * w[j];
    }
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b) {
      const int j = l.transition(a, b);
      f += 0.5 * o.l2 * w[j] * w[j];
      g[j] += o.l2 * w[j];
    }
  return f;
}

int progress(void* instance, const lbfgsfloatval_t*, const lbfgsfloatval_t*, const lbfgsfloatval_t,
             const lbfgsfloatval_t, const lbfgsfloatval_t, const lbfgsfloatval_t, int, int k, int) {
  static_cast<Objective*>(instance)->iterations = k;
  return 0;
}

struct LbfgsFree {
  void operator()(lbfgsfloatval_t* p) const { lbfgs_free(p); }
};

std::vector<double> flatten(const CrfModel& m, const Layout& l) {
  std::vector<double> w(static_cast<std::size_t>(l.size()), 0.0);
  if (m.node.rows() != K || m.node.cols() != l.stride) return w;
  for (int c = 0; c < K; ++c)
    for (int k = 0; k < l.stride; ++k) w[static_cast<std::size_t>(l.node(c, k))] = m.node(c, k);
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b) w[static_cast<std::size_t>(l.transition(a, b))] = m.transition(a, b);
  for (int c = 0; c < K; ++c) w[static_cast<std::size_t>(l.start(c))] = m.start(c);
  return w;
}

}  // namespace

std::string describe(const CrfOptions& o) {
  EvaluationOptions f = o.features.features;
  f.counting = {};
  f.emission_weight = 1.0;
  std::string s = "crf " + describe(f);
  if (o.features.recent_slices > 0) s += "+recent" + std::to_string(o.features.recent_slices);
  char buf[64];
  std::snprintf(buf, sizeof buf, " l2=%g bias=%g", o.l2, o.bias_power);
  return s + buf;
}

CrfModel train_crf(const Slices& slices, const SparseRows& x, const std::vector<int>& training_days,
                   const CrfOptions& options) {
  check_training_days(slices, training_days);
  if (!(options.l2 >= 0.0 && std::isfinite(options.l2))) throw std::invalid_argument("l2 must be finite and >= 0");
  if (x.size() != slices.size()) throw std::invalid_argument("the features do not cover the slices");
  const int iterations = options.features.max_iterations;
  if (iterations < 1 || iterations > 100000) throw std::invalid_argument("max_iterations must be in [1, 100000]");
  Objective o;
  o.slices = &slices;
  o.x = &x;
  o.days = training_days;
  o.layout.stride = x.columns + 1;
  o.l2 = options.l2;
  double total = 0.0;
  Eigen::VectorXd count = Eigen::VectorXd::Zero(K);
  for (const int d : training_days)
    for (std::size_t t = slices.day_begin(d); t < slices.day_begin(d + 1); ++t) {
      total += 1.0;
      count(slices.labels[t]) += 1.0;
    }
  o.slices_total = total;
  const int n = o.layout.size();
  std::unique_ptr<lbfgsfloatval_t, LbfgsFree> w(lbfgs_malloc(n));
  if (!w) throw std::bad_alloc();
  std::fill(w.get(), w.get() + n, 0.0);
  lbfgs_parameter_t param;
  lbfgs_parameter_init(&param);
  param.max_iterations = iterations;
  param.epsilon = 1e-5;
  param.past = 5;
  param.delta = 1e-7;
  lbfgsfloatval_t fx = 0.0;
  const int ret = lbfgs(n, w.get(), &fx, evaluate, progress, &o, &param);
  if (ret <= LBFGSERR_INVALID_ORTHANTWISE_END || ret == LBFGSERR_OUTOFMEMORY || !std::isfinite(fx))
    throw std::runtime_error("L-BFGS failed with status " + std::to_string(ret));
  CrfModel m;
  m.node.resize(K, o.layout.stride);
  m.transition.resize(K, K);
  m.start.resize(K);
  for (int c = 0; c < K; ++c)
    for (int k = 0; k < o.layout.stride; ++k) m.node(c, k) = w.get()[o.layout.node(c, k)];
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b) m.transition(a, b) = w.get()[o.layout.transition(a, b)];
  for (int c = 0; c < K; ++c) m.start(c) = w.get()[o.layout.start(c)];
  m.class_prior = (count / total).cwiseMax(1e-12);
  m.iterations = o.iterations;
  return m;
}

std::vector<int> crf_infer(const Slices& slices, const SparseRows& x, const CrfModel& model, int d, Inference inference,
                           double bias_power) {
  if (inference == Inference::HsmmViterbi) throw std::invalid_argument("the CRF infers by Viterbi or forward");
  Layout l;
  l.stride = static_cast<int>(model.node.cols());
  if (l.stride != x.columns + 1) throw std::invalid_argument("the model and the features differ in width");
  const std::vector<double> w = flatten(model, l);
  const Eigen::VectorXd shift = bias_power * model.class_prior.array().log().matrix();
  const Eigen::MatrixXd s = node_scores(slices, x, w.data(), l, d, &shift);
  const Eigen::Index steps = s.rows();
  std::vector<int> out(static_cast<std::size_t>(steps), 0);
  if (inference == Inference::Viterbi) {
    Eigen::MatrixXd delta(steps, K);
    Eigen::MatrixXi back(steps, K);
    for (int y = 0; y < K; ++y) delta(0, y) = model.start(y) + s(0, y);
    for (Eigen::Index t = 1; t < steps; ++t)
      for (int y = 0; y < K; ++y) {
        int arg = 0;
        double best = -INFINITY;
        for (int a = 0; a < K; ++a) {
          const double v = delta(t - 1, a) + model.transition(a, y);
          if (v > best) {
            best = v;
            arg = a;
          }
        }
        delta(t, y) = best + s(t, y);
        back(t, y) = arg;
      }
    Eigen::Index y = 0;
    delta.row(steps - 1).maxCoeff(&y);
    for (Eigen::Index t = steps - 1; t >= 0; --t) {
      out[static_cast<std::size_t>(t)] = static_cast<int>(y);
      if (t > 0) y = back(t, y);
    }
    return out;
  }
  // Forward filtering in log space: log alpha_t(y) = s_t(y) + lse_a(log alpha_{t-1}(a) + T(a, y)).
  Eigen::VectorXd la(K);
  for (int y = 0; y < K; ++y) la(y) = model.start(y) + s(0, y);
  for (Eigen::Index t = 0; t < steps; ++t) {
    if (t > 0) {
      Eigen::VectorXd next(K);
      for (int y = 0; y < K; ++y) {
        double top = -INFINITY;
        for (int a = 0; a < K; ++a) top = std::max(top, la(a) + model.transition(a, y));
        double z = 0.0;
        for (int a = 0; a < K; ++a) z += std::exp(la(a) + model.transition(a, y) - top);
        next(y) = s(t, y) + top + std::log(z);
      }
      la = next.array() - next.maxCoeff();
    }
    Eigen::Index y = 0;
    la.maxCoeff(&y);
    out[static_cast<std::size_t>(t)] = static_cast<int>(y);
  }
  return out;
}

double crf_objective(const Slices& slices, const SparseRows& x, const CrfModel& model, const std::vector<int>& days,
                     double l2, CrfModel* gradient) {
  check_training_days(slices, days);
  Objective o;
  o.slices = &slices;
  o.x = &x;
  o.days = days;
  o.layout.stride = static_cast<int>(model.node.cols());
  if (o.layout.stride != x.columns + 1) throw std::invalid_argument("the model and the features differ in width");
  o.l2 = l2;
  o.slices_total = 0.0;
  for (const int d : days) o.slices_total += static_cast<double>(slices.day_length(d));
  const std::vector<double> w = flatten(model, o.layout);
  std::vector<double> g(w.size(), 0.0);
  const double f = evaluate(&o, w.data(), g.data(), static_cast<int>(w.size()), 0.0);
  if (gradient != nullptr) {
    *gradient = model;
    for (int c = 0; c < K; ++c)
      for (int k = 0; k < o.layout.stride; ++k) gradient->node(c, k) = g[static_cast<std::size_t>(o.layout.node(c, k))];
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) gradient->transition(a, b) = g[static_cast<std::size_t>(o.layout.transition(a, b))];
    for (int c = 0; c < K; ++c) gradient->start(c) = g[static_cast<std::size_t>(o.layout.start(c))];
  }
  return f;
}

Evaluation crf_leave_one_day_out(const Slices& slices, const CrfOptions& options, Inference inference) {
  if (slices.days < 2) throw std::invalid_argument("leave one day out needs at least two days");
  const SparseRows x = discriminative_features(slices, options.features);
  EvaluationOptions described = options.features.features;
  described.inference = inference;
  return evaluate_folds(slices, described, [&](int day) {
    // Every fold starts from zero: a start trained on other folds would have seen this test day.
    const CrfModel m = train_crf(slices, x, all_days_but(slices, day), options);
    return crf_infer(slices, x, m, day, inference, options.bias_power);
  });
}

}  // namespace cohabit::recognition::kasteren
