#pragma once
/// @file CompareTables.hpp
/// The tables of `whirl compare`: `comparison` (every tracked quantity of every combination
/// against the reference) and `combinations` (what each combination cost). The varied keys
/// are repeated columns, one per --vary axis (and an observed order per numeric axis).
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

namespace comparison {
enum Column { Quantity, Axis, Value, Reference, Difference, RelativeDifference, Order, Status, RunTime, Evaluations };
WHIRL_API const TableSpecPtr& spec();
}  // namespace comparison

namespace combinations {
enum Column { Combination, Axis, RunTime, Evaluations, Warnings, Note };
WHIRL_API const TableSpecPtr& spec();
}  // namespace combinations

}  // namespace whirl::tables
