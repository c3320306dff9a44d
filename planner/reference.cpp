#include "planner/reference.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cohabit::planner {

ReferenceModel::ReferenceModel(const Problem& problem, bool use_control)
    : problem_(problem), use_control_(use_control), timed_(problem.pool.node(problem.constraint).mentions_time) {
  // Each robot's actions in grounding order (D6): Action::robot names the acting robot, 0 for
  // the implicit one and for one declared robot, which therefore own every action.
  by_robot_.resize(problem.robot_count());
  for (std::size_t i = 0; i < problem.robot_actions.size(); ++i) {
    const std::int32_t r = problem.robot_actions[i].robot;
    if (r < 0 || static_cast<std::size_t>(r) >= by_robot_.size())
      throw std::logic_error("robot action '" + problem.robot_actions[i].name + "' has no acting robot");
    by_robot_[static_cast<std::size_t>(r)].push_back(static_cast<std::int32_t>(i));
  }
}

std::vector<std::pair<RefSituation, double>> ReferenceModel::initial() const {
  std::vector<std::pair<RefSituation, double>> out;
  const std::size_t humans = problem_.human_count();
  const std::vector<JointAgenda> joint = problem_.initial_agendas();
  for (const InitialState& is : problem_.initial_states) {
    for (const JointAgenda& j : joint) {
      if (j.agendas.size() != humans)
        throw std::logic_error("joint agenda '" + j.name + "' names " + std::to_string(j.agendas.size()) +
                               " agenda(s) for " + std::to_string(humans) + " human(s)");
      // Per human, its agenda and the points of its first action's duration: the monitor's
      // forecast for an activity under way when it gave one, else the action's own distribution;
      // a finished agenda has d = 0.
      std::vector<const Agenda*> own;
      std::vector<DurationDistribution> first;
      for (const std::int32_t index : j.agendas) {
        const Agenda& ag = problem_.agendas.at(static_cast<std::size_t>(index));
        own.push_back(&ag);
        if (ag.actions.empty()) first.push_back(DurationDistribution{DurationPoint{0, 1.0}});
        else first.push_back(ag.first_durations.empty() ? duration_points(human(ag.actions.front())) : ag.first_durations);
      }
      // Every combination of the humans' points, the first human's varying slowest (an odometer
      // whose last digit turns fastest).
      std::vector<std::size_t> digit(humans, 0);
      for (bool more = true; more;) {
        double p = is.probability * j.probability;
        for (std::size_t h = 0; h < humans; ++h) p *= first[h][digit[h]].probability;
        if (p > 0) {
          RefSituation s;
          s.state = is.values;
          s.rt = problem_.robot_time;
          s.others.resize(humans - 1);
          Time earliest = s.rt;
          for (std::size_t h = 0; h < humans; ++h) {
            s.ht_of(h) = own[h]->start_or(problem_.human_time);
            s.d_of(h) = first[h][digit[h]].minutes;
            s.agenda_of(h) = own[h]->actions;
            earliest = std::min(earliest, s.ht_of(h));
          }
          // Several robots (D6): every one idle at robot-time, but those the problem has under way.
          if (problem_.several_robots()) s.robots.assign(problem_.robots.size(), RefRobot{});
          for (const RobotUnderWay& u : problem_.under_way) {
            RefRobot& r = s.robots.at(static_cast<std::size_t>(u.robot));
            r.state = RefRobotState::Busy;
            r.action = u.action;
            r.start = u.start;
            r.end = u.end;
          }
          s.ic = problem_.constraint;
          // The initial state is taken to have begun when the earliest of the agents' clocks starts.
          s.since = timed_ ? earliest : 0;
          s.sc = use_control_ ? problem_.pool.progress(problem_.control, s.state, s.rt, problem_) : FormulaPool::kTrue;
          out.emplace_back(std::move(s), p);
        }
        more = false;
        for (std::size_t h = humans; h-- > 0;) {
          if (++digit[h] < first[h].size()) {
            more = true;
            break;
          }
          digit[h] = 0;
        }
      }
    }
  }
  return out;
}

const Action& ReferenceModel::human(std::int32_t action) const {
  return problem_.human_actions.at(static_cast<std::size_t>(action));
}

bool ReferenceModel::applicable(const RefSituation& s, std::int32_t action) const {
  const Action& a = problem_.robot_actions.at(static_cast<std::size_t>(action));
  return problem_.pool.holds(a.precondition, s.state, s.rt, problem_);
}

