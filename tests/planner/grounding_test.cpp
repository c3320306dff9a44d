// Tests of grounding (planner/grounding.h): the exact message and line:col of every class of bad
// input the planner detects, that all errors of a run are collected, and what a good problem
// grounds to (slots, action instances, agendas, horizon, initial states).

#include "planner/grounding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/planner/spec_builder.h"

namespace cohabit::planner {
namespace {

using test::errors_of;
using test::ground_ok;
using test::household;
using test::L;
using test::N;
using test::SpecBuilder;
using test::T;
using Errors = std::vector<std::string>;

/// The household with `move(to: location)` (5 minutes, moves the human) as a human action.
SpecBuilder with_move() {
  SpecBuilder b = household();
  SpecBuilder::effects(b.human_action("move(to: location)", "5"), {"human-in := to"});
  return b;
}

// --- Formula syntax errors -------------------------------------------------------------------

TEST(GroundingErrors, FormulaSyntaxErrorIsReportedInsideTheFormula) {
  SpecBuilder b = household();
  b.goal("g", T("p or", 7, 10), 1.0);  // error at offset 4
  EXPECT_EQ(errors_of(b), (Errors{"7:14: syntax error: expected a term or formula, found end of text"}));
}

TEST(GroundingErrors, FormulaSyntaxErrorsEverywhereAFormulaIsWritten) {
  SpecBuilder b = household();
  b.goal("g", T("robot-in = = r1", 7, 10), 1.0);
  b.constraint("c", T("forall r (dirt(r) = 0)", 8, 3));
  b.control("s", T("robot-in = r1 & human-in = r2", 9, 4));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:21: syntax error: expected a term or formula, found '='",
                              "8:12: syntax error: expected ':' after the quantified variables, found '('",
                              "9:18: syntax error: unexpected character '&' (write 'and')",
                          }));
}

TEST(GroundingErrors, SyntaxErrorInTextWhoseColumnsCannotBeMappedIsAtItsStart) {
  SpecBuilder b = household();
  Text block = T("robot-in = r1 and\n", 7, 5);
  block.col_step = 0;  // a block scalar
  b.constraint("c", block);
  EXPECT_EQ(errors_of(b), (Errors{"7:5: syntax error: expected a term or formula, found end of text"}));
}

TEST(GroundingErrors, SyntaxErrorsInSignaturesEffectsPreconditionsDefinitionsAgendas) {
  SpecBuilder b = with_move();
  b.function(T("level(room", 7, 3), "int 0..3");
  b.definition("busy", T("time -", 8, 9));
  b.robot_action("wait", "1", T("robot-in = r1 and", 9, 20));
  SpecBuilder::effects(b.robot_action("robot-clean(r: room)", "2"), {T("dirt(r) = 0", 10, 7)});
  b.agenda("a", 1.0, {T("move(r2", 11, 9)});
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:13: syntax error: expected ',' or ')', found end of text",
                              "8:15: syntax error: expected a term or formula, found end of text",
                              "9:37: syntax error: expected a term or formula, found end of text",
                              "10:15: syntax error: expected ':=' after the assigned variable, found '='",
                              "11:16: syntax error: expected ',' or ')', found end of text",
                          }));
}

// --- Unknown names ---------------------------------------------------------------------------------

TEST(GroundingErrors, UnknownNameWithSuggestion) {
  SpecBuilder b = household();
  b.goal("g", T("robot-inn = r1", 7, 5), 1.0);
  // In a constraint a free name is a variable, but one that nothing constrains is a misspelling.
  b.constraint("c", T("always robot-inn != dock", 8, 1));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:5: unknown name 'robot-inn' (did you mean 'robot-in'?)",
                              "8:8: unknown name 'robot-inn' (did you mean 'robot-in'?)",
                          }));
}

// A free name one edit away from a declared name is a typo even where free variables are allowed:
// `robot-in != dokc` must not silently mean "for every location".
TEST(GroundingErrors, MisspeltObjectInAConstraintIsNotAFreeVariable) {
  SpecBuilder b = household();
  b.constraint("c", T("always robot-in != dokc", 8, 1));
  EXPECT_EQ(errors_of(b), (Errors{"8:20: unknown name 'dokc' (did you mean 'dock'?)"}));
}

TEST(GroundingErrors, UnknownNameWithoutSuggestionExplainsFreeVariables) {
  SpecBuilder b = household();
  b.goal("g", T("dirt(r1) = level", 7, 1), 1.0);
  b.constraint("c", T("always zzzzz", 8, 1));
  b.definition("busy", T("robot-in = kitchen", 9, 20));
  b.constraint("d", "busy");
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:12: unknown name 'level' (not an object, a state variable or a definition; "
                              "quantify a variable with 'forall level:' or 'exists level:')",
                              "8:8: unknown name 'zzzzz' (as a free variable, its range cannot be inferred: "
                              "compare it with a state variable, or quantify it with 'forall zzzzz in TYPE:')",
                              "9:31: unknown name 'kitchen'",
                          }));
}

