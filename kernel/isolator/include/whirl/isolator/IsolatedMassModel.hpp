#pragma once
/// @file IsolatedMassModel.hpp
/// A rigid body (mass, 3x3 inertia tensor about its centre of gravity, CG position) on N
/// isolators. Each isolator is a set of uncoupled springs (and optional viscous dampers)
/// along the model axes x, y, z at a point of the body, plus optional rotational springs
/// and dampers about the same axes. All values are SI (kg, kg*m^2, m, N/m, N*m/rad, N*s/m,
/// N*m*s/rad); the reader converts from the file's unit system.
///
/// Damping of the modes is either modal (one viscous ratio for all modes or one per mode,
/// Irvine's practice) or physical (isolator dampers), or both (the damping matrices add).
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/isolator/SixDofTypes.hpp"

namespace whirl::isolator {

struct Isolator {
  std::string name;
  Vector3d position = Vector3d::Zero();              ///< attachment point, model frame [m]
  Vector3d stiffness = Vector3d::Zero();             ///< kx, ky, kz [N/m]
  Vector3d rotational_stiffness = Vector3d::Zero();  ///< about x, y, z [N*m/rad]
  Vector3d damping = Vector3d::Zero();               ///< cx, cy, cz [N*s/m]
  Vector3d rotational_damping = Vector3d::Zero();    ///< [N*m*s/rad]
  std::string origin;                                ///< "file:line" for messages
};

/// Modal viscous damping ratios: empty = none, one value = all modes, six = per mode
/// (modes in ascending frequency order).
struct ModalDampingSpec {
  std::vector<double> ratios;
  std::string origin;  ///< where it was given, for messages
  /// Damping ratio of mode `index` (0-based); 0 when none was given.
  double ratio(int index) const;
  bool given() const { return !ratios.empty(); }
};

/// Irvine's four-corner layout (Figure 2 of the seed report): isolators at x = -a1 and +a2,
/// y = -b, z = -c1 and +c2 relative to the CG. Negative values are allowed (an overhanging
/// CG). All isolators share one stiffness (and damping) triple.
struct FourCornerLayout {
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0;  ///< [m]
  Vector3d stiffness = Vector3d::Zero();          ///< per isolator [N/m]
  Vector3d rotational_stiffness = Vector3d::Zero();
  Vector3d damping = Vector3d::Zero();
  Vector3d rotational_damping = Vector3d::Zero();
};

/// The four isolators of a FourCornerLayout (CG at the origin), named "1".."4" in the order
/// (-a1, -c1), (-a1, +c2), (+a2, -c1), (+a2, +c2).
WHIRL_API std::vector<Isolator> fourCornerIsolators(const FourCornerLayout& layout);

struct WHIRL_API IsolatedMassModel {
  std::string name = "isolated mass";
  std::string source;  ///< file the model came from ("" if built in code)
  Units units;         ///< the file's unit system and gravity constant
  double mass = 0.0;   ///< [kg]
  Matrix3d inertia = Matrix3d::Zero();  ///< inertia tensor about the CG, model axes [kg*m^2]
  Vector3d cg = Vector3d::Zero();       ///< CG position in the model frame [m]
  std::vector<Isolator> isolators;
  ModalDampingSpec modal_damping;
  std::vector<std::string> warnings;  ///< remarks found while reading (not errors)

  /// Position of isolator i relative to the CG [m].
  Vector3d arm(std::size_t i) const { return isolators[i].position - cg; }
  bool hasIsolatorDamping() const;

  /// Checks what can be checked without solving: positive mass, a symmetric positive
  /// definite inertia tensor, at least one isolator, finite non-negative stiffness and
  /// damping, damping ratios in [0, 1). Throws InputError naming the source and the value.
  /// (A rigid-body mode left by too few or collinear isolators is found by SixDofSystem.)
  void validate() const;
};

}  // namespace whirl::isolator
