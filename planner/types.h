// Small integer types shared by the whole planner.
#pragma once

#include <cstdint>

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

}  // namespace cohabit::planner
