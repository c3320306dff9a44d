// Several humans in problem files (docs/planner.md D5): `human:` on agendas and `joint-agendas`.
// Every mistake is refused by `cohabit plan` with its file, line, column and what was expected,
// exit 2, and nothing else reported. (What a good file grounds to is tested in-process,
// tests/planner/humans_grounding_test.cpp.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/refused_cli.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::run_cohabit;
using refused_testing::Errors;

/// Lines 1-21 of every file: two humans, alice and bob, in three rooms. `type` renames the type
/// `human` (to declare no humans), `humans` replaces the objects of that type.
std::string head(const std::string& type = "human", const std::vector<std::string>& humans = {"alice", "bob"}) {
  std::string objects;
  std::string rooms;  // everyone starts in room a
  for (const std::string& h : humans) {
    objects += (objects.empty() ? "" : ", ") + h;
    rooms += ", human-in(" + h + "): a";
  }
  return "problem: two\n"
         "types:\n"
         "  room: {}\n"
         "  " + type + ": {}\n"
         "objects:\n"
         "  room: [a, b, c]\n"
         "  " + type + ": [" + objects + "]\n"
         "functions:\n"
         "  robot-in: room\n"
         "  human-in(" + type + "): room\n"
         "robot-actions:\n"
         "  - {action: \"move(to: room)\", duration: 2, effects: [\"robot-in := to\"]}\n"
         "  - {action: wait, duration: 1}\n"
         "human-actions:\n"
         "  - {action: \"go(h: " + type + ", to: room)\", duration: 3, effects: [\"human-in(h) := to\"]}\n"
         "  - {action: stay, duration: 5}\n"
         "initial-state: {robot-in: c" + rooms + "}\n"
         "constraints:\n"
         "  - {name: apart, formula: \"forall h in " + type + ": not (robot-in = human-in(h))\"}\n"
         "goals:\n"
         "  - {name: in-a, formula: \"robot-in = a\", weight: 1}\n";
}

/// Lines 22-26: alice's agendas A1 and A2 and bob's B1, without probabilities, then
/// `joint-agendas:`; the joint agendas follow from line 27.
const char* const kJointHead =
    "agendas:\n"
    "  - {name: A1, human: alice, actions: [stay]}\n"
    "  - {name: A2, human: alice, actions: [\"go(alice, b)\"]}\n"
    "  - {name: B1, human: bob, actions: [stay]}\n"
    "joint-agendas:\n";

/// The shared refusal check (tests/app/refused_cli.h), in this suite's directory.
void expect_refused(const std::vector<refused_testing::Case>& cases) { refused_testing::expect_refused("humans", cases); }

TEST(HumansCli, AgendasNameTheirHuman) {
  expect_refused({
      {head() +
           "agendas:\n"
           "  - {name: A1, probability: 1, actions: [stay]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:5: agenda 'A1' needs 'human:', whose agenda it is: 2 humans are declared (alice, bob)"}},
      // Nor are the sums judged then: whose sum A1 is part of is unknown.
      {head() +
           "agendas:\n"
           "  - {name: A1, probability: 0.5, actions: [stay]}\n"
           "  - {name: A2, human: alice, probability: 0.5, actions: [stay]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:5: agenda 'A1' needs 'human:', whose agenda it is: 2 humans are declared (alice, bob)"}},
      {head() +
           "agendas:\n"
           "  - {name: A1, human: alcie, probability: 1, actions: [stay]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:23: unknown human 'alcie' (did you mean 'alice'?)"}},
      {head() +
           "agendas:\n"
           "  - {name: A1, human: zed, probability: 1, actions: [stay]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:23: unknown human 'zed' (the humans: alice, bob)"}},
      {head() +
           "agendas:\n"
           "  - {name: A1, human: a, probability: 1, actions: [stay]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:23: type mismatch: 'a' is not a human (expected one of: alice, bob)"}},
      {head("person") +
           "agendas:\n"
           "  - {name: A1, human: alice, probability: 1, actions: [stay]}\n",
       {"23:23: agenda 'A1' names human 'alice', but no objects of type 'human' are declared"}},
      {head() +
           "agendas:\n"
           "  - {name: A1, humans: alice, probability: 1, actions: [stay]}\n",
       {"23:16: unknown key 'humans' in agenda (did you mean 'human'?)"}},
      {head() +
           "agendas:\n"
           "  - {name: A1, human: [alice], probability: 1, actions: [stay]}\n",
       {"23:23: expected a string for 'human', got a sequence"}},
      // An instance of several arguments in a flow list must be quoted, or YAML splits it.
      {head() +
           "agendas:\n"
           "  - {name: A1, human: alice, probability: 1, actions: [stay, go(alice, b)]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:62: YAML cut the action 'go(alice, b)' at its comma into 'go(alice' and 'b)': quote it, "
        "\"go(alice, b)\""}},
  });
}

