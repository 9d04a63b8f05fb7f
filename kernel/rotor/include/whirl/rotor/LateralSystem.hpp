#pragma once
/// @file LateralSystem.hpp
/// The rotor's lateral dynamic stiffness for one whirl sense, assembled as a band matrix.
///
/// Formulation (docs/theory.md): every segment is split into the element's pieces. Runs of
/// consecutive pieces (with the element end inertias of the stations between them) form
/// *spans*: each span's transfer matrix is the product of its pieces' and points' transfer
/// matrices, limited to a total phase xi*L <= 2 so the product is well conditioned and the
/// span stays below its first clamped-clamped frequency (4.73). Each span becomes a
/// symmetric 4x4 dynamic stiffness on the (w, theta) degrees of freedom of its two end
/// nodes; span ends are the rotor ends and every station that carries a rigid body, a
/// bearing, a constraint or an action. The assembled band matrix has the same zeros as
/// the seed's Myklestad end determinant and no poles in the window; it is factored by LU
/// with partial pivoting in O(N) time and memory, without long chained products (which
/// overflow and cancel) and without the (L/l)^4 ill-conditioning of very short elements.
#include <string>
#include <vector>

#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/core/Export.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/linalg/BandMatrix.hpp"
#include "whirl/rotor/RotorModel.hpp"

namespace whirl {

/// A support acting on the rotor in the lateral system: a bearing model at a station.
struct Support {
  int station = 0;
  const BearingImpedance* bearing = nullptr;
  std::string name;    ///< for messages
  std::string origin;  ///< "file:line" for messages
};

/// The supports of a model: its [[bearing]] entries with their implementations (same order).
WHIRL_API std::vector<Support> modelSupports(const RotorModel& model,
                                             const std::vector<const BearingImpedance*>& bearings);

/// Scratch storage for repeated assembly/factorisation (allocation-free hot loop).
struct LateralWorkspace {
  BandMatrix<double> K;
  BandMatrix<double> scratch;
  std::vector<Matrix4d> piece_stiffness;
  std::vector<double> vector;
};

/// Scratch storage for the coupled (anisotropic) system: the two whirl senses' rotor parts and
/// the Hermitian matrix that joins them.
struct CoupledWorkspace {
  LateralWorkspace forward, backward;
  BandMatrix<Complex> H;
  BandMatrix<Complex> scratch;
};

class WHIRL_API LateralSystem {
 public:
  /// @param supports bearings acting on the rotor (isotropic stiffness part is used)
  /// @param nu_max   highest frequency [rad/s] the system will be evaluated at
  LateralSystem(const RotorModel& model, const ElementTransfer& element,
                std::vector<Support> supports, double nu_max);

  /// Piece boundaries ("points") along the rotor: every station plus the internal points of
  /// split segments. Mode shapes are reported at all of them.
  int pointCount() const { return int(point_z_.size()); }
  const std::vector<double>& pointPositions() const { return point_z_; }
  /// Point index of a station.
  int stationPoint(int station) const { return station_point_[std::size_t(station)]; }
  /// Degree-of-freedom nodes (span ends) and the band system size (2 per node).
  int nodeCount() const { return int(node_point_.size()); }
  int dofCount() const { return 2 * nodeCount(); }
  /// Node of a point, or -1 if the point lies inside a span.
  int pointNode(int point) const { return point_node_[std::size_t(point)]; }
  /// Total polar inertia of bodies and element end inertias [kg*m^2].
  double totalPolarInertia() const { return total_polar_; }
  const RotorModel& model() const { return model_; }

  /// Assemble K_s(Omega, nu) into ws.K. Bearings enter through their conservative
  /// isotropic stiffness; an anisotropic bearing is an InputError (it couples the senses).
  void assemble(const WhirlPoint& at, LateralWorkspace& ws) const;

  /// True if every support's stiffness is isotropic (isIsotropicStiffness) at (spin, nu): the
  /// whirl senses are then decoupled and assemble() applies.
  bool isotropicSupports(double spin, double nu) const;

  /// Assemble the coupled dynamic stiffness H(Omega, nu) of both whirl senses into ws.H, for
  /// anisotropic supports. With x + i y = F e^{i nu t} + conj(B) e^{-i nu t} at every node, the
  /// unknowns are the forward (F) and backward (B) components; per node the order is
  /// (F_w, F_theta, B_w, B_theta), so H is a band matrix of half-bandwidth 5 and size
  /// 2 dofCount(). Its diagonal blocks are the forward and backward K_s without supports; each
  /// support adds, per lineal and angular block of its symmetric stiffness part (the
  /// conservative part: damping and the skew, circulatory part are dropped as in assemble()),
  /// a = (Kxx + Kyy)/2 on both diagonals and b = (Kxx - Kyy)/2 + i (Kxy + Kyx)/2 at (F, B),
  /// conj(b) at (B, F). H is Hermitian: its determinant is real and its inertia count is the
  /// Wittrick-Williams count of the coupled system; with isotropic supports it is unitarily
  /// the block diagonal of the two senses' K_s (b = 0).
  void assembleCoupled(double spin, double nu, CoupledWorkspace& ws) const;

