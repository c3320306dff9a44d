// `cohabit test`'s runner (experiments/scenario_tests.h) on a folder of the three-rooms
// afternoon: which files it takes, the runs a case selects (cases naming one run share it), the
// checks in file, case and bound order whatever the jobs, failures counted, bad agendas and
// missing paths refused, and the JUnit XML it makes of them (escaped, parseable shape).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/loader/scenario_expect.h"
#include "app/loader/scenario_loader.h"
#include "experiments/scenario_tests.h"

namespace cohabit::experiments {
namespace {

namespace fs = std::filesystem;

const std::string kRoot = COHABIT_SOURCE_DIR;

/// The afternoon with `expect` appended (absolute paths, so that it can live anywhere).
std::string afternoon(const std::string& expect) {
  std::ifstream in(kRoot + "/scenarios/three-rooms/afternoon.yaml");
  std::string text;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("home:", 0) == 0) line = "home: " + kRoot + "/scenarios/homes/three-rooms.yaml";
    if (line.rfind("problem:", 0) == 0) line = "problem: " + kRoot + "/scenarios/three-rooms/problem.yaml";
    if (line.rfind("expect:", 0) == 0) break;  // the shipped file's own expectations
    text += line + "\n";
  }
  return text + expect;
}

/// The app's loader, as the test needs it (the app's own adds the checks of `cohabit run`).
std::optional<ScenarioUnderTest> load(const std::string& path, planner::Diagnostics& diags) {
  const auto scenario = app::is_scenario_file(path, diags);
  if (!scenario) return std::nullopt;
  ScenarioUnderTest out;
  if (!*scenario) return out;
  auto bundle = app::load_scenario_bundle(path, diags);
  if (!bundle) return std::nullopt;
  out.kind = bundle->scenario.expect.empty() ? ScenarioUnderTest::Kind::no_expectations
                                             : ScenarioUnderTest::Kind::with_expectations;
  if (bundle->scenario.expect.empty()) return out;
  out.scenario = std::make_unique<executor::Scenario>(executor::Scenario{
      bundle->scenario.name, std::move(*bundle->problem), std::move(bundle->plan), bundle->scenario.def,
      bundle->scenario.until_minutes, bundle->scenario.clock_minutes});
  out.expect = bundle->scenario.expect;
  return out;
}

class ScenarioTests : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cohabit-scenario-tests-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "a");
    fs::create_directories(dir_ / "b");
    // Seed 7 by default; the second case names seed 7 again (shared run) and seed 8.
    write("a/afternoon.yaml", afternoon("expect:\n"
                                        "  - success-degree: \">= 0.999\"\n"
                                        "    shared-room-minutes: \"== 0\"\n"
                                        "  - seed: [7, 8]\n"
                                        "    outcome: success\n"
                                        "    replans: \"> 100\"\n"));
    write("b/plain.yaml", afternoon(""));
    fs::copy_file(kRoot + "/scenarios/homes/three-rooms.yaml", dir_ / "b" / "home.yaml");
    write("b/notes.txt", "not yaml at all: {");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  ScenarioTestReport run(int jobs) {
    ScenarioTestSpec spec;
    spec.paths = {dir_.string()};
    spec.jobs = jobs;
    return run_scenario_tests(spec, load);
  }
  fs::path dir_;
};

TEST_F(ScenarioTests, FoldersGiveTheirYamlFilesSortedAndMissingPathsAreRefused) {
  std::string error;
  const auto files = scenario_test_files({dir_.string(), (dir_ / "a" / "afternoon.yaml").string()}, error);
  ASSERT_TRUE(files.has_value()) << error;
  EXPECT_EQ(*files, (std::vector<std::string>{(dir_ / "a" / "afternoon.yaml").string(), (dir_ / "b" / "home.yaml").string(),
                                              (dir_ / "b" / "plain.yaml").string()}));
  EXPECT_FALSE(scenario_test_files({(dir_ / "nowhere").string()}, error).has_value());
  EXPECT_EQ(error, (dir_ / "nowhere").string() + ": error: no such file or folder");
}

