// Reading a scenario's `faults:` section.
#include "app/loader/scenario_faults.h"

#include <algorithm>
#include <string>
#include <vector>

#include "executor/episode.h"
#include "planner/suggest.h"

namespace cohabit::app {

using yaml::Entry;
using yaml::Fields;
using yaml::FileReader;

namespace {

constexpr sim::SimTime kMsPerMinute = 60'000;

/// The kind's own key besides `kind` and `at`.
const char* target_key(sim::FaultKind kind) {
  switch (kind) {
    case sim::FaultKind::block_door: return "door";
    case sim::FaultKind::kill_sensor: return "sensor";
    case sim::FaultKind::human_lingers: return "activity";
    case sim::FaultKind::stall_wheels: return "";
  }
  return "";
}

void read_fault(FileReader& r, const YAML::Node& node, const planner::SourceLoc& list_at, executor::ScenarioDef& def,
                std::optional<double> until_minutes) {
  const planner::SourceLoc at = r.loc(node, list_at);
  if (!r.expect_map(node, "a fault", at, false)) return;
  // Every key any kind takes, so that the kind's check below can say which key belongs elsewhere.
  Fields f(r, node, "in a fault", {"kind", "at", "minutes", "door", "sensor", "activity", "until"});
  const std::optional<planner::Text> kind_text = f.required_text("kind");
  if (!kind_text) return;
  const std::optional<sim::FaultKind> kind = sim::fault_kind_from_string(kind_text->text);
  if (!kind) {
    std::vector<std::string> names;
    for (const sim::FaultKind k : sim::kFaultKinds) names.emplace_back(sim::to_string(k));
    r.error(kind_text->loc, "unknown fault kind '" + kind_text->text + "'" + planner::did_you_mean(kind_text->text, names) +
                                " (expected block-door, kill-sensor, stall-wheels or human-lingers)");
    return;
  }
  sim::FaultDef fault;
  fault.kind = *kind;
  fault.line = at.line;
  fault.col = at.col;
  bool ok = true;
  const std::string own = target_key(*kind);
  for (const char* key : {"door", "sensor", "activity"})
    if (own != key)
      if (const Entry* e = f.find(key)) {
        r.error(e->key.loc, "'" + std::string(key) + "' is not a key of a " + kind_text->text + " fault");
        ok = false;
      }
  const bool dies = *kind == sim::FaultKind::kill_sensor;
  if (const Entry* e = f.find(dies ? "minutes" : "until")) {
    r.error(e->key.loc, "'" + e->key.text + "' is not a key of a " + kind_text->text + " fault" +
                            (dies ? " (a sensor dies at 'at' and, with 'until', comes back then)" : " (it lasts 'minutes')"));
    ok = false;
  }
  const double latest = until_minutes.value_or(executor::kMaxUntilMinutes);
  double start = 0;
  if (const Entry* e = (*kind == sim::FaultKind::human_lingers ? f.find("at") : f.require("at"))) {
    if (auto n = r.minutes(e->value, "at", e->key.loc, false, executor::kMaxUntilMinutes)) {
      start = n->value;
      if (until_minutes && start >= *until_minutes) {
        r.error(n->loc, "'at' is minute " + e->value.Scalar() + ", but the run ends at minute " +
                            std::to_string(static_cast<long long>(*until_minutes)) + " ('until')");
        ok = false;
      }
    } else {
      ok = false;
    }
  }
  fault.at_ms = static_cast<sim::SimTime>(start) * kMsPerMinute;
  if (!dies) {
    if (const Entry* e = f.require("minutes")) {
      if (auto n = r.minutes(e->value, "minutes", e->key.loc, true, executor::kMaxUntilMinutes))
        fault.duration_ms = static_cast<sim::SimTime>(n->value) * kMsPerMinute;
      else
        ok = false;
    } else {
      ok = false;
    }
  } else {
    fault.duration_ms = 0;  // for good
    if (const Entry* e = f.find("until")) {
      if (auto n = r.minutes(e->value, "until", e->key.loc, true, latest)) {
        if (n->value <= start) {
          r.error(n->loc, "'until' must come after 'at' (minute " + std::to_string(static_cast<long long>(start)) +
                              "), got " + e->value.Scalar());
          ok = false;
        } else {
          fault.duration_ms = static_cast<sim::SimTime>(n->value - start) * kMsPerMinute;
        }
      } else {
        ok = false;
      }
    }
  }
  if (!own.empty()) {
    const std::optional<planner::Text> target =
        *kind == sim::FaultKind::human_lingers ? f.optional_text(own) : f.required_text(own);
    if (*kind == sim::FaultKind::human_lingers && !target && !f.find(own)) {
      fault.target.clear();  // the current activity
    } else if (!target) {
      ok = false;
    } else {
      fault.target = target->text == "current" && *kind == sim::FaultKind::human_lingers ? "" : target->text;
      fault.line = target->loc.line;  // later checks (the door, the activity) point at the name
      fault.col = target->loc.col;
    }
    if (*kind == sim::FaultKind::kill_sensor && target) {
      std::vector<std::string> names;
      for (const sim::SensorDef& s : def.sensors) names.push_back(s.name);
      if (std::find(names.begin(), names.end(), target->text) == names.end()) {
        r.error(target->loc, "kill-sensor: the scenario has no sensor '" + target->text + "'" +
                                 planner::did_you_mean(target->text, names) +
                                 (names.empty() ? " (it has no 'sensors' section)" : ""));
        ok = false;
      }
    }
  }
  if (*kind == sim::FaultKind::human_lingers && fault.target.empty() && !f.find("at")) {
    r.error(f.loc(), "a human-lingers fault in the current activity needs 'at' (when she lingers)");
    ok = false;
  }
  if (ok) def.faults.push_back(std::move(fault));
}

}  // namespace

void read_scenario_faults(FileReader& r, const Entry& entry, executor::ScenarioDef& def, std::optional<double> until_minutes) {
  if (!r.expect_list(entry.value, "faults", entry.key.loc, true) || !entry.value.IsSequence()) return;
  if (!r.at_most(entry.value, "faults", entry.key.loc, kMaxFaults, "faults")) return;
  for (const YAML::Node& node : entry.value) read_fault(r, node, entry.key.loc, def, until_minutes);
}

}  // namespace cohabit::app
