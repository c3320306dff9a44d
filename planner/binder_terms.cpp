// The Binder's terms: what a name used as a value stands for, state variables and definitions
// called with arguments, and arithmetic, checked for overflow when it is grounded.
#include <string>
#include <vector>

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
    case K::Sum: return bind_sum(s, c);
    case K::Name: return bind_name_term(s, c);
    case K::Call: return bind_call_term(s, c);
    default: fail_with(c, s.offset, [] { return std::string("expected a term (a value), found a formula"); });
  }
}

namespace {

/// The values an integer term can take: exactly its value when it is constant, else its known
/// range, else (never, for terms the binder makes) all of Value.
struct Interval {
  std::int64_t lo = kMinValue;
  std::int64_t hi = kMaxValue;
};

Interval interval_of(const TypedTerm& t, const FormulaPool& pool) {
  if (pool.term_is_constant(t.id)) return {pool.term(t.id).a, pool.term(t.id).a};
  Interval i;
  if (t.type.lo) i.lo = *t.type.lo;
  if (t.type.hi) i.hi = *t.type.hi;
  return i;
}

}  // namespace

TypedTerm Binder::bind_sum(const Syntax& s, Ctx& c) {
  auto operand = [&](const Syntax& k) {
    TypedTerm t = sub_term(k, c);
    if (t.type.kind != TermType::Kind::Int)
      fail_with(c, k.offset, [&] { return "arithmetic needs numbers, got " + type_text(t.type); });
    return t;
  };
  if (s.kind == K::Negate) {
    TypedTerm zero;
    zero.id = p_.pool.constant(0);
    return sum_step(zero, operand(*s.kids[0]), true, s.offset, "the negation", c);
  }
  TypedTerm acc = operand(*s.kids[0]);
  for (std::size_t i = 1; i < s.kids.size(); ++i)
    acc = sum_step(acc, operand(*s.kids[i]), s.minus[i], s.kids[i]->offset, "the sum up to here", c);
  return acc;
}

TypedTerm Binder::sum_step(const TypedTerm& acc, const TypedTerm& k, bool minus, std::size_t offset, const char* what,
                           const Ctx& c) {
  // Every partial result is checked before it is built, so no term of the pool can take a value
  // outside Value (its operands' ranges are known: literals, declared ranges, time's range); the
  // evaluator then computes exactly, and constant folding cannot wrap.
  FormulaPool& pool = p_.pool;
  const Interval a = interval_of(acc, pool), b = interval_of(k, pool);
  const Interval r = minus ? Interval{a.lo - b.hi, a.hi - b.lo} : Interval{a.lo + b.lo, a.hi + b.hi};
  if (r.lo < kMinValue || r.hi > kMaxValue) {
    fail_with(c, offset, [&] {
      const bool exact = r.lo == r.hi;
      return std::string("integer overflow: ") + what + (exact ? " is " : " can reach ") +
             std::to_string(r.hi > kMaxValue ? r.hi : r.lo) + (exact ? "" : " (from the ranges of what it reads)") +
             ", outside " + std::to_string(kMinValue) + ".." + std::to_string(kMaxValue) + ", the planner's integers";
    });
  }
  TypedTerm t;
  t.id = minus ? pool.sub(acc.id, k.id) : pool.add(acc.id, k.id);
  t.type.kind = TermType::Kind::Int;
  t.type.lo = static_cast<Value>(r.lo);
  t.type.hi = static_cast<Value>(r.hi);
  t.type.literal = pool.term_is_constant(t.id);
  return t;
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
    Ctx inner = expansion(d->second, s, {}, c);
    return bind_term(*d->second.tree, inner);
  }
  if (s.text == "time") {
    t.id = p_.pool.time();
    t.type.kind = TermType::Kind::Int;
    t.type.lo = static_cast<Value>(kMinTimeValue);
    t.type.hi = static_cast<Value>(kMaxTimeValue);
    return t;
  }
  if (is_bool_word(s.text)) {
    t.id = p_.pool.constant(bool_word_value(s.text) ? 1 : 0);
    t.type.kind = TermType::Kind::Bool;
    t.type.literal = true;
    return t;
  }
  fail_with(c, s.offset, [&] {
    std::vector<std::string> cands = symbols_.value_names();
    for (const auto& b : c.env) cands.push_back(b.name);
    return "unknown name '" + s.text + "'" + suggest(s.text, cands);
  });
}

TypedTerm Binder::bind_call_term(const Syntax& s, Ctx& c) {
  if (auto f = symbols_.functions.find(s.text); f != symbols_.functions.end()) return bind_function(s, f->second, c);
  if (auto d = symbols_.definitions.find(s.text); d != symbols_.definitions.end()) {
    Ctx inner = expansion(d->second, s, bind_definition_args(d->second, s, c), c);
    return bind_term(*d->second.tree, inner);
  }
  fail_with(c, s.offset, [&] {
    if (symbols_.types.count(s.text)) return "type test '" + s.text + "(...)' is a formula, not a value";
    return "unknown function '" + s.text + "'" + suggest(s.text, symbols_.callable_names());
  });
}

TypedTerm Binder::bind_function(const Syntax& s, std::int32_t fn, Ctx& c) {
  const Function& f = p_.functions[fn];
  const std::size_t given = s.kind == K::Call ? s.kids.size() : 0;
  if (given != f.params.size())
    fail_with(c, s.offset, [&] {
      return "wrong number of arguments: '" + f.name + "' takes " + std::to_string(f.params.size()) + ", got " +
             std::to_string(given);
    });
  std::vector<TermId> args;
  bool all_const = true;
  std::vector<Value> values;
  for (std::size_t i = 0; i < given; ++i) {
    TypedTerm a = sub_term(*s.kids[i], c);
    const Type& pt = p_.types[f.params[i]];
    if (a.type.kind != TermType::Kind::Object)
      fail_with(c, s.kids[i]->offset, [&] {
        return "type mismatch: argument " + std::to_string(i + 1) + " of '" + f.name + "' must be a " + pt.name +
               ", got " + type_text(a.type);
      });
    if (p_.pool.term_is_constant(a.id)) {
      const Value v = p_.pool.term(a.id).a;
      if (pt.index[v] < 0) {
        if (a.type.literal)
          fail_with(c, s.kids[i]->offset, [&] {
            return "type mismatch: argument " + std::to_string(i + 1) + " of '" + f.name + "' must be a " + pt.name +
                   ", '" + p_.objects[v] + "' is not";
          });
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

}  // namespace cohabit::planner
