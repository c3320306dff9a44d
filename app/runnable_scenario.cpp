#include "app/runnable_scenario.h"

#include <memory>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"
#include "sim/motion.h"

namespace cohabit::app {

std::optional<RunnableScenario> load_runnable_scenario(const std::string& path, planner::Diagnostics& diags) {
  auto file = load_scenario_file(path, diags);
  if (!file || !check_scenario_paths(*file, diags)) return std::nullopt;
  auto plan = load_home_file(file->home, diags);
  std::unique_ptr<planner::Problem> problem = load_grounded_problem(file->problem, diags);
  if (!plan || !problem) return std::nullopt;
  check_scenario_sensors(*file, *plan, diags);
  // Every activity's place and appliance must be in the home: report them where they are written.
  for (const auto& [action, place] : file->def.places) {
    const planner::SourceLoc& at = file->place_locs.count(action) ? file->place_locs.at(action) : file->loc;
    if (!sim::resolve_place(*plan, place.place))
      diags.error(at, "the home has no room or item '" + place.place + "' (the place of '" + action + "')");
    if (!place.appliance.empty() && !sim::resolve_place(*plan, place.appliance))
      diags.error(at, "the home has no item '" + place.appliance + "' (the appliance of '" + action + "')");
  }
  if (!diags.ok()) return std::nullopt;
  RunnableScenario out{{file->name, std::move(*problem), std::move(*plan), std::move(file->def), file->until_minutes,
                        file->clock_minutes},
                       file->problem,
                       file->loc,
                       file->agenda_loc.line > 0 ? file->agenda_loc : file->loc};
  return out;
}

}  // namespace cohabit::app
