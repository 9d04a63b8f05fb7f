#include "whirl/isolator/ShockSpectrum.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::isolator {

std::vector<double> srsFrequencies(double f_min, double f_max, int points_per_octave) {
  if (!(f_min > 0.0) || !(f_max >= f_min) || !std::isfinite(f_max)) {
    std::ostringstream os;
    os << "SRS: frequency range " << f_min << " .. " << f_max << " Hz is invalid; need 0 < f_min <= f_max";
    throw InputError(os.str());
  }
  if (points_per_octave < 1 || points_per_octave > 96)
    throw InputError("SRS: points per octave = " + std::to_string(points_per_octave) + " is invalid; valid: 1..96");
  std::vector<double> f;
  for (int k = 0;; ++k) {
    const double v = f_min * std::pow(2.0, double(k) / points_per_octave);
    if (v > f_max * (1.0 + 1e-9)) break;
    f.push_back(v);
    if (f.size() > 100000) throw InputError("SRS: too many frequencies");
  }
  return f;
}

SrsResult shockResponseSpectrum(const std::vector<double>& x, double dt, const std::vector<double>& freqs,
                                double zeta) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InputError("SRS: the sample step must be positive");
  if (x.empty()) throw InputError("SRS: the input record is empty");
  if (!(zeta >= 0.0 && zeta < 1.0)) {
    std::ostringstream os;
    os << "SRS: damping ratio " << zeta << " is invalid; valid: 0 <= ratio < 1 (Q > 0.5)";
    throw InputError(os.str());
  }
  SrsResult r;
  r.damping_ratio = zeta;
  r.frequency_hz = freqs;
  r.positive.resize(freqs.size());
  r.negative.resize(freqs.size());
  r.maximax.resize(freqs.size());
  const std::size_t n = x.size();
  for (std::size_t j = 0; j < freqs.size(); ++j) {
    const double fn = freqs[j];
    if (!(fn > 0.0) || !std::isfinite(fn)) throw InputError("SRS: natural frequencies must be positive");
    const double wn = hzToRadPerSec(fn);
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    const double E = std::exp(-zeta * wn * dt);
    const double K = wd * dt;
    const double C = E * std::cos(K);
    const double S = E * std::sin(K);
    const double Sp = S / K;
    const double a1 = 2.0 * C, a2 = -E * E;
    const double b0 = 1.0 - Sp, b1 = 2.0 * (Sp - C), b2 = E * E - Sp;
    const std::size_t extra = std::size_t(std::ceil(1.5 / (fn * dt))) + 2;
    double y1 = 0.0, y2 = 0.0, x1 = 0.0, x2 = 0.0;
    double ymax = 0.0, ymin = 0.0;
    for (std::size_t k = 0; k < n + extra; ++k) {
      const double xk = k < n ? x[k] : 0.0;
      const double y = a1 * y1 + a2 * y2 + b0 * xk + b1 * x1 + b2 * x2;
      ymax = std::max(ymax, y);
      ymin = std::min(ymin, y);
      y2 = y1;
      y1 = y;
      x2 = x1;
      x1 = xk;
    }
    r.positive[j] = ymax;
    r.negative[j] = -ymin;
    r.maximax[j] = std::max(ymax, -ymin);
  }
  return r;
}

}  // namespace whirl::isolator
