// Tests of grounded formulas (planner/formula.h via planner/grounding.h): evaluation of terms and
// comparisons, quantifier expansion and type inference, negation normal form, simplification and
// interning, TLplan progression over hand-made state sequences, and finite-trace acceptance.

#include "planner/formula.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "planner/grounding.h"
#include "tests/planner/spec_builder.h"

namespace cohabit::planner {
namespace {

using test::household;
using test::SpecBuilder;
using State = std::vector<Value>;

/// Grounds formulas as constraints of the household problem (constraints may be temporal and have
/// free variables) and runs them over states.
class FormulaTest : public ::testing::Test {
 protected:
  /// Grounds `formulas` together, so equal formulas get equal ids.
  std::vector<FormulaId> ground(const std::vector<std::string>& formulas, SpecBuilder b = household()) {
    for (std::size_t i = 0; i < formulas.size(); ++i) b.constraint(std::string("c").append(std::to_string(i)), formulas[i]);
    Diagnostics d;
    p = b.ground(d);
    EXPECT_TRUE(d.ok()) << d.format();
    std::vector<FormulaId> out;
    if (!p) {  // keep the fixture usable so the test fails instead of crashing
      Diagnostics none;
      p = household().ground(none);
      return std::vector<FormulaId>(formulas.size(), FormulaPool::kTrue);
    }
    for (const NamedFormula& c : p->constraints) {
      // The grounder makes a state-formula constraint hold in every state (`always`); the tests
      // want the formula as written.
      FormulaId f = c.formula;
      if (!mentions_temporal_word(c.text) && p->pool.node(f).op == FormulaOp::Always) f = p->pool.node(f).a;
      out.push_back(f);
    }
    return out;
  }
  static bool mentions_temporal_word(const std::string& text) {
    for (const char* w : {"always", "eventually", "next", "until", "release"})
      if (text.find(w) != std::string::npos) return true;
    return false;
  }
  FormulaId ground1(const std::string& formula) { return ground({formula})[0]; }

  FormulaPool& pool() { return p->pool; }

  SlotId slot(const std::string& name) const {
    for (std::size_t s = 0; s < p->slots.size(); ++s)
      if (p->slots[s].name == name) return static_cast<SlotId>(s);
    ADD_FAILURE() << "no slot " << name;
    return 0;
  }
  Value value(const std::string& v) const {
    for (std::size_t o = 0; o < p->objects.size(); ++o)
      if (p->objects[o] == v) return static_cast<Value>(o);
    if (v == "true") return 1;
    if (v == "false") return 0;
    return std::stoi(v);
  }
  /// The initial state with some slots changed: state({{"dirt(r1)", "2"}, {"robot-in", "r1"}}).
  State state(std::initializer_list<std::pair<std::string, std::string>> changes) const {
    State s = p->initial_states.at(0).values;
    for (const auto& [slot_name, v] : changes) s[static_cast<std::size_t>(slot(slot_name))] = value(v);
    return s;
  }

  bool holds(FormulaId f, const State& s, Time t = 0) const { return p->pool.holds(f, s, t, *p); }
  Value eval(TermId term, const State& s, Time t = 0) const { return p->pool.eval(term, s, t, *p); }

  /// Progresses `f` through `states`, the i-th at time t0 + i * dt.
  FormulaId run(FormulaId f, const std::vector<State>& states, Time t0 = 0, Time dt = 1) {
    Time t = t0;
    for (const State& s : states) {
      f = p->pool.progress(f, s, t, *p);
      t += dt;
    }
    return f;
  }
  /// Whether the finite timeline `states` satisfies `f`.
  bool accepts(FormulaId f, const std::vector<State>& states, Time t0 = 0, Time dt = 1) {
    const FormulaId rest = run(f, states, t0, dt);
    return rest != FormulaPool::kFalse && p->pool.holds_at_end(rest);
  }

  std::string text(FormulaId f) const { return p->formula_text(f); }

