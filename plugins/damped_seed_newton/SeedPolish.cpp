// The damped Newton polish on the exact impedance (moved out of SeedNewton.cpp unchanged).
#include "SeedWindow.hpp"

namespace whirl::plugins::seed_newton {

// Polishing on the exact impedance from (nu, c) with the initial slope h = W_nu/W_c (exact
// or the spline's); on success nu, c and `at` (the exact impedance there) are the root.
bool polishExact(const Window& w, double lo, double hi, double& nu, double& c, Complex h, bool h_exact, Sample& at) {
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
}

}  // namespace whirl::plugins::seed_newton
