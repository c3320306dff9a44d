// Reader for `robot-actions:` and `human-actions:`: signatures, preconditions, durations, costs,
// outcomes (or the `effects:` shorthand for one certain outcome) and observations.
#include "app/loader/yaml_sections.h"

#include "planner/duration.h"

namespace cohabit::app::yaml {

using planner::SourceLoc;
using planner::Text;

namespace {

/// `outcomes:` a list of {probability, effects}.
void read_outcomes(FileReader& reader, const Entry& section, std::vector<planner::OutcomeSpec>& out) {
  if (!reader.expect_list(section.value, "outcomes", section.key.loc) || !section.value.IsSequence()) return;
  const SourceLoc list_loc = reader.loc(section.value, section.key.loc);
  for (const YAML::Node& item : section.value) {
    if (!item.IsMap()) {
      reader.error(reader.loc(item, list_loc), "expected a map in 'outcomes', got " + describe_node(item));
      continue;
    }
    Fields f(reader, item, "in outcome", {"probability", "effects"});
    planner::OutcomeSpec outcome;
    outcome.loc = f.loc();
    std::optional<planner::Number> probability = f.required_positive("probability");
    if (const Entry* effects = f.find("effects")) {
      outcome.effects = reader.text_list(effects->value, "effects", effects->key.loc);
    }
    if (!probability) continue;
    outcome.probability = *probability;
    out.push_back(std::move(outcome));
  }
}

/// One entry of `observe:`: a literal string or {literal, when}.
std::optional<planner::ObservationSpec> read_observation(FileReader& reader, const YAML::Node& item,
                                                         const SourceLoc& where) {
  if (item.IsScalar()) {
    std::optional<Text> literal = reader.text(item, "observe", where);
    if (!literal) return std::nullopt;
    return planner::ObservationSpec{std::move(*literal), std::nullopt};
  }
  if (!item.IsMap()) {
    reader.error(reader.loc(item, where),
                 "expected a string or {literal, when} in 'observe', got " + describe_node(item));
    return std::nullopt;
  }
  Fields f(reader, item, "in observation", {"literal", "when"});
  std::optional<Text> literal = f.required_text("literal");
  std::optional<Text> when;
  const Entry* when_entry = f.find("when");
  if (when_entry != nullptr) {
    when = reader.text(when_entry->value, "when", when_entry->key.loc);
    if (!when) return std::nullopt;
  }
  if (!literal) return std::nullopt;
  return planner::ObservationSpec{std::move(*literal), std::move(when)};
}

/// `observe:` a list of observations (a single one is accepted as well).
void read_observations(FileReader& reader, const Entry& section, std::vector<planner::ObservationSpec>& out) {
  if (section.value.IsScalar() || section.value.IsMap()) {
    if (auto o = read_observation(reader, section.value, section.key.loc)) out.push_back(std::move(*o));
    return;
  }
  if (!reader.expect_list(section.value, "observe", section.key.loc) || !section.value.IsSequence()) return;
  const SourceLoc list_loc = reader.loc(section.value, section.key.loc);
  for (const YAML::Node& item : section.value) {
    if (auto o = read_observation(reader, item, list_loc)) out.push_back(std::move(*o));
  }
}

/// `duration:` as a map (docs/planner.md D1): `{20: 0.25, 30: 0.75}` or `{normal: 30, sigma: 6,
/// points: 5}`. The points' ranges and sums are checked by grounding, at the locations kept here.
std::optional<planner::DurationSpec> read_distribution(FileReader& reader, const Entry& entry) {
  planner::DurationSpec d;
  d.loc = reader.loc(entry.value, entry.key.loc);
  if (!reader.at_most(entry.value, "duration", entry.key.loc, 10000, "points")) return std::nullopt;
  bool normal = false;
  for (const auto& kv : entry.value)
    if (kv.first.IsScalar() && kv.first.Scalar() == "normal") normal = true;
  if (normal) {
    Fields f(reader, entry.value, "in a normal duration", {"normal", "sigma", "points"});
    const Entry* mean = f.require("normal");
    const Entry* sigma = f.require("sigma");
    const Entry* count = f.require("points");
    if (mean) d.normal = reader.number(mean->value, "normal", mean->key.loc);
    if (sigma) d.sigma = reader.number_in(sigma->value, "sigma", sigma->key.loc, 0.0, 1e9);
    if (count) {
      if (auto k = reader.whole(count->value, "points", count->key.loc, 1, planner::kMaxDurationPoints))
        d.count = planner::Number{static_cast<double>(*k), reader.loc(count->value, count->key.loc)};
    }
    if (!d.normal || !d.sigma || !d.count) return std::nullopt;
    return d;
  }
  bool ok = true;
  for (const auto& kv : entry.value) {
    const auto m = reader.minutes(kv.first, "duration point", d.loc, true);
    const auto p = reader.number_in(kv.second, "probability of a duration point", reader.loc(kv.first, d.loc), 0.0, 1.0,
                                    true);
    if (!m || !p) {
      ok = false;
      continue;
    }
    d.points.emplace_back(*m, *p);
  }
  if (!ok) return std::nullopt;
  return d;
}

/// One action map; nullopt when a required part is missing or malformed.
std::optional<planner::ActionSpec> read_action(FileReader& reader, const YAML::Node& item, bool human) {
  Fields f(reader, item, human ? "in human action" : "in robot action",
           {"action", "precondition", "duration", "cost", "outcomes", "effects", "observe"});
  planner::ActionSpec action;
  action.loc = f.loc();
  bool ok = true;

  std::optional<Text> signature = f.required_text("action");
  std::optional<Text> duration;
  std::optional<planner::DurationSpec> distribution;
  if (const Entry* d = f.find("duration"); d != nullptr && d->value.IsMap()) {
    distribution = read_distribution(reader, *d);
    ok = signature && distribution;
  } else {
    duration = f.required_text("duration");
    ok = signature && duration;
  }

  if (const Entry* pre = f.find("precondition")) {
    if (human) {
      reader.error(pre->key.loc, "human actions have no precondition");
      ok = false;
    } else {
      action.precondition = reader.text(pre->value, "precondition", pre->key.loc);
      ok = ok && action.precondition;
    }
  }
  if (const Entry* cost = f.find("cost")) {
    action.cost = reader.text(cost->value, "cost", cost->key.loc);
    ok = ok && action.cost;
  }

  const Entry* outcomes = f.find("outcomes");
  const Entry* effects = f.find("effects");
  if (outcomes != nullptr && effects != nullptr) {
    reader.error(effects->key.loc, "use either 'effects' or 'outcomes' in an action, not both");
    ok = false;
  }
  if (outcomes != nullptr) {
    read_outcomes(reader, *outcomes, action.outcomes);
  } else if (effects != nullptr) {
    planner::OutcomeSpec outcome;
    outcome.probability = planner::Number{1.0, effects->key.loc};
    outcome.loc = effects->key.loc;
    outcome.effects = reader.text_list(effects->value, "effects", effects->key.loc);
    action.outcomes.push_back(std::move(outcome));
  }
  if (const Entry* observe = f.find("observe")) read_observations(reader, *observe, action.observations);

  if (!ok) return std::nullopt;
  action.signature = std::move(*signature);
  if (duration) action.duration = std::move(*duration);
  action.distribution = std::move(distribution);
  return action;
}

}  // namespace

void read_actions(FileReader& reader, const Entry& section, bool human, std::vector<planner::ActionSpec>& out) {
  if (!reader.expect_list(section.value, section.key.text, section.key.loc) || !section.value.IsSequence()) return;
  const SourceLoc list_loc = reader.loc(section.value, section.key.loc);
  for (const YAML::Node& item : section.value) {
    if (!item.IsMap()) {
      reader.error(reader.loc(item, list_loc),
                   "expected an action map in '" + section.key.text + "', got " + describe_node(item));
      continue;
    }
    if (auto action = read_action(reader, item, human)) out.push_back(std::move(*action));
  }
}

}  // namespace cohabit::app::yaml
