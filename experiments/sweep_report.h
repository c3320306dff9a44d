// What a sweep's rows say: means with 95 % confidence intervals per noise level and controller,
// paired differences against human-aware on the same seeds, a paragraph in plain words, and
// gnuplot plots (experiments/sweep.h writes the rows).
//
// Data flow: results.csv's rows -> group by (sigma, noise, controller) -> summarize() per metric
// (Student-t interval: mean +- t(0.975, n-1) s / sqrt(n), the quantile from Boost.Math) and
// paired() per controller against human-aware (the same cell: sigma, noise, agenda, run) ->
// summary_markdown() and write_sweep_plots() (data, script and PNGs through the ToolRunner).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/hooks.h"
#include "experiments/sweep.h"

namespace cohabit::experiments {

/// Mean and 95 % Student-t confidence interval of a sample.
struct Interval {
  std::size_t n = 0;
  double mean = 0;
  double low = 0;   ///< == mean when n < 2 (no interval)
  double high = 0;
};

/// The interval of `values` (empty: n = 0).
[[nodiscard]] Interval summarize(const std::vector<double>& values);

/// A metric of the summary: its name, unit and how to read it off a row (nullopt: not measured).
struct Metric {
  const char* name;
  const char* column;  ///< results.csv's column
  std::optional<double> (*value)(const SweepRow&);
};

/// The metrics the summary reports, in order.
[[nodiscard]] const std::vector<Metric>& sweep_metrics();

/// summary.md: the grid, per (sigma, noise, controller) each metric's mean and interval, the
/// paired differences against human-aware, and a paragraph of what they say.
[[nodiscard]] std::string summary_markdown(const SweepSpec& spec, const std::vector<SweepRow>& rows);

/// Writes the plots' data and script into `dir` and runs gnuplot through `run_tool`: sweep-degree.png
/// (success degree), sweep-shared.png (shared minutes), sweep-replans.png and sweep-accuracy.png
/// (the recognizer's activity accuracy), each against noise, a line with error bars per
/// controller (and spread). The files written are appended to `written`; false with `message`
/// when gnuplot is missing or failed (the script stays).
bool write_sweep_plots(const std::string& dir, const SweepSpec& spec, const std::vector<SweepRow>& rows,
                       const ToolRunner& run_tool, std::vector<std::string>& written, std::string& message);

}  // namespace cohabit::experiments
