// Scenario tests of `cohabit generate` and `cohabit bench` (the command line end to end): a few
// problems of each of the paper's setups are generated and solved in both search-control modes, and
// results.csv is checked (optimal, value in [0, 1], domain knowledge never above brute force, every
// policy verified by the independent evaluator); bad arguments exit 2. The library's own behaviour
// (determinism, --resume, the CSV rows, the summary, the plot) is tested in tests/experiments/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cohabit;
using testing::read_csv;
using testing::slurp;

/// A fresh folder under the temporary directory, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("cohabit-bench-test-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  [[nodiscard]] std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

class BenchSetup : public ::testing::TestWithParam<const char*> {};

TEST_P(BenchSetup, FewProblemsAreOptimalVerifiedAndControlNeverBeatsBruteForce) {
  const std::string setup = GetParam();
  TempDir dir(setup);
  const CliResult r = run_cohabit("bench --setup " + setup + " --out " + dir.str() +
                                  " --limit 3 --count-per-cell 1 --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;

  const auto index = read_csv(dir.str() + "/problems/index.csv");
  ASSERT_EQ(index.size(), 3u);
  for (const auto& p : index) {
    EXPECT_EQ(p.at("setup"), setup);
    EXPECT_TRUE(fs::exists(dir.str() + "/problems/" + p.at("file"))) << p.at("file");
    EXPECT_GE(std::stoi(p.at("attempts")), 1);
  }

  const auto rows = read_csv(dir.str() + "/results.csv");
  ASSERT_EQ(rows.size(), 6u) << slurp(dir.str() + "/results.csv");
  std::map<std::string, double> none, domain;
  for (const auto& row : rows) {
    const std::string& file = row.at("file");
    EXPECT_EQ(row.at("status"), "optimal") << file << " " << row.at("control");
    const double value = std::stod(row.at("value"));
    EXPECT_GE(value, 0.0) << file;
    EXPECT_LE(value, 1.0 + 1e-9) << file;
    if (row.count("verified")) {
      EXPECT_EQ(row.at("verified"), "yes") << file << " " << row.at("control");
    }
    (row.at("control") == "none" ? none : domain)[file] = value;
  }
  ASSERT_EQ(none.size(), 3u);
  ASSERT_EQ(domain.size(), 3u);
  for (const auto& [file, v] : domain) {
    ASSERT_TRUE(none.count(file)) << file;
    EXPECT_LE(v, none[file] + 1e-9) << file << ": domain knowledge above the exhaustive optimum";
  }
  // Brute force finds the optimum the generator accepted the problem for.
  for (const auto& p : index) EXPECT_NEAR(none[p.at("file")], std::stod(p.at("value")), 1e-9) << p.at("file");

  const std::string summary = slurp(dir.str() + "/summary.md");
  EXPECT_NE(summary.find("## Planning time (CPU seconds)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("6 policies pass, 0 fail"), std::string::npos) << summary;
}

INSTANTIATE_TEST_SUITE_P(Paper, BenchSetup, ::testing::Values("vacuum-1", "vacuum-2", "vacuum-3", "table"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(Bench, ResumeWithAnotherSeedIsRefusedNamingIt) {
  TempDir dir("resume-seed");
  const std::string base = "bench --setup vacuum-1 --out " + dir.str() + " --limit 1 --count-per-cell 1 --control none";
  ASSERT_EQ(run_cohabit(base).code, 0);
  const std::string rows = slurp(dir.str() + "/results.csv");
  const CliResult other = run_cohabit(base + " --resume --seed 2");
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("cohabit bench: error: --resume: " + dir.str() +
                              "/bench.json was started with other parameters (seed: 2 here, 1 in the folder)"),
            std::string::npos)
      << other.output;
  const CliResult budget = run_cohabit(base + " --resume --max-seconds 5");
  EXPECT_EQ(budget.code, 2) << budget.output;
  EXPECT_NE(budget.output.find("(max-seconds: 5 here, 0 in the folder)"), std::string::npos) << budget.output;
  const CliResult again = run_cohabit(base);
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("already holds a bench (1 rows in results.csv): add --resume"), std::string::npos)
      << again.output;
  EXPECT_EQ(slurp(dir.str() + "/results.csv"), rows) << "the refused benches changed nothing";
  const CliResult same = run_cohabit(base + " --resume --jobs 2");  // jobs do not define a bench
  EXPECT_EQ(same.code, 0) << same.output;
}

TEST(Bench, BadArgumentsExitTwo) {
  EXPECT_EQ(run_cohabit("bench --setup vacuum-9 --out /tmp/cohabit-bench-never").code, 2);
  EXPECT_EQ(run_cohabit("bench --setup vacuum-1 --control fast --out /tmp/cohabit-bench-never").code, 2);
  EXPECT_EQ(run_cohabit("bench --setup vacuum-1 --problems /nonexistent --out /tmp/cohabit-bench-never").code, 2);
  const CliResult g = run_cohabit("generate --setup nope --out /tmp/cohabit-bench-never");
  EXPECT_EQ(g.code, 2);
  EXPECT_NE(g.output.find("unknown setup 'nope'"), std::string::npos) << g.output;
  EXPECT_EQ(run_cohabit("generate --setup table --domain /nonexistent.yaml --out /tmp/cohabit-bench-never").code, 2);
  fs::remove_all("/tmp/cohabit-bench-never");
}

}  // namespace
}  // namespace cohabit::app
