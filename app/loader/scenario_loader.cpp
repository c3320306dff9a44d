#include "app/loader/scenario_loader.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <tuple>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_expect.h"
#include "app/loader/scenario_faults.h"
#include "app/loader/scenario_recognizer.h"
#include "app/loader/scenario_sensors.h"
#include "app/loader/yaml_loader.h"
#include "app/loader/yaml_reader.h"
#include "executor/episode.h"
#include "executor/home_recognizer.h"
#include "planner/suggest.h"

namespace cohabit::app {

using planner::Diagnostics;
using planner::SourceLoc;

namespace {

/// The most activities a scenario's human may list, and the most dirt one may leave (units).
constexpr std::size_t kMaxActivities = 10'000;
constexpr double kMaxDirt = 1000.0;

using yaml::Entry;
using yaml::Fields;
using yaml::FileReader;

std::string relative_to(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

void read_human(FileReader& r, const Entry& e, ScenarioFile& out) {
  if (!r.expect_map(e.value, "human", e.key.loc, false)) return;
  Fields f(r, e.value, "in human", {"agenda", "durations", "sigma", "activities"});
  if (auto a = f.required_text("agenda")) {
    out.def.true_agenda = a->text;
    out.agenda_loc = a->loc;
  }
  if (auto d = f.optional_text("durations")) {
    if (d->text == "exact") {
      out.def.durations.kind = sim::DurationModel::Kind::exact;
    } else if (d->text == "normal") {
      out.def.durations.kind = sim::DurationModel::Kind::normal;
    } else {
      r.error(d->loc, "expected 'exact' or 'normal' for 'durations', got '" + d->text + "'");
    }
  }
  if (auto s = f.optional_in("sigma", 0.0, sim::kMaxRelativeSigma, true)) out.def.durations.relative_sigma = s->value;
  const Entry* acts = f.require("activities");
  if (acts) out.activities_loc = acts->key.loc;
  if (!acts || !r.at_most(acts->value, "activities", acts->key.loc, kMaxActivities, "activities")) return;
  for (const Entry& a : yaml::named_entries(r, acts->value, "activities", acts->key.loc)) {
    if (!r.expect_map(a.value, "an activity", a.key.loc, false)) continue;
    Fields af(r, a.value, "in activity '" + a.key.text + "'", {"place", "dirt", "drink-request", "appliance"});
    executor::ActivityPlace place;
    executor::ActivitySources& locs = out.activity_locs[a.key.text];
    locs.key = a.key.loc;
    if (auto p = af.required_text("place")) {
      place.place = p->text;
      locs.place = p->loc;
    }
    if (auto n = af.optional_in("dirt", 0.0, kMaxDirt)) {
      place.dirt = n->value;
      locs.dirt = n->loc;
    }
    if (auto d = af.optional_text("drink-request")) {
      if (d->text == "true" || d->text == "false") place.drink_request = d->text == "true";
      else r.error(d->loc, "expected true or false for 'drink-request', got '" + d->text + "'");
    }
    if (auto ap = af.optional_text("appliance")) {
      place.appliance = ap->text;
      locs.appliance = ap->loc;
    }
    out.def.places[a.key.text] = place;
  }
}

}  // namespace

std::optional<ScenarioFile> load_scenario_file(const std::string& path, Diagnostics& diags) {
  const std::optional<std::string> source = yaml::read_file(path);
  if (!source) {
    diags.error({path, 0, 0}, "cannot open file '" + path + "'");
    return std::nullopt;
  }
  return load_scenario_text(path, *source, diags);
}

std::optional<ScenarioFile> load_scenario_text(const std::string& path, const std::string& source, Diagnostics& diags) {
  const std::size_t before = diags.items().size();
  FileReader r(path, source, diags);
  ScenarioFile out;
  out.loc = {path, 1, 1};
  const std::optional<YAML::Node> doc = yaml::load_document(r, source, "a scenario: home, problem, human");
  if (!doc) return std::nullopt;
  try {
    const YAML::Node& root = *doc;
    if (!r.expect_map(root, "the scenario file", out.loc, false)) return std::nullopt;
    Fields f(r, root, "in the scenario file", {"scenario", "home", "problem", "seed", "until", "clock", "human", "sensors", "recognizer", "faults",
                                                    "expect"});
    if (auto n = f.optional_text("scenario")) out.name = n->text;
    if (auto h = f.required_text("home")) {
      out.home = relative_to(path, h->text);
      out.home_loc = h->loc;
    }
    if (auto p = f.required_text("problem")) {
      out.problem = relative_to(path, p->text);
      out.problem_loc = p->loc;
    }
    if (const Entry* s = f.find("seed"))
      if (auto n = r.whole(s->value, "seed", s->key.loc, 0, std::numeric_limits<std::uint64_t>::max())) out.def.seed = *n;
    if (const Entry* u = f.find("until"))
      if (auto n = r.minutes(u->value, "until", u->key.loc, true, executor::kMaxUntilMinutes)) out.until_minutes = n->value;
    if (auto c = f.optional_text("clock")) {
      // HH:MM on a 24-hour clock, e.g. "08:00".
      const std::string& t = c->text;
      const auto digit = [&](std::size_t i) { return i < t.size() && t[i] >= '0' && t[i] <= '9'; };
      const bool shape = t.size() == 5 && digit(0) && digit(1) && t[2] == ':' && digit(3) && digit(4);
      const int hours = shape ? (t[0] - '0') * 10 + (t[1] - '0') : 99;
      const int minutes = shape ? (t[3] - '0') * 10 + (t[4] - '0') : 99;
      if (!shape || hours > 23 || minutes > 59)
        r.error(c->loc, "expected 'clock' as HH:MM on a 24-hour clock (the time of day at minute 0, e.g. \"08:00\"), got '" + t + "'");
      else
        out.clock_minutes = hours * 60 + minutes;
    }
    if (const Entry* h = f.require("human")) read_human(r, *h, out);
    if (const Entry* s = f.find("sensors")) read_scenario_sensors(r, *s, out.def);
    if (const Entry* rec = f.find("recognizer")) read_scenario_recognizer(r, *rec, out.def);
    if (const Entry* faults = f.find("faults")) read_scenario_faults(r, *faults, out.def, out.until_minutes);
    if (const Entry* e = f.find("expect")) read_scenario_expect(r, *e, out.expect);
  } catch (const YAML::Exception& e) {
    diags.error(e.mark.is_null() ? SourceLoc{path, 1, 1} : SourceLoc{path, e.mark.line + 1, e.mark.column + 1},
                "cannot read yaml: " + e.msg);
  }
  if (diags.items().size() != before) return std::nullopt;
  return out;
}

bool check_scenario_recognizer_model(const ScenarioFile& scenario, const sim::FloorPlan& home,
                                     const planner::Problem& problem, planner::Diagnostics& diags) {
  const executor::GivenActivityModel& given = scenario.def.recognizer.model;
  if (!given.any()) return true;
  std::vector<std::string> rooms;
  for (const sim::Room& room : home.rooms) rooms.push_back(room.name);
  executor::RecognizerLayout layout;
  try {
    layout = executor::make_layout(problem, scenario.def.sensors, rooms, scenario.def.recognizer.rules);
  } catch (const std::invalid_argument&) {
    return true;  // the rules are reported where they are read
  }
  bool ok = true;
  for (const executor::GivenModelError& e : executor::check_given_model(given, layout)) {
    diags.error(e.line > 0 ? SourceLoc{scenario.loc.file, e.line, e.col} : scenario.loc, "recognizer model: " + e.message);
    ok = false;
  }
  return ok;
}

bool check_scenario_faults(const ScenarioFile& scenario, const sim::FloorPlan& home, const planner::Problem& problem,
                           planner::Diagnostics& diags) {
  bool ok = true;
  const auto at = [&](const sim::FaultDef& f) {
    return f.line > 0 ? SourceLoc{scenario.loc.file, f.line, f.col} : scenario.loc;
  };
  for (const sim::PlanError& e : sim::validate_faults(home, scenario.def.sensors, scenario.def.faults)) {
    diags.error(e.line > 0 ? SourceLoc{scenario.loc.file, e.line, e.col} : scenario.loc, e.message);
    ok = false;
  }
  std::vector<std::string> activities;
  for (const planner::Action& a : problem.human_actions) activities.push_back(a.name);
  for (const sim::FaultDef& f : scenario.def.faults) {
    if (f.kind != sim::FaultKind::human_lingers || f.target.empty()) continue;
    if (std::find(activities.begin(), activities.end(), f.target) != activities.end()) continue;
    diags.error(at(f), "human-lingers: the problem has no human action '" + f.target + "'" +
                           planner::did_you_mean(f.target, activities) + " (or write 'current')");
    ok = false;
  }
  return ok;
}

bool check_scenario_paths(const ScenarioFile& scenario, planner::Diagnostics& diags) {
  bool ok = true;
  for (const auto& [file, at, what] : {std::tuple{&scenario.home, &scenario.home_loc, "home"},
                                       std::tuple{&scenario.problem, &scenario.problem_loc, "problem"}}) {
    if (yaml::read_file(*file)) continue;
    diags.error(at->line > 0 ? *at : scenario.loc, std::string("cannot open the ") + what + " file '" + *file + "'");
    ok = false;
  }
  return ok;
}

bool check_scenario_humans(const ScenarioFile& scenario, const planner::Problem& problem, planner::Diagnostics& diags) {
  if (problem.human_count() <= 1) return true;
  // The simulated home has one resident (sim::Human) and the recognizer follows one: several
  // humans are planned (docs/planner.md D5), not yet run.
  std::string names;
  for (const planner::ObjectId h : problem.humans)
    names += (names.empty() ? "" : ", ") + problem.objects[static_cast<std::size_t>(h)];
  diags.error(scenario.problem_loc.line > 0 ? scenario.problem_loc : scenario.loc,
              "the problem declares " + std::to_string(problem.human_count()) + " humans (" + names +
                  "), but a scenario runs one: the simulated home has one resident; plan it with "
                  "'cohabit plan' (docs/planner.md D5)");
  return false;
}

bool check_scenario_robots(const ScenarioFile& scenario, const planner::Problem& problem, const sim::FloorPlan& plan,
                           planner::Diagnostics& diags) {
  if (!problem.under_way.empty()) {
    // The simulated robots start every run idle on their spots: a plan made for robots half-way
    // through an action (`robots-under-way`, D6) does not describe them.
    diags.error(scenario.problem_loc.line > 0 ? scenario.problem_loc : scenario.loc,
                "the problem has " + std::to_string(problem.under_way.size()) +
                    " robot(s) under way at its start ('robots-under-way'), but a run starts every robot idle: "
                    "plan it with 'cohabit plan', or leave 'robots-under-way' out (docs/planner.md D6)");
    return false;
  }
  if (!problem.several_robots()) return true;
  try {
    (void)executor::robot_starts(problem, plan, scenario.def.mapping);
  } catch (const executor::ScenarioError& e) {
    diags.error(scenario.problem_loc.line > 0 ? scenario.problem_loc : scenario.loc, e.what());
    return false;
  }
  return true;
}

executor::ScenarioSources scenario_sources(const ScenarioFile& scenario) {
  executor::ScenarioSources out;
  out.file = scenario.loc;
  const auto or_file = [&](const SourceLoc& at) { return at.line > 0 ? at : scenario.loc; };
  out.home = or_file(scenario.home_loc);
  out.problem = or_file(scenario.problem_loc);
  out.agenda = or_file(scenario.agenda_loc);
  out.activities = or_file(scenario.activities_loc);
  out.home_file = scenario.home;
  out.problem_file = scenario.problem;
  out.per_activity = scenario.activity_locs;
  return out;
}

std::optional<ScenarioBundle> load_scenario_bundle(const std::string& path, planner::Diagnostics& diags) {
  auto scenario = load_scenario_file(path, diags);
  if (!scenario || !check_scenario_paths(*scenario, diags)) return std::nullopt;
  auto plan = load_home_file(scenario->home, diags);
  std::unique_ptr<planner::Problem> problem = load_grounded_problem(scenario->problem, diags);
  if (problem) {
    const bool humans = check_scenario_humans(*scenario, *problem, diags);
    if ((plan && !check_scenario_robots(*scenario, *problem, *plan, diags)) || !humans) return std::nullopt;
  }
  if (!plan || !problem || !diags.ok()) return std::nullopt;
  return ScenarioBundle{std::move(*scenario), std::move(*plan), std::move(problem)};
}

}  // namespace cohabit::app
