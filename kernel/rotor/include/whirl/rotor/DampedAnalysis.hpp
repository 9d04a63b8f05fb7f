#pragma once
/// @file DampedAnalysis.hpp
/// Damped analyses on the Level-II rotor (spec Sec. 7.4-8.3): the damped system seen by the
/// damped eigen strategies, damped natural modes and stability at fixed speeds or on a
/// synchronous line (damped critical speeds), forced response to unbalance (synchronous) and
/// to rotating or space-fixed excitation (asynchronous), response recovered along the whole
/// rotor, bearing transmitted forces, and resonance peaks located exactly.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "whirl/search/Grid.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/core/Orbit.hpp"
#include "whirl/core/ProgressCallback.hpp"
#include "whirl/search/DampedEigenStrategy.hpp"

namespace whirl {

/// The damped Level-II rotor as a DampedSystem: Z(nu) = the altered whirl impedance with the
/// bearings' full K + i nu B (LevelTwo::whirlImpedance(p, false)), forward block, backward
/// block or the coupled 2 n_b matrix.
class WHIRL_API LevelTwoDampedSystem final : public DampedSystem {
 public:
  /// Fixed spin speed [rad/s].
  static LevelTwoDampedSystem atSpeed(const LevelTwo& l2, const ElementTransfer& element, double spin,
                                      WhirlProblem problem);
  /// Synchronous line: spin = nu / order (order 1: unbalance, damped critical speeds).
  static LevelTwoDampedSystem onOrderLine(const LevelTwo& l2, const ElementTransfer& element, double order,
                                          WhirlProblem problem);

  const std::vector<DampedDof>& dofs() const override { return dofs_; }
  DampedImpedance impedance(double nu) const override;
  double spin(double nu) const override { return synchronous_ ? nu / value_ : value_; }
  bool synchronous() const override { return synchronous_; }
  const AssembledRotor& rotor() const override { return l2_->levelOne().assembled(); }
  const ElementTransfer& element() const override { return *element_; }
  const std::vector<DampedSupport>& supports() const override { return supports_; }

  WhirlProblem problem() const { return problem_; }
  long evaluations() const { return evaluations_; }

