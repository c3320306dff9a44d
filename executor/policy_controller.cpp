#include "executor/policy_controller.h"

#include <algorithm>
#include <utility>

#include "executor/controller_support.h"
#include "sim/motion.h"

namespace cohabit::executor {

namespace {
constexpr const char* kWho = "controller";
}  // namespace

PolicyController::PolicyController(const planner::Search& search, const planner::Policy& policy,
                                   sim::HomeSim& sim, ControllerOptions options)
    : PlanFollowingController(search, policy, sim, std::move(options)), first_{&search, &policy} {}

bool PolicyController::ends_now(const planner::PolicyEdge& edge) const {
  return edge.end == node_rt_ + drawn_;
}

planner::Time PolicyController::planner_now() const {
  return node_rt_ + static_cast<planner::Time>((sim_.now() - node_start_) / kMsPerMinute);
}

planner::Observation PolicyController::observe(const planner::Action& a, const std::vector<planner::Value>& state,
                                               planner::Time t) const {
  return observation_of(*problem_, a, state, t);
}

void PolicyController::enter(std::int32_t id) {
  const planner::PolicyNode& node = policy_->nodes[static_cast<std::size_t>(id)];
  node_ = id;
  node_start_ = sim_.now();
  node_rt_ = search_->space().robot_time(node.belief);
  human_obs_.clear();
  retries_ = 0;
  stuck_waits_ = 0;
  visited_.push_back(id);
  visits_.push_back({replans_, id});
  robot_cost_ += node_cost(node);
  sim_.log()
      .record(sim_.now(), "policy-node", kWho)
      .with("node", id)
      .with("action", planner::action_name(node, search_->space()))
      .with("rt", node_rt_)
      .with("terminal", node.terminal())
      .with("plan", static_cast<std::int64_t>(replans_));
  if (node.terminal()) {
    // A policy that can only fail (no admissible action: e.g. six agendas, one of which leaves
    // the robot no safe room) is not the end while a replanner may find a better one once the
    // recognizer narrows the agendas: the robot stays where it is and asks again every minute.
    if (!node.success() && replanner_ && options_.guard && planner_now() < problem_->horizon) {
      wait_for_plan(id);
      return;
    }
    end(node.success() ? RunOutcome::success : RunOutcome::failure);
    return;
  }
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(node.action)];
  const planner::Action& act = problem_->robot_actions[static_cast<std::size_t>(node.action)];
  const bool uncertain = act.durations.size() > 1;
  // Drawn here, once per action, from a stream of its own: a fixed-duration run draws nothing.
  drawn_ = drawn_minutes(act, cmd.nominal, sim_);
  // Staying where the human is believed to be breaks a constraint already: a plan from here
  // (leaving), if the monitor has one; a move is guarded when it is about to drive instead.
  if (options_.guard && cmd.kind != CommandKind::go_to && unsafe_here(nullptr)) {
    if (replan_for_human(id)) return;
    // No plan gets it out (a plan from a state that already breaks a constraint is worth 0, so
    // the monitor plans for where it expected her, and that plan stays): leave first (a wait
    // comes back once she has gone, if no plan does better meanwhile).
    if (escape(id, nullptr, cmd.kind == CommandKind::wait)) return;
  }
  auto done = [this](bool ok, std::string why) { command_done(ok, why); };
  sim::Robot& robot = sim_.robot();
  pause_ = Pause::none;
  switch (cmd.kind) {
    case CommandKind::go_to: {
      // The planner changes robot-in when a move ends, so the robot stays where it is until the
      // drive can end on time: wait first, then drive (estimated at the robot's speed along the
      // navigator's route), and arrive when the planner's move ends.
      const sim::SimTime wait_first = std::max<sim::SimTime>(0, drawn_ * kMsPerMinute - estimated_drive_ms(cmd.argument));
      if (wait_first > 0) {
        pause_ = Pause::before_drive;
        robot.wait(wait_first, [this, id, done](bool ok, std::string why) {
          pause_ = Pause::none;
          if (!ok) {
            done(false, why);
            return;
          }
          drive_when_safe(id);
        });
      } else {
        drive_when_safe(id);
      }
      break;
    }
    case CommandKind::clean:
      pause_ = Pause::cleaning;
      // A clean of uncertain length (D3) lasts, in the world, the minutes drawn for it.
      if (uncertain) robot.clean(cmd.argument, drawn_ * kMsPerMinute, done);
      else robot.clean(cmd.argument, done);
      break;
    case CommandKind::wait:
      pause_ = Pause::waiting;
      robot.wait(drawn_ * kMsPerMinute, done);
      break;
    case CommandKind::get_drink: robot.get_drink(done); break;
    case CommandKind::deliver: robot.deliver(done); break;
  }
}

