// The Binder's terms, and the domains of quantified variables: what a name used as a value
// stands for, and which values a variable ranges over when no `in TYPE` says so.
#include <algorithm>
#include <functional>
#include <iterator>

#include "planner/binder.h"
#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

using K = Syntax::Kind;

}  // namespace

// --- Terms -------------------------------------------------------------------------------------

TypedTerm Binder::bind_term(const Syntax& s, Ctx& c) {
  FormulaPool& pool = p_.pool;
  switch (s.kind) {
    case K::Int: {
      TypedTerm t;
      t.id = pool.constant(static_cast<Value>(s.value));
      t.type.kind = TermType::Kind::Int;
      t.type.literal = true;
      t.type.lo = t.type.hi = static_cast<Value>(s.value);
      return t;
    }
    case K::Negate:
    case K::Add:
    case K::Sub: {
      std::vector<TypedTerm> parts;
      for (const auto& k : s.kids) {
        parts.push_back(bind_term(*k, c));
        if (parts.back().type.kind != TermType::Kind::Int)
          fail(c, k->offset, "arithmetic needs numbers, got " + type_text(parts.back().type));
      }
      TypedTerm t;
      t.type.kind = TermType::Kind::Int;
      if (s.kind == K::Negate) t.id = pool.sub(pool.constant(0), parts[0].id);
      else if (s.kind == K::Add) t.id = pool.add(parts[0].id, parts[1].id);
      else t.id = pool.sub(parts[0].id, parts[1].id);
      if (pool.term_is_constant(t.id)) t.type.lo = t.type.hi = pool.term(t.id).a, t.type.literal = true;
      return t;
    }
    case K::Name: return bind_name_term(s, c);
    case K::Call: return bind_call_term(s, c);
    default: fail(c, s.offset, "expected a term (a value), found a formula");
  }
}

TypedTerm Binder::bind_name_term(const Syntax& s, Ctx& c) {
  TypedTerm t;
  if (const Binding* b = lookup(c, s.text)) {
    t.id = p_.pool.constant(b->value);
    t.type = b->type;
    t.type.literal = false;
    if (t.type.kind == TermType::Kind::Object) t.type.object = b->value;
    return t;
  }
  if (auto o = symbols_.objects.find(s.text); o != symbols_.objects.end()) {
    t.id = p_.pool.constant(o->second);
    t.type.kind = TermType::Kind::Object;
    t.type.object = o->second;
    t.type.literal = true;
    return t;
  }
  if (auto f = symbols_.functions.find(s.text); f != symbols_.functions.end()) return bind_function(s, f->second, c);
  if (auto d = symbols_.definitions.find(s.text); d != symbols_.definitions.end() && d->second.params.empty()) {
    if (!d->second.tree) throw Fail{};
    if (++c.depth > 32) fail(c, s.offset, "definition '" + s.text + "' refers to itself");
    Ctx inner{&d->second.body, {}, c.role, c.depth};
    TypedTerm r = bind_term(*d->second.tree, inner);
    --c.depth;
    return r;
  }
  if (s.text == "time") {
    t.id = p_.pool.time();
    t.type.kind = TermType::Kind::Int;
    return t;
  }
  if (is_bool_word(s.text)) {
    t.id = p_.pool.constant(bool_word_value(s.text) ? 1 : 0);
    t.type.kind = TermType::Kind::Bool;
    t.type.literal = true;
    return t;
  }
  std::vector<std::string> cands = symbols_.value_names();
  for (const auto& b : c.env) cands.push_back(b.name);
  fail(c, s.offset, "unknown name '" + s.text + "'" + suggest(s.text, cands));
}

TypedTerm Binder::bind_call_term(const Syntax& s, Ctx& c) {
  if (auto f = symbols_.functions.find(s.text); f != symbols_.functions.end()) return bind_function(s, f->second, c);
  if (auto d = symbols_.definitions.find(s.text); d != symbols_.definitions.end()) {
    auto env = bind_definition_args(d->second, s, c);
    if (!d->second.tree) throw Fail{};
    if (++c.depth > 32) fail(c, s.offset, "definition '" + s.text + "' refers to itself");
    Ctx inner{&d->second.body, std::move(env), c.role, c.depth};
    TypedTerm r = bind_term(*d->second.tree, inner);
    --c.depth;
    return r;
  }
  if (symbols_.types.count(s.text)) fail(c, s.offset, "type test '" + s.text + "(...)' is a formula, not a value");
  fail(c, s.offset, "unknown function '" + s.text + "'" + suggest(s.text, symbols_.callable_names()));
}

