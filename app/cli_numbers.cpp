#include "app/cli_numbers.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/loader/numbers.h"
#include "executor/episode.h"
#include "sim/human.h"
#include "sim/sensors.h"

namespace cohabit::app {

namespace {

std::string expectation(const NumberRange& r) {
  std::string what = r.what.empty() ? "a number" : std::string(r.what);
  return "expected " + what + (r.above_min ? " greater than " : " from ") + bound_text(r.min) +
         (r.above_min ? " and at most " : " to ") + bound_text(r.max);
}

std::string expectation(const WholeRange& r) {
  return "expected " + std::string(r.what.empty() ? "a whole number" : r.what) + ": a whole number from " +
         std::to_string(r.min) + " to " + std::to_string(r.max) + " (decimal digits only)";
}

/// The range as the help shows it after the type: `in (0, 10080]`.
std::string interval(const NumberRange& r) {
  return "in " + std::string(r.above_min ? "(" : "[") + bound_text(r.min) + ", " + bound_text(r.max) + "]";
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<double> parse_number(std::string_view text, const NumberRange& range, std::string* why) {
  const std::optional<double> v = read_decimal(text);
  if (v && (range.above_min ? *v > range.min : *v >= range.min) && *v <= range.max) return v;
  if (why != nullptr) *why = expectation(range) + ", got '" + std::string(text) + "'";
  return std::nullopt;
}

std::optional<std::uint64_t> parse_whole(std::string_view text, const WholeRange& range, std::string* why) {
  const std::optional<std::uint64_t> v = read_digits(text);
  if (v && *v >= range.min && *v <= range.max) return v;
  if (why != nullptr) *why = expectation(range) + ", got '" + std::string(text) + "'";
  return std::nullopt;
}

std::optional<std::vector<double>> parse_number_list(std::string_view text, const NumberRange& range,
                                                     std::string* why) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view cell = trim(text.substr(start, comma - start));
    std::string cell_why;
    const std::optional<double> v = parse_number(cell, range, &cell_why);
    if (!v) {
      if (why != nullptr)
        *why = "element " + std::to_string(out.size() + 1) + " of '" + std::string(text) + "': " + cell_why;
      return std::nullopt;
    }
    out.push_back(*v);
    if (comma == text.size()) return out;
    start = comma + 1;
  }
}

namespace {

/// `10080 minutes (168h)`: a bound in minutes, and in hours and minutes when it is that long.
std::string minutes_text(double minutes) {
  std::string out = bound_text(minutes) + (minutes == 1 ? " minute" : " minutes");
  if (minutes >= 60 && minutes == std::floor(minutes)) {
    const auto m = static_cast<long long>(minutes);
    out += " (" + std::to_string(m / 60) + "h" + (m % 60 ? std::to_string(m % 60) + "m" : "") + ")";
  }
  return out;
}

/// The minutes of `1h30m`-style text, or nullopt; whole numbers, units h, m, s in that order.
std::optional<double> unit_minutes(std::string_view text) {
  constexpr std::string_view kUnits = "hms";
  constexpr std::int64_t kSeconds[] = {3600, 60, 1};
  std::int64_t total = 0;  // seconds
  std::size_t next_unit = 0;
  std::size_t i = 0;
  if (text.empty()) return std::nullopt;
  while (i < text.size()) {
    std::int64_t n = 0;
    std::size_t digits = 0;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
      if (digits == 9) return std::nullopt;  // beyond any week in any unit: no overflow below
      n = n * 10 + (text[i] - '0');
    }
    if (digits == 0 || i == text.size()) return std::nullopt;
    const std::size_t unit = kUnits.find(text[i], next_unit);
    if (unit == std::string_view::npos) return std::nullopt;
    total += n * kSeconds[unit];
    next_unit = unit + 1;
    ++i;
  }
  return static_cast<double>(total) / 60.0;
}

}  // namespace

std::optional<double> parse_minutes(std::string_view text, const NumberRange& range, std::string* why) {
  std::optional<double> v = read_decimal(text);
  if (!v) v = unit_minutes(text);
  if (v && (range.above_min ? *v > range.min : *v >= range.min) && *v <= range.max) return v;
  if (why != nullptr) {
    *why = "expected simulated time " + std::string(range.above_min ? "greater than " : "from ") +
           minutes_text(range.min) + (range.above_min ? " and at most " : " to ") + minutes_text(range.max) +
           ", as minutes (90) or with units (90m, 5h, 1h30m, 45s), got '" + std::string(text) + "'";
  }
  return std::nullopt;
}

CLI::Validator minutes_transform(const NumberRange& range) {
  return CLI::Validator(
      [range](std::string& text) {
        std::string why;
        const std::optional<double> v = parse_minutes(text, range, &why);
        if (!v) return why;
        // %.17g: the double CLI11 reads back is the one parsed.
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", *v);
        text = buf;
        return std::string();
      },
      "MINUTES|DURATION");
}

CLI::Validator number_check(const NumberRange& range) {
  return CLI::Validator(
      [range](std::string& text) {
        std::string why;
        return parse_number(text, range, &why) ? std::string() : why;
      },
      interval(range));
}

CLI::Validator whole_check(const WholeRange& range) {
  return CLI::Validator(
      [range](std::string& text) {
        std::string why;
        return parse_whole(text, range, &why) ? std::string() : why;
      },
      "in [" + std::to_string(range.min) + ", " + std::to_string(range.max) + "]");
}

CLI::Validator number_list_check(const NumberRange& range) {
  return CLI::Validator(
      [range](std::string& text) {
        std::string why;
        return parse_number_list(text, range, &why) ? std::string() : why;
      },
      "each " + interval(range));
}

namespace ranges {

WholeRange seed() { return {0, std::numeric_limits<std::uint64_t>::max(), "a seed"}; }
NumberRange until_minutes() { return {0, executor::kMaxUntilMinutes, true, "minutes of simulated time"}; }
NumberRange noise() { return {0, sim::kMaxNoise, false, "a noise level"}; }
NumberRange sigma() { return {0, sim::kMaxRelativeSigma, false, "a relative spread"}; }
NumberRange success_degree() { return {0, 1, false, "a success degree"}; }
WholeRange max_nodes() { return {1, std::numeric_limits<std::uint64_t>::max(), "belief situations"}; }
NumberRange max_seconds() { return {0, kMaxBudgetSeconds, true, "seconds"}; }
NumberRange max_memory_mib() { return {1, kMaxBudgetMiB, false, "MiB"}; }
WholeRange jobs() { return {1, 1024, "threads"}; }
WholeRange count(std::uint64_t max, std::string_view what) { return {1, max, what}; }
NumberRange pseudocount() { return {0, 1e6, true, "a pseudocount"}; }

}  // namespace ranges

std::size_t mib_to_bytes(double mib) {
  // At most 16 TiB (ranges::kMaxBudgetMiB): the product is exact in a double and fits.
  return static_cast<std::size_t>(std::fmin(mib, ranges::kMaxBudgetMiB) * 1024.0 * 1024.0);
}

}  // namespace cohabit::app
