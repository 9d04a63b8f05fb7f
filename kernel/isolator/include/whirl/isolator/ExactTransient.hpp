#pragma once
/// @file ExactTransient.hpp
/// Exact transient response to a segmented base input (BaseInput.hpp), the system at rest
/// at t_begin = min(0, start of the input).
///
/// Each first-order modal amplitude obeys p' = lambda p + a(t) (DampedModes.hpp). Over a
/// segment of length tau starting with p0,
///     p(tau) = e^{lambda tau} p0 + c0 tau phi1(lambda tau) + c1 tau^2 phi2(lambda tau)
///              + s [e^{i phase} J(Omega) - e^{-i phase} J(-Omega)] / 2i,
///     J(w) = int_0^tau e^{lambda (tau - u)} e^{i w u} du = tau e^{lambda tau} phi1((i w - lambda) tau),
/// with phi1(z) = (e^z - 1)/z and phi2(z) = (e^z - 1 - z)/z^2 (series near 0). This is exact
/// (to rounding) for piecewise-linear records and for half-sine pulses; no time step is
/// involved. Channel values are Re sum_k R_ck p_k(t) and their time derivatives
/// Re sum_k R_ck (lambda_k p_k + a(t)), so extremes are found by root-finding on the
/// derivative between output samples, not read off the samples.
#include <vector>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/BaseInput.hpp"
#include "whirl/isolator/ResponseHistory.hpp"
#include "whirl/isolator/SixDofSystem.hpp"

namespace whirl::isolator {

class WHIRL_API ExactTransient {
 public:
  /// Propagates the modal amplitudes through every segment once. `system` and `input` are
  /// referenced, not copied: both must outlive this object.
  ExactTransient(const SixDofSystem& system, Axis axis, const BaseInput& input);

  double beginTime() const { return t_begin_; }
  /// Modal amplitudes at time t (any t >= beginTime()).
  void modalState(double t, ModalVector& p) const;
  /// Every channel at ascending `times` (>= beginTime()).
  ResponseHistory history(const std::vector<double>& times) const;
  /// Value and time derivative of channel c at time t.
  double value(int c, double t) const;
  double derivative(int c, double t) const;
  /// Exact extremes of every channel over [h.time.front(), h.time.back()]: the samples of
  /// `h` (a history from this solver, fine enough to separate the oscillations) locate the
  /// candidate peaks, which are refined by safeguarded Newton iteration on the derivative.
  std::vector<ChannelExtreme> extremes(const ResponseHistory& h) const;
  /// Full state x = (z, z') at time t (for cross-checks).
  Vector12d state(double t) const;

 private:
  void propagate(const ModalVector& p0, double tau, const InputSegment& s, ModalVector& p) const;
  double refine(int c, double ta, double tb, double tc, bool maximum, double& t_best) const;

  const SixDofSystem& system_;
  const BaseInput& input_;
  Axis axis_;
  double t_begin_;
  ChannelResidues res_;
  std::vector<ModalVector> starts_;  ///< modal state at the start of each segment
  ModalVector end_state_;            ///< at the end of the record
};

}  // namespace whirl::isolator
