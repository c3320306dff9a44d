#include "sim/home_sim.h"

#include <stdexcept>
#include <utility>

namespace cohabit::sim {

HomeSim::HomeSim(FloorPlan plan, HomeSimDef def)
    : plan_(std::move(plan)),
      world_(std::make_unique<World>(plan_, def.world ? *def.world : default_world_def(plan_))),
      nav_(plan_, def.navigator),
      motion_(std::make_unique<Motion>(queue_, *world_)),
      state_(def.initial_state ? *def.initial_state : HomeState::for_plan(plan_)),
      rng_(def.seed) {
  const std::size_t robots = world_->robot_count();
  if (def.more_robots.size() >= robots)
    throw std::invalid_argument("HomeSim: figures for " + std::to_string(def.more_robots.size() + 1) + " robots, but " +
                                std::to_string(robots) + " robot bodies");
  if (def.robot_names.size() > robots)
    throw std::invalid_argument("HomeSim: " + std::to_string(def.robot_names.size()) + " robot names, but " +
                                std::to_string(robots) + " robot bodies");
  state_.more_batteries.resize(robots - 1, 1.0);
  const SimContext ctx{plan_, queue_, *world_, nav_, *motion_, state_, log_};
  human_ = std::make_unique<Human>(ctx, rng_, std::move(def.agenda), def.durations);
  for (std::size_t k = 0; k < robots; ++k) {
    const Agent body = Agent::robot_number(k);
    std::string name = k < def.robot_names.size() ? def.robot_names[k] : to_string(body);
    for (const auto& other : robots_)
      if (other->name() == name) throw std::invalid_argument("HomeSim: two robots named '" + name + "'");
    const RobotDef& figures = k == 0 || k > def.more_robots.size() ? def.robot : def.more_robots[k - 1];
    robots_.push_back(std::make_unique<Robot>(ctx, figures, body, std::move(name)));
    const std::optional<Vec2> bay = sim::dock_bay(plan_, k);
    bays_.push_back(bay);
    if (k > 0 && plan_.dock) {
      if (!bay)
        throw std::invalid_argument("HomeSim: the dock's room has no space for a bay for robot " + std::to_string(k + 1) +
                                    " (" + robots_.back()->name() + "), " + format_number(kDockBaySpacing * static_cast<double>(k)) +
                                     " m beside the dock");
      robots_.back()->set_dock_bay(*bay);
    }
  }
  sensors_ = std::make_unique<Sensors>(ctx, rng_, *human_, robot(), std::move(def.sensors), def.noise);
  for (std::size_t k = 1; k < robots; ++k) sensors_->also_watch(*robots_[k]);
  faults_ = std::make_unique<Faults>(ctx, nav_, *sensors_, robot(), *human_, std::move(def.faults), sensors_->defs());
  motion_->on_contact([this](const Contact& c) {
    Event& e = log_.record(queue_.now(), "contact", "");
    if (robots_.size() > 1) e.with("robot", robots_.at(c.who.number)->name());
    e.with("robot-x", c.robot.x)
        .with("robot-y", c.robot.y)
        .with("human-x", c.human.x)
        .with("human-y", c.human.y)
        .with("room", room_name_at(plan_, c.robot));
  });
  motion_->after_step([this] {
    update_shared();
    sensors_->observe_step();
  });
  update_shared();
}

void HomeSim::start() {
  if (started_) throw std::logic_error("HomeSim::start: already started");
  started_ = true;
  log_.record(queue_.now(), "sim-start", "")
      .with("home", plan_.name)
      .with("seed", std::to_string(rng_.seed()));
  human_->start();
  faults_->start();   // does nothing without faults: their runs are as they were
  sensors_->start();  // after the human, so the first sample sees it set off
}

void HomeSim::run_until(SimTime t) {
  queue_.run_until(t);
  update_shared();
}

void HomeSim::update_shared() {
  const SimTime now = queue_.now();
  if (sharing_) shared_ms_ += now - shared_since_;
  shared_since_ = now;
  const int h = room_at(plan_, world_->position(Agent::human));
  sharing_ = false;
  for (std::size_t k = 0; k < robots_.size() && !sharing_; ++k)
    sharing_ = h >= 0 && room_at(plan_, world_->position(Agent::robot_number(k))) == h;
}

SimTime HomeSim::shared_room_ms() {
  update_shared();
  return shared_ms_;
}

}  // namespace cohabit::sim
