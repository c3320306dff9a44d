// Grounding phase 2a: action schemas, the robot's grounded for every parameter tuple, the human's
// for every instance an agenda names.
#include <algorithm>
#include <cmath>
#include <cstdint>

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

namespace {

/// The most robots, and the most joint choices of one node (D6): each node enumerates the
/// product of every idle robot's options, and a set of robots is kept as bits of a 64-bit word.
constexpr std::size_t kMaxRobots = 64;
constexpr std::uint64_t kMaxJointChoices = 1000000;

/// With several robots: reports more robots, or more joint choices, than the search can enumerate.
void check_joint_choices(const ProblemSpec& spec, const Problem& p, Diagnostics& diags) {
  if (p.robots.size() < 2) return;
  const SourceLoc at = spec.robot_actions.empty() ? SourceLoc{} : spec.robot_actions.front().signature.loc;
  if (p.robots.size() > kMaxRobots) {
    // At the first robot too many, where the objects are listed.
    const std::string& extra = p.objects[static_cast<std::size_t>(p.robots[kMaxRobots])];
    SourceLoc where = at;
    for (const ObjectsSpec& os : spec.objects)
      for (const Text& name : os.names)
        if (name.text == extra) where = name.loc;
    diags.error(where, std::to_string(p.robots.size()) + " robots are declared; at most " + std::to_string(kMaxRobots) +
                        " can act together");
    return;
  }
  std::vector<std::uint64_t> options(p.robots.size(), 1);  // stop, and each action
  for (const Action& a : p.robot_actions) ++options[static_cast<std::size_t>(a.robot)];
  std::uint64_t product = 1;
  for (const std::uint64_t k : options) {
    product *= k;  // both at most kMaxJointChoices before the check: no overflow
    if (product > kMaxJointChoices) {
      diags.error(at, "the robots' grounded actions make more than " + std::to_string(kMaxJointChoices) +
                          " joint choices at one node (each robot's actions plus stop, multiplied)");
      return;
    }
  }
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
  // The robots (D6): the objects of type `robot`, in declaration order; none declared leaves the
  // one implicit robot of the paper's model.
  std::optional<TypeId> robot_type;
  if (auto t = symbols.types.find("robot"); t != symbols.types.end()) {
    robot_type = t->second;
    p.robots = p.types[static_cast<std::size_t>(t->second)].objects;
  }
  std::set<std::string> names;
  for (const ActionSpec& a : spec.robot_actions) {
    auto s = parse_schema(a, true, symbols, diags);
    if (!s) continue;
    if (!names.insert(s->sig.name).second) {
      diags.error(a.signature.loc, "robot action '" + s->sig.name + "' is declared twice");
      continue;
    }
    if (robot_type && !p.robots.empty()) {
      // The acting robot is the first parameter: every object of its type must be a robot.
      const Type& robots = p.types[static_cast<std::size_t>(*robot_type)];
      bool acting = !s->param_types.empty();
      if (acting)
        for (const ObjectId o : p.types[static_cast<std::size_t>(s->param_types.front())].objects)
          if (robots.index[static_cast<std::size_t>(o)] < 0) acting = false;
      if (!acting) {
        // Name the first parameter that is no robot's, so a type that merely includes the robots
        // (or a robot written second) reads as the mistake it is.
        const std::size_t at = s->sig.params.empty() ? 0 : s->sig.params.front().offset;
        const std::string instead =
            s->sig.params.empty() ? "" : ", not '" + s->sig.params.front().name + ": " + s->sig.params.front().type + "'";
        diags.error(s->sig.params.empty() ? a.signature.loc : a.signature.at(at),
                    "robot action '" + s->sig.name + "' needs the acting robot as its first parameter, of type 'robot' (" +
                        std::to_string(p.robots.size()) + " robot" + (p.robots.size() == 1 ? " is" : "s are") +
                        " declared)" + instead + ": '" + s->sig.name + "(r: robot" +
                        (s->sig.params.empty() ? "" : ", ...") + ")'");
        continue;
      }
    }
    const std::string what = "robot action '" + s->sig.name + "'";
    if (!tuples_fit(tuple_count(p, s->param_types), what, a.signature.loc, budget, diags)) continue;
    budget.at("grounding " + what, a.signature.loc);
    for_each_tuple(p, s->param_types, [&](const std::vector<ObjectId>& args) {
      budget.step();
      auto act = instantiate(*s, args, true, binder, p, diags);
      if (!act) return false;  // report a schema's errors once, not per instance
      if (robot_type && !p.robots.empty())
        act->robot = p.types[static_cast<std::size_t>(*robot_type)].index[static_cast<std::size_t>(args.front())];
      if (act->precondition != FormulaPool::kFalse) p.robot_actions.push_back(std::move(*act));
      return true;
    });
  }
  check_joint_choices(spec, p, diags);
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

namespace {

/// The most combinations of one agenda per human (the initial belief's agendas without
/// joint-agendas, D5) a problem may make: past this the initial belief alone would not fit.
constexpr std::uint64_t kMaxAgendaCombinations = 1'000'000;

/// The humans of a problem (D5) by name, for `human:` on agendas and the keys of joint agendas.
class HumanNames {
 public:
  HumanNames(const SymbolTable& symbols, const Problem& p) : symbols_(symbols), p_(p) {
    for (const ObjectId o : p.humans) names_.push_back(p.objects[static_cast<std::size_t>(o)]);
  }

  /// The position in Problem::humans of the human `t` names; std::nullopt after reporting.
  [[nodiscard]] std::optional<std::int32_t> find(const Text& t, Diagnostics& diags) const {
    auto o = symbols_.objects.find(t.text);
    if (o == symbols_.objects.end()) {
      std::string hint = did_you_mean(t.text, names_);
      if (hint.empty()) hint = " (the humans: " + list() + ")";
      diags.error(t.loc, "unknown human '" + t.text + "'" + hint);
      return std::nullopt;
    }
    // Problem::humans is the type's object list, so its index is the position there.
    const std::int32_t at = p_.types[static_cast<std::size_t>(type())].index[static_cast<std::size_t>(o->second)];
    if (at < 0) {
      diags.error(t.loc, "type mismatch: '" + t.text + "' is not a human (expected one of: " + list() + ")");
      return std::nullopt;
    }
    return at;
  }

  [[nodiscard]] const std::string& name(std::int32_t h) const { return names_[static_cast<std::size_t>(h)]; }
  /// `alice, bob`.
  [[nodiscard]] std::string list() const {
    std::string out;
    for (const std::string& n : names_) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

 private:
  [[nodiscard]] TypeId type() const { return symbols_.types.at("human"); }

  const SymbolTable& symbols_;
  const Problem& p_;
  std::vector<std::string> names_;  ///< per human, in Problem::humans order
};

/// Whose agenda `as` is (an index into Problem::humans, 0 for the one implicit human); reports
/// a `human:` that names no human, or one missing where several are declared, and returns
/// std::nullopt then (the agenda is nobody's, and no human's sum is judged).
std::optional<std::int32_t> agenda_owner(const AgendaSpec& as, const HumanNames& humans, const Problem& p,
                                         Diagnostics& diags) {
  if (as.human) {
    if (p.humans.empty()) {
      diags.error(as.human->loc, "agenda '" + as.name.text + "' names human '" + as.human->text +
                                     "', but no objects of type 'human' are declared");
      return 0;  // the one implicit human's all the same: its sum is still the one to check
    }
    return humans.find(*as.human, diags);
  }
  if (p.humans.size() > 1) {
    diags.error(as.loc, "agenda '" + as.name.text + "' needs 'human:', whose agenda it is: " +
                            std::to_string(p.humans.size()) + " humans are declared (" + humans.list() + ")");
    return std::nullopt;
  }
  return 0;  // with one declared human, that one
}

/// Without joint-agendas: each human's agenda probabilities sum to 1, and the combinations of
/// one agenda per human stay within kMaxAgendaCombinations. `owned[i]`: whether spec.agendas[i]
/// has a known owner (when one has not, its error is reported already).
void check_agenda_distributions(const ProblemSpec& spec, const std::vector<bool>& owned, const HumanNames& humans,
                                const Problem& p, Diagnostics& diags) {
  // Whose sum an agenda of unknown owner belongs to is unknown: judging the sums without it would
  // report mistakes that are none.
  if (std::find(owned.begin(), owned.end(), false) != owned.end()) return;
  const std::size_t n = p.human_count();
  std::vector<double> sum(n, 0.0);
  std::vector<const Number*> first(n, nullptr);  // each human's sum is reported at its first agenda
  std::vector<std::uint64_t> count(n, 0);
  for (std::size_t i = 0; i < spec.agendas.size(); ++i) {
    const auto h = static_cast<std::size_t>(p.agendas[i].human);
    ++count[h];
    if (!spec.agendas[i].probability) continue;
    sum[h] += spec.agendas[i].probability->value;
    if (first[h] == nullptr) first[h] = &*spec.agendas[i].probability;
  }
  for (std::size_t h = 0; h < n; ++h) {
    if (first[h] == nullptr || std::fabs(sum[h] - 1.0) <= kSumTolerance) continue;
    // One human: the message of the one-human model, word for word.
    const std::string whose =
        p.humans.size() > 1 ? " of human '" + humans.name(static_cast<std::int32_t>(h)) + "'" : "";
    diags.error(first[h]->loc, "agenda probabilities" + whose + " sum to " + format_number(sum[h]) + ", not 1");
  }
  if (p.humans.size() < 2) return;
  std::uint64_t product = 1;
  for (const std::uint64_t k : count) {
    const std::uint64_t own = std::max<std::uint64_t>(k, 1);  // none: the implicit agenda
    if (product > kMaxAgendaCombinations / own) {
      std::string counts;
      for (std::size_t h = 0; h < n && h < 8; ++h)
        counts += (h ? ", " : "") + humans.name(static_cast<std::int32_t>(h)) + ": " +
                  std::to_string(std::max<std::uint64_t>(count[h], 1));
      if (n > 8) counts += ", ...";
      diags.error(spec.agendas.front().loc,
                  "the humans' agendas make more than " + std::to_string(kMaxAgendaCombinations) +
                      " combinations of one agenda per human, the most an initial belief may hold (agendas per "
                      "human: " + counts + "); give joint-agendas instead");
      return;
    }
    product *= own;
  }
}

/// `joint-agendas` (D5): one agenda per human each, probabilities in [0, 1] summing to 1. Fills
/// Problem::joint_agendas, and sets each agenda's probability to its marginal (the sum over the
/// joint agendas naming it). `owned` as for check_agenda_distributions.
void ground_joint_agendas(const ProblemSpec& spec, const std::vector<bool>& owned, const HumanNames& humans,
                          Problem& p, Diagnostics& diags) {
  if (p.humans.empty()) {
    diags.error(spec.joint_agendas.front().loc,
                "joint-agendas name one agenda per human, but no objects of type 'human' are declared");
    return;
  }
  std::map<std::string, std::int32_t> by_name;  // the first of a name declared twice (reported)
  std::vector<std::string> agenda_names;
  for (std::size_t i = 0; i < p.agendas.size(); ++i)
    if (by_name.emplace(p.agendas[i].name, static_cast<std::int32_t>(i)).second)
      agenda_names.push_back(p.agendas[i].name);
  std::set<std::string> names;
  double sum = 0;
  for (const JointAgendaSpec& js : spec.joint_agendas) {
    JointAgenda j{js.name.text, js.probability.value, std::vector<std::int32_t>(p.humans.size(), -1)};
    if (!names.insert(j.name).second) diags.error(js.name.loc, "joint agenda '" + j.name + "' is declared twice");
    if (j.probability < 0 || j.probability > 1)
      diags.error(js.probability.loc,
                  "a joint agenda probability must be in [0, 1], got " + format_number(j.probability));
    sum += j.probability;
    bool ok = true;
    // A misspelt human is reported at its key, and a human's wrong agenda at its value, not
    // again as a human missing.
    bool keys_known = true;
    std::vector<bool> named(p.humans.size(), false);
    for (const auto& [key, value] : js.agendas) {
      const std::optional<std::int32_t> h = humans.find(key, diags);
      if (!h) {
        ok = keys_known = false;
        continue;
      }
      std::int32_t& slot = j.agendas[static_cast<std::size_t>(*h)];
      if (named[static_cast<std::size_t>(*h)]) {
        diags.error(key.loc, "human '" + key.text + "' is named twice in joint agenda '" + j.name + "'");
        ok = false;
        continue;
      }
      named[static_cast<std::size_t>(*h)] = true;
      auto a = by_name.find(value.text);
      if (a == by_name.end()) {
        std::string hint = did_you_mean(value.text, agenda_names);
        if (hint.empty()) {
          std::string own;  // what this human's entry may name
          for (std::size_t i = 0; i < p.agendas.size(); ++i)
            if (owned[i] && p.agendas[i].human == *h) own += (own.empty() ? "" : ", ") + p.agendas[i].name;
          hint = own.empty() ? " (human '" + key.text + "' has no agendas)"
                             : " (the agendas of '" + key.text + "': " + own + ")";
        }
        diags.error(value.loc, "unknown agenda '" + value.text + "'" + hint);
        ok = false;
        continue;
      }
      if (!owned[static_cast<std::size_t>(a->second)]) {
        ok = false;  // whose it is is reported already, at its `human:`
        continue;
      }
      const std::int32_t owner = p.agendas[static_cast<std::size_t>(a->second)].human;
      if (owner != *h) {
        diags.error(value.loc, "agenda '" + value.text + "' is an agenda of human '" + humans.name(owner) +
                                   "', not of '" + key.text + "'");
        ok = false;
        continue;
      }
      slot = a->second;
    }
    for (std::size_t h = 0; keys_known && h < j.agendas.size(); ++h) {
      if (named[h]) continue;
      diags.error(js.loc, "joint agenda '" + j.name + "' names no agenda for human '" +
                              humans.name(static_cast<std::int32_t>(h)) + "' (each names one agenda per human)");
      ok = false;
    }
    if (ok) p.joint_agendas.push_back(std::move(j));
  }
  if (std::fabs(sum - 1.0) > kSumTolerance)
    diags.error(spec.joint_agendas.front().probability.loc,
                "joint agenda probabilities sum to " + format_number(sum) + ", not 1");
  for (const JointAgenda& j : p.joint_agendas)
    for (const std::int32_t a : j.agendas) p.agendas[static_cast<std::size_t>(a)].probability += j.probability;
}

}  // namespace

void ground_agendas(const ProblemSpec& spec, const SymbolTable& symbols, HumanSchemas& human, Binder& binder,
                    Problem& p, Diagnostics& diags, GroundingBudget& budget) {
  // The humans (D5): the objects of type `human`, in declaration order (Type::objects is sorted by
  // object id); none declared leaves the one implicit human of the paper's model.
  if (auto t = symbols.types.find("human"); t != symbols.types.end())
    p.humans = p.types[static_cast<std::size_t>(t->second)].objects;
  const HumanNames humans(symbols, p);
  const bool joint = !spec.joint_agendas.empty();
  std::map<std::string, std::int32_t> instances;  // `name,arg,...` -> index into p.human_actions
  std::set<std::string> names;
  std::vector<bool> owned;  // per agenda: whether its owner is known
  for (const AgendaSpec& as : spec.agendas) {
    Agenda ag;
    ag.name = as.name.text;
    if (!names.insert(ag.name).second) diags.error(as.name.loc, "agenda '" + ag.name + "' is declared twice");
    const std::optional<std::int32_t> owner = agenda_owner(as, humans, p, diags);
    owned.push_back(owner.has_value());
    ag.human = owner.value_or(0);
    if (joint) {
      // One source of truth: the joint agendas' (ground_joint_agendas sums them into marginals).
      ag.probability = 0;
      if (as.probability)
        diags.error(as.probability->loc, "agenda '" + ag.name + "' has a probability, but joint-agendas give the "
                                                                 "probabilities: leave it out");
    } else if (!as.probability) {
      // The loader's message when no file gives joint-agendas (a spec built otherwise, or an
      // empty `joint-agendas: []`).
      diags.error(as.loc, "missing key 'probability' in agenda");
    } else {
      ag.probability = as.probability->value;
      if (ag.probability < 0 || ag.probability > 1)
        diags.error(as.probability->loc,
                    "an agenda probability must be in [0, 1], got " + format_number(ag.probability));
    }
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
  if (joint) {
    ground_joint_agendas(spec, owned, humans, p, diags);
    return;
  }
  check_agenda_distributions(spec, owned, humans, p, diags);
  // A human with no forecast does nothing the robot must account for: the empty agenda `none`.
  // After the declared agendas, so that p.agendas[i] stays spec.agendas[i].
  std::vector<bool> has(p.human_count(), false);
  for (const Agenda& a : p.agendas) has[static_cast<std::size_t>(a.human)] = true;
  for (std::size_t h = 0; h < has.size(); ++h)
    if (!has[h]) p.agendas.push_back(Agenda{"none", 1.0, {}, std::nullopt, {}, static_cast<std::int32_t>(h)});
}

}  // namespace cohabit::planner
