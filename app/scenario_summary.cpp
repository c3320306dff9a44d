#include "app/scenario_summary.h"

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "sim/motion.h"

namespace cohabit::app {

namespace {

std::string clock_text(int minutes) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02d:%02d", minutes / 60 % 24, minutes % 60);
  return buf;
}

std::string reach_text(const executor::AgendaReach& r) {
  using V = executor::AgendaReach::Verdict;
  switch (r.verdict) {
    case V::safe: return "safe";
    case V::undecided: return "not decided";
    case V::cornered: return "cornered after " + std::to_string(r.survived) + " of " + std::to_string(r.actions);
    case V::initial_violation: return "violated at the start";
  }
  return "?";
}

}  // namespace

std::string describe_scenario(const RunnableScenario& loaded) {
  const executor::Scenario& s = loaded.scenario;
  const planner::Problem& p = s.problem;
  const executor::ScenarioDef& def = s.def;
  std::ostringstream out;
  out << "scenario " << (s.name.empty() ? "(unnamed)" : s.name) << ": " << loaded.path << '\n';
  out << "  home     " << loaded.home_path << ": " << s.plan.rooms.size() << " rooms, " << s.plan.doors.size()
      << " doors, " << s.plan.items.size() << " items";
  if (s.plan.dock) out << ", the dock in " << sim::room_name_at(s.plan, s.plan.dock->position);
  out << '\n';
  out << "  problem  " << loaded.problem_path << ": " << p.name << ", " << p.robot_actions.size() << " robot and "
      << p.human_actions.size() << " human actions, " << p.agendas.size() << " agendas, " << p.constraints.size()
      << " interaction constraints, horizon " << p.horizon << " min\n";
  out << "  human    agenda " << def.true_agenda << ", durations "
      << (def.durations.kind == sim::DurationModel::Kind::exact ? "exact" : "normal (sigma " +
                                                                          sim::format_number(def.durations.relative_sigma) + ")")
      << ", seed " << def.seed;
  if (s.clock_minutes) out << ", clock " << clock_text(*s.clock_minutes);
  if (s.until_minutes) out << ", until " << sim::format_number(*s.until_minutes) << " min";
  out << '\n';
  // Where each activity happens, grouped by room, as the planner and the home agree on it.
  std::map<std::string, std::vector<std::string>> by_room;
  double dirt = 0;
  std::size_t appliances = 0;
  for (const auto& [name, place] : def.places) {
    const auto spot = sim::resolve_place(s.plan, place.place);
    by_room[spot && spot->room >= 0 ? s.plan.rooms[static_cast<std::size_t>(spot->room)].name : "?"].push_back(name);
    dirt += place.dirt;
    if (!place.appliance.empty()) ++appliances;
  }
  out << "  activities " << def.places.size() << " (" << appliances << " with an appliance, " << sim::format_number(dirt)
      << " dirt in all), each where the planner has the human, their dirt the planner's effects:\n";
  for (const auto& [room, names] : by_room) {
    out << "    " << room << ":";
    for (const std::string& n : names) out << ' ' << n;
    out << '\n';
  }
  std::map<std::string, std::size_t> kinds;
  for (const sim::SensorDef& d : def.sensors) ++kinds[std::string(sim::to_string(d.kind))];
  out << "  sensors  " << def.sensors.size();
  for (const auto& [kind, n] : kinds) out << (kind == kinds.begin()->first ? " (" : ", ") << n << ' ' << kind;
  out << (kinds.empty() ? "" : ")") << ", noise " << sim::format_number(def.noise) << "; recognizer "
      << executor::to_string(def.recognizer.kind) << '\n';
  out << "  faults   " << def.faults.size() << '\n';
  if (!loaded.check.reach.empty()) {  // not searched with several robots (a note says so)
    out << "  robot's way out (each agenda alone, the planner's semantics):";
    std::size_t beliefs = 0;
    for (const executor::AgendaReach& r : loaded.check.reach) {
      out << ' ' << r.agenda << ' ' << reach_text(r) << (&r == &loaded.check.reach.back() ? "" : ",");
      beliefs += r.beliefs;
    }
    out << " (" << beliefs << " belief situations)\n";
  }
  for (const std::string& note : loaded.check.notes) out << "  note: " << note << '\n';
  out << "consistent: the scenario, its home and its problem agree\n";
  return out.str();
}

}  // namespace cohabit::app
