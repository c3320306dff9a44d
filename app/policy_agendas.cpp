#include "app/policy_agendas.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "render/kind_colors.h"

namespace cohabit::app {

namespace {

bool is_walk(const std::string& name) { return name.rfind("go(", 0) == 0; }

/// One box of an agenda row: an activity, or a trip of consecutive walks.
struct Box {
  std::string text;   ///< "relax", or "to kitchen" for a trip
  std::string kind;   ///< its colour's kind: the activity's name, or "walk"
  std::int64_t minutes = 0;
};

std::vector<Box> boxes_of(const planner::Agenda& agenda, const std::vector<planner::Action>& human) {
  std::vector<Box> out;
  for (const std::int32_t a : agenda.actions) {
    const planner::Action& action = human[static_cast<std::size_t>(a)];
    if (is_walk(action.name)) {
      // go(hall), go(kitchen): a trip, named by where it ends.
      const std::string to = action.name.substr(3, action.name.size() - 4);
      if (!out.empty() && out.back().kind == "walk") {
        out.back().text = "to " + to;
        out.back().minutes += action.duration;
        continue;
      }
      out.push_back({"to " + to, "walk", action.duration});
    } else {
      out.push_back({action.name, action.name, action.duration});
    }
  }
  return out;
}

std::string fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string dot_html(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

std::string agenda_panel_dot(const planner::Problem& problem) {
  // Points per minute: the longest agenda about 900 points wide, so a 5-hour morning fits beside
  // a policy and a one-hour afternoon is not a sliver (a box is never narrower than its text).
  std::int64_t longest = 1;
  for (const planner::Agenda& agenda : problem.agendas)
    longest = std::max(longest, agenda.duration(problem.human_actions));
  const double scale = std::clamp(900.0 / static_cast<double>(longest), 1.0, 12.0);

  std::string rows;
  for (const planner::Agenda& agenda : problem.agendas) {
    std::string cells;
    for (const Box& box : boxes_of(agenda, problem.human_actions)) {
      const render::Color color = render::kind_color(box.kind);
      const bool walk = box.kind == "walk";
      const std::string minutes = std::to_string(box.minutes) + " min";
      cells += "<TD BGCOLOR=\"" + render::hex_color(color) + "\" WIDTH=\"" +
               std::to_string(std::max<std::int64_t>(1, static_cast<std::int64_t>(static_cast<double>(box.minutes) * scale))) +
               "\" TITLE=\"" + dot_html(box.text) + ", " + minutes + "\"><FONT POINT-SIZE=\"" + (walk ? "8" : "10") +
               "\" COLOR=\"" + (render::is_dark(color) ? "#ffffff" : "#1e2329") + "\">" + dot_html(box.text) +
               "<BR/>" + minutes + "</FONT></TD>";
    }
    if (cells.empty()) cells = "<TD>(nothing to do)</TD>";
    // Graphviz stretches a shorter row to the table's width; an empty cell for the minutes this
    // agenda lacks keeps its boxes to scale.
    if (const std::int64_t rest = longest - agenda.duration(problem.human_actions); rest > 0)
      cells += "<TD BORDER=\"0\" WIDTH=\"" + std::to_string(static_cast<std::int64_t>(static_cast<double>(rest) * scale)) + "\"></TD>";
    rows += "<TR><TD ALIGN=\"RIGHT\" BORDER=\"0\"><B>" + dot_html(agenda.name) + "</B> p=" + fixed2(agenda.probability) +
            "</TD><TD BORDER=\"0\" ALIGN=\"LEFT\"><TABLE BORDER=\"0\" CELLBORDER=\"1\" CELLSPACING=\"0\" CELLPADDING=\"3\"><TR>" +
            cells + "</TR></TABLE></TD></TR>";
  }
  return "  agendas [shape=plaintext, style=solid, margin=0, label=<<TABLE BORDER=\"0\" CELLSPACING=\"4\">"
         "<TR><TD COLSPAN=\"2\" ALIGN=\"LEFT\" BORDER=\"0\"><B>agendas of the human</B> "
         "(minutes; the policy branches where they differ)</TD></TR>" +
         rows + "</TABLE>>];\n";
}

}  // namespace cohabit::app
