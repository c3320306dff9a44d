// Executes a policy of several robots (docs/planner.md D6) on a home with a robot body per
// declared robot, node by node.
//
// At a policy node every idle robot gets its part of the node's joint choice: one of its
// actions, bound to a command of its own body (executor/command_binding.h) and padded with a wait
// to the planner's duration (a point drawn from a distribution, D3), or `stop` (it stays where it
// is, idle, for the rest of the run). Robots busy since an earlier node go on with their actions.
// The next node comes at the earliest planned end of any busy robot's action, in planner
// minutes; every robot whose action ends at that minute is idle there. Once each of those
// robots' commands is done (a late one is logged `controller-late`), the controller forms the
// observation sequence as the planner does: the non-empty observations of the human actions that
// ended since the last node, in order (mapped from the world when they ended,
// executor/state_mapping.h), then each ending robot's own observation in declaration order, each
// possibly empty; and follows the edge with that sequence, that time and those robots ending.
// A move waits first and drives last, as with one robot: robot-in(v) changes when its move ends.
//
// Ties: the decision is taken in a zero-delay event after the last ending command, so a human
// activity ending at the same millisecond counts as before it ("human first"). With the
// recognizer's activity ends (ControllerOptions::recognized_activity_ends) a decision due at a
// minute's end waits for that minute's recognition, as PolicyController's does.
//
// Keeping the plan's timeline. Every command is due at the plan's own minute (the root entered
// at its robot time), not its duration from when its node began: a node entered late (a command
// ran over, a hold, or the recognizer was waited for; logged as the node's `behind-ms`) is caught
// up in the padding of the waits and moves that follow. Actions the plan ends at one minute still
// end together (a move arrives no sooner than the slowest move ending with it), so that no robot
// changes room in an order the planner did not check.
//
// Waiting for the recognizer. It reports an end minutes after it, once it is sure of it. So with
// its activity ends, a decision waits a minute at a time (`controller-wait-for-recognition`, up
// to 5 minutes) while no edge matches what has been reported, or while one does but another edge
// at that time expects more of the human (the policy branches on a report that may still come).
//
// The guard (ControllerOptions::guard, with set_human_place()): a robot about to drive where the
// human is believed to be, so that a constraint would break, holds (`controller-hold`, looking
// again every 10 s) and drives once it is safe. The state it judges is the whole mapped one, so
// a constraint another robot already breaks holds every drive until it is mended: conservative,
// since a robot driving into her room while another is in it would go unseen otherwise. When
// nothing matches after the waits, a guarded
// controller goes on along the node's most probable edge with that time and those robots ending
// (`unexpected-observation` with `forced`; `replanned` when the monitor gave a plan instead)
// rather than leave the robots standing wherever they are; an unguarded one (no-monitor,
// human-unaware) ends the run `unexpected-observation`.
//
// Replanning (set_replanner(), the monitor of executor/monitor.h): asked at every decision (and
// at once, reason `human-elsewhere`, when she is believed in a room no situation of the next
// node has her in), and at an unexpected observation, before going on forced. The robots still
// busy past the decision are under way in the monitor's problem (under_way(), Problem::under_way,
// D6): the new plan lets them finish, and only the idle ones get actions at its root. A new plan
// starts at planner_now() on the same timeline (`replan`, then its root with `plan` k).
//
// Leaving a room she comes into (guarded): every 2 s, a robot that pauses (a wait before its
// drive, its padding, a wait action, a hold) or stands still (stopped, or done and waiting for
// the decision) in the room she is believed to have come into, so that a constraint breaks,
// leaves it (`controller-escape`). About to drive, it goes by its own move, early (`early`),
// when that keeps every constraint. Else it drives to a room one of its moves goes to that keeps
// every constraint and that the plan does not have her in more likely than not a step or two on
// (`expected`; not the room she is on her way to), the nearest of the least expected. Either
// way only along a route clear of her body: trying to push past her in a door only bumps into
// her. A pause before a drive goes on where it escaped to; any other comes back to the place it
// left once that is safe again (`controller-escape-back`), and a decision due meanwhile waits
// for it, so the plan's robot-in holds again when it decides (one still in its place, its way
// out blocked, does not hold the decision up). A blocked escape drive is logged
// `controller-escape-blocked` and tried again after 10 s.
//
// A robot cleaning where she comes in cuts its clean short (sim::Robot::interrupt_clean(), no
// dirt removed) and leaves as a pausing one does (`controller-escape` with `cut: clean` and
// `left_ms`); back in time, it cleans again for the ms it had left, late, and the decision waits
// for it. Still away when the clean would have ended, it gives the clean up there
// (`controller-clean-given-up`): its action is over, the room still dirty, and the next decision
// replans (`command-failed`), the world being off the plan.
//
// Held for her (or away for her, its action over) kHeldReplanMs past its action's planned end,
// a robot asks for a plan from where it stands (`controller-hold-given-up`,
// `controller-away-given-up`, replan_from_here()): she may never leave. Ten minutes past the
// horizon, with no plan adopted, a hold ends the run `command-failed` and an away robot
// `retreated` (`controller-keep-away-end`).
//
// A failed command (executor/joint_failure.cpp). A drive blocked by the human or by another
// robot is retried after 10 s, three times per action. A command that fails then (or at once: no
// route, the battery empty) is logged `controller-command-failed`, and the monitor is asked for a
// plan from where the robots stand, that robot idle where it is and the others under way (reason
// `command-failed`, once per moment). With none, a guarded drive is tried afresh a minute later
// (`controller-stuck-wait`), five times, asking again each time it fails. Then the plan is given
// up (`controller-plan-given-up`); unguarded, the run ends `command-failed` where the robots
// stand. Guarded, until the horizon every robot standing still in the room she is believed in,
// so that a constraint breaks, leaves for the nearest place of its own that keeps every
// constraint (a look every 10 s): the first to leave is the run's retreat (`controller-retreat`,
// with the reason; retreat() says who left which room for which), later ones
// `controller-keep-away`. At the horizon the run ends `retreated` if a robot had to leave, else
// `command-failed`.
//
// Taking the drink out (20 s) or handing it over (10 s, in her room by the body's own rule) is
// finished before the robot may leave a room she comes into: the rest of its action is a pause.
// Log events (who = "controller"): policy-node (with
// the joint `action`, `plan` 0 and `behind-ms` when late), policy-edge (with `ended`, the robots
// whose actions ended), controller-late, controller-retry, controller-hold (with `robot` and
// `human_room`), controller-escape (with `robot`, `from`, `to`, `early` by its own move, `cut`
// and `left_ms` for a clean cut short), controller-escape-back, controller-escape-blocked,
// controller-clean-given-up (with `robot`, `action`, `at`), controller-hold-given-up and
// controller-away-given-up (with `robot`, `action`, `human_room`), controller-keep-away-end,
// controller-command-failed (with `robot`), controller-stuck-wait (with `robot`, `attempt`),
// controller-plan-given-up (with `robot`, `reason`), controller-retreat (with `robot`, `from`,
// `to`, `reason`), controller-retreat-failed,
// controller-keep-away (with `robot`, `action`, `human_room`), controller-wait-for-recognition (with
// `reason`), unexpected-observation (with `forced` or `replanned`), late-observation, replan,
// controller-end.
//
// The controller owns the Human's activity-end callback while it exists.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "executor/command_binding.h"
#include "executor/controller_support.h"
#include "executor/plan_following.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// Runs one several-robot policy on one HomeSim with a body per robot of the problem. Its
/// replanner (set_replanner()) is asked at every decision and at an unexpected observation, the
/// robots busy past it under way in its problem; without one, nothing is replanned.
class JointController : public PlanFollowingController {
 public:
  /// Binds every robot action (throws BindError before anything runs) and takes over `sim`'s
  /// activity-end callback. The search's problem must declare two or more robots and `sim` have
  /// as many robot bodies (std::invalid_argument otherwise, checked first). `search`, `policy`
  /// and `sim` must outlive it.
  JointController(const planner::Search& search, const planner::Policy& policy, sim::HomeSim& sim,
                  ControllerOptions options = {});

