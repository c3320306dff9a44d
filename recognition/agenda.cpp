#include "recognition/agenda.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace cohabit::recognition {
namespace {

// Masses below this are set to zero: they can never matter again (the emission floor bounds how
// fast a hypothesis can recover) and denormals would only slow the filter down.
constexpr double kNegligible = 1e-300;

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

AgendaRecognizer::AgendaRecognizer(AgendaLibrary library, std::vector<std::string> activities,
                                   AgendaOptions options, double start_minute)
    : library_(std::move(library)), activities_(std::move(activities)), options_(options) {
  build();
  reset(start_minute);
}

void AgendaRecognizer::build() {
  agendas_.assign(library_.size(), {});  // one per agenda even when none can be built
  const AgendaOptions& o = options_;
  auto bad = [](double x, double lo) { return !std::isfinite(x) || x < lo; };
  if (bad(o.relative_sigma, 0) || bad(o.min_sigma, 0) || bad(o.truncation_sigmas, 0))
    errors_.push_back("options: relative_sigma, min_sigma and truncation_sigmas must be finite and >= 0");
  if (!(o.evidence_floor > 0 && o.evidence_floor <= 1))
    errors_.push_back("options: evidence_floor must be in (0, 1]");
  if (!(o.completion_threshold > 0 && o.completion_threshold <= 1))
    errors_.push_back("options: completion_threshold must be in (0, 1]");
  if (!errors_.empty()) return;  // no agenda can be built with bad options

  std::unordered_map<std::string, std::size_t> activity_index;
  for (std::size_t i = 0; i < activities_.size(); ++i)
    if (!activity_index.emplace(activities_[i], i).second)
      errors_.push_back("activities: duplicate activity " + quoted(activities_[i]));
  if (library_.empty()) errors_.push_back("agenda library: no agendas");

  std::unordered_map<std::string, std::size_t> names;
  double prior_sum = 0;
  for (std::size_t a = 0; a < library_.size(); ++a) {
    const AgendaModel& model = library_[a];
    const std::string where = "agenda " + quoted(model.name);
    const std::size_t errors_before = errors_.size();
    if (model.name.empty()) errors_.push_back("agenda " + std::to_string(a + 1) + ": no name");
    else if (!names.emplace(model.name, a).second) errors_.push_back(where + ": duplicate agenda name");
    if (!std::isfinite(model.prior) || model.prior < 0)
      errors_.push_back(where + ": prior must be finite and >= 0");
    if (model.steps.empty()) errors_.push_back(where + ": no steps");
    AgendaState& state = agendas_[a];
    for (std::size_t k = 0; k < model.steps.size(); ++k) {
      const Step& step = model.steps[k];
      const std::string at = where + " step " + std::to_string(k + 1) + " (" + step.activity + ")";
      auto found = activity_index.find(step.activity);
      if (found == activity_index.end()) errors_.push_back(at + ": unknown activity " + quoted(step.activity));
      if (!std::isfinite(step.nominal_minutes) || step.nominal_minutes <= 0) {
        errors_.push_back(at + ": nominal duration must be > 0 minutes");
        continue;
      }
      if (found == activity_index.end()) continue;

      // Discretised, truncated normal duration. Whole minutes because the filter advances one
      // slice at a time; at least one because every step is visited.
      StepState s;
      s.activity = found->second;
      const double mu = step.nominal_minutes;
      const double sigma = std::max(o.min_sigma, o.relative_sigma * mu);
      const double half = o.truncation_sigmas * sigma;
      const auto lo = static_cast<std::size_t>(std::max(1.0, std::ceil(mu - half - 1e-9)));
      auto hi = static_cast<std::size_t>(std::max(1.0, std::floor(mu + half + 1e-9)));
      std::vector<double> pmf(hi + 1, 0.0);
      for (std::size_t l = lo; l <= hi; ++l) {
        const auto x = static_cast<double>(l);
        pmf[l] = sigma > 0 ? normal_cdf((x + 0.5 - mu) / sigma) - normal_cdf((x - 0.5 - mu) / sigma)
                           : (std::abs(x - mu) <= 0.5 ? 1.0 : 0.0);
      }
      if (std::accumulate(pmf.begin(), pmf.end(), 0.0) <= 0) {  // no whole minute within the band
        pmf.assign(hi + 1, 0.0);
        hi = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(mu)));
        pmf.resize(hi + 1, 0.0);
        pmf[hi] = 1;
      }
      while (pmf[hi] <= 0) --hi;
      const double total = std::accumulate(pmf.begin(), pmf.end(), 0.0);
      s.max_len = hi;
      s.hazard.assign(hi, 0.0);
      s.remaining.assign(hi, 0.0);
      s.mean = 0;
      double survival = 0, tail_len = 0;  // P(L >= d), sum over l >= d of p(l) * l
      for (std::size_t d = hi; d >= 1; --d) {
        const double p = pmf[d] / total;
        survival += p;
        tail_len += p * static_cast<double>(d);
        s.hazard[d - 1] = survival > 0 ? p / survival : 1.0;
        s.remaining[d - 1] = survival > 0 ? tail_len / survival - static_cast<double>(d) : 0.0;
        s.mean += p * static_cast<double>(d);
      }
      s.hazard[hi - 1] = 1.0;  // exactly: nothing may outlive the longest duration
      state.steps.push_back(std::move(s));
    }
    state.valid = errors_.size() == errors_before;
    if (!state.valid) {
      state.steps.clear();
      continue;
    }
    state.prior = model.prior;
    prior_sum += model.prior;
  }
  if (prior_sum <= 0 && std::any_of(agendas_.begin(), agendas_.end(), [](const auto& a) { return a.valid; }))
    errors_.push_back("agenda library: every valid agenda has prior 0");
  for (AgendaState& a : agendas_) a.prior = prior_sum > 0 ? a.prior / prior_sum : 0;

  // The trie of activity prefixes, agendas in library order: a parent is always created before
  // its children, which detect_completions() relies on.
  std::unordered_map<std::string, std::size_t> node_of;  // key: parent node id '/' activity id
  for (std::size_t a = 0; a < agendas_.size(); ++a) {
    if (!agendas_[a].valid || agendas_[a].prior <= 0) continue;
    std::ptrdiff_t parent = -1;
    for (std::size_t k = 0; k < agendas_[a].steps.size(); ++k) {
      const std::size_t act = agendas_[a].steps[k].activity;
      const std::string key = std::to_string(parent) + "/" + std::to_string(act);
      auto [it, fresh] = node_of.emplace(key, nodes_.size());
      if (fresh) nodes_.push_back({parent, act, k, {}, false});
      nodes_[it->second].agendas.push_back(a);
      parent = static_cast<std::ptrdiff_t>(it->second);
    }
  }
}

