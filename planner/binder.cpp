#include "planner/binder.h"

#include <algorithm>
#include <functional>
#include <iterator>

#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

using K = Syntax::Kind;

CmpOp cmp_of(K k) {
  switch (k) {
    case K::Eq: return CmpOp::Eq;
    case K::Ne: return CmpOp::Ne;
    case K::Lt: return CmpOp::Lt;
    case K::Le: return CmpOp::Le;
    case K::Gt: return CmpOp::Gt;
    default: return CmpOp::Ge;
  }
}

}  // namespace

Binder::Binder(Problem& problem, Diagnostics& diags, const SymbolTable& symbols, GroundingBudget* budget)
    : p_(problem), diags_(diags), symbols_(symbols), budget_(budget) {}

std::string Binder::suggest(const std::string& name, const std::vector<std::string>& candidates) {
  return did_you_mean(name, candidates);
}

void Binder::fail(const Ctx& c, std::size_t offset, const std::string& message) {
  diags_.error(c.text->at(offset), message);
  throw Fail{};
}

std::string Binder::type_text(const TermType& t) const {
  switch (t.kind) {
    case TermType::Kind::Bool: return "a boolean";
    case TermType::Kind::Int: return "a number";
    case TermType::Kind::Object:
      if (t.type >= 0) return "a " + p_.types[t.type].name;
      if (t.object >= 0) return "a " + p_.types[p_.object_type[t.object]].name;
      return "an object";
  }
  return "?";
}

TermType Binder::type_of_range(const Range& r) const {
  TermType t;
  switch (r.kind) {
    case Range::Kind::Object:
      t.kind = TermType::Kind::Object;
      t.type = r.type;
      break;
    case Range::Kind::Bool: t.kind = TermType::Kind::Bool; break;
    case Range::Kind::Int:
      t.kind = TermType::Kind::Int;
      t.lo = r.lo;
      t.hi = r.hi;
      break;
  }
  return t;
}

const Binding* Binder::lookup(const Ctx& c, const std::string& name) const {
  for (auto it = c.env.rbegin(); it != c.env.rend(); ++it)
    if (it->name == name) return &*it;
  return nullptr;
}

// --- Entry points ------------------------------------------------------------------------------

std::optional<FormulaId> Binder::formula(const Text& text, std::vector<Binding> env, FormulaRole role) {
  ParseResult r = parse_expression(text.text);
  if (r.error) {
    diags_.error(text.at(r.error->offset), "syntax error: " + r.error->message);
    return std::nullopt;
  }
  return formula(*r.tree, text, std::move(env), role);
}

std::optional<TypedTerm> Binder::term(const Text& text, std::vector<Binding> env) {
  ParseResult r = parse_expression(text.text);
  if (r.error) {
    diags_.error(text.at(r.error->offset), "syntax error: " + r.error->message);
    return std::nullopt;
  }
  return term(*r.tree, text, std::move(env));
}

std::optional<FormulaId> Binder::formula(const Syntax& tree, const Text& text, std::vector<Binding> env,
                                         FormulaRole role) {
  Ctx c{&text, std::move(env), role, {}, 0};
  try {
    std::vector<std::string> bound;
    for (const auto& b : c.env) bound.push_back(b.name);
    std::vector<std::pair<std::string, std::size_t>> free;
    free_names(tree, bound, free, c);
    if (free.empty()) return bind_formula(tree, c);
    if (role != FormulaRole::Constraint && role != FormulaRole::Control) {
      std::vector<std::string> cands = symbols_.value_names();
      for (const auto& b : c.env) cands.push_back(b.name);
      std::string hint = suggest(free[0].first, cands);
      if (hint.empty())
        hint = role == FormulaRole::Precondition
                   ? " (not a parameter of the action, an object, a state variable or a definition)"
                   : " (not an object, a state variable or a definition; quantify a variable with 'forall " +
                         free[0].first + ":' or 'exists " + free[0].first + ":')";
      fail(c, free[0].second, "unknown name '" + free[0].first + "'" + hint);
    }
    // Free variables of constraints and search control are universally quantified outermost
    // (the paper's search-control rule uses `d` so).
    for (const auto& [name, offset] : free) {
      // A free name whose uses say nothing about its values is most likely a misspelt name, not a
      // variable: say so rather than asking for an `in TYPE` there is no quantifier to put on.
      std::optional<TermType> acc;
      std::set<ObjectId> objs;
      bool objs_set = false;
      infer(name, tree, c, acc, &objs, objs_set);
      std::vector<std::string> cands = symbols_.value_names();
      std::string hint = suggest(name, cands);
      // A free name that is one or two letters away from a declared name is a typo, not a
      // variable (`robot-in != dokc` would otherwise mean "for every location").
      if (acc) {
        const std::string typo = likely_typo_of(name, cands);
        if (!typo.empty()) fail(c, offset, "unknown name '" + name + "' (did you mean '" + typo + "'?)");
      }
      if (acc) continue;
      if (hint.empty())
        hint = " (as a free variable, its range cannot be inferred: compare it with a state variable, or "
               "quantify it with 'forall " + name + " in TYPE:')";
      fail(c, offset, "unknown name '" + name + "'" + hint);
    }
    std::vector<FormulaId> parts;
    for_each_binding(
        free.size(), [&](std::size_t i) { return domain_of(free[i].first, free[i].second, "", 0, tree, c); }, c,
        free[0].second, node_count(tree), [&] { parts.push_back(bind_formula(tree, c)); });
    return p_.pool.conj(parts);
  } catch (const Fail&) {
    return std::nullopt;
  }
}