  /// The node being followed and what each robot is doing.
  [[nodiscard]] ControllerView view() const override;
  /// The target of the edge being followed while the replanner is asked, else node().
  [[nodiscard]] std::int32_t deciding_node() const noexcept override { return leads_to_ >= 0 ? leads_to_ : node_; }
  /// Planner time now.
  [[nodiscard]] planner::Time planner_now() const override;
  /// The robots busy with their actions past the decision being taken (those ending at it are
  /// idle by then), each with its action, the planner minute it began and the one it ends.
  [[nodiscard]] std::vector<planner::RobotUnderWay> under_way() const override;
  /// The simulated millisecond at which planner minute `t` falls on the plan's timeline (the
  /// root node entered at its robot time).
  [[nodiscard]] sim::SimTime planned_ms(planner::Time t) const;

  void recognizer_minute_done() override;

 private:
  /// What follows a robot's pause: its action's drive, the drive again after it was blocked, or
  /// the rest of its action where it is.
  enum class Then { drive, drive_again, rest };
  /// One robot's part of the run now.
  struct Part {
    enum class State { idle, busy, stopped };
    State state = State::idle;
    std::int32_t action = -1;      ///< busy: the robot action (index into Problem::robot_actions)
    planner::Time start = 0;       ///< busy: the planner minute its action began
    planner::Time end = 0;         ///< busy: the planner minute its action ends
    sim::SimTime start_ms = 0;     ///< busy: when it began
    sim::SimTime end_ms = 0;       ///< busy: when its padded command is due to end
    bool done = false;             ///< busy: its command and padding are over
    bool uncertain = false;        ///< busy: its duration was drawn (D3)
    int retries = 0;               ///< blocked drives retried in this action
    int stuck_waits = 0;           ///< failed drives of this action tried afresh after a wait
    int holds = 0;                 ///< guarded holds of this action's drive
    sim::SimTime pause_until = -1; ///< in a pause (a wait of its own): when it ends, else -1
    std::function<void()> after_pause;  ///< what the robot does once the pause is over
    Then then = Then::rest;        ///< what comes once the pause is over
    bool away = false;             ///< it has left its place for her (escape) and not come back
    sim::SimTime clean_left = 0;   ///< away from a clean cut short for her: the ms it had left
    std::uint32_t cuts = 0;        ///< cleans cut short so far (give_up_clean() knows its own)
    std::string back_to;           ///< away: the place it left, to come back to
    sim::SimTime look_after = 0;   ///< an escape was blocked: not tried again before then
  };