double ReferenceModel::cost(const RefSituation& s, std::int32_t action) const {
  const Action& a = problem_.robot_actions.at(static_cast<std::size_t>(action));
  return std::max<double>(0.0, problem_.pool.eval(a.cost, s.state, s.rt, problem_));
}

double ReferenceModel::goal_weight(const RefSituation& s) const {
  double w = 0;
  for (const Goal& g : problem_.goals)
    if (problem_.pool.holds(g.formula, s.state, s.rt, problem_)) w += g.weight;
  return w;
}

bool ReferenceModel::may_stop(const RefSituation& s) const {
  // With several humans (D5): `completed` needs every human's agenda finished, `not-completed`
  // none.
  bool any_finished = false, all_finished = true;
  for (std::size_t h = 0; h < s.human_count(); ++h) {
    if (s.agenda_of(h).empty()) any_finished = true;
    else all_finished = false;
  }
  if (problem_.require_agendas == AgendaRequirement::Completed && !all_finished) return false;
  if (problem_.require_agendas == AgendaRequirement::NotCompleted && any_finished) return false;
  // The timeline ends in the current state: progress through it, then read the rest weakly.
  return problem_.pool.holds_at_end(problem_.pool.progress(s.ic, s.state, s.since, problem_));
}

std::string ReferenceModel::value_text(SlotId slot, Value v) const {
  const Range& r = problem_.functions[problem_.slots[static_cast<std::size_t>(slot)].function].range;
  if (r.kind == Range::Kind::Bool) return v != 0 ? "true" : "false";
  if (r.kind == Range::Kind::Object && v >= 0 && static_cast<std::size_t>(v) < problem_.objects.size())
    return problem_.objects[static_cast<std::size_t>(v)];
  return std::to_string(v);
}

ObservationKey ReferenceModel::key(const RefObservations& obs) const {
  ObservationKey out;
  for (const RefObservation& o : obs) {
    std::vector<std::pair<std::string, std::string>> lits;
    for (const auto& [slot, v] : o) lits.emplace_back(problem_.slots[static_cast<std::size_t>(slot)].name, value_text(slot, v));
    std::sort(lits.begin(), lits.end());
    out.push_back(std::move(lits));
  }
  return out;
}

SlotId ReferenceModel::target_slot(TermId target, const std::vector<Value>& state, Time t) const {
  const FormulaPool& pool = problem_.pool;
  const TermNode& n = pool.term(target);
  if (n.op == TermOp::Slot) return n.a;
  std::vector<Value> args;
  for (TermId at : pool.term_args(target, problem_.arity(n.a))) args.push_back(pool.eval(at, state, t, problem_));
  return problem_.slot_of(n.a, args);  // -1 when an argument is outside its type
}

std::vector<Value> ReferenceModel::apply(const Outcome& outcome, const std::vector<Value>& before, Time t) const {
  std::vector<Value> after = before;
  for (const Assignment& as : outcome.effects) {
    const SlotId slot = target_slot(as.target, before, t);
    if (slot < 0) continue;
    Value v = problem_.pool.eval(as.value, before, t, problem_);
    const Range& r = problem_.functions[problem_.slots[static_cast<std::size_t>(slot)].function].range;
    if (r.kind == Range::Kind::Int) {
      v = std::min(std::max(v, r.lo), r.hi);  // integer variables saturate at their bounds
    } else if (!r.contains(v, problem_.types)) {
      continue;  // not a value of the variable: nothing is assigned
    }
    after[static_cast<std::size_t>(slot)] = v;
  }
  return after;
}

RefObservation ReferenceModel::observe(const Action& action, const std::vector<Value>& state, Time t) const {
  RefObservation obs;
  for (const ObservationRule& rule : action.observations) {
    if (!problem_.pool.holds(rule.when, state, t, problem_)) continue;
    const SlotId slot = target_slot(rule.target, state, t);
    if (slot < 0) continue;
    obs.emplace_back(slot, problem_.pool.eval(rule.value, state, t, problem_));
  }
  std::sort(obs.begin(), obs.end());
  obs.erase(std::unique(obs.begin(), obs.end()), obs.end());
  return obs;
}

bool ReferenceModel::advance(RefSituation& s, std::vector<Value> next, Time t) const {
  FormulaPool& pool = problem_.pool;
  bool ok = true;
  // The current state held over [since, t]: it must satisfy the constraints at both ends.
  if (pool.progress(s.ic, s.state, t, problem_) == FormulaPool::kFalse) ok = false;
  const FormulaId rest = pool.progress(s.ic, s.state, s.since, problem_);
  if (rest == FormulaPool::kFalse) ok = false;
  s.state = std::move(next);
  s.ic = rest;
  s.since = timed_ ? t : 0;
  // The new state, at its start.
  if (pool.progress(s.ic, s.state, t, problem_) == FormulaPool::kFalse) ok = false;
  return ok;
}

