#pragma once
/// @file DampedModes.hpp
/// First-order (complex) modal form of the base-excited isolated mass.
///
/// With z the CG motion relative to the base (6 DOFs) and a(t) the base acceleration along
/// a unit translation r (the input axis),
///     M z'' + C z' + K z = -M r a(t),
/// the state x = (z, z') obeys x' = A x + b a with A = [0 I; -M^-1 K  -M^-1 C], b = (0, -r).
/// Diagonalising A (A v_k = lambda_k v_k, b = sum_k g_k v_k) gives, for zero initial state,
///     x(t) = Re sum_k w_k g_k v_k p_k(t),   p_k' = lambda_k p_k + a(t),
/// where only one mode of each complex-conjugate pair is kept, with weight w_k = 2 (the
/// partner is its conjugate because A, b and a are real); real modes have w_k = 1.
///
/// Classically damped systems (modal damping only) are built from the real undamped modes
/// (robust for repeated frequencies): each mode r with ratio zeta_r < 1 gives
/// lambda = -zeta w + i w sqrt(1 - zeta^2), v = (phi, lambda phi), g = -Gamma_r / (lambda - conj(lambda)).
/// Non-classical damping (isolator dampers) diagonalises the 12x12 A numerically and checks
/// that the eigenvector basis is well conditioned (NumericalError otherwise).
#include <array>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"
#include "whirl/isolator/ModalAnalysis.hpp"
#include "whirl/isolator/SixDofTypes.hpp"

namespace whirl::isolator {

struct WHIRL_API DampedModes {
  int count = 0;                 ///< kept first-order modes (<= 12)
  ModalVector lambda;            ///< eigenvalues [1/s]
  std::array<bool, kStates> paired{};  ///< true: the mode also stands for its conjugate (w = 2)
  Eigen::Matrix<Complex, kStates, Eigen::Dynamic, 0, kStates, kStates> vectors;  ///< v_k
  Eigen::Matrix<Complex, Eigen::Dynamic, 3, 0, kStates, 3> gain;  ///< g_k per input axis x, y, z
  bool classical = true;         ///< built from real modes with modal damping

  /// Undamped-equivalent natural frequency |lambda_k| / 2 pi [Hz].
  double frequencyHz(int k) const;
  /// Equivalent viscous ratio -Re(lambda_k) / |lambda_k|.
  double dampingRatio(int k) const;
  /// Largest |lambda| [1/s] (bounds the fastest modal dynamics; used to choose time steps).
  double maxRate() const;
};

/// Modes of a classically damped system. `zeta` must lie in [0, 1) (InputError otherwise).
WHIRL_API DampedModes classicalModes(const ModalResult& modes, const Vector6d& zeta, const Matrix6d& M);
/// Modes of an arbitrary damping matrix C (via the 12x12 state matrix).
WHIRL_API DampedModes generalModes(const Matrix6d& M, const Matrix6d& K, const Matrix6d& C);

/// Per-channel modal residues for input along `axis`: R(c, k) = w_k (channel_c . v_k) g_k,
/// so that channel_c . x(t) = Re sum_k R(c, k) p_k(t). Rows of `channels` act on the state.
struct WHIRL_API ChannelResidues {
  Eigen::MatrixXcd R;        ///< channels x modes
  Eigen::VectorXd direct;    ///< channel . b: the a(t) term of the channel's time derivative
};
WHIRL_API ChannelResidues channelResidues(const DampedModes& modes,
                                          const Eigen::Matrix<double, Eigen::Dynamic, kStates>& channels,
                                          Axis axis);

/// Complex frequency response of every channel to a unit harmonic base acceleration
/// e^{i omega t} along the residues' axis: out(c) = sum over all modes and conjugates of
/// residue / (i omega - lambda). `out` must have one entry per channel (no allocation).
WHIRL_API void frequencyResponse(const DampedModes& modes, const ChannelResidues& res, double omega,
                                 Eigen::Ref<Eigen::VectorXcd> out);

}  // namespace whirl::isolator
