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
  const SimContext ctx{plan_, queue_, *world_, nav_, *motion_, state_, log_};
  human_ = std::make_unique<Human>(ctx, rng_, std::move(def.agenda), def.durations);
  robot_ = std::make_unique<Robot>(ctx, def.robot);
  sensors_ = std::make_unique<Sensors>(ctx, rng_, *human_, *robot_, std::move(def.sensors), def.noise);
  faults_ = std::make_unique<Faults>(ctx, nav_, *sensors_, *robot_, *human_, std::move(def.faults), sensors_->defs());
  motion_->on_contact([this](const Contact& c) {
    log_.record(queue_.now(), "contact", "")
        .with("robot-x", c.robot.x)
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
  const int r = room_at(plan_, world_->position(Agent::robot));
  sharing_ = r >= 0 && r == room_at(plan_, world_->position(Agent::human));
}

SimTime HomeSim::shared_room_ms() {
  update_shared();
  return shared_ms_;
}

}  // namespace cohabit::sim
