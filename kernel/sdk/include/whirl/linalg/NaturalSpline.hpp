#pragma once
/// @file NaturalSpline.hpp
/// Natural cubic spline (seed spec Sec. 9): C2 through (x_n, y_n) on a non-uniform grid,
/// vanishing second derivative at both ends, second derivatives from the tridiagonal system.
/// Evaluation outside [x_0, x_{n-1}] is an error (no extrapolation).
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl {

class WHIRL_API NaturalSpline {
 public:
  /// n >= 2 strictly increasing x. InputError otherwise.
  NaturalSpline(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const;
  double derivative(double x) const;
  /// All roots in [x_0, x_{n-1}], ascending (a root on a knot is reported once).
  std::vector<double> roots() const;
  /// Roots inside interval i, [x_i, x_{i+1}].
  std::vector<double> roots(int interval) const;
  /// Local minima (stationary points with positive curvature) inside the range.
  std::vector<double> minima() const;

  const std::vector<double>& knots() const { return x_; }

 private:
  int interval(double x) const;
  double value(int i, double t) const;
  double slope(int i, double t) const;
  std::vector<double> x_, y_, k_;  // k_ = second derivatives
};

}  // namespace whirl
