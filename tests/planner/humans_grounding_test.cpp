// Several humans in grounding (docs/planner.md D5): the objects of type `human` become
// Problem::humans, each agenda belongs to one of them, `joint-agendas` become
// Problem::joint_agendas, and initial_agendas() combines them as the contract says. Human action
// schemas take the human as a parameter and formulas quantify over humans like any type. A
// problem without a type `human` grounds as it always did. (The command line's messages for
// every mistake are pinned in tests/app/humans_cli_test.cpp.)
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/loader/yaml_loader.h"
#include "planner/grounding.h"
#include "tests/planner/spec_builder.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using testing::problem_from_yaml;
using Errors = std::vector<std::string>;
using Indexes = std::vector<std::int32_t>;

/// Two humans in three rooms; `agendas` is the rest of the file (the `agendas:` section and
/// possibly `joint-agendas:`).
std::string two_humans(const std::string& agendas) {
  return "problem: two\n"
         "types:\n"
         "  room: {}\n"
         "  human: {}\n"
         "objects:\n"
         "  room: [a, b, c]\n"
         "  human: [alice, bob]\n"
         "functions:\n"
         "  robot-in: room\n"
         "  human-in(human): room\n"
         "robot-actions:\n"
         "  - {action: \"move(to: room)\", duration: 2, effects: [\"robot-in := to\"]}\n"
         "  - {action: wait, duration: 1}\n"
         "human-actions:\n"
         "  - {action: \"go(h: human, to: room)\", duration: 3, effects: [\"human-in(h) := to\"],"
         " observe: [\"human-in(h) = to\"]}\n"
         "  - {action: stay, duration: 5}\n"
         "initial-state: {robot-in: c, human-in(alice): a, human-in(bob): b}\n"
         "constraints:\n"
         "  - {name: apart, formula: \"forall h in human: not (robot-in = human-in(h))\"}\n"
         "goals:\n"
         "  - {name: together, formula: \"forall h in human: human-in(h) = a\", weight: 1}\n" +
         agendas;
}

/// Alice's agendas and Bob's, interleaved in the file: each human's keep their file order.
const char* const kIndependent =
    "agendas:\n"
    "  - {name: A1, human: alice, probability: 0.25, actions: [\"go(alice, b)\"]}\n"
    "  - {name: B1, human: bob, probability: 0.5, actions: [stay, \"go(bob, c)\"]}\n"
    "  - {name: A2, human: alice, probability: 0.75, actions: [stay]}\n"
    "  - {name: B2, human: bob, probability: 0.5, actions: [\"go(bob, a)\", \"go(bob, b)\", stay]}\n";

/// Loads and grounds `yaml`, which must fail; its errors as `line:col: message`, in order found.
Errors yaml_errors(const std::string& yaml) {
  Diagnostics diags;
  const auto spec = app::load_problem_file(testing::write_temp_yaml(yaml), diags);
  std::unique_ptr<Problem> p;
  if (spec) p = ground(*spec, diags);
  EXPECT_FALSE(p);
  return test::messages(diags);
}

ObjectId object(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.objects.size(); ++i)
    if (p.objects[i] == name) return static_cast<ObjectId>(i);
  ADD_FAILURE() << "no object " << name;
  return -1;
}

TEST(HumansGrounding, TheHumansAreTheObjectsOfTypeHumanAndOwnTheirAgendas) {
  const auto p = problem_from_yaml(two_humans(kIndependent));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->humans, (std::vector<ObjectId>{object(*p, "alice"), object(*p, "bob")}));
  EXPECT_EQ(p->human_count(), 2u);
  ASSERT_EQ(p->agendas.size(), 4u);  // no implicit `none`: each human has agendas
  EXPECT_EQ(p->agendas[0].name, "A1");
  EXPECT_EQ(p->agendas[0].human, 0);
  EXPECT_EQ(p->agendas[1].human, 1);
  EXPECT_EQ(p->agendas[2].human, 0);
  EXPECT_EQ(p->agendas[3].human, 1);
  EXPECT_EQ(p->agendas[3].probability, 0.5);
  EXPECT_TRUE(p->joint_agendas.empty());
  // The default horizon is the longest agenda of any human: B2, 3 + 3 + 5 minutes.
  EXPECT_EQ(p->horizon, 11);
}

