#include "executor/recognition_run.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/motion.h"

namespace cohabit::executor {

namespace {

// The live place moves to another room only when its motion sensor fires twice within 30 s or
// stays on for 2 s: a false alarm is one pulse of one sample (1 s; at noise 4 the home's five
// PIRs raise 40 an hour), while a person arriving in a room keeps moving there. Measured on the test run, human-aware, noise 4, six
// seeds: minutes shared 15.3 -> 5.1 on average, replans 30 -> 10 (docs/executor.md).
constexpr recognition::PlaceConfirmation kLiveConfirmation{2, 30'000, 2'000};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

}  // namespace

RecognitionRun::RecognitionRun(const planner::Problem& problem, const sim::FloorPlan& plan,
                               const ScenarioDef& scenario, sim::HomeSim& sim, ActivityEndListener* controller,
                               TrainingCache* training)
    : problem_(problem), plan_(plan), scenario_(scenario), sim_(sim), controller_(controller) {
  std::vector<std::string> rooms;
  for (const sim::Room& r : plan.rooms) rooms.push_back(r.name);
  layout_ = make_layout(problem, scenario.sensors, rooms, scenario.recognizer.rules);
  const auto train = [&] {
    TrainingReport report;
    recognition::BernoulliHmm model = train_activity_hmm(problem, plan, scenario, layout_, &report);
    return TrainedRecognizer{std::move(model), report};
  };
  const GivenActivityModel& given = scenario.recognizer.model;
  std::shared_ptr<const TrainedRecognizer> trained;
  if (needs_training(given, layout_))
    trained = training != nullptr ? training->get(training_key(scenario), train) : std::make_shared<const TrainedRecognizer>(train());
  if (trained) score_.training = trained->report;
  // The parts the scenario gives replace the learned ones (a model given whole trains nothing).
  recognition::BernoulliHmm model = given.any() ? apply_given_model(given, layout_, trained ? &trained->model : nullptr)
                                                : trained->model;
  if (given.refine > 0) {
    // Baum-Welch on the training mornings' readings alone; shared like a trained model, since it
    // depends on the same seed and noise level (and on the scenario's written model, one per sweep).
    const auto refine = [&] {
      const TrainingDays days = simulate_training_days(problem, plan, scenario, layout_);
      recognition::BernoulliHmm refined = model;
      recognition::BaumWelchOptions options;
      options.max_iterations = given.refine;
      if (!days.features.empty()) recognition::baum_welch(refined.hmm, refined.emission, days.features, options);
      return TrainedRecognizer{std::move(refined), TrainingReport{days.labels.size(), days.slices}};
    };
    const std::string key = training_key(scenario) + "/refined";
    const std::shared_ptr<const TrainedRecognizer> refined =
        training != nullptr ? training->get(key, refine) : std::make_shared<const TrainedRecognizer>(refine());
    model = refined->model;
    score_.training = refined->report;
  }
  recognition::AgendaOptions options;
  options.completion_threshold = scenario.recognizer.completion_threshold;
  recognizer_ = std::make_unique<HomeRecognizer>(layout_, std::move(model), options,
                                                 static_cast<double>(problem.human_time));

  // The step at which the true agenda's activities part from every other agenda's: the latest
  // of the first differences (an agenda that is a prefix of the truth parts where it ends; the
  // truth as a prefix of another never parts from it).
  const auto truth = std::find_if(problem.agendas.begin(), problem.agendas.end(),
                                  [&](const planner::Agenda& a) { return a.name == scenario.true_agenda; });
  if (truth != problem.agendas.end() && problem.agendas.size() > 1) {
    std::size_t latest = 0;
    for (const planner::Agenda& other : problem.agendas) {
      if (&other == &*truth) continue;
      std::size_t k = 0;
      while (k < truth->actions.size() && k < other.actions.size() && truth->actions[k] == other.actions[k]) ++k;
      latest = std::max(latest, k < truth->actions.size() ? k : std::numeric_limits<std::size_t>::max());
    }
    if (latest != std::numeric_limits<std::size_t>::max()) diverging_step_ = latest;
  }

  csv_ = "minute,true_activity,recognized_activity,hmm_activity,true_room,recognized_room,true_agenda,recognized_agenda";
  for (const std::string& a : layout_.activities) csv_ += ",p_activity:" + a;
  for (const recognition::AgendaModel& a : layout_.agendas) csv_ += ",p_agenda:" + a.name;
  csv_ += ",completions\n";
}

void RecognitionRun::after_step(sim::SimTime dt) {
  truth_.note(sim_.human(), dt);
  if (sim_.now() % 60'000 == 0) at_minute();
}

namespace {

std::string most_probable(const Eigen::VectorXd& p, const std::vector<std::string>& names) {
  if (p.size() == 0 || p.maxCoeff() <= 0) return "";
  Eigen::Index best = 0;
  p.maxCoeff(&best);
  return names[static_cast<std::size_t>(best)];
}

}  // namespace

std::string RecognitionRun::activity() const { return most_probable(last_.agenda_activity, layout_.activities); }

std::string RecognitionRun::hmm_activity() const { return most_probable(last_.activity, layout_.activities); }

void RecognitionRun::at_minute() {
  last_ = recognizer_->update(sim_.sensors().readings(), sim_.now());
  const std::string truth = truth_.take();
  // The truth, for the score only: the slice in which the human set out on the first activity
  // that only the true agenda has.
  if (diverging_step_ && !score_.divergence_minute && sim_.human().current() >= *diverging_step_)
    score_.divergence_minute = last_.minute - 1.0;
  const std::string guess = activity();
  const std::string hmm_guess = hmm_activity();
  if (!truth.empty()) {
    ++score_.slices;
    if (truth == guess) ++score_.activity_correct;
    if (truth == hmm_guess) ++score_.hmm_activity_correct;
  }
  std::string recognized_agenda;
  double best = -1;
  bool tie = false;
  double true_p = 0;
  for (const recognition::AgendaProbability& a : last_.agendas) {
    if (a.name == scenario_.true_agenda) true_p = a.probability;
    if (a.probability > best + 1e-12) {
      best = a.probability;
      recognized_agenda = a.name;
      tie = false;
    } else if (a.probability > best - 1e-12) {
      tie = true;
    }
  }
  if (tie) recognized_agenda.clear();  // no agenda is the most probable one
  true_is_map_.push_back(!tie && recognized_agenda == scenario_.true_agenda && true_p > 0);

  std::string completions;
  for (const recognition::CompletionEvent& c : last_.completions) {
    ++score_.completions;
    if (!completions.empty()) completions += ';';
    completions += c.activity + "@" + number(c.end_minute);
    if (controller_ != nullptr && scenario_.recognizer.kind == RecognizerConfig::Kind::hmm)
      controller_->report_activity_end(c.activity, c.end_minute);
  }
  csv_ += number(last_.minute) + "," + truth + "," + guess + "," + hmm_guess + "," +
          sim::room_name_at(plan_, sim_.world().position(sim::Agent::human)) + "," + last_.place + "," +
          scenario_.true_agenda + "," + recognized_agenda;
  for (Eigen::Index i = 0; i < last_.activity.size(); ++i) csv_ += "," + number(last_.activity(i));
  for (const recognition::AgendaProbability& a : last_.agendas) csv_ += "," + number(a.probability);
  csv_ += "," + completions + "\n";
  if (controller_ != nullptr && scenario_.recognizer.kind == RecognizerConfig::Kind::hmm)
    controller_->recognizer_minute_done();
}

const std::string& RecognitionRun::live_place() const {
  if (!live_) {
    live_ = std::make_unique<recognition::PlaceTracker>(layout_.sensors, layout_.motion, kLiveConfirmation);
    live_on_.assign(layout_.sensors.size(), false);
  }
  // Reading by reading, exactly as SliceFeatures::next follows the room.
  const std::vector<sim::SensorReading>& readings = sim_.sensors().readings();
  for (; live_cursor_ < readings.size() && readings[live_cursor_].time_ms <= sim_.now(); ++live_cursor_) {
    const auto i = static_cast<std::size_t>(readings[live_cursor_].sensor);
    if (i >= live_on_.size()) continue;
    // A sensor held on until this reading may have confirmed a room before the change: judge
    // that first, so the place depends on the readings and the time, not on when it is asked.
    live_->update(live_on_, readings[live_cursor_].time_ms);
    live_on_[i] = readings[live_cursor_].on;
    live_->update(live_on_, readings[live_cursor_].time_ms);
  }
  live_->update(live_on_, sim_.now());
  return live_->place();
}

std::string RecognitionRun::csv() const { return csv_; }

RecognitionScore RecognitionRun::score() const {
  RecognitionScore s = score_;
  // The first minute of the final stretch in which the true agenda is the most probable.
  std::size_t i = true_is_map_.size();
  while (i > 0 && true_is_map_[i - 1]) --i;
  // Slice i covers the minute [start + i, start + i + 1).
  if (i < true_is_map_.size()) s.identified_minute = static_cast<double>(problem_.human_time) + static_cast<double>(i);
  return s;
}

}  // namespace cohabit::executor
