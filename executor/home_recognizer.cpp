#include "executor/home_recognizer.h"

#include <algorithm>
#include <stdexcept>

namespace cohabit::executor {

RecognizerLayout make_layout(const planner::Problem& problem, const std::vector<sim::SensorDef>& sensors,
                             const std::vector<std::string>& rooms, std::vector<recognition::Rule> rules) {
  RecognizerLayout layout;
  for (const sim::SensorDef& s : sensors) {
    layout.sensors.push_back(s.name);
    if (s.kind == sim::SensorKind::motion) layout.motion.push_back({s.name, s.target});
  }
  layout.rooms = rooms;
  layout.rules = std::move(rules);
  for (const planner::Agenda& a : problem.agendas) {
    recognition::AgendaModel model{a.name, a.probability, {}};
    for (const std::int32_t i : a.actions) {
      const planner::Action& act = problem.human_actions[static_cast<std::size_t>(i)];
      if (std::find(layout.activities.begin(), layout.activities.end(), act.name) == layout.activities.end())
        layout.activities.push_back(act.name);
      // The recognizer's duration model is centred on the activity's mean (its one duration
      // when fixed), not on its longest.
      double mean = 0;
      for (const planner::DurationPoint& dp : planner::duration_points(act)) mean += dp.probability * dp.minutes;
      model.steps.push_back({act.name, mean});
    }
    layout.agendas.push_back(std::move(model));
  }
  const recognition::RuleLayer check(layout.sensors, layout.rules);
  if (!check.ok()) throw std::invalid_argument(check.errors().front());
  return layout;
}

SliceFeatures::SliceFeatures(const RecognizerLayout& layout)
    : layout_(layout),
      rules_(layout.sensors, layout.rules),
      tracker_(layout.sensors, layout.motion),
      on_(layout.sensors.size(), false) {}

Eigen::RowVectorXd SliceFeatures::next(const std::vector<sim::SensorReading>& readings, sim::SimTime slice_end_ms) {
  const std::size_t n = layout_.sensors.size();
  std::vector<bool> on_any = on_;
  std::vector<bool> changed(n, false);
  for (; cursor_ < readings.size() && readings[cursor_].time_ms <= slice_end_ms; ++cursor_) {
    const sim::SensorReading& r = readings[cursor_];
    const auto i = static_cast<std::size_t>(r.sensor);
    if (i >= n) continue;
    on_[i] = r.on;
    changed[i] = true;
    if (r.on) on_any[i] = true;
    // The room is followed reading by reading, not slice by slice: a PIR pulse is short, and the
    // human may pass through two rooms within one slice.
    tracker_.update(on_);
  }
  const std::string& place = tracker_.place();
  actions_ = rules_.evaluate(on_any, place);

  Eigen::RowVectorXd x = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(layout_.features(actions_.size())));
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < n; ++i) x(k++) = on_any[i] ? 1.0 : 0.0;
  for (std::size_t i = 0; i < n; ++i) x(k++) = changed[i] ? 1.0 : 0.0;
  for (const std::string& room : layout_.rooms) x(k++) = room == place ? 1.0 : 0.0;
  for (const bool a : actions_) x(k++) = a ? 1.0 : 0.0;
  return x;
}

HomeRecognizer::HomeRecognizer(const RecognizerLayout& layout, recognition::BernoulliHmm model,
                               recognition::AgendaOptions agenda_options, double start_minute)
    : layout_(layout),
      features_(layout),
      model_(std::move(model)),
      filter_(model_.hmm),
      agendas_(layout.agendas, layout.activities, agenda_options, start_minute) {
  if (!agendas_.ok()) throw std::invalid_argument(agendas_.errors().front());
}

RecognizerSlice HomeRecognizer::update(const std::vector<sim::SensorReading>& readings, sim::SimTime slice_end_ms) {
  const Eigen::RowVectorXd x = features_.next(readings, slice_end_ms);
  // One likelihood row serves both layers: the activity filter and the agenda filter are two
  // chains over the same evidence.
  const Eigen::VectorXd likelihood = model_.emission.likelihoods(x).row(0).transpose();
  RecognizerSlice out;
  out.activity = filter_.update(likelihood);
  agendas_.update(likelihood);
  out.minute = agendas_.now();
  out.agendas = agendas_.posterior_agendas();
  out.agenda_activity = Eigen::VectorXd::Zero(likelihood.size());
  for (std::size_t a = 0; a < out.agendas.size(); ++a) {
    const std::vector<double> steps = agendas_.step_distribution(a);
    const auto& model = layout_.agendas[a].steps;
    for (std::size_t k = 0; k < model.size() && k < steps.size(); ++k) {
      const auto it = std::find(layout_.activities.begin(), layout_.activities.end(), model[k].activity);
      out.agenda_activity(it - layout_.activities.begin()) += out.agendas[a].probability * steps[k];
    }
  }
  const auto fresh = agendas_.new_completions();
  out.completions.assign(fresh.begin(), fresh.end());
  out.place = features_.place();
  return out;
}

}  // namespace cohabit::executor
