#include "planner/space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cohabit::planner {
namespace {

constexpr double kQuantum = 1125899906842624.0;  // 2^50: beliefs equal to ~1e-15 are one node

}  // namespace

Space::Space(const Problem& problem, SpaceOptions options) : problem_(problem), options_(options) {
  constraint_ = options_.constraint.value_or(problem_.constraint);
  ic_timed_ = problem_.pool.node(constraint_).mentions_time;
  suffixes_.emplace_back(-1, -1);  // 0: the empty agenda
  others_rows_.intern(std::span<const std::int32_t>{});  // 0: no other human
  robots_rows_.intern(std::span<const std::int32_t>{});  // 0: one robot (D6)
  joint_rows_.intern(std::span<const std::int32_t>{});   // 0: never a choice
  robot_actions_of_.resize(problem_.robot_count());
  for (std::size_t a = 0; a < problem_.robot_actions.size(); ++a)
    robot_actions_of_[static_cast<std::size_t>(problem_.robot_actions[a].robot)].push_back(static_cast<std::int32_t>(a));
  belief_offsets_.push_back(0);
  for (const Action& a : problem_.human_actions) human_points_.push_back(duration_points(a));
  for (const Action& a : problem_.robot_actions) robot_points_.push_back(duration_points(a));
  analyse_goals();
  analyse_steps();
  key_states_on_fluents();
}

namespace {

/// Marks the slots a formula reads (every slot of a function read through DynSlot).
void reads_of_formula(const Problem& p, FormulaId f, std::vector<bool>& slots) {
  for (TermId t : p.pool.reads(f, p)) {
    const TermNode& n = p.pool.term(t);
    if (n.op == TermOp::Slot) {
      slots[static_cast<std::size_t>(n.a)] = true;
      continue;
    }
    const Function& fn = p.functions[static_cast<std::size_t>(n.a)];
    for (std::size_t k = 0; k < fn.slot_count; ++k) slots[static_cast<std::size_t>(fn.first_slot) + k] = true;
  }
}

/// Marks the slots some outcome of `a` may write (every slot of a function written through DynSlot).
void mark_written(const Problem& p, const Action& a, std::vector<bool>& written) {
  for (const Outcome& o : a.outcomes)
    for (const Assignment& e : o.effects) {
      const TermNode& t = p.pool.term(e.target);
      if (t.op == TermOp::Slot) {
        written[static_cast<std::size_t>(t.a)] = true;
      } else {
        const Function& f = p.functions[static_cast<std::size_t>(t.a)];
        for (std::size_t k = 0; k < f.slot_count; ++k) written[static_cast<std::size_t>(f.first_slot) + k] = true;
      }
    }
}

/// Whether some outcome of `a` may write a slot marked in `slots`.
bool writes_any(const Problem& p, const Action& a, const std::vector<bool>& slots) {
  std::vector<bool> written(p.slots.size(), false);
  mark_written(p, a, written);
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i] && written[i]) return true;
  return false;
}

}  // namespace

void Space::key_states_on_fluents() {
  // A slot no action writes and on which the initial states agree holds the same value in every
  // state the space will ever hold (static facts such as adjacency are most of a state in the
  // PEIS home: 64 of 74 slots). Hashing and comparing only the others is exact and cuts the
  // cost of the interning every transition does.
  const Problem& p = problem_;
  std::vector<bool> fluent(p.slots.size(), false);
  for (const Action& a : p.robot_actions) mark_written(p, a, fluent);
  for (const Action& a : p.human_actions) mark_written(p, a, fluent);
  for (const InitialState& is : p.initial_states)
    for (std::size_t i = 0; i < fluent.size() && i < is.values.size(); ++i)
      if (is.values[i] != p.initial_states.front().values[i]) fluent[i] = true;
  std::vector<std::uint32_t> key;
  for (std::size_t i = 0; i < fluent.size(); ++i)
    if (fluent[i]) key.push_back(static_cast<std::uint32_t>(i));
  if (key.size() < fluent.size()) states_.restrict_key(std::move(key));
}

