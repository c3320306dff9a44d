#include "executor/recognizer_training.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "sim/home_sim.h"
#include "sim/rng.h"

namespace cohabit::executor {

void SliceTruth::note(const sim::Human& human, sim::SimTime ms) {
  const std::string name = human.done() ? std::string() : human.agenda()[human.current()].name;
  const auto it = std::find_if(time_.begin(), time_.end(), [&](const auto& e) { return e.first == name; });
  if (it == time_.end()) time_.emplace_back(name, ms);
  else it->second += ms;
}

std::string SliceTruth::take() {
  std::string best;
  sim::SimTime most = -1;
  for (const auto& [name, ms] : time_)
    if (ms > most) {  // ties: the earlier activity
      most = ms;
      best = name;
    }
  time_.clear();
  return best;
}

std::vector<std::vector<std::size_t>> sensed_alike(const RecognizerLayout& layout, const ScenarioDef& scenario) {
  std::map<std::tuple<std::string, std::string, bool>, std::vector<std::size_t>> by_signature;
  for (std::size_t i = 0; i < layout.activities.size(); ++i) {
    const auto it = scenario.places.find(layout.activities[i]);
    if (it == scenario.places.end()) continue;
    const ActivityPlace& p = it->second;
    by_signature[{p.place, p.appliance, p.drink_request}].push_back(i);
  }
  std::vector<std::vector<std::size_t>> groups;
  for (auto& [signature, members] : by_signature)
    if (members.size() > 1) groups.push_back(std::move(members));
  std::sort(groups.begin(), groups.end());
  return groups;
}

TrainingDays simulate_training_days(const planner::Problem& problem, const sim::FloorPlan& plan,
                                    const ScenarioDef& scenario, const RecognizerLayout& layout) {
  constexpr sim::SimTime kSlice = 60'000;
  constexpr sim::SimTime kStep = 1'000;  // how finely the label's truth is sampled
  TrainingDays out;
  for (const planner::Agenda& agenda : problem.agendas) {
    for (int day = 0; day < scenario.recognizer.training_days; ++day) {
      ScenarioDef training = scenario;
      training.true_agenda = agenda.name;
      training.faults.clear();  // the training mornings are the home as it was, before any fault
      training.durations.kind = sim::DurationModel::Kind::normal;
      training.durations.relative_sigma = scenario.recognizer.training_sigma;
      training.seed = sim::stream_seed(scenario.training_seed.value_or(scenario.seed),
                                       "training/" + agenda.name + "/" + std::to_string(day));
      sim::HomeSim sim(plan, make_home_sim_def(problem, plan, training));
      sim.start();
      SliceFeatures extract(layout);
      std::vector<int> day_labels;
      std::vector<Eigen::RowVectorXd> rows;
      // Minute by minute until the agenda is over (with a generous cap for a stuck human).
      const sim::SimTime cap = (problem.longest_agenda_end() * 3 + 60) * kSlice;
      SliceTruth truth;
      for (sim::SimTime t = kSlice; t <= cap && !sim.human().done(); t += kSlice) {
        for (sim::SimTime s = t - kSlice + kStep; s <= t; s += kStep) {
          sim.run_until(s);
          truth.note(sim.human(), kStep);
        }
        const Eigen::RowVectorXd x = extract.next(sim.sensors().readings(), t);
        const std::string name = truth.take();
        if (name.empty()) break;
        const auto it = std::find(layout.activities.begin(), layout.activities.end(), name);
        if (it == layout.activities.end()) continue;
        day_labels.push_back(static_cast<int>(it - layout.activities.begin()));
        rows.push_back(x);
      }
      if (rows.empty()) continue;
      recognition::FeatureMatrix m(static_cast<Eigen::Index>(rows.size()), rows.front().size());
      for (std::size_t i = 0; i < rows.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = rows[i];
      out.slices += rows.size();
      out.labels.push_back(std::move(day_labels));
      out.features.push_back(std::move(m));
    }
  }
  return out;
}

recognition::BernoulliHmm train_activity_hmm(const planner::Problem& problem, const sim::FloorPlan& plan,
                                             const ScenarioDef& scenario, const RecognizerLayout& layout,
                                             TrainingReport* report) {
  const TrainingDays days = simulate_training_days(problem, plan, scenario, layout);
  const std::vector<std::vector<int>>& labels = days.labels;
  const std::vector<recognition::FeatureMatrix>& features = days.features;
  const std::size_t slices = days.slices;
  const std::size_t n = layout.activities.size();
  const auto d = static_cast<std::size_t>(features.empty() ? 0 : features.front().cols());
  recognition::BernoulliCounts counts(n, d);
  for (std::size_t i = 0; i < labels.size(); ++i)
    counts += recognition::count_sequence({&labels[i], 0, labels[i].size(), &features[i]}, n);
  // Parameter tying: activities the home senses alike share one emission model, pooled from all
  // their slices. Learned apart, the sampling noise of a few training days makes their
  // likelihoods differ by a few per cent a slice, which compounds over an hour into a confident
  // and wrong choice between agendas that differ only in such an activity (the test run's relax
  // and watch-film); tied, only durations and order tell them apart, as they should.
  for (const std::vector<std::size_t>& group : sensed_alike(layout, scenario)) {
    Eigen::RowVectorXd ones = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(d));
    double steps = 0;
    for (const std::size_t i : group) {
      ones += counts.ones.row(static_cast<Eigen::Index>(i));
      steps += counts.steps(static_cast<Eigen::Index>(i));
    }
    for (const std::size_t i : group) {
      counts.ones.row(static_cast<Eigen::Index>(i)) = ones;
      counts.steps(static_cast<Eigen::Index>(i)) = steps;
    }
  }
  if (report) *report = {labels.size(), slices};
  return recognition::estimate_from_counts(counts);
}

std::string training_key(const ScenarioDef& scenario) {
  char key[80];
  std::snprintf(key, sizeof key, "%llu/%.17g",
                static_cast<unsigned long long>(scenario.training_seed.value_or(scenario.seed)), scenario.noise);
  return key;
}

}  // namespace cohabit::executor
