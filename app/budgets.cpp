#include "app/budgets.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "app/cli_numbers.h"
#include "app/exit_codes.h"

namespace cohabit::app {
namespace {

/// The process's mapped address space now (VmSize), in bytes; 0 when unknown.
std::size_t mapped_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmSize:", 0) != 0) continue;
    std::istringstream in(line.substr(7));
    std::size_t kib = 0;
    in >> kib;
    return kib * 1024;
  }
  return 0;
}

/// cgroup v2's memory.max for this process, or the largest size_t when there is none.
std::size_t cgroup_limit_bytes() {
  std::ifstream f("/sys/fs/cgroup/memory.max");
  std::string text;
  if (!(f >> text) || text == "max") return std::numeric_limits<std::size_t>::max();
  try {
    return static_cast<std::size_t>(std::stoull(text));
  } catch (const std::exception&) {
    return std::numeric_limits<std::size_t>::max();
  }
}

/// `text` ("the memory budget (1.0 GiB)") with the option that raises it inside its brackets.
std::string with_option(std::string text, planner::StopReason r) {
  const std::string option = raise_option(r);
  if (!option.empty() && text.size() > 1 && text.back() == ')') text.insert(text.size() - 1, "; " + option + " to raise it");
  return text;
}

}  // namespace

std::size_t available_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  std::size_t bytes = pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page)
                                            : std::size_t{4} << 30;
  bytes = std::min(bytes, cgroup_limit_bytes());
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    // Under ulimit -v the libraries and thread stacks already mapped count against the limit.
    const std::size_t limit = static_cast<std::size_t>(as.rlim_cur);
    const std::size_t mapped = mapped_bytes();
    bytes = std::min(bytes, limit > mapped ? limit - mapped : 0);
  }
  return std::max<std::size_t>(bytes, std::size_t{64} << 20);
}

std::size_t default_memory_bytes() { return available_memory_bytes() / 2; }

planner::Termination command_budget(std::uint64_t max_nodes, double max_seconds, double max_memory_mib) {
  planner::Termination t;
  if (max_nodes > 0) t.max_nodes = max_nodes;
  if (max_seconds > 0) t.max_seconds = max_seconds;
  t.max_bytes = max_memory_mib > 0 ? mib_to_bytes(max_memory_mib) : default_memory_bytes();
  return t;
}

planner::Termination remaining_budget(const planner::Termination& t, std::size_t used_bytes, double used_seconds) {
  planner::Termination left = t;
  // At least a byte and a tick left, so that a search over a budget spent stops at once.
  left.max_bytes = t.max_bytes > used_bytes ? t.max_bytes - used_bytes : 1;
  left.max_seconds = t.max_seconds > used_seconds ? t.max_seconds - used_seconds : 1e-9;
  return left;
}

const char* raise_option(planner::StopReason r) {
  switch (r) {
    case planner::StopReason::nodes: return "--max-nodes";
    case planner::StopReason::bytes: return "--max-memory";
    case planner::StopReason::seconds: return "--max-seconds";
    case planner::StopReason::none:
    case planner::StopReason::cancelled: return "";
  }
  return "";
}

std::string budget_text(planner::StopReason r, const planner::Termination& t) {
  return with_option(planner::describe(r, t), r);
}

int report_load_failure(const std::string& command, planner::Diagnostics& diags) {
  if (const auto& stop = diags.budget_stop()) {
    std::string at;
    if (!stop->loc.file.empty()) {
      at = " (" + stop->loc.file;
      if (stop->loc.line > 0) at += ":" + std::to_string(stop->loc.line) + ":" + std::to_string(stop->loc.col);
      at += ")";
    }
    std::cerr << command << ": budget ran out: " << with_option(stop->budget, stop->reason)
              << (stop->what.empty() ? "" : " while " + stop->what) << at << '\n';
    return kExitBudgetExhausted;
  }
  diags.sort();
  const std::string text = diags.format();
  std::cerr << text;
  if (!text.empty() && text.back() != '\n') std::cerr << '\n';
  return kExitBadInput;
}

}  // namespace cohabit::app
