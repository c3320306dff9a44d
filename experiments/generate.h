// Problem generators for the paper's "Performance" experiments (Cirillo, Karlsson & Saffiotti,
// ICAPS 2009): the vacuum cleaner's three setups and the moving table.
//
// A setup fixes the domain, the rooms, the grid of cells (number of agendas x events per agenda),
// how many problems each cell holds and the least exhaustive optimum a problem must reach. Each
// problem is drawn from its own std::mt19937_64, seeded with a sub-seed derived from the run's
// seed and the problem's (setup, agendas, events, index), so problem k of a cell never depends on
// the other cells or on how many problems a cell holds. A drawn candidate is written as a YAML
// problem file that `include:`s the shipped domain, loaded, grounded and solved exhaustively
// (no search control); candidates below the setup's optimum, or that exhaust the search budget,
// are rejected and the next one is drawn from the same stream. Every choice the paper leaves open
// is documented in docs/experiments.md ("Generators").
//
// Data flow: GenerateOptions -> problem_keys() -> per key: problem_seed() -> draw_problem() (YAML
// text, written here) -> GenerateOptions::load_problem (the caller's YAML loader, experiments/hooks.h)
// -> planner::Search -> accepted: renamed into place -> GenerateResult and DIR/index.csv.
//
// generate_model.cpp draws candidates and writes their YAML; generate.cpp runs the acceptance
// loop over worker threads and writes the problem files and DIR/index.csv.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "experiments/hooks.h"

namespace cohabit::experiments {

/// One experimental setup of the paper.
struct Setup {
  std::string name;          ///< `vacuum-1`, `vacuum-2`, `vacuum-3`, `table`
  std::string domain;        ///< folder under scenarios/: `vacuum` or `moving-table`
  int rooms = 3;             ///< r1..rN, plus the location `dock`
  std::vector<int> agendas;  ///< the cells' numbers of agendas
  std::vector<int> events;   ///< the cells' numbers of events per agenda
  int count_per_cell = 9;    ///< problems per cell, as in the paper
  double min_value = 1.0;    ///< a problem's exhaustive optimum must be at least this
};

/// The four setups, in the paper's order.
[[nodiscard]] const std::vector<Setup>& setups();

/// The setup called `name`, or nullptr.
[[nodiscard]] const Setup* find_setup(const std::string& name);

/// The names of all setups, comma separated (for messages).
[[nodiscard]] std::string setup_names();

/// A problem's place in its setup: the cell and the index within the cell.
struct ProblemKey {
  int agendas = 1;
  int events = 1;
  int index = 0;
};

/// `vacuum-1-a3-e5-2`: the problem's name and file stem.
[[nodiscard]] std::string problem_name(const Setup& setup, const ProblemKey& key);

/// The seed of one problem's generator, derived from the run's `seed` and the problem's identity
/// only (SplitMix64 over the first output of std::mt19937_64(seed), the setup's name and the key).
[[nodiscard]] std::uint64_t problem_seed(std::uint64_t seed, const Setup& setup, const ProblemKey& key);

/// Every problem key of `setup` with `count_per_cell` problems per cell, cell by cell (agendas
/// ascending, then events ascending, then index).
[[nodiscard]] std::vector<ProblemKey> problem_keys(const Setup& setup, int count_per_cell);

/// Draws one candidate from `rng` and returns it as a YAML problem file whose `include:` is
/// `include_path`; `header` is written as the file's leading comment (one line, no `#`).
[[nodiscard]] std::string draw_problem(const Setup& setup, const ProblemKey& key, const std::string& include_path,
                                       const std::string& header, std::mt19937_64& rng);

/// `count` equal probabilities as the text written in the YAML file: 12 decimals (trailing zeros
/// dropped), the last one the remainder, so the decimals sum to exactly 1.
[[nodiscard]] std::vector<std::string> equal_probabilities(int count);

/// The shipped domain file of `setup`: COHABIT_SOURCE_DIR/scenarios/<domain>/domain.yaml.
[[nodiscard]] std::string default_domain_file(const Setup& setup);


/// What `cohabit generate` (and `cohabit bench`) is asked to generate.
struct GenerateOptions {
  const Setup* setup = nullptr;
  std::uint64_t seed = 1;
  std::string out_dir;
  std::string domain_file;      ///< empty: default_domain_file(*setup)
  int count_per_cell = 0;       ///< 0: the setup's own count
  std::size_t limit = 0;        ///< > 0: only the first `limit` problems of problem_keys()
  int jobs = 1;                 ///< worker threads
  double max_seconds = 10;      ///< per candidate search (wall clock); a candidate over it is rejected
  std::uint64_t max_nodes = 1'000'000;  ///< per candidate search (expansions); likewise
  double max_memory_mb = 2048;  ///< per candidate search
  int max_attempts = 10'000;    ///< per problem; more is an error
  bool progress = true;         ///< one line per finished problem on stderr
  ProblemLoader load_problem;   ///< loads and grounds a candidate file (required)
};

/// One generated problem, a row of index.csv.
struct GeneratedProblem {
  std::string file;  ///< file name inside the output folder
  std::string setup;
  ProblemKey key;
  std::uint64_t seed = 0;  ///< problem_seed(): regenerates exactly this problem
  int attempts = 0;        ///< candidates drawn, the accepted one included
  double value = 0;        ///< its exhaustive optimum
};

/// The outcome of generate_problems().
struct GenerateResult {
  std::vector<GeneratedProblem> problems;  ///< in problem_keys() order
  Outcome outcome = Outcome::Done;         ///< BudgetExhausted: a problem found no acceptable candidate
  std::string error;                       ///< when outcome != Done
  double seconds = 0;                      ///< wall clock
  int value_rejections = 0;                ///< candidates whose optimum was too low
  int budget_rejections = 0;               ///< candidates whose search ran out of a budget
  int time_rejections = 0;                 ///< ... of the wall-clock budget (not deterministic)
  double max_search_seconds = 0;           ///< the slowest candidate search (wall clock)
};

/// Generates every problem, writes them and `out_dir/index.csv`; errors are returned, not thrown.
[[nodiscard]] GenerateResult generate_problems(const GenerateOptions& options);

/// Reads an index.csv written by generate_problems(); returns false (with `error`) when it cannot.
bool read_index(const std::string& path, std::vector<GeneratedProblem>& problems, std::string& error);

}  // namespace cohabit::experiments
