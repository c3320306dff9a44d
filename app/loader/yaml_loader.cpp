// Loading of one file and its includes, and dispatch of the top-level sections.
#include "app/loader/yaml_loader.h"

#include <filesystem>
#include <set>
#include <vector>

#include "app/loader/yaml_reader.h"
#include "app/loader/yaml_sections.h"
#include "planner/grounding.h"

namespace cohabit::app {

using planner::Diagnostics;
using planner::ProblemSpec;
using planner::SourceLoc;
using planner::Text;

namespace {

namespace fs = std::filesystem;
using yaml::Entry;
using yaml::Fields;
using yaml::FileReader;


/// The identity of a file for cycle and diamond detection.
std::string identity(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  if (ec) p = fs::absolute(path, ec).lexically_normal();
  return p.string();
}

/// The path of `entry` as written in `including`'s include list.
std::string resolve(const std::string& including, const std::string& entry) {
  const fs::path p(entry);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(including).parent_path() / p).lexically_normal().string();
}

/// Loads files recursively into one ProblemSpec.
class Loader {
 public:
  explicit Loader(Diagnostics& diags) : diags_(diags) {}

  /// Loads `path`; `from` is the include entry naming it (nullptr for the top-level file). With
  /// `given`, that text stands for the file's contents (the top-level file of load_problem_text).
  void load(const std::string& path, const SourceLoc* from, ProblemSpec& spec,
            const std::string* given = nullptr);
  /// The errors to withdraw once every file is read: an agenda's missing `probability` is no
  /// error when some file gives `joint-agendas` (D5), which carry the probabilities then.
  /// Indexes into the Diagnostics, increasing.
  [[nodiscard]] std::vector<std::size_t> withdrawn() const {
    return joint_agendas_seen_ ? missing_probability_ : std::vector<std::size_t>{};
  }

 private:
  void read_root(FileReader& reader, const YAML::Node& root, ProblemSpec& spec);
  void read_includes(FileReader& reader, const Entry& entry, ProblemSpec& spec);
  void read_scalars(FileReader& reader, Fields& f, ProblemSpec& spec);

