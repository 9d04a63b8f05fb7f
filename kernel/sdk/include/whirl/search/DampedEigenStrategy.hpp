#pragma once
/// @file DampedEigenStrategy.hpp
/// Interface: damped (complex) natural modes of a non-conservative rotor-bearing system in a
/// frequency window (spec Sec. 7.4-7.10).
///
/// Contract
/// - The caller supplies a `DampedSystem`: the damped whirl-form impedance Z(nu) of the rotor
///   on its actual bearings at the retained action DOFs (rows = `dofs()`), the spin speed
///   belonging to each frequency (fixed, or nu / order on a synchronous line), and the
///   assembled physical description (`AssembledRotor`: segment sections, lumped bodies,
///   constraints; the element; the actual bearings) for strategies that build a model of their
///   own. The interface does not expose the model file's description of the rotor.
/// - `findModes` returns the damped modes whose natural frequency nu_a lies in the window
///   [grid.front(), grid.back()], ascending, each once. nu_a and zeta_a are defined so that
///   both strategies report the same numbers for a single-degree-of-freedom system:
///   nu_a = |s| and zeta_a = -Re(s) / |s| for a state-space eigenvalue s (docs/damped.md).
/// - Roots the strategy suspects but cannot resolve, a window that holds no root and an
///   iteration that does not converge are reported in `warnings`, never silently dropped.
/// - The impedance is evaluated only inside the window (no extrapolation).
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/bearing/PedestalProperties.hpp"
#include "whirl/core/Export.hpp"
#include "whirl/core/Types.hpp"
#include "whirl/core/WideReal.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/plugin/PluginInfo.hpp"

