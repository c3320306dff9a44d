// Small integer types shared by the whole planner, and the limits that keep their arithmetic exact.
#pragma once

#include <cstdint>
#include <limits>

namespace cohabit::planner {

/// Planner time, in minutes. Integer, never wall-clock.
using Time = std::int32_t;
/// The value of a state variable: an object id, 0/1 for booleans, or an integer.
using Value = std::int32_t;
/// Index of a grounded state variable in a state vector.
using SlotId = std::int32_t;
/// Index of an object in Problem::objects.
using ObjectId = std::int32_t;
/// Index of a type in Problem::types.
using TypeId = std::int32_t;
/// Id of an interned term or formula in a FormulaPool.
using TermId = std::int32_t;
using FormulaId = std::int32_t;

/// The largest integer literal a formula may write, and the largest magnitude of an `int LO..HI`
/// bound: any two such numbers add up to a Value without overflow.
inline constexpr std::int64_t kMaxInteger = 1'000'000'000;
/// The largest horizon, robot-time, human-time and action duration, in minutes. With every clock
/// and duration at most this, a robot action ends before 2 * kMaxMinutes, which a Time holds.
inline constexpr std::int64_t kMaxMinutes = 1'000'000'000;
/// The range `time` is taken to have when the grounder checks arithmetic for overflow: states are
/// looked at no later than the end of an action started before the horizon, and a replanning
/// monitor may date the human's current activity back by at most one duration.
inline constexpr std::int64_t kMinTimeValue = -kMaxMinutes;
inline constexpr std::int64_t kMaxTimeValue = 2 * kMaxMinutes;
/// What every term must provably stay within (the grounder refuses arithmetic that could leave it).
inline constexpr std::int64_t kMinValue = std::numeric_limits<Value>::min();
inline constexpr std::int64_t kMaxValue = std::numeric_limits<Value>::max();

}  // namespace cohabit::planner