void AgendaRecognizer::reset(double start_minute) {
  start_minute_ = start_minute;
  slices_ = 0;
  log_evidence_ = 0;
  completions_.clear();
  new_completions_from_ = 0;
  for (PrefixNode& n : nodes_) n.emitted = false;
  for (AgendaState& a : agendas_) {
    for (std::size_t k = 0; k < a.steps.size(); ++k) {
      StepState& s = a.steps[k];
      s.alpha.assign(s.max_len, 0.0);
      s.entry.assign(s.max_len, -1);
      s.bounds.assign(s.max_len * k, 0.0);
    }
    a.done = 0;
    a.done_bounds.assign(a.steps.size(), 0.0);
  }
}

void AgendaRecognizer::update(const Eigen::VectorXd& activity_likelihood) {
  if (static_cast<std::size_t>(activity_likelihood.size()) != activities_.size())
    throw std::invalid_argument("AgendaRecognizer::update: " + std::to_string(activity_likelihood.size()) +
                                " likelihoods for " + std::to_string(activities_.size()) + " activities");
  if (!activity_likelihood.allFinite() || (activity_likelihood.array() < 0).any())
    throw std::invalid_argument("AgendaRecognizer::update: likelihoods must be finite and >= 0");
  if (std::none_of(agendas_.begin(), agendas_.end(), [](const AgendaState& a) { return a.valid && a.prior > 0; }))
    throw std::logic_error("AgendaRecognizer::update: no valid agenda (see errors())");

  // Scale to max 1 (only ratios matter), so that every emission is >= floor/n and the total
  // below can neither underflow nor vanish.
  const double top = activity_likelihood.size() > 0 ? activity_likelihood.maxCoeff() : 0.0;
  const Eigen::VectorXd lik = top > 0 ? Eigen::VectorXd(activity_likelihood / top)
                                      : Eigen::VectorXd::Ones(activity_likelihood.size());
  const double mean = lik.size() > 0 ? lik.mean() : 1.0;
  const double f = options_.evidence_floor;

  const auto t = static_cast<std::ptrdiff_t>(slices_);   // the slice being processed
  const double boundary = now();                        // the minute it starts at
  std::vector<double> flow_bounds, out_bounds;
  double total = 0;
  for (AgendaState& a : agendas_) {
    if (!a.valid) continue;
    // Mass entering the next step at this slice, and its expected earlier step ends.
    double inflow = t == 0 ? a.prior : 0.0;
    flow_bounds.clear();
    for (std::size_t k = 0; k < a.steps.size(); ++k) {
      StepState& s = a.steps[k];
      // Transition from slice t-1: each state leaves with its hazard.
      double out = 0;
      out_bounds.assign(k, 0.0);
      for (std::size_t slot = 0; slot < s.max_len; ++slot) {
        if (s.entry[slot] < 0 || s.alpha[slot] == 0) continue;
        const auto d = static_cast<std::size_t>(t - s.entry[slot]);  // minutes spent up to t-1
        const double x = d >= s.max_len ? s.alpha[slot] : s.alpha[slot] * s.hazard[d - 1];
        if (x == 0) continue;  // shorter than the shortest duration
        s.alpha[slot] = d >= s.max_len ? 0.0 : s.alpha[slot] - x;
        out += x;
        for (std::size_t j = 0; j < k; ++j) out_bounds[j] += x * s.bounds[slot * k + j];
      }
      // Entry into this step at slice t (its slot's previous occupant has just left).
      const std::size_t slot = static_cast<std::size_t>(t) % s.max_len;
      s.alpha[slot] = inflow;
      s.entry[slot] = t;
      for (std::size_t j = 0; j + 1 < k; ++j) s.bounds[slot * k + j] = flow_bounds[j];
      if (k > 0) s.bounds[slot * k + k - 1] = boundary;
      // Emission, then hand this step's outflow to the next one.
      const double e = (1 - f) * lik[static_cast<Eigen::Index>(s.activity)] + f * mean;
      for (std::size_t i = 0; i < s.max_len; ++i) {
        s.alpha[i] *= e;
        total += s.alpha[i];
      }
      inflow = out;
      flow_bounds.resize(k);
      for (std::size_t j = 0; j < k; ++j) flow_bounds[j] = out > 0 ? out_bounds[j] / out : 0.0;
    }
    // The last step's outflow is done: merge its step ends into done's, weighted by mass.
    if (inflow > 0) {
      flow_bounds.push_back(boundary);
      for (std::size_t j = 0; j < a.done_bounds.size(); ++j)
        a.done_bounds[j] = (a.done * a.done_bounds[j] + inflow * flow_bounds[j]) / (a.done + inflow);
      a.done += inflow;
    }
    // After its agenda the human does something outside the model: any activity, equally likely.
    a.done *= mean;
    total += a.done;
  }

  // Rescale to sum 1 (the forward algorithm's scaling): stable over any number of slices.
  for (AgendaState& a : agendas_) {
    if (!a.valid) continue;
    for (StepState& s : a.steps)
      for (double& x : s.alpha) x = x / total < kNegligible ? 0.0 : x / total;
    a.done = a.done / total < kNegligible ? 0.0 : a.done / total;
  }
  log_evidence_ += std::log(total) + (top > 0 ? std::log(top) : 0.0);
  ++slices_;
  new_completions_from_ = completions_.size();
  detect_completions();
}

