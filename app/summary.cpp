// Formatting of the grounded problem summary (see summary.h).
#include "app/summary.h"

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>

namespace cohabit::app {

using planner::Action;
using planner::FormulaPool;
using planner::Problem;
using planner::TermId;

namespace {

/// A number as short text: `0.5`, `600`, `0.333333`.
std::string num(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

/// `name` followed by spaces up to `width`.
std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

/// Rows of cells, printed with every column but the last padded to its widest cell.
class Table {
 public:
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void row(std::string label, std::string text) { row({std::move(label), std::move(text)}); }
  void print(std::ostringstream& out, const std::string& indent) const {
    std::vector<std::size_t> width;
    for (const auto& cells : rows_) {
      width.resize(std::max(width.size(), cells.size()), 0);
      for (std::size_t i = 0; i + 1 < cells.size(); ++i) width[i] = std::max(width[i], cells[i].size());
    }
    for (const auto& cells : rows_) {
      std::string line = indent;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        line += i + 1 < cells.size() ? pad(cells[i], width[i]) + "  " : cells[i];
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << '\n';
    }
  }
  [[nodiscard]] bool empty() const { return rows_.empty(); }

 private:
  std::vector<std::vector<std::string>> rows_;
};

/// `count noun` with a plural `s` when needed.
std::string count(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

void header(std::ostringstream& out, const std::string& title) { out << '\n' << title << '\n'; }

std::string range_text(const Problem& p, const planner::Range& r) {
  switch (r.kind) {
    case planner::Range::Kind::Object: return r.type >= 0 ? p.types[r.type].name : "?";
    case planner::Range::Kind::Bool: return "bool";
    case planner::Range::Kind::Int: return "int " + std::to_string(r.lo) + ".." + std::to_string(r.hi);
  }
  return "?";
}

/// A value term as text, naming objects and booleans when it is a constant compared with `target`.
std::string value_text(const Problem& p, TermId target, TermId value) {
  const planner::TermNode& n = p.pool.term(value);
  if (n.op == planner::TermOp::Const) return p.value_name(target, n.a);
  return p.pool.term_to_string(value, p);
}

void describe_action(std::ostringstream& out, const Problem& p, const Action& a, bool robot) {
  out << "  " << a.name << '\n';
  Table t;
  // With declared robots (D6), the acting robot of a robot action.
  if (robot && !p.robots.empty())
    t.row("robot", p.objects[static_cast<std::size_t>(p.robots[static_cast<std::size_t>(a.robot)])]);
  if (a.durations.empty()) {
    t.row("duration", std::to_string(a.duration));
  } else {
    std::string points;
    for (const planner::DurationPoint& dp : a.durations)
      points += (points.empty() ? "{" : ", ") + std::to_string(dp.minutes) + ": " + num(dp.probability);
    t.row("duration", points + "} (at most " + std::to_string(a.duration) + ")");
  }
  t.row("cost", p.pool.term_to_string(a.cost, p));
  if (a.precondition != FormulaPool::kTrue) t.row("precondition", p.formula_text(a.precondition));
  for (const planner::Outcome& o : a.outcomes) {
    std::string effects;
    for (const planner::Assignment& e : o.effects) {
      if (!effects.empty()) effects += "; ";
      effects += p.pool.term_to_string(e.target, p) + " := " + value_text(p, e.target, e.value);
    }
    t.row("outcome " + num(o.probability), effects.empty() ? "(no effects)" : effects);
  }
  bool first = true;
  for (const planner::ObservationRule& r : a.observations) {
    std::string text = r.value == r.target
                           ? "sense " + p.pool.term_to_string(r.target, p)
                           : p.pool.term_to_string(r.target, p) + " = " + value_text(p, r.target, r.value);
    if (r.when != FormulaPool::kTrue) text += " when " + p.formula_text(r.when);
    t.row(first ? "observes" : "", std::move(text));
    first = false;
  }
  t.print(out, "    ");
}

void describe_actions(std::ostringstream& out, const Problem& p, const std::string& title,
                      const std::vector<Action>& actions, bool robot) {
  header(out, title + " (" + std::to_string(actions.size()) + " grounded)");
  if (actions.empty()) out << "  (none)\n";
  for (const Action& a : actions) describe_action(out, p, a, robot);
}

/// The declared robots (D6), in declaration order, each with how many grounded actions it has;
/// nothing when the problem has the one implicit robot.
void describe_robots(std::ostringstream& out, const Problem& p) {
  if (p.robots.empty()) return;
  header(out, "robots (" + std::to_string(p.robots.size()) + ")");
  std::vector<std::size_t> actions(p.robots.size(), 0);
  for (const Action& a : p.robot_actions) ++actions[static_cast<std::size_t>(a.robot)];
  Table t;
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    std::string what = count(actions[r], "grounded action");
    // A robot busy when the plan starts (`robots-under-way`): what it does, from when to when.
    for (const planner::RobotUnderWay& u : p.under_way)
      if (static_cast<std::size_t>(u.robot) == r)
        what += ", under way with " + p.robot_actions[static_cast<std::size_t>(u.action)].name + " from minute " +
                std::to_string(u.start) + " to " + std::to_string(u.end);
    t.row(p.objects[static_cast<std::size_t>(p.robots[r])], what);
  }
  t.print(out, "  ");
}

void describe_types_and_state(std::ostringstream& out, const Problem& p) {
  header(out, "types and objects (" + count(p.types.size(), "type") + ", " + count(p.objects.size(), "object") + ")");
  Table types;
  for (const planner::Type& t : p.types) {
    std::string names;
    for (planner::ObjectId o : t.objects) names += (names.empty() ? "" : " ") + p.objects[o];
    types.row(t.name, names.empty() ? "(no objects)" : names);
  }
  if (types.empty()) out << "  (none)\n";
  types.print(out, "  ");

  header(out, "state variables (" + count(p.slots.size(), "slot") + ")");
  Table slots;
  for (const planner::Slot& s : p.slots) slots.row(s.name + ":", range_text(p, p.functions[s.function].range));
  if (slots.empty()) out << "  (none)\n";
  slots.print(out, "  ");
}

void describe_agendas_and_states(std::ostringstream& out, const Problem& p) {
  header(out, "agendas (" + std::to_string(p.agendas.size()) + ")");
  Table agendas;
  for (const planner::Agenda& a : p.agendas) {
    std::string names;
    for (std::int32_t i : a.actions) names += (names.empty() ? "" : ", ") + p.human_actions[i].name;
    std::vector<std::string> row{a.name};
    // With declared humans (D5), whose agenda it is; with joint agendas its probability is the marginal.
    if (!p.humans.empty()) row.push_back(p.objects[static_cast<std::size_t>(p.humans[static_cast<std::size_t>(a.human)])]);
    row.insert(row.end(), {"p=" + num(a.probability), std::to_string(a.duration(p.human_actions)) + " min",
                           names.empty() ? "(no actions)" : names});
    agendas.row(row);
  }
  if (agendas.empty()) out << "  (none)\n";
  agendas.print(out, "  ");
  if (!p.joint_agendas.empty()) {
    header(out, "joint agendas (" + std::to_string(p.joint_agendas.size()) + ")");
    Table joint;
    for (const planner::JointAgenda& j : p.joint_agendas) {
      std::string names;
      for (const std::int32_t a : j.agendas) names += (names.empty() ? "" : " + ") + p.agendas[static_cast<std::size_t>(a)].name;
      joint.row({j.name, "p=" + num(j.probability), names});
    }
    joint.print(out, "  ");
  }

  header(out, "initial states (" + std::to_string(p.initial_states.size()) + ")");
  Table states;
  for (const planner::InitialState& s : p.initial_states) {
    states.row("p=" + num(s.probability), p.state_to_string(s.values));
  }
  if (states.empty()) out << "  (none)\n";
  states.print(out, "  ");
}

void describe_formulas(std::ostringstream& out, const Problem& p) {
  header(out, "goals (" + std::to_string(p.goals.size()) + ")");
  Table goals;
  for (const planner::Goal& g : p.goals) goals.row({g.name, "weight " + num(g.weight), g.text});
  if (goals.empty()) out << "  (none)\n";
  goals.print(out, "  ");

  const std::pair<const char*, const std::vector<planner::NamedFormula>*> lists[] = {
      {"constraints", &p.constraints}, {"search control", &p.search_control}};
  for (const auto& [title, list] : lists) {
    header(out, std::string(title) + " (" + std::to_string(list->size()) + ")");
    Table t;
    for (const planner::NamedFormula& f : *list) t.row(f.name, f.text);
    if (t.empty()) out << "  (none)\n";
    t.print(out, "  ");
  }
}

const char* requirement_text(planner::AgendaRequirement r) {
  switch (r) {
    case planner::AgendaRequirement::Any: return "any";
    case planner::AgendaRequirement::Completed: return "completed";
    case planner::AgendaRequirement::NotCompleted: return "not-completed";
  }
  return "?";
}

}  // namespace

std::string describe(const Problem& problem) {
  std::ostringstream out;
  out << "problem " << (problem.name.empty() ? "(unnamed)" : problem.name) << '\n';
  describe_types_and_state(out, problem);
  describe_robots(out, problem);
  describe_actions(out, problem, "robot actions", problem.robot_actions, true);
  describe_actions(out, problem, "human actions", problem.human_actions, false);
  describe_agendas_and_states(out, problem);
  describe_formulas(out, problem);

  header(out, "settings");
  Table settings;
  settings.row("horizon", std::to_string(problem.horizon) + " min");
  settings.row("success threshold",
               problem.success_threshold ? num(*problem.success_threshold) : std::string("none"));
  settings.row("robot time", std::to_string(problem.robot_time));
  settings.row("human time", std::to_string(problem.human_time));
  settings.row("required agendas", requirement_text(problem.require_agendas));
  settings.print(out, "  ");
  return out.str();
}

}  // namespace cohabit::app
