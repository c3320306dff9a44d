// Test helper: builds a ProblemSpec programmatically, as a loader would, with every Text and
// Number located in the fictitious file "t.yaml".
//
// Anything given as a plain string or number gets a fresh line >= 1000 (column 1), so tests that
// check a location place the text under test explicitly with T("text", line, col) / N(v, line, col)
// at a small line number that cannot collide.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/grounding.h"
#include "planner/problem.h"
#include "planner/spec.h"

namespace cohabit::planner::test {

inline constexpr const char* kFile = "t.yaml";

inline int next_auto_line() {
  static int line = 1000;
  return line++;
}

inline SourceLoc L(int line, int col = 1) { return SourceLoc{kFile, line, col}; }
inline Text T(std::string s, int line, int col = 1) { return Text{std::move(s), L(line, col), 1}; }
inline Number N(double v, int line, int col = 1) { return Number{v, L(line, col)}; }

/// A Text given either explicitly or as a string (auto-located).
struct Src {
  Text text;
  Src(const char* s) : text{s, L(next_auto_line()), 1} {}         // NOLINT(google-explicit-constructor)
  Src(std::string s) : text{std::move(s), L(next_auto_line()), 1} {}  // NOLINT(google-explicit-constructor)
  Src(Text t) : text(std::move(t)) {}                               // NOLINT(google-explicit-constructor)
  operator Text() const { return text; }                            // NOLINT(google-explicit-constructor)
};

/// A Number given either explicitly or as a value (auto-located).
struct Num {
  Number number;
  Num(double v) : number{v, L(next_auto_line())} {}  // NOLINT(google-explicit-constructor)
  Num(Number n) : number(std::move(n)) {}            // NOLINT(google-explicit-constructor)
};

inline std::vector<Text> texts(const std::vector<Src>& v) {
  std::vector<Text> out;
  out.reserve(v.size());
  for (const Src& s : v) out.push_back(s.text);
  return out;
}

/// Builds a ProblemSpec. References returned by the adders stay valid only until the next call
/// that adds to the same list.
class SpecBuilder {
 public:
  ProblemSpec spec;

  SpecBuilder() {
    spec.name = "test";
    spec.loc = L(1);
  }

  SpecBuilder& type(Src name, std::vector<Src> includes = {}) {
    spec.types.push_back(TypeSpec{name.text, texts(includes)});
    return *this;
  }
  SpecBuilder& objects(Src type, std::vector<Src> names) {
    spec.objects.push_back(ObjectsSpec{type.text, texts(names)});
    return *this;
  }
  SpecBuilder& function(Src signature, Src range) {
    spec.functions.push_back(FunctionSpec{signature.text, range.text});
    return *this;
  }
  SpecBuilder& definition(Src name, Src body) {
    spec.definitions.push_back(DefinitionSpec{name.text, body.text});
    return *this;
  }

  ActionSpec& robot_action(Src signature, Src duration, std::optional<Src> precondition = std::nullopt) {
    ActionSpec a;
    a.signature = signature.text;
    a.duration = duration.text;
    if (precondition) a.precondition = precondition->text;
    a.loc = a.signature.loc;
    spec.robot_actions.push_back(std::move(a));
    return spec.robot_actions.back();
  }
  ActionSpec& human_action(Src signature, Src duration) {
    ActionSpec a;
    a.signature = signature.text;
    a.duration = duration.text;
    a.loc = a.signature.loc;
    spec.human_actions.push_back(std::move(a));
    return spec.human_actions.back();
  }
  /// Adds an outcome to an action; its loc is that of its probability.
  static ActionSpec& outcome(ActionSpec& a, Num probability, std::vector<Src> effects) {
    a.outcomes.push_back(OutcomeSpec{probability.number, texts(effects), probability.number.loc});
    return a;
  }
  /// A deterministic action's effects: one outcome of probability 1.
  static ActionSpec& effects(ActionSpec& a, std::vector<Src> effects) { return outcome(a, 1.0, std::move(effects)); }

