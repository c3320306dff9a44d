// The problem generators of experiments/generate.h, called as a library: the setups and their
// keys, the problem seeds, the probability text, and generate_problems() with the YAML loader
// injected (deterministic, independent of the number of threads and of the cell sizes; the files
// load), or with a loader that fails or is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/loader/yaml_loader.h"
#include "experiments/generate.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::experiments {
namespace {

namespace fs = std::filesystem;
using app::testing::fresh_dir;
using app::testing::slurp;

/// The options of a small generation of `setup` into `out`, with the YAML loader.
GenerateOptions small(const char* setup, std::uint64_t seed, int count_per_cell, std::size_t limit,
                      const std::string& out) {
  GenerateOptions o;
  o.setup = find_setup(setup);
  o.seed = seed;
  o.count_per_cell = count_per_cell;
  o.limit = limit;
  o.out_dir = out;
  o.progress = false;
  o.load_problem = app::load_grounded_problem;
  return o;
}

TEST(Setups, ThePapersFourInOrder) {
  ASSERT_EQ(setups().size(), 4u);
  EXPECT_EQ(setup_names(), "vacuum-1, vacuum-2, vacuum-3, table");
  ASSERT_NE(find_setup("table"), nullptr);
  EXPECT_EQ(find_setup("table")->domain, "moving-table");
  EXPECT_EQ(find_setup("vacuum-4"), nullptr);
  const experiments::Setup& v1 = *find_setup("vacuum-1");
  const std::vector<ProblemKey> keys = problem_keys(v1, v1.count_per_cell);
  EXPECT_EQ(keys.size(), 81u);
  EXPECT_EQ(problem_name(v1, keys.front()), "vacuum-1-a1-e1-0");
  EXPECT_EQ(problem_name(v1, keys[9]), "vacuum-1-a1-e3-0");
  EXPECT_EQ(problem_name(v1, keys.back()), "vacuum-1-a5-e5-8");
}

TEST(Setups, ProblemSeedDependsOnTheProblemOnly) {
  const experiments::Setup& v1 = *find_setup("vacuum-1");
  const experiments::Setup& v2 = *find_setup("vacuum-2");
  const ProblemKey k{3, 5, 2};
  EXPECT_EQ(problem_seed(7, v1, k), problem_seed(7, v1, ProblemKey{3, 5, 2}));
  EXPECT_NE(problem_seed(7, v1, k), problem_seed(8, v1, k));
  EXPECT_NE(problem_seed(7, v1, k), problem_seed(7, v2, k));
  EXPECT_NE(problem_seed(7, v1, k), problem_seed(7, v1, ProblemKey{3, 5, 3}));
}

TEST(Setups, EqualProbabilitiesSumToOneInDecimals) {
  EXPECT_EQ(equal_probabilities(1), std::vector<std::string>{"1"});
  EXPECT_EQ(equal_probabilities(4), (std::vector<std::string>{"0.25", "0.25", "0.25", "0.25"}));
  EXPECT_EQ(equal_probabilities(3), (std::vector<std::string>{"0.333333333333", "0.333333333333", "0.333333333334"}));
}

TEST(Generate, DeterministicAndIndependentOfJobsAndCellSize) {
  const std::string a = fresh_dir("experiments", "a"), b = fresh_dir("experiments", "b");
  const GenerateResult ra = generate_problems(small("vacuum-1", 7, 2, 4, a));
  ASSERT_EQ(ra.outcome, Outcome::Done) << ra.error;
  ASSERT_EQ(ra.problems.size(), 4u);
  GenerateOptions ob = small("vacuum-1", 7, 3, 5, b);
  ob.jobs = 2;
  const GenerateResult rb = generate_problems(ob);
  ASSERT_EQ(rb.outcome, Outcome::Done) << rb.error;
  // Problem k of a cell is the same whatever the other cells hold and however many threads drew it.
  for (const char* f : {"vacuum-1-a1-e1-0.yaml", "vacuum-1-a1-e1-1.yaml"}) {
    ASSERT_TRUE(fs::exists(a + "/" + f)) << f;
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  }
  const std::string text = slurp(a + "/vacuum-1-a1-e1-0.yaml");
  EXPECT_NE(text.find("include: "), std::string::npos);
  EXPECT_NE(text.find("require-agendas: completed"), std::string::npos);
  // The include is relative to the output folder and resolves: the file loads and grounds.
  planner::Diagnostics diags;
  EXPECT_NE(app::load_grounded_problem(a + "/vacuum-1-a1-e1-0.yaml", diags), nullptr) << diags.format();
  // index.csv reads back as what was generated.
  std::vector<GeneratedProblem> index;
  std::string error;
  ASSERT_TRUE(read_index(a + "/index.csv", index, error)) << error;
  ASSERT_EQ(index.size(), ra.problems.size());
  for (std::size_t i = 0; i < index.size(); ++i) {
    EXPECT_EQ(index[i].file, ra.problems[i].file);
    EXPECT_EQ(index[i].seed, ra.problems[i].seed);
    EXPECT_EQ(index[i].seed, problem_seed(7, *find_setup("vacuum-1"), index[i].key));
  }
  const std::string c = fresh_dir("experiments", "c");
  ASSERT_EQ(generate_problems(small("vacuum-1", 8, 2, 1, c)).outcome, Outcome::Done);
  EXPECT_NE(slurp(c + "/vacuum-1-a1-e1-0.yaml"), text) << "another seed, another problem";
}

TEST(Generate, TheLoaderIsRequiredAndItsErrorsReported) {
  GenerateOptions o = small("vacuum-1", 1, 1, 1, fresh_dir("experiments", "no-loader"));
  o.load_problem = nullptr;
  EXPECT_EQ(generate_problems(o).outcome, Outcome::BadInput);

  o.load_problem = [](const std::string& path, planner::Diagnostics& diags) -> std::unique_ptr<planner::Problem> {
    diags.error(planner::SourceLoc{path, 1, 1}, "refused by the test");
    return nullptr;
  };
  const GenerateResult r = generate_problems(o);
  EXPECT_EQ(r.outcome, Outcome::BadInput);
  EXPECT_NE(r.error.find("refused by the test"), std::string::npos) << r.error;

  GenerateOptions none = small("vacuum-1", 1, 1, 1, fresh_dir("experiments", "no-setup"));
  none.setup = nullptr;
  EXPECT_EQ(generate_problems(none).outcome, Outcome::BadInput);
}

}  // namespace
}  // namespace cohabit::experiments
