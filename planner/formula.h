// Grounded formulas and terms, interned in a pool, with evaluation and TLplan-style progression.
//
// The grounder (planner/grounding.h) builds every formula of a problem here: quantifiers are
// expanded over their finite domains, definitions inlined, `implies` and `not` pushed down to
// negation normal form (so there is no Not node: a negated comparison flips its operator, a negated
// `always` becomes `eventually`, a negated `until` a `release`). Nodes are hash-consed, so equal
// formulas have equal ids and a progressed formula can be compared and hashed as an integer.
// The planner then evaluates formulas in a state and progresses them along a timeline of states:
// progress(f, s, t) is what must hold of the rest of the timeline after s held at time t.
//
// Every walk over a formula or term (evaluation, progression, negation, printing, planner/
// formula_eval.cpp and formula_print.cpp) keeps its own stack: a pool's formulas may be as deep
// as their inputs make them (a sum of 50 000 state variables is a chain of 50 000 Add terms) and
// progression makes them deeper step by step, so none of them recurses.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/types.h"

namespace cohabit::planner {

/// Term operators. `Slot` reads a fixed state variable; `DynSlot` one whose arguments are terms
/// evaluated in the state (`dirt(human-in)`); `Time` the time at which the state is looked at.
enum class TermOp : std::uint8_t { Const, Slot, DynSlot, Time, Add, Sub };

struct TermNode {
  TermOp op;
  std::int32_t a = 0;  ///< Const: value; Slot: slot; DynSlot: function; Add/Sub: left term
  std::int32_t b = 0;  ///< Add/Sub: right term; DynSlot: offset of its argument terms in term_args
};

/// Comparison operators.
enum class CmpOp : std::uint8_t { Eq, Ne, Lt, Le, Gt, Ge };

/// Whether `l op r`.
bool compare(CmpOp op, Value l, Value r);

/// Formula operators, in negation normal form.
enum class FormulaOp : std::uint8_t { True, False, Cmp, And, Or, Next, Always, Eventually, Until, Release };

struct FormulaNode {
  FormulaOp op;
  CmpOp cmp = CmpOp::Eq;
  std::int32_t a = 0;  ///< Cmp: left term; And/Or: offset of children; unary: operand; Until/Release: left
  std::int32_t b = 0;  ///< Cmp: right term; And/Or: child count; Until/Release: right
  bool temporal = false;      ///< contains a temporal operator
  bool mentions_time = false; ///< contains `time`
};

/// Reads state variables for evaluation: the state's values and, for DynSlot, how a function's
/// arguments map to a slot.
struct SlotResolver {
  /// Returns the slot of function `fn` applied to object arguments, or -1 when an argument is out
  /// of the parameter's type.
  virtual SlotId slot_of(std::int32_t fn, std::span<const Value> args) const = 0;
  /// The number of arguments function `fn` takes.
  virtual std::size_t arity(std::int32_t fn) const = 0;
  virtual ~SlotResolver() = default;
};

/// The pool of interned terms and formulas, with evaluation and progression.
class FormulaPool {
 public:
  FormulaPool();

  static constexpr FormulaId kTrue = 0;
  static constexpr FormulaId kFalse = 1;

  // --- Terms -------------------------------------------------------------------------------
  TermId constant(Value v);
  TermId slot(SlotId s);
  TermId dyn_slot(std::int32_t fn, std::span<const TermId> args);
  TermId time();
  TermId add(TermId l, TermId r);
  TermId sub(TermId l, TermId r);

  // --- Formulas (all return simplified, interned nodes) --------------------------------------
  FormulaId cmp(CmpOp op, TermId l, TermId r);
  FormulaId conj(std::span<const FormulaId> parts);
  FormulaId disj(std::span<const FormulaId> parts);
  FormulaId conj(FormulaId a, FormulaId b);
  FormulaId disj(FormulaId a, FormulaId b);
  FormulaId next(FormulaId f);
  FormulaId always(FormulaId f);
  FormulaId eventually(FormulaId f);
  FormulaId until(FormulaId l, FormulaId r);
  FormulaId release(FormulaId l, FormulaId r);
  /// The negation, in negation normal form.
  FormulaId negate(FormulaId f);

