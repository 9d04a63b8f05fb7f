// From verified roots to reported modes (SeedReport.hpp).
#include "SeedReport.hpp"

namespace whirl::plugins::seed_newton {

std::string describe(double nu, const RootCheck& chk) {
  return hz(nu) + (std::isfinite(chk.zeta) && chk.zeta != 0.0 ? " (zeta " + num(chk.zeta, 3) + ")" : "");
}

namespace {

/// (nu, c) is a root already found: within 1e-7 in nu and 1e-6 of the root's critical damping
/// scale 2 |m_a| nu in c.
bool known(const std::vector<Root>& roots, double nu, double c) {
  for (const Root& r : roots)
    if (std::fabs(r.nu - nu) <= 1e-7 * nu && std::fabs(r.c - c) <= 1e-6 * (std::fabs(r.c) + std::fabs(r.h.imag()) * r.nu))
      return true;
  return false;
}

}  // namespace

void scanRoots(const Window& w, double lo, double hi, std::vector<Root>& roots, std::vector<std::string>& dropped,
               ScanResult& scan) {
  scan = scanWindow(w);
  for (const ScanRoot& s : scan.roots) {
    if (known(roots, s.nu, s.c)) continue;
    Sample at = w.sample(s.nu);
    const WPair e = w.raw(at, s.c);
    if (!(std::abs(e.Wc) > 0.0)) continue;  // no damping sensitivity: the check below could not judge it
    const Complex h = w.Wnu(at, s.c) / e.Wc;
    if (h.imag() == 0.0) continue;
    double nu = s.nu, c = s.c;
    if (!polishExact(w, lo, hi, nu, c, h, true, at)) {
      nu = s.nu, c = s.c;  // the scan's own root is checked
      at = w.sample(nu);
    }
    const RootCheck chk = checkRoot(w, lo, hi, nu, c, at);
    if (!chk.ok) {
      dropped.push_back(describe(nu, chk) + ": " + chk.why);
      continue;
    }
    if (known(roots, nu, c)) continue;
    roots.push_back({nu, c, std::max(std::fabs(nu - s.nu), std::fabs(chk.dnu)), 0, chk.h, std::move(at)});
  }
}

DampedMode makeMode(const DampedSystem& sys, const Window& w, const Root& r, std::vector<std::string>& warnings) {
  const double s0 = w.scale(), nu = r.nu, c = r.c;
  const Complex h = r.h;
  const double m = -0.5 * h.imag();
  DampedMode mode;
  mode.nu = nu;
  mode.spin = sys.spin(nu);
  mode.system_damping = c * s0;
  mode.modal_mass = m * s0;
  mode.zeta = c / (2.0 * m * nu);
  mode.d_check = (c / nu - h.real()) / (2.0 * h.imag());
  mode.log_decrement = logDecrement(mode.zeta);
  mode.eigenvalue = std::fabs(mode.zeta) < 1.0 ? nu * Complex(-mode.zeta, std::sqrt(1.0 - mode.zeta * mode.zeta))
                                               : Complex(-mode.zeta * nu, 0.0);
  mode.error_estimate = r.error;
  mode.iterations = r.iterations;
  if (!(m > 0.0))
    warnings.push_back("the root at " + hz(nu) + " has a non-positive modal mass m_a = " + num(mode.modal_mass) +
                       " (the impedance rises with frequency there, e.g. a gyroscopically dominated mode): "
                       "zeta = c_a / (2 m_a nu_a) keeps the physical sign, the seed's rule 'c_a > 0 stable' "
                       "does not hold for it");
  // mode shape: null vector of Zhat - i c / nu I at the root (spec Sec. 7.10)
  Eigen::MatrixXcd A = r.at.A0;
  A.diagonal().array() -= kI * c / r.at.nu;
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(A, Eigen::ComputeFullV);
  Eigen::VectorXcd v = svd.matrixV().col(A.cols() - 1);
  const Eigen::Index ref = referenceRow(sys.dofs(), v);
  if (std::abs(v(ref)) > 0.0) v /= v(ref);
  mode.shape = v;
  return mode;
}

std::string summaryWarning(const std::string& window, int found, int sought, const std::vector<std::string>& dropped,
                           const std::vector<std::string>& notes, const ScanResult& scan) {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  if (found < sought) {
    std::string where;
    if (scan.below > 0.0) where = "below the window near " + hz(scan.below);
    if (scan.above > 0.0) where += (where.empty() ? "" : " and ") + std::string("above it near ") + hz(scan.above);
    add("found " + std::to_string(found) + " of the " + std::to_string(sought) +
        " modes sought in " + window + "; the scan of the impedance's eigenvalues finds no further root there" +
        (where.empty() ? std::string(" and none just outside it")
                       : "; an eigenvalue branch extrapolates to a root " + where + " (not verified): widen the window there"));
  }
  if (!dropped.empty()) {
    std::string list;
    for (const auto& d : dropped) list += (list.empty() ? "" : ", ") + d;
    add(std::string(dropped.size() == 1 ? "a converged candidate is" : "converged candidates are") +
        " not a verified root and not reported: " + list);
  }
  for (const auto& n : notes) add(n);
  return out;
}

}  // namespace whirl::plugins::seed_newton
