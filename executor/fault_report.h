// What the injected faults of an episode did, and how the robot coped, read off the run's log.
//
// The controller is never told of a fault (a real robot is not): it meets its consequences, a
// drive that stops or finds no route, a sensor that falls silent, a human who is not where the
// plan has her. This report puts the two side by side for the summary: per fault, when it was
// in force, and what the robot did meanwhile (failed commands and why, retries, holds, replans,
// the human found elsewhere), counted from fault-start to fault-end (to the run's end when it
// never ended).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sim/home_sim.h"

namespace cohabit::executor {

/// One injected fault and the robot's answer to it.
struct FaultOutcome {
  std::string kind;         ///< "block-door", ...
  std::string target;       ///< the door, sensor or activity ("" for the wheels)
  std::string description;  ///< sim::describe() of the definition
  std::optional<double> start_minute;  ///< when it took effect (none: it never did)
  std::optional<double> end_minute;    ///< when it was over (none: not within the run)
  std::size_t failed_commands = 0;     ///< controller-command-failed while it was in force
  std::string failed_why;              ///< the reasons, distinct, in order ("no route; blocked")
  std::size_t retries = 0;             ///< drives retried
  std::size_t holds = 0;               ///< guarded moves held
  std::size_t replans = 0;             ///< plans adopted
  std::size_t elsewhere = 0;           ///< decisions that found the human where the plan had her not
  std::size_t unexpected = 0;          ///< observations the policy had no branch for
};

/// Every fault of `home`'s run, in definition order.
[[nodiscard]] std::vector<FaultOutcome> fault_outcomes(const sim::HomeSim& home);

/// One line for a person: "block-door kitchen-door at minute 20 for 15 min: in force 20:00-35:00;
/// 2 commands failed (no route), 1 retry, 3 replans".
[[nodiscard]] std::string fault_line(const FaultOutcome& fault);

}  // namespace cohabit::executor
