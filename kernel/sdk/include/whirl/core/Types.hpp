#pragma once
/// @file Types.hpp
/// Fixed-size Eigen aliases used throughout Whirl, and the whirl-point descriptor.
/// All quantities inside the kernel are SI (m, kg, s, N, rad); see Units.hpp.
#include <Eigen/Core>
#include <complex>

namespace whirl {

using Complex = std::complex<double>;
using Matrix2d = Eigen::Matrix2d;
using Matrix4d = Eigen::Matrix4d;
using Vector2d = Eigen::Vector2d;
using Vector4d = Eigen::Vector4d;
using Matrix2cd = Eigen::Matrix2cd;
using Matrix4cd = Eigen::Matrix4cd;

/// Whirl sense of a lateral solution: forward = co-rotational (+1), backward = counter-rotational (-1).
enum class Whirl : int { Forward = 1, Backward = -1 };

inline int sign(Whirl w) { return static_cast<int>(w); }
inline const char* name(Whirl w) { return w == Whirl::Forward ? "forward" : "backward"; }

/// One point of the speed-frequency plane at which a rotor is evaluated.
struct WhirlPoint {
  double spin = 0.0;             ///< spin speed Omega [rad/s]
  double nu = 0.0;               ///< vibration (excitation) circular frequency nu [rad/s]
  Whirl sense = Whirl::Forward;  ///< whirl sense of the lateral solution
};

}  // namespace whirl
