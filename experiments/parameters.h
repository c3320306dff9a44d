// What defines an experiment's output folder, so that `--resume` goes on only with the same
// experiment (a sweep's grid, a bench's setup, seed and budgets; docs/command-line.md, "Output
// folders").
//
// An experiment lists its defining parameters, in a fixed order, as name and value text (never
// jobs or resume: they change how it runs, not what it holds). The folder keeps them (sweep.json
// in the sweep's own typed form, bench.json as parameters_json()); a resume compares its own list
// with the folder's through parameter_difference() and refuses the first difference, named.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cohabit::experiments {

/// One defining parameter and its value as messages show it.
struct Parameter {
  std::string name;
  std::string value;
};
using Parameters = std::vector<Parameter>;

/// The first parameter whose values differ, as "NAME: HERE here, THERE in the folder" (a
/// parameter only one side has counts as "(none)" on the other); "" when the lists agree.
[[nodiscard]] std::string parameter_difference(const Parameters& here, const Parameters& there);

/// The text of a number in a parameter (shortest round trip: "0.5", "1", "1e-07").
[[nodiscard]] std::string parameter_text(double value);
/// A list as comma-separated texts ("0,0.5,1").
[[nodiscard]] std::string parameter_text(const std::vector<double>& values);
[[nodiscard]] std::string parameter_text(const std::vector<std::string>& values);

/// `parameters` as a JSON object of strings in their order, with a trailing newline.
[[nodiscard]] std::string parameters_json(const Parameters& parameters);
/// The parameters of a parameters_json() text; nullopt with `error` when it is not one.
[[nodiscard]] std::optional<Parameters> parse_parameters_json(const std::string& text, std::string& error);

}  // namespace cohabit::experiments
