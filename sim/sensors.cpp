// Sampling the sensors: truth, noise, latency and reports. Declared in sim/sensors.h.
#include "sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "sim/human.h"
#include "sim/robot.h"

namespace cohabit::sim {

namespace {

constexpr double kMsPerHour = 3'600'000.0;
/// Footprint of an item without a size: about what a person covers sitting on it.
constexpr double kDefaultFootprintM = 0.5;
/// The robot command that opens the fridge (sim/robot.h).
constexpr std::string_view kGetDrink = "get-drink";

const Item* find_item(const FloorPlan& plan, std::string_view name) {
  for (const Item& item : plan.items)
    if (item.name == name) return &item;
  return nullptr;
}

bool contains(const Rect& r, Vec2 p) noexcept { return p.x >= r.x0 && p.x <= r.x1 && p.y >= r.y0 && p.y <= r.y1; }

}  // namespace

Sensors::Sensors(SimContext ctx, RngStreams& rng, const Human& human, const Robot& robot,
                 std::vector<SensorDef> defs, double noise)
    : ctx_(ctx), human_(human), robots_{&robot}, defs_(std::move(defs)), scale_(noise) {
  if (!(noise >= 0.0 && noise <= kMaxNoise))
    throw std::invalid_argument("the sensor noise must be a number from 0 to " + format_number(kMaxNoise) + ", got " +
                                format_number(noise));
  const std::vector<PlanError> errors = validate_sensors(ctx_.plan, defs_);
  if (!errors.empty()) throw std::invalid_argument(errors.front().message);
  live_.resize(defs_.size());
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    Live& l = live_[i];
    l.noise = scaled(defs_[i].noise, scale_);
    // P(at least one event of a Poisson process within one period).
    const double rate_per_ms = l.noise.false_alarms_per_hour / kMsPerHour;
    l.false_alarm_p = -std::expm1(-rate_per_ms * static_cast<double>(l.noise.period_ms));
    // One stream per sensor: adding a sensor changes no other sensor's draws either.
    l.rng = &rng.stream("sensors/" + defs_[i].name);
    resolve(i);
  }
  // The agenda is fixed: which of its activities are done resting (a PIR barely sees them).
  for (const Activity& a : human_.agenda()) {
    const Item* item = find_item(ctx_.plan, a.place);
    resting_.push_back(item && (item->kind == ItemKind::bed || item->kind == ItemKind::couch));
  }
}

const Sensors::Live& Sensors::at(int sensor) const {
  if (sensor < 0 || static_cast<std::size_t>(sensor) >= live_.size())
    throw std::out_of_range("no sensor number " + std::to_string(sensor));
  return live_[static_cast<std::size_t>(sensor)];
}

int Sensors::index(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < defs_.size(); ++i)
    if (defs_[i].name == name) return static_cast<int>(i);
  return -1;
}

void Sensors::resolve(std::size_t i) {
  const SensorDef& d = defs_[i];
  Live& l = live_[i];
  const FloorPlan& plan = ctx_.plan;
  if (d.kind == SensorKind::motion) {
    l.room = room_index(plan, d.target);
    const Polygon& outline = plan.rooms[static_cast<std::size_t>(l.room)].outline;
    const Vec2 c = centroid(outline);
    l.position = sim::contains(outline, c) ? c : interior_point(outline);
    return;
  }
  for (std::size_t k = 0; k < plan.items.size(); ++k) {
    const Item& item = plan.items[k];
    if (item.name != d.target) continue;
    l.item = static_cast<int>(k);
    l.position = item.position;
    const Vec2 half = item.size ? *item.size * 0.5 : Vec2{kDefaultFootprintM / 2, kDefaultFootprintM / 2};
    l.footprint = Rect{item.position.x - half.x, item.position.y - half.y, item.position.x + half.x,
                       item.position.y + half.y};
    return;
  }
  for (std::size_t k = 0; k < plan.doors.size(); ++k) {  // a contact on a door (validated)
    if (plan.doors[k].name != d.target) continue;
    l.on_door = true;
    l.position = plan.doors[k].center;
    l.door = Segment{l.position, l.position};
    if (const std::optional<DoorFrame> f = door_frame(plan, k)) {
      const Vec2 half = f->along * (f->width / 2);
      l.door = Segment{f->center - half, f->center + half};
    }
  }
}

void Sensors::start() {
  if (started_) throw std::logic_error("Sensors::start: already started");
  started_ = true;
  if (live_.empty()) return;
  for (Live& l : live_) l.next_due = ctx_.queue.now();
  last_index_ = human_.current();
  last_performing_ = human_.performing();
  tick();
}

void Sensors::tick() {
  watch_activities();
  const SimTime now = ctx_.queue.now();
  SimTime next = std::numeric_limits<SimTime>::max();
  for (std::size_t i = 0; i < live_.size(); ++i) {
    Live& l = live_[i];
    if (l.next_due <= now) {
      sample(i);
      l.next_due += l.noise.period_ms;
    }
    next = std::min(next, l.next_due);
  }
  // One pending sampling event at a time, whatever the number of sensors.
  ctx_.queue.schedule_at(next, [this] { tick(); });
}

