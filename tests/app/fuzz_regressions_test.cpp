// Inputs the fuzz harnesses (fuzz/, scripts/fuzz) found to crash, hang or misbehave, each kept
// as the harness saw it and fed to the in-memory loaders the harnesses call (load_*_text), which
// the file loaders share. Every one must end promptly with located errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"

namespace cohabit::app {
namespace {

using Errors = std::vector<std::string>;

Errors format(const planner::Diagnostics& diags) {
  Errors out;
  for (const planner::Diagnostic& d : diags.items())
    out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " + d.message);
  return out;
}

/// The errors of each loader on `text`; each must refuse it.
std::vector<Errors> every_loader(const std::string& text) {
  std::vector<Errors> out;
  planner::Diagnostics problem;
  EXPECT_FALSE(load_problem_text("fuzz.yaml", text, problem).has_value());
  out.push_back(format(problem));
  planner::Diagnostics home;
  EXPECT_FALSE(load_home_text("fuzz.yaml", text, home).has_value());
  out.push_back(format(home));
  planner::Diagnostics scenario;
  EXPECT_FALSE(load_scenario_text("fuzz.yaml", text, scenario).has_value());
  out.push_back(format(scenario));
  return out;
}

const std::string kUnexpectedComma = "yaml syntax error: unexpected ',' (a ',' separates the entries of [ ] or { } only)";

// fuzz_home, timeouts: yaml-cpp 0.7's YAML::LoadAll looped forever (allocating a null document per
// turn) on a ',' at the root of a document; the loaders now count documents themselves.
TEST(FuzzRegressions, CommaAtTheRootOfADocumentIsASyntaxErrorNotAHang) {
  const std::string comma_first = std::string(", \x04x\n");
  const std::string after_comment = "#o:ho:orior 10\n,";
  for (const auto& [text, at] : {std::pair{comma_first, std::string("1:1")}, std::pair{after_comment, std::string("2:1")},
                                 std::pair{std::string("--- ,\n"), std::string("1:5")},
                                 std::pair{std::string("!x ,"), std::string("1:4")}}) {
    for (const Errors& errors : every_loader(text)) EXPECT_EQ(errors, (Errors{at + ": " + kUnexpectedComma})) << text;
  }
  // The third input it saved: NUL bytes after the comma.
  const std::string with_nuls = std::string(",oom") + std::string(43, '\0') + "s - name: ! r1\ndefinitn-time";
  for (const Errors& errors : every_loader(with_nuls)) EXPECT_FALSE(errors.empty());
}

// What the document count must keep doing: one document loads, a second one or none is refused.
TEST(FuzzRegressions, DocumentCountStillRefusesEmptyAndSecondDocuments) {
  planner::Diagnostics ok;
  EXPECT_TRUE(load_home_text("h.yaml", "rooms:\n  - {name: a, rect: [0, 0, 4, 4]}\n", ok).has_value()) << ok.format();
  for (const Errors& errors : every_loader("# nothing\n")) {
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].rfind("1:1: the file is empty", 0), 0u) << errors[0];
  }
  for (const Errors& errors : every_loader("a: 1\n---\nb: 2\n")) {
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].rfind("3:1: a second YAML document", 0), 0u) << errors[0];
  }
  // A stuck ',' in a later document is found there too.
  for (const Errors& errors : every_loader("a: 1\n--- ,\n")) EXPECT_EQ(errors, (Errors{"2:5: " + kUnexpectedComma}));
}

}  // namespace
}  // namespace cohabit::app