  void enter(std::int32_t node) override;
  /// Guarded: the first look (look()) after the root is entered.
  void started() override;
  /// At a new plan's root every robot is idle but those busy past it, which go on (the plan
  /// was made with them under way).
  void adopting() override;
  /// Starts robot `r` on action `a` of `minutes` planner minutes: its own command, padded to end
  /// at `due` (a move waits first and arrives then).
  void begin(std::size_t r, std::int32_t a, planner::Time minutes, sim::SimTime due);
  /// Drives robot `r` to its action's destination (holding while it is unsafe,
  /// ControllerOptions::guard), then pads to the end. Held kHeldReplanMs past the action's
  /// planned end, it asks for a plan from where it stands (replan_from_here()); held kHeldPastHorizon minutes past
  /// the horizon, the run ends `command-failed`.
  void drive(std::size_t r);
  /// Asks the replanner (reason human-in-the-way, at most once a planner minute) for a plan with
  /// robot `r` idle where it stands (held before its move, or away for her with its action
  /// over), the other busy robots under way; adopts it (`event`, then `replan`) and returns true,
  /// else leaves `r` as it was.
  bool replan_from_here(std::size_t r, const char* event);
  /// Whether robot `r` arriving where `move` goes breaks a constraint, with the human where she is
  /// believed to be (set_human_place()); false without a believed place.
  [[nodiscard]] bool unsafe_move(std::size_t r, const RobotCommand& move) { return unsafe_at(r, move.argument); }
  /// As unsafe_move(), for robot `r` at place `place` (a room, an item or "dock").
  [[nodiscard]] bool unsafe_at(std::size_t r, const std::string& place);
  /// Robot `r` waits `length` ms, then runs `then` (what `next` says it is): a wait it may leave
  /// for her (escape()), unless it is the wait before a blocked drive is tried again.
  void pause(std::size_t r, sim::SimTime length, Then next, std::function<void()> then);
  /// Every kLookMs while guarded: a robot pausing or standing still in the room she is believed
  /// to have come into, where that breaks a constraint, leaves it (escape()).
  void look();
  /// Whether robot `r` stands in the room she is believed in and a constraint breaks there.
  [[nodiscard]] bool in_her_way(std::size_t r);
  /// Robot `r` leaves her room (`controller-escape`): by its own move, early, when it pauses
  /// before a drive that keeps every constraint; else to a room that keeps every constraint and
  /// that she is not likely to come to next (expected_her_in() at most kMaxExpected), the nearest
  /// of the least expected; only along a route clear of her (way_clear()). A pause before a drive
  /// goes on there (resume()); any other comes back once its own place is safe again
  /// (come_back()). False, and nothing done, when no room will do.
  bool escape(std::size_t r);
  /// The rest of robot `r`'s interrupted pause, where it is now, then what follows it.
  void resume(std::size_t r);
  /// Robot `r`'s early escape by its own move was blocked: it pauses on (`controller-escape-blocked`).
  void escape_blocked(std::size_t r);
  /// Away, robot `r` drives back to the place it left once that place is safe, and takes up its
  /// pause where it was (`controller-escape-back`); else it looks again after kHoldMs. With its
  /// action over, kHeldReplanMs past its end it asks for a plan from where it stands
  /// (replan_from_here()), and kHeldPastHorizon minutes past the horizon the run ends `retreated`.
  void come_back(std::size_t r);
  /// Whether robot `r`'s route to `to` keeps clear of her body past its first 0.3 m (no route:
  /// false). An escape that is not clear waits for the next look.
  [[nodiscard]] bool way_clear(std::size_t r, sim::Vec2 to);
  /// The place robot `r` is at in the planner's terms now: a room, an item or "dock".
  [[nodiscard]] std::string planned_place(std::size_t r);
  /// As planned_place(r), read from `state` (the world mapped).
  [[nodiscard]] std::string planned_place(std::size_t r, const std::vector<planner::Value>& state) const;
  void command_done(std::size_t r, bool ok, const std::string& why);
  /// Robot `r`'s command failed (`why`), its drive's retries spent: a plan from where the robots
  /// stand, else (guarded, a drive) the drive tried afresh after kStuckWaitMs, else give_up().
  void command_failed(std::size_t r, const std::string& why);
  /// No plan goes on after robot `r`'s action failed (`why`). Unguarded, the run ends
  /// `command-failed`. Guarded, the plan is given up (`controller-plan-given-up`) and the robots
  /// keep away from her to the horizon (keep_away()).
  void give_up(std::size_t r, const std::string& why);
  /// The plan given up: every kRetryWaitMs until the horizon, each robot standing still in her
  /// way leaves for the nearest place of its own that keeps every constraint (the first to,
  /// `controller-retreat`, is the run's retreat(); later ones `controller-keep-away`). At the
  /// horizon the run ends `retreated` if one had to, else `command-failed`.
  void keep_away();
  /// Robot `r`'s move to the nearest place (by its route) that keeps every constraint with her
  /// where she is believed to be, other than where it is, by a route clear of her; nullptr if none.
  [[nodiscard]] const RobotCommand* nearest_safe_move(std::size_t r);
  /// Drives robot `r` by `move` while keeping away (the retreat's robot: marks it reached).
  void keep_away_drive(std::size_t r, const RobotCommand& move);
  /// The run is over, or its plan was given up (keeping away): the plan's callbacks stand aside.
  [[nodiscard]] bool over() const noexcept { return finished() || keeping_away_; }
  /// Robot `r`, away from clean `cut` cut short for her, is not back by when it would have
  /// ended: the action is over, its dirt left (`controller-clean-given-up`), and the next
  /// decision replans (reason `command-failed`). Waits for a drive under way to end first.
  void give_up_clean(std::size_t r, std::uint32_t cut);
  /// What ends robot `r`'s clean: command_done(), unless escape() cut it short for her.
  [[nodiscard]] sim::CommandDone clean_done(std::size_t r);
  /// The earliest planned end among busy robots (-1: none busy).
  [[nodiscard]] planner::Time next_end() const;
  /// Decides once every robot ending at next_end() is done.
  void maybe_decide();
  void decision();
  /// Decides again after the next minute's recognition (the first wait at a node is logged).
  void wait_for_recognition(const planner::ObservationSequence& seen, planner::Time t, const char* reason);
  /// Asks the replanner, the robots still busy under way (`leads_to`: the node the run is about
  /// to enter, -1 for none): the plan to switch to, or nullopt. Not while a robot is away from
  /// its place for her (no plan would start it there).
  [[nodiscard]] std::optional<PlanToFollow> ask(ReplanReason why, std::int32_t leads_to);
  /// ask() with robot `r` idle where it stands in the problem asked (its action over or not
  /// begun where it counts), the other busy robots under way as at a decision; without a plan,
  /// `r` is left as it was.
  [[nodiscard]] std::optional<PlanToFollow> ask_with_idle(std::size_t r, ReplanReason why);
  [[nodiscard]] const std::string& robot_name(std::size_t r) const;

