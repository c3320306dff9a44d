// The monitor: replans when what the recognizer believes about the human's agenda has moved
// away from what the policy being followed was planned for, or when the policy has no branch for
// what was observed.
//
// It is the PolicyController's Replanner (executor/policy_controller.h), asked at the end of
// every robot action. It compares the recognizer's agenda posterior now with the one the current
// policy was planned with and with the one the policy believes at the node it is about to enter
// (believed_agendas(): branching on an observation moves it too); past MonitorOptions::change
// from both (total-variation distance), or at an
// unexpected observation, it builds the planning problem of the present moment and solves it:
//   - the robot's time is now; the state is the one the controller maps from the world (the
//     robot's own place, battery, what it carries, the dirt it perceives), except that the
//     human's room is the recognizer's (layer 1), never the simulator's; if that room makes the
//     problem unsolvable (the human next to the robot: likely a false alarm), the current plan's
//     expectation of the room is used instead;
//   - the agendas are the recognizer's possible ones (layer 3 forecasts) with their posterior
//     probabilities, each from the step it is most probably at, begun as many minutes ago as
//     the recognizer estimates (planner::Agenda::start), the activity under way lasting what the
//     recognizer forecasts: its distribution of the minutes left (AgendaForecast::left), as
//     MonitorOptions::forecast_points equally likely points (planner::median_points) in
//     planner::Agenda::first_durations, so that the policy branches on when it ends
//     (docs/planner.md D2); an agenda the recognizer thinks over is empty; the horizon moves out
//     to the forecast end of the agendas when the human runs late.
//   - when that is not solvable (the planner admits an action only if it is safe in every
//     situation, and a human about to come out of her room leaves a robot at her door none), the
//     plan assumes the latest point: the robot gets out of her way rather than stand in it.
// The search gets a node budget, not a time budget, so that runs stay deterministic.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "executor/policy_controller.h"
#include "executor/recognition_run.h"
#include "planner/policy.h"
#include "planner/problem.h"
#include "planner/search.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// When the monitor replans and how hard it searches.
struct MonitorOptions {
  double change = 0.25;     ///< replan when P(agenda) moved this far (total variation) since the last plan
  double possible = 0.05;   ///< agendas less probable than this are left out of a new plan
  /// Search budget per replan: belief situations, so that replanning stays deterministic.
  planner::Termination budget = planner::Termination::nodes(2'000'000);
  bool conformant = false;  ///< plan policies that never branch on observations (planner::SearchOptions)
  /// How many equally likely points stand for the recognizer's forecast of the minutes the
  /// activity under way has left (1..planner::kMaxDurationPoints): more follows the forecast
  /// closer and multiplies the belief situations a replan searches.
  int forecast_points = 3;
};

/// One replan.
struct ReplanRecord {
  double minute = 0;                                   ///< planner time
  ReplanReason reason = ReplanReason::decision;
  std::vector<recognition::AgendaProbability> agendas;  ///< what the plan assumes
  /// Per entry of `agendas`: the minute its activity under way began and the distribution of
  /// that activity's duration the plan assumed (empty when the agenda is over).
  std::vector<std::pair<planner::Time, planner::DurationDistribution>> under_way;
  double value = 0;                                    ///< the new policy's success degree
  double cost = 0;
  bool adopted = false;   ///< false: the new plan was no better than failing, the old one was kept
  bool expected_place = false;  ///< the recognized room made the problem unsolvable: the plan's expectation was used
  /// The forecast's points together made the problem unsolvable (one in which the human comes
  /// out now leaves the robot no safe move): the plan assumes she lingers (the latest point only).
  bool latest_only = false;
  double seconds = 0;     ///< planning time (wall clock; reported, never used to decide)
};

/// P(agenda), per agenda of `library`, as node `node` of `policy` (planned by `search`) believes
/// it: each situation's probability is shared among the planned agendas (a name's `@` suffix, if
/// any, left out) whose actions end with its remaining ones and can have reached them at its ht,
/// in proportion to their priors. All zero for a node out of range.
std::vector<double> believed_agendas(const planner::Search& search, const planner::Policy& policy, std::int32_t node,
                                     const planner::Problem& library);

/// The replanner of a PolicyController, or of a JointController (asked only when every robot is
/// idle: the planner starts every robot idle at the problem's robot time).
class Monitor {
 public:
  /// `original` is the scenario's problem; the others must outlive the monitor.
  Monitor(const planner::Problem& original, PlanFollower& controller, const RecognitionRun& recognition,
          MonitorOptions options = {});
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  /// The Replanner: nullopt to go on, or the plan to switch to.
  std::optional<PlanToFollow> operator()(ReplanReason why);

  /// Every replan, adopted or not.
  [[nodiscard]] const std::vector<ReplanRecord>& history() const { return history_; }

  /// Where a new plan puts the human: the recognizer's room, or the current plan's expectation.
  enum class HumanPlace { recognized, expected };

  /// Which ends of the activity under way a new plan allows for: the forecast's points, or only
  /// the latest (the human lingers).
  enum class Variants { all, latest };

  /// The problem of the present moment (exposed for tests); nullptr past the horizon.
  [[nodiscard]] std::unique_ptr<planner::Problem> problem_now(HumanPlace place = HumanPlace::recognized,
                                                              Variants variants = Variants::all) const;

 private:
  const planner::Problem& original_;
  PlanFollower& controller_;
  const RecognitionRun& recognition_;
  MonitorOptions options_;
  std::vector<double> planned_with_;  // P(agenda) per library agenda at the last plan
  /// The duration of the activity under way of forecast `f`, from its start, which it sets.
  planner::DurationDistribution forecast_durations(const recognition::AgendaForecast& f, planner::Time now, bool latest,
                                                   std::optional<planner::Time>& start) const;
  /// Frees the plans made here that the controller no longer follows.
  void release_superseded();

  // The plans made here: the one followed now stays alive, the superseded are freed (nullptr).
  std::vector<std::unique_ptr<planner::Problem>> problems_;
  std::vector<std::unique_ptr<planner::Search>> searches_;
  std::vector<std::unique_ptr<planner::Policy>> policies_;
  std::vector<ReplanRecord> history_;
};

}  // namespace cohabit::executor
