// Spectra (Debian libspectra-dev, header-only over Eigen) provides the implicitly restarted
// Arnoldi iteration: a well-tested Krylov eigensolver with restarts, deflation and a real
// complex-shift mode, which a hand-written Arnoldi would have to reproduce.
#include "QuadraticEigen.hpp"

#include <algorithm>
#include <cmath>

// GCC 12 reports a false use-after-free inside Eigen's aligned_free as inlined into Spectra's
// Hessenberg eigenvector code (the pointer is only compared after free); silenced for Spectra.
#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <Spectra/GenEigsBase.h>
#pragma GCC diagnostic pop

namespace whirl::plugins::state_space {

bool ShiftedFactor::factor(Complex s) {
  const int n = int(q_.size());
  if (lu_.size() != n || lu_.lowerBandwidth() != q_.band) lu_.resize(n, q_.band, q_.band);
  else lu_.setZero();
  const Complex s2 = s * s;
  auto add = [&](const SparseC& a, Complex f) {
    for (int col = 0; col < a.outerSize(); ++col)
      for (SparseC::InnerIterator it(a, col); it; ++it) lu_.add(int(it.row()), col, f * it.value());
  };
  add(q_.K, 1.0);
  add(q_.C, s);
  add(q_.M, s2);
  return lu_.factorLU();
}

void ShiftedFactor::solve(Eigen::VectorXcd& b) const {
  work_.assign(b.data(), b.data() + b.size());
  lu_.solve(work_);
  std::copy(work_.begin(), work_.end(), b.data());
}

namespace {

/// y = Re{(A - sigma B)^-1 B x} for the first-order form of a real quadratic problem (the
/// operator type Spectra's complex-shift solver requires).
class ShiftInvertOp {
 public:
  using Scalar = double;
  explicit ShiftInvertOp(const Quadratic& q)
      : factor_(q), n_(q.size()), C_(q.C.real()), M_(q.M.real()) {
    cz_.resize(n_);
    mz1_.resize(n_);
    mz2_.resize(n_);
    w_.resize(n_);
  }
  Eigen::Index rows() const { return 2 * n_; }
  Eigen::Index cols() const { return 2 * n_; }
  void set_shift(double re, double im) {
    sigma_ = Complex(re, im);
    factor_.factor(sigma_);
  }
  // (A - sigma B) w = B z: w2 = z1 + sigma w1, Q(sigma) w1 = -((C + sigma M) z1 + M z2)
  void perform_op(const double* x, double* y) const {
    const Eigen::Map<const Eigen::VectorXd> z1(x, n_), z2(x + n_, n_);
    cz_.noalias() = C_ * z1;
    mz1_.noalias() = M_ * z1;
    mz2_.noalias() = M_ * z2;
    w_ = -(cz_ + mz2_).cast<Complex>() - sigma_ * mz1_.cast<Complex>();
    factor_.solve(w_);
    Eigen::Map<Eigen::VectorXd>(y, n_) = w_.real();
    Eigen::Map<Eigen::VectorXd>(y + n_, n_) = z1 + (sigma_ * w_).real();
  }

 private:
  ShiftedFactor factor_;
  Eigen::Index n_;
  Eigen::SparseMatrix<double> C_, M_;  // a real problem's C and M (the op works in real numbers)
  Complex sigma_;
  mutable Eigen::VectorXd cz_, mz1_, mz2_;
  mutable Eigen::VectorXcd w_;
};

/// Spectra's implicitly restarted Arnoldi over the real operator, left untransformed: the
/// Ritz values are the operator's theta, mapped back to s by the caller.
class ArnoldiSolver : public Spectra::GenEigsBase<ShiftInvertOp, Spectra::IdentityBOp> {
 public:
  ArnoldiSolver(ShiftInvertOp& op, Eigen::Index nev, Eigen::Index ncv)
      : Spectra::GenEigsBase<ShiftInvertOp, Spectra::IdentityBOp>(op, Spectra::IdentityBOp(), nev, ncv) {}
};

/// theta = 0.5 (1/(s - sigma) + 1/(s - conj sigma)) has two solutions s; the eigenvalue is
/// the one whose residual |Q(s) x| is smaller. A real theta belongs to both s and conj(s) when
/// those are complex (e.g. |s| = |sigma| for an imaginary shift): its Ritz vectors are then real
/// mixtures of the two eigenvectors and cannot tell them apart, so the root with Im s > 0 is
/// returned (its conjugate is the same mode) and Newton's refinement separates the vector.
Complex eigenvalueOfTheta(const Quadratic& q, Complex theta, Complex sigma, const Eigen::VectorXcd& x) {
  const double si = sigma.imag();
  const Complex half = 0.5 / theta, root = 0.5 * std::sqrt(1.0 - 4.0 * si * si * theta * theta) / theta;
  const Complex a = sigma.real() + half + root, b = sigma.real() + half - root;
  if (std::fabs(theta.imag()) <= 1e-9 * std::abs(theta) && std::fabs(a.imag()) > 1e-9 * std::abs(a))
    return a.imag() > 0.0 ? a : b;
  const Eigen::VectorXcd kx = q.K * x, cx = q.C * x, mx = q.M * x;
  const double ra = (kx + a * cx + (a * a) * mx).norm(), rb = (kx + b * cx + (b * b) * mx).norm();
  return ra <= rb ? a : b;
}

}  // namespace

namespace {
bool polishScaled(const Quadratic& q, Eigenpair& e, int max_steps, double tol);
double scaledBackwardError(const Quadratic& q, const Eigenpair& e);
}  // namespace

double shiftInvertMagnitude(Complex s, Complex sigma) {
  return std::abs(0.5 * (1.0 / (s - sigma) + 1.0 / (s - std::conj(sigma))));
}

NearestEigenvalues nearestEigenvalues(const Quadratic& q, Complex sigma, int nev) {
  NearestEigenvalues out;
  const Eigen::Index n2 = 2 * q.size();
  nev = int(std::min<Eigen::Index>(nev, n2 - 2));
  if (nev < 1) return out;
  for (int attempt = 0; attempt < 2 && !out.converged; ++attempt) {
    ShiftInvertOp op(q);
    op.set_shift(sigma.real(), sigma.imag());
    const Eigen::Index ncv = std::min<Eigen::Index>(n2, std::max<Eigen::Index>((2 + attempt) * nev + 1, 20));
    ArnoldiSolver eigs(op, nev, ncv);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000 * (attempt + 1), 1e-11);
    out.converged = eigs.info() == Spectra::CompInfo::Successful;
    const Eigen::VectorXcd theta = eigs.eigenvalues();
    const Eigen::MatrixXcd z = eigs.eigenvectors();
    out.pairs.clear();
    out.theta_min = INFINITY;
    for (Eigen::Index k = 0; k < theta.size(); ++k) {
      const Eigen::VectorXcd x = z.col(k).head(q.size());
      out.pairs.push_back({eigenvalueOfTheta(q, theta(k), sigma, x), x.cwiseProduct(q.scale)});
      out.theta_min = std::min(out.theta_min, std::abs(theta(k)));
    }
  }
  if (!out.converged) out.theta_min = INFINITY;  // nothing certified
  return out;
}

