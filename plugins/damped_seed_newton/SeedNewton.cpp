// Over 400 lines, with findModes over 80, on purpose for now: issue 16 replaces this search
// (every root verified, window root counts) and splits the file with it.
#include "SeedNewton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>

#include "whirl/core/Error.hpp"
#include "whirl/linalg/NaturalSpline.hpp"
#include "whirl/core/NumberText.hpp"

#include "DeterminantAndCofactors.hpp"

namespace whirl::plugins::seed_newton {

namespace {

const Complex kI(0.0, 1.0);
constexpr double kTwoPi = 6.283185307179586476925286766559;

std::string num(double v, int digits = 7) { return significant(v, digits); }
std::string hz(double nu) { return num(nu / kTwoPi) + " Hz"; }

struct WPair {
  Complex W = 0.0, Wc = 0.0;
};

/// A converged root, in the scaled units used inside the iteration; h = (dW/dnu)/(dW/dc) of the
/// exact undeflated W there.
struct Found {
  double nu = 0.0, c = 0.0, m = 0.0;
  Complex h = 0.0;
};

/// The scaled impedance A0 = Z(nu) / (nu^2 scale) and the scaled pole factor at one frequency:
/// one impedance evaluation, from which W and dW/dc follow for any system damping c.
struct Sample {
  double nu = 0.0;
  Eigen::MatrixXcd A0;
  double p = 1.0;
};

/// Everything one window needs: scaled impedances at the grid points and the deflation.
class Window {
 public:
  Window(const DampedSystem& sys, const std::vector<double>& grid, double rlax) : sys_(sys), nu_(grid), rlax_(rlax) {
    std::vector<DampedImpedance> z;
    for (double nu : grid) z.push_back(sys.impedance(nu));
    double sum = 0.0;
    long cnt = 0;
    shift_ = std::numeric_limits<long>::min();
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const double nu2 = grid[k] * grid[k];
      for (Eigen::Index i = 0; i < z[k].Z.rows(); ++i, ++cnt) sum += std::abs(z[k].Z(i, i)) / nu2;
      if (!z[k].pole_factor.isZero()) shift_ = std::max(shift_, z[k].pole_factor.exponent);
    }
    if (shift_ == std::numeric_limits<long>::min()) shift_ = 0;
    scale_ = cnt > 0 && sum > 0.0 ? sum / double(cnt) : 1.0;
    for (std::size_t k = 0; k < grid.size(); ++k)
      grid_.push_back(Sample{grid[k], z[k].Z / (grid[k] * grid[k] * scale_), z[k].pole_factor.scaled(shift_)});
    work_.resize(grid_.front().A0.rows(), grid_.front().A0.cols());
    det_.resize(int(work_.rows()));
  }

  double scale() const { return scale_; }
  const std::vector<double>& grid() const { return nu_; }
  std::vector<Found>& found() { return found_; }

  /// The exact scaled impedance at nu (one impedance evaluation).
  Sample sample(double nu) const {
    const DampedImpedance z = sys_.impedance(nu);
    return Sample{nu, z.Z / (nu * nu * scale_), z.pole_factor.scaled(shift_)};
  }

  /// W and dW/dc of the undeflated function at (s.nu, c).
  WPair raw(const Sample& s, double c) const {
    work_ = s.A0;
    work_.diagonal().array() -= kI * c / s.nu;
    const DetCofactors d = det_(work_);
    return WPair{s.p * d.det, s.p * (-kI / s.nu) * d.cofactor_trace};
  }

  /// Deflated values at grid point k for system damping c (spec Sec. 7.8).
  WPair at(std::size_t k, double c) const {
    bool guard = false;
    WPair w = deflate(raw(grid_[k], c), nu_[k], c, guard);
    if (!guard) return w;
    // truncation uncertainty: the grid point is (nearly) at a found root; use the symmetric
    // difference in c of the deflated function, which is smooth there
    double d = 0.0;
    for (const auto& f : found_) d = std::max(d, 1e-3 * (std::fabs(f.c) + std::abs(f.h) * f.nu));
    bool g1 = false, g2 = false;
    const WPair a = deflate(raw(grid_[k], c + d), nu_[k], c + d, g1);
    const WPair b = deflate(raw(grid_[k], c - d), nu_[k], c - d, g2);
    return WPair{0.5 * (a.W + b.W), (a.W - b.W) / (2.0 * d)};
  }

