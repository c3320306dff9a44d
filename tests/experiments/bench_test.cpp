// The bench of experiments/bench.h, called as a library: results.csv rows (format, parse, a killed
// bench's partial last line), the summary's comparison in the paper's terms, the plot through an
// injected ToolRunner (a fake gnuplot: called how, missing, failing), and run_bench() with the YAML
// loader injected (--resume runs nothing twice).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "app/loader/yaml_loader.h"
#include "experiments/bench.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::experiments {
namespace {

namespace fs = std::filesystem;
using app::testing::fresh_dir;
using app::testing::slurp;

RunRecord record(const std::string& file, int agendas, int events, const std::string& control, double value,
                 double cost) {
  RunRecord r;
  r.file = file;
  r.agendas = agendas;
  r.events = events;
  r.control = control;
  r.cpu_seconds = 0.25;
  r.wall_seconds = 0.5;
  r.expanded = 1234;
  r.value = value;
  r.cost = cost;
  r.status = "optimal";
  r.peak_bytes = 4096;
  r.verified = "yes";
  return r;
}

TEST(Results, RowsRoundTripAndPartialLinesAreDropped) {
  const RunRecord r = record("vacuum-1-a3-e5-2.yaml", 3, 5, "domain", 0.75, 12.5);
  const std::string line = format_record(r);
  ASSERT_EQ(line.back(), '\n');
  RunRecord back;
  ASSERT_TRUE(parse_record(line.substr(0, line.size() - 1), back));
  EXPECT_EQ(format_record(back), line);
  EXPECT_FALSE(parse_record(results_header(), back));
  EXPECT_FALSE(parse_record("vacuum-1-a3-e5-2.yaml,3,5,dom", back));

  const std::string path = fresh_dir("experiments", "results.csv");
  fs::create_directories(fs::path(path).parent_path());
  {
    ResultsFile file(path, {}, false);
    ASSERT_TRUE(file.ok());
    ASSERT_TRUE(file.append(r));
  }
  { std::ofstream(path, std::ios::app) << "vacuum-1-a1-e1-0.yaml,1,1,no"; }  // killed mid-write
  const std::vector<RunRecord> rows = read_results(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(format_record(rows[0]), line);
  {
    ResultsFile kept(path, rows, true);  // --resume: the complete rows stay, appended after
    ASSERT_TRUE(kept.append(record("vacuum-1-a1-e1-0.yaml", 1, 1, "none", 1, 3)));
  }
  EXPECT_EQ(read_results(path).size(), 2u);
  EXPECT_EQ(slurp(path).find("dom\n"), std::string::npos) << "the partial line is gone";
}

TEST(Summary, ComparesDomainKnowledgeWithBruteForce) {
  const experiments::Setup& setup = *find_setup("vacuum-1");
  const std::vector<RunRecord> rows = {
      record("p0.yaml", 1, 1, "none", 1.0, 10), record("p0.yaml", 1, 1, "domain", 1.0, 12),
      record("p1.yaml", 1, 3, "none", 1.0, 5), record("p1.yaml", 1, 3, "domain", 0.9, 5)};
  BenchTotals totals;
  totals.problems = 2;
  const std::string md = summary_markdown(setup, rows, totals);
  EXPECT_NE(md.find("# Bench `vacuum-1`"), std::string::npos) << md;
  EXPECT_NE(md.find("2 problems (vacuum domain, 3 rooms"), std::string::npos) << md;
  EXPECT_NE(md.find("50.00 % of the problems (1 out of 2)"), std::string::npos) << md;
  EXPECT_NE(md.find("in 1 out of 1 problems of the same success degree"), std::string::npos) << md;
  EXPECT_NE(md.find("increased by 20.00 %"), std::string::npos) << md;
  EXPECT_NE(md.find("4 policies pass, 0 fail"), std::string::npos) << md;
}

TEST(Plot, RunsGnuplotThroughTheInjectedRunner) {
  const experiments::Setup& setup = *find_setup("vacuum-1");
  const std::string dir = fresh_dir("experiments", "plot");
  fs::create_directories(dir);
  const std::vector<RunRecord> rows = {record("p0.yaml", 1, 1, "none", 1, 1), record("p0.yaml", 1, 1, "domain", 1, 1)};
  std::vector<std::string> argv;
  std::string cwd;
  const ToolRunner fake = [&](const std::vector<std::string>& a, const std::string& c) {
    argv = a;
    cwd = c;
    return ToolRun{true, 0, "a warning\n"};
  };
  std::string message;
  ASSERT_TRUE(write_plot(dir, setup, rows, fake, message)) << message;
  EXPECT_EQ(argv, (std::vector<std::string>{"gnuplot", "vacuum-1-plot.gp"}));
  EXPECT_EQ(cwd, dir);
  EXPECT_NE(slurp(dir + "/vacuum-1-plot.gp").find("set output 'vacuum-1.png'"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/vacuum-1-none.dat"), "# 1 agendas x 1 events\n0.250000\n\n\n");
  EXPECT_EQ(slurp(dir + "/vacuum-1-plot.log"), "a warning\n");

  const ToolRunner missing = [](const std::vector<std::string>&, const std::string&) { return ToolRun{}; };
  EXPECT_FALSE(write_plot(dir, setup, rows, missing, message));
  EXPECT_NE(message.find("gnuplot not found"), std::string::npos) << message;
  const ToolRunner failing = [](const std::vector<std::string>&, const std::string&) {
    return ToolRun{true, 1, "syntax error\n"};
  };
  EXPECT_FALSE(write_plot(dir, setup, rows, failing, message));
  EXPECT_NE(message.find("gnuplot failed"), std::string::npos) << message;
  EXPECT_EQ(slurp(dir + "/vacuum-1-plot.log"), "syntax error\n");
  EXPECT_FALSE(write_plot(dir, setup, rows, nullptr, message));
  EXPECT_FALSE(write_plot(dir, setup, {}, fake, message)) << "no runs, no plot";
}

TEST(Bench, ResumeRunsNothingTwice) {
  BenchOptions o;
  o.setup = find_setup("vacuum-1");
  o.out_dir = fresh_dir("experiments", "resume");
  o.limit = 2;
  o.count_per_cell = 1;
  o.controls = {"none", "domain"};
  o.load_problem = app::load_grounded_problem;  // no run_tool: the plot is skipped
  ASSERT_EQ(run_bench(o).outcome, Outcome::Done);
  const std::string results = o.out_dir + "/results.csv";
  const std::vector<RunRecord> all = read_results(results);
  ASSERT_EQ(all.size(), 4u);
  // A killed bench: two complete rows and a partial last line. Resume drops the partial line,
  // keeps the complete rows and runs the other two.
  {
    ResultsFile kept(results, {all[0], all[1]}, true);
    ASSERT_TRUE(kept.ok());
  }
  { std::ofstream(results, std::ios::app) << "vacuum-1-a1-e3-0.yaml,1,3,dom"; }
  o.resume = true;
  ASSERT_EQ(run_bench(o).outcome, Outcome::Done);
  const std::vector<RunRecord> rows = read_results(results);
  EXPECT_EQ(rows.size(), 4u) << slurp(results);
  std::map<std::string, int> runs;
  for (const RunRecord& r : rows) ++runs[r.file + " " + r.control];
  for (const auto& [k, n] : runs) EXPECT_EQ(n, 1) << k;
  EXPECT_NE(slurp(o.out_dir + "/summary.md").find("4 policies pass, 0 fail"), std::string::npos);
}

TEST(Bench, AResumeWithOtherParametersIsRefusedNamingTheFirstThatDiffers) {
  BenchOptions o;
  o.setup = find_setup("vacuum-1");
  o.out_dir = fresh_dir("experiments", "resume-other");
  o.limit = 1;
  o.count_per_cell = 1;
  o.controls = {"none"};
  o.load_problem = app::load_grounded_problem;
  ASSERT_EQ(run_bench(o).outcome, Outcome::Done);
  const std::string before = slurp(o.out_dir + "/results.csv");
  o.resume = true;
  o.seed = 2;  // other problems under the same file names: their rows must not mix
  BenchResult r = run_bench(o);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_NE(r.error.find("--resume: " + o.out_dir + "/bench.json was started with other parameters (seed: 2 here, 1 "
                         "in the folder)"),
            std::string::npos)
      << r.error;
  o.seed = 1;
  o.controls = {"none", "domain"};
  r = run_bench(o);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_NE(r.error.find("(controls: none,domain here, none in the folder)"), std::string::npos) << r.error;
  // Without --resume a folder with rows is not started afresh either.
  o.controls = {"none"};
  o.resume = false;
  r = run_bench(o);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_NE(r.error.find("already holds a bench (1 rows in results.csv): add --resume"), std::string::npos) << r.error;
  EXPECT_EQ(slurp(o.out_dir + "/results.csv"), before) << "a refused bench changes nothing";
  // The same parameters go on (nothing left to run).
  o.resume = true;
  EXPECT_EQ(run_bench(o).outcome, Outcome::Done);
}

TEST(Bench, AFolderOfSomethingElseIsRefusedAndABadInputLeavesNoFolder) {
  BenchOptions o;
  o.setup = find_setup("vacuum-1");
  o.load_problem = app::load_grounded_problem;
  o.out_dir = fresh_dir("experiments", "foreign");
  fs::create_directories(o.out_dir);
  std::ofstream(o.out_dir + "/notes.txt") << "mine\n";
  BenchResult r = run_bench(o);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_NE(r.error.find("holds other files and no bench.json"), std::string::npos) << r.error;
  EXPECT_EQ(slurp(o.out_dir + "/notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(o.out_dir + "/bench.json"));

  o.out_dir = fresh_dir("experiments", "bad-problems");
  o.problems_dir = "/nonexistent/cohabit-problems";
  r = run_bench(o);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_FALSE(fs::exists(o.out_dir)) << "nothing is left of a bench refused for bad input";
}

TEST(Bench, TheLoaderIsRequired) {
  BenchOptions o;
  o.setup = find_setup("vacuum-1");
  o.out_dir = fresh_dir("experiments", "no-loader");
  const BenchResult r = run_bench(o);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_EQ(r.error, "no problem loader given");
}

}  // namespace
}  // namespace cohabit::experiments
