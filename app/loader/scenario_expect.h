// The `expect:` section of a scenario file (docs/simulator.md, "Expectations"): the bounds a
// scenario's runs must keep, which `cohabit test` checks; and telling a scenario file from the
// other YAML files of a folder. Internal to app/loader but for is_scenario_file(), which the
// command line uses to pick the scenarios of a folder.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "executor/expectation.h"
#include "planner/spec.h"

namespace cohabit::app {

namespace yaml {
class FileReader;
struct Entry;
}  // namespace yaml

/// The most cases one expect: section may hold, and the most runs they may select together
/// (every combination of a case's agendas, seeds, noise levels, spreads and controllers is a run).
inline constexpr std::size_t kMaxExpectCases = 1000;
inline constexpr std::size_t kMaxExpectRuns = 10'000;

/// Reads `expect: [{agenda, seed, noise, sigma, controller, FIGURE: BOUND...}, ...]` into
/// `cases`, every mistake reported at its line:col: not a list, a case that is not a map or has
/// no bound, an unknown figure (with a suggestion), an operator a figure does not take, a bound
/// that is not a number (or, for outcome and planning-status, not one of their words), selectors
/// out of range or of an unknown controller, more cases or runs than the limits above.
void read_scenario_expect(yaml::FileReader& reader, const yaml::Entry& entry, std::vector<executor::ExpectCase>& cases);

/// Whether the YAML file at `path` is a scenario: a map with a `home:` or a `human:` key (homes
/// and problem files have neither). nullopt, with the error in `diags`, when it cannot be read
/// or parsed (a scenario with a syntax error must not pass for another kind of file).
[[nodiscard]] std::optional<bool> is_scenario_file(const std::string& path, planner::Diagnostics& diags);

}  // namespace cohabit::app
