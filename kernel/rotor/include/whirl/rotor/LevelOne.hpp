#pragma once
/// @file LevelOne.hpp
/// Level I of the seed's impedance method (spec Sec. 5.6-6.1): the rotor on its nominal
/// isotropic springs, condensed to the lateral degrees of freedom of its action stations.
///
/// At each (Omega, nu) and for each whirl sense s, Z_s is the dynamic-stiffness Schur
/// complement of K_s onto the action DOFs (equal to the inverse of the seed's mobility
/// A_s): the generalised force needed per unit action-DOF displacement with every other
/// degree of freedom free. Z_s is real and symmetric. With it we keep det and inertia of
/// K_s with the action DOFs clamped, so that det(Z_s + dZ) * det(K_clamped) is the pole-free
/// determinant of the whole altered rotor (no spurious sign changes at clamped-action
/// resonances, spec Sec. 7.2 pitfall) and the Wittrick-Williams count of the altered rotor is
/// neg(K_clamped) + neg(Z_s + dZ) (Haynsworth inertia additivity).
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "whirl/rotor/LateralSystem.hpp"
#include "whirl/search/DampedEigenStrategy.hpp"

namespace whirl {

/// One lateral action degree of freedom: deflection (force) or slope (moment) at a station.
struct LateralActionDof {
  int station = 0;
  bool slope = false;
};

/// Action DOFs in the seed's order: stations in input order, deflection before slope.
WHIRL_API std::vector<LateralActionDof> lateralActionDofs(const RotorModel& model);

struct LevelOnePoint {
  double spin = 0.0, nu = 0.0;
  Eigen::MatrixXd Z[2];        ///< [0] forward, [1] backward impedance on the action DOFs
  WideReal det_clamped[2];     ///< det K_s with the action DOFs clamped
  long neg_clamped[2] = {0, 0};///< its number of negative eigenvalues
};

class WHIRL_API LevelOne {
 public:
  /// The rotor of `model` on its nominal springs (model.nominal_springs), evaluated with
  /// `element` up to nu_max. Requires at least one lateral action DOF.
  /// @param element_id describes the element plugin and its parameters (cache identity)
  LevelOne(const RotorModel& model, const ElementTransfer& element, double nu_max,
           const std::string& element_id = "");
  ~LevelOne();

  const std::vector<LateralActionDof>& dofs() const { return dofs_; }
  const LateralSystem& system() const { return *system_; }
  const RotorModel& model() const { return model_; }
  /// The rotor as the damped strategies see it (sections, bodies, constraints).
  const AssembledRotor& assembled() const { return rotor_view_; }

  /// Level-I impedance at (spin, nu), both senses (one computation when spin = 0). Every
  /// point is kept in memory; a point evaluated again (exactly the same spin and nu) is
  /// returned from memory.
  LevelOnePoint evaluate(double spin, double nu) const;

  /// Identity of the Level-I inputs (rotor, nominal springs, action stations, constraints,
  /// element description and frequency range): a cache file is used only if it matches.
  const std::string& identity() const { return identity_; }
  /// Load points saved by an earlier run. Returns false (and loads nothing) if the file does
  /// not exist or belongs to other Level-I inputs; InputError if it is corrupt.
  bool loadCache(const std::string& path);
  /// Save every point held in memory (the Level-I "interim file" of the seed).
  void saveCache(const std::string& path) const;

  struct CacheStats {
    long computed = 0;             ///< points computed in this run
    long reused = 0;               ///< evaluations answered from memory or the cache file
    double seconds_computing = 0;  ///< time spent computing points in this run
    double seconds_saved = 0;      ///< time the reused points took when they were computed
  };
  CacheStats cacheStats() const { return stats_; }

  /// Response (w, theta) at every point of the rotor for whirl sense s to given action-DOF
  /// displacements x (e.g. a mode shape): the free DOFs follow from K_ii x_i = -K_ia x_a.
  std::vector<double> pointResponse(double spin, double nu, Whirl s, const Eigen::VectorXd& x) const;

 private:
  void impedance(const WhirlPoint& at, Eigen::MatrixXd& Z, WideReal& det, long& neg) const;

  const RotorModel& model_;
  AssembledRotor rotor_view_;
  std::vector<LateralActionDof> dofs_;
  std::vector<int> band_dof_;  // band index of each action DOF
  std::vector<std::unique_ptr<BearingImpedance>> springs_;
  std::unique_ptr<LateralSystem> system_;
  mutable LateralWorkspace ws_;
  mutable BandMatrix<double> assembled_;
  struct Cached {
    LevelOnePoint point;
    double seconds = 0.0;
  };
  std::string identity_;
  mutable std::map<std::pair<double, double>, Cached> cache_;
  mutable CacheStats stats_;
};

}  // namespace whirl