  AgendaSpec& agenda(Src name, Num probability, std::vector<Src> actions) {
    spec.agendas.push_back(AgendaSpec{name.text, probability.number, texts(actions), name.text.loc, std::nullopt});
    return spec.agendas.back();
  }

  SpecBuilder& init(Src variable, Src value) {
    spec.initial_state.emplace_back(variable.text, value.text);
    return *this;
  }
  InitialStateSpec& initial(Num probability, std::vector<std::pair<Src, Src>> assignments,
                            std::optional<SourceLoc> loc = std::nullopt) {
    InitialStateSpec s;
    s.probability = probability.number;
    for (auto& [var, value] : assignments) s.assignments.emplace_back(var.text, value.text);
    s.loc = loc.value_or(s.probability.loc);
    spec.initial_states.push_back(std::move(s));
    return spec.initial_states.back();
  }

  SpecBuilder& goal(Src name, Src formula, std::optional<Num> weight) {
    NamedFormulaSpec g{name.text, formula.text, std::nullopt, name.text.loc};
    if (weight) g.weight = weight->number;
    spec.goals.push_back(std::move(g));
    return *this;
  }
  SpecBuilder& goal(Src name, Src formula, double weight) { return goal(std::move(name), std::move(formula), Num(weight)); }
  SpecBuilder& constraint(Src name, Src formula) {
    spec.constraints.push_back(NamedFormulaSpec{name.text, formula.text, std::nullopt, name.text.loc});
    return *this;
  }
  SpecBuilder& control(Src name, Src formula) {
    spec.search_control.push_back(NamedFormulaSpec{name.text, formula.text, std::nullopt, name.text.loc});
    return *this;
  }

  [[nodiscard]] std::unique_ptr<Problem> ground(Diagnostics& diags) const { return planner::ground(spec, diags); }
};

/// The small household of the tests:
///   types     room {r1, r2, r3}; location includes room, plus dock
///   functions robot-in: location, human-in: location, dirt(room): int 0..3,
///             human-wants-drink: bool, request-time: int 0..1000
///   definition time-elapsed-since-request = time - request-time
///   initial   robot-in = dock, human-in = r1 (everything else 0 / false)
/// Object ids: r1 0, r2 1, r3 2, dock 3. Slots: robot-in 0, human-in 1, dirt(r1..r3) 2..4,
/// human-wants-drink 5, request-time 6.
inline SpecBuilder household() {
  SpecBuilder b;
  b.type("room").type("location", {"room"});
  b.objects("room", {"r1", "r2", "r3"}).objects("location", {"dock"});
  b.function("robot-in", "location")
      .function("human-in", "location")
      .function("dirt(room)", "int 0..3")
      .function("human-wants-drink", "bool")
      .function("request-time", "int 0..1000");
  b.definition("time-elapsed-since-request", "time - request-time");
  b.init("robot-in", "dock").init("human-in", "r1");
  return b;
}

/// `line:col: message` of every diagnostic, in the order found.
inline std::vector<std::string> messages(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const Diagnostic& x : d.items())
    out.push_back(std::to_string(x.loc.line) + ":" + std::to_string(x.loc.col) + ": " + x.message);
  return out;
}

/// Grounds a spec that must fail; returns its errors as `line:col: message`, in the order found.
inline std::vector<std::string> errors_of(const SpecBuilder& b) {
  Diagnostics d;
  auto p = b.ground(d);
  EXPECT_FALSE(p) << "grounded without errors";
  EXPECT_FALSE(d.ok());
  for (const Diagnostic& x : d.items()) EXPECT_EQ(x.loc.file, kFile) << x.message;
  return messages(d);
}

/// Grounds a spec that must succeed.
inline std::unique_ptr<Problem> ground_ok(const SpecBuilder& b) {
  Diagnostics d;
  auto p = b.ground(d);
  EXPECT_TRUE(d.ok()) << d.format();
  EXPECT_TRUE(p);
  return p;
}

}  // namespace cohabit::planner::test
