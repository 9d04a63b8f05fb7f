#pragma once
/// @file SixDofMatrices.hpp
/// Mass, stiffness and damping matrices of a rigid body on isolators, in CG coordinates
/// (x, y, z, rx, ry, rz).
///
/// A point at arm r from the CG moves by u = d + theta x r = T(r) q with
/// T(r) = [ I | -[r]x ] (3x6), q = (d, theta). An isolator with translational springs
/// k = diag(kx, ky, kz) and rotational springs kr contributes T^T k T + blockdiag(0, kr);
/// the stiffness matrix is the sum over the isolators (Irvine's energy derivation, eqs. 26-34,
/// is the special case of four corners). Dampers assemble the same way.
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/IsolatedMassModel.hpp"

namespace whirl::isolator {

/// blockdiag(m I3, J) [kg, kg*m^2].
WHIRL_API Matrix6d massMatrix(const IsolatedMassModel& model);
/// T(r): displacement of a body point at arm r [m] per CG displacement/rotation.
WHIRL_API Matrix36d pointTransform(const Vector3d& arm);
/// Sum over isolators of T^T diag(k) T + blockdiag(0, diag(kr)) [N/m, N, N*m/rad].
WHIRL_API Matrix6d stiffnessMatrix(const IsolatedMassModel& model);
/// The same assembly with the dampers [N*s/m, ...]; zero without isolator damping.
WHIRL_API Matrix6d isolatorDampingMatrix(const IsolatedMassModel& model);

}  // namespace whirl::isolator