TEST_F(ScenarioTests, ChecksComeInFileCaseAndBoundOrderWhateverTheJobs) {
  const ScenarioTestReport one = run(1);
  ASSERT_EQ(one.outcome, Outcome::Done) << one.message << one.diags.format();
  ASSERT_EQ(one.files.size(), 3u);
  EXPECT_EQ(one.files[1].kind, ScenarioUnderTest::Kind::not_a_scenario);
  EXPECT_EQ(one.files[2].kind, ScenarioUnderTest::Kind::no_expectations);
  const ScenarioTestFile& f = one.files[0];
  ASSERT_EQ(f.kind, ScenarioUnderTest::Kind::with_expectations);
  // Seed 7 is run once for both cases.
  ASSERT_EQ(f.runs.size(), 2u);
  EXPECT_EQ(f.runs[0].label, "agenda A1 seed 7");
  EXPECT_EQ(f.runs[1].label, "agenda A1 seed 8");
  std::vector<std::string> lines;
  for (const Check& c : f.checks) lines.push_back(check_line(f, c));
  const std::string p = f.path;
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0], "PASS " + p + " [agenda A1 seed 7] success-degree 1.000 >= 0.999");
  EXPECT_EQ(lines[1], "PASS " + p + " [agenda A1 seed 7] shared-room-minutes 0.000 == 0");
  EXPECT_EQ(lines[2], "PASS " + p + " [agenda A1 seed 7] outcome success == success");
  EXPECT_EQ(lines[3].rfind("FAIL " + p + " [agenda A1 seed 7] replans ", 0), 0u) << lines[3];
  EXPECT_NE(lines[3].find(" > 100  (expected at " + p + ":"), std::string::npos) << lines[3];
  EXPECT_EQ(lines[4], "PASS " + p + " [agenda A1 seed 8] outcome success == success");
  EXPECT_EQ(lines[5].rfind("FAIL " + p + " [agenda A1 seed 8] replans ", 0), 0u) << lines[5];
  EXPECT_EQ(one.passed, 4u);
  EXPECT_EQ(one.failed, 2u);

  const ScenarioTestReport two = run(2);
  ASSERT_EQ(two.outcome, Outcome::Done);
  ASSERT_EQ(two.files[0].checks.size(), f.checks.size());
  for (std::size_t i = 0; i < f.checks.size(); ++i)
    EXPECT_EQ(check_line(two.files[0], two.files[0].checks[i]), lines[i]);

  const std::string xml = junit_xml(one);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"cohabit test\" tests=\"7\" failures=\"2\" skipped=\"1\"", 0), 0u) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"three-rooms-afternoon\" name=\"[agenda A1 seed 7] success-degree &gt;= 0.999\"/>"),
            std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"expectation\" message=\"replans "), std::string::npos) << xml;
  EXPECT_NE(xml.find(", expected &gt; 100\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"no expectations\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("home.yaml"), std::string::npos) << "a home is no test suite\n" << xml;
}

TEST_F(ScenarioTests, AnAgendaTheProblemLacksIsBadInputAtItsCase) {
  write("a/afternoon.yaml", afternoon("expect:\n  - agenda: A9\n    replans: 0\n"));
  const ScenarioTestReport r = run(1);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  const std::string head = afternoon("");
  const auto case_line = std::count(head.begin(), head.end(), '\n') + 2;  // after `expect:`
  EXPECT_NE(r.message.find("afternoon.yaml:" + std::to_string(case_line) + ":5: error:"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(": error: the problem has no agenda 'A9' (it has A1, A2, A3)"), std::string::npos) << r.message;
}

TEST_F(ScenarioTests, AFileNamedThatIsNoScenarioIsRefusedAndAFolderSkipsIt) {
  ScenarioTestSpec spec;
  spec.paths = {(dir_ / "b" / "home.yaml").string()};
  const ScenarioTestReport r = run_scenario_tests(spec, load);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_EQ(r.message, (dir_ / "b" / "home.yaml").string() + ": error: not a scenario (a scenario has 'home:' and 'human:')");
}

TEST(JunitXml, EscapesTextAndAttributes) {
  ScenarioTestReport report;
  ScenarioTestFile f;
  f.path = "odd/<a&b>\".yaml";
  f.kind = ScenarioUnderTest::Kind::with_expectations;
  f.name = "it's";
  f.runs.push_back({"agenda A<1> seed 1", "", planner::StopReason::none, 0});
  Check c;
  c.bound.figure = "branch-taken";
  c.bound.op = executor::CompareOp::eq;
  c.bound.text = "x&y";
  c.verdict = {false, "a<b\x01", "== x&y"};
  f.checks.push_back(c);
  report.files.push_back(f);
  report.failed = 1;
  const std::string xml = junit_xml(report);
  EXPECT_NE(xml.find("<testsuite name=\"odd/&lt;a&amp;b&gt;&quot;.yaml\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("classname=\"it&apos;s\" name=\"[agenda A&lt;1&gt; seed 1] branch-taken == x&amp;y\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("message=\"branch-taken a&lt;b?, expected == x&amp;y\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
}

}  // namespace
}  // namespace cohabit::experiments
