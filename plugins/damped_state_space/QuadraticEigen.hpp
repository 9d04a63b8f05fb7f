#pragma once
/// @file QuadraticEigen.hpp
/// Eigenvalues of the quadratic problem (K + s C + s^2 M) x = 0 near a point, without ever
/// forming the dense state space:
/// - `nearestEigenvalues`: shift-and-invert Arnoldi (Spectra's implicitly restarted solver)
///   on the first-order form A z = s B z, z = (x, s x), A = [[0, I], [-K, -C]], B = diag(I, M),
///   of a real problem. The operator (A - sigma B)^-1 B costs one band solve with
///   Q(sigma) = K + sigma C + sigma^2 M per application; M may be singular (massless DOFs give
///   infinite s, which shift-and-invert never selects).
/// - `polishEigenpair`: Newton's method on Q(s) x = 0 (nonlinear inverse iteration), quadratic
///   convergence to machine precision from a Ritz pair, for real or complex problems.
/// - `backwardError`: |Q(s) x| / ((|K| + |s| |C| + |s|^2 |M|) |x|), the relative backward
///   error that verifies a reported eigenpair.
#include <vector>

#include <Eigen/Core>

#include "FeRotor.hpp"
#include "whirl/linalg/BandMatrix.hpp"

namespace whirl::plugins::state_space {

struct Eigenpair {
  Complex s;
  Eigen::VectorXcd x;
};

/// Band LU of Q(s) = K + s C + s^2 M, storage reused between factorisations.
class ShiftedFactor {
 public:
  explicit ShiftedFactor(const Quadratic& q) : q_(q) {}
  /// False if Q(s) is exactly singular (solves then still work as inverse iteration).
  bool factor(Complex s);
  void solve(Eigen::VectorXcd& b) const;

 private:
  const Quadratic& q_;
  BandMatrix<Complex> lu_;
  mutable std::vector<Complex> work_;
};

/// What one shift-and-invert solve found: eigenpairs (both of a conjugate pair for a real
/// problem) and the smallest |theta| among them, theta the shift-and-invert operator's
/// eigenvalue (`shiftInvertMagnitude`): every eigenvalue with a larger |theta| was found.
struct NearestEigenvalues {
  std::vector<Eigenpair> pairs;
  double theta_min = 0.0;
  bool converged = false;
};

/// The `nev` eigenvalues of a real quadratic problem (K, C, M real-valued) whose
/// shift-and-invert images Re[(s - sigma)^-1] (the real operator Spectra iterates with for a
/// complex shift) are largest — those nearest sigma or conj(sigma).
NearestEigenvalues nearestEigenvalues(const Quadratic& q, Complex sigma, int nev);

/// |0.5 (1 / (s - sigma) + 1 / (s - conj sigma))|: the modulus of the eigenvalue of the real
/// shift-and-invert operator that belongs to eigenvalue s.
double shiftInvertMagnitude(Complex s, Complex sigma);

/// Newton on Q(s) x = 0 from e, until |ds| <= tol |s| or the steps stop shrinking (round-off;
/// then true only if the last step is below 1e-8 |s|), at most max_steps band factorisations.
/// The caller verifies the result (backwardError).
bool polishEigenpair(const Quadratic& q, Eigenpair& e, int max_steps = 12, double tol = 1e-14);

double backwardError(const Quadratic& q, const Eigenpair& e);

/// First-order bound on |ds| [rad/s] from round-off in the matrices themselves: every entry
/// perturbed by 4 u (u = 2^-53; assembly, equilibration and the band LU each round it):
/// 4 u (|x|^H |K| |x| + |s| |x|^H |C| |x| + |s|^2 |x|^H |M| |x|) / |x^H Q'(s) x|, right vector
/// on both sides (an estimate where left and right vectors differ). The low eigenvalues of a
/// finely divided beam are ill-conditioned this way: the bound grows with the element count
/// roughly as its fourth power.
double roundoffBound(const Quadratic& q, const Eigenpair& e);

}  // namespace whirl::plugins::state_space