std::optional<TypedTerm> Binder::term(const Syntax& tree, const Text& text, std::vector<Binding> env) {
  Ctx c{&text, std::move(env), FormulaRole::Condition, {}, 0};
  try {
    return bind_term(tree, c);
  } catch (const Fail&) {
    return std::nullopt;
  }
}

std::optional<TypedTerm> Binder::target(const Syntax& tree, const Text& text, std::vector<Binding> env) {
  Ctx c{&text, std::move(env), FormulaRole::Condition, {}, 0};
  try {
    const std::string& name = tree.text;
    auto fit = symbols_.functions.find(name);
    if ((tree.kind != K::Name && tree.kind != K::Call) || fit == symbols_.functions.end() || lookup(c, name)) {
      fail(c, tree.offset, "expected a state variable to assign to, found '" + name + "'" +
                               suggest(name, symbols_.function_names()));
    }
    return bind_function(tree, fit->second, c);
  } catch (const Fail&) {
    return std::nullopt;
  }
}

bool Binder::check_assignable(const TermType& v, const Range& range, const Text& text, std::size_t offset,
                              const std::string& what) {
  const TermType want = type_of_range(range);
  bool ok = v.kind == want.kind;
  if (ok && v.kind == TermType::Kind::Object) {
    const Type& target = p_.types[range.type];
    if (v.object >= 0) {
      ok = target.index[v.object] >= 0;
    } else if (v.type >= 0) {
      for (ObjectId o : p_.types[v.type].objects) ok = ok && target.index[o] >= 0;
    }
  }
  if (ok && v.kind == TermType::Kind::Int && v.literal && v.lo) ok = range.contains(*v.lo, p_.types);
  if (!ok) {
    // Name a literal value itself: `got 5`, `got 'dock' (a location)`.
    std::string got = type_text(v);
    if (v.literal && v.kind == TermType::Kind::Int && v.lo && v.hi && *v.lo == *v.hi) got = std::to_string(*v.lo);
    if (v.literal && v.kind == TermType::Kind::Object && v.object >= 0)
      got = "'" + p_.objects[v.object] + "' (" + type_text(v) + ")";
    diags_.error(text.at(offset), "type mismatch: " + what + " takes " + type_text(want) +
                                      (range.kind == Range::Kind::Int
                                           ? " in " + std::to_string(range.lo) + ".." + std::to_string(range.hi)
                                           : "") +
                                      ", got " + got);
  }
  return ok;
}

// --- Formulas ----------------------------------------------------------------------------------

