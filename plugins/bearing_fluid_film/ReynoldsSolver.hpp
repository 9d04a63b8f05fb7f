#pragma once
/// @file ReynoldsSolver.hpp
/// Finite-length plain journal bearing: isoviscous incompressible Reynolds equation,
/// second-order finite-volume discretisation, static equilibrium and the linearised
/// stiffness and damping coefficients by perturbation (docs/bearings.md, "reynolds_journal").
///
/// Dimensionless form (theta from +x toward +y, zeta = z/R in [-L/D, L/D], H = h/C,
/// P = p C^2/(mu omega R^2), tau = omega t):
///     d/dtheta(H^3 dP/dtheta) + d/dzeta(H^3 dP/dzeta) = 6 dH/dtheta + 12 dH/dtau
///     H = 1 - (eps_x + tau_x zeta) cos(theta) - (eps_y + tau_y zeta) sin(theta)
/// with P = 0 at both bearing ends and in the axial grooves (ambient supply pressure).
/// Cavitation conditions:
///   reynolds        - Swift-Stieber (film rupture with P = 0 and zero pressure gradient),
///                     solved exactly as the complementarity problem P >= 0 (Christopherson),
///                     by a primal-dual active-set method;
///   half_sommerfeld - full-film solution with negative pressures discarded (Guembel);
///   none            - full film, negative pressures kept (Sommerfeld).
/// Linearisation: the perturbation pressures solve the linearised equation on the
/// equilibrium's pressurised region with zero perturbation in the cavitated region (Lund).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "FilmCoefficients.hpp"

namespace whirl::plugins::fluid {

enum class Cavitation { Reynolds, HalfSommerfeld, None };
Cavitation parseCavitation(const std::string& text);
const char* name(Cavitation c);

struct ReynoldsOptions {
  double length_over_diameter = 0.5;
  /// Two axial grooves at ambient pressure centred at +-90 deg from the load line (the
  /// horizontal), each of this angular width [rad]; 0 = an ungrooved 360 deg film.
  double groove_width = 0.0;
  Cavitation cavitation = Cavitation::Reynolds;
  int n_theta = 120;  ///< circumferential cells (periodic)
  int n_axial = 30;   ///< axial cells over the full length (nodes: n_axial + 1)
};

/// Grid of `reynolds_journal` when the model does not give one (docs/bearings.md): cells
/// square enough, in (theta, zeta = z/R), for the film-rupture line and the axial pressure
/// profile at every L/D:
///   circumferential cell  dtheta <= min(2 pi/240, (L/D)/7)   (short bearings: the rupture
///                                                            boundary layer is ~L/D wide)
///   axial cell            dzeta  <= 3 dtheta, and >= 24 axial cells (the axial parabola's
///                                                            quadrature sets S at small L/D)
/// each count rounded up to a multiple of 8 and kept within the parameters' limits
/// (2000 circumferential, 1000 axial cells). `n_theta` > 0 keeps a given circumferential count
/// (the axial one then follows from it).
struct ReynoldsGrid {
  int n_theta = 0, n_axial = 0;
};
ReynoldsGrid automaticGrid(double length_over_diameter, int n_theta = 0);

/// Film force and moment for one journal state (dimensionless: force / (mu omega R^4/C^2),
/// plane moment / (mu omega R^5/C^2)).
struct FilmLoad {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  int active_set_iterations = 0;
};

class ReynoldsSolver {
 public:
  explicit ReynoldsSolver(ReynoldsOptions options);

  const ReynoldsOptions& options() const { return o_; }

  /// Film load with the journal centre at eps (x, y), moving at deps = d eps / d tau.
  FilmLoad load(const Eigen::Vector2d& eps, const Eigen::Vector2d& deps = Eigen::Vector2d::Zero()) const;

  /// Static equilibrium under a load along +x and the dimensionless coefficients, at
  /// eccentricity ratio eps (0 < eps < 1).
  FilmCharacteristics atEccentricity(double eps) const;

  /// The same at a Sommerfeld number S (eps found by Brent's method on ln S(eps)).
  FilmCharacteristics atSommerfeld(double S) const;

 private:
  struct Solution;
  /// @param start initial pressurised region (by unknown) of the active-set iteration, e.g. a
  /// nearby state's; null: where the right-hand side is non-negative. The solution is the
  /// complementarity problem's unique one either way; a close start needs fewer iterations.
  Solution solve(const Eigen::Vector2d& eps, const Eigen::Vector2d& deps,
                 const std::vector<char>* start = nullptr) const;
  FilmLoad integrate(const Eigen::VectorXd& P) const;

  // steps of solve()
  struct Faces;
  /// The face coefficients and right-hand side at the solution's journal state.
  Faces faces(const Solution& s, const Eigen::Vector2d& deps) const;
  /// The unknowns east, west, north and south of unknown u (-1: a Dirichlet node).
  void neighbours(int u, int out[4]) const;
  /// Row u of the full-film matrix times P.
  double applyM(const Faces& fc, const Eigen::VectorXd& P, int u) const;
  /// Factors the system on the solution's free set (s.local, s.factor) and solves it (s.P).
  void solveOnFreeSet(const Faces& fc, Solution& s) const;
  /// Primal-dual active-set update of the complementarity problem P >= 0, M P - f >= 0;
  /// false if the free set stays as it is (s solves the problem).
  bool updateActiveSet(const Faces& fc, Solution& s) const;

  // steps of atEccentricity()
  /// The attitude angle at which the film force points along -x; s and l are left at it.
  double equilibriumAttitude(double eps, Solution& s, FilmLoad& l) const;
  /// Right-hand sides of the stiffness (rk) and damping (rb) perturbation of parameter p
  /// (0 ex, 1 ey, 2 tx, 3 ty) at the equilibrium s.
  void perturbationRhs(const Solution& s, int p, Eigen::VectorXd& rk, Eigen::VectorXd& rb) const;
  /// Film load of a perturbation right-hand side, solved on the equilibrium's pressurised region.
  FilmLoad perturbationLoad(const Solution& s, const Eigen::VectorXd& rhs_full) const;

  ReynoldsOptions o_;
  int nt_, nz_;          // nodes: nt_ around (periodic), nz_ + 1 along
  double dt_, dz_, lambda_;
  std::vector<int> unknown_;  // node -> unknown index or -1 (Dirichlet P = 0)
  std::vector<int> node_of_;  // unknown -> node
};

}  // namespace whirl::plugins::fluid
