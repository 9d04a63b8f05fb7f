#pragma once
/// @file LateralModes.hpp
/// Undamped lateral natural frequencies at fixed speeds (forward and backward whirl), undamped
/// critical speeds (synchronous forward whirl, or any order line nu = r*Omega), and mode
/// shapes. Conservative: bearings enter through their isotropic stiffness.
#include <string>
#include <vector>

#include "whirl/core/Orbit.hpp"
#include "whirl/search/Grid.hpp"
#include "whirl/rotor/LateralSystem.hpp"
#include "whirl/search/EigenStrategy.hpp"

namespace whirl {

/// Deflection and slope at every node of the discretisation, normalised so that the largest
/// station deflection is +1 (or the largest slope, for a mode without deflection).
struct ModeShape {
  std::vector<double> z;           ///< point positions (stations and internal points) [m]
  std::vector<double> deflection;  ///< [-]
  std::vector<double> slope;       ///< [1/m]
  std::vector<int> station_node;   ///< point index of every station
};

/// The shape of a coupled mode (anisotropic supports): the orbit of the deflection and of the
/// slope at every station, normalised so that the largest station deflection has major radius 1
/// and t = 0 is when that station is at the end of its major axis (its phase = its inclination).
struct CoupledShape {
  std::vector<double> z;        ///< station positions [m]
  std::vector<Orbit> deflection;
  std::vector<Orbit> slope;     ///< radii in [1/m]
};

struct LateralMode {
  double spin = 0.0;             ///< [rad/s]
  /// Decoupled modes: the whirl sense searched. Coupled modes: Backward if every station
  /// whirls backward (orbitDirection), Forward otherwise; `direction` says which.
  Whirl sense = Whirl::Forward;
  bool coupled = false;          ///< forward and backward whirl coupled by anisotropic supports
  std::string direction;         ///< coupled: orbitDirection of the station deflections
  CoupledShape orbits;           ///< coupled modes only (then `shape` is empty)
  double frequency = 0.0;        ///< natural frequency [rad/s]; for critical speeds = order*spin
  double error_estimate = 0.0;   ///< of the searched variable [rad/s]
  int number = 0;                ///< 1-based mode number within (speed, sense) in the window, by
                                 ///< frequency; from the root count where it is exact, so a
                                 ///< missed root leaves a gap instead of renumbering the rest
  ModeShape shape;
};

struct ModalSearchStats {
  long evaluations = 0;  ///< characteristic-function evaluations
  double seconds = 0.0;
  std::vector<std::string> warnings;
};

struct NaturalFrequencyRequest {
  std::vector<double> speeds;  ///< [rad/s]
  double nu_min = 0.0, nu_max = 0.0;
  int points = 40;
  GridSpacing spacing = GridSpacing::Geometric;
  bool forward = true, backward = true;
  bool shapes = true;
};

struct CriticalSpeedRequest {
  double spin_min = 0.0, spin_max = 0.0;
  int points = 40;
  GridSpacing spacing = GridSpacing::Geometric;
  double order = 1.0;  ///< nu = order * Omega (1 = synchronous)
  Whirl sense = Whirl::Forward;
  bool shapes = true;
};

/// f(nu) = det K_s(Omega, nu) at fixed spin speed and sense.
class WHIRL_API LateralFrequencyFunction : public CharacteristicFunction {
 public:
  LateralFrequencyFunction(const LateralSystem& system, double spin, Whirl sense, bool count_exact);
  WideReal value(double nu) const override;
  std::optional<RootCount> rootsBelow(double nu) const override;
  long evaluations() const { return evaluations_; }
  /// LU factors of K_s at the argument of the latest value() call; valid until the next
  /// value() or rootsBelow() call (a search's last evaluations sit at its roots, so a caller
  /// can take mode shapes from them without assembling again).
  const BandMatrix<double>& lastFactorisation() const { return eval_.factors(); }

