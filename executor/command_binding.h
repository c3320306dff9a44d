// How a grounded planner robot action becomes a simulated robot command.
//
// A grounded action is named `schema(arg1,arg2,...)` (planner/grounding.h). Its schema name
// decides the command and one of its arguments the command's argument:
//
//   robot-move*(X)                       go_to(X); the dock object becomes the sim's "dock"
//   robot-clean*(R)                      clean(R)
//   robot-wait*, robot-stay, robot-sleep wait (the executor pads every command with a wait to
//                                        the planner's nominal duration anyway)
//   robot-get-drink                      get_drink()
//   robot-deliver                        deliver()
//
// An override table {schema name -> command kind, parameter index} takes precedence over these
// rules. bind_all() binds every robot action of a problem up front, so an action the executor
// cannot perform is reported before anything runs (BindError names it).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "planner/problem.h"

namespace cohabit::executor {

/// The robot commands of sim/robot.h an action can become.
enum class CommandKind { go_to, clean, wait, get_drink, deliver };

/// "go_to", "clean", ...
[[nodiscard]] std::string_view to_string(CommandKind kind) noexcept;

/// One entry of the override table: the command and which parameter is its argument.
struct CommandRule {
  CommandKind kind = CommandKind::wait;
  int parameter = 0;  ///< index of the action's argument used (go_to, clean); ignored otherwise
};

/// Schema name (`robot-vacuum`) -> rule.
using BindingTable = std::map<std::string, CommandRule, std::less<>>;

/// A robot action bound to a command.
struct RobotCommand {
  std::int32_t action = -1;  ///< index into Problem::robot_actions
  std::string action_name;   ///< `robot-clean(r1)`
  CommandKind kind = CommandKind::wait;
  std::string argument;      ///< place or room (go_to, clean); "" otherwise
  planner::Time nominal = 0; ///< the planner's duration, minutes
};

/// An action that cannot be bound.
class BindError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Splits `robot-move(r1,r2)` into the schema name and its arguments.
struct ActionName {
  std::string schema;
  std::vector<std::string> args;
};
[[nodiscard]] ActionName parse_action_name(std::string_view name);

/// Binds grounded robot actions to robot commands.
class CommandBinding {
 public:
  /// The default rules, with `overrides` taking precedence; `dock_object` is the planner object
  /// that go_to turns into the sim's "dock".
  explicit CommandBinding(BindingTable overrides, std::string dock_object = "dock");
  /// The default rules only.
  CommandBinding() = default;

  /// The command for robot action `action` of `problem`; throws BindError naming the action.
  [[nodiscard]] RobotCommand bind(const planner::Problem& problem, std::int32_t action) const;

  /// bind() for every robot action, indexed like Problem::robot_actions.
  [[nodiscard]] std::vector<RobotCommand> bind_all(const planner::Problem& problem) const;

 private:
  BindingTable overrides_;
  std::string dock_object_ = "dock";
};

}  // namespace cohabit::executor
