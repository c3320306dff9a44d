// Tests of the YAML problem loader: every class of input error with its exact message and
// line:col, locations of quoted text, include merging and the `effects:` shorthand.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/loader/yaml_loader.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using planner::Diagnostics;
using planner::ProblemSpec;

/// A fresh temporary directory per test, removed afterwards.
class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("cohabit-loader-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes `content` to `name` in the temp dir and returns its path.
  std::string write(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << content;
    return p.string();
  }

  /// Loads `name` expecting errors; returns them as `line:col: message` lines (file names are
  /// checked separately where they matter).
  std::vector<std::string> errors_of(const std::string& path) {
    Diagnostics diags;
    const std::optional<ProblemSpec> spec = load_problem_file(path, diags);
    EXPECT_FALSE(spec.has_value());
    std::vector<std::string> out;
    for (const planner::Diagnostic& d : diags.items()) {
      out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " + d.message);
    }
    return out;
  }

  /// Loads `path` expecting success.
  ProblemSpec load_ok(const std::string& path) {
    Diagnostics diags;
    std::optional<ProblemSpec> spec = load_problem_file(path, diags);
    for (const planner::Diagnostic& d : diags.items()) {
      ADD_FAILURE() << d.loc.file << ":" << d.loc.line << ":" << d.loc.col << ": " << d.message;
    }
    return spec ? *spec : ProblemSpec{};
  }

  fs::path dir_;
};

using Errors = std::vector<std::string>;

TEST_F(LoaderTest, YamlSyntaxErrorAtParserMark) {
  const std::string p = write("p.yaml", "horizon: 10\ngoals: [a, b\nsuccess-threshold: 1\n");
  EXPECT_EQ(errors_of(p), (Errors{"3:18: yaml syntax error: end of sequence flow not found"}));
}

TEST_F(LoaderTest, UnquotedColonGetsAHint) {
  const std::string p = write("p.yaml", "robot-actions:\n  - action: clean(r: room)\n    duration: 1\n");
  EXPECT_EQ(errors_of(p), (Errors{"2:20: yaml syntax error: illegal map value (quote text that contains ': ')"}));
}

TEST_F(LoaderTest, UnknownKeyWithSuggestion) {
  const std::string p = write("p.yaml",
                              "goals:\n"
                              "  - name: clean\n"
                              "    formula: \"x = 0\"\n"
                              "    wieght: 0.5\n");
  // Once: the key it meant is not reported missing as well.
  EXPECT_EQ(errors_of(p), (Errors{"4:5: unknown key 'wieght' in goal (did you mean 'weight'?)"}));
}

TEST_F(LoaderTest, UnknownTopLevelKeyByPrefixAndWithoutSuggestion) {
  const std::string p = write("p.yaml", "horizon: 5\nsuccess: 0.5\nzzz: 1\n");
  const Errors e = errors_of(p);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "2:1: unknown key 'success' at the top level (did you mean 'success-threshold'?)");
  EXPECT_TRUE(e[1].starts_with("3:1: unknown key 'zzz' at the top level (expected one of: include, problem,"))
      << e[1];
}

TEST_F(LoaderTest, WeightIsUnknownInConstraints) {
  const std::string p = write("p.yaml", "constraints:\n  - {name: c, formula: \"a\", weight: 1}\n");
  const Errors e = errors_of(p);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].starts_with("2:29: unknown key 'weight' in constraint (expected one of: name, formula)")) << e[0];
}

TEST_F(LoaderTest, MissingKeys) {
  const std::string p = write("p.yaml",
                              "goals:\n"
                              "  - name: g\n"
                              "    weight: 1\n"
                              "agendas:\n"
                              "  - name: A1\n"
                              "    actions: [a]\n"
                              "robot-actions:\n"
                              "  - action: wait\n");
  EXPECT_EQ(errors_of(p), (Errors{"2:5: missing key 'formula' in goal", "5:5: missing key 'probability' in agenda",
                                  "8:5: missing key 'duration' in robot action"}));
}

TEST_F(LoaderTest, WrongTypes) {
  const std::string p = write("p.yaml",
                              "agendas:\n"
                              "  - name: A1\n"
                              "    probability: abc\n"
                              "    actions: {a: b}\n"
                              "  - name: A2\n"
                              "    probability: [1]\n"
                              "    actions: [a, [b]]\n"
                              "types: [room]\n"
                              "goals: {}\n");
  EXPECT_EQ(errors_of(p), (Errors{"3:18: expected a number for 'probability', got 'abc'",
                                  "4:14: expected a list of strings for 'actions', got a map",
                                  "6:18: expected a number for 'probability', got a sequence",
                                  "7:18: expected a list of strings for 'actions', got a sequence in the list",
                                  "8:8: expected a map for 'types', got a sequence",
                                  "9:8: expected a list for 'goals', got a map"}));
}

