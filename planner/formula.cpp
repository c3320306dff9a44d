#include "planner/formula.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace cohabit::planner {
namespace {

template <typename T>
void append_bytes(std::string& key, const T& v) {
  key.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

bool compare(CmpOp op, Value l, Value r) {
  switch (op) {
    case CmpOp::Eq: return l == r;
    case CmpOp::Ne: return l != r;
    case CmpOp::Lt: return l < r;
    case CmpOp::Le: return l <= r;
    case CmpOp::Gt: return l > r;
    case CmpOp::Ge: return l >= r;
  }
  return false;
}

CmpOp negated(CmpOp op) {
  switch (op) {
    case CmpOp::Eq: return CmpOp::Ne;
    case CmpOp::Ne: return CmpOp::Eq;
    case CmpOp::Lt: return CmpOp::Ge;
    case CmpOp::Le: return CmpOp::Gt;
    case CmpOp::Gt: return CmpOp::Le;
    case CmpOp::Ge: return CmpOp::Lt;
  }
  return op;
}

const char* cmp_text(CmpOp op) {
  switch (op) {
    case CmpOp::Eq: return "=";
    case CmpOp::Ne: return "!=";
    case CmpOp::Lt: return "<";
    case CmpOp::Le: return "<=";
    case CmpOp::Gt: return ">";
    case CmpOp::Ge: return ">=";
  }
  return "?";
}

}  // namespace

FormulaPool::FormulaPool() {
  intern(FormulaNode{FormulaOp::True});
  intern(FormulaNode{FormulaOp::False});
}

// --- Terms -------------------------------------------------------------------------------------

TermId FormulaPool::intern_term(const TermNode& n, std::span<const TermId> args) {
  std::string key;
  append_bytes(key, n.op);
  append_bytes(key, n.a);
  if (n.op == TermOp::DynSlot) {
    for (TermId t : args) append_bytes(key, t);
  } else {
    append_bytes(key, n.b);
  }
  auto it = term_index_.find(key);
  if (it != term_index_.end()) return it->second;
  TermNode stored = n;
  bool time = n.op == TermOp::Time;
  if (n.op == TermOp::DynSlot) {
    stored.b = static_cast<std::int32_t>(term_args_.size());
    for (TermId t : args) time = time || term_time_[t];
    term_args_.insert(term_args_.end(), args.begin(), args.end());
  } else if (n.op == TermOp::Add || n.op == TermOp::Sub) {
    time = term_time_[n.a] || term_time_[n.b];
  }
  auto id = static_cast<TermId>(terms_.size());
  terms_.push_back(stored);
  term_time_.push_back(time);
  term_index_.emplace(std::move(key), id);
  return id;
}

TermId FormulaPool::constant(Value v) { return intern_term(TermNode{TermOp::Const, v, 0}); }
TermId FormulaPool::slot(SlotId s) { return intern_term(TermNode{TermOp::Slot, s, 0}); }
TermId FormulaPool::time() { return intern_term(TermNode{TermOp::Time, 0, 0}); }

TermId FormulaPool::dyn_slot(std::int32_t fn, std::span<const TermId> args) {
  return intern_term(TermNode{TermOp::DynSlot, fn, 0}, args);
}

TermId FormulaPool::add(TermId l, TermId r) {
  if (terms_[l].op == TermOp::Const && terms_[r].op == TermOp::Const)
    return constant(terms_[l].a + terms_[r].a);
  if (terms_[r].op == TermOp::Const && terms_[r].a == 0) return l;
  return intern_term(TermNode{TermOp::Add, l, r});
}

TermId FormulaPool::sub(TermId l, TermId r) {
  if (terms_[l].op == TermOp::Const && terms_[r].op == TermOp::Const)
    return constant(terms_[l].a - terms_[r].a);
  if (terms_[r].op == TermOp::Const && terms_[r].a == 0) return l;
  return intern_term(TermNode{TermOp::Sub, l, r});
}

bool FormulaPool::term_mentions_time(TermId t) const { return term_time_[t]; }

std::span<const TermId> FormulaPool::term_args(TermId t, std::size_t arity) const {
  return {term_args_.data() + terms_[t].b, arity};
}

// --- Formulas ----------------------------------------------------------------------------------

FormulaId FormulaPool::intern(const FormulaNode& n, std::span<const FormulaId> kids) {
  std::string key;
  append_bytes(key, n.op);
  append_bytes(key, n.cmp);
  if (n.op == FormulaOp::And || n.op == FormulaOp::Or) {
    for (FormulaId k : kids) append_bytes(key, k);
  } else {
    append_bytes(key, n.a);
    append_bytes(key, n.b);
  }
  auto it = formula_index_.find(key);
  if (it != formula_index_.end()) return it->second;
  FormulaNode stored = n;
  switch (n.op) {
    case FormulaOp::True:
    case FormulaOp::False: break;
    case FormulaOp::Cmp:
      stored.mentions_time = term_time_[n.a] || term_time_[n.b];
      break;
    case FormulaOp::And:
    case FormulaOp::Or:
      stored.a = static_cast<std::int32_t>(kids_.size());
      stored.b = static_cast<std::int32_t>(kids.size());
      for (FormulaId k : kids) {
        stored.temporal = stored.temporal || formulas_[k].temporal;
        stored.mentions_time = stored.mentions_time || formulas_[k].mentions_time;
      }
      kids_.insert(kids_.end(), kids.begin(), kids.end());
      break;
    case FormulaOp::Next:
    case FormulaOp::Always:
    case FormulaOp::Eventually:
      stored.temporal = true;
      stored.mentions_time = formulas_[n.a].mentions_time;
      break;
    case FormulaOp::Until:
    case FormulaOp::Release:
      stored.temporal = true;
      stored.mentions_time = formulas_[n.a].mentions_time || formulas_[n.b].mentions_time;
      break;
  }
  auto id = static_cast<FormulaId>(formulas_.size());
  formulas_.push_back(stored);
  formula_index_.emplace(std::move(key), id);
  return id;
}

std::span<const FormulaId> FormulaPool::children(FormulaId f) const {
  const FormulaNode& n = formulas_[f];
  if (n.op != FormulaOp::And && n.op != FormulaOp::Or) return {};
  return {kids_.data() + n.a, static_cast<std::size_t>(n.b)};
}

FormulaId FormulaPool::cmp(CmpOp op, TermId l, TermId r) {
  if (terms_[l].op == TermOp::Const && terms_[r].op == TermOp::Const)
    return compare(op, terms_[l].a, terms_[r].a) ? kTrue : kFalse;
  if (l == r) return compare(op, 0, 0) ? kTrue : kFalse;
  return intern(FormulaNode{FormulaOp::Cmp, op, l, r});
}

FormulaId FormulaPool::nary(FormulaOp op, std::span<const FormulaId> parts) {
  const FormulaId unit = op == FormulaOp::And ? kTrue : kFalse;
  const FormulaId zero = op == FormulaOp::And ? kFalse : kTrue;
  std::vector<FormulaId> flat;
  flat.reserve(parts.size());
  for (FormulaId p : parts) {
    if (p == zero) return zero;
    if (p == unit) continue;
    if (formulas_[p].op == op) {
      auto kids = children(p);
      flat.insert(flat.end(), kids.begin(), kids.end());
    } else {
      flat.push_back(p);
    }
  }
  std::sort(flat.begin(), flat.end());
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  if (flat.empty()) return unit;
  if (flat.size() == 1) return flat[0];
  return intern(FormulaNode{op}, flat);
}

FormulaId FormulaPool::conj(std::span<const FormulaId> parts) { return nary(FormulaOp::And, parts); }
FormulaId FormulaPool::disj(std::span<const FormulaId> parts) { return nary(FormulaOp::Or, parts); }
FormulaId FormulaPool::conj(FormulaId a, FormulaId b) {
  const FormulaId p[2] = {a, b};
  return conj(p);
}
FormulaId FormulaPool::disj(FormulaId a, FormulaId b) {
  const FormulaId p[2] = {a, b};
  return disj(p);
}

FormulaId FormulaPool::next(FormulaId f) {
  if (f == kTrue || f == kFalse) return f;
  return intern(FormulaNode{FormulaOp::Next, CmpOp::Eq, f});
}

FormulaId FormulaPool::always(FormulaId f) {
  if (f == kTrue || f == kFalse) return f;
  if (formulas_[f].op == FormulaOp::Always) return f;
  return intern(FormulaNode{FormulaOp::Always, CmpOp::Eq, f});
}

FormulaId FormulaPool::eventually(FormulaId f) {
  if (f == kTrue || f == kFalse) return f;
  if (formulas_[f].op == FormulaOp::Eventually) return f;
  return intern(FormulaNode{FormulaOp::Eventually, CmpOp::Eq, f});
}

FormulaId FormulaPool::until(FormulaId l, FormulaId r) {
  if (r == kTrue) return kTrue;
  if (l == kFalse) return r;
  if (l == kTrue) return eventually(r);
  if (r == kFalse) return kFalse;
  return intern(FormulaNode{FormulaOp::Until, CmpOp::Eq, l, r});
}

FormulaId FormulaPool::release(FormulaId l, FormulaId r) {
  // l R r: r holds up to and including the first state where l holds (or forever).
  if (r == kFalse) return kFalse;
  if (l == kTrue) return r;
  if (l == kFalse) return always(r);
  if (r == kTrue) return kTrue;
  return intern(FormulaNode{FormulaOp::Release, CmpOp::Eq, l, r});
}

FormulaId FormulaPool::negate(FormulaId f) {
  const FormulaNode n = formulas_[f];
  switch (n.op) {
    case FormulaOp::True: return kFalse;
    case FormulaOp::False: return kTrue;
    case FormulaOp::Cmp: return cmp(negated(n.cmp), n.a, n.b);
    case FormulaOp::And:
    case FormulaOp::Or: {
      std::vector<FormulaId> kids(children(f).begin(), children(f).end());
      for (FormulaId& k : kids) k = negate(k);
      return n.op == FormulaOp::And ? disj(kids) : conj(kids);
    }
    // Next is self-dual on the timelines we use: every state but the last has a successor, and at
    // the end pending obligations are read weakly either way.
    case FormulaOp::Next: return next(negate(n.a));
    case FormulaOp::Always: return eventually(negate(n.a));
    case FormulaOp::Eventually: return always(negate(n.a));
    case FormulaOp::Until: return release(negate(n.a), negate(n.b));
    case FormulaOp::Release: return until(negate(n.a), negate(n.b));
  }
  return f;
}

// --- Semantics ---------------------------------------------------------------------------------

Value FormulaPool::eval(TermId term, std::span<const Value> state, Time t, const SlotResolver& r) const {
  const TermNode& n = terms_[term];
  switch (n.op) {
    case TermOp::Const: return n.a;
    case TermOp::Slot: return state[static_cast<std::size_t>(n.a)];
    case TermOp::Time: return t;
    case TermOp::Add: return eval(n.a, state, t, r) + eval(n.b, state, t, r);
    case TermOp::Sub: return eval(n.a, state, t, r) - eval(n.b, state, t, r);
    case TermOp::DynSlot: {
      const std::size_t k = r.arity(n.a);
      Value small[8];
      std::vector<Value> big;
      Value* out = small;
      if (k > 8) {
        big.resize(k);
        out = big.data();
      }
      for (std::size_t i = 0; i < k; ++i)
        out[i] = eval(term_args_[static_cast<std::size_t>(n.b) + i], state, t, r);
      const SlotId s = r.slot_of(n.a, std::span<const Value>(out, k));
      return s < 0 ? 0 : state[static_cast<std::size_t>(s)];
    }
  }
  return 0;
}


bool FormulaPool::holds(FormulaId f, std::span<const Value> state, Time t, const SlotResolver& r) const {
  const FormulaNode& n = formulas_[f];
  switch (n.op) {
    case FormulaOp::True: return true;
    case FormulaOp::False: return false;
    case FormulaOp::Cmp: return compare(n.cmp, eval(n.a, state, t, r), eval(n.b, state, t, r));
    case FormulaOp::And:
      for (FormulaId k : children(f))
        if (!holds(k, state, t, r)) return false;
      return true;
    case FormulaOp::Or:
      for (FormulaId k : children(f))
        if (holds(k, state, t, r)) return true;
      return false;
    case FormulaOp::Next:
    case FormulaOp::Always:
    case FormulaOp::Eventually: return holds(n.a, state, t, r);
    case FormulaOp::Until:
    case FormulaOp::Release: return holds(n.b, state, t, r);
  }
  return false;
}

FormulaId FormulaPool::progress(FormulaId f, std::span<const Value> state, Time t, const SlotResolver& r) {
  const FormulaNode n = formulas_[f];
  if (!n.temporal) return holds(f, state, t, r) ? kTrue : kFalse;
  switch (n.op) {
    case FormulaOp::True:
    case FormulaOp::False:
    case FormulaOp::Cmp: return holds(f, state, t, r) ? kTrue : kFalse;
    case FormulaOp::And:
    case FormulaOp::Or: {
      const bool is_and = n.op == FormulaOp::And;
      std::vector<FormulaId> out;
      out.reserve(static_cast<std::size_t>(n.b));
      for (std::int32_t i = 0; i < n.b; ++i) {
        // kids_ may grow while progressing; index it afresh each time.
        const FormulaId k = kids_[static_cast<std::size_t>(n.a + i)];
        const FormulaId p = progress(k, state, t, r);
        if (is_and && p == kFalse) return kFalse;
        if (!is_and && p == kTrue) return kTrue;
        out.push_back(p);
      }
      return is_and ? conj(out) : disj(out);
    }
    case FormulaOp::Next: return n.a;
    case FormulaOp::Always: return conj(progress(n.a, state, t, r), f);
    case FormulaOp::Eventually: return disj(progress(n.a, state, t, r), f);
    case FormulaOp::Until: {
      const FormulaId right = progress(n.b, state, t, r);
      if (right == kTrue) return kTrue;
      return disj(right, conj(progress(n.a, state, t, r), f));
    }
    case FormulaOp::Release: {
      const FormulaId right = progress(n.b, state, t, r);
      if (right == kFalse) return kFalse;
      return conj(right, disj(progress(n.a, state, t, r), f));
    }
  }
  return f;
}

bool FormulaPool::holds_at_end(FormulaId f) const {
  const FormulaNode& n = formulas_[f];
  switch (n.op) {
    case FormulaOp::True: return true;
    case FormulaOp::False: return false;
    // A pending state formula is an obligation on a next state that never comes.
    case FormulaOp::Cmp: return true;
    case FormulaOp::And:
      for (FormulaId k : children(f))
        if (!holds_at_end(k)) return false;
      return true;
    case FormulaOp::Or:
      for (FormulaId k : children(f))
        if (holds_at_end(k)) return true;
      return false;
    case FormulaOp::Next:
    case FormulaOp::Always:
    case FormulaOp::Release: return true;
    case FormulaOp::Eventually:
    case FormulaOp::Until: return false;
  }
  return false;
}

// --- Printing ----------------------------------------------------------------------------------

std::string FormulaPool::term_to_string(TermId t, const Namer& namer) const {
  const TermNode& n = terms_[t];
  switch (n.op) {
    case TermOp::Const: return std::to_string(n.a);
    case TermOp::Slot: return namer.slot_name(n.a);
    case TermOp::Time: return "time";
    case TermOp::Add: return term_to_string(n.a, namer) + " + " + term_to_string(n.b, namer);
    case TermOp::Sub: {
      const TermNode& right = terms_[n.b];
      const bool paren = right.op == TermOp::Add || right.op == TermOp::Sub;
      std::string rs = term_to_string(n.b, namer);
      return term_to_string(n.a, namer) + " - " + (paren ? "(" + rs + ")" : rs);
    }
    case TermOp::DynSlot: {
      std::string s = namer.function_name(n.a) + "(";
      // Arity is not stored in the node; arguments were interned contiguously, and the namer's
      // function knows its arity through the name. We print what the resolver would read.
      const auto* resolver = dynamic_cast<const SlotResolver*>(&namer);
      const std::size_t k = resolver ? resolver->arity(n.a) : 0;
      for (std::size_t i = 0; i < k; ++i) {
        if (i) s += ", ";
        s += term_to_string(term_args_[static_cast<std::size_t>(n.b) + i], namer);
      }
      return s + ")";
    }
  }
  return "?";
}

std::string FormulaPool::to_string(FormulaId f, const Namer& namer) const {
  const FormulaNode& n = formulas_[f];
  auto wrap = [&](FormulaId k) {
    const FormulaOp op = formulas_[k].op;
    std::string s = to_string(k, namer);
    return (op == FormulaOp::And || op == FormulaOp::Or || op == FormulaOp::Until ||
            op == FormulaOp::Release)
               ? "(" + s + ")"
               : s;
  };
  switch (n.op) {
    case FormulaOp::True: return "true";
    case FormulaOp::False: return "false";
    case FormulaOp::Cmp: {
      auto side = [&](TermId t, TermId other) {
        const TermNode& tn = terms_[t];
        if (tn.op == TermOp::Const) return namer.value_name(other, tn.a);
        return term_to_string(t, namer);
      };
      return side(n.a, n.b) + " " + cmp_text(n.cmp) + " " + side(n.b, n.a);
    }
    case FormulaOp::And:
    case FormulaOp::Or: {
      std::string s;
      for (FormulaId k : children(f)) {
        if (!s.empty()) s += n.op == FormulaOp::And ? " and " : " or ";
        s += wrap(k);
      }
      return s;
    }
    case FormulaOp::Next: return "next " + wrap(n.a);
    case FormulaOp::Always: return "always " + wrap(n.a);
    case FormulaOp::Eventually: return "eventually " + wrap(n.a);
    case FormulaOp::Until: return wrap(n.a) + " until " + wrap(n.b);
    case FormulaOp::Release: return wrap(n.a) + " release " + wrap(n.b);
  }
  return "?";
}

}  // namespace cohabit::planner
