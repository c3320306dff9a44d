// The numbers of the `cohabit` command line: one strict reader and one set of ranges for every
// numeric option of every subcommand (docs/command-line.md, "Numbers").
//
// CLI11 alone converts `--seed -1` to 18446744073709551615 and takes `nan` for a double, so every
// numeric option is given a check() from here. A check reads the whole text itself (decimal digits
// only for whole numbers; a finite decimal for the others) and names what it expected; CLI11 puts
// the option's name in front ("--until: expected minutes greater than 0 and at most 10080, got
// 2e14") and the command exits 2 before anything runs. CLI11 converts the text only after the check
// accepted it, so the converted value is exactly the one checked. The ranges are the ones the
// libraries enforce themselves (executor/episode.h, sim/sensors.h), so a value the command line
// takes never becomes an internal error further in.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class Validator;
}  // namespace CLI

namespace cohabit::app {

/// The finite numbers an option accepts: from `min` (excluded when `above_min`) to `max`.
struct NumberRange {
  double min = 0;
  double max = 0;
  bool above_min = false;   ///< "greater than min" rather than "at least min"
  std::string_view what;    ///< what the number counts, for messages: "minutes", "a number"
};

/// A whole-number range, for counts and seeds.
struct WholeRange {
  std::uint64_t min = 0;
  std::uint64_t max = 0;
  std::string_view what;  ///< "a seed", "threads", ...
};

/// The whole of `text` as a finite decimal number in `range` (read as app/loader/numbers.h reads
/// the numbers of files), or nullopt with `why` ("expected ..., got 'TEXT'").
[[nodiscard]] std::optional<double> parse_number(std::string_view text, const NumberRange& range, std::string* why);

/// The whole of `text` as decimal digits (no sign, point or exponent; app/loader/numbers.h) in
/// `range`, or nullopt with `why`.
[[nodiscard]] std::optional<std::uint64_t> parse_whole(std::string_view text, const WholeRange& range,
                                                       std::string* why);

/// A comma-separated list of numbers, each in `range` (spaces around them allowed), or nullopt
/// with `why` naming the element that is wrong.
[[nodiscard]] std::optional<std::vector<double>> parse_number_list(std::string_view text, const NumberRange& range,
                                                                   std::string* why);

/// A span of simulated time in minutes: a bare number is minutes (`90`, `7.5`); otherwise whole
/// numbers with units h, m and s, each at most once and in that order (`90m`, `5h`, `1h30m`,
/// `45s`), as --frames-every takes them. In `range` (its `what` is ignored: the message says
/// "simulated time" and shows the bounds in minutes and hours), or nullopt with `why`.
[[nodiscard]] std::optional<double> parse_minutes(std::string_view text, const NumberRange& range, std::string* why);

/// A CLI11 transform for options read by parse_minutes(): it rewrites the text as the number of
/// minutes, so that the option converts it as a plain number.
[[nodiscard]] CLI::Validator minutes_transform(const NumberRange& range);

/// CLI11 checks for option->check(): they accept exactly what the parse_* functions above accept.
[[nodiscard]] CLI::Validator number_check(const NumberRange& range);
[[nodiscard]] CLI::Validator whole_check(const WholeRange& range);
[[nodiscard]] CLI::Validator number_list_check(const NumberRange& range);

/// The ranges of the options (docs/command-line.md lists them with the options that use them).
namespace ranges {

/// --seed: any 64-bit seed.
[[nodiscard]] WholeRange seed();
/// --until: minutes of simulated time, > 0 and at most executor::kMaxUntilMinutes (a week), read
/// by parse_minutes().
[[nodiscard]] NumberRange until_minutes();
/// --noise: the sensors' noise knob, 0 .. sim::kMaxNoise.
[[nodiscard]] NumberRange noise();
/// --sigma: the relative spread of activity durations, 0 .. executor::kMaxSigma.
[[nodiscard]] NumberRange sigma();
/// --succ: a success degree, 0 .. 1.
[[nodiscard]] NumberRange success_degree();
/// --max-nodes: belief situations, 1 .. 2^64 - 1.
[[nodiscard]] WholeRange max_nodes();
/// --max-seconds: wall-clock seconds, > 0 and at most kMaxBudgetSeconds.
[[nodiscard]] NumberRange max_seconds();
/// --max-memory: MiB, at least 1 and at most kMaxBudgetMiB.
[[nodiscard]] NumberRange max_memory_mib();
/// --jobs: threads, 1 .. 1024.
[[nodiscard]] WholeRange jobs();
/// --runs, --limit, --count-per-cell, --max-attempts and the like: 1 .. `max` of `what`.
[[nodiscard]] WholeRange count(std::uint64_t max, std::string_view what);
/// --pseudocount: > 0 and at most 1e6.
[[nodiscard]] NumberRange pseudocount();

/// The longest wall-clock budget taken: a week.
inline constexpr double kMaxBudgetSeconds = 7 * 24 * 3600;
/// The largest memory budget taken: 16 TiB, in MiB (its bytes fit a 64-bit size easily).
inline constexpr double kMaxBudgetMiB = 16.0 * 1024 * 1024;

}  // namespace ranges

/// Bytes of a --max-memory value `mib` already checked against ranges::max_memory_mib().
[[nodiscard]] std::size_t mib_to_bytes(double mib);

}  // namespace cohabit::app