  std::unique_ptr<Problem> p;
};

constexpr FormulaId kT = FormulaPool::kTrue;
constexpr FormulaId kF = FormulaPool::kFalse;

// --- The problem itself ------------------------------------------------------------------------

TEST_F(FormulaTest, HouseholdLayout) {
  ground({});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->objects, (std::vector<std::string>{"r1", "r2", "r3", "dock"}));
  ASSERT_EQ(p->slots.size(), 7u);
  EXPECT_EQ(slot("robot-in"), 0);
  EXPECT_EQ(slot("human-in"), 1);
  EXPECT_EQ(slot("dirt(r1)"), 2);
  EXPECT_EQ(slot("dirt(r3)"), 4);
  EXPECT_EQ(slot("human-wants-drink"), 5);
  EXPECT_EQ(slot("request-time"), 6);
  EXPECT_EQ(state({}), (State{3, 0, 0, 0, 0, 0, 0}));
}

// --- Evaluation ----------------------------------------------------------------------------------

TEST_F(FormulaTest, EveryComparisonOperatorOnNumbers) {
  const auto f = ground({"dirt(r1) = 2", "dirt(r1) != 2", "dirt(r1) < 2", "dirt(r1) <= 2", "dirt(r1) > 2",
                         "dirt(r1) >= 2", "2 = dirt(r1)", "2 < dirt(r1)"});
  for (int v = 0; v <= 3; ++v) {
    const State s = state({{"dirt(r1)", std::to_string(v)}});
    EXPECT_EQ(holds(f[0], s), v == 2) << v;
    EXPECT_EQ(holds(f[1], s), v != 2) << v;
    EXPECT_EQ(holds(f[2], s), v < 2) << v;
    EXPECT_EQ(holds(f[3], s), v <= 2) << v;
    EXPECT_EQ(holds(f[4], s), v > 2) << v;
    EXPECT_EQ(holds(f[5], s), v >= 2) << v;
    EXPECT_EQ(holds(f[6], s), 2 == v) << v;
    EXPECT_EQ(holds(f[7], s), 2 < v) << v;
  }
}

TEST_F(FormulaTest, ObjectAndBooleanComparisons) {
  const auto f = ground({"robot-in = r1", "robot-in != r1", "robot-in = human-in", "human-wants-drink",
                         "not human-wants-drink", "human-wants-drink = t", "human-wants-drink = f",
                         "human-wants-drink = true", "human-wants-drink != false"});
  const State a = state({{"robot-in", "r1"}, {"human-in", "r1"}, {"human-wants-drink", "true"}});
  const State b = state({{"robot-in", "dock"}, {"human-in", "r1"}});
  EXPECT_TRUE(holds(f[0], a));
  EXPECT_FALSE(holds(f[0], b));
  EXPECT_FALSE(holds(f[1], a));
  EXPECT_TRUE(holds(f[1], b));
  EXPECT_TRUE(holds(f[2], a));
  EXPECT_FALSE(holds(f[2], b));
  for (FormulaId g : {f[3], f[5], f[7], f[8]}) {
    EXPECT_TRUE(holds(g, a));
    EXPECT_FALSE(holds(g, b));
  }
  for (FormulaId g : {f[4], f[6]}) {
    EXPECT_FALSE(holds(g, a));
    EXPECT_TRUE(holds(g, b));
  }
  // A boolean variable used as a formula is `= true`; `t` and `true` are the same constant.
  EXPECT_EQ(f[3], f[5]);
  EXPECT_EQ(f[3], f[7]);
  EXPECT_EQ(f[4], pool().negate(f[3]));
}

TEST_F(FormulaTest, Arithmetic) {
  const auto f = ground({"dirt(r1) + dirt(r2) = 3", "dirt(r1) - dirt(r2) = -1", "request-time - 3 - 2 = 5",
                         "request-time - (3 - 2) = 9", "-dirt(r1) = -1", "dirt(r1) + 1 = dirt(r2)",
                         "request-time - dirt(r1) - dirt(r2) = 7"});
  const State s = state({{"dirt(r1)", "1"}, {"dirt(r2)", "2"}, {"request-time", "10"}});
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_TRUE(holds(f[i], s)) << i << ": " << text(f[i]);
  const State z = state({});
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_FALSE(holds(f[i], z)) << i << ": " << text(f[i]);
  // Terms evaluate as written, left to right.
  const FormulaNode& n = pool().node(f[2]);
  ASSERT_EQ(n.op, FormulaOp::Cmp);
  EXPECT_EQ(eval(n.a, s), 5);
  EXPECT_EQ(eval(n.a, z), -5);
}

TEST_F(FormulaTest, ConstantsFold) {
  const auto f = ground({"1 + 2 = 3", "2 < 1", "dirt(r1) + 0 = dirt(r1)", "dirt(r1) < dirt(r1)", "3 - 5 = -2",
                         "r1 = r1", "r1 = r2", "robot-in = robot-in", "true", "false", "not (1 = 1)"});
  EXPECT_EQ(f[0], kT);
  EXPECT_EQ(f[1], kF);
  EXPECT_EQ(f[2], kT);
  EXPECT_EQ(f[3], kF);
  EXPECT_EQ(f[4], kT);
  EXPECT_EQ(f[5], kT);
  EXPECT_EQ(f[6], kF);
  EXPECT_EQ(f[7], kT);
  EXPECT_EQ(f[8], kT);
  EXPECT_EQ(f[9], kF);
  EXPECT_EQ(f[10], kF);
}

TEST_F(FormulaTest, Time) {
  const auto f = ground({"time >= 5", "time - request-time <= 10", "time-elapsed-since-request <= 10",
                         "time = 7 implies dirt(r1) = 0"});
  const State s = state({{"request-time", "3"}});
  EXPECT_FALSE(holds(f[0], s, 4));
  EXPECT_TRUE(holds(f[0], s, 5));
  EXPECT_TRUE(holds(f[1], s, 13));
  EXPECT_FALSE(holds(f[1], s, 14));
  // A definition is inlined: the same formula.
  EXPECT_EQ(f[1], f[2]);
  EXPECT_TRUE(pool().node(f[0]).mentions_time);
  EXPECT_TRUE(pool().node(f[1]).mentions_time);
  EXPECT_TRUE(pool().node(f[3]).mentions_time);
  EXPECT_FALSE(pool().node(f[3]).temporal);
  const State dirty = state({{"dirt(r1)", "1"}});
  EXPECT_TRUE(holds(f[3], dirty, 6));
  EXPECT_FALSE(holds(f[3], dirty, 7));
}

TEST_F(FormulaTest, FunctionOfAStateVariable) {
  const auto f = ground({"dirt(human-in) > 0", "dirt(robot-in) = 0"});
  EXPECT_EQ(pool().term(pool().node(f[0]).a).op, TermOp::DynSlot);
  EXPECT_TRUE(holds(f[0], state({{"human-in", "r2"}, {"dirt(r2)", "1"}})));
  EXPECT_FALSE(holds(f[0], state({{"human-in", "r3"}, {"dirt(r2)", "1"}})));
  // Out of the parameter type (the dock is no room): reads as 0.
  EXPECT_FALSE(holds(f[0], state({{"human-in", "dock"}, {"dirt(r2)", "1"}})));
  EXPECT_TRUE(holds(f[1], state({{"robot-in", "dock"}, {"dirt(r1)", "3"}})));
  EXPECT_EQ(text(f[0]), "dirt(human-in) > 0");
}

TEST_F(FormulaTest, Printing) {
  const auto f = ground({"robot-in = r1", "human-wants-drink", "dirt(r2) >= 2", "time - request-time <= 10",
                         "always next robot-in != dock", "dirt(r1) - (dirt(r2) + 1) = 0"});
  EXPECT_EQ(text(f[0]), "robot-in = r1");
  EXPECT_EQ(text(f[1]), "human-wants-drink = true");
  EXPECT_EQ(text(f[2]), "dirt(r2) >= 2");
  EXPECT_EQ(text(f[3]), "time - request-time <= 10");
  EXPECT_EQ(text(f[4]), "always next robot-in != dock");
  EXPECT_EQ(text(f[5]), "dirt(r1) - (dirt(r2) + 1) = 0");
}

// --- Quantifiers ---------------------------------------------------------------------------------

TEST_F(FormulaTest, ForallAndExistsExpandOverTheInferredType) {
  const auto f = ground({"forall r: dirt(r) = 0", "dirt(r1) = 0 and dirt(r2) = 0 and dirt(r3) = 0",
                         "exists r: dirt(r) > 0", "dirt(r1) > 0 or dirt(r2) > 0 or dirt(r3) > 0",
                         "forall r in room: dirt(r) = 0", "exists r in room: dirt(r) > 0"});
  EXPECT_EQ(f[0], f[1]);
  EXPECT_EQ(f[2], f[3]);
  EXPECT_EQ(f[0], f[4]);
  EXPECT_EQ(f[2], f[5]);
  EXPECT_EQ(pool().node(f[0]).op, FormulaOp::And);
  EXPECT_EQ(pool().children(f[0]).size(), 3u);
  EXPECT_EQ(pool().node(f[2]).op, FormulaOp::Or);
}

TEST_F(FormulaTest, ComparisonWithAnObjectVariableInfersItsType) {
  const auto f = ground({"forall r: robot-in != r", "forall r in location: robot-in != r",
                         "exists r: human-in = r"});
  EXPECT_EQ(f[0], f[1]);
  EXPECT_EQ(pool().children(f[0]).size(), 4u);  // r1 r2 r3 dock
  EXPECT_EQ(pool().children(f[2]).size(), 4u);
  EXPECT_FALSE(holds(f[0], state({})));
  EXPECT_TRUE(holds(f[2], state({{"human-in", "dock"}})));
}

TEST_F(FormulaTest, UsesOfDifferentTypesIntersect) {
  // r is dirt's argument (a room) and compared with robot-in (a location): r ranges over rooms.
  const auto f = ground({"forall r: robot-in = r implies dirt(r) = 0", "forall r: dirt(r) = 0 or robot-in != r",
                         "forall r in room: robot-in = r implies dirt(r) = 0",
                         "forall r in location: robot-in = r implies dirt(r) = 0"});
  EXPECT_EQ(f[0], f[1]);
  EXPECT_EQ(f[0], f[2]);
  EXPECT_NE(f[0], f[3]);
  EXPECT_EQ(pool().children(f[0]).size(), 3u);
  EXPECT_EQ(pool().children(f[3]).size(), 4u);
  // dirt(dock) is out of dirt's type and reads as 0, so the `in location` version means the same.
  for (const char* at : {"r1", "r2", "dock"}) {
    for (int d = 0; d <= 1; ++d) {
      const State s = state({{"robot-in", at}, {"dirt(r1)", std::to_string(d)}});
      EXPECT_EQ(holds(f[0], s), holds(f[3], s)) << at << d;
    }
  }
  EXPECT_FALSE(holds(f[0], state({{"robot-in", "r1"}, {"dirt(r1)", "1"}})));
  EXPECT_TRUE(holds(f[0], state({{"robot-in", "r2"}, {"dirt(r1)", "1"}})));
}

TEST_F(FormulaTest, TypeTests) {
  const auto f = ground({"room(r1)", "room(dock)", "location(r1)", "room(robot-in)",
                         "exists r in room: robot-in = r", "forall r in location: room(r) implies dirt(r) = 0",
                         "forall r in room: dirt(r) = 0", "not room(human-in)"});
  EXPECT_EQ(f[0], kT);
  EXPECT_EQ(f[1], kF);
  EXPECT_EQ(f[2], kT);
  EXPECT_EQ(f[3], f[4]);
  EXPECT_EQ(f[5], f[6]);
  EXPECT_TRUE(holds(f[3], state({{"robot-in", "r2"}})));
  EXPECT_FALSE(holds(f[3], state({{"robot-in", "dock"}})));
  EXPECT_TRUE(holds(f[7], state({{"human-in", "dock"}})));
  EXPECT_FALSE(holds(f[7], state({{"human-in", "r3"}})));
}

TEST_F(FormulaTest, IntegerAndBooleanQuantifiers) {
  const auto f = ground({"exists d: dirt(r1) = d and d >= 2", "dirt(r1) = 2 or dirt(r1) = 3",
                         "exists b in bool: human-wants-drink = b", "forall d: dirt(r2) = d implies d < 3",
                         "dirt(r2) != 3"});
  EXPECT_EQ(f[0], f[1]);
  EXPECT_TRUE(holds(f[2], state({})));
  EXPECT_TRUE(holds(f[2], state({{"human-wants-drink", "true"}})));
  EXPECT_EQ(f[3], f[4]);
}

TEST_F(FormulaTest, SeveralVariablesAndNesting) {
  const auto f = ground({"exists r, s in room: dirt(r) = 1 and dirt(s) = 2",
                         "forall r: exists s: dirt(r) <= dirt(s) and robot-in != s"});
  EXPECT_TRUE(holds(f[0], state({{"dirt(r3)", "1"}, {"dirt(r2)", "2"}})));
  EXPECT_FALSE(holds(f[0], state({{"dirt(r3)", "1"}})));
  // s ranges over rooms (dirt's argument and compared with robot-in): some room other than the
  // robot's is at least as dirty as every room.
  EXPECT_TRUE(holds(f[1], state({{"robot-in", "r1"}, {"dirt(r2)", "3"}})));
  EXPECT_FALSE(holds(f[1], state({{"robot-in", "r2"}, {"dirt(r2)", "3"}})));
}

TEST_F(FormulaTest, VariableComparedWithAnotherVariableRangesOverItsWholeDomain) {
  // s is inferred from human-in (a location); comparing it with r must not narrow it to the type of
  // r's current value (r1 is a room, but s must still reach the dock).
  const auto f = ground({"exists r: exists s: robot-in = r and human-in = s and r != s",
                         "forall r: robot-in = r implies r != dock", "robot-in != dock"});
  EXPECT_TRUE(holds(f[0], state({{"robot-in", "r1"}, {"human-in", "dock"}})));
  EXPECT_TRUE(holds(f[0], state({{"robot-in", "dock"}, {"human-in", "r2"}})));
  EXPECT_FALSE(holds(f[0], state({{"robot-in", "r2"}, {"human-in", "r2"}})));
  // r = dock is the only instance that can fail.
  EXPECT_EQ(f[1], f[2]);
}

TEST_F(FormulaTest, InnerQuantifierHidesOuterVariable) {
  const auto f = ground({"forall r: dirt(r) = 0 and exists r: robot-in = r",
                         "(forall r: dirt(r) = 0) and (exists r: robot-in = r)"});
  EXPECT_EQ(f[0], f[1]);
}

TEST_F(FormulaTest, FreeVariablesOfConstraintsAreUniversal) {
  // The paper's `d`: dirt of r1 never increases.
  const auto f = ground({"always (dirt(r1) = d implies next dirt(r1) <= d)",
                         "forall d: always (dirt(r1) = d implies next dirt(r1) <= d)"});
  EXPECT_EQ(f[0], f[1]);
  auto dirt = [&](int v) { return state({{"dirt(r1)", std::to_string(v)}}); };
  EXPECT_TRUE(accepts(f[0], {dirt(3), dirt(2), dirt(2), dirt(0)}));
  EXPECT_FALSE(accepts(f[0], {dirt(1), dirt(0), dirt(1)}));
  EXPECT_EQ(run(f[0], {dirt(1), dirt(0), dirt(1)}), kF);
}

TEST_F(FormulaTest, DefinitionsWithParametersAreInlined) {
  SpecBuilder b = household();
  b.definition("near(r: room)", "robot-in = r");
  b.definition("dirt-of(r: room)", "dirt(r)");
  b.definition("all-clean", "forall r: dirt(r) = 0");
  const auto f = ground({"exists r: near(r) and dirt(r) > 0", "exists r in room: robot-in = r and dirt(r) > 0",
                         "dirt-of(r2) = 2", "dirt(r2) = 2", "all-clean", "forall r in room: dirt(r) = 0",
                         "forall r: near(r) implies dirt-of(r) = 0"},
                        b);
  EXPECT_EQ(f[0], f[1]);  // r's type inferred from near's parameter
  EXPECT_EQ(f[2], f[3]);
  EXPECT_EQ(f[4], f[5]);
  EXPECT_EQ(pool().children(f[6]).size(), 3u);
}

TEST_F(FormulaTest, Implies) {
  const auto f = ground({"human-wants-drink implies robot-in = human-in",
                         "not human-wants-drink or robot-in = human-in",
                         "human-wants-drink -> robot-in = human-in", "false implies robot-in = r1",
                         "robot-in = r1 implies true", "true implies robot-in = r1", "robot-in = r1"});
  EXPECT_EQ(f[0], f[1]);
  EXPECT_EQ(f[0], f[2]);
  EXPECT_EQ(f[3], kT);
  EXPECT_EQ(f[4], kT);
  EXPECT_EQ(f[5], f[6]);
  const State want_apart = state({{"human-wants-drink", "true"}, {"robot-in", "dock"}, {"human-in", "r1"}});
  const State want_together = state({{"human-wants-drink", "true"}, {"robot-in", "r1"}, {"human-in", "r1"}});
  EXPECT_FALSE(holds(f[0], want_apart));
  EXPECT_TRUE(holds(f[0], want_together));
  EXPECT_TRUE(holds(f[0], state({})));
}

// --- Negation normal form ----------------------------------------------------------------------

TEST_F(FormulaTest, NegationOfEveryOperatorIsInNormalForm) {
  // p = human-wants-drink, q = robot-in = r1
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"not always human-wants-drink", "eventually not human-wants-drink"},
      {"not eventually human-wants-drink", "always not human-wants-drink"},
      {"not next human-wants-drink", "next not human-wants-drink"},
      {"not (human-wants-drink until robot-in = r1)", "(not human-wants-drink) release robot-in != r1"},
      {"not (human-wants-drink release robot-in = r1)", "(not human-wants-drink) until robot-in != r1"},
      {"not (human-wants-drink and robot-in = r1)", "not human-wants-drink or robot-in != r1"},
      {"not (human-wants-drink or robot-in = r1)", "not human-wants-drink and robot-in != r1"},
      {"not (human-wants-drink implies robot-in = r1)", "human-wants-drink and robot-in != r1"},
      {"not not human-wants-drink", "human-wants-drink"},
      {"not dirt(r1) = 1", "dirt(r1) != 1"},
      {"not dirt(r1) != 1", "dirt(r1) = 1"},
      {"not dirt(r1) < 1", "dirt(r1) >= 1"},
      {"not dirt(r1) <= 1", "dirt(r1) > 1"},
      {"not dirt(r1) > 1", "dirt(r1) <= 1"},
      {"not dirt(r1) >= 1", "dirt(r1) < 1"},
      {"not forall r: dirt(r) = 0", "exists r: dirt(r) != 0"},
      {"not exists r: robot-in = r and dirt(r) > 0", "forall r: robot-in != r or dirt(r) <= 0"},
      {"not true", "false"},
      {"not false", "true"},
      {"not always (human-wants-drink implies next robot-in = r1)",
       "eventually (human-wants-drink and next robot-in != r1)"},
      {"not eventually always robot-in = r1", "always eventually robot-in != r1"},
  };
  std::vector<std::string> all;
  for (const auto& [a, b] : pairs) {
    all.push_back(a);
    all.push_back(b);
  }
  const auto f = ground(all);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(f[2 * i], f[2 * i + 1]) << pairs[i].first << "  vs  " << pairs[i].second << "\n  got "
                                      << text(f[2 * i]) << "  vs  " << text(f[2 * i + 1]);
    // negate is an involution and maps the formula onto its written negation.
    EXPECT_EQ(pool().negate(pool().negate(f[2 * i])), f[2 * i]) << pairs[i].first;
  }
  EXPECT_EQ(pool().node(f[0]).op, FormulaOp::Eventually);
  EXPECT_EQ(pool().node(f[2]).op, FormulaOp::Always);
  EXPECT_EQ(pool().node(f[4]).op, FormulaOp::Next);
  EXPECT_EQ(pool().node(f[6]).op, FormulaOp::Release);
  EXPECT_EQ(pool().node(f[8]).op, FormulaOp::Until);
}

