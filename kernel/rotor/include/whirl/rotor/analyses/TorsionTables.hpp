#pragma once
/// @file TorsionTables.hpp
/// The tables of the torsional analyses `torsional_frequencies`, `holzer_listing` and
/// `torsional_response`.
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

namespace torsional_frequencies {
enum Column { Mode, Frequency, FrequencyRpm, ErrorEstimate };
WHIRL_API const TableSpecPtr& spec();
}  // namespace torsional_frequencies

namespace torsional_mode_shapes {
enum Column { Mode, Frequency, Station, Z, Twist };
WHIRL_API const TableSpecPtr& spec();
}  // namespace torsional_mode_shapes

namespace holzer_listing {
enum Column { Frequency, EndTorque, SignChange };
WHIRL_API const TableSpecPtr& spec();
}  // namespace holzer_listing

namespace torsional_mobility {
enum Column { Frequency, LoadStation, Station, TwistPerTorque };
WHIRL_API const TableSpecPtr& spec();
}  // namespace torsional_mobility

namespace torsional_response {
enum Column { Frequency, LoadStation, Station, Z, TwistPerTorque };
WHIRL_API const TableSpecPtr& spec();
}  // namespace torsional_response

}  // namespace whirl::tables