  Diagnostics& diags_;
  std::vector<std::string> stack_;        ///< identities of the files being loaded
  std::vector<std::string> stack_names_;  ///< the same, as displayed
  std::set<std::string> done_;
  std::vector<std::size_t> missing_probability_;  ///< read_agendas()'s deferred errors
  bool joint_agendas_seen_ = false;                ///< some file has a `joint-agendas` section
};

void Loader::load(const std::string& path, const SourceLoc* from, ProblemSpec& spec, const std::string* given) {
  const SourceLoc at = from ? *from : SourceLoc{path, 0, 0};
  const std::string id = identity(path);
  for (std::size_t i = 0; i < stack_.size(); ++i) {
    if (stack_[i] != id) continue;
    std::string chain;
    for (std::size_t j = i; j < stack_.size(); ++j) chain += stack_names_[j] + " -> ";
    diags_.error(at, "include cycle: " + chain + path);
    return;
  }
  if (done_.contains(id)) return;  // already merged through another include
  done_.insert(id);

  const std::optional<std::string> source = given ? std::optional<std::string>(*given) : yaml::read_file(path);
  if (!source) {
    diags_.error(at, "cannot open file '" + path + "'");
    return;
  }
  FileReader reader(path, *source, diags_);
  // An empty file is refused, included or not: it is a truncated or wrong file far more often
  // than a problem with nothing in it (an included file must add something too).
  const std::optional<YAML::Node> root =
      yaml::load_document(reader, *source, from ? "a problem or domain: a map of sections" : "a problem: a map of sections");
  if (!root) return;
  stack_.push_back(id);
  stack_names_.push_back(path);
  try {
    read_root(reader, *root, spec);
  } catch (const YAML::Exception& e) {
    diags_.error(e.mark.is_null() ? SourceLoc{path, 1, 1} : SourceLoc{path, e.mark.line + 1, e.mark.column + 1},
                 "cannot read yaml: " + e.msg);
  }
  stack_.pop_back();
  stack_names_.pop_back();
}

void Loader::read_includes(FileReader& reader, const Entry& entry, ProblemSpec& spec) {
  for (const Text& file : reader.text_list(entry.value, "include", entry.key.loc)) {
    load(resolve(reader.path(), file.text), &file.loc, spec);
  }
}

void Loader::read_root(FileReader& reader, const YAML::Node& root, ProblemSpec& spec) {
  if (!root.IsMap()) {
    reader.error(reader.loc(root, SourceLoc{reader.path(), 1, 1}),
                 "expected a map of sections at the top level, got " + yaml::describe_node(root));
    return;
  }
  Fields f(reader, root, "at the top level",
           {"include", "problem", "domain", "types", "objects", "functions", "definitions", "robot-actions",
            "human-actions", "agendas", "joint-agendas", "initial-state", "initial-states", "goals", "constraints",
            "interaction-constraints", "search-control", "success-threshold", "horizon", "robot-time",
            "human-time", "require-agendas", "robots-under-way"});
  // Included files first, so that this file's single values win and its lists come after.
  if (const Entry* include = f.find("include")) read_includes(reader, *include, spec);

  for (const Entry& e : f.entries()) {
    const std::string& key = e.key.text;
    if (key == "types") yaml::read_types(reader, e, spec.types);
    else if (key == "objects") yaml::read_objects(reader, e, spec.objects);
    else if (key == "functions") yaml::read_functions(reader, e, spec.functions);
    else if (key == "definitions") yaml::read_definitions(reader, e, spec.definitions);
    else if (key == "robot-actions") yaml::read_actions(reader, e, false, spec.robot_actions);
    else if (key == "human-actions") yaml::read_actions(reader, e, true, spec.human_actions);
    else if (key == "agendas") yaml::read_agendas(reader, e, spec.agendas, missing_probability_);
    else if (key == "joint-agendas") {
      joint_agendas_seen_ = true;
      yaml::read_joint_agendas(reader, e, spec.joint_agendas);
    }
    else if (key == "initial-state") yaml::read_assignments(reader, e, spec.initial_state);
    else if (key == "initial-states") yaml::read_initial_states(reader, e, spec.initial_states);
    else if (key == "goals") yaml::read_named_formulas(reader, e, yaml::FormulaKind::Goal, spec.goals);
    else if (key == "constraints" || key == "interaction-constraints")
      yaml::read_named_formulas(reader, e, yaml::FormulaKind::Constraint, spec.constraints);
    else if (key == "search-control")
      yaml::read_named_formulas(reader, e, yaml::FormulaKind::SearchControl, spec.search_control);
    else if (key == "robots-under-way") yaml::read_robots_under_way(reader, e, spec.robots_under_way);
  }
  read_scalars(reader, f, spec);
}

void Loader::read_scalars(FileReader& reader, Fields& f, ProblemSpec& spec) {
  // `problem:` wins over `domain:` in the same file.
  for (const char* key : {"domain", "problem"}) {
    const Entry* e = f.find(key);
    if (e == nullptr) continue;
    if (std::optional<Text> name = reader.text(e->value, key, e->key.loc)) {
      spec.name = name->text;
      spec.loc = name->loc;
    }
  }
  if (const Entry* e = f.find("success-threshold")) {
    if (auto n = reader.positive(e->value, "success-threshold", e->key.loc)) spec.success_threshold = n;
  }
  if (const Entry* e = f.find("horizon")) {
    if (auto n = reader.minutes(e->value, "horizon", e->key.loc, true)) spec.horizon = n;
  }
  if (const Entry* e = f.find("robot-time")) {
    if (auto n = reader.minutes(e->value, "robot-time", e->key.loc, false)) spec.robot_time = n;
  }
  if (const Entry* e = f.find("human-time")) {
    if (auto n = reader.minutes(e->value, "human-time", e->key.loc, false)) spec.human_time = n;
  }
  if (const Entry* e = f.find("require-agendas")) {
    if (std::optional<Text> t = reader.text(e->value, "require-agendas", e->key.loc)) {
      if (t->text == "any") spec.require_agendas = planner::AgendaRequirement::Any;
      else if (t->text == "completed") spec.require_agendas = planner::AgendaRequirement::Completed;
      else if (t->text == "not-completed") spec.require_agendas = planner::AgendaRequirement::NotCompleted;
      else
        reader.error(t->loc, "expected one of 'any', 'completed', 'not-completed' for 'require-agendas', got '" +
                                 t->text + "'");
    }
  }
}

}  // namespace

namespace {

std::optional<ProblemSpec> load_problem(const std::string& path, const std::string* source, Diagnostics& diags) {
  // Collected apart first, so that errors found to be none once every file is read (Loader::
  // withdrawn) can be left out while the others keep their order.
  Diagnostics found;
  ProblemSpec spec;
  Loader loader(found);
  try {
    loader.load(path, nullptr, spec, source);
  } catch (const std::exception& e) {
    found.error(SourceLoc{path, 0, 0}, std::string("cannot read file: ") + e.what());
  }
  const std::vector<std::size_t> withdrawn = loader.withdrawn();
  bool failed = false;
  auto skip = withdrawn.begin();
  for (std::size_t i = 0; i < found.items().size(); ++i) {
    if (skip != withdrawn.end() && *skip == i) {
      ++skip;
      continue;
    }
    diags.error(found.items()[i].loc, found.items()[i].message);
    failed = true;
  }
  if (failed) return std::nullopt;
  return spec;
}

}  // namespace

std::optional<ProblemSpec> load_problem_file(const std::string& path, Diagnostics& diags) {
  return load_problem(path, nullptr, diags);
}

std::optional<ProblemSpec> load_problem_text(const std::string& path, const std::string& source,
                                             Diagnostics& diags) {
  return load_problem(path, &source, diags);
}

std::unique_ptr<planner::Problem> load_grounded_problem_within(const std::string& path, Diagnostics& diags,
                                                               const planner::Termination& budget) {
  const std::optional<ProblemSpec> spec = load_problem_file(path, diags);
  return spec ? planner::ground(*spec, diags, budget) : nullptr;
}

std::unique_ptr<planner::Problem> load_grounded_problem(const std::string& path, Diagnostics& diags) {
  return load_grounded_problem_within(path, diags, {});
}

}  // namespace cohabit::app