TypedTerm Binder::bind_function(const Syntax& s, std::int32_t fn, Ctx& c) {
  const Function& f = p_.functions[fn];
  const std::size_t given = s.kind == K::Call ? s.kids.size() : 0;
  if (given != f.params.size())
    fail(c, s.offset, "wrong number of arguments: '" + f.name + "' takes " + std::to_string(f.params.size()) +
                          ", got " + std::to_string(given));
  std::vector<TermId> args;
  bool all_const = true;
  std::vector<Value> values;
  for (std::size_t i = 0; i < given; ++i) {
    TypedTerm a = bind_term(*s.kids[i], c);
    const Type& pt = p_.types[f.params[i]];
    if (a.type.kind != TermType::Kind::Object)
      fail(c, s.kids[i]->offset, "type mismatch: argument " + std::to_string(i + 1) + " of '" + f.name +
                                     "' must be a " + pt.name + ", got " + type_text(a.type));
    if (p_.pool.term_is_constant(a.id)) {
      const Value v = p_.pool.term(a.id).a;
      if (pt.index[v] < 0) {
        if (a.type.literal)
          fail(c, s.kids[i]->offset, "type mismatch: argument " + std::to_string(i + 1) + " of '" + f.name +
                                         "' must be a " + pt.name + ", '" + p_.objects[v] + "' is not");
        // A quantified variable ranging over a wider type: reads as 0 like any out-of-type access.
        all_const = false;
      }
      values.push_back(v);
    } else {
      all_const = false;
    }
    args.push_back(a.id);
  }
  TypedTerm t;
  t.type = type_of_range(f.range);
  if (all_const) {
    t.id = p_.pool.slot(p_.slot_of(fn, values));
  } else {
    t.id = p_.pool.dyn_slot(fn, args);
  }
  return t;
}

// --- Quantifier domains ------------------------------------------------------------------------

std::vector<Binding> Binder::domain_of(const std::string& var, std::size_t var_offset, const std::string& type_name,
                                       std::size_t type_offset, const Syntax& body, Ctx& c) {
  std::vector<Binding> out;
  if (!type_name.empty()) {
    if (type_name == "bool") {
      for (Value v : {0, 1}) out.push_back({var, TermType::of(TermType::Kind::Bool), v});
      return out;
    }
    auto ty = symbols_.types.find(type_name);
    if (ty == symbols_.types.end()) {
      fail(c, type_offset, "unknown type '" + type_name + "'" + suggest(type_name, symbols_.type_names()));
    }
    for (ObjectId o : p_.types[ty->second].objects) {
      Binding b{var, {}, o};
      b.type.kind = TermType::Kind::Object;
      b.type.type = ty->second;
      out.push_back(b);
    }
    return out;
  }
  std::optional<TermType> acc;
  std::set<ObjectId> objs;
  bool objs_set = false;
  infer(var, body, c, acc, &objs, objs_set);
  if (!acc)
    fail(c, var_offset, "cannot infer what '" + var + "' ranges over; write 'in TYPE' after it");
  switch (acc->kind) {
    case TermType::Kind::Object: {
      // Every value has the type of the whole domain (the declared type with exactly these
      // objects, or -1 when there is none), not the type of the value itself: otherwise a
      // comparison with the variable would narrow another variable's domain, or reject an object
      // of the domain, depending on which value is being expanded.
      TypeId domain = -1;
      for (std::size_t t = 0; t < p_.types.size() && domain < 0; ++t) {
        const auto& o = p_.types[t].objects;
        if (std::equal(o.begin(), o.end(), objs.begin(), objs.end())) domain = static_cast<TypeId>(t);
      }
      for (ObjectId o : objs) {
        Binding b{var, {}, o};
        b.type.kind = TermType::Kind::Object;
        b.type.type = domain;
        out.push_back(b);
      }
      break;
    }
    case TermType::Kind::Bool:
      for (Value v : {0, 1}) out.push_back({var, TermType::of(TermType::Kind::Bool), v});
      break;
    case TermType::Kind::Int:
      if (!acc->lo || !acc->hi)
        fail(c, var_offset, "cannot infer a finite range for '" + var +
                                "': compare it with a state variable of bounded integer range");
      for (Value v = *acc->lo; v <= *acc->hi; ++v) {
        Binding b{var, {}, v};
        b.type.kind = TermType::Kind::Int;
        out.push_back(b);
      }
      break;
  }
  return out;
}

