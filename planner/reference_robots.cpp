// The reference semantics of joint choices (docs/planner.md D6, several robots): see
// planner/reference.h. Written from the docs alone, sharing no code with planner/space.h. In the
// one-robot model (no robot or one robot declared) every function here is the robot's `stop` or
// one of its actions, through the one-robot functions of planner/reference.cpp.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/reference.h"

namespace cohabit::planner {

std::string ReferenceModel::robot_name(std::size_t r) const {
  if (problem_.robots.empty()) return "robot";
  return problem_.objects.at(static_cast<std::size_t>(problem_.robots.at(r)));
}

std::int32_t ReferenceModel::robot_named(const std::string& name) const {
  for (std::size_t r = 0; r < robot_count(); ++r)
    if (robot_name(r) == name) return static_cast<std::int32_t>(r);
  return -1;
}

bool ReferenceModel::busy(const RefSituation& s) const {
  for (const RefRobot& r : s.robots)
    if (r.state == RefRobotState::Busy) return true;
  return false;
}

std::vector<RefChoice> ReferenceModel::choices(const RefSituation& s) const {
  // Only an action that starts before the horizon may start (D4); an idle robot at or after it
  // can only stop.
  const bool may_start = s.rt < problem_.horizon;
  std::vector<RefChoice> out;
  if (!several_robots()) {
    out.push_back({kRefStop});
    if (may_start)
      for (const std::int32_t a : by_robot_.front()) out.push_back({a});
    return out;
  }
  if (s.robots.size() != robot_count()) throw std::logic_error("a situation without its robots");
  // Per robot its options: `stop` first, then its actions in grounding order; a robot that is
  // not idle has the one entry kRefStop (it is left as it is).
  std::vector<std::vector<std::int32_t>> options(robot_count());
  std::uint64_t count = 1;
  for (std::size_t r = 0; r < robot_count(); ++r) {
    options[r].push_back(kRefStop);
    if (s.robots[r].state == RefRobotState::Idle && may_start)
      options[r].insert(options[r].end(), by_robot_[r].begin(), by_robot_[r].end());
    // A brute force over joint choices: refuse a product no one could enumerate rather than
    // overflow the count.
    count *= options[r].size();
    if (count > 10'000'000) throw std::runtime_error("more than 10^7 joint choices");
  }
  // The first robot varying slowest: an odometer whose last digit turns fastest.
  std::vector<std::size_t> digit(robot_count(), 0);
  for (bool more = true; more;) {
    RefChoice c(robot_count());
    for (std::size_t r = 0; r < robot_count(); ++r) c[r] = options[r][digit[r]];
    out.push_back(std::move(c));
    more = false;
    for (std::size_t r = robot_count(); r-- > 0;) {
      if (++digit[r] < options[r].size()) {
        more = true;
        break;
      }
      digit[r] = 0;
    }
  }
  return out;
}

bool ReferenceModel::starts_any(const RefChoice& c) {
  for (const std::int32_t a : c)
    if (a != kRefStop) return true;
  return false;
}

bool ReferenceModel::ends_policy(const RefSituation& s, const RefChoice& c) const {
  return !starts_any(c) && !busy(s);
}

bool ReferenceModel::choice_applicable(const RefSituation& s, const RefChoice& c) const {
  for (const std::int32_t a : c)
    if (a != kRefStop && !applicable(s, a)) return false;
  return true;
}

double ReferenceModel::choice_cost(const RefSituation& s, const RefChoice& c) const {
  // D6: the sum over the started actions, each in the state where it starts (the node's).
  double total = 0;
  for (const std::int32_t a : c)
    if (a != kRefStop) total += cost(s, a);
  return total;
}

std::string ReferenceModel::choice_text(const RefSituation& s, const RefChoice& c) const {
  auto name = [&](std::int32_t a) { return problem_.robot_actions.at(static_cast<std::size_t>(a)).name; };
  if (!several_robots()) return c.at(0) == kRefStop ? "stop" : name(c.at(0));
  std::string out;
  for (std::size_t r = 0; r < robot_count(); ++r) {
    if (s.robots.at(r).state != RefRobotState::Idle) continue;  // busy and stopped robots are not listed
    if (!out.empty()) out += " + ";
    out += c.at(r) == kRefStop ? "stop(" + robot_name(r) + ")" : name(c.at(r));
  }
  return out;
}

RefSituation ReferenceModel::decided(const RefSituation& s, const RefChoice& c) const {
  if (c.size() != robot_count() || s.robots.size() != robot_count())
    throw std::logic_error("a joint choice of " + std::to_string(c.size()) + " robot(s) for " +
                           std::to_string(robot_count()));
  RefSituation out = s;
  for (std::size_t r = 0; r < robot_count(); ++r) {
    if (c[r] == kRefStop) {
      if (out.robots[r].state == RefRobotState::Idle) out.robots[r].state = RefRobotState::Stopped;
      continue;
    }
    if (s.robots[r].state != RefRobotState::Idle)
      throw std::logic_error("robot " + robot_name(r) + " is given an action but is not idle");
    const auto a = static_cast<std::size_t>(c[r]);
    if (a >= problem_.robot_actions.size() || problem_.robot_actions[a].robot != static_cast<std::int32_t>(r))
      throw std::logic_error("robot " + robot_name(r) + " is given another robot's action");
  }
  return out;
}

RefRobot ReferenceModel::started(std::int32_t action, Time t, Time minutes) {
  // t < horizon <= 10^9 and a point is at most 10^9 (the grounder's limits), so the end fits a
  // Time; checked all the same, in 64 bits.
  const std::int64_t end = std::int64_t{t} + minutes;
  if (end > std::numeric_limits<Time>::max()) throw std::overflow_error("a robot action ends after the last minute");
  return RefRobot{RefRobotState::Busy, action, t, static_cast<Time>(end)};
}

Time ReferenceModel::next_end(const RefSituation& s) const {
  bool any = false;
  Time first = 0;
  for (const RefRobot& r : s.robots)
    if (r.state == RefRobotState::Busy && (!any || r.end < first)) {
      any = true;
      first = r.end;
    }
  if (!any) throw std::logic_error("no robot is busy: the choice ends the policy");
  return first;
}

void ReferenceModel::unfold_joint(RefBranch b, std::vector<RefBranch>& out) const {
  const Time next = next_end(b.next);
  // The robots ending at t', in declaration order. The humans' completions leave the robots
  // as they are, so every branch below has the same ones.
  std::vector<std::size_t> ending;
  for (std::size_t r = 0; r < b.next.robots.size(); ++r)
    if (b.next.robots[r].state == RefRobotState::Busy && b.next.robots[r].end == next) ending.push_back(r);
  std::vector<RefBranch> cur{std::move(b)};
  // Every human whose action ends at most at t' completes first (D5, D6: a human ending at t'
  // before the robots that do).
  complete_humans(cur, next);
  // Then each robot ending at t' applies one of its outcomes, reading the state the previous
  // step left; each is one step of the merged timeline, followed by its own observation.
  for (const std::size_t r : ending) {
    const Action& a = problem_.robot_actions.at(static_cast<std::size_t>(cur.front().next.robots[r].action));
    std::vector<RefBranch> after;
    for (const RefBranch& br : cur)
      for (const Outcome& o : a.outcomes) {
        if (o.probability <= 0) continue;
        RefBranch nb = br;
        robot_step(nb, a, o, next);
        nb.next.robots[r] = RefRobot{};  // idle at t'
        nb.ended.push_back(static_cast<std::int32_t>(r));
        after.push_back(std::move(nb));
      }
    cur = std::move(after);
  }
  for (RefBranch& br : cur) {
    br.next.rt = next;
    finish(br, next);
    out.push_back(std::move(br));
  }
}

std::vector<RefBranch> ReferenceModel::choice_branches(const RefSituation& s, const RefChoice& c) const {
  if (!several_robots()) {
    if (c.size() != 1 || c.front() == kRefStop) throw std::logic_error("the one robot's stop ends the policy");
    return branches(s, c.front());
  }
  if (ends_policy(s, c)) throw std::logic_error("the all-stop choice with no robot busy ends the policy");
  const RefSituation base = decided(s, c);
  // The newly started robots' duration points, every combination, the first robot's varying
  // slowest (D6).
  std::vector<std::size_t> starting;
  std::vector<DurationDistribution> points;
  for (std::size_t r = 0; r < c.size(); ++r)
    if (c[r] != kRefStop) {
      starting.push_back(r);
      points.push_back(duration_points(problem_.robot_actions.at(static_cast<std::size_t>(c[r]))));
    }
  std::vector<RefBranch> out;
  std::vector<std::size_t> digit(starting.size(), 0);
  for (bool more = true; more;) {
    RefBranch b{1.0, base, {}, false, false};
    for (std::size_t i = 0; i < starting.size(); ++i) {
      const DurationPoint& point = points[i][digit[i]];
      b.probability *= point.probability;
      b.next.robots[starting[i]] = started(c[starting[i]], s.rt, point.minutes);
    }
    if (b.probability > 0) unfold_joint(std::move(b), out);
    more = false;
    for (std::size_t i = starting.size(); i-- > 0;) {
      if (++digit[i] < points[i].size()) {
        more = true;
        break;
      }
      digit[i] = 0;
    }
  }
  return out;
}

RefBranch ReferenceModel::choice_sample(const RefSituation& s, const RefChoice& c, std::mt19937_64& rng) const {
  if (!several_robots()) {
    if (c.size() != 1 || c.front() == kRefStop) throw std::logic_error("the one robot's stop ends the policy");
    return sample(s, c.front(), rng);
  }
  if (ends_policy(s, c)) throw std::logic_error("the all-stop choice with no robot busy ends the policy");
  RefBranch b{1.0, decided(s, c), {}, false, false};
  // The started actions' durations as they start, in robot order (one point draws nothing).
  for (std::size_t r = 0; r < c.size(); ++r)
    if (c[r] != kRefStop) {
      const DurationPoint point = draw_point(duration_points(problem_.robot_actions.at(static_cast<std::size_t>(c[r]))), rng);
      b.probability *= point.probability;
      b.next.robots[r] = started(c[r], s.rt, point.minutes);
    }
  const Time next = next_end(b.next);
  sample_humans(b, next, rng);
  for (std::size_t r = 0; r < b.next.robots.size(); ++r) {
    if (b.next.robots[r].state != RefRobotState::Busy || b.next.robots[r].end != next) continue;
    const Action& a = problem_.robot_actions.at(static_cast<std::size_t>(b.next.robots[r].action));
    robot_step(b, a, draw_outcome(a, rng), next);
    b.next.robots[r] = RefRobot{};
    b.ended.push_back(static_cast<std::int32_t>(r));
  }
  b.next.rt = next;
  finish(b, next);
  return b;
}

}  // namespace cohabit::planner
