// Running a sweep and merging its shards (experiments/sweep.h): the folder's state (sweep.json,
// results.csv), the thread pool over the episode API, the progress line, and the reports.
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>

#include "experiments/file_io.h"
#include "experiments/job_pool.h"
#include "experiments/progress.h"
#include "experiments/sweep.h"
#include "experiments/sweep_report.h"

namespace cohabit::experiments {

namespace fs = std::filesystem;

namespace {

using RunKey = std::tuple<double, double, std::string, int, std::string>;  // sigma, noise, agenda, run, controller
RunKey key_of(const SweepCell& c, const std::string& controller) { return {c.sigma, c.noise, c.agenda, c.run, controller}; }
RunKey key_of(const SweepRow& r) { return key_of(r.cell, r.controller); }

// CPU time of the calling thread: a run is single-threaded on one pool thread, so this is what
// the run cost whatever else the machine (or the other jobs) did.
double thread_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0) return 0.0;
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}


/// The rows of results.csv. A last line without its newline is a run cut short by a kill: it
/// is dropped. Any other line that is not a row is an error (`error` says which).
std::optional<std::vector<SweepRow>> read_rows(const fs::path& file, std::string& error) {
  std::vector<SweepRow> rows;
  const auto text = read_whole_file(file.string());
  if (!text) return rows;
  std::size_t start = 0;
  std::size_t line_no = 0;
  while (start < text->size()) {
    const std::size_t end = text->find('\n', start);
    if (end == std::string::npos) break;  // cut short
    const std::string line = text->substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (line_no == 1 && line == sweep_header()) continue;
    const auto row = parse_row(line);
    if (!row) {
      error = file.string() + ":" + std::to_string(line_no) + ": not a row of a sweep's results.csv";
      return std::nullopt;
    }
    rows.push_back(*row);
  }
  return rows;
}

std::string all_rows_text(const std::vector<SweepRow>& rows) {
  std::string text = std::string(sweep_header()) + "\n";
  for (const SweepRow& r : rows) text += format_row(r);
  return text;
}

/// Writes results.csv (sorted), summary.md and the plots of `rows`.
SweepReport finish(const SweepSpec& spec, std::vector<SweepRow> rows, const fs::path& dir, const ToolRunner& run_tool,
                   SweepReport report) {
  sort_rows(rows, spec.controllers);
  const fs::path results = dir / "results.csv";
  const fs::path summary = dir / "summary.md";
  if (!write_file_atomically(results.string(), all_rows_text(rows)) ||
      !write_file_atomically(summary.string(), summary_markdown(spec, rows))) {
    report.outcome = Outcome::OutputError;
    report.message = "cannot write into " + dir.string();
    return report;
  }
  report.written.push_back(results.string());
  report.written.push_back(summary.string());
  std::string message;
  if (!write_sweep_plots(dir.string(), spec, rows, run_tool, report.written, message)) report.message = message;
  return report;
}

}  // namespace

