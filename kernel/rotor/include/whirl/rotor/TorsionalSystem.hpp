#pragma once
/// @file TorsionalSystem.hpp
/// The rotor's torsional dynamic stiffness, assembled as a band matrix (spec Sec. 4).
///
/// Formulation (docs/theory.md, "Torsion"): the same construction as LateralSystem with one
/// degree of freedom (the twist phi) per node. Every segment is split into the element's
/// pieces; runs of consecutive pieces form *spans* whose 2x2 transfer matrix (state
/// t = (phi, T), T = GJ dphi/dz) is the product of the pieces' torsional transfers, limited
/// to a total torsional phase k*L <= 2 (k = nu sqrt(rho J_m / GJ)), so a span stays below its
/// first clamped-clamped frequency (phase pi) and its dynamic stiffness has no pole in the
/// window. Span ends are the rotor ends and every station carrying a rigid body, a
/// torsional spring, a twist constraint or a torque action. The nodal terms are
/// k_t - nu^2 I_p (springs to ground, rigid-body polar inertias); a twist constraint replaces
/// its row and column by the identity. The element's `endInertia` is not used: its polar
/// part is the lateral gyroscopic correction, and torsional inertia is part of the
/// element's torsional transfer (spec Sec. 5.3).
///
/// The tridiagonal matrix K(nu) is symmetric and decreases with nu, so its determinant has
/// the natural frequencies as zeros and its negative-eigenvalue count is the exact
/// Wittrick-Williams count of the natural frequencies below nu (including the rigid-body
/// root at 0 of a free rotor). det K times the product of the spans' transfer entries
/// F(0,1) is the seed's Holzer end torque H_t(nu) (spec Sec. 4.3).
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/WideReal.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/linalg/BandMatrix.hpp"
#include "whirl/rotor/RotorModel.hpp"

namespace whirl {

/// Scratch storage for repeated assembly/factorisation (allocation-free hot loop).
struct TorsionalWorkspace {
  BandMatrix<double> K;
  BandMatrix<double> scratch;
  std::vector<Matrix2d> piece_transfer;
  std::vector<Matrix2d> span_transfer;
};

class WHIRL_API TorsionalSystem {
 public:
  /// @param nu_max highest frequency [rad/s] the system will be evaluated at
  TorsionalSystem(const RotorModel& model, const ElementTransfer& element, double nu_max);

  /// Piece boundaries ("points"): every station plus the internal points of split segments.
  int pointCount() const { return int(point_z_.size()); }
  const std::vector<double>& pointPositions() const { return point_z_; }
  /// Point index of a station.
  int stationPoint(int station) const { return station_point_[std::size_t(station)]; }
  /// Nodes (span ends) = degrees of freedom.
  int dofCount() const { return int(node_point_.size()); }
  /// Node of a point, or -1 if the point lies inside a span.
  int pointNode(int point) const { return point_node_[std::size_t(point)]; }
  /// Total polar inertia of the rigid bodies [kg*m^2] (the shaft's is in the element).
  double bodyPolarInertia() const { return body_polar_; }
  /// True if a torsional spring or a twist constraint ties the rotor to ground.
  bool grounded() const { return grounded_; }
  const RotorModel& model() const { return model_; }

  /// Assemble K(nu) into ws.K (and the span transfers into ws.span_transfer).
  void assemble(double nu, TorsionalWorkspace& ws) const;

  /// det K(nu) (assembles and factors ws.K).
  WideReal determinant(double nu, TorsionalWorkspace& ws) const;

  /// Number of negative eigenvalues of K(nu) = number of natural frequencies below nu
  /// (exact, counting a free rotor's rigid-body root at 0).
  long negativeEigenvalues(double nu, TorsionalWorkspace& ws) const;

  /// The Holzer end torque H_t(nu) (spec Sec. 4.3): start at the free left end with
  /// (phi, T) = (1, 0), propagate through every point and piece, including torsional springs
  /// (T_R = T_L + (k - nu^2 I_p) phi); H_t is the torque just right of the last station
  /// [N*m/rad]. Computed as det K * prod F_span(0,1), which is that product exactly. With
  /// twist constraints the same expression is the product, over the parts between
  /// constraints, of each part's Holzer residual (its end twist if it ends at a constraint,
  /// its end torque otherwise, each part after a constraint started from (0, 1)): it has
  /// the constrained rotor's natural frequencies as its zeros.
  double endTorque(double nu, TorsionalWorkspace& ws) const;

  /// Twist at every point from the nodal twists x (size dofCount()), propagating through
  /// each span's pieces from its left node. Returns pointCount() values.
  std::vector<double> pointValues(double nu, const std::vector<double>& x,
                                  TorsionalWorkspace& ws) const;

 private:
  struct Span {
    int first_point, last_point;
    int left_node;
  };

  const RotorModel& model_;
  const ElementTransfer& element_;
  void pieceTransfers(double nu, TorsionalWorkspace& ws) const;
  Matrix2d spanTransfer(const Span& s, const TorsionalWorkspace& ws) const;
  // construction steps, in this order
  /// Splits every segment into the element's pieces: points, piece types, station points.
  void splitSegments(double nu_max);
  /// Points that must be span ends: the rotor ends, bodies, springs, twist constraints, torques.
  std::vector<bool> requiredNodes() const;
  /// Cuts spans at the required nodes and wherever the accumulated phase would exceed the limit.
  void cutSpans(const std::vector<bool>& must_be_node, double nu_max);
  /// Nodal inertias and springs, twist constraints, grounding and the bodies' polar inertia.
  void addNodalTerms();
  /// NumericalError if a span passes its clamped-clamped frequency below nu_max (a pole of its
  /// dynamic stiffness, and a wrong root count: the element's pieces are too long).
  void checkSpans(double nu_max) const;

  std::vector<double> point_z_;
  std::vector<int> station_point_;
  std::vector<int> piece_type_;  // type of the piece from point i to i+1
  std::vector<SegmentSection> type_section_;
  std::vector<double> type_length_;
  std::vector<double> node_term_inertia_;  // polar inertia of the bodies per node
  std::vector<double> node_term_spring_;   // spring stiffness to ground per node
  std::vector<int> node_point_, point_node_;
  std::vector<Span> spans_;
  std::vector<int> fixed_dofs_;
  double body_polar_ = 0.0;
  bool grounded_ = false;
};

}  // namespace whirl
