// A structure-aware mutator for the formula language, shared by the harnesses (LLVMFuzzerCustomMutator).
//
// Random byte mutation never builds `not not not ... x` a thousand deep or `a and a and ...` ten
// thousand long: each step adds a few bytes and most steps break the text. These mutations do it
// in one step, on a formula's own text or on a double-quoted scalar of a YAML file:
//   - wrap: a span of the text (the whole of it, or a random slice) inside k copies of a prefix
//     and suffix: `not `, `(`...`)`, `[`...`]`, `dirt(`...`)`, `-`, `forall r in room: `,
//     `a and (`...`)`, or an unbalanced `(`;
//   - chain: k copies of an atom (a slice of the text, or `a`, `1`, `dirt(kitchen)`) joined by one
//     operator (`and`, `or`, `implies`, `+`, `-`, `until`, ...), inserted into the text or replacing it.
// k is drawn so that both sides of the nesting limit (planner/syntax.h kMaxNesting) come up
// often: a few (half of the time), kMaxNesting +- 3 (a quarter), up to 5 000 or 10 000 to 50 000
// (flat chains; an eighth each), capped to fit MaxSize.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace cohabit::fuzz {

/// The random source of a mutation (seeded by libFuzzer's Seed, so a run can be replayed).
using Rng = std::minstd_rand;

/// One structural mutation of formula text; the result is at most `max_size` bytes (the text
/// unchanged when nothing fits).
[[nodiscard]] std::string mutate_formula(std::string_view text, Rng& rng, std::size_t max_size);

/// mutate_formula() on the contents of one double-quoted scalar of YAML text (chosen at random);
/// the text unchanged when it has none or nothing fits.
[[nodiscard]] std::string mutate_quoted_formula(std::string_view yaml, Rng& rng, std::size_t max_size);

/// The body of a harness's LLVMFuzzerCustomMutator: a structural mutation one time in three
/// (mutate_formula, or mutate_quoted_formula when `yaml`), libFuzzer's own mutations otherwise.
std::size_t custom_mutate(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed, bool yaml);

}  // namespace cohabit::fuzz
