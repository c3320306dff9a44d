// Injected faults: validation, and the process that applies them. Declared in sim/faults.h.
#include "sim/faults.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "sim/event_log.h"
#include "sim/human.h"
#include "sim/motion.h"
#include "sim/navigation.h"
#include "sim/robot.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace cohabit::sim {

namespace {

constexpr SimTime kMsPerMinute = 60'000;

/// Minutes as summaries write them: "15 min", "1.5 min".
std::string minutes_text(SimTime ms) { return format_number(static_cast<double>(ms) / kMsPerMinute) + " min"; }

int door_index(const FloorPlan& plan, std::string_view name) {
  for (std::size_t i = 0; i < plan.doors.size(); ++i)
    if (plan.doors[i].name == name) return static_cast<int>(i);
  return -1;
}

int sensor_index(const std::vector<SensorDef>& sensors, std::string_view name) {
  for (std::size_t i = 0; i < sensors.size(); ++i)
    if (sensors[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::string_view to_string(FaultKind kind) noexcept {
  switch (kind) {
    case FaultKind::block_door: return "block-door";
    case FaultKind::kill_sensor: return "kill-sensor";
    case FaultKind::stall_wheels: return "stall-wheels";
    case FaultKind::human_lingers: return "human-lingers";
  }
  return "?";
}

std::optional<FaultKind> fault_kind_from_string(std::string_view name) noexcept {
  for (const FaultKind k : kFaultKinds)
    if (to_string(k) == name) return k;
  return std::nullopt;
}

std::string describe(const FaultDef& f) {
  const std::string at = " at minute " + format_number(static_cast<double>(f.at_ms) / kMsPerMinute);
  switch (f.kind) {
    case FaultKind::block_door: return "block-door " + f.target + at + " for " + minutes_text(f.duration_ms);
    case FaultKind::kill_sensor:
      return "kill-sensor " + f.target + at + (f.duration_ms > 0 ? " for " + minutes_text(f.duration_ms) : " for good");
    case FaultKind::stall_wheels: return "stall-wheels" + at + " for " + minutes_text(f.duration_ms);
    case FaultKind::human_lingers:
      return "human-lingers " + (f.target.empty() ? std::string("in the current activity") : "in " + f.target) +
             (f.target.empty() ? at : f.at_ms > 0 ? " (from minute " + format_number(static_cast<double>(f.at_ms) / kMsPerMinute) + ")" : "") +
             " for " + minutes_text(f.duration_ms) + " more";
  }
  return "?";
}

std::vector<PlanError> validate_faults(const FloorPlan& plan, const std::vector<SensorDef>& sensors,
                                       const std::vector<FaultDef>& faults) {
  std::vector<PlanError> out;
  for (const FaultDef& f : faults) {
    const auto problem = [&](std::string message) { out.push_back({std::move(message), f.line, f.col}); };
    const std::string what(to_string(f.kind));
    if (f.at_ms < 0 || f.at_ms > kMaxFaultMs) problem(what + ": the start must be from 0 to a week, got " + std::to_string(f.at_ms) + " ms");
    const bool for_good_ok = f.kind == FaultKind::kill_sensor;
    if (f.duration_ms < (for_good_ok ? 0 : 1) || f.duration_ms > kMaxFaultMs)
      problem(what + ": the duration must be from " + (for_good_ok ? "0" : "1 ms") + " to a week, got " +
              std::to_string(f.duration_ms) + " ms");
    if (f.kind == FaultKind::block_door) {
      const int d = door_index(plan, f.target);
      if (d < 0) problem("block-door: the home has no door '" + f.target + "'");
      else if (!door_frame(plan, static_cast<std::size_t>(d))) problem("block-door: door '" + f.target + "' is on no wall");
    }
    if (f.kind == FaultKind::kill_sensor && sensor_index(sensors, f.target) < 0)
      problem("kill-sensor: the home has no sensor '" + f.target + "'");
  }
  return out;
}

Faults::Faults(SimContext ctx, Navigator& nav, Sensors& sensors, Robot& robot, Human& human, std::vector<FaultDef> defs,
               const std::vector<SensorDef>& sensor_defs)
    : defs_(std::move(defs)),
      plan_(ctx.plan),
      queue_(ctx.queue),
      world_(ctx.world),
      nav_(nav),
      sensors_(sensors),
      robot_(robot),
      human_(human),
      log_(ctx.log) {
  const std::vector<PlanError> errors = validate_faults(plan_, sensor_defs, defs_);
  if (!errors.empty()) throw std::invalid_argument(errors.front().message);
  records_.resize(defs_.size());
  passage_.assign(defs_.size(), -1);
  door_.assign(defs_.size(), -1);
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    if (defs_[i].kind == FaultKind::block_door) door_[i] = door_index(plan_, defs_[i].target);
    if (defs_[i].kind == FaultKind::kill_sensor) door_[i] = sensor_index(sensor_defs, defs_[i].target);
  }
}

void Faults::start() {
  // A fault due now takes effect at once, before the sensors' first sample: a sensor dead from
  // minute 0 never reports.
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    if (defs_[i].at_ms <= queue_.now()) begin(i);
    else queue_.schedule_at(defs_[i].at_ms, [this, i] { begin(i); });
  }
}

void Faults::log(std::size_t i, const char* kind) {
  const FaultDef& f = defs_[i];
  Event& e = log_.record(queue_.now(), kind, "");
  e.with("fault", std::string(to_string(f.kind)));
  switch (f.kind) {
    case FaultKind::block_door: e.with("door", f.target); break;
    case FaultKind::kill_sensor: e.with("sensor", f.target); break;
    case FaultKind::stall_wheels: e.with("room", room_name_at(plan_, world_.position(Agent::robot))); break;
    case FaultKind::human_lingers: e.with("activity", records_[i].detail); break;
  }
  e.with("minutes", static_cast<double>(f.duration_ms) / kMsPerMinute);
}

void Faults::begin(std::size_t i) {
  const FaultDef& f = defs_[i];
  FaultRecord& r = records_[i];
  switch (f.kind) {
    case FaultKind::block_door: {
      const auto d = static_cast<std::size_t>(door_[i]);
      const DoorFrame frame = *door_frame(plan_, d);  // validated
      const Vec2 half = frame.along * (frame.width / 2);
      nav_.set_door_closed(d, true);
      passage_[i] = world_.close_passage(Segment{frame.center - half, frame.center + half});
      break;
    }
    case FaultKind::kill_sensor: sensors_.set_dead(door_[i], true); break;
    case FaultKind::stall_wheels: break;  // logged first: the drive it stops ends after it
    case FaultKind::human_lingers: {
      const std::size_t now = human_.current();
      if (now >= human_.agenda().size()) {
        log_.record(queue_.now(), "fault-missed", "").with("fault", "human-lingers").with("why", "her agenda is over");
        return;
      }
      const std::string& doing = human_.agenda()[now].name;
      if (!f.target.empty() && doing != f.target) {
        // Not yet at it: look again when her next activity begins (every activity end).
        queue_.schedule(1000, [this, i] { begin(i); });
        return;
      }
      r.detail = doing;
      break;
    }
  }
  r.started_ms = queue_.now();
  log(i, "fault-start");
  if (f.kind == FaultKind::stall_wheels) robot_.set_wheels_stalled(true);
  if (f.kind == FaultKind::human_lingers) {
    human_.linger(f.duration_ms);
    watch_linger(i, human_.current());
    return;
  }
  if (f.duration_ms > 0) queue_.schedule(f.duration_ms, [this, i] { finish(i); });
}

void Faults::watch_linger(std::size_t i, std::size_t index) {
  if (human_.current() != index) return finish(i);
  // Nothing calls back at an activity end but the controller's hook: look at its end when it is
  // being performed (her end event, scheduled first, runs first), else again in a second.
  if (human_.performing()) {
    queue_.schedule_at(std::max(queue_.now(), human_.activity_end_ms()), [this, i, index] {
      if (human_.current() != index) return finish(i);
      queue_.schedule(1000, [this, i, index] { watch_linger(i, index); });
    });
    return;
  }
  queue_.schedule(1000, [this, i, index] { watch_linger(i, index); });
}

void Faults::finish(std::size_t i) {
  const FaultDef& f = defs_[i];
  switch (f.kind) {
    case FaultKind::block_door:
      world_.open_passage(passage_[i]);
      nav_.set_door_closed(static_cast<std::size_t>(door_[i]), false);
      break;
    case FaultKind::kill_sensor: sensors_.set_dead(door_[i], false); break;
    case FaultKind::stall_wheels: robot_.set_wheels_stalled(false); break;
    case FaultKind::human_lingers: break;
  }
  records_[i].ended_ms = queue_.now();
  log(i, "fault-end");
}

}  // namespace cohabit::sim