double AgendaRecognizer::step_mass(const StepState& s) const {
  return std::accumulate(s.alpha.begin(), s.alpha.end(), 0.0);
}

double AgendaRecognizer::agenda_mass(const AgendaState& a) const {
  if (!a.valid) return 0;
  if (slices_ == 0) return a.prior;
  double m = a.done;
  for (const StepState& s : a.steps) m += step_mass(s);
  return m;
}

void AgendaRecognizer::detect_completions() {
  // past[a][k] = P(agenda a and the human past its step k): suffix sums of the step masses, so
  // that checking every node costs O(states), not O(nodes * states).
  std::vector<std::vector<double>> past(agendas_.size());
  for (std::size_t ai = 0; ai < agendas_.size(); ++ai) {
    const AgendaState& a = agendas_[ai];
    if (!a.valid) continue;
    past[ai].assign(a.steps.size(), 0.0);
    double beyond = a.done;
    for (std::size_t k = a.steps.size(); k-- > 0;) {
      past[ai][k] = beyond;
      beyond += step_mass(a.steps[k]);
    }
  }
  for (PrefixNode& node : nodes_) {
    if (node.emitted || (node.parent >= 0 && !nodes_[static_cast<std::size_t>(node.parent)].emitted)) continue;
    const std::size_t k = node.step;
    double p = 0;
    for (std::size_t ai : node.agendas) p += past[ai][k];
    if (p < options_.completion_threshold) continue;
    // E[the minute step k ended | past it], from the step ends each state remembers.
    double end_sum = 0;
    for (std::size_t ai : node.agendas) {
      const AgendaState& a = agendas_[ai];
      end_sum += a.done * a.done_bounds[k];
      for (std::size_t later = k + 1; later < a.steps.size(); ++later) {
        const StepState& s = a.steps[later];
        for (std::size_t slot = 0; slot < s.max_len; ++slot) end_sum += s.alpha[slot] * s.bounds[slot * later + k];
      }
    }
    node.emitted = true;
    CompletionEvent event{activities_[node.activity], k, end_sum / p, now(), p, {}};
    for (std::size_t ai : node.agendas) event.agendas.push_back(library_[ai].name);
    completions_.push_back(std::move(event));
  }
}

