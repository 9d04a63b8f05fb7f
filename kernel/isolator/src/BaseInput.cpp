#include "whirl/isolator/BaseInput.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"

namespace whirl::isolator {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double InputSegment::value(double t) const {
  const double tau = t - t0;
  double a = c0 + c1 * tau;
  if (sine_amplitude != 0.0) a += sine_amplitude * std::sin(sine_omega * tau + sine_phase);
  return a;
}

BaseInput BaseInput::halfSine(double amplitude, double duration, double start) {
  if (!std::isfinite(amplitude)) throw InputError("half-sine: the amplitude must be finite");
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    std::ostringstream os;
    os << "half-sine: the duration " << duration << " s must be positive and finite";
    throw InputError(os.str());
  }
  if (!std::isfinite(start)) throw InputError("half-sine: the start time must be finite");
  BaseInput in;
  InputSegment s;
  s.t0 = start;
  s.t1 = start + duration;
  s.sine_amplitude = amplitude;
  s.sine_omega = kPi / duration;
  in.segments_.push_back(s);
  in.pulse_ = true;
  return in;
}

BaseInput BaseInput::piecewiseLinear(const std::vector<double>& t, const std::vector<double>& a,
                                     const std::string& origin) {
  if (t.size() != a.size()) throw InputError(origin + ": time and acceleration columns differ in length");
  if (t.size() < 2)
    throw InputError(origin + ": a time history needs at least two samples; " + std::to_string(t.size()) + " given");
  BaseInput in;
  in.segments_.reserve(t.size() - 1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(a[i])) {
      std::ostringstream os;
      os << origin << ": sample " << i + 1 << " (t = " << t[i] << " s, a = " << a[i] << ") is not finite";
      throw InputError(os.str());
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      std::ostringstream os;
      os.precision(12);
      os << origin << ": time must increase strictly: sample " << i + 1 << " has t = " << t[i]
         << " s after t = " << t[i - 1] << " s at sample " << i;
      throw InputError(os.str());
    }
  }
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    InputSegment s;
    s.t0 = t[i];
    s.t1 = t[i + 1];
    s.c0 = a[i];
    s.c1 = (a[i + 1] - a[i]) / (t[i + 1] - t[i]);
    in.segments_.push_back(s);
  }
  return in;
}

std::size_t BaseInput::find(double t) const {
  if (!(t >= start()) || t > end()) return npos;
  if (t == end()) return segments_.size() - 1;
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double x, const InputSegment& s) { return x < s.t0; });
  return std::size_t(it - segments_.begin()) - 1;
}

double BaseInput::operator()(double t) const {
  const std::size_t i = find(t);
  return i == npos ? 0.0 : segments_[i].value(t);
}

std::vector<double> BaseInput::breakpoints() const { return {start(), end()}; }

bool BaseInput::uniformSamples(double& dt) const {
  if (pulse_) return false;
  const double mean = (end() - start()) / double(segments_.size());
  for (const auto& s : segments_)
    if (std::fabs((s.t1 - s.t0) - mean) > 1e-9 * mean) return false;
  dt = mean;
  return true;
}

std::vector<double> BaseInput::sample(double t_begin, double dt, std::size_t n) const {
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = (*this)(t_begin + double(k) * dt);
  return out;
}

double BaseInput::peak() const {
  double p = 0.0;
  for (const auto& s : segments_) {
    p = std::max({p, std::fabs(s.value(s.t0)), std::fabs(s.value(s.t1))});
    if (s.sine_amplitude != 0.0 && s.c0 == 0.0 && s.c1 == 0.0) {
      // a crest of the sine inside the segment?
      const double len = s.sine_omega * (s.t1 - s.t0);
      const double first = std::fmod(std::fmod(kPi / 2.0 - s.sine_phase, kPi) + kPi, kPi);
      if (first <= len) p = std::max(p, std::fabs(s.sine_amplitude));
    }
  }
  return p;
}

}  // namespace whirl::isolator
