// Grounding phase 2b: one instance of an action schema for one tuple of objects. Every part of
// the schema (precondition, duration, cost, outcomes, observations) is grounded with the
// parameters bound, and every error is reported; the instance is dropped when there was one.
#include "planner/grounding_phases.h"

#include <cmath>
#include <stdexcept>

#include "planner/duration.h"

namespace cohabit::planner {
namespace {

/// Grounds the parts of one instance; the parameters are bound in `env_`.
class Instantiator {
 public:
  Instantiator(Binder& binder, Problem& p, Diagnostics& diags, std::vector<Binding> env)
      : binder_(binder), p_(p), diags_(diags), env_(std::move(env)) {}

  /// A whole number of minutes, known without the state, positive.
  std::optional<Time> duration(const Text& text) {
    auto d = binder_.term(text, env_);
    if (!d) return std::nullopt;
    if (!p_.pool.term_is_constant(d->id) || d->type.kind != TermType::Kind::Int) {
      diags_.error(text.loc, "a duration must be a whole number of minutes known without the state");
    } else if (p_.pool.term(d->id).a <= 0) {
      diags_.error(text.loc, "a duration must be positive, got " + std::to_string(p_.pool.term(d->id).a));
    } else if (p_.pool.term(d->id).a > kMaxMinutes) {
      // Beyond this a robot action's end would not be a Time (planner/types.h).
      diags_.error(text.loc, "a duration must be at most " + std::to_string(kMaxMinutes) + " minutes, got " +
                                 std::to_string(p_.pool.term(d->id).a));
    } else {
      return p_.pool.term(d->id).a;
    }
    return std::nullopt;
  }

  /// A distribution (D1), its points checked where they are written; human and robot actions
  /// take the same forms (a robot's branches the robot's end time, D3).
  std::optional<DurationDistribution> distribution(const DurationSpec& d) {
    DurationDistribution points;
    try {
      if (d.normal) {
        if (!d.sigma || !d.count) {
          diags_.error(d.loc, "a normal duration needs 'normal', 'sigma' and 'points'");
          return std::nullopt;
        }
        const double k = d.count->value;
        if (k != std::floor(k) || k < 1 || k > kMaxDurationPoints) {
          diags_.error(d.count->loc, "'points' must be a whole number from 1 to " + std::to_string(kMaxDurationPoints) +
                                         ", got " + format_number(k));
          return std::nullopt;
        }
        if (!(d.sigma->value >= 0) || !std::isfinite(d.sigma->value)) {
          diags_.error(d.sigma->loc, "'sigma' must be a number of minutes >= 0, got " + format_number(d.sigma->value));
          return std::nullopt;
        }
        points = normal_duration(d.normal->value, d.sigma->value, static_cast<int>(k));
      } else {
        if (d.points.empty()) {
          diags_.error(d.loc, "a duration distribution needs at least one point (`{minutes: probability}`)");
          return std::nullopt;
        }
        std::vector<DurationPoint> raw;
        double sum = 0;
        for (std::size_t i = 0; i < d.points.size(); ++i) {
          const auto& [m, pr] = d.points[i];
          if (m.value != std::floor(m.value) || m.value < 1 || m.value > kMaxMinutes) {
            diags_.error(m.loc, "a duration point must be a whole number of minutes from 1 to " +
                                    std::to_string(kMaxMinutes) + ", got " + format_number(m.value));
            return std::nullopt;
          }
          if (!(pr.value > 0 && pr.value <= 1)) {
            diags_.error(pr.loc, "a duration point's probability must be greater than 0 and at most 1, got " +
                                     format_number(pr.value));
            return std::nullopt;
          }
          for (std::size_t j = 0; j < i; ++j)
            if (d.points[j].first.value == m.value) {
              diags_.error(m.loc, "duration point " + format_number(m.value) + " is given twice");
              return std::nullopt;
            }
          raw.push_back({static_cast<Time>(m.value), pr.value});
          sum += pr.value;
        }
        if (std::fabs(sum - 1.0) > kSumTolerance) {
          diags_.error(d.loc, "the probabilities of a duration must sum to 1, got " + format_number(sum));
          return std::nullopt;
        }
        points = finite_duration(std::move(raw));
      }
    } catch (const std::invalid_argument& e) {
      diags_.error(d.loc, e.what());
      return std::nullopt;
    }
    return points;
  }

  /// A number, not negative when it is known without the state.
  std::optional<TermId> cost(const Text& text) {
    auto c = binder_.term(text, env_);
    if (!c) return std::nullopt;
    if (c->type.kind != TermType::Kind::Int) diags_.error(text.loc, "a cost must be a number");
    else if (p_.pool.term_is_constant(c->id) && p_.pool.term(c->id).a < 0) diags_.error(text.loc, "a cost must not be negative");
    else return c->id;
    return std::nullopt;
  }

