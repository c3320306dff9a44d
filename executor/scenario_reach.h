// Can the robot keep out of the human's way along one agenda? The planner's own semantics decide.
//
// For one agenda of a problem, known to the robot (probability 1), agenda_reach() searches the
// belief space of planner/space.h (the problem's robot actions, preconditions, durations and
// horizon, its interaction constraints; no search control) for a robot strategy under which the
// human lives the whole agenda out without an interaction constraint ever failing. The robot
// may stop anywhere: a belief is safe to stop in when the rest of the agenda, the robot standing
// still, breaks no constraint (checked by one more robot action that does nothing and lasts until
// the agenda's end). It is an AND-OR search, breadth first, a belief solved when it is safe to
// stop in or some admissible action leads only (in every outcome) to solved beliefs.
//
// When even this robot, told the agenda, cannot get through, no policy can: the bundle is
// contradictory. The same search on the agenda cut short (the human staying put after its first
// k actions), bisected over k, finds the longest prefix the robot does get through: the action
// after it is where the scenario walks the human into the robot's corner.
#pragma once

#include <cstddef>
#include <string>

#include "planner/problem.h"

namespace cohabit::executor {

/// The most belief situations agenda_reach() interns per agenda by default: a few MB, well under
/// a second on the shipped scenarios.
inline constexpr std::size_t kMaxReachBeliefs = 200'000;
/// The most robot actions agenda_reach() applies per search, whatever `max_beliefs`: a problem of
/// thousands of robot actions is bounded too (a few seconds at most).
inline constexpr std::size_t kMaxReachExpansions = 2'000'000;

/// What agenda_reach() found for one agenda.
struct AgendaReach {
  enum class Verdict {
    safe,               ///< some robot strategy gets through the whole agenda
    cornered,           ///< none does; the robot gets through the first `survived` actions at most
    initial_violation,  ///< the initial state already breaks a constraint
    undecided,          ///< `max_beliefs` (or kMaxReachExpansions) ran out first
  };
  std::string agenda;           ///< its name
  Verdict verdict = Verdict::undecided;
  std::size_t actions = 0;      ///< the agenda's length
  std::size_t survived = 0;     ///< cornered: the longest prefix of the agenda some strategy gets through
  std::size_t beliefs = 0;      ///< belief situations interned
  std::string why;              ///< initial_violation: the planner's message
};

/// Decides whether the robot can get through agenda `agenda` (an index into problem.agendas) of
/// `problem`, interning at most `max_beliefs` belief situations.
[[nodiscard]] AgendaReach agenda_reach(const planner::Problem& problem, std::size_t agenda,
                                       std::size_t max_beliefs = kMaxReachBeliefs);

}  // namespace cohabit::executor
