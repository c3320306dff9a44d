// The symbol table of grounding: every name a problem declares, and what it stands for.
//
// Data flow: the first grounding phase (planner/declare_types.cpp, planner/declare_variables.cpp)
// fills a SymbolTable while it appends the types, objects, state variables and slots themselves to
// the Problem; every later phase (schemas, formulas, the Binder) only reads it, to resolve a name
// to an id and to suggest the names that were meant.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/spec.h"
#include "planner/syntax.h"
#include "planner/types.h"

namespace cohabit::planner {

/// A named term or formula, expanded where used.
struct Definition {
  std::string name;
  std::vector<std::string> params;
  std::vector<TypeId> param_types;
  Text body;
  std::unique_ptr<Syntax> tree;  ///< null when the body did not parse
};

/// Names to ids: types, objects, state variables (functions, whose slots are in Problem::slots)
/// and definitions. Each map is ordered by name, which fixes the order of suggestions.
struct SymbolTable {
  std::map<std::string, TypeId> types;            ///< index into Problem::types
  std::map<std::string, ObjectId> objects;        ///< index into Problem::objects
  std::map<std::string, std::int32_t> functions;  ///< index into Problem::functions
  std::map<std::string, Definition> definitions;  ///< the definitions themselves

  /// What `name` is already declared as (`a type`, `an object`, ...), or nullptr.
  [[nodiscard]] const char* declared_as(const std::string& name) const;
  /// The type called `name`; reports `unknown type` (with a suggestion) at `loc` otherwise.
  std::optional<TypeId> type_named(const std::string& name, const SourceLoc& loc, Diagnostics& diags) const;

  [[nodiscard]] std::vector<std::string> type_names() const;
  [[nodiscard]] std::vector<std::string> object_names() const;
  [[nodiscard]] std::vector<std::string> function_names() const;
  /// State variables, then definitions: what a call `f(...)` may name.
  [[nodiscard]] std::vector<std::string> callable_names() const;
  /// Objects, state variables, then definitions: what a plain name in a term may be.
  [[nodiscard]] std::vector<std::string> value_names() const;
};

}  // namespace cohabit::planner
