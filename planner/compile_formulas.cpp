// Grounding phase 3: the formulas and values that are not part of an action: initial states,
// goals, interaction constraints and search control.
#include <algorithm>
#include <cmath>

#include "planner/grounding_phases.h"
#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

/// The values of one initial state as its assignments set them.
struct PartialState {
  std::vector<Value> values;
  std::vector<bool> set;
};

/// Whether `text` is a name that is nothing known, where an object of `type` is expected; then
/// it is reported as an unknown object (a better message than the Binder's unknown name).
bool report_unknown_object(const Text& text, TypeId type, const SymbolTable& symbols, const Problem& p,
                           Diagnostics& diags) {
  ParseResult pr = parse_expression(text.text);
  if (!pr.tree || pr.tree->kind != Syntax::Kind::Name || symbols.objects.count(pr.tree->text) ||
      symbols.functions.count(pr.tree->text) || symbols.definitions.count(pr.tree->text))
    return false;
  std::vector<std::string> cands;
  for (ObjectId o : p.types[static_cast<std::size_t>(type)].objects) cands.push_back(p.objects[static_cast<std::size_t>(o)]);
  diags.error(text.at(pr.tree->offset), "unknown object '" + pr.tree->text + "'" + did_you_mean(pr.tree->text, cands));
  return true;
}

/// `variable: value` of an initial state.
void assign_initial(const std::pair<Text, Text>& a, PartialState& state, const SymbolTable& symbols, Binder& binder,
                    const Problem& p, Diagnostics& diags) {
  auto target = binder.term(a.first, {});
  if (!target) return;
  if (p.pool.term(target->id).op != TermOp::Slot) {
    diags.error(a.first.loc, "expected a state variable with object arguments, got '" + a.first.text + "'");
    return;
  }
  const SlotId slot = p.pool.term(target->id).a;
  const Range& r = p.functions[static_cast<std::size_t>(p.slots[static_cast<std::size_t>(slot)].function)].range;
  if (r.kind == Range::Kind::Object && report_unknown_object(a.second, r.type, symbols, p, diags)) return;
  auto value = binder.term(a.second, {});
  if (!value) return;
  if (!p.pool.term_is_constant(value->id)) {
    diags.error(a.second.loc, "an initial value must be a constant, got '" + a.second.text + "'");
    return;
  }
  if (!binder.check_assignable(value->type, r, a.second, 0, "'" + p.slots[static_cast<std::size_t>(slot)].name + "'"))
    return;
  state.values[static_cast<std::size_t>(slot)] = p.pool.term(value->id).a;
  state.set[static_cast<std::size_t>(slot)] = true;
}

/// Variables no assignment set: objects need a value, integers start at 0 (clamped to their range).
void finish_state(PartialState& state, const SourceLoc& loc, const Problem& p, Diagnostics& diags) {
  for (std::size_t s = 0; s < p.slots.size(); ++s) {
    if (state.set[s]) continue;
    const Range& r = p.functions[static_cast<std::size_t>(p.slots[s].function)].range;
    if (r.kind == Range::Kind::Object) diags.error(loc, "no initial value for '" + p.slots[s].name + "'");
    else if (r.kind == Range::Kind::Int) state.values[s] = std::clamp<Value>(0, r.lo, r.hi);
  }
}

}  // namespace

void compile_initial_states(const ProblemSpec& spec, const SymbolTable& symbols, Binder& binder, Problem& p,
                            Diagnostics& diags) {
  PartialState base{std::vector<Value>(p.slots.size(), 0), std::vector<bool>(p.slots.size(), false)};
  for (const auto& a : spec.initial_state) assign_initial(a, base, symbols, binder, p, diags);
  if (spec.initial_states.empty()) {
    finish_state(base, spec.loc, p, diags);
    p.initial_states.push_back({1.0, base.values});
    return;
  }
  double sum = 0;
  for (const InitialStateSpec& is : spec.initial_states) {
    PartialState state = base;
    for (const auto& a : is.assignments) assign_initial(a, state, symbols, binder, p, diags);
    finish_state(state, is.loc, p, diags);
    if (is.probability.value < 0 || is.probability.value > 1)
      diags.error(is.probability.loc,
                  "an initial-state probability must be in [0, 1], got " + format_number(is.probability.value));
    sum += is.probability.value;
    p.initial_states.push_back({is.probability.value, std::move(state.values)});
  }
  if (std::fabs(sum - 1.0) > kSumTolerance)
    diags.error(spec.initial_states.front().probability.loc,
                "initial-state probabilities sum to " + format_number(sum) + ", not 1");
}

void compile_goals(const ProblemSpec& spec, Binder& binder, Problem& p, Diagnostics& diags) {
  double sum = 0;
  for (const NamedFormulaSpec& g : spec.goals) {
    Goal goal;
    goal.name = g.name.text;
    goal.text = g.formula.text;
    goal.weight = g.weight ? g.weight->value : 0.0;
    if (g.weight && (goal.weight < 0 || goal.weight > 1))
      diags.error(g.weight->loc, "a goal weight must be in [0, 1], got " + format_number(goal.weight));
    sum += goal.weight;
    if (auto f = binder.formula(g.formula, {}, FormulaRole::Goal)) goal.formula = *f;
    p.goals.push_back(std::move(goal));
  }
  if (!spec.goals.empty() && std::fabs(sum - 1.0) > kSumTolerance) {
    const NamedFormulaSpec& first = spec.goals.front();
    diags.error(first.weight ? first.weight->loc : first.loc, "goal weights sum to " + format_number(sum) + ", not 1");
  }
}

FormulaId compile_named_formulas(const std::vector<NamedFormulaSpec>& specs, std::vector<NamedFormula>& out,
                                 FormulaRole role, Binder& binder, Problem& p) {
  std::vector<FormulaId> all;
  for (const NamedFormulaSpec& c : specs) {
    NamedFormula nf;
    nf.name = c.name.text;
    nf.text = c.formula.text;
    if (auto f = binder.formula(c.formula, {}, role)) {
      // A state formula constrains every state (the paper's vacuum constraint has no `always`);
      // a temporal one says itself how it ranges over the timeline.
      nf.formula = p.pool.node(*f).temporal ? *f : p.pool.always(*f);
    }
    all.push_back(nf.formula);
    out.push_back(std::move(nf));
  }
  return p.pool.conj(all);
}

}  // namespace cohabit::planner
