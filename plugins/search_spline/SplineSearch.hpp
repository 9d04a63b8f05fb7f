#pragma once
/// @file SplineSearch.hpp
/// Search `spline`: the seed's method (spec Sec. 7.2 and 9). The characteristic function is
/// sampled on the user's grid only; around every grid interval with a sign change, and
/// every local minimum of |f| (a possible close pair of roots), a natural cubic spline is
/// fitted through a local window of grid points and its roots are taken as the roots of f.
/// No further evaluations of f are made, so the accuracy is the spline's. The error of a root
/// the grid resolves (the only one within two grid intervals on either side) is estimated as
/// twice its largest distance to the roots of the cubic, quartic and quintic interpolating the
/// grid values around it, which are far more accurate than the spline's; for any other root
/// the estimate is the distance to the far end of its grid interval, a bound (docs/theory.md
/// Sec. 5). With `check_count` the independent root count is sampled on the grid too, and any
/// interval whose count differs from the spline's roots is reported.
#include "whirl/plugin/Registry.hpp"
#include "whirl/search/EigenStrategy.hpp"

namespace whirl::plugins::spline {

class SplineSearch final : public EigenStrategy {
 public:
  SplineSearch(int window, bool check_count) : window_(window), check_count_(check_count) {}
  SearchResult findRoots(const CharacteristicFunction& f, const std::vector<double>& grid) const override;

 private:
  int window_;
  bool check_count_;
};

void register_into(Registry& registry);

}  // namespace whirl::plugins::spline
