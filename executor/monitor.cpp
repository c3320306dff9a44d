#include "executor/monitor.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "executor/state_mapping.h"

namespace cohabit::executor {

Monitor::Monitor(const planner::Problem& original, PlanFollower& controller, const RecognitionRun& recognition,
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
      // Agenda a is at this situation if it ends with the remaining actions and its done ones
      // can have ended exactly when the first remaining one began (sit.ht): two agendas that
      // end alike (cook, lunch) are told apart by when they get there.
      const planner::Agenda& agenda = planned.agendas[a];
      const std::vector<std::int32_t>& acts = agenda.actions;
      if (acts.size() < rest.size()) continue;
      const std::size_t done = acts.size() - rest.size();
      if (!std::equal(rest.begin(), rest.end(), acts.begin() + static_cast<std::ptrdiff_t>(done))) continue;
      const std::vector<std::int64_t> starts = planner::action_starts(planned, agenda, done);
      if (!std::binary_search(starts.begin(), starts.end(), std::int64_t{sit.ht})) continue;
      fits.push_back(a);
      prior += agenda.probability;
    }
    for (const std::size_t a : fits)
      if (prior > 0 && index_of[a] < out.size()) out[index_of[a]] += w.probability * planned.agendas[a].probability / prior;
  }
  return out;
}

planner::DurationDistribution Monitor::forecast_durations(const recognition::AgendaForecast& f, planner::Time now,
                                                          bool latest, std::optional<planner::Time>& start) const {
  // The activity under way began `lasted` minutes ago (the recognizer's estimate, whole minutes)
  // and ends r minutes from now with the recognizer's probability left[r]; the planner reads it
  // as a duration from its start, conditioned on her being at it still: at least lasted + 1
  // (D2's decision, as planner::condition_longer_than does).
  const planner::Time lasted =
      std::clamp<planner::Time>(static_cast<planner::Time>(std::lround(std::max(0.0, f.elapsed))), 0, now);
  start = now - lasted;
  planner::DurationDistribution fine;
  for (std::size_t r = 0; r < f.left.size(); ++r) {
    if (f.left[r] <= 0) continue;
    const auto minutes = static_cast<planner::Time>(
        std::min<std::int64_t>(std::int64_t{lasted} + std::max<std::int64_t>(1, static_cast<std::int64_t>(r)), planner::kMaxMinutes));
    if (!fine.empty() && fine.back().minutes == minutes) fine.back().probability += f.left[r];
    else fine.push_back({minutes, f.left[r]});
  }
  if (fine.empty()) fine.push_back({static_cast<planner::Time>(std::min<std::int64_t>(std::int64_t{lasted} + 1, planner::kMaxMinutes)), 1.0});
  planner::DurationDistribution points = planner::median_points(fine, options_.forecast_points);
  // She lingers: the latest point alone (the robot gets out of her way rather than stand in it).
  if (latest) points = {{points.back().minutes, 1.0}};
  return points;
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
  // Robots busy past this moment go on with their actions in the new plan (D6). A busy move has
  // not changed robot-in(v) yet in the plan's terms, whatever the robot's wheels are doing (it
  // drives last): that robot's place is the plan's.
  p->under_way = controller_.under_way();
  if (!p->under_way.empty()) {
    const int robot_in = find_function(original_, controller_.options().mapping.robot_in, 1);
    const planner::Space& space = controller_.search().space();
    const planner::PolicyNode& node =
        controller_.policy().nodes[static_cast<std::size_t>(std::max(0, controller_.deciding_node()))];
    const auto belief = space.belief(node.belief);
    for (const planner::RobotUnderWay& u : p->under_way) {
      const planner::Value who[] = {original_.robots[static_cast<std::size_t>(u.robot)]};
      const planner::SlotId slot = robot_in >= 0 ? original_.slot_of(robot_in, who) : -1;
      if (slot >= 0 && !belief.empty())
        state[static_cast<std::size_t>(slot)] = space.state(space.situation(belief.front().situation).state)[static_cast<std::size_t>(slot)];
    }
    // A decision taken late may find a busy robot's end passed: no plan can start from there.
    if (!p->under_way_error().empty()) return nullptr;
  }
  p->initial_states = {{1.0, std::move(state)}};

  p->agendas.clear();
  const recognition::AgendaRecognizer& agendas = recognition_.recognizer().agendas();
  for (const recognition::AgendaForecast& f : agendas.forecasts(options_.possible)) {
    const planner::Agenda& from = original_.agendas[f.index];
    if (f.done || f.current_step >= from.actions.size()) {
      p->agendas.push_back({from.name, f.probability, {}, std::nullopt, {}, from.human});
      continue;
    }
    std::vector<std::int32_t> rest(from.actions.begin() + static_cast<std::ptrdiff_t>(f.current_step), from.actions.end());
    planner::Agenda a{from.name, f.probability, std::move(rest), now, {}, from.human};
    a.first_durations = forecast_durations(f, now, which == Variants::latest, a.start);
    p->agendas.push_back(std::move(a));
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
    record.under_way.emplace_back(a.start_or(problem->human_time), a.first_durations);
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