void Space::analyse_goals() {
  const Problem& p = problem_;
  std::vector<std::vector<bool>> robot_writes(p.goals.size());
  for (std::size_t g = 0; g < p.goals.size(); ++g) {
    std::vector<bool> reads(p.slots.size(), false);
    reads_of_formula(p, p.goals[g].formula, reads);
    GoalWriters w;
    w.human.assign(p.human_actions.size(), false);
    for (std::size_t h = 0; h < p.human_actions.size(); ++h) w.human[h] = writes_any(p, p.human_actions[h], reads);
    robot_writes[g].assign(p.robot_actions.size(), false);
    for (std::size_t a = 0; a < p.robot_actions.size(); ++a) {
      const Action& act = p.robot_actions[a];
      if (!writes_any(p, act, reads)) continue;
      robot_writes[g][a] = true;
      const double c = p.pool.term_is_constant(act.cost) ? std::max<Value>(0, p.pool.term(act.cost).a) : 0.0;
      w.min_robot_cost = w.robot_can_fix ? std::min(w.min_robot_cost, c) : c;
      w.robot_can_fix = true;
    }
    goal_writers_.push_back(std::move(w));
  }
  // Costs of different goals add up only when no robot action can work towards two of them.
  goal_costs_additive_ = true;
  for (std::size_t a = 0; a < p.robot_actions.size(); ++a) {
    int goals_written = 0;
    for (std::size_t g = 0; g < p.goals.size(); ++g) goals_written += robot_writes[g][a] ? 1 : 0;
    if (goals_written > 1) goal_costs_additive_ = false;
  }
}

std::pair<double, double> Space::situation_bounds(const Situation& s) {
  const auto state = states_.get(s.state.value());
  double lost = 0, sum = 0, most = 0;
  // A busy robot's action may reach a goal at a cost already paid (D6): no cost bound then.
  bool busy = false;
  for (const RobotPart& r : robots(s)) busy = busy || r.busy();
  std::vector<std::int32_t> rest;  // what every human has left to do
  bool rest_known = false;
  for (std::size_t g = 0; g < problem_.goals.size(); ++g) {
    const Goal& goal = problem_.goals[g];
    if (problem_.pool.holds(goal.formula, state, s.rt, problem_)) continue;
    const GoalWriters& w = goal_writers_[g];
    if (!rest_known) {
      rest = remaining(s.rest);
      for (std::size_t h = 1; h < problem_.human_count(); ++h) {
        const std::vector<std::int32_t> more = remaining(other(s.others, h).rest);
        rest.insert(rest.end(), more.begin(), more.end());
      }
      rest_known = true;
    }
    const bool human_may_fix = std::any_of(rest.begin(), rest.end(), [&](std::int32_t h) { return w.human[static_cast<std::size_t>(h)]; });
    if (human_may_fix) continue;
    if (!w.robot_can_fix) {
      lost += goal.weight;
      continue;
    }
    sum += w.min_robot_cost;
    most = std::max(most, w.min_robot_cost);
  }
  if (busy) return {lost, 0.0};
  return {lost, goal_costs_additive_ ? sum : most};
}

// --- Interning ---------------------------------------------------------------------------------

SituationId Space::intern_situation(const Situation& s) {
  // Every field of Situation, as its operator== compares them.
  const std::int32_t row[10] = {s.state.value(), s.rt, s.ht, s.d, s.rest, s.ic, s.sc, s.since, s.others, s.robots};
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ 8u;
  for (const std::int32_t v : row) {
    h ^= static_cast<std::uint32_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
  }
  h ^= h >> 32;
  const auto fresh = static_cast<std::int32_t>(situations_.size());
  const SituationId id{situation_index_.find_or_add(
      h, fresh, [&](std::int32_t other) { return situations_[static_cast<std::size_t>(other)] == s; })};
  if (id.value() == fresh) situations_.push_back(s);
  return id;
}

BeliefId Space::intern_belief(std::vector<Weighted>& entries) {
  std::sort(entries.begin(), entries.end(),
            [](const Weighted& a, const Weighted& b) { return a.situation < b.situation; });
  // Merge identical situations reached by different outcomes.
  std::size_t w = 0;
  for (std::size_t r = 0; r < entries.size(); ++r) {
    if (w > 0 && entries[w - 1].situation == entries[r].situation) {
      entries[w - 1].probability += entries[r].probability;
    } else {
      entries[w++] = entries[r];
    }
  }
  entries.resize(w);
  // A belief that is one sure situation (most, once observations have told the agendas apart) is
  // found by the situation's id alone, without hashing its row.
  const bool sure = w == 1 && std::llround(entries[0].probability * kQuantum) == std::llround(kQuantum);
  if (sure && entries[0].situation.index() < sure_belief_.size()) {
    const BeliefId known = sure_belief_[entries[0].situation.index()];
    if (known.valid()) return known;
  }
  belief_row_.clear();
  for (const Weighted& e : entries) {
    belief_row_.push_back(e.situation.value());
    belief_row_.push_back(std::llround(e.probability * kQuantum));
  }
  const std::size_t before = belief_rows_.size();
  const BeliefId id{belief_rows_.intern(belief_row_)};
  if (belief_rows_.size() != before) {
    belief_entries_.insert(belief_entries_.end(), entries.begin(), entries.end());
    belief_offsets_.push_back(static_cast<std::uint32_t>(belief_entries_.size()));
    stop_cache_.push_back(-1.0);
  }
  if (sure) {
    if (sure_belief_.size() <= entries[0].situation.index()) sure_belief_.resize(situations_.size());
    sure_belief_[entries[0].situation.index()] = id;
  }
  return id;
}

