#include "executor/monitor.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "executor/state_mapping.h"

namespace cohabit::executor {

Monitor::Monitor(const planner::Problem& original, PolicyController& controller, const RecognitionRun& recognition,
                 MonitorOptions options)
    : original_(original), controller_(controller), recognition_(recognition), options_(options) {
  for (const planner::Agenda& a : original.agendas) planned_with_.push_back(a.probability);
}

std::vector<double> believed_agendas(const planner::Search& search, const planner::Policy& policy, std::int32_t node,
                                     const planner::Problem& library) {
  std::vector<double> out(library.agendas.size(), 0.0);
  if (node < 0 || static_cast<std::size_t>(node) >= policy.nodes.size()) return out;
  const planner::Space& space = search.space();
  const planner::Problem& planned = space.problem();
  // A planned agenda's library index: its name up to the monitor's '@' variant suffix.
  std::vector<std::size_t> index_of;
  for (const planner::Agenda& a : planned.agendas) {
    const std::string base = a.name.substr(0, a.name.find('@'));
    const auto it = std::find_if(library.agendas.begin(), library.agendas.end(),
                                 [&](const planner::Agenda& l) { return l.name == base; });
    index_of.push_back(static_cast<std::size_t>(it - library.agendas.begin()));
  }
  for (const planner::Weighted& w : space.belief(policy.nodes[static_cast<std::size_t>(node)].belief)) {
    const planner::Situation sit = space.situation(w.situation);
    const std::vector<std::int32_t> rest = space.remaining(sit.rest);
    double prior = 0;
    std::vector<std::size_t> fits;
    for (std::size_t a = 0; a < planned.agendas.size(); ++a) {
      // Agenda a is at this situation if it ends with the remaining actions and, durations
      // being fixed, its done ones end exactly when the first remaining one began (sit.ht):
      // two agendas that end alike (cook, lunch) are told apart by when they get there.
      const planner::Agenda& agenda = planned.agendas[a];
      const std::vector<std::int32_t>& acts = agenda.actions;
      if (acts.size() < rest.size()) continue;
      const std::size_t done = acts.size() - rest.size();
      if (!std::equal(rest.begin(), rest.end(), acts.begin() + static_cast<std::ptrdiff_t>(done))) continue;
      planner::Time t = agenda.start_or(planned.human_time);
      for (std::size_t k = 0; k < done; ++k) t += planned.human_actions[static_cast<std::size_t>(acts[k])].duration;
      if (t != sit.ht) continue;
      fits.push_back(a);
      prior += agenda.probability;
    }
    for (const std::size_t a : fits)
      if (prior > 0 && index_of[a] < out.size()) out[index_of[a]] += w.probability * planned.agendas[a].probability / prior;
  }
  return out;
}

std::unique_ptr<planner::Problem> Monitor::problem_now(HumanPlace place, Variants which) const {
  const planner::Time now = controller_.planner_now();
  if (now >= original_.horizon) return nullptr;
  auto p = std::make_unique<planner::Problem>(original_);
  p->robot_time = now;
  p->human_time = now;

  std::vector<planner::Value> state = controller_.mapped_state();
  // The human's room is the recognizer's (or the plan's expectation), never the simulator's:
  // mapped_state() read it from the world, so it is overwritten either way.
  const int human_in = find_function(original_, controller_.options().mapping.human_in, 0);
  if (human_in >= 0) {
    const auto slot = static_cast<std::size_t>(original_.functions[static_cast<std::size_t>(human_in)].first_slot);
    const planner::Space& space = controller_.search().space();
    const planner::PolicyNode& node = controller_.policy().nodes[static_cast<std::size_t>(std::max(0, controller_.node()))];
    const auto belief = space.belief(node.belief);
    if (!belief.empty()) state[slot] = space.state(space.situation(belief.front().situation).state)[slot];
    if (place == HumanPlace::recognized) set_object(original_, human_in, recognition_.live_place(), state);
  }
  p->initial_states = {{1.0, std::move(state)}};

  p->agendas.clear();
  const recognition::AgendaRecognizer& agendas = recognition_.recognizer().agendas();
  for (const recognition::AgendaForecast& f : agendas.forecasts(options_.possible)) {
    const planner::Agenda& from = original_.agendas[f.index];
    if (f.done || f.current_step >= from.actions.size()) {
      p->agendas.push_back({from.name, f.probability, {}, std::nullopt, {}});
      continue;
    }
    std::vector<std::int32_t> rest(from.actions.begin() + static_cast<std::ptrdiff_t>(f.current_step), from.actions.end());
    const planner::Time d = original_.human_actions[static_cast<std::size_t>(rest.front())].duration;
    // How long the activity under way still lasts is uncertain, and a planner action has one
    // duration: so the agenda goes in as variants whose current activity began at different
    // times (remaining = expected - spread, expected, expected + spread), and the policy
    // branches on when its end is observed.
    const double expected = f.remaining.empty() ? 1.0 : std::max(1.0, f.remaining.front().end);
    const double spread = options_.duration_spread * static_cast<double>(d);
    struct Variant {
      double remaining;
      double weight;
      const char* suffix;
    };
    const Variant variants[] = {{expected - spread, 0.25, " (early)"}, {expected, 0.5, ""}, {expected + spread, 0.25, " (late)"}};
    std::vector<std::pair<planner::Time, double>> starts;  // distinct start times and their weights
    for (const Variant& v : variants) {
      if (spread < 1.0 && v.suffix[0] != '\0') continue;
      const auto remaining = std::clamp<planner::Time>(static_cast<planner::Time>(std::lround(v.remaining)), 1, d);
      const planner::Time start = now - (d - remaining);
      const auto same = std::find_if(starts.begin(), starts.end(), [&](const auto& s) { return s.first == start; });
      if (same != starts.end()) same->second += v.weight;
      else starts.emplace_back(start, v.weight);
    }
    if (which == Variants::latest && starts.size() > 1) {
      const auto latest = std::max_element(starts.begin(), starts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      starts = {*latest};
    }
    double total = 0;
    for (const auto& s : starts) total += s.second;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      planner::Agenda a{from.name, f.probability * starts[i].second / total, rest, starts[i].first, {}};
      if (starts.size() > 1) a.name += "@" + std::to_string(starts[i].first);
      p->agendas.push_back(std::move(a));
    }
  }
  if (p->agendas.empty()) return nullptr;
  // A human running late pushes the end of the morning: the robot may act until the agendas
  // are forecast to end, not only until the original horizon (the problem may require them
  // completed, and would otherwise be unsolvable).
  p->horizon = std::max(original_.horizon, p->longest_agenda_end());
  return p;
}

void Monitor::release_superseded() {
  // The controller follows one plan at a time and keeps no pointer into the ones it left (its
  // visits are numbers), so every plan of ours but the current one can go: a replan's search of
  // 15 agenda variants holds some 200 MB, and a noisy run replans twenty times.
  for (std::size_t i = 0; i < searches_.size(); ++i)
    if (searches_[i] && searches_[i].get() != &controller_.search()) {
      policies_[i].reset();
      searches_[i].reset();
      problems_[i].reset();
    }
}

std::optional<PlanToFollow> Monitor::operator()(ReplanReason why) {
  const std::vector<recognition::AgendaProbability> now = recognition_.recognizer().agendas().posterior_agendas();
  // How far the recognizer has moved from what the plan was made with, and from what the policy
  // itself has come to believe by branching on what it observed since (the paper's robot
  // branches on RELAX instead of replanning on the belief the same observation moved): a
  // replan is needed only when the recognizer is far from both.
  const std::vector<double> believed =
      believed_agendas(controller_.search(), controller_.policy(), controller_.deciding_node(), original_);
  double from_plan = 0;
  double from_policy = 0;
  for (std::size_t i = 0; i < now.size() && i < planned_with_.size(); ++i) {
    from_plan += std::abs(now[i].probability - planned_with_[i]);
    from_policy += std::abs(now[i].probability - believed[i]);
  }
  const double distance = std::min(from_plan, from_policy) / 2;
  if (why == ReplanReason::decision && distance < options_.change) return std::nullopt;
  // Waiting for a plan: asked every minute, it plans again only when the recognizer's belief
  // has moved a little, or every ten minutes (a plan may become possible as time passes).
  const double minute = static_cast<double>(controller_.planner_now());
  if (why == ReplanReason::no_plan && distance < options_.change / 5 && !history_.empty() &&
      minute - history_.back().minute < 10)
    return std::nullopt;
  auto problem = problem_now(HumanPlace::recognized);
  if (!problem) return std::nullopt;
  release_superseded();

  ReplanRecord record;
  record.minute = static_cast<double>(controller_.planner_now());
  record.reason = why;
  for (const planner::Agenda& a : problem->agendas) {
    const auto in_library = std::find_if(original_.agendas.begin(), original_.agendas.end(),
                                         [&](const planner::Agenda& o) { return o.name == a.name.substr(0, a.name.find('@')); });
    record.agendas.push_back({a.name, static_cast<std::size_t>(in_library - original_.agendas.begin()), a.probability});
  }
  planner::SearchOptions options;
  options.conformant = options_.conformant;
  const auto t0 = std::chrono::steady_clock::now();
  struct Attempt {
    std::unique_ptr<planner::Search> search;
    std::unique_ptr<planner::Policy> policy;
    [[nodiscard]] bool useless() const {
      return policy->nodes.size() <= 1 && (policy->nodes.empty() || policy->root().value <= planner::kValueEps);
    }
  };
  const auto attempt = [&](const planner::Problem& p) {
    Attempt a{std::make_unique<planner::Search>(p, options), nullptr};
    a.search->solve(options_.budget);
    a.policy = std::make_unique<planner::Policy>(planner::extract_policy(*a.search));
    return a;
  };
  Attempt best = attempt(*problem);
  // A recognized room that puts the human where the constraints forbid (next to the robot) is
  // more likely a false alarm than a fact: then the plan's own expectation of the room is used.
  if (best.useless())
    if (auto expected = problem_now(HumanPlace::expected)) {
      best = attempt(*expected);
      record.expected_place = true;
      problem = std::move(expected);
    }
  if (best.useless())
    if (auto lingering = problem_now(HumanPlace::recognized, Variants::latest)) {
      Attempt retry = attempt(*lingering);
      if (!retry.useless()) {
        record.latest_only = true;
        record.expected_place = false;
        problem = std::move(lingering);
        best = std::move(retry);
      }
    }
  auto search = std::move(best.search);
  auto policy = std::move(best.policy);
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record.value = policy->nodes.empty() ? 0.0 : policy->root().value;
  record.cost = policy->nodes.empty() ? 0.0 : policy->root().cost;
  // A plan that can only fail is not worth switching to: at a decision point the current one
  // goes on, at an unexpected observation the controller follows its most probable edge.
  record.adopted = record.value > planner::kValueEps;
  history_.push_back(record);
  for (std::size_t i = 0; i < now.size() && i < planned_with_.size(); ++i) planned_with_[i] = now[i].probability;
  if (!record.adopted) return std::nullopt;
  PlanToFollow plan{search.get(), policy.get()};
  problems_.push_back(std::move(problem));
  searches_.push_back(std::move(search));
  policies_.push_back(std::move(policy));
  return plan;
}

}  // namespace cohabit::executor