TEST(GroundingErrors, QuantifiedVariableWhoseRangeCannotBeInferred) {
  SpecBuilder b = household();
  b.constraint("c", T("forall x: true", 7, 1));
  b.constraint("d", T("forall x: time > x", 8, 1));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:8: cannot infer what 'x' ranges over; write 'in TYPE' after it",
                              "8:8: cannot infer a finite range for 'x': compare it with a state variable of "
                              "bounded integer range",
                          }));
}

TEST(GroundingErrors, Definitions) {
  SpecBuilder b = household();
  b.definition("loop", T("loop + 1", 7, 20));
  b.definition(T("near(room)", 8, 3), "robot-in = dock");
  b.definition("at(r: room)", "robot-in = r");
  b.goal("g1", T("loop = 2", 9, 1), 0.5);
  b.goal("g2", T("at(dock)", 10, 1), 0.5);
  b.constraint("c", T("at(robot-in)", 11, 1));
  EXPECT_EQ(errors_of(b), (Errors{
                              "8:8: definition parameters need a name and a type: 'x: room'",
                              "7:20: definition 'loop' refers to itself (loop -> loop)",
                              "10:4: type mismatch: argument 1 of 'at' must be a room, 'dock' is not",
                              "11:4: argument 1 of 'at' must be an object or a quantified variable",
                          }));
}

TEST(GroundingErrors, UnknownObject) {
  SpecBuilder b = with_move();
  b.agenda("a", 1.0, {T("move(r4)", 7, 9)});
  b.init("robot-in", T("r4", 8, 12));
  b.init("human-in", T("kitchen", 9, 12));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:14: unknown object 'r4' (did you mean 'r1'?)",
                              "8:12: unknown object 'r4' (did you mean 'r1'?)",
                              "9:12: unknown object 'kitchen'",
                          }));
}

TEST(GroundingErrors, UnknownFunction) {
  SpecBuilder b = household();
  b.goal("g", T("dirty(r1) = 0", 7, 3), 1.0);
  b.init(T("dirtt(r1)", 8, 1), "1");
  SpecBuilder::effects(b.robot_action("robot-clean(r: room)", "1"), {T("dirtt(r) := 0", 9, 5)});
  EXPECT_EQ(errors_of(b), (Errors{
                              "9:5: expected a state variable to assign to, found 'dirtt' (did you mean 'dirt'?)",
                              "8:1: unknown function 'dirtt' (did you mean 'dirt'?)",
                              "7:3: unknown function 'dirty' (did you mean 'dirt'?)",
                          }));
}

TEST(GroundingErrors, UnknownType) {
  SpecBuilder b = household();
  b.type("area", {T("locaton", 10, 5)});
  b.objects(T("rom", 8, 3), {"kitchen"});
  b.function(T("level(rooom)", 7, 3), "int 0..3");
  b.function("x-at", T("locaton", 11, 7));
  b.robot_action(T("go(to: locaton)", 12, 1), "1");
  b.constraint("c", T("forall r in rooms: dirt(r) = 0", 9, 1));
  EXPECT_EQ(errors_of(b), (Errors{
                              "8:3: unknown type 'rom' (did you mean 'room'?)",
                              "10:5: unknown type 'locaton' (did you mean 'location'?)",
                              "7:9: unknown type 'rooom' (did you mean 'room'?)",
                              "11:7: expected a range: a type, 'bool' or 'int LO..HI', got 'locaton' "
                              "(did you mean 'location'?)",
                              "12:4: unknown type 'locaton' (did you mean 'location'?)",
                              "9:13: unknown type 'rooms' (did you mean 'room'?)",
                          }));
}

TEST(GroundingErrors, BadRanges) {
  SpecBuilder b = household();
  b.function("a", T("int 0..3x", 7, 5));
  b.function("c", T("int 5..1", 8, 5));
  b.function("d", T("int", 9, 5));
  b.function("e", T("int 0.3", 10, 5));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:5: expected a range 'int LO..HI' (for example 'int 0..9'), got 'int 0..3x'",
                              "8:5: empty integer range 'int 5..1': the lower bound is above the upper",
                              "9:5: expected a range 'int LO..HI' (for example 'int 0..9'), got 'int'",
                              "10:5: expected a range 'int LO..HI' (for example 'int 0..9'), got 'int 0.3'",
                          }));
  SpecBuilder ok = household();
  ok.function("f", "int -2 .. 2").function("g", "int 0..3 ");
  auto p = ground_ok(ok);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->functions.back().range.hi, 3);
  EXPECT_EQ(p->functions[p->functions.size() - 2].range.lo, -2);
}

TEST(GroundingErrors, UnknownHumanActionInAnAgenda) {
  SpecBuilder b = with_move();
  b.agenda("a", 1.0, {"move(r2)", T("mvoe(r2)", 7, 9), T("dance", 8, 9)});
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:9: unknown human action 'mvoe' (did you mean 'move'?)",
                              "8:9: unknown human action 'dance'",
                          }));
}

