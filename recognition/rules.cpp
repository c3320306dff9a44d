#include "recognition/rules.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace cohabit::recognition {
namespace {

using NameIndex = std::unordered_map<std::string, std::size_t>;

// Indexes a sensor list, reporting empty and repeated names (the first occurrence keeps its index).
NameIndex index_sensors(const std::vector<std::string>& sensors, std::vector<std::string>& errors) {
  NameIndex index;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    if (sensors[i].empty()) {
      errors.push_back("sensor " + std::to_string(i) + ": empty name");
    } else if (!index.emplace(sensors[i], i).second) {
      errors.push_back("sensor " + std::to_string(i) + ": duplicate sensor '" + sensors[i] + "'");
    }
  }
  return index;
}

void check_size(const std::vector<bool>& sensor_on, std::size_t expected, const char* who) {
  if (sensor_on.size() != expected) {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(sensor_on.size()) +
                                " sensor readings for " + std::to_string(expected) + " sensors");
  }
}

}  // namespace

RuleLayer::RuleLayer(std::vector<std::string> sensors, std::vector<Rule> rules) : sensors_(std::move(sensors)) {
  const NameIndex sensor_index = index_sensors(sensors_, errors_);
  for (std::size_t r = 0; r < rules.size(); ++r) {
    Rule& rule = rules[r];
    const std::string where = "rule " + std::to_string(r + 1) + " (" + rule.action + ")";
    if (rule.action.empty()) {
      errors_.push_back("rule " + std::to_string(r + 1) + ": no action name");
      continue;
    }
    // The action gets its index even when the rule is broken, so names() does not depend on
    // which rules are valid.
    auto it = std::find(names_.begin(), names_.end(), rule.action);
    const auto action = static_cast<std::size_t>(it - names_.begin());
    if (it == names_.end()) names_.push_back(rule.action);

    Compiled compiled{action, {}, std::move(rule.place)};
    bool valid = true;
    if (rule.all.empty() && !compiled.place) {
      errors_.push_back(where + ": no condition (it would hold in every slice)");
      valid = false;
    }
    if (compiled.place && compiled.place->empty()) {
      errors_.push_back(where + ": empty place");
      valid = false;
    }
    for (const Condition& c : rule.all) {
      auto found = sensor_index.find(c.sensor);
      if (found == sensor_index.end()) {
        errors_.push_back(where + ": unknown sensor '" + c.sensor + "'");
        valid = false;
        continue;
      }
      auto same = std::find_if(compiled.all.begin(), compiled.all.end(),
                               [&](const Literal& l) { return l.sensor == found->second; });
      if (same == compiled.all.end()) {
        compiled.all.push_back({found->second, c.value});
      } else if (same->value != c.value) {
        errors_.push_back(where + ": sensor '" + c.sensor + "' required both on and off (it can never hold)");
        valid = false;
      }
    }
    if (valid) rules_.push_back(std::move(compiled));
  }
}

std::optional<std::size_t> RuleLayer::index_of(std::string_view name) const {
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names_.begin());
}

std::vector<bool> RuleLayer::evaluate(const std::vector<bool>& sensor_on, std::string_view place) const {
  check_size(sensor_on, sensors_.size(), "RuleLayer::evaluate");
  std::vector<bool> holds(names_.size(), false);
  for (const Compiled& rule : rules_) {
    if (holds[rule.action]) continue;  // already true through another rule
    if (rule.place && (place.empty() || *rule.place != place)) continue;
    const bool all = std::all_of(rule.all.begin(), rule.all.end(),
                                 [&](const Literal& l) { return sensor_on[l.sensor] == l.value; });
    if (all) holds[rule.action] = true;
  }
  return holds;
}

PlaceTracker::PlaceTracker(std::vector<std::string> sensors, std::vector<MotionSensor> motion,
                           PlaceConfirmation confirm)
    : sensor_count_(sensors.size()), confirm_(confirm) {
  if (confirm_.onsets < 1) errors_.push_back("place confirmation: at least one onset");
  if (confirm_.window_ms < 0 || confirm_.held_ms < 0) errors_.push_back("place confirmation: negative window");
  const NameIndex sensor_index = index_sensors(sensors, errors_);
  std::vector<bool> used(sensors.size(), false);
  for (std::size_t m = 0; m < motion.size(); ++m) {
    const std::string where = "motion sensor " + std::to_string(m + 1) + " (" + motion[m].sensor + ")";
    auto found = sensor_index.find(motion[m].sensor);
    if (found == sensor_index.end()) {
      errors_.push_back(where + ": unknown sensor '" + motion[m].sensor + "'");
    } else if (motion[m].room.empty()) {
      errors_.push_back(where + ": no room");
    } else if (used[found->second]) {
      errors_.push_back(where + ": sensor listed twice");
    } else {
      used[found->second] = true;
      watches_.push_back({found->second, std::move(motion[m].room)});
    }
  }
  was_on_.assign(watches_.size(), false);
  onsets_.assign(watches_.size(), {});
  on_since_.assign(watches_.size(), 0);
}

const std::string& PlaceTracker::update(const std::vector<bool>& sensor_on, std::int64_t now_ms) {
  check_size(sensor_on, sensor_count_, "PlaceTracker::update");
  const auto needed = static_cast<std::size_t>(std::max(1, confirm_.onsets));
  const Watch* fired = nullptr;
  for (std::size_t w = 0; w < watches_.size(); ++w) {
    const bool on = sensor_on[watches_[w].sensor];
    const bool onset = on && !was_on_[w];
    was_on_[w] = on;
    if (onset) on_since_[w] = now_ms;
    if (watches_[w].room == place_) continue;
    const bool held = on && !onset && confirm_.held_ms > 0 && !onsets_[w].empty() &&
                      now_ms - on_since_[w] >= confirm_.held_ms;
    if (!onset && !held) continue;
    bool confirmed = needed == 1 || place_.empty() || held;
    if (!confirmed) {
      std::vector<std::int64_t>& times = onsets_[w];
      times.push_back(now_ms);
      // Only the onsets within the window count; `needed` of them move the place.
      std::erase_if(times, [&](std::int64_t t) { return now_ms - t > confirm_.window_ms; });
      confirmed = times.size() >= needed;
    }
    if (confirmed && !fired) fired = &watches_[w];
  }
  if (fired) {
    place_ = fired->room;
    for (auto& times : onsets_) times.clear();
  }
  return place_;
}

void PlaceTracker::reset() {
  place_.clear();
  was_on_.assign(watches_.size(), false);
  onsets_.assign(watches_.size(), {});
  on_since_.assign(watches_.size(), 0);
}

}  // namespace cohabit::recognition
