// Timing drift: how often the robot shares a room with the human when her activities run shorter
// or longer than planned (docs/executor.md, "Timing drift"). Every (sigma, noise, agenda, seed)
// is one in-process episode (executor::run_episode) of a scenario, spread over the cores; the
// figures per (sigma, noise) are printed as a Markdown table.
//
//   build/bench/bench_timing_drift [--scenario F] [--seeds 21-40] [--sigma 0.1,0.2,0.3]
//                                  [--noise 0,1,2] [--agendas A1] [--controller human-aware]
//                                  [--jobs N] [--runs]   (--runs: one line per episode too)
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/loader/scenario_loader.h"
#include "executor/episode.h"

namespace {

using cohabit::executor::ControllerKind;
using cohabit::executor::EpisodeOptions;
using cohabit::executor::EpisodeResult;

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "bench_timing_drift: " << why << "\n";
  std::exit(2);
}

double number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') usage("expected a number, got '" + text + "'");
  return v;
}

struct Cell {
  double sigma;
  double noise;
  std::string agenda;
  std::uint64_t seed;
  EpisodeResult result;
};

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/morning.yaml";
  std::uint64_t first = 21, last = 40;
  std::vector<double> sigmas{0.1, 0.2, 0.3}, noises{0, 1, 2};
  std::vector<std::string> agendas{"A1"};
  ControllerKind controller = ControllerKind::human_aware;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool per_run = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--scenario") scenario_path = value();
    else if (a == "--seeds") {
      const std::string s = value();
      const auto dash = s.find('-');
      first = static_cast<std::uint64_t>(number(s.substr(0, dash)));
      last = dash == std::string::npos ? first : static_cast<std::uint64_t>(number(s.substr(dash + 1)));
      if (last < first) usage("--seeds FIRST-LAST with FIRST <= LAST");
    } else if (a == "--sigma") {
      sigmas.clear();
      for (const std::string& s : split(value())) sigmas.push_back(number(s));
    } else if (a == "--noise") {
      noises.clear();
      for (const std::string& s : split(value())) noises.push_back(number(s));
    } else if (a == "--agendas") agendas = split(value());
    else if (a == "--controller") {
      const auto k = cohabit::executor::controller_from_string(value());
      if (!k) usage("unknown controller");
      controller = *k;
    } else if (a == "--jobs") jobs = static_cast<int>(number(value()));
    else if (a == "--runs") per_run = true;
    else usage("unknown argument " + a);
  }
  cohabit::planner::Diagnostics diags;
  auto bundle = cohabit::app::load_scenario_bundle(scenario_path, diags);
  if (!bundle) {
    std::cerr << diags.format();
    return 2;
  }
  const cohabit::executor::Scenario scenario{bundle->scenario.name, *bundle->problem, bundle->plan,
                                             bundle->scenario.def, bundle->scenario.until_minutes,
                                             bundle->scenario.clock_minutes};
  std::vector<Cell> cells;
  for (const double sigma : sigmas)
    for (const double noise : noises)
      for (const std::string& agenda : agendas)
        for (std::uint64_t seed = first; seed <= last; ++seed) cells.push_back({sigma, noise, agenda, seed, {}});
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(std::max(1, jobs)));
  tbb::parallel_for(std::size_t{0}, cells.size(), [&](std::size_t i) {
    Cell& c = cells[i];
    EpisodeOptions o;
    o.controller = controller;
    o.sigma = c.sigma;
    o.noise = c.noise;
    o.true_agenda = c.agenda;
    o.seed = c.seed;
    c.result = cohabit::executor::run_episode(scenario, o);
  });

  std::printf("%s, controller %s, agendas", scenario.name.c_str(), std::string(to_string(controller)).c_str());
  for (const std::string& a : agendas) std::printf(" %s", a.c_str());
  std::printf(", seeds %llu-%llu\n\n", static_cast<unsigned long long>(first), static_cast<unsigned long long>(last));
  if (per_run) {
    std::printf("| sigma | noise | agenda | seed | outcome | degree | shared min | violation s | replans |\n|---|---|---|---|---|---|---|---|---|\n");
    for (const Cell& c : cells)
      std::printf("| %.2f | %.1f | %s | %llu | %s | %.2f | %.2f | %lld | %zu |\n", c.sigma, c.noise, c.agenda.c_str(),
                  static_cast<unsigned long long>(c.seed), std::string(to_string(c.result.outcome)).c_str(),
                  c.result.success_degree, c.result.shared_room_minutes,
                  static_cast<long long>(c.result.constraint_violation_seconds), c.result.replan_count);
    std::printf("\n");
  }
  std::printf("| sigma | noise | runs | sharing any time | sharing > 1 min | mean shared min | max shared min | "
              "mean violation s | mean success degree | mean replans |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const double sigma : sigmas)
    for (const double noise : noises) {
      int runs = 0, any = 0, over = 0;
      double shared = 0, worst = 0, violation = 0, degree = 0, replans = 0;
      for (const Cell& c : cells) {
        if (c.sigma != sigma || c.noise != noise) continue;
        ++runs;
        const double m = c.result.shared_room_minutes;
        any += m > 0;
        over += m > 1.0;
        shared += m;
        worst = std::max(worst, m);
        violation += static_cast<double>(c.result.constraint_violation_seconds);
        degree += c.result.success_degree;
        replans += static_cast<double>(c.result.replan_count);
      }
      const double n = std::max(1, runs);
      std::printf("| %.2f | %.1f | %d | %d / %d | %d / %d | %.2f | %.2f | %.1f | %.3f | %.1f |\n", sigma, noise, runs, any,
                  runs, over, runs, shared / n, worst, violation / n, degree / n, replans / n);
    }
  return 0;
}