// --- Types -------------------------------------------------------------------------------------

TEST(GroundingErrors, TypeMismatches) {
  SpecBuilder b = household();
  b.function("last-cleaned", "room");
  b.init("last-cleaned", "r1");
  b.goal("g1", T("robot-in = 3", 7, 10), 0.25);
  b.goal("g2", T("dirt(dock) = 0", 8, 1), 0.25);
  b.goal("g3", T("robot-in < human-in", 12, 1), 0.25);
  b.goal("g4", T("human-wants-drink = r1", 13, 1), 0.25);
  SpecBuilder::effects(b.robot_action("note", "1"), {T("last-cleaned := robot-in", 9, 5)});
  b.init("last-cleaned", T("dock", 10, 15));
  b.init("dirt(r1)", T("5", 11, 11));
  EXPECT_EQ(errors_of(b), (Errors{
                              "9:21: type mismatch: 'last-cleaned' takes a room, got a location",
                              "10:15: type mismatch: 'last-cleaned' takes a room, got 'dock' (a location)",
                              "11:11: type mismatch: 'dirt(r1)' takes a number in 0..3, got 5",
                              "7:21: type mismatch: cannot compare a location with a number",
                              "8:6: type mismatch: argument 1 of 'dirt' must be a room, 'dock' is not",
                              "12:1: '<' compares numbers, got a location",
                              "13:21: type mismatch: cannot compare a boolean with a room",
                          }));
}

TEST(GroundingErrors, TypeMismatchOfAnAgendaArgument) {
  SpecBuilder b = household();
  SpecBuilder::effects(b.human_action("enter(r: room)", "5"), {"human-in := r"});
  b.agenda("a", 1.0, {T("enter(dock)", 7, 9)});
  EXPECT_EQ(errors_of(b), (Errors{"7:15: type mismatch: 'dock' is not a room"}));
}

TEST(GroundingErrors, ArithmeticAndFormulasNeedTheRightKinds) {
  SpecBuilder b = household();
  b.goal("g1", T("robot-in + 1 = 2", 7, 1), 0.5);
  b.goal("g2", T("robot-in", 8, 1), 0.5);
  b.constraint("c", T("room(dirt(r1))", 9, 1));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:1: arithmetic needs numbers, got a location",
                              "8:1: expected a formula, but 'robot-in' is a location",
                              "9:6: type test 'room' needs an object, got a number",
                          }));
}

TEST(GroundingErrors, WrongArity) {
  SpecBuilder b = with_move();
  b.definition("near(r: room)", "robot-in = r");
  b.goal("g1", T("dirt = 0", 7, 1), 0.2);
  b.goal("g2", T("robot-in(r1) = r1", 8, 1), 0.2);
  b.goal("g3", T("dirt(r1, r2) = 0", 9, 1), 0.2);
  b.goal("g4", T("room(r1, r2)", 11, 1), 0.2);
  b.goal("g5", T("near(r1, r2)", 12, 1), 0.2);
  b.agenda("a", 1.0, {T("move", 10, 9)});
  EXPECT_EQ(errors_of(b), (Errors{
                              "10:9: human action 'move' takes 1 argument, got 0",
                              "7:1: wrong number of arguments: 'dirt' takes 1, got 0",
                              "8:1: wrong number of arguments: 'robot-in' takes 0, got 1",
                              "9:1: wrong number of arguments: 'dirt' takes 1, got 2",
                              "11:1: type test 'room' takes 1 argument, got 2",
                              "12:1: 'near' takes 1 argument, got 2",
                          }));
}

// --- Numbers ---------------------------------------------------------------------------------------

TEST(GroundingErrors, OutcomeProbabilitiesMustSumToOne) {
  SpecBuilder b = household();
  ActionSpec& a = b.robot_action("robot-clean(r: room)", "2");
  SpecBuilder::outcome(a, N(0.5, 7, 20), {"dirt(r) := 0"});
  SpecBuilder::outcome(a, 0.4, {});
  EXPECT_EQ(errors_of(b), (Errors{"7:20: outcome probabilities of 'robot-clean' sum to 0.9, not 1"}));
}

TEST(GroundingErrors, OutcomeProbabilityOutOfRange) {
  SpecBuilder b = household();
  ActionSpec& a = b.robot_action("flip", "1");
  SpecBuilder::outcome(a, N(1.5, 7, 20), {});
  SpecBuilder::outcome(a, N(-0.5, 8, 20), {});
  EXPECT_EQ(errors_of(b), (Errors{"7:20: an outcome probability must be in [0, 1], got 1.5",
                                  "8:20: an outcome probability must be in [0, 1], got -0.5"}));
}

