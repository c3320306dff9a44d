// Readers for the sections of a problem or domain file, one function per top-level key.
//
// Each reader takes the section's entry (its key, for locations, and its value), checks the shape
// of every item and appends what it finds to the matching ProblemSpec list, so sections from
// included files and from the including file concatenate. Errors go to the FileReader's
// Diagnostics; a bad item is skipped and reading continues with the next one. Semantic checks
// (names, formula syntax, probability sums) are left to planner grounding.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "app/loader/yaml_reader.h"
#include "planner/spec.h"

namespace cohabit::app::yaml {

/// `types:` a map of type name -> `{}`, empty, or `{includes: [types]}`.
void read_types(FileReader& reader, const Entry& section, std::vector<planner::TypeSpec>& out);

/// `objects:` a map of type -> list of object names.
void read_objects(FileReader& reader, const Entry& section, std::vector<planner::ObjectsSpec>& out);

/// `functions:` a map of signature -> range text.
void read_functions(FileReader& reader, const Entry& section, std::vector<planner::FunctionSpec>& out);

/// `definitions:` a map of name (possibly with parameters) -> term or formula text.
void read_definitions(FileReader& reader, const Entry& section, std::vector<planner::DefinitionSpec>& out);

/// `robot-actions:` (human = false) or `human-actions:` (human = true): a list of action maps.
void read_actions(FileReader& reader, const Entry& section, bool human, std::vector<planner::ActionSpec>& out);

/// `agendas:` a list of {name, probability, actions, human}. An agenda without `probability` is
/// kept, since `joint-agendas` may give the probabilities (docs/planner.md D5); its "missing key"
/// error is reported all the same, and that error's index in the Diagnostics appended to
/// `missing_probability`, for the loader to withdraw once some file turns out to give
/// `joint-agendas` (known only when every file is read).
void read_agendas(FileReader& reader, const Entry& section, std::vector<planner::AgendaSpec>& out,
                  std::vector<std::size_t>& missing_probability);

/// `joint-agendas:` a list of {name, probability, agendas: {human: agenda, ...}} (D5).
void read_joint_agendas(FileReader& reader, const Entry& section, std::vector<planner::JointAgendaSpec>& out);

/// `robots-under-way:` a list of {action, start, end} (D6), `end` optional.
void read_robots_under_way(FileReader& reader, const Entry& section, std::vector<planner::RobotUnderWaySpec>& out);

/// A map of variable -> value text (`initial-state:`, or `state:` of an alternative).
void read_assignments(FileReader& reader, const Entry& section,
                      std::vector<std::pair<planner::Text, planner::Text>>& out);

/// `initial-states:` a list of {probability, state}.
void read_initial_states(FileReader& reader, const Entry& section, std::vector<planner::InitialStateSpec>& out);

/// Which list of named formulas a section fills; goals carry a required weight.
enum class FormulaKind { Goal, Constraint, SearchControl };

/// `goals:`, `constraints:` / `interaction-constraints:`, `search-control:`: lists of
/// {name, formula} (goals also `weight`).
void read_named_formulas(FileReader& reader, const Entry& section, FormulaKind kind,
                         std::vector<planner::NamedFormulaSpec>& out);

}  // namespace cohabit::app::yaml
