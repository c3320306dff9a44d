#include "planner/grounding_budget.h"

namespace cohabit::planner {

GroundingBudget::GroundingBudget(const Termination& termination, const Problem& problem)
    : termination_(termination), problem_(problem), start_(std::chrono::steady_clock::now()) {}

void GroundingBudget::step(std::uint64_t n) {
  if (would_pass_limit(n)) throw GroundingTooLarge{};
  steps_ += n;
  if (steps_ >= next_check_) {
    next_check_ = steps_ + kCheckEvery;
    check();
  }
}

void GroundingBudget::hold(std::size_t bytes) {
  held_ += bytes;
  check();
}

void GroundingBudget::check() {
  if (const StopReason why = termination_.costly_reached(bytes(), seconds()); why != StopReason::none)
    throw GroundingStopped{why};
}

std::size_t GroundingBudget::bytes() const { return problem_.bytes_estimate() + held_; }

double GroundingBudget::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace cohabit::planner