TEST_F(LoaderTest, NonPositiveNumbersAndBadChoices) {
  const std::string p = write("p.yaml",
                              "goals:\n"
                              "  - {name: g, formula: x, weight: 0}\n"
                              "horizon: 1.5\n"
                              "robot-time: -3\n"
                              "success-threshold: -0.5\n"
                              "require-agendas: done\n");
  EXPECT_EQ(errors_of(p), (Errors{"2:35: 'weight' must be positive, got 0",
                                  "5:20: 'success-threshold' must be positive, got -0.5",
                                  "3:10: expected a whole number of minutes for 'horizon', got 1.5",
                                  "4:13: 'robot-time' must not be negative, got -3",
                                  "6:18: expected one of 'any', 'completed', 'not-completed' for "
                                  "'require-agendas', got 'done'"}));
}

TEST_F(LoaderTest, HumanActionsHaveNoPrecondition) {
  const std::string p = write("p.yaml",
                              "human-actions:\n"
                              "  - action: eat\n"
                              "    precondition: \"true\"\n"
                              "    duration: 5\n");
  EXPECT_EQ(errors_of(p), (Errors{"3:5: human actions have no precondition"}));
}

TEST_F(LoaderTest, EffectsAndOutcomesTogether) {
  const std::string p = write("p.yaml",
                              "robot-actions:\n"
                              "  - action: a\n"
                              "    duration: 1\n"
                              "    outcomes: [{probability: 1, effects: [\"x := 1\"]}]\n"
                              "    effects: [\"x := 2\"]\n");
  EXPECT_EQ(errors_of(p), (Errors{"5:5: use either 'effects' or 'outcomes' in an action, not both"}));
}

TEST_F(LoaderTest, IncludeCycleNamesTheChain) {
  const std::string a = write("a.yaml", "include: b.yaml\n");
  const std::string b = write("b.yaml", "horizon: 1\ninclude: [a.yaml]\n");
  Diagnostics diags;
  EXPECT_FALSE(load_problem_file(a, diags).has_value());
  ASSERT_EQ(diags.items().size(), 1u);
  const planner::Diagnostic& d = diags.items()[0];
  EXPECT_EQ(d.loc.file, b);
  EXPECT_EQ(d.loc.line, 2);
  EXPECT_EQ(d.loc.col, 11);
  EXPECT_EQ(d.message, "include cycle: " + a + " -> " + b + " -> " + a);
}

TEST_F(LoaderTest, MissingIncludedFileAtTheIncludeEntry) {
  const std::string p = write("p.yaml", "include: [ok.yaml, nothere.yaml]\n");
  write("ok.yaml", "horizon: 3\n");
  Diagnostics diags;
  EXPECT_FALSE(load_problem_file(p, diags).has_value());
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].loc.file, p);
  EXPECT_EQ(diags.items()[0].loc.line, 1);
  EXPECT_EQ(diags.items()[0].loc.col, 20);
  EXPECT_EQ(diags.items()[0].message, "cannot open file '" + (dir_ / "nothere.yaml").string() + "'");
}

TEST_F(LoaderTest, MissingTopLevelFile) {
  const std::string p = (dir_ / "absent.yaml").string();
  Diagnostics diags;
  EXPECT_FALSE(load_problem_file(p, diags).has_value());
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].loc.file, p);
  EXPECT_EQ(diags.items()[0].message, "cannot open file '" + p + "'");
}

TEST_F(LoaderTest, AllErrorsCollectedAcrossSectionsAndFiles) {
  write("dom.yaml", "types:\n  room: {include: [x]}\nfunctions:\n  f: [int]\n");
  const std::string p = write("p.yaml",
                              "include: dom.yaml\n"
                              "goals:\n"
                              "  - {name: g, formula: x}\n"
                              "  - 42\n"
                              "horizon: soon\n"
                              "bogus: 1\n");
  const Errors e = errors_of(p);
  ASSERT_EQ(e.size(), 6u) << ::testing::PrintToString(e);
  // In the order found: top-level keys are checked before the included file is read.
  EXPECT_TRUE(e[0].starts_with("6:1: unknown key 'bogus' at the top level")) << e[0];
  EXPECT_EQ(e[1], "2:10: unknown key 'include' in type 'room' (did you mean 'includes'?)");
  EXPECT_EQ(e[2], "4:6: expected a string for 'f', got a sequence");
  EXPECT_EQ(e[3], "4:5: expected a map in 'goals', got '42'");
  EXPECT_EQ(e[4], "3:5: missing key 'weight' in goal");
  EXPECT_EQ(e[5], "5:10: expected a number for 'horizon', got 'soon'");
}

