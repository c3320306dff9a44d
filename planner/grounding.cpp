// ground(): runs the phases of planner/grounding_phases.h in order around one SymbolTable, then
// assembles the Problem's settings. Also the few helpers every phase shares.
#include "planner/grounding.h"

#include <cmath>
#include <cstdio>

#include "planner/grounding_phases.h"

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

namespace {

/// Phase 4: the clocks, the horizon, the success threshold and the agenda requirement.
void assemble_settings(const ProblemSpec& spec, Problem& p, Diagnostics& diags) {
  auto whole = [&](const std::optional<Number>& n, const char* what, Time def) -> Time {
    if (!n) return def;
    if (n->value < 0 || n->value != std::floor(n->value) || n->value > 1e9) {
      diags.error(n->loc, std::string(what) + " must be a whole number of minutes >= 0, got " + format_number(n->value));
      return def;
    }
    return static_cast<Time>(n->value);
  };
  p.robot_time = whole(spec.robot_time, "robot-time", 0);
  p.human_time = whole(spec.human_time, "human-time", 0);
  p.horizon = whole(spec.horizon, "horizon", p.longest_agenda_end());
  if (spec.success_threshold) {
    const double v = spec.success_threshold->value;
    if (v < 0 || v > 1) diags.error(spec.success_threshold->loc, "success-threshold must be in [0, 1], got " + format_number(v));
    p.success_threshold = v;
  }
  p.require_agendas = spec.require_agendas;
}

}  // namespace

std::unique_ptr<Problem> ground(const ProblemSpec& spec, Diagnostics& diags) {
  auto p = std::make_unique<Problem>();
  p->name = spec.name;
  SymbolTable symbols;
  declare_types(spec, *p, symbols, diags);
  declare_functions(spec, *p, symbols, diags);
  declare_definitions(spec, symbols, diags);

  Binder binder(*p, diags, symbols);
  ground_robot_actions(spec, symbols, binder, *p, diags);
  HumanSchemas human = parse_human_schemas(spec, symbols, diags);
  ground_agendas(spec, symbols, human, binder, *p, diags);

  compile_initial_states(spec, symbols, binder, *p, diags);
  compile_goals(spec, binder, *p, diags);
  p->constraint = compile_named_formulas(spec.constraints, p->constraints, FormulaRole::Constraint, binder, *p);
  p->control = compile_named_formulas(spec.search_control, p->search_control, FormulaRole::Control, binder, *p);

  assemble_settings(spec, *p, diags);
  if (!diags.ok()) return nullptr;
  return p;
}

}  // namespace cohabit::planner
