// The formula language's expression parser: an operator-precedence parser with an explicit stack
// of pending operators and one of finished operands, so that neither nesting nor long chains use
// the call stack. It accepts exactly the grammar of planner/syntax.h and reports the errors a
// recursive-descent reading of that grammar would, at the same offsets.
#include <algorithm>
#include <optional>
#include <stdexcept>

#include "planner/syntax.h"
#include "planner/syntax_lexer.h"
#include "planner/types.h"

namespace cohabit::planner {
namespace {

using K = Syntax::Kind;

/// What may begin the operand the parser expects next: after a formula operator, a bracket or at
/// the start, anything (`unary`); after `+ - = < ...` or a negation, only `-` or a primary
/// (`neg`); the assignment target of an effect, only a primary.
enum class Level : std::uint8_t { Formula, Term, Primary };

// Binding strengths, loosest first. A quantifier's body extends as far as it can, so nothing but
// a closing bracket or the end reduces it.
constexpr int kQuant = 0, kImplies = 1, kOr = 2, kAnd = 3, kUntil = 4, kPrefix = 5, kCmp = 6, kSum = 7,
              kNegate = 8;

/// An operator or bracket waiting for its operands.
struct Pending {
  enum class What : std::uint8_t {
    Group,   ///< `(` or `[`: a barrier; its content becomes the operand
    Call,    ///< `name(`: a barrier collecting arguments
    Prefix,  ///< one operand: not, always, eventually, next, '-', a quantifier
    Binary,  ///< two operands: until, release (right-associative), comparisons (non-associative)
    Chain,   ///< two or more: and, or, implies, + and -
  };
  Pending(What w, K k, int p, std::size_t at) : what(w), kind(k), prec(p), offset(at) {}

  What what;
  K kind = K::Name;
  int prec = 0;
  std::size_t offset = 0;      ///< of the token that opened it
  Tok close = Tok::RParen;     ///< Group: the closing token
  std::size_t count = 0;       ///< Chain: operands it takes; Call: arguments finished so far
  std::unique_ptr<Syntax> node;  ///< Prefix quantifier (vars filled in), Call (the name), Sum (minus flags)

  [[nodiscard]] bool barrier() const { return what == What::Group || what == What::Call; }
};

/// A binary or chain operator as read from a token.
struct Operator {
  Pending::What what;
  K kind;
  int prec;
  bool minus = false;  ///< a '-' of a sum
};

std::optional<Operator> operator_of(const Token& t) {
  using W = Pending::What;
  switch (t.kind) {
    case Tok::Plus: return Operator{W::Chain, K::Sum, kSum};
    case Tok::Minus: return Operator{W::Chain, K::Sum, kSum, true};
    case Tok::Eq: return Operator{W::Binary, K::Eq, kCmp};
    case Tok::Ne: return Operator{W::Binary, K::Ne, kCmp};
    case Tok::Lt: return Operator{W::Binary, K::Lt, kCmp};
    case Tok::Le: return Operator{W::Binary, K::Le, kCmp};
    case Tok::Gt: return Operator{W::Binary, K::Gt, kCmp};
    case Tok::Ge: return Operator{W::Binary, K::Ge, kCmp};
    case Tok::Arrow: return Operator{W::Chain, K::Implies, kImplies};
    case Tok::Name:
      if (t.text == "until") return Operator{W::Binary, K::Until, kUntil};
      if (t.text == "release") return Operator{W::Binary, K::Release, kUntil};
      if (t.text == "and") return Operator{W::Chain, K::And, kAnd};
      if (t.text == "or") return Operator{W::Chain, K::Or, kOr};
      if (t.text == "implies") return Operator{W::Chain, K::Implies, kImplies};
      return std::nullopt;
    default: return std::nullopt;
  }
}

std::optional<K> prefix_of(const Token& t) {
  if (t.kind != Tok::Name) return std::nullopt;
  if (t.text == "not") return K::Not;
  if (t.text == "always") return K::Always;
  if (t.text == "eventually") return K::Eventually;
  if (t.text == "next") return K::Next;
  return std::nullopt;
}

std::unique_ptr<Syntax> make_node(K kind, std::size_t offset) {
  auto n = std::make_unique<Syntax>();
  n->kind = kind;
  n->offset = offset;
  return n;
}

class ExpressionParser : public TokenCursor {
 public:
  using TokenCursor::TokenCursor;

