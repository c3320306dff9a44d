// Exit codes of the `cohabit` program, in bands shared by every subcommand.
//
// Scripts and tests rely on these: 0 when the command did its job, 1 for a bug in cohabit itself
// (an exception reached main), 2 when the input was wrong (bad flags, unreadable or invalid problem
// file; the errors are on stderr), 3 when a budget (memory, time, nodes) ran out while grounding
// or searching (app/budgets.h names it and the option that raises it), 4 when the
// command could not write its output (a full disk, a folder without write permission: the
// environment's fault, not the input's), 5 when `cohabit test` ran every check and one or more
// expectations of a scenario failed (the FAIL lines name the figure; a worse robot, not bad input).
#pragma once

namespace cohabit::app {

/// The command did its job.
inline constexpr int kExitDone = 0;
/// An internal error: an exception reached main (`cohabit: internal error: ...` on stderr).
inline constexpr int kExitInternalError = 1;
/// Bad input: bad command line, or a problem file with errors (listed on stderr).
inline constexpr int kExitBadInput = 2;
/// A budget (memory, time, nodes) ran out before the command finished, or memory itself did.
inline constexpr int kExitBudgetExhausted = 3;
/// The output could not be written (`PATH: error: cannot write ...` on stderr).
inline constexpr int kExitOutputError = 4;
/// `cohabit test`: an expectation failed (`FAIL ...` lines on stdout name the figure and bound).
inline constexpr int kExitExpectationFailed = 5;

}  // namespace cohabit::app