SuffixId Space::suffix(std::span<const std::int32_t> actions) {
  SuffixId id = 0;
  for (std::size_t i = actions.size(); i-- > 0;) {
    const std::int64_t key = (static_cast<std::int64_t>(actions[i]) << 32) | static_cast<std::uint32_t>(id);
    auto it = suffix_index_.find(key);
    if (it == suffix_index_.end()) {
      const auto next = static_cast<SuffixId>(suffixes_.size());
      suffixes_.emplace_back(actions[i], id);
      it = suffix_index_.emplace(key, next).first;
    }
    id = it->second;
  }
  return id;
}

std::vector<std::int32_t> Space::remaining(SuffixId s) const {
  std::vector<std::int32_t> out;
  while (s != 0) {
    out.push_back(suffixes_[static_cast<std::size_t>(s)].first);
    s = suffixes_[static_cast<std::size_t>(s)].second;
  }
  return out;
}

std::span<const Weighted> Space::belief(BeliefId b) const {
  const std::size_t i = b.index();
  return {belief_entries_.data() + belief_offsets_[i], belief_offsets_[i + 1] - belief_offsets_[i]};
}

Time Space::robot_time(BeliefId b) const { return situation(belief(b).front().situation).rt; }

std::size_t Space::bytes() const {
  std::size_t n = states_.bytes() + situation_index_.bytes() + belief_rows_.bytes() + obs_rows_.bytes() + others_rows_.bytes() +
                  robots_rows_.bytes() + joint_rows_.bytes();
  for (const std::vector<Source>& s : obs_sources_) n += sizeof(s) + s.capacity() * sizeof(Source);
  n += situations_.capacity() * sizeof(Situation);
  n += belief_entries_.capacity() * sizeof(Weighted) + belief_offsets_.capacity() * 4 +
       sure_belief_.capacity() * sizeof(BeliefId);
  n += progress_memo_.size() * 32 + progress_memo_.bucket_count() * 8 + entry_progress_.capacity() * sizeof(FormulaId);
  n += problem_.pool.formula_count() * 64;
  n += step_index_.bytes() + (step_rows_.capacity() + step_slots_.capacity()) * sizeof(std::uint32_t) +
       step_entries_.capacity() * sizeof(StepEntry) +
       step_outcomes_.capacity() * sizeof(OutcomeRecord) + step_obs_.capacity() * sizeof(std::int32_t);
  return n;
}

// --- Semantics ---------------------------------------------------------------------------------

FormulaId Space::progress(FormulaId f, StateId state, Time t) {
  if (f == FormulaPool::kTrue || f == FormulaPool::kFalse) return f;
  const ProgressKey key{f, state, problem_.pool.node(f).mentions_time ? t : 0};
  auto it = progress_memo_.find(key);
  if (it != progress_memo_.end()) return it->second;
  const FormulaId r = problem_.pool.progress(f, states_.get(state.value()), t, problem_);
  progress_memo_.emplace(key, r);
  return r;
}

FormulaId Space::entry_progress(const Situation& from, SituationId id) {
  if (!id.valid()) return progress(from.ic, from.state, from.since);
  if (entry_progress_.size() <= id.index()) entry_progress_.resize(situations_.size(), kUnknownFormula);
  FormulaId& f = entry_progress_[id.index()];
  if (f == kUnknownFormula) f = progress(from.ic, from.state, from.since);
  return f;
}

