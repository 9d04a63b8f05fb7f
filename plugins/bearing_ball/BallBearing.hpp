#pragma once
/// @file BallBearing.hpp
/// Bearing `ball_bearing`: a single-row ball bearing (deep groove or angular contact) whose
/// stiffness follows from its geometry through Hertzian point contact, the quasi-static
/// load distribution over the balls and the centrifugal force on the balls (Jones' ball
/// equilibrium without gyroscopic moments and friction); or a user table of isotropic
/// stiffness against speed. Formulas and sources: docs/bearings.md, "ball_bearing".
///
/// Frame: x along the radial load (vertical), y horizontal, z the axis (+z: direction of the
/// axial preload on the inner ring). Inner ring rotates at the spin speed, outer ring fixed.
/// Ball j sits at the azimuth psi_j = 2 pi j / Z (a ball on the load line). The output is the
/// linearised stiffness of the inner ring relative to the outer ring at the static
/// equilibrium: lineal (x, y) and, if asked, angular (plane slopes); the lineal-angular
/// coupling terms of an angular-contact bearing are not representable and are dropped.
/// Damping is zero.
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Core>

#include "CoefficientTable.hpp"
#include "whirl/plugin/Registry.hpp"

namespace whirl::plugins::ball {

struct BallGeometry {
  int balls = 0;                 ///< Z
  double ball_diameter = 0.0;    ///< D [m]
  double pitch_diameter = 0.0;   ///< d_m [m]
  double inner_conformity = 0.52;  ///< f_i = r_i / D
  double outer_conformity = 0.52;  ///< f_o = r_o / D
  double contact_angle = 0.0;    ///< free contact angle alpha_0 [rad] (angular contact)
  double diametral_clearance = 0.0;  ///< P_d [m] (deep groove, rings centred)
  double elastic_modulus = 2.08e11;  ///< E of balls and rings [Pa]
  double poisson = 0.3;
  double density = 7850.0;       ///< ball material [kg/m^3]
};

/// Hertz point contact: load-deflection constant K with Q = K delta^1.5, from the principal
/// relative curvatures (Johnson, Contact Mechanics, 1985, Sec. 3.5; complete elliptic integrals).
struct HertzContact {
  double stiffness_constant = 0.0;  ///< K [N/m^1.5]
  double ellipticity = 0.0;         ///< a / b
  double semi_major_per_load = 0.0; ///< a / Q^(1/3) [m/N^(1/3)]
};
/// @param curvature_small, curvature_large relative curvatures A <= B [1/m] (A = 1/(2R'))
/// @param modulus combined modulus E* [Pa], 1/E* = sum (1 - nu^2)/E
HertzContact hertzContact(double curvature_small, double curvature_large, double modulus);

struct BallState {
  double inner_load = 0.0, outer_load = 0.0;    ///< Q_i, Q_o [N]
  double inner_angle = 0.0, outer_angle = 0.0;  ///< operating contact angles [rad]
};

struct BallEquilibrium {
  Eigen::Matrix<double, 5, 1> displacement;    ///< inner ring: x, y, z [m], slope x, slope y
  Eigen::Matrix<double, 5, 5> stiffness;       ///< d(load)/d(displacement), same order
  std::vector<BallState> balls;
  double centrifugal_force = 0.0;              ///< per ball [N]
};

class BallBearingModel {
 public:
  explicit BallBearingModel(const BallGeometry& g);

  /// Static equilibrium under radial load Fr (+x) and axial load Fa (+z) at spin Omega [rad/s].
  /// fixed_axial: the inner ring's axial position is held at 0 instead of carrying Fa.
  BallEquilibrium solve(double radial_load, double axial_load, double spin, bool fixed_axial) const;

  /// Ring loads (x, y, z, moment x, moment y) at a ring displacement, balls in equilibrium.
  Eigen::Matrix<double, 5, 1> loads(const Eigen::Matrix<double, 5, 1>& q, double spin,
                                    Eigen::Matrix<double, 5, 5>* stiffness = nullptr,
                                    std::vector<BallState>* balls = nullptr) const;

  double centrifugalForce(double spin) const;
  const HertzContact& inner() const { return inner_; }
  const HertzContact& outer() const { return outer_; }
  const BallGeometry& geometry() const { return g_; }

 private:
  // steps of loads(), per ball; A: curvature-centre offset (axial, radial) of the inner groove
  // from the outer groove, Fc: centrifugal force
  /// True if the ball touches the inner race (not unloaded, not resting on the outer race only).
  bool innerContact(const Eigen::Vector2d& A, double Fc) const;
  /// The centre V of ball j in equilibrium, F_i(A - V) - F_o(V) + Fc e_radial = 0 (damped
  /// Newton from the Hertzian split of the overlap), and the contacts' Jacobians Ji, Jo there;
  /// NumericalError if it does not converge.
  Eigen::Vector2d ballCentre(int j, const Eigen::Vector2d& A, double Fc, Eigen::Matrix2d& Ji,
                             Eigen::Matrix2d& Jo) const;

  BallGeometry g_;
  HertzContact inner_, outer_;
  double A0_ = 0, a1_ = 0, a2_ = 0, ri_ = 0, ro_ = 0, Ri_ = 0, mass_ = 0;
};

/// Coefficients from the geometric model at every speed (with a memo of the last speeds).
class BallBearing final : public BearingImpedance {
 public:
  BallBearing(const BallGeometry& g, double radial_load, double axial_load, bool fixed_axial, bool tilt);
  BearingCoefficients coefficients(double spin, double nu) const override;
  bool hasAngularCoefficients() const override { return tilt_; }
  const BallBearingModel& model() const { return model_; }

 private:
  BallBearingModel model_;
  double fr_, fa_;
  bool fixed_, tilt_;
  mutable std::mutex mutex_;
  mutable std::map<double, BearingCoefficients> memo_;  // by spin speed
};

/// Isotropic stiffness (and optionally damping) from a user table against speed.
class TabulatedBallBearing final : public BearingImpedance {
 public:
  TabulatedBallBearing(const std::string& file, tables::Outside outside);
  BearingCoefficients coefficients(double spin, double nu) const override { return table_->at(spin, nu); }
  bool hasAngularCoefficients() const override { return table_->hasAngularColumns(); }

 private:
  std::unique_ptr<tables::CoefficientTable> table_;
};

void register_into(Registry& registry);

}  // namespace whirl::plugins::ball