TEST(HumansGrounding, InitialAgendasAreTheProductWithTheFirstHumanSlowest) {
  const auto p = problem_from_yaml(two_humans(kIndependent));
  ASSERT_TRUE(p);
  const std::vector<JointAgenda> joint = p->initial_agendas();
  ASSERT_EQ(joint.size(), 4u);
  EXPECT_EQ(joint[0].name, "A1+B1");
  EXPECT_EQ(joint[1].name, "A1+B2");
  EXPECT_EQ(joint[2].name, "A2+B1");
  EXPECT_EQ(joint[3].name, "A2+B2");
  EXPECT_EQ(joint[0].agendas, (Indexes{0, 1}));
  EXPECT_EQ(joint[1].agendas, (Indexes{0, 3}));
  EXPECT_EQ(joint[2].agendas, (Indexes{2, 1}));
  EXPECT_EQ(joint[3].agendas, (Indexes{2, 3}));
  EXPECT_DOUBLE_EQ(joint[0].probability, 0.125);
  EXPECT_DOUBLE_EQ(joint[1].probability, 0.125);
  EXPECT_DOUBLE_EQ(joint[2].probability, 0.375);
  EXPECT_DOUBLE_EQ(joint[3].probability, 0.375);
}

TEST(HumansGrounding, HumanActionsTakeTheHumanAsAParameter) {
  const auto p = problem_from_yaml(two_humans(kIndependent));
  ASSERT_TRUE(p);
  // go(alice, b) sets human-in(alice), go(bob, c) human-in(bob): each instance its own slot.
  const Action& a = p->human_actions[static_cast<std::size_t>(p->agendas[0].actions.at(0))];
  const Action& b = p->human_actions[static_cast<std::size_t>(p->agendas[1].actions.at(1))];
  EXPECT_EQ(a.name, "go(alice,b)");
  EXPECT_EQ(b.name, "go(bob,c)");
  const TermId ta = a.outcomes.at(0).effects.at(0).target;
  const TermId tb = b.outcomes.at(0).effects.at(0).target;
  ASSERT_EQ(p->pool.term(ta).op, TermOp::Slot);
  ASSERT_EQ(p->pool.term(tb).op, TermOp::Slot);
  EXPECT_EQ(p->slots[static_cast<std::size_t>(p->pool.term(ta).a)].name, "human-in(alice)");
  EXPECT_EQ(p->slots[static_cast<std::size_t>(p->pool.term(tb).a)].name, "human-in(bob)");
  ASSERT_EQ(a.observations.size(), 1u);
  EXPECT_EQ(p->pool.term(a.observations[0].target).a, p->pool.term(ta).a);
}

TEST(HumansGrounding, FormulasQuantifyOverHumans) {
  const auto p = problem_from_yaml(two_humans(kIndependent));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->goals.size(), 1u);
  std::vector<Value> s = p->initial_states.at(0).values;  // alice in a, bob in b
  auto slot = [&](const std::string& name) {
    for (std::size_t i = 0; i < p->slots.size(); ++i)
      if (p->slots[i].name == name) return i;
    ADD_FAILURE() << "no slot " << name;
    return std::size_t{0};
  };
  const FormulaId together = p->goals[0].formula;
  EXPECT_FALSE(p->pool.holds(together, s, 0, *p));
  s[slot("human-in(bob)")] = object(*p, "a");
  EXPECT_TRUE(p->pool.holds(together, s, 0, *p));
  s[slot("human-in(alice)")] = object(*p, "c");
  EXPECT_FALSE(p->pool.holds(together, s, 0, *p));
  // The constraint names both humans' rooms.
  const std::string c = p->formula_text(p->constraint);
  EXPECT_NE(c.find("human-in(alice)"), std::string::npos) << c;
  EXPECT_NE(c.find("human-in(bob)"), std::string::npos) << c;
}

