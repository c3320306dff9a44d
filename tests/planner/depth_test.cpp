// Tests that no formula, however deep or long, overflows the stack (issue 14, item 1): the
// parser reads flat chains of any length as one node and refuses trees higher than kMaxNesting
// with a located error; the binder keeps that limit through definitions and expands many
// quantified variables without recursion; every FormulaPool walk (evaluation, truth,
// progression, negation, end-of-timeline reading, printing) handles formulas far deeper than
// the call stack could. Big inputs are generated here, not committed.
#include <gtest/gtest.h>
#include <pthread.h>

#include <algorithm>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "planner/formula.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "planner/syntax.h"
#include "tests/planner/long_text.h"
#include "tests/planner/spec_builder.h"

namespace cohabit::planner {
namespace {

using test::chain;
using test::errors_of;
using test::household;
using test::repeat;
using test::SpecBuilder;
using test::T;

const std::string kTooDeep = "formula nested deeper than 1000 levels (the limit)";

constexpr std::size_t kLong = 50000;

// --- Parser --------------------------------------------------------------------------------------

TEST(DeepSyntax, FlatChainsOfAnyLengthAreOneNode) {
  struct Case {
    std::string text;
    Syntax::Kind kind;
  };
  const std::vector<Case> cases = {
      {chain("a", " and ", kLong), Syntax::Kind::And},
      {chain("a", " or ", kLong), Syntax::Kind::Or},
      {chain("a", " implies ", kLong), Syntax::Kind::Implies},
      {chain("a", " -> ", kLong), Syntax::Kind::Implies},
      {chain("1", " + ", kLong), Syntax::Kind::Sum},
      {chain("x", " - ", kLong), Syntax::Kind::Sum},
  };
  for (const Case& c : cases) {
    const ParseResult r = parse_expression(c.text);
    ASSERT_FALSE(r.error) << r.error->message;
    EXPECT_EQ(r.tree->kind, c.kind);
    EXPECT_EQ(r.tree->kids.size(), kLong);
    EXPECT_EQ(r.tree->height, 2u);
  }
  const ParseResult sum = parse_expression("a - b + c - d");
  ASSERT_FALSE(sum.error);
  EXPECT_EQ(sum.tree->minus, (std::vector<bool>{false, true, false, true}));
}

TEST(DeepSyntax, ParenthesesAndBracketsCostNothing) {
  for (const char* open_close : {"()", "[]"}) {
    const std::string text =
        repeat(std::string(1, open_close[0]), 20000) + "a = b" + repeat(std::string(1, open_close[1]), 20000);
    const ParseResult r = parse_expression(text);
    ASSERT_FALSE(r.error) << r.error->message;
    EXPECT_EQ(r.tree->kind, Syntax::Kind::Eq);
    EXPECT_EQ(r.tree->height, 2u);
  }
}

TEST(DeepSyntax, NestingPastTheLimitIsALocatedError) {
  // Each text nests far past the limit; the error points at the node that is one level too many.
  const std::vector<std::string> texts = {
      repeat("not ", kLong) + "a",
      repeat("next ", kLong) + "a",
      repeat("always ", kLong) + "a",
      repeat("eventually ", kLong) + "a",
      chain("a", " until ", kLong),
      chain("a", " release ", kLong),
      "x = " + repeat("- ", kLong) + "1",
      repeat("dirt(", 10000) + "r" + repeat(")", 10000) + " = 0",
      repeat("(a and ", 10000) + "a" + repeat(")", 10000),
      repeat("(1 + ", 10000) + "1" + repeat(")", 10000) + " = 0",
      repeat("forall x: ", 10000) + "a",
  };
  for (const std::string& text : texts) {
    const ParseResult r = parse_expression(text);
    ASSERT_TRUE(r.error) << text.substr(0, 40);
    EXPECT_EQ(r.error->message, kTooDeep) << text.substr(0, 40);
    EXPECT_LT(r.error->offset, text.size());
  }
}

TEST(DeepSyntax, TheLimitItselfParses) {
  // not^998 (a = b): 998 + the comparison + its leaf = 1000 nodes on the longest path.
  const ParseResult at = parse_expression(repeat("not ", kMaxNesting - 2) + "a = b");
  ASSERT_FALSE(at.error) << at.error->message;
  EXPECT_EQ(at.tree->height, kMaxNesting);
  const std::string over = repeat("not ", kMaxNesting - 1) + "a = b";
  const ParseResult r = parse_expression(over);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->message, kTooDeep);
  EXPECT_EQ(r.error->offset, 0u);  // the outermost `not` is the 1001st level
}

TEST(DeepSyntax, EffectsAreReadWithTheSameParser) {
  const EffectParse e = parse_effect("dirt(r) := " + chain("1", " + ", kLong));
  ASSERT_FALSE(e.error) << e.error->message;
  EXPECT_EQ(e.effect.value->kids.size(), kLong);
  const EffectParse deep = parse_effect("dirt(r) := " + repeat("-", kLong) + "1");
  ASSERT_TRUE(deep.error);
  EXPECT_EQ(deep.error->message, kTooDeep);
}

// --- Binder --------------------------------------------------------------------------------------

TEST(DeepBinding, FlatChainsGroundAndMeanWhatTheySay) {
  SpecBuilder b = household();
  b.init("dirt(r1)", "1");
  // 50 000 times dirt(r1): 50 000 in the initial state.
  b.goal("sum", chain("dirt(r1)", " + ", kLong) + " = 50000", 0.25);
  b.goal("implies", chain("dirt(r1) = 1", " implies ", kLong - 1) + " implies dirt(r2) = 1", 0.25);
  b.goal("or", chain("dirt(r2) = 1", " or ", kLong) + " or dirt(r1) = 1", 0.25);
  b.goal("and", chain("dirt(r1) = 1", " and ", kLong), 0.25);
  Diagnostics d;
  const auto p = b.ground(d);
  ASSERT_TRUE(p) << d.format();
  const std::vector<Value>& s = p->initial_states[0].values;
  EXPECT_TRUE(p->pool.holds(p->goals[0].formula, s, 0, *p));
  EXPECT_FALSE(p->pool.holds(p->goals[1].formula, s, 0, *p));  // ... implies dirt(r2) = 1, and dirt(r2) is 0
  EXPECT_TRUE(p->pool.holds(p->goals[2].formula, s, 0, *p));
  EXPECT_TRUE(p->pool.holds(p->goals[3].formula, s, 0, *p));
  EXPECT_GT(p->formula_text(p->goals[0].formula).size(), 9 * kLong);
}

TEST(DeepBinding, DefinitionsCountTowardsTheLimit) {
  SpecBuilder b = household();
  // def0 = (robot-in = dock); def_i = def_{i-1}: each use is one level, the comparison two.
  b.definition("def0", "robot-in = dock");
  b.definition("def1", T("def0", 9, 5));
  for (std::size_t i = 2; i < 1200; ++i) b.definition("def" + std::to_string(i), "def" + std::to_string(i - 1));
  b.goal("at", "def997", 0.5);  // 998 uses (def997 ... def0) and the comparison's 2 levels: 1000
  b.goal("over", "def998", 0.5);
  // Reported where the nesting goes past the limit: the use of def0 in def1.
  EXPECT_EQ(errors_of(b), (std::vector<std::string>{"9:5: " + kTooDeep + " once definition 'def0' is expanded"}));
}

TEST(DeepBinding, DefinitionsThatReferToThemselvesNameTheCycle) {
  SpecBuilder b = household();
  b.definition("a", T("b", 5, 3));
  b.definition("b", T("c and a", 6, 3));
  b.definition("c", "robot-in = dock");
  b.goal("g", T("a", 7, 10), 1.0);
  EXPECT_EQ(errors_of(b), (std::vector<std::string>{"6:9: definition 'a' refers to itself (a -> b -> a)"}));
}

TEST(DeepBinding, ManyQuantifiedVariablesExpandWithoutRecursion) {
  SpecBuilder b = household();
  b.type("one").objects("one", {"o1"});
  std::string vars = "x0";
  for (std::size_t i = 1; i < 2 * kLong; ++i) vars += ", x" + std::to_string(i);
  b.goal("g", "forall " + vars + " in one: robot-in = dock", 1.0);
  Diagnostics d;
  const auto p = b.ground(d);
  ASSERT_TRUE(p) << d.format();
  EXPECT_TRUE(p->pool.holds(p->goals[0].formula, p->initial_states[0].values, 0, *p));
}

// --- FormulaPool walks on formulas deeper than any call stack ------------------------------------

/// One integer slot, no functions with arguments; names for printing.
struct OneSlot : SlotResolver, FormulaPool::Namer {
  SlotId slot_of(std::int32_t, std::span<const Value>) const override { return -1; }
  std::size_t arity(std::int32_t) const override { return 0; }
  std::string slot_name(SlotId) const override { return "x"; }
  std::string function_name(std::int32_t) const override { return "f"; }
  std::string value_name(TermId, Value v) const override { return std::to_string(v); }
};

constexpr int kDeep = 300000;  // recursing this deep overflowed an 8 MB stack

TEST(DeepPool, ATermChainEvaluatesAndPrints) {
  FormulaPool pool;
  const OneSlot ctx;
  TermId t = pool.slot(0);
  for (int i = 1; i < kDeep; ++i) t = pool.add(t, pool.slot(0));
  const std::vector<Value> state{2};
  EXPECT_EQ(pool.eval(t, state, 0, ctx), 2 * kDeep);
  EXPECT_EQ(pool.term_to_string(t, ctx).size(), 4u * kDeep - 3);
  const FormulaId f = pool.cmp(CmpOp::Eq, t, pool.constant(2 * kDeep));
  EXPECT_TRUE(pool.holds(f, state, 0, ctx));
  EXPECT_EQ(pool.reads(f, ctx).size(), 1u);
}

TEST(DeepPool, DeepTemporalFormulasProgressNegateAndPrint) {
  FormulaPool pool;
  const OneSlot ctx;
  const FormulaId p = pool.cmp(CmpOp::Eq, pool.slot(0), pool.constant(1));
  // always eventually always eventually ... p: no two alike operators touch, nothing collapses.
  FormulaId f = p;
  for (int i = 0; i < kDeep; ++i) f = i % 2 ? pool.always(f) : pool.eventually(f);
  const std::vector<Value> yes{1}, no{0};
  EXPECT_TRUE(pool.holds(f, yes, 0, ctx));
  EXPECT_FALSE(pool.holds(f, no, 0, ctx));
  EXPECT_TRUE(pool.holds_at_end(f));  // the outermost operator is `always`
  const FormulaId g = pool.negate(f);  // eventually always ... x != 1
  EXPECT_TRUE(pool.holds(g, no, 0, ctx));
  EXPECT_FALSE(pool.holds_at_end(g));
  EXPECT_EQ(pool.negate(g), f);
  EXPECT_NE(pool.progress(f, yes, 0, ctx), FormulaPool::kFalse);
  EXPECT_EQ(pool.to_string(f, ctx).size() + 1, pool.to_string(g, ctx).size());  // `=` became `!=`
}

TEST(DeepPool, DeepUntilAndNextChains) {
  FormulaPool pool;
  const OneSlot ctx;
  const FormulaId p = pool.cmp(CmpOp::Eq, pool.slot(0), pool.constant(1));
  const FormulaId q = pool.cmp(CmpOp::Eq, pool.slot(0), pool.constant(2));
  FormulaId u = q;
  for (int i = 0; i < kDeep; ++i) u = pool.until(p, u);
  const std::vector<Value> one{1}, two{2}, three{3};
  EXPECT_TRUE(pool.holds(u, two, 0, ctx));
  EXPECT_EQ(pool.progress(u, two, 0, ctx), FormulaPool::kTrue);
  EXPECT_EQ(pool.progress(u, three, 0, ctx), FormulaPool::kFalse);
  EXPECT_FALSE(pool.holds_at_end(u));
  const FormulaId r = pool.negate(u);  // x != 1 release (x != 1 release ... x != 2)
  EXPECT_FALSE(pool.holds(r, two, 0, ctx));
  EXPECT_TRUE(pool.holds_at_end(r));
  FormulaId n = p;
  for (int i = 0; i < kDeep; ++i) n = pool.next(n);
  EXPECT_TRUE(pool.holds(n, one, 0, ctx));
  EXPECT_TRUE(pool.holds_at_end(pool.negate(n)));
}

TEST(DeepPool, AlternatingConjunctionsAndDisjunctions) {
  FormulaPool pool;
  const OneSlot ctx;
  // p_i: x != i. f = p_0 and (p_1 or (p_2 and (p_3 or ...))), true where x is 0 or large.
  FormulaId f = pool.cmp(CmpOp::Ne, pool.slot(0), pool.constant(kDeep));
  for (int i = kDeep - 1; i >= 0; --i) {
    const FormulaId pi = pool.cmp(CmpOp::Ne, pool.slot(0), pool.constant(i));
    f = i % 2 ? pool.disj(pi, f) : pool.conj(pi, f);
  }
  EXPECT_TRUE(pool.holds(f, std::vector<Value>{-1}, 0, ctx));
  EXPECT_FALSE(pool.holds(f, std::vector<Value>{0}, 0, ctx));
  EXPECT_TRUE(pool.holds_at_end(f));
  const FormulaId g = pool.negate(f);
  EXPECT_TRUE(pool.holds(g, std::vector<Value>{0}, 0, ctx));
  EXPECT_EQ(pool.always(f), pool.progress(pool.always(f), std::vector<Value>{-1}, 0, ctx));
  EXPECT_GT(pool.to_string(f, ctx).size(), 10u * kDeep);
}

// --- The stack a formula at the limit takes ------------------------------------------------------

/// Runs `fn` on a thread whose stack is `bytes` (std::thread cannot choose; a sweep's workers are
/// std::threads, which glibc gives RLIMIT_STACK: 8 MB by default, 2 MB when it is unlimited).
/// Returns what `fn` threw, if anything.
std::exception_ptr on_stack(std::size_t bytes, const std::function<void()>& fn) {
  struct Job {
    const std::function<void()>* fn;
    std::exception_ptr error;
  } job{&fn, nullptr};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, bytes);
  pthread_t thread;
  const int rc = pthread_create(
      &thread, &attr,
      [](void* p) -> void* {
        auto* j = static_cast<Job*>(p);
        try {
          (*j->fn)();
        } catch (...) {
          j->error = std::current_exception();
        }
        return nullptr;
      },
      &job);
  pthread_attr_destroy(&attr);
  EXPECT_EQ(rc, 0);
  if (rc == 0) pthread_join(thread, nullptr);
  return job.error;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kThreadStack = 8u << 20;  // AddressSanitizer's frames are larger: the default 8 MB
#else
constexpr std::size_t kThreadStack = 2u << 20;  // the smallest default a std::thread gets
#endif

/// The household with formulas nested exactly to the limit in every way the binder recurses:
/// prefix operators, negations, calls, brackets around conjunctions and sums, until chains,
/// quantifiers and definitions.
SpecBuilder at_the_limit() {
  constexpr std::size_t n = kMaxNesting;
  SpecBuilder b = household();
  b.type("one").objects("one", {"o1"});
  b.function("nxt(location)", "location");  // object-valued, for nested calls
  for (const char* o : {"r1", "r2", "r3", "dock"}) b.init(std::string("nxt(") + o + ")", "dock");
  b.definition("def0", "robot-in = dock");
  for (std::size_t i = 1; i < n; ++i) b.definition("def" + std::to_string(i), "def" + std::to_string(i - 1));
  const std::vector<std::string> goals = {
      repeat("not ", n - 2) + "robot-in = dock",
      "dirt(r1) = " + repeat("-", n - 2) + "0",
      "robot-in = " + repeat("nxt(", n - 2) + "dock" + repeat(")", n - 2),
      repeat("(robot-in = dock and ", (n - 2) / 2) + "robot-in = dock" + repeat(")", (n - 2) / 2),
      "dirt(r1) = " + repeat("(1 + ", (n - 2) / 2) + "1" + repeat(")", (n - 2) / 2),
      repeat("exists x in one: ", n - 2) + "robot-in = dock",
      "def" + std::to_string(n - 3),
  };
  for (const std::string& g : goals) b.goal("g", g, 1.0 / static_cast<double>(goals.size()));
  b.constraint("until", chain("robot-in != r1", " until ", (n - 1) / 2 + 1));
  b.constraint("always", repeat("always next ", (n - 2) / 2) + "robot-in != r2");
  return b;
}

TEST(DeepStack, FormulasAtTheLimitGroundOnASmallThreadStack) {
  const SpecBuilder b = at_the_limit();
  Diagnostics d;
  std::unique_ptr<Problem> p;
  const std::exception_ptr error = on_stack(kThreadStack, [&] {
    p = b.ground(d);
    if (!p) return;
    for (const Goal& g : p->goals) (void)p->pool.holds(g.formula, p->initial_states[0].values, 0, *p);
    (void)p->pool.progress(p->constraint, p->initial_states[0].values, 0, *p);
    (void)p->formula_text(p->constraint);
  });
  EXPECT_FALSE(error);
  ASSERT_TRUE(p) << d.format();
  EXPECT_EQ(p->goals.size(), 7u);
}

TEST(DeepStack, APlanThatBranchesAThousandTimesDeepPrintsOnASmallStack) {
  // A coin the robot flips and sees every minute, 1000 times: the policy branches at every level
  // (the two beliefs of a level lead to the same two of the next), and the printer followed each
  // branch with two frames of recursion.
  constexpr int kFlips = 1000;
  SpecBuilder b;
  b.function("coin", "bool").function("count", "int 0..1000");
  ActionSpec& flip = b.robot_action("flip", "1");
  SpecBuilder::outcome(flip, 0.5, {"coin := true", "count := count + 1"});
  SpecBuilder::outcome(flip, 0.5, {"coin := false", "count := count + 1"});
  flip.observations.push_back({T("sense coin", 5, 1), std::nullopt});
  b.goal("done", "count = 1000", 1.0);
  b.spec.horizon = test::N(kFlips, 7, 10);
  const auto p = test::ground_ok(b);
  ASSERT_TRUE(p);
  Search s(*p, SearchOptions{});
  s.solve();
  const Policy policy = extract_policy(s);
  ASSERT_EQ(policy.nodes.size(), 2u * kFlips + 1);
  std::string text;
  EXPECT_FALSE(on_stack(256u << 10, [&] { text = format_plan(policy, s.space()); }));
  // Each level below the root: two `if` lines, its two nodes, and the second node's two `if`
  // lines with a goto each (the last level: two `if` lines and two successes).
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 8 * kFlips - 3) << text.substr(0, 2000);
  EXPECT_NE(text.find("\n" + std::string(4 * kFlips, ' ') + std::to_string(2 * kFlips - 1) + ": success"),
            std::string::npos);
}

}  // namespace
}  // namespace cohabit::planner
