// A scenario's expectations (its `expect:` section, docs/simulator.md "Expectations") and how an
// episode is judged against them.
//
// A figure is one number or word of an episode's summary.json, named in kebab-case as the YAML
// writes it (success_degree -> success-degree), plus two the summary holds only as lists:
// goals-achieved and branch-taken (the branches the policy took, from the run's log). A bound
// compares one figure with a number (>=, <=, ==, !=, >, <) or, for words, with a word (==, !=).
// A case says which runs the bounds are for: agendas, seeds, noise levels, duration spreads and
// controllers (each a list; empty: the scenario's own), every combination one run.
//
//   ExpectCase (from the loader)  x  EpisodeResult + branches_taken(log)  ->  judge()  -> Verdict
//
// Numbers are compared with a tolerance so that a bound written in decimal holds for the double
// it means: |measured - bound| <= 1e-9 * max(1, |bound|) counts as equal (so ">= 0.999" holds
// for 0.998999999999, and "> 0" needs more than 1e-9).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "executor/episode.h"
#include "executor/robot_controller.h"
#include "sim/event_log.h"

namespace cohabit::executor {

/// What sort of value a figure has, which decides the bounds it takes and how it is shown.
enum class FigureKind {
  real,      ///< a measured quantity, shown with 3 decimals (more when the bound has more)
  count,     ///< a whole number
  word,      ///< one word (outcome, planning-status): == and != only
  branches,  ///< the branches taken: "== X" holds when one of them is X, "!= X" when none is
};

/// One figure a bound may name.
struct FigureInfo {
  std::string_view name;                 ///< kebab-case, as in the expect: section
  FigureKind kind = FigureKind::real;
  std::string_view what;                 ///< a few words for docs and messages
  std::vector<std::string_view> values;  ///< the words a word figure can have (empty: any)
};

/// Every figure, in the order docs/simulator.md lists them.
[[nodiscard]] const std::vector<FigureInfo>& expect_figures();
/// The figure called `name`; null when there is none.
[[nodiscard]] const FigureInfo* find_figure(std::string_view name);

/// A bound's comparison.
enum class CompareOp { ge, le, eq, ne, gt, lt };
/// ">=", "<=", "==", "!=", ">", "<".
[[nodiscard]] std::string_view to_string(CompareOp op) noexcept;

/// One bound of a case: figure OP value.
struct Bound {
  std::string figure;
  CompareOp op = CompareOp::eq;
  double number = 0;    ///< the value of a real or count figure's bound
  std::string text;     ///< the value as written (a word figure's word; a number's spelling)
  int line = 0;         ///< where the bound is written (0: not from a file)
  int col = 0;
};

/// One case of an expect: section: the runs it selects and the bounds each must keep.
struct ExpectCase {
  std::vector<std::string> agendas;          ///< true agendas (empty: the scenario's)
  std::vector<std::uint64_t> seeds;          ///< run seeds (empty: the scenario's)
  std::vector<double> noises;                ///< sensor noise levels (empty: the scenario's)
  std::vector<double> sigmas;                ///< duration spreads (empty: the scenario's)
  std::vector<ControllerKind> controllers;   ///< (empty: human-aware)
  std::vector<Bound> bounds;
  int line = 0;  ///< where the case starts
  int col = 0;
};

/// What was measured of one figure in one run.
struct Measured {
  bool known = true;                ///< false: the run does not measure it (no recognizer, say)
  double number = 0;                ///< real and count figures
  std::vector<std::string> words;   ///< word figures: one; branch-taken: every branch taken
};

/// The branches the policy took in a run, in time order, from its log's `policy-edge` events:
/// "<activity>-complete" for each activity whose end the branch observed ("relax-complete"),
/// or "nothing-observed" for a branch taken on observing nothing.
[[nodiscard]] std::vector<std::string> branches_taken(const sim::EventLog& log);

/// Figure `name` of a run (`branches`: branches_taken() of its log). Throws std::invalid_argument
/// for a name expect_figures() does not have.
[[nodiscard]] Measured measure(const EpisodeResult& result, const std::vector<std::string>& branches,
                               std::string_view name);

/// How one bound fared.
struct Verdict {
  bool passed = false;
  std::string measured;  ///< the measured figure as shown ("1.000", "relax-complete", "not measured")
  std::string bound;     ///< the bound as shown (">= 0.999")
};

/// Judges `measured` against `bound` (a figure not measured fails every bound).
[[nodiscard]] Verdict judge(const Bound& bound, const Measured& measured);

}  // namespace cohabit::executor