void Sensors::observe_step() {
  if (!started_ || live_.empty()) return;
  watch_activities();
  const Vec2 here = ctx_.world.position(Agent::human);
  const int room = human_room(here);
  const bool moving = ctx_.world.moving(Agent::human);
  for (std::size_t i = 0; i < live_.size(); ++i)
    if (!live_[i].latched) live_[i].latched = position_truth(i, here, room, moving);
}

int Sensors::human_room(Vec2 here) {
  if (!(here.x == cached_here_.x && here.y == cached_here_.y)) {
    cached_here_ = here;
    cached_room_ = room_at(ctx_.plan, here);
  }
  return cached_room_;
}

bool Sensors::position_truth(std::size_t i, Vec2 here, int room, bool moving) const {
  const Live& l = live_[i];
  switch (defs_[i].kind) {
    case SensorKind::motion: return moving && room == l.room;
    case SensorKind::pressure: return contains(l.footprint, here);
    case SensorKind::contact:
      return l.on_door && distance_to_segment(here, l.door) <= ctx_.world.radius(Agent::human);
    case SensorKind::appliance: break;
  }
  return false;
}

bool Sensors::truth_now(std::size_t i) {
  const SensorDef& d = defs_[i];
  Live& l = live_[i];
  const Vec2 here = ctx_.world.position(Agent::human);
  const int room = human_room(here);
  const bool moving = ctx_.world.moving(Agent::human);
  const bool seen = l.latched || position_truth(i, here, room, moving);
  const std::size_t now_doing = human_.current();
  const bool performing = human_.performing() && now_doing < human_.agenda().size();
  switch (d.kind) {
    case SensorKind::motion: {
      const double u = uniform01(*l.rng);  // drawn at every sample, so the draws never depend on the truth
      if (seen) return true;
      if (room != l.room) return false;
      if (performing && resting_[now_doing]) return u < d.still_fraction;
      return true;  // idle, or an active activity: a PIR sees the fidgeting
    }
    case SensorKind::pressure:
      return seen || (performing && human_.agenda()[now_doing].place == d.target);
    case SensorKind::contact: {
      if (l.on_door) return seen;
      if (ctx_.queue.now() < l.open_until) return true;
      const Item& item = ctx_.plan.items[static_cast<std::size_t>(l.item)];
      // The robot opens the fridge too: realistic noise for whoever reads the sensors.
      if (item.kind != ItemKind::fridge) return false;
      return std::any_of(robots_.begin(), robots_.end(), [&](const Robot* r) {
        return r->busy() && r->command() == kGetDrink &&
               distance(ctx_.world.position(r->agent()), item.position) <= r->def().fridge_reach;
      });
    }
    case SensorKind::appliance: return ctx_.state.appliance_on(d.target);
  }
  return false;
}

void Sensors::watch_activities() {
  const std::size_t index = human_.current();
  const bool performing = human_.performing();
  const std::vector<Activity>& agenda = human_.agenda();
  const SimTime now = ctx_.queue.now();
  auto open = [&](const Activity& a) {
    for (std::size_t i = 0; i < live_.size(); ++i) {
      const SensorDef& d = defs_[i];
      if (d.kind != SensorKind::contact || live_[i].on_door) continue;
      if (d.target == a.place || (!a.appliance.empty() && d.target == a.appliance))
        live_[i].open_until = std::max(live_[i].open_until, now + d.open_ms);
    }
  };
  const bool moved_on = index != last_index_;
  if (last_performing_ && (moved_on || !performing) && last_index_ < agenda.size()) open(agenda[last_index_]);
  if (performing && (moved_on || !last_performing_) && index < agenda.size()) open(agenda[index]);
  last_index_ = index;
  last_performing_ = performing;
}

void Sensors::sample(std::size_t i) {
  Live& l = live_[i];
  const bool truth = truth_now(i);
  l.latched = false;
  const double u = uniform01(*l.rng);
  const bool value = truth ? !(u < l.noise.miss) : u < l.false_alarm_p;
  l.truth = truth;
  ++samples_;
  if (value == l.sampled) return;
  l.sampled = value;
  if (l.noise.latency_ms == 0) {
    report(i, value);
  } else {
    // Same delay for every change of a sensor, so its reports stay in order.
    ctx_.queue.schedule(l.noise.latency_ms, [this, i, value] { report(i, value); });
  }
}

void Sensors::set_dead(int sensor, bool dead) {
  (void)at(sensor);  // throws for a sensor out of range
  Live& l = live_[static_cast<std::size_t>(sensor)];
  l.dead = dead;
  if (!dead && l.sampled != l.reported) report(static_cast<std::size_t>(sensor), l.sampled);
}

void Sensors::report(std::size_t i, bool on) {
  if (live_[i].dead) return;  // a change while dead is lost, as a dead sensor's message would be
  const SimTime now = ctx_.queue.now();
  live_[i].reported = on;
  readings_.push_back(SensorReading{now, static_cast<int>(i), on});
  ctx_.log.record(now, "sensor", "").with("name", defs_[i].name).with("on", on);
}

std::vector<SensorReading> Sensors::take_readings() {
  std::vector<SensorReading> out(readings_.begin() + static_cast<std::ptrdiff_t>(taken_), readings_.end());
  taken_ = readings_.size();
  return out;
}

}  // namespace cohabit::sim
