// The several-robot (D6) parts of the independent policy evaluator (planner/evaluator.cpp),
// kept apart so that the walk itself reads as one model: how a situation's robots are written
// (in reports and as policy JSON shows them), what can be wrong with the form of a stated
// `robots` list, and reading a node's joint `choice`. Like the rest of the evaluator they see
// the problem only through planner/reference.h, never the search.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "planner/reference.h"

namespace cohabit::planner {

/// "idle", "busy" or "stopped", as policy JSON writes a robot's state.
[[nodiscard]] const char* robot_state_name(RefRobotState s);

/// A situation's robots for a report: ` vac:busy(move(vac,r1) 0..5) table:idle`.
[[nodiscard]] std::string evaluator_robots_text(const ReferenceModel& model, const RefSituation& s);

/// A situation's `robots` as policy JSON writes them: one entry per robot in declaration order,
/// {name, state} and, for a busy robot only, its action, start and end.
[[nodiscard]] nlohmann::json evaluator_robots_json(const ReferenceModel& model, const RefSituation& s);

/// Adds to `mistakes` each kind of mistake in the form of a stated `robots` list (entries,
/// names in declaration order, states, the fields only a busy robot has). The list's values are
/// not judged here: they go into the belief's key as written, so a wrong one shows as a belief
/// that differs.
void check_robots_form(const ReferenceModel& model, const nlohmann::json& robots, std::set<std::string>& mistakes);

/// A node's `choice`: one entry {robot, action} per robot idle in `s0`, in declaration order, the
/// action `stop` or one of that robot's actions (`actions`: robot action names to indices). On a
/// mistake, nullopt and `error` says what is wrong.
[[nodiscard]] std::optional<RefChoice> read_joint_choice(const ReferenceModel& model,
                                                         const std::map<std::string, std::int32_t>& actions,
                                                         const nlohmann::json& list, const RefSituation& s0,
                                                         std::string& error);

}  // namespace cohabit::planner
