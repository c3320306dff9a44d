// The phases of grounding, in the order planner/grounding.cpp runs them (as Fast Downward's
// translator runs normalize, instantiate, simplify):
//
//   1. declare symbols (declare_types.cpp, declare_variables.cpp): types, objects, their includes,
//      state variables with every slot, definitions -> the SymbolTable, and the Problem's tables;
//   2. instantiate schemas (schemas.cpp, instantiate.cpp): robot actions for every parameter
//      tuple, human actions for every instance an agenda names, the humans and their agendas;
//   3. compile formulas (compile_formulas.cpp): initial states, goals, constraints, search control;
//   4. assemble (grounding.cpp): the numeric settings, and the Problem is handed out.
//
// Each phase reads the SymbolTable explicitly and reports through Diagnostics; the order of the
// phases is the order of the errors they report. Internal to the planner: callers use ground().
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "planner/binder.h"
#include "planner/grounding_budget.h"
#include "planner/problem.h"
#include "planner/spec.h"
#include "planner/symbols.h"
#include "planner/syntax.h"

namespace cohabit::planner {

/// How far probabilities (and weights) may sum away from 1.
inline constexpr double kSumTolerance = 1e-6;

/// `%.10g`: numbers in messages as the user wrote them.
std::string format_number(double v);
/// Parses `name(x: T, ...)`; reports a syntax error at its place otherwise.
bool parse_signature_reported(const Text& t, SignatureSyntax& out, Diagnostics& diags);
/// Calls `each` with every tuple of objects of `types` (the first varying slowest) until it
/// returns false; an iteration, not a recursion, however many parameters there are.
void for_each_tuple(const Problem& p, std::span<const TypeId> types,
                    const std::function<bool(const std::vector<ObjectId>&)>& each);
/// How many tuples of objects of `types` there are, saturating at UINT64_MAX.
std::uint64_t tuple_count(const Problem& p, std::span<const TypeId> types);
/// Whether the `count` tuples of `what` (declared at `loc`) fit the steps left to grounding;
/// reports them, with their product, otherwise.
bool tuples_fit(std::uint64_t count, const std::string& what, const SourceLoc& loc, const GroundingBudget& budget,
                Diagnostics& diags);

// --- 1. Declare symbols ------------------------------------------------------------------------

/// Types and objects in declaration order, then each type's objects through its includes.
void declare_types(const ProblemSpec& spec, Problem& p, SymbolTable& symbols, Diagnostics& diags,
                   GroundingBudget& budget);
/// State variables and their slots, one per argument tuple.
void declare_functions(const ProblemSpec& spec, Problem& p, SymbolTable& symbols, Diagnostics& diags,
                       GroundingBudget& budget);
/// Definitions, parsed once here and expanded where used.
void declare_definitions(const ProblemSpec& spec, SymbolTable& symbols, Diagnostics& diags);

// --- 2. Instantiate schemas --------------------------------------------------------------------

/// A parsed action schema, grounded per parameter tuple.
struct Schema {
  const ActionSpec* spec = nullptr;
  SignatureSyntax sig;
  std::vector<TypeId> param_types;
  bool ok = true;
};

/// The human action schemas by name, and the names whose schema had errors (already reported).
struct HumanSchemas {
  std::map<std::string, Schema> by_name;
  std::set<std::string> failed;
};

/// Checks a schema's signature and outcome probabilities; std::nullopt after reporting.
std::optional<Schema> parse_schema(const ActionSpec& a, bool robot, const SymbolTable& symbols, Diagnostics& diags);
/// One grounded instance of a schema; std::nullopt when it reported errors.
std::optional<Action> instantiate(const Schema& s, const std::vector<ObjectId>& args, bool robot, Binder& binder,
                                  Problem& p, Diagnostics& diags);
/// Every robot action instance whose precondition is not false.
void ground_robot_actions(const ProblemSpec& spec, const SymbolTable& symbols, Binder& binder, Problem& p,
                          Diagnostics& diags, GroundingBudget& budget);
/// The human action schemas, checked; grounded later, per instance an agenda names.
HumanSchemas parse_human_schemas(const ProblemSpec& spec, const SymbolTable& symbols, Diagnostics& diags);
/// The humans (the objects of type `human`, docs/planner.md D5), the agendas with their owners,
/// grounding each human action instance the first time one names it, and the joint agendas; checks
/// each human's probabilities (or the joint agendas') and adds the empty agenda `none` for a human
/// without one.
void ground_agendas(const ProblemSpec& spec, const SymbolTable& symbols, HumanSchemas& human, Binder& binder,
                    Problem& p, Diagnostics& diags, GroundingBudget& budget);

// --- 3. Compile formulas -----------------------------------------------------------------------

/// The initial states: the shared assignments, then each state's own; probabilities sum to 1.
void compile_initial_states(const ProblemSpec& spec, const SymbolTable& symbols, Binder& binder, Problem& p,
                            Diagnostics& diags);
/// The goals and their weights (summing to 1).
void compile_goals(const ProblemSpec& spec, Binder& binder, Problem& p, Diagnostics& diags);
/// Constraints or search control: each one grounded (a state formula as `always`), and their conjunction.
FormulaId compile_named_formulas(const std::vector<NamedFormulaSpec>& specs, std::vector<NamedFormula>& out,
                                 FormulaRole role, Binder& binder, Problem& p);

}  // namespace cohabit::planner