SlotId Space::resolve_slot(TermId target, std::span<const Value> state, Time t) const {
  const FormulaPool& pool = problem_.pool;
  const TermNode& n = pool.term(target);
  if (n.op == TermOp::Slot) return n.a;
  const auto arg_terms = pool.term_args(target, problem_.arity(n.a));
  Value args[16];
  if (arg_terms.size() > 16) return -1;
  for (std::size_t i = 0; i < arg_terms.size(); ++i) args[i] = pool.eval(arg_terms[i], state, t, problem_);
  return problem_.slot_of(n.a, std::span<const Value>(args, arg_terms.size()));
}

void Space::apply(const Outcome& outcome, std::span<const Value> before, Time t, std::vector<Value>& after) const {
  after.assign(before.begin(), before.end());
  const FormulaPool& pool = problem_.pool;
  // Assignments are simultaneous: every right-hand side reads the state before the outcome.
  for (const Assignment& a : outcome.effects) {
    const SlotId slot = resolve_slot(a.target, before, t);
    if (slot < 0) continue;  // an argument outside its type: nothing to assign
    Value v = pool.eval(a.value, before, t, problem_);
    const Range& r = problem_.functions[problem_.slots[static_cast<std::size_t>(slot)].function].range;
    if (r.kind == Range::Kind::Int) v = std::clamp(v, r.lo, r.hi);  // integer variables saturate
    else if (!r.contains(v, problem_.types)) continue;
    after[static_cast<std::size_t>(slot)] = v;
  }
}

void Space::observe(const Action& a, std::span<const Value> state, Time t, std::vector<std::int32_t>& out) {
  if (!options_.observe) {
    out.push_back(0);
    return;
  }
  const FormulaPool& pool = problem_.pool;
  literals_.clear();
  for (const ObservationRule& rule : a.observations) {
    if (!pool.holds(rule.when, state, t, problem_)) continue;
    const SlotId slot = resolve_slot(rule.target, state, t);
    if (slot < 0) continue;
    literals_.push_back({slot, pool.eval(rule.value, state, t, problem_)});
  }
  std::sort(literals_.begin(), literals_.end());
  literals_.erase(std::unique(literals_.begin(), literals_.end()), literals_.end());
  out.push_back(static_cast<std::int32_t>(literals_.size()));
  for (const Literal& l : literals_) {
    out.push_back(l.slot);
    out.push_back(l.value);
  }
}

BeliefId Space::initial_belief(std::string* why) {
  if (const std::string wrong = problem_.under_way_error(); !wrong.empty()) throw std::invalid_argument(wrong);
  std::vector<Weighted> entries;
  const std::size_t n = problem_.human_count();
  const std::vector<JointAgenda> joints = problem_.initial_agendas();
  std::vector<const DurationDistribution*> points(n);
  std::vector<std::size_t> at(n);
  std::vector<HumanPart> parts(n);
  for (const InitialState& is : problem_.initial_states) {
    const StateId s{states_.intern(is.values)};
    for (const JointAgenda& joint : joints) {
      // Each human's first action's duration is drawn when it starts (D2): one situation per
      // combination of points, the first human's varying slowest.
      for (std::size_t h = 0; h < n; ++h) {
        const Agenda& ag = problem_.agendas[static_cast<std::size_t>(joint.agendas[h])];
        points[h] = !ag.first_durations.empty() ? &ag.first_durations
                    : ag.actions.empty()        ? &no_points_
                                                : &human_points_[static_cast<std::size_t>(ag.actions.front())];
        at[h] = 0;
      }
      for (bool more = true; more;) {
        double p = is.probability * joint.probability;
        Time earliest = problem_.robot_time;
        for (std::size_t h = 0; h < n; ++h) {
          const Agenda& ag = problem_.agendas[static_cast<std::size_t>(joint.agendas[h])];
          const DurationPoint& dp = (*points[h])[at[h]];
          p *= dp.probability;
          parts[h] = {ag.start_or(problem_.human_time), dp.minutes, suffix(ag.actions)};
          earliest = std::min(earliest, parts[h].ht);
        }
        // The next combination: the last human's point varies fastest.
        more = false;
        for (std::size_t h = n; h-- > 0;) {
          if (++at[h] < points[h]->size()) {
            more = true;
            break;
          }
          at[h] = 0;
        }
        if (p <= 0) continue;
        Situation sit;
        sit.state = s;
        sit.rt = problem_.robot_time;
        sit.ht = parts[0].ht;
        sit.d = parts[0].d;
        sit.rest = parts[0].rest;
        for (std::size_t h = 1; h < n; ++h) sit.others = with_other(sit.others, h, parts[h]);
        if (problem_.several_robots()) {
          // Every robot is idle at robot-time (D6) but those under way.
          std::vector<std::int32_t> row;
          for (std::size_t r = 0; r < problem_.robots.size(); ++r) row.insert(row.end(), {RobotPart::kIdle, 0, 0});
          for (const RobotUnderWay& u : problem_.under_way) {
            const std::size_t k = 3 * static_cast<std::size_t>(u.robot);
            row[k] = u.action;
            row[k + 1] = u.start;
            row[k + 2] = u.end;
          }
          sit.robots = robots_rows_.intern(row);
        }
        sit.ic = constraint_;
        sit.since = ic_timed_ ? earliest : 0;
        if (why && progress(sit.ic, s, sit.since) == FormulaPool::kFalse)
          *why = "the initial state violates an interaction constraint: " + problem_.state_to_string(is.values);
        sit.sc = options_.use_control ? progress(problem_.control, s, sit.rt) : FormulaPool::kTrue;
        entries.push_back({intern_situation(sit), p});
      }
    }
  }
  return intern_belief(entries);
}