 private:
  LevelTwoDampedSystem(const LevelTwo& l2, const ElementTransfer& element, double value, bool synchronous,
                       WhirlProblem problem);
  const LevelTwo* l2_;
  const ElementTransfer* element_;
  double value_;
  bool synchronous_;
  WhirlProblem problem_;
  std::vector<DampedDof> dofs_;
  std::vector<DampedSupport> supports_;
  mutable long evaluations_ = 0;
};

/// Whirl problems to solve over a grid: forward and/or backward when every bearing is
/// isotropic at every grid point, the coupled problem otherwise.
WHIRL_API std::vector<WhirlProblem> dampedProblems(const LevelTwo& l2, const std::vector<double>& grid,
                                                   const std::function<double(double)>& spin_of_nu,
                                                   bool forward, bool backward);

WHIRL_API const char* problemName(WhirlProblem p);

// ----------------------------------------------------------------------------------------
// Damped natural modes and stability

struct DampedModeRequest {
  std::vector<double> speeds;                        ///< [rad/s] (ignored when synchronous)
  std::vector<std::pair<double, double>> windows;    ///< frequency windows [rad/s]; synchronous: speed windows
  int points = 9;                                    ///< grid points per window
  std::vector<int> window_points;                    ///< per window (speed/frequency groups); empty: points
  GridSpacing spacing = GridSpacing::Geometric;
  int modes = 1;                                     ///< modes sought per window
  bool cap_modes = true;                             ///< report at most `modes` per window
  bool forward = true, backward = true;              ///< used when the bearings are isotropic
  bool synchronous = false;                          ///< damped critical speeds (nu = order * spin)
  double order = 1.0;
  std::vector<DampedStart> starts;                   ///< user starts, used in every window
  bool record = false;                               ///< keep the iteration records
  ProgressCallback progress;                         ///< optional: once per (speed, window)
};

struct DampedModeResult {
  DampedMode mode;
  WhirlProblem problem = WhirlProblem::Forward;
  int window = 0;                      ///< 0-based window index
  std::vector<LateralActionDof> dofs;  ///< action DOFs of `forward`, `backward`, `orbits`
  std::vector<Complex> forward, backward;  ///< whirl components of the shape per action DOF
  std::vector<Orbit> orbits;
};

struct DampedRecordEntry {
  double spin = 0.0;
  int window = 0;
  WhirlProblem problem = WhirlProblem::Forward;
  DampedIteration step;
};

struct DampedModeRun {
  std::vector<DampedModeResult> modes;
  std::vector<std::string> warnings;
  std::vector<DampedRecordEntry> record;
  long evaluations = 0;  ///< impedance evaluations
};

/// Damped modes in every window at every speed (or on the synchronous line). InputError on a
/// bad request (window outside (0, inf), fewer than 2 points, ...). Whatever the strategy, a
/// window reports only oscillating modes (screenDampedModes) and, with rq.cap_modes, at most
/// `rq.modes` of them.
WHIRL_API DampedModeRun dampedModes(const LevelTwo& l2, const ElementTransfer& element,
                                    const DampedEigenStrategy& strategy, const DampedModeRequest& rq);

/// The modes a window may report, from a strategy's result: an overdamped root (zeta >= 1, or
/// an eigenvalue with |Im s| <= 1e-9 |s|: it does not oscillate, and has no frequency or log
/// decrement) is not a mode, and at most `modes` are kept, the lowest in frequency. Every root
/// dropped is named in one warning added to `r.warnings`.
WHIRL_API void screenDampedModes(DampedSearchResult& r, int modes);

/// Splits a mode shape (rows of `system.dofs()`) into whirl components per action DOF.
WHIRL_API void shapeComponents(const LevelTwo& l2, const DampedSystem& system, const Eigen::VectorXcd& shape,
                               std::vector<Complex>& forward, std::vector<Complex>& backward);

// ----------------------------------------------------------------------------------------
// Forced response

/// A harmonic load at an action DOF, as whirl components [N or N*m] (spec Sec. 8.1).
struct LateralLoad {
  int station = 0;
  bool moment = false;                   ///< plane moment (slope DOF) instead of force
  Complex forward = 0.0, backward = 0.0;
};

/// An unbalance: mass moment m*e [kg*m] at a station, angle in the spin sense from the
/// reference mark [rad].
struct Unbalance {
  int station = 0;
  double amount = 0.0;
  double phase = 0.0;
};

/// Checks every load against the action stations (force loads need force capability, moments
/// moment capability); InputError naming the station and the valid ones otherwise.
WHIRL_API void checkLoads(const LevelOne& l1, const std::vector<LateralLoad>& loads, const std::string& context);
/// The same from the model's action stations (no Level I needed).
WHIRL_API void checkLoads(const RotorModel& model, const std::vector<LateralLoad>& loads, const std::string& context);

/// Unbalance forces at spin Omega: F_+ = m e Omega^2 e^{i phase}, F_- = 0.
WHIRL_API std::vector<LateralLoad> unbalanceLoads(const std::vector<Unbalance>& u, double spin);

/// Space-fixed load from Cartesian complex amplitudes (x vertical, y horizontal).
WHIRL_API LateralLoad spaceFixedLoad(int station, bool moment, Complex x, Complex y);

struct BearingForce {
  std::string name;
  int station = 0;
  Complex fx = 0.0, fy = 0.0;   ///< force transmitted to the bearing [N], complex amplitudes
  Orbit orbit;                  ///< of the force vector
};

struct ResponsePoint {
  double spin = 0.0, nu = 0.0;
  std::vector<LateralActionDof> dofs;
  std::vector<Complex> forward, backward;  ///< whirl components per action DOF [m or rad]
  std::vector<Orbit> orbits;               ///< per action DOF
  std::vector<BearingForce> bearing_forces;
};

/// x_w = Z_w^-1 F_w at (spin, nu) with the damped Level-II impedance. NumericalError if the
/// impedance is singular there (an undamped resonance exactly at the point).
WHIRL_API ResponsePoint forcedResponse(const LevelTwo& l2, double spin, double nu,
                                       const std::vector<LateralLoad>& loads);

/// Response recovered at every station of the rotor: whirl components of deflection and slope.
struct StationResponse {
  int station = 0;
  double z = 0.0;
  Complex w_forward = 0.0, w_backward = 0.0, slope_forward = 0.0, slope_backward = 0.0;
  Orbit deflection, slope;
};
WHIRL_API std::vector<StationResponse> responseAlongRotor(const LevelTwo& l2, const ResponsePoint& r);

/// A local maximum of a response amplitude (major radius at one action DOF) over a sweep,
/// refined on the exact response (golden-section / parabolic search between the grid
/// neighbours) to `tolerance` relative.
struct ResponsePeak {
  int dof = 0;
  double at = 0.0;  ///< speed (synchronous) or frequency [rad/s] of the maximum
  double amplitude = 0.0;
  int grid_index = 0;
  ResponsePoint response;
};
WHIRL_API std::vector<ResponsePeak> responsePeaks(const std::vector<double>& parameter,
                                                  const std::vector<ResponsePoint>& sweep,
                                                  const std::function<ResponsePoint(double)>& evaluate,
                                                  double tolerance = 1e-9);

}  // namespace whirl
