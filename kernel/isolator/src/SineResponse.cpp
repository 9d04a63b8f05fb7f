#include "whirl/isolator/SineResponse.hpp"

#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::isolator {

SineResult sineResponse(const SixDofSystem& system, Axis axis, double amplitude, double frequency_hz) {
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    std::ostringstream os;
    os << "sine: frequency " << frequency_hz << " Hz is invalid; it must be positive and finite";
    throw InputError(os.str());
  }
  if (!std::isfinite(amplitude)) throw InputError("sine: the amplitude must be finite");
  const DampedModes& dm = system.dampedModes();
  for (int k = 0; k < dm.count; ++k) {
    if (dm.lambda[k].real() == 0.0 && std::fabs(hzToRadPerSec(frequency_hz) - std::abs(dm.lambda[k])) <=
                                          1e-9 * std::abs(dm.lambda[k])) {
      std::ostringstream os;
      os << "sine: the response at " << frequency_hz << " Hz is infinite (an undamped mode at the excitation "
         << "frequency); give damping";
      throw NumericalError(os.str());
    }
  }
  const ChannelResidues res = channelResidues(system.dampedModes(), system.channels().rows, axis);
  Eigen::VectorXcd h(system.channels().size());
  frequencyResponse(system.dampedModes(), res, hzToRadPerSec(frequency_hz), h);
  if (!h.allFinite()) {
    std::ostringstream os;
    os << "sine: the response at " << frequency_hz
       << " Hz is infinite (an undamped mode at the excitation frequency); give damping";
    throw NumericalError(os.str());
  }
  SineResult r;
  r.axis = axis;
  r.amplitude = amplitude;
  r.frequency_hz = frequency_hz;
  r.response = h.cwiseAbs() * std::fabs(amplitude);
  r.phase_deg.resize(h.size());
  for (Eigen::Index c = 0; c < h.size(); ++c) {
    const Complex v = amplitude < 0.0 ? -h[c] : h[c];
    r.phase_deg[c] = std::abs(v) > 0.0 ? std::arg(v) * 180.0 / (kTwoPi / 2.0) : 0.0;
  }
  return r;
}

}  // namespace whirl::isolator
