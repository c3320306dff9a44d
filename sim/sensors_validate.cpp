// Sensor kinds, default noise, names and validate_sensors(). Declared in sim/sensors.h.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/sensors.h"

namespace cohabit::sim {

namespace {

std::string quoted(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '\'';
  out += s;
  out += '\'';
  return out;
}

const Item* find_item(const FloorPlan& plan, std::string_view name) {
  for (const Item& item : plan.items)
    if (item.name == name) return &item;
  return nullptr;
}

const Door* find_door(const FloorPlan& plan, std::string_view name) {
  for (const Door& door : plan.doors)
    if (door.name == name) return &door;
  return nullptr;
}

/// What a target names in the plan, for messages about targets of the wrong sort.
std::string what_is(const FloorPlan& plan, std::string_view name) {
  if (room_index(plan, name) >= 0) return "a room";
  if (find_item(plan, name)) return "an item";
  if (find_door(plan, name)) return "a door";
  return "";
}

}  // namespace

std::string_view to_string(SensorKind kind) noexcept {
  switch (kind) {
    case SensorKind::motion: return "motion";
    case SensorKind::pressure: return "pressure";
    case SensorKind::contact: return "contact";
    case SensorKind::appliance: return "appliance";
  }
  return "?";
}

std::optional<SensorKind> sensor_kind_from_string(std::string_view name) noexcept {
  for (const SensorKind k : kSensorKinds)
    if (to_string(k) == name) return k;
  return std::nullopt;
}

SensorNoise default_noise(SensorKind kind) noexcept {
  // Plausible figures for cheap home sensors; the paper's PEIS-Home gives none. A PIR misses
  // most and fires spuriously most (drafts, sunlight); a reed contact almost never errs; a
  // power meter is slow (it averages) but reliable.
  switch (kind) {
    case SensorKind::motion: return {0.15, 2.0, 2000, 1000};
    case SensorKind::pressure: return {0.05, 0.5, 1000, 1000};
    case SensorKind::contact: return {0.02, 0.2, 500, 1000};
    case SensorKind::appliance: return {0.01, 0.1, 3000, 2000};
  }
  return {};
}

SensorNoise scaled(const SensorNoise& noise, double scale) noexcept {
  SensorNoise out = noise;
  out.miss = std::min(1.0, noise.miss * scale);
  out.false_alarms_per_hour = noise.false_alarms_per_hour * scale;
  out.latency_ms = static_cast<SimTime>(std::llround(static_cast<double>(noise.latency_ms) * scale));
  return out;
}

std::string default_sensor_name(SensorKind kind, std::string_view target) {
  std::string prefix;
  switch (kind) {
    case SensorKind::motion: prefix = "pir-"; break;
    case SensorKind::pressure: prefix = "mat-"; break;
    case SensorKind::contact: prefix = "contact-"; break;
    case SensorKind::appliance: prefix = "appliance-"; break;
  }
  return prefix + std::string(target);
}

SensorDef make_sensor(SensorKind kind, std::string target) {
  SensorDef def;
  def.name = default_sensor_name(kind, target);
  def.kind = kind;
  def.target = std::move(target);
  def.noise = default_noise(kind);
  return def;
}

std::vector<PlanError> validate_sensors(const FloorPlan& plan, const std::vector<SensorDef>& sensors) {
  std::vector<PlanError> errors;
  if (sensors.size() > kMaxSensors) {
    // Refused before anything else: every sensor is sampled every period for the whole run.
    errors.push_back(PlanError{"the home has " + std::to_string(sensors.size()) + " sensors; at most " +
                                   std::to_string(kMaxSensors) + " are allowed",
                               sensors[kMaxSensors].line, sensors[kMaxSensors].col});
    return errors;
  }
  std::map<std::string, const SensorDef*, std::less<>> names;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const SensorDef& s = sensors[i];
    auto add = [&](std::string message) { errors.push_back(PlanError{std::move(message), s.line, s.col}); };
    const std::string label = "sensor " + quoted(s.name);
    if (s.name.empty()) {
      add("sensor number " + std::to_string(i + 1) + " has no name");
    } else if (const auto [it, fresh] = names.emplace(s.name, &s); !fresh) {
      std::string where = it->second->line > 0 ? " (first at line " + std::to_string(it->second->line) +
                                                     ", column " + std::to_string(it->second->col) + ")"
                                               : "";
      add("duplicate sensor name " + quoted(s.name) + where);
    }

    const bool room = room_index(plan, s.target) >= 0;
    const bool item = find_item(plan, s.target) != nullptr;
    const bool door = find_door(plan, s.target) != nullptr;
    const std::string kind(to_string(s.kind));
    const std::string is = what_is(plan, s.target);
    if (!room && !item && !door) {
      const char* wanted = s.kind == SensorKind::motion    ? "room"
                           : s.kind == SensorKind::contact ? "item or door"
                                                           : "item";
      add("the home has no " + std::string(wanted) + " " + quoted(s.target) + " (the target of " + kind + " " +
          label + ")");
    } else if (s.kind == SensorKind::motion && !room) {
      add("a motion sensor watches a room, but " + quoted(s.target) + " is " + is + " (" + label + ")");
    } else if ((s.kind == SensorKind::pressure || s.kind == SensorKind::appliance) && !item) {
      add("a " + kind + " sensor sits on an item, but " + quoted(s.target) + " is " + is + " (" + label + ")");
    } else if (s.kind == SensorKind::contact && !item && !door) {
      add("a contact sensor sits on an item or a door, but " + quoted(s.target) + " is " + is + " (" + label +
          ")");
    }

    const SensorNoise& n = s.noise;
    if (!(n.miss >= 0.0 && n.miss <= 1.0))
      add("the miss probability of " + label + " must be between 0 and 1, got " + format_number(n.miss));
    if (!(n.false_alarms_per_hour >= 0.0 && n.false_alarms_per_hour <= kMaxFalseAlarmsPerHour))
      add("the false alarms per hour of " + label + " must be a number from 0 to " +
          format_number(kMaxFalseAlarmsPerHour) + ", got " + format_number(n.false_alarms_per_hour));
    const auto ms_range = [&](const char* what, SimTime v, SimTime lo) {
      if (v < lo || v > kMaxSensorDelayMs)
        add("the " + std::string(what) + " of " + label + " must be from " + std::to_string(lo) + " ms to " +
            std::to_string(kMaxSensorDelayMs) + " ms (an hour), got " + std::to_string(v) + " ms");
    };
    ms_range("latency", n.latency_ms, 0);
    ms_range("sampling period", n.period_ms, kMinSensorPeriodMs);
    if (!(s.still_fraction >= 0.0 && s.still_fraction <= 1.0))
      add("the still fraction of " + label + " must be between 0 and 1, got " + format_number(s.still_fraction));
    ms_range("open time", s.open_ms, 0);
  }
  return errors;
}

}  // namespace cohabit::sim