std::int32_t ReferenceModel::completing(const RefSituation& s, Time end) const {
  // In 64 bits: ht may be near 2e9 (planner/types.h), one more duration is not a Time.
  std::int32_t who = -1;
  std::int64_t first = 0;
  for (std::size_t h = 0; h < s.human_count(); ++h) {
    if (s.agenda_of(h).empty()) continue;
    const std::int64_t ends = std::int64_t{s.ht_of(h)} + s.d_of(h);
    if (who < 0 || ends < first) {  // strictly earlier: a tie stays with the human declared first
      who = static_cast<std::int32_t>(h);
      first = ends;
    }
  }
  return who >= 0 && first <= end ? who : -1;
}

namespace {

/// One step of a timeline: `act` ends at `t` with `outcome`, done by the robot (`who` < 0) or by
/// human `who`. A human action leaves that human's agenda; the caller then draws the duration of
/// the one that follows.
struct Stepper {
  const ReferenceModel& model;
  void operator()(RefBranch& b, const Action& act, const Outcome& outcome, Time t, std::int32_t who) const {
    const bool robot = who < 0;
    b.probability *= outcome.probability;
    std::vector<Value> next = model.apply(outcome, b.next.state, t);
    if (!model.advance(b.next, std::move(next), t)) b.violates = true;
    RefObservation seen = model.observe(act, b.next.state, t);
    if (robot || !seen.empty()) b.observations.push_back(std::move(seen));
    if (robot) {
      b.next.rt = t;
    } else {
      const auto h = static_cast<std::size_t>(who);
      b.next.ht_of(h) = t;
      std::vector<std::int32_t>& agenda = b.next.agenda_of(h);
      agenda.erase(agenda.begin());
    }
  }
};

}  // namespace

void ReferenceModel::finish(RefBranch& b, Time end) const {
  if (!use_control_) return;
  b.next.sc = problem_.pool.progress(b.next.sc, b.next.state, end, problem_);
  if (b.next.sc == FormulaPool::kFalse) b.pruned = true;
}

std::vector<RefBranch> ReferenceModel::branches(const RefSituation& s, std::int32_t action) const {
  const Action& a = problem_.robot_actions.at(static_cast<std::size_t>(action));
  std::vector<RefBranch> out;
  // Each point of the robot's duration is a timeline of its own, ending at its own minute (D3).
  for (const DurationPoint& point : duration_points(a)) {
    if (point.probability <= 0) continue;
    unfold(s, a, point, out);
  }
  return out;
}

void ReferenceModel::unfold(const RefSituation& s, const Action& a, const DurationPoint& point,
                            std::vector<RefBranch>& out) const {
  const Time end = s.rt + point.minutes;  // at most a.duration, which the grounder checked fits
  const Stepper step{*this};
  std::vector<RefBranch> cur{RefBranch{point.probability, s, {}, false, false}};
  complete_humans(cur, end);
  for (const RefBranch& b : cur) {
    for (const Outcome& o : a.outcomes) {
      if (o.probability <= 0) continue;
      RefBranch nb = b;
      step(nb, a, o, end, -1);
      finish(nb, end);
      out.push_back(std::move(nb));
    }
  }
}

void ReferenceModel::complete_humans(std::vector<RefBranch>& cur, Time end) const {
  const Stepper step{*this};
  // One round per human completion: in every branch where some human's current action ends by
  // `end`, the one ending first (a tie to the human declared first) completes it, once per
  // outcome, and then branches over the duration of the action that follows in that human's
  // agenda; a branch where every human is still busy at `end` is carried over as it is. Branches
  // differ in their d's, so a round may touch some of them only. Every round shortens an agenda of
  // every branch it touches, so there are at most as many rounds as the agendas have actions.
  for (bool more = true; more;) {
    more = false;
    std::vector<RefBranch> next;
    for (RefBranch& b : cur) {
      const std::int32_t who = completing(b.next, end);
      if (who < 0) {
        next.push_back(std::move(b));
        continue;
      }
      more = true;
      const auto hw = static_cast<std::size_t>(who);
      const Action& h = human(b.next.agenda_of(hw).front());
      const Time t = static_cast<Time>(std::int64_t{b.next.ht_of(hw)} + b.next.d_of(hw));  // <= end
      for (const Outcome& o : h.outcomes) {
        if (o.probability <= 0) continue;
        RefBranch done = b;
        step(done, h, o, t, who);
        if (done.next.agenda_of(hw).empty()) {
          done.next.d_of(hw) = 0;
          next.push_back(std::move(done));
          continue;
        }
        // The successor starts at its predecessor's end, with its own distribution.
        for (const DurationPoint& hp : duration_points(human(done.next.agenda_of(hw).front()))) {
          if (hp.probability <= 0) continue;
          RefBranch nb = done;
          nb.probability *= hp.probability;
          nb.next.d_of(hw) = hp.minutes;
          next.push_back(std::move(nb));
        }
      }
    }
    cur = std::move(next);
  }
}

