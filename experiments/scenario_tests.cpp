// Collecting, running and judging the scenarios of `cohabit test` (experiments/scenario_tests.h).
#include "experiments/scenario_tests.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <tuple>

#include "executor/episode.h"
#include "experiments/job_pool.h"

namespace cohabit::experiments {

namespace fs = std::filesystem;

namespace {

/// One run a case selects: unset fields are the scenario's own.
struct RunSpec {
  std::string agenda;
  std::uint64_t seed = 0;
  std::optional<double> noise;
  std::optional<double> sigma;
  std::optional<executor::ControllerKind> controller;
  auto key() const { return std::tuple(agenda, seed, noise, sigma, controller); }
};

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string label_of(const RunSpec& r) {
  std::string out = "agenda " + r.agenda + " seed " + std::to_string(r.seed);
  if (r.noise) out += " noise " + number_text(*r.noise);
  if (r.sigma) out += " sigma " + number_text(*r.sigma);
  if (r.controller) out += " controller " + std::string(executor::to_string(*r.controller));
  return out;
}

/// Every run of a case, agendas outermost, controllers innermost.
std::vector<RunSpec> runs_of(const executor::ExpectCase& c, const executor::Scenario& s) {
  const auto or_own = [](const auto& list, auto own) {
    using T = typename std::decay_t<decltype(list)>::value_type;
    return list.empty() ? std::vector<std::optional<T>>{own} : std::vector<std::optional<T>>(list.begin(), list.end());
  };
  std::vector<RunSpec> out;
  for (const auto& agenda : or_own(c.agendas, std::optional<std::string>(s.def.true_agenda)))
    for (const auto& seed : or_own(c.seeds, std::optional<std::uint64_t>(s.def.seed)))
      for (const auto& noise : or_own(c.noises, std::optional<double>()))
        for (const auto& sigma : or_own(c.sigmas, std::optional<double>()))
          for (const auto& controller : or_own(c.controllers, std::optional<executor::ControllerKind>()))
            out.push_back({*agenda, *seed, noise, sigma, controller});
  return out;
}

/// Records the branches a run took, read from its log once it is over.
class BranchRecorder : public executor::EpisodeObserver {
 public:
  bool on_step(executor::Episode& episode) override {
    if (episode.finished()) branches = executor::branches_taken(episode.sim().log());
    return true;
  }
  std::vector<std::string> branches;
};

/// A run to make: which file, which run of it.
struct Job {
  std::size_t file = 0;
  std::size_t run = 0;
  RunSpec spec;
};

/// A finished run.
struct Done {
  executor::EpisodeResult result;
  std::vector<std::string> branches;
  std::string error;            ///< why the scenario could not be run so ("": it ran)
  std::exception_ptr internal;  ///< a bug: rethrown once the pool is done
};

}  // namespace

std::optional<std::vector<std::string>> scenario_test_files(const std::vector<std::string>& paths, std::string& error) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  const auto add = [&](const fs::path& p) {
    if (seen.insert(p.lexically_normal().string()).second) out.push_back(p.string());
  };
  for (const std::string& path : paths) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
      error = path + ": error: no such file or folder";
      return std::nullopt;
    }
    if (!fs::is_directory(status)) {
      add(path);
      continue;
    }
    std::vector<fs::path> found;
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path& p = it->path();
      if (it->is_regular_file(ec) && (p.extension() == ".yaml" || p.extension() == ".yml")) found.push_back(p);
    }
    if (ec) {
      error = path + ": error: cannot read the folder: " + ec.message();
      return std::nullopt;
    }
    std::sort(found.begin(), found.end());
    for (const fs::path& p : found) add(p);
  }
  return out;
}

