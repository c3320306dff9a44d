// Typed ids: one integer type per kind of interned object, so that a belief id cannot be handed
// where a situation, state or observation-sequence id is expected (Fast Downward's StateID,
// Box2D's typed ids).
//
// Data flow: the Space's registries hand out ids as they intern rows (Id{row}); the search, the
// policy and the executor carry them around and give them back to the Space, which turns them
// into vector indices with index(). Raw integers come back out (value()) only where an id is
// stored inside an interned row or written out as text.
#pragma once

#include <compare>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace cohabit::planner {

/// An id of the kind `Tag`: 4 bytes, explicit to make, compared only with its own kind.
template <class Tag>
class Id {
 public:
  using Raw = std::int32_t;

  /// The invalid id (none()).
  constexpr Id() = default;
  /// Explicit, from any integer, so that no arithmetic turns into an id by accident.
  template <std::integral I>
  constexpr explicit Id(I raw) : raw_(static_cast<Raw>(raw)) {}

  /// The id that names nothing (where the code used -1).
  static constexpr Id none() { return Id(); }

  /// The integer, for rows and text.
  [[nodiscard]] constexpr Raw value() const { return raw_; }
  /// The integer as a vector index.
  [[nodiscard]] constexpr std::size_t index() const { return static_cast<std::size_t>(raw_); }
  /// Whether the id names something.
  [[nodiscard]] constexpr bool valid() const { return raw_ >= 0; }

  friend constexpr bool operator==(Id, Id) = default;
  friend constexpr auto operator<=>(Id, Id) = default;

 private:
  Raw raw_ = -1;
};

/// A state: the values of every state variable (Space's state registry).
using StateId = Id<struct StateTag>;
/// A situation: <state, rt, ht, remaining agenda, constraint and control obligations>.
using SituationId = Id<struct SituationTag>;
/// A belief situation: a probability distribution over situations.
using BeliefId = Id<struct BeliefTag>;
/// An observation sequence: what the robot sees during one robot action.
using ObservationId = Id<struct ObservationTag>;

static_assert(sizeof(BeliefId) == 4, "ids stay as compact as the int32_t they replace");

}  // namespace cohabit::planner

template <class Tag>
struct std::hash<cohabit::planner::Id<Tag>> {
  std::size_t operator()(cohabit::planner::Id<Tag> id) const noexcept { return std::hash<std::int32_t>{}(id.value()); }
};
