#include "executor/command_binding.h"

#include <optional>
#include <utility>

namespace cohabit::executor {

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

/// The default rule for a schema name, if one applies.
std::optional<CommandRule> default_rule(std::string_view schema) {
  const auto starts = [&](std::string_view prefix) { return schema.substr(0, prefix.size()) == prefix; };
  if (starts("robot-move")) return CommandRule{CommandKind::go_to, 0};
  if (starts("robot-clean")) return CommandRule{CommandKind::clean, 0};
  if (starts("robot-wait") || schema == "robot-stay" || schema == "robot-sleep") {
    return CommandRule{CommandKind::wait, 0};
  }
  if (schema == "robot-get-drink") return CommandRule{CommandKind::get_drink, 0};
  if (schema == "robot-deliver") return CommandRule{CommandKind::deliver, 0};
  return std::nullopt;
}

}  // namespace

std::string_view to_string(CommandKind kind) noexcept {
  switch (kind) {
    case CommandKind::go_to: return "go_to";
    case CommandKind::clean: return "clean";
    case CommandKind::wait: return "wait";
    case CommandKind::get_drink: return "get_drink";
    case CommandKind::deliver: return "deliver";
  }
  return "?";
}

ActionName parse_action_name(std::string_view name) {
  ActionName out;
  const auto open = name.find('(');
  if (open == std::string_view::npos) {
    out.schema = trim(name);
    return out;
  }
  out.schema = trim(name.substr(0, open));
  auto close = name.rfind(')');
  if (close == std::string_view::npos || close < open) close = name.size();
  std::string_view inside = name.substr(open + 1, close - open - 1);
  while (!inside.empty()) {
    const auto comma = inside.find(',');
    out.args.push_back(trim(inside.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    inside.remove_prefix(comma + 1);
  }
  return out;
}

CommandBinding::CommandBinding(BindingTable overrides, std::string dock_object)
    : overrides_(std::move(overrides)), dock_object_(std::move(dock_object)) {}

RobotCommand CommandBinding::bind(const planner::Problem& problem, std::int32_t action) const {
  if (action < 0 || static_cast<std::size_t>(action) >= problem.robot_actions.size()) {
    throw BindError("no robot action with index " + std::to_string(action));
  }
  const planner::Action& a = problem.robot_actions[static_cast<std::size_t>(action)];
  ActionName parsed = parse_action_name(a.name);
  // With a declared robot (D6) the first argument is the acting robot, not the command's target:
  // a rule's parameter counts the arguments after it, as if the robot were implicit.
  if (!problem.robots.empty() && !parsed.args.empty()) parsed.args.erase(parsed.args.begin());
  std::optional<CommandRule> rule;
  if (const auto it = overrides_.find(parsed.schema); it != overrides_.end()) {
    rule = it->second;
  } else {
    rule = default_rule(parsed.schema);
  }
  if (!rule) {
    throw BindError("robot action '" + a.name + "' has no robot command (schema '" + parsed.schema +
                    "' matches no binding rule; add it to the binding table)");
  }
  RobotCommand cmd;
  cmd.action = action;
  cmd.action_name = a.name;
  cmd.kind = rule->kind;
  cmd.nominal = a.duration;
  if (rule->kind == CommandKind::go_to || rule->kind == CommandKind::clean) {
    if (rule->parameter < 0 || static_cast<std::size_t>(rule->parameter) >= parsed.args.size()) {
      throw BindError("robot action '" + a.name + "' has no parameter " + std::to_string(rule->parameter) +
                      " for its " + std::string(to_string(rule->kind)) + " command");
    }
    cmd.argument = parsed.args[static_cast<std::size_t>(rule->parameter)];
    if (rule->kind == CommandKind::go_to && cmd.argument == dock_object_) cmd.argument = "dock";
  }
  return cmd;
}

std::vector<RobotCommand> CommandBinding::bind_all(const planner::Problem& problem) const {
  std::vector<RobotCommand> out;
  out.reserve(problem.robot_actions.size());
  for (std::size_t i = 0; i < problem.robot_actions.size(); ++i) {
    out.push_back(bind(problem, static_cast<std::int32_t>(i)));
  }
  return out;
}

}  // namespace cohabit::executor
