#include "fuzz/mutator.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <utility>
#include <vector>

#include "planner/syntax.h"

// libFuzzer's own mutation of `data` in place (its dictionary included); returns the new size.
extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace cohabit::fuzz {
namespace {

struct Wrapper {
  std::string_view prefix;
  std::string_view suffix;
};

// Unary operators, brackets, calls and quantifiers each add one level (brackets none: they must
// be accepted however deep, which the `(` wrapper checks); `(` without `)` is the unbalanced case.
constexpr std::array<Wrapper, 16> kWrappers{{
    {"not ", ""}, {"always ", ""}, {"eventually ", ""}, {"next ", ""}, {"-", ""},
    {"(", ")"}, {"[", "]"}, {"dirt(", ")"}, {"f(1, ", ")"}, {"forall r in room: ", ""},
    {"exists x: ", ""}, {"a and (", ")"}, {"1 + (", ")"}, {"a implies (", ")"},
    {"a until (", ")"}, {"(", ""},
}};
constexpr std::array<std::string_view, 12> kOperators{
    " and ", " or ", " implies ", " -> ", " + ", " - ", " until ", " release ", " = ", " < ", ", ", " "};
constexpr std::array<std::string_view, 6> kAtoms{"a", "1", "dirt(kitchen)", "human-in = kitchen", "robot-in", "x"};

std::size_t below(Rng& rng, std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

// How many copies: small half of the time, at the nesting limit a quarter, large (up to 5 000) or
// very large (flat chains of 10 000 to 50 000) an eighth each. Big inputs are few on purpose:
// each costs a hundred times a small one to run, and libFuzzer keeps mutating what it keeps.
std::size_t draw_count(Rng& rng) {
  const std::size_t pick = below(rng, 8);
  if (pick < 4) return 1 + below(rng, 8);
  if (pick < 6) return planner::kMaxNesting - 3 + below(rng, 7);
  if (pick < 7) return 1 + below(rng, 5000);
  return 10000 + below(rng, 40001);
}

// A random slice [from, to) of `text` (the whole text half of the time).
std::pair<std::size_t, std::size_t> draw_span(Rng& rng, std::size_t n) {
  if (n == 0 || below(rng, 2) == 0) return {0, n};
  std::size_t a = below(rng, n + 1);
  std::size_t b = below(rng, n + 1);
  if (a > b) std::swap(a, b);
  return {a, b};
}

std::string wrap(std::string_view text, Rng& rng, std::size_t max_size) {
  const Wrapper& w = kWrappers[below(rng, kWrappers.size())];
  const auto [from, to] = draw_span(rng, text.size());
  const std::size_t per = w.prefix.size() + w.suffix.size();
  if (text.size() + per > max_size) return std::string(text);
  const std::size_t k = std::min(draw_count(rng), (max_size - text.size()) / per);
  std::string out;
  out.reserve(text.size() + k * per);
  out.append(text.substr(0, from));
  for (std::size_t i = 0; i < k; ++i) out.append(w.prefix);
  out.append(text.substr(from, to - from));
  for (std::size_t i = 0; i < k; ++i) out.append(w.suffix);
  out.append(text.substr(to));
  return out;
}

std::string chain(std::string_view text, Rng& rng, std::size_t max_size) {
  std::string_view atom = kAtoms[below(rng, kAtoms.size())];
  if (!text.empty() && below(rng, 2) == 0) {
    const auto [from, to] = draw_span(rng, text.size());
    if (to > from && to - from <= 64) atom = text.substr(from, to - from);
  }
  const std::string_view op = kOperators[below(rng, kOperators.size())];
  const bool replace = below(rng, 2) == 0;
  const std::size_t base = replace ? 0 : text.size();
  const std::size_t per = atom.size() + op.size();
  if (base + atom.size() > max_size) return std::string(text);
  const std::size_t k = std::min(draw_count(rng), 1 + (max_size - base - atom.size()) / per);
  std::string links;
  links.reserve(k * per);
  for (std::size_t i = 0; i < k; ++i) {
    if (i > 0) links.append(op);
    links.append(atom);
  }
  if (replace) return links;
  const std::size_t at = below(rng, text.size() + 1);
  std::string out(text.substr(0, at));
  out += links;
  out.append(text.substr(at));
  return out;
}

}  // namespace

std::string mutate_formula(std::string_view text, Rng& rng, std::size_t max_size) {
  return below(rng, 2) == 0 ? wrap(text, rng, max_size) : chain(text, rng, max_size);
}

std::string mutate_quoted_formula(std::string_view yaml, Rng& rng, std::size_t max_size) {
  // The double-quoted scalars on one line: formulas, effects, durations and names all are.
  std::vector<std::pair<std::size_t, std::size_t>> quoted;
  for (std::size_t i = 0; i < yaml.size(); ++i) {
    if (yaml[i] != '"') continue;
    std::size_t j = i + 1;
    while (j < yaml.size() && yaml[j] != '"' && yaml[j] != '\n') j += yaml[j] == '\\' ? 2 : 1;
    if (j < yaml.size() && yaml[j] == '"') quoted.emplace_back(i + 1, j);
    i = j;
  }
  if (quoted.empty()) return std::string(yaml);
  const auto [from, to] = quoted[below(rng, quoted.size())];
  const std::size_t rest = yaml.size() - (to - from);
  if (rest >= max_size) return std::string(yaml);
  const std::string inner = mutate_formula(yaml.substr(from, to - from), rng, max_size - rest);
  std::string out(yaml.substr(0, from));
  out += inner;
  out.append(yaml.substr(to));
  return out;
}

std::size_t custom_mutate(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed, bool yaml) {
  Rng rng(seed);
  if (below(rng, 3) != 0) return LLVMFuzzerMutate(data, size, max_size);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string out = yaml ? mutate_quoted_formula(text, rng, max_size) : mutate_formula(text, rng, max_size);
  if (out.size() > max_size || out == text) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}

}  // namespace cohabit::fuzz
