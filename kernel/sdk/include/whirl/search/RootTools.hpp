#pragma once
/// @file RootTools.hpp
/// Root-search building blocks shared by the search plugins (header-only): Brent's
/// bracketed method on a scalar function, and safe scaling of wide-range values.
#include <cmath>
#include <limits>
#include <utility>

#include "whirl/core/WideReal.hpp"

namespace whirl {

/// w * 2^-shift as a double, never 0 or inf unless w is exactly zero (under/overflow is
/// clamped to the smallest/largest normal magnitude, keeping the sign).
inline double clampedScale(const WideReal& w, long shift) {
  if (w.isZero()) return 0.0;
  const double v = w.scaled(shift);
  if (v == 0.0) return std::copysign(std::numeric_limits<double>::min(), w.mantissa);
  if (std::isinf(v)) return std::copysign(std::numeric_limits<double>::max(), w.mantissa);
  return v;
}

/// Brent-Dekker root of g in [a, b] with g(a) = fa, g(b) = fb of opposite signs (or one zero).
/// Stops when the bracket is below 2*(4 eps |x| + xtol). Returns (root, final bracket width).
template <class G>
std::pair<double, double> brentRoot(G&& g, double a, double b, double fa, double fb, double xtol,
                                    int max_iterations = 200) {
  if (fa == 0.0) return {a, 0.0};
  if (fb == 0.0) return {b, 0.0};
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < max_iterations; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::fabs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0.0) return {b, std::fabs(c - b)};
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q; else p = -p;
      if (2.0 * p < std::fmin(3.0 * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = g(b);
  }
  return {b, std::fabs(c - b)};
}

}  // namespace whirl