  /// A whole formula up to the end of the text (Level::Formula), or one primary (Level::Primary),
  /// stopping at the token after it.
  std::unique_ptr<Syntax> expression(Level top) {
    Level level = top;
    for (;;) {
      operand(level);
      // After an operand: an operator, a closing bracket, a comma between arguments or the end.
      for (;;) {
        if (top == Level::Primary && !inside_brackets()) return finish();
        const Token& t = peek();
        if (const auto op = operator_of(t)) {
          level = shift_operator(*op);
          break;
        }
        if (t.kind == Tok::RParen || t.kind == Tok::RBracket) {
          close_bracket();
          continue;
        }
        if (t.kind == Tok::Comma && reduce_to_barrier() && pending_.back().what == Pending::What::Call) {
          take();
          ++pending_.back().count;
          level = Level::Formula;
          break;
        }
        if (t.kind == Tok::End && !inside_brackets()) return finish();
        fail(t, expected_after_operand());
      }
    }
  }

 private:
  /// Shifts prefix operators, quantifiers, brackets and calls until a leaf is pushed.
  void operand(Level level) {
    for (;;) {
      const Token& t = peek();
      if (level == Level::Formula) {
        if (const auto k = prefix_of(t)) {
          push(Pending(Pending::What::Prefix, *k, kPrefix, t.offset));
          take();
          continue;
        }
        if (at_word("forall") || at_word("exists")) {
          quantifier();
          continue;
        }
      }
      if (level != Level::Primary && t.kind == Tok::Minus) {
        push(Pending(Pending::What::Prefix, K::Negate, kNegate, t.offset));
        take();
        level = Level::Term;
        continue;
      }
      if (t.kind == Tok::Int) {
        operands_.push_back(integer(t));
        take();
        return;
      }
      if (t.kind == Tok::LParen || t.kind == Tok::LBracket) {
        Pending g(Pending::What::Group, K::Name, -1, t.offset);
        g.close = t.kind == Tok::LParen ? Tok::RParen : Tok::RBracket;
        push(std::move(g));
        take();
        level = Level::Formula;
        continue;
      }
      if (t.kind == Tok::Name) {
        if (is_keyword(t.text) && t.text != "true" && t.text != "false" && t.text != "time")
          fail(t, "a term or formula");
        const Token name = take();
        if (peek().kind == Tok::LParen) {
          take();
          if (peek().kind == Tok::RParen) fail(peek(), "an argument");
          Pending call(Pending::What::Call, K::Call, -1, name.offset);
          call.node = make_node(K::Call, name.offset);
          call.node->text = name.text;
          push(std::move(call));
          level = Level::Formula;
          continue;
        }
        auto n = make_node(K::Name, name.offset);
        n->text = name.text;
        operands_.push_back(std::move(n));
        return;
      }
      fail(t, "a term or formula");
    }
  }

  std::unique_ptr<Syntax> integer(const Token& t) const {
    auto n = make_node(K::Int, t.offset);
    try {
      n->value = std::stoll(t.text);
    } catch (const std::out_of_range&) {
      throw SyntaxFailure{{t.offset, "integer '" + t.text + "' is too large"}};
    }
    if (n->value > kMaxInteger) throw SyntaxFailure{{t.offset, "integer '" + t.text + "' is too large"}};
    return n;
  }

  /// `forall x, y in T:` — the variables and type; the body follows as the operator's operand.
  void quantifier() {
    const Token kw = take();
    Pending q(Pending::What::Prefix, kw.text == "forall" ? K::Forall : K::Exists, kQuant, kw.offset);
    q.node = make_node(q.kind, kw.offset);
    for (;;) {
      const Token& v = peek();
      if (v.kind != Tok::Name || is_keyword(v.text)) fail(v, "a variable name after '" + kw.text + "'");
      q.node->vars.push_back(v.text);
      q.node->var_offsets.push_back(v.offset);
      take();
      if (peek().kind != Tok::Comma) break;
      take();
    }
    if (at_word("in")) {
      take();
      const Token& ty = peek();
      if (ty.kind != Tok::Name || is_keyword(ty.text)) fail(ty, "a type name after 'in'");
      q.node->type_name = ty.text;
      q.node->type_offset = ty.offset;
      take();
    }
    if (peek().kind != Tok::Colon && peek().kind != Tok::Dot) fail(peek(), "':' after the quantified variables");
    take();
    push(std::move(q));
  }

  /// Takes a binary or chain operator; returns what its right operand may be.
  Level shift_operator(const Operator& op) {
    const Token t = take();
    while (!pending_.empty() && !pending_.back().barrier() && pending_.back().prec > op.prec) reduce_top();
    Pending* top = pending_.empty() || pending_.back().barrier() ? nullptr : &pending_.back();
    if (op.what == Pending::What::Chain && top && top->what == Pending::What::Chain && top->kind == op.kind) {
      ++top->count;
      if (top->node) top->node->minus.push_back(op.minus);
    } else if (op.prec == kCmp && top && top->prec == kCmp) {
      fail(t, expected_after_operand());  // comparisons do not chain: `a = b = c`
    } else {
      Pending p(op.what, op.kind, op.prec, t.offset);
      p.count = 2;
      if (op.kind == K::Sum) {
        p.node = make_node(K::Sum, 0);
        p.node->minus = {false, op.minus};
      }
      push(std::move(p));
    }
    return op.prec == kSum || op.prec == kCmp ? Level::Term : Level::Formula;
  }

