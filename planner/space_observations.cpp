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
    // The last observation is always the robot action's own (transition() appends it even when empty).
    const bool robot = static_cast<std::size_t>(s.entry) + 1 == count;
    const auto& actions = robot ? problem_.robot_actions : problem_.human_actions;
    out[static_cast<std::size_t>(s.entry)].push_back(actions[static_cast<std::size_t>(s.action)].name);
  }
  for (std::vector<std::string>& names : out) {
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
  }
  return out;
}

std::vector<std::string> Space::observed_actions(ObservationId o) const {
  std::vector<std::vector<std::string>> sources = observation_sources(o);
  std::vector<std::string> out;
  for (std::size_t k = 0; k + 1 < sources.size(); ++k)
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
  for (std::size_t k = 0; k + 1 < count; ++k) {
    std::vector<std::string> parts;
    for (const std::int32_t a : found[k]) parts.push_back(problem_.human_actions[static_cast<std::size_t>(a)].name);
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