void PolicyController::wait_for_plan(std::int32_t id) {
  sim_.log().record(sim_.now(), "controller-wait-for-plan", kWho).with("node", id);
  sim_.robot().wait(kHoldMs, [this, id](bool ok, std::string) {
    if (finished() || node_ != id) return;
    if (ok && planner_now() < problem_->horizon)
      if (const auto plan = replanner_(ReplanReason::no_plan)) {
        adopt(*plan, ReplanReason::no_plan);
        return;
      }
    if (!ok || planner_now() >= problem_->horizon) {
      end(RunOutcome::failure);
      return;
    }
    if (come_back(id)) return;
    wait_for_plan(id);
  });
}

void PolicyController::retry_command(std::int32_t id) {
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(policy_->nodes[static_cast<std::size_t>(id)].action)];
  auto done = [this](bool ok, std::string why) { command_done(ok, why); };
  switch (cmd.kind) {
    case CommandKind::go_to: drive_when_safe(id); break;
    case CommandKind::clean: sim_.robot().clean(cmd.argument, done); break;
    case CommandKind::wait: sim_.robot().wait(kHoldMs, done); break;
    case CommandKind::get_drink: sim_.robot().get_drink(done); break;
    case CommandKind::deliver: sim_.robot().deliver(done); break;
  }
}

void PolicyController::drive_when_safe(std::int32_t id) {
  if (finished() || node_ != id) return;
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(policy_->nodes[static_cast<std::size_t>(id)].action)];
  auto done = [this](bool ok, std::string why) { command_done(ok, why); };
  if (options_.guard && unsafe_here(&cmd)) {
    // The recognizer believes the human is where this move would take the robot (her activity
    // ran long, or she came early): hold, and ask for a plan from here; drive once it is safe.
    sim_.log()
        .record(sim_.now(), "controller-hold", kWho)
        .with("node", id)
        .with("action", cmd.action_name)
        .with("human_room", human_place_ ? human_place_() : std::string());
    if (replan_for_human(id)) return;
    sim_.robot().wait(kHoldMs, [this, id, done](bool ok, std::string why) {
      if (!ok) {
        done(false, why);
        return;
      }
      drive_when_safe(id);
    });
    return;
  }
  sim_.robot().go_to(cmd.argument, done);
}

bool PolicyController::unsafe_here(const RobotCommand* move) {
  return unsafe_at(move != nullptr ? move->argument : std::string());
}

bool PolicyController::unsafe_at(const std::string& robot_place) {
  if (!human_place_) return false;
  const std::string place = human_place_();
  if (place.empty()) return false;
  return breaks_constraint(*problem_, options_.mapping, mapped_state(), planner_now(), place, the_robot(), robot_place);
}

bool PolicyController::replan_for_human(std::int32_t id) {
  // Once per moment: a new plan whose first step is unsafe as well holds instead of replanning
  // again at the same millisecond.
  if (!replanner_ || holding_replan_ || last_human_replan_ms_ == sim_.now()) return false;
  last_human_replan_ms_ = sim_.now();
  holding_replan_ = true;
  const auto plan = replanner_(ReplanReason::human_in_the_way);
  holding_replan_ = false;
  if (!plan || finished() || node_ != id) return false;
  adopt(*plan, ReplanReason::human_in_the_way);
  return true;
}