  std::vector<Part> parts_;             // per robot, declaration order
  planner::Time node_rt_ = 0;
  sim::SimTime root_ms_ = 0;    // when the root node was entered
  planner::Time root_rt_ = 0;   // its robot time
  bool deciding_ = false;        // a decision event is scheduled
  bool gave_up_ = false;         // a clean was given up: the next decision replans
  bool decision_waits_ = false;  // it waits for the recognizer's minute
  sim::SimTime recognized_ms_ = -1;  // the last minute the recognizer has done
  int waited_ = 0;  // minutes the current decision has waited for the recognizer
  std::int32_t leads_to_ = -1;  // deciding_node() while the replanner is asked
  planner::Time replan_asked_ = -1;  // the planner minute replan_from_here() last asked
  bool new_root_ = true;        // the next node entered is the first plan's root (the timeline starts)
  bool keeping_away_ = false;   // the plan was given up after a failed command (give_up())
  std::string given_up_why_;     // keeping away: the command that failed and why no plan went on
  std::vector<const RobotCommand*> keep_away_failed_;  // keeping away: per robot, the move that last failed
  sim::SimTime failed_replan_ms_ = -1;  // when a failed command last asked for a plan
  static constexpr int kMaxRecognitionWaits = 5;
  static constexpr sim::SimTime kHoldMs = 10'000;  // a guarded hold before looking again
  static constexpr planner::Time kHeldPastHorizon = 10;  // minutes a hold may go on past the horizon
  static constexpr sim::SimTime kHeldReplanMs = 5 * 60'000;  // held this long past the move's end: replan
  static constexpr int kMaxDriveRetries = 3;
  static constexpr sim::SimTime kStuckWaitMs = 60'000;  // a failed drive is tried afresh after this
  static constexpr int kMaxStuckWaits = 5;
  static constexpr sim::SimTime kRetryWaitMs = 10'000;
  static constexpr sim::SimTime kLookMs = 2'000;  // how often a pausing robot looks whether she came
  static constexpr double kClearM = 0.05;  // an escape's route keeps this far from her body
};

}  // namespace cohabit::executor