void ReferenceModel::robot_step(RefBranch& b, const Action& a, const Outcome& outcome, Time t) const {
  b.probability *= outcome.probability;
  std::vector<Value> next = apply(outcome, b.next.state, t);
  if (!advance(b.next, std::move(next), t)) b.violates = true;
  b.observations.push_back(observe(a, b.next.state, t));
}

const Outcome& ReferenceModel::draw_outcome(const Action& act, std::mt19937_64& rng) {
  double total = 0;
  for (const Outcome& o : act.outcomes) total += std::max(0.0, o.probability);
  double u = std::uniform_real_distribution<double>(0.0, total)(rng);
  const Outcome* last = &act.outcomes.front();
  for (const Outcome& o : act.outcomes) {
    if (o.probability <= 0) continue;
    last = &o;
    if (u < o.probability) return o;
    u -= o.probability;
  }
  return *last;  // rounding at the top end
}

DurationPoint ReferenceModel::draw_point(const DurationDistribution& points, std::mt19937_64& rng) {
  if (points.size() == 1) return points.front();
  double total = 0;
  for (const DurationPoint& p : points) total += std::max(0.0, p.probability);
  double u = std::uniform_real_distribution<double>(0.0, total)(rng);
  DurationPoint last = points.front();
  for (const DurationPoint& p : points) {
    if (p.probability <= 0) continue;
    last = p;
    if (u < p.probability) return p;
    u -= p.probability;
  }
  return last;  // rounding at the top end
}

RefBranch ReferenceModel::sample(const RefSituation& s, std::int32_t action, std::mt19937_64& rng) const {
  const Action& a = problem_.robot_actions.at(static_cast<std::size_t>(action));
  // The robot's duration is drawn as the action starts; a one-point duration draws nothing, so a
  // problem with fixed robot durations consumes the random numbers it did before D3.
  const DurationPoint own = draw_point(duration_points(a), rng);
  const Time end = s.rt + own.minutes;
  const Stepper step{*this};
  RefBranch b{own.probability, s, {}, false, false};
  sample_humans(b, end, rng);
  step(b, a, draw_outcome(a, rng), end, -1);
  finish(b, end);
  return b;
}

void ReferenceModel::sample_humans(RefBranch& b, Time end, std::mt19937_64& rng) const {
  const Stepper step{*this};
  // Each pass completes one human action (the one ending first, a tie to the human declared
  // first): at most as many passes as the agendas have actions.
  for (std::int32_t who = completing(b.next, end); who >= 0; who = completing(b.next, end)) {
    const auto hw = static_cast<std::size_t>(who);
    const Action& h = human(b.next.agenda_of(hw).front());
    const Time t = static_cast<Time>(std::int64_t{b.next.ht_of(hw)} + b.next.d_of(hw));  // <= end
    step(b, h, draw_outcome(h, rng), t, who);
    if (b.next.agenda_of(hw).empty()) {
      b.next.d_of(hw) = 0;
    } else {
      const DurationPoint point = draw_point(duration_points(human(b.next.agenda_of(hw).front())), rng);
      b.probability *= point.probability;
      b.next.d_of(hw) = point.minutes;
    }
  }
}

ObservationKey observation_key(const nlohmann::json& observations) {
  ObservationKey key;
  for (const nlohmann::json& obs : observations) {
    std::vector<std::pair<std::string, std::string>> lits;
    for (const nlohmann::json& lit : obs)
      lits.emplace_back(lit.at("variable").get<std::string>(), lit.at("value").get<std::string>());
    std::sort(lits.begin(), lits.end());
    key.push_back(std::move(lits));
  }
  return key;
}

std::string observation_text(const ObservationKey& key) {
  std::string out;
  for (const auto& obs : key) {
    if (!out.empty()) out += ' ';
    out += '[';
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (i) out += ", ";
      out += obs[i].first + " = " + obs[i].second;
    }
    out += ']';
  }
  return out;
}

}  // namespace cohabit::planner
