// Turns syntax trees into grounded terms and formulas of a Problem's FormulaPool.
//
// Used by the grounding phases (planner/grounding_phases.h) once the SymbolTable is complete;
// planner/binder.cpp binds formulas, planner/binder_terms.cpp terms, planner/binder_quantifiers.cpp
// quantifiers and their domains. A Binder resolves names (bound variables and action parameters
// first, then objects, state variables, definitions and the built-ins `time`, `true`, `false`),
// checks types, expands quantifiers over their finite domains and inlines definitions. Every error
// is reported through Diagnostics at the position of the offending name inside its Text.
//
// Its recursion follows the syntax tree, one level per node: the parser bounds a tree's height
// by kMaxNesting, and the binder refuses a definition whose expansion would take the formula past
// it. Integer arithmetic is checked as it is bound: a sum or negation whose value (constant) or
// range (from literals, declared ranges and time's range, planner/types.h) can leave Value is an
// error at its place, so no grounded term can overflow when evaluated.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "planner/grounding_budget.h"
#include "planner/problem.h"
#include "planner/spec.h"
#include "planner/symbols.h"
#include "planner/syntax.h"

namespace cohabit::planner {

/// What kind of values a term has, for type checks.
struct TermType {
  enum class Kind { Object, Bool, Int } kind = Kind::Int;
  TypeId type = -1;          ///< Object: the values' type, or -1 when only one object is known
  ObjectId object = -1;      ///< Object: the object, when the term is a constant written as a name
  bool literal = false;      ///< written as a literal in the text (not from a bound variable)
  std::optional<Value> lo, hi;  ///< Int: a known finite range

  static TermType of(Kind k) {
    TermType t;
    t.kind = k;
    return t;
  }
};

struct TypedTerm {
  TermId id = 0;
  TermType type;
};

/// A variable binding: a quantified variable, an action parameter or a definition parameter.
struct Binding {
  std::string name;
  TermType type;
  Value value = 0;
};

/// Where a formula is used; decides whether free variables are allowed.
enum class FormulaRole { Precondition, Goal, Constraint, Control, Condition };

class Binder {
 public:
  /// Resolves names through `symbols`, which must be complete (grounding phase 1) and outlive it.
  /// Every quantifier instance is a step of `budget`, when given (planner/grounding_budget.h).
  Binder(Problem& problem, Diagnostics& diags, const SymbolTable& symbols, GroundingBudget* budget = nullptr);

  /// Parses and grounds a formula; std::nullopt after reporting an error.
  std::optional<FormulaId> formula(const Text& text, std::vector<Binding> env, FormulaRole role);
  /// Parses and grounds a term.
  std::optional<TypedTerm> term(const Text& text, std::vector<Binding> env);
  /// Grounds an already parsed formula / term (for repeated instances of one schema).
  std::optional<FormulaId> formula(const Syntax& tree, const Text& text, std::vector<Binding> env, FormulaRole role);
  std::optional<TypedTerm> term(const Syntax& tree, const Text& text, std::vector<Binding> env);
  /// The assignment target `f(args)`: a Slot or DynSlot term.
  std::optional<TypedTerm> target(const Syntax& tree, const Text& text, std::vector<Binding> env);
  /// Whether a value of type `value` may be stored in a variable of range `range`; reports otherwise.
  bool check_assignable(const TermType& value, const Range& range, const Text& text, std::size_t offset,
                        const std::string& what);
  /// The TermType of values of a range.
  [[nodiscard]] TermType type_of_range(const Range& r) const;
  /// `did you mean 'x'?` suffix, or empty.
  static std::string suggest(const std::string& name, const std::vector<std::string>& candidates);

 private:
  struct Ctx {
    const Text* text;
    std::vector<Binding> env;
    FormulaRole role;
    std::vector<const Definition*> expanding;  ///< definitions being expanded around this point
    std::uint32_t level = 0;     ///< nodes above this point, with definitions expanded (a use is one)
  };
  struct Fail {};

