// One robot out of her way (executor/policy_controller.h): the look every 2 s while the robot
// pauses or cleans, the early drive by its own move, and the escape from the room she comes into.
// The guard on a drive about to start, the retreat and the keep-away are in policy_controller.cpp.
//
// Why a look: the guard judges a place only when a command starts. A clean of ten minutes, a
// wait, or the wait before a move's drive (the robot waits first so as to arrive when the
// planner's move ends) used to run to its end with her in the room: on the PEIS-Home morning at
// sigma 0.4 she sat down in the living room while the robot cleaned it, for 166 s, and the
// replanned move out of it then waited another 24 s before it drove.
#include <optional>
#include <string>
#include <vector>

#include "executor/controller_support.h"
#include "executor/policy_controller.h"
#include "sim/motion.h"

namespace cohabit::executor {

namespace {
constexpr const char* kWho = "controller";
}  // namespace

void PolicyController::started() {
  if (options_.guard && human_place_) sim_.queue().schedule(kLookMs, [this] { look(); });
}

void PolicyController::look() {
  if (finished()) return;
  // After a retreat or stranded, keep_away() looks after her on its own.
  if (pause_ != Pause::none && !retreat_ && !stranded_ && node_ >= 0 && unsafe_here(nullptr)) {
    const std::int32_t id = node_;
    const RobotCommand& cmd = commands_[static_cast<std::size_t>(policy_->nodes[static_cast<std::size_t>(id)].action)];
    sim::Robot& robot = sim_.robot();
    const std::string here = sim::room_name_at(sim_.plan(), sim_.world().position(sim::Agent::robot));
    const std::string her = human_place_();
    if (pause_ == Pause::before_drive && !unsafe_here(&cmd) && expected_her_in(room_of(cmd.argument)) <= kMaxExpected) {
      // The plan has it there next anyway: it drives now and pads there instead of here (unless
      // the plan has her likely to come there next: she is on her way, it would lead her).
      sim_.log()
          .record(sim_.now(), "controller-escape", kWho)
          .with("node", id)
          .with("action", cmd.action_name)
          .with("from", here)
          .with("to", cmd.argument)
          .with("human_room", her)
          .with("early", true);
      cutting_ = true;
      robot.interrupt_wait();
      cutting_ = false;
      pause_ = Pause::none;
      drive_when_safe(id);
    } else if (const EscapeMove way = escape_move(); way.move != nullptr) {
      // Cut the command short and leave; the plan from the room it reaches starts afresh
      // (escape() asks for it), with the dirt a cut clean has left where it was.
      sim::Event& event = sim_.log()
                              .record(sim_.now(), "controller-cut", kWho)
                              .with("node", id)
                              .with("action", cmd.action_name)
                              .with("human_room", her);
      // A wait, or the pad after its command, is where the plan put it: it may come back to it.
      const bool come_back = pause_ == Pause::waiting || pause_ == Pause::padding;
      cutting_ = true;
      if (pause_ == Pause::cleaning) event.with("left_ms", robot.interrupt_clean());
      else robot.interrupt_wait();
      cutting_ = false;
      pause_ = Pause::none;
      escape_by(id, way, come_back);
    }
    if (finished()) return;
  }
  sim_.queue().schedule(kLookMs, [this] { look(); });
}

PolicyController::EscapeMove PolicyController::escape_move(const RobotCommand* avoid) {
  if (!replanner_) return {};
  const std::vector<planner::Value> state = mapped_state();
  const planner::Time t = planner_now();
  // The first in robot-action order; ranking by route length, or by how likely the plan has her
  // in the room next, measured worse (docs/executor.md, "Looking while it pauses").
  const RobotCommand* found = nullptr;
  for (std::size_t a = 0; a < commands_.size(); ++a) {
    if (!safe_move(a, state, t)) continue;
    const RobotCommand& move = commands_[a];
    if (&move != avoid) return {&move, nullptr};
    found = &move;  // the way she blocked, only if there is no other
  }
  if (found != nullptr) return {found, nullptr};
  // No move of its own leaves her room: the dock is a spot in the hall, and its one move is into
  // the hall she has come into. A move from where that one ends, to a place that keeps every
  // constraint, is driven in one go instead (the route passes through her room, for seconds
  // rather than for as long as she stays).
  for (std::size_t a = 0; a < commands_.size(); ++a) {
    const RobotCommand& via = commands_[a];
    if (via.kind != CommandKind::go_to || !problem_->pool.holds(problem_->robot_actions[a].precondition, state, t, *problem_))
      continue;
    const std::vector<planner::Value> after = with_robot_at(*problem_, options_.mapping, state, the_robot(), via.argument);
    for (std::size_t b = 0; b < commands_.size(); ++b) {
      const RobotCommand& move = commands_[b];
      if (b == a || &move == avoid || move.kind != CommandKind::go_to || unsafe_here(&move) ||
          !problem_->pool.holds(problem_->robot_actions[b].precondition, after, t, *problem_))
        continue;
      return {&move, &via};
    }
  }
  return {};
}

bool PolicyController::safe_move(std::size_t a, const std::vector<planner::Value>& state, planner::Time t) {
  const RobotCommand& move = commands_[a];
  return move.kind == CommandKind::go_to &&
         problem_->pool.holds(problem_->robot_actions[a].precondition, state, t, *problem_) && !unsafe_here(&move);
}

bool PolicyController::escape(std::int32_t id, const RobotCommand* avoid, bool come_back) {
  const EscapeMove way = escape_move(avoid);
  if (way.move == nullptr) return false;
  escape_by(id, way, come_back);
  return true;
}

void PolicyController::escape_by(std::int32_t id, const EscapeMove& way, bool come_back) {
  const RobotCommand* move = way.move;
  // The first escape from this node of this plan says where it came from; one blocked and taken
  // another way keeps it.
  if (!away_ || away_->node != id || away_->plan != replans()) {
    away_.reset();
    if (come_back) away_ = Away{id, replans(), planned_place()};
  }
  sim::Event& event = sim_.log()
                          .record(sim_.now(), "controller-escape", kWho)
                          .with("node", id)
                          .with("action", move->action_name)
                          .with("human_room", human_place_ ? human_place_() : std::string());
  if (way.through != nullptr) event.with("through", way.through->argument);
  // A plan adopted meanwhile rebinds commands_ (and may start at the same node id): then `move`
  // is not this plan's, and the callbacks stand aside.
  const std::size_t plan = replans();
  sim_.robot().go_to(move->argument, [this, id, move, plan](bool ok, std::string) {
    if (finished() || node_ != id || replans() != plan) return;
    if (!ok) {
      // She is in the way (at the door, most likely, coming in): give her the 10 s a blocked
      // drive gets, then leave by another way if she is still here; else plan from here.
      sim_.log().record(sim_.now(), "controller-escape-blocked", kWho).with("node", id).with("action", move->action_name);
      sim_.robot().wait(kRetryWaitMs, [this, id, move, plan](bool, std::string) {
        if (finished() || node_ != id || replans() != plan) return;
        if (unsafe_here(nullptr) && escape(id, move, away_.has_value())) return;
        replan_after_escape(id);
      });
      return;
    }
    replan_after_escape(id);
  });
}

void PolicyController::replan_after_escape(std::int32_t id) {
  if (planner_now() < problem_->horizon) {
    // The new plan's first node judges its place at this same moment: no second plan for that.
    last_human_replan_ms_ = sim_.now();
    if (const auto plan = replanner_(ReplanReason::human_in_the_way)) {
      adopt(*plan, ReplanReason::human_in_the_way);
      return;
    }
  }
  wait_for_plan(id);
}


bool PolicyController::come_back(std::int32_t id) {
  if (!away_ || away_->node != id || away_->plan != replans() || unsafe_at(away_->back_to)) return false;
  const std::string back_to = away_->back_to;
  const std::size_t plan = replans();
  sim_.log()
      .record(sim_.now(), "controller-escape-back", kWho)
      .with("node", id)
      .with("to", back_to)
      .with("human_room", human_place_ ? human_place_() : std::string());
  sim_.robot().go_to(back_to, [this, id, plan](bool ok, std::string) {
    if (finished() || node_ != id || replans() != plan) return;
    if (!ok) {
      wait_for_plan(id);  // blocked on the way back: her again; look in a minute
      return;
    }
    away_.reset();
    command_done(true, "");  // where the plan has it: pad to the action's end, then decide
  });
  return true;
}

std::string PolicyController::planned_place() {
  if (std::string place = robot_place_in(*problem_, options_.mapping, mapped_state(), the_robot()); !place.empty())
    return place;
  return sim::room_name_at(sim_.plan(), sim_.world().position(sim::Agent::robot));
}

}  // namespace cohabit::executor
