#pragma once
/// @file WindowCover.hpp
/// Which part of a frequency window a set of shift-and-invert solves has searched.
///
/// The region searched is every eigenvalue s = |s| (-zeta + i sqrt(1 - zeta^2)) with |s| in
/// [lo, hi] and |zeta| <= zeta_max (stable and unstable). A solve at shift sigma that found
/// its eigenvalues down to the operator magnitude theta_min has found every eigenvalue whose
/// magnitude shiftInvertMagnitude(s, sigma) exceeds theta_min (that is what the Arnoldi
/// iteration with the largest-magnitude selection converges to): those points are covered.
/// Coverage is tracked on a polar grid of test points (|s| steps of at most 2 %, zeta steps
/// of 0.05) with a 5 % margin on theta.
#include <optional>
#include <utility>
#include <vector>

#include "whirl/core/Types.hpp"

namespace whirl::plugins::state_space {

class WindowCover {
 public:
  WindowCover(double lo, double hi, double zeta_max);
  /// Mark what a solve at `sigma` that found everything above `theta_min` covers.
  void cover(Complex sigma, double theta_min);
  bool complete() const;
  /// Where the next shift goes: first the centre of a narrow window (hi <= 3 lo); then just
  /// above the lowest uncovered |s| on the imaginary axis,
  /// or on the uncovered point itself when only heavily damped points are left there; none
  /// when everything is covered.
  std::optional<Complex> nextShift() const;
  /// The |s| range [rad/s] holding uncovered points (for a warning).
  std::pair<double, double> uncoveredRange() const;

 private:
  struct Point {
    Complex s;
    double zeta;
    bool covered;
  };
  double lo_, hi_;
  int solves_ = 0;
  std::vector<Point> points_;  // by |s| ascending, then |zeta| ascending
};

}  // namespace whirl::plugins::state_space