 private:
  double spin_;
  Whirl sense_;
  bool exact_;
  mutable LateralEvaluator eval_;
  mutable long evaluations_ = 0;
};

/// f(Omega) = det K_s(Omega, order*Omega): critical speeds on an order line.
class WHIRL_API OrderLineFunction : public CharacteristicFunction {
 public:
  OrderLineFunction(const LateralSystem& system, double order, Whirl sense, bool count_exact);
  WideReal value(double spin) const override;
  std::optional<RootCount> rootsBelow(double spin) const override;
  long evaluations() const { return evaluations_; }

 private:
  double order_;
  Whirl sense_;
  bool exact_;
  mutable LateralEvaluator eval_;
  mutable long evaluations_ = 0;
};

/// f(nu) = det H(Omega, nu) (LateralSystem::assembleCoupled) at fixed spin: both whirl senses
/// coupled by anisotropic supports.
class WHIRL_API CoupledFrequencyFunction : public CharacteristicFunction {
 public:
  CoupledFrequencyFunction(const LateralSystem& system, double spin, bool count_exact);
  WideReal value(double nu) const override;
  std::optional<RootCount> rootsBelow(double nu) const override;
  long evaluations() const { return evaluations_; }

 private:
  const LateralSystem& system_;
  double spin_;
  bool exact_;
  mutable CoupledWorkspace ws_;
  mutable long evaluations_ = 0;
};

/// f(Omega) = det H(Omega, order*Omega): coupled critical speeds on an order line.
class WHIRL_API CoupledOrderLineFunction : public CharacteristicFunction {
 public:
  CoupledOrderLineFunction(const LateralSystem& system, double order, bool count_exact);
  WideReal value(double spin) const override;
  std::optional<RootCount> rootsBelow(double spin) const override;
  long evaluations() const { return evaluations_; }

 private:
  const LateralSystem& system_;
  double order_;
  bool exact_;
  mutable CoupledWorkspace ws_;
  mutable long evaluations_ = 0;
};

/// The orbits at the stations of a coupled mode at a root of det H, by complex inverse
/// iteration on the band LU of H.
WHIRL_API CoupledShape coupledModeShape(const LateralSystem& system, double spin, double nu);

/// True if every support of `system` is isotropic at every (spin, nu) of the list: the whirl
/// senses are then decoupled over it.
WHIRL_API bool isotropicOver(const LateralSystem& system, const std::vector<std::pair<double, double>>& points);

/// Mode shape at a root, by inverse iteration on the band LU of K_s.
WHIRL_API ModeShape lateralModeShape(const LateralSystem& system, const WhirlPoint& at);

/// The null vector of K_s at a root on the nodal degrees of freedom only (w, theta at every
/// span end: rotor ends, bearings, bodies, action stations), largest entry +-1, by inverse
/// iteration in the caller's workspace (no allocation once `x` and `ws` are sized). A cheap
/// signature for following modes (Campbell diagram); `lateralModeShape` adds every point.
WHIRL_API void lateralNodalShape(const LateralSystem& system, const WhirlPoint& at, LateralWorkspace& ws,
                                 std::vector<double>& x);

/// The same from K_s already factored (LU) at a point near a root.
/// @param nu         the frequency of that point [rad/s], for the message if the iteration fails
/// @param iterations inverse iterations: each multiplies the other modes' share by about
///                   |x - root| / (distance to the next root); 2 suffice at a point found to
///                   a tight search tolerance, 3 (the default) leave margin for coarse roots
WHIRL_API void nodalNullVector(const BandMatrix<double>& factored, double nu, std::vector<double>& x,
                               int iterations = 3);

WHIRL_API std::vector<LateralMode> naturalFrequencies(
    const RotorModel& model, const ElementTransfer& element,
    const std::vector<const BearingImpedance*>& bearings, const EigenStrategy& search,
    const NaturalFrequencyRequest& request, ModalSearchStats* stats = nullptr);

WHIRL_API std::vector<LateralMode> criticalSpeeds(
    const RotorModel& model, const ElementTransfer& element,
    const std::vector<const BearingImpedance*>& bearings, const EigenStrategy& search,
    const CriticalSpeedRequest& request, ModalSearchStats* stats = nullptr);

}  // namespace whirl