FormulaId Binder::bind_formula(const Syntax& s, Ctx& c) {
  FormulaPool& pool = p_.pool;
  switch (s.kind) {
    case K::And:
    case K::Or: {
      std::vector<FormulaId> parts;
      for (const auto& k : s.kids) parts.push_back(sub_formula(*k, c));
      return s.kind == K::And ? pool.conj(parts) : pool.disj(parts);
    }
    case K::Implies: {
      // a implies (b implies c) is (not a) or (not b) or c: one disjunction however long the chain.
      std::vector<FormulaId> parts;
      for (std::size_t i = 0; i < s.kids.size(); ++i) {
        const FormulaId f = sub_formula(*s.kids[i], c);
        parts.push_back(i + 1 < s.kids.size() ? pool.negate(f) : f);
      }
      return pool.disj(parts);
    }
    case K::Not: return pool.negate(sub_formula(*s.kids[0], c));
    case K::Always:
    case K::Eventually:
    case K::Next:
    case K::Until:
    case K::Release: {
      if (c.role == FormulaRole::Precondition || c.role == FormulaRole::Goal || c.role == FormulaRole::Condition) {
        fail_with(c, s.offset, [&] {
          const char* word = s.kind == K::Always ? "always" : s.kind == K::Eventually ? "eventually"
                           : s.kind == K::Next ? "next" : s.kind == K::Until ? "until" : "release";
          const char* where = c.role == FormulaRole::Precondition ? "in a precondition"
                            : c.role == FormulaRole::Goal         ? "in a goal"
                                                                  : "in a condition";
          return std::string("temporal operator '") + word + "' is not allowed " + where +
                 ": preconditions, goals and conditions are state formulas (temporal "
                 "requirements belong in constraints or search control)";
        });
      }
      const FormulaId a = sub_formula(*s.kids[0], c);
      switch (s.kind) {
        case K::Always: return pool.always(a);
        case K::Eventually: return pool.eventually(a);
        case K::Next: return pool.next(a);
        case K::Until: return pool.until(a, sub_formula(*s.kids[1], c));
        default: return pool.release(a, sub_formula(*s.kids[1], c));
      }
    }
    case K::Forall:
    case K::Exists: return bind_quant(s, c);
    case K::Name: return bind_name_formula(s, c);
    case K::Call: return bind_call_formula(s, c);
    default:
      if (is_cmp(s.kind)) return bind_compare(s, c);
      fail_with(c, s.offset, [] { return std::string("expected a formula, found a term"); });
  }
}

FormulaId Binder::bind_compare(const Syntax& s, Ctx& c) {
  TypedTerm l = sub_term(*s.kids[0], c);
  TypedTerm r = sub_term(*s.kids[1], c);
  const CmpOp op = cmp_of(s.kind);
  const bool ordering = op != CmpOp::Eq && op != CmpOp::Ne;
  auto mismatch = [&]() {
    fail(c, s.kids[1]->offset, "type mismatch: cannot compare " + type_text(l.type) + " with " + type_text(r.type));
  };
  if (l.type.kind != r.type.kind) mismatch();
  if (ordering && l.type.kind != TermType::Kind::Int)
    fail(c, s.offset, "'" + std::string(op == CmpOp::Lt ? "<" : op == CmpOp::Le ? "<=" : op == CmpOp::Gt ? ">" : ">=") +
                          "' compares numbers, got " + type_text(l.type));
  if (l.type.kind == TermType::Kind::Object) {
    // A literal object that can never be a value of the other side is a mistake in the text.
    auto check = [&](const TypedTerm& lit, const TypedTerm& other, std::size_t off) {
      if (!lit.type.literal || lit.type.object < 0 || other.type.type < 0) return;
      if (p_.types[other.type.type].index[lit.type.object] < 0)
        fail(c, off, "type mismatch: '" + p_.objects[lit.type.object] + "' is not " + type_text(other.type));
    };
    check(r, l, s.kids[1]->offset);
    check(l, r, s.kids[0]->offset);
  }
  return p_.pool.cmp(op, l.id, r.id);
}

FormulaId Binder::bind_name_formula(const Syntax& s, Ctx& c) {
  if (s.text == "true" && !lookup(c, s.text)) return FormulaPool::kTrue;
  if (s.text == "false" && !lookup(c, s.text)) return FormulaPool::kFalse;
  if (!lookup(c, s.text)) {
    auto d = symbols_.definitions.find(s.text);
    if (d != symbols_.definitions.end() && d->second.params.empty()) {
      Ctx inner = expansion(d->second, s, {}, c);
      return bind_formula(*d->second.tree, inner);
    }
  }
  TypedTerm t = bind_term(s, c);
  if (t.type.kind != TermType::Kind::Bool)
    fail_with(c, s.offset, [&] { return "expected a formula, but '" + s.text + "' is " + type_text(t.type); });
  return p_.pool.cmp(CmpOp::Eq, t.id, p_.pool.constant(1));
}