TEST(GroundingErrors, AgendaProbabilitiesMustSumToOne) {
  SpecBuilder b = with_move();
  b.agenda("a1", N(0.5, 8, 14), {"move(r2)"});
  b.agenda("a2", 0.4, {"move(r3)"});
  EXPECT_EQ(errors_of(b), (Errors{"8:14: agenda probabilities sum to 0.9, not 1"}));
}

TEST(GroundingErrors, GoalWeightsMustSumToOne) {
  SpecBuilder b = household();
  b.goal("g1", "dirt(r1) = 0", N(0.5, 9, 13));
  b.goal("g2", "dirt(r2) = 0", 0.3);
  EXPECT_EQ(errors_of(b), (Errors{"9:13: goal weights sum to 0.8, not 1"}));
}

TEST(GroundingErrors, InitialStateProbabilitiesMustSumToOne) {
  SpecBuilder b = household();
  b.initial(N(0.5, 7, 16), {{"dirt(r1)", "1"}});
  b.initial(0.25, {});
  EXPECT_EQ(errors_of(b), (Errors{"7:16: initial-state probabilities sum to 0.75, not 1"}));
}

TEST(GroundingErrors, Durations) {
  SpecBuilder b = household();
  b.robot_action("wait", T("0", 7, 14));
  b.robot_action("rest", T("-5", 8, 14));
  b.robot_action("stare", T("dirt(r1)", 9, 14));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:14: a duration must be positive, got 0",
                              "8:14: a duration must be positive, got -5",
                              "9:14: a duration must be a whole number of minutes known without the state",
                          }));
}

TEST(GroundingErrors, HumanActionErrorsAreReportedOncePerAction) {
  SpecBuilder b = household();
  SpecBuilder::effects(b.human_action("move(to: location)", T("0", 7, 14)), {"human-in := to"});
  b.agenda("a", 0.5, {"move(r2)", "move(r3)"});
  b.agenda("b", 0.5, {"move(r3)", "move(dock)"});
  EXPECT_EQ(errors_of(b), (Errors{"7:14: a duration must be positive, got 0"}));
}

TEST(GroundingErrors, TemporalOperatorInAGoalOrPrecondition) {
  SpecBuilder b = household();
  b.goal("g1", T("always robot-in = r1", 7, 10), 0.5);
  b.goal("g2", T("robot-in = r1 and eventually dirt(r1) = 0", 8, 1), 0.5);
  b.robot_action("wait", "1", T("next robot-in = r1", 9, 3));
  const std::string why =
      ": preconditions, goals and conditions are state formulas (temporal requirements belong in "
      "constraints or search control)";
  EXPECT_EQ(errors_of(b), (Errors{
                              "9:3: temporal operator 'next' is not allowed in a precondition" + why,
                              "7:10: temporal operator 'always' is not allowed in a goal" + why,
                              "8:19: temporal operator 'eventually' is not allowed in a goal" + why,
                          }));
}

TEST(GroundingErrors, MissingInitialValue) {
  SpecBuilder b;  // household without robot-in's initial value
  b.type("room").type("location", {"room"});
  b.objects("room", {"r1"}).objects("location", {"dock"});
  b.function("robot-in", "location").function("human-in", "location").function("dirt(room)", "int 1..3");
  b.init("human-in", "r1");
  EXPECT_EQ(errors_of(b), (Errors{"1:1: no initial value for 'robot-in'"}));

  // Layered: the alternative misses what the common part misses too.
  SpecBuilder c = b;
  c.init("robot-in", "dock");
  c.spec.initial_state.erase(c.spec.initial_state.begin());  // no human-in
  c.initial(0.5, {{"human-in", "dock"}}, L(20, 3));
  c.initial(0.5, {}, L(21, 3));
  EXPECT_EQ(errors_of(c), (Errors{"21:3: no initial value for 'human-in'"}));
}

TEST(GroundingErrors, FreeVariableInAPrecondition) {
  SpecBuilder b = household();
  b.robot_action("robot-clean(r: room)", "1", T("robot-in = target", 7, 30));
  b.robot_action("robot-wipe(r: room)", "1", T("robot-in = x", 8, 30));
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:41: unknown name 'target' (not a parameter of the action, an object, a state "
                              "variable or a definition)",
                              "8:41: unknown name 'x' (did you mean 'r'?)",
                          }));
}

TEST(GroundingErrors, HumanActionsHaveNoPrecondition) {
  SpecBuilder b = household();
  b.human_action("sleep", "5").precondition = T("human-in = r1", 7, 20);
  b.agenda("a", 1.0, {"sleep"});
  EXPECT_EQ(errors_of(b), (Errors{"7:20: human actions have no precondition"}));
}

