// Describing situations and dead ends for planner/explain.h: which agenda a situation belongs to,
// and which constraint forbids which robot action where.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/explain_parts.h"

namespace cohabit::planner::explain_parts {

std::vector<std::string> agendas_of(const Space& space, const Situation& s) {
  const Problem& p = space.problem();
  const std::vector<HumanPart> parts = space.humans(s);
  std::vector<std::string> out;
  for (const Agenda& ag : p.agendas) {
    // Each human's agendas against that human's part of the situation (D5).
    const HumanPart& part = parts[static_cast<std::size_t>(ag.human)];
    const std::vector<std::int32_t> rest = space.remaining(part.rest);
    if (ag.probability <= 0 || rest.size() > ag.actions.size()) continue;
    const std::size_t done = ag.actions.size() - rest.size();
    if (!std::equal(rest.begin(), rest.end(), ag.actions.begin() + static_cast<std::ptrdiff_t>(done))) continue;
    const std::vector<std::int64_t> ends = action_starts(p, ag, done);
    if (std::binary_search(ends.begin(), ends.end(), std::int64_t{part.ht})) out.push_back(ag.name);
  }
  return out;
}

std::string under_way(const Space& space, const Situation& s) {
  // Every human's action under way (D5), joined: one name with one human.
  std::string out;
  for (const HumanPart& part : space.humans(s)) {
    if (part.rest == 0) continue;
    if (!out.empty()) out += " and ";
    out += space.problem().human_actions[static_cast<std::size_t>(space.remaining(part.rest).front())].name;
  }
  return out;
}

std::string read_state(const Problem& problem, FormulaId f, std::span<const Value> state) {
  std::vector<SlotId> slots;
  for (TermId t : problem.pool.reads(f, problem)) {
    const TermNode& n = problem.pool.term(t);
    if (n.op == TermOp::Slot) {
      slots.push_back(n.a);
      continue;
    }
    const Function& fn = problem.functions[static_cast<std::size_t>(n.a)];
    for (std::size_t k = 0; k < fn.slot_count; ++k) slots.push_back(fn.first_slot + static_cast<SlotId>(k));
  }
  std::sort(slots.begin(), slots.end());
  slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
  std::string out;
  for (const SlotId s : slots) {
    if (!out.empty()) out += ' ';
    out += problem.slots[static_cast<std::size_t>(s)].name + "=" + problem.slot_value_name(s, state[static_cast<std::size_t>(s)]);
  }
  return out;
}

namespace {

/// Adds `b` to `out`, or its agendas to an equal entry already there.
void add_breach(std::vector<Breach>& out, Breach b) {
  for (Breach& e : out) {
    if (e.constraint == b.constraint && e.trigger == b.trigger && e.minute == b.minute && e.state == b.state &&
        e.under_way == b.under_way) {
      for (std::string& a : b.agendas)
        if (std::find(e.agendas.begin(), e.agendas.end(), a) == e.agendas.end()) e.agendas.push_back(std::move(a));
      return;
    }
  }
  out.push_back(std::move(b));
}

/// Follows `path` from the initial belief of `space` (matching edges by what they observe, since
/// observation ids differ between spaces); none when the path does not exist there.
std::optional<BeliefId> replay(Space& space, const Space& original, const std::vector<Step>& path) {
  BeliefId b = space.initial_belief();
  for (const Step& step : path) {
    // A joint choice (D6) by its options: its id in `original` need not be its id here.
    const std::int32_t action = space.problem().several_robots()
                                    ? space.choice_id(original.choice(step.action))
                                    : step.action;
    const Expansion ex = space.expand(b, action);
    if (ex.status != ExpandStatus::Ok) return std::nullopt;
    const ObservationSequence want = original.observations(step.obs);
    const auto it = std::find_if(ex.edges.begin(), ex.edges.end(),
                                 [&](const Edge& e) { return space.observations(e.obs) == want; });
    if (it == ex.edges.end()) return std::nullopt;
    b = it->target;
  }
  return b;
}

std::string stop_reason(Space& space, BeliefId b, double stop, double best) {
  const Problem& p = space.problem();
  for (const Weighted& w : space.belief(b)) {
    const Situation& s = space.situation(w.situation);
    const auto names = agendas_of(space, s);
    const std::string agenda = names.empty() ? std::string("an agenda") : "agenda " + names.front();
    if (p.require_agendas == AgendaRequirement::Completed && !space.all_finished(s))
      return agenda + " would not be completed (require-agendas: completed)";
    if (p.require_agendas == AgendaRequirement::NotCompleted && space.any_finished(s))
      return agenda + " would be completed (require-agendas: not-completed)";
    if (!p.pool.holds_at_end(space.progress(s.ic, s.state, s.since))) return "a constraint's obligation is still pending";
  }
  if (stop >= best - kValueEps) return "";
  std::string goals;
  for (const Goal& g : p.goals) {
    bool holds = true;
    for (const Weighted& w : space.belief(b))
      holds = holds && p.pool.holds(g.formula, space.state(space.situation(w.situation).state), space.robot_time(b), p);
    if (!holds) goals += (goals.empty() ? "" : ", ") + g.name;
  }
  return (goals.find(',') == std::string::npos ? "goal " : "goals ") + goals + " not achieved";
}

}  // namespace

std::vector<Breach> initial_breaches(Space& space, BeliefId root) {
  const Problem& p = space.problem();
  std::vector<Breach> out;
  for (const Weighted& w : space.belief(root)) {
    const Situation& s = space.situation(w.situation);
    Time t = s.rt;
    for (const HumanPart& part : space.humans(s)) t = std::min(t, part.ht);
    for (const NamedFormula& c : p.constraints) {
      if (space.progress(c.formula, s.state, t) != FormulaPool::kFalse) continue;
      // No human action is named: the state was so before any.
      add_breach(out, {c.name, agendas_of(space, s), "", "", false, t,
                       read_state(p, c.formula, space.state(s.state))});
    }
  }
  return out;
}

DeadEnd describe_dead_end(Search& search, BeliefId b, const std::vector<Step>& path) {
  Space& space = search.space();
  const Problem& p = space.problem();
  DeadEnd d;
  d.belief = b;
  d.minute = space.robot_time(b);
  for (const Step& step : path) {
    const std::string seen = space.observation_meaning(step.obs, step.action);
    d.path.push_back(space.action_text(step.action) + " at minute " +
                     std::to_string(step.minute) + ", then " + seen);
  }
  double best = 0;
  for (const Goal& g : p.goals) best += g.weight;
  d.stop_value = space.stop_value(b);
  d.stop_why = stop_reason(space, b, d.stop_value, best);
  d.can_stop = !(p.several_robots() && space.any_busy(b));

  // Per action: where it fails, in the space of every constraint together.
  std::vector<Space::Branch> branches;
  std::vector<std::int32_t> violating;
  std::vector<std::int32_t> actions;
  space.actions_at(b, actions);
  for (const std::int32_t action : actions) {
    ActionBlock block;
    block.action = space.action_text(action);
    bool applicable_somewhere = false;
    bool violates = false;
    for (const Weighted& w : space.belief(b)) {
      const Situation s = space.situation(w.situation);
      const ExpandStatus st = space.transition(s, action, branches);
      if (st != ExpandStatus::Inapplicable) applicable_somewhere = true;
      if (st == ExpandStatus::Ok) continue;
      if (st == ExpandStatus::Violates) violates = true;
      else if (!violates) block.status = st;
      for (std::string& name : agendas_of(space, s))
        if (std::find(block.agendas.begin(), block.agendas.end(), name) == block.agendas.end())
          block.agendas.push_back(std::move(name));
    }
    if (!applicable_somewhere) {
      ++d.inapplicable;
      continue;
    }
    if (violates) {
      block.status = ExpandStatus::Violates;
      violating.push_back(action);
    }
    d.actions.push_back(std::move(block));
  }
  if (violating.empty()) return d;

  // Which constraint: replay the branch in a space that checks one constraint at a time.
  for (const NamedFormula& c : p.constraints) {
    SpaceOptions opt{search.options().use_control, !search.options().conformant, c.formula};
    Space alone(p, opt);
    const std::optional<BeliefId> there = replay(alone, space, path);
    if (!there) continue;
    for (const std::int32_t a : violating) {
      ActionBlock& block = *std::find_if(d.actions.begin(), d.actions.end(), [&](const ActionBlock& x) {
        return x.action == space.action_text(a);
      });
      const std::int32_t here = p.several_robots() ? alone.choice_id(space.choice(a)) : a;
      for (const Weighted& w : alone.belief(*there)) {
        const Situation s = alone.situation(w.situation);
        if (alone.transition(s, here, branches) != ExpandStatus::Violates) continue;
        const ViolationPoint& v = alone.last_violation();
        Breach br{c.name, agendas_of(alone, s), under_way(alone, s), "", v.robot, v.time,
                  read_state(p, c.formula, alone.state(v.state))};
        if (!v.held) br.trigger = (v.robot ? p.robot_actions : p.human_actions)[static_cast<std::size_t>(v.action)].name;
        add_breach(block.breaches, std::move(br));
      }
    }
  }
  return d;
}

}  // namespace cohabit::planner::explain_parts
