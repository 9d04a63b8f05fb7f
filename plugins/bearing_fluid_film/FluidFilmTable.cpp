#include "FluidFilmTable.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <sstream>

#include "CoefficientTable.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::plugins::fluid {

namespace {
std::string fmt(double v) { return significant(v, 6); }
}  // namespace

FluidFilmTable::FluidFilmTable(const CsvTable& csv) : file_(csv.file()) {
  const int sc = csv.find("S");
  if (sc < 0) throw InputError(file_ + ": a fluid-film table needs a column 'S' (Sommerfeld number)");
  std::vector<double> S = csv.si(sc, Quantity::Dimensionless);
  const std::size_t n = S.size();
  if (n < 2) throw InputError(file_ + ": a fluid-film table needs at least 2 rows");
  for (std::size_t r = 0; r < n; ++r)
    if (!(S[r] > 0.0)) throw InputError(csv.where(r) + ": Sommerfeld number " + fmt(S[r]) + " must be positive");
  const bool up = S[1] > S[0];
  for (std::size_t r = 1; r < n; ++r) {
    if ((S[r] > S[r - 1]) != up || S[r] == S[r - 1])
      throw InputError(csv.where(r) + ": Sommerfeld numbers must be strictly monotone (" + fmt(S[r]) +
                       " after " + fmt(S[r - 1]) + ")");
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (!up) std::reverse(order.begin(), order.end());
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = std::log(S[order[k]]);
  s_min_ = S[order.front()];
  s_max_ = S[order.back()];
  auto sorted = [&](const std::vector<double>& v) {
    std::vector<double> out(n);
    for (std::size_t k = 0; k < n; ++k) out[k] = v[order[k]];
    return out;
  };
  static const std::vector<std::string> kLineal = {"kxx", "kxy", "kyx", "kyy", "bxx", "bxy", "byx", "byy"};
  std::vector<bool> have(16, false);
  for (std::size_t c = 0; c < csv.columns().size(); ++c) {
    const std::string& name = csv.columns()[c].name;
    if (int(c) == sc) continue;
    if (name == "eps") {
      eps_.emplace_back(x, sorted(csv.si(int(c), Quantity::Dimensionless)));
      continue;
    }
    if (name == "attitude") {
      const double f = csv.columns()[c].unit == "deg"
                           ? 3.14159265358979323846 / 180.0
                           : CsvTable::unitFactor(Quantity::Dimensionless, csv.columns()[c].unit, csv.whereColumn(int(c)));
      std::vector<double> a = sorted(csv.values(int(c)));
      for (double& v : a) v *= f;
      attitude_.emplace_back(x, a);
      continue;
    }
    std::vector<int> slots;
    Quantity q;
    if (!tables::coefficientSlots(name, slots, q) || slots.size() != 1)
      throw InputError(file_ + ": unknown column '" + name +
                       "'; valid: S, eps, attitude, kxx kxy kyx kyy bxx bxy byx byy, "
                       "k_theta_xx .. b_theta_yy (all dimensionless)");
    slots_.push_back(slots[0]);
    have[std::size_t(slots[0])] = true;
    splines_.emplace_back(x, sorted(csv.si(int(c), Quantity::Dimensionless)));
  }
  for (std::size_t k = 0; k < 8; ++k)
    if (!have[k]) throw InputError(file_ + ": the table misses the column '" + kLineal[k] + "'");
  if (auto it = csv.metadata().find("length_over_diameter"); it != csv.metadata().end()) {
    char* end = nullptr;
    ld_ = std::strtod(it->second.c_str(), &end);
    if (*end != '\0' || !(ld_ > 0.0))
      throw InputError(file_ + ": metadata length_over_diameter = '" + it->second + "' is not a positive number");
  }
}

FilmCharacteristics FluidFilmTable::at(double S) const {
  const double tol = 1e-12 * s_max_;  // round-off at the table edges is inside
  if (S < s_min_ && S >= s_min_ - tol) S = s_min_;
  if (S > s_max_ && S <= s_max_ + tol) S = s_max_;
  if (!(S >= s_min_ && S <= s_max_)) {
    throw InputError(file_ + ": Sommerfeld number S = " + fmt(S) + " is outside the table [" + fmt(s_min_) +
                     ", " + fmt(s_max_) + "]");
  }
  const double x = std::log(S);
  BearingCoefficients c;
  for (std::size_t k = 0; k < slots_.size(); ++k) tables::setSlot(c, slots_[k], splines_[k](x));
  FilmCharacteristics f;
  f.sommerfeld = S;
  f.K = c.K;
  f.B = c.B;
  f.K_tilt = c.K_angular;
  f.B_tilt = c.B_angular;
  if (!eps_.empty()) f.eps = eps_[0](x);
  if (!attitude_.empty()) f.attitude = attitude_[0](x);
  return f;
}

}  // namespace whirl::plugins::fluid
