// The semantics of the FormulaPool: evaluation of terms, truth of formulas in a state, progression
// and the end-of-timeline reading. Each walk keeps an explicit stack (planner/small_stack.h):
// formulas may be as deep as their inputs and progression make them, the call stack is not.
#include <optional>
#include <stdexcept>
#include <string>

#include "planner/formula.h"
#include "planner/small_stack.h"

namespace cohabit::planner {
namespace {

/// The result of an addition or subtraction of two Values. The binder refuses every term whose
/// range can leave Value (for `time`, the range of planner/types.h), so this throws only when a
/// caller evaluates at a time outside that range: an internal error, never a wrapped number.
Value exact(std::int64_t v) {
  if (v < kMinValue || v > kMaxValue)
    throw std::overflow_error("integer overflow: a term evaluated to " + std::to_string(v) +
                              " (is the time outside " + std::to_string(kMinTimeValue) + ".." +
                              std::to_string(kMaxTimeValue) + "?)");
  return static_cast<Value>(v);
}

}  // namespace

Value FormulaPool::eval(TermId root, std::span<const Value> state, Time t, const SlotResolver& r) const {
  // A leaf's value, or false when the term has operands.
  auto leaf = [&](const TermNode& n, Value& out) {
    switch (n.op) {
      case TermOp::Const: out = n.a; return true;
      case TermOp::Slot: out = state[static_cast<std::size_t>(n.a)]; return true;
      case TermOp::Time: out = t; return true;
      default: return false;
    }
  };
  Value v = 0;
  if (leaf(terms_[root], v)) return v;
  struct Frame {
    TermId term;
    std::uint32_t done;   ///< operands evaluated so far (their values are on `values`)
    std::uint32_t count;  ///< operands in all
  };
  auto frame = [&](TermId id) {
    const TermNode& n = terms_[id];
    return Frame{id, 0, static_cast<std::uint32_t>(n.op == TermOp::DynSlot ? r.arity(n.a) : 2)};
  };
  SmallStack<Frame, 16> frames;
  SmallStack<Value, 32> values;
  frames.push(frame(root));
  while (!frames.empty()) {
    Frame& f = frames.top();
    const TermNode& n = terms_[f.term];
    if (f.done < f.count) {
      const TermId kid = n.op == TermOp::DynSlot ? term_args_[static_cast<std::size_t>(n.b) + f.done]
                         : f.done == 0          ? n.a
                                                : n.b;
      ++f.done;
      if (leaf(terms_[kid], v)) values.push(v);
      else frames.push(frame(kid));
      continue;
    }
    if (n.op == TermOp::DynSlot) {
      Value small[8];
      std::vector<Value> big;
      Value* args = small;
      if (f.count > 8) {
        big.resize(f.count);
        args = big.data();
      }
      const std::size_t first = values.size() - f.count;
      for (std::size_t i = 0; i < f.count; ++i) args[i] = values[first + i];
      for (std::size_t i = 0; i < f.count; ++i) values.pop();
      const SlotId s = r.slot_of(n.a, std::span<const Value>(args, f.count));
      v = s < 0 ? 0 : state[static_cast<std::size_t>(s)];
    } else {
      const Value b = values.top();
      values.pop();
      const Value a = values.top();
      values.pop();
      v = exact(n.op == TermOp::Add ? std::int64_t{a} + b : std::int64_t{a} - b);
    }
    values.push(v);
    frames.pop();
  }
  return values.top();
}

namespace {

/// The truth of `root` where only conjunctions and disjunctions need more than one operand:
/// `decide(n, f)` gives the truth of node `n`, or nothing after setting `f` to the one operand
/// that decides it. Conjunctions and disjunctions short-circuit like `&&` and `||`.
template <typename Decide>
bool truth(const FormulaPool& pool, FormulaId root, const Decide& decide) {
  struct Frame {
    FormulaId f;
    std::int32_t next;  ///< the child to look at next
  };
  SmallStack<Frame, 32> frames;
  FormulaId f = root;
  for (;;) {
    bool result = false;
    for (;;) {  // down to a node that decides itself
      const FormulaNode& n = pool.node(f);
      if (n.op == FormulaOp::And || n.op == FormulaOp::Or) {
        frames.push({f, 1});
        f = pool.children(f)[0];
      } else if (const std::optional<bool> r = decide(n, f)) {
        result = *r;
        break;
      }
    }
    for (;;) {  // up through the conjunctions and disjunctions the result decides or finishes
      if (frames.empty()) return result;
      Frame& fr = frames.top();
      const FormulaNode& n = pool.node(fr.f);
      if ((n.op == FormulaOp::And ? !result : result) || fr.next == n.b) {
        frames.pop();
        continue;
      }
      f = pool.children(fr.f)[static_cast<std::size_t>(fr.next++)];
      break;
    }
  }
}

}  // namespace

bool FormulaPool::holds(FormulaId root, std::span<const Value> state, Time t, const SlotResolver& r) const {
  return truth(*this, root, [&](const FormulaNode& n, FormulaId& f) -> std::optional<bool> {
    switch (n.op) {
      case FormulaOp::True: return true;
      case FormulaOp::False: return false;
      case FormulaOp::Cmp: return compare(n.cmp, eval(n.a, state, t, r), eval(n.b, state, t, r));
      // On a timeline that stays in this state (see the declaration) a temporal operator means
      // what the operand that decides it means.
      case FormulaOp::Until:
      case FormulaOp::Release: f = n.b; return std::nullopt;
      default: f = n.a; return std::nullopt;  // next, always, eventually
    }
  });
}

bool FormulaPool::holds_at_end(FormulaId root) const {
  return truth(*this, root, [](const FormulaNode& n, FormulaId&) -> std::optional<bool> {
    // A pending state formula is an obligation on a next state that never comes; `always`,
    // `release` and `next` hold weakly, `eventually` and `until` are unmet.
    return n.op == FormulaOp::True || n.op == FormulaOp::Cmp || n.op == FormulaOp::Next || n.op == FormulaOp::Always ||
           n.op == FormulaOp::Release;
  });
}

FormulaId FormulaPool::progress(FormulaId root, std::span<const Value> state, Time t, const SlotResolver& r) {
  // A formula without temporal operators progresses to its truth value, `next f` to f: no frame.
  auto direct = [&](FormulaId f, FormulaId& out) {
    const FormulaNode& n = formulas_[f];
    if (!n.temporal) {
      out = holds(f, state, t, r) ? kTrue : kFalse;
      return true;
    }
    if (n.op == FormulaOp::Next) {
      out = n.a;
      return true;
    }
    return false;
  };
  FormulaId last = kTrue;  // the progression of the operand a frame asked for
  if (direct(root, last)) return last;
  // Local stacks, not members: a pool shared read-mostly between threads (a cached first plan)
  // must not have every progression write to it.
  SmallStack<RewriteFrame, 16> frames;
  SmallStack<FormulaId, 32> results;  // operands' progressions a frame keeps, above its base
  frames.push({root, 0, 0});
  while (!frames.empty()) {
    RewriteFrame& fr = frames.top();
    const FormulaNode n = formulas_[fr.f];  // a copy: interning moves formulas_
    const std::int32_t stage = fr.stage++;
    FormulaId want = -1;                     // an operand to progress next, or
    FormulaId done = -1;                     // this frame's result
    switch (n.op) {
      case FormulaOp::And:
      case FormulaOp::Or: {
        const FormulaId zero = n.op == FormulaOp::And ? kFalse : kTrue;
        if (stage > 0 && last == zero) {
          done = zero;
          break;
        }
        if (stage > 0) results.push(last);
        if (stage < n.b) {
          want = kids_[static_cast<std::size_t>(n.a + stage)];  // kids_ may have grown: index afresh
          break;
        }
        const std::vector<FormulaId> got = results.above(fr.base);
        done = n.op == FormulaOp::And ? conj(got) : disj(got);
        break;
      }
      case FormulaOp::Always:
        if (stage == 0) want = n.a;
        else done = conj(last, fr.f);
        break;
      case FormulaOp::Eventually:
        if (stage == 0) want = n.a;
        else done = disj(last, fr.f);
        break;
      case FormulaOp::Until:
      case FormulaOp::Release: {
        // f U g: progress(g) or (progress(f) and f U g); f R g: progress(g) and (progress(f) or f R g).
        const bool until = n.op == FormulaOp::Until;
        if (stage == 0) {
          want = n.b;
        } else if (stage == 1) {
          if (last == (until ? kTrue : kFalse)) {
            done = last;
          } else {
            results.push(last);
            want = n.a;
          }
        } else {
          const FormulaId right = results.top();
          done = until ? disj(right, conj(last, fr.f)) : conj(right, disj(last, fr.f));
        }
        break;
      }
      default: done = fr.f; break;  // never: direct() answers for every other operator
    }
    if (want >= 0) {
      if (!direct(want, last)) frames.push({want, 0, static_cast<std::uint32_t>(results.size())});
      continue;
    }
    results.truncate(fr.base);
    frames.pop();
    last = done;
  }
  return last;
}

}  // namespace cohabit::planner