TEST(HumansCli, EachHumansAgendasSumToOne) {
  expect_refused({
      {head() +
           "agendas:\n"
           "  - {name: A1, human: alice, probability: 0.5, actions: [stay]}\n"
           "  - {name: A2, human: alice, probability: 0.25, actions: [stay]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:43: agenda probabilities of human 'alice' sum to 0.75, not 1"}},
      // One declared human: the one-human message, word for word.
      {head("human", {"alice"}) +
           "agendas:\n"
           "  - {name: A1, probability: 0.5, actions: [stay]}\n"
           "  - {name: A2, human: alice, probability: 0.25, actions: [stay]}\n",
       {"23:29: agenda probabilities sum to 0.75, not 1"}},
      // Without joint-agendas every agenda needs its probability (loader_test pins the message too).
      {head() +
           "agendas:\n"
           "  - {name: A1, human: alice, actions: [stay]}\n"
           "  - {name: B1, human: bob, probability: 1, actions: [stay]}\n",
       {"23:5: missing key 'probability' in agenda"}},
      // An empty list of joint agendas gives no probabilities: the same message, from grounding.
      {head() +
           "agendas:\n"
           "  - {name: A1, human: alice, actions: [stay]}\n"
           "joint-agendas: []\n",
       {"23:5: missing key 'probability' in agenda"}},
  });
}

TEST(HumansCli, AtMostAMillionCombinationsWithoutJointAgendas) {
  std::string text = head() + "agendas:\n";
  for (int i = 0; i < 1001; ++i)
    text += "  - {name: a" + std::to_string(i) + ", human: alice, probability: 0.000999000999000999, actions: []}\n";
  for (int i = 0; i < 1000; ++i)
    text += "  - {name: b" + std::to_string(i) + ", human: bob, probability: 0.001, actions: []}\n";
  expect_refused({{text,
                   {"23:5: the humans' agendas make more than 1000000 combinations of one agenda per human, the most "
                    "an initial belief may hold (agendas per human: alice: 1001, bob: 1000); give joint-agendas "
                    "instead"}}});
}

TEST(HumansCli, JointAgendasNameOneAgendaPerHuman) {
  const std::string joint = head() + kJointHead;
  expect_refused({
      {head() +
           "agendas:\n"
           "  - {name: A1, human: alice, probability: 1, actions: [stay]}\n"
           "  - {name: B1, human: bob, actions: [stay]}\n"
           "joint-agendas:\n"
           "  - {name: J1, probability: 1, agendas: {alice: A1, bob: B1}}\n",
       {"23:43: agenda 'A1' has a probability, but joint-agendas give the probabilities: leave it out"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: A1}}\n",
       {"27:5: joint agenda 'J1' names no agenda for human 'bob' (each names one agenda per human)"}},
      // A misspelt human is reported at its key, not again as missing.
      {joint + "  - {name: J1, probability: 1, agendas: {alice: A1, bbo: B1}}\n",
       {"27:53: unknown human 'bbo' (did you mean 'bob'?)"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: A1, bob: B1, carol: A2}}\n",
       {"27:62: unknown human 'carol' (the humans: alice, bob)"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: A3, bob: B1}}\n",
       {"27:49: unknown agenda 'A3' (did you mean 'A1'?)"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: zzz, bob: B1}}\n",
       {"27:49: unknown agenda 'zzz' (the agendas of 'alice': A1, A2)"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: B1, bob: B1}}\n",
       {"27:49: agenda 'B1' is an agenda of human 'bob', not of 'alice'"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: A1, alice: A2, bob: B1}}\n",
       {"27:53: duplicate key 'alice' in 'agendas'"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: [A1], bob: B1}}\n",
       {"27:49: expected a string for 'alice', got a sequence"}},
  });
}

