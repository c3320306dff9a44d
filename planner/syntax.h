// The formula language's concrete syntax: text -> an untyped syntax tree with character offsets.
//
// One grammar serves formulas, terms, effects and signatures; planner/grounding.cpp decides what a
// tree means (a term or a formula, which names are objects, functions, variables or definitions)
// and grounds it into the FormulaPool. Errors carry the offset of the offending character so the
// caller can turn it into file:line:col.
//
//   formula  := quant | implies
//   quant    := ('forall' | 'exists') NAME {',' NAME} ['in' NAME] ':' formula
//   implies  := or [('implies' | '->') (quant | implies)]
//   or       := and {'or' and}
//   and      := temporal {'and' temporal}
//   temporal := unary [('until' | 'release') temporal]
//   unary    := ('not' | 'always' | 'eventually' | 'next') unary | quant | cmp
//   cmp      := sum [('=' | '!=' | '<' | '<=' | '>' | '>=') sum]
//   sum      := neg {('+' | '-') neg}
//   neg      := '-' neg | primary
//   primary  := INT | NAME ['(' formula {',' formula} ')'] | '(' formula ')' | '[' formula ']'
//
// NAME is a letter or '_' followed by letters, digits, '_' and '-' (a '-' only when a letter
// follows it, so `dirt(r)-1` is a subtraction and `robot-in` a name).
//
// The parser is iterative (an operator-precedence parser with explicit stacks), so no input can
// exhaust the call stack while it reads. Flat chains (`a and b and ...`, `a or b ...`,
// `a implies b implies ...`, `x + y - z ...`) become one n-ary node however long they are; a
// tree may be at most kMaxNesting nodes high, which keeps every recursive walk over a tree (the
// binder's, the destructor's) within a small, fixed stack.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohabit::planner {

/// The most nodes a path from the root of a syntax tree to a leaf may have (an operator, a call or
/// a quantifier inside another is one more; parentheses and flat chains cost nothing). Deeper
/// text is a syntax error, `formula nested deeper than 1000 levels (the limit)`. The binder
/// applies the same limit to a formula with its definitions expanded.
inline constexpr std::uint32_t kMaxNesting = 1000;

/// One node of a syntax tree.
struct Syntax {
  enum class Kind : std::uint8_t {
    Int,        ///< value
    Name,       ///< text
    Call,       ///< text(args...)
    Not, Always, Eventually, Next, Negate,  ///< one child
    And, Or,    ///< two or more children
    Implies,    ///< two or more children, right-associative: a implies (b implies c)
    Until, Release,                         ///< two children
    Eq, Ne, Lt, Le, Gt, Ge,                 ///< two children
    Sum,        ///< two or more children, added left to right; `minus[i]`: child i is subtracted
    Forall, Exists,  ///< vars, optional type_name, one child (the body)
  };
  Kind kind = Kind::Name;
  std::size_t offset = 0;  ///< of the node's first character in the source text
  std::string text;        ///< Name/Call: the name
  long long value = 0;     ///< Int
  std::vector<std::string> vars;      ///< Forall/Exists
  std::vector<std::size_t> var_offsets;
  std::string type_name;              ///< Forall/Exists with `in T`; empty otherwise
  std::size_t type_offset = 0;
  std::vector<bool> minus;            ///< Sum: per child, whether it is subtracted (never the first)
  std::uint32_t height = 1;           ///< nodes on the longest path from here to a leaf, this one included
  std::vector<std::unique_ptr<Syntax>> kids;
};

/// A syntax error: where and what was expected.
struct SyntaxError {
  std::size_t offset = 0;
  std::string message;
};

/// The result of a parse: a tree or an error.
struct ParseResult {
  std::unique_ptr<Syntax> tree;
  std::optional<SyntaxError> error;
};

/// Parses a whole formula or term.
ParseResult parse_expression(std::string_view text);

/// `f(args) := term`: the target (a Name or Call) and the value.
struct EffectSyntax {
  std::unique_ptr<Syntax> target;
  std::unique_ptr<Syntax> value;
};
struct EffectParse {
  EffectSyntax effect;
  std::optional<SyntaxError> error;
};
/// Parses an assignment.
EffectParse parse_effect(std::string_view text);

/// `name(p1: type, p2: type)` or `name(type, type)` or `name`.
struct SignatureSyntax {
  std::string name;
  std::size_t name_offset = 0;
  struct Param {
    std::string name;  ///< empty in a function signature `dirt(room)`
    std::string type;
    std::size_t offset = 0;
  };
  std::vector<Param> params;
};
struct SignatureParse {
  SignatureSyntax signature;
  std::optional<SyntaxError> error;
};
/// Parses an action, function or definition signature.
SignatureParse parse_signature(std::string_view text);

/// The agenda entry `move(r2)`: a name and object names.
struct InstanceSyntax {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::size_t> arg_offsets;
};
struct InstanceParse {
  InstanceSyntax instance;
  std::optional<SyntaxError> error;
};
InstanceParse parse_instance(std::string_view text);

/// Whether `word` is a reserved word of the language.
bool is_keyword(std::string_view word);

}  // namespace cohabit::planner
