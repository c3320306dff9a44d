#include "executor/episode.h"

#include <algorithm>
#include <chrono>

namespace cohabit::executor {

namespace {

/// The scenario's truth with the options applied.
ScenarioDef apply(const ScenarioDef& scenario, const EpisodeOptions& options) {
  ScenarioDef def = scenario;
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

/// The executed actions' costs, each in the state the planner expected at its node (the most
/// likely situation of the node's belief).
double robot_cost(const PolicyController& controller) {
  double cost = 0;
  for (const Visit& visit : controller.visits()) {
    const planner::PolicyNode& node = visit.policy->nodes[static_cast<std::size_t>(visit.node)];
    if (node.terminal()) continue;
    const planner::Space& space = visit.search->space();
    const planner::Problem& p = space.problem();
    const auto belief = space.belief(node.belief);
    const auto best = std::max_element(belief.begin(), belief.end(),
                                       [](const auto& a, const auto& b) { return a.probability < b.probability; });
    const planner::Situation& sit = space.situation(best->situation);
    cost += std::max(0, p.pool.eval(p.robot_actions[static_cast<std::size_t>(node.action)].cost,
                                    space.state(sit.state), sit.rt, p));
  }
  return cost;
}

}  // namespace

Episode::Episode(const Scenario& scenario, const EpisodeOptions& options)
    : scenario_(scenario), def_(apply(scenario.def, options)), until_(options.until_minutes) {
  if (!until_) until_ = scenario.until_minutes;
  const planner::Problem& problem = scenario.problem;
  const bool use_hmm = def_.recognizer.kind == RecognizerConfig::Kind::hmm;
  if (use_hmm && def_.sensors.empty())
    throw EpisodeError(EpisodeError::Where::scenario,
                       "--recognizer hmm needs sensors, and the scenario has none (add a 'sensors' section)");
  sim::HomeSimDef home;
  try {
    home = make_home_sim_def(problem, scenario.plan, def_);
  } catch (const ScenarioError& e) {
    throw EpisodeError(EpisodeError::Where::agenda, e.what());
  }

  search_ = std::make_unique<planner::Search>(problem, planner::SearchOptions{});
  const auto t0 = std::chrono::steady_clock::now();
  status_ = search_->solve();
  planning_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  policy_ = planner::extract_policy(*search_);

  try {
    sim_ = std::make_unique<sim::HomeSim>(scenario.plan, std::move(home));
    ControllerOptions controller_options;
    controller_options.recognized_activity_ends = use_hmm;
    controller_ = std::make_unique<PolicyController>(*search_, policy_, *sim_, controller_options);
    // The recognizer runs whenever there are sensors: it steers the policy with hmm, and is only
    // scored alongside with the oracle.
    if (!def_.sensors.empty())
      recognition_ = std::make_unique<RecognitionRun>(problem, scenario.plan, def_, *sim_, controller_.get());
    if (use_hmm && def_.recognizer.monitor) {
      monitor_ = std::make_unique<Monitor>(problem, *controller_, *recognition_);
      controller_->set_replanner([m = monitor_.get()](ReplanReason why) { return (*m)(why); });
    }
  } catch (const std::exception& e) {
    throw EpisodeError(EpisodeError::Where::scenario, e.what());
  }
  meter_ = std::make_unique<EpisodeMeter>(problem, scenario.plan);
  limit_ = static_cast<sim::SimTime>(until_.value_or(problem.horizon + 30.0) * 60'000.0);
}

Episode::~Episode() = default;

void Episode::start() {
  if (started_) return;
  started_ = true;
  controller_->start();
}

bool Episode::finished() const { return started_ && (controller_->finished() || sim_->now() >= limit_); }

void Episode::step() {
  if (!started_) start();
  if (finished()) return;
  // Without an explicit end, a replan that moved the horizon (a human running late) moves the
  // end of the run with it.
  if (!until_) limit_ = std::max(limit_, (controller_->search().space().problem().horizon + 30) * kMsPerMinute);
  const sim::SimTime before = sim_->now();
  sim_->run_until(std::min(limit_, sim_->now() + 1000));
  if (recognition_) recognition_->after_step(sim_->now() - before);
  meter_->after_second(*sim_);
}

EpisodeResult Episode::result() {
  EpisodeResult r;
  const planner::Problem& problem = scenario_.problem;
  r.scenario = scenario_.name;
  r.outcome = controller_->outcome();
  r.simulated_minutes = static_cast<double>(sim_->now()) / 60'000.0;
  const std::vector<bool> achieved = meter_->goals(*sim_);
  for (std::size_t i = 0; i < problem.goals.size(); ++i) {
    const planner::Goal& g = problem.goals[i];
    if (achieved[i]) r.success_degree += g.weight;
    r.goals.push_back({g.name, g.weight, achieved[i]});
  }
  r.planned_value = policy_.root().value;
  r.planned_cost = policy_.root().cost;
  r.robot_cost = robot_cost(*controller_);
  r.shared_room_minutes = sim_->shared_room_minutes();
  r.constraint_violation_seconds = meter_->violation_seconds();
  r.violations = meter_->violations();
  r.contacts = sim_->contacts();
  r.battery = sim_->battery();
  r.robot_distance_m = sim_->distance_travelled(sim::Agent::robot);
  r.human_distance_m = sim_->distance_travelled(sim::Agent::human);
  r.planning_seconds = planning_s_;
  r.planning_status = status_;
  r.policy_nodes_visited = controller_->nodes_visited().size();
  r.seed = def_.seed;
  r.noise = def_.noise;
  r.true_agenda = def_.true_agenda;
  r.recognizer = def_.recognizer.kind;
  r.monitor = monitor_ != nullptr;
  if (recognition_) r.recognition = recognition_->score();
  if (monitor_) r.replans = monitor_->history();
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
