// The timeline of a finished `cohabit run`, as render::Timeline data: what the human did, what the
// robot did, and where the policy branched (like the lower half of Figure 8 of the paper).
//
// Everything comes from the run's event log (sim/event_log.h), which already says when each
// human activity began (its walk included: "human-walk-start") and ended ("activity-end"), when
// the controller entered each policy node ("policy-node") and which edge it took
// ("policy-edge", with the observations; `branch` when the node had more than one edge: those
// are the branches taken, drawn as markers with what was observed) and when the monitor
// replanned ("replan", a marker too). The log is enough: after a replan the node ids belong to
// another policy, so the policies themselves are not consulted. Runs of one robot
// action (ten robot-wait nodes in a row) become one bar. cmd_run draws the result into
// DIR/timeline.png with render::Renderer::draw_timeline().
#pragma once

#include <string>

#include "render/timeline.h"
#include "sim/event_log.h"

namespace cohabit::app {

/// The timeline of a run logged in `log`; the human's lane is called `human_lane` (e.g.
/// "human (A1)"), and the time axis runs to `end_ms`.
[[nodiscard]] render::Timeline run_timeline(const sim::EventLog& log, const std::string& title,
                                            const std::string& human_lane, sim::SimTime end_ms);

/// The kind (colour, render::kind_color()) of a robot action's bar: "wait" for any waiting
/// action, else its schema name ("robot-move", "robot-clean": the action without its
/// arguments), the same kind the policy pictures colour its nodes by.
[[nodiscard]] std::string robot_action_kind(const std::string& action);

/// An observation sequence as the event log writes it ("[human-in = livingroom][]") in words:
/// the non-empty observations joined by "; ", or "nothing" when every one is empty.
[[nodiscard]] std::string observation_text(const std::string& logged);

}  // namespace cohabit::app
