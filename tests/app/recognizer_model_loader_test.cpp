// The `recognizer: model:` section of scenario files (executor/given_model.h): what it reads, its
// mistakes at their line:col, names checked against the problem and the home, `cohabit check`
// refusing a bad one with exit 2, and `cohabit run` of the shipped example training nothing.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "app/loader/scenario_loader.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using Errors = std::vector<std::string>;

/// A scenario with two sensors and one rule; `model:` starts at line 14.
std::string head() {
  return "scenario: s\n"
         "home: " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/homes/peis-home.yaml\n"
         "problem: " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/problem.yaml\n"
         "seed: 1\n"
         "human:\n"
         "  agenda: A1\n"
         "  activities:\n"
         "    sleep: {place: bed}\n"
         "sensors:\n"
         "  pressure: [bed]\n"
         "recognizer:\n"
         "  kind: hmm\n"
         "  rules: [{action: lying, all: [mat-bed], place: bedroom}]\n";
}

class RecognizerModelLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() / ("cohabit-model-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& model) {
    const fs::path p = dir_ / "s.yaml";
    std::ofstream(p) << head() << model;
    return p.string();
  }

  static Errors format(const planner::Diagnostics& diags) {
    Errors out;
    for (const planner::Diagnostic& d : diags.items())
      out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " + d.message);
    return out;
  }

  fs::path dir_;
};

TEST_F(RecognizerModelLoader, ReadsEveryPart) {
  planner::Diagnostics diags;
  const std::optional<ScenarioFile> f = load_scenario_file(write("  model:\n"
                                                                 "    initial: {sleep: 1}\n"
                                                                 "    stay: {sleep: 0.9, bathe: 0.8}\n"
                                                                 "    otherwise: 0.01\n"
                                                                 "    refine: 3\n"
                                                                 "    emissions:\n"
                                                                 "      sleep: {on:mat-bed: 0.9, action:lying: 0.8}\n"),
                                                           diags);
  ASSERT_TRUE(f.has_value()) << diags.format();
  const executor::GivenActivityModel& m = f->def.recognizer.model;
  ASSERT_EQ(m.initial.size(), 1u);
  EXPECT_EQ(m.initial[0].name, "sleep");
  EXPECT_FALSE(m.stay_all.has_value());
  ASSERT_EQ(m.stay.size(), 2u);
  EXPECT_EQ(m.stay[1].name, "bathe");
  EXPECT_DOUBLE_EQ(m.stay[1].value, 0.8);
  EXPECT_DOUBLE_EQ(m.otherwise, 0.01);
  ASSERT_EQ(m.emissions.size(), 1u);
  ASSERT_EQ(m.emissions[0].on.size(), 2u);
  EXPECT_EQ(m.emissions[0].on[0].name, "on:mat-bed");
  EXPECT_EQ(m.emissions[0].on[1].line, 20);
  EXPECT_EQ(m.refine, 3);
}

TEST_F(RecognizerModelLoader, MistakesInTheSectionAtTheirPlace) {
  planner::Diagnostics diags;
  EXPECT_FALSE(load_scenario_file(write("  model:\n"
                                        "    stay: 1.5\n"
                                        "    otherwise: 0\n"
                                        "    emisions: {}\n"
                                        "    initial: [sleep]\n"
                                        "    refine: 1001\n"),
                                  diags)
                   .has_value());
  EXPECT_EQ(format(diags), (Errors{"17:5: unknown key 'emisions' in recognizer model (did you mean 'emissions'?)",
                                   "19:13: expected a whole number from 0 to 1000 for 'refine' (decimal digits only), got '1001'",
                                   "18:14: expected a map for 'initial', got a sequence",
                                   "15:11: 'stay' must be a number from 0 to 1, got 1.5",
                                   "16:16: 'otherwise' must be a number greater than 0 and at most 1, got 0"}));
}

TEST_F(RecognizerModelLoader, NamesAreCheckedAgainstTheProblemAndTheHome) {
  const std::string path = write("  model:\n"
                                 "    stay: {slep: 0.9}\n"
                                 "    emissions:\n"
                                 "      sleep: {on:mat-bd: 0.9, room:kitchen: 0.1}\n");
  const testing::CliResult r = testing::run_cohabit("check " + path);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":15:12: error: recognizer model: unknown activity 'slep' in stay (did you mean 'sleep'?)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(path + ":17:15: error: recognizer model: unknown feature 'on:mat-bd' in the emissions of "
                                 "'sleep' (did you mean 'on:mat-bed'?)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("room:kitchen"), std::string::npos) << r.output;  // a known feature
}

TEST_F(RecognizerModelLoader, TheShippedExampleRunsWithoutTrainingAndRecognizes) {
  const std::string out = testing::fresh_dir("RecognizerModelLoader", "given");
  const testing::CliResult r =
      testing::run_cohabit("run " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/morning-given-model.yaml --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string summary = testing::slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"training_days\": 0"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"kind\": \"hmm\""), std::string::npos) << summary;
}

TEST_F(RecognizerModelLoader, RefineRunsBaumWelchOnTheTrainingMorningsReadings) {
  // The shipped example with `refine: 2`, written next to it so its relative paths hold.
  std::string text = testing::slurp(std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/morning-given-model.yaml");
  const std::string anchor = "    initial: {sleep: 1}\n";
  ASSERT_NE(text.find(anchor), std::string::npos);
  text.replace(text.find(anchor), anchor.size(), anchor + "    refine: 2\n");
  text.replace(text.find("home: ../homes/"), 15, "home: " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/homes/");
  text.replace(text.find("problem: problem.yaml"), 21,
               "problem: " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/problem.yaml");
  const fs::path p = dir_ / "refine.yaml";
  std::ofstream(p) << text;
  const std::string out = (dir_ / "out").string();
  const testing::CliResult r = testing::run_cohabit("run " + p.string() + " --no-frames --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string summary = testing::slurp(out + "/summary.json");
  // Eight mornings simulated (four per agenda), their labels unused.
  EXPECT_NE(summary.find("\"training_days\": 8"), std::string::npos) << summary;
}

}  // namespace
}  // namespace cohabit::app
