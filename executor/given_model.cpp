// Layer-2 parameters given in a scenario (executor/given_model.h).
#include "executor/given_model.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "executor/home_recognizer.h"
#include "planner/suggest.h"
#include "sim/geometry.h"  // format_number

namespace cohabit::executor {

namespace {

std::ptrdiff_t index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : it - names.begin();
}

bool probability(double p) { return std::isfinite(p) && p > 0.0 && p < 1.0; }

std::vector<std::string> layout_features(const RecognizerLayout& layout) {
  const recognition::RuleLayer rules(layout.sensors, layout.rules);
  return feature_names(layout, rules.names());
}

}  // namespace

std::vector<std::string> feature_names(const RecognizerLayout& layout, const std::vector<std::string>& instantaneous) {
  std::vector<std::string> out;
  for (const std::string& s : layout.sensors) out.push_back("on:" + s);
  for (const std::string& s : layout.sensors) out.push_back("changed:" + s);
  for (const std::string& r : layout.rooms) out.push_back("room:" + r);
  for (const std::string& a : instantaneous) out.push_back("action:" + a);
  return out;
}

std::vector<GivenModelError> check_given_model(const GivenActivityModel& given, const RecognizerLayout& layout) {
  std::vector<GivenModelError> errors;
  const auto error = [&](std::string message, int line, int col) { errors.push_back({std::move(message), line, col}); };
  const auto activity = [&](const std::string& name, const char* where, int line, int col) {
    if (index_of(layout.activities, name) >= 0) return true;
    error("unknown activity '" + name + "' in " + where + planner::did_you_mean(name, layout.activities) +
              " (the activities are the problem's human actions in its agendas)",
          line, col);
    return false;
  };
  const auto unique = [&](const std::vector<GivenValue>& values, const char* where) {
    std::set<std::string> seen;
    for (const GivenValue& v : values)
      if (!seen.insert(v.name).second) error("'" + v.name + "' is given twice in " + where, v.line, v.col);
  };

  double initial_sum = 0.0;
  for (const GivenValue& v : given.initial) {
    activity(v.name, "initial", v.line, v.col);
    if (!(std::isfinite(v.value) && v.value >= 0.0 && v.value <= 1.0))
      error("expected a probability in [0, 1] for '" + v.name + "' in initial", v.line, v.col);
    else initial_sum += v.value;
  }
  unique(given.initial, "initial");
  if (!given.initial.empty() && std::abs(initial_sum - 1.0) > 1e-6)
    error("the initial probabilities sum to " + sim::format_number(initial_sum) + ", expected 1",
          given.initial.front().line, given.initial.front().col);

  if (given.stay_all && !(std::isfinite(*given.stay_all) && *given.stay_all >= 0.0 && *given.stay_all <= 1.0))
    error("expected a probability in [0, 1] for 'stay'", 0, 0);
  for (const GivenValue& v : given.stay) {
    activity(v.name, "stay", v.line, v.col);
    if (!(std::isfinite(v.value) && v.value >= 0.0 && v.value <= 1.0))
      error("expected a probability in [0, 1] for '" + v.name + "' in stay", v.line, v.col);
  }
  unique(given.stay, "stay");
  if (layout.activities.size() == 1) {
    for (const GivenValue& v : given.stay)
      if (v.value != 1.0) error("with one activity, its stay can only be 1", v.line, v.col);
    if (given.stay_all && *given.stay_all != 1.0) error("with one activity, 'stay' can only be 1", 0, 0);
  }

  if (!probability(given.otherwise))
    error("expected a probability strictly between 0 and 1 for 'otherwise' (a feature impossible in an activity "
          "would make one noisy reading rule it out for good)",
          0, 0);
  const std::vector<std::string> features = layout_features(layout);
  std::set<std::string> rows;
  for (const GivenEmission& e : given.emissions) {
    activity(e.activity, "emissions", e.line, e.col);
    if (!rows.insert(e.activity).second) error("'" + e.activity + "' is given twice in emissions", e.line, e.col);
    for (const GivenValue& v : e.on) {
      if (index_of(features, v.name) < 0)
        error("unknown feature '" + v.name + "' in the emissions of '" + e.activity + "'" +
                  planner::did_you_mean(v.name, features) +
                  " (features are on:SENSOR, changed:SENSOR, room:ROOM and action:NAME)",
              v.line, v.col);
      if (!probability(v.value))
        error("expected a probability strictly between 0 and 1 for '" + v.name + "' in the emissions of '" +
                  e.activity + "'",
              v.line, v.col);
    }
    unique(e.on, "the same emission row");
  }
  return errors;
}

bool needs_training(const GivenActivityModel& given, const RecognizerLayout& layout) {
  for (const std::string& a : layout.activities) {
    const bool row = std::any_of(given.emissions.begin(), given.emissions.end(),
                                 [&](const GivenEmission& e) { return e.activity == a; });
    const bool stay = given.stay_all || std::any_of(given.stay.begin(), given.stay.end(),
                                                    [&](const GivenValue& v) { return v.name == a; });
    if (!row || !stay) return true;
  }
  return false;
}

recognition::BernoulliHmm apply_given_model(const GivenActivityModel& given, const RecognizerLayout& layout,
                                            const recognition::BernoulliHmm* learned) {
  if (const std::vector<GivenModelError> errors = check_given_model(given, layout); !errors.empty())
    throw std::invalid_argument(errors.front().message);
  const std::vector<std::string> features = layout_features(layout);
  const auto n = static_cast<Eigen::Index>(layout.activities.size());
  const auto d = static_cast<Eigen::Index>(features.size());
  if (learned == nullptr && needs_training(given, layout))
    throw std::invalid_argument("the scenario's layer-2 model is incomplete and nothing was learned");
  if (learned != nullptr && (learned->hmm.initial.size() != n || learned->emission.on().cols() != d))
    throw std::invalid_argument("the learned model does not fit the recognizer's layout");

  recognition::Hmm hmm;
  hmm.initial = learned ? learned->hmm.initial : Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  hmm.transition = learned ? learned->hmm.transition : Eigen::MatrixXd::Identity(n, n);
  if (!given.initial.empty()) {
    hmm.initial.setZero();
    for (const GivenValue& v : given.initial) hmm.initial(index_of(layout.activities, v.name)) = v.value;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    std::optional<double> stay = given.stay_all;
    for (const GivenValue& v : given.stay)
      if (v.name == layout.activities[static_cast<std::size_t>(i)]) stay = v.value;
    if (!stay) continue;
    const double rest = n > 1 ? (1.0 - *stay) / static_cast<double>(n - 1) : 0.0;
    for (Eigen::Index j = 0; j < n; ++j) hmm.transition(i, j) = i == j ? *stay : rest;
  }
  Eigen::MatrixXd on = learned ? learned->emission.on() : Eigen::MatrixXd::Constant(n, d, given.otherwise);
  for (const GivenEmission& e : given.emissions) {
    const Eigen::Index i = index_of(layout.activities, e.activity);
    on.row(i).setConstant(given.otherwise);
    for (const GivenValue& v : e.on) on(i, index_of(features, v.name)) = v.value;
  }
  hmm.validate();
  return {std::move(hmm), recognition::BernoulliEmission(std::move(on))};
}

}  // namespace cohabit::executor
