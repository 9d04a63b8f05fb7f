#include "whirl/isolator/StaticAcceleration.hpp"

#include <Eigen/Cholesky>

#include "whirl/core/Error.hpp"
#include "whirl/isolator/SixDofMatrices.hpp"

namespace whirl::isolator {

StaticResult staticAcceleration(const SixDofSystem& system, const Vector3d& acceleration) {
  if (!acceleration.allFinite()) throw InputError("static acceleration: values must be finite");
  StaticResult r;
  r.acceleration = acceleration;
  Vector6d rigid = Vector6d::Zero();
  rigid.head<3>() = acceleration;
  const Vector6d F = system.M() * rigid;  // inertia load of a rigid translation field
  Eigen::LDLT<Matrix6d> ldlt(system.K());
  if (ldlt.info() != Eigen::Success) throw NumericalError("static acceleration: the stiffness matrix is singular");
  r.displacement = ldlt.solve(F);
  r.residual = F - system.K() * r.displacement;
  const auto& model = system.model();
  for (std::size_t i = 0; i < model.isolators.size(); ++i) {
    const Vector3d u = pointTransform(model.arm(i)) * r.displacement;
    r.isolator_deflection.push_back(u);
    r.isolator_force.push_back(-model.isolators[i].stiffness.cwiseProduct(u));
  }
  return r;
}

}  // namespace whirl::isolator
