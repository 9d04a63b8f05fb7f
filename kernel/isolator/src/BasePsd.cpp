#include "whirl/isolator/BasePsd.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "whirl/core/Error.hpp"

namespace whirl::isolator {

BasePsd::BasePsd(std::vector<double> frequency_hz, std::vector<double> psd, std::string origin)
    : f_(std::move(frequency_hz)), p_(std::move(psd)) {
  if (f_.size() != p_.size()) throw InputError(origin + ": frequency and PSD columns differ in length");
  if (f_.size() < 2)
    throw InputError(origin + ": a PSD table needs at least two (frequency, PSD) points; " +
                     std::to_string(f_.size()) + " given");
  for (std::size_t i = 0; i < f_.size(); ++i) {
    std::ostringstream os;
    if (!std::isfinite(f_[i]) || !(f_[i] > 0.0)) {
      os << origin << ": point " << i + 1 << " frequency " << f_[i] << " Hz must be positive and finite";
      throw InputError(os.str());
    }
    if (!std::isfinite(p_[i]) || !(p_[i] > 0.0)) {
      os << origin << ": point " << i + 1 << " (" << f_[i] << " Hz) PSD " << p_[i]
         << " must be positive and finite (log-log interpolation)";
      throw InputError(os.str());
    }
    if (i > 0 && !(f_[i] > f_[i - 1])) {
      os << origin << ": frequencies must increase strictly: point " << i + 1 << " (" << f_[i]
         << " Hz) follows point " << i << " (" << f_[i - 1] << " Hz)";
      throw InputError(os.str());
    }
  }
  n_.resize(f_.size() - 1);
  for (std::size_t i = 0; i + 1 < f_.size(); ++i) n_[i] = std::log(p_[i + 1] / p_[i]) / std::log(f_[i + 1] / f_[i]);
}

double BasePsd::operator()(double f) const {
  if (!(f >= f_.front()) || !(f <= f_.back())) return 0.0;
  const auto it = std::upper_bound(f_.begin(), f_.end(), f);
  std::size_t i = std::size_t(it - f_.begin());
  i = i == 0 ? 0 : std::min(i - 1, f_.size() - 2);
  return p_[i] * std::pow(f / f_[i], n_[i]);
}

double BasePsd::meanSquare() const {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < f_.size(); ++i) {
    const double L = std::log(f_[i + 1] / f_[i]);
    const double e = n_[i] + 1.0;
    // integral of p_i (f/f_i)^n df = p_i f_i (r^(n+1) - 1)/(n+1), r = f_i+1/f_i
    const double factor = std::fabs(e * L) < 1e-12 ? L : std::expm1(e * L) / e;
    sum += p_[i] * f_[i] * factor;
  }
  return sum;
}

}  // namespace whirl::isolator
