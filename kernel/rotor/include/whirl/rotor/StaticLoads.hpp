#pragma once
/// @file StaticLoads.hpp
/// Static bearing load distribution (spec Sec. 11): the rotor as an exact static Euler beam
/// (independent of the dynamic element model) under its own distributed weight and the
/// weights of its rigid bodies (with their CG offsets), gravity along +x, on the bearings'
/// static springs (lineal and angular, offset by their misalignments) and its constraints.
/// Solved by the stiffness method, so statically indeterminate rotors (three or more
/// bearings) are handled like determinate ones.
#include <string>
#include <vector>

#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/rotor/RotorModel.hpp"

namespace whirl {

struct StaticBearingLoad {
  std::string name;
  int station = 0;
  double load_x = 0.0, load_y = 0.0;      ///< force of the rotor on the bearing [N] (+x = along gravity)
  double moment_x = 0.0, moment_y = 0.0;  ///< plane moment of the rotor on the bearing [N*m]
  double deflection_x = 0.0, deflection_y = 0.0;  ///< rotor deflection at the bearing [m]
};

struct StaticLoadResult {
  std::vector<StaticBearingLoad> bearings;
  std::vector<double> deflection_x, slope_x;  ///< per station
  std::vector<double> deflection_y, slope_y;
  double weight = 0.0;  ///< rotor weight [N]
  double cg = 0.0;      ///< axial CG position [m]
};

/// @param bearings one implementation per model bearing; each model bearing's `statics` gives the
///        static stiffness and misalignment (unset stiffness: Kxx and K_angular xx at rest;
///        a bearing is evaluated only then, and may be null when its static data give both).
WHIRL_API StaticLoadResult staticLoads(const RotorModel& model, const std::vector<const BearingImpedance*>& bearings);

}  // namespace whirl