HumanPart Space::other(std::int32_t others, std::size_t who) const {
  const auto row = others_rows_.get(others);
  const std::size_t k = 3 * (who - 1);
  if (k + 2 >= row.size()) return {};  // an empty row: every other human's agenda is finished
  return {row[k], row[k + 1], row[k + 2]};
}

std::int32_t Space::with_other(std::int32_t others, std::size_t who, const HumanPart& part) {
  const auto row = others_rows_.get(others);
  others_scratch_.assign(row.begin(), row.end());  // a copy: interning may move the rows
  others_scratch_.resize(3 * (problem_.human_count() - 1), 0);
  const std::size_t k = 3 * (who - 1);
  others_scratch_[k] = part.ht;
  others_scratch_[k + 1] = part.d;
  others_scratch_[k + 2] = part.rest;
  return others_rows_.intern(others_scratch_);
}

std::vector<HumanPart> Space::humans(const Situation& s) const {
  std::vector<HumanPart> out{{s.ht, s.d, s.rest}};
  for (std::size_t h = 1; h < problem_.human_count(); ++h) out.push_back(other(s.others, h));
  return out;
}

bool Space::all_finished(const Situation& s) const {
  if (s.rest != 0) return false;
  for (std::size_t h = 1; h < problem_.human_count(); ++h)
    if (other(s.others, h).rest != 0) return false;
  return true;
}

bool Space::any_finished(const Situation& s) const {
  if (s.rest == 0) return true;
  for (std::size_t h = 1; h < problem_.human_count(); ++h)
    if (other(s.others, h).rest == 0) return true;
  return false;
}

ExpandStatus Space::transition(const Situation& from, std::int32_t action, std::vector<Branch>& out) {
  return transition(from, SituationId{}, action, out);
}

