// Executes a several-robot policy (executor/joint_controller.h): nodes, commands and decisions;
// the guard and the escape from her room are in joint_escape.cpp.
#include "executor/joint_controller.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "executor/controller_support.h"
#include "executor/state_mapping.h"

namespace cohabit::executor {

namespace {
constexpr const char* kWho = "controller";
}  // namespace

namespace {
/// `search`, once its problem is checked against `sim` (so that nothing is bound or listened to
/// for a problem this controller cannot run).
const planner::Search& checked(const planner::Search& search, const sim::HomeSim& sim) {
  const planner::Problem& problem = search.space().problem();
  if (!problem.several_robots())
    throw std::invalid_argument("JointController: the problem declares fewer than two robots (use PolicyController)");
  if (sim.robot_count() != problem.robots.size())
    throw std::invalid_argument("JointController: the problem has " + std::to_string(problem.robots.size()) +
                                " robots, the home " + std::to_string(sim.robot_count()) + " robot bodies");
  return search;
}
}  // namespace

JointController::JointController(const planner::Search& search, const planner::Policy& policy, sim::HomeSim& sim,
                                 ControllerOptions options)
    : PlanFollowingController(checked(search, sim), policy, sim, std::move(options)),
      parts_(problem_->robots.size()) {}

const std::string& JointController::robot_name(std::size_t r) const {
  return problem_->objects[static_cast<std::size_t>(problem_->robots[r])];
}

void JointController::started() {
  if (options_.guard) sim_.queue().schedule(kLookMs, [this] { look(); });
}

sim::SimTime JointController::planned_ms(planner::Time t) const {
  return root_ms_ + static_cast<sim::SimTime>(t - root_rt_) * kMsPerMinute;
}

planner::Time JointController::planner_now() const {
  // On the plan's timeline, which a late node does not shift (catching up keeps to it).
  return root_rt_ + static_cast<planner::Time>((sim_.now() - root_ms_) / kMsPerMinute);
}

void JointController::enter(std::int32_t id) {
  const planner::PolicyNode& node = policy_->nodes[static_cast<std::size_t>(id)];
  const planner::Space& space = search_->space();
  node_ = id;
  node_start_ = sim_.now();
  node_rt_ = space.robot_time(node.belief);
  if (new_root_) {
    new_root_ = false;
    root_ms_ = node_start_;
    root_rt_ = node_rt_;
  }
  visited_.push_back(id);
  human_obs_.clear();
  robot_cost_ += node_cost(node);
  sim::Event& entered = sim_.log()
                            .record(sim_.now(), "policy-node", kWho)
                            .with("node", id)
                            .with("action", planner::action_name(node, space))
                            .with("rt", node_rt_)
                            .with("terminal", node.terminal())
                            .with("plan", static_cast<std::int64_t>(replans_));
  if (const sim::SimTime behind = node_start_ - planned_ms(node_rt_); behind > 0)
    entered.with("behind-ms", static_cast<std::int64_t>(behind));
  if (node.terminal()) {
    end(node.success() ? RunOutcome::success : RunOutcome::failure);
    return;
  }
  const auto choice = space.choice(node.action);
  // Every idle robot's part first, then the commands: a command that fails at once ends the run
  // with every part of the node already known.
  std::vector<std::pair<std::size_t, std::int32_t>> starts;
  for (std::size_t r = 0; r < parts_.size() && r < choice.size(); ++r) {
    if (choice[r] == planner::kChoiceStop) parts_[r].state = Part::State::stopped;
    else if (choice[r] >= 0) starts.emplace_back(r, choice[r]);
  }
  // When each command is due. On time, at the plan's own minute. A node entered late (a command
  // ran over, or the recognizer was waited for) is caught up in the padding of its waits and
  // moves, so that the robots keep the timeline the constraints were checked on; actions the plan
  // ends at one minute still end together (a move arrives no sooner than the slowest move ending
  // with it, nor than a busy robot's action ending then), so that no robot changes room in an
  // order the planner did not check.
  const sim::SimTime now = sim_.now();
  std::vector<planner::Time> minutes(starts.size());
  std::vector<sim::SimTime> due(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto [r, a] = starts[i];
    const RobotCommand& cmd = commands_[static_cast<std::size_t>(a)];
    minutes[i] = drawn_minutes(problem_->robot_actions[static_cast<std::size_t>(a)], cmd.nominal, sim_);
    const sim::SimTime needed =
        cmd.kind == CommandKind::go_to ? estimated_drive_ms(sim_, sim::Agent::robot_number(r), cmd.argument) : 0;
    due[i] = std::max(planned_ms(node_rt_ + minutes[i]), now + needed);
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const planner::Time end_i = node_rt_ + minutes[i];
    for (std::size_t j = 0; j < starts.size(); ++j)
      if (node_rt_ + minutes[j] == end_i) due[i] = std::max(due[i], due[j]);
    for (const Part& p : parts_)
      if (p.state == Part::State::busy && p.end == end_i) due[i] = std::max(due[i], p.end_ms);
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    begin(starts[i].first, starts[i].second, minutes[i], due[i]);
    if (over()) return;
  }
  maybe_decide();
}

void JointController::begin(std::size_t r, std::int32_t a, planner::Time minutes, sim::SimTime due) {
  Part& part = parts_[r];
  part = Part{};
  part.state = Part::State::busy;
  part.action = a;
  part.start = node_rt_;
  part.end = node_rt_ + minutes;
  part.start_ms = sim_.now();
  part.end_ms = std::max(part.start_ms, due);
  part.uncertain = problem_->robot_actions[static_cast<std::size_t>(a)].durations.size() > 1;
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(a)];
  sim::Robot& robot = sim_.robot(r);
  auto done = [this, r](bool ok, std::string why) { command_done(r, ok, why); };
  const sim::SimTime length = part.end_ms - part.start_ms;
  switch (cmd.kind) {
    case CommandKind::go_to: {
      // robot-in(v) changes when the move ends: wait first, arrive when the planner's move ends.
      const sim::SimTime wait_first =
          std::max<sim::SimTime>(0, length - estimated_drive_ms(sim_, sim::Agent::robot_number(r), cmd.argument));
      if (wait_first > 0) {
        pause(r, wait_first, Then::drive, [this, r] { drive(r); });
      } else {
        drive(r);
      }
      break;
    }
    case CommandKind::clean:
      // A drawn duration is how long the cleaning takes this time, caught up or not.
      if (part.uncertain) robot.clean(cmd.argument, minutes * kMsPerMinute, clean_done(r));
      else robot.clean(cmd.argument, clean_done(r));
      break;
    case CommandKind::wait: pause(r, length, Then::rest, [this, r] { command_done(r, true, {}); }); break;
    case CommandKind::get_drink: robot.get_drink(done); break;
    case CommandKind::deliver: robot.deliver(done); break;
  }
}