sim::SimTime PolicyController::estimated_drive_ms(const std::string& place) const {
  return executor::estimated_drive_ms(sim_, sim::Agent::robot, place);
}

void PolicyController::command_done(bool ok, const std::string& why) {
  if (finished()) return;
  pause_ = Pause::none;
  if (cutting_ && !ok && why == "interrupted") return;  // look() has taken the robot over
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(policy_->nodes[static_cast<std::size_t>(node_)].action)];
  if (!ok && why == "blocked" && cmd.kind == CommandKind::go_to && retries_ < kMaxDriveRetries) {
    // Someone (the human) stands in the way: a real robot waits for the way to clear and tries
    // again rather than give up the whole plan.
    ++retries_;
    sim_.log().record(sim_.now(), "controller-retry", kWho).with("node", node_).with("action", cmd.action_name).with(
        "attempt", retries_);
    sim_.robot().wait(kRetryWaitMs, [this, argument = cmd.argument](bool wait_ok, std::string wait_why) {
      if (!wait_ok) {
        command_done(false, wait_why);
        return;
      }
      sim_.robot().go_to(argument, [this](bool drive_ok, std::string drive_why) { command_done(drive_ok, drive_why); });
    });
    return;
  }
  if (!ok) {
    sim_.log()
        .record(sim_.now(), "controller-command-failed", kWho)
        .with("node", node_)
        .with("action", cmd.action_name)
        .with("why", why);
    // The world is not where the plan thought it would be: a new plan from here, if any (once
    // per moment: a new plan whose first command fails at once waits like the old one).
    if (replanner_ && last_failed_replan_ms_ != sim_.now()) {
      last_failed_replan_ms_ = sim_.now();
      if (const auto plan = replanner_(ReplanReason::command_failed)) {
        adopt(*plan, ReplanReason::command_failed);
        return;
      }
    }
    // The human usually moves on: with the guard, wait a minute and try the command afresh
    // (asking for a plan again on the next failure) a few times before giving up.
    if (replanner_ && options_.guard && stuck_waits_ < kMaxStuckWaits && why != "battery empty") {
      ++stuck_waits_;
      const std::int32_t id = node_;
      sim_.robot().wait(kHoldMs, [this, id, action = cmd.action_name](bool wait_ok, std::string wait_why) {
        if (finished() || node_ != id) return;
        if (!wait_ok) {
          give_up(action, wait_why);
          return;
        }
        retries_ = 0;
        retry_command(id);
      });
      return;
    }
    give_up(cmd.action_name, why);
    return;
  }
  const sim::SimTime remaining = node_start_ + drawn_ * kMsPerMinute - sim_.now();
  if (remaining > 0) {
    pause_ = Pause::padding;
    sim_.robot().wait(remaining, [this](bool wait_ok, std::string wait_why) {
      pause_ = Pause::none;
      if (!wait_ok) {
        command_done(false, wait_why);
        return;
      }
      decide();
    });
    return;
  }
  if (remaining < 0) {
    sim_.log()
        .record(sim_.now(), "controller-late", kWho)
        .with("node", node_)
        .with("action", cmd.action_name)
        .with("overrun-ms", static_cast<std::int64_t>(-remaining));
  }
  decide();
}

void PolicyController::decide() {
  if (options_.recognized_activity_ends && sim_.now() % kMsPerMinute == 0) {
    decision_waits_ = true;  // recognizer_minute_done() comes at this same instant
    return;
  }
  sim_.queue().schedule(0, [this] { action_end(); });
}

void PolicyController::recognizer_minute_done() {
  if (!decision_waits_) return;
  decision_waits_ = false;
  sim_.queue().schedule(0, [this] { action_end(); });
}

