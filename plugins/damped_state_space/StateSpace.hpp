#pragma once
/// @file StateSpace.hpp
/// Damped eigen strategy `state_space`: an independent check of the seed's iteration on a
/// finite-element model of the same rotor and bearings (FeRotor.hpp), solved exactly — no
/// modal reduction — with a banded shift-and-invert eigensolver (QuadraticEigen.hpp):
/// 1. the window is searched by shift-and-invert Arnoldi solves of the Cartesian model,
///    shifts placed until every eigenvalue with |s| in the window and |zeta| <= `zeta_cover`
///    is certified found (WindowCover.hpp); bearings frozen at the window's centre, or — when
///    coefficients depend on frequency or the spin follows the frequency (synchronous line) —
///    at every grid point for the stretch of the window around it;
/// 2. each eigenvalue found is refined by Newton's method in the problem's own form (whirl
///    coordinates z = x + i y for a forward or backward problem on isotropic bearings, the
///    Cartesian model for the coupled problem), with the bearings and spin at the mode's own
///    |s| (secant iteration) when they depend on it;
/// 3. a mode is reported only if its relative backward error |Q(s) x| / ((|K| + |s||C| +
///    |s|^2 |M|) |x|) is below 1e-10 and |s| lies in the window.
/// A bearing on a pedestal keeps the pedestal's mass, stiffness and damping as degrees of
/// freedom of their own (no series coefficient, no pole).
#include <map>
#include <memory>
#include <string>

#include "whirl/plugin/Registry.hpp"
#include "whirl/search/DampedEigenStrategy.hpp"

namespace whirl::plugins::state_space {

struct Options {
  int elements_per_segment = 2;
  int max_shifts = 60;       ///< shift-and-invert solves per window stretch before giving up
  double zeta_cover = 0.7;   ///< the window is searched completely for |zeta| up to this
};

class FeRotor;

class StateSpace final : public DampedEigenStrategy {
 public:
  explicit StateSpace(Options o);
  ~StateSpace() override;
  DampedSearchResult findModes(const DampedSystem& system, const DampedWindow& window) const override;

 private:
  const FeRotor& model(const DampedSystem& system) const;
  Options o_;
  // the finite-element model depends only on the rotor, element and support stations
  mutable std::map<std::string, std::shared_ptr<FeRotor>> cache_;
};

void register_into(Registry& registry);

}  // namespace whirl::plugins::state_space