SweepReport run_sweep(const SweepSpec& given, const executor::Scenario& scenario, const std::string& out,
                      const ToolRunner& run_tool) {
  SweepReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const auto bad = [&](std::string why) {
    report.outcome = Outcome::BadInput;
    report.message = std::move(why);
    return report;
  };
  if (const std::string why = check_spec(given); !why.empty()) return bad(why);
  SweepSpec spec = given;
  spec.agendas = sweep_agendas(given, scenario);
  for (const std::string& a : spec.agendas)
    if (std::none_of(scenario.problem.agendas.begin(), scenario.problem.agendas.end(),
                     [&](const planner::Agenda& p) { return p.name == a; })) {
      std::string names;
      for (const planner::Agenda& p : scenario.problem.agendas) names += (names.empty() ? "" : ", ") + p.name;
      return bad("the problem has no agenda '" + a + "' (it has " + names + ")");
    }

  const fs::path dir(out);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec)) && !fs::is_directory(dir, ec))
    return bad(dir.string() + " exists and is not a folder");
  // The folder's sweep: --resume goes on with the same one only; without it a folder that holds
  // rows is not overwritten.
  std::string error;
  const auto rows_there = read_rows(dir / "results.csv", error);
  if (!rows_there) return bad(error);
  if (const auto text = read_whole_file((dir / "sweep.json").string())) {
    const auto there = parse_spec_json(*text, error);
    if (!there) return bad((dir / "sweep.json").string() + ": " + error);
    if (spec.resume) {
      if (const std::string diff = spec_difference(spec, *there, true); !diff.empty())
        return bad("--resume: " + (dir / "sweep.json").string() + " was started with other parameters (" + diff +
                   "); rerun with those, or use another --out");
    }
  }
  if (!spec.resume && !rows_there->empty())
    return bad(dir.string() + " already holds a sweep (" + std::to_string(rows_there->size()) +
               " rows in results.csv): add --resume to go on with it, or use another --out");
  if (spec.resume && !rows_there->empty() && !fs::exists(dir / "sweep.json"))
    return bad("--resume: " + dir.string() + " has results.csv but no sweep.json: it was not started by cohabit sweep");

  // What is left to run, in the sweep's order.
  std::set<RunKey> done;
  for (const SweepRow& r : *rows_there) done.insert(key_of(r));
  std::vector<std::pair<SweepCell, executor::ControllerKind>> todo;
  std::set<RunKey> wanted;
  for (const SweepCell& c : shard_cells(spec))
    for (const auto k : spec.controllers) {
      const std::string name(executor::to_string(k));
      wanted.insert(key_of(c, name));
      if (done.count(key_of(c, name))) ++report.skipped;
      else todo.emplace_back(c, k);
    }
  for (const SweepRow& r : *rows_there)
    if (!wanted.count(key_of(r))) return bad((dir / "results.csv").string() + " holds a row this sweep does not have: " + r.command);
  report.total = wanted.size();

  // Made only now that the sweep is known to be good, and removed again if a run is refused as
  // bad input before any row is kept (a folder that was there is never removed).
  CreatedFolder created(dir.string());
  if (!created.ok()) {
    report.outcome = Outcome::OutputError;
    report.message = "cannot create the folder " + dir.string();
    return report;
  }
  // The kept rows without a line cut short, then the new ones appended as they end.
  if (!write_file_atomically((dir / "sweep.json").string(), spec_json(spec)) ||
      !write_file_atomically((dir / "results.csv").string(), all_rows_text(*rows_there))) {
    report.outcome = Outcome::OutputError;
    report.message = "cannot write into " + dir.string();
    return report;
  }
  std::ofstream csv(dir / "results.csv", std::ios::app | std::ios::binary);
  if (!csv) {
    report.outcome = Outcome::OutputError;
    report.message = "cannot append to " + (dir / "results.csv").string();
    return report;
  }

  std::vector<SweepRow> rows = *rows_there;
  std::mutex mutex;  // guards csv, rows, progress, failure
  std::optional<SweepReport> failure;
  ProgressBar progress(todo.size());
  // Every run of a controller on this scenario starts from the same first policy (but the
  // oracle's): planned once, shared read-only; the rows are the same as without it.
  executor::FirstPlanCache plans;
  // And one trained recognizer per noise level (training depends on nothing else of a run).
  executor::TrainingCache trainings;
  run_jobs(todo.size(), spec.jobs, [&](std::size_t i) {
    const auto& [cell, controller] = todo[i];
    try {
      executor::EpisodeOptions options = episode_options(cell, controller);
      options.plan_cache = &plans;
      if (spec.max_bytes > 0) options.budget.max_bytes = spec.max_bytes;
      options.training_cache = &trainings;
      const double cpu_before = thread_cpu_seconds();
      const executor::EpisodeResult result = executor::run_episode(scenario, options);
      SweepRow row = make_row(spec, cell, controller, result);
      row.cpu_seconds = thread_cpu_seconds() - cpu_before;
      const std::lock_guard<std::mutex> lock(mutex);
      csv << format_row(row) << std::flush;
      if (!csv) {
        failure = SweepReport{};
        failure->outcome = Outcome::OutputError;
        failure->message = "cannot append to " + (dir / "results.csv").string();
        return false;
      }
      rows.push_back(std::move(row));
      progress.done_one();
      return true;
    } catch (const executor::EpisodeError& e) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!failure) {
        failure = SweepReport{};
        failure->outcome = Outcome::BadInput;
        failure->message = "cannot run " + make_row(spec, cell, controller, {}).command + ": " + e.what();
      }
      return false;
    }
  });
  csv.close();
  report.ran = rows.size() - rows_there->size();
  report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!failure || failure->outcome != Outcome::BadInput || report.ran > 0) created.keep();
  if (failure) {
    failure->ran = report.ran;
    failure->skipped = report.skipped;
    failure->total = report.total;
    failure->wall_seconds = report.wall_seconds;
    return *failure;
  }
  return finish(spec, std::move(rows), dir, run_tool, report);
}

