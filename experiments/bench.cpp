// The run loop of `cohabit bench` (experiments/bench.h): collect the problems, skip the runs
// results.csv already holds (--resume), solve the rest over worker threads (hardest cells first, so
// the longest runs do not all start last), append each finished run, then write the summary and
// the plot.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "experiments/bench.h"
#include "experiments/file_io.h"
#include "experiments/parameters.h"
#include "planner/evaluator.h"
#include "planner/policy.h"
#include "planner/search.h"

namespace cohabit::experiments {

namespace fs = std::filesystem;

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

/// One run to do.
struct Task {
  const GeneratedProblem* problem;
  std::string control;
};

/// Loads, grounds and solves `path` with `control`, and checks the policy independently.
bool run_one(const ProblemLoader& load_problem, const std::string& path, const GeneratedProblem& p,
             const std::string& control, double max_seconds, std::size_t max_bytes, RunRecord& r, std::string& error) {
  planner::Diagnostics diags;
  const std::unique_ptr<planner::Problem> problem = load_problem(path, diags);
  if (!problem || !diags.ok()) {
    diags.sort();
    error = diags.format();
    return false;
  }
  planner::SearchOptions opt;
  opt.use_control = control == "domain";
  opt.prune = true;  // exact: only options that cannot change the result are skipped
  opt.success_threshold.reset();
  planner::Termination budget;
  if (max_seconds > 0) budget.max_seconds = max_seconds;
  if (max_bytes > 0) budget.max_bytes = max_bytes;

  planner::Search search(*problem, opt);
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_seconds();
  const planner::SearchStatus status = search.solve(budget);
  const double cpu1 = thread_cpu_seconds();
  const auto wall1 = std::chrono::steady_clock::now();
  const planner::Policy policy = planner::extract_policy(search);
  const planner::PolicyCheck check = planner::check_policy(policy, search);

  r.file = p.file;
  r.agendas = p.key.agendas;
  r.events = p.key.events;
  r.control = control;
  r.cpu_seconds = cpu1 - cpu0;
  r.wall_seconds = std::chrono::duration<double>(wall1 - wall0).count();
  r.expanded = search.stats().expanded;
  r.value = policy.root().value;
  r.cost = policy.root().cost;
  r.status = planner::to_string(status);
  r.peak_bytes = search.stats().peak_bytes;
  r.verified = check.ok ? "yes" : "no";
  if (!check.ok && !check.problems.empty())
    error = p.file + " (" + control + "): the evaluator rejects the policy: " + check.problems.front();
  return true;
}

/// Fills `problems` (and `dir`, the folder they are in): the index of --problems, or a generated
/// (or, with --resume, previously generated) set. Sets `error` unless it returns Done.
Outcome collect_problems(const BenchOptions& o, std::string& dir, std::vector<GeneratedProblem>& problems,
                         double& generate_seconds, std::string& error) {
  if (!o.problems_dir.empty()) {
    dir = o.problems_dir;
    if (!read_index((fs::path(dir) / "index.csv").string(), problems, error)) {
      error += " (--problems takes a folder written by `cohabit generate`)";
      return Outcome::BadInput;
    }
    for (const GeneratedProblem& p : problems)
      if (p.setup != o.setup->name) {
        error = dir + ": " + p.file + " is a problem of the setup '" + p.setup + "', not of --setup " + o.setup->name;
        return Outcome::BadInput;
      }
    if (o.limit > 0 && problems.size() > o.limit) problems.resize(o.limit);
    return Outcome::Done;
  }
  dir = (fs::path(o.out_dir) / "problems").string();
  GenerateOptions g;
  g.setup = o.setup;
  g.seed = o.seed;
  g.out_dir = dir;
  g.domain_file = o.domain_file;
  g.count_per_cell = o.count_per_cell;
  g.limit = o.limit;
  g.jobs = o.jobs;
  g.progress = false;
  g.load_problem = o.load_problem;
  if (o.resume) {  // reuse the problems of the interrupted bench when they are the same set
    std::vector<ProblemKey> keys = problem_keys(*o.setup, o.count_per_cell > 0 ? o.count_per_cell : o.setup->count_per_cell);
    if (o.limit > 0 && keys.size() > o.limit) keys.resize(o.limit);
    std::vector<GeneratedProblem> old;
    std::string unread;  // no index to reuse: generate afresh
    if (read_index((fs::path(dir) / "index.csv").string(), old, unread) && old.size() == keys.size() &&
        std::equal(old.begin(), old.end(), keys.begin(), [&](const GeneratedProblem& p, const ProblemKey& k) {
          return p.file == problem_name(*o.setup, k) + ".yaml" && p.seed == problem_seed(o.seed, *o.setup, k);
        })) {
      problems = std::move(old);
      return Outcome::Done;
    }
  }
  std::cerr << "bench: generating the " << o.setup->name << " problems into " << dir << " ...\n";
  GenerateResult gen = generate_problems(g);
  if (gen.outcome != Outcome::Done) {
    error = gen.error;
    return gen.outcome;
  }
  generate_seconds = gen.seconds;
  std::cerr << "bench: generated " << gen.problems.size() << " problems in " << gen.seconds << " s\n";
  problems = std::move(gen.problems);
  return Outcome::Done;
}

/// Whether `o.out_dir` may take this bench: a missing or empty folder, the same bench with
/// --resume, or a bench.json bench whose results.csv has no rows yet. "" when it may, else why not.
std::string check_folder(const BenchOptions& o, const Parameters& mine) {
  const fs::path dir(o.out_dir);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return "";
  if (!fs::is_directory(dir, ec)) return o.out_dir + " exists and is not a folder";
  if (fs::is_empty(dir, ec)) return "";
  const fs::path spec = dir / "bench.json";
  const std::vector<RunRecord> rows = read_results((dir / "results.csv").string());
  const std::optional<std::string> text = read_whole_file(spec.string());
  if (!text)
    return o.out_dir + " holds other files and no bench.json (it was not started by this cohabit bench): use another "
                       "--out, or remove it";
  std::string error;
  const std::optional<Parameters> there = parse_parameters_json(*text, error);
  if (!there) return spec.string() + ": " + error;
  if (o.resume) {
    if (const std::string diff = parameter_difference(mine, *there); !diff.empty())
      return "--resume: " + spec.string() + " was started with other parameters (" + diff +
             "); rerun with those, or use another --out";
    return "";
  }
  if (!rows.empty())
    return o.out_dir + " already holds a bench (" + std::to_string(rows.size()) +
           " rows in results.csv): add --resume to go on with it, or use another --out";
  return "";
}

}  // namespace