std::span<const CompletionEvent> AgendaRecognizer::new_completions() const {
  return std::span<const CompletionEvent>(completions_).subspan(new_completions_from_);
}

std::vector<AgendaProbability> AgendaRecognizer::posterior_agendas() const {
  std::vector<AgendaProbability> out;
  double sum = 0;
  for (std::size_t a = 0; a < agendas_.size(); ++a) {
    out.push_back({library_[a].name, a, agenda_mass(agendas_[a])});
    sum += out.back().probability;
  }
  if (sum > 0)
    for (AgendaProbability& p : out) p.probability /= sum;  // removes the flushing's rounding
  return out;
}

std::vector<AgendaProbability> AgendaRecognizer::possible_agendas(double threshold) const {
  std::vector<AgendaProbability> out;
  double sum = 0;
  for (AgendaProbability& p : posterior_agendas()) {
    if (p.probability > 0 && p.probability >= threshold) {
      sum += p.probability;
      out.push_back(std::move(p));
    }
  }
  for (AgendaProbability& p : out) p.probability /= sum;
  std::stable_sort(out.begin(), out.end(),
                   [](const AgendaProbability& x, const AgendaProbability& y) { return x.probability > y.probability; });
  return out;
}

std::vector<double> AgendaRecognizer::step_distribution(std::size_t agenda) const {
  const AgendaState& a = agendas_.at(agenda);
  std::vector<double> out(library_[agenda].steps.size() + 1, 0.0);
  const double mass = agenda_mass(a);
  if (!a.valid || mass <= 0) return out;
  if (slices_ == 0) {  // about to begin the first step
    out[0] = 1;
    return out;
  }
  for (std::size_t k = 0; k < a.steps.size(); ++k) out[k] = step_mass(a.steps[k]) / mass;
  out.back() = a.done / mass;
  return out;
}