  /// det H(Omega, nu) times the pedestal terms (assembles and factors ws.H).
  WideReal coupledDeterminant(double spin, double nu, CoupledWorkspace& ws) const;
  /// Negative eigenvalues of H(Omega, nu) plus those of the pedestal terms.
  long coupledNegativeEigenvalues(double spin, double nu, CoupledWorkspace& ws) const;
  /// The pedestals of the coupled system: each clamped block's determinant and inertia
  /// (foldClampedBlock, coupled).
  void coupledPedestalTerms(double spin, double nu, WideReal* det, long* negatives) const;

  /// Forward and backward components (w, theta) at every point of a coupled nodal solution
  /// `x` (size 2 dofCount(), order of assembleCoupled), propagated through the spans as
  /// pointValues() does for each sense. Each output has 2 pointCount() values.
  void coupledPointValues(double spin, double nu, const std::vector<Complex>& x, CoupledWorkspace& ws,
                          std::vector<Complex>& forward, std::vector<Complex>& backward) const;

  /// det K_s(Omega, nu) (assembles and factors ws.K).
  WideReal determinant(const WhirlPoint& at, LateralWorkspace& ws) const;

  /// Number of negative eigenvalues of K_s(Omega, nu).
  long negativeEigenvalues(const WhirlPoint& at, LateralWorkspace& ws) const;

  /// The supports' pedestals as degrees of freedom (pedestalClampedBlocks; whirl-decoupled,
  /// so each block's isotropic part): multiplies `det` by each clamped stiffness and adds its
  /// sign to `negatives`. determinant() and negativeEigenvalues() include it; without it an
  /// undamped massive pedestal gives the determinant a pole that a search takes for a root.
  void pedestalTerms(const WhirlPoint& at, WideReal* det, long* negatives) const;

  /// True if the bearings' stiffness is the same at the two points (a frequency- and
  /// speed-independent support, so that the Wittrick-Williams count is exact).
  bool bearingsConstant(const WhirlPoint& a, const WhirlPoint& b) const;

  /// (w, theta) at every point from the nodal solution x (size dofCount()), propagating
  /// through each span's pieces from its left node. Returns 2*pointCount() values.
  std::vector<double> pointValues(const WhirlPoint& at, const std::vector<double>& x,
                                  LateralWorkspace& ws) const;

 private:
  struct PieceType {
    SegmentSection section;
    double length;
  };
  /// A span: points [first_point, last_point], pieces between consecutive points, the
  /// inertia of interior points as point transfers.
  struct Span {
    int first_point, last_point;
    int left_node;
  };
  struct NodeInertia {
    double mass = 0, mass_offset = 0, transverse = 0, polar = 0;
  };

  const RotorModel& model_;
  const ElementTransfer& element_;
  std::vector<Support> supports_;
  Matrix4d spanTransfer(const Span& s, const WhirlPoint& at, LateralWorkspace& ws) const;
  /// The rotor part of K_s (spans and nodal inertias, no supports, no constraints) into ws.K.
  void assembleRotor(const WhirlPoint& at, LateralWorkspace& ws) const;
  Matrix4d pointTransfer(int point, const WhirlPoint& at) const;
  void applyPointTransfer(int point, const WhirlPoint& at, Matrix4d& T) const;  ///< T <- P T
  // construction steps, in this order
  /// Splits every segment into the element's pieces: points, piece types, station points.
  void splitSegments(double nu_max);
  /// Point inertias: the element's end inertias of every segment, then the rigid bodies.
  void addInertias();
  /// Points that must be span ends: the rotor ends, bodies, supports, constraints, actions.
  std::vector<bool> requiredNodes() const;
  /// Cuts spans at the required nodes and wherever the accumulated phase would exceed the limit.
  void cutSpans(const std::vector<bool>& must_be_node, double nu_max);
  /// The degrees of freedom the constraints fix.
  void fixConstrainedDofs();

  std::vector<double> point_z_;
  std::vector<int> station_point_;
  std::vector<int> piece_type_;  // type of the piece from point i to i+1
  std::vector<PieceType> types_;
  std::vector<NodeInertia> inertia_;  // per point
  std::vector<int> node_point_, point_node_;
  std::vector<Span> spans_;
  std::vector<int> fixed_dofs_;
  std::vector<std::size_t> pedestal_supports_;  // supports that sit on a pedestal
  double total_polar_ = 0.0;
};

/// Determinant and inertia count of K_s at points, with its own workspace. A count followed
/// by the determinant at the same point shares one assembly (the count eliminates a copy, the
/// LU then factors the assembled matrix in place): searches that want both at a grid point
/// ask for the count first.
class WHIRL_API LateralEvaluator {
 public:
  explicit LateralEvaluator(const LateralSystem& system) : system_(system) {}
  WideReal determinant(const WhirlPoint& at);
  long negativeEigenvalues(const WhirlPoint& at);
  /// LU factors of K_s at the latest determinant() point (valid until the next call).
  const BandMatrix<double>& factors() const { return ws_.K; }

 private:
  const LateralSystem& system_;
  LateralWorkspace ws_;
  bool assembled_ = false;  ///< ws_.K holds K_s(at_), not yet factored
  WhirlPoint at_;
};

}  // namespace whirl
