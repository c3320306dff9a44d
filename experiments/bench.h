// `cohabit bench`: the paper's "Performance" experiments, end to end.
//
// run_bench() generates a setup's problems (experiments/generate.h) into DIR/problems, or takes
// an existing folder of them, then solves every problem once per search-control mode (`none`: no
// search control, the paper's brute force; `domain`: the domain's search-control rules, the
// paper's domain knowledge), always exhaustively (SearchOptions::prune only skips options that
// cannot change the result). Runs are spread over worker threads; each run loads and grounds its
// own copy of the problem (BenchOptions::load_problem, the caller's loader) and is timed on its
// own thread (CLOCK_THREAD_CPUTIME_ID, the search only). Every finished run is appended to
// DIR/results.csv and flushed, so a killed bench loses nothing and `--resume` carries on. At the
// end bench_report.cpp writes DIR/summary.md (per-cell quartiles, the value and cost comparison in
// the paper's terms, totals) and a box plot like the paper's Figures 3-6 through gnuplot
// (BenchOptions::run_tool, the caller's process runner).
//
// Data flow: BenchOptions -> problems (generate_problems() or DIR/index.csv) -> tasks (problem x
// control, minus the rows of results.csv on --resume) -> run over threads -> RunRecord ->
// ResultsFile (one flushed row each) -> summary_markdown() and write_plot() on all the rows.
//
// Files: bench.cpp (the run loop), bench_results.cpp (CSV rows, resume, progress bar),
// bench_report.cpp (summary and plot); the command line is app/cmd_bench.cpp.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "experiments/generate.h"
#include "experiments/hooks.h"
#include "experiments/parameters.h"

namespace cohabit::experiments {

/// What `cohabit bench` is asked to do.
struct BenchOptions {
  const Setup* setup = nullptr;
  std::vector<std::string> controls{"none", "domain"};
  int jobs = 1;
  std::string out_dir;
  bool resume = false;
  std::string problems_dir;  ///< empty: generate into out_dir/problems
  std::size_t limit = 0;     ///< > 0: only the first K problems
  double max_seconds = 0;    ///< > 0: wall-clock budget of every run
  std::size_t max_bytes = 0; ///< > 0: memory budget of every run (0: the planner's default)
  // Passed to the generator.
  std::uint64_t seed = 1;
  int count_per_cell = 0;
  std::string domain_file;
  // From the caller (experiments/hooks.h).
  ProblemLoader load_problem;  ///< loads and grounds a problem file (required)
  ToolRunner run_tool;         ///< runs gnuplot for the plot (empty: no plot)
};

/// One run: a problem solved with one control mode, a row of results.csv.
struct RunRecord {
  std::string file;
  int agendas = 0;
  int events = 0;
  std::string control;
  double cpu_seconds = 0;   ///< the search, on its thread
  double wall_seconds = 0;  ///< the search
  std::uint64_t expanded = 0;
  double value = 0;
  double cost = 0;
  std::string status;        ///< optimal, threshold, budget
  std::size_t peak_bytes = 0;
  std::string verified;      ///< `yes` / `no`: planner::check_policy() on the policy
};

/// The outcome of run_bench().
struct BenchResult {
  Outcome outcome = Outcome::Done;  ///< BudgetExhausted when any run hit a budget
  std::string error;                ///< why it stopped early (empty when it ran to the end)
};

/// Runs the bench; progress and warnings go to stderr, an error comes back in the result.
/// DIR/bench.json keeps bench_parameters(): a folder with rows is refused without --resume, and
/// with --resume unless its parameters are these (BadInput naming the first that differs).
[[nodiscard]] BenchResult run_bench(const BenchOptions& options);

/// What defines a bench's folder (experiments/parameters.h): every option but jobs and resume.
[[nodiscard]] Parameters bench_parameters(const BenchOptions& options);

// ---- bench_results.cpp ----------------------------------------------------------------------

/// The header line of results.csv (no newline).
[[nodiscard]] const char* results_header();

/// A results.csv line for `r`, with its newline.
[[nodiscard]] std::string format_record(const RunRecord& r);

/// Parses one results.csv line; false for a malformed or partial line.
bool parse_record(const std::string& line, RunRecord& r);

/// Reads the complete rows of results.csv at `path` (none when it does not exist); a partial last
/// line (a killed bench) and malformed lines are dropped.
[[nodiscard]] std::vector<RunRecord> read_results(const std::string& path);

/// results.csv, appended one flushed row at a time from any thread.
class ResultsFile {
 public:
  /// Opens `path`: with `keep`, rewrites it with `kept` (its complete rows) and appends after
  /// them; otherwise starts it afresh with the header. Check ok() afterwards.
  ResultsFile(const std::string& path, const std::vector<RunRecord>& kept, bool keep);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  [[nodiscard]] bool ok() const { return file_ != nullptr; }
  /// Appends `r` and flushes; false on a write error.
  bool append(const RunRecord& r);

 private:
  std::FILE* file_ = nullptr;
};

/// The progress bar on stderr: redrawn in place when stderr is a terminal, otherwise one line
/// each time another tenth of the runs has finished.
class Progress {
 public:
  explicit Progress(std::size_t total);
  /// One more run finished: its problem, mode and CPU seconds. Not thread-safe; call under a lock.
  void step(const std::string& name, const std::string& control, double seconds);
  /// Ends the line of a terminal bar.
  void finish();
  /// Whether the bar is redrawn in place (stderr is a terminal).
  [[nodiscard]] bool tty() const { return tty_; }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t tenths_ = 0;
  bool tty_;
};

// ---- bench_report.cpp -----------------------------------------------------------------------

/// Figures of the whole bench invocation, for the summary.
struct BenchTotals {
  double wall_seconds = 0;     ///< this invocation, generation included
  double generate_seconds = 0; ///< 0 when the problems were reused
  long max_rss_kib = 0;        ///< the process's maximum resident set size
  std::size_t problems = 0;
};

/// The Markdown summary of `rows` (the runs of the problems of this bench).
[[nodiscard]] std::string summary_markdown(const Setup& setup, const std::vector<RunRecord>& rows,
                                           const BenchTotals& totals);

/// Writes DIR/<setup>-plot.gp, DIR/<setup>-<control>.dat and runs gnuplot through `run_tool` to
/// make DIR/<setup>.png (its stderr kept in DIR/<setup>-plot.log). Returns false with `message`
/// when it could not (no runner, gnuplot missing or failing).
bool write_plot(const std::string& dir, const Setup& setup, const std::vector<RunRecord>& rows,
                const ToolRunner& run_tool, std::string& message);

}  // namespace cohabit::experiments