Parameters bench_parameters(const BenchOptions& o) {
  return {{"setup", o.setup != nullptr ? o.setup->name : ""},
          {"controls", parameter_text(o.controls)},
          {"problems", o.problems_dir},
          {"limit", std::to_string(o.limit)},
          {"max-seconds", parameter_text(o.max_seconds)},
          {"seed", std::to_string(o.seed)},
          {"count-per-cell", std::to_string(o.count_per_cell)},
          {"domain", o.domain_file}};
}

BenchResult run_bench(const BenchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  auto fail = [](std::string error) { return BenchResult{Outcome::BadInput, std::move(error)}; };
  auto unwritable = [](std::string path) { return BenchResult{Outcome::OutputError, std::move(path) + ": cannot write"}; };
  bool write_failed = false;
  if (o.setup == nullptr || o.out_dir.empty() || o.jobs < 1 || o.controls.empty())
    return fail("a setup, --out, --jobs >= 1 and at least one --control are required");
  if (!o.load_problem) return fail("no problem loader given");
  const Parameters parameters = bench_parameters(o);
  if (const std::string why = check_folder(o, parameters); !why.empty()) return fail(why);
  // A folder made here is removed again if the bench ends in bad input: a refused bench leaves
  // nothing behind (a folder that was there is never removed).
  CreatedFolder created(o.out_dir);
  if (!created.ok()) return unwritable(o.out_dir);
  if (!write_file_atomically((fs::path(o.out_dir) / "bench.json").string(), parameters_json(parameters)))
    return unwritable((fs::path(o.out_dir) / "bench.json").string());
  std::string dir;
  std::vector<GeneratedProblem> problems;
  BenchTotals totals;
  std::string why;
  if (const Outcome code = collect_problems(o, dir, problems, totals.generate_seconds, why); code != Outcome::Done) {
    if (code != Outcome::BadInput) created.keep();
    return {code, why};
  }
  totals.problems = problems.size();

  const std::string results_path = (fs::path(o.out_dir) / "results.csv").string();
  const std::vector<RunRecord> previous = o.resume ? read_results(results_path) : std::vector<RunRecord>{};
  std::set<std::pair<std::string, std::string>> done;
  for (const RunRecord& r : previous) done.insert({r.file, r.control});
  std::vector<Task> tasks;
  for (const GeneratedProblem& p : problems)
    for (const std::string& c : o.controls)
      if (!done.count({p.file, c})) tasks.push_back({&p, c});
  std::stable_sort(tasks.begin(), tasks.end(), [](const Task& a, const Task& b) {
    return a.problem->key.agendas * a.problem->key.events > b.problem->key.agendas * b.problem->key.events;
  });
  ResultsFile results(results_path, previous, o.resume);
  if (!results.ok()) return unwritable(results_path);
  if (!previous.empty())
    std::cerr << "bench: resuming: " << previous.size() << " runs already in " << results_path << ", "
              << tasks.size() << " to go\n";

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards `rows`, `results`, `progress`, `failure` and stderr
  std::vector<RunRecord> rows = previous;
  Progress progress(tasks.size());
  std::string failure;
  auto worker = [&] {
    for (std::size_t i; (i = next++) < tasks.size() && !failed;) {
      const Task& t = tasks[i];
      RunRecord r;
      std::string error;
      const bool ok = run_one(o.load_problem, (fs::path(dir) / t.problem->file).string(), *t.problem, t.control,
                              o.max_seconds, o.max_bytes, r, error);
      std::lock_guard<std::mutex> lock(mutex);
      if (!ok) {
        if (!failed.exchange(true)) failure = (fs::path(dir) / t.problem->file).string() + ":\n" + error;
        return;
      }
      if (!error.empty()) std::cerr << (progress.tty() ? "\n" : "") << "bench: warning: " << error << '\n';
      if (!results.append(r) && !failed.exchange(true)) {
        failure = results_path + ": cannot write";
        write_failed = true;
      }
      rows.push_back(r);
      progress.step(t.problem->file.substr(0, t.problem->file.rfind('.')), t.control, r.cpu_seconds);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(tasks.size(), 1))); ++j)
    pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  progress.finish();
  if (failed && !write_failed) return fail(failure);
  created.keep();  // results.csv holds complete rows that a --resume goes on from
  if (failed) return {Outcome::OutputError, failure};

  // The summary covers this bench's problems and modes, resumed runs included.
  std::set<std::string> files;
  for (const GeneratedProblem& p : problems) files.insert(p.file);
  const std::set<std::string> controls(o.controls.begin(), o.controls.end());
  std::vector<RunRecord> mine;
  for (const RunRecord& r : rows)
    if (files.count(r.file) && controls.count(r.control)) mine.push_back(r);
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  totals.max_rss_kib = usage.ru_maxrss;
  totals.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string summary_path = (fs::path(o.out_dir) / "summary.md").string();
  if (!write_file_atomically(summary_path, summary_markdown(*o.setup, mine, totals)))
    return unwritable(summary_path);
  std::string message;
  if (!write_plot(o.out_dir, *o.setup, mine, o.run_tool, message)) std::cerr << "bench: " << message << '\n';
  std::cerr << "bench: " << mine.size() << " runs; wrote " << results_path << ", " << summary_path << "\n";
  const bool budget = std::any_of(mine.begin(), mine.end(), [](const RunRecord& r) { return r.status == "budget"; });
  return {budget ? Outcome::BudgetExhausted : Outcome::Done, ""};
}

}  // namespace cohabit::experiments
