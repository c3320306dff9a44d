// The paper's four benchmarks, every generated problem, against the answers recorded in
// tests/data/bench-golden/ (written by the planner of 985a54c and unchanged since). Issue 17 asks
// that a faster search and the fixed-duration case of the new models give exactly today's
// answers on every generated problem: status, value, cost, belief situations expanded and the
// independent evaluator's verdict, with and without search control. A change to the generator
// or to the planner's semantics shows here first; if it is meant, the golden files are rewritten
// from a run that was checked by other means, and the commit says why.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::experiments {
namespace {

using app::testing::CliResult;
using app::testing::fresh_dir;
using app::testing::read_csv;
using app::testing::run_cohabit;

using Row = std::map<std::string, std::string>;

class BenchGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(BenchGolden, EveryProblemGivesTheRecordedAnswers) {
  const std::string setup = GetParam();
  const std::string out = fresh_dir("bench-golden", setup);
  const CliResult r = run_cohabit("bench --setup " + setup + " --out " + out + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;

  std::map<std::pair<std::string, std::string>, Row> golden;
  for (Row& g : read_csv(std::string(COHABIT_SOURCE_DIR) + "/tests/data/bench-golden/" + setup + ".csv"))
    golden[{g.at("file"), g.at("control")}] = std::move(g);
  ASSERT_FALSE(golden.empty());

  const std::vector<Row> rows = read_csv(out + "/results.csv");
  ASSERT_EQ(rows.size(), golden.size()) << "a different number of runs than recorded";
  int differing = 0;
  for (const Row& row : rows) {
    const auto key = std::make_pair(row.at("file"), row.at("control"));
    const auto it = golden.find(key);
    ASSERT_NE(it, golden.end()) << key.first << " " << key.second << " is not in the golden file";
    for (const char* column : {"status", "value", "cost", "expanded", "verified"}) {
      if (row.at(column) == it->second.at(column)) continue;
      ++differing;
      ADD_FAILURE() << key.first << " (control " << key.second << "): " << column << " " << row.at(column)
                    << ", recorded " << it->second.at(column);
      if (differing >= 20) return;  // enough to see the pattern
    }
  }
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Paper, BenchGolden, ::testing::Values("vacuum-1", "vacuum-2", "vacuum-3", "table"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace cohabit::experiments
