#include "whirl/isolator/ModalAnalysis.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::isolator {

double ModalResult::frequencyHz(int r) const { return omega[r] / kTwoPi; }

Vector6d ModalResult::totals() const { return effective_mass.colwise().sum().transpose(); }

namespace {

/// Describes the motion of a (free) mode: the DOFs carrying most of its kinetic energy.
std::string describeMotion(const Vector6d& phi, const Matrix6d& M) {
  Vector6d energy;
  for (int j = 0; j < 6; ++j) energy[j] = phi[j] * (M.row(j).dot(phi));
  energy = energy.cwiseAbs();
  const double total = energy.sum();
  std::ostringstream os;
  bool first = true;
  for (int j = 0; j < 6; ++j) {
    if (energy[j] < 0.05 * total) continue;
    os << (first ? "" : ", ") << dofNames()[std::size_t(j)] << " " << int(std::lround(100.0 * energy[j] / total)) << "%";
    first = false;
  }
  return os.str();
}

}  // namespace

ModalResult modalAnalysis(const Matrix6d& M, const Matrix6d& K, const std::string& source) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6d> es(K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success)
    throw NumericalError(source + ": the generalised eigenproblem K phi = w^2 M phi did not converge");
  const Vector6d lam = es.eigenvalues();
  const Matrix6d V = es.eigenvectors();
  const double lmax = lam.cwiseAbs().maxCoeff();
  if (!(lmax > 0.0))
    throw InputError(source + ": the isolators have no stiffness at all; every mode is a rigid-body mode");
  for (int r = 0; r < 6; ++r) {
    if (lam[r] <= 1e-10 * lmax) {
      std::ostringstream os;
      os << source << ": the isolators do not restrain the body: mode " << r + 1
         << " has no stiffness (w^2 = " << lam[r] << " 1/s^2 against " << lmax
         << " for the stiffest mode), a rigid-body motion (" << describeMotion(V.col(r), M)
         << "). Use at least three isolators that are not on one line, with stiffness along "
            "every axis, or give rotational_stiffness.";
      throw InputError(os.str());
    }
  }
  ModalResult out;
  out.omega = lam.cwiseSqrt();
  out.shapes = V;
  // Components whose mass-weighted size sqrt(M_jj) |phi_j| is below 1e-12 of the largest are
  // rounding residue (e.g. of exact decoupling); set them to zero.
  for (int r = 0; r < 6; ++r) {
    const Vector6d w = (M.diagonal().cwiseSqrt().cwiseProduct(out.shapes.col(r))).cwiseAbs();
    const double wmax = w.maxCoeff();
    for (int j = 0; j < 6; ++j)
      if (w[j] < 1e-12 * wmax) out.shapes(j, r) = 0.0;
  }
  const Vector6d diagM = M.diagonal();
  for (int r = 0; r < 6; ++r) {
    Vector6d gamma = (out.shapes.col(r).transpose() * M).transpose();  // Gamma_rj = phi^T M e_j
    int jmax = 0;
    double best = -1.0;
    for (int j = 0; j < 6; ++j) {
      const double frac = gamma[j] * gamma[j] / diagM[j];
      if (frac > best * (1.0 + 1e-12)) {
        best = frac;
        jmax = j;
      }
    }
    if (out.shapes(jmax, r) < 0.0) {
      out.shapes.col(r) = -out.shapes.col(r);
      gamma = -gamma;
    }
    out.participation.row(r) = gamma.transpose();
    out.effective_mass.row(r) = gamma.cwiseProduct(gamma).transpose();
  }
  return out;
}

}  // namespace whirl::isolator