TEST(GroundingErrors, DuplicateDeclarations) {
  SpecBuilder b = with_move();
  b.type(T("room", 7, 3));
  b.objects("room", {T("r1", 8, 10)});
  b.function(T("dirt(room)", 9, 3), "int 0..5");
  b.function(T("room", 10, 3), "bool");
  b.definition(T("robot-in", 11, 3), "dock");
  b.definition("busy", "robot-in = r1");
  b.definition(T("busy", 12, 3), "robot-in = r2");
  b.robot_action("wait", "1");
  b.robot_action(T("wait", 13, 3), "2");
  b.robot_action(T("go(a: room, a: room)", 14, 1), "1");
  b.human_action(T("move(to: room)", 15, 3), "1");
  b.agenda("a", 0.5, {});
  b.agenda(T("a", 16, 9), 0.5, {});
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:3: type 'room' is declared twice",
                              "8:10: object 'r1' is declared twice",
                              "9:3: 'dirt' is already declared as a state variable",
                              "10:3: 'room' is already declared as a type",
                              "11:3: 'robot-in' is already declared as a state variable",
                              "12:3: 'busy' is already declared as a definition",
                              "13:3: robot action 'wait' is declared twice",
                              "14:13: parameter 'a' appears twice",
                              "15:3: human action 'move' is declared twice",
                              "16:9: agenda 'a' is declared twice",
                          }));
}

TEST(GroundingErrors, ReservedWords) {
  SpecBuilder b = household();
  b.type(T("bool", 7, 3));
  b.type(T("always", 8, 3));
  b.objects("room", {T("and", 9, 10)});
  EXPECT_EQ(errors_of(b), (Errors{
                              "7:3: 'bool' is a reserved word, not a type name",
                              "8:3: 'always' is a reserved word, not a type name",
                              "9:10: 'and' is a reserved word, not an object name",
                          }));
}

TEST(GroundingErrors, TypeIncludeCycleIsReportedOnce) {
  SpecBuilder b = household();
  b.type(T("a", 7, 3), {T("b", 7, 15)});
  b.type(T("b", 8, 3), {T("a", 8, 15)});
  b.type(T("c", 9, 3), {T("c", 9, 15)});
  b.type(T("d", 10, 3), {T("a", 10, 15)});  // includes the cycle, is not in it
  EXPECT_EQ(errors_of(b), (Errors{"8:15: type include cycle: a -> b -> a", "9:15: type include cycle: c -> c"}));
}

// Includes and parameter tuples are enumerated with explicit state, not recursion: a chain of
// includes as long as a file may make it is followed to its end, and tuples come first parameter
// slowest.
TEST(Grounding, LongIncludeChainAndManyParameters) {
  SpecBuilder b = household();
  constexpr int kChain = 3000;
  for (int i = 0; i < kChain; ++i) b.type("t" + std::to_string(i), {i + 1 < kChain ? "t" + std::to_string(i + 1) : "room"});
  b.function("near(room, room, t0)", "bool");
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  const auto t0 = std::find_if(p->types.begin(), p->types.end(), [](const Type& t) { return t.name == "t0"; });
  ASSERT_NE(t0, p->types.end());
  EXPECT_EQ(t0->objects.size(), 3u);  // r1, r2, r3 through 3000 includes
  std::vector<std::string> near;
  for (const Slot& slot : p->slots)
    if (slot.name.rfind("near(", 0) == 0) near.push_back(slot.name);
  ASSERT_EQ(near.size(), 27u);
  EXPECT_EQ(near[0], "near(r1,r1,r1)");
  EXPECT_EQ(near[1], "near(r1,r1,r2)");
  EXPECT_EQ(near[3], "near(r1,r2,r1)");
  EXPECT_EQ(near[26], "near(r3,r3,r3)");
}

TEST(GroundingErrors, UnknownIncludeIsReportedOnce) {
  SpecBuilder b = household();
  b.type("area", {T("zone", 7, 5)});
  b.type("site", {"area"});
  b.type("place", {"site", "area"});
  EXPECT_EQ(errors_of(b), (Errors{"7:5: unknown type 'zone'"}));
}

TEST(GroundingErrors, AllErrorsOfARunAreCollected) {
  SpecBuilder b = with_move();
  b.function(T("level(rooom)", 3, 3), "int 0..3");
  SpecBuilder::outcome(b.robot_action("robot-clean(r: room)", "2"), N(0.5, 4, 20), {"dirt(r) := 0"});
  b.agenda("a1", N(0.5, 5, 14), {"move(r2)"});
  b.agenda("a2", 0.2, {T("mvoe(r3)", 6, 9)});
  b.goal("g", T("robot-in = = r1", 7, 10), N(1.0, 7, 40));
  b.constraint("c", T("always dirt(dock) = 0", 8, 1));
  b.robot_action("wait", T("0", 9, 14));
  b.spec.initial_state.clear();
  b.init("human-in", "r1");
  Errors e = errors_of(b);
  const Errors want = {
      "3:9: unknown type 'rooom' (did you mean 'room'?)",
      "4:20: outcome probabilities of 'robot-clean' sum to 0.5, not 1",
      "9:14: a duration must be positive, got 0",
      "6:9: unknown human action 'mvoe' (did you mean 'move'?)",
      "5:14: agenda probabilities sum to 0.7, not 1",
      "1:1: no initial value for 'robot-in'",
      "7:21: syntax error: expected a term or formula, found '='",
      "8:13: type mismatch: argument 1 of 'dirt' must be a room, 'dock' is not",
  };
  EXPECT_EQ(e, want);

  // Sorted for output: by line and column.
  Diagnostics d;
  EXPECT_FALSE(b.ground(d));
  d.sort();
  ASSERT_EQ(d.items().size(), want.size());
  for (std::size_t i = 1; i < d.items().size(); ++i) EXPECT_LE(d.items()[i - 1].loc.line, d.items()[i].loc.line);
  EXPECT_EQ(d.format().substr(0, 33), "t.yaml:1:1: error: no initial val");
}

