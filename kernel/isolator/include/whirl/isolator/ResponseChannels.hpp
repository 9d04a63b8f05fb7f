#pragma once
/// @file ResponseChannels.hpp
/// Output channels: linear functions of the state x = (z, z'), evaluated by every response
/// analysis. The standard set is, in this order:
///   0-5   relative displacement of the CG x, y, z [m] and relative rotation rx, ry, rz [rad];
///   6-11  absolute acceleration of the CG x, y, z [m/s^2] and angular acceleration [rad/s^2],
///         a = -M^-1 (K z + C z') (the base acceleration cancels; no direct term);
///   12..  deflection of each isolator along x, y, z [m]: T(r_i) z (sway space).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/isolator/IsolatedMassModel.hpp"

namespace whirl::isolator {

enum class ChannelKind { RelativeDisplacement, Acceleration, IsolatorDeflection };

struct Channel {
  std::string name;    ///< e.g. "rel disp y", "accel rz", "isolator 2 deflection x"
  ChannelKind kind;
  Quantity quantity;   ///< unit kind of the value (Length, Angle, Acceleration, ...)
  int dof = 0;         ///< 0..5 (CG DOF) or 0..2 (isolator axis)
  int isolator = -1;   ///< isolator index for IsolatorDeflection
};

struct WHIRL_API ChannelSet {
  std::vector<Channel> channels;
  Eigen::Matrix<double, Eigen::Dynamic, 12> rows;  ///< one row per channel, acting on x

  int size() const { return int(channels.size()); }
  static constexpr int kRelative = 0;      ///< first relative-displacement channel
  static constexpr int kAcceleration = 6;  ///< first acceleration channel
  static constexpr int kIsolators = 12;    ///< first isolator channel
};

/// The standard channel set of a model with matrices M^-1 K and M^-1 C.
WHIRL_API ChannelSet standardChannels(const IsolatedMassModel& model, const Matrix6d& MinvK,
                                      const Matrix6d& MinvC);

/// Quantity of the power spectral density of a channel quantity (Length -> LengthPsd, ...).
WHIRL_API Quantity psdQuantity(Quantity q);

}  // namespace whirl::isolator
