// Turns syntax trees into grounded terms and formulas of a Problem's FormulaPool.
//
// Used by the grounding phases (planner/grounding_phases.h) once the SymbolTable is complete;
// planner/binder.cpp binds formulas, planner/binder_terms.cpp terms and quantifier domains. A Binder resolves
// names (bound variables and action parameters first, then objects, state variables, definitions
// and the built-ins `time`, `true`, `false`), checks types, expands quantifiers over their finite
// domains and inlines definitions. Every error is reported through Diagnostics at the position of
// the offending name inside its Text.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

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
  Binder(Problem& problem, Diagnostics& diags, const SymbolTable& symbols);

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
    int depth = 0;
  };
  struct Fail {};

  FormulaId bind_formula(const Syntax& s, Ctx& c);
  TypedTerm bind_term(const Syntax& s, Ctx& c);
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
  std::string type_text(const TermType& t) const;

  Problem& p_;
  Diagnostics& diags_;
  const SymbolTable& symbols_;
};

}  // namespace cohabit::planner