TEST_F(FormulaTest, NegateMatchesWrittenNegation) {
  const auto f = ground({"always (human-wants-drink implies eventually robot-in = human-in)",
                         "not always (human-wants-drink implies eventually robot-in = human-in)",
                         "robot-in = r1 until (dirt(r1) = 0 release human-in = r2)",
                         "not (robot-in = r1 until (dirt(r1) = 0 release human-in = r2))"});
  EXPECT_EQ(pool().negate(f[0]), f[1]);
  EXPECT_EQ(pool().negate(f[2]), f[3]);
}

// --- Simplification and interning --------------------------------------------------------------

TEST_F(FormulaTest, SimplificationThroughTheGrounder) {
  const auto f = ground({"robot-in = r1 and false", "robot-in = r1 or true", "robot-in = r1 and robot-in = r1",
                         "robot-in = r1", "robot-in = r1 and dirt(r1) = 0", "dirt(r1) = 0 and robot-in = r1",
                         "(robot-in = r1 and dirt(r1) = 0) and human-in = r2",
                         "robot-in = r1 and (dirt(r1) = 0 and human-in = r2)", "robot-in = r1 and true",
                         "always always robot-in = r1", "always robot-in = r1", "eventually eventually robot-in = r1",
                         "eventually robot-in = r1", "always true", "eventually false", "next true",
                         "robot-in = r1 until true", "true until robot-in = r1", "false until robot-in = r1",
                         "robot-in = r1 until false", "false release robot-in = r1", "true release robot-in = r1",
                         "robot-in = r1 release true", "robot-in = r1 release false"});
  EXPECT_EQ(f[0], kF);
  EXPECT_EQ(f[1], kT);
  EXPECT_EQ(f[2], f[3]);
  EXPECT_EQ(f[4], f[5]);
  EXPECT_EQ(f[6], f[7]);
  EXPECT_EQ(pool().children(f[6]).size(), 3u);
  EXPECT_EQ(f[8], f[3]);
  EXPECT_EQ(f[9], f[10]);
  EXPECT_EQ(f[11], f[12]);
  EXPECT_EQ(f[13], kT);
  EXPECT_EQ(f[14], kF);
  EXPECT_EQ(f[15], kT);
  EXPECT_EQ(f[16], kT);
  EXPECT_EQ(f[17], f[12]);  // true until q = eventually q
  EXPECT_EQ(pool().until(kF, f[3]), f[3]);  // false until q = q
  EXPECT_EQ(f[18], f[10]);  // ... and a state-formula constraint holds in every state
  EXPECT_EQ(f[19], kF);
  EXPECT_EQ(f[20], f[10]);  // false release q = always q
  EXPECT_EQ(pool().release(kT, f[3]), f[3]);  // true release q = q
  EXPECT_EQ(f[21], f[10]);
  EXPECT_EQ(f[22], kT);
  EXPECT_EQ(f[23], kF);
}

