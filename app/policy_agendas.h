// The agendas beside a policy picture, like the lower half of the paper's Figure 8: one row per
// agenda the planner considered, its human actions left to right as boxes as wide as they last
// (walks between rooms shown as one box per trip), in the same colours as the run's timeline.
#pragma once

#include <string>

#include "planner/problem.h"

namespace cohabit::app {

/// A Graphviz node statement (named `agendas`, an HTML-like table) drawing every agenda of
/// `problem`: its name and probability, then each activity with its duration in minutes.
[[nodiscard]] std::string agenda_panel_dot(const planner::Problem& problem);

/// A DOT HTML-like label's text: `&`, `<` and `>` escaped.
[[nodiscard]] std::string dot_html(const std::string& s);

}  // namespace cohabit::app
