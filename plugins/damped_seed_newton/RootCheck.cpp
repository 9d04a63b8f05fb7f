// Verification of a seed root before it is reported (RootCheck.hpp).
#include "RootCheck.hpp"

namespace whirl::plugins::seed_newton {

namespace {

std::string sci(double v) { return significant(v, 2); }

/// sigma_min(Zhat - i c/nu I) / (sigma_max(Zhat) + |c/nu|): the relative distance of the damped
/// impedance from a singular matrix (also for one DOF, where sigma_min / sigma_max is always 1).
double singularRatio(const Sample& at, double c) {
  Eigen::MatrixXcd A = at.A0;
  const double norm = Eigen::JacobiSVD<Eigen::MatrixXcd>(A).singularValues()(0) + std::fabs(c / at.nu);
  A.diagonal().array() -= kI * c / at.nu;
  const auto s = Eigen::JacobiSVD<Eigen::MatrixXcd>(A).singularValues();
  return norm > 0.0 ? s(s.size() - 1) / norm : 1.0;
}

}  // namespace

RootCheck checkRoot(const Window& w, double lo, double hi, double nu, double c, const Sample& at,
                    const CheckTolerances& tol) {
  RootCheck out;
  if (!(nu >= lo * (1 - 1e-12) && nu <= hi * (1 + 1e-12)) || !std::isfinite(c)) {
    out.why = "outside the window";
    return out;
  }
  const WPair e = w.raw(at, c);
  if (!(std::abs(e.Wc) > 0.0) || !std::isfinite(std::abs(e.W))) {
    out.why = "dW/dc vanishes (no damping sensitivity: not a root of an eigenvalue branch)";
    return out;
  }
  const Complex h = w.WnuAccurate(at, c) / e.Wc, r = e.W / e.Wc;
  const double m = -0.5 * h.imag();
  out.h = h;
  if (!(std::fabs(m) > 0.0) || !std::isfinite(m)) {
    out.why = "the modal mass m_a vanishes (a fold of W: the Newton correction is undefined)";
    return out;
  }
  out.dnu = -r.imag() / h.imag();
  const double dc = -r.real() - h.real() * out.dnu;
  out.rel_nu = std::fabs(out.dnu) / nu;
  out.d_zeta = std::fabs(dc) / (2.0 * std::fabs(m) * nu);
  out.zeta = c / (2.0 * m * nu);
  out.singular = singularRatio(at, c);
  const double limit = out.zeta < 0.0 ? tol.unstable : tol.stable;
  const double step = std::max(out.rel_nu, out.d_zeta);
  if (!(step <= limit))
    out.why = "not converged: the exact Newton correction is " + sci(out.rel_nu) + " in nu (relative), " +
              sci(out.d_zeta) + " in zeta (limit " + sci(limit) + (out.zeta < 0.0 ? " for an unstable root)" : ")");
  else if (!(out.singular <= tol.singular))
    out.why = "the damped impedance is not singular there (sigma_min/norm " + sci(out.singular) + ")";
  out.ok = out.why.empty();
  return out;
}

}  // namespace whirl::plugins::seed_newton
