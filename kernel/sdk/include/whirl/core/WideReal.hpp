#pragma once
/// @file WideReal.hpp
/// A real number with a wide exponent range, m * 2^e. Determinants of rotor matrices
/// with thousands of degrees of freedom overflow double (1e±308); characteristic
/// functions are therefore carried as WideReal.
#include <cmath>

namespace whirl {

struct WideReal {
  double mantissa = 0.0;  ///< 0, or |mantissa| in [0.5, 1)
  long exponent = 0;      ///< base-2 exponent

  WideReal() = default;
  WideReal(double value) { *this = fromDouble(value); }  // NOLINT: implicit by design

  static WideReal fromDouble(double v) {
    WideReal w;
    int e = 0;
    w.mantissa = std::frexp(v, &e);
    w.exponent = v == 0.0 ? 0 : e;
    return w;
  }
  /// Product, renormalised.
  WideReal& operator*=(double f) {
    int e = 0;
    mantissa = std::frexp(mantissa * f, &e);
    exponent = mantissa == 0.0 ? 0 : exponent + e;
    return *this;
  }
  int sign() const { return mantissa > 0.0 ? 1 : (mantissa < 0.0 ? -1 : 0); }
  bool isZero() const { return mantissa == 0.0; }
  /// log2 |value| (-inf for zero).
  double log2Abs() const {
    return mantissa == 0.0 ? -INFINITY : std::log2(std::fabs(mantissa)) + double(exponent);
  }
  /// value * 2^(-shift), as a double (underflows to 0 / overflows to inf if out of range).
  double scaled(long shift) const {
    if (mantissa == 0.0) return 0.0;
    const long e = exponent - shift;
    if (e > 1100) return std::copysign(INFINITY, mantissa);
    if (e < -1100) return std::copysign(0.0, mantissa);
    return std::ldexp(mantissa, int(e));
  }
  double toDouble() const { return scaled(0); }
};

/// a / b as a double (finite whenever the ratio is representable).
inline double ratio(const WideReal& a, const WideReal& b) {
  return a.scaled(b.exponent) / b.mantissa;
}

}  // namespace whirl
