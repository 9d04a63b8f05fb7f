#pragma once
/// @file RootCheck.hpp
/// Verification of a converged seed root (nu, c) before it is reported (issue 16 item 2): it
/// lies in the window, one Newton step on the exact W with the accurate Jacobian moves it by
/// less than a tolerance in nu (relative) and in zeta (absolute), and the damped impedance
/// Zhat - i c/nu I is numerically singular there (its smallest singular value relative to the
/// norm of Zhat plus |c/nu|).
#include <string>

#include "SeedWindow.hpp"

namespace whirl::plugins::seed_newton {

/// Tolerances of the verification (docs/damped.md, seed_newton).
struct CheckTolerances {
  double stable = 1e-8;     ///< max(|dnu|/nu, |dzeta|) of the Newton correction, zeta >= 0
  double unstable = 1e-10;  ///< the same for a root that would be labelled unstable (zeta < 0)
  double singular = 1e-7;   ///< sigma_min(Zhat - i c/nu I) / (sigma_max(Zhat) + |c/nu|)
};

struct RootCheck {
  bool ok = false;
  double rel_nu = 0.0;    ///< |dnu| / nu of the exact Newton correction at the root
  double d_zeta = 0.0;    ///< |dc| / (2 |m_a| nu): the correction of zeta
  double singular = 0.0;  ///< sigma_min(Zhat - i c/nu I) / (sigma_max(Zhat) + |c/nu|)
  double dnu = 0.0;       ///< the correction of nu [rad/s] (the error estimate's floor)
  double zeta = 0.0;      ///< c / (2 m_a nu) with the accurate m_a
  Complex h = 0.0;        ///< (dW/dnu) / (dW/dc) at the root (four-point dW/dnu)
  std::string why;        ///< empty when ok
};

/// Checks the root (nu, c) of the exact undeflated W in [lo, hi]; `at` is the exact sample at nu.
RootCheck checkRoot(const Window& w, double lo, double hi, double nu, double c, const Sample& at,
                    const CheckTolerances& tol = {});

}  // namespace whirl::plugins::seed_newton
