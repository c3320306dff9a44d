// planner/explain.h's diagnosis in words and as JSON.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "planner/explain.h"

namespace cohabit::planner {
namespace {

/// `time limit of 0.5 s`, `memory limit of 30.0 MiB`: the limit that cut the diagnosis short
/// (%g drops a time's trailing zeros; memory in MiB as the budgets are given).
std::string limit_text(const Explanation& e) {
  char text[96];
  if (e.stopped_by == StopReason::seconds) std::snprintf(text, sizeof text, "time limit of %g s", e.limit);
  else std::snprintf(text, sizeof text, "memory limit of %.1f MiB", e.limit / (1024.0 * 1024.0));
  return text;
}

std::string join(const std::vector<std::string>& parts, const char* sep = ", ") {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string agendas_text(const std::vector<std::string>& agendas) {
  if (agendas.empty()) return "an agenda";
  return (agendas.size() == 1 ? "agenda " : "agendas ") + join(agendas);
}

/// What happens in the branch, without the actions: `go(hall) ends at minute 1 (robot-in=dock
/// human-in=hall), which the-dock-is-in-the-hall forbids`.
std::string breach_event(const Breach& b) {
  std::string event;
  if (b.trigger.empty()) event = "the state at minute " + std::to_string(b.minute) + " (" + b.state + ")";
  else
    event = std::string(b.trigger) + (b.by_robot ? " would end" : " ends") + " at minute " + std::to_string(b.minute) +
            " with " + b.state;
  return event + ", which " + b.constraint + " forbids";
}

/// The reasons of a dead end grouped by what happens: one entry per (branch, event), with the
/// actions it forbids.
struct Group {
  std::string branch;  ///< `agenda early (go(hall) under way)`
  std::string event;
  std::vector<std::string> actions;
};

std::vector<Group> groups(const DeadEnd& d) {
  std::vector<Group> out;
  const auto add = [&out](std::string branch, std::string event, const std::string& action) {
    for (Group& g : out)
      if (g.branch == branch && g.event == event) {
        g.actions.push_back(action);
        return;
      }
    out.push_back({std::move(branch), std::move(event), {action}});
  };
  for (const ActionBlock& a : d.actions) {
    for (const Breach& b : a.breaches)
      add(agendas_text(b.agendas) + (b.under_way.empty() ? " (finished)" : " (" + b.under_way + " under way)"),
          breach_event(b), a.action);
    if (a.breaches.empty() && a.status == ExpandStatus::Pruned)
      add(agendas_text(a.agendas), "search control prunes it", a.action);
    else if (a.breaches.empty() && a.status == ExpandStatus::Inapplicable)
      add(agendas_text(a.agendas), "its precondition fails", a.action);
    else if (a.breaches.empty())
      add(agendas_text(a.agendas), "the constraints together forbid it", a.action);
  }
  return out;
}

std::string stop_text(const DeadEnd& d) {
  if (!d.can_stop) return "no stopping there while a robot is busy (D6)";
  std::string out = "stopping there is worth " + number(d.stop_value);
  if (!d.stop_why.empty()) out += ": " + d.stop_why;
  return out;
}

const char* why_text(LostGoal::Why w) {
  switch (w) {
    case LostGoal::Why::Horizon: return "unreachable within the horizon";
    case LostGoal::Why::Constraints: return "reachable only through situations the constraints forbid";
    case LostGoal::Why::Plan: return "left false in some branches by the best plan";
  }
  return "?";
}

std::string goal_line(const LostGoal& g, Time horizon) {
  std::string out = "goal " + g.goal + " " + why_text(g.why);
  if (g.why == LostGoal::Why::Horizon)
    out += " (minute " + std::to_string(horizon) + "): no sequence of robot actions makes it true in the time left";
  else if (g.why == LostGoal::Why::Constraints)
    out += " before the horizon (minute " + std::to_string(horizon) + ")";
  return out + " (value lost " + number(g.lost) + ")";
}

nlohmann::json breach_json(const Breach& b) {
  return {{"constraint", b.constraint}, {"agendas", b.agendas}, {"under_way", b.under_way}, {"trigger", b.trigger},
          {"by_robot", b.by_robot}, {"minute", b.minute}, {"state", b.state}};
}

nlohmann::json dead_end_json(const DeadEnd& d) {
  nlohmann::json actions = nlohmann::json::array();
  for (const ActionBlock& a : d.actions) {
    nlohmann::json breaches = nlohmann::json::array();
    for (const Breach& b : a.breaches) breaches.push_back(breach_json(b));
    const char* status = a.status == ExpandStatus::Violates ? "violates"
                         : a.status == ExpandStatus::Pruned ? "pruned"
                                                            : "inapplicable";
    actions.push_back({{"action", a.action}, {"status", status}, {"agendas", a.agendas}, {"breaches", breaches}});
  }
  return {{"minute", d.minute}, {"agendas", d.agendas()}, {"path", d.path}, {"actions", actions},
          {"inapplicable", d.inapplicable}, {"stop_value", d.stop_value}, {"stop_why", d.stop_why},
          {"can_stop", d.can_stop}};
}

}  // namespace

std::vector<std::string> explanation_summary(const Explanation& e) {
  std::vector<std::string> out;
  for (const Breach& b : e.initial)
    out.push_back("the initial situation violates " + b.constraint + " in " + agendas_text(b.agendas) + " (" + b.state +
                  " at minute " + std::to_string(b.minute) + ")");
  if (e.dead_end) {
    const DeadEnd& d = *e.dead_end;
    std::string head = "by minute " + std::to_string(d.minute) +
                       ", whatever the robot does, some branch leaves it no admissible action (" +
                       agendas_text(d.agendas()) + "); " + stop_text(d);
    out.push_back(head);
    const std::vector<Group> gs = groups(d);
    for (std::size_t i = 0; i < gs.size() && i < 3; ++i)
      out.push_back("  in " + gs[i].branch + ": " + gs[i].event + ": " + join(gs[i].actions));
    if (gs.size() > 3) out.push_back("  and " + std::to_string(gs.size() - 3) + " more (--explain)");
  }
  for (const LostGoal& g : e.goals) out.push_back(goal_line(g, e.horizon));
  if (!e.complete && !e.silent()) {
    if (e.stopped_by != StopReason::none)
      out.push_back("(the diagnosis stopped at its " + limit_text(e) + ", having looked at " +
                    std::to_string(e.examined) + " belief situations: causes beyond them are not shown)");
    else
      out.push_back("(the diagnosis looked at " + std::to_string(e.examined) +
                    " belief situations and stopped: causes beyond them are not shown)");
  }
  return out;
}

std::string explanation_detail(const Explanation& e) {
  if (e.silent()) return "";
  // A start with no admissible choice (a robot under way, D6) has no value at all.
  std::string out = "explanation: " +
                    (std::isinf(e.value) ? "no policy (the start is a dead end); the best conceivable is " + number(e.best)
                                         : "value " + number(e.value) + " of the best conceivable " + number(e.best)) +
                    " (every goal); horizon minute " + std::to_string(e.horizon) + "\n";
  for (const Breach& b : e.initial)
    out += "  initial situation: " + b.constraint + " is false in " + agendas_text(b.agendas) + " at minute " +
           std::to_string(b.minute) + " (" + b.state + "): every robot action starts from a forbidden situation\n";
  const auto dead_end = [&out](const std::string& title, const DeadEnd& d) {
    out += "  " + title + ": at minute " + std::to_string(d.minute) + " no robot action is admissible; " + stop_text(d) + "\n";
    out += "    branch: " + (d.path.empty() ? std::string("the start") : join(d.path, "; ")) + "\n";
    for (const ActionBlock& a : d.actions) {
      if (a.breaches.empty()) {
        out += "    " + a.action + ": " +
               (a.status == ExpandStatus::Pruned ? "pruned by search control" : "its precondition fails") + " in " +
               agendas_text(a.agendas) + "\n";
        continue;
      }
      for (const Breach& b : a.breaches)
        out += "    " + a.action + ": in " + agendas_text(b.agendas) +
               (b.under_way.empty() ? "" : " (" + b.under_way + " under way)") + ", " + breach_event(b) + "\n";
    }
    if (d.inapplicable > 0) out += "    (" + std::to_string(d.inapplicable) + " more robot actions are not applicable there)\n";
  };
  if (e.dead_end) dead_end("the dead end the robot cannot avoid longest", *e.dead_end);
  for (const auto& [agenda, d] : e.per_agenda)
    dead_end("agenda " + agenda + "'s first blocking point (the earliest dead end its branch takes part in)", d);
  for (const LostGoal& g : e.goals) out += "  " + goal_line(g, e.horizon) + "\n";
  out += "  (" + std::to_string(e.examined) + " belief situations re-expanded" +
         (e.complete    ? ""
          : e.stopped_by != StopReason::none ? ", the diagnosis' " + limit_text(e) + " cut it short"
                          : ", the diagnosis' budget cut it short") +
         ")\n";
  return out;
}

nlohmann::json explanation_json(const Explanation& e) {
  if (e.silent()) return nullptr;
  nlohmann::json initial = nlohmann::json::array();
  for (const Breach& b : e.initial) initial.push_back(breach_json(b));
  nlohmann::json per_agenda = nlohmann::json::array();
  for (const auto& [agenda, d] : e.per_agenda) {
    nlohmann::json j = dead_end_json(d);
    j["agenda"] = agenda;
    per_agenda.push_back(j);
  }
  nlohmann::json goals = nlohmann::json::array();
  for (const LostGoal& g : e.goals) {
    const char* why = g.why == LostGoal::Why::Horizon ? "horizon" : g.why == LostGoal::Why::Constraints ? "constraints" : "plan";
    goals.push_back({{"goal", g.goal}, {"lost", g.lost}, {"why", why}});
  }
  nlohmann::json out = {{"value", std::isinf(e.value) ? nlohmann::json(nullptr) : nlohmann::json(e.value)},
          {"best", e.best},
          {"horizon", e.horizon},
          {"summary", explanation_summary(e)},
          {"initial_violations", initial},
          {"dead_end", e.dead_end ? dead_end_json(*e.dead_end) : nlohmann::json(nullptr)},
          {"per_agenda", per_agenda},
          {"lost_goals", goals},
          {"examined", e.examined},
          {"complete", e.complete}};
  if (e.stopped_by == StopReason::seconds) out["time_limit_seconds"] = e.limit;
  if (e.stopped_by == StopReason::bytes) out["memory_limit_bytes"] = static_cast<std::uint64_t>(e.limit);
  return out;
}

}  // namespace cohabit::planner
