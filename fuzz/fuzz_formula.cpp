// libFuzzer harness: the formula parser (planner/syntax.h) and the binder behind it.
//
// The bytes are one formula. Each of the four parsers reads them (expression, effect, signature,
// agenda entry); a syntax error is a normal outcome. A tree must respect the nesting limit
// (planner::kMaxNesting), or the harness traps: the parser promises it. A parsed formula is then
// grounded as a goal and as a constraint of the vacuum example problem, so the binder, the
// definition expansion and the evaluator's construction see it too; grounding errors are normal.
// With COHABIT_FUZZ_REPORT set, running the harness on files prints per file what the parser
// made of it (scripts/fuzz uses it to show which side of the limit the corpus reached).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/loader/yaml_loader.h"
#include "fuzz/mutator.h"
#include "planner/grounding.h"
#include "planner/syntax.h"

namespace {

using cohabit::planner::Syntax;

/// The vacuum example as a spec, loaded once; every input becomes its only goal and constraint.
std::optional<cohabit::planner::ProblemSpec>& base_spec() {
  static std::optional<cohabit::planner::ProblemSpec> spec;
  return spec;
}

struct Shape {
  std::uint32_t height = 0;
  std::size_t widest = 0;  ///< most children of one node (the longest flat chain)
};

/// The tree's shape, walked with an explicit stack (a tree may be kMaxNesting high).
Shape shape(const Syntax& root) {
  Shape s;
  s.height = root.height;
  std::vector<const Syntax*> todo{&root};
  while (!todo.empty()) {
    const Syntax* n = todo.back();
    todo.pop_back();
    s.widest = std::max(s.widest, n->kids.size());
    for (const auto& k : n->kids) todo.push_back(k.get());
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  cohabit::planner::Diagnostics diags;
  base_spec() = cohabit::app::load_problem_file(COHABIT_SOURCE_DIR "/scenarios/vacuum/example.yaml", diags);
  if (!base_spec()) {
    std::fprintf(stderr, "fuzz_formula: cannot load the vacuum example:\n%s\n", diags.format().c_str());
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const cohabit::planner::ParseResult parsed = cohabit::planner::parse_expression(text);
  (void)cohabit::planner::parse_effect(text);
  (void)cohabit::planner::parse_signature(text);
  (void)cohabit::planner::parse_instance(text);
  if (parsed.tree && parsed.tree->height > cohabit::planner::kMaxNesting) __builtin_trap();
  if (std::getenv("COHABIT_FUZZ_REPORT") != nullptr) {
    if (parsed.tree) {
      const Shape s = shape(*parsed.tree);
      std::printf("fuzz_formula: parsed height %u widest %zu bytes %zu\n", s.height, s.widest, size);
    } else {
      std::printf("fuzz_formula: error bytes %zu: %s\n", size, parsed.error ? parsed.error->message.c_str() : "");
    }
  }
  if (!parsed.tree) return 0;

  cohabit::planner::ProblemSpec spec = *base_spec();
  const cohabit::planner::SourceLoc loc{"fuzz-formula", 1, 1};
  spec.goals = {{{"fuzz", loc}, {text, loc}, cohabit::planner::Number{1.0, loc}, loc}};
  spec.constraints = {{{"fuzz-constraint", loc}, {text, loc}, std::nullopt, loc}};
  cohabit::planner::Diagnostics diags;
  (void)cohabit::planner::ground(spec, diags);
  return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
  return cohabit::fuzz::custom_mutate(data, size, max_size, seed, false);
}
