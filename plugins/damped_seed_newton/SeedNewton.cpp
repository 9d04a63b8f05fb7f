// The seed's damped eigen iteration (spline Newton in (nu, c), deflation) and the window's
// search: the seed's roots first, then the completeness scan (RootScan.cpp); every root is
// verified (RootCheck.cpp) before it is reported.
#include "SeedNewton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "whirl/core/Error.hpp"

#include "SeedReport.hpp"

namespace whirl::plugins::seed_newton {

namespace {

/// The seed's start logic (spec Sec. 7.9): the lowest local minimum of the residue spline at
/// c = 0 inside the window, else the interior grid point of least residue, else the
/// geometric mean of the window. The residue is splined as log |W| (the seed's
/// log10(10 |W|^2 + 1) depends on the unit system; see docs/damped.md).
double startFrequency(const Window& w) {
  const auto& g = w.grid();
  std::vector<double> y;
  for (std::size_t k = 0; k < g.size(); ++k) y.push_back(std::log(std::abs(w.at(k, 0.0).W) + 1e-300));
  const NaturalSpline s(g, y);
  double best = std::numeric_limits<double>::infinity(), at = -1.0;
  for (double x : s.minima()) {
    if (x <= g.front() || x >= g.back()) continue;
    const double v = s(x);
    if (v < best) {
      best = v;
      at = x;
    }
  }
  if (at > 0.0) return at;
  std::size_t kmin = 0;
  for (std::size_t k = 1; k < y.size(); ++k)
    if (y[k] < y[kmin]) kmin = k;
  if (kmin > 0 && kmin + 1 < y.size()) return g[kmin];
  return std::sqrt(g.front() * g.back());
}

struct Outcome {
  bool ok = false;
  bool oscillated = false;  ///< failed by oscillation or the iteration limit (not by leaving the window)
  double nu = 0.0, c = 0.0;
  int iterations = 0;
  std::string message;
};

}  // namespace

// Still longer than 80 lines: the seed's splined iteration (`iterate`) and its root loop are kept
// as they were so that the roots they find keep their numbers (goldens); what issue 16 added -
// verification, completeness scan, modes and the summary warning - lives in RootCheck.cpp,
// RootScan.cpp and SeedReport.cpp. Splitting `iterate` into a class is left for later.
DampedSearchResult SeedNewton::findModes(const DampedSystem& sys, const DampedWindow& win) const {
  DampedSearchResult out;
  const auto& g = win.grid;
  if (g.size() < 3) throw InputError("seed_newton: a window needs at least 3 grid points (the seed uses 4-11)");
  for (std::size_t k = 1; k < g.size(); ++k)
    if (!(g[k] > g[k - 1]) || !(g[0] > 0.0)) throw InputError("seed_newton: the window grid must be positive and increasing");
  if (win.modes < 1) throw InputError("seed_newton: the number of modes sought must be >= 1");

  const double rlax = std::pow(10.0, std::abs(o_.islo));
  const double slow = std::pow(2.0, std::min(o_.islo, 0));
  const double tol = o_.tolerance * rlax;
  Window w(sys, g, rlax);
  const double s0 = w.scale();
  const double lo = g.front(), hi = g.back();
  const std::string window_text = "[" + hz(lo) + ", " + hz(hi) + "]";

  auto iterate = [&](int root, double nu0, double c0, std::vector<DampedIteration>& rec) {
    Outcome res;
    double nu = nu0, c = c0;
    double r_prev = std::numeric_limits<double>::infinity();
    bool decreased = false;
    int oscillations = 0, restarts = 0;
    double start_nu = -1.0;
    for (int it = 1; it <= o_.max_iterations; ++it) {
      const Splines s(w, c);
      const Complex W = s.W(nu), Wnu = s.Wnu(nu), Wc = s.Wc(nu);
      DampedIteration step;
      step.root = root;
      step.iteration = it;
      step.nu = nu;
      step.c = c * s0;
      step.residue = std::norm(W);
      res.iterations = it;
      res.nu = nu;
      res.c = c;
      if (Wc == Complex(0.0)) {
        res.message = "dW/dc vanishes at " + hz(nu) + " (no damping sensitivity: degenerate window)";
        rec.push_back(step);
        return res;
      }
      const Complex r = W / Wc, h = Wnu / Wc;
      const double m = -0.5 * h.imag();
      step.modal_mass = m * s0;
      step.zeta = m != 0.0 ? c / (2.0 * m * nu) : std::numeric_limits<double>::quiet_NaN();
      step.d_check = h.imag() != 0.0 ? (c / nu - h.real()) / (2.0 * h.imag()) : std::numeric_limits<double>::quiet_NaN();
      if (W == Complex(0.0)) {
        step.event = "converged (zero residue)";
        rec.push_back(step);
        res.ok = true;
        return res;
      }
      if (h.imag() == 0.0) {
        res.message = "Im(dW/dnu / dW/dc) vanishes at " + hz(nu) + ": the frequency step is undefined";
        rec.push_back(step);
        return res;
      }
      double dnu = -r.imag() / h.imag();
      double dc = -r.real() - h.real() * dnu;
      const double crit = 2.0 * std::fabs(m) * nu;  // critical-damping scale of the mode
      const bool small = std::fabs(dnu) <= tol * nu && std::fabs(dc) <= tol * (std::fabs(c) + crit);
      if (it >= 2 && small) {
        step.event = "converged";
        rec.push_back(step);
        res.ok = true;
        return res;
      }
      // oscillation guard: the residue rises again after having decreased
      if (step.residue > r_prev && decreased) {
        if (++oscillations >= 4) {
          step.event = "oscillates";
          rec.push_back(step);
          res.oscillated = true;
          res.message = "the iteration oscillates (4 residue increases) near " + hz(nu) +
                        "; shift the window " + (dnu < 0.0 ? "lower" : "higher") + " or narrow it";
          return res;
        }
      }
      if (step.residue < r_prev) decreased = true;
      r_prev = step.residue;
      // damping-step limiter (unit-free form of the seed's |dc| >= 100 rule): a step of more
      // than 0.5 in zeta is cut back while the step is large
      const double e0 = (dnu * dnu + dc * dc) / (nu * nu + c * c + crit * crit);
      if (crit > 0.0 && std::fabs(dc) > 0.5 * crit && e0 > 1e-3) dc *= 0.5 * crit / std::fabs(dc);
      dc *= slow;
      const double nu_new = nu + dnu;
      if (nu_new < lo || nu_new > hi) {
        const bool low = nu_new < lo;
        const double bound = low ? lo : hi;
        if (nu != bound) {
          dc *= (bound - nu) / dnu;
          step.event = low ? "lower-bound reset" : "upper-bound reset";
          step.dnu = bound - nu;
          step.dc = dc * s0;
          nu = bound;
          c += dc;
        } else {
          if (++restarts > o_.max_bound_restarts) {
            step.event = low ? "left window (below)" : "left window (above)";
            rec.push_back(step);
            res.message = std::string("the iteration leaves the window at its ") + (low ? "lower" : "upper") +
                          " bound " + hz(bound) + " (" + std::to_string(restarts - 1) +
                          " restarts): no root it can reach in " + window_text + " from this start; its steps point " +
                          (low ? "below" : "above") + " the window (where a root may lie: not verified; a root " +
                          "inside may still be missed): widen or narrow the window, or give a start";
            return res;
          }
          if (start_nu < 0.0) start_nu = startFrequency(w);
          step.event = "restart at the start frequency";
          step.dnu = start_nu - nu;
          step.dc = 0.0;
          nu = start_nu;
        }
      } else {
        step.dnu = dnu;
        step.dc = dc * s0;
        nu = nu_new;
        c += dc;
      }
      rec.push_back(step);
    }
    res.oscillated = true;
    res.message = "no convergence in " + std::to_string(o_.max_iterations) + " iterations (last " + hz(res.nu) +
                  ", c = " + num(res.c * s0) + " N*s/m, residue " + num(r_prev, 3) + ")";
    return res;
  };

  auto polishExact = [&](double& nu, double& c, Complex h, bool h_exact, Sample& at) {
    return seed_newton::polishExact(w, lo, hi, nu, c, h, h_exact, at);
  };

  std::vector<Root> roots;          // verified roots, with the exact sample there
  std::vector<std::string> dropped;  // converged candidates that failed the verification
  std::vector<std::string> notes;    // user starts that did not converge
  ScanResult scan;
  std::size_t next_start = 0;
  for (int root = 1; root <= win.modes; ++root) {
    Outcome got;
    bool user = false;
    double start_nu = 0.0, start_c = 0.0;
    std::vector<DampedIteration> rec;
    while (true) {
      double nu0 = 0.0, c0 = 0.0;
      std::string from;
      if (next_start < win.starts.size()) {
        user = true;
        nu0 = win.starts[next_start].nu;
        c0 = win.starts[next_start].c / s0;
        from = "user start " + std::to_string(next_start + 1) + " (" + hz(nu0) + ", c = " +
               num(win.starts[next_start].c) + " N*s/m)";
        ++next_start;
        if (nu0 < lo || nu0 > hi) {
          notes.push_back(from + " lies outside the window; skipped");
          continue;
        }
      } else if (user) {
        break;  // user starts exhausted
      } else {
        nu0 = startFrequency(w);
        from = "internal start (" + hz(nu0) + ", c = 0)";
      }
      start_nu = nu0;
      start_c = c0;
      got = iterate(root, nu0, c0, rec);
      if (got.ok) break;
      if (user) notes.push_back(from + ": " + got.message);  // internal starts: the scan takes over
      if (!user) break;  // internal starts: the first failure ends the search in this window
    }
    if (win.record) out.record.insert(out.record.end(), rec.begin(), rec.end());
    double nu = got.nu, c = got.c;
    double error = 0.0;
    Sample at_root;
    bool rescued = false;
    if (!got.ok && got.oscillated && o_.polish) {
      // Rescue (not in the seed): near a fold of W(nu, c) - two eigenvalue branches of the
      // impedance nearly meeting, so Im h changes sign close to the root (closely spaced coupled
      // modes) - the splined Newton steps overshoot across the fold and oscillate. The damped
      // Newton on the exact W (exact slope, monotonicity test) from the same start converges.
      nu = start_nu;
      c = start_c;
      at_root = w.sample(nu);
      const WPair e0 = w.raw(at_root, c);
      const Complex h0 = w.Wnu(at_root, c) / e0.Wc;
      rescued = h0.imag() != 0.0 && e0.Wc != Complex(0.0) && polishExact(nu, c, h0, true, at_root);
      if (rescued) error = std::fabs(nu - start_nu) * 1e-12;  // the verification's correction below
    }
    if (!got.ok && !rescued) break;

    // the converged root on the splines; its SDOF parameters
    const Complex h_spline = [&] {
      if (rescued) return Complex(0.0, 1.0);  // not used
      const Splines s(w, c);
      return s.Wnu(nu) / s.Wc(nu);
    }();
    if (!rescued) at_root = w.sample(nu);  // the exact impedance at the reported root (to ~1e-13 in nu)
    if (rescued) {
      // polished already
    } else if (!o_.polish) {
      // one Newton step on the exact function (spline Jacobian) estimates the spline's error
      const WPair e = w.raw(at_root, c);
      error = std::fabs((e.W / e.Wc).imag() / h_spline.imag());
    } else {
      const double nu_s = nu, c_s = c;
      const bool ok = polishExact(nu, c, h_spline, false, at_root);
      if (!ok) {  // the spline root is verified below (and dropped, unless it is a root)
        nu = nu_s;
        c = c_s;
      } else {
        error = std::fabs(nu - nu_s);
      }
    }
    const RootCheck chk = checkRoot(w, lo, hi, nu, c, at_root);
    if (!chk.ok) {
      dropped.push_back(describe(nu, chk) + ": " + chk.why);
      break;  // not deflated: the next internal start would find it again
    }
    bool duplicate = false;
    for (const auto& f : w.found()) duplicate = duplicate || std::fabs(f.nu - nu) <= 1e-8 * nu;
    if (duplicate) break;  // deflation incomplete: the scan takes over
    w.found().push_back({nu, c, -0.5 * chk.h.imag(), chk.h});
    roots.push_back({nu, c, std::max(error, std::fabs(chk.dnu)), got.iterations, chk.h, std::move(at_root)});
  }
  scanRoots(w, lo, hi, roots, dropped, scan);
  std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return a.nu < b.nu; });
  for (const Root& r : roots) out.modes.push_back(makeMode(sys, w, r, out.warnings));
  const std::string summary = summaryWarning(window_text, int(out.modes.size()), win.modes, dropped, notes, scan);
  if (!summary.empty()) out.warnings.push_back(summary);
  return out;
}