ExpandStatus Space::transition(const Situation& from, SituationId from_id, std::int32_t action,
                               std::vector<Branch>& out) {
  out.clear();
  const FormulaPool& pool = problem_.pool;
  from_entry_ = kNoEntry;
  const bool joint = problem_.several_robots();
  combos_.clear();
  combo_steps_.clear();
  if (joint) {
    // `action` is a joint choice (D6): one combo per combination of the started actions' points.
    if (!joint_combos(from, action)) return ExpandStatus::Inapplicable;
  } else {
    const Action& a = problem_.robot_actions[static_cast<std::size_t>(action)];
    if (step_memoisable(action, true)) {
      from_entry_ = step_entry(action, true, from.state);
      StepEntry& e = step_entries_[from_entry_];
      if (e.applicable < 0) e.applicable = pool.holds(a.precondition, state(from.state), from.rt, problem_) ? 1 : 0;
      if (e.applicable == 0) return ExpandStatus::Inapplicable;
    } else if (!pool.holds(a.precondition, state(from.state), from.rt, problem_)) {
      return ExpandStatus::Inapplicable;
    }
    // Each point of the robot's duration is unfolded on its own, with its own end (D3); a fixed
    // duration is the one point, and the loop runs once.
    combo_steps_.push_back(action);
    for (const DurationPoint& rp : robot_points_[static_cast<std::size_t>(action)])
      combos_.push_back({rp.probability, from.rt + rp.minutes, 0, 1, 0});
  }
  Time end = 0;
  bool first_step = true;
  const bool timed = ic_timed_;
  obs_arena_.clear();
  src_arena_.clear();
  branch_sources_.clear();

  // Moves partial timeline `pt` to the states `act`'s outcomes produce at time t, appending them
  // to next_; false when a constraint fails on the way. A human action's successors branch over
  // the duration of the agenda's next action, which starts at t (D2).
  // `who` is the human completing (D5; 0 with one human).
  auto step = [&](const Partial& pt, std::int32_t index, Time t, bool robot, std::size_t who) -> bool {
    const Action& act = robot ? problem_.robot_actions[static_cast<std::size_t>(index)]
                              : problem_.human_actions[static_cast<std::size_t>(index)];
    const SuffixId own = robot || who == 0 ? pt.rest : other(pt.others, who).rest;
    const SuffixId rest = robot ? pt.rest : suffixes_[static_cast<std::size_t>(own)].second;
    const DurationDistribution& points = robot || rest == 0 ? no_points_
                                         : human_points_[static_cast<std::size_t>(suffixes_[static_cast<std::size_t>(rest)].first)];
    // The current state held until t: check its end when a constraint reads the clock.
    if (timed && progress(pt.ic, pt.state, t) == FormulaPool::kFalse) {
      violation_ = {t, pt.state, index, robot, true};
      return false;
    }
    const bool memo = step_memoisable(index, robot);
    // The robot's entry for the start state is known already (transition looked it up).
    // (With several robots from_entry_ is none: the robots' actions differ.)
    const std::uint32_t entry = !memo                                                        ? 0
                                : robot && from_entry_ != kNoEntry && pt.state == from.state ? from_entry_
                                                                                             : step_entry(index, robot, pt.state);
    // The first step starts from `from` itself, whose progression every action shares.
    const FormulaId after = first_step ? entry_progress(from, from_id) : progress(pt.ic, pt.state, pt.since);
    if (after == FormulaPool::kFalse) {
      violation_ = {pt.since, pt.state, index, robot, true};
      return false;
    }
    for (std::size_t k = 0; k < act.outcomes.size(); ++k) {
      const Outcome& o = act.outcomes[k];
      if (o.probability <= 0) continue;
      StateId ns;
      const OutcomeRecord* known = nullptr;
      std::uint32_t at = kNoEntry;
      if (memo) {
        at = step_outcome(entry, act, k, pt.state, t);
        known = &step_outcomes_[at];
        ns = known->next;
      } else {
        apply(o, state(pt.state), t, scratch_state_);
        ns = StateId{states_.intern(scratch_state_)};
      }
      if (progress(after, ns, t) == FormulaPool::kFalse) {
        violation_ = {t, ns, index, robot, false};
        return false;
      }
      // This timeline's observations so far, then the new one (a human's only when non-empty).
      const auto begin = static_cast<std::uint32_t>(obs_arena_.size());
      for (std::uint32_t j = pt.obs_begin; j < pt.obs_end; ++j) obs_arena_.push_back(obs_arena_[j]);
      const std::size_t mark = obs_arena_.size();
      if (known != nullptr)
        obs_arena_.insert(obs_arena_.end(), step_obs_.begin() + known->obs_begin,
                          step_obs_.begin() + known->obs_begin + known->obs_size);
      else
        observe(act, state(ns), t, obs_arena_);
      const auto src_begin = static_cast<std::uint32_t>(src_arena_.size());
      for (std::uint32_t j = pt.src_begin; j < pt.src_end; ++j) src_arena_.push_back(src_arena_[j]);
      if (!robot && obs_arena_[mark] == 0) obs_arena_.resize(mark);
      else src_arena_.push_back(robot ? -(index + 1) : index);  // a robot's as -(index + 1)
      // A robot outcome seen after no human observation: the whole sequence is the record's.
      const std::uint32_t alone = robot && pt.src_begin == pt.src_end ? at : kNoEntry;
      for (const DurationPoint& dp : points) {
        const bool first = !robot && who == 0;
        const std::int32_t others = robot || who == 0 ? pt.others : with_other(pt.others, who, {t, dp.minutes, rest});
        next_.push_back({pt.p * o.probability * dp.probability, first ? t : pt.ht, first ? dp.minutes : pt.d,
                         first ? rest : pt.rest, ns, after, timed ? t : 0, begin,
                         static_cast<std::uint32_t>(obs_arena_.size()), src_begin,
                         static_cast<std::uint32_t>(src_arena_.size()), alone, others});
      }
    }
    return true;
  };
  // Whether the human of `pt` completes an action no later than the robot's end (a tie counts as
  // the human first). In 64 bits: ht may be near 2e9 (planner/types.h).
  auto completes = [&](const Partial& pt) { return pt.rest != 0 && std::int64_t{pt.ht} + pt.d <= end; };
  // Which human of `pt` completes next, no later than the robot's end (D5: the earliest end, ties
  // to the human declared first), or -1 when none does.
  const std::size_t humans = problem_.human_count();
  auto next_human = [&](const Partial& pt) -> std::int32_t {
    if (humans == 1) return completes(pt) ? 0 : -1;
    std::int32_t who = -1;
    std::int64_t best = std::int64_t{end} + 1;
    if (pt.rest != 0) {
      best = std::int64_t{pt.ht} + pt.d;
      who = best <= end ? 0 : -1;
    }
    for (std::size_t h = 1; h < humans; ++h) {
      const HumanPart hp = other(pt.others, h);
      const std::int64_t e = std::int64_t{hp.ht} + hp.d;
      if (hp.rest != 0 && e <= end && (who < 0 || e < best)) {
        who = static_cast<std::int32_t>(h);
        best = e;
      }
    }
    return who;
  };

  for (const Combo& combo : combos_) {
    end = combo.end;
    first_step = true;
    cur_.clear();
    cur_.push_back(
        {combo.p, from.ht, from.d, from.rest, from.state, from.ic, from.since, 0, 0, 0, 0, kNoEntry, from.others});

    // Human actions complete in rounds: each round moves every timeline whose human completes an
    // action before the robot's end by one action. With fixed durations all timelines move
    // together, as one sequence of steps.
    while (std::any_of(cur_.begin(), cur_.end(), [&](const Partial& pt) { return next_human(pt) >= 0; })) {
      next_.clear();
      for (const Partial& pt : cur_) {
        const std::int32_t who = next_human(pt);
        if (who < 0) {
          next_.push_back(pt);
          continue;
        }
        const HumanPart hp = who == 0 ? HumanPart{pt.ht, pt.d, pt.rest} : other(pt.others, static_cast<std::size_t>(who));
        if (!step(pt, suffixes_[static_cast<std::size_t>(hp.rest)].first, hp.ht + hp.d, false,
                  static_cast<std::size_t>(who)))
          return ExpandStatus::Violates;
      }
      cur_.swap(next_);
      first_step = false;
    }
    // The robots whose actions end now, in declaration order (D6; the one robot's action).
    for (std::uint32_t k = combo.first; k < combo.last; ++k) {
      next_.clear();
      for (const Partial& pt : cur_)
        if (!step(pt, combo_steps_[k], end, true, 0)) return ExpandStatus::Violates;
      cur_.swap(next_);
      first_step = false;
    }

    for (const Partial& pt : cur_) {
      Situation s;
      s.state = pt.state;
      s.rt = end;
      s.ht = pt.ht;
      s.d = pt.d;
      s.rest = pt.rest;
      s.ic = pt.ic;
      s.since = pt.since;
      s.others = pt.others;
      s.robots = combo.robots;
      s.sc = options_.use_control ? progress(from.sc, pt.state, end) : FormulaPool::kTrue;
      if (s.sc == FormulaPool::kFalse) return ExpandStatus::Pruned;
      ObservationId obs = pt.record != kNoEntry ? step_outcomes_[pt.record].alone : ObservationId{};
      if (!obs.valid()) {
        const std::span<const std::int32_t> row(obs_arena_.data() + pt.obs_begin, pt.obs_end - pt.obs_begin);
        obs = ObservationId{obs_rows_.intern(row)};
        note_sources(obs, std::span<const std::int32_t>(src_arena_.data() + pt.src_begin, pt.src_end - pt.src_begin));
        if (pt.record != kNoEntry) step_outcomes_[pt.record].alone = obs;
      }
      out.push_back({pt.p, s, obs});
      branch_sources_.emplace_back(pt.src_begin, pt.src_end);
    }
  }
  return ExpandStatus::Ok;
}

