// The budgets of every command that loads, grounds or plans: their defaults, sized to the machine,
// and the exit-3 message that names the one that ran out and the option that raises it.
//
// Data flow: a command reads --max-nodes/--max-seconds/--max-memory (0: not given) into
// command_budget(), which fills in the defaults, and passes the planner::Termination to loading
// and grounding (load_grounded_problem, load_runnable_scenario) and to the search. A load that a
// budget stopped leaves a planner::BudgetStop in its Diagnostics; report_load_failure() prints it
// (exit 3) or the errors (exit 2).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "planner/spec.h"
#include "planner/termination.h"

namespace cohabit::app {

/// The memory the process can count on: the least of the physical RAM, what an address-space
/// limit (ulimit -v) leaves beside what the process has mapped already, and a cgroup's limit.
std::size_t available_memory_bytes();

/// The default memory budget: half of available_memory_bytes(). The planner counts its tables
/// (grounded problem, search registries, node table, stack), not the allocator's slack, the
/// vector doublings in flight nor the rest of the program; half leaves room for them.
std::size_t default_memory_bytes();

/// The budgets of a command's options (0: not given). Memory: --max-memory MiB or
/// default_memory_bytes(); time and nodes: none unless given.
planner::Termination command_budget(std::uint64_t max_nodes, double max_seconds, double max_memory_mib);

/// What is left of `t` for a search once loading and grounding have taken `used_bytes` (the
/// problem's estimate, which stays) and `used_seconds`: one budget for both, as the user gave it.
planner::Termination remaining_budget(const planner::Termination& t, std::size_t used_bytes, double used_seconds);

/// The option that raises the budget `r`: "--max-memory", "--max-seconds", "--max-nodes"; "" else.
const char* raise_option(planner::StopReason r);

/// "the memory budget (1.0 GiB; --max-memory to raise it)": the budget, its size and its option.
std::string budget_text(planner::StopReason r, const planner::Termination& t);

/// Prints why a load or grounding failed and returns the exit code: a budget stop as
/// `COMMAND: budget ran out: the memory budget (...; --max-memory to raise it) while grounding
/// robot action 'move' (file:line:col)` (exit 3), the sorted errors otherwise (exit 2).
int report_load_failure(const std::string& command, planner::Diagnostics& diags);

}  // namespace cohabit::app