ScenarioTestReport run_scenario_tests(const ScenarioTestSpec& spec, const ScenarioTestLoader& load) {
  ScenarioTestReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const auto bad = [&](std::string why) {
    report.outcome = Outcome::BadInput;
    report.message = std::move(why);
    return std::move(report);
  };
  std::string error;
  const auto files = scenario_test_files(spec.paths, error);
  if (!files) return bad(error);
  const std::set<std::string> named(spec.paths.begin(), spec.paths.end());

  // Load everything first: a bad file stops the test before any run.
  std::vector<std::unique_ptr<executor::Scenario>> scenarios;
  std::vector<Job> jobs;
  for (const std::string& path : *files) {
    std::optional<ScenarioUnderTest> loaded = load(path, report.diags);
    if (!loaded) {
      report.outcome = report.diags.budget_stop() ? Outcome::BudgetExhausted : Outcome::BadInput;
      report.message = "cannot load " + path;
      return report;
    }
    if (loaded->kind == ScenarioUnderTest::Kind::not_a_scenario && named.count(path))
      return bad(path + ": error: not a scenario (a scenario has 'home:' and 'human:')");
    ScenarioTestFile file;
    file.path = path;
    file.kind = loaded->kind;
    file.name = fs::path(path).filename().string();
    if (loaded->kind == ScenarioUnderTest::Kind::with_expectations) {
      const executor::Scenario& s = *loaded->scenario;
      if (!s.name.empty()) file.name = s.name;
      std::map<decltype(RunSpec{}.key()), std::size_t> index;
      for (const executor::ExpectCase& c : loaded->expect) {
        for (const RunSpec& r : runs_of(c, s)) {
          if (std::none_of(s.problem.agendas.begin(), s.problem.agendas.end(),
                           [&](const planner::Agenda& a) { return a.name == r.agenda; })) {
            std::string names;
            for (const planner::Agenda& a : s.problem.agendas) names += (names.empty() ? "" : ", ") + a.name;
            return bad(path + ":" + std::to_string(c.line) + ":" + std::to_string(c.col) + ": error: the problem has no agenda '" +
                       r.agenda + "' (it has " + names + ")");
          }
          const auto [at, fresh] = index.emplace(r.key(), file.runs.size());
          if (fresh) {
            file.runs.push_back({label_of(r), "", planner::StopReason::none, 0});
            jobs.push_back({report.files.size(), at->second, r});
          }
          for (const executor::Bound& b : c.bounds) file.checks.push_back({at->second, b, {}});
        }
      }
    }
    scenarios.push_back(std::move(loaded->scenario));
    report.files.push_back(std::move(file));
  }

  // The runs, N at a time; each keeps its result by index, so the order below is the files'.
  std::vector<Done> done(jobs.size());
  std::vector<executor::FirstPlanCache> plans(scenarios.size());
  std::vector<executor::TrainingCache> trainings(scenarios.size());
  run_jobs(jobs.size(), spec.jobs, [&](std::size_t i) {
    const Job& job = jobs[i];
    executor::EpisodeOptions options;
    options.controller = job.spec.controller.value_or(executor::ControllerKind::human_aware);
    options.seed = job.spec.seed;
    options.noise = job.spec.noise;
    options.sigma = job.spec.sigma;
    options.true_agenda = job.spec.agenda;
    options.budget = spec.budget;
    options.plan_cache = &plans[job.file];
    options.training_cache = &trainings[job.file];
    BranchRecorder branches;
    const auto started = std::chrono::steady_clock::now();
    try {
      done[i].result = executor::run_episode(*scenarios[job.file], options, &branches);
      done[i].branches = std::move(branches.branches);
    } catch (const executor::EpisodeError& e) {
      done[i].error = e.what();
    } catch (...) {
      done[i].internal = std::current_exception();
    }
    report.files[job.file].runs[job.run].seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return true;
  });

  for (const Done& d : done)
    if (d.internal) std::rethrow_exception(d.internal);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    ScenarioTestFile& file = report.files[jobs[i].file];
    TestRun& run = file.runs[jobs[i].run];
    const Done& d = done[i];
    if (!d.error.empty()) {
      if (report.outcome != Outcome::Done) continue;
      report.outcome = Outcome::BadInput;
      report.message = file.path + ": error: cannot run [" + run.label + "]: " + d.error;
      continue;
    }
    run.budget = d.result.planning_budget;
    run.stop = d.result.planning_stop;
    for (Check& c : file.checks)
      if (c.run == jobs[i].run) c.verdict = executor::judge(c.bound, executor::measure(d.result, d.branches, c.bound.figure));
  }
  for (ScenarioTestFile& file : report.files) {
    for (const TestRun& r : file.runs) file.seconds += r.seconds;
    for (const Check& c : file.checks) ++(c.verdict.passed ? report.passed : report.failed);
    for (const TestRun& r : file.runs)
      if (!r.budget.empty() && report.outcome == Outcome::Done) {
        report.outcome = Outcome::BudgetExhausted;
        report.message = file.path + " [" + r.label + "]: " + r.budget + " ran out while planning";
        report.stop = r.stop;
      }
  }
  report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace cohabit::experiments