TEST(HumansGrounding, AHumanWithoutAgendasDoesNothing) {
  const auto p = problem_from_yaml(two_humans(
      "agendas:\n"
      "  - {name: A1, human: alice, probability: 0.25, actions: [stay]}\n"
      "  - {name: A2, human: alice, probability: 0.75, actions: [\"go(alice, c)\"]}\n"));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->agendas.size(), 3u);
  EXPECT_EQ(p->agendas[2].name, "none");
  EXPECT_EQ(p->agendas[2].human, 1);
  EXPECT_EQ(p->agendas[2].probability, 1.0);
  EXPECT_TRUE(p->agendas[2].actions.empty());
  const std::vector<JointAgenda> joint = p->initial_agendas();
  ASSERT_EQ(joint.size(), 2u);
  EXPECT_EQ(joint[0].name, "A1+none");
  EXPECT_EQ(joint[1].agendas, (Indexes{1, 2}));
  EXPECT_DOUBLE_EQ(joint[1].probability, 0.75);

  // Nobody has an agenda: one `none` each, alice's first.
  const auto idle = problem_from_yaml(two_humans(""));
  ASSERT_TRUE(idle);
  ASSERT_EQ(idle->agendas.size(), 2u);
  EXPECT_EQ(idle->agendas[0].human, 0);
  EXPECT_EQ(idle->agendas[1].human, 1);
  EXPECT_EQ(idle->initial_agendas().size(), 1u);
  EXPECT_EQ(idle->horizon, 0);
}

TEST(HumansGrounding, JointAgendasGiveTheCombinationsAndTheirProbabilities) {
  const auto p = problem_from_yaml(two_humans(
      "agendas:\n"
      "  - {name: A1, human: alice, actions: [\"go(alice, b)\"]}\n"
      "  - {name: B1, human: bob, actions: [stay]}\n"
      "  - {name: A2, human: alice, actions: [stay]}\n"
      "  - {name: B2, human: bob, actions: [\"go(bob, c)\"]}\n"
      "joint-agendas:\n"
      "  - {name: both-out, probability: 0.6, agendas: {bob: B2, alice: A1}}\n"
      "  - {name: both-in, probability: 0.3, agendas: {alice: A2, bob: B1}}\n"
      "  - {name: alice-out, probability: 0.1, agendas: {alice: A1, bob: B1}}\n"));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->joint_agendas.size(), 3u);
  EXPECT_EQ(p->joint_agendas[0].name, "both-out");
  EXPECT_EQ(p->joint_agendas[0].agendas, (Indexes{0, 3}));  // by human order, not the file's key order
  EXPECT_EQ(p->joint_agendas[1].agendas, (Indexes{2, 1}));
  EXPECT_EQ(p->joint_agendas[2].agendas, (Indexes{0, 1}));
  EXPECT_DOUBLE_EQ(p->joint_agendas[1].probability, 0.3);
  // initial_agendas() is the file's list as it stands.
  const std::vector<JointAgenda> initial = p->initial_agendas();
  ASSERT_EQ(initial.size(), 3u);
  EXPECT_EQ(initial[2].name, "alice-out");
  EXPECT_EQ(initial[2].agendas, (Indexes{0, 1}));
  // Each agenda's own probability is its marginal.
  EXPECT_DOUBLE_EQ(p->agendas[0].probability, 0.7);
  EXPECT_DOUBLE_EQ(p->agendas[1].probability, 0.4);
  EXPECT_DOUBLE_EQ(p->agendas[2].probability, 0.3);
  EXPECT_DOUBLE_EQ(p->agendas[3].probability, 0.6);
}

TEST(HumansGrounding, OneDeclaredHumanMayLeaveHumanOut) {
  std::string text = two_humans(
      "agendas:\n"
      "  - {name: A1, probability: 0.5, actions: [stay]}\n"
      "  - {name: A2, human: alice, probability: 0.5, actions: [\"go(alice, b)\"]}\n");
  text.replace(text.find("[alice, bob]"), 12, "[alice]");
  text.replace(text.find(", human-in(bob): b"), 18, "");
  const auto p = problem_from_yaml(text);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->humans.size(), 1u);
  EXPECT_EQ(p->agendas[0].human, 0);
  EXPECT_EQ(p->agendas[1].human, 0);
  const std::vector<JointAgenda> joint = p->initial_agendas();
  ASSERT_EQ(joint.size(), 2u);
  EXPECT_EQ(joint[0].name, "A1");
  EXPECT_EQ(joint[1].agendas, (Indexes{1}));
}

