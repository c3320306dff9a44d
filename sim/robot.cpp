#include "sim/robot.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/sidestep.h"

namespace cohabit::sim {

namespace {
constexpr double kMsPerMinute = 60000.0;
constexpr double kAtDockM = 0.01;  // close enough to charge without driving
}  // namespace

Robot::Robot(SimContext ctx, RobotDef def, Agent agent, std::string name)
    : ctx_(ctx), def_(def), agent_(agent), name_(std::move(name)) {}

bool Robot::begin(const std::string& name, const std::string& arg, CommandDone& done) {
  if (busy_) {
    ctx_.log.record(ctx_.queue.now(), "robot-command-rejected", name_)
        .with("command", name)
        .with("running", command_);
    ++failed_;
    if (done) done(false, "busy");
    return false;
  }
  busy_ = true;
  command_ = name;
  done_ = std::move(done);
  Event& e = ctx_.log.record(ctx_.queue.now(), "robot-command-start", name_);
  e.with("command", name);
  if (!arg.empty()) e.with("arg", arg);
  e.with("battery", battery());
  return true;
}

void Robot::finish(bool ok, std::string why) {
  ctx_.log.record(ctx_.queue.now(), "robot-command-end", name_)
      .with("command", command_)
      .with("ok", ok)
      .with("why", why)
      .with("battery", battery())
      .with("room", room_name_at(ctx_.plan, ctx_.world.position(agent_)));
  ++(ok ? succeeded_ : failed_);
  busy_ = false;
  command_.clear();
  CommandDone done = std::move(done_);
  done_ = {};
  if (done) done(ok, std::move(why));  // may start the next command
}

void Robot::finish_in(SimTime after, bool ok, std::string why) {
  ctx_.queue.schedule(after, [this, ok, why = std::move(why)]() mutable {
    finish(ok, std::move(why));
  });
}

void Robot::drain_driving() {
  const double now = ctx_.world.distance_travelled(agent_);
  const double d = now - mark_;
  mark_ = now;
  driven_m_ += d;
  ctx_.state.change_battery_of(agent_.number, -d * def_.drain_per_metre);
}

void Robot::set_wheels_stalled(bool stalled) {
  if (stalled == stalled_) return;
  stalled_ = stalled;
  if (stalled && driving_) {
    ctx_.motion.stop(agent_);
    drain_driving();
    driving_ = false;
    finish(false, "wheels stalled");
  } else if (stalled && clean_event_.valid() && ctx_.queue.cancel(clean_event_)) {
    clean_left_ms_ = clean_due_ms_ - ctx_.queue.now();
    clean_event_ = {};
  } else if (!stalled && clean_end_ && !clean_event_.valid()) {
    schedule_clean_end(clean_left_ms_);
  }
}

void Robot::schedule_clean_end(SimTime after) {
  clean_due_ms_ = ctx_.queue.now() + after;
  clean_event_ = ctx_.queue.schedule(after, [this] {
    clean_event_ = {};
    std::function<void()> end = std::move(clean_end_);
    clean_end_ = {};
    end();
  });
}

void Robot::drive_to(Vec2 goal, std::function<void()> then) {
  if (stalled_) return finish(false, "wheels stalled");
  if (battery_empty()) return finish(false, "battery empty");
  std::optional<Path> path = ctx_.nav.plan(ctx_.world.position(agent_), goal);
  if (!path) return finish(false, "no route");
  mark_ = ctx_.world.distance_travelled(agent_);
  drive_along(std::move(path->waypoints), goal, std::move(then), true);
}

void Robot::drive_along(std::vector<Vec2> waypoints, Vec2 goal, std::function<void()> then, bool may_sidestep) {
  driving_ = true;
  ctx_.motion.move(
      agent_, std::move(waypoints),
      [this, goal, may_sidestep, then = std::move(then)](const Arrival& a) mutable {
        driving_ = false;
        drain_driving();
        if (!a.reached) {
          // Her, standing where the route runs (she walked to the spot it waited on): a robot
          // goes around a person standing still rather than pushing on. One walking is let by
          // (she pushes a robot beside her along); a wall, a robot or a door she fills leaves no
          // way round.
          const Obstacle her{ctx_.world.position(Agent::human), ctx_.world.radius(Agent::human)};
          const Vec2 here = ctx_.world.position(agent_);
          std::optional<std::vector<Vec2>> around;
          if (may_sidestep && !stalled_ && !battery_empty() && !ctx_.world.moving(Agent::human))
            around = sidestep_route(ctx_.plan, ctx_.nav, here, ctx_.world.radius(agent_), goal, her);
          if (!around) return finish(false, "blocked");
          ctx_.log.record(ctx_.queue.now(), "robot-sidestep", name_)
              .with("command", command_)
              .with("x", here.x)
              .with("y", here.y)
              .with("human-x", her.at.x)
              .with("human-y", her.at.y);
          return drive_along(std::move(*around), goal, std::move(then), false);
        }
        then();
      },
      [this] {
        drain_driving();
        if (battery_empty()) {
          ctx_.motion.stop(agent_);
          driving_ = false;
          finish(false, "battery empty");
        }
      });
}

void Robot::go_to(const std::string& place, CommandDone done) {
  if (!begin("go-to", place, done)) return;
  const std::optional<PlaceSpot> spot = resolve_place(ctx_.plan, place);
  if (!spot) return finish(false, "unknown place " + place);
  drive_to(place == "dock" && bay_ ? *bay_ : spot->at, [this] { finish(true, {}); });
}

void Robot::clean(const std::string& room, CommandDone done) { clean(room, def_.clean_duration, std::move(done)); }

void Robot::clean(const std::string& room, SimTime length, CommandDone done) {
  if (!begin("clean", room, done)) return;
  if (length <= 0) return finish(false, "a clean must last more than 0 ms");
  if (room_index(ctx_.plan, room) < 0) return finish(false, "unknown room " + room);
  if (room_name_at(ctx_.plan, ctx_.world.position(agent_)) != room) {
    return finish(false, "not in room " + room);
  }
  if (battery_empty()) return finish(false, "battery empty");
  const double full = static_cast<double>(length);
  const double needed = def_.drain_per_clean_minute * full / kMsPerMinute;
  SimTime duration = length;
  bool ok = true;
  if (needed > battery() && def_.drain_per_clean_minute > 0) {
    duration = static_cast<SimTime>(
        std::floor(battery() / def_.drain_per_clean_minute * kMsPerMinute));
    ok = false;
  }
  clean_length_ms_ = duration;
  clean_end_ = [this, room, duration, ok, full] {
    const double share = full > 0 ? static_cast<double>(duration) / full : 1.0;
    ctx_.state.add_dirt(room, -def_.dirt_per_clean * share);
    ctx_.state.change_battery_of(agent_.number, ok ? -def_.drain_per_clean_minute *
                                       static_cast<double>(duration) / kMsPerMinute
                                 : -1.0);
    finish(ok, ok ? std::string() : "battery empty");
  };
  if (stalled_) {
    clean_left_ms_ = duration;  // starts once the wheels turn again
    return;
  }
  schedule_clean_end(duration);
}

void Robot::wait(SimTime duration, CommandDone done) {
  if (!begin("wait", std::to_string(duration), done)) return;
  if (duration < 0) return finish(false, "negative duration");
  wait_event_ = ctx_.queue.schedule(duration, [this] {
    wait_event_ = {};
    finish(true, {});
  });
}

bool Robot::interrupt_wait() {
  if (!busy_ || command_ != "wait" || !ctx_.queue.cancel(wait_event_)) return false;
  wait_event_ = {};
  finish(false, "interrupted");
  return true;
}

SimTime Robot::interrupt_clean() {
  if (!busy_ || command_ != "clean" || !clean_end_) return -1;
  SimTime left = clean_left_ms_;  // paused by stalled wheels
  if (clean_event_.valid()) {
    left = clean_due_ms_ - ctx_.queue.now();
    ctx_.queue.cancel(clean_event_);
    clean_event_ = {};
  }
  clean_end_ = {};
  const SimTime ran = std::max<SimTime>(0, clean_length_ms_ - left);
  ctx_.state.change_battery_of(agent_.number, -def_.drain_per_clean_minute * static_cast<double>(ran) / kMsPerMinute);
  finish(false, "interrupted");
  return left;
}

void Robot::dock_and_charge(SimTime duration, CommandDone done) {
  if (!begin("dock-and-charge", std::to_string(duration), done)) return;
  if (duration < 0) return finish(false, "negative duration");
  if (!ctx_.plan.dock) return finish(false, "no dock");
  auto charge = [this, duration] {
    ctx_.queue.schedule(duration, [this, duration] {
      ctx_.state.change_battery_of(agent_.number, def_.charge_per_minute * static_cast<double>(duration) /
                                kMsPerMinute);
      finish(true, {});
    });
  };
  const Vec2 dock = bay_.value_or(ctx_.plan.dock->position);
  if (distance(ctx_.world.position(agent_), dock) <= kAtDockM) return charge();
  drive_to(dock, charge);
}

void Robot::get_drink(CommandDone done) {
  if (!begin("get-drink", {}, done)) return;
  const Vec2 here = ctx_.world.position(agent_);
  bool at_fridge = false;
  for (const Item& item : ctx_.plan.items) {
    if (item.kind == ItemKind::fridge && distance(here, item.position) <= def_.fridge_reach) {
      at_fridge = true;
    }
  }
  if (!at_fridge) return finish(false, "not at the fridge");
  if (ctx_.state.drink != DrinkAt::fridge) return finish(false, "no drink in the fridge");
  ctx_.queue.schedule(def_.get_drink_duration, [this] {
    ctx_.state.drink = DrinkAt::robot;
    ctx_.state.drink_carrier = agent_.number;
    finish(true, {});
  });
}

void Robot::deliver(CommandDone done) {
  if (!begin("deliver", {}, done)) return;
  if (ctx_.state.drink != DrinkAt::robot || ctx_.state.drink_carrier != agent_.number)
    return finish(false, "not carrying the drink");
  auto same_room = [this] {
    const int r = room_at(ctx_.plan, ctx_.world.position(agent_));
    return r >= 0 && r == room_at(ctx_.plan, ctx_.world.position(Agent::human));
  };
  if (!same_room()) return finish(false, "not in the human's room");
  ctx_.queue.schedule(def_.deliver_duration, [this, same_room] {
    if (!same_room()) return finish(false, "the human left the room");
    ctx_.state.drink = DrinkAt::delivered;
    ctx_.state.human_wants_drink = false;
    finish(true, {});
  });
}

}  // namespace cohabit::sim
