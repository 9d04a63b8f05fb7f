#pragma once
/// @file DampedTables.hpp
/// The tables of the damped analyses: `damped_modes` and `damped_critical_speeds` (modes,
/// shapes as orbits, the seed_newton iteration record, the cross-check against the other
/// strategy) and `unbalance_response` and `asynchronous_response` (response orbits, bearing
/// forces, peaks, damped resonances near the peaks, response along the rotor).
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

/// damped_modes / damped_critical_speeds: one row per damped mode.
namespace damped_modes {
enum Column { Strategy, Speed, Window, Whirl, Frequency, Zeta, LogDecrement, Stability, SystemDamping, DCheck, ErrorEstimate };
WHIRL_API const TableSpecPtr& spec();          ///< damped_modes
WHIRL_API const TableSpecPtr& criticalSpec();  ///< damped_critical_speeds
}  // namespace damped_modes

/// <analysis>_shapes: the damped mode shapes as orbits at the action DOFs.
namespace damped_shapes {
enum Column { Frequency, Speed, Station, Dof, Major, Minor, Inclination, Phase, Ellipticity };
WHIRL_API const TableSpecPtr& spec();          ///< damped_modes_shapes
WHIRL_API const TableSpecPtr& criticalSpec();  ///< damped_critical_speeds_shapes
}  // namespace damped_shapes

/// <analysis>_iterations: the seed_newton iteration record (iteration_record = true).
namespace damped_iterations {
enum Column { Speed, Window, Root, Iteration, Frequency, SystemDamping, Residue, ModalMass, Zeta, DCheck, Event };
WHIRL_API const TableSpecPtr& spec();
WHIRL_API const TableSpecPtr& criticalSpec();
}  // namespace damped_iterations

/// <analysis>_cross_check: each mode against the nearest one of the other strategy.
namespace damped_cross_check {
enum Column { Speed, FrequencyA, FrequencyB, RelativeDifference, ZetaA, ZetaB };
WHIRL_API const TableSpecPtr& spec();
WHIRL_API const TableSpecPtr& criticalSpec();
}  // namespace damped_cross_check

/// The tables of a response sweep (unbalance_response, asynchronous_response).
struct ResponseSpecs {
  TableSpecPtr orbits;          ///< <analysis>: response orbits at the action stations
  TableSpecPtr bearing_forces;  ///< <analysis>_bearing_forces
  TableSpecPtr peaks;           ///< <analysis>_peaks
  TableSpecPtr resonances;      ///< <analysis>_resonances
  TableSpecPtr along;           ///< <analysis>_along_rotor
};
namespace response {
enum OrbitColumn { Speed, Frequency, Station, Major, Minor, Inclination, Phase, Ellipticity };
enum ForceColumn { ForceSpeed, ForceFrequency, Bearing, Fx, Fy, ForceMajor };
enum PeakColumn { PeakStation, PeakSpeed, PeakFrequency, PeakAmplitude };
enum ResonanceColumn { ResonanceStation, ResonanceSpeed, ResonanceFrequency, ResonanceZeta, ResonanceAmplitude };
enum AlongColumn { At, AlongSpeed, AlongFrequency, AlongStation, AlongZ, AlongMajor, AlongMinor, AlongPhase };
WHIRL_API const ResponseSpecs& unbalance();
WHIRL_API const ResponseSpecs& asynchronous();
}  // namespace response

}  // namespace whirl::tables
