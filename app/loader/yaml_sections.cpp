// Readers for the declarative sections: types, objects, functions, definitions, agendas,
// initial states and named formulas. Actions are read in yaml_actions.cpp.
#include "app/loader/yaml_sections.h"

namespace cohabit::app::yaml {

using planner::SourceLoc;
using planner::Text;

namespace {

/// The items of a list section that are maps; reports the others.
std::vector<YAML::Node> map_items(FileReader& reader, const Entry& section) {
  std::vector<YAML::Node> out;
  if (!reader.expect_list(section.value, section.key.text, section.key.loc) || !section.value.IsSequence()) {
    return out;
  }
  const SourceLoc list_loc = reader.loc(section.value, section.key.loc);
  for (const YAML::Node& item : section.value) {
    if (!item.IsMap()) {
      reader.error(reader.loc(item, list_loc),
                   "expected a map in '" + section.key.text + "', got " + describe_node(item));
      continue;
    }
    out.push_back(item);
  }
  return out;
}

}  // namespace

void read_types(FileReader& reader, const Entry& section, std::vector<planner::TypeSpec>& out) {
  for (const Entry& e : named_entries(reader, section.value, section.key.text, section.key.loc)) {
    planner::TypeSpec type{e.key, {}};
    if (e.value.IsMap()) {
      Fields f(reader, e.value, "in type '" + e.key.text + "'", {"includes"});
      if (const Entry* inc = f.find("includes")) type.includes = reader.text_list(inc->value, "includes", inc->key.loc);
    } else if (!e.value.IsNull()) {
      reader.error(reader.loc(e.value, e.key.loc),
                   "expected {} or {includes: [...]} for type '" + e.key.text + "', got " + describe_node(e.value));
      continue;
    }
    out.push_back(std::move(type));
  }
}

void read_objects(FileReader& reader, const Entry& section, std::vector<planner::ObjectsSpec>& out) {
  for (const Entry& e : named_entries(reader, section.value, section.key.text, section.key.loc)) {
    planner::ObjectsSpec objects{e.key, {}};
    if (!e.value.IsNull()) objects.names = reader.text_list(e.value, e.key.text, e.key.loc);
    out.push_back(std::move(objects));
  }
}

void read_functions(FileReader& reader, const Entry& section, std::vector<planner::FunctionSpec>& out) {
  for (const Entry& e : named_entries(reader, section.value, section.key.text, section.key.loc)) {
    if (std::optional<Text> range = reader.text(e.value, e.key.text, e.key.loc)) {
      out.push_back(planner::FunctionSpec{e.key, std::move(*range)});
    }
  }
}

void read_definitions(FileReader& reader, const Entry& section, std::vector<planner::DefinitionSpec>& out) {
  for (const Entry& e : named_entries(reader, section.value, section.key.text, section.key.loc)) {
    if (std::optional<Text> body = reader.text(e.value, e.key.text, e.key.loc)) {
      out.push_back(planner::DefinitionSpec{e.key, std::move(*body)});
    }
  }
}

void read_agendas(FileReader& reader, const Entry& section, std::vector<planner::AgendaSpec>& out) {
  for (const YAML::Node& item : map_items(reader, section)) {
    Fields f(reader, item, "in agenda", {"name", "probability", "actions"});
    planner::AgendaSpec agenda;
    agenda.loc = f.loc();
    std::optional<Text> name = f.required_text("name");
    std::optional<planner::Number> probability = f.required_positive("probability");
    const Entry* actions = f.require("actions");
    if (actions != nullptr) agenda.actions = reader.text_list(actions->value, "actions", actions->key.loc);
    if (!name || !probability || actions == nullptr) continue;
    agenda.name = std::move(*name);
    agenda.probability = *probability;
    out.push_back(std::move(agenda));
  }
}

void read_assignments(FileReader& reader, const Entry& section,
                      std::vector<std::pair<Text, Text>>& out) {
  for (const Entry& e : named_entries(reader, section.value, section.key.text, section.key.loc)) {
    if (!e.value.IsScalar()) {
      reader.error(reader.loc(e.value, e.key.loc),
                   "expected a value for '" + e.key.text + "', got " + describe_node(e.value));
      continue;
    }
    if (std::optional<Text> value = reader.text(e.value, e.key.text, e.key.loc)) {
      out.emplace_back(e.key, std::move(*value));
    }
  }
}

void read_initial_states(FileReader& reader, const Entry& section, std::vector<planner::InitialStateSpec>& out) {
  for (const YAML::Node& item : map_items(reader, section)) {
    Fields f(reader, item, "in initial state", {"probability", "state"});
    planner::InitialStateSpec state;
    state.loc = f.loc();
    std::optional<planner::Number> probability = f.required_positive("probability");
    const Entry* assignments = f.require("state");
    if (assignments != nullptr) read_assignments(reader, *assignments, state.assignments);
    if (!probability || assignments == nullptr) continue;
    state.probability = *probability;
    out.push_back(std::move(state));
  }
}

void read_named_formulas(FileReader& reader, const Entry& section, FormulaKind kind,
                         std::vector<planner::NamedFormulaSpec>& out) {
  for (const YAML::Node& item : map_items(reader, section)) {
    const bool goal = kind == FormulaKind::Goal;
    const char* context = goal                              ? "in goal"
                          : kind == FormulaKind::Constraint ? "in constraint"
                                                            : "in search-control rule";
    Fields f = goal ? Fields(reader, item, context, {"name", "formula", "weight"})
                    : Fields(reader, item, context, {"name", "formula"});
    planner::NamedFormulaSpec spec;
    spec.loc = f.loc();
    std::optional<Text> name = f.required_text("name");
    std::optional<Text> formula = f.required_text("formula");
    bool ok = name && formula;
    if (goal) {
      spec.weight = f.required_positive("weight");
      ok = ok && spec.weight;
    }
    if (!ok) continue;
    spec.name = std::move(*name);
    spec.formula = std::move(*formula);
    out.push_back(std::move(spec));
  }
}

}  // namespace cohabit::app::yaml