TEST(HumansGrounding, WithoutATypeHumanTheOneImplicitHumanOwnsEverything) {
  const auto p = problem_from_yaml(
      "problem: one\n"
      "types: {room: {}}\n"
      "objects: {room: [a, b]}\n"
      "functions: {robot-in: room, human-in: room}\n"
      "robot-actions:\n"
      "  - {action: wait, duration: 1}\n"
      "human-actions:\n"
      "  - {action: \"go(to: room)\", duration: 2, effects: [\"human-in := to\"]}\n"
      "agendas:\n"
      "  - {name: A1, probability: 0.4, actions: [\"go(b)\"]}\n"
      "  - {name: A2, probability: 0.6, actions: [\"go(a)\", \"go(b)\"]}\n"
      "initial-state: {robot-in: a, human-in: a}\n"
      "goals:\n"
      "  - {name: g, formula: \"robot-in = a\", weight: 1}\n");
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->humans.empty());
  EXPECT_EQ(p->human_count(), 1u);
  ASSERT_EQ(p->agendas.size(), 2u);
  EXPECT_EQ(p->agendas[0].human, 0);
  EXPECT_EQ(p->agendas[1].human, 0);
  EXPECT_TRUE(p->joint_agendas.empty());
  const std::vector<JointAgenda> joint = p->initial_agendas();
  ASSERT_EQ(joint.size(), 2u);
  EXPECT_EQ(joint[0].name, "A1");
  EXPECT_EQ(joint[1].name, "A2");
  EXPECT_DOUBLE_EQ(joint[1].probability, 0.6);
  EXPECT_EQ(joint[1].agendas, (Indexes{1}));
  EXPECT_EQ(p->horizon, 4);
}

/// Two humans with `alice` and `bob` agendas of no actions each, each human's summing to 1.
test::SpecBuilder many_agendas(int alice, int bob) {
  test::SpecBuilder b;
  b.type("human").objects("human", {"alice", "bob"});
  for (int i = 0; i < alice; ++i) b.agenda("a" + std::to_string(i), 1.0 / alice, {}).human = test::T("alice", 5, 1);
  for (int i = 0; i < bob; ++i) b.agenda("b" + std::to_string(i), 1.0 / bob, {}).human = test::T("bob", 6, 1);
  b.spec.agendas.front().loc = test::L(3, 5);
  return b;
}

TEST(HumansGrounding, AtMostAMillionCombinationsOfAgendas) {
  const auto fits = test::ground_ok(many_agendas(1000, 1000));
  ASSERT_TRUE(fits);
  EXPECT_EQ(fits->agendas.size(), 2000u);
  EXPECT_EQ(test::errors_of(many_agendas(1001, 1000)),
            (Errors{"3:5: the humans' agendas make more than 1000000 combinations of one agenda per human, the most "
                    "an initial belief may hold (agendas per human: alice: 1001, bob: 1000); give joint-agendas "
                    "instead"}));
}

TEST(HumansGrounding, MistakesOnlyASpecCanMake) {
  // The loader refuses a human named twice in a joint agenda (a duplicate key) and reports a
  // missing probability itself; grounding checks both for specs built otherwise.
  test::SpecBuilder b;
  b.type("human").objects("human", {"alice"});
  b.agenda(test::T("A1", 3, 9), 1.0, {}).probability.reset();
  b.spec.agendas.back().loc = test::L(3, 5);
  EXPECT_EQ(test::errors_of(b), (Errors{"3:5: missing key 'probability' in agenda"}));

  b.spec.joint_agendas.push_back(JointAgendaSpec{
      test::T("J", 4, 9), test::N(1, 4, 20), {{test::T("alice", 4, 30), test::T("A1", 4, 37)},
                                               {test::T("alice", 4, 41), test::T("A1", 4, 48)}}, test::L(4, 5)});
  EXPECT_EQ(test::errors_of(b), (Errors{"4:41: human 'alice' is named twice in joint agenda 'J'"}));
}

TEST(HumansGrounding, AnEmptyJointAgendasListLeavesTheProbabilitiesToTheAgendas) {
  // The loader withdraws its "missing key" once a file has `joint-agendas`; with none in the
  // list, grounding reports the same message at the same place.
  EXPECT_EQ(yaml_errors(two_humans("agendas:\n"
                                   "  - {name: A1, human: alice, actions: [stay]}\n"
                                   "joint-agendas: []\n")),
            (Errors{"23:5: missing key 'probability' in agenda"}));
}

}  // namespace
}  // namespace cohabit::planner
