#pragma once
/// @file Pedestal.hpp
/// A bearing in series with a flexible pedestal (spec Sec. 6.3): the pedestal's impedance
/// Z_p = K_p + i nu B_p - nu^2 M_p (isotropic, lineal and angular) and the bearing's Z_b
/// combine to Z_eff = Z_b (Z_b + Z_p)^-1 Z_p = (Z_b^-1 + Z_p^-1)^-1, returned as
/// frequency-dependent coefficients K = Re Z_eff, B = Im Z_eff / nu.
#include <memory>
#include <string>
#include <vector>

#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/bearing/PedestalProperties.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/core/WideReal.hpp"

namespace whirl {

class WHIRL_API PedestalBearing final : public BearingImpedance {
 public:
  /// `bearing` must outlive this object. p.k must be > 0 (a pedestal on nothing would let
  /// the bearing float); the angular block is in series only if p.k_theta > 0.
  PedestalBearing(const BearingImpedance& bearing, const PedestalProperties& p);
  BearingCoefficients coefficients(double spin, double nu) const override;
  /// The bearing's (an angular pedestal block in series keeps a zero angular block zero).
  bool hasAngularCoefficients() const override { return bearing_.hasAngularCoefficients(); }
  const BearingImpedance& bearing() const { return bearing_; }
  const PedestalProperties& pedestal() const { return p_; }

 private:
  const BearingImpedance& bearing_;
  PedestalProperties p_;
};

/// The pedestal as a degree of freedom in a conservative characteristic function.
///
/// Undamped, Z_eff = K_b (K_b + K_p - nu^2 M_p)^-1 (K_p - nu^2 M_p) has a pole where the
/// pedestal resonates on the bearing with the journal held: det S = 0 for the clamped block
/// S = K_b + (K_p - nu^2 M_p) I. The system that keeps the pedestal's coordinates has no pole:
/// its determinant is det S times that of the system condensed to the rotor (which sees Z_eff),
/// and its inertia count is that of the condensed system plus the negative eigenvalues of S
/// (Schur complement; Haynsworth inertia additivity). A characteristic function that multiplies
/// det S in and adds its count is therefore the one of the rotor with pedestal degrees of
/// freedom: no pole is mistaken for a root.
///
/// Returns the symmetric part of S for the lineal block and, if the angular block is in series
/// (k_theta > 0), the angular one. Empty if `bearing` is not a PedestalBearing, or if the series
/// pair is damped at (spin, nu): damping keeps the pole off the real frequency axis (and S is
/// then not the factor to remove).
WHIRL_API std::vector<Matrix2d> pedestalClampedBlocks(const BearingImpedance& bearing, double spin, double nu);

/// Folds one clamped block S (from pedestalClampedBlocks) into a conservative characteristic
/// function: `coupled` (both whirl senses in one system, anisotropic supports) multiplies det S
/// into `det` and adds the number of negative eigenvalues of S to `negatives`; decoupled (one
/// whirl sense of an isotropic system) uses its isotropic part trace(S) / 2 once. Either
/// pointer may be null.
WHIRL_API void foldClampedBlock(const Matrix2d& S, bool coupled, WideReal* det, long* negatives);

/// The bearing whose stiffness must not change between (spin_a, nu_a) and (spin_b, nu_b) for a
/// conservative root count over that range to be exact: for a pedestal pair undamped at both
/// points (the pedestal a degree of freedom, as above; its mass only adds a monotone inertia
/// term) the bearing on the pedestal, else `bearing` itself.
WHIRL_API const BearingImpedance& countedStiffnessSource(const BearingImpedance& bearing, double spin_a,
                                                         double nu_a, double spin_b, double nu_b);

/// " on a pedestal: pedestal_mass=22.0462 lb pedestal_k=571015 lbf/in pedestal_b=0 lbf*s/in" in
/// `shown` units (the model file's key names); the angular terms only when one is not zero.
WHIRL_API std::string describePedestal(const PedestalProperties& pedestal, const Units& shown);

}  // namespace whirl