  /// `f(args) := value` for each text, appended to `o`.
  void effects(const std::vector<Text>& texts, Outcome& o) {
    for (const Text& t : texts) {
      EffectParse e = parse_effect(t.text);
      if (e.error) {
        diags_.error(t.at(e.error->offset), "syntax error: " + e.error->message);
        continue;
      }
      auto target = binder_.target(*e.effect.target, t, env_);
      auto value = binder_.term(*e.effect.value, t, env_);
      if (!target || !value) continue;
      const Range* r = p_.range_of_term(target->id);
      if (!binder_.check_assignable(value->type, *r, t, e.effect.value->offset, "'" + e.effect.target->text + "'"))
        continue;
      o.effects.push_back({target->id, value->id});
    }
  }

  /// `variable = value`, `sense variable` or a boolean variable, with its `when` condition.
  std::optional<ObservationRule> observation(const ObservationSpec& ob) {
    ObservationRule rule;
    const bool sense = ob.literal.text.rfind("sense ", 0) == 0;
    const std::size_t skip = sense ? 6 : 0;
    Text inner = ob.literal;
    inner.text = ob.literal.text.substr(skip);
    inner.loc = ob.literal.at(skip);
    ParseResult pr = parse_expression(inner.text);
    if (pr.error) {
      diags_.error(inner.at(pr.error->offset), "syntax error: " + pr.error->message);
      return std::nullopt;
    }
    const Syntax* tgt = pr.tree.get();
    const Syntax* val = nullptr;
    if (!sense) {
      if (pr.tree->kind == Syntax::Kind::Eq) {
        tgt = pr.tree->kids[0].get();
        val = pr.tree->kids[1].get();
      } else if (pr.tree->kind != Syntax::Kind::Name && pr.tree->kind != Syntax::Kind::Call) {
        diags_.error(ob.literal.loc, "an observation is 'variable = value', 'sense variable' or a boolean variable");
        return std::nullopt;
      }
    }
    auto target = binder_.target(*tgt, inner, env_);
    if (!target) return std::nullopt;
    rule.target = target->id;
    if (sense) {
      rule.value = target->id;
    } else if (val) {
      auto v = binder_.term(*val, inner, env_);
      if (!v) return std::nullopt;
      if (!binder_.check_assignable(v->type, *p_.range_of_term(target->id), inner, val->offset, "'" + tgt->text + "'"))
        return std::nullopt;
      rule.value = v->id;
    } else {
      if (target->type.kind != TermType::Kind::Bool) {
        diags_.error(ob.literal.loc, "'" + tgt->text + "' is not boolean: write '" + tgt->text + " = VALUE' or 'sense " +
                                         tgt->text + "'");
        return std::nullopt;
      }
      rule.value = p_.pool.constant(1);
    }
    if (ob.when) {
      auto w = binder_.formula(*ob.when, env_, FormulaRole::Condition);
      if (!w) return std::nullopt;
      rule.when = *w;
    }
    return rule;
  }

  std::optional<FormulaId> precondition(const Text& text) { return binder_.formula(text, env_, FormulaRole::Precondition); }

 private:
  Binder& binder_;
  Problem& p_;
  Diagnostics& diags_;
  std::vector<Binding> env_;
};

}  // namespace

std::optional<Action> instantiate(const Schema& s, const std::vector<ObjectId>& args, bool robot, Binder& binder,
                                  Problem& p, Diagnostics& diags) {
  const ActionSpec& a = *s.spec;
  std::vector<Binding> env;
  Action out;
  out.name = s.sig.name;
  for (std::size_t i = 0; i < args.size(); ++i) {
    Binding b;
    b.name = s.sig.params[i].name;
    b.type.kind = TermType::Kind::Object;
    b.type.type = s.param_types[i];
    b.value = args[i];
    env.push_back(b);
    out.name += (i ? "," : "(") + p.objects[static_cast<std::size_t>(args[i])];
  }
  if (!args.empty()) out.name += ")";
  const std::size_t before = diags.items().size();
  Instantiator parts(binder, p, diags, std::move(env));
  if (robot && a.precondition) {
    if (auto f = parts.precondition(*a.precondition)) out.precondition = *f;
  }
  if (a.distribution) {
    if (auto d = parts.distribution(*a.distribution)) {
      out.duration = max_duration(*d);
      // One point is the fixed model exactly: nothing downstream tells them apart.
      if (d->size() > 1) out.durations = std::move(*d);
    }
  } else if (auto d = parts.duration(a.duration)) {
    out.duration = *d;
  }
  if (!a.cost) out.cost = p.pool.constant(0);
  else if (auto c = parts.cost(*a.cost)) out.cost = *c;
  if (a.outcomes.empty()) {
    out.outcomes.push_back(Outcome{});
  } else {
    for (const OutcomeSpec& os : a.outcomes) {
      Outcome o;
      o.probability = os.probability.value;
      parts.effects(os.effects, o);
      out.outcomes.push_back(std::move(o));
    }
  }
  for (const ObservationSpec& ob : a.observations)
    if (auto rule = parts.observation(ob)) out.observations.push_back(*rule);
  if (diags.items().size() != before) return std::nullopt;
  return out;
}

}  // namespace cohabit::planner
