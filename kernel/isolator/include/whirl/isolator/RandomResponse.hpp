#pragma once
/// @file RandomResponse.hpp
/// Stationary random base input: response PSD of channel c is |H_c(i 2 pi f)|^2 P(f) and its
/// mean square is the integral over the table's band.
///
/// Integration (accurate, not a fixed grid): the band is split at every table breakpoint and
/// at every natural frequency and half-power point inside it; each piece is integrated in
/// u = ln f by globally adaptive Gauss-Kronrod (7/15 points), always bisecting the piece with
/// the largest error estimate, until the estimated error of every channel is below
/// `relative_tolerance` times its mean square. The integrand is smooth on every piece (the
/// PSD is a power law there and |H|^2 is rational), so convergence is fast.
#include <vector>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/BasePsd.hpp"
#include "whirl/isolator/SixDofSystem.hpp"

namespace whirl::isolator {

struct RandomOptions {
  double relative_tolerance = 1e-10;
  int max_intervals = 20000;
};

struct RandomResult {
  Axis axis = Axis::X;
  double input_rms = 0.0;      ///< base acceleration RMS [m/s^2]
  Eigen::VectorXd rms;         ///< per channel (SI)
  double error_estimate = 0.0; ///< largest estimated relative error of a mean square
  int intervals = 0;
  long evaluations = 0;        ///< frequency-response evaluations
};

/// NumericalError if the tolerance cannot be met (e.g. an undamped mode inside the band).
WHIRL_API RandomResult randomResponse(const SixDofSystem& system, Axis axis, const BasePsd& psd,
                                      const RandomOptions& options = {});

/// Response PSD of every channel at the given frequencies: (frequency, channel) [SI^2/Hz].
WHIRL_API Eigen::MatrixXd responsePsd(const SixDofSystem& system, Axis axis, const BasePsd& psd,
                                      const std::vector<double>& frequency_hz);

}  // namespace whirl::isolator
