// Several robots after a failed command (executor/joint_controller.h): a plan from where the
// robots stand, a drive tried afresh, and, once the plan is given up, the robots keeping away
// from her to the horizon, the first to leave her room the run's retreat. The one-robot
// controller (executor/policy_controller.h, give_up()) does the first two alike, but retreats
// only when its robot stands in her room at the failure, and else ends there.
#include <string>

#include "executor/joint_controller.h"
#include "sim/motion.h"

namespace cohabit::executor {

namespace {
constexpr const char* kWho = "controller";
}  // namespace

void JointController::command_failed(std::size_t r, const std::string& why) {
  Part& part = parts_[r];
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(part.action)];
  sim_.log()
      .record(sim_.now(), "controller-command-failed", kWho)
      .with("node", node_)
      .with("robot", robot_name(r))
      .with("action", cmd.action_name)
      .with("why", why);
  // The world is not where the plan has it: a plan from where the robots stand, this one idle
  // where it is (its action did not happen), the others under way. Once per moment (a new plan
  // whose first command fails at once goes on to the wait below), and not while a decision is
  // due: it asks the monitor itself.
  if (replanner_ && failed_replan_ms_ != sim_.now() && !deciding_ && !decision_waits_) {
    failed_replan_ms_ = sim_.now();
    if (const auto plan = ask_with_idle(r, ReplanReason::command_failed)) return adopt(*plan, ReplanReason::command_failed);
    if (finished()) return;
  }
  // She usually moves on, and a blocked door opens again: a guarded drive waits a minute and is
  // tried afresh (its blocked retries anew, the monitor asked again if it fails), a few times.
  if (replanner_ && options_.guard && cmd.kind == CommandKind::go_to && why != "battery empty" &&
      part.stuck_waits < kMaxStuckWaits) {
    ++part.stuck_waits;
    part.retries = 0;
    sim_.log()
        .record(sim_.now(), "controller-stuck-wait", kWho)
        .with("node", node_)
        .with("robot", robot_name(r))
        .with("action", cmd.action_name)
        .with("attempt", part.stuck_waits);
    // Then::drive: a robot waiting here may still leave for her (escape()), by this very move.
    pause(r, kStuckWaitMs, Then::drive, [this, r] { drive(r); });
    return;
  }
  give_up(r, why);
}

void JointController::give_up(std::size_t r, const std::string& why) {
  // Unguarded, or not knowing where she is, the robots stand where they are, as planned.
  if (!options_.guard || !human_place_) {
    end(RunOutcome::command_failed);
    return;
  }
  const std::string action = commands_[static_cast<std::size_t>(parts_[r].action)].action_name;
  given_up_why_ = action + " failed (" + why + ") and " +
                  (replanner_ ? "no plan from here keeps the interaction constraints"
                              : "the policy has no other way on (no replanner)");
  sim_.log()
      .record(sim_.now(), "controller-plan-given-up", kWho)
      .with("node", node_)
      .with("robot", robot_name(r))
      .with("reason", given_up_why_);
  // The plan is over: no pause of it goes on (a drive or a clean under way ends as it would,
  // its callback standing aside, over()), and no robot comes back to where the plan had it.
  // Its goals are given up, not her: standing where they are, the robots would be in her way
  // when she comes (a robot stalled in r2 just before she comes to watch tv shared the room with
  // her for 20 minutes after the run had ended `command-failed`).
  keeping_away_ = true;
  keep_away_failed_.assign(parts_.size(), nullptr);
  for (std::size_t k = 0; k < parts_.size(); ++k)
    if (sim_.robot(k).command() == "wait") sim_.robot(k).interrupt_wait();
  keep_away();
}

void JointController::keep_away_drive(std::size_t r, const RobotCommand& move) {
  const std::string robot = robot_name(r);
  const std::string from = sim::room_name_at(sim_.plan(), sim_.world().position(sim::Agent::robot_number(r)));
  const std::string her = human_place_ ? human_place_() : std::string();
  if (!retreat_) {
    // The first robot to leave her room is the run's retreat (its summary and verdict).
    Retreat t;
    t.robot = robot;
    t.from = from;
    t.to = move.argument;  // a room, or a place of its own in hers (the dock in r2)
    t.reason = given_up_why_ + ", with the human believed in the " + her;
    retreat_ = t;
    sim_.log()
        .record(sim_.now(), "controller-retreat", kWho)
        .with("node", node_)
        .with("robot", robot)
        .with("action", move.action_name)
        .with("from", t.from)
        .with("to", t.to)
        .with("reason", t.reason);
  } else if (keep_away_failed_[r] != &move) {
    // Once per drive that fails, not every 10 s while it fails again (wheels stalled).
    sim_.log()
        .record(sim_.now(), "controller-keep-away", kWho)
        .with("robot", robot)
        .with("action", move.action_name)
        .with("human_room", her);
  }
  sim_.robot(r).go_to(move.argument, [this, r, m = &move](bool ok, std::string) {
    if (finished()) return;
    keep_away_failed_[r] = ok ? nullptr : m;
    // Reached once it arrives where the retreat was to (a later drive for her elsewhere is not it).
    if (!ok || !retreat_ || retreat_->robot != robot_name(r) || retreat_->to != m->argument) return;
    retreat_->reached = true;
  });
}

void JointController::keep_away() {
  if (finished()) return;
  // Until the end of the morning each robot leaves every room she is believed to come into. No
  // plan starts after the horizon: the run ends there, `retreated` if a robot had to leave her
  // room, else `command-failed` as the plan did.
  if (planner_now() >= problem_->horizon) {
    end(retreat_ ? RunOutcome::retreated : RunOutcome::command_failed);
    return;
  }
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    if (sim_.robot(k).busy() || !in_her_way(k)) continue;
    if (const RobotCommand* move = nearest_safe_move(k)) keep_away_drive(k, *move);
    else if (!retreat_)
      sim_.log()
          .record(sim_.now(), "controller-retreat-failed", kWho)
          .with("robot", robot_name(k))
          .with("why", std::string("no safe room in reach"));
  }
  sim_.queue().schedule(kRetryWaitMs, [this] { keep_away(); });
}

const RobotCommand* JointController::nearest_safe_move(std::size_t r) {
  const sim::Agent body = sim::Agent::robot_number(r);
  const std::string at = planned_place(r);
  const RobotCommand* nearest = nullptr;
  double shortest = 0;
  for (std::size_t a = 0; a < commands_.size(); ++a) {
    const RobotCommand& move = commands_[a];
    if (move.kind != CommandKind::go_to || problem_->robot_actions[a].robot != static_cast<std::int32_t>(r)) continue;
    if (move.argument == at || unsafe_move(r, move)) continue;
    const auto spot = sim::resolve_place(sim_.plan(), move.argument);
    if (!spot || !way_clear(r, spot->at)) continue;
    const auto path = sim_.navigator().plan(sim_.world().position(body), spot->at);
    if (!path) continue;
    if (nearest == nullptr || path->length < shortest) {
      nearest = &move;
      shortest = path->length;
    }
  }
  return nearest;
}

}  // namespace cohabit::executor
