// Readers for the declarative sections: types, objects, functions, definitions, agendas, joint
// agendas, initial states and named formulas. Actions are read in yaml_actions.cpp.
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

/// How many more '(' than ')' `s` has.
int open_parentheses(const std::string& s) {
  int depth = 0;
  for (const char c : s) depth += c == '(' ? 1 : c == ')' ? -1 : 0;
  return depth;
}

/// Reports the action instances YAML cut in two at a comma: in the flow list `[go(alice, den)]`
/// the items are `go(alice` and `den)`. Said as such, with the quoting that keeps it whole,
/// rather than as two syntax errors in grounding. False when it reported one.
bool check_cut_instances(FileReader& reader, const std::vector<Text>& actions) {
  bool ok = true;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    int depth = open_parentheses(actions[i].text);
    if (depth <= 0) continue;
    std::string whole = actions[i].text;
    std::string pieces = "'" + actions[i].text + "'";
    std::size_t j = i + 1;
    for (; j < actions.size() && depth > 0; ++j) {
      whole += ", " + actions[j].text;
      pieces += " and '" + actions[j].text + "'";
      depth += open_parentheses(actions[j].text);
    }
    if (depth != 0) continue;  // no piece closes it: a syntax error, which grounding reports
    reader.error(actions[i].loc, "YAML cut the action '" + whole + "' at its comma into " + pieces +
                                     ": quote it, \"" + whole + "\"");
    ok = false;
    i = j - 1;
  }
  return ok;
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

void read_agendas(FileReader& reader, const Entry& section, std::vector<planner::AgendaSpec>& out,
                  std::vector<std::size_t>& missing_probability) {
  for (const YAML::Node& item : map_items(reader, section)) {
    Fields f(reader, item, "in agenda", {"name", "probability", "actions", "human"});
    planner::AgendaSpec agenda;
    agenda.loc = f.loc();
    std::optional<Text> name = f.required_text("name");
    // Reported as required, as it is without joint-agendas (today's message, at today's place);
    // the loader withdraws the error when joint-agendas give the probabilities instead.
    const bool given = f.find("probability") != nullptr;
    const std::size_t before = reader.error_count();
    std::optional<planner::Number> probability = f.required_positive("probability");
    if (!given && reader.error_count() > before) missing_probability.push_back(before);
    const Entry* human = f.find("human");
    if (human != nullptr) agenda.human = reader.text(human->value, "human", human->key.loc);
    const Entry* actions = f.require("actions");
    if (actions != nullptr) agenda.actions = reader.text_list(actions->value, "actions", actions->key.loc);
    const bool whole = check_cut_instances(reader, agenda.actions);
    // A probability given but malformed (reported) drops the agenda, as an absent one does not.
    if (!name || (given && !probability) || actions == nullptr || (human != nullptr && !agenda.human) || !whole)
      continue;
    agenda.name = std::move(*name);
    agenda.probability = probability;
    out.push_back(std::move(agenda));
  }
}

void read_joint_agendas(FileReader& reader, const Entry& section, std::vector<planner::JointAgendaSpec>& out) {
  for (const YAML::Node& item : map_items(reader, section)) {
    Fields f(reader, item, "in joint agenda", {"name", "probability", "agendas"});
    planner::JointAgendaSpec joint;
    joint.loc = f.loc();
    std::optional<Text> name = f.required_text("name");
    std::optional<planner::Number> probability = f.required_positive("probability");
    const Entry* agendas = f.require("agendas");
    bool ok = name && probability && agendas != nullptr;
    if (agendas != nullptr) {
      // human -> agenda name; each key and value keeps its place for grounding's messages.
      for (const Entry& e : named_entries(reader, agendas->value, "agendas", agendas->key.loc)) {
        if (std::optional<Text> agenda = reader.text(e.value, e.key.text, e.key.loc)) {
          joint.agendas.emplace_back(e.key, std::move(*agenda));
        } else {
          ok = false;
        }
      }
    }
    if (!ok) continue;
    joint.name = std::move(*name);
    joint.probability = *probability;
    out.push_back(std::move(joint));
  }
}

void read_robots_under_way(FileReader& reader, const Entry& section, std::vector<planner::RobotUnderWaySpec>& out) {
  // One entry per robot, and at most 64 robots act together (D6): a longer list is refused
  // before its entries are read.
  if (section.value.IsSequence() && !reader.at_most(section.value, section.key.text, section.key.loc, 64, "entries"))
    return;
  for (const YAML::Node& item : map_items(reader, section)) {
    Fields f(reader, item, "in robot under way", {"action", "start", "end"});
    planner::RobotUnderWaySpec entry;
    entry.loc = f.loc();
    std::optional<Text> action = f.required_text("action");
    const Entry* start = f.require("start");
    std::optional<planner::Number> begun =
        start != nullptr ? reader.minutes(start->value, "start", start->key.loc, false) : std::nullopt;
    std::optional<planner::Number> end;
    bool ok = action && begun;
    if (const Entry* e = f.find("end")) {
      end = reader.minutes(e->value, "end", e->key.loc, false);
      ok = ok && end.has_value();
    }
    if (!ok) continue;
    entry.action = std::move(*action);
    entry.start = *begun;
    entry.end = end;
    out.push_back(std::move(entry));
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
