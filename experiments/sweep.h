// `cohabit sweep`: every controller on every cell of a grid of recognizer noise levels, true
// agendas, duration spreads and repeated runs, and what the numbers say (experiments/sweep_report.h).
//
// Data flow:
//   SweepSpec (the grid, from the command line) + executor::Scenario (loaded by the app)
//     -> cells(): the grid in a fixed order, sigma x noise x agenda x run, each with its seed
//        from (base seed, noise, agenda, sigma, run), never from the controller, so the
//        controllers of one cell face the same human and the same sensor noise;
//     -> run_sweep(): every (cell, controller) of this shard not yet in DIR/results.csv, N at a
//        time on threads over executor::run_episode; each row appended and flushed as its run
//        ends; at the end results.csv is rewritten sorted, so any schedule gives the same file;
//     -> DIR/sweep.json (the parameters; --resume refuses a folder started with others),
//        DIR/summary.md and the plots (experiments/sweep_report.h).
//   merge_sweeps(): shards of one sweep (--shard I/N) back into the unsharded folder.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "executor/episode.h"
#include "executor/robot_controller.h"
#include "executor/scenario.h"
#include "experiments/hooks.h"

namespace cohabit::experiments {

/// The grid and how to run it.
struct SweepSpec {
  std::string scenario_path;  ///< as given on the command line (it goes into each row's command)
  std::vector<double> noise{0, 0.5, 1, 2, 4};
  std::vector<executor::ControllerKind> controllers = executor::all_controllers();
  int runs = 20;
  std::vector<std::string> agendas;  ///< true agendas; empty: the scenario's own
  std::vector<double> sigma{0};      ///< relative spreads of activity durations (0: exact)
  std::uint64_t seed = 1;            ///< base seed of every run's seed
  int jobs = 1;                      ///< runs at a time
  int shard = 1;                     ///< this is shard `shard` of `shards` (1-based)
  int shards = 1;
  bool resume = false;               ///< keep DIR's rows and run only the missing ones
  /// The memory budget of each run's planning (0: the planner's default). How the machine runs
  /// the sweep, not what it measures: not one of the parameters in sweep.json.
  std::size_t max_bytes = 0;
};

/// One cell of the grid: what the human and the sensors do.
struct SweepCell {
  double sigma = 0;
  double noise = 0;
  std::string agenda;
  int run = 0;  ///< 1-based
  std::uint64_t seed = 0;
};

/// One run's figures: a line of results.csv.
struct SweepRow {
  SweepCell cell;
  std::string controller;
  std::string outcome;
  double success_degree = 0;
  int goals_achieved = 0;
  int goals = 0;
  double shared_minutes = 0;
  std::int64_t violation_seconds = 0;
  std::int64_t contacts = 0;
  std::int64_t replans = 0;
  double planning_seconds = 0;  ///< the first plan's, wall clock (shared plans: the time it took once)
  double replan_seconds = 0;    ///< the monitor's replans together, wall clock
  double cpu_seconds = 0;       ///< CPU time of the run's thread (shared training and first plans when it made them)
  std::optional<double> activity_accuracy;  ///< the recognizer's (layer 3), when the home has sensors
  std::optional<double> agenda_delay;       ///< minutes from the agendas parting to the truth staying most probable
  double robot_cost = 0;
  std::string command;  ///< the `cohabit run ...` that reproduces this row alone
};

/// Checks the spec's own numbers (no empty lists, runs >= 1, noise and sigma finite and in the
/// episode's ranges, 1 <= shard <= shards); the first problem in words, or "".
[[nodiscard]] std::string check_spec(const SweepSpec& spec);

/// The agendas the sweep runs: spec.agendas, or the scenario's true agenda.
[[nodiscard]] std::vector<std::string> sweep_agendas(const SweepSpec& spec, const executor::Scenario& scenario);

/// Every cell of the grid in the sweep's fixed order (sigma, noise, agenda, run); spec.agendas
/// must be resolved (sweep_agendas()).
[[nodiscard]] std::vector<SweepCell> cells(const SweepSpec& spec);

/// The cells of shard spec.shard of spec.shards: every shards-th cell, from the shard-th.
[[nodiscard]] std::vector<SweepCell> shard_cells(const SweepSpec& spec);

/// The run's seed: a hash of the base seed and the cell's coordinates (not the controller).
[[nodiscard]] std::uint64_t cell_seed(std::uint64_t base, double noise, const std::string& agenda, double sigma, int run);

/// The episode options of (cell, controller), exactly as `cohabit run` builds them from the
/// row's command.
[[nodiscard]] executor::EpisodeOptions episode_options(const SweepCell& cell, executor::ControllerKind controller);

/// The row of one finished episode.
[[nodiscard]] SweepRow make_row(const SweepSpec& spec, const SweepCell& cell, executor::ControllerKind controller,
                                const executor::EpisodeResult& result);

/// results.csv: the header, a row as a line (with its newline), and a line read back.
[[nodiscard]] const char* sweep_header();
[[nodiscard]] std::string format_row(const SweepRow& row);
[[nodiscard]] std::optional<SweepRow> parse_row(const std::string& line);
/// Sorts rows into the sweep's order: sigma, noise, agenda, run, controller (in spec order).
void sort_rows(std::vector<SweepRow>& rows, const std::vector<executor::ControllerKind>& controllers);

/// sweep.json's text for `spec` (agendas resolved): the parameters that define the sweep, and
/// the shard; jobs and resume are not among them.
[[nodiscard]] std::string spec_json(const SweepSpec& spec);
/// The spec sweep.json's text describes (jobs 1, resume off); nullopt with `error` when it is not one.
[[nodiscard]] std::optional<SweepSpec> parse_spec_json(const std::string& text, std::string& error);
/// The first parameter in which two specs differ ("noise: 0,1 here, 0,0.5,1 in the folder"), "" when they
/// describe the same sweep (and shard, when `with_shard`).
[[nodiscard]] std::string spec_difference(const SweepSpec& here, const SweepSpec& there, bool with_shard);

/// What run_sweep did.
struct SweepReport {
  Outcome outcome = Outcome::Done;
  std::string message;      ///< why it stopped, when it did not finish
  std::size_t ran = 0;      ///< runs executed now
  std::size_t skipped = 0;  ///< runs already in results.csv (--resume)
  std::size_t total = 0;    ///< runs of this shard
  double wall_seconds = 0;
  std::vector<std::string> written;  ///< files written (results, summary, plots)
};

/// Runs the sweep into folder `dir` (created when missing). Progress goes to stderr: a bar with
/// the ETA on a terminal, a line per 10 % otherwise. BadInput for a folder holding another
/// sweep (with --resume, or without it when results.csv has rows), an agenda the problem lacks,
/// or a scenario that cannot be run with these options; OutputError when a file cannot be written.
SweepReport run_sweep(const SweepSpec& spec, const executor::Scenario& scenario, const std::string& dir,
                      const ToolRunner& run_tool);

/// Merges the folders of the shards 1/N..N/N of one sweep into `out`: checks that they hold the
/// same sweep, each shard once and complete, and writes results.csv (sorted), sweep.json,
/// summary.md and the plots as the unsharded sweep would have.
SweepReport merge_sweeps(const std::vector<std::string>& dirs, const std::string& out, const ToolRunner& run_tool);

}  // namespace cohabit::experiments