TEST(HumansCli, JointAgendasAreADistribution) {
  const std::string joint = head() + kJointHead;
  expect_refused({
      {joint +
           "  - {name: J1, probability: 0.5, agendas: {alice: A1, bob: B1}}\n"
           "  - {name: J1, probability: 0.5, agendas: {alice: A2, bob: B1}}\n",
       {"28:12: joint agenda 'J1' is declared twice"}},
      {joint + "  - {name: J1, probability: 1.5, agendas: {alice: A1, bob: B1}}\n",
       {"27:29: a joint agenda probability must be in [0, 1], got 1.5",
        "27:29: joint agenda probabilities sum to 1.5, not 1"}},
      {joint +
           "  - {name: J1, probability: 0.5, agendas: {alice: A1, bob: B1}}\n"
           "  - {name: J2, probability: 0.25, agendas: {alice: A2, bob: B1}}\n",
       {"27:29: joint agenda probabilities sum to 0.75, not 1"}},
      {joint + "  - {name: J1, probability: 0, agendas: {alice: A1, bob: B1}}\n",
       {"27:29: 'probability' must be positive, got 0"}},
      {head("person") +
           "agendas:\n"
           "  - {name: A1, actions: [stay]}\n"
           "joint-agendas:\n"
           "  - {name: J1, probability: 1, agendas: {alice: A1}}\n",
       {"25:5: joint-agendas name one agenda per human, but no objects of type 'human' are declared"}},
  });
}

TEST(HumansCli, JointAgendaKeysAreChecked) {
  const std::string joint = head() + kJointHead;
  expect_refused({
      {joint + "  - {name: J1, probability: 1, agenda: {alice: A1, bob: B1}}\n",
       {"27:32: unknown key 'agenda' in joint agenda (did you mean 'agendas'?)"}},
      {joint + "  - {name: J1, probability: 1, agendas: {alice: A1, bob: B1}, weight: 1}\n",
       {"27:63: unknown key 'weight' in joint agenda (expected one of: name, probability, agendas)"}},
      {joint + "  - {name: J1, probability: 1}\n", {"27:5: missing key 'agendas' in joint agenda"}},
      {joint + "  - {probability: 1, agendas: {alice: A1, bob: B1}}\n", {"27:5: missing key 'name' in joint agenda"}},
      {joint + "  - J1\n", {"27:5: expected a map in 'joint-agendas', got 'J1'"}},
      {joint + "  - {name: J1, probability: 1, agendas: [A1, B1]}\n",
       {"27:41: expected a map for 'agendas', got a sequence"}},
  });
}

TEST(HumansCli, CheckListsEachAgendasHumanAndTheJointAgendas) {
  const std::string dir = testing::fresh_dir("humans", "check");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/p.yaml";
  std::ofstream(file) << head() + kJointHead +
                             "  - {name: J1, probability: 0.25, agendas: {alice: A1, bob: B1}}\n"
                             "  - {name: J2, probability: 0.75, agendas: {alice: A2, bob: B1}}\n";
  const auto r = run_cohabit("check " + file);
  ASSERT_EQ(r.code, 0) << r.output;
  // Each agenda with its human and its marginal probability; then the joint agendas.
  EXPECT_NE(r.output.find("  A1  alice  p=0.25  5 min  stay\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  B1  bob    p=1     5 min  stay\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("joint agendas (2)\n  J1  p=0.25  A1 + B1\n  J2  p=0.75  A2 + B1\n"), std::string::npos)
      << r.output;
  // And it plans: the robot waits in c, which neither ever enters.
  const auto plan = run_cohabit("plan " + file);
  EXPECT_EQ(plan.code, 0) << plan.output;
  EXPECT_NE(plan.output.find("status: optimal"), std::string::npos) << plan.output;
}

}  // namespace
}  // namespace cohabit::app
