#include "planner/formula.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "planner/small_stack.h"

namespace cohabit::planner {
namespace {

template <typename T>
void append_bytes(std::string& key, const T& v) {
  key.append(reinterpret_cast<const char*>(&v), sizeof(T));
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

}  // namespace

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

FormulaPool::FormulaPool() {
  intern(FormulaNode{FormulaOp::True});
  intern(FormulaNode{FormulaOp::False});
}

std::size_t FormulaPool::bytes() const {
  // An unordered_map entry: its node (key, value, next pointer, hash), the key's heap text when
  // it is longer than the short-string buffer, and a bucket pointer.
  constexpr std::size_t kIndexEntry = sizeof(std::string) + 3 * sizeof(void*) + 32;
  return terms_.capacity() * sizeof(TermNode) + term_args_.capacity() * sizeof(TermId) +
         formulas_.capacity() * sizeof(FormulaNode) + kids_.capacity() * sizeof(FormulaId) + term_time_.capacity() / 8 +
         (term_index_.size() + formula_index_.size()) * kIndexEntry;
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

TermId FormulaPool::fold(std::int64_t v) {
  if (v < kMinValue || v > kMaxValue)
    throw std::overflow_error("FormulaPool: constant " + std::to_string(v) + " is outside the planner's integers");
  return constant(static_cast<Value>(v));
}

TermId FormulaPool::add(TermId l, TermId r) {
  if (terms_[l].op == TermOp::Const && terms_[r].op == TermOp::Const)
    return fold(std::int64_t{terms_[l].a} + terms_[r].a);
  if (terms_[r].op == TermOp::Const && terms_[r].a == 0) return l;
  return intern_term(TermNode{TermOp::Add, l, r});
}

TermId FormulaPool::sub(TermId l, TermId r) {
  if (terms_[l].op == TermOp::Const && terms_[r].op == TermOp::Const)
    return fold(std::int64_t{terms_[l].a} - terms_[r].a);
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

FormulaId FormulaPool::negate(FormulaId root) {
  // Leaves negate in place; every other operator waits in a frame for its operands' negations.
  auto leaf = [&](FormulaId f, FormulaId& out) {
    const FormulaNode& n = formulas_[f];
    switch (n.op) {
      case FormulaOp::True: out = kFalse; return true;
      case FormulaOp::False: out = kTrue; return true;
      case FormulaOp::Cmp: out = cmp(negated(n.cmp), n.a, n.b); return true;
      default: return false;
    }
  };
  FormulaId last = kTrue;
  if (leaf(root, last)) return last;
  SmallStack<RewriteFrame, 16> frames;
  SmallStack<FormulaId, 32> results;
  frames.push({root, 0, 0});
  while (!frames.empty()) {
    RewriteFrame& fr = frames.top();
    const FormulaNode n = formulas_[fr.f];  // a copy: interning moves formulas_
    const std::int32_t stage = fr.stage++;
    const std::int32_t operands = n.op == FormulaOp::And || n.op == FormulaOp::Or ? n.b
                                  : n.op == FormulaOp::Until || n.op == FormulaOp::Release ? 2 : 1;
    if (stage > 0) results.push(last);
    if (stage < operands) {
      const FormulaId want = n.op == FormulaOp::And || n.op == FormulaOp::Or ? kids_[static_cast<std::size_t>(n.a + stage)]
                             : stage == 0 ? n.a : n.b;
      if (!leaf(want, last)) frames.push({want, 0, static_cast<std::uint32_t>(results.size())});
      continue;
    }
    const std::vector<FormulaId> got = results.above(fr.base);
    switch (n.op) {
      case FormulaOp::And: last = disj(got); break;
      case FormulaOp::Or: last = conj(got); break;
      // Next is self-dual on the timelines we use: every state but the last has a successor, and at
      // the end pending obligations are read weakly either way.
      case FormulaOp::Next: last = next(got[0]); break;
      case FormulaOp::Always: last = eventually(got[0]); break;
      case FormulaOp::Eventually: last = always(got[0]); break;
      case FormulaOp::Until: last = release(got[0], got[1]); break;
      case FormulaOp::Release: last = until(got[0], got[1]); break;
      default: break;  // leaves never get a frame
    }
    results.truncate(fr.base);
    frames.pop();
  }
  return last;
}

std::vector<TermId> FormulaPool::reads(FormulaId root, const SlotResolver& r) const {
  std::vector<TermId> out;
  std::unordered_set<FormulaId> seen_formulas;
  std::unordered_set<TermId> seen_terms;
  std::vector<FormulaId> formulas{root};
  std::vector<TermId> terms;
  while (!formulas.empty()) {
    const FormulaId f = formulas.back();
    formulas.pop_back();
    if (!seen_formulas.insert(f).second) continue;
    const FormulaNode& n = formulas_[f];
    switch (n.op) {
      case FormulaOp::True:
      case FormulaOp::False: break;
      case FormulaOp::Cmp: terms.insert(terms.end(), {n.a, n.b}); break;
      case FormulaOp::And:
      case FormulaOp::Or: formulas.insert(formulas.end(), children(f).begin(), children(f).end()); break;
      case FormulaOp::Until:
      case FormulaOp::Release: formulas.insert(formulas.end(), {n.a, n.b}); break;
      default: formulas.push_back(n.a); break;
    }
  }
  while (!terms.empty()) {
    const TermId t = terms.back();
    terms.pop_back();
    if (!seen_terms.insert(t).second) continue;
    const TermNode& n = terms_[t];
    if (n.op == TermOp::Slot || n.op == TermOp::DynSlot) out.push_back(t);
    if (n.op == TermOp::Add || n.op == TermOp::Sub) terms.insert(terms.end(), {n.a, n.b});
    if (n.op == TermOp::DynSlot) {
      const auto args = term_args(t, r.arity(n.a));
      terms.insert(terms.end(), args.begin(), args.end());
    }
  }
  return out;
}

}  // namespace cohabit::planner
