#pragma once
/// @file CampbellTables.hpp
/// The tables of `campbell`: the whirl frequencies of the tracked modes against speed (one
/// column per curve, named F1, F2, ... and B1, B2, ...) and the order-line crossings.
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

namespace campbell {
enum Column { Speed, Curve };  ///< Curve: repeated, one column per curve
WHIRL_API const TableSpecPtr& spec();
}  // namespace campbell

namespace campbell_crossings {
enum Column { Order, Whirl, Speed, Frequency };
WHIRL_API const TableSpecPtr& spec();
}  // namespace campbell_crossings

}  // namespace whirl::tables
