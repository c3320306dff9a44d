// Grounding phase 2a: action schemas, the robot's grounded for every parameter tuple, the human's
// for every instance an agenda names.
#include <cmath>

#include "planner/grounding_phases.h"
#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

/// Reports outcome probabilities outside [0, 1] or not summing to 1; false when it did.
bool check_outcome_probabilities(const ActionSpec& a, const std::string& name, Diagnostics& diags) {
  if (a.outcomes.empty()) return true;
  bool ok = true;
  double sum = 0;
  for (const OutcomeSpec& o : a.outcomes) {
    if (o.probability.value < 0 || o.probability.value > 1) {
      diags.error(o.probability.loc, "an outcome probability must be in [0, 1], got " + format_number(o.probability.value));
      ok = false;
    }
    sum += o.probability.value;
  }
  if (std::fabs(sum - 1.0) > kSumTolerance) {
    diags.error(a.outcomes.front().loc, "outcome probabilities of '" + name + "' sum to " + format_number(sum) + ", not 1");
    ok = false;
  }
  return ok;
}

/// The objects an agenda's `name(a, b)` names, checked against the schema's parameter types;
/// std::nullopt after reporting.
std::optional<std::vector<ObjectId>> instance_args(const Text& t, const InstanceSyntax& in, const Schema& s,
                                                   const SymbolTable& symbols, const Problem& p, Diagnostics& diags) {
  std::vector<ObjectId> args;
  bool ok = true;
  for (std::size_t i = 0; i < in.args.size(); ++i) {
    auto o = symbols.objects.find(in.args[i]);
    const Type& type = p.types[static_cast<std::size_t>(s.param_types[i])];
    if (o == symbols.objects.end()) {
      diags.error(t.at(in.arg_offsets[i]),
                  "unknown object '" + in.args[i] + "'" + did_you_mean(in.args[i], symbols.object_names()));
      ok = false;
    } else if (type.index[static_cast<std::size_t>(o->second)] < 0) {
      diags.error(t.at(in.arg_offsets[i]), "type mismatch: '" + in.args[i] + "' is not a " + type.name);
      ok = false;
    } else {
      args.push_back(o->second);
    }
  }
  if (!ok) return std::nullopt;
  return args;
}

}  // namespace

std::optional<Schema> parse_schema(const ActionSpec& a, bool robot, const SymbolTable& symbols, Diagnostics& diags) {
  Schema s;
  s.spec = &a;
  if (!parse_signature_reported(a.signature, s.sig, diags)) return std::nullopt;
  std::set<std::string> seen;
  for (const auto& prm : s.sig.params) {
    if (prm.name.empty()) {
      diags.error(a.signature.at(prm.offset), "action parameters need a name and a type: 'x: " + prm.type + "'");
      s.ok = false;
      continue;
    }
    if (!seen.insert(prm.name).second) diags.error(a.signature.at(prm.offset), "parameter '" + prm.name + "' appears twice");
    auto ty = symbols.type_named(prm.type, a.signature.at(prm.offset), diags);
    if (!ty) s.ok = false;
    s.param_types.push_back(ty.value_or(0));
  }
  if (!robot && a.precondition) {
    diags.error(a.precondition->loc, "human actions have no precondition");
    s.ok = false;
  }
  if (!check_outcome_probabilities(a, s.sig.name, diags)) s.ok = false;
  if (!s.ok) return std::nullopt;
  return s;
}

void ground_robot_actions(const ProblemSpec& spec, const SymbolTable& symbols, Binder& binder, Problem& p,
                          Diagnostics& diags, GroundingBudget& budget) {
  std::set<std::string> names;
  for (const ActionSpec& a : spec.robot_actions) {
    auto s = parse_schema(a, true, symbols, diags);
    if (!s) continue;
    if (!names.insert(s->sig.name).second) {
      diags.error(a.signature.loc, "robot action '" + s->sig.name + "' is declared twice");
      continue;
    }
    const std::string what = "robot action '" + s->sig.name + "'";
    if (!tuples_fit(tuple_count(p, s->param_types), what, a.signature.loc, budget, diags)) continue;
    budget.at("grounding " + what, a.signature.loc);
    for_each_tuple(p, s->param_types, [&](const std::vector<ObjectId>& args) {
      budget.step();
      auto act = instantiate(*s, args, true, binder, p, diags);
      if (!act) return false;  // report a schema's errors once, not per instance
      if (act->precondition != FormulaPool::kFalse) p.robot_actions.push_back(std::move(*act));
      return true;
    });
  }
}

