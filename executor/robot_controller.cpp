#include "executor/robot_controller.h"

#include <array>

namespace cohabit::executor {

namespace {
constexpr std::array<std::pair<ControllerKind, std::string_view>, 6> kNames{{
    {ControllerKind::human_aware, "human-aware"},
    {ControllerKind::no_monitor, "no-monitor"},
    {ControllerKind::conformant, "conformant"},
    {ControllerKind::human_unaware, "human-unaware"},
    {ControllerKind::reactive, "reactive"},
    {ControllerKind::oracle, "oracle"},
}};
}  // namespace

std::string_view to_string(RunOutcome outcome) noexcept {
  switch (outcome) {
    case RunOutcome::running: return "running";
    case RunOutcome::success: return "success";
    case RunOutcome::failure: return "failure";
    case RunOutcome::unexpected_observation: return "unexpected-observation";
    case RunOutcome::command_failed: return "command-failed";
    case RunOutcome::retreated: return "retreated";
  }
  return "?";
}

std::string_view to_string(ControllerKind kind) noexcept {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "?";
}

std::optional<ControllerKind> controller_from_string(std::string_view name) noexcept {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

const std::vector<ControllerKind>& all_controllers() {
  static const std::vector<ControllerKind> kAll = [] {
    std::vector<ControllerKind> v;
    for (const auto& entry : kNames) v.push_back(entry.first);
    return v;
  }();
  return kAll;
}

}  // namespace cohabit::executor