// --- Good problems -----------------------------------------------------------------------------

TEST(Grounding, TypesObjectsAndSlots) {
  SpecBuilder b = household();
  b.function("dist(location, location)", "int 0..20");
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->types.size(), 2u);
  EXPECT_EQ(p->types[0].name, "room");
  EXPECT_EQ(p->types[0].objects, (std::vector<ObjectId>{0, 1, 2}));
  EXPECT_EQ(p->types[1].objects, (std::vector<ObjectId>{0, 1, 2, 3}));
  EXPECT_EQ(p->types[0].index[3], -1);
  EXPECT_EQ(p->types[1].index[3], 3);
  EXPECT_EQ(p->object_type, (std::vector<TypeId>{0, 0, 0, 1}));
  EXPECT_EQ(p->slots.size(), 7u + 16u);
  const Function& dist = p->functions.back();
  EXPECT_EQ(dist.name, "dist");
  EXPECT_EQ(dist.first_slot, 7);
  EXPECT_EQ(dist.slot_count, 16u);
  // First argument most significant.
  EXPECT_EQ(p->slots[7].name, "dist(r1,r1)");
  EXPECT_EQ(p->slots[8].name, "dist(r1,r2)");
  EXPECT_EQ(p->slots[11].name, "dist(r2,r1)");
  EXPECT_EQ(p->slots[22].name, "dist(dock,dock)");
  const Value args[] = {1, 3};
  EXPECT_EQ(p->slot_of(static_cast<std::int32_t>(p->functions.size() - 1), args), 7 + 4 * 1 + 3);
  const Value bad[] = {4};
  EXPECT_EQ(p->slot_of(2, bad), -1);  // dirt(4): no such object
  const Value dock[] = {3};
  EXPECT_EQ(p->slot_of(2, dock), -1);  // dirt(dock): not a room
  EXPECT_EQ(p->functions[2].range.kind, Range::Kind::Int);
  EXPECT_EQ(p->functions[2].range.hi, 3);
  EXPECT_EQ(p->functions[3].range.kind, Range::Kind::Bool);
  EXPECT_EQ(p->functions[0].range.kind, Range::Kind::Object);
  EXPECT_EQ(p->functions[0].range.type, 1);
}

TEST(Grounding, TransitiveIncludes) {
  SpecBuilder b;
  b.type("kitchen").type("room", {"kitchen"}).type("place", {"room"});
  b.objects("kitchen", {"k"}).objects("room", {"r"}).objects("place", {"garden"});
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->types[2].objects.size(), 3u);
  EXPECT_EQ(p->types[1].objects.size(), 2u);
  EXPECT_EQ(p->types[0].objects.size(), 1u);
}

TEST(Grounding, ParametricRobotActionIsInstantiatedPerParameterTuple) {
  SpecBuilder b = household();
  SpecBuilder::effects(b.robot_action("robot-move(from: location, to: location)", "3",
                                      std::string("robot-in = from and from != to")),
                       {"robot-in := to"});
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  // 4 x 4 tuples, minus the 4 where from = to (precondition false: dropped).
  ASSERT_EQ(p->robot_actions.size(), 12u);
  EXPECT_EQ(p->robot_actions[0].name, "robot-move(r1,r2)");
  EXPECT_EQ(p->robot_actions[1].name, "robot-move(r1,r3)");
  EXPECT_EQ(p->robot_actions[2].name, "robot-move(r1,dock)");
  EXPECT_EQ(p->robot_actions[11].name, "robot-move(dock,r3)");
  const Action& a = p->robot_actions[2];
  EXPECT_EQ(a.duration, 3);
  EXPECT_EQ(p->formula_text(a.precondition), "robot-in = r1");
  EXPECT_EQ(p->pool.eval(a.cost, p->initial_states[0].values, 0, *p), 0);
  ASSERT_EQ(a.outcomes.size(), 1u);
  EXPECT_EQ(a.outcomes[0].probability, 1.0);
  ASSERT_EQ(a.outcomes[0].effects.size(), 1u);
  const Assignment& e = a.outcomes[0].effects[0];
  EXPECT_EQ(p->pool.term(e.target).op, TermOp::Slot);
  EXPECT_EQ(p->pool.term(e.target).a, 0);  // robot-in
  EXPECT_EQ(p->pool.term(e.value).op, TermOp::Const);
  EXPECT_EQ(p->pool.term(e.value).a, 3);  // dock
}

