#pragma once
/// @file Orbit.hpp
/// Orbit parameters of one lateral degree of freedom from its whirl components (spec Sec.
/// 8.3): the complex position x + i y = a e^{i nu t} + conj(b) e^{-i nu t}, a = forward and
/// b = backward component.
#include <complex>
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl {

struct Orbit {
  double major = 0.0;        ///< major radius |a| + |b|
  double minor = 0.0;        ///< signed minor radius |a| - |b| (> 0 forward, < 0 backward, 0 line)
  double inclination = 0.0;  ///< angle of the major axis from +x toward +y [rad], in (-pi/2, pi/2]
  double phase = 0.0;        ///< polar angle of the displaced centre at t = 0 [rad]
  double ellipticity = 0.0;  ///< min(|a|,|b|) / max(|a|,|b|): 0 circle, 1 straight line
};

WHIRL_API Orbit orbitFromWhirl(std::complex<double> forward, std::complex<double> backward);

/// The direction of whirl of a mode from the orbits of its deflections (slopes excluded by the
/// caller): of the orbits whose major radius is at least 1e-3 of the largest, "forward" or
/// "backward" if every one whirls that way (|minor| > 1e-6 major), "planar" if every one is a
/// straight line (|minor| <= 1e-6 major), "mixed" otherwise.
WHIRL_API const char* orbitDirection(const std::vector<Orbit>& deflections);

/// Whirl components from Cartesian complex amplitudes x, y (x = a + b, y = -i a + i b).
WHIRL_API void whirlFromCartesian(std::complex<double> x, std::complex<double> y,
                                  std::complex<double>& forward, std::complex<double>& backward);

}  // namespace whirl