TEST(FormulaPoolTest, InterningGivesEqualIdsForEqualFormulas) {
  FormulaPool pool;
  EXPECT_EQ(pool.formula_count(), 2u);  // true, false
  const TermId s0 = pool.slot(0);
  const TermId s1 = pool.slot(1);
  EXPECT_EQ(pool.slot(0), s0);
  EXPECT_NE(s0, s1);
  EXPECT_EQ(pool.constant(3), pool.constant(3));
  EXPECT_NE(pool.constant(3), pool.constant(4));
  EXPECT_EQ(pool.time(), pool.time());
  EXPECT_EQ(pool.add(s0, s1), pool.add(s0, s1));
  EXPECT_NE(pool.add(s0, s1), pool.sub(s0, s1));
  EXPECT_EQ(pool.add(s0, pool.constant(0)), s0);
  EXPECT_EQ(pool.sub(s0, pool.constant(0)), s0);
  EXPECT_EQ(pool.add(pool.constant(2), pool.constant(3)), pool.constant(5));
  EXPECT_EQ(pool.sub(pool.constant(2), pool.constant(3)), pool.constant(-1));
  const TermId args[] = {s0};
  EXPECT_EQ(pool.dyn_slot(2, args), pool.dyn_slot(2, args));

  const FormulaId p = pool.cmp(CmpOp::Eq, s0, pool.constant(1));
  const FormulaId q = pool.cmp(CmpOp::Lt, s1, pool.constant(2));
  const std::size_t n = pool.formula_count();
  EXPECT_EQ(pool.cmp(CmpOp::Eq, s0, pool.constant(1)), p);
  EXPECT_NE(pool.cmp(CmpOp::Ne, s0, pool.constant(1)), p);
  EXPECT_EQ(pool.conj(p, q), pool.conj(q, p));
  EXPECT_EQ(pool.always(pool.conj(p, q)), pool.always(pool.conj(q, p)));
  EXPECT_EQ(pool.until(p, q), pool.until(p, q));
  EXPECT_NE(pool.until(p, q), pool.until(q, p));
  EXPECT_NE(pool.until(p, q), pool.release(p, q));
  EXPECT_NE(pool.always(p), pool.eventually(p));
  EXPECT_NE(pool.next(p), p);
  const std::size_t m = pool.formula_count();
  EXPECT_GT(m, n);
  // Building them again adds nothing.
  pool.conj(q, p);
  pool.always(pool.conj(p, q));
  pool.until(p, q);
  pool.release(p, q);
  pool.next(p);
  pool.cmp(CmpOp::Eq, s0, pool.constant(1));
  EXPECT_EQ(pool.formula_count(), m);
}

