// One episode: a scenario planned, lived out in the simulated home and measured, as a library call.
//
// Flow, as a driver loop in the manner of Fast Downward's search() over step():
//   Episode e(scenario, options);   // applies the options, builds the home, plans, binds the robot
//   e.start();                      // starts the simulation and enters the first policy node
//   while (!e.finished()) e.step(); // one simulated second: the home, the recognizer, the meter
//   EpisodeResult r = e.result();   // the figures of summary.json
// run_episode() is that loop with an observer called after start() and after every step (frames
// are drawn from there, app/frames.h). Everything the episode touches is its own: two episodes on
// two threads give what they give one after the other, and every random draw comes from the
// scenario's seed (or EpisodeOptions::seed). The ground truth is measured beside the robot, never
// shown to it (executor/episode_meter.h).
#pragma once

#include <cstdint>
#include <memory>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "executor/episode_meter.h"
#include "executor/fault_report.h"
#include "executor/joint_controller.h"
#include "executor/monitor.h"
#include "executor/policy_controller.h"
#include "executor/recognition_run.h"
#include "executor/robot_controller.h"
#include "executor/scenario.h"
#include "executor/shared_cache.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// A solved first plan and what it was planned for.
struct FirstPlan {
    std::shared_ptr<const planner::Problem> problem;  ///< the problem the search refers to
    std::shared_ptr<const planner::Search> search;
    planner::Policy policy;
    planner::SearchStatus status = planner::SearchStatus::Optimal;
    std::string budget_text;  ///< which budget cut it short ("" : none)
    planner::StopReason stop_reason = planner::StopReason::none;  ///< and which it was
    double seconds = 0;       ///< how long planning took (wall clock, the first time)
    /// Why its value is below the best conceivable (planner/explain.h), a line each; empty at the best.
    std::vector<std::string> why;
};

/// The first plans of a scenario's episodes, made once per controller and budget and shared
/// read-only between episodes and threads (a sweep plans its 1 200 runs' policies six times,
/// not 1 200). Use one cache per scenario object.
using FirstPlanCache = SharedCache<FirstPlan>;

/// The longest run, in simulated minutes: a week (`--until`, a scenario's `until:`).
inline constexpr double kMaxUntilMinutes = 7 * 24 * 60;

/// What a run varies without editing the scenario: each set field overrides the scenario's.
struct EpisodeOptions {
  ControllerKind controller = ControllerKind::human_aware;  ///< the robot's brain
  std::optional<std::uint64_t> seed;   ///< every RNG stream of the home
  std::optional<double> noise;         ///< the sensors' noise knob (0: perfect)
  std::string true_agenda;             ///< what the human really does ("": the scenario's)
  std::optional<double> sigma;         ///< activity durations N(d, (sigma d)^2); 0: exact
  std::optional<RecognizerConfig::Kind> recognizer;  ///< where activity ends come from
  std::optional<bool> monitor;         ///< with hmm: replan when the recognized agendas change
                                       ///< (false turns human-aware into no-monitor)
  std::optional<double> until_minutes; ///< stop here (default: the scenario's, else horizon + 30)
  /// The first plan's budgets (the monitor's replans keep their own node budget). A plan cut
  /// short is followed all the same, as the best found; the result says which budget ended it.
  planner::Termination budget;
  /// Where episodes of one scenario share their first plan (not owned; null: plan alone). Only
  /// the controllers whose first problem does not depend on the run use it (human-aware,
  /// no-monitor, conformant, human-unaware; the oracle plans for the run's true durations), and
  /// the plan is the same either way: a cache, not an option.
  FirstPlanCache* plan_cache = nullptr;
  /// Where episodes of one scenario share their trained recognizer (not owned; null: train
  /// alone). Training depends on the scenario, its training seed and the noise level only, so
  /// the recognizer is the same either way.
  TrainingCache* training_cache = nullptr;
};


/// The scenario does not fit its options, problem or home; `where` says which part to blame.
class EpisodeError : public std::runtime_error {
 public:
  /// agenda: the true agenda or the activities it makes; scenario: anything else.
  enum class Where { agenda, scenario };
  EpisodeError(Where where, const std::string& what) : std::runtime_error(what), where_(where) {}
  [[nodiscard]] Where where() const noexcept { return where_; }

 private:
  Where where_;
};

/// One goal at the end of the run, judged on the ground truth.
struct GoalResult {
  std::string name;
  double weight = 0;
  bool achieved = false;
};

