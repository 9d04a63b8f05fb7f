#pragma once
/// @file StaticAcceleration.hpp
/// Rigid-body (quasi-static) acceleration: the body carries the steady inertia load
/// F = M r a of an acceleration field a (load-factor convention: an acceleration of +n G
/// along y loads the body along +y, as in Irvine's Appendix A, where +6 G along Y gives a
/// +0.595 in CG displacement); the CG displacement and rotation solve K q = F.
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/SixDofSystem.hpp"

namespace whirl::isolator {

struct StaticResult {
  Vector3d acceleration = Vector3d::Zero();  ///< [m/s^2]
  Vector6d displacement = Vector6d::Zero();  ///< CG x, y, z [m] and rotations [rad]
  std::vector<Vector3d> isolator_deflection; ///< per isolator, model axes [m]
  std::vector<Vector3d> isolator_force;      ///< spring force on the body per isolator [N]
  Vector6d residual = Vector6d::Zero();      ///< F - K q (a check; ~ rounding)
};

WHIRL_API StaticResult staticAcceleration(const SixDofSystem& system, const Vector3d& acceleration);

}  // namespace whirl::isolator
