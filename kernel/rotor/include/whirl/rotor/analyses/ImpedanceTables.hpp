#pragma once
/// @file ImpedanceTables.hpp
/// The tables of the impedance-method analyses `resonances` (asynchronous undamped resonances
/// of the Level-II rotor and their orbits) and `level1_listing` (the Level-I end determinants).
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

namespace resonances {
enum Column { Speed, Whirl, Mode, Frequency, ErrorEstimate };
WHIRL_API const TableSpecPtr& spec();
}  // namespace resonances

namespace resonance_orbits {
enum Column { Speed, Mode, Frequency, Station, Dof, Major, Minor, Inclination, Phase, Ellipticity };
WHIRL_API const TableSpecPtr& spec();
}  // namespace resonance_orbits

namespace level1_listing {
enum Column { Speed, Frequency, DPlusSign, DPlusLog, DMinusSign, DMinusLog, Note };
WHIRL_API const TableSpecPtr& spec();
}  // namespace level1_listing

}  // namespace whirl::tables