void PolicyController::action_end() {
  if (finished()) return;
  const planner::PolicyNode& node = policy_->nodes[static_cast<std::size_t>(node_)];
  const planner::Action& action = problem_->robot_actions[static_cast<std::size_t>(node.action)];
  const planner::Observation own = observe(action, mapped_state(), planner_now());
  const planner::ObservationSequence seq = human_obs_.seen({own});
  // Without the late detections: what the planner expects when they belong to an earlier action.
  const planner::ObservationSequence on_time = human_obs_.on_time({own});
  const planner::Space& space = search_->space();
  if (replanner_) {
    // Where the human is believed to be is judged against the node the observations lead to,
    // when they match an edge: they already say how far her agenda has got (a human a minute
    // ahead of the forecast has been seen finishing the activity that put her there).
    std::int32_t at = node_;
    if (options_.observe)
      for (const planner::ObservationSequence* candidate : {&seq, &on_time})
        for (const planner::PolicyEdge& edge : node.edges)
          if (at == node_ && ends_now(edge) && space.observations(edge.obs) == *candidate) at = edge.target;
    const ReplanReason why = options_.guard && human_elsewhere(at) ? ReplanReason::human_elsewhere : ReplanReason::decision;
    deciding_ = at;
    const auto plan = replanner_(why);
    deciding_ = -1;
    if (plan) {
      adopt(*plan, why);
      return;
    }
  }
  if (!options_.observe && !node.edges.empty()) {
    // Blind: the policy does not branch on what is seen (there is one edge, or it is followed
    // as the most probable outcome).
    // (Among the edges that end when the action did: the robot knows that much, D3.)
    const auto best = std::max_element(node.edges.begin(), node.edges.end(), [&](const auto& a, const auto& b) {
      return std::pair(ends_now(a), a.probability) < std::pair(ends_now(b), b.probability);
    });
    observed_.push_back(seq);
    log_edge(node, static_cast<std::size_t>(best - node.edges.begin()), space.observations(best->obs));
    enter(best->target);
    return;
  }
  for (const planner::ObservationSequence* candidate : {&seq, &on_time}) {
    if (candidate == &on_time && on_time.size() == seq.size()) break;
    for (const planner::PolicyEdge& edge : node.edges) {
      if (!ends_now(edge) || space.observations(edge.obs) != *candidate) continue;
      if (candidate == &on_time)
        sim_.log().record(sim_.now(), "late-observation", kWho).with("node", node_).with("dropped", sequence_text(seq));
      observed_.push_back(*candidate);
      log_edge(node, static_cast<std::size_t>(&edge - node.edges.data()), *candidate);
      enter(edge.target);
      return;
    }
  }
  observed_.push_back(seq);
  std::string expected;
  for (const planner::PolicyEdge& edge : node.edges) {
    if (!expected.empty()) expected += " | ";
    expected += sequence_text(space.observations(edge.obs));
  }
  const auto log_unexpected = [&]() -> sim::Event& {
    return sim_.log()
        .record(sim_.now(), "unexpected-observation", kWho)
        .with("node", node_)
        .with("action", action.name)
        .with("seen", sequence_text(seq))
        .with("expected", expected);
  };
  if (replanner_)
    if (const auto plan = replanner_(ReplanReason::unexpected_observation)) {
      log_unexpected().with("replanned", true);
      adopt(*plan, ReplanReason::unexpected_observation);
      return;
    }
  if (replanner_ && !node.edges.empty()) {
    // The monitor found no plan worth switching to: go on along the most probable edge rather
    // than stop (the robot keeps working on what it believed).
    const auto best = std::max_element(node.edges.begin(), node.edges.end(),
                                       [](const auto& a, const auto& b) { return a.probability < b.probability; });
    log_unexpected().with("forced", best->target);
    enter(best->target);
    return;
  }
  log_unexpected();
  if (options_.guard && human_place_) {
    // Nothing to go on with (no monitor, no edge), but the robot is guarded: the plan is over,
    // not its care for her. Until the horizon it leaves every room she is believed to come
    // into (the first of them, often, the one it stands in now), then the run ends as it would
    // have here.
    stranded_ = true;
    // The place the plan last drove it to is where it goes back once she has gone: the plan
    // put it there for the end of the run (the dock, often), and leaving it was only for her.
    for (auto it = visited_.rbegin(); it != visited_.rend(); ++it) {
      const std::int32_t action = policy_->nodes[static_cast<std::size_t>(*it)].action;
      if (action < 0) continue;
      const RobotCommand& c = commands_[static_cast<std::size_t>(action)];
      if (c.kind != CommandKind::go_to) continue;
      stranded_place_ = &c;
      break;
    }
    sim_.log()
        .record(sim_.now(), "controller-keep-away-start", kWho)
        .with("node", node_)
        .with("place", stranded_place_ != nullptr ? stranded_place_->argument : std::string());
    keep_away();
    return;
  }
  end(RunOutcome::unexpected_observation);
}