TEST(FormulaPoolTest, AndOrSimplify) {
  FormulaPool pool;
  const FormulaId p = pool.cmp(CmpOp::Eq, pool.slot(0), pool.constant(1));
  const FormulaId q = pool.cmp(CmpOp::Eq, pool.slot(1), pool.constant(1));
  const FormulaId r = pool.cmp(CmpOp::Eq, pool.slot(2), pool.constant(1));
  constexpr FormulaId T = FormulaPool::kTrue;
  constexpr FormulaId F = FormulaPool::kFalse;
  EXPECT_EQ(pool.conj(p, F), F);
  EXPECT_EQ(pool.conj(F, p), F);
  EXPECT_EQ(pool.disj(p, T), T);
  EXPECT_EQ(pool.conj(p, T), p);
  EXPECT_EQ(pool.disj(p, F), p);
  EXPECT_EQ(pool.conj(p, p), p);
  EXPECT_EQ(pool.disj(q, q), q);
  EXPECT_EQ(pool.conj(std::vector<FormulaId>{}), T);
  EXPECT_EQ(pool.disj(std::vector<FormulaId>{}), F);
  EXPECT_EQ(pool.conj(std::vector<FormulaId>{p}), p);
  const FormulaId pqr = pool.conj(std::vector<FormulaId>{p, q, r});
  EXPECT_EQ(pool.conj(pool.conj(p, q), r), pqr);
  EXPECT_EQ(pool.conj(p, pool.conj(q, r)), pqr);
  EXPECT_EQ(pool.conj(std::vector<FormulaId>{r, p, q, p, r}), pqr);
  EXPECT_EQ(pool.conj(pqr, pqr), pqr);
  EXPECT_EQ(pool.children(pqr).size(), 3u);
  EXPECT_TRUE(std::is_sorted(pool.children(pqr).begin(), pool.children(pqr).end()));
  // Or inside And is kept.
  const FormulaId mixed = pool.conj(p, pool.disj(q, r));
  EXPECT_EQ(pool.node(mixed).op, FormulaOp::And);
  EXPECT_EQ(pool.children(mixed).size(), 2u);
  EXPECT_EQ(pool.conj(std::vector<FormulaId>{p, q, F, r}), F);
  EXPECT_EQ(pool.disj(std::vector<FormulaId>{p, T, q}), T);
  // Comparisons of constants fold, as do comparisons of a term with itself.
  EXPECT_EQ(pool.cmp(CmpOp::Lt, pool.constant(1), pool.constant(2)), T);
  EXPECT_EQ(pool.cmp(CmpOp::Ge, pool.constant(1), pool.constant(2)), F);
  EXPECT_EQ(pool.cmp(CmpOp::Le, pool.slot(0), pool.slot(0)), T);
  EXPECT_EQ(pool.cmp(CmpOp::Ne, pool.slot(0), pool.slot(0)), F);
}

