// What a `cohabit` process costs before it plans anything: `cohabit plan` on a one-action problem
// (bench/data/one-action.yaml), the whole process from exec to exit, CPU time of the child
// (user + system, from wait4's rusage) as the iteration time. Figures in docs/sweeps.md.
//
// Side by side: the same binary with libOSMesa preloaded, which is what every process paid
// while render/ linked OSMesa (the drawing stack, LLVM among it, was mapped and relocated at
// start); render/ now opens it only when the first picture is drawn (render/gl_api.h).
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_api.h"

extern char** environ;

namespace {

/// Runs `argv` with `extra_env` added to the environment, output to /dev/null; returns the
/// child's CPU seconds. Throws when it cannot start or does not exit 0.
double child_cpu_seconds(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  for (const std::string& e : extra_env) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) throw std::runtime_error("wait4: " + std::string(std::strerror(errno)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(argv[0] + " did not exit 0");
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void run(benchmark::State& state, const std::vector<std::string>& extra_env) {
  const std::vector<std::string> argv = {COHABIT_BINARY, "plan", COHABIT_SOURCE_DIR "/bench/data/one-action.yaml"};
  double total = 0.0;
  for (auto _ : state) {
    const double cpu = child_cpu_seconds(argv, extra_env);
    total += cpu;
    state.SetIterationTime(cpu);
  }
  state.counters["child_cpu_ms"] =
      benchmark::Counter(total * 1e3 / static_cast<double>(state.iterations()));
}

void BM_PlanOneAction(benchmark::State& state) { run(state, {}); }

void BM_PlanOneActionWithOsMesaPreloaded(benchmark::State& state) {
  run(state, {std::string("LD_PRELOAD=") + cohabit::render::gl_library_name()});
}

}  // namespace

BENCHMARK(BM_PlanOneAction)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PlanOneActionWithOsMesaPreloaded)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