void PolicyController::log_edge(const planner::PolicyNode& node, std::size_t index,
                                const planner::ObservationSequence& seen) {
  const planner::PolicyEdge& edge = node.edges[index];
  sim::Event& e = sim_.log()
                      .record(sim_.now(), "policy-edge", kWho)
                      .with("node", node_)
                      .with("observations", sequence_text(seen))
                      .with("target", edge.target)
                      .with("branch", node.edges.size() > 1);
  // The branches of a node are named a, b, c, ... in the policy's edge order, as the paper names
  // the two of Figure 8 (a: RELAX not observed complete, b: observed).
  if (node.edges.size() > 1) e.with("edge", std::string(1, static_cast<char>('a' + std::min<std::size_t>(index, 25))));
  // Which of the human's activities the planner knows this edge's observations come from.
  std::string observed;
  for (const std::string& name : edge.observed) observed += (observed.empty() ? "" : ", ") + name;
  if (!observed.empty()) e.with("observed", observed);
}

void PolicyController::give_up(const std::string& action, const std::string& why, int attempt) {
  // Standing where she is believed to be breaks a constraint already: rather than end there,
  // leave for the nearest room (by the route the robot would drive) that keeps every constraint.
  const std::string human = human_place_ ? human_place_() : std::string();
  const std::string here = sim::room_name_at(sim_.plan(), sim_.world().position(sim::Agent::robot));
  if (human.empty() || !unsafe_here(nullptr)) {
    if (!retreat_) {
      end(RunOutcome::command_failed);
      return;
    }
    // A retreat held up by her: she has left the robot's room meanwhile, so it is where it
    // wanted to be.
    retreat_->to = here;
    retreat_->reached = true;
    sim_.log().record(sim_.now(), "controller-retreat-done", kWho).with("room", here).with("human_room", human);
    keep_away();
    return;
  }
  const RobotCommand* nearest = nearest_safe_move();
  if (nearest == nullptr) {
    if (retreat_) sim_.log().record(sim_.now(), "controller-retreat-failed", kWho).with("why", "no safe room in reach");
    end(RunOutcome::command_failed);
    return;
  }
  Retreat r;
  r.from = here;
  r.to = sim::room_name_at(sim_.plan(), sim::resolve_place(sim_.plan(), nearest->argument)->at);
  r.reason = action + " failed (" + why + ") and " +
             (replanner_ ? "no plan from here keeps the interaction constraints"
                         : "the policy has no other way on (no replanner)") +
             ", with the human believed in the " + human;
  if (retreat_) r.from = retreat_->from;
  sim_.log()
      .record(sim_.now(), "controller-retreat", kWho)
      .with("node", node_)
      .with("action", nearest->action_name)
      .with("from", r.from)
      .with("to", r.to)
      .with("reason", r.reason)
      .with("attempt", attempt);
  retreat_ = r;
  sim_.robot().go_to(nearest->argument, [this, action, why, attempt](bool ok, std::string drive_why) {
    if (finished()) return;
    if (ok) {
      retreat_->reached = true;
      keep_away();
      return;
    }
    sim_.log().record(sim_.now(), "controller-retreat-failed", kWho).with("why", drive_why);
    if (drive_why != "blocked" || attempt > kMaxDriveRetries) {
      end(RunOutcome::command_failed);
      return;
    }
    // Her again, most likely, on her way through: wait, then look where she is and go on.
    sim_.robot().wait(kRetryWaitMs, [this, action, why, attempt](bool, std::string) {
      if (!finished()) give_up(action, why, attempt + 1);
    });
  });
}

