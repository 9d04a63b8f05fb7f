#include "whirl/rotor/Pedestal.hpp"

#include "whirl/core/NumberText.hpp"

#include <Eigen/LU>

#include "whirl/core/Error.hpp"

namespace whirl {

namespace {

/// Series combination of a 2x2 bearing block (K + i nu B) with an isotropic pedestal block.
void series(Matrix2d& K, Matrix2d& B, double nu, double pk, double pb, double pm) {
  const Complex i(0.0, 1.0);
  // at nu = 0 the damping is the limit Im Z / nu for nu -> 0, evaluated at a tiny nu
  const double w = nu > 0.0 ? nu : 1e-6;
  const Matrix2cd Zb = K.cast<Complex>() + i * w * B.cast<Complex>();
  const Matrix2cd Zp = Matrix2cd::Identity() * (pk - w * w * pm + i * w * pb);
  const Matrix2cd Z = Zb * (Zb + Zp).inverse() * Zp;
  if (nu > 0.0) {
    K = Z.real();
  } else {
    const Matrix2cd Z0 = K.cast<Complex>() * (K.cast<Complex>() + Matrix2cd::Identity() * Complex(pk)).inverse() * pk;
    K = Z0.real();
  }
  B = Z.imag() / w;
}

}  // namespace

PedestalBearing::PedestalBearing(const BearingImpedance& bearing, const PedestalProperties& p)
    : bearing_(bearing), p_(p) {
  if (!(p.k > 0.0)) throw InputError("pedestal: the lineal stiffness to ground must be positive");
  if (p.mass < 0 || p.b < 0 || p.inertia < 0 || p.k_theta < 0 || p.b_theta < 0)
    throw InputError("pedestal: mass, damping, inertia and stiffness must be >= 0");
}

BearingCoefficients PedestalBearing::coefficients(double spin, double nu) const {
  BearingCoefficients c = bearing_.coefficients(spin, nu);
  series(c.K, c.B, nu, p_.k, p_.b, p_.mass);
  if (p_.k_theta > 0.0) series(c.K_angular, c.B_angular, nu, p_.k_theta, p_.b_theta, p_.inertia);
  return c;
}

std::vector<Matrix2d> pedestalClampedBlocks(const BearingImpedance& bearing, double spin, double nu) {
  std::vector<Matrix2d> out;
  const auto* pb = dynamic_cast<const PedestalBearing*>(&bearing);
  if (!pb) return out;
  const PedestalProperties& p = pb->pedestal();
  const BearingCoefficients c = pb->bearing().coefficients(spin, nu);
  auto clamped = [nu](const Matrix2d& K, double k, double m) -> Matrix2d {
    return 0.5 * (K + K.transpose()) + (k - nu * nu * m) * Matrix2d::Identity();
  };
  const bool angular = p.k_theta > 0.0;
  const bool damped = (c.B.array() != 0.0).any() || p.b != 0.0 ||
                      (angular && ((c.B_angular.array() != 0.0).any() || p.b_theta != 0.0));
  if (damped) return out;
  out.push_back(clamped(c.K, p.k, p.mass));
  if (angular) out.push_back(clamped(c.K_angular, p.k_theta, p.inertia));
  return out;
}

void foldClampedBlock(const Matrix2d& S, bool coupled, WideReal* det, long* negatives) {
  if (coupled) {
    const double d = S.determinant(), trace = S.trace();
    if (det) *det *= d;
    // eigenvalues of the symmetric 2x2: opposite signs if det < 0, else both of the trace's sign
    // (one of them zero if det = 0)
    if (negatives) *negatives += d < 0.0 ? 1 : (trace < 0.0 ? (d > 0.0 ? 2 : 1) : 0);
  } else {
    const double s = 0.5 * S.trace();
    if (det) *det *= s;
    if (negatives && s < 0.0) ++*negatives;
  }
}

const BearingImpedance& countedStiffnessSource(const BearingImpedance& bearing, double spin_a, double nu_a,
                                               double spin_b, double nu_b) {
  const auto* pb = dynamic_cast<const PedestalBearing*>(&bearing);
  const bool pedestal_dof = pb && !pedestalClampedBlocks(bearing, spin_a, nu_a).empty() &&
                            !pedestalClampedBlocks(bearing, spin_b, nu_b).empty();
  return pedestal_dof ? pb->bearing() : bearing;
}

std::string describePedestal(const PedestalProperties& pedestal, const Units& shown) {
  std::string out = " on a pedestal:";
  const auto put = [&](const char* key, Quantity q, double si) {
    out += std::string(" ") + key + "=" + significant(shown.fromSI(q, si), 6) + " " + shown.label(q);
  };
  put("pedestal_mass", Quantity::Mass, pedestal.mass);
  put("pedestal_k", Quantity::Stiffness, pedestal.k);
  put("pedestal_b", Quantity::Damping, pedestal.b);
  if (pedestal.inertia != 0.0 || pedestal.k_theta != 0.0 || pedestal.b_theta != 0.0) {
    put("pedestal_inertia", Quantity::Inertia, pedestal.inertia);
    put("pedestal_k_theta", Quantity::AngularStiffness, pedestal.k_theta);
    put("pedestal_b_theta", Quantity::AngularDamping, pedestal.b_theta);
  }
  return out;
}

}  // namespace whirl