Expansion Space::expand(BeliefId b, std::int32_t action) {
  Expansion ex;
  expand(b, action, ex);
  return ex;
}

void Space::expand(BeliefId b, std::int32_t action, Expansion& ex) {
  ex.status = ExpandStatus::Ok;
  ex.cost = 0;
  ex.edges.clear();
  const bool joint = problem_.several_robots();
  // With several robots the horizon is in the choices (an idle robot may only stop there, D6).
  if (!joint && robot_time(b) >= problem_.horizon) {
    ex.status = ExpandStatus::Horizon;
    return;
  }
  pending_.clear();
  groups_.clear();
  const std::uint32_t begin = belief_offsets_[b.index()];
  const std::uint32_t end = belief_offsets_[b.index() + 1];
  for (std::uint32_t i = begin; i < end; ++i) {
    // By index: interning below may grow belief_entries_.
    const Weighted w = belief_entries_[i];
    const Situation from = situation(w.situation);
    const ExpandStatus st = transition(from, w.situation, action, branches_);
    if (st != ExpandStatus::Ok) {
      ex.status = st;
      return;
    }
    ex.cost += w.probability * (joint ? joint_cost(from, action) : action_cost(action, from, from_entry_));
    for (const Branch& br : branches_) {
      const double p = w.probability * br.probability;
      if (p <= 0) continue;
      // Grouped by what the robot observes and when its action ended (D3: the end is one
      // minute for every branch of a fixed duration).
      // With several robots also by which robots' actions ended (D6): the idle ones there.
      const std::uint64_t ended = joint ? idle_mask(br.next.robots) : 0;
      std::uint32_t g = 0;
      while (g < groups_.size() &&
             (groups_[g].obs != br.observations || groups_[g].end != br.next.rt || groups_[g].ended != ended))
        ++g;
      if (g == groups_.size()) groups_.push_back({br.observations, br.next.rt, ended, 0.0});
      groups_[g].probability += p;
      pending_.push_back({g, {intern_situation(br.next), p}});
    }
  }
  // Successors in a canonical order (by observation-sequence id, then end) so runs are reproducible.
  order_.resize(groups_.size());
  for (std::uint32_t g = 0; g < order_.size(); ++g) order_[g] = g;
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t x, std::uint32_t y) {
    if (groups_[x].obs != groups_[y].obs) return groups_[x].obs < groups_[y].obs;
    return groups_[x].end != groups_[y].end ? groups_[x].end < groups_[y].end : groups_[x].ended < groups_[y].ended;
  });
  for (const std::uint32_t g : order_) {
    entries_.clear();
    const double total = groups_[g].probability;
    for (const Pending& pe : pending_)
      if (pe.group == g) entries_.push_back({pe.entry.situation, pe.entry.probability / total});
    ex.edges.push_back({groups_[g].obs, total, intern_belief(entries_)});
  }
}

