#pragma once
/// @file ModalAnalysis.hpp
/// Undamped modes of the isolated mass: K phi = omega^2 M phi, phi^T M phi = 1.
///
/// Participation factor of mode r in rigid-body direction j: Gamma_rj = phi_r^T M e_j, where
/// e_j is a unit translation (j = x, y, z) or a unit rotation about the CG (j = rx, ry, rz).
/// Effective modal mass m_rj = Gamma_rj^2. Because Phi Phi^T = M^-1, the effective masses of
/// all six modes sum to e_j^T M e_j: the mass for translations and the diagonal inertias
/// Jxx, Jyy, Jzz for rotations (totals() returns the sum, so a test can compare it).
///
/// Sign convention: each shape is scaled so that its component in the direction with the
/// largest effective-mass fraction (m_rj / M_jj) is positive. Shape components whose
/// mass-weighted size is below 1e-12 of the mode's largest are rounding residue and are set
/// to zero, so exactly decoupled groups of DOFs stay exactly decoupled.
#include "whirl/core/Export.hpp"
#include "whirl/isolator/SixDofTypes.hpp"

namespace whirl::isolator {

struct WHIRL_API ModalResult {
  Vector6d omega = Vector6d::Zero();  ///< natural circular frequencies, ascending [rad/s]
  Matrix6d shapes = Matrix6d::Zero(); ///< column r = phi_r, mass-normalised (SI)
  Matrix6d participation = Matrix6d::Zero();  ///< (r, j) = Gamma_rj (SI: sqrt(kg), sqrt(kg)*m)
  Matrix6d effective_mass = Matrix6d::Zero(); ///< (r, j) = Gamma_rj^2 (kg, kg*m^2)

  /// Natural frequency of mode r [Hz].
  double frequencyHz(int r) const;
  /// Column sums of effective_mass (equal to diag(M) for a complete set of modes).
  Vector6d totals() const;
};

/// Solves the generalised symmetric eigenproblem. Throws NumericalError if the solver fails
/// and InputError (naming `source`) if a mode has no stiffness, i.e. the isolators leave a
/// rigid-body mode (too few isolators, collinear isolators, or directions without springs).
WHIRL_API ModalResult modalAnalysis(const Matrix6d& M, const Matrix6d& K, const std::string& source);

}  // namespace whirl::isolator