  /// `)` or `]`: the bracket's content is finished.
  void close_bracket() {
    const Token& t = peek();
    if (!reduce_to_barrier()) fail(t, "an operator or end of text");
    Pending& b = pending_.back();
    if (b.what == Pending::What::Group) {
      if (b.close != t.kind) fail(t, b.close == Tok::RParen ? "')'" : "']'");
      take();
      pop();
      return;
    }
    if (t.kind != Tok::RParen) fail(t, "',' or ')'");
    take();
    std::unique_ptr<Syntax> call = std::move(b.node);
    const std::size_t args = b.count + 1;
    pop();
    adopt(*call, args);
    operands_.push_back(std::move(call));
  }

  /// Reduces every operator above the innermost bracket; false when there is no open bracket.
  bool reduce_to_barrier() {
    while (!pending_.empty() && !pending_.back().barrier()) reduce_top();
    return !pending_.empty();
  }

  [[nodiscard]] bool inside_brackets() const { return brackets_ > 0; }

  void push(Pending p) {
    if (p.barrier()) ++brackets_;
    pending_.push_back(std::move(p));
  }
  Pending pop() {
    Pending p = std::move(pending_.back());
    pending_.pop_back();
    if (p.barrier()) --brackets_;
    return p;
  }

  /// What the innermost open bracket (or the end of the text) expects after a finished operand.
  [[nodiscard]] const char* expected_after_operand() const {
    for (auto it = pending_.rbegin(); it != pending_.rend(); ++it) {
      if (it->what == Pending::What::Call) return "',' or ')'";
      if (it->what == Pending::What::Group) return it->close == Tok::RParen ? "')'" : "']'";
    }
    return "an operator or end of text";
  }

  std::unique_ptr<Syntax> finish() {
    if (reduce_to_barrier()) fail(peek(), expected_after_operand());
    std::unique_ptr<Syntax> tree = std::move(operands_.back());
    operands_.pop_back();
    return tree;
  }

  /// Builds the node of the top pending operator from its operands.
  void reduce_top() {
    Pending p = pop();
    const std::size_t n = p.what == Pending::What::Prefix ? 1 : p.what == Pending::What::Binary ? 2 : p.count;
    std::unique_ptr<Syntax> node = p.node ? std::move(p.node) : make_node(p.kind, p.offset);
    // A binary or chain node starts where its first operand does.
    if (p.what != Pending::What::Prefix) node->offset = operands_[operands_.size() - n]->offset;
    adopt(*node, n);
    operands_.push_back(std::move(node));
  }

  /// Moves the top `n` operands into `node` as its children, in order, and checks its height.
  void adopt(Syntax& node, std::size_t n) {
    const auto first = operands_.end() - static_cast<std::ptrdiff_t>(n);
    std::uint32_t below = 0;
    for (auto it = first; it != operands_.end(); ++it) below = std::max(below, (*it)->height);
    node.kids.insert(node.kids.end(), std::make_move_iterator(first), std::make_move_iterator(operands_.end()));
    operands_.erase(first, operands_.end());
    node.height = below + 1;
    if (node.height > kMaxNesting)
      throw SyntaxFailure{{node.offset, "formula nested deeper than " + std::to_string(kMaxNesting) + " levels (the limit)"}};
  }

  std::vector<std::unique_ptr<Syntax>> operands_;
  std::vector<Pending> pending_;
  std::size_t brackets_ = 0;  ///< open brackets and calls among pending_
};

}  // namespace

ParseResult parse_expression(std::string_view text) {
  ParseResult r;
  try {
    ExpressionParser p(text);
    r.tree = p.expression(Level::Formula);
  } catch (const SyntaxFailure& f) {
    r.tree.reset();
    r.error = f.error;
  }
  return r;
}

EffectParse parse_effect(std::string_view text) {
  EffectParse r;
  try {
    ExpressionParser p(text);
    r.effect.target = p.expression(Level::Primary);
    if (r.effect.target->kind != Syntax::Kind::Name && r.effect.target->kind != Syntax::Kind::Call)
      throw SyntaxFailure{{r.effect.target->offset, "expected a state variable to assign to"}};
    p.expect(Tok::Assign, "':=' after the assigned variable");
    r.effect.value = p.expression(Level::Formula);
  } catch (const SyntaxFailure& f) {
    r.effect = {};
    r.error = f.error;
  }
  return r;
}

}  // namespace cohabit::planner