TEST_F(LoaderTest, QuotedTextLocatedInsideTheQuotes) {
  const std::string p = write("p.yaml",
                              "goals:\n"
                              "  - name: g\n"
                              "    formula: \"a and\"\n"  // quote at col 14
                              "    weight: 1\n"
                              "constraints:\n"
                              "  - name: 'c'\n"
                              "    formula: 'it''s'\n"
                              "  - name: b\n"
                              "    formula: |\n"
                              "      a and\n"
                              "  - name: m\n"
                              "    formula: x and\n"
                              "      y\n");
  const ProblemSpec spec = load_ok(p);
  ASSERT_EQ(spec.goals.size(), 1u);
  const planner::Text& f = spec.goals[0].formula;
  EXPECT_EQ(f.text, "a and");
  EXPECT_EQ(f.loc.file, p);
  EXPECT_EQ(f.loc.line, 3);
  EXPECT_EQ(f.loc.col, 15);
  EXPECT_EQ(f.col_step, 1);
  EXPECT_EQ(f.at(2).col, 17);
  EXPECT_EQ(spec.goals[0].weight->value, 1.0);
  EXPECT_EQ(spec.goals[0].name.loc.col, 11);  // plain scalar: its own column

  ASSERT_EQ(spec.constraints.size(), 3u);
  EXPECT_EQ(spec.constraints[0].name.loc.col, 12);
  EXPECT_EQ(spec.constraints[0].name.col_step, 1);
  EXPECT_EQ(spec.constraints[0].formula.text, "it's");  // escaped quote: columns do not map
  EXPECT_EQ(spec.constraints[0].formula.loc.col, 15);
  EXPECT_EQ(spec.constraints[0].formula.col_step, 0);
  EXPECT_EQ(spec.constraints[1].formula.text, "a and\n");  // block scalar
  EXPECT_EQ(spec.constraints[1].formula.col_step, 0);
  EXPECT_EQ(spec.constraints[1].formula.at(3).col, spec.constraints[1].formula.loc.col);
  EXPECT_EQ(spec.constraints[2].formula.text, "x and y");  // multi-line plain scalar
  EXPECT_EQ(spec.constraints[2].formula.col_step, 0);
}

TEST_F(LoaderTest, IncludesMergeListsAndIncludingFileWins) {
  write("domain/base.yaml",
        "domain: vacuum\n"
        "horizon: 100\n"
        "types:\n  room: {}\n  location: {includes: [room]}\n"
        "functions:\n  dirt(room): int 0..9\n"
        "goals:\n  - {name: g1, formula: \"a\", weight: 1}\n");
  write("domain/extra.yaml", "include: base.yaml\nfunctions:\n  robot-in: location\n");
  const std::string p = write("problems/p.yaml",
                              "goals:\n  - {name: g2, formula: \"b\", weight: 2}\n"
                              "include: [../domain/extra.yaml, ../domain/base.yaml]\n"
                              "problem: example\n"
                              "horizon: 600\n"
                              "objects:\n  room: [r1, r2]\n  location: dock\n");
  const ProblemSpec spec = load_ok(p);
  EXPECT_EQ(spec.name, "example");
  EXPECT_EQ(spec.loc.line, 4);
  ASSERT_TRUE(spec.horizon.has_value());
  EXPECT_EQ(spec.horizon->value, 600.0);
  ASSERT_EQ(spec.types.size(), 2u);  // base.yaml read once although included twice
  EXPECT_EQ(spec.types[1].name.text, "location");
  ASSERT_EQ(spec.types[1].includes.size(), 1u);
  EXPECT_EQ(spec.types[1].name.loc.file, (dir_ / "domain/base.yaml").string());
  ASSERT_EQ(spec.functions.size(), 2u);
  EXPECT_EQ(spec.functions[0].signature.text, "dirt(room)");
  EXPECT_EQ(spec.functions[0].range.text, "int 0..9");
  EXPECT_EQ(spec.functions[1].signature.text, "robot-in");
  ASSERT_EQ(spec.goals.size(), 2u);
  EXPECT_EQ(spec.goals[0].name.text, "g1");
  EXPECT_EQ(spec.goals[1].name.text, "g2");
  ASSERT_EQ(spec.objects.size(), 2u);
  ASSERT_EQ(spec.objects[1].names.size(), 1u);
  EXPECT_EQ(spec.objects[1].names[0].text, "dock");
}

