// Strict reading of the numbers users write, shared by the YAML loaders and the command line
// (app/cli_numbers.h), so that a file and a flag accept exactly the same spellings.
//
// A decimal number is read whole with std::from_chars: a leading `+` is allowed; spaces, `nan`,
// `inf`, hexadecimal and an exponent beyond a double's range are not. A whole number is decimal
// digits only: no sign, point or exponent, so `-1` and `1e23` never become 18446744073709551615.
// No yaml-cpp types here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace cohabit::app {

/// The whole of `text` as a finite decimal number, or nullopt.
[[nodiscard]] std::optional<double> read_decimal(std::string_view text);

/// The whole of `text` as a whole number of decimal digits that fits 64 bits, or nullopt.
[[nodiscard]] std::optional<std::uint64_t> read_digits(std::string_view text);

/// A range's bound as messages show it: 10080, 0.5, 1e+06 (%.15g).
[[nodiscard]] std::string bound_text(double value);

}  // namespace cohabit::app