TEST(FormulaPoolTest, NodeFlags) {
  FormulaPool pool;
  const FormulaId p = pool.cmp(CmpOp::Eq, pool.slot(0), pool.constant(1));
  const FormulaId late = pool.cmp(CmpOp::Gt, pool.time(), pool.constant(5));
  const FormulaId late_sum = pool.cmp(CmpOp::Gt, pool.sub(pool.time(), pool.slot(1)), pool.constant(5));
  EXPECT_FALSE(pool.node(p).temporal);
  EXPECT_FALSE(pool.node(p).mentions_time);
  EXPECT_TRUE(pool.node(late).mentions_time);
  EXPECT_TRUE(pool.node(late_sum).mentions_time);
  EXPECT_TRUE(pool.term_mentions_time(pool.sub(pool.time(), pool.slot(1))));
  EXPECT_FALSE(pool.term_mentions_time(pool.add(pool.slot(0), pool.slot(1))));
  EXPECT_TRUE(pool.node(pool.conj(p, late)).mentions_time);
  EXPECT_FALSE(pool.node(pool.conj(p, late)).temporal);
  EXPECT_TRUE(pool.node(pool.next(p)).temporal);
  EXPECT_TRUE(pool.node(pool.always(p)).temporal);
  EXPECT_TRUE(pool.node(pool.eventually(p)).temporal);
  EXPECT_TRUE(pool.node(pool.until(p, late)).temporal);
  EXPECT_TRUE(pool.node(pool.until(p, late)).mentions_time);
  EXPECT_TRUE(pool.node(pool.release(p, late)).temporal);
  EXPECT_TRUE(pool.node(pool.disj(p, pool.always(p))).temporal);
  EXPECT_FALSE(pool.node(pool.always(p)).mentions_time);
}

TEST(FormulaPoolTest, HoldsAtEndOfEveryOperator) {
  FormulaPool pool;
  const FormulaId p = pool.cmp(CmpOp::Eq, pool.slot(0), pool.constant(1));
  const FormulaId q = pool.cmp(CmpOp::Eq, pool.slot(1), pool.constant(1));
  EXPECT_TRUE(pool.holds_at_end(FormulaPool::kTrue));
  EXPECT_FALSE(pool.holds_at_end(FormulaPool::kFalse));
  EXPECT_TRUE(pool.holds_at_end(p));  // pending obligation on a next state that never comes
  EXPECT_TRUE(pool.holds_at_end(pool.next(p)));
  EXPECT_TRUE(pool.holds_at_end(pool.always(p)));
  EXPECT_FALSE(pool.holds_at_end(pool.eventually(p)));
  EXPECT_FALSE(pool.holds_at_end(pool.until(p, q)));
  EXPECT_TRUE(pool.holds_at_end(pool.release(p, q)));
  EXPECT_TRUE(pool.holds_at_end(pool.next(pool.eventually(p))));  // weak next
  EXPECT_TRUE(pool.holds_at_end(pool.conj(pool.always(p), pool.release(p, q))));
  EXPECT_FALSE(pool.holds_at_end(pool.conj(pool.always(p), pool.eventually(q))));
  EXPECT_TRUE(pool.holds_at_end(pool.disj(pool.eventually(p), pool.always(q))));
  EXPECT_FALSE(pool.holds_at_end(pool.disj(pool.eventually(p), pool.until(p, q))));
}

TEST_F(FormulaTest, HoldsInOneStateReadsTemporalOperatorsOnAConstantTimeline) {
  const auto f = ground({"always robot-in = r1", "eventually robot-in = r1", "next robot-in = r1",
                         "human-wants-drink until robot-in = r1", "human-wants-drink release robot-in = r1"});
  const State in = state({{"robot-in", "r1"}});
  const State out = state({{"robot-in", "r2"}, {"human-wants-drink", "true"}});
  for (FormulaId g : f) {
    EXPECT_TRUE(holds(g, in)) << text(g);
    EXPECT_FALSE(holds(g, out)) << text(g);
  }
}

// --- Progression ---------------------------------------------------------------------------------

class ProgressTest : public FormulaTest {
 protected:
  void SetUp() override {
    // p = robot-in = r1, q = human-in = r2: formulas below are about these two.
    ground({});
  }
  /// A state where p = robot-in=r1 and q = human-in=r2 hold as given.
  State pq(bool p_holds, bool q_holds) const {
    return state({{"robot-in", p_holds ? "r1" : "dock"}, {"human-in", q_holds ? "r2" : "r3"}});
  }
  State P() const { return pq(true, false); }
  State Q() const { return pq(false, true); }
  State PQ() const { return pq(true, true); }
  State none() const { return pq(false, false); }
};