const RobotCommand* PolicyController::nearest_safe_move() {
  const std::string here = sim::room_name_at(sim_.plan(), sim_.world().position(sim::Agent::robot));
  const std::vector<planner::Value> state = mapped_state();
  const planner::Time t = planner_now();
  const RobotCommand* nearest = nullptr;
  double shortest = 0;
  for (std::size_t a = 0; a < commands_.size(); ++a) {
    if (!safe_move(a, state, t)) continue;
    const RobotCommand& move = commands_[a];
    const auto spot = sim::resolve_place(sim_.plan(), move.argument);
    if (!spot || sim::room_name_at(sim_.plan(), spot->at) == here) continue;
    const auto path = sim_.navigator().plan(sim_.world().position(sim::Agent::robot), spot->at);
    if (!path) continue;
    if (nearest == nullptr || path->length < shortest) {
      nearest = &move;
      shortest = path->length;
    }
  }
  return nearest;
}

void PolicyController::keep_away() {
  if (finished()) return;
  // Retreated (or stranded by an observation nothing expected), the robot has given up its
  // goals, not the human: until the end of the morning it leaves every room she is believed to
  // come into.
  if (planner_now() >= problem_->horizon) {
    end(stranded_ ? RunOutcome::unexpected_observation : RunOutcome::retreated);
    return;
  }
  if (unsafe_here(nullptr))
    if (const RobotCommand* move = nearest_safe_move()) {
      sim_.log()
          .record(sim_.now(), "controller-keep-away", kWho)
          .with("action", move->action_name)
          .with("human_room", human_place_ ? human_place_() : std::string());
      if (stranded_) away_from_place_ = true;
      sim_.robot().go_to(move->argument, [this](bool, std::string) { keep_away(); });
      return;
    }
  if (away_from_place_ && stranded_place_ != nullptr && !unsafe_here(nullptr)) {
    const std::size_t a = static_cast<std::size_t>(stranded_place_ - commands_.data());
    if (safe_move(a, mapped_state(), planner_now())) {
      sim_.log()
          .record(sim_.now(), "controller-keep-away-back", kWho)
          .with("action", stranded_place_->action_name)
          .with("human_room", human_place_ ? human_place_() : std::string());
      sim_.robot().go_to(stranded_place_->argument, [this](bool ok, std::string) {
        if (ok) away_from_place_ = false;
        keep_away();
      });
      return;
    }
  }
  sim_.robot().wait(kRetryWaitMs, [this](bool, std::string) { keep_away(); });
}

ControllerView PolicyController::view() const {
  ControllerView v;
  v.decisions = visited_.size();
  if (node_ >= 0) {
    // The node of whichever policy is followed now (a replan switches policies).
    const planner::PolicyNode& node = policy_->nodes[static_cast<std::size_t>(node_)];
    v.action = planner::action_name(node, search_->space());
    v.node = "node " + std::to_string(node_) + ": " + v.action;
    if (replans_ > 0) v.node += " (plan " + std::to_string(replans_ + 1) + ")";
    if (node.edges.size() > 1) v.node += " (branches on what it observes)";
  }
  // The planner's action and, when it differs, the robot command carrying it out right now
  // (a move waits before it drives).
  const std::string& command = sim_.robot().command();
  if (finished()) v.action = std::string(to_string(outcome_));
  else if (!command.empty() && v.action.find(command) == std::string::npos) v.action += " [" + command + "]";
  return v;
}

std::string PolicyController::sequence_text(const planner::ObservationSequence& seq) const {
  return executor::sequence_text(*problem_, seq);
}

}  // namespace cohabit::executor