FormulaId Binder::bind_call_formula(const Syntax& s, Ctx& c) {
  auto ty = symbols_.types.find(s.text);
  if (ty != symbols_.types.end() && symbols_.functions.find(s.text) == symbols_.functions.end()) {
    if (s.kids.size() != 1)
      fail_with(c, s.offset, [&] {
        return "type test '" + s.text + "' takes 1 argument, got " + std::to_string(s.kids.size());
      });
    TypedTerm arg = sub_term(*s.kids[0], c);
    if (arg.type.kind != TermType::Kind::Object)
      fail_with(c, s.kids[0]->offset,
                [&] { return "type test '" + s.text + "' needs an object, got " + type_text(arg.type); });
    const Type& type = p_.types[ty->second];
    if (p_.pool.term_is_constant(arg.id)) {
      const Value v = p_.pool.term(arg.id).a;
      return type.index[v] >= 0 ? FormulaPool::kTrue : FormulaPool::kFalse;
    }
    std::vector<FormulaId> parts;
    for (ObjectId o : type.objects) parts.push_back(p_.pool.cmp(CmpOp::Eq, arg.id, p_.pool.constant(o)));
    return p_.pool.disj(parts);
  }
  auto d = symbols_.definitions.find(s.text);
  if (d != symbols_.definitions.end() && symbols_.functions.find(s.text) == symbols_.functions.end()) {
    Ctx inner = expansion(d->second, s, bind_definition_args(d->second, s, c), c);
    return bind_formula(*d->second.tree, inner);
  }
  TypedTerm t = bind_term(s, c);
  if (t.type.kind != TermType::Kind::Bool)
    fail_with(c, s.offset, [&] { return "expected a formula, but '" + s.text + "(...)' is " + type_text(t.type); });
  return p_.pool.cmp(CmpOp::Eq, t.id, p_.pool.constant(1));
}

std::vector<Binding> Binder::bind_definition_args(const Definition& d, const Syntax& s, Ctx& c) {
  if (s.kids.size() != d.params.size())
    fail_with(c, s.offset, [&] {
      return "'" + d.name + "' takes " + std::to_string(d.params.size()) + " argument" +
             (d.params.size() == 1 ? "" : "s") + ", got " + std::to_string(s.kids.size());
    });
  std::vector<Binding> env;
  for (std::size_t i = 0; i < s.kids.size(); ++i) {
    TypedTerm a = sub_term(*s.kids[i], c);
    if (!p_.pool.term_is_constant(a.id) || a.type.kind != TermType::Kind::Object)
      fail_with(c, s.kids[i]->offset, [&] {
        return "argument " + std::to_string(i + 1) + " of '" + d.name + "' must be an object or a quantified variable";
      });
    const Value v = p_.pool.term(a.id).a;
    if (p_.types[d.param_types[i]].index[v] < 0)
      fail_with(c, s.kids[i]->offset, [&] {
        return "type mismatch: argument " + std::to_string(i + 1) + " of '" + d.name + "' must be a " +
               p_.types[d.param_types[i]].name + ", '" + p_.objects[v] + "' is not";
      });
    Binding b;
    b.name = d.params[i];
    b.type.kind = TermType::Kind::Object;
    b.type.type = d.param_types[i];
    b.value = v;
    env.push_back(b);
  }
  return env;
}

Binder::Ctx Binder::expansion(const Definition& d, const Syntax& use, std::vector<Binding> env, const Ctx& c) {
  if (!d.tree) throw Fail{};  // its syntax error is already reported
  if (std::find(c.expanding.begin(), c.expanding.end(), &d) != c.expanding.end()) {
    std::string cycle;
    for (auto it = std::find(c.expanding.begin(), c.expanding.end(), &d); it != c.expanding.end(); ++it)
      cycle += (*it)->name + " -> ";
    fail(c, use.offset, "definition '" + d.name + "' refers to itself (" + cycle + d.name + ")");
  }
  // The use is one level and the body takes its place below it, so a chain of definitions is as
  // deep as the formula it spells out (and cannot take the binder deeper than kMaxNesting).
  if (c.level + 1 + d.tree->height > kMaxNesting)
    fail(c, use.offset, "formula nested deeper than " + std::to_string(kMaxNesting) +
                            " levels (the limit) once definition '" + d.name + "' is expanded");
  Ctx inner{&d.body, std::move(env), c.role, c.expanding, c.level + 1};
  inner.expanding.push_back(&d);
  return inner;
}

FormulaId Binder::sub_formula(const Syntax& kid, Ctx& c) {
  // No guard needed on the way out: a Fail abandons the whole context.
  ++c.level;
  const FormulaId f = bind_formula(kid, c);
  --c.level;
  return f;
}

TypedTerm Binder::sub_term(const Syntax& kid, Ctx& c) {
  ++c.level;
  TypedTerm t = bind_term(kid, c);
  --c.level;
  return t;
}

}  // namespace cohabit::planner
