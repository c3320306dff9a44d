// Frames whose labels never overlap (issue 15): every shipped scenario lived out as `cohabit run`
// lives it, the frame's Scene built as the recorder builds it (app::scene_of), laid out by the
// renderer (the very boxes it draws) and checked: no two labels intersect, no label covers a
// body but the one it names, every label is on the map, the human, the robot and the furniture
// are inside the rooms, clear of the walls. Then every shipped home, crowded on purpose: the
// human at each item in turn, every sensor firing, every room dirty, every appliance on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/frames.h"
#include "app/loader/home_loader.h"
#include "app/runnable_scenario.h"
#include "executor/episode.h"
#include "render/renderer.h"
#include "sim/human.h"
#include "tests/render/map_checks.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;

render::Renderer& renderer() {
  static render::Renderer r;
  return r;
}

/// Files under scenarios/`folder` (sorted) whose text has a top-level `key:` line.
std::vector<std::string> shipped(const std::string& folder, const std::string& key) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(COHABIT_SOURCE_DIR) / folder)) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);)
      if (line.rfind(key + ":", 0) == 0) {
        out.push_back(fs::relative(e.path(), COHABIT_SOURCE_DIR).string());
        break;
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// "0:12:00" of a scene, for messages.
std::string at(const std::string& file, const render::Scene& s) { return file + " at " + render::clock_text(s.clock_ms); }

TEST(FrameLabels, EveryShippedScenarioEveryMinuteAtBothSizes) {
  const std::vector<std::string> files = shipped("scenarios", "scenario");
  ASSERT_GE(files.size(), 3u) << "the shipped scenarios were not found";
  const fs::path cwd = fs::current_path();
  fs::current_path(COHABIT_SOURCE_DIR);  // scenarios name their homes and data relative to the tree
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    planner::Diagnostics diags;
    auto loaded = load_runnable_scenario(file, diags, planner::Termination{});
    ASSERT_TRUE(loaded.has_value()) << file;
    executor::Episode episode(loaded->scenario, executor::EpisodeOptions{});
    const SceneSource source{loaded->scenario.name, episode.recognition()};
    episode.start();
    // The default one frame a minute, as `cohabit run` draws them.
    sim::SimTime next = 0;
    int frames = 0;
    int failures = 0;
    while (true) {
      if (episode.sim().now() >= next) {
        const render::Scene scene = scene_of(episode.sim(), episode.controller(), source);
        for (const auto& [w, h] : {std::pair{960, 640}, std::pair{480, 320}}) {
          const render::MapLayout map = renderer().map_layout(scene, w, h);
          const auto ok = render::test::keeps_the_rules(map, *scene.plan, at(file, scene) + " " + std::to_string(w) + "x" +
                                                                              std::to_string(h));
          EXPECT_TRUE(ok);
          failures += ok ? 0 : 1;
        }
        ++frames;
        next = (episode.sim().now() / 60'000 + 1) * 60'000;
      }
      if (episode.finished() || failures > 5) break;
      episode.step();
    }
    EXPECT_GT(frames, 30) << file;
  }
  fs::current_path(cwd);
}

/// A scene of `plan` as crowded as it gets: every room dirty, every appliance on, every sensor
/// of the home (one per kind and place it can have) firing, the robot at the dock.
render::Scene crowded_scene(const sim::FloorPlan& plan) {
  render::Scene s;
  s.plan = &plan;
  s.title = plan.name;
  for (const sim::Room& r : plan.rooms) s.dirt[r.name] = 12.5;
  for (const sim::Item& i : plan.items) s.appliances_on.insert(i.name);
  if (plan.dock) s.dock = plan.dock->position;
  s.robot = {plan.dock ? plan.dock->position : sim::interior_point(plan.rooms.front().outline), 0.0, 0.17,
             "robot-clean(" + plan.rooms.front().name + ")", 0.5};
  for (const sim::Room& r : plan.rooms)
    s.sensors.push_back({"pir-" + r.name, "motion", sim::interior_point(r.outline), true});
  for (const sim::Item& i : plan.items)
    s.sensors.push_back({"mat-" + i.name, "pressure", i.position, true});
  return s;
}

TEST(FrameLabels, EveryShippedHomeCrowdedWithTheHumanAtEachItem) {
  const std::vector<std::string> homes = shipped("scenarios/homes", "rooms");
  ASSERT_GE(homes.size(), 3u);
  for (const std::string& file : homes) {
    planner::Diagnostics diags;
    const auto plan = load_home_file((fs::path(COHABIT_SOURCE_DIR) / file).string(), diags);
    ASSERT_TRUE(plan.has_value()) << file;
    for (const sim::Item& item : plan->items) {
      render::Scene scene = crowded_scene(*plan);
      // Where the human stands to use the item, as the simulated human does.
      const auto stand = sim::standing_spot(*plan, item.name, 0.25);
      ASSERT_TRUE(stand.has_value()) << item.name;
      scene.human = {stand->at, 0.25, "use " + item.name + " (on the way)"};
      const render::MapLayout map = renderer().map_layout(scene);
      EXPECT_TRUE(render::test::keeps_the_rules(map, *plan, file + ", the human at " + item.name));
    }
  }
}

}  // namespace
}  // namespace cohabit::app
