#pragma once
/// @file SixDofSystem.hpp
/// Everything the response analyses share, computed once from a model: the matrices, the
/// undamped modes, the damping, the first-order modes and the output channels.
///
/// The damping matrix is C = C_isolators + M Phi diag(2 zeta_r omega_r) Phi^T M. Without
/// isolator dampers the system is classically damped and the first-order modes come
/// straight from the real modes (DampedModes.hpp).
#include "whirl/core/Export.hpp"
#include "whirl/isolator/DampedModes.hpp"
#include "whirl/isolator/IsolatedMassModel.hpp"
#include "whirl/isolator/ModalAnalysis.hpp"
#include "whirl/isolator/ResponseChannels.hpp"

namespace whirl::isolator {

class WHIRL_API SixDofSystem {
 public:
  /// Validates the model (InputError) and solves the modes (InputError for a rigid-body mode).
  explicit SixDofSystem(IsolatedMassModel model);

  const IsolatedMassModel& model() const { return model_; }
  const Matrix6d& M() const { return M_; }
  const Matrix6d& K() const { return K_; }
  const Matrix6d& C() const { return C_; }     ///< total damping matrix
  const Matrix6d& Minv() const { return Minv_; }
  const ModalResult& modes() const { return modes_; }
  /// Modal damping ratios as given (zero where none were given).
  const Vector6d& modalDampingRatios() const { return zeta_; }
  const DampedModes& dampedModes() const { return damped_; }
  const ChannelSet& channels() const { return channels_; }
  /// A of x' = A x + b a.
  const Matrix12d& stateMatrix() const { return A_; }
  /// b of x' = A x + b a for a base acceleration along `axis`.
  Vector12d inputVector(Axis axis) const;
  /// True when the system has no damping at all.
  bool undamped() const { return undamped_; }

 private:
  IsolatedMassModel model_;
  Matrix6d M_, K_, C_, Minv_;
  ModalResult modes_;
  Vector6d zeta_;
  DampedModes damped_;
  ChannelSet channels_;
  Matrix12d A_;
  bool undamped_ = true;
};

}  // namespace whirl::isolator