  /// dW/dnu of the exact undeflated W at (s.nu, c) by a central difference of relative step
  /// 1e-6 (two impedance evaluations). The exact W carries rounding noise (Level I), so this
  /// slope is good to ~1e-5 relative (measured): enough for Newton steps, not for m_a.
  Complex Wnu(const Sample& s, double c) const {
    const double h = 1e-6 * s.nu;
    return (raw(sample(s.nu + h), c).W - raw(sample(s.nu - h), c).W) / (2.0 * h);
  }

  /// dW/dnu for the reported modal mass and damping ratio: the fourth-order central difference
  /// [8 (W(+d) - W(-d)) - (W(+2d) - W(-2d))] / 12 d with d = 1e-4 nu (four evaluations):
  /// rounding and truncation ~1e-7 relative on the benchmark rotor's close mode pair (1 %
  /// apart), where the two-point slope above is 6e-6 off (docs/performance.md).
  Complex WnuAccurate(const Sample& s, double c) const {
    const double d = 1e-4 * s.nu;
    auto W = [&](double x) { return raw(sample(x), c).W; };
    return (8.0 * (W(s.nu + d) - W(s.nu - d)) - (W(s.nu + 2 * d) - W(s.nu - 2 * d))) / (12.0 * d);
  }

 private:
  /// Division by the exact local linear factor of each found root a (spec Sec. 7.8, the optional
  /// form): g_a = h_a (nu - nu_a) + (c - c_a). It vanishes exactly at (nu_a, c_a) and its zero set
  /// matches W's to first order, so W / g_a stays smooth near the found root. The seed's factor
  /// f_a = [k_a - m_a nu^2 + i (nu_a c_a - nu c)] / nu^2 has the Jacobian ratio c_a / nu_a - 2 i m_a
  /// instead of h_a: when D_a != 0 (non-uniform damping) its zero in complex nu does not cancel W's,
  /// W / f_a gets a near pole/zero pair the grid spline cannot resolve, and the iteration converges
  /// to a spurious root.
  WPair deflate(WPair w, double nu, double c, bool& guard) const {
    for (const auto& f : found_) {
      const Complex ga = f.h * (nu - f.nu) + (c - f.c);
      // truncation uncertainty: the same relative threshold as the seed's |f_a|^2 < 2.5e-8 RLAX |k_a/nu^2|^2
      // (g_a ~ i nu f_a, k_a / nu_a ~ |h_a| nu_a / 2)
      if (std::norm(ga) < 2.5e-8 * rlax_ * std::pow(0.5 * std::abs(f.h) * f.nu, 2)) guard = true;
      w.W /= ga;                      // W / g_a
      w.Wc = (w.Wc - w.W) / ga;       // d(W/g_a)/dc = (W_c - W/g_a) / g_a   (dg_a/dc = 1)
    }
    return w;
  }

  const DampedSystem& sys_;
  std::vector<double> nu_;
  double rlax_;
  double scale_ = 1.0;
  long shift_ = 0;
  std::vector<Sample> grid_;
  std::vector<Found> found_;
  mutable Eigen::MatrixXcd work_;  // A0 - i c / nu I, reused (no allocation per evaluation)
  mutable DeterminantAndCofactors det_;
};

/// Natural splines of Re/Im W and W_c over the grid for the current c.
struct Splines {
  Splines(const Window& w, double c) {
    const auto& g = w.grid();
    std::vector<double> wr, wi, cr, ci;
    for (std::size_t k = 0; k < g.size(); ++k) {
      const WPair p = w.at(k, c);
      wr.push_back(p.W.real());
      wi.push_back(p.W.imag());
      cr.push_back(p.Wc.real());
      ci.push_back(p.Wc.imag());
    }
    Wr = std::make_unique<NaturalSpline>(g, wr);
    Wi = std::make_unique<NaturalSpline>(g, wi);
    Cr = std::make_unique<NaturalSpline>(g, cr);
    Ci = std::make_unique<NaturalSpline>(g, ci);
  }
  Complex W(double x) const { return {(*Wr)(x), (*Wi)(x)}; }
  Complex Wnu(double x) const { return {Wr->derivative(x), Wi->derivative(x)}; }
  Complex Wc(double x) const { return {(*Cr)(x), (*Ci)(x)}; }
  std::unique_ptr<NaturalSpline> Wr, Wi, Cr, Ci;
};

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

// Longer than 80 lines, kept whole for now: issue 16 ("damped modes and root searches that never
// mislead") replaces this search by one that verifies every root and counts the roots of a
// window; it is split then, not before (splitting the code about to be replaced is churn).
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

