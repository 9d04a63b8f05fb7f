#pragma once
/// @file SineResponse.hpp
/// Steady-state response to a sinusoidal base acceleration A sin(omega t) along one axis:
/// every channel oscillates with amplitude A |H_c(i omega)| and phase arg H_c(i omega).
#include <Eigen/Core>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/SixDofSystem.hpp"

namespace whirl::isolator {

struct SineResult {
  Axis axis = Axis::X;
  double amplitude = 0.0;     ///< base acceleration amplitude [m/s^2]
  double frequency_hz = 0.0;
  Eigen::VectorXd response;   ///< amplitude per channel (SI)
  Eigen::VectorXd phase_deg;  ///< phase per channel relative to the base acceleration [deg]
};

/// InputError for a non-positive frequency; NumericalError if an undamped mode sits exactly
/// at the excitation frequency (infinite response).
WHIRL_API SineResult sineResponse(const SixDofSystem& system, Axis axis, double amplitude,
                                  double frequency_hz);

}  // namespace whirl::isolator
