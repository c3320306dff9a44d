// The budgets of one ground() call: what grounding has cost so far, read against a Termination.
//
// Data flow: ground() makes one GroundingBudget from the caller's Termination and hands it to
// every phase (planner/grounding_phases.h) and to the Binder. Each unit of work (a parameter
// tuple enumerated, a state-variable slot declared, an instance of a quantifier's body) is one
// step(); every kCheckEvery steps the memory (estimated from what the Problem holds, counted
// where it is allocated: Problem::bytes_estimate()), the clock and the cancel flag are read, and
// a budget that ran out ends grounding by throwing GroundingStopped, which ground() catches.
// Steps are also counted against kMaxGroundingSteps, a limit of the language (an error at the
// place where grounding passes it), so grounding ends even where its memory does not grow
// (instances that are all dropped, quantifiers whose instances are all the same formula).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "planner/problem.h"
#include "planner/spec.h"
#include "planner/termination.h"

namespace cohabit::planner {

/// The most units of work one grounding may take: parameter tuples of every action schema, slots
/// of every state variable and the nodes of every instance of a quantifier's body, together. The shipped
/// problems take a few thousand; ten million take seconds.
inline constexpr std::uint64_t kMaxGroundingSteps = 10'000'000;

/// Thrown by GroundingBudget::step() when a budget ran out; caught by ground(), never outside.
struct GroundingStopped {
  StopReason reason = StopReason::none;
};

/// Thrown when the steps pass kMaxGroundingSteps: grounding ends there. ground() reports it at
/// the current place unless the thrower did (at the exact quantifier).
struct GroundingTooLarge {
  bool reported = false;
};

/// Counts the work and memory of one grounding against a Termination.
class GroundingBudget {
 public:
  /// `problem` is the one being built: its size is the memory grounding holds.
  GroundingBudget(const Termination& termination, const Problem& problem);

  /// One unit of work, or `n`: reads the costly budgets every kCheckEvery units. Throws
  /// GroundingStopped when one ran out, GroundingTooLarge past kMaxGroundingSteps.
  void step(std::uint64_t n = 1);
  /// Whether `n` more steps would pass kMaxGroundingSteps (for an enumeration whose size is known
  /// before it starts: refused at once, not after ten million steps).
  [[nodiscard]] bool would_pass_limit(std::uint64_t n) const { return n > kMaxGroundingSteps - steps_; }
  /// `bytes` held outside the Problem for a while (a quantifier's values); checked at once.
  void hold(std::size_t bytes);
  /// Gives back what hold() took.
  void release(std::size_t bytes) { held_ -= bytes < held_ ? bytes : held_; }
  /// Reads the costly budgets now.
  void check();

  /// What grounding is doing, for the message when it stops ("robot action 'move'") and where.
  void at(std::string what, const SourceLoc& loc) {
    what_ = std::move(what);
    loc_ = loc;
  }
  [[nodiscard]] const std::string& what() const { return what_; }
  [[nodiscard]] const SourceLoc& where() const { return loc_; }
  [[nodiscard]] std::uint64_t steps() const { return steps_; }
  /// The memory counted now: the Problem's estimate and what is held beside it.
  [[nodiscard]] std::size_t bytes() const;
  [[nodiscard]] double seconds() const;

  /// How many steps pass between two readings of the clock and the memory estimate.
  static constexpr std::uint64_t kCheckEvery = 1024;

 private:
  const Termination& termination_;
  const Problem& problem_;
  std::chrono::steady_clock::time_point start_;
  std::uint64_t steps_ = 0;
  std::uint64_t next_check_ = kCheckEvery;
  std::size_t held_ = 0;
  std::string what_;
  SourceLoc loc_;
};

}  // namespace cohabit::planner
