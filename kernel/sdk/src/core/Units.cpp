#include "whirl/core/Units.hpp"

#include <cmath>

#include "whirl/core/Error.hpp"

namespace whirl {

namespace {
constexpr double kInch = 0.0254;               // m
constexpr double kPoundForce = 4.4482216152605;  // N
// consistent US mass unit lbf*s^2/in [kg] (independent of the gravity constant)
constexpr double kSlinch = kPoundForce / kInch;
}  // namespace

Units::Units(UnitSystem system, double gravity_si) : system_(system), gravity_si_(gravity_si) {
  if (!(gravity_si > 0.0)) throw InputError("gravity constant must be positive");
}

double Units::factor(Quantity q) const {
  if (system_ == UnitSystem::SI) return 1.0;
  // mass of one pound weight under the model's gravity constant [kg]
  const double lb_mass = kPoundForce / gravity_si_;
  switch (q) {
    case Quantity::Dimensionless: return 1.0;
    case Quantity::Length: return kInch;
    case Quantity::Force: return kPoundForce;
    case Quantity::Moment: return kPoundForce * kInch;
    case Quantity::Modulus: return kPoundForce / (kInch * kInch);
    case Quantity::Density: return lb_mass / (kInch * kInch * kInch);
    case Quantity::Mass: return lb_mass;
    case Quantity::Inertia: return lb_mass * kInch * kInch;
    case Quantity::Stiffness: return kPoundForce / kInch;
    case Quantity::AngularStiffness: return kPoundForce * kInch;
    case Quantity::Damping: return kPoundForce / kInch;
    case Quantity::AngularDamping: return kPoundForce * kInch;
    case Quantity::Frequency: return 1.0;
    case Quantity::Speed: return 1.0;
    case Quantity::Acceleration: return kInch;
    case Quantity::Slope: return 1.0 / kInch;
    case Quantity::Time: return 1.0;
    case Quantity::AccelerationG: return gravity_si_;
    case Quantity::AccelerationPsd: return gravity_si_ * gravity_si_;
    case Quantity::LengthPsd: return kInch * kInch;
    case Quantity::Angle: return 1.0;
    case Quantity::AnglePsd: return 1.0;
    case Quantity::AngularAcceleration: return 1.0;
    case Quantity::AngularAccelerationPsd: return 1.0;
    case Quantity::Velocity: return kInch;
    case Quantity::ModeShapeTranslation: return 1.0 / std::sqrt(kSlinch);
    case Quantity::ModeShapeRotation: return 1.0 / (std::sqrt(kSlinch) * kInch);
    case Quantity::ParticipationTranslation: return std::sqrt(kSlinch);
    case Quantity::ParticipationRotation: return std::sqrt(kSlinch) * kInch;
    case Quantity::Viscosity: return kPoundForce / (kInch * kInch);
  }
  return 1.0;
}

std::string Units::label(Quantity q) const {
  const bool us = system_ == UnitSystem::US;
  switch (q) {
    case Quantity::Dimensionless: return "-";
    case Quantity::Length: return us ? "in" : "m";
    case Quantity::Force: return us ? "lbf" : "N";
    case Quantity::Moment: return us ? "lbf*in" : "N*m";
    case Quantity::Modulus: return us ? "psi" : "Pa";
    case Quantity::Density: return us ? "lb/in^3" : "kg/m^3";
    case Quantity::Mass: return us ? "lb" : "kg";
    case Quantity::Inertia: return us ? "lb*in^2" : "kg*m^2";
    case Quantity::Stiffness: return us ? "lbf/in" : "N/m";
    case Quantity::AngularStiffness: return us ? "lbf*in/rad" : "N*m/rad";
    case Quantity::Damping: return us ? "lbf*s/in" : "N*s/m";
    case Quantity::AngularDamping: return us ? "lbf*in*s/rad" : "N*m*s/rad";
    case Quantity::Frequency: return "Hz";
    case Quantity::Speed: return "rpm";
    case Quantity::Acceleration: return us ? "in/s^2" : "m/s^2";
    case Quantity::Slope: return us ? "rad/in" : "rad/m";
    case Quantity::Time: return "s";
    case Quantity::AccelerationG: return "G";
    case Quantity::AccelerationPsd: return "G^2/Hz";
    case Quantity::LengthPsd: return us ? "in^2/Hz" : "m^2/Hz";
    case Quantity::Angle: return "rad";
    case Quantity::AnglePsd: return "rad^2/Hz";
    case Quantity::AngularAcceleration: return "rad/s^2";
    case Quantity::AngularAccelerationPsd: return "(rad/s^2)^2/Hz";
    case Quantity::Velocity: return us ? "in/s" : "m/s";
    case Quantity::ModeShapeTranslation: return us ? "1/sqrt(lbf*s^2/in)" : "1/sqrt(kg)";
    case Quantity::ModeShapeRotation: return us ? "rad/sqrt(lbf*s^2*in)" : "rad/sqrt(kg*m^2)";
    case Quantity::ParticipationTranslation: return us ? "sqrt(lbf*s^2/in)" : "sqrt(kg)";
    case Quantity::ParticipationRotation: return us ? "sqrt(lbf*s^2*in)" : "sqrt(kg*m^2)";
    case Quantity::Viscosity: return us ? "reyn" : "Pa*s";
  }
  return "?";
}

UnitSystem Units::parse(const std::string& name) {
  if (name == "us") return UnitSystem::US;
  if (name == "si") return UnitSystem::SI;
  throw InputError("unknown unit system '" + name + "'; valid: us, si");
}

}  // namespace whirl