void JointController::drive(std::size_t r) {
  if (over()) return;
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(parts_[r].action)];
  if (options_.guard && unsafe_move(r, cmd)) {
    // She is believed where this move would take the robot (her activity ran long, or she came
    // early): hold, and drive once it is safe. The robot is late, and later nodes catch it up.
    if (parts_[r].holds++ == 0)
      sim_.log()
          .record(sim_.now(), "controller-hold", kWho)
          .with("node", node_)
          .with("robot", robot_name(r))
          .with("action", cmd.action_name)
          .with("human_room", human_place_ ? human_place_() : std::string());
    // Held well past the move's planned end, the plan's timeline has gone on without it: a plan
    // from where the robot stands may do better than waiting for her to leave (she may never).
    // Not sooner: most holds end within a few minutes, as she walks on, and the plan goes on.
    if (sim_.now() >= planned_ms(parts_[r].end) + kHeldReplanMs && replan_from_here(r, "controller-hold-given-up"))
      return;
    if (planner_now() >= problem_->horizon + kHeldPastHorizon) {
      // No plan starts after the horizon, and she stays where the move would go: it is over.
      sim_.log()
          .record(sim_.now(), "controller-command-failed", kWho)
          .with("node", node_)
          .with("robot", robot_name(r))
          .with("action", cmd.action_name)
          .with("why", std::string("held: the human stays where it would go"));
      end(RunOutcome::command_failed);
      return;
    }
    pause(r, kHoldMs, Then::drive, [this, r] { drive(r); });
    return;
  }
  sim_.robot(r).go_to(cmd.argument, [this, r](bool ok, std::string why) { command_done(r, ok, why); });
}

