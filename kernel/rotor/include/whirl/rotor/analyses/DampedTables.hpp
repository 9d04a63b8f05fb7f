#pragma once
/// @file DampedTables.hpp
/// The tables of the damped analyses: `damped_modes` and `damped_critical_speeds` (modes,
/// shapes as orbits, the seed_newton iteration record, the cross-check against the other
/// strategy) and `unbalance_response` and `asynchronous_response` (response orbits, bearing
/// forces, peaks, damped resonances near the peaks, response along the rotor).
#include "whirl/analysis/Results.hpp"

namespace whirl::tables {

/// damped_modes / damped_critical_speeds: one row per damped mode. Every strategy reports the
/// eigenvalue s (the seed: its equivalent s = nu_a (-zeta + i sqrt(1 - zeta^2))):
/// - AbsS "|s| / 2pi" [Hz]: the undamped-equivalent natural frequency (the seed's nu_a, the
///   state space's |s|: the quantity the two strategies compare, docs/damped.md);
/// - ImS "Im s / 2pi" [Hz]: the damped natural frequency (API 684, ROSS, FE codes);
/// - ReS "Re s" [1/s]: the decay rate (negative: the mode decays);
/// - Zeta = -Re s / |s|, LogDecrement = 2 pi zeta / sqrt(1 - zeta^2);
/// - SeedNu "seed nu_a" [Hz], SystemDamping "seed c_a", DCheck: the seed's own quantities,
///   blank (NaN) for a strategy that has no system damping c_a (state_space).
/// Speed: the spin speed (damped_critical_speeds: the mode's own critical speed). Whirl: the
/// problem solved (forward, backward: isotropic bearings; coupled: anisotropic); Orbit: the
/// mode's direction of whirl from its orbits at the action stations (orbitDirection).
namespace damped_modes {
enum Column {
  Strategy, Speed, Window, Whirl, Orbit, AbsS, ImS, ReS, Zeta, LogDecrement, Stability, SeedNu, SystemDamping, DCheck,
  ErrorEstimate
};
WHIRL_API const TableSpecPtr& spec();          ///< damped_modes
WHIRL_API const TableSpecPtr& criticalSpec();  ///< damped_critical_speeds
}  // namespace damped_modes

/// <analysis>_shapes: the damped mode shapes as orbits at the action DOFs; each mode is named
/// by its |s| / 2pi [Hz] (AbsS, as in the mode table) and speed.
namespace damped_shapes {
enum Column { AbsS, Speed, Station, Dof, Major, Minor, Inclination, Phase, Ellipticity };
WHIRL_API const TableSpecPtr& spec();          ///< damped_modes_shapes
WHIRL_API const TableSpecPtr& criticalSpec();  ///< damped_critical_speeds_shapes
}  // namespace damped_shapes

/// <analysis>_iterations: the seed_newton iteration record (iteration_record = true).
namespace damped_iterations {
enum Column { Speed, Window, Root, Iteration, Frequency, SystemDamping, Residue, ModalMass, Zeta, DCheck, Event };
WHIRL_API const TableSpecPtr& spec();
WHIRL_API const TableSpecPtr& criticalSpec();
}  // namespace damped_iterations

/// <analysis>_cross_check: each mode of strategy a next to its partner of strategy b, paired by
/// mode shape (MAC) and eigenvalue within the same speed, window and whirl (the pairing rule:
/// DampedModeAnalyses.cpp, docs/damped.md); a mode without a partner has the other side blank.
/// damped_modes: the speed is a key (Speed); damped_critical_speeds: each strategy's critical
/// speed first (critical::SpeedA, SpeedB), then the same columns. AbsS*: |s| / 2pi (the
/// seed's is its nu_a), ImS*: Im s / 2pi; RelativeDifference: nu_b / nu_a - 1 of the
/// strategies' frequencies nu (seed: nu_a, state space: |s|); Mac: |u^H v|^2 / (|u|^2 |v|^2)
/// of the two mode shapes.
namespace damped_cross_check {
enum Column { Speed, Window, Whirl, AbsSA, AbsSB, RelativeDifference, ImSA, ImSB, ZetaA, ZetaB, Mac };
namespace critical {  ///< the columns of criticalSpec()
enum Column { SpeedA, SpeedB, Window, Whirl, AbsSA, AbsSB, RelativeDifference, ImSA, ImSB, ZetaA, ZetaB, Mac };
}  // namespace critical
WHIRL_API const TableSpecPtr& spec();          ///< damped_modes_cross_check
WHIRL_API const TableSpecPtr& criticalSpec();  ///< damped_critical_speeds_cross_check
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