bool polishEigenpair(const Quadratic& q, Eigenpair& physical, int max_steps, double tol) {
  Eigenpair e{physical.s, physical.x.cwiseQuotient(q.scale)};
  const bool ok = polishScaled(q, e, max_steps, tol);
  physical = {e.s, e.x.cwiseProduct(q.scale)};
  return ok;
}

double backwardError(const Quadratic& q, const Eigenpair& physical) {
  return scaledBackwardError(q, {physical.s, physical.x.cwiseQuotient(q.scale)});
}

double roundoffBound(const Quadratic& q, const Eigenpair& physical) {
  const Eigen::VectorXcd x = physical.x.cwiseQuotient(q.scale);
  const Complex s = physical.s;
  const Eigen::VectorXd ax = x.cwiseAbs();
  auto absForm = [&ax](const SparseC& a) {
    double sum = 0.0;
    for (int col = 0; col < a.outerSize(); ++col)
      for (SparseC::InnerIterator it(a, col); it; ++it) sum += ax(it.row()) * std::abs(it.value()) * ax(col);
    return sum;
  };
  const double as = std::abs(s);
  const double num = absForm(q.K) + as * absForm(q.C) + as * as * absForm(q.M);
  const Complex den = x.dot(q.C * x + (2.0 * s) * (q.M * x));
  return std::abs(den) > 0.0 ? 4.0 * 0x1p-53 * num / std::abs(den) : INFINITY;
}

namespace {
double scaledBackwardError(const Quadratic& q, const Eigenpair& e) {
  const Eigen::VectorXcd& x = e.x;
  const Complex s = e.s;
  const Eigen::VectorXcd r = q.K * x + s * (q.C * x) + (s * s) * (q.M * x);
  const double a = std::abs(s);
  const double norm = (q.norm_K + a * q.norm_C + a * a * q.norm_M) * x.norm();
  return norm > 0.0 ? r.norm() / norm : INFINITY;
}

bool polishScaled(const Quadratic& q, Eigenpair& e, int max_steps, double tol) {
  if (scaledBackwardError(q, e) <= 1e-15) return true;  // exact already: Q(s) is singular
  ShiftedFactor f(q);
  const double xn = e.x.squaredNorm();
  if (!(xn > 0.0)) return false;
  const Eigen::VectorXcd w = e.x / xn;  // normalisation: w^H x = 1
  Eigen::VectorXcd u(e.x.size());
  double last = INFINITY;
  for (int it = 0; it < max_steps; ++it) {
    f.factor(e.s);
    u.noalias() = q.C * e.x;
    u.noalias() += (2.0 * e.s) * (q.M * e.x);
    f.solve(u);
    const Complex d = w.dot(u);  // w^H u
    if (!(std::abs(d) > 0.0) || !std::isfinite(std::abs(d))) return false;
    const Complex step = w.dot(e.x) / d;
    e.s -= step;
    e.x = u / d;
    const double rel = std::abs(step) / std::abs(e.s);
    if (rel <= tol) return true;
    // quadratic convergence has ended in round-off (the steps no longer shrink): the pair is
    // as accurate as the matrices allow; the caller verifies its backward error
    if (it >= 2 && rel > 0.25 * last) return rel <= 1e-5;
    last = rel;
  }
  return last <= 1e-5;
}

}  // namespace

}  // namespace whirl::plugins::state_space
