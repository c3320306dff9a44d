// Planner throughput: belief situations expanded per second on the shipped mid-sized vacuum
// problem (scenarios/vacuum/mid.yaml) and on the two examples, with and without pruning and
// search control; and the shipped problems with uncertain durations (docs/planner.md D1-D2), with
// their belief situations and the search's peak memory. Run: build/bench/bench_planner_bench  (figures recorded in docs/planner.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "app/loader/yaml_loader.h"
#include "planner/grounding.h"
#include "planner/search.h"

namespace {

using namespace cohabit;

std::unique_ptr<planner::Problem> load(const std::string& rel) {
  planner::Diagnostics diags;
  const std::string path = std::string(COHABIT_SOURCE_DIR) + "/" + rel;
  auto spec = app::load_problem_file(path, diags);
  std::unique_ptr<planner::Problem> p;
  if (spec) p = planner::ground(*spec, diags);
  if (!p) {
    diags.sort();
    std::cerr << diags.format();
    std::abort();
  }
  return p;
}

void run(benchmark::State& state, const char* file, bool prune, bool control) {
  auto problem = load(file);
  std::uint64_t expanded = 0;
  std::size_t peak = 0;
  for (auto _ : state) {
    planner::SearchOptions opt;
    opt.prune = prune;
    opt.use_control = control;
    planner::Search search(*problem, opt);
    search.solve();
    expanded += search.stats().expanded;
    peak = std::max(peak, search.stats().peak_bytes);
    benchmark::DoNotOptimize(search.node(search.root()).value);
  }
  state.counters["expanded/s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
  state.counters["expanded"] = static_cast<double>(expanded) / static_cast<double>(state.iterations());
  state.counters["peak_MB"] = static_cast<double>(peak) / 1e6;
}

void BM_VacuumMid(benchmark::State& s) { run(s, "scenarios/vacuum/mid.yaml", true, false); }
void BM_VacuumMidBruteForce(benchmark::State& s) { run(s, "scenarios/vacuum/mid.yaml", false, false); }
void BM_VacuumMidDomain(benchmark::State& s) { run(s, "scenarios/vacuum/mid.yaml", true, true); }
void BM_VacuumExample(benchmark::State& s) { run(s, "scenarios/vacuum/example.yaml", true, false); }
void BM_TableExample(benchmark::State& s) { run(s, "scenarios/moving-table/example.yaml", true, false); }
void BM_ThreeRoomsUncertain(benchmark::State& s) { run(s, "scenarios/three-rooms/uncertain.yaml", true, false); }
void BM_TestRunUncertain(benchmark::State& s) { run(s, "scenarios/peis-home/test-run-uncertain.yaml", true, false); }
void BM_ThreeRoomsRobotUncertain(benchmark::State& s) { run(s, "scenarios/three-rooms/robot-uncertain.yaml", true, false); }
void BM_TwoResidents(benchmark::State& s) { run(s, "scenarios/three-rooms/two-residents.yaml", true, false); }
void BM_TwoResidentsUncertain(benchmark::State& s) { run(s, "scenarios/three-rooms/two-residents-uncertain.yaml", true, false); }
void BM_TwoRobots(benchmark::State& s) { run(s, "scenarios/three-rooms/two-robots.yaml", true, false); }
void BM_TwoResidentsTwoRobots(benchmark::State& s) { run(s, "scenarios/peis-home/two-residents-two-robots.yaml", true, false); }

BENCHMARK(BM_VacuumMid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VacuumMidBruteForce)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VacuumMidDomain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VacuumExample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TableExample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThreeRoomsUncertain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TestRunUncertain)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ThreeRoomsRobotUncertain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TwoResidents)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TwoResidentsUncertain)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TwoRobots)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TwoResidentsTwoRobots)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
