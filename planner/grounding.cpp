// ground(): runs the phases of planner/grounding_phases.h in order around one SymbolTable, then
// assembles the Problem's settings. Also the few helpers every phase shares.
#include "planner/grounding.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <new>

#include "planner/grounding_budget.h"
#include "planner/grounding_phases.h"
#include "planner/suggest.h"

namespace cohabit::planner {

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

bool parse_signature_reported(const Text& t, SignatureSyntax& out, Diagnostics& diags) {
  SignatureParse r = parse_signature(t.text);
  if (r.error) {
    diags.error(t.at(r.error->offset), "syntax error: " + r.error->message);
    return false;
  }
  out = std::move(r.signature);
  return true;
}

void for_each_tuple(const Problem& p, std::span<const TypeId> types,
                    const std::function<bool(const std::vector<ObjectId>&)>& each) {
  // An odometer over the types' object lists, the last position turning fastest.
  std::vector<const std::vector<ObjectId>*> domains;
  for (TypeId t : types) {
    domains.push_back(&p.types[static_cast<std::size_t>(t)].objects);
    if (domains.back()->empty()) return;
  }
  std::vector<std::size_t> at(types.size(), 0);
  std::vector<ObjectId> tuple(types.size());
  for (;;) {
    for (std::size_t i = 0; i < at.size(); ++i) tuple[i] = (*domains[i])[at[i]];
    if (!each(tuple)) return;
    std::size_t i = at.size();
    while (i > 0 && ++at[i - 1] == domains[i - 1]->size()) at[--i] = 0;
    if (i == 0) return;
  }
}

std::uint64_t tuple_count(const Problem& p, std::span<const TypeId> types) {
  std::uint64_t n = 1;
  for (TypeId t : types) {
    const std::uint64_t k = p.types[static_cast<std::size_t>(t)].objects.size();
    if (k == 0) return 0;
    n = n > std::numeric_limits<std::uint64_t>::max() / k ? std::numeric_limits<std::uint64_t>::max() : n * k;
  }
  return n;
}

bool tuples_fit(std::uint64_t count, const std::string& what, const SourceLoc& loc, const GroundingBudget& budget,
                Diagnostics& diags) {
  if (!budget.would_pass_limit(count)) return true;
  diags.error(loc, what + " has " +
                       (count == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64")
                                                                            : std::to_string(count)) +
                       " instances, one per tuple of its parameters' objects: more than the " +
                       std::to_string(kMaxGroundingSteps) + " steps a grounding may take (the limit)");
  return false;
}

namespace {

/// Phase 4: the clocks, the horizon, the success threshold and the agenda requirement.
void assemble_settings(const ProblemSpec& spec, Problem& p, Diagnostics& diags) {
  auto whole = [&](const std::optional<Number>& n, const char* what, Time def) -> Time {
    if (!n) return def;
    if (n->value < 0 || n->value != std::floor(n->value)) {
      diags.error(n->loc, std::string(what) + " must be a whole number of minutes >= 0, got " + format_number(n->value));
      return def;
    }
    // Beyond this a robot action's end would not be a Time (planner/types.h).
    if (n->value > static_cast<double>(kMaxMinutes)) {
      diags.error(n->loc, std::string(what) + " must be at most " + std::to_string(kMaxMinutes) + " minutes, got " +
                              format_number(n->value));
      return def;
    }
    return static_cast<Time>(n->value);
  };
  p.robot_time = whole(spec.robot_time, "robot-time", 0);
  p.human_time = whole(spec.human_time, "human-time", 0);
  if (!spec.horizon && p.longest_agenda_end_exact() > kMaxMinutes) {
    // The default horizon is the end of the longest agenda; past kMaxMinutes it is no horizon
    // the planner can keep exact clocks for.
    std::size_t longest = 0;
    for (std::size_t i = 1; i < p.agendas.size(); ++i)
      if (p.agendas[i].duration(p.human_actions) > p.agendas[longest].duration(p.human_actions)) longest = i;
    const SourceLoc& at = longest < spec.agendas.size() ? spec.agendas[longest].loc : spec.loc;
    diags.error(at, "agenda '" + p.agendas[longest].name + "' ends at minute " +
                        std::to_string(p.human_time + p.agendas[longest].duration(p.human_actions)) +
                        ", after the latest horizon (" + std::to_string(kMaxMinutes) +
                        "): give a 'horizon' or shorten its actions");
  }
  p.horizon = whole(spec.horizon, "horizon", p.longest_agenda_end());
  if (spec.success_threshold) {
    const double v = spec.success_threshold->value;
    if (v < 0 || v > 1) diags.error(spec.success_threshold->loc, "success-threshold must be in [0, 1], got " + format_number(v));
    p.success_threshold = v;
  }
  p.require_agendas = spec.require_agendas;
}

/// The action text without blanks, as grounded names are written: `vacuum-clean(v1, r1)` ->
/// `vacuum-clean(v1,r1)`.
std::string without_blanks(const std::string& text) {
  std::string out;
  for (const char c : text)
    if (c != ' ' && c != '\t') out += c;
  return out;
}

/// Phase 4, after the clocks: `robots-under-way` (D6) -> Problem::under_way, each entry checked
/// as Problem::under_way_error() checks it, and reported at its own place.
void assemble_under_way(const ProblemSpec& spec, Problem& p, Diagnostics& diags) {
  if (spec.robots_under_way.empty()) return;
  if (!p.several_robots()) {
    diags.error(spec.robots_under_way.front().loc,
                "'robots-under-way' needs two or more robots (objects of type 'robot'); this problem has " +
                    std::to_string(p.robots.size()) + " declared");
    return;
  }
  std::vector<std::string> names;
  for (const Action& a : p.robot_actions) names.push_back(a.name);
  for (const RobotUnderWaySpec& u : spec.robots_under_way) {
    const std::string wanted = without_blanks(u.action.text);
    const auto at = std::find(names.begin(), names.end(), wanted);
    if (at == names.end()) {
      std::string hint = did_you_mean(wanted, names);
      if (hint.empty() && !names.empty())
        hint = " (a grounded action: the schema's name and its objects, such as '" + names.front() + "')";
      diags.error(u.action.loc, "no robot action '" + u.action.text + "' in this problem" + hint);
      continue;
    }
    const auto index = static_cast<std::int32_t>(at - names.begin());
    const Action& a = p.robot_actions[static_cast<std::size_t>(index)];
    const auto start = static_cast<Time>(u.start.value);
    Time end = 0;
    if (u.end) {
      end = static_cast<Time>(u.end->value);
    } else if (a.durations.empty()) {
      end = static_cast<Time>(std::int64_t{start} + a.duration);  // both at most kMaxMinutes: fits
    } else {
      std::string points;
      for (const DurationPoint& d : a.durations) points += (points.empty() ? "" : ", ") + std::to_string(d.minutes);
      diags.error(u.loc, "robot action '" + a.name + "' lasts " + points +
                             " minutes: give the 'end' of the one under way (the robot knows what it drew)");
      continue;
    }
    p.under_way.push_back(RobotUnderWay{a.robot, index, start, end});
    // The entries before this one passed: what is wrong now is this entry's.
    if (const std::string wrong = p.under_way_error(); !wrong.empty()) {
      diags.error(u.loc, wrong);
      p.under_way.pop_back();
    }
  }
}

}  // namespace

std::unique_ptr<Problem> ground(const ProblemSpec& spec, Diagnostics& diags, const Termination& termination) {
  auto p = std::make_unique<Problem>();
  p->name = spec.name;
  GroundingBudget budget(termination, *p);
  try {
    SymbolTable symbols;
    declare_types(spec, *p, symbols, diags, budget);
    declare_functions(spec, *p, symbols, diags, budget);
    declare_definitions(spec, symbols, diags);

    Binder binder(*p, diags, symbols, &budget);
    ground_robot_actions(spec, symbols, binder, *p, diags, budget);
    HumanSchemas human = parse_human_schemas(spec, symbols, diags);
    ground_agendas(spec, symbols, human, binder, *p, diags, budget);

    budget.at("compiling the initial states", spec.loc);
    compile_initial_states(spec, symbols, binder, *p, diags);
    budget.at("compiling the goals", spec.loc);
    compile_goals(spec, binder, *p, diags);
    budget.at("compiling the constraints", spec.loc);
    p->constraint = compile_named_formulas(spec.constraints, p->constraints, FormulaRole::Constraint, binder, *p);
    budget.at("compiling the search control", spec.loc);
    p->control = compile_named_formulas(spec.search_control, p->search_control, FormulaRole::Control, binder, *p);
    budget.check();
  } catch (const GroundingStopped& stop) {
    diags.stopped({stop.reason, describe(stop.reason, termination), budget.what(), budget.where()});
    return nullptr;
  } catch (const GroundingTooLarge& e) {
    // Exact to the step, so the same file always stops at the same place.
    if (!e.reported)
      diags.error(budget.where(), "grounding takes more than " + std::to_string(kMaxGroundingSteps) +
                                    " steps (parameter tuples, state-variable slots and quantifier instances, the "
                                    "limit) by " + budget.what());
    return nullptr;
  } catch (const std::bad_alloc&) {
    // The estimate missed something; the memory ran out all the same.
    diags.stopped({StopReason::bytes, "the memory of the process", budget.what(), budget.where()});
    return nullptr;
  }

  assemble_settings(spec, *p, diags);
  if (diags.ok()) assemble_under_way(spec, *p, diags);
  if (!diags.ok()) return nullptr;
  return p;
}

}  // namespace cohabit::planner
