// Out-of-line destructors ("key functions") of the kernel interfaces: their typeinfo and
// vtables are emitted once, here, so exceptions and dynamic_cast work across plugins.
#include <cmath>

#include <Eigen/LU>

#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/search/EigenStrategy.hpp"
#include "whirl/time/TimeIntegrator.hpp"

namespace whirl {

ElementTransfer::~ElementTransfer() = default;
BearingImpedance::~BearingImpedance() = default;
CharacteristicFunction::~CharacteristicFunction() = default;
EigenStrategy::~EigenStrategy() = default;
OdeSystem::~OdeSystem() = default;
TimeIntegrator::~TimeIntegrator() = default;

std::optional<RootCount> CharacteristicFunction::rootsBelow(double) const { return std::nullopt; }
std::vector<double> OdeSystem::breakpoints() const { return {}; }

Matrix4cd impedance(const BearingCoefficients& c, double nu) {
  const Complex i(0.0, 1.0);
  Matrix4cd Z = Matrix4cd::Zero();
  Z.topLeftCorner<2, 2>() = c.K.cast<Complex>() + i * nu * c.B.cast<Complex>();
  Z.bottomRightCorner<2, 2>() = c.K_angular.cast<Complex>() + i * nu * c.B_angular.cast<Complex>();
  return Z;
}

namespace {
// [[a1, a2], [-a2, a1]] is isotropic (a2 is a skew, circulatory cross-coupling).
bool isotropic(const Matrix2d& K, double tol) {
  const double scale = K.cwiseAbs().maxCoeff();
  if (scale == 0.0) return true;
  return std::fabs(K(0, 0) - K(1, 1)) <= tol * scale &&
         std::fabs(K(0, 1) + K(1, 0)) <= tol * scale;
}
}  // namespace

bool isIsotropicStiffness(const BearingCoefficients& c, double tolerance) {
  return isotropic(c.K, tolerance) && isotropic(c.K_angular, tolerance);
}

Matrix4d lateralDynamicStiffness(const Matrix4d& F) {
  // u = (d, f), d = (w, theta), f = (M, V); d_R = F11 d_L + F12 f_L, f_R = F21 d_L + F22 f_L.
  // With G = F12^-1: f_L = G (d_R - F11 d_L), f_R = (F21 - F22 G F11) d_L + F22 G d_R, and the
  // nodal loads (V, -M) = J f with J = [[0, 1], [-1, 0]]:
  //   K = [[-J G F11, J G], [-J (F21 - F22 G F11), -J F22 G]],
  // written out (J X swaps the rows of X and negates the new second row).
  const Matrix2d F11 = F.topLeftCorner<2, 2>();
  const Matrix2d F21 = F.bottomLeftCorner<2, 2>();
  const Matrix2d F22 = F.bottomRightCorner<2, 2>();
  const double inv12 = 1.0 / (F(0, 2) * F(1, 3) - F(0, 3) * F(1, 2));
  Matrix2d G;
  G << F(1, 3) * inv12, -F(0, 3) * inv12, -F(1, 2) * inv12, F(0, 2) * inv12;
  const Matrix2d A = G * F11;
  const Matrix2d B = F21 - F22 * A;
  const Matrix2d C = F22 * G;
  Matrix4d K;
  K << -A(1, 0), -A(1, 1), G(1, 0), G(1, 1),
        A(0, 0),  A(0, 1), -G(0, 0), -G(0, 1),
       -B(1, 0), -B(1, 1), -C(1, 0), -C(1, 1),
        B(0, 0),  B(0, 1),  C(0, 0),  C(0, 1);
  // symmetric by reciprocity; remove the round-off asymmetry
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) K(i, j) = K(j, i) = 0.5 * (K(i, j) + K(j, i));
  return K;
}

Matrix2d torsionalDynamicStiffness(const Matrix2d& F) {
  const double g = 1.0 / F(0, 1);
  Matrix2d K;
  K << F(0, 0) * g, -g, F(1, 0) - F(1, 1) * F(0, 0) * g, F(1, 1) * g;
  const double off = 0.5 * (K(0, 1) + K(1, 0));
  K(0, 1) = K(1, 0) = off;
  return K;
}

}  // namespace whirl