  FormulaId bind_formula(const Syntax& s, Ctx& c);
  TypedTerm bind_term(const Syntax& s, Ctx& c);
  /// bind_formula / bind_term of a child of the node being bound: one level deeper.
  FormulaId sub_formula(const Syntax& kid, Ctx& c);
  TypedTerm sub_term(const Syntax& kid, Ctx& c);
  /// The context for the body of definition `d` used at `use`, its parameters bound in `env`:
  /// refuses a definition that refers to itself and expansions nested beyond kMaxNesting.
  Ctx expansion(const Definition& d, const Syntax& use, std::vector<Binding> env, const Ctx& c);
  /// Calls `body` once per combination of values of `n` variables, the first varying slowest,
  /// each bound in `c.env` while `body` runs; `domain(i)` gives variable i's values with the
  /// variables before it bound. Nested loops without recursion, however many variables. Each
  /// call of `body` is `steps` grounding steps (the size of what it binds); past the limit the
  /// error is at `offset`, the quantifier.
  void for_each_binding(std::size_t n, const std::function<std::vector<Binding>(std::size_t)>& domain, Ctx& c,
                        std::size_t offset, std::uint64_t steps, const std::function<void()>& body);
  /// `a + b - c ...` and `-a`, every partial result checked against the planner's integers.
  TypedTerm bind_sum(const Syntax& s, Ctx& c);
  /// `acc + k` or `acc - k`, refused at `offset` when its range can leave Value. Out of line: it
  /// runs between the recursive calls, so its locals need not sit in every level's frame.
  [[gnu::noinline]] TypedTerm sum_step(const TypedTerm& acc, const TypedTerm& k, bool minus, std::size_t offset,
                                       const char* what, const Ctx& c);
  FormulaId bind_compare(const Syntax& s, Ctx& c);
  FormulaId bind_quant(const Syntax& s, Ctx& c);
  FormulaId bind_name_formula(const Syntax& s, Ctx& c);
  FormulaId bind_call_formula(const Syntax& s, Ctx& c);
  TypedTerm bind_call_term(const Syntax& s, Ctx& c);
  TypedTerm bind_name_term(const Syntax& s, Ctx& c);
  TypedTerm bind_function(const Syntax& s, std::int32_t fn, Ctx& c);
  std::vector<Binding> bind_definition_args(const Definition& d, const Syntax& s, Ctx& c);
  const Binding* lookup(const Ctx& c, const std::string& name) const;

  /// Values a quantified variable ranges over: from `in T`, or inferred from its uses in `body`.
  /// Whether `var` is named in `body` outside any quantifier that binds it again.
  static bool occurs_free(const std::string& var, const Syntax& body);
  /// The nodes of a tree: what binding it once costs, in grounding steps.
  static std::uint64_t node_count(const Syntax& tree);
  std::vector<Binding> domain_of(const std::string& var, std::size_t var_offset, const std::string& type_name,
                                 std::size_t type_offset, const Syntax& body, Ctx& c);
  void infer(const std::string& var, const Syntax& s, const Ctx& c, std::optional<TermType>& acc,
             std::set<ObjectId>* objs, bool& objs_set);
  std::optional<TermType> static_type(const Syntax& s, const Ctx& c);
  void free_names(const Syntax& s, std::vector<std::string>& bound, std::vector<std::pair<std::string, std::size_t>>& out,
                  const Ctx& c);

  /// `true`, `false`, `t`, `f`: boolean literals wherever a value is expected.
  static bool is_bool_word(const std::string& s) { return s == "true" || s == "false" || s == "t" || s == "f"; }
  static bool bool_word_value(const std::string& s) { return s == "true" || s == "t"; }
  static bool is_cmp(Syntax::Kind k) {
    using K = Syntax::Kind;
    return k == K::Eq || k == K::Ne || k == K::Lt || k == K::Le || k == K::Gt || k == K::Ge;
  }

  [[noreturn]] void fail(const Ctx& c, std::size_t offset, const std::string& message);
  /// fail() with a message that is built only then, out of line. The functions that recurse along
  /// a formula report through it, so that their frames hold no string temporaries: their size
  /// times kMaxNesting is the stack a formula can take.
  template <typename Message>
  [[noreturn, gnu::noinline, gnu::cold]] void fail_with(const Ctx& c, std::size_t offset, const Message& message) {
    fail(c, offset, message());
  }
  std::string type_text(const TermType& t) const;

  Problem& p_;
  Diagnostics& diags_;
  const SymbolTable& symbols_;
  GroundingBudget* budget_;
};

}  // namespace cohabit::planner
