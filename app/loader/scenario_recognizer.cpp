#include "app/loader/scenario_recognizer.h"

#include <algorithm>
#include <string>
#include <vector>

#include "planner/suggest.h"

namespace cohabit::app {

using yaml::Entry;
using yaml::Fields;
using yaml::FileReader;

namespace {

// One rule: `{action: NAME, all: [sensor, not sensor, ...], place: ROOM}`.
void read_rule(FileReader& r, const YAML::Node& node, const std::vector<std::string>& sensors,
               executor::RecognizerConfig& out, const planner::SourceLoc& where) {
  const planner::SourceLoc at = r.loc(node, where);
  if (!r.expect_map(node, "a rule", at, false)) return;
  Fields f(r, node, "in rule", {"action", "all", "place"});
  recognition::Rule rule;
  if (auto a = f.required_text("action")) rule.action = a->text;
  if (const Entry* all = f.require("all")) {
    const std::vector<planner::Text> names = r.text_list(all->value, "all", all->key.loc);
    for (const planner::Text& t : names) {
      std::string name = t.text;
      bool value = true;
      if (name.rfind("not ", 0) == 0) {
        value = false;
        name = name.substr(4);
      }
      if (std::find(sensors.begin(), sensors.end(), name) == sensors.end()) {
        r.error(t.loc, "unknown sensor '" + name + "' in rule '" + rule.action + "'" +
                           planner::did_you_mean(name, sensors));
        continue;
      }
      rule.all.push_back({name, value});
    }
    if (names.empty()) r.error(all->key.loc, "a rule needs at least one sensor in 'all'");
  }
  if (auto p = f.optional_text("place")) rule.place = p->text;
  out.rules.push_back(std::move(rule));
}

/// The most names one map of the layer-2 model may hold (activities, or features of one row).
constexpr std::size_t kMaxModelEntries = 10000;

/// A map of names to probabilities, e.g. `{sleep: 0.9, bathe: 0.1}`; `what` names it in errors.
std::vector<executor::GivenValue> read_values(FileReader& r, const YAML::Node& node, const std::string& what,
                                              const planner::SourceLoc& where) {
  std::vector<executor::GivenValue> out;
  if (!r.expect_map(node, what, where, false) || !r.at_most(node, what, where, kMaxModelEntries, "entries")) return out;
  for (const auto& kv : node) {
    const std::optional<planner::Text> key = r.text(kv.first, "a name in " + what, r.loc(node, where));
    if (!key) continue;
    if (auto n = r.number_in(kv.second, key->text, key->loc, 0.0, 1.0))
      out.push_back({key->text, n->value, key->loc.line, key->loc.col});
  }
  return out;
}

// `model:` - layer 2 given (executor/given_model.h); names are checked against the problem and
// the home later (check_scenario_recognizer_model), where they are known.
void read_model(FileReader& r, const Entry& entry, executor::GivenActivityModel& out) {
  if (!r.expect_map(entry.value, "model", entry.key.loc, false)) return;
  Fields f(r, entry.value, "in recognizer model", {"initial", "stay", "otherwise", "emissions", "refine"});
  if (const Entry* b = f.find("refine"))
    if (auto n = r.whole(b->value, "refine", b->key.loc, 0, executor::kMaxRefineIterations))
      out.refine = static_cast<int>(*n);
  if (const Entry* i = f.find("initial")) out.initial = read_values(r, i->value, "initial", i->key.loc);
  if (const Entry* s = f.find("stay")) {
    if (s->value.IsScalar()) {
      if (auto n = r.number_in(s->value, "stay", s->key.loc, 0.0, 1.0)) out.stay_all = n->value;
    } else {
      out.stay = read_values(r, s->value, "stay", s->key.loc);
    }
  }
  if (const Entry* o = f.find("otherwise"))
    if (auto n = r.number_in(o->value, "otherwise", o->key.loc, 0.0, 1.0, true)) {
      if (n->value >= 1.0) r.error(r.loc(o->value, o->key.loc), "'otherwise' must be below 1, got 1");
      else out.otherwise = n->value;
    }
  if (const Entry* e = f.find("emissions")) {
    if (!r.expect_map(e->value, "emissions", e->key.loc, false) ||
        !r.at_most(e->value, "emissions", e->key.loc, kMaxModelEntries, "activities"))
      return;
    for (const auto& kv : e->value) {
      const std::optional<planner::Text> name = r.text(kv.first, "an activity in emissions", r.loc(e->value, e->key.loc));
      if (!name) continue;
      executor::GivenEmission row;
      row.activity = name->text;
      row.line = name->loc.line;
      row.col = name->loc.col;
      row.on = read_values(r, kv.second, "the emissions of '" + name->text + "'", name->loc);
      out.emissions.push_back(std::move(row));
    }
  }
}

}  // namespace

void read_scenario_recognizer(FileReader& r, const Entry& entry, executor::ScenarioDef& def) {
  if (!r.expect_map(entry.value, "recognizer", entry.key.loc)) return;
  Fields f(r, entry.value, "in recognizer", {"kind", "training-days", "training-sigma", "completion-threshold", "monitor", "rules", "model"});
  executor::RecognizerConfig& out = def.recognizer;
  if (auto k = f.optional_text("kind")) {
    if (k->text == "hmm") out.kind = executor::RecognizerConfig::Kind::hmm;
    else if (k->text == "oracle") out.kind = executor::RecognizerConfig::Kind::oracle;
    else r.error(k->loc, "expected 'hmm' or 'oracle' for 'kind', got '" + k->text + "'");
  }
  if (const Entry* d = f.find("training-days"))
    if (auto n = r.whole(d->value, "training-days", d->key.loc, 1, executor::kMaxTrainingDays))
      out.training_days = static_cast<int>(*n);
  if (const Entry* s = f.find("training-sigma"))
    if (auto n = r.number(s->value, "training-sigma", s->key.loc)) {
      if (n->value < 0 || n->value > 1) r.error(r.loc(s->value, s->key.loc), "expected a number in [0, 1] for 'training-sigma'");
      else out.training_sigma = n->value;
    }
  if (const Entry* c = f.find("completion-threshold"))
    if (auto n = r.number(c->value, "completion-threshold", c->key.loc)) {
      if (n->value <= 0.5 || n->value >= 1) r.error(r.loc(c->value, c->key.loc), "expected a number in (0.5, 1) for 'completion-threshold'");
      else out.completion_threshold = n->value;
    }
  if (const Entry* m = f.find("monitor")) {
    if (auto t = r.text(m->value, "monitor", m->key.loc)) {
      if (t->text == "true") out.monitor = true;
      else if (t->text == "false") out.monitor = false;
      else r.error(t->loc, "expected true or false for 'monitor', got '" + t->text + "'");
    }
  }
  if (const Entry* rules = f.find("rules")) {
    std::vector<std::string> sensors;
    for (const sim::SensorDef& s : def.sensors) sensors.push_back(s.name);
    if (r.expect_list(rules->value, "rules", rules->key.loc) &&
        r.at_most(rules->value, "rules", rules->key.loc, executor::kMaxRules, "rules"))
      for (const YAML::Node& rule : rules->value) read_rule(r, rule, sensors, out, rules->key.loc);
  }
  if (const Entry* m = f.find("model")) read_model(r, *m, out.model);
  if (out.kind == executor::RecognizerConfig::Kind::hmm && def.sensors.empty())
    r.error(entry.key.loc, "the hmm recognizer needs sensors: add a 'sensors' section");
}

}  // namespace cohabit::app
