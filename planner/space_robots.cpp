// Several robots (docs/planner.md D6): joint choices and the robots' parts of a situation.
//
// With two or more robots declared, a situation carries one (action, start, end) triple per
// robot in an interned row (Situation::robots), and what the search takes at a node is a joint
// choice, interned as a row of one option per robot. choices() lists a belief's joint choices in
// the backup's tie order; joint_combos() turns one choice into the ways its actions can end (one
// Combo per combination of the started actions' duration points), which transition() unfolds
// exactly as it unfolds the one robot's duration points: humans up to the combo's end t', then
// the outcome of every robot ending at t', in declaration order.
#include <algorithm>

#include "planner/space.h"

namespace cohabit::planner {

RobotPart Space::robot_part(std::int32_t row, std::size_t r) const {
  const auto cells = robots_rows_.get(row);
  const std::size_t k = 3 * r;
  if (k + 2 >= cells.size()) return {};
  return {cells[k], cells[k + 1], cells[k + 2]};
}

std::vector<RobotPart> Space::robots(const Situation& s) const {
  std::vector<RobotPart> out;
  if (s.robots == 0) return out;
  for (std::size_t r = 0; r < problem_.robots.size(); ++r) out.push_back(robot_part(s.robots, r));
  return out;
}

std::uint64_t Space::idle_mask(std::int32_t row) const {
  std::uint64_t mask = 0;
  if (row == 0) return mask;
  for (std::size_t r = 0; r < problem_.robots.size(); ++r)
    if (robot_part(row, r).action == RobotPart::kIdle) mask |= std::uint64_t{1} << r;
  return mask;
}

bool Space::any_busy(BeliefId b) const {
  // Which robots are busy is the same in every situation of a belief: the first one says.
  const Situation& s = situation(belief(b).front().situation);
  for (const RobotPart& r : robots(s))
    if (r.busy()) return true;
  return false;
}

void Space::choices(BeliefId b, std::vector<std::int32_t>& out) {
  out.clear();
  const std::size_t n = problem_.robots.size();
  const auto entries = belief(b);
  const Situation& first = situation(entries.front().situation);
  const Time t = first.rt;
  const FormulaPool& pool = problem_.pool;
  // Each robot's options: none for a busy or stopped robot; stop, then the actions whose
  // precondition holds in every situation, for an idle one (only stop at or after the horizon).
  std::vector<std::vector<std::int32_t>> options(n);
  bool busy = false;
  for (std::size_t r = 0; r < n; ++r) {
    const RobotPart part = robot_part(first.robots, r);
    busy = busy || part.busy();
    if (part.action != RobotPart::kIdle) {
      options[r].push_back(kChoiceNone);
      continue;
    }
    options[r].push_back(kChoiceStop);
    if (t >= problem_.horizon) continue;
    for (const std::int32_t a : robot_actions_of_[r]) {
      const Action& act = problem_.robot_actions[static_cast<std::size_t>(a)];
      const bool applicable = std::all_of(entries.begin(), entries.end(), [&](const Weighted& w) {
        return pool.holds(act.precondition, state(situation(w.situation).state), t, problem_);
      });
      if (applicable) options[r].push_back(a);
    }
  }
  // Their product, the first robot varying slowest; the all-stop choice comes first and is the
  // terminal stop (not a choice) when no robot is busy.
  std::vector<std::size_t> at(n, 0);
  std::vector<std::int32_t> row(n);
  for (bool more = true; more;) {
    bool acts = false;
    for (std::size_t r = 0; r < n; ++r) {
      row[r] = options[r][at[r]];
      acts = acts || row[r] >= 0;
    }
    if (acts || busy) out.push_back(joint_rows_.intern(row));
    more = false;
    for (std::size_t r = n; r-- > 0;) {
      if (++at[r] < options[r].size()) {
        more = true;
        break;
      }
      at[r] = 0;
    }
  }
}

void Space::actions_at(BeliefId b, std::vector<std::int32_t>& out) {
  if (problem_.several_robots()) return choices(b, out);
  out.clear();
  for (std::size_t a = 0; a < problem_.robot_actions.size(); ++a) out.push_back(static_cast<std::int32_t>(a));
}

std::string Space::choice_text(std::int32_t id) const {
  std::string out;
  const auto row = joint_rows_.get(id);
  for (std::size_t r = 0; r < row.size(); ++r) {
    if (row[r] == kChoiceNone) continue;
    if (!out.empty()) out += " + ";
    out += row[r] == kChoiceStop ? "stop(" + problem_.objects[static_cast<std::size_t>(problem_.robots[r])] + ")"
                                 : problem_.robot_actions[static_cast<std::size_t>(row[r])].name;
  }
  return out;
}

std::string Space::action_text(std::int32_t action) const {
  return problem_.several_robots() ? choice_text(action) : problem_.robot_actions[static_cast<std::size_t>(action)].name;
}

bool Space::joint_combos(const Situation& from, std::int32_t choice) {
  const std::size_t n = problem_.robots.size();
  const FormulaPool& pool = problem_.pool;
  const auto opts = joint_rows_.get(choice);
  if (opts.size() != n) return false;
  std::vector<RobotPart> parts = robots(from);
  std::vector<std::size_t> started;
  for (std::size_t r = 0; r < n; ++r) {
    if (opts[r] == kChoiceNone) continue;
    if (parts[r].action != RobotPart::kIdle) return false;  // only an idle robot chooses
    if (opts[r] == kChoiceStop) {
      parts[r].action = RobotPart::kStopped;
      continue;
    }
    const Action& a = problem_.robot_actions[static_cast<std::size_t>(opts[r])];
    if (from.rt >= problem_.horizon || !pool.holds(a.precondition, state(from.state), from.rt, problem_)) return false;
    started.push_back(r);
  }
  // Every combination of the started actions' points, the first robot's varying slowest.
  std::vector<std::size_t> at(started.size(), 0);
  std::vector<std::int32_t> row(3 * n);
  for (bool more = true; more;) {
    double p = 1;
    for (std::size_t k = 0; k < started.size(); ++k) {
      const std::size_t r = started[k];
      const DurationPoint& dp = robot_points_[static_cast<std::size_t>(opts[r])][at[k]];
      p *= dp.probability;
      // rt < horizon <= kMaxMinutes and a point <= kMaxMinutes: the end fits a Time.
      parts[r] = {opts[r], from.rt, from.rt + dp.minutes};
    }
    more = false;
    for (std::size_t k = started.size(); k-- > 0;) {
      if (++at[k] < robot_points_[static_cast<std::size_t>(opts[started[k]])].size()) {
        more = true;
        break;
      }
      at[k] = 0;
    }
    // t': the earliest end of a busy robot; those ending then apply their outcomes and are idle.
    bool any = false;
    Time end = 0;
    for (const RobotPart& part : parts)
      if (part.busy()) {
        end = any ? std::min(end, part.end) : part.end;
        any = true;
      }
    if (!any) return false;  // the terminal all-stop, not a choice
    const auto first = static_cast<std::uint32_t>(combo_steps_.size());
    for (std::size_t r = 0; r < n; ++r) {
      const RobotPart& part = parts[r];
      const bool ends = part.busy() && part.end == end;
      if (ends) combo_steps_.push_back(part.action);
      row[3 * r] = ends ? RobotPart::kIdle : part.action;
      row[3 * r + 1] = ends ? 0 : part.start;
      row[3 * r + 2] = ends ? 0 : part.end;
    }
    combos_.push_back({p, end, first, static_cast<std::uint32_t>(combo_steps_.size()), robots_rows_.intern(row)});
  }
  return true;
}

double Space::joint_cost(const Situation& from, std::int32_t choice) {
  double cost = 0;
  for (const std::int32_t a : joint_rows_.get(choice))
    if (a >= 0) cost += action_cost(a, from, kNoEntry);
  return cost;
}

}  // namespace cohabit::planner