namespace whirl {

/// One row of the damped impedance: a deflection (force) or slope (moment) DOF of an action
/// station, forward or backward whirl component.
struct DampedDof {
  int station = 0;
  bool slope = false;
  Whirl sense = Whirl::Forward;
};

/// A lumped rigid body at a station (SI): mass, polar and transverse inertia, axial CG offset.
struct LumpedBody {
  int station = 0;
  double mass = 0.0, polar = 0.0, transverse = 0.0, cg_offset = 0.0;
};

/// An ideal constraint of the lateral motion at a station.
struct LateralConstraint {
  int station = 0;
  bool deflection = false, slope = false;
};

/// The rotor as assembled for the analyses: station k and k+1 bound segment k (0-based).
struct AssembledRotor {
  int stationCount() const { return int(segments.size()) + 1; }
  std::vector<SegmentSection> segments;
  std::vector<LumpedBody> bodies;
  std::vector<LateralConstraint> constraints;
};

/// An actual bearing acting on the rotor (the complete set of supports besides constraints).
/// `bearing` is what the journal sees. When the bearing sits on a flexible pedestal,
/// `bearing` is the series combination (frequency dependent, with a pole where the pedestal
/// resonates on the bearing), `on_pedestal` the bearing between journal and pedestal and
/// `pedestal` the pedestal's own properties: a strategy that models the pedestal as degrees
/// of freedom of its own uses those two instead of `bearing`.
struct DampedSupport {
  int station = 0;
  const BearingImpedance* bearing = nullptr;
  std::string name;
  const BearingImpedance* on_pedestal = nullptr;  ///< non-null: the bearing sits on `pedestal`
  PedestalProperties pedestal;
};

/// The damped impedance at one frequency.
struct DampedImpedance {
  /// Whirl-form impedance Z(nu): generalised force per unit displacement at the retained
  /// DOFs, at spin(nu) (SI, unscaled; complex, not Hermitian when damped).
  Eigen::MatrixXcd Z;
  /// A real factor p(nu), independent of any system damping, such that p(nu) det Z(nu) has
  /// no poles in the window (det of the rotor with the retained DOFs clamped; 1 if Z has no
  /// poles). det Z has poles at the clamped-DOF natural frequencies (spec Sec. 7.2 pitfall).
  WideReal pole_factor = WideReal(1.0);
};

class WHIRL_API DampedSystem {
 public:
  virtual ~DampedSystem();
  /// Rows (and columns) of `impedance`.
  virtual const std::vector<DampedDof>& dofs() const = 0;
  /// Damped impedance at frequency nu [rad/s].
  virtual DampedImpedance impedance(double nu) const = 0;
  /// Spin speed at frequency nu [rad/s]: constant, or nu / order on a synchronous line.
  virtual double spin(double nu) const = 0;
  /// True when spin(nu) = nu / order (damped critical speeds).
  virtual bool synchronous() const = 0;
  /// The physical system: the assembled rotor, the element (its end inertia), actual bearings.
  virtual const AssembledRotor& rotor() const = 0;
  virtual const ElementTransfer& element() const = 0;
  virtual const std::vector<DampedSupport>& supports() const = 0;
};

/// A user starting value (seed card 17): frequency [rad/s] and system damping [N*s/m].
struct DampedStart {
  double nu = 0.0;
  double c = 0.0;
};

struct DampedWindow {
  std::vector<double> grid;         ///< increasing frequencies [rad/s], >= 2 (the seed: 4-11)
  int modes = 1;                    ///< number of modes sought in the window (the seed's IGEN)
  std::vector<DampedStart> starts;  ///< optional user starts (one per root sought)
  bool record = false;              ///< keep the iteration record
};

/// One step of an iteration record (the seed's diagnostics).
struct DampedIteration {
  int root = 0;                ///< root being sought (1-based)
  int iteration = 0;           ///< 1-based within the root
  double nu = 0.0;             ///< current frequency [rad/s]
  double c = 0.0;              ///< current system damping [N*s/m]
  double residue = 0.0;        ///< |W|^2 (deflated, scaled)
  double modal_mass = 0.0;     ///< m_a = -Im(h)/2 at the current point
  double zeta = 0.0;           ///< c / (2 m_a nu)
  double d_check = 0.0;        ///< D_a, the seed's precision index
  double dnu = 0.0, dc = 0.0;  ///< step taken
  std::string event;           ///< "", "lower-bound reset", "converged", ...
};

struct DampedMode {
  double nu = 0.0;    ///< natural frequency nu_a = |s| [rad/s]
  double zeta = 0.0;  ///< critical damping ratio (negative: unstable)
  double log_decrement = std::numeric_limits<double>::quiet_NaN();  ///< 2 pi zeta / sqrt(1 - zeta^2)
  Complex eigenvalue;  ///< s (state space) or the equivalent s = nu(-zeta + i sqrt(1 - zeta^2))
  double spin = 0.0;   ///< spin speed of the mode [rad/s] (= nu / order on a synchronous line)
  double system_damping = std::numeric_limits<double>::quiet_NaN();  ///< c_a [N*s/m] (seed)
  double modal_mass = std::numeric_limits<double>::quiet_NaN();      ///< m_a (seed)
  double d_check = std::numeric_limits<double>::quiet_NaN();         ///< D_a (seed)
  double error_estimate = 0.0;  ///< estimated absolute error of nu [rad/s]
  int iterations = 0;
  /// Mode shape per DampedSystem::dofs() row, normalised so that the deflection entry of
  /// largest modulus is 1 (complex normalisation, spec Sec. 7.10).
  Eigen::VectorXcd shape;
};

struct DampedSearchResult {
  std::vector<DampedMode> modes;          ///< ascending in nu
  std::vector<std::string> warnings;      ///< no root, no convergence, suspected misses
  std::vector<DampedIteration> record;    ///< when DampedWindow::record
};

class WHIRL_API DampedEigenStrategy {
 public:
  virtual ~DampedEigenStrategy();
  virtual DampedSearchResult findModes(const DampedSystem& system, const DampedWindow& window) const = 0;
};

/// Log decrement of a damping ratio (NaN for |zeta| >= 1).
WHIRL_API double logDecrement(double zeta);

/// Index of the deflection row with the largest modulus (a slope row if there is none).
WHIRL_API Eigen::Index referenceRow(const std::vector<DampedDof>& dofs, const Eigen::VectorXcd& v);

template <> struct InterfaceKind<DampedEigenStrategy> {
  static constexpr const char* name = "damped_search";
  static constexpr int rank = 4;
};

}  // namespace whirl
