#pragma once
/// @file Units.hpp
/// Unit systems. Internally Whirl is SI (m, kg, s, N, Pa, rad). A model file declares
/// `us` or `si`; every input value is converted on reading and every printed value is
/// converted back and labelled.
///
/// The `us` system follows the seed report: in, lbf, weight in lb, weight density lb/in^3,
/// weight-based inertia lb*in^2, psi, rpm. Weight-based inputs divide by the model's
/// gravity constant g (default standard gravity 386.088 in/s^2; the report used 386.4).
#include <cmath>
#include <string>

#include "whirl/core/Export.hpp"

namespace whirl {

enum class UnitSystem { US, SI };

/// Physical quantity kinds that carry a unit.
enum class Quantity {
  Dimensionless,
  Length,            ///< in | m
  Force,             ///< lbf | N
  Moment,            ///< lbf*in | N*m
  Modulus,           ///< psi | Pa
  Density,           ///< lb/in^3 (weight) | kg/m^3
  Mass,              ///< lb (weight) | kg
  Inertia,           ///< lb*in^2 (weight) | kg*m^2
  Stiffness,         ///< lbf/in | N/m
  AngularStiffness,  ///< lbf*in/rad | N*m/rad
  Damping,           ///< lbf*s/in | N*s/m
  AngularDamping,    ///< lbf*in*s/rad | N*m*s/rad
  Frequency,         ///< Hz (both)
  Speed,             ///< rpm (both)
  Acceleration,      ///< in/s^2 | m/s^2
  Slope,             ///< rad/in | rad/m (mode-shape slope per unit deflection)
  Time,              ///< s
  // Appended for the isolated-mass analyses (issue 6). "G" uses the model's gravity constant.
  AccelerationG,           ///< G | G (1 G = the model's gravity constant)
  AccelerationPsd,         ///< G^2/Hz | G^2/Hz
  LengthPsd,               ///< in^2/Hz | m^2/Hz
  Angle,                   ///< rad | rad
  AnglePsd,                ///< rad^2/Hz | rad^2/Hz
  AngularAcceleration,     ///< rad/s^2 | rad/s^2
  AngularAccelerationPsd,  ///< (rad/s^2)^2/Hz | (rad/s^2)^2/Hz
  Velocity,                ///< in/s | m/s
  ModeShapeTranslation,    ///< 1/sqrt(lbf*s^2/in) | 1/sqrt(kg): mass-normalised translation
  ModeShapeRotation,       ///< rad/sqrt(lbf*s^2*in) | rad/sqrt(kg*m^2): mass-normalised rotation
  ParticipationTranslation,  ///< sqrt(lbf*s^2/in) | sqrt(kg)
  ParticipationRotation,     ///< sqrt(lbf*s^2*in) | sqrt(kg*m^2)
  // Appended for the fluid-film bearings (issue 5).
  Viscosity,                 ///< reyn (lbf*s/in^2) | Pa*s: dynamic viscosity
};

/// Standard gravity in the two systems.
constexpr double kStandardGravitySI = 9.80665;                 // m/s^2
constexpr double kStandardGravityUS = kStandardGravitySI / 0.0254;  // in/s^2 = 386.0886

/// Converts values between a unit system and SI.
class WHIRL_API Units {
 public:
  /// @param gravity_si gravity constant used for weight-based US quantities [m/s^2]
  explicit Units(UnitSystem system = UnitSystem::SI, double gravity_si = kStandardGravitySI);

  UnitSystem system() const { return system_; }
  double gravitySI() const { return gravity_si_; }

  /// SI value of `value` given in this system's unit for `q`.
  double toSI(Quantity q, double value) const { return value * factor(q); }
  /// Value in this system's unit of an SI value.
  double fromSI(Quantity q, double value_si) const { return value_si / factor(q); }
  /// The unit label of `q` in this system ("lbf/in", "N/m", ...).
  std::string label(Quantity q) const;
  /// Multiplier from this system's unit to SI.
  double factor(Quantity q) const;

  static UnitSystem parse(const std::string& name);  ///< "us" | "si"; throws InputError
  static const char* name(UnitSystem s) { return s == UnitSystem::US ? "us" : "si"; }

 private:
  UnitSystem system_;
  double gravity_si_;
};

constexpr double kTwoPi = 6.283185307179586476925286766559;
inline double rpmToRadPerSec(double rpm) { return rpm * kTwoPi / 60.0; }
inline double hzToRadPerSec(double hz) { return hz * kTwoPi; }

namespace detail {
/// `back` (an SI value converted back to the user's unit), or the decimal with at most three
/// decimals near it that `to_si` maps to exactly `si`: the value the user typed. Converting
/// 4000 rpm to rad/s and back gives 3999.9999999999995 (two roundings); both are the same
/// rad/s value, and the user's 4000 is the one to print. A few multiplications, no text.
template <class ToSI>
double typedValue(double si, double back, ToSI to_si) {
  if (!(std::fabs(back) < 1e15)) return back;
  for (double scale : {1.0, 10.0, 100.0, 1000.0}) {
    const double v = std::nearbyint(back * scale) / scale;
    if (to_si(v) == si) return v;
  }
  return back;
}
}  // namespace detail

/// rpm of a spin speed; exactly the typed value for a speed that came from rpmToRadPerSec of
/// a value with at most three decimals.
inline double radPerSecToRpm(double w) { return detail::typedValue(w, w * 60.0 / kTwoPi, rpmToRadPerSec); }
/// Hz of a circular frequency; exactly the typed value for one that came from hzToRadPerSec.
inline double radPerSecToHz(double w) { return detail::typedValue(w, w / kTwoPi, hzToRadPerSec); }

}  // namespace whirl
