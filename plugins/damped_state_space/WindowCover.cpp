#include "WindowCover.hpp"

#include <algorithm>
#include <cmath>

#include "QuadraticEigen.hpp"

namespace whirl::plugins::state_space {

WindowCover::WindowCover(double lo, double hi, double zeta_max) : lo_(lo), hi_(hi) {
  const int radii = std::max(2, int(std::ceil(std::log(hi / lo) / std::log(1.02))) + 1);
  const int half = int(std::floor(zeta_max / 0.05 + 1e-9));
  for (int j = 0; j < radii; ++j) {
    const double r = lo * std::pow(hi / lo, double(j) / (radii - 1));
    for (int k = 0; k <= half; ++k)
      for (int sign : {1, -1}) {
        if (k == 0 && sign < 0) continue;
        const double zeta = sign * 0.05 * k;
        points_.push_back({r * Complex(-zeta, std::sqrt(1.0 - zeta * zeta)), zeta, false});
      }
  }
}

void WindowCover::cover(Complex sigma, double theta_min) {
  ++solves_;
  if (!std::isfinite(theta_min)) return;
  for (Point& p : points_)
    if (!p.covered && shiftInvertMagnitude(p.s, sigma) > 1.05 * theta_min) p.covered = true;
}

bool WindowCover::complete() const {
  return std::all_of(points_.begin(), points_.end(), [](const Point& p) { return p.covered; });
}

std::optional<Complex> WindowCover::nextShift() const {
  const auto first = std::find_if(points_.begin(), points_.end(), [](const Point& p) { return !p.covered; });
  if (first == points_.end()) return std::nullopt;
  if (solves_ == 0 && hi_ <= 3.0 * lo_) return Complex(0.0, 0.5 * (lo_ + hi_));
  const double r = std::abs(first->s);
  if (std::fabs(first->zeta) < 0.25) return Complex(0.0, std::min(hi_, 1.2 * r));
  return first->s;
}

std::pair<double, double> WindowCover::uncoveredRange() const {
  double a = INFINITY, b = 0.0;
  for (const Point& p : points_)
    if (!p.covered) {
      a = std::min(a, std::abs(p.s));
      b = std::max(b, std::abs(p.s));
    }
  return {a, b};
}

}  // namespace whirl::plugins::state_space
