#include "executor/episode.h"

#include "planner/explain.h"

#include <algorithm>
#include <chrono>

#include "executor/joint_controller.h"
#include "executor/reactive_controller.h"
#include "sim/motion.h"

namespace cohabit::executor {

namespace {

/// The scenario's truth with the options applied.
ScenarioDef apply(const ScenarioDef& scenario, const EpisodeOptions& options) {
  ScenarioDef def = scenario;
  // The recognizer is trained on days of the scenario's own seed: --seed varies the run, and
  // every run of a scenario at one noise level shares one recognizer (a deployed home's).
  if (!def.training_seed) def.training_seed = def.seed;
  if (options.seed) def.seed = *options.seed;
  if (options.noise) def.noise = *options.noise;
  if (!options.true_agenda.empty()) def.true_agenda = options.true_agenda;
  if (options.sigma) {
    def.durations.kind = *options.sigma > 0 ? sim::DurationModel::Kind::normal : sim::DurationModel::Kind::exact;
    def.durations.relative_sigma = *options.sigma;
  }
  if (options.recognizer) def.recognizer.kind = *options.recognizer;
  if (options.monitor) def.recognizer.monitor = *options.monitor;
  return def;
}

/// What a planner that ignores the human plans for: the same robot, goals and home, no human
/// actions, no interaction constraints (the classical planner a robot has without this paper).
std::unique_ptr<planner::Problem> human_unaware_problem(const planner::Problem& original) {
  auto p = std::make_unique<planner::Problem>(original);
  p->constraints.clear();
  p->constraint = planner::FormulaPool::kTrue;
  p->agendas = {{"nobody", 1.0, {}, std::nullopt, {}}};
  return p;
}

/// The problem of a planner told the truth: the true agenda alone, each of its activities with
/// the duration it will really take (rounded to whole minutes, at least one).
std::unique_ptr<planner::Problem> oracle_problem(const planner::Problem& original, const std::string& true_agenda,
                                                 const std::vector<sim::SimTime>& durations_ms) {
  const auto truth = std::find_if(original.agendas.begin(), original.agendas.end(),
                                  [&](const planner::Agenda& a) { return a.name == true_agenda; });
  if (truth == original.agendas.end())
    throw EpisodeError(EpisodeError::Where::agenda, "the problem has no agenda '" + true_agenda + "'");
  if (truth->actions.size() != durations_ms.size())
    throw EpisodeError(EpisodeError::Where::agenda, "the human's activities do not match agenda '" + true_agenda + "'");
  auto p = std::make_unique<planner::Problem>(original);
  planner::Agenda agenda = *truth;
  agenda.probability = 1.0;
  agenda.first_durations.clear();  // the oracle knows how long each activity lasts
  for (std::size_t i = 0; i < agenda.actions.size(); ++i) {
    const planner::Action& nominal = p->human_actions[static_cast<std::size_t>(agenda.actions[i])];
    const auto minutes = std::max<planner::Time>(1, static_cast<planner::Time>((durations_ms[i] + 30'000) / 60'000));
    if (minutes == nominal.duration && nominal.durations.empty()) continue;
    // Same name and observations, the true duration (one point: the oracle knows it): a step of its own.
    planner::Action step = nominal;
    step.duration = minutes;
    step.durations.clear();
    agenda.actions[i] = static_cast<std::int32_t>(p->human_actions.size());
    p->human_actions.push_back(std::move(step));
  }
  p->agendas = {std::move(agenda)};
  p->horizon = std::max(p->horizon, p->longest_agenda_end());
  return p;
}

}  // namespace

namespace {

/// Solves `problem` (which `owner` keeps alive, or which outlives the plan) into a Plan.
FirstPlan solve_first(std::shared_ptr<const planner::Problem> problem, const planner::SearchOptions& options,
                                 const planner::Termination& budget) {
  FirstPlan plan;
  auto search = std::make_shared<planner::Search>(*problem, options);
  const auto t0 = std::chrono::steady_clock::now();
  plan.status = search->solve(budget);
  if (plan.status == planner::SearchStatus::Budget) {
    plan.budget_text = planner::describe(search->stats().stop_reason, budget);
    plan.stop_reason = search->stats().stop_reason;
  }
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  plan.policy = planner::extract_policy(*search);
  plan.why = planner::explanation_summary(planner::explain(*search, planner::explain_within(budget, plan.seconds, search->stats().peak_bytes)));
  plan.problem = std::move(problem);
  plan.search = std::move(search);
  return plan;
}

}  // namespace

void Episode::plan(const planner::SearchOptions& options, const planner::Termination& budget, FirstPlanCache* cache) {
  // The derived problem (human-unaware, oracle) moves into the plan, which may outlive this
  // episode in a cache; the scenario's own problem outlives the cache (one cache per scenario).
  std::shared_ptr<const planner::Problem> problem =
      derived_ ? std::shared_ptr<const planner::Problem>(std::move(derived_))
               : std::shared_ptr<const planner::Problem>(std::shared_ptr<const planner::Problem>(), planned_);
  std::shared_ptr<const FirstPlan> plan;
  if (cache != nullptr && kind_ != ControllerKind::oracle) {
    char key[160];
    std::snprintf(key, sizeof key, "%s/%d/%llu/%zu/%.17g", std::string(to_string(kind_)).c_str(), options.conformant ? 1 : 0,
                  static_cast<unsigned long long>(budget.max_nodes), budget.max_bytes, budget.max_seconds);
    plan = cache->get(key, [&] { return solve_first(problem, options, budget); });
  } else {
    plan = std::make_shared<const FirstPlan>(solve_first(problem, options, budget));
  }
  cached_problem_ = plan->problem;
  planned_ = plan->problem.get();
  search_ = plan->search;
  status_ = plan->status;
  budget_text_ = plan->budget_text;
  why_ = plan->why;
  budget_stop_ = plan->stop_reason;
  planning_s_ = plan->seconds;
  policy_ = plan->policy;
}

Episode::Episode(const Scenario& scenario, const EpisodeOptions& options)
    : scenario_(scenario),
      kind_(options.controller),
      def_(apply(scenario.def, options)),
      until_(options.until_minutes),
      planned_(&scenario.problem) {
  if (!until_) until_ = scenario.until_minutes;
  if (options.sigma && !(*options.sigma >= 0 && *options.sigma <= sim::kMaxRelativeSigma))
    throw EpisodeError(EpisodeError::Where::scenario, "the duration spread (sigma) must be a number from 0 to " +
                                                          sim::format_number(sim::kMaxRelativeSigma));
  if (until_ && !(*until_ > 0 && *until_ <= kMaxUntilMinutes))
    throw EpisodeError(EpisodeError::Where::scenario, "the run's end must be after 0 and within a week (minutes)");

  const planner::Problem& problem = scenario.problem;
  RecognizerConfig& recognizer = def_.recognizer;
  // Which recognizer steers the robot: the policy controllers that watch the human use the
  // scenario's (or the option's); the others are told the truth (oracle) or listen to nothing.
  if (kind_ == ControllerKind::no_monitor) recognizer.monitor = false;
  if (kind_ == ControllerKind::oracle || kind_ == ControllerKind::human_unaware || kind_ == ControllerKind::reactive)
    recognizer.kind = RecognizerConfig::Kind::oracle;
  const bool use_hmm = recognizer.kind == RecognizerConfig::Kind::hmm;
  if (problem.several_robots() && kind_ == ControllerKind::reactive)
    throw EpisodeError(EpisodeError::Where::scenario,
                       "the reactive controller drives one robot, and the problem has " +
                           std::to_string(problem.robots.size()) +
                           " (use human-aware, no-monitor, conformant, human-unaware or oracle)");
  if (use_hmm && def_.sensors.empty())
    throw EpisodeError(EpisodeError::Where::scenario,
                       "--recognizer hmm needs sensors, and the scenario has none (add a 'sensors' section)");
  sim::HomeSimDef home;
  try {
    home = make_home_sim_def(problem, scenario.plan, def_);
  } catch (const ScenarioError& e) {
    throw EpisodeError(EpisodeError::Where::agenda, e.what());
  }

  try {
    sim_ = std::make_unique<sim::HomeSim>(scenario.plan, std::move(home));
    ControllerOptions controller_options;
    controller_options.recognized_activity_ends = use_hmm;
    // The controllers that watch the human keep the constraints when her timing drifts; the
    // no-monitor one is the first policy alone, as planned.
    controller_options.guard = kind_ == ControllerKind::human_aware || kind_ == ControllerKind::conformant ||
                               kind_ == ControllerKind::oracle;
    planner::SearchOptions search_options;
    switch (kind_) {
      case ControllerKind::human_aware:
      case ControllerKind::no_monitor: break;
      case ControllerKind::conformant:
        search_options.conformant = true;
        controller_options.observe = false;
        break;
      case ControllerKind::human_unaware:
        derived_ = human_unaware_problem(problem);
        controller_options.observe = false;
        break;
      case ControllerKind::oracle:
        derived_ = oracle_problem(problem, def_.true_agenda, sim_->human().true_durations());
        break;
      case ControllerKind::reactive: break;
    }
    if (derived_) planned_ = derived_.get();  // plan() takes it over
    ActivityEndListener* listener = nullptr;  // where the recognizer's activity ends go
    if (problem.several_robots()) {
      // Several robots (D6): the joint policy (JointController), replanned where every robot is idle.
      plan(search_options, options.budget, options.plan_cache);
      auto joint = std::make_unique<JointController>(*search_, policy_, *sim_, controller_options);
      listener = joint.get();
      joint_controller_ = joint.get();
      controller_ = std::move(joint);
    } else if (kind_ == ControllerKind::reactive) {
      controller_ = std::make_unique<ReactiveController>(problem, *sim_, controller_options.mapping,
                                                         controller_options.binding);
    } else {
      plan(search_options, options.budget, options.plan_cache);
      auto policy_controller = std::make_unique<PolicyController>(*search_, policy_, *sim_, controller_options);
      policy_controller_ = policy_controller.get();
      listener = policy_controller_;
      controller_ = std::move(policy_controller);
    }
    // The recognizer runs whenever there are sensors: it steers the policy with hmm, and is only
    // scored alongside otherwise.
    if (!def_.sensors.empty())
      recognition_ =
          std::make_unique<RecognitionRun>(problem, scenario.plan, def_, *sim_, listener, options.training_cache);
    if (joint_controller_ != nullptr && controller_options.guard) {
      sim::HomeSim* home = sim_.get();
      const RecognitionRun* r = recognition_.get();
      // As with one robot: the truth for the oracle, else the recognizer's live place (none
      // without sensors: nothing to guard with).
      if (kind_ == ControllerKind::oracle)
        joint_controller_->set_human_place(
            [home] { return sim::room_name_at(home->plan(), home->world().position(sim::Agent::human)); });
      else if (r != nullptr)
        joint_controller_->set_human_place([r] { return r->live_place(); });
    }
    if (policy_controller_ != nullptr && kind_ == ControllerKind::oracle) {
      sim::HomeSim* home = sim_.get();
      policy_controller_->set_human_place(
          [home] { return sim::room_name_at(home->plan(), home->world().position(sim::Agent::human)); });
    } else if (policy_controller_ != nullptr && recognition_) {
      const RecognitionRun* r = recognition_.get();
      policy_controller_->set_human_place([r] { return r->live_place(); });
    }
    const bool watches = kind_ == ControllerKind::human_aware || kind_ == ControllerKind::conformant;
    PlanFollower* follower = policy_controller_ != nullptr ? static_cast<PlanFollower*>(policy_controller_)
                                                            : static_cast<PlanFollower*>(joint_controller_);
    if (follower == nullptr) {
      // No monitor: the reactive controller plans nothing.
    } else if (watches && use_hmm && recognizer.monitor) {
      // Several robots are replanned at every decision, the busy ones under way (JointController).
      MonitorOptions monitor_options;
      monitor_options.conformant = search_options.conformant;
      monitor_ = std::make_unique<Monitor>(problem, *follower, *recognition_, monitor_options);
      Replanner replanner = [m = monitor_.get()](ReplanReason why) { return (*m)(why); };
      if (policy_controller_ != nullptr) policy_controller_->set_replanner(std::move(replanner));
      else joint_controller_->set_replanner(std::move(replanner));
    } else if (kind_ == ControllerKind::oracle && policy_controller_ != nullptr) {
      // Told the truth, it never replans; where the home's timing still differs from the
      // planner's whole minutes, it goes on along the most probable edge instead of stopping.
      policy_controller_->set_replanner([](ReplanReason) { return std::optional<PlanToFollow>(); });
    }
  } catch (const EpisodeError&) {
    throw;
  } catch (const std::exception& e) {
    throw EpisodeError(EpisodeError::Where::scenario, e.what());
  }
  meter_ = std::make_unique<EpisodeMeter>(problem, scenario.plan);
  // Without an end the run stops 30 minutes after the horizon, and within a week whatever the
  // horizon, so the limit always converts to the millisecond clock exactly.
  limit_ = static_cast<sim::SimTime>(
      std::min(until_.value_or(static_cast<double>(problem.horizon) + 30.0), kMaxUntilMinutes) * 60'000.0);
}
Episode::~Episode() = default;

void Episode::start() {
  if (started_) return;
  started_ = true;
  controller_->start();
}

bool Episode::finished() const {
  // The human's morning is measured to its end even when the robot is done sooner: a robot that
  // parks in her room at minute 14 shares the rest of it with her.
  return started_ && (sim_->now() >= limit_ || (controller_->finished() && sim_->human().done()));
}

void Episode::step() {
  if (!started_) start();
  if (finished()) return;
  // Without an explicit end, a replan that moved the horizon (a human running late) moves the
  // end of the run with it.
  const PlanFollower* follower = policy_controller_ != nullptr ? static_cast<const PlanFollower*>(policy_controller_)
                                                                : static_cast<const PlanFollower*>(joint_controller_);
  if (!until_ && follower != nullptr)
    limit_ = std::max(limit_, (follower->search().space().problem().horizon + 30) * kMsPerMinute);
  const sim::SimTime before = sim_->now();
  sim_->run_until(std::min(limit_, sim_->now() + 1000));
  if (recognition_) recognition_->after_step(sim_->now() - before);
  meter_->after_second(*sim_);
}

EpisodeResult Episode::result() {
  EpisodeResult r;
  const planner::Problem& problem = scenario_.problem;
  r.scenario = scenario_.name;
  r.controller = kind_;
  r.outcome = controller_->outcome();
  r.simulated_minutes = static_cast<double>(sim_->now()) / 60'000.0;
  r.clock_minutes = scenario_.clock_minutes;
  const std::vector<bool> achieved = meter_->goals(*sim_);
  for (std::size_t i = 0; i < problem.goals.size(); ++i) {
    const planner::Goal& g = problem.goals[i];
    if (achieved[i]) r.success_degree += g.weight;
    r.goals.push_back({g.name, g.weight, achieved[i]});
  }
  if (!policy_.nodes.empty()) {
    r.planned_value = policy_.root().value;
    r.planned_cost = policy_.root().cost;
  }
  r.robot_cost = controller_->robot_cost();
  r.shared_room_minutes = sim_->shared_room_minutes();
  r.constraint_violation_seconds = meter_->violation_seconds();
  r.violations = meter_->violations();
  r.contacts = sim_->contacts();
  r.battery = sim_->battery();
  // With several robots: the metres all of them drove (battery stays the first robot's).
  for (std::size_t k = 0; k < sim_->robot_count(); ++k)
    r.robot_distance_m += sim_->distance_travelled(sim::Agent::robot_number(k));
  r.human_distance_m = sim_->distance_travelled(sim::Agent::human);
  r.planning_seconds = planning_s_;
  r.planning_status = status_;
  r.planning_budget = budget_text_;
  r.planning_why = why_;
  r.planning_stop = budget_stop_;
  r.policy_nodes_visited = controller_->decisions();
  r.replan_count = policy_controller_ != nullptr ? policy_controller_->replans()
                   : joint_controller_ != nullptr ? joint_controller_->replans()
                                                  : 0;
  r.seed = def_.seed;
  r.noise = def_.noise;
  r.true_agenda = def_.true_agenda;
  r.recognizer = def_.recognizer.kind;
  r.monitor = monitor_ != nullptr;
  if (recognition_) r.recognition = recognition_->score();
  if (monitor_) r.replans = monitor_->history();
  r.faults = fault_outcomes(*sim_);
  if (policy_controller_ != nullptr) r.retreat = policy_controller_->retreat();
  if (joint_controller_ != nullptr) r.retreat = joint_controller_->retreat();
  return r;
}

EpisodeResult run_episode(const Scenario& scenario, const EpisodeOptions& options, EpisodeObserver* observer) {
  Episode episode(scenario, options);
  episode.start();
  bool go_on = observer == nullptr || observer->on_step(episode);
  while (go_on && !episode.finished()) {
    episode.step();
    go_on = observer == nullptr || observer->on_step(episode);
  }
  return episode.result();
}

}  // namespace cohabit::executor
