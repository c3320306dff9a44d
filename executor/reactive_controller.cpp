#include "executor/reactive_controller.h"

#include <algorithm>
#include <cmath>

#include "sim/motion.h"
#include "sim/navigation.h"

namespace cohabit::executor {

namespace {
constexpr const char* kWho = "controller";
constexpr sim::SimTime kTickMs = 1000;        // how often it looks
constexpr sim::SimTime kIdleWaitMs = 60'000;  // one wait when there is nothing to do
constexpr const char* kDock = "dock";
constexpr double kLowBattery = 0.25;   // head for the dock below this
constexpr double kFullBattery = 0.95;  // and charge up to this
}  // namespace

ReactiveController::ReactiveController(const planner::Problem& problem, sim::HomeSim& sim, StateMapping mapping,
                                       CommandBinding binding)
    : problem_(problem), sim_(sim), mapping_(std::move(mapping)) {
  for (const RobotCommand& c : binding.bind_all(problem)) {
    if (c.kind == CommandKind::clean && !clean_.count(c.argument)) {
      clean_.emplace(c.argument, c);
      round_.push_back(c.argument);
    }
    // A move action's cost depends on where it goes, not where it comes from, in the shipped
    // domains; the first action into a room stands for every way in.
    if (c.kind == CommandKind::go_to && !move_.count(c.argument)) move_.emplace(c.argument, c);
  }
  const std::vector<sim::SensorDef>& defs = sim_.sensors().defs();
  for (std::size_t i = 0; i < defs.size(); ++i)
    if (defs[i].kind == sim::SensorKind::motion) sensors_[defs[i].target].push_back(static_cast<int>(i));
  end_ms_ = static_cast<sim::SimTime>(problem.horizon) * 60'000;
}

void ReactiveController::start() {
  if (started_) return;
  started_ = true;
  sim_.start();
  last_room_ = robot_room();
  if (last_room_ == kDock && sim_.plan().dock) last_room_ = sim_.plan().dock->room;
  tick();
}

bool ReactiveController::occupied(const std::string& room) const {
  const auto it = sensors_.find(room);
  if (it == sensors_.end()) return false;
  return std::any_of(it->second.begin(), it->second.end(), [&](int k) { return sim_.sensors().reported(k); });
}

double ReactiveController::dirt(const std::string& room) const {
  const auto it = sim_.state().dirt.find(room);
  return it == sim_.state().dirt.end() ? 0.0 : it->second;
}

std::string ReactiveController::robot_room() const {
  const sim::Vec2 at = sim_.world().position(sim::Agent::robot);
  if (sim_.plan().dock && sim::distance(at, sim_.plan().dock->position) < mapping_.dock_radius_m) return kDock;
  return sim::room_name_at(sim_.plan(), at);
}

void ReactiveController::charge(const RobotCommand* command) {
  if (command == nullptr) return;
  const std::vector<planner::Value> state =
      planner_state(problem_, sim_, mapping_, problem_.initial_states.front().values);
  const planner::Action& a = problem_.robot_actions[static_cast<std::size_t>(command->action)];
  const auto minute = static_cast<planner::Time>(sim_.now() / 60'000);
  cost_ += std::max(0, problem_.pool.eval(a.cost, state, minute, problem_));
}

void ReactiveController::tick() {
  if (finished()) return;
  // Every room entered costs the move into it, whichever command carried the robot there; the
  // dock counts as part of its room (the planner moves to the dock from wherever it is, so
  // entering the dock's room on the way there is the move to the dock).
  std::string room = robot_room();
  const std::string dock_room = sim_.plan().dock ? sim_.plan().dock->room : std::string();
  if (room == kDock && !dock_room.empty()) room = dock_room;
  if (!room.empty() && room != last_room_) {
    const std::string into = room == dock_room && target_ == kDock ? kDock : room;
    const auto it = move_.find(into);
    charge(it == move_.end() ? nullptr : &it->second);
    last_room_ = room;
  }
  if (!busy_) decide();
  if (!finished()) sim_.queue().schedule(kTickMs, [this] { tick(); });
}

void ReactiveController::decide() {
  const std::string here = robot_room();
  if (homing_ || sim_.now() >= end_ms_) {
    if (here == kDock) {
      outcome_ = RunOutcome::success;
      sim_.log().record(sim_.now(), "controller-end", kWho).with("outcome", std::string(to_string(outcome_)));
      return;
    }
    homing_ = true;
    issue("go_to", kDock);
    return;
  }
  // A low battery sends it to the dock to charge, as a vacuum does, until nearly full.
  if (sim_.battery() < kLowBattery) charging_ = true;
  if (charging_ && sim_.battery() >= kFullBattery) charging_ = false;
  if (charging_) {
    issue(here == kDock ? "charge" : "go_to", kDock);
    return;
  }
  const auto dirty = [&](const std::string& r) { return dirt(r) >= 0.5; };
  if (clean_.count(here) && dirty(here) && !occupied(here)) {
    issue("clean", here);
    return;
  }
  for (const std::string& r : round_)
    if (dirty(r) && !occupied(r)) {
      issue("go_to", r);
      return;
    }
  // Nothing it may do now: wait on the dock, unless someone is reported in the dock's room;
  // then wait in the first room of the round where nobody is.
  const std::string dock_room = sim_.plan().dock ? sim_.plan().dock->room : std::string();
  std::string wait_in = kDock;
  if (!dock_room.empty() && occupied(dock_room)) {
    const auto quiet = std::find_if(round_.begin(), round_.end(), [&](const std::string& r) { return !occupied(r); });
    if (quiet != round_.end()) wait_in = *quiet;
  }
  if (here != wait_in) {
    issue("go_to", wait_in);
    return;
  }
  issue(here == kDock ? "charge" : "wait", here);
}

void ReactiveController::issue(const std::string& what, const std::string& room) {
  busy_ = true;
  ++decisions_;
  doing_ = what == "wait" || what == "charge" ? what : what + "(" + room + ")";
  target_ = room;
  sim_.log().record(sim_.now(), "reactive-command", kWho).with("command", doing_);
  auto callback = [this](bool ok, std::string why) { done(ok, why); };
  sim::Robot& robot = sim_.robot();
  if (what == "clean") {
    robot.clean(room, [this, room](bool ok, std::string why) {
      if (ok) charge(&clean_.at(room));
      done(ok, why);
    });
  } else if (what == "go_to") {
    robot.go_to(room, callback);
  } else if (what == "charge") {
    robot.dock_and_charge(kIdleWaitMs, callback);
  } else {
    robot.wait(kIdleWaitMs, callback);
  }
}

void ReactiveController::done(bool ok, const std::string& why) {
  busy_ = false;
  if (!ok) {
    // Blocked by the human or out of battery: log it and decide afresh at the next tick (a
    // vacuum bumps and turns away); an empty battery ends the run.
    sim_.log().record(sim_.now(), "controller-command-failed", kWho).with("action", doing_).with("why", why);
    if (why == "battery empty") {
      outcome_ = RunOutcome::command_failed;
      sim_.log().record(sim_.now(), "controller-end", kWho).with("outcome", std::string(to_string(outcome_)));
    }
  }
  doing_.clear();
}

ControllerView ReactiveController::view() const {
  ControllerView v;
  v.action = finished() ? std::string(to_string(outcome_)) : doing_.empty() ? "idle" : doing_;
  v.decisions = decisions_;
  return v;
}

}  // namespace cohabit::executor
