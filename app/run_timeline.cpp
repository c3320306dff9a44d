#include "app/run_timeline.h"

#include "executor/episode_report.h"

#include <algorithm>
#include <map>
#include <optional>

namespace cohabit::app {

namespace {

/// Appends `bar`, merging it into the last bar when it continues the same action.
void append_merged(std::vector<render::TimelineBar>& bars, render::TimelineBar bar) {
  if (!bars.empty() && bars.back().label == bar.label && bars.back().end_ms == bar.start_ms) {
    bars.back().end_ms = bar.end_ms;
    return;
  }
  bars.push_back(std::move(bar));
}

}  // namespace

std::string robot_action_kind(const std::string& action) {
  if (action.find("wait") != std::string::npos) return "wait";
  const std::string kind = action.substr(0, action.find('('));
  return kind.empty() ? action : kind;
}

std::string observation_text(const std::string& logged) {
  const std::string seen = executor::observed_literals(logged);
  return seen.empty() ? "nothing" : seen;
}

render::Timeline run_timeline(const sim::EventLog& log, const std::string& title, const std::string& human_lane,
                              sim::SimTime end_ms) {
  render::Timeline timeline;
  timeline.title = title;
  timeline.span_ms = end_ms;
  render::TimelineLane human{human_lane, {}};
  render::TimelineLane robot{"robot", {}};

  // The human: an activity starts with its walk (if it has one) and ends with activity-end.
  std::map<std::string, sim::SimTime> began;  // activity name -> start of its walk
  // The robot: the action of the node entered last, since when.
  std::optional<render::TimelineBar> action;
  const auto close_action = [&](sim::SimTime t) {
    if (!action) return;
    action->end_ms = t;
    append_merged(robot.bars, *action);
    action.reset();
  };

  for (const sim::Event& e : log.events()) {
    if (e.kind == "human-walk-start") {
      began.emplace(e.detail("activity"), e.time);
    } else if (e.kind == "activity-start") {
      began.emplace(e.detail("name"), e.time);  // no walk logged: it starts here
    } else if (e.kind == "activity-end") {
      const std::string name = e.detail("name");
      const auto it = began.find(name);
      const sim::SimTime start = it == began.end() ? e.time : it->second;
      if (it != began.end()) began.erase(it);
      human.bars.push_back({start, e.time, name, name.rfind("go(", 0) == 0 ? "walk" : name});
    } else if (e.kind == "policy-node") {
      close_action(e.time);
      if (e.detail("terminal") != "true") {
        // The lane says "robot": the bars need not.
        std::string name = e.detail("action");
        const std::string kind = robot_action_kind(name);
        if (name.rfind("robot-", 0) == 0) name.erase(0, 6);
        action = render::TimelineBar{e.time, e.time, name, kind};
      }
    } else if (e.kind == "policy-edge") {
      if (e.detail("branch") == "true")
        timeline.markers.push_back(
            {e.time, "branch at node " + e.detail("node") + ": observed " + observation_text(e.detail("observations"))});
    } else if (e.kind == "replan") {
      close_action(e.time);
      timeline.markers.push_back({e.time, "replanned (" + e.detail("reason") + ")"});
    } else if (e.kind == "fault-start") {
      timeline.markers.push_back({e.time, "fault: " + e.detail("fault") + " " + e.detail(e.details.size() > 1 ? e.details[1].first : "")});
    } else if (e.kind == "controller-retreat") {
      timeline.markers.push_back({e.time, "retreat to " + e.detail("to")});
    } else if (e.kind == "controller-end" || e.kind == "unexpected-observation" ||
               e.kind == "controller-command-failed") {
      close_action(e.time);
    }
  }
  close_action(end_ms);
  // An activity still going on when the run stopped ends with the run.
  for (const auto& [name, start] : began)
    if (start < end_ms) human.bars.push_back({start, end_ms, name + " (cut short)", name.rfind("go(", 0) == 0 ? "walk" : name});
  std::sort(human.bars.begin(), human.bars.end(),
            [](const render::TimelineBar& a, const render::TimelineBar& b) { return a.start_ms < b.start_ms; });
  timeline.lanes.push_back(std::move(human));
  timeline.lanes.push_back(std::move(robot));
  return timeline;
}

}  // namespace cohabit::app
