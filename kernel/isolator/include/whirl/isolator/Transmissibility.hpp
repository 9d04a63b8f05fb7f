#pragma once
/// @file Transmissibility.hpp
/// Transmissibility: the complex steady-state response of every output channel to a unit
/// harmonic base acceleration along one axis, over a frequency grid. Acceleration channels
/// give the acceleration transmissibility (G/G), displacement channels the relative
/// displacement per unit base acceleration (SI: m per m/s^2; multiply by g for m/G).
#include <vector>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/SixDofSystem.hpp"

namespace whirl::isolator {

struct FrequencyResponseTable {
  Axis axis = Axis::X;
  std::vector<double> frequency_hz;
  Eigen::MatrixXcd values;  ///< (frequency, channel)
};

/// InputError if a frequency is not positive and finite.
WHIRL_API FrequencyResponseTable transmissibility(const SixDofSystem& system, Axis axis,
                                                  const std::vector<double>& frequency_hz);

/// Largest |value| of each channel over the grid and the frequency where it occurs.
struct WHIRL_API ChannelPeak {
  double magnitude = 0.0;
  double frequency_hz = 0.0;
};
WHIRL_API std::vector<ChannelPeak> peaks(const FrequencyResponseTable& table);

}  // namespace whirl::isolator
