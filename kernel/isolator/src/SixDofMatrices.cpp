#include "whirl/isolator/SixDofMatrices.hpp"

namespace whirl::isolator {

namespace {

Matrix3d skew(const Vector3d& r) {
  Matrix3d S;
  S << 0.0, -r.z(), r.y(),  //
      r.z(), 0.0, -r.x(),   //
      -r.y(), r.x(), 0.0;
  return S;
}

Matrix6d assemble(const IsolatedMassModel& m, bool damping) {
  Matrix6d K = Matrix6d::Zero();
  for (std::size_t i = 0; i < m.isolators.size(); ++i) {
    const Isolator& iso = m.isolators[i];
    const Matrix36d T = pointTransform(m.arm(i));
    const Vector3d k = damping ? iso.damping : iso.stiffness;
    const Vector3d kr = damping ? iso.rotational_damping : iso.rotational_stiffness;
    K.noalias() += T.transpose() * k.asDiagonal() * T;
    K.bottomRightCorner<3, 3>().diagonal() += kr;
  }
  return 0.5 * (K + K.transpose());
}

}  // namespace

Matrix6d massMatrix(const IsolatedMassModel& m) {
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = m.mass * Matrix3d::Identity();
  M.bottomRightCorner<3, 3>() = 0.5 * (m.inertia + m.inertia.transpose());
  return M;
}

Matrix36d pointTransform(const Vector3d& arm) {
  // u = d + theta x r = d - r x theta = d - [r]x theta
  Matrix36d T;
  T.leftCols<3>() = Matrix3d::Identity();
  T.rightCols<3>() = -skew(arm);
  return T;
}

Matrix6d stiffnessMatrix(const IsolatedMassModel& m) { return assemble(m, false); }
Matrix6d isolatorDampingMatrix(const IsolatedMassModel& m) { return assemble(m, true); }

}  // namespace whirl::isolator
