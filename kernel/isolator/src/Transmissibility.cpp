#include "whirl/isolator/Transmissibility.hpp"

#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::isolator {

FrequencyResponseTable transmissibility(const SixDofSystem& system, Axis axis,
                                        const std::vector<double>& frequency_hz) {
  const ChannelResidues res = channelResidues(system.dampedModes(), system.channels().rows, axis);
  FrequencyResponseTable t;
  t.axis = axis;
  t.frequency_hz = frequency_hz;
  const int nc = system.channels().size();
  t.values.resize(Eigen::Index(frequency_hz.size()), nc);
  Eigen::VectorXcd h(nc);
  for (std::size_t i = 0; i < frequency_hz.size(); ++i) {
    const double f = frequency_hz[i];
    if (!(f > 0.0) || !std::isfinite(f)) {
      std::ostringstream os;
      os << "transmissibility: frequency " << f << " Hz is invalid; frequencies must be positive and finite";
      throw InputError(os.str());
    }
    frequencyResponse(system.dampedModes(), res, hzToRadPerSec(f), h);
    t.values.row(Eigen::Index(i)) = h.transpose();
  }
  return t;
}

std::vector<ChannelPeak> peaks(const FrequencyResponseTable& table) {
  std::vector<ChannelPeak> out(std::size_t(table.values.cols()));
  for (Eigen::Index c = 0; c < table.values.cols(); ++c) {
    for (Eigen::Index i = 0; i < table.values.rows(); ++i) {
      const double m = std::abs(table.values(i, c));
      if (m > out[std::size_t(c)].magnitude) out[std::size_t(c)] = ChannelPeak{m, table.frequency_hz[std::size_t(i)]};
    }
  }
  return out;
}

}  // namespace whirl::isolator
