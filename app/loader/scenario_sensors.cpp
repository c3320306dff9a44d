// Reading a scenario's `sensors:` section, and checking its targets against the home.
#include "app/loader/scenario_sensors.h"

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "app/loader/numbers.h"
#include "app/loader/scenario_loader.h"

namespace cohabit::app {

using planner::SourceLoc;
using yaml::Entry;
using yaml::Fields;
using yaml::FileReader;

namespace {

/// What a kind's sensors get unless an entry says otherwise (`model:` overrides the defaults).
struct KindModel {
  sim::SensorNoise noise;
  double still_fraction = sim::kDefaultStillFraction;
  sim::SimTime open_ms = sim::kDefaultOpenMs;
};

std::string quote(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '\'';
  out += s;
  out += '\'';
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// The keys of a model entry (`entry` false) or of one sensor's map (`entry` true) of `kind`:
/// the noise fields, the kind's own field, and for a sensor its name and target.
Fields kind_fields(FileReader& r, const YAML::Node& map, std::string context, sim::SensorKind kind, bool entry) {
  using K = sim::SensorKind;
  if (entry) {
    if (kind == K::motion)
      return Fields(r, map, std::move(context),
                    {"name", "at", "miss", "false-alarms-per-hour", "latency", "period", "still-fraction"});
    if (kind == K::contact)
      return Fields(r, map, std::move(context),
                    {"name", "at", "miss", "false-alarms-per-hour", "latency", "period", "open"});
    return Fields(r, map, std::move(context), {"name", "at", "miss", "false-alarms-per-hour", "latency", "period"});
  }
  if (kind == K::motion)
    return Fields(r, map, std::move(context), {"miss", "false-alarms-per-hour", "latency", "period", "still-fraction"});
  if (kind == K::contact)
    return Fields(r, map, std::move(context), {"miss", "false-alarms-per-hour", "latency", "period", "open"});
  return Fields(r, map, std::move(context), {"miss", "false-alarms-per-hour", "latency", "period"});
}

/// A duration: a number with a unit (`500ms`, `2s`, `1.5min`, `1h`) or a bare number of seconds,
/// a whole number of milliseconds from `min_ms` to sim::kMaxSensorDelayMs (an hour).
std::optional<sim::SimTime> duration(FileReader& r, const Entry& e, sim::SimTime min_ms) {
  const std::string what = e.key.text;
  const std::string expected = "expected a duration for " + quote(what) + " (like 2s, 500ms or 1min), got ";
  if (!e.value.IsScalar()) {
    r.error(r.loc(e.value, e.key.loc), expected + yaml::describe_node(e.value));
    return std::nullopt;
  }
  const std::optional<planner::Text> t = r.text(e.value, what, e.key.loc);
  if (!t) return std::nullopt;
  std::string_view s = trim(t->text);
  double unit = 1000.0;  // a bare number is seconds
  for (const auto& [suffix, ms] : std::array<std::pair<std::string_view, double>, 4>{
           {{"ms", 1.0}, {"min", 60'000.0}, {"s", 1000.0}, {"h", 3'600'000.0}}}) {
    if (s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix) {
      unit = ms;
      s = trim(s.substr(0, s.size() - suffix.size()));
      break;
    }
  }
  const std::optional<double> value = read_decimal(s);
  if (!value) {
    r.error(t->loc, expected + quote(t->text));
    return std::nullopt;
  }
  // Compared before rounding, so that no value beyond the range reaches the conversion.
  const double ms = *value * unit;
  if (!(ms >= static_cast<double>(min_ms) && ms <= static_cast<double>(sim::kMaxSensorDelayMs))) {
    r.error(t->loc, quote(what) + " must be from " + std::to_string(min_ms) + " ms to 1h, got " + t->text);
    return std::nullopt;
  }
  if (std::fabs(ms - std::round(ms)) > 1e-6) {
    r.error(t->loc, "expected a whole number of milliseconds for " + quote(what) + ", got " + t->text);
    return std::nullopt;
  }
  return static_cast<sim::SimTime>(std::llround(ms));
}

/// Applies the noise (and kind-specific) fields present in `f` to `m`, each in its range
/// (sim/sensors.h).
void read_model(FileReader& r, Fields& f, KindModel& m) {
  if (auto v = f.optional_in("miss", 0.0, 1.0)) m.noise.miss = v->value;
  if (auto v = f.optional_in("false-alarms-per-hour", 0.0, sim::kMaxFalseAlarmsPerHour))
    m.noise.false_alarms_per_hour = v->value;
  if (const Entry* e = f.find("latency"))
    if (auto v = duration(r, *e, 0)) m.noise.latency_ms = *v;
  if (const Entry* e = f.find("period"))
    if (auto v = duration(r, *e, sim::kMinSensorPeriodMs)) m.noise.period_ms = *v;
  if (auto v = f.optional_in("still-fraction", 0.0, 1.0)) m.still_fraction = v->value;
  if (const Entry* e = f.find("open"))
    if (auto v = duration(r, *e, 0)) m.open_ms = *v;
}

/// One entry of a kind's list: a target name, or {name, at, noise fields...}. `name_at` receives
/// where the name is written (the target, for a derived name).
std::optional<sim::SensorDef> read_sensor(FileReader& r, const YAML::Node& node, sim::SensorKind kind,
                                          KindModel model, const SourceLoc& list_loc, SourceLoc& name_at) {
  const std::string kind_name(sim::to_string(kind));
  sim::SensorDef def;
  def.kind = kind;
  SourceLoc at;
  if (node.IsScalar()) {
    const std::optional<planner::Text> t = r.text(node, kind_name, list_loc);
    if (!t) return std::nullopt;
    def.target = t->text;
    at = t->loc;
  } else if (node.IsMap()) {
    Fields f = kind_fields(r, node, "in a " + kind_name + " sensor", kind, true);
    const std::optional<planner::Text> target = f.required_text("at");
    if (!target) return std::nullopt;
    def.target = target->text;
    at = target->loc;
    if (auto n = f.optional_text("name")) {
      def.name = n->text;
      name_at = n->loc;
    }
    read_model(r, f, model);
  } else {
    r.error(r.loc(node, list_loc), "expected a target name or a map {name, at} for a " + kind_name +
                                       " sensor, got " + yaml::describe_node(node));
    return std::nullopt;
  }
  if (def.name.empty()) {
    def.name = sim::default_sensor_name(kind, def.target);
    name_at = at;
  }
  def.noise = model.noise;
  def.still_fraction = model.still_fraction;
  def.open_ms = model.open_ms;
  def.line = at.line;
  def.col = at.col;
  return def;
}

}  // namespace

void read_scenario_sensors(FileReader& r, const Entry& entry, executor::ScenarioDef& def) {
  if (!r.expect_map(entry.value, "sensors", entry.key.loc, true)) return;
  Fields f(r, entry.value, "in sensors", {"noise", "model", "motion", "pressure", "contact", "appliance"});
  if (auto v = f.optional_in("noise", 0.0, sim::kMaxNoise)) def.noise = v->value;

  std::array<KindModel, sim::kSensorKinds.size()> models;
  for (const sim::SensorKind k : sim::kSensorKinds) models[static_cast<std::size_t>(k)].noise = sim::default_noise(k);
  if (const Entry* m = f.find("model"); m && r.expect_map(m->value, "model", m->key.loc, true)) {
    const Fields kinds(r, m->value, "in sensors: model", {"motion", "pressure", "contact", "appliance"});
    for (const Entry& k : kinds.entries()) {
      const sim::SensorKind kind = *sim::sensor_kind_from_string(k.key.text);  // a known key
      if (!r.expect_map(k.value, k.key.text, k.key.loc, true)) continue;
      Fields kf = kind_fields(r, k.value, "in sensors: model: " + k.key.text, kind, false);
      read_model(r, kf, models[static_cast<std::size_t>(kind)]);
    }
  }

  std::map<std::string, SourceLoc, std::less<>> names;  // where each sensor name is first used
  std::size_t count = 0;
  for (const sim::SensorKind kind : sim::kSensorKinds) {
    const Entry* list = f.find(sim::to_string(kind));
    if (!list || !r.expect_list(list->value, list->key.text, list->key.loc, true) || !list->value.IsSequence())
      continue;
    for (const YAML::Node& node : list->value) {
      // Counted over all kinds and refused at the first sensor too many, before it is read.
      if (++count > sim::kMaxSensors) {
        r.error(r.loc(node, list->key.loc), "more than " + std::to_string(sim::kMaxSensors) +
                                                " sensors: a home may have at most " + std::to_string(sim::kMaxSensors));
        return;
      }
      SourceLoc name_at;
      std::optional<sim::SensorDef> s = read_sensor(r, node, kind, models[static_cast<std::size_t>(kind)],
                                                    r.loc(list->value, list->key.loc), name_at);
      if (!s) continue;
      if (const auto [it, fresh] = names.emplace(s->name, name_at); !fresh) {
        r.error(name_at, "duplicate sensor name " + quote(s->name) + " (first at line " +
                             std::to_string(it->second.line) + ", column " + std::to_string(it->second.col) +
                             "; give one a name: {name: x, at: " + s->target + "})");
        continue;
      }
      def.sensors.push_back(std::move(*s));
    }
  }
}

bool check_scenario_sensors(const ScenarioFile& scenario, const sim::FloorPlan& home, planner::Diagnostics& diags) {
  const std::vector<sim::PlanError> errors = sim::validate_sensors(home, scenario.def.sensors);
  for (const sim::PlanError& e : errors)
    diags.error(e.line > 0 ? SourceLoc{scenario.loc.file, e.line, e.col} : scenario.loc, e.message);
  return errors.empty();
}

}  // namespace cohabit::app
