#include "app/runnable_scenario.h"

#include <memory>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"

namespace cohabit::app {

std::optional<RunnableScenario> load_runnable_scenario(const std::string& path, planner::Diagnostics& diags,
                                                       const planner::Termination& budget) {
  auto file = load_scenario_file(path, diags);
  if (!file || !check_scenario_paths(*file, diags)) return std::nullopt;
  auto plan = load_home_file(file->home, diags);
  std::unique_ptr<planner::Problem> problem = load_grounded_problem_within(file->problem, diags, budget);
  if (!plan || !problem) return std::nullopt;
  const bool one_human = check_scenario_humans(*file, *problem, diags);
  if (!check_scenario_robots(*file, *problem, *plan, diags) || !one_human) return std::nullopt;
  check_scenario_sensors(*file, *plan, diags);
  check_scenario_faults(*file, *plan, *problem, diags);
  check_scenario_recognizer_model(*file, *plan, *problem, diags);
  executor::ScenarioCheck check = executor::check_scenario(*problem, *plan, file->def, scenario_sources(*file), diags);
  if (!diags.ok()) return std::nullopt;
  RunnableScenario out{{file->name, std::move(*problem), std::move(*plan), std::move(file->def), file->until_minutes,
                        file->clock_minutes},
                       file->problem,
                       file->loc,
                       file->agenda_loc.line > 0 ? file->agenda_loc : file->loc,
                       path,
                       file->home,
                       std::move(check)};
  return out;
}

}  // namespace cohabit::app