void register_into(Registry& registry) {
  ParamSchema s;
  s.integer("max_iterations", 20, "Newton iterations allowed per root (the seed: 20)", 2, 1000);
  s.integer("islo", 0, "the seed's ISLO: > 0 loosens the convergence test by 10^ISLO, < 0 also halves damping steps",
            -3, 3);
  s.real("tolerance", 1e-10, Quantity::Dimensionless,
         "relative frequency and damping step at convergence (times 10^|ISLO|)", 1e-15, 1e-2);
  s.boolean("polish", true, "refine each root by Newton steps on the exact impedance (not in the seed)");
  s.integer("max_bound_restarts", 3, "restarts allowed after the iteration leaves the window at a bound", 0, 20);
  registry.add<DampedEigenStrategy>(
      "seed_newton",
      "the seed's two-parameter Newton-Raphson on frequency and uniform system damping (splined W, deflation)",
      std::move(s), [](const ParamSet& p) {
        Options o;
        o.max_iterations = int(p.integer("max_iterations"));
        o.islo = int(p.integer("islo"));
        o.tolerance = p.real("tolerance");
        o.polish = p.boolean("polish");
        o.max_bound_restarts = int(p.integer("max_bound_restarts"));
        return std::make_unique<SeedNewton>(o);
      });
}

}  // namespace whirl::plugins::seed_newton
