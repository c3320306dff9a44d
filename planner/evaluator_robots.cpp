// The several-robot (D6) parts of the policy evaluator (planner/evaluator_robots.h).
#include "planner/evaluator_robots.h"

#include <vector>

namespace cohabit::planner {

using nlohmann::json;

const char* robot_state_name(RefRobotState s) {
  switch (s) {
    case RefRobotState::Idle: return "idle";
    case RefRobotState::Busy: return "busy";
    case RefRobotState::Stopped: return "stopped";
  }
  return "?";
}

std::string evaluator_robots_text(const ReferenceModel& model, const RefSituation& s) {
  std::string out;
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const RefRobot& x = s.robots[r];
    out += " " + model.robot_name(r) + ":" + robot_state_name(x.state);
    if (x.state == RefRobotState::Busy)
      out += "(" + model.problem().robot_actions.at(static_cast<std::size_t>(x.action)).name + " " +
             std::to_string(x.start) + ".." + std::to_string(x.end) + ")";
  }
  return out;
}

json evaluator_robots_json(const ReferenceModel& model, const RefSituation& s) {
  json out = json::array();
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const RefRobot& x = s.robots[r];
    json one{{"name", model.robot_name(r)}, {"state", robot_state_name(x.state)}};
    if (x.state == RefRobotState::Busy) {
      one["action"] = model.problem().robot_actions.at(static_cast<std::size_t>(x.action)).name;
      one["start"] = x.start;
      one["end"] = x.end;
    }
    out.push_back(std::move(one));
  }
  return out;
}

void check_robots_form(const ReferenceModel& model, const json& robots, std::set<std::string>& mistakes) {
  if (robots.size() != model.robot_count())
    mistakes.insert(std::to_string(robots.size()) + " entries for " + std::to_string(model.robot_count()) + " robots");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const json& r = robots[i];
    if (!r.is_object()) {
      mistakes.insert("an entry that is not an object");
      continue;
    }
    const bool named = r.contains("name") && r.at("name").is_string();
    const std::string who = named ? r.at("name").get<std::string>() : "number " + std::to_string(i + 1);
    if (!named) mistakes.insert("an entry without a \"name\"");
    else if (i < model.robot_count() && who != model.robot_name(i))
      mistakes.insert("robot " + who + " where " + model.robot_name(i) + " comes (declaration order)");
    if (!r.contains("state") || !r.at("state").is_string()) {
      mistakes.insert("robot " + who + " without a \"state\"");
      continue;
    }
    const std::string state = r.at("state").get<std::string>();
    if (state != "idle" && state != "busy" && state != "stopped") {
      mistakes.insert("robot " + who + " in state '" + state + "' (idle, busy or stopped)");
      continue;
    }
    for (const char* field : {"action", "start", "end"}) {
      if (state == "busy" && !r.contains(field)) mistakes.insert("busy robot " + who + " without \"" + field + "\"");
      if (state != "busy" && r.contains(field))
        mistakes.insert(state + " robot " + who + " with \"" + field + "\" (only a busy robot has one)");
    }
  }
}

std::optional<RefChoice> read_joint_choice(const ReferenceModel& model, const std::map<std::string, std::int32_t>& actions,
                                           const json& list, const RefSituation& s0, std::string& error) {
  std::vector<std::size_t> idle;
  std::string names;
  for (std::size_t r = 0; r < s0.robots.size(); ++r)
    if (s0.robots[r].state == RefRobotState::Idle) {
      idle.push_back(r);
      names += (names.empty() ? "" : ", ") + model.robot_name(r);
    }
  if (!list.is_array()) {
    error = "\"choice\" is not a list";
    return std::nullopt;
  }
  if (list.size() != idle.size()) {
    error = "\"choice\" has " + std::to_string(list.size()) + " entries, but the idle robots are [" + names + "]";
    return std::nullopt;
  }
  RefChoice c(model.robot_count(), kRefStop);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    if (!e.is_object() || !e.contains("robot") || !e.at("robot").is_string() || !e.contains("action") ||
        !e.at("action").is_string()) {
      error = "\"choice\" entry " + std::to_string(i + 1) + " is not {\"robot\": name, \"action\": name}";
      return std::nullopt;
    }
    const std::string robot = e.at("robot").get<std::string>(), name = e.at("action").get<std::string>();
    if (robot != model.robot_name(idle[i])) {
      error = "\"choice\" entry " + std::to_string(i + 1) + " is robot " + robot +
              ", but the idle robots in declaration order are [" + names + "]";
      return std::nullopt;
    }
    if (name == "stop") continue;
    const auto a = actions.find(name);
    if (a == actions.end()) {
      error = "'" + name + "' is not a robot action";
      return std::nullopt;
    }
    if (model.problem().robot_actions[static_cast<std::size_t>(a->second)].robot != static_cast<std::int32_t>(idle[i])) {
      error = "'" + name + "' is not an action of robot " + robot;
      return std::nullopt;
    }
    c[idle[i]] = a->second;
  }
  return c;
}

}  // namespace cohabit::planner