TEST_F(LoaderTest, ShorthandEffectsAndFullAction) {
  const std::string p = write("p.yaml",
                              "robot-actions:\n"
                              "  - action: \"robot-clean(r: room)\"\n"
                              "    precondition: \"dirt(r) > 0\"\n"
                              "    duration: 10\n"
                              "    cost: 2\n"
                              "    outcomes:\n"
                              "      - probability: 0.9\n"
                              "        effects: [\"dirt(r) := dirt(r) - 1\"]\n"
                              "      - probability: 0.1\n"
                              "    observe: [\"human-in = r1\", {literal: \"sense dirt(r)\", when: \"robot-in = r\"}]\n"
                              "human-actions:\n"
                              "  - action: watch-tv\n"
                              "    duration: 60\n"
                              "    effects: \"human-in := r1\"\n"
                              "    observe: \"human-in = r1\"\n"
                              "initial-state:\n  robot-in: dock\n  human-wants-drink: false\n"
                              "initial-states:\n  - probability: 0.5\n    state: {dirt(r2): 1}\n"
                              "require-agendas: not-completed\n");
  const ProblemSpec spec = load_ok(p);
  ASSERT_EQ(spec.robot_actions.size(), 1u);
  const planner::ActionSpec& clean = spec.robot_actions[0];
  EXPECT_EQ(clean.signature.text, "robot-clean(r: room)");
  EXPECT_EQ(clean.signature.loc.col, 14);
  EXPECT_EQ(clean.duration.text, "10");
  ASSERT_TRUE(clean.cost.has_value());
  EXPECT_EQ(clean.cost->text, "2");
  ASSERT_EQ(clean.outcomes.size(), 2u);
  EXPECT_EQ(clean.outcomes[0].probability.value, 0.9);
  EXPECT_TRUE(clean.outcomes[1].effects.empty());
  ASSERT_EQ(clean.observations.size(), 2u);
  EXPECT_FALSE(clean.observations[0].when.has_value());
  ASSERT_TRUE(clean.observations[1].when.has_value());
  EXPECT_EQ(clean.observations[1].when->text, "robot-in = r");

  ASSERT_EQ(spec.human_actions.size(), 1u);
  const planner::ActionSpec& tv = spec.human_actions[0];
  ASSERT_EQ(tv.outcomes.size(), 1u);
  EXPECT_EQ(tv.outcomes[0].probability.value, 1.0);
  ASSERT_EQ(tv.outcomes[0].effects.size(), 1u);
  EXPECT_EQ(tv.outcomes[0].effects[0].text, "human-in := r1");
  EXPECT_EQ(tv.outcomes[0].effects[0].loc.line, 14);
  EXPECT_EQ(tv.outcomes[0].effects[0].loc.col, 15);
  ASSERT_EQ(tv.observations.size(), 1u);

  ASSERT_EQ(spec.initial_state.size(), 2u);
  EXPECT_EQ(spec.initial_state[1].second.text, "false");
  ASSERT_EQ(spec.initial_states.size(), 1u);
  EXPECT_EQ(spec.initial_states[0].assignments[0].first.text, "dirt(r2)");
  EXPECT_EQ(spec.require_agendas, planner::AgendaRequirement::NotCompleted);
}

TEST_F(LoaderTest, NeverCrashesOnGarbage) {
  const std::vector<std::string> inputs = {
      "",  "- a\n- b\n", "just text", std::string(5000, '['), "a: &x {b: 1}\ngoals: *x\n",
      "goals: [[[1]]]\nrobot-actions: [{action: [x], duration: {}, outcomes: 3, observe: [[1]]}]\n",
      "types: {? [a]: b}\ninitial-state: {x: [1]}\ninitial-states: [{state: 3}]\n",
      std::string("\xff\xfe\x00\x01", 4), "\t\t: : :\n"};
  for (const std::string& input : inputs) {
    Diagnostics diags;
    EXPECT_NO_THROW((void)load_problem_file(write("g.yaml", input), diags)) << input;
  }
}

}  // namespace
}  // namespace cohabit::app