TEST(Grounding, ActionWithoutPreconditionHasEveryInstance) {
  SpecBuilder b = household();
  b.robot_action("robot-move(from: location, to: location)", "1");
  ActionSpec& clean = b.robot_action("robot-clean(r: room)", "2", std::string("robot-in = r and dirt(r) > 0"));
  SpecBuilder::outcome(clean, 0.75, {"dirt(r) := dirt(r) - 1"});
  SpecBuilder::outcome(clean, 0.25, {});
  clean.cost = T("dirt(r) + 1", 1);
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->robot_actions.size(), 16u + 3u);
  EXPECT_EQ(p->robot_actions[0].precondition, FormulaPool::kTrue);
  const Action& c2 = p->robot_actions[17];
  EXPECT_EQ(c2.name, "robot-clean(r2)");
  EXPECT_EQ(c2.duration, 2);
  ASSERT_EQ(c2.outcomes.size(), 2u);
  EXPECT_EQ(c2.outcomes[0].probability, 0.75);
  EXPECT_EQ(c2.outcomes[1].probability, 0.25);
  EXPECT_TRUE(c2.outcomes[1].effects.empty());
  const Assignment& e = c2.outcomes[0].effects.at(0);
  EXPECT_EQ(p->pool.term(e.target).a, 3);  // dirt(r2)
  std::vector<Value> s = p->initial_states[0].values;
  s[3] = 2;
  EXPECT_EQ(p->pool.eval(e.value, s, 0, *p), 1);
  EXPECT_EQ(p->pool.eval(c2.cost, s, 0, *p), 3);
  EXPECT_FALSE(p->pool.holds(c2.precondition, s, 0, *p));  // the robot is at the dock
  s[0] = 1;
  EXPECT_TRUE(p->pool.holds(c2.precondition, s, 0, *p));
}

TEST(Grounding, HumanActionIsInstantiatedFromAnAgendaEntry) {
  SpecBuilder b = with_move();
  b.human_action("watch-tv", "30");
  b.agenda("evening", 0.75, {"move(r2)", "watch-tv", "move(r3)", "move(r2)"});
  b.agenda("night", 0.25, {"move(dock)"});
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->human_actions.size(), 4u);  // each instance once
  EXPECT_EQ(p->human_actions[0].name, "move(r2)");
  EXPECT_EQ(p->human_actions[1].name, "watch-tv");
  EXPECT_EQ(p->human_actions[2].name, "move(r3)");
  EXPECT_EQ(p->human_actions[3].name, "move(dock)");
  const Action& m = p->human_actions[0];
  EXPECT_EQ(m.duration, 5);
  EXPECT_EQ(m.precondition, FormulaPool::kTrue);
  const Assignment& e = m.outcomes.at(0).effects.at(0);
  EXPECT_EQ(p->pool.term(e.target).a, 1);  // human-in
  EXPECT_EQ(p->pool.term(e.value).a, 1);   // r2
  ASSERT_EQ(p->agendas.size(), 2u);
  EXPECT_EQ(p->agendas[0].name, "evening");
  EXPECT_EQ(p->agendas[0].probability, 0.75);
  EXPECT_EQ(p->agendas[0].actions, (std::vector<std::int32_t>{0, 1, 2, 0}));
  EXPECT_EQ(p->agendas[0].duration(p->human_actions), 45);
  EXPECT_EQ(p->agendas[1].actions, (std::vector<std::int32_t>{3}));
}

TEST(Grounding, NoAgendaMeansAnIdleHuman) {
  auto p = ground_ok(household());
  ASSERT_TRUE(p);
  ASSERT_EQ(p->agendas.size(), 1u);
  EXPECT_EQ(p->agendas[0].name, "none");
  EXPECT_TRUE(p->agendas[0].actions.empty());
  EXPECT_EQ(p->horizon, 0);
}

TEST(Grounding, DefaultHorizonIsTheLongestAgendaEnd) {
  SpecBuilder b = with_move();
  b.human_action("watch-tv", "30");
  b.agenda("short", 0.5, {"move(r2)", "move(r3)"});  // 10
  b.agenda("long", 0.5, {"move(r2)", "watch-tv"});   // 35
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->longest_agenda_end(), 35);
  EXPECT_EQ(p->horizon, 35);

  b.spec.human_time = Number{10, L(1)};
  p = ground_ok(b);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->human_time, 10);
  EXPECT_EQ(p->horizon, 45);

  b.spec.horizon = Number{100, L(1)};
  p = ground_ok(b);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->horizon, 100);

  b.spec.horizon = Number{-1, L(7, 10)};
  EXPECT_EQ(errors_of(b), (Errors{"7:10: horizon must be a whole number of minutes >= 0, got -1"}));
  b.spec.horizon = Number{2.5, L(7, 10)};
  EXPECT_EQ(errors_of(b), (Errors{"7:10: horizon must be a whole number of minutes >= 0, got 2.5"}));
}

