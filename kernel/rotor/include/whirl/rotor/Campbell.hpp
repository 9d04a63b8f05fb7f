#pragma once
/// @file Campbell.hpp
/// Campbell diagram: the first N forward and backward undamped whirl frequencies versus
/// speed, each mode followed across speeds by the shape of its station deflections and
/// slopes (modal assurance criterion between consecutive speeds), so that curves that cross
/// keep their identity; and the crossings of the order lines nu = r * Omega, which are
/// computed exactly (as critical speeds on each order line), not read off the grid.
#include <vector>

#include "whirl/rotor/LateralModes.hpp"
#include "whirl/core/ProgressCallback.hpp"

namespace whirl {

struct CampbellRequest {
  std::vector<double> speeds;  ///< [rad/s], ascending
  double nu_min = 0.0, nu_max = 0.0;
  int points = 40;             ///< frequency grid per speed
  GridSpacing spacing = GridSpacing::Geometric;
  int modes = 6;               ///< curves per whirl sense
  std::vector<double> orders = {1.0};
  ProgressCallback progress;   ///< optional: once per speed and order line, per whirl sense
};

struct CampbellCurve {
  Whirl sense = Whirl::Forward;
  int mode = 0;                   ///< 1-based, by frequency at the first speed
  std::vector<double> frequency;  ///< per speed [rad/s]; NaN where the mode left the window
};

struct CampbellCrossing {
  double order = 1.0;
  Whirl sense = Whirl::Forward;
  double spin = 0.0;       ///< [rad/s]
  double frequency = 0.0;  ///< order * spin [rad/s]
};

struct CampbellResult {
  std::vector<double> speeds;
  std::vector<CampbellCurve> curves;
  std::vector<CampbellCrossing> crossings;
  long evaluations = 0;
  std::vector<std::string> warnings;
};

WHIRL_API CampbellResult campbellDiagram(const RotorModel& model, const ElementTransfer& element,
                                         const std::vector<const BearingImpedance*>& bearings,
                                         const EigenStrategy& search, const CampbellRequest& request);

}  // namespace whirl
