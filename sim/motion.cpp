#include "sim/motion.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace cohabit::sim {

void Motion::move(Agent agent, std::vector<Vec2> waypoints, ArrivalHandler on_arrival,
                  std::function<void()> on_step, std::optional<double> speed) {
  world_.move_along(agent, std::move(waypoints), speed);
  handlers_[World::slot(agent)] = {std::move(on_arrival), std::move(on_step)};
  ensure_ticking();
}

void Motion::stop(Agent agent) {
  world_.stop(agent);
  handlers_[World::slot(agent)] = {};
}

Agent Motion::agent_at(std::size_t slot) noexcept {
  return slot == 1 ? Agent::human : Agent::robot_number(slot == 0 ? 0 : slot - 1);
}

void Motion::ensure_ticking() {
  if (ticking_ || !world_.moving()) return;
  ticking_ = true;
  queue_.schedule(world_.step_ms(), [this] { tick(); });
}

void Motion::tick() {
  ticking_ = false;
  // The agents in the order they always had: the first robot, the human, then the other robots.
  for (std::size_t i = 0; i < handlers_.size(); ++i) moved_[i] = world_.moving(agent_at(i)) ? 1 : 0;
  world_.step(world_.step_ms());
  ++steps_;
  for (std::size_t i = 0; i < handlers_.size(); ++i) {
    if (moved_[i] != 0 && handlers_[i].on_step) {
      std::function<void()> f = handlers_[i].on_step;  // it may stop or replace the move
      f();
    }
  }
  for (const Arrival& a : world_.take_arrivals()) {
    Handlers& h = handlers_[World::slot(a.agent)];
    ArrivalHandler f = std::move(h.on_arrival);
    h = {};
    if (f) f(a);  // may start a new move
  }
  for (const Contact& c : world_.take_contacts()) {
    if (on_contact_) on_contact_(c);
  }
  if (after_step_) after_step_();
  ensure_ticking();
}

std::optional<PlaceSpot> resolve_place(const FloorPlan& plan, std::string_view name) {
  if (name == "dock") {
    if (!plan.dock) return std::nullopt;
    return PlaceSpot{plan.dock->position, room_at(plan, plan.dock->position)};
  }
  for (const Item& item : plan.items) {
    if (item.name == name) return PlaceSpot{item.position, room_at(plan, item.position)};
  }
  const int r = room_index(plan, name);
  if (r < 0) return std::nullopt;
  return PlaceSpot{interior_point(plan.rooms[static_cast<std::size_t>(r)].outline), r};
}

std::optional<Vec2> dock_bay(const FloorPlan& plan, std::size_t k) {
  if (!plan.dock) return std::nullopt;
  const Vec2 dock = plan.dock->position;
  if (k == 0) return dock;
  const int room = room_at(plan, dock);
  if (room < 0) return std::nullopt;
  const Polygon& outline = plan.rooms[static_cast<std::size_t>(room)].outline;
  const Vec2 toward = interior_point(outline) - dock;
  const double len = length(toward);
  if (!(len > 0)) return std::nullopt;
  const Vec2 out = toward * (1.0 / len);  // the way a robot leaves the dock
  const double radius = WorldDef{}.robot.radius;
  const double clearance = radius + 0.13;      // off the walls, as drawn too
  const double apart = 2 * radius + 0.02;      // off the leaving robot's way and each other
  const std::vector<Segment> wall_list = walls(plan);
  // Candidates on rings of kDockBaySpacing, 2x, 3x around the dock, at angles to the way out
  // from square (+90, -90 degrees) toward it in 5-degree steps (+85, -85, +95, -95, ...); bay k
  // is the k-th that is inside the room, clear of the walls, out of the way of a robot leaving
  // the dock and of the bays before it.
  std::vector<Vec2> bays;
  std::vector<double> turns{90.0, -90.0};
  for (int offset = 5; offset <= 90; offset += 5)
    for (const double t : {90.0 - offset, -(90.0 - offset), 90.0 + offset, -(90.0 + offset)}) turns.push_back(t);
  for (int ring = 1; ring <= 3; ++ring) {
    const double r = kDockBaySpacing * ring;
    for (const double turn : turns) {
      const double a = turn * std::numbers::pi / 180.0;
      const Vec2 dir{out.x * std::cos(a) - out.y * std::sin(a), out.x * std::sin(a) + out.y * std::cos(a)};
      const Vec2 bay = dock + dir * r;
      if (room_at(plan, bay) != room) continue;
      const double along = (bay - dock).x * out.x + (bay - dock).y * out.y;
      if (along > 0 && length((bay - dock) - out * along) < apart) continue;
      bool clear = true;
      for (const Segment& w : wall_list) clear = clear && distance_to_segment(bay, w) >= clearance;
      for (const Vec2& other : bays) clear = clear && distance(bay, other) >= apart;
      if (!clear) continue;
      bays.push_back(bay);
      if (bays.size() == k) return bay;
    }
  }
  return std::nullopt;
}

std::string room_name_at(const FloorPlan& plan, Vec2 p) {
  const int r = room_at(plan, p);
  return r < 0 ? std::string() : plan.rooms[static_cast<std::size_t>(r)].name;
}

}  // namespace cohabit::sim