bool JointController::replan_from_here(std::size_t r, const char* event) {
  // Once a planner minute; not while a decision is due (it asks itself).
  const planner::Time now = planner_now();
  if (!replanner_ || deciding_ || decision_waits_ || replan_asked_ == now) return false;
  replan_asked_ = now;
  // A held move has not begun where it counts; an away robot's action is over.
  const auto plan = ask_with_idle(r, ReplanReason::human_in_the_way);
  if (!plan) return finished();
  sim_.log()
      .record(sim_.now(), event, kWho)
      .with("node", node_)
      .with("robot", robot_name(r))
      .with("action", commands_[static_cast<std::size_t>(parts_[r].action)].action_name)
      .with("human_room", human_place_ ? human_place_() : std::string());
  adopt(*plan, ReplanReason::human_in_the_way);
  return true;
}

sim::CommandDone JointController::clean_done(std::size_t r) {
  // A clean cut short for her (escape()) is taken up again when the robot is back.
  return [this, r](bool ok, std::string why) {
    if (!ok && why == "interrupted") return;
    command_done(r, ok, why);
  };
}

void JointController::command_done(std::size_t r, bool ok, const std::string& why) {
  if (over()) return;
  Part& part = parts_[r];
  const RobotCommand& cmd = commands_[static_cast<std::size_t>(part.action)];
  if (!ok && why == "blocked" && cmd.kind == CommandKind::go_to && part.retries < kMaxDriveRetries) {
    // The human or another robot in the way: wait for the way to clear and try again.
    ++part.retries;
    sim_.log()
        .record(sim_.now(), "controller-retry", kWho)
        .with("node", node_)
        .with("robot", robot_name(r))
        .with("action", cmd.action_name)
        .with("attempt", part.retries);
    pause(r, kRetryWaitMs, Then::drive_again, [this, r] { drive(r); });
    return;
  }
  if (!ok) return command_failed(r, why);
  const sim::SimTime remaining = part.end_ms - sim_.now();
  if (remaining > 0) {
    pause(r, remaining, Then::rest, [this, r] {
      parts_[r].done = true;
      maybe_decide();
    });
    return;
  }
  if (remaining < 0)
    sim_.log()
        .record(sim_.now(), "controller-late", kWho)
        .with("node", node_)
        .with("robot", robot_name(r))
        .with("action", cmd.action_name)
        .with("overrun-ms", static_cast<std::int64_t>(-remaining));
  part.done = true;
  maybe_decide();
}

planner::Time JointController::next_end() const {
  planner::Time t = -1;
  for (const Part& p : parts_)
    if (p.state == Part::State::busy && (t < 0 || p.end < t)) t = p.end;
  return t;
}

void JointController::maybe_decide() {
  if (over() || deciding_) return;
  const planner::Time t = next_end();
  if (t < 0) return;
  for (const Part& p : parts_)
    if (p.state == Part::State::busy && p.end == t && !p.done) return;
  deciding_ = true;
  if (options_.recognized_activity_ends && sim_.now() % kMsPerMinute == 0 && recognized_ms_ != sim_.now()) {
    decision_waits_ = true;  // recognizer_minute_done() comes at this same instant
    return;
  }
  sim_.queue().schedule(0, [this] { decision(); });
}

void JointController::recognizer_minute_done() {
  recognized_ms_ = sim_.now();
  if (!decision_waits_) return;
  decision_waits_ = false;
  sim_.queue().schedule(0, [this] { decision(); });
}

