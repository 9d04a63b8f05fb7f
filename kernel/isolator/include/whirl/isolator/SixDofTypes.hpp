#pragma once
/// @file SixDofTypes.hpp
/// Fixed-size Eigen aliases and degree-of-freedom names of the six-degree-of-freedom
/// isolated-mass analyses. Coordinates are those of Irvine's report: translations x, y, z of
/// the centre of gravity (CG) and rotations rx, ry, rz about axes through the CG parallel to
/// x, y, z (Irvine's alpha, beta, theta; right-hand rule). The state of the first-order form
/// is (z, z') with z the 6 displacements of the CG relative to the base.
#include <array>
#include <complex>
#include <string>

#include <Eigen/Core>

#include "whirl/core/Export.hpp"

namespace whirl::isolator {

using Complex = std::complex<double>;
using Vector3d = Eigen::Vector3d;
using Matrix3d = Eigen::Matrix3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6cd = Eigen::Matrix<Complex, 6, 1>;
using Matrix6cd = Eigen::Matrix<Complex, 6, 6>;
using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix36d = Eigen::Matrix<double, 3, 6>;
/// Complex modal amplitudes: at most 12 first-order modes, never on the heap.
using ModalVector = Eigen::Matrix<Complex, Eigen::Dynamic, 1, 0, 12, 1>;

constexpr int kDofs = 6;
constexpr int kStates = 12;

/// Translation axis of a base input.
enum class Axis : int { X = 0, Y = 1, Z = 2 };

/// "x", "y", "z".
WHIRL_API const char* axisName(Axis a);
/// Parses "x" | "y" | "z" (case-insensitive); InputError naming `origin` otherwise.
WHIRL_API Axis parseAxis(const std::string& text, const std::string& origin);

/// Names of the six CG degrees of freedom: x, y, z, rx, ry, rz.
WHIRL_API const std::array<const char*, 6>& dofNames();

}  // namespace whirl::isolator