/// How an episode went: the figures of summary.json.
struct EpisodeResult {
  std::string scenario;
  ControllerKind controller = ControllerKind::human_aware;
  RunOutcome outcome = RunOutcome::running;
  double simulated_minutes = 0;
  std::optional<int> clock_minutes;  ///< the scenario's time of day at minute 0 (Scenario::clock_minutes)
  std::vector<GoalResult> goals;
  double success_degree = 0;         ///< sum of the achieved goals' weights
  double planned_value = 0;          ///< the first policy's expected success degree
  double planned_cost = 0;
  double robot_cost = 0;             ///< the executed actions' costs in the states planned for them
  double shared_room_minutes = 0;
  std::int64_t constraint_violation_seconds = 0;
  std::vector<Violation> violations;  ///< the first EpisodeMeter::kMaxListed
  std::size_t contacts = 0;
  double battery = 0;
  double robot_distance_m = 0;
  double human_distance_m = 0;
  double planning_seconds = 0;       ///< the first plan's (wall clock; reported, never used)
  std::optional<planner::SearchStatus> planning_status;  ///< nullopt: the controller plans nothing
  /// Which budget cut the first plan short, in words ("the node budget (500 belief
  /// situations)"); "" when none did.
  std::string planning_budget;
  /// Why the first plan's value is below the best conceivable (planner/explain.h's short
  /// reason, a line each); empty when it is the best.
  std::vector<std::string> planning_why;
  planner::StopReason planning_stop = planner::StopReason::none;  ///< that budget (none: none did)
  std::size_t policy_nodes_visited = 0;  ///< policy nodes entered (reactive: commands chosen)
  std::size_t replan_count = 0;          ///< plans switched to after the first
  std::uint64_t seed = 0;
  double noise = 0;
  std::string true_agenda;
  RecognizerConfig::Kind recognizer = RecognizerConfig::Kind::oracle;
  bool monitor = false;                      ///< a monitor was asked at decision points
  std::optional<RecognitionScore> recognition;  ///< when the home has sensors
  std::vector<ReplanRecord> replans;            ///< every replan the monitor made
  std::vector<FaultOutcome> faults;             ///< the injected faults and how the robot coped
  std::optional<Retreat> retreat;               ///< how the robot left the human's room at the end
};

class Episode;

/// Told about the episode as it runs (frames, progress); the episode may be read, not changed.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  /// After start() and after every step(). Returning false stops the run (e.g. a file could
  /// not be written); run_episode() then returns what was measured so far.
  virtual bool on_step(Episode& episode) = 0;
};

/// One episode; see the overview above.
class Episode {
 public:
  /// Applies `options` to a copy of the scenario's truth, builds the home, plans the first
  /// policy and binds the robot. Throws EpisodeError when the scenario cannot be run so.
  Episode(const Scenario& scenario, const EpisodeOptions& options);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  /// Starts the home and enters the first policy node. Call once.
  void start();
  /// One simulated second (less at the end): the home, the recognizer, the measurement.
  void step();
  /// The controller is done or the clock reached the end.
  [[nodiscard]] bool finished() const;
  /// The figures so far (final once finished()).
  [[nodiscard]] EpisodeResult result();
  /// The simulated time at which the run stops at the latest, in ms (a replan that moves the
  /// horizon may move it later): what a progress bar counts towards.
  [[nodiscard]] sim::SimTime end_ms() const noexcept { return limit_; }

  /// The scenario as run (options applied).
  [[nodiscard]] const ScenarioDef& def() const noexcept { return def_; }
  [[nodiscard]] const Scenario& scenario() const noexcept { return scenario_; }
  [[nodiscard]] sim::HomeSim& sim() noexcept { return *sim_; }
  [[nodiscard]] const RobotController& controller() const noexcept { return *controller_; }
  /// The policy controller (null for the reactive one).
  [[nodiscard]] const PolicyController* policy_controller() const noexcept { return policy_controller_; }
  /// The recognizer (null when the home has no sensors).
  [[nodiscard]] const RecognitionRun* recognition() const noexcept { return recognition_.get(); }
  /// The monitor (null when none replans).
  [[nodiscard]] const Monitor* monitor() const noexcept { return monitor_.get(); }
  /// The first policy (empty for the reactive controller).
  [[nodiscard]] const planner::Policy& policy() const noexcept { return policy_; }
  /// The problem the first policy was planned for (the scenario's, or the oracle's or the
  /// human-unaware one derived from it).
  [[nodiscard]] const planner::Problem& planned_problem() const noexcept { return *planned_; }

 private:
  void plan(const planner::SearchOptions& options, const planner::Termination& budget, FirstPlanCache* cache);

  const Scenario& scenario_;
  ControllerKind kind_;
  ScenarioDef def_;
  std::optional<double> until_;
  std::unique_ptr<planner::Problem> derived_;  // the oracle's or human-unaware problem
  const planner::Problem* planned_ = nullptr;
  std::shared_ptr<const planner::Problem> cached_problem_;  // a shared first plan's problem
  std::shared_ptr<const planner::Search> search_;
  std::optional<planner::SearchStatus> status_;
  double planning_s_ = 0;
  std::string budget_text_;  // which budget cut the first plan short ("" : none)
  std::vector<std::string> why_;  // why the first plan is below the best value
  planner::StopReason budget_stop_ = planner::StopReason::none;
  planner::Policy policy_;
  std::unique_ptr<sim::HomeSim> sim_;
  std::unique_ptr<RobotController> controller_;
  PolicyController* policy_controller_ = nullptr;  // controller_, when it follows policies
  JointController* joint_controller_ = nullptr;    // controller_, with several robots
  std::unique_ptr<RecognitionRun> recognition_;
  std::unique_ptr<Monitor> monitor_;
  std::unique_ptr<EpisodeMeter> meter_;
  sim::SimTime limit_ = 0;
  bool started_ = false;
};

/// Runs one episode to its end: Episode, start(), step() until finished() (or the observer says
/// stop), result().
[[nodiscard]] EpisodeResult run_episode(const Scenario& scenario, const EpisodeOptions& options,
                                        EpisodeObserver* observer = nullptr);

}  // namespace cohabit::executor