double Space::stop_value(BeliefId b) {
  double& cached = stop_cache_[b.index()];
  if (cached >= 0) return cached;
  const auto entries = belief(b);
  const FormulaPool& pool = problem_.pool;
  double value = 0;
  bool admissible = true;
  for (const Weighted& w : entries) {
    const Situation& s = situation(w.situation);
    if (problem_.require_agendas == AgendaRequirement::Completed && !all_finished(s)) admissible = false;
    if (problem_.require_agendas == AgendaRequirement::NotCompleted && any_finished(s)) admissible = false;
    // Obligations the constraints still have (an `eventually` not yet met) fail when the policy ends.
    if (!pool.holds_at_end(progress(s.ic, s.state, s.since))) admissible = false;
    if (!admissible) break;
    double g = 0;
    for (const Goal& goal : problem_.goals)
      if (pool.holds(goal.formula, state(s.state), s.rt, problem_)) g += goal.weight;
    value += w.probability * g;
  }
  cached = admissible ? value : 0.0;
  return cached;
}

double Space::value_bound(BeliefId b) {
  if (value_bound_cache_.size() < belief_count()) {
    value_bound_cache_.resize(belief_count(), -1.0);
    cost_bound_cache_.resize(belief_count(), -1.0);
  }
  double& cached = value_bound_cache_[b.index()];
  if (cached >= 0) return cached;
  double total = 0;
  for (const Goal& g : problem_.goals) total += g.weight;
  double value = 0, cost = 0;
  for (const Weighted& w : belief(b)) {
    const Situation& s = situation(w.situation);
    // Agendas only advance: once this one is finished, `not-completed` can never be met again in
    // any belief this situation is in; the others may still be split off by an observation.
    if (problem_.require_agendas == AgendaRequirement::NotCompleted && any_finished(s)) continue;
    const auto [lost, lower] = situation_bounds(s);
    value += w.probability * (total - lost);
    cost += w.probability * lower;
  }
  cached = std::max(0.0, value);
  cost_bound_cache_[b.index()] = cost;
  return cached;
}

double Space::cost_bound(BeliefId b) {
  value_bound(b);
  return cost_bound_cache_[b.index()];
}

}  // namespace cohabit::planner