  // --- Inspection ----------------------------------------------------------------------------
  [[nodiscard]] const FormulaNode& node(FormulaId f) const { return formulas_[f]; }
  [[nodiscard]] const TermNode& term(TermId t) const { return terms_[t]; }
  [[nodiscard]] std::span<const FormulaId> children(FormulaId f) const;
  [[nodiscard]] std::span<const TermId> term_args(TermId t, std::size_t arity) const;
  [[nodiscard]] std::size_t formula_count() const { return formulas_.size(); }
  /// Approximate bytes held: the node tables and their indexes (an index entry counted as a node
  /// of the hash table and a short key). O(1), so a budget may read it often.
  [[nodiscard]] std::size_t bytes() const;
  [[nodiscard]] bool term_mentions_time(TermId t) const;
  /// Whether a term reads no state and no time.
  [[nodiscard]] bool term_is_constant(TermId t) const { return terms_[t].op == TermOp::Const; }
  /// Every Slot and DynSlot term `f` reads, each once (the arguments of a DynSlot included).
  [[nodiscard]] std::vector<TermId> reads(FormulaId f, const SlotResolver& r) const;

  // --- Semantics -----------------------------------------------------------------------------
  /// The value of a term in `state` at time `t`. A DynSlot whose arguments fall outside their types
  /// reads as 0.
  [[nodiscard]] Value eval(TermId term, std::span<const Value> state, Time t, const SlotResolver& r) const;
  /// Truth of a formula in one state at time `t`, reading temporal operators as their meaning
  /// on a timeline that stays in this state forever (always f = eventually f = next f = f).
  [[nodiscard]] bool holds(FormulaId f, std::span<const Value> state, Time t, const SlotResolver& r) const;
  /// TLplan progression: what must hold of the rest of the timeline after `state` held at `t`.
  /// Not memoised here; see Progressor.
  FormulaId progress(FormulaId f, std::span<const Value> state, Time t, const SlotResolver& r);
  /// Whether the obligations of `f` are met by a timeline that ends now (weak next: `always`,
  /// `release` and pending `next` hold, `eventually` and `until` do not).
  [[nodiscard]] bool holds_at_end(FormulaId f) const;

  /// Readable text, with slot and value names supplied by `namer`.
  struct Namer {
    virtual std::string slot_name(SlotId s) const = 0;
    virtual std::string function_name(std::int32_t fn) const = 0;
    /// The name of value `v` when compared with `t` (object or bool names; numbers otherwise).
    virtual std::string value_name(TermId other, Value v) const = 0;
    /// The name of constant `v` as argument `i` of function `fn` (an object's name; a number
    /// when the namer knows no better).
    virtual std::string argument_name(std::int32_t fn, std::size_t i, Value v) const {
      (void)fn;
      (void)i;
      return std::to_string(v);
    }
    virtual ~Namer() = default;
  };
  [[nodiscard]] std::string to_string(FormulaId f, const Namer& namer) const;
  [[nodiscard]] std::string term_to_string(TermId t, const Namer& namer) const;

 private:
  FormulaId intern(const FormulaNode& n, std::span<const FormulaId> kids = {});
  TermId intern_term(const TermNode& n, std::span<const TermId> args = {});
  FormulaId nary(FormulaOp op, std::span<const FormulaId> parts);
  /// Sum and difference of two constants, folded; throws std::overflow_error when the result is
  /// no Value (the binder checks every sum before it builds it, so this is an internal error).
  TermId fold(std::int64_t v);

  std::vector<TermNode> terms_;
  std::vector<TermId> term_args_;
  std::vector<FormulaNode> formulas_;
  std::vector<FormulaId> kids_;
  std::vector<bool> term_time_;
  std::unordered_map<std::string, TermId> term_index_;
  std::unordered_map<std::string, FormulaId> formula_index_;
};

}  // namespace cohabit::planner
