#include "whirl/linalg/NaturalSpline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "whirl/core/Error.hpp"
#include "whirl/search/RootTools.hpp"

namespace whirl {

NaturalSpline::NaturalSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw InputError("a spline needs at least 2 points and one value per point");
  for (std::size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw InputError("spline abscissae must increase strictly");
  k_.assign(n, 0.0);
  if (n < 3) return;
  // tridiagonal system for K_1..K_{n-2} (Thomas algorithm; diagonally dominant)
  std::vector<double> diag(n), rhs(n), upper(n);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
    if (i > 1) {
      const double w = h0 / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    k_[i] = (rhs[i] - upper[i] * k_[i + 1]) / diag[i];
    if (i == 1) break;
  }
}

int NaturalSpline::interval(double x) const {
  if (x < x_.front() || x > x_.back())
    throw InputError("spline evaluated at " + std::to_string(x) + " outside its range [" +
                     std::to_string(x_.front()) + ", " + std::to_string(x_.back()) + "]");
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  return std::clamp(int(it - x_.begin()) - 1, 0, int(x_.size()) - 2);
}

double NaturalSpline::value(int i, double t) const {
  const std::size_t j = std::size_t(i);
  const double h = x_[j + 1] - x_[j];
  const double theta = (y_[j + 1] - y_[j]) / h - h * (2.0 * k_[j] + k_[j + 1]) / 6.0;
  const double k3 = (k_[j + 1] - k_[j]) / h;
  return y_[j] + t * (theta + t * (0.5 * k_[j] + t * k3 / 6.0));
}

double NaturalSpline::slope(int i, double t) const {
  const std::size_t j = std::size_t(i);
  const double h = x_[j + 1] - x_[j];
  const double theta = (y_[j + 1] - y_[j]) / h - h * (2.0 * k_[j] + k_[j + 1]) / 6.0;
  const double k3 = (k_[j + 1] - k_[j]) / h;
  return theta + t * (k_[j] + 0.5 * t * k3);
}

double NaturalSpline::operator()(double x) const {
  const int i = interval(x);
  return value(i, x - x_[std::size_t(i)]);
}

double NaturalSpline::derivative(double x) const {
  const int i = interval(x);
  return slope(i, x - x_[std::size_t(i)]);
}

namespace {
/// Stationary points of theta + K t + K3 t^2 / 2 in (0, h), ascending.
std::vector<double> stationary(double theta, double K, double K3, double h) {
  std::vector<double> t;
  const double a = 0.5 * K3, b = K, c = theta;
  if (a == 0.0) {
    if (b != 0.0) t.push_back(-c / b);
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      if (q != 0.0) t.push_back(c / q);
      t.push_back(q / a);
    }
  }
  std::vector<double> out;
  for (double v : t)
    if (v > 0.0 && v < h) out.push_back(v);
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

std::vector<double> NaturalSpline::roots(int i) const {
  const std::size_t j = std::size_t(i);
  const double h = x_[j + 1] - x_[j];
  const double theta = (y_[j + 1] - y_[j]) / h - h * (2.0 * k_[j] + k_[j + 1]) / 6.0;
  const double k3 = (k_[j + 1] - k_[j]) / h;
  std::vector<double> cuts = {0.0};
  for (double t : stationary(theta, k_[j], k3, h)) cuts.push_back(t);
  cuts.push_back(h);
  std::vector<double> out;
  auto g = [&](double t) { return value(i, t); };
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double a = cuts[c], b = cuts[c + 1];
    const double fa = c == 0 ? y_[j] : g(a), fb = c + 2 == cuts.size() ? y_[j + 1] : g(b);
    if (fa == 0.0 && c == 0) out.push_back(x_[j]);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))
      out.push_back(x_[j] + brentRoot(g, a, b, fa, fb, 1e-15 * h).first);
  }
  if (j + 2 == x_.size() && y_[j + 1] == 0.0) out.push_back(x_[j + 1]);
  return out;
}

std::vector<double> NaturalSpline::roots() const {
  std::vector<double> out;
  for (int i = 0; i + 1 < int(x_.size()); ++i)
    for (double r : roots(i)) out.push_back(r);
  return out;
}

std::vector<double> NaturalSpline::minima() const {
  std::vector<double> out;
  for (std::size_t j = 0; j + 1 < x_.size(); ++j) {
    const double h = x_[j + 1] - x_[j];
    const double theta = (y_[j + 1] - y_[j]) / h - h * (2.0 * k_[j] + k_[j + 1]) / 6.0;
    const double k3 = (k_[j + 1] - k_[j]) / h;
    for (double t : stationary(theta, k_[j], k3, h))
      if (k_[j] + k3 * t > 0.0) out.push_back(x_[j] + t);
  }
  return out;
}

}  // namespace whirl
