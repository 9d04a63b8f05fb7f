#pragma once
/// @file ModalTables.hpp
/// The tables of the undamped lateral analyses `natural_frequencies`, `critical_speeds` and
/// `static_loads` (their declarations: figures and the seed report layout read them).
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

/// natural_frequencies: one row per mode, speed and whirl sense.
namespace natural_frequencies {
enum Column { Speed, Whirl, Mode, Frequency, FrequencyRpm, ErrorEstimate };
WHIRL_API const TableSpecPtr& spec();
}  // namespace natural_frequencies

/// critical_speeds: one row per critical speed of the order line.
namespace critical_speeds {
enum Column { Order, Mode, Speed, Frequency, ErrorEstimate };
WHIRL_API const TableSpecPtr& spec();
}  // namespace critical_speeds

/// mode_shapes (natural_frequencies) and critical_speed_shapes (critical_speeds): the shape
/// of every mode at every station.
namespace mode_shapes {
enum Column { Analysis, Speed, Whirl, Mode, Frequency, Station, Z, Deflection, Slope };
WHIRL_API const TableSpecPtr& spec();          ///< mode_shapes
WHIRL_API const TableSpecPtr& criticalSpec();  ///< critical_speed_shapes
}  // namespace mode_shapes

/// coupled_mode_orbits (natural_frequencies) and coupled_critical_orbits (critical_speeds):
/// the orbit of every station's deflection and slope for modes coupled by anisotropic supports.
namespace coupled_orbits {
enum Column { Analysis, Speed, Mode, Frequency, Whirl, Station, Z, Dof, Major, Minor, Inclination, Phase, Ellipticity };
WHIRL_API const TableSpecPtr& spec();          ///< coupled_mode_orbits
WHIRL_API const TableSpecPtr& criticalSpec();  ///< coupled_critical_orbits
}  // namespace coupled_orbits

/// static_loads: the static load and moment on every bearing.
namespace static_loads {
enum Column { Bearing, Station, LoadX, LoadY, MomentX, MomentY, DeflectionX, DeflectionY };
WHIRL_API const TableSpecPtr& spec();
}  // namespace static_loads

}  // namespace whirl::tables
