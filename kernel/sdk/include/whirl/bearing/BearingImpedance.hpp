#pragma once
/// @file BearingImpedance.hpp
/// Interface: a bearing's linearised reaction at spin speed Omega and frequency nu.
///
/// Contract
/// - `coefficients(Omega, nu)` returns the 16 coefficients: lineal (force vs deflection)
///   2x2 stiffness K and damping B, and angular (plane moment vs plane slope) 2x2 stiffness
///   and damping. First index = reaction coordinate (x vertical, y horizontal), second =
///   displacement coordinate. SI units: N/m, N*s/m, N*m/rad, N*m*s/rad.
/// - The complex impedance is Z = K + i nu B per 2x2 block (see `impedance`).
/// - Implementations must return finite values for every Omega, nu >= 0 they accept, and
///   throw InputError/NumericalError (never return NaN) for points outside their data.
#include "whirl/core/Export.hpp"
#include "whirl/core/Types.hpp"
#include "whirl/plugin/PluginInfo.hpp"

namespace whirl {

struct BearingCoefficients {
  Matrix2d K = Matrix2d::Zero();          ///< lineal stiffness [N/m]
  Matrix2d B = Matrix2d::Zero();          ///< lineal damping [N*s/m]
  Matrix2d K_angular = Matrix2d::Zero();  ///< angular stiffness [N*m/rad]
  Matrix2d B_angular = Matrix2d::Zero();  ///< angular damping [N*m*s/rad]
};

class WHIRL_API BearingImpedance {
 public:
  virtual ~BearingImpedance();

  /// The 16 coefficients at spin speed `spin` and frequency `nu` [rad/s].
  virtual BearingCoefficients coefficients(double spin, double nu) const = 0;

  /// Declared capability: true if the angular blocks (K_angular, B_angular) can be non-zero at
  /// some point the bearing accepts; false guarantees they are zero everywhere. Level II uses it
  /// to require lateral moment capability at the bearing's action station without evaluating
  /// the bearing (a fluid film has no coefficients at standstill).
  virtual bool hasAngularCoefficients() const = 0;
};

/// The 4x4 complex impedance, DOF order (x, y, slope_x, slope_y), block-diagonal
/// diag(K + i nu B, K_angular + i nu B_angular).
WHIRL_API Matrix4cd impedance(const BearingCoefficients& c, double nu);

/// True if both 2x2 stiffness blocks are isotropic to within `tolerance` relative:
/// Kxx = Kyy and Kxy = -Kyx (the form [[a1, a2], [-a2, a1]] that keeps forward and backward
/// whirl decoupled; a2 is circulatory cross-coupling). Damping is not inspected.
WHIRL_API bool isIsotropicStiffness(const BearingCoefficients& c, double tolerance = 1e-8);

template <> struct InterfaceKind<BearingImpedance> {
  static constexpr const char* name = "bearing";
  static constexpr int rank = 1;
};

}  // namespace whirl
