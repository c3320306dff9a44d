// Tests of the typed ids (planner/id.h): one kind is not accepted where another is expected, no
// integer turns into an id implicitly, and ids stay 4 bytes, ordered, hashable and printable as
// integers. Most of it is checked by the compiler.
#include "planner/id.h"

#include <gtest/gtest.h>

#include <concepts>
#include <cstdint>
#include <map>
#include <type_traits>
#include <unordered_set>

#include "planner/space.h"

namespace cohabit::planner {
namespace {

// No kind converts to another, implicitly or explicitly.
static_assert(!std::is_convertible_v<BeliefId, SituationId>);
static_assert(!std::is_convertible_v<SituationId, BeliefId>);
static_assert(!std::is_convertible_v<StateId, SituationId>);
static_assert(!std::is_convertible_v<ObservationId, BeliefId>);
static_assert(!std::is_constructible_v<BeliefId, SituationId>);
static_assert(!std::is_constructible_v<StateId, ObservationId>);
// Integers make ids only when asked to, and ids are not integers.
static_assert(!std::is_convertible_v<std::int32_t, BeliefId>);
static_assert(std::is_constructible_v<BeliefId, std::int32_t>);
static_assert(!std::is_convertible_v<BeliefId, std::int32_t>);
// Ids of different kinds do not compare.
static_assert(!std::equality_comparable_with<BeliefId, SituationId>);
static_assert(!std::equality_comparable_with<BeliefId, std::int32_t>);
static_assert(std::totally_ordered<StateId>);
// The Space's interface takes exactly its kind.
template <class B>
concept StopValueTakes = requires(Space& s, B b) { s.stop_value(b); };
static_assert(StopValueTakes<BeliefId>);
static_assert(!StopValueTakes<SituationId>);
static_assert(!StopValueTakes<std::int32_t>);
template <class S>
concept SituationTakes = requires(const Space& space, S s) { space.situation(s); };
static_assert(SituationTakes<SituationId>);
static_assert(!SituationTakes<BeliefId>);
static_assert(!SituationTakes<StateId>);
// As compact as the integers they replace, and as cheap to copy.
static_assert(sizeof(BeliefId) == 4 && sizeof(SituationId) == 4 && sizeof(StateId) == 4 && sizeof(ObservationId) == 4);
static_assert(std::is_trivially_copyable_v<BeliefId>);

TEST(Id, ValueIndexAndNone) {
  constexpr BeliefId b{7};
  static_assert(b.value() == 7 && b.index() == 7u && b.valid());
  EXPECT_FALSE(BeliefId::none().valid());
  EXPECT_EQ(BeliefId{}, BeliefId::none());
  EXPECT_EQ(BeliefId::none().value(), -1);
}

TEST(Id, OrderedAndHashable) {
  EXPECT_LT(StateId{1}, StateId{2});
  std::map<SituationId, int> ordered{{SituationId{3}, 0}, {SituationId{1}, 1}};
  EXPECT_EQ(ordered.begin()->first, SituationId{1});
  std::unordered_set<ObservationId> seen{ObservationId{4}, ObservationId{4}, ObservationId{5}};
  EXPECT_EQ(seen.size(), 2u);
}

}  // namespace
}  // namespace cohabit::planner
