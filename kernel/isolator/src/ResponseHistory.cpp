#include "whirl/isolator/ResponseHistory.hpp"

#include <cmath>

#include "whirl/core/Error.hpp"

namespace whirl::isolator {

std::vector<ChannelExtreme> sampledExtremes(const ResponseHistory& h) {
  std::vector<ChannelExtreme> out(std::size_t(h.values.cols()));
  if (h.values.rows() == 0) return out;
  for (Eigen::Index c = 0; c < h.values.cols(); ++c) {
    Eigen::Index imax = 0, imin = 0;
    h.values.col(c).maxCoeff(&imax);
    h.values.col(c).minCoeff(&imin);
    out[std::size_t(c)] = ChannelExtreme{h.values(imax, c), h.time[std::size_t(imax)], h.values(imin, c),
                                         h.time[std::size_t(imin)]};
  }
  return out;
}

std::vector<double> uniformTimes(double t_begin, double t_end, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InputError("output time step must be positive and finite");
  if (!(t_end > t_begin)) throw InputError("the end time must come after the start time");
  const double n = std::ceil((t_end - t_begin) / dt * (1.0 - 1e-12));
  if (n > 5e7) throw InputError("too many output times (more than 5e7); increase the output step");
  std::vector<double> t;
  t.reserve(std::size_t(n) + 1);
  for (long k = 0; k < long(n); ++k) t.push_back(t_begin + double(k) * dt);
  t.push_back(t_end);
  return t;
}

}  // namespace whirl::isolator