std::optional<TermType> Binder::static_type(const Syntax& s, const Ctx& c) {
  if (s.kind == K::Int) {
    TermType t;
    t.kind = TermType::Kind::Int;
    return t;
  }
  if (s.kind == K::Name || s.kind == K::Call) {
    if (const Binding* b = lookup(c, s.text)) return b->type;
    if (auto f = symbols_.functions.find(s.text); f != symbols_.functions.end()) return type_of_range(p_.functions[f->second].range);
    if (s.kind == K::Name && s.text == "time") return TermType::of(TermType::Kind::Int);
  }
  if (s.kind == K::Add || s.kind == K::Sub || s.kind == K::Negate) return TermType::of(TermType::Kind::Int);
  return std::nullopt;
}

void Binder::infer(const std::string& var, const Syntax& s, const Ctx& c, std::optional<TermType>& acc,
                   std::set<ObjectId>* objs, bool& objs_set) {
  auto constrain = [&](const TermType& t) {
    if (!acc) {
      acc = t;
      acc->lo.reset();
      acc->hi.reset();
    } else if (acc->kind != t.kind) {
      return;  // conflicting uses are reported when the instances are bound
    }
    if (t.kind == TermType::Kind::Object && t.type >= 0) {
      std::set<ObjectId> these(p_.types[t.type].objects.begin(), p_.types[t.type].objects.end());
      if (!objs_set) {
        *objs = these;
        objs_set = true;
      } else {
        std::set<ObjectId> both;
        std::set_intersection(objs->begin(), objs->end(), these.begin(), these.end(),
                              std::inserter(both, both.begin()));
        *objs = both;
      }
    }
    if (t.kind == TermType::Kind::Int && t.lo && t.hi) {
      acc->lo = acc->lo ? std::max(*acc->lo, *t.lo) : *t.lo;
      acc->hi = acc->hi ? std::min(*acc->hi, *t.hi) : *t.hi;
    }
  };
  auto is_var = [&](const Syntax& k) { return k.kind == K::Name && k.text == var; };
  // A nested quantifier over the same name hides it.
  if ((s.kind == K::Forall || s.kind == K::Exists) &&
      std::find(s.vars.begin(), s.vars.end(), var) != s.vars.end())
    return;
  if (s.kind == K::Call) {
    if (auto f = symbols_.functions.find(s.text); f != symbols_.functions.end()) {
      const Function& fn = p_.functions[f->second];
      for (std::size_t i = 0; i < s.kids.size() && i < fn.params.size(); ++i) {
        if (is_var(*s.kids[i])) {
          TermType t;
          t.kind = TermType::Kind::Object;
          t.type = fn.params[i];
          constrain(t);
        }
      }
    } else if (auto d = symbols_.definitions.find(s.text); d != symbols_.definitions.end()) {
      for (std::size_t i = 0; i < s.kids.size() && i < d->second.param_types.size(); ++i) {
        if (is_var(*s.kids[i])) {
          TermType t;
          t.kind = TermType::Kind::Object;
          t.type = d->second.param_types[i];
          constrain(t);
        }
      }
    }
  }
  if (is_cmp(s.kind)) {
    for (int side = 0; side < 2; ++side) {
      if (is_var(*s.kids[side])) {
        if (auto t = static_type(*s.kids[1 - side], c)) constrain(*t);
      }
    }
  }
  for (const auto& k : s.kids) infer(var, *k, c, acc, objs, objs_set);
  if (acc && acc->kind == TermType::Kind::Object && !objs_set) acc.reset();
}

void Binder::free_names(const Syntax& s, std::vector<std::string>& bound,
                        std::vector<std::pair<std::string, std::size_t>>& out, const Ctx& c) {
  if (s.kind == K::Forall || s.kind == K::Exists) {
    const std::size_t n = bound.size();
    bound.insert(bound.end(), s.vars.begin(), s.vars.end());
    free_names(*s.kids[0], bound, out, c);
    bound.resize(n);
    return;
  }
  if (s.kind == K::Name) {
    const std::string& n = s.text;
    const bool known = std::find(bound.begin(), bound.end(), n) != bound.end() || symbols_.objects.count(n) ||
                       symbols_.functions.count(n) || symbols_.definitions.count(n) || n == "time" || is_bool_word(n);
    if (!known && std::none_of(out.begin(), out.end(), [&](const auto& p) { return p.first == n; }))
      out.emplace_back(n, s.offset);
    return;
  }
  for (const auto& k : s.kids) free_names(*k, bound, out, c);
}

}  // namespace cohabit::planner