AgendaForecast AgendaRecognizer::forecast(std::size_t agenda) const {
  AgendaForecast out;
  out.agenda = library_.at(agenda).name;
  out.index = agenda;
  const AgendaState& a = agendas_[agenda];
  const std::vector<double> dist = step_distribution(agenda);
  const double sum = std::accumulate(dist.begin(), dist.end(), 0.0);
  if (sum <= 0) return out;  // a dead or invalid agenda: nothing to forecast
  out.probability = posterior_agendas()[agenda].probability;
  const auto map = static_cast<std::size_t>(std::max_element(dist.begin(), dist.end()) - dist.begin());
  out.current_step = map;
  out.step_probability = dist[map];
  if (map == a.steps.size()) {
    out.done = true;
    out.elapsed = a.steps.empty() ? 0.0 : now() - a.done_bounds.back();
    return out;
  }
  // The current step: expected minutes spent and left, over the minutes-spent posterior.
  const StepState& s = a.steps[map];
  double elapsed = 0, left = s.mean;
  // P(ends r minutes from now | lasted d so far) = h(d + r) * prod_{k = d}^{d + r - 1} (1 - h(k)),
  // h(k) = hazard[k - 1]; before the first slice the step has not begun (lasted 0: P(L = r)).
  out.left.assign(s.max_len + 1, 0.0);
  const auto add_left = [&](std::size_t d, double weight) {
    double survive = weight;
    for (std::size_t k = std::max<std::size_t>(d, 1); k <= s.max_len && survive > 0; ++k) {
      const double end = survive * s.hazard[k - 1];
      out.left[k - d] += end;
      survive -= end;
    }
  };
  if (slices_ > 0) {
    double mass = 0;
    left = 0;
    for (std::size_t slot = 0; slot < s.max_len; ++slot) {
      if (s.alpha[slot] <= 0) continue;
      const auto d = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(slices_) - s.entry[slot]);
      mass += s.alpha[slot];
      elapsed += s.alpha[slot] * static_cast<double>(d);
      left += s.alpha[slot] * s.remaining[d - 1];
      add_left(d, s.alpha[slot]);
    }
    elapsed /= mass;
    left /= mass;
    for (double& p : out.left) p /= mass;
  } else {
    add_left(0, 1.0);
  }
  while (out.left.size() > 1 && out.left.back() <= 0) out.left.pop_back();
  out.elapsed = elapsed;
  const std::vector<Step>& steps = library_[agenda].steps;
  out.remaining.push_back({map, steps[map].activity, -elapsed, left});
  for (std::size_t k = map + 1; k < steps.size(); ++k) {
    const double start = out.remaining.back().end;
    out.remaining.push_back({k, steps[k].activity, start, start + a.steps[k].mean});
  }
  return out;
}

std::vector<AgendaForecast> AgendaRecognizer::forecasts(double threshold) const {
  std::vector<AgendaForecast> out;
  for (const AgendaProbability& p : possible_agendas(threshold)) {
    out.push_back(forecast(p.index));
    out.back().probability = p.probability;
  }
  return out;
}

std::optional<std::size_t> AgendaRecognizer::agenda_index(std::string_view name) const {
  for (std::size_t a = 0; a < library_.size(); ++a)
    if (library_[a].name == name) return a;
  return std::nullopt;
}

}  // namespace cohabit::recognition
