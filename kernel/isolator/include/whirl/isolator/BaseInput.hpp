#pragma once
/// @file BaseInput.hpp
/// A base-acceleration time history made of contiguous segments, each of the form
///     a(t) = c0 + c1 (t - t0) + s sin(Omega (t - t0) + phase),   t0 <= t < t1,
/// and zero outside the record. A half-sine pulse is one sine segment; a sampled record is
/// a chain of linear segments between the samples. Both solvers use the same description:
/// the exact modal solver integrates each segment in closed form, the ODE right-hand side
/// evaluates it. Internally SI (m/s^2, s).
#include <cstddef>
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl::isolator {

struct InputSegment {
  double t0 = 0.0, t1 = 0.0;      ///< [s]
  double c0 = 0.0, c1 = 0.0;      ///< [m/s^2], [m/s^3]
  double sine_amplitude = 0.0;    ///< s [m/s^2]
  double sine_omega = 0.0;        ///< Omega [rad/s]
  double sine_phase = 0.0;        ///< [rad]
  double value(double t) const;   ///< a(t) on this segment
};

class WHIRL_API BaseInput {
 public:
  /// Half-sine pulse A sin(pi (t - start) / T) on [start, start + T].
  /// InputError unless T > 0 and A finite.
  static BaseInput halfSine(double amplitude, double duration, double start = 0.0);
  /// Linear interpolation between samples (t_i, a_i). InputError (naming `origin` and the
  /// sample number) unless the times increase strictly and all values are finite; at least
  /// two samples.
  static BaseInput piecewiseLinear(const std::vector<double>& time, const std::vector<double>& accel,
                                   const std::string& origin);

  double operator()(double t) const;  ///< a(t); 0 outside the record
  const std::vector<InputSegment>& segments() const { return segments_; }
  double start() const { return segments_.front().t0; }
  double end() const { return segments_.back().t1; }
  /// Index of the segment containing t (t0 <= t < t1), or npos outside the record.
  std::size_t find(double t) const;
  /// Where the input or its slope jumps apart from the interior sample points of a record:
  /// the record's start and end (the end of a pulse). Integrators stop and restart there.
  std::vector<double> breakpoints() const;
  /// True if the input is a sampled record with (relatively, 1e-9) uniform steps; sets dt.
  bool uniformSamples(double& dt) const;
  /// a(t) at t = t_begin + k dt, k = 0..n-1.
  std::vector<double> sample(double t_begin, double dt, std::size_t n) const;
  /// Largest |a(t)| of the record (exact for both kinds of segment).
  double peak() const;
  bool isPulse() const { return pulse_; }

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  std::vector<InputSegment> segments_;
  bool pulse_ = false;
};

}  // namespace whirl::isolator