SweepReport merge_sweeps(const std::vector<std::string>& dirs, const std::string& out, const ToolRunner& run_tool) {
  SweepReport report;
  const auto bad = [&](std::string why) {
    report.outcome = Outcome::BadInput;
    report.message = std::move(why);
    return report;
  };
  if (dirs.empty()) return bad("sweep-merge needs the folders of the shards");
  std::optional<SweepSpec> first;
  std::set<int> shards_seen;
  std::vector<SweepRow> rows;
  for (const std::string& d : dirs) {
    const fs::path dir(d);
    const auto text = read_whole_file((dir / "sweep.json").string());
    if (!text) return bad(dir.string() + " holds no sweep.json: not a folder of cohabit sweep");
    std::string error;
    const auto spec = parse_spec_json(*text, error);
    if (!spec) return bad((dir / "sweep.json").string() + ": " + error);
    if (!first) first = *spec;
    else if (const std::string diff = spec_difference(*spec, *first, false); !diff.empty())
      return bad(dir.string() + " is a shard of another sweep than " + dirs.front() + " (" + diff + ")");
    if (!shards_seen.insert(spec->shard).second)
      return bad("shard " + std::to_string(spec->shard) + "/" + std::to_string(spec->shards) + " is given twice");
    const auto shard_rows = read_rows(dir / "results.csv", error);
    if (!shard_rows) return bad(error);
    std::set<RunKey> want;
    for (const SweepCell& c : shard_cells(*spec))
      for (const auto k : spec->controllers) want.insert(key_of(c, std::string(executor::to_string(k))));
    std::set<RunKey> have;
    for (const SweepRow& r : *shard_rows) {
      if (!want.count(key_of(r))) return bad((dir / "results.csv").string() + " holds a row not of its shard: " + r.command);
      if (!have.insert(key_of(r)).second) return bad((dir / "results.csv").string() + " holds a row twice: " + r.command);
    }
    if (have.size() != want.size())
      return bad("shard " + std::to_string(spec->shard) + "/" + std::to_string(spec->shards) + " (" + dir.string() + ") is not complete: " +
                 std::to_string(have.size()) + " of " + std::to_string(want.size()) + " runs; finish it with --resume");
    rows.insert(rows.end(), shard_rows->begin(), shard_rows->end());
  }
  for (int i = 1; i <= first->shards; ++i)
    if (!shards_seen.count(i)) return bad("shard " + std::to_string(i) + "/" + std::to_string(first->shards) + " is missing");
  SweepSpec merged = *first;
  merged.shard = merged.shards = 1;
  const fs::path dir(out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir) || !write_file_atomically((dir / "sweep.json").string(), spec_json(merged))) {
    report.outcome = Outcome::OutputError;
    report.message = "cannot write into " + dir.string();
    return report;
  }
  report.total = report.skipped = rows.size();
  return finish(merged, std::move(rows), dir, run_tool, report);
}

}  // namespace cohabit::experiments
