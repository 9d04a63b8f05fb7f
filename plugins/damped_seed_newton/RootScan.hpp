#pragma once
/// @file RootScan.hpp
/// The completeness scan of a seed window (issue 16 item 2). W(nu, c) = p det(Zhat(nu) - i c/nu I)
/// vanishes for a real c exactly where an eigenvalue lambda_j(nu) of the scaled impedance
/// Zhat = Z / (nu^2 s) is purely imaginary, and then c = nu Im lambda_j. The scan samples the
/// eigenvalues of Zhat over the window (the grid, filled to steps of at most 10 %), follows each
/// branch from point to point (nearest eigenvalue), bisects a step where a branch moved more than
/// its distance from the imaginary axis (two crossings could hide there) or the pairing is
/// ambiguous across the axis or branches cross in both directions, and solves each order
/// statistic of Re lambda (k-th smallest, continuous where branches swap) that changes sign by
/// regula falsi (Illinois) to 1e-10 relative (the polish on the exact W finishes it).
/// A sign change through a pole of Z (|Re lambda| grows while the bracket shrinks) is no root.
#include <string>
#include <vector>

#include "SeedWindow.hpp"

namespace whirl::plugins::seed_newton {

/// A start for the polish: a zero of Re lambda_j(nu) and its c = nu Im lambda_j.
struct ScanRoot {
  double nu = 0.0, c = 0.0;
};

struct ScanResult {
  std::vector<ScanRoot> roots;  ///< ascending in nu
  /// The nearest zero of Re lambda_j outside the window extrapolated linearly in 1/nu^2 from the
  /// branches at each edge (0 if none within a factor 10 of the edge): where a missed root may lie.
  double below = 0.0, above = 0.0;
  int evaluations = 0;
};

ScanResult scanWindow(const Window& w);

}  // namespace whirl::plugins::seed_newton