void JointController::decision() {
  deciding_ = false;
  if (over()) return;
  // A robot away from its place for her decides once it is back (come_back()); a stopped one
  // takes no part in it.
  if (std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.away && p.state == Part::State::busy; }))
    return;
  const planner::PolicyNode& node = policy_->nodes[static_cast<std::size_t>(node_)];
  const planner::Space& space = search_->space();
  const planner::Time t = next_end();
  const std::vector<planner::Value> state = mapped_state();
  // The robots ending now, in declaration order, each with its own observation (even empty).
  std::vector<std::string> ended;
  std::vector<std::size_t> ending;
  planner::ObservationSequence own;
  for (std::size_t r = 0; r < parts_.size(); ++r) {
    const Part& p = parts_[r];
    if (p.state != Part::State::busy || p.end != t) continue;
    ended.push_back(robot_name(r));
    ending.push_back(r);
    own.push_back(observation_of(*problem_, problem_->robot_actions[static_cast<std::size_t>(p.action)], state, t));
  }
  const planner::ObservationSequence seq = human_obs_.seen(own);
  // Without the late detections: what the planner expects when they belong to an earlier node.
  const planner::ObservationSequence on_time = human_obs_.on_time(own);
  const auto here = [&](const planner::PolicyEdge& e) { return e.end == t && e.ended == ended; };
  const auto follow = [&](const planner::PolicyEdge& edge, const planner::ObservationSequence& seen) {
    observed_.push_back(seen);
    std::string names;
    for (const std::string& n : ended) names += (names.empty() ? "" : ", ") + n;
    sim::Event& e = sim_.log()
                        .record(sim_.now(), "policy-edge", kWho)
                        .with("node", node_)
                        .with("observations", sequence_text(*problem_, seen))
                        .with("target", edge.target)
                        .with("branch", node.edges.size() > 1)
                        .with("ended", names);
    const auto index = static_cast<std::size_t>(&edge - node.edges.data());
    if (node.edges.size() > 1) e.with("edge", std::string(1, static_cast<char>('a' + std::min<std::size_t>(index, 25))));
    std::string observed;
    for (const std::string& name : edge.observed) observed += (observed.empty() ? "" : ", ") + name;
    if (!observed.empty()) e.with("observed", observed);
    for (const std::size_t r : ending) parts_[r] = Part{};  // idle at the next node
    waited_ = 0;
    // The monitor may plan from here, the robots still busy under way in its problem; it must
    // when she is believed where the plan does not have her (her activity ran short or long).
    if (replanner_) {
      // A clean given up for her leaves the world other than the plan has it: always replan.
      ReplanReason why =
          options_.guard && human_elsewhere(edge.target) ? ReplanReason::human_elsewhere : ReplanReason::decision;
      if (std::exchange(gave_up_, false)) why = ReplanReason::command_failed;
      if (const auto plan = ask(why, edge.target)) return adopt(*plan, why);
    }
    enter(edge.target);
  };
  if (!options_.observe) {
    // Blind: the most probable edge among those at this time with these robots ending (the
    // robots know that much of themselves).
    const planner::PolicyEdge* best = nullptr;
    for (const planner::PolicyEdge& edge : node.edges)
      if (here(edge) && (best == nullptr || edge.probability > best->probability)) best = &edge;
    if (best != nullptr) return follow(*best, space.observations(best->obs));
  } else {
    // The recognizer reports an end minutes after it: while an edge here still expects more of
    // the human than has been reported, what was seen may only be what was reported so far.
    bool more_expected = false;
    for (const planner::PolicyEdge& edge : node.edges)
      more_expected = more_expected || (here(edge) && space.observations(edge.obs).size() > seq.size());
    const bool may_wait = options_.recognized_activity_ends && more_expected && waited_ < kMaxRecognitionWaits;
    for (const planner::ObservationSequence* candidate : {&seq, &on_time}) {
      if (candidate == &on_time && on_time.size() == seq.size()) break;
      for (const planner::PolicyEdge& edge : node.edges) {
        if (!here(edge) || space.observations(edge.obs) != *candidate) continue;
        if (may_wait) {
          wait_for_recognition(seq, t, "an edge expects more of the human");
          return;
        }
        if (candidate == &on_time)
          sim_.log().record(sim_.now(), "late-observation", kWho).with("node", node_).with("dropped",
                                                                                            sequence_text(*problem_, seq));
        return follow(edge, *candidate);
      }
    }
  }
  // The recognizer reports an activity's end some minutes after it (its completion threshold):
  // the robots whose actions ended wait for it, a minute at a time, before the run gives up.
  // Not after a clean given up for her: the world is off the plan, and the monitor is asked now.
  if (options_.recognized_activity_ends && waited_ < kMaxRecognitionWaits && !gave_up_) {
    wait_for_recognition(seq, t, "no edge matches");
    return;
  }
  waited_ = 0;
  observed_.push_back(seq);
  std::string expected;
  for (const planner::PolicyEdge& edge : node.edges) {
    if (!expected.empty()) expected += " | ";
    expected += sequence_text(*problem_, space.observations(edge.obs)) + " at t=" + std::to_string(edge.end);
  }
  // The monitor may plan from here: the robots ending now idle, the others under way.
  for (const std::size_t r : ending) parts_[r] = Part{};
  gave_up_ = false;
  std::optional<PlanToFollow> plan = ask(ReplanReason::unexpected_observation, -1);
  sim::Event& unexpected = sim_.log()
                               .record(sim_.now(), "unexpected-observation", kWho)
                               .with("node", node_)
                               .with("action", planner::action_name(node, space))
                               .with("seen", sequence_text(*problem_, seq) + " at t=" + std::to_string(t))
                               .with("expected", expected);
  if (plan) {
    unexpected.with("replanned", true);
    waited_ = 0;
    return adopt(*plan, ReplanReason::unexpected_observation);
  }
  if (options_.guard) {
    // Guarded, the robots go on along the most probable edge with this time and these robots
    // ending, rather than stop where they stand (which may be where she is about to come):
    // their moves stay guarded. Without the guard the run ends here, as planned.
    const planner::PolicyEdge* best = nullptr;
    for (const planner::PolicyEdge& edge : node.edges)
      if (here(edge) && (best == nullptr || edge.probability > best->probability)) best = &edge;
    if (best != nullptr) {
      unexpected.with("forced", best->target);
      observed_.pop_back();
      return follow(*best, seq);
    }
  }
  end(RunOutcome::unexpected_observation);
}

