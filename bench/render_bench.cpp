// Rendering speed: frames of the paper's 5-hour PEIS-Home morning at 960 x 640, drawing only,
// PNG encoding only (several zlib and filter settings, to choose the defaults), and both; and the
// whole morning's 301 frames as `cohabit run` takes them. Figures in docs/render.md.
//
// The scenes come from a real run: the morning is planned and simulated once, and a Scene is
// recorded every simulated minute (positions, dirt, appliances, the robot's command, the human's
// activity), so the frames drawn are the frames `cohabit run` writes, give or take the panel.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "app/loader/scenario_loader.h"
#include "bench/planned_morning.h"
#include "executor/policy_controller.h"
#include "executor/scenario_setup.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "render/png.h"
#include "render/renderer.h"

namespace {

using namespace cohabit;

/// The morning's plan and one Scene per simulated minute, made once.
struct Morning {
  sim::FloorPlan plan;
  std::vector<render::Scene> scenes;
};

const Morning& morning() {
  static const Morning m = [] {
    const bench::PlannedMorning planned = bench::planned_morning();
    const app::ScenarioFile* scenario = &planned.bundle.scenario;
    const sim::FloorPlan* plan = &planned.bundle.plan;
    const planner::Problem* problem = planned.bundle.problem.get();
    const planner::Search& search = *planned.search;
    const planner::Policy& policy = planned.policy;
    Morning out;
    out.plan = *plan;
    sim::HomeSim sim(*plan, executor::make_home_sim_def(*problem, *plan, scenario->def));
    executor::PolicyController controller(search, policy, sim);
    controller.start();
    for (sim::SimTime t = 0; t <= 300 * 60'000; t += 60'000) {
      sim.run_until(t);
      render::Scene s;
      s.title = scenario->name;
      s.clock_ms = sim.now();
      s.dirt = sim.state().dirt;
      s.appliances_on = sim.state().appliances_on;
      if (plan->dock) s.dock = plan->dock->position;
      s.robot = {sim.world().position(sim::Agent::robot), sim.world().heading(sim::Agent::robot),
                 sim.world().radius(sim::Agent::robot), sim.robot().command(), sim.battery()};
      s.human = {sim.world().position(sim::Agent::human), sim.world().radius(sim::Agent::human),
                 sim.state().human_activity};
      s.panel.policy_node = "node " + std::to_string(controller.nodes_visited().back());
      s.panel.extra_lines = {"run: running"};
      out.scenes.push_back(std::move(s));
    }
    for (render::Scene& s : out.scenes) s.plan = &out.plan;
    return out;
  }();
  return m;
}

render::Renderer& renderer() {
  static render::Renderer r;
  return r;
}

void BM_DrawFrame(benchmark::State& state) {
  const Morning& m = morning();
  render::Image image;
  std::size_t i = 0;
  for (auto _ : state) {
    renderer().draw_frame(m.scenes[i++ % m.scenes.size()], 960, 640, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond);

/// The map's label layout alone (render/map_layout.h), part of every BM_DrawFrame.
void BM_LayoutMap(benchmark::State& state) {
  const Morning& m = morning();
  std::size_t i = 0;
  for (auto _ : state) {
    const render::MapLayout map = renderer().map_layout(m.scenes[i++ % m.scenes.size()], 960, 640);
    benchmark::DoNotOptimize(map.labels.data());
  }
}
BENCHMARK(BM_LayoutMap)->Unit(benchmark::kMicrosecond);

/// Encodes a frame of the morning with the settings given as arguments:
/// level, filter (PngOptions::Filter), strategy (PngOptions::Strategy).
void BM_EncodePng(benchmark::State& state) {
  const Morning& m = morning();
  const render::Image image = renderer().draw_frame(m.scenes[150]);
  render::PngOptions options;
  options.level = static_cast<int>(state.range(0));
  options.filter = static_cast<render::PngOptions::Filter>(state.range(1));
  options.strategy = static_cast<render::PngOptions::Strategy>(state.range(2));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = render::encode_png(image, options);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}
// The default (level 1, no filter, standard strategy) first, then the alternatives measured.
BENCHMARK(BM_EncodePng)
    ->ArgNames({"level", "filter", "strategy"})
    ->Args({1, 0, 0})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Args({1, 1, 2})
    ->Args({1, 2, 2})
    ->Args({1, 4, 0})
    ->Args({3, 0, 0})
    ->Args({6, 4, 0})
    ->Unit(benchmark::kMillisecond);

void BM_DrawAndEncode(benchmark::State& state) {
  const Morning& m = morning();
  render::Image image;
  std::size_t i = 0;
  for (auto _ : state) {
    renderer().draw_frame(m.scenes[i++ % m.scenes.size()], 960, 640, image);
    const std::string png = render::encode_png(image);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_DrawAndEncode)->Unit(benchmark::kMillisecond);

/// Every frame of the morning (0 .. 300 minutes), drawn and encoded: what the frames add to
/// `cohabit run scenarios/peis-home/morning.yaml` besides writing the files.
void BM_Morning301Frames(benchmark::State& state) {
  const Morning& m = morning();
  render::Image image;
  for (auto _ : state) {
    for (const render::Scene& s : m.scenes) {
      renderer().draw_frame(s, 960, 640, image);
      const std::string png = render::encode_png(image);
      benchmark::DoNotOptimize(png.data());
    }
  }
  state.counters["frames"] = static_cast<double>(m.scenes.size());
}
BENCHMARK(BM_Morning301Frames)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