TEST(Grounding, InitialStatesAreLayeredOverTheCommonInitialState) {
  SpecBuilder b = household();
  b.init("dirt(r1)", "1").init("human-wants-drink", "true").init("request-time", "7");
  b.initial(0.25, {{"dirt(r2)", "2"}});
  b.initial(0.75, {{"human-in", "r3"}, {"dirt(r1)", "0"}});
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->initial_states.size(), 2u);
  EXPECT_EQ(p->initial_states[0].probability, 0.25);
  EXPECT_EQ(p->initial_states[1].probability, 0.75);
  //                                     robot human d1 d2 d3 drink rt
  EXPECT_EQ(p->initial_states[0].values, (std::vector<Value>{3, 0, 1, 2, 0, 1, 7}));
  EXPECT_EQ(p->initial_states[1].values, (std::vector<Value>{3, 2, 0, 0, 0, 1, 7}));
  EXPECT_EQ(p->state_to_string(p->initial_states[1].values),
            "robot-in=dock human-in=r3 dirt(r1)=0 dirt(r2)=0 dirt(r3)=0 human-wants-drink=true request-time=7");
}

TEST(Grounding, OneInitialStateWithoutAlternatives) {
  SpecBuilder b = household();
  b.function("battery", "int 5..9");  // unset numbers start at the value in range nearest 0
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->initial_states.size(), 1u);
  EXPECT_EQ(p->initial_states[0].probability, 1.0);
  EXPECT_EQ(p->initial_states[0].values, (std::vector<Value>{3, 0, 0, 0, 0, 0, 0, 5}));
}

TEST(Grounding, GoalsConstraintsAndSearchControl) {
  SpecBuilder b = household();
  b.goal("clean", "forall r: dirt(r) = 0", 0.75);
  b.goal("served", "not human-wants-drink", 0.25);
  b.constraint("apart", "forall r: (not((robot-in=r)and(human-in=r)))");
  b.constraint("drink", "always ((not(human-wants-drink=t)) or (time-elapsed-since-request<=10))");
  b.control("no-dawdling",
            "forall r: always (not ([(robot-in=r) and (dirt(r)=d) and (d>0)] and "
            "[next ((dirt(r)=d) and (not (human-in=r)))]))");
  b.spec.success_threshold = Number{0.8, L(1)};
  b.spec.require_agendas = AgendaRequirement::Completed;
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->goals.size(), 2u);
  EXPECT_EQ(p->goals[0].name, "clean");
  EXPECT_EQ(p->goals[0].weight, 0.75);
  EXPECT_EQ(p->goals[0].text, "forall r: dirt(r) = 0");
  EXPECT_FALSE(p->pool.node(p->goals[0].formula).temporal);
  ASSERT_EQ(p->constraints.size(), 2u);
  // A state-formula constraint must hold in every state.
  EXPECT_EQ(p->pool.node(p->constraints[0].formula).op, FormulaOp::Always);
  EXPECT_EQ(p->pool.node(p->constraints[1].formula).op, FormulaOp::Always);
  EXPECT_EQ(p->constraint, p->pool.conj(p->constraints[0].formula, p->constraints[1].formula));
  ASSERT_EQ(p->search_control.size(), 1u);
  EXPECT_EQ(p->control, p->search_control[0].formula);
  EXPECT_TRUE(p->pool.node(p->control).temporal);
  EXPECT_EQ(p->success_threshold, 0.8);
  EXPECT_EQ(p->require_agendas, AgendaRequirement::Completed);
}

TEST(Grounding, ObservationsAreGrounded) {
  SpecBuilder b = household();
  ActionSpec& look = b.robot_action("look(r: room)", "1", std::string("robot-in = r"));
  look.observations.push_back(ObservationSpec{T("sense dirt(r)", 1), std::nullopt});
  look.observations.push_back(ObservationSpec{T("human-in = r", 1), T("human-wants-drink", 1)});
  auto p = ground_ok(b);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->robot_actions.size(), 3u);
  const Action& l2 = p->robot_actions[1];
  ASSERT_EQ(l2.observations.size(), 2u);
  EXPECT_EQ(l2.observations[0].target, l2.observations[0].value);
  EXPECT_EQ(p->pool.term(l2.observations[0].target).a, 3);  // dirt(r2)
  EXPECT_EQ(l2.observations[0].when, FormulaPool::kTrue);
  EXPECT_EQ(p->pool.term(l2.observations[1].value).a, 1);  // r2
  EXPECT_EQ(p->formula_text(l2.observations[1].when), "human-wants-drink = true");
}

}  // namespace
}  // namespace cohabit::planner
