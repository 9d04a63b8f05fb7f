#include "whirl/isolator/SixDofSystem.hpp"

#include <Eigen/Cholesky>

#include "whirl/core/Error.hpp"
#include "whirl/isolator/SixDofMatrices.hpp"

namespace whirl::isolator {

SixDofSystem::SixDofSystem(IsolatedMassModel model) : model_(std::move(model)) {
  model_.validate();
  const std::string src = model_.source.empty() ? "model '" + model_.name + "'" : model_.source;
  M_ = massMatrix(model_);
  K_ = stiffnessMatrix(model_);
  Eigen::LLT<Matrix6d> llt(M_);
  if (llt.info() != Eigen::Success) throw InputError(src + ": the mass matrix is not positive definite");
  Minv_ = llt.solve(Matrix6d::Identity());
  Minv_ = 0.5 * (Minv_ + Minv_.transpose());
  modes_ = modalAnalysis(M_, K_, src);
  for (int r = 0; r < 6; ++r) zeta_[r] = model_.modal_damping.ratio(r);

  // modal damping matrix M Phi diag(2 zeta w) Phi^T M
  const Matrix6d MPhi = M_ * modes_.shapes;
  Vector6d c;
  for (int r = 0; r < 6; ++r) c[r] = 2.0 * zeta_[r] * modes_.omega[r];
  C_ = MPhi * c.asDiagonal() * MPhi.transpose();
  const bool iso_damping = model_.hasIsolatorDamping();
  if (iso_damping) C_ += isolatorDampingMatrix(model_);
  C_ = 0.5 * (C_ + C_.transpose());
  undamped_ = !iso_damping && zeta_.maxCoeff() == 0.0;

  try {
    damped_ = iso_damping ? generalModes(M_, K_, C_) : classicalModes(modes_, zeta_, M_);
  } catch (const InputError& e) {
    throw InputError((model_.modal_damping.origin.empty() ? src : model_.modal_damping.origin) + ": " + e.what());
  } catch (const NumericalError& e) {
    throw NumericalError(src + ": " + e.what());
  }

  A_.setZero();
  A_.topRightCorner<6, 6>() = Matrix6d::Identity();
  A_.bottomLeftCorner<6, 6>() = -Minv_ * K_;
  A_.bottomRightCorner<6, 6>() = -Minv_ * C_;
  channels_ = standardChannels(model_, Minv_ * K_, Minv_ * C_);
}

Vector12d SixDofSystem::inputVector(Axis axis) const {
  Vector12d b = Vector12d::Zero();
  b[6 + int(axis)] = -1.0;
  return b;
}

}  // namespace whirl::isolator
