// "Did you mean" suggestions for misspelt names and keys.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cohabit::planner {

/// Levenshtein distance between two strings.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// A candidate that `name` is most likely a misspelling of (one edit for names of up to four
/// letters, two for longer ones), or "".
std::string likely_typo_of(std::string_view name, const std::vector<std::string>& candidates);

/// ` (did you mean 'x'?)` for the closest candidate within distance 2 (or a prefix match), or "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace cohabit::planner
