// Several robots out of her way (executor/joint_controller.h): the guard's judgement of a place
// with her where she is believed to be, the pauses a robot may leave, the look every 2 s, and the
// escape from the room she comes into with its way back. The rest of the controller (nodes,
// commands, decisions) is in joint_controller.cpp.
#include <algorithm>
#include <utility>

#include "executor/controller_support.h"
#include "executor/joint_controller.h"
#include "executor/state_mapping.h"
#include "sim/motion.h"

namespace cohabit::executor {

namespace {
constexpr const char* kWho = "controller";
}  // namespace

bool JointController::unsafe_at(std::size_t r, const std::string& place_name) {
  if (!human_place_) return false;
  const std::string place = human_place_();
  if (place.empty()) return false;
  return breaks_constraint(*problem_, options_.mapping, mapped_state(), planner_now(), place, r, place_name);
}

void JointController::pause(std::size_t r, sim::SimTime length, Then next, std::function<void()> then) {
  Part& p = parts_[r];
  p.pause_until = sim_.now() + length;
  p.then = next;
  p.after_pause = std::move(then);
  sim_.robot(r).wait(length, [this, r](bool ok, std::string why) {
    if (!ok && why == "interrupted") return;  // escape() has taken the robot over
    if (over()) return;
    Part& q = parts_[r];
    q.pause_until = -1;
    std::function<void()> next = std::move(q.after_pause);
    q.after_pause = {};
    if (!ok) return command_done(r, false, why);
    if (next) next();
  });
}

void JointController::look() {
  if (over()) return;
  if (human_place_)
    for (std::size_t r = 0; r < parts_.size(); ++r) {
      const Part& p = parts_[r];
      if (p.away) continue;
      // A drive blocked by her is given its 10 s before it tries again (she is at the door).
      const bool pausing = p.pause_until >= 0 && p.then != Then::drive_again && sim_.robot(r).command() == "wait";
      // Cleaning: the clean is cut short, and taken up again for what it had left once back.
      const bool cleaning = p.state == Part::State::busy && !p.done && sim_.robot(r).command() == "clean";
      if (sim_.now() < p.look_after) continue;
      // Stopped, or done and waiting for the decision: standing still where it is.
      const bool standing = (p.state == Part::State::stopped || (p.state == Part::State::busy && p.done)) &&
                            !sim_.robot(r).busy();
      if ((pausing || standing || cleaning) && in_her_way(r)) escape(r);
      if (over()) return;
    }
  sim_.queue().schedule(kLookMs, [this] { look(); });
}

bool JointController::in_her_way(std::size_t r) {
  if (!human_place_) return false;
  const std::string place = human_place_();
  if (place.empty() || sim::room_name_at(sim_.plan(), sim_.world().position(sim::Agent::robot_number(r))) != place)
    return false;
  // One mapped state for both where the plan has the robot and what breaks there.
  std::vector<planner::Value> state = mapped_state();
  const std::string here = planned_place(r, state);
  return breaks_constraint(*problem_, options_.mapping, std::move(state), planner_now(), place, r, here);
}

std::string JointController::planned_place(std::size_t r) { return planned_place(r, mapped_state()); }

std::string JointController::planned_place(std::size_t r, const std::vector<planner::Value>& state) const {
  if (std::string place = robot_place_in(*problem_, options_.mapping, state, r); !place.empty()) return place;
  return sim::room_name_at(sim_.plan(), sim_.world().position(sim::Agent::robot_number(r)));
}

bool JointController::escape(std::size_t r) {
  const sim::Agent body = sim::Agent::robot_number(r);
  const std::string here = sim::room_name_at(sim_.plan(), sim_.world().position(body));
  const std::string her = human_place_ ? human_place_() : std::string();
  Part& p = parts_[r];
  sim::Robot& robot = sim_.robot(r);
  // A robot about to drive leaves by its own move, early, when that keeps every constraint: the
  // plan has it there next anyway, and it pads there instead.
  if (!p.away && p.state == Part::State::busy && !p.done && p.pause_until >= 0 && p.then == Then::drive) {
    const RobotCommand& own = commands_[static_cast<std::size_t>(p.action)];
    const auto spot = sim::resolve_place(sim_.plan(), own.argument);
    if (!unsafe_move(r, own) && spot && way_clear(r, spot->at)) {
      sim_.log()
          .record(sim_.now(), "controller-escape", kWho)
          .with("node", node_)
          .with("robot", robot_name(r))
          .with("action", own.action_name)
          .with("from", here)
          .with("to", own.argument)
          .with("human_room", her)
          .with("early", true);
      if (robot.busy()) robot.interrupt_wait();  // its pause's callback stands aside (pause())
      robot.go_to(own.argument, [this, r](bool ok, std::string) {
        if (over()) return;
        if (!ok) return escape_blocked(r);
        parts_[r].pause_until = -1;
        parts_[r].after_pause = {};
        command_done(r, true, {});  // arrived: the padding to the action's end follows
      });
      return true;
    }
  }
  // Else a room one of its own moves goes to, where every constraint holds with her where she is
  // believed to be: the one the plan least expects her in over the next two steps (not the room
  // she is on her way to), the nearest by the route the robot would drive among those.
  const RobotCommand* nearest = nullptr;
  std::string to;
  double shortest = 0;
  double least = 0;
  const std::string at = planned_place(r);  // the world mapped once, not per move
  const auto consider = [&] {
    for (std::size_t a = 0; a < commands_.size(); ++a) {
      const RobotCommand& move = commands_[a];
      if (move.kind != CommandKind::go_to || problem_->robot_actions[a].robot != static_cast<std::int32_t>(r)) continue;
      const auto spot = sim::resolve_place(sim_.plan(), move.argument);
      if (!spot) continue;
      const std::string room = sim::room_name_at(sim_.plan(), spot->at);
      // Not the room it is in or hers, but a place of its own there (the dock in r2) where every
      // constraint holds will do.
      if (unsafe_move(r, move) || (move.argument == room && (room == here || room == her))) continue;
      if (move.argument == at) continue;
      const auto path = sim_.navigator().plan(sim_.world().position(body), spot->at);
      if (!path || !way_clear(r, spot->at)) continue;
      // Not a room she is more likely than not to be in a step or two on: she would come there next.
      const double expected = expected_her_in(room);
      if (expected > kMaxExpected) continue;
      if (nearest == nullptr || expected < least - 1e-9 || (expected <= least + 1e-9 && path->length < shortest)) {
        nearest = &move;
        to = move.argument;
        shortest = path->length;
        least = expected;
      }
    }
  };
  consider();
  if (nearest == nullptr) return false;
  // A pause before a drive goes on where the robot escaped to; any other, and a clean, comes back
  // first, to where the plan has the robot.
  const bool cleaning = robot.command() == "clean";
  const bool comes_back = cleaning || p.state != Part::State::busy || p.done || p.then == Then::rest;
  if (comes_back && !p.away) p.back_to = planned_place(r);
  p.away = comes_back;
  sim::Event& event = sim_.log()
                          .record(sim_.now(), "controller-escape", kWho)
                          .with("node", node_)
                          .with("robot", robot_name(r))
                          .with("action", nearest->action_name)
                          .with("from", here)
                          .with("to", to)
                          .with("human_room", her)
                          .with("expected", least);
  if (cleaning) {
    // Its callback stands aside (clean_done()); come_back() cleans again for the time left.
    p.clean_left = std::max<sim::SimTime>(1, robot.interrupt_clean());
    event.with("cut", "clean").with("left_ms", p.clean_left);
    const std::uint32_t cut = ++p.cuts;
    sim_.queue().schedule(p.clean_left, [this, r, cut] { give_up_clean(r, cut); });
  } else if (robot.busy()) {
    robot.interrupt_wait();  // its pause's callback stands aside (pause())
  }
  robot.go_to(nearest->argument, [this, r, comes_back](bool ok, std::string) {
    if (over()) return;
    if (!ok) {
      parts_[r].look_after = sim_.now() + kRetryWaitMs;
      sim_.log().record(sim_.now(), "controller-escape-blocked", kWho).with("node", node_).with("robot", robot_name(r));
    }
    if (comes_back) return come_back(r);
    resume(r);
  });
  return true;
}

void JointController::give_up_clean(std::size_t r, std::uint32_t cut) {
  Part& p = parts_[r];
  if (over() || !p.away || p.cuts != cut || p.clean_left <= 0) return;
  sim::Robot& robot = sim_.robot(r);
  if (robot.busy() && robot.command() != "wait") {
    // Driving (away, or on its way back): once it stands, so that the next command can start.
    sim_.queue().schedule(kLookMs, [this, r, cut] { give_up_clean(r, cut); });
    return;
  }
  p.clean_left = 0;
  p.away = false;
  gave_up_ = true;
  sim_.log()
      .record(sim_.now(), "controller-clean-given-up", kWho)
      .with("node", node_)
      .with("robot", robot_name(r))
      .with("action", commands_[static_cast<std::size_t>(p.action)].action_name)
      .with("at", planned_place(r));
  if (robot.busy()) robot.interrupt_wait();  // come_back()'s wait: its callback finds it not away
  p.done = true;
  maybe_decide();
}

bool JointController::way_clear(std::size_t r, sim::Vec2 to) {
  // The robot sees her in its way as its bumper would, a moment sooner: every point of its route
  // past the first 0.3 m (it may turn away from her) keeps clear of her body. Trying to drive
  // through her only bumps into her and fails as blocked.
  const sim::Agent body = sim::Agent::robot_number(r);
  const sim::Vec2 from = sim_.world().position(body);
  const auto path = sim_.navigator().plan(from, to);
  if (!path) return false;
  const sim::Vec2 her = sim_.world().position(sim::Agent::human);
  const double clearance = sim_.world().radius(body) + sim_.world().radius(sim::Agent::human) + kClearM;
  double along = 0;
  for (std::size_t i = 1; i < path->waypoints.size(); ++i) {
    const sim::Vec2 a = path->waypoints[i - 1];
    const sim::Vec2 b = path->waypoints[i];
    const double leg = sim::distance(a, b);
    for (double s = 0; s <= leg; s += 0.1) {
      if (along + s < 0.3) continue;
      const double f = leg > 0 ? s / leg : 0;
      const sim::Vec2 p{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
      if (sim::distance(p, her) < clearance) return false;
    }
    along += leg;
  }
  return true;
}

void JointController::escape_blocked(std::size_t r) {
  // She stands in its way out: the rest of the pause where it is, looking again in 10 s; the
  // action's own retries are kept for its drive.
  Part& p = parts_[r];
  p.look_after = sim_.now() + kRetryWaitMs;
  sim_.log().record(sim_.now(), "controller-escape-blocked", kWho).with("node", node_).with("robot", robot_name(r));
  resume(r);
}

void JointController::resume(std::size_t r) {
  Part& p = parts_[r];
  std::function<void()> then = std::move(p.after_pause);
  p.after_pause = {};
  const sim::SimTime left = p.pause_until - sim_.now();
  p.pause_until = -1;
  if (p.state != Part::State::busy || !then) return;  // a stopped robot stays idle
  if (left > 0) pause(r, left, p.then, std::move(then));
  else then();
}

void JointController::come_back(std::size_t r) {
  if (over() || !parts_[r].away) return;
  sim::Robot& robot = sim_.robot(r);
  if (parts_[r].done && planned_place(r) == parts_[r].back_to) {
    // Done, and still in its place (the way out was blocked): the decision it is due at goes on
    // without waiting for the way to clear.
    parts_[r].away = false;
    return maybe_decide();
  }
  // She came after it: leave again (not at once after a blocked escape). Else back once the place
  // it left is safe.
  if (sim_.now() >= parts_[r].look_after && in_her_way(r)) {
    if (escape(r)) return;
  } else if (!unsafe_at(r, parts_[r].back_to)) {
    robot.go_to(parts_[r].back_to, [this, r](bool ok, std::string) {
      if (over() || !parts_[r].away) return;
      if (!ok) {
        // Blocked on the way back (her, or another robot): look again.
        sim_.robot(r).wait(kRetryWaitMs, [this, r](bool, std::string) { come_back(r); });
        return;
      }
      parts_[r].away = false;
      sim_.log()
          .record(sim_.now(), "controller-escape-back", kWho)
          .with("node", node_)
          .with("robot", robot_name(r))
          .with("room", parts_[r].back_to);
      if (parts_[r].done) return maybe_decide();  // the decision waited for it
      if (parts_[r].clean_left > 0) {
        // The clean cut short for her, for the time it had left: late, and the decision waits.
        const sim::SimTime left = std::exchange(parts_[r].clean_left, 0);
        const RobotCommand& cmd = commands_[static_cast<std::size_t>(parts_[r].action)];
        return sim_.robot(r).clean(cmd.argument, left, clean_done(r));
      }
      resume(r);
    });
    return;
  }
  if (parts_[r].done) {
    // Its action over, it waits for her to leave the place it left, and the decision waits for
    // it: well past the action's end, a plan from where it stands instead (she may never leave).
    if (sim_.now() >= planned_ms(parts_[r].end) + kHeldReplanMs && replan_from_here(r, "controller-away-given-up"))
      return;
    if (planner_now() >= problem_->horizon + kHeldPastHorizon) {
      // No plan starts after the horizon: it has kept away from her to the end.
      sim_.log().record(sim_.now(), "controller-keep-away-end", kWho).with("node", node_).with("robot", robot_name(r));
      end(RunOutcome::retreated);
      return;
    }
  }
  robot.wait(kHoldMs, [this, r](bool, std::string) { come_back(r); });
}

}  // namespace cohabit::executor