TEST_F(ProgressTest, Always) {
  const FormulaId f = ground1("always robot-in = r1");
  EXPECT_EQ(run(f, {P()}), f);
  EXPECT_EQ(run(f, {P(), PQ(), P()}), f);
  EXPECT_TRUE(accepts(f, {P(), P(), P()}));
  EXPECT_EQ(run(f, {P(), P(), none()}), kF);
  EXPECT_EQ(run(f, {P(), none(), P()}), kF);
  EXPECT_EQ(run(f, {none()}), kF);
}

TEST_F(ProgressTest, Eventually) {
  const FormulaId f = ground1("eventually robot-in = r1");
  EXPECT_EQ(run(f, {none()}), f);
  EXPECT_EQ(run(f, {none(), Q(), P()}), kT);
  EXPECT_EQ(run(f, {P()}), kT);
  EXPECT_EQ(run(f, {P(), none()}), kT);
  EXPECT_FALSE(accepts(f, {none(), Q()}));
  EXPECT_TRUE(accepts(f, {none(), P(), none()}));
}

TEST_F(ProgressTest, Next) {
  const auto f = ground({"next robot-in = r1", "robot-in = r1"});
  EXPECT_EQ(run(f[0], {none()}), f[1]);
  EXPECT_EQ(run(f[0], {none(), P()}), kT);
  EXPECT_EQ(run(f[0], {P(), none()}), kF);
  // Weak at the end: a timeline of one state satisfies `next p`.
  EXPECT_TRUE(accepts(f[0], {none()}));
  const FormulaId nn = ground1("next next robot-in = r1");
  EXPECT_EQ(run(nn, {none(), none(), P()}), kT);
  EXPECT_EQ(run(nn, {P(), P(), none()}), kF);
}

TEST_F(ProgressTest, Until) {
  const FormulaId f = ground1("robot-in = r1 until human-in = r2");
  EXPECT_EQ(run(f, {P()}), f);
  EXPECT_EQ(run(f, {P(), P(), Q()}), kT);
  EXPECT_EQ(run(f, {Q()}), kT);
  EXPECT_EQ(run(f, {PQ()}), kT);
  EXPECT_EQ(run(f, {P(), none()}), kF);
  EXPECT_EQ(run(f, {none()}), kF);
  // Strong: q must come.
  EXPECT_FALSE(accepts(f, {P(), P()}));
}

TEST_F(ProgressTest, Release) {
  const FormulaId f = ground1("robot-in = r1 release human-in = r2");
  EXPECT_EQ(run(f, {Q()}), f);
  EXPECT_TRUE(accepts(f, {Q(), Q(), Q()}));  // q forever (to the end) is enough
  EXPECT_EQ(run(f, {Q(), PQ()}), kT);         // released where both hold
  EXPECT_EQ(run(f, {PQ(), none()}), kT);
  EXPECT_EQ(run(f, {Q(), none()}), kF);       // q failed before p
  EXPECT_EQ(run(f, {none()}), kF);
  EXPECT_EQ(run(f, {P()}), kF);  // p alone does not release: q must hold there too
}

TEST_F(ProgressTest, AlwaysPImpliesNextQ) {
  const FormulaId f = ground1("always (robot-in = r1 implies next human-in = r2)");
  EXPECT_TRUE(accepts(f, {P(), Q(), none(), none()}));
  EXPECT_TRUE(accepts(f, {P(), PQ(), Q()}));
  EXPECT_EQ(run(f, {P(), none()}), kF);
  EXPECT_EQ(run(f, {none(), P(), P()}), kF);
  // p at the last state leaves `q` pending, which the end of the timeline does not violate.
  const FormulaId rest = run(f, {none(), P()});
  EXPECT_NE(rest, f);
  EXPECT_TRUE(pool().holds_at_end(rest));
}

TEST_F(ProgressTest, EventuallyAlways) {
  const FormulaId f = ground1("eventually always robot-in = r1");
  EXPECT_TRUE(accepts(f, {none(), P(), P()}));
  EXPECT_TRUE(accepts(f, {P(), none(), P()}));
  EXPECT_FALSE(accepts(f, {P(), none()}));
  EXPECT_FALSE(accepts(f, {none(), none()}));
  EXPECT_NE(run(f, {P(), none()}), kF);  // may still settle later
}

TEST_F(ProgressTest, AlwaysEventually) {
  const FormulaId f = ground1("always eventually robot-in = r1");
  EXPECT_TRUE(accepts(f, {none(), P()}));
  EXPECT_TRUE(accepts(f, {P(), none(), none(), P()}));
  EXPECT_FALSE(accepts(f, {P(), none()}));
  EXPECT_EQ(run(f, {P()}), f);
  // Progression reaches a fixed point: waiting adds no new formulas.
  const FormulaId once = run(f, {none()});
  EXPECT_EQ(run(f, {none(), none(), none()}), once);
  EXPECT_EQ(run(f, {none(), P()}), f);
}

TEST_F(ProgressTest, QuantifiedTemporalFormulas) {
  const FormulaId f = ground1("forall r: eventually dirt(r) = 0");
  const State all = state({{"dirt(r1)", "1"}, {"dirt(r2)", "2"}, {"dirt(r3)", "0"}});
  const State r1 = state({{"dirt(r1)", "0"}, {"dirt(r2)", "2"}, {"dirt(r3)", "3"}});
  const State r2 = state({{"dirt(r1)", "3"}, {"dirt(r2)", "0"}, {"dirt(r3)", "3"}});
  EXPECT_EQ(run(f, {all, r1, r2}), kT);
  EXPECT_FALSE(accepts(f, {all, r1}));
  EXPECT_EQ(pool().node(run(f, {all})).op, FormulaOp::And);
  EXPECT_EQ(pool().children(run(f, {all})).size(), 2u);
  EXPECT_EQ(pool().node(run(f, {all, r1})).op, FormulaOp::Eventually);

  const FormulaId g = ground1("exists r: always robot-in = r");
  EXPECT_TRUE(accepts(g, {state({{"robot-in", "r1"}}), state({{"robot-in", "r1"}})}));
  EXPECT_TRUE(accepts(g, {state({{"robot-in", "dock"}})}));
  EXPECT_EQ(run(g, {state({{"robot-in", "r1"}}), state({{"robot-in", "r2"}})}), kF);
}

