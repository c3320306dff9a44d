#include "executor/plan_following.h"

#include <algorithm>
#include <utility>

#include "sim/motion.h"

namespace cohabit::executor {

namespace {
constexpr const char* kWho = "controller";
}  // namespace

std::string_view to_string(ReplanReason reason) noexcept {
  switch (reason) {
    case ReplanReason::decision: return "decision";
    case ReplanReason::unexpected_observation: return "unexpected-observation";
    case ReplanReason::command_failed: return "command-failed";
    case ReplanReason::human_in_the_way: return "human-in-the-way";
    case ReplanReason::human_elsewhere: return "human-elsewhere";
    case ReplanReason::no_plan: return "no-plan";
  }
  return "?";
}

void log_replan(sim::HomeSim& sim, ReplanReason why, const planner::Policy& policy) {
  sim.log()
      .record(sim.now(), "replan", kWho)
      .with("reason", std::string(to_string(why)))
      .with("nodes", static_cast<std::int64_t>(policy.nodes.size()))
      .with("value", policy.nodes.empty() ? 0.0 : policy.root().value);
}

PlanFollowingController::PlanFollowingController(const planner::Search& search, const planner::Policy& policy,
                                                 sim::HomeSim& sim, ControllerOptions options)
    : search_(&search),
      problem_(&search.space().problem()),
      policy_(&policy),
      sim_(sim),
      options_(std::move(options)),
      commands_(options_.binding.bind_all(*problem_)) {
  // Last, so that nothing thrown above leaves the human calling into a half-built controller.
  sim_.human().on_activity_end([this](const sim::Activity& a, sim::SimTime) { activity_end(a); });
}

void PlanFollowingController::start() {
  if (started_) return;
  started_ = true;
  sim_.start();
  if (policy_->nodes.empty()) {
    end(RunOutcome::failure);
    return;
  }
  enter(0);
  started();
}

void PlanFollowingController::run(sim::SimTime limit, sim::SimTime step_ms) {
  start();
  while (!finished() && sim_.now() < limit) sim_.run_until(std::min(limit, sim_.now() + step_ms));
}

std::vector<planner::Value> PlanFollowingController::mapped_state() {
  return executor::mapped_state(*search_, *policy_, node_, sim_, options_.mapping);
}

void PlanFollowingController::activity_end(const sim::Activity& activity) {
  if (options_.recognized_activity_ends || !activity.observable) return;
  human_action_ended(activity.name, false);
}

void PlanFollowingController::report_activity_end(const std::string& action, double end_minute) {
  if (!options_.recognized_activity_ends) return;
  human_action_ended(action, ended_before(end_minute, node_start_));
}

void PlanFollowingController::human_action_ended(const std::string& name, bool late) {
  if (!started_ || finished()) return;
  human_obs_.ended(*problem_, sim_, name, late, [this] { return mapped_state(); }, planner_now());
}

void PlanFollowingController::adopt(const PlanToFollow& plan, ReplanReason why) {
  search_ = plan.search;
  problem_ = &search_->space().problem();
  policy_ = plan.policy;
  commands_ = options_.binding.bind_all(*problem_);
  ++replans_;
  log_replan(sim_, why, *policy_);
  adopting();
  if (policy_->nodes.empty()) {
    end(RunOutcome::failure);
    return;
  }
  enter(0);
}

void PlanFollowingController::end(RunOutcome outcome) {
  outcome_ = outcome;
  sim_.log().record(sim_.now(), "controller-end", kWho).with("outcome", std::string(to_string(outcome))).with(
      "node", node_);
}

double PlanFollowingController::node_cost(const planner::PolicyNode& node) const {
  if (node.terminal()) return 0;
  const planner::Space& space = search_->space();
  const planner::Situation& sit = likely_situation(space, node);
  const auto cost_of = [&](std::int32_t a) {
    return std::max(0, problem_->pool.eval(problem_->robot_actions[static_cast<std::size_t>(a)].cost,
                                           space.state(sit.state), sit.rt, *problem_));
  };
  // One robot: the node's action is a robot action; several: a joint choice (D6).
  if (!problem_->several_robots()) return cost_of(node.action);
  double cost = 0;
  for (const std::int32_t a : space.choice(node.action))
    if (a >= 0) cost += cost_of(a);
  return cost;
}

std::string PlanFollowingController::room_of(const std::string& place) const {
  const auto spot = sim::resolve_place(sim_.plan(), place);
  return spot ? sim::room_name_at(sim_.plan(), spot->at) : std::string();
}

double PlanFollowingController::expected_her_in(const std::string& room) const {
  const int fn = find_function(*problem_, options_.mapping.human_in, 0);
  const planner::ObjectId o = find_object(*problem_, room);
  if (fn < 0 || o < 0 || node_ < 0) return 0;
  const auto slot = static_cast<std::size_t>(problem_->functions[static_cast<std::size_t>(fn)].first_slot);
  const planner::Space& space = search_->space();
  const auto here_in = [&](std::int32_t n) {
    double p = 0;
    for (const planner::Weighted& w : space.belief(policy_->nodes[static_cast<std::size_t>(n)].belief))
      if (space.state(space.situation(w.situation).state)[slot] == o) p += w.probability;
    return p;
  };
  // The nodes one and two edges on, each with the probability of getting there: where the plan
  // has her next (the current node's belief still holds where she has been).
  double most = 0;
  std::vector<std::pair<std::int32_t, double>> level{{node_, 1.0}};
  for (int step = 0; step < 2; ++step) {
    std::vector<std::pair<std::int32_t, double>> next;
    double p = 0;
    for (const auto& [n, reach] : level)
      for (const planner::PolicyEdge& e : policy_->nodes[static_cast<std::size_t>(n)].edges) {
        next.emplace_back(e.target, reach * e.probability);
        p += reach * e.probability * here_in(e.target);
      }
    most = std::max(most, p);
    level = std::move(next);
  }
  return most;
}

bool PlanFollowingController::human_elsewhere(std::int32_t at) {
  if (!human_place_) return false;
  const std::string place = human_place_();
  const planner::ObjectId seen = place.empty() ? -1 : find_object(*problem_, place);
  const int fn = find_function(*problem_, options_.mapping.human_in, 0);
  if (seen < 0 || fn < 0) return false;
  const auto slot = static_cast<std::size_t>(problem_->functions[static_cast<std::size_t>(fn)].first_slot);
  // Where the plan has the human now or after this action, in any situation it allows for.
  const planner::Space& space = search_->space();
  const planner::PolicyNode& node = policy_->nodes[static_cast<std::size_t>(at)];
  std::vector<planner::BeliefId> beliefs{node.belief};
  for (const planner::PolicyEdge& e : node.edges)
    beliefs.push_back(policy_->nodes[static_cast<std::size_t>(e.target)].belief);
  for (const planner::BeliefId b : beliefs)
    for (const planner::Weighted& w : space.belief(b))
      if (space.state(space.situation(w.situation).state)[slot] == seen) return false;
  sim_.log().record(sim_.now(), "human-elsewhere", kWho).with("node", at).with("human_room", place);
  return true;
}

}  // namespace cohabit::executor