HumanSchemas parse_human_schemas(const ProblemSpec& spec, const SymbolTable& symbols, Diagnostics& diags) {
  HumanSchemas human;
  for (const ActionSpec& a : spec.human_actions) {
    auto s = parse_schema(a, false, symbols, diags);
    if (!s) {
      human.failed.insert(a.signature.text.substr(0, a.signature.text.find('(')));
      continue;
    }
    if (human.by_name.count(s->sig.name)) {
      diags.error(a.signature.loc, "human action '" + s->sig.name + "' is declared twice");
      continue;
    }
    human.by_name.emplace(s->sig.name, std::move(*s));
  }
  return human;
}

void ground_agendas(const ProblemSpec& spec, const SymbolTable& symbols, HumanSchemas& human, Binder& binder,
                    Problem& p, Diagnostics& diags, GroundingBudget& budget) {
  std::map<std::string, std::int32_t> instances;  // `name,arg,...` -> index into p.human_actions
  std::set<std::string> names;
  double sum = 0;
  for (const AgendaSpec& as : spec.agendas) {
    Agenda ag;
    ag.name = as.name.text;
    if (!names.insert(ag.name).second) diags.error(as.name.loc, "agenda '" + ag.name + "' is declared twice");
    ag.probability = as.probability.value;
    if (ag.probability < 0 || ag.probability > 1)
      diags.error(as.probability.loc, "an agenda probability must be in [0, 1], got " + format_number(ag.probability));
    sum += ag.probability;
    for (const Text& t : as.actions) {
      budget.at("grounding agenda '" + ag.name + "'", t.loc);
      budget.step();
      InstanceParse ip = parse_instance(t.text);
      if (ip.error) {
        diags.error(t.at(ip.error->offset), "syntax error: " + ip.error->message);
        continue;
      }
      const InstanceSyntax& in = ip.instance;
      auto hs = human.by_name.find(in.name);
      if (hs == human.by_name.end()) {
        if (!human.failed.count(in.name)) {
          std::vector<std::string> known;
          for (const auto& [n, _] : human.by_name) known.push_back(n);
          diags.error(t.loc, "unknown human action '" + in.name + "'" + did_you_mean(in.name, known));
        }
        continue;
      }
      const Schema& s = hs->second;
      if (in.args.size() != s.param_types.size()) {
        diags.error(t.loc, "human action '" + in.name + "' takes " + std::to_string(s.param_types.size()) +
                               (s.param_types.size() == 1 ? " argument" : " arguments") + ", got " +
                               std::to_string(in.args.size()));
        continue;
      }
      auto args = instance_args(t, in, s, symbols, p, diags);
      if (!args) continue;
      std::string key = in.name;
      for (ObjectId o : *args) {
        key += ',';  // (not `"," + to_string`: GCC 12 warns falsely, -Wrestrict)
        key += std::to_string(o);
      }
      if (human.failed.count(in.name)) continue;  // its errors are reported once
      auto it = instances.find(key);
      if (it == instances.end()) {
        auto act = instantiate(s, *args, false, binder, p, diags);
        if (!act) {
          human.failed.insert(in.name);
          continue;
        }
        it = instances.emplace(key, static_cast<std::int32_t>(p.human_actions.size())).first;
        p.human_actions.push_back(std::move(*act));
      }
      if (it->second >= 0) ag.actions.push_back(it->second);
    }
    p.agendas.push_back(std::move(ag));
  }
  if (spec.agendas.empty()) {
    // No forecast: the human does nothing the robot must account for.
    p.agendas.push_back(Agenda{"none", 1.0, {}, std::nullopt, {}});
  } else if (std::fabs(sum - 1.0) > kSumTolerance) {
    diags.error(spec.agendas.front().probability.loc, "agenda probabilities sum to " + format_number(sum) + ", not 1");
  }
}

}  // namespace cohabit::planner