TEST_F(ProgressTest, TimeIsTheTimeOfEachState) {
  const auto f = ground({"eventually time >= 3", "always time < 3"});
  EXPECT_FALSE(accepts(f[0], {none(), none(), none()}));  // times 0 1 2
  EXPECT_EQ(run(f[0], {none(), none(), none(), none()}), kT);
  EXPECT_EQ(run(f[0], {none()}, 3), kT);
  EXPECT_TRUE(accepts(f[1], {none(), none(), none()}));
  EXPECT_EQ(run(f[1], {none(), none()}, 0, 3), kF);  // times 0 3
}

TEST_F(ProgressTest, NonTemporalFormulasProgressToTheirTruth) {
  const FormulaId f = ground1("robot-in = r1 and human-in = r2");
  EXPECT_EQ(run(f, {PQ()}), kT);
  EXPECT_EQ(run(f, {P()}), kF);
  EXPECT_EQ(run(kT, {P()}), kT);
  EXPECT_EQ(run(kF, {P()}), kF);
}

TEST_F(ProgressTest, ConjunctionKeepsUnfinishedParts) {
  const auto f = ground({"always robot-in != dock and eventually human-in = r2", "always robot-in != dock"});
  EXPECT_EQ(run(f[0], {P(), PQ()}), f[1]);
  EXPECT_EQ(run(f[0], {P(), none()}), kF);
  const auto g = ground({"always robot-in = r1 or eventually human-in = r2", "eventually human-in = r2"});
  EXPECT_EQ(run(g[0], {none(), Q()}), kT);
  EXPECT_EQ(run(g[0], {P(), none(), none()}), g[1]);  // the `always` branch is gone
}

// --- The paper's formulas ----------------------------------------------------------------------

TEST_F(FormulaTest, PaperVacuumIntegrityConstraint) {
  const auto f = ground({"forall r: (not((robot-in=r)and(human-in=r)))",
                         "always forall r: (not((robot-in=r)and(human-in=r)))", "robot-in != human-in"});
  EXPECT_EQ(pool().children(f[0]).size(), 4u);  // every location, the dock included
  const State apart = state({{"robot-in", "r1"}, {"human-in", "r2"}});
  const State together = state({{"robot-in", "r2"}, {"human-in", "r2"}});
  const State both_docked = state({{"robot-in", "dock"}, {"human-in", "dock"}});
  EXPECT_EQ(run(f[0], {apart}), kT);
  EXPECT_EQ(run(f[0], {together}), kF);
  EXPECT_EQ(run(f[0], {both_docked}), kF);
  EXPECT_EQ(run(f[1], {apart, apart}), f[1]);
  EXPECT_EQ(run(f[1], {apart, together, apart}), kF);
  for (const State& s : {apart, together, both_docked}) EXPECT_EQ(holds(f[0], s), holds(f[2], s));
}

TEST_F(FormulaTest, PaperDrinkIntegrityConstraint) {
  const FormulaId f = ground1("always ((not(human-wants-drink=t)) or (time-elapsed-since-request<=10))");
  const State idle = state({{"request-time", "0"}});
  const State wants_at_0 = state({{"human-wants-drink", "true"}, {"request-time", "0"}});
  const State wants_at_5 = state({{"human-wants-drink", "true"}, {"request-time", "5"}});
  EXPECT_EQ(run(f, {idle}, 100), f);  // no request: any time is fine
  EXPECT_EQ(run(f, {wants_at_0}, 10), f);
  EXPECT_EQ(run(f, {wants_at_0}, 11), kF);
  EXPECT_EQ(run(f, {wants_at_5}, 15), f);
  EXPECT_EQ(run(f, {wants_at_5}, 16), kF);
  // A timeline of states 5 minutes apart: served (wish gone) in time, or too late.
  EXPECT_TRUE(accepts(f, {wants_at_0, wants_at_0, wants_at_0, idle}, 0, 5));      // 0 5 10, served at 15
  EXPECT_EQ(run(f, {wants_at_0, wants_at_0, wants_at_0, wants_at_0}, 0, 5), kF);  // still waiting at 15
}

TEST_F(FormulaTest, PaperSearchControlRule) {
  const FormulaId f = ground1(
      "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and "
      "[next ((dirt(r)=d) and (not (human-in=r)))]))");
  EXPECT_TRUE(pool().node(f).temporal);
  const State dirty = state({{"robot-in", "r1"}, {"dirt(r1)", "2"}, {"human-in", "r2"}});
  const State cleaned = state({{"robot-in", "r1"}, {"dirt(r1)", "1"}, {"human-in", "r2"}});
  const State human_came = state({{"robot-in", "r1"}, {"dirt(r1)", "2"}, {"human-in", "r1"}});
  const State clean_room = state({{"robot-in", "r1"}, {"dirt(r1)", "0"}, {"human-in", "r2"}});
  const State left = state({{"robot-in", "r2"}, {"dirt(r1)", "2"}, {"human-in", "r3"}});
  // Staying in a dirty room the human is not in, without cleaning: pruned.
  EXPECT_EQ(run(f, {dirty, dirty}), kF);
  // Cleaning is progress.
  EXPECT_NE(run(f, {dirty, cleaned}), kF);
  EXPECT_TRUE(accepts(f, {dirty, cleaned, clean_room, clean_room}));
  // The human coming in excuses the robot.
  EXPECT_NE(run(f, {dirty, human_came}), kF);
  // Nothing to clean: no obligation.
  EXPECT_TRUE(accepts(f, {clean_room, clean_room, clean_room}));
  // Read literally, the rule also forbids walking away from the dirt while it stays.
  EXPECT_EQ(run(f, {dirty, left}), kF);
  // The obligation is only on the next state: at the end of the timeline it is met.
  EXPECT_TRUE(accepts(f, {cleaned, dirty}));
}

}  // namespace
}  // namespace cohabit::planner
