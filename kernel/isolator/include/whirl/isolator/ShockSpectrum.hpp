#pragma once
/// @file ShockSpectrum.hpp
/// Absolute-acceleration shock response spectrum (SRS) by the ramp-invariant recursive
/// filter of D. O. Smallwood, "An Improved Recursive Formula for Calculating Shock Response
/// Spectra", Shock and Vibration Bulletin 51 (1981). For natural frequency w, damping ratio
/// zeta and sample step T, with E = e^{-zeta w T}, K = w_d T, C = E cos K, S = E sin K,
/// S' = S / K:
///     y_k = 2C y_{k-1} - E^2 y_{k-2} + (1 - S') x_k + 2(S' - C) x_{k-1} + (E^2 - S') x_{k-2},
/// which is exact for input that is linear between samples. The record is followed by zeros
/// for one and a half periods of each oscillator, so residual peaks are included.
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl::isolator {

struct SrsResult {
  double damping_ratio = 0.0;
  std::vector<double> frequency_hz;
  std::vector<double> positive;  ///< largest response [input unit]
  std::vector<double> negative;  ///< |smallest response|
  std::vector<double> maximax;   ///< max(positive, negative)
};

/// Geometric grid f_min * 2^(k / points_per_octave) up to f_max (inclusive if it falls on it).
WHIRL_API std::vector<double> srsFrequencies(double f_min, double f_max, int points_per_octave);

/// SRS of the uniformly sampled `accel` (step dt [s]) at the given natural frequencies.
/// InputError for a non-positive step, empty input, non-positive frequencies or a damping
/// ratio outside [0, 1).
WHIRL_API SrsResult shockResponseSpectrum(const std::vector<double>& accel, double dt,
                                          const std::vector<double>& frequency_hz,
                                          double damping_ratio);

}  // namespace whirl::isolator
