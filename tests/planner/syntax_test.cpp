// Tests of the formula language's parser (planner/syntax.h): precedence and associativity, brackets,
// names with hyphens, error offsets and messages, and the paper's formulas, effects, signatures and
// agenda entries.

#include "planner/syntax.h"

#include <gtest/gtest.h>

#include <string>

namespace cohabit::planner {
namespace {

using K = Syntax::Kind;

const char* op_name(K k) {
  switch (k) {
    case K::Not: return "not";
    case K::Always: return "always";
    case K::Eventually: return "eventually";
    case K::Next: return "next";
    case K::Negate: return "neg";
    case K::And: return "and";
    case K::Or: return "or";
    case K::Implies: return "implies";
    case K::Until: return "until";
    case K::Release: return "release";
    case K::Eq: return "=";
    case K::Ne: return "!=";
    case K::Lt: return "<";
    case K::Le: return "<=";
    case K::Gt: return ">";
    case K::Ge: return ">=";
    case K::Forall: return "forall";
    case K::Exists: return "exists";
    default: return "?";
  }
}

/// The tree as an s-expression: `(and (= robot-in r) dirt(r))`.
std::string sexpr(const Syntax& s) {
  switch (s.kind) {
    case K::Int: return std::to_string(s.value);
    case K::Name: return s.text;
    case K::Call: {
      std::string out = s.text + "(";
      for (std::size_t i = 0; i < s.kids.size(); ++i) {
        if (i) out += ",";
        out += sexpr(*s.kids[i]);
      }
      return out + ")";
    }
    case K::Sum: {
      // `(sum a + b - c)`: one node for the whole chain.
      std::string out = "(sum " + sexpr(*s.kids[0]);
      for (std::size_t i = 1; i < s.kids.size(); ++i) out.append(s.minus[i] ? " - " : " + ").append(sexpr(*s.kids[i]));
      return out + ")";
    }
    case K::Forall:
    case K::Exists: {
      std::string out = std::string("(") + op_name(s.kind);
      for (const auto& v : s.vars) out.append(" ").append(v);
      if (!s.type_name.empty()) out.append(" in ").append(s.type_name);
      return out.append(" ").append(sexpr(*s.kids[0])).append(")");
    }
    default: {
      std::string out = std::string("(") + op_name(s.kind);
      for (const auto& k : s.kids) out.append(" ").append(sexpr(*k));
      return out + ")";
    }
  }
}

std::string parse(std::string_view text) {
  ParseResult r = parse_expression(text);
  if (r.error) return std::string("error at ").append(std::to_string(r.error->offset)) + ": " + r.error->message;
  return sexpr(*r.tree);
}

struct ErrorCase {
  std::string text;
  std::size_t offset;
  std::string message;
};

void expect_error(const ErrorCase& e) {
  ParseResult r = parse_expression(e.text);
  ASSERT_TRUE(r.error.has_value()) << e.text << " parsed as " << sexpr(*r.tree);
  EXPECT_FALSE(r.tree) << e.text;
  EXPECT_EQ(r.error->offset, e.offset) << e.text;
  EXPECT_EQ(r.error->message, e.message) << e.text;
}

// --- Precedence and associativity ------------------------------------------------------------

TEST(SyntaxPrecedence, ComparisonBindsTighterThanNot) {
  EXPECT_EQ(parse("not a = b"), "(not (= a b))");
  EXPECT_EQ(parse("not a != b"), "(not (!= a b))");
  EXPECT_EQ(parse("not not a"), "(not (not a))");
}

TEST(SyntaxPrecedence, NotBindsTighterThanAnd) {
  EXPECT_EQ(parse("not a and b"), "(and (not a) b)");
  EXPECT_EQ(parse("a and not b"), "(and a (not b))");
}

TEST(SyntaxPrecedence, AndBindsTighterThanOr) {
  EXPECT_EQ(parse("a or b and c"), "(or a (and b c))");
  EXPECT_EQ(parse("a and b or c"), "(or (and a b) c)");
  EXPECT_EQ(parse("a and b or c and d"), "(or (and a b) (and c d))");
}

TEST(SyntaxPrecedence, AndOrAreNary) {
  EXPECT_EQ(parse("a and b and c"), "(and a b c)");
  EXPECT_EQ(parse("a or b or c or d"), "(or a b c d)");
}

TEST(SyntaxPrecedence, ImpliesIsLowestAndRightAssociative) {
  EXPECT_EQ(parse("a implies b"), "(implies a b)");
  EXPECT_EQ(parse("a -> b"), "(implies a b)");
  EXPECT_EQ(parse("a implies b implies c"), "(implies a b c)");
  EXPECT_EQ(parse("a -> b -> c"), "(implies a b c)");
  EXPECT_EQ(parse("a or b implies c and d"), "(implies (or a b) (and c d))");
  EXPECT_EQ(parse("not a implies b"), "(implies (not a) b)");
}

TEST(SyntaxPrecedence, UntilReleaseBindTighterThanAndAndAssociateRight) {
  EXPECT_EQ(parse("a until b"), "(until a b)");
  EXPECT_EQ(parse("a release b"), "(release a b)");
  EXPECT_EQ(parse("a and b until c"), "(and a (until b c))");
  EXPECT_EQ(parse("a until b and c"), "(and (until a b) c)");
  EXPECT_EQ(parse("a until b or c"), "(or (until a b) c)");
  EXPECT_EQ(parse("a until b until c"), "(until a (until b c))");
  EXPECT_EQ(parse("a release b until c"), "(release a (until b c))");
}

TEST(SyntaxPrecedence, UnaryTemporalOperatorsBindTighterThanUntil) {
  EXPECT_EQ(parse("always a until b"), "(until (always a) b)");
  EXPECT_EQ(parse("a until eventually b"), "(until a (eventually b))");
  EXPECT_EQ(parse("next a = b"), "(next (= a b))");
  EXPECT_EQ(parse("always eventually a"), "(always (eventually a))");
  EXPECT_EQ(parse("eventually always next a"), "(eventually (always (next a)))");
  EXPECT_EQ(parse("not always a"), "(not (always a))");
}

TEST(SyntaxPrecedence, ArithmeticIsLeftAssociativeAndBindsTighterThanComparison) {
  EXPECT_EQ(parse("a + b = c - d"), "(= (sum a + b) (sum c - d))");
  EXPECT_EQ(parse("a - b - c"), "(sum a - b - c)");
  EXPECT_EQ(parse("a - b + c"), "(sum a - b + c)");
  EXPECT_EQ(parse("a - (b - c)"), "(sum a - (sum b - c))");
  EXPECT_EQ(parse("-a < - -1"), "(< (neg a) (neg (neg 1)))");
  EXPECT_EQ(parse("a - -1"), "(sum a - (neg 1))");
}

TEST(SyntaxPrecedence, EveryComparisonOperator) {
  EXPECT_EQ(parse("a = b"), "(= a b)");
  EXPECT_EQ(parse("a == b"), "(= a b)");
  EXPECT_EQ(parse("a != b"), "(!= a b)");
  EXPECT_EQ(parse("a < b"), "(< a b)");
  EXPECT_EQ(parse("a <= b"), "(<= a b)");
  EXPECT_EQ(parse("a > b"), "(> a b)");
  EXPECT_EQ(parse("a >= b"), "(>= a b)");
  EXPECT_EQ(parse("a>=b"), "(>= a b)");
}

TEST(SyntaxPrecedence, QuantifierBodyExtendsToTheEnd) {
  EXPECT_EQ(parse("forall r: a and b"), "(forall r (and a b))");
  EXPECT_EQ(parse("a and forall r: b or c"), "(and a (forall r (or b c)))");
  EXPECT_EQ(parse("a implies exists r: b"), "(implies a (exists r b))");
  EXPECT_EQ(parse("not forall r: b"), "(not (forall r b))");
  EXPECT_EQ(parse("(forall r: b) and c"), "(and (forall r b) c)");
}

TEST(SyntaxQuantifier, VariablesTypesAndSeparators) {
  EXPECT_EQ(parse("forall r in room: dirt(r) = 0"), "(forall r in room (= dirt(r) 0))");
  EXPECT_EQ(parse("exists r, s in room: r != s"), "(exists r s in room (!= r s))");
  EXPECT_EQ(parse("forall r. p(r)"), "(forall r p(r))");
  EXPECT_EQ(parse("forall r: exists s: r = s"), "(forall r (exists s (= r s)))");

  ParseResult r = parse_expression("forall  ra, sb in room : x");
  ASSERT_FALSE(r.error);
  const Syntax& q = *r.tree;
  EXPECT_EQ(q.kind, K::Forall);
  EXPECT_EQ(q.offset, 0u);
  ASSERT_EQ(q.vars.size(), 2u);
  EXPECT_EQ(q.var_offsets[0], 8u);
  EXPECT_EQ(q.var_offsets[1], 12u);
  EXPECT_EQ(q.type_name, "room");
  EXPECT_EQ(q.type_offset, 18u);
  EXPECT_EQ(q.kids[0]->offset, 25u);
}

// --- Brackets ------------------------------------------------------------------------------------

TEST(SyntaxBrackets, SquareBracketsGroupLikeParentheses) {
  EXPECT_EQ(parse("[a or b] and c"), "(and (or a b) c)");
  EXPECT_EQ(parse("(a or b) and c"), "(and (or a b) c)");
  EXPECT_EQ(parse("[(a)] and [[b]]"), "(and a b)");
  EXPECT_EQ(parse("a - [b + c]"), "(sum a - (sum b + c))");
  EXPECT_EQ(parse("not [a = b]"), "(not (= a b))");
}

TEST(SyntaxBrackets, MismatchedKindsAreErrors) {
  expect_error({"[a or b)", 7, "expected ']', found ')'"});
  expect_error({"(a or b]", 7, "expected ')', found ']'"});
}

// --- Names -----------------------------------------------------------------------------------------

TEST(SyntaxNames, HyphensJoinLettersOnly) {
  EXPECT_EQ(parse("robot-in = r1"), "(= robot-in r1)");
  EXPECT_EQ(parse("time-elapsed-since-request <= 10"), "(<= time-elapsed-since-request 10)");
  EXPECT_EQ(parse("dirt(r)-1"), "(sum dirt(r) - 1)");
  EXPECT_EQ(parse("x-1"), "(sum x - 1)");
  EXPECT_EQ(parse("a - b"), "(sum a - b)");
  EXPECT_EQ(parse("a-b"), "a-b");
  EXPECT_EQ(parse("room-2"), "(sum room - 2)");
  EXPECT_EQ(parse("a--b"), "(sum a - (neg b))");
  EXPECT_EQ(parse("_x1_y-z"), "_x1_y-z");
  // A hyphenated name that starts with a keyword is a name, not the keyword.
  EXPECT_EQ(parse("not-here and time-left > 0"), "(and not-here (> time-left 0))");
}

TEST(SyntaxNames, CallsTakeFormulasAsArguments) {
  EXPECT_EQ(parse("dirt(r1)"), "dirt(r1)");
  EXPECT_EQ(parse("dist(a, b) + 1"), "(sum dist(a,b) + 1)");
  EXPECT_EQ(parse("dirt(human-in) > 0"), "(> dirt(human-in) 0)");
  EXPECT_EQ(parse("f(a = b, g(c))"), "f((= a b),g(c))");
}

TEST(SyntaxNames, BuiltInWordsAreNames) {
  EXPECT_EQ(parse("true"), "true");
  EXPECT_EQ(parse("false or time > 3"), "(or false (> time 3))");
}

TEST(SyntaxNames, Offsets) {
  ParseResult r = parse_expression("  robot-in = r1 and dirt(r2) > 1");
  ASSERT_FALSE(r.error);
  const Syntax& a = *r.tree;
  ASSERT_EQ(a.kind, K::And);
  EXPECT_EQ(a.offset, 2u);
  const Syntax& eq = *a.kids[0];
  EXPECT_EQ(eq.offset, 2u);
  EXPECT_EQ(eq.kids[0]->offset, 2u);
  EXPECT_EQ(eq.kids[1]->offset, 13u);
  const Syntax& gt = *a.kids[1];
  EXPECT_EQ(gt.kids[0]->kind, K::Call);
  EXPECT_EQ(gt.kids[0]->offset, 20u);
  EXPECT_EQ(gt.kids[0]->kids[0]->offset, 25u);
  EXPECT_EQ(gt.kids[1]->value, 1);
  EXPECT_EQ(gt.kids[1]->offset, 31u);
}

TEST(SyntaxNames, IsKeyword) {
  for (const char* w : {"and", "or", "not", "implies", "forall", "exists", "in", "always", "eventually", "next",
                        "until", "release", "true", "false", "time", "sense"})
    EXPECT_TRUE(is_keyword(w)) << w;
  for (const char* w : {"robot-in", "r1", "t", "And", "nexts", "bool", ""}) EXPECT_FALSE(is_keyword(w)) << w;
}

// --- Errors --------------------------------------------------------------------------------------

TEST(SyntaxErrors, UnbalancedParentheses) {
  expect_error({"(a = b", 6, "expected ')', found end of text"});
  expect_error({"((a = b)", 8, "expected ')', found end of text"});
  expect_error({"a = b)", 5, "expected an operator or end of text, found ')'"});
  expect_error({"[a", 2, "expected ']', found end of text"});
  expect_error({"dirt(r1", 7, "expected ',' or ')', found end of text"});
  expect_error({"not (a and b", 12, "expected ')', found end of text"});
}

TEST(SyntaxErrors, MissingOperand) {
  expect_error({"", 0, "expected a term or formula, found end of text"});
  expect_error({"a =", 3, "expected a term or formula, found end of text"});
  expect_error({"a and", 5, "expected a term or formula, found end of text"});
  expect_error({"a and or b", 6, "expected a term or formula, found 'or'"});
  expect_error({"not", 3, "expected a term or formula, found end of text"});
  expect_error({"always implies b", 7, "expected a term or formula, found 'implies'"});
  expect_error({"a + * b", 4, "unexpected character '*'"});
  expect_error({"= b", 0, "expected a term or formula, found '='"});
  expect_error({"a until", 7, "expected a term or formula, found end of text"});
  expect_error({"()", 1, "expected a term or formula, found ')'"});
  expect_error({"f()", 2, "expected an argument, found ')'"});
  expect_error({"f(a,)", 4, "expected a term or formula, found ')'"});
  expect_error({"f(a b)", 4, "expected ',' or ')', found 'b'"});
}

TEST(SyntaxErrors, TwoOperandsWithoutOperator) {
  expect_error({"a b", 2, "expected an operator or end of text, found 'b'"});
  expect_error({"a = b c", 6, "expected an operator or end of text, found 'c'"});
  expect_error({"3r", 1, "expected an operator or end of text, found 'r'"});
  // Comparisons do not chain.
  expect_error({"a < b < c", 6, "expected an operator or end of text, found '<'"});
}

TEST(SyntaxErrors, UnexpectedCharacter) {
  expect_error({"a # b", 2, "unexpected character '#'"});
  expect_error({"#", 0, "unexpected character '#'"});
  expect_error({"dirt(r1) ? 1", 9, "unexpected character '?'"});
  expect_error({"a ! b", 2, "unexpected character '!' (write 'not' or '!=')"});
  expect_error({"a && b", 2, "unexpected character '&' (write 'and')"});
  expect_error({"a || b", 2, "unexpected character '|' (write 'or')"});
  expect_error({"a := b", 2, "expected an operator or end of text, found ':='"});
  // A non-ASCII character is shown whole, not as a broken byte.
  expect_error({"a \u2265 b", 2, "unexpected character '\u2265'"});
}

TEST(SyntaxErrors, Quantifiers) {
  expect_error({"forall r (a)", 9, "expected ':' after the quantified variables, found '('"});
  expect_error({"forall r", 8, "expected ':' after the quantified variables, found end of text"});
  expect_error({"exists r s: a", 9, "expected ':' after the quantified variables, found 's'"});
  expect_error({"forall : a", 7, "expected a variable name after 'forall', found ':'"});
  expect_error({"exists and: a", 7, "expected a variable name after 'exists', found 'and'"});
  expect_error({"forall r, : a", 10, "expected a variable name after 'forall', found ':'"});
  expect_error({"forall r in : a", 12, "expected a type name after 'in', found ':'"});
  expect_error({"forall r in room a", 17, "expected ':' after the quantified variables, found 'a'"});
  expect_error({"forall r:", 9, "expected a term or formula, found end of text"});
}

TEST(SyntaxErrors, KeywordsOutOfPlace) {
  expect_error({"a = forall", 4, "expected a term or formula, found 'forall'"});
  expect_error({"in", 0, "expected a term or formula, found 'in'"});
  expect_error({"a and sense", 6, "expected a term or formula, found 'sense'"});
}

TEST(SyntaxErrors, Integers) {
  EXPECT_EQ(parse("x = 1000000000"), "(= x 1000000000)");
  expect_error({"x = 1000000001", 4, "integer '1000000001' is too large"});
  expect_error({"x = 99999999999999999999999", 4, "integer '99999999999999999999999' is too large"});
}

// --- The paper's formulas ------------------------------------------------------------------------

TEST(SyntaxPaper, VacuumIntegrityConstraint) {
  EXPECT_EQ(parse("forall r: (not((robot-in=r)and(human-in=r)))"),
            "(forall r (not (and (= robot-in r) (= human-in r))))");
}

TEST(SyntaxPaper, DrinkIntegrityConstraint) {
  EXPECT_EQ(parse("always ((not(human-wants-drink=t)) or (time-elapsed-since-request<=10))"),
            "(always (or (not (= human-wants-drink t)) (<= time-elapsed-since-request 10)))");
}

TEST(SyntaxPaper, SearchControlRule) {
  EXPECT_EQ(parse("forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and "
                  "[next ((dirt(r)=d) and (not (human-in=r)))]))"),
            "(forall r (always (not (and (and (= robot-in r) (= dirt(r) d) (> d 0)) "
            "(next (and (= dirt(r) d) (not (= human-in r))))))))");
}

TEST(SyntaxPaper, SearchControlRuleAsPrintedHasOneBracketTooMany) {
  const std::string printed =
      "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)]] and "
      "[next ((dirt(r)=d) and (not (human-in=r)))]))";
  ParseResult r = parse_expression(printed);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, printed.find("]]") + 1);
  EXPECT_EQ(r.error->message, "expected ')', found ']'");
}

// --- Effects, signatures, instances --------------------------------------------------------------

TEST(SyntaxEffect, Assignment) {
  EffectParse e = parse_effect("dirt(r) := dirt(r) - 1");
  ASSERT_FALSE(e.error) << e.error->message;
  EXPECT_EQ(sexpr(*e.effect.target), "dirt(r)");
  EXPECT_EQ(sexpr(*e.effect.value), "(sum dirt(r) - 1)");
  EXPECT_EQ(e.effect.value->offset, 11u);

  EffectParse f = parse_effect("robot-in:=to");
  ASSERT_FALSE(f.error);
  EXPECT_EQ(sexpr(*f.effect.target), "robot-in");
  EXPECT_EQ(sexpr(*f.effect.value), "to");

  EffectParse g = parse_effect("human-wants-drink := false");
  ASSERT_FALSE(g.error);
  EXPECT_EQ(sexpr(*g.effect.value), "false");
}

TEST(SyntaxEffect, Errors) {
  auto err = [](std::string_view text) {
    EffectParse e = parse_effect(text);
    if (!e.error) return std::string("no error");
    EXPECT_FALSE(e.effect.target) << text;
    return std::to_string(e.error->offset) + ": " + e.error->message;
  };
  EXPECT_EQ(err("dirt(r) = dirt(r) - 1"), "8: expected ':=' after the assigned variable, found '='");
  EXPECT_EQ(err("dirt(r) :="), "10: expected a term or formula, found end of text");
  EXPECT_EQ(err(":= 1"), "0: expected a term or formula, found ':='");
  EXPECT_EQ(err("3 := 1"), "0: expected a state variable to assign to");
  EXPECT_EQ(err("dirt(r) := 1 2"), "13: expected an operator or end of text, found '2'");
}

TEST(SyntaxSignature, ActionWithNamedParameters) {
  SignatureParse s = parse_signature("robot-move(from: location, to: location)");
  ASSERT_FALSE(s.error) << s.error->message;
  EXPECT_EQ(s.signature.name, "robot-move");
  EXPECT_EQ(s.signature.name_offset, 0u);
  ASSERT_EQ(s.signature.params.size(), 2u);
  EXPECT_EQ(s.signature.params[0].name, "from");
  EXPECT_EQ(s.signature.params[0].type, "location");
  EXPECT_EQ(s.signature.params[0].offset, 11u);
  EXPECT_EQ(s.signature.params[1].name, "to");
  EXPECT_EQ(s.signature.params[1].type, "location");
  EXPECT_EQ(s.signature.params[1].offset, 27u);
}

TEST(SyntaxSignature, FunctionWithTypesOnly) {
  SignatureParse s = parse_signature("dirt(room)");
  ASSERT_FALSE(s.error);
  EXPECT_EQ(s.signature.name, "dirt");
  ASSERT_EQ(s.signature.params.size(), 1u);
  EXPECT_EQ(s.signature.params[0].name, "");
  EXPECT_EQ(s.signature.params[0].type, "room");
  EXPECT_EQ(s.signature.params[0].offset, 5u);

  SignatureParse n = parse_signature("robot-in");
  ASSERT_FALSE(n.error);
  EXPECT_EQ(n.signature.name, "robot-in");
  EXPECT_TRUE(n.signature.params.empty());

  SignatureParse p = parse_signature("near(x - room, y - location)");  // PDDL style
  ASSERT_FALSE(p.error);
  ASSERT_EQ(p.signature.params.size(), 2u);
  EXPECT_EQ(p.signature.params[1].name, "y");
  EXPECT_EQ(p.signature.params[1].type, "location");
}

TEST(SyntaxSignature, Errors) {
  auto err = [](std::string_view text) {
    SignatureParse s = parse_signature(text);
    if (!s.error) return std::string("no error");
    return std::to_string(s.error->offset) + ": " + s.error->message;
  };
  EXPECT_EQ(err(""), "0: expected a name, found end of text");
  EXPECT_EQ(err("always"), "0: expected a name, found 'always'");
  EXPECT_EQ(err("move("), "5: expected a parameter, found end of text");
  EXPECT_EQ(err("move()"), "5: expected a parameter, found ')'");
  EXPECT_EQ(err("move(to:)"), "8: expected a type name, found ')'");
  EXPECT_EQ(err("move(to: room"), "13: expected ',' or ')', found end of text");
  EXPECT_EQ(err("move(to: room) x"), "15: expected end of text, found 'x'");
  EXPECT_EQ(err("move x"), "5: expected '(' or end of text, found 'x'");
  EXPECT_EQ(err("move(3)"), "5: expected a parameter, found '3'");
}

TEST(SyntaxInstance, AgendaEntries) {
  InstanceParse m = parse_instance("move(r2)");
  ASSERT_FALSE(m.error);
  EXPECT_EQ(m.instance.name, "move");
  ASSERT_EQ(m.instance.args.size(), 1u);
  EXPECT_EQ(m.instance.args[0], "r2");
  EXPECT_EQ(m.instance.arg_offsets[0], 5u);

  InstanceParse w = parse_instance("watch-tv");
  ASSERT_FALSE(w.error);
  EXPECT_EQ(w.instance.name, "watch-tv");
  EXPECT_TRUE(w.instance.args.empty());

  InstanceParse two = parse_instance("carry(r1, r3)");
  ASSERT_FALSE(two.error);
  EXPECT_EQ(two.instance.args, (std::vector<std::string>{"r1", "r3"}));
  EXPECT_EQ(two.instance.arg_offsets, (std::vector<std::size_t>{6, 10}));
}

TEST(SyntaxInstance, Errors) {
  auto err = [](std::string_view text) {
    InstanceParse s = parse_instance(text);
    if (!s.error) return std::string("no error");
    return std::to_string(s.error->offset) + ": " + s.error->message;
  };
  EXPECT_EQ(err("move()"), "5: expected an object name, found ')'");
  EXPECT_EQ(err("move(r2"), "7: expected ',' or ')', found end of text");
  EXPECT_EQ(err("move(r2) now"), "9: expected end of text, found 'now'");
  EXPECT_EQ(err("(r2)"), "0: expected an action name, found '('");
  EXPECT_EQ(err("move r2"), "5: expected '(' or end of text, found 'r2'");
}

}  // namespace
}  // namespace cohabit::planner
