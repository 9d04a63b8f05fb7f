#pragma once
/// @file BasePsd.hpp
/// A base-acceleration power spectral density given as a table of (frequency, PSD) points,
/// interpolated linearly in log-log coordinates (straight lines in dB/octave), zero outside
/// the table. Internally SI: PSD in (m/s^2)^2/Hz.
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl::isolator {

class WHIRL_API BasePsd {
 public:
  /// @param frequency_hz strictly increasing, positive, finite (at least two points)
  /// @param psd positive, finite [(m/s^2)^2/Hz]
  /// @param origin names the table in messages (e.g. "study.ini: key random.psd")
  BasePsd(std::vector<double> frequency_hz, std::vector<double> psd, std::string origin);

  /// PSD at f (log-log interpolation; 0 outside [fmin, fmax]).
  double operator()(double f) const;
  double fmin() const { return f_.front(); }
  double fmax() const { return f_.back(); }
  const std::vector<double>& frequencies() const { return f_; }
  const std::vector<double>& values() const { return p_; }
  /// Log-log slope of segment i (PSD ~ f^slope on [f_i, f_i+1]).
  double slope(std::size_t i) const { return n_[i]; }
  /// Exact mean square (integral of the log-log segments) [(m/s^2)^2].
  double meanSquare() const;

 private:
  std::vector<double> f_, p_, n_;
};

}  // namespace whirl::isolator
