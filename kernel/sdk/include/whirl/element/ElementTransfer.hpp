#pragma once
/// @file ElementTransfer.hpp
/// Interface: the dynamic behaviour of one uniform shaft segment.
///
/// Contract
/// - The kernel evaluates a segment of length L as `pieces(s, nu_max)` equal pieces of
///   length L/pieces joined end to end, for every frequency nu <= nu_max of one analysis
///   window. An exact element may split for numerical conditioning only (splitting an exact
///   solution changes nothing); an approximate one uses the count as its discretisation.
/// - `lateralTransfer` returns the real 4x4 transfer matrix of one piece for one whirl
///   sense, state u = (w, theta, M, V) with theta = dw/dz, M = EI dtheta/dz, V = dM/dz
///   (so V' = nu^2 mu w): u_right = F u_left. Positive mass gives det F = 1.
/// - `torsionalTransfer` returns the 2x2 transfer of one piece, state t = (phi, T),
///   T = GJ dphi/dz: t_right = F t_left.
/// - `endInertia` is the rigid-body inertia the model lumps at EACH end of the whole
///   segment (for instance the seed's half-segment rotary and gyroscopic correction, or a
///   lumped model's end masses); the kernel adds it to the end stations' lateral point
///   terms. Torsion does not use it: the shaft's torsional inertia belongs in
///   `torsionalTransfer` (spec Sec. 5.3).
/// - All quantities SI; implementations are stateless after construction and thread-safe.
#include <algorithm>
#include <cmath>

#include "whirl/core/Export.hpp"
#include "whirl/core/Types.hpp"
#include "whirl/plugin/PluginInfo.hpp"

namespace whirl {

/// Section and mass properties of one uniform segment (SI).
struct SegmentSection {
  double length = 0.0;  ///< [m]
  double EI = 0.0;      ///< bending stiffness E*I_s [N*m^2]
  double GJ = 0.0;      ///< torsional stiffness G*J_s [N*m^2]
  double mu = 0.0;      ///< mass per length rho*A_m [kg/m]
  double rhoI = 0.0;    ///< transverse (diametral) mass moment per length rho*I_m [kg*m]
  double rhoJ = 0.0;    ///< polar mass moment per length rho*J_m [kg*m]
};

/// Rigid-body inertia lumped at a station (SI).
struct EndInertia {
  double mass = 0.0;        ///< [kg]
  double transverse = 0.0;  ///< transverse (diametral) moment of inertia J_t [kg*m^2]
  double polar = 0.0;       ///< polar moment of inertia I_p [kg*m^2]
};

/// Most pieces the kernel cuts one segment into; `pieces()` returns at most
/// kMaxPiecesPerSegment + 1, which means "more than the limit" (the kernel refuses the
/// window with a message naming the segment). docs/user-guide.md, "Limits and input errors".
inline constexpr int kMaxPiecesPerSegment = 10000;
/// Most pieces of all segments of one lateral or torsional system together.
inline constexpr long kMaxPiecesTotal = 1000000;

/// ceil(x) as a piece count >= 1, kMaxPiecesPerSegment + 1 for larger or non-finite x
/// (never int(ceil(inf)), which is undefined).
inline int boundedPieces(double x) {
  if (!(x <= double(kMaxPiecesPerSegment))) return kMaxPiecesPerSegment + 1;
  return std::max(1, int(std::ceil(x)));
}

class WHIRL_API ElementTransfer {
 public:
  virtual ~ElementTransfer();

  /// Number of equal pieces (1..kMaxPiecesPerSegment + 1) used for frequencies up to nu_max [rad/s].
  virtual int pieces(const SegmentSection& s, double nu_max) const = 0;

  /// Lateral transfer matrix of one piece of length `piece_length` at `at`.
  virtual Matrix4d lateralTransfer(const SegmentSection& s, double piece_length,
                                   const WhirlPoint& at) const = 0;

  /// Torsional transfer matrix of one piece at frequency nu [rad/s].
  virtual Matrix2d torsionalTransfer(const SegmentSection& s, double piece_length,
                                     double nu) const = 0;

  /// Inertia lumped at each end of the whole segment.
  virtual EndInertia endInertia(const SegmentSection& s) const = 0;
};

/// Symmetric dynamic stiffness of a lateral piece from its transfer matrix: maps
/// (w_L, theta_L, w_R, theta_R) to the nodal loads (V_L, -M_L, -V_R, M_R), i.e. the
/// external force and plane moment needed at the two nodes. Requires the (w,theta)-(M,V)
/// block of F to be regular (true below the piece's first clamped-clamped frequency).
WHIRL_API Matrix4d lateralDynamicStiffness(const Matrix4d& F);

/// Torsional dynamic stiffness (phi_L, phi_R) -> (external torques) of a piece.
WHIRL_API Matrix2d torsionalDynamicStiffness(const Matrix2d& F);

template <> struct InterfaceKind<ElementTransfer> {
  static constexpr const char* name = "element";
  static constexpr int rank = 0;
};

}  // namespace whirl
