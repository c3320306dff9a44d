// The Space's observation sequences read back: as literals, and in the human's terms through the
// actions that emitted them (recorded by transition(), see note_sources()).
#include "planner/space.h"

#include <algorithm>

namespace cohabit::planner {

ObservationSequence Space::observations(ObservationId o) const {
  ObservationSequence seq;
  auto row = obs_rows_.get(o.value());
  for (std::size_t i = 0; i < row.size();) {
    const auto n = static_cast<std::size_t>(row[i++]);
    Observation obs;
    for (std::size_t k = 0; k < n; ++k, i += 2) obs.push_back({row[i], row[i + 1]});
    seq.push_back(std::move(obs));
  }
  return seq;
}

std::string Space::literals_text(const Observation& obs) const {
  std::string out;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (i) out += ", ";
    out += problem_.slots[obs[i].slot].name + " = " + problem_.slot_value_name(obs[i].slot, obs[i].value);
  }
  return out;
}

std::string Space::observation_text(ObservationId o) const {
  std::string out;
  for (const Observation& obs : observations(o)) {
    if (!out.empty()) out += ' ';
    out += '[' + literals_text(obs) + ']';
  }
  return out;
}

// --- Who emitted an observation ------------------------------------------------------------------

namespace {

std::string joined(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

}  // namespace

void Space::note_sources(ObservationId o, std::span<const std::int32_t> actions) {
  if (obs_sources_.size() <= o.index()) obs_sources_.resize(o.index() + 1);
  std::vector<Source>& known = obs_sources_[o.index()];
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const Source s{static_cast<std::int32_t>(k), actions[k]};
    const auto it = std::lower_bound(known.begin(), known.end(), s);
    if (it == known.end() || *it != s) known.insert(it, s);
  }
}

std::vector<std::vector<std::string>> Space::observation_sources(ObservationId o) const {
  const std::size_t count = observations(o).size();
  std::vector<std::vector<std::string>> out(count);
  if (o.index() >= obs_sources_.size()) return out;
  for (const Source& s : obs_sources_[o.index()]) {
    // A robot action is recorded as -(index + 1); the last observation is always a robot's own
    // (transition() appends it even when empty), and with several robots (D6) the last ones.
    const bool robot = s.action < 0;
    const auto& actions = robot ? problem_.robot_actions : problem_.human_actions;
    const std::int32_t index = robot ? -(s.action + 1) : s.action;
    out[static_cast<std::size_t>(s.entry)].push_back(actions[static_cast<std::size_t>(index)].name);
  }
  for (std::vector<std::string>& names : out) {
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
  }
  return out;
}

std::size_t Space::robot_observations(ObservationId o) const {
  if (!problem_.several_robots()) return 1;
  // The trailing observations some robot emitted (the same literals could be a human's
  // elsewhere: a robot's wins, since its observation is always recorded).
  const std::size_t count = observations(o).size();
  std::size_t first = count;
  if (o.index() < obs_sources_.size())
    for (const Source& s : obs_sources_[o.index()])
      if (s.action < 0) first = std::min(first, static_cast<std::size_t>(s.entry));
  return count - std::min(first, count);
}

std::vector<std::string> Space::observed_actions(ObservationId o) const {
  std::vector<std::vector<std::string>> sources = observation_sources(o);
  std::vector<std::string> out;
  const std::size_t robots = std::min(robot_observations(o), sources.size());
  for (std::size_t k = 0; k + robots < sources.size(); ++k)
    out.push_back(sources[k].empty() ? "a human action" : joined(sources[k], " or "));
  return out;
}

std::vector<std::string> Space::edge_observed_actions(BeliefId b, std::int32_t action, ObservationId o, Time ended) {
  const std::size_t count = observations(o).size();
  std::vector<std::vector<std::int32_t>> found(count);
  std::vector<Branch> out;
  const std::uint32_t begin = belief_offsets_[b.index()];
  const std::uint32_t end = belief_offsets_[b.index() + 1];
  for (std::uint32_t i = begin; i < end; ++i) {
    const Situation from = situation(belief_entries_[i].situation);
    if (transition(from, action, out) != ExpandStatus::Ok) continue;
    // transition() leaves, per branch in order, where its emitters are in src_arena_: one per
    // observation of the sequence (the last is the robot action's).
    for (std::size_t k = 0; k < out.size() && k < branch_sources_.size(); ++k) {
      if (out[k].observations != o || (ended >= 0 && out[k].next.rt != ended)) continue;
      const auto [first, last] = branch_sources_[k];
      for (std::uint32_t j = first; j < last; ++j) {
        const std::size_t entry = j - first;
        if (entry < count) found[entry].push_back(src_arena_[j]);
      }
    }
  }
  std::vector<std::string> names;
  // The robots' observations are the last ones: one, or with several robots those recorded as a
  // robot's (negative) on this edge.
  std::size_t robots = problem_.several_robots() ? 0 : 1;
  if (problem_.several_robots())
    while (robots < count && std::any_of(found[count - 1 - robots].begin(), found[count - 1 - robots].end(),
                                         [](std::int32_t a) { return a < 0; }))
      ++robots;
  for (std::size_t k = 0; k + robots < count; ++k) {
    std::vector<std::string> parts;
    for (const std::int32_t a : found[k])
      if (a >= 0) parts.push_back(problem_.human_actions[static_cast<std::size_t>(a)].name);
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    names.push_back(parts.empty() ? "a human action" : joined(parts, " or "));
  }
  return names;
}

std::string Space::observation_meaning(ObservationId o, std::int32_t robot_action) const {
  const ObservationSequence seq = observations(o);
  const std::vector<std::string> humans = observed_actions(o);
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < humans.size(); ++k) parts.push_back(humans[k] + " ended (" + literals_text(seq[k]) + ")");
  if (problem_.several_robots()) {
    // Each robot ending here saw its own (D6).
    const auto sources = observation_sources(o);
    for (std::size_t k = humans.size(); k < seq.size(); ++k)
      if (!seq[k].empty())
        parts.push_back((sources[k].empty() ? std::string("a robot") : joined(sources[k], " or ")) + " saw " +
                        literals_text(seq[k]));
    return parts.empty() ? "nothing observed" : joined(parts, "; ");
  }
  if (!seq.empty() && !seq.back().empty()) {
    std::string robot = "the robot";
    if (robot_action >= 0) robot = problem_.robot_actions[static_cast<std::size_t>(robot_action)].name;
    else if (const auto sources = observation_sources(o); !sources.back().empty()) robot = joined(sources.back(), " or ");
    parts.push_back(robot + " saw " + literals_text(seq.back()));
  }
  return parts.empty() ? "nothing observed" : joined(parts, "; ");
}

std::string observed_actions_text(const Space& space, ObservationId o) {
  return joined(space.observed_actions(o), ", ");
}

}  // namespace cohabit::planner
