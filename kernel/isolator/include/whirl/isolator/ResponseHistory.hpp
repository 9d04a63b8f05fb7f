#pragma once
/// @file ResponseHistory.hpp
/// Channel time histories and their extremes.
#include <vector>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"

namespace whirl::isolator {

struct ResponseHistory {
  std::vector<double> time;  ///< [s]
  Eigen::MatrixXd values;    ///< (time, channel), SI
};

struct ChannelExtreme {
  double max = 0.0, t_max = 0.0;
  double min = 0.0, t_min = 0.0;
};

/// Largest and smallest sample of every channel.
WHIRL_API std::vector<ChannelExtreme> sampledExtremes(const ResponseHistory& h);

/// Uniform output times t_begin + k dt up to and including t_end (the last one is t_end).
WHIRL_API std::vector<double> uniformTimes(double t_begin, double t_end, double dt);

}  // namespace whirl::isolator
