#include "executor/scenario_setup.h"

#include <cmath>

#include "sim/motion.h"

namespace cohabit::executor {

std::string_view to_string(RecognizerConfig::Kind kind) noexcept {
  return kind == RecognizerConfig::Kind::hmm ? "hmm" : "oracle";
}

namespace {

/// The value of slot `name` in `state`, if the problem has it.
const planner::Value* slot_value(const planner::Problem& p, const std::vector<planner::Value>& state,
                                 const std::string& name) {
  for (std::size_t i = 0; i < p.slots.size(); ++i)
    if (p.slots[i].name == name) return &state[i];
  return nullptr;
}

/// Where the object initial state variable `var` names stands: the dock object is robot
/// `robot`'s bay at the dock (sim::dock_bay), a room its interior point; nullopt when the problem
/// has no such variable.
std::optional<sim::Vec2> place_of(const planner::Problem& problem, const sim::FloorPlan& plan, const StateMapping& mapping,
                                  const std::vector<planner::Value>& s0, const std::string& var, std::size_t robot) {
  const planner::Value* v = slot_value(problem, s0, var);
  if (!v) return std::nullopt;
  const std::string& name = problem.objects[static_cast<std::size_t>(*v)];
  if (name == mapping.dock_object && plan.dock) {
    if (const std::optional<sim::Vec2> bay = sim::dock_bay(plan, robot)) return *bay;
    throw ScenarioError("the dock's room has no space for a bay for robot " +
                        problem.objects[static_cast<std::size_t>(problem.robots.at(robot))] + ", " +
                        sim::format_number(sim::kDockBaySpacing * static_cast<double>(robot)) +
                        " m beside the dock (the initial value of " + var + ")");
  }
  const auto spot = sim::resolve_place(plan, name);
  if (!spot) throw ScenarioError("the home has no room '" + name + "' (the initial value of " + var + ")");
  return spot->at;
}

}  // namespace

std::vector<std::optional<sim::Vec2>> robot_starts(const planner::Problem& problem, const sim::FloorPlan& plan,
                                                   const StateMapping& mapping) {
  const std::vector<planner::Value>& s0 = problem.initial_states.front().values;
  if (!problem.several_robots()) return {place_of(problem, plan, mapping, s0, mapping.robot_in, 0)};
  std::vector<std::optional<sim::Vec2>> out;
  for (std::size_t k = 0; k < problem.robots.size(); ++k) {
    const std::string& name = problem.objects[static_cast<std::size_t>(problem.robots[k])];
    out.push_back(place_of(problem, plan, mapping, s0, mapping.robot_in + "(" + name + ")", k));
    const sim::Vec2 here = out.back().value_or(sim::default_world_def(plan).robot.start);
    for (std::size_t j = 0; j < k; ++j) {
      const sim::Vec2 there = out[j].value_or(sim::default_world_def(plan).robot.start);
      if (sim::distance(here, there) < 2 * sim::WorldDef{}.robot.radius)
        throw ScenarioError("robots " + problem.objects[static_cast<std::size_t>(problem.robots[j])] + " and " + name +
                            " start at the same place: a room holds one robot at the start, the dock one per bay");
    }
  }
  return out;
}

sim::HomeSimDef make_home_sim_def(const planner::Problem& problem, const sim::FloorPlan& plan,
                                  const ScenarioDef& scenario) {
  sim::HomeSimDef def;
  def.seed = scenario.seed;
  def.durations = scenario.durations;
  if (!(scenario.noise >= 0.0 && scenario.noise <= sim::kMaxNoise))
    throw ScenarioError("the sensor noise must be a number from 0 to " + sim::format_number(sim::kMaxNoise) + ", got " +
                        sim::format_number(scenario.noise));
  if (scenario.durations.kind == sim::DurationModel::Kind::normal &&
      !(scenario.durations.relative_sigma >= 0.0 && scenario.durations.relative_sigma <= sim::kMaxRelativeSigma))
    throw ScenarioError("the duration spread (sigma) must be a number from 0 to " +
                        sim::format_number(sim::kMaxRelativeSigma) + ", got " +
                        sim::format_number(scenario.durations.relative_sigma));
  if (const auto errors = sim::validate_sensors(plan, scenario.sensors); !errors.empty())
    throw ScenarioError(errors.front().message);
  if (const auto errors = sim::validate_faults(plan, scenario.sensors, scenario.faults); !errors.empty())
    throw ScenarioError(errors.front().message);
  def.noise = scenario.noise;
  def.sensors = scenario.sensors;
  def.faults = scenario.faults;

  const planner::Agenda* agenda = nullptr;
  for (const planner::Agenda& a : problem.agendas)
    if (a.name == scenario.true_agenda) agenda = &a;
  if (!agenda) throw ScenarioError("the problem has no agenda '" + scenario.true_agenda + "'");
  for (const std::int32_t i : agenda->actions) {
    const planner::Action& h = problem.human_actions[static_cast<std::size_t>(i)];
    const auto it = scenario.places.find(h.name);
    if (it == scenario.places.end())
      throw ScenarioError("no place for the human action '" + h.name + "' (add it under human: activities:)");
    if (!sim::resolve_place(plan, it->second.place))
      throw ScenarioError("the home has no room or item '" + it->second.place + "' (for '" + h.name + "')");
    sim::Activity act;
    act.name = h.name;
    act.place = it->second.place;
    act.duration = static_cast<sim::SimTime>(h.duration) * 60'000;
    // An uncertain duration is lived as one of its points, drawn per run (the longest is what
    // act.duration says, for whatever bounds the run).
    for (const planner::DurationPoint& dp : h.durations)
      act.choices.emplace_back(static_cast<sim::SimTime>(dp.minutes) * 60'000, dp.probability);
    act.dirt = it->second.dirt;
    act.drink_request = it->second.drink_request;
    act.appliance = it->second.appliance;
    act.observable = !h.observations.empty();
    act.walk_within_duration = true;  // the planner's durations include getting there
    def.agenda.push_back(act);
  }

  // The start of the world: the inverse of the state mapping, on the first initial state.
  const std::vector<planner::Value>& s0 = problem.initial_states.front().values;
  sim::WorldDef world = sim::default_world_def(plan);
  const std::vector<std::optional<sim::Vec2>> starts = robot_starts(problem, plan, scenario.mapping);
  if (problem.several_robots()) {
    // One body per declared robot (D6), named as the problem names it.
    for (std::size_t k = 0; k < starts.size(); ++k) {
      sim::AgentDef body = world.robot;
      if (starts[k]) body.start = *starts[k];
      if (k == 0) world.robot = body;
      else world.more_robots.push_back(body);
      def.robot_names.push_back(problem.objects[static_cast<std::size_t>(problem.robots[k])]);
    }
  } else if (starts.front()) {
    world.robot.start = *starts.front();
  }
  if (auto p = place_of(problem, plan, scenario.mapping, s0, scenario.mapping.human_in, 0)) world.human.start = *p;
  def.world = world;

  sim::HomeState state = sim::HomeState::for_plan(plan);
  for (const sim::Room& r : plan.rooms)
    if (const planner::Value* v = slot_value(problem, s0, scenario.mapping.dirt + "(" + r.name + ")"))
      state.dirt[r.name] = static_cast<double>(*v);
  def.initial_state = state;
  return def;
}

}  // namespace cohabit::executor
