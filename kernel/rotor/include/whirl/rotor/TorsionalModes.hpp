#pragma once
/// @file TorsionalModes.hpp
/// Torsional analyses (spec Sec. 4): natural frequencies and mode shapes, the seed's Holzer
/// end-torque listing on a frequency grid, and the torsional mobility (twist per unit
/// torque at the torsional action stations, and along the rotor). Torsion is uncoupled
/// from bending and independent of the spin speed; bearings do not act on it.
#include <vector>

#include <Eigen/Core>

#include "whirl/search/Grid.hpp"
#include "whirl/rotor/LateralModes.hpp"
#include "whirl/rotor/TorsionalSystem.hpp"
#include "whirl/search/EigenStrategy.hpp"

namespace whirl {

/// Twist at every point of the discretisation, normalised so that the largest station
/// twist is +1.
struct TorsionalModeShape {
  std::vector<double> z;           ///< point positions (stations and internal points) [m]
  std::vector<double> twist;       ///< [-]
  std::vector<int> station_point;  ///< point index of every station
};

struct TorsionalMode {
  double frequency = 0.0;       ///< natural frequency [rad/s]
  double error_estimate = 0.0;  ///< [rad/s]
  int number = 0;               ///< 1-based within the window, by frequency
  TorsionalModeShape shape;
};

struct TorsionalFrequencyRequest {
  double nu_min = 0.0, nu_max = 0.0;  ///< window [rad/s]
  int points = 40;
  GridSpacing spacing = GridSpacing::Geometric;
  bool shapes = true;
};

/// f(nu) = det K(nu) of the torsional system, with the exact Wittrick-Williams count.
class WHIRL_API TorsionalFrequencyFunction : public CharacteristicFunction {
 public:
  explicit TorsionalFrequencyFunction(const TorsionalSystem& system);
  WideReal value(double nu) const override;
  std::optional<RootCount> rootsBelow(double nu) const override;
  long evaluations() const { return evaluations_; }

 private:
  const TorsionalSystem& system_;
  mutable TorsionalWorkspace ws_;
  mutable long evaluations_ = 0;
};

/// Mode shape at a root, by inverse iteration on the band LU of K.
WHIRL_API TorsionalModeShape torsionalModeShape(const TorsionalSystem& system, double nu);

/// Torsional natural frequencies in [nu_min, nu_max] (the rigid-body root at 0 of a free
/// rotor lies below any window).
WHIRL_API std::vector<TorsionalMode> torsionalFrequencies(const RotorModel& model,
                                                          const ElementTransfer& element,
                                                          const EigenStrategy& search,
                                                          const TorsionalFrequencyRequest& request,
                                                          ModalSearchStats* stats = nullptr);

/// One line of the Holzer listing (spec Sec. 4.3).
struct HolzerPoint {
  double nu = 0.0;           ///< [rad/s]
  double end_torque = 0.0;   ///< H_t(nu) per unit left-end twist [N*m/rad]
  bool sign_change = false;  ///< H_t changed sign since the previous grid point
};

/// H_t(nu) at every grid frequency (TorsionalSystem::endTorque).
WHIRL_API std::vector<HolzerPoint> holzerListing(const RotorModel& model, const ElementTransfer& element,
                                                 const std::vector<double>& grid);

/// Torsional response at one frequency to a unit torque at each load station (spec Sec. 4.4).
struct TorsionalResponse {
  double nu = 0.0;                     ///< [rad/s]
  std::vector<int> action_stations;    ///< torsional action stations, input order (0-based)
  std::vector<int> load_stations;      ///< stations loaded, one column each (0-based)
  /// mobility(i, j): twist at action_stations[i] per unit torque at load_stations[j]
  /// [rad/(N*m)]; with every action station loaded this is the seed's A_t (symmetric).
  Eigen::MatrixXd mobility;
  /// station_twist(s, j): twist at station s per unit torque at load_stations[j] [rad/(N*m)]
  Eigen::MatrixXd station_twist;
};

/// The response at every grid frequency. `load_stations` (0-based) must be torsional action
/// stations (an [[action]] with torque capability), else InputError; empty = all of them.
/// A grid frequency at a natural frequency (singular K) is a NumericalError, as is 0 Hz on a
/// rotor without torsional support (rigid-body twist).
WHIRL_API std::vector<TorsionalResponse> torsionalResponse(const RotorModel& model,
                                                           const ElementTransfer& element,
                                                           const std::vector<double>& grid,
                                                           const std::vector<int>& load_stations = {});

}  // namespace whirl
