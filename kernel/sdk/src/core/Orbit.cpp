#include "whirl/core/Orbit.hpp"

#include <algorithm>
#include <cmath>

namespace whirl {

Orbit orbitFromWhirl(std::complex<double> a, std::complex<double> b) {
  constexpr double kPi = 3.14159265358979323846;
  Orbit o;
  const double ma = std::abs(a), mb = std::abs(b);
  o.major = ma + mb;
  o.minor = ma - mb;
  double incl = 0.5 * (std::arg(a) - std::arg(b));
  while (incl > 0.5 * kPi) incl -= kPi;
  while (incl <= -0.5 * kPi) incl += kPi;
  o.inclination = (ma == 0.0 || mb == 0.0) ? 0.0 : incl;
  o.phase = std::arg(a + std::conj(b));
  const double hi = std::max(ma, mb);
  o.ellipticity = hi > 0.0 ? std::min(ma, mb) / hi : 0.0;
  return o;
}

const char* orbitDirection(const std::vector<Orbit>& deflections) {
  double big = 0.0;
  for (const Orbit& o : deflections) big = std::max(big, o.major);
  int forward = 0, backward = 0, other = 0;
  for (const Orbit& o : deflections) {
    if (!(o.major >= 1e-3 * big)) continue;
    if (o.minor > 1e-6 * o.major) ++forward;
    else if (o.minor < -1e-6 * o.major) ++backward;
    else ++other;
  }
  if (forward > 0 && backward == 0 && other == 0) return "forward";
  if (backward > 0 && forward == 0 && other == 0) return "backward";
  if (other > 0 && forward == 0 && backward == 0) return "planar";
  return "mixed";
}

void whirlFromCartesian(std::complex<double> x, std::complex<double> y, std::complex<double>& a,
                        std::complex<double>& b) {
  const std::complex<double> i(0.0, 1.0);
  a = 0.5 * (x + i * y);
  b = 0.5 * (x - i * y);
}

}  // namespace whirl
