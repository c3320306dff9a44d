// The ground truth of an episode, measured beside the robot and never shown to it.
//
// After every simulated second the episode hands the meter the planner state mapped from the
// simulator's own world (the human where she really is, not where the recognizer thinks), and the
// meter progresses each interaction constraint through it on its own, so that every violation can
// be named: a constraint that fails is counted for that second, listed, and starts afresh. At the
// end, goals() judges each goal on the final state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/problem.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// One second in which a constraint failed on the ground truth.
struct Violation {
  double time_s = 0;
  std::string constraint;
  std::string robot_room;
  std::string human_room;
};

/// Measures the interaction constraints and goals of `problem` on the true world.
class EpisodeMeter {
 public:
  /// At most this many violations are listed (all are counted).
  static constexpr std::size_t kMaxListed = 1000;

  /// `problem` and `plan` must outlive the meter.
  EpisodeMeter(const planner::Problem& problem, const sim::FloorPlan& plan);

  /// The second that ends at sim.now(): progresses every constraint through the true state.
  void after_second(sim::HomeSim& sim);

  /// Seconds in which some constraint failed.
  [[nodiscard]] std::int64_t violation_seconds() const noexcept { return violation_s_; }
  /// The first kMaxListed violations.
  [[nodiscard]] const std::vector<Violation>& violations() const noexcept { return violations_; }

  /// Per goal of the problem: achieved in the true state now?
  [[nodiscard]] std::vector<bool> goals(sim::HomeSim& sim) const;

 private:
  const planner::Problem& problem_;
  const sim::FloorPlan& plan_;
  std::vector<planner::FormulaId> progressed_;  // per constraint
  std::vector<planner::Value> defaults_;        // for what the world does not say
  std::int64_t violation_s_ = 0;
  std::vector<Violation> violations_;
};

}  // namespace cohabit::executor
