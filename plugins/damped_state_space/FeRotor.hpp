#pragma once
/// @file FeRotor.hpp
/// The finite-element model of the `state_space` strategy: the rotor of a DampedSystem as
/// consistent-mass Euler-Bernoulli (Hermite cubic) elements, `elements_per_segment` per
/// segment, with the rigid bodies, the element's end inertias (the seed's half-segment rotary
/// and polar correction), the gyroscopic matrix, the constraints, the bearings' full 16
/// coefficients and, for a bearing on a pedestal, the pedestal's own degrees of freedom.
///
/// Two forms of the same model:
/// - Cartesian: per node the free DOFs of (x deflection, x slope, y deflection, y slope), then
///   those of any pedestal at that station; real matrices, valid for every bearing.
/// - Whirl (complex): one complex coordinate z = x + i y per plane DOF; valid only when every
///   bearing is isotropic (Kxx = Kyy, Kxy = -Kyx, the same for B); half the size.
/// DOFs are numbered node by node, so every matrix is banded with a half-bandwidth set by
/// the few DOFs of two neighbouring nodes (stored sparse, factored as a band).
#include <vector>

#include <Eigen/SparseCore>

#include "whirl/search/DampedEigenStrategy.hpp"

namespace whirl::plugins::state_space {

using SparseC = Eigen::SparseMatrix<Complex>;

/// K + s C + s^2 M = 0 at frozen bearing coefficients and spin, stored equilibrated: the
/// matrices are D K D, D C D, D M D with D = diag(scale) chosen so that the stiffness
/// diagonal is 1 (deflections and slopes differ by orders of magnitude; a band LU of the
/// equilibrated matrix keeps eigenvalues accurate to round-off). Vectors passed to and from
/// QuadraticEigen are physical: x = D x_scaled.
struct Quadratic {
  SparseC K, C, M;
  Eigen::VectorXd scale;
  int band = 0;  ///< half-bandwidth (|i - j| <= band for every entry)
  /// Frobenius norms of K, C, M (set by FeRotor with the matrices; the backward error's scale)
  double norm_K = 0.0, norm_C = 0.0, norm_M = 0.0;
  Eigen::Index size() const { return K.rows(); }
};

/// The plane DOFs of one rotor station (-1: constrained).
struct StationDofs {
  int w = -1, theta = -1;
};

/// The coefficients acting on the journal of every support at (spin, nu): for a bearing on a
/// pedestal, those of the bearing between journal and pedestal.
std::vector<BearingCoefficients> supportCoefficients(const DampedSystem& system, double spin, double nu);

class FeRotor {
 public:
  FeRotor(const DampedSystem& system, int elements_per_segment);

  /// Plane DOFs (free, numbered node by node; pedestal DOFs follow their station's node).
  int planeSize() const { return int(plane_x_.size()); }
  /// Cartesian index of plane DOF p in the x and in the y plane.
  int xIndex(int p) const { return plane_x_[std::size_t(p)]; }
  int yIndex(int p) const { return plane_x_[std::size_t(p)] + offset_y_[std::size_t(p)]; }
  const StationDofs& station(int s) const { return node_dofs_[std::size_t(s * elements_per_segment_)]; }

  /// The model at spin [rad/s] with the supports' coefficients at (spin, nu) (for a bearing on
  /// a pedestal, those of the bearing on it).
  Quadratic cartesian(const DampedSystem& system, double spin, double nu) const;
  Quadratic whirl(const DampedSystem& system, double spin, double nu) const;

 private:
  struct Entry {
    int i, j;
    double v;
  };
  struct SupportDofs {
    StationDofs journal;
    StationDofs pedestal;  // -1 where the support has no pedestal DOF
  };
  void assembleShaft(const DampedSystem& system, int ne);
  void number(const DampedSystem& system, int ne);
  Quadratic finish(std::vector<Eigen::Triplet<Complex>>& k, std::vector<Eigen::Triplet<Complex>>& c,
                   std::vector<Eigen::Triplet<Complex>>& m, int n) const;

  std::vector<int> plane_x_;    // plane DOF -> Cartesian x index
  std::vector<int> offset_y_;   // plane DOF -> distance of its y twin from the x one
  std::vector<StationDofs> node_dofs_;  // per FE node; station s is node s * elements_per_segment_
  int elements_per_segment_ = 1;
  std::vector<SupportDofs> supports_;
  std::vector<Entry> mass_, stiffness_, polar_;  // one plane, plane-DOF indices
  std::vector<double> pedestal_mass_, pedestal_k_, pedestal_b_;  // per plane DOF (0 off pedestals)
  int cartesian_size_ = 0;
};

}  // namespace whirl::plugins::state_space