void JointController::wait_for_recognition(const planner::ObservationSequence& seen, planner::Time t,
                                           const char* reason) {
  if (waited_++ == 0)
    sim_.log()
        .record(sim_.now(), "controller-wait-for-recognition", kWho)
        .with("node", node_)
        .with("seen", sequence_text(*problem_, seen) + " at t=" + std::to_string(t))
        .with("reason", std::string(reason));
  deciding_ = true;
  decision_waits_ = true;  // decided again after the next minute's recognition
}

std::optional<PlanToFollow> JointController::ask(ReplanReason why, std::int32_t leads_to) {
  // A robot away from its place for her is not where any plan would start it.
  if (!replanner_ || finished() || std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.away; }))
    return std::nullopt;
  leads_to_ = leads_to;
  std::optional<PlanToFollow> plan = replanner_(why);
  leads_to_ = -1;
  if (finished()) return std::nullopt;
  return plan;
}

std::optional<PlanToFollow> JointController::ask_with_idle(std::size_t r, ReplanReason why) {
  const Part before = parts_[r];
  parts_[r].done = true;
  parts_[r].away = false;
  std::optional<PlanToFollow> plan = ask(why, -1);
  if (!plan && !finished()) parts_[r] = before;
  return plan;
}

void JointController::adopting() {
  // A stopped robot may get work again; a busy one goes on with its action, which the new plan
  // has under way. The new plan starts at planner_now() on the same timeline, so planned_ms()
  // and the busy robots' ends still hold for it.
  for (Part& p : parts_)
    if (p.state != Part::State::busy || p.done) p = Part{};
}

std::vector<planner::RobotUnderWay> JointController::under_way() const {
  // At a decision the robots ending there are idle already (decision() resets them first); one
  // done before its end gave its clean up for her (give_up_clean()) and is idle too.
  std::vector<planner::RobotUnderWay> out;
  for (std::size_t r = 0; r < parts_.size(); ++r) {
    const Part& p = parts_[r];
    if (p.state == Part::State::busy && !p.done) out.push_back({static_cast<std::int32_t>(r), p.action, p.start, p.end});
  }
  return out;
}

ControllerView JointController::view() const {
  ControllerView v;
  v.decisions = visited_.size();
  if (node_ >= 0) {
    const planner::PolicyNode& node = policy_->nodes[static_cast<std::size_t>(node_)];
    v.node = "node " + std::to_string(node_) + ": " + planner::action_name(node, search_->space());
    if (node.edges.size() > 1) v.node += " (branches on what it observes)";
  }
  if (finished()) {
    v.action = std::string(to_string(outcome_));
    return v;
  }
  // What each robot is about: its action, and the command carrying it out right now.
  for (std::size_t r = 0; r < parts_.size(); ++r) {
    const Part& p = parts_[r];
    std::string part = p.state == Part::State::stopped ? "stopped"
                       : p.state == Part::State::idle  ? "idle"
                                                       : problem_->robot_actions[static_cast<std::size_t>(p.action)].name;
    const std::string& command = sim_.robot(r).command();
    if (p.state == Part::State::busy && !command.empty() && part.find(command) == std::string::npos)
      part += " [" + command + "]";
    v.action += (v.action.empty() ? "" : "; ") + robot_name(r) + ": " + part;
  }
  return v;
}

}  // namespace cohabit::executor