  // Polishing on the exact impedance from (nu, c) with the initial slope h = W_nu/W_c (exact
  // or the spline's); on success nu, c and `at` (the exact impedance there) are the root.
  auto polishExact = [&](double& nu, double& c, Complex h, bool h_exact, Sample& at) {
    // Damped Newton steps on the exact undeflated W(nu, c) (Deuflhard's natural monotonicity
    // test). dW/dc is exact at every point (cofactor trace); dW/dnu starts as the spline's and
    // is then the secant through the last two exact impedances, both taken at the current c
    // (W depends on c in closed form, so the previous impedance is re-used without a new
    // evaluation): one impedance evaluation per step, convergence of order ~1.6. A trial
    // point is accepted when its simplified correction (same Jacobian) is below (1 - lambda/4)
    // times the step; otherwise dW/dnu is first refreshed by a central difference (2
    // evaluations) and then the step is halved (lambda = 1/2, 1/4, ... 1/64). This keeps
    // the iteration from jumping away from a heavily damped or closely spaced root when the
    // spline's root or Jacobian is far off (coarse or wide window).
    bool ok = false;
    Sample cur = at;
    WPair e = w.raw(cur, c);
    // Newton correction for the residual W with the Jacobian (dW/dnu, dW/dc) = Wc (jac, 1)
    auto stepOf = [&](const Complex& W, const Complex& Wc, const Complex& jac, double at_nu, double& dnu, double& dc) {
      const Complex r = W / Wc;
      dnu = -r.imag() / jac.imag();
      dc = -r.real() - jac.real() * dnu;
      return std::hypot(dnu / at_nu, dc / (std::fabs(c) + std::abs(jac) * at_nu));
    };
    double dnu = 0.0, dc = 0.0;
    double size = stepOf(e.W, e.Wc, h, cur.nu, dnu, dc);
    for (int it = 0; it < 40 && !ok; ++it) {
      if (e.W == Complex(0.0) || size <= 1e-13) {
        ok = true;
        break;
      }
      double lambda = 1.0;
      bool accepted = false;
      Sample trial;
      WPair et;
      double ct = c;
      while (!accepted) {
        const double nt = cur.nu + lambda * dnu;
        ct = c + lambda * dc;
        double dnu_b = 0.0, dc_b = 0.0, size_b = std::numeric_limits<double>::infinity();
        if (nt > lo * (1 - 1e-12) && nt < hi * (1 + 1e-12)) {
          trial = w.sample(nt);
          et = w.raw(trial, ct);
          size_b = et.W == Complex(0.0) ? 0.0 : stepOf(et.W, e.Wc, h, cur.nu, dnu_b, dc_b);  // simplified correction
        }
        if (size_b <= (1.0 - 0.25 * lambda) * size) {
          accepted = true;
        } else if (size <= 1e-9) {
          ok = true;  // no further decrease below ~1e-9: the rounding level of the exact W
          break;
        } else if (!h_exact) {
          h = w.Wnu(cur, c) / e.Wc;
          h_exact = true;
          if (h.imag() == 0.0) break;
          size = stepOf(e.W, e.Wc, h, cur.nu, dnu, dc);
          lambda = 1.0;
        } else if (lambda > 1.0 / 64.0) {
          lambda *= 0.5;
        } else {
          break;
        }
      }
      if (!accepted) break;
      const double step = lambda * size;
      // secant dW/dnu at the new c through the previous and the new impedance
      const Complex hs = (et.W - w.raw(cur, ct).W) / (trial.nu - cur.nu) / et.Wc;
      const bool usable = std::fabs(trial.nu - cur.nu) > 1e-9 * trial.nu && hs.imag() != 0.0 &&
                          std::isfinite(hs.real()) && std::isfinite(hs.imag());
      if (usable) {
        h = hs;
        h_exact = false;
      }
      cur = std::move(trial);
      c = ct;
      e = et;
      size = stepOf(e.W, e.Wc, h, cur.nu, dnu, dc);
      if (step <= 1e-11) ok = true;  // the accepted step was already at the rounding level
      if (!ok && size > 0.5 * step && size > 1e-9) {
        // not contracting: the secant (or spline) slope is off; take Newton's from here
        h = w.Wnu(cur, c) / e.Wc;
        h_exact = true;
        if (h.imag() == 0.0) break;
        size = stepOf(e.W, e.Wc, h, cur.nu, dnu, dc);
      }
    }
    if (ok) {
      nu = cur.nu;
      at = std::move(cur);
    }
    return ok;
  };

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
          out.warnings.push_back("root " + std::to_string(root) + ": " + from + " lies outside the window " +
                                 window_text + "; skipped");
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
      out.warnings.push_back("root " + std::to_string(root) + " from the " + from + ": " + got.message);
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
      if (rescued) {
        out.warnings.push_back("root " + std::to_string(root) + ": found at " + hz(nu) +
                               " by damped Newton steps on the exact impedance from the same start after the "
                               "splined iteration failed (error estimate: the last correction)");
        error = std::fabs(nu - start_nu) * 1e-12;
      }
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
      if (!ok) {
        out.warnings.push_back("root " + std::to_string(root) + " at " + hz(nu_s) +
                               ": polishing on the exact impedance did not converge; the spline root is "
                               "reported (its error estimate is the spline's)");
        nu = nu_s;
        c = c_s;
      } else {
        error = std::fabs(nu - nu_s);
      }
    }
    const WPair e = w.raw(at_root, c);
    const Complex h = w.WnuAccurate(at_root, c) / e.Wc;
    const double m = -0.5 * h.imag();
    bool duplicate = false;
    for (const auto& f : w.found())
      duplicate = duplicate || std::fabs(f.nu - nu) <= 1e-8 * nu;
    if (duplicate) {
      out.warnings.push_back("root " + std::to_string(root) + " converged to the already found root at " + hz(nu) +
                             " (deflation incomplete); search in this window stopped");
      break;
    }
    w.found().push_back({nu, c, m, h});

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
    mode.error_estimate = error;
    mode.iterations = got.iterations;
    if (!(m > 0.0))
      out.warnings.push_back("root " + std::to_string(root) + " at " + hz(nu) + " has a non-positive modal mass m_a = " +
                             num(mode.modal_mass) +
                             " (the impedance rises with frequency there, e.g. a gyroscopically dominated mode): "
                             "zeta = c_a / (2 m_a nu_a) keeps the physical sign, the seed's rule 'c_a > 0 stable' "
                             "does not hold for it");
    // mode shape: null vector of Zhat - i c / nu I at the root (spec Sec. 7.10)
    Eigen::MatrixXcd A = at_root.A0;
    A.diagonal().array() -= kI * c / at_root.nu;
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(A, Eigen::ComputeFullV);
    Eigen::VectorXcd v = svd.matrixV().col(A.cols() - 1);
    const Eigen::Index ref = referenceRow(sys.dofs(), v);
    if (std::abs(v(ref)) > 0.0) v /= v(ref);
    mode.shape = v;
    out.modes.push_back(mode);
  }
  if (int(out.modes.size()) < win.modes)
    out.warnings.push_back("found " + std::to_string(out.modes.size()) + " of the " + std::to_string(win.modes) +
                           " modes sought in " + window_text);
  std::sort(out.modes.begin(), out.modes.end(), [](const DampedMode& a, const DampedMode& b) { return a.nu < b.nu; });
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
