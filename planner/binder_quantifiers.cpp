// The Binder's quantifiers: which values a variable ranges over when no `in TYPE` says so, the
// names a formula leaves free, and the expansion of quantifiers and free variables into
// conjunctions and disjunctions.
#include <algorithm>
#include <iterator>

#include "planner/binder.h"
#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

using K = Syntax::Kind;

}  // namespace

FormulaId Binder::bind_quant(const Syntax& s, Ctx& c) {
  // A variable the body never names changes nothing in it: quantifying over it gives the body
  // itself (or, over no values at all, true for forall and false for exists), so it is not
  // expanded. Nested quantifiers over unused variables then cost their depth, not the product of
  // their domains; the result is the same formula (conjunctions drop repeated parts).
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < s.vars.size(); ++i) {
    if (occurs_free(s.vars[i], *s.kids[0])) {
      used.push_back(i);
    } else if (domain_of(s.vars[i], s.var_offsets[i], s.type_name, s.type_offset, *s.kids[0], c).empty()) {
      return s.kind == K::Forall ? FormulaPool::kTrue : FormulaPool::kFalse;
    }
  }
  std::vector<FormulaId> parts;
  for_each_binding(
      used.size(),
      [&](std::size_t k) {
        const std::size_t i = used[k];
        return domain_of(s.vars[i], s.var_offsets[i], s.type_name, s.type_offset, *s.kids[0], c);
      },
      c, s.offset, node_count(*s.kids[0]), [&] { parts.push_back(sub_formula(*s.kids[0], c)); });
  return s.kind == K::Forall ? p_.pool.conj(parts) : p_.pool.disj(parts);
}

std::uint64_t Binder::node_count(const Syntax& tree) {
  std::uint64_t n = 0;
  std::vector<const Syntax*> todo{&tree};
  while (!todo.empty()) {
    const Syntax& s = *todo.back();
    todo.pop_back();
    ++n;
    for (const auto& k : s.kids) todo.push_back(k.get());
  }
  return n;
}

bool Binder::occurs_free(const std::string& var, const Syntax& body) {
  std::vector<const Syntax*> todo{&body};
  while (!todo.empty()) {
    const Syntax& s = *todo.back();
    todo.pop_back();
    if ((s.kind == K::Forall || s.kind == K::Exists) && std::find(s.vars.begin(), s.vars.end(), var) != s.vars.end())
      continue;  // bound again here: what is below names the inner variable
    if ((s.kind == K::Name || s.kind == K::Call) && s.text == var) return true;
    for (const auto& k : s.kids) todo.push_back(k.get());
  }
  return false;
}

void Binder::for_each_binding(std::size_t n, const std::function<std::vector<Binding>(std::size_t)>& domain, Ctx& c,
                              std::size_t offset, std::uint64_t steps, const std::function<void()>& body) {
  if (n == 0) {
    body();
    return;
  }
  // An odometer: position i holds its next value at[i]; variable i's domain is computed afresh
  // each time position i is entered, with the variables before it bound.
  std::vector<std::vector<Binding>> doms(n);
  std::vector<std::size_t> at(n, 0);
  std::size_t i = 0;
  doms[0] = domain(0);
  for (;;) {
    if (at[i] == doms[i].size()) {
      if (i == 0) return;
      --i;
      c.env.pop_back();
      ++at[i];
      continue;
    }
    c.env.push_back(doms[i][at[i]]);
    if (i + 1 == n) {
      // Each instance costs the size of its body: a product of domains ends at the grounding
      // limit, not never, and soon however large the body.
      if (budget_ != nullptr) {
        if (budget_->would_pass_limit(steps)) {
          diags_.error(c.text->at(offset), "grounding takes more than " + std::to_string(kMaxGroundingSteps) +
                                               " steps (parameter tuples, state-variable slots and quantifier "
                                               "instances, the limit) with the instances of this quantifier");
          throw GroundingTooLarge{true};  // grounding ends here: every later step would pass it too
        }
        budget_->step(steps);
      }
      body();
      c.env.pop_back();
      ++at[i];
      continue;
    }
    ++i;
    doms[i] = domain(i);
    at[i] = 0;
  }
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
    case TermType::Kind::Int: {
      if (!acc->lo || !acc->hi)
        fail(c, var_offset, "cannot infer a finite range for '" + var +
                                "': compare it with a state variable of bounded integer range");
      // Up to two billion values: refused before they are made when they cannot all be expanded.
      const auto count = static_cast<std::uint64_t>(std::int64_t{*acc->hi} - *acc->lo + 1);
      if (budget_ != nullptr) {
        if (budget_->would_pass_limit(count))
          fail(c, var_offset, "'" + var + "' ranges over " + std::to_string(count) + " values (" +
                                  std::to_string(*acc->lo) + ".." + std::to_string(*acc->hi) + "), more than the " +
                                  std::to_string(kMaxGroundingSteps) + " steps a grounding may take (the limit)");
        budget_->hold(count * sizeof(Binding));
        budget_->release(count * sizeof(Binding));
      }
      out.reserve(count);
      for (Value v = *acc->lo; v <= *acc->hi; ++v) {
        Binding b{var, {}, v};
        b.type.kind = TermType::Kind::Int;
        out.push_back(b);
        if (v == *acc->hi) break;  // hi may be the largest Value
      }
      break;
    }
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
  if (s.kind == K::Sum || s.kind == K::Negate) return TermType::of(TermType::Kind::Int);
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
