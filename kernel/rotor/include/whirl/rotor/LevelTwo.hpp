#pragma once
/// @file LevelTwo.hpp
/// Level II of the seed's impedance method (spec Sec. 6.2-6.4): the nominal springs at the
/// action stations are replaced by actual bearings (16 coefficients, any dependence on
/// Omega and nu, optionally through a pedestal) by altering the small Level-I impedance,
/// never the rotor. The Level-II bearing list is the complete set of actual supports: every
/// nominal spring is removed (spec: Z += Z_b - k_nom I) and the listed bearings are added, so
/// bearings may be added, removed or moved between action stations freely.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "whirl/search/Grid.hpp"
#include "whirl/rotor/LevelOne.hpp"
#include "whirl/core/Orbit.hpp"
#include "whirl/search/EigenStrategy.hpp"

namespace whirl {

/// An actual bearing placed at an action station for Level II.
struct BearingPlacement {
  std::string name;
  int station = 0;
  const BearingImpedance* bearing = nullptr;
};

/// What LevelOne and LevelTwo check of a model and Level-II placements, without building Level
/// I: the model has a lateral action DOF, and every placement sits at an action station with
/// force capability (and moment capability if its bearing declares angular coefficients).
/// InputError naming the bearing otherwise.
WHIRL_API void checkLevelTwoInputs(const RotorModel& model, const std::vector<BearingPlacement>& bearings);

/// The seed's anisotropy measure of one bearing (spec Sec. 6.4, per coefficient type and
/// with damping scaled by nu so that K and nu*B are compared in the same unit).
WHIRL_API double anisotropy(const BearingCoefficients& c, double nu);

class WHIRL_API LevelTwo {
 public:
  /// Checks that every placement sits at an action station with force capability (and with
  /// moment capability if its angular coefficients are not zero at (0, 0)).
  LevelTwo(const LevelOne& level_one, std::vector<BearingPlacement> bearings);

  const LevelOne& levelOne() const { return level1_; }
  const std::vector<BearingPlacement>& bearings() const { return bearings_; }

  /// The altered impedance in whirl form, ordered [all forward DOFs; all backward DOFs]
  /// (2 n_b, complex). `conservative`: bearings enter with their symmetric stiffness only
  /// (damping and the skew part of K dropped, spec Sec. 7.2).
  Eigen::MatrixXcd whirlImpedance(const LevelOnePoint& p, bool conservative) const;

  /// True if every bearing is isotropic at (spin, nu) (anisotropy <= 1e-8): forward and
  /// backward whirl then stay decoupled.
  bool isotropic(double spin, double nu) const;

 private:
  const LevelOne& level1_;
  std::vector<BearingPlacement> bearings_;
  std::vector<int> lin_dof_, ang_dof_;  // action-DOF index of each bearing (-1: none)
  std::vector<double> nominal_lin_, nominal_ang_;  // Level-I nominal spring per action DOF
};

/// Which whirl problem a conservative Level-II search solves.
enum class WhirlProblem { Forward, Backward, Coupled };

/// f(nu) = det(Zhat) * det(K_clamped) of the conservative altered rotor at fixed spin
/// (Zhat = Z / nu^2 as in the seed); pole-free, with an exact-when-monotone root count.
class WHIRL_API LevelTwoFrequencyFunction : public CharacteristicFunction {
 public:
  LevelTwoFrequencyFunction(const LevelTwo& l2, double spin, WhirlProblem problem, bool count_exact);
  WideReal value(double nu) const override;
  std::optional<RootCount> rootsBelow(double nu) const override;
  long evaluations() const { return evaluations_; }

 private:
  Eigen::MatrixXcd block(const LevelOnePoint& p) const;
  void pedestalTerms(double nu, WideReal* f, long* negatives) const;
  const LevelTwo& l2_;
  double spin_;
  WhirlProblem problem_;
  bool exact_;
  mutable long evaluations_ = 0;
};

/// Synchronous version: f(Omega) with nu = order * Omega (critical speeds, IRUN 1).
class WHIRL_API LevelTwoOrderLineFunction : public CharacteristicFunction {
 public:
  LevelTwoOrderLineFunction(const LevelTwo& l2, double order, WhirlProblem problem, bool count_exact);
  WideReal value(double spin) const override;
  std::optional<RootCount> rootsBelow(double spin) const override;

 private:
  LevelTwoFrequencyFunction at(double spin) const;
  const LevelTwo& l2_;
  double order_;
  WhirlProblem problem_;
  bool exact_;
};

/// A conservative Level-II mode: frequency and the orbit of every action DOF.
struct LevelTwoMode {
  double spin = 0.0, frequency = 0.0, error_estimate = 0.0;
  WhirlProblem problem = WhirlProblem::Forward;
  std::vector<std::complex<double>> forward, backward;  ///< whirl components per action DOF
  std::vector<Orbit> orbits;                             ///< per action DOF
};

struct ResonanceRequest {
  std::vector<double> speeds;  ///< [rad/s]
  double nu_min = 0.0, nu_max = 0.0;
  int points = 40;
  GridSpacing spacing = GridSpacing::Geometric;
  bool forward = true, backward = true;  ///< used when the bearings are isotropic
};

/// Asynchronous resonances (IRUN 3): undamped natural frequencies of the Level-II rotor at
/// fixed speeds; decoupled forward/backward when every bearing is isotropic over the window,
/// coupled (elliptic orbits) otherwise.
WHIRL_API std::vector<LevelTwoMode> asynchronousResonances(const LevelTwo& l2, const EigenStrategy& search,
                                                           const ResonanceRequest& rq,
                                                           std::vector<std::string>* warnings = nullptr,
                                                           long* evaluations = nullptr);

/// Mode at a root: null vector of the conservative altered impedance, normalised so that the
/// largest deflection DOF has major radius 1 and zero phase.
WHIRL_API LevelTwoMode levelTwoMode(const LevelTwo& l2, double spin, double nu, WhirlProblem problem);

}  // namespace whirl
