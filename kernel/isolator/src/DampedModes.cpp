#include "whirl/isolator/DampedModes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "whirl/core/Error.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::isolator {

double DampedModes::frequencyHz(int k) const { return std::abs(lambda[k]) / kTwoPi; }

double DampedModes::dampingRatio(int k) const { return -lambda[k].real() / std::abs(lambda[k]); }

double DampedModes::maxRate() const {
  double m = 0.0;
  for (int k = 0; k < count; ++k) m = std::max(m, std::abs(lambda[k]));
  return m;
}

DampedModes classicalModes(const ModalResult& modes, const Vector6d& zeta, const Matrix6d& /*M*/) {
  DampedModes d;
  d.classical = true;
  d.count = kDofs;
  d.lambda.resize(kDofs);
  d.vectors.resize(kStates, kDofs);
  d.gain.resize(kDofs, 3);
  for (int r = 0; r < kDofs; ++r) {
    const double z = zeta[r];
    if (!(z >= 0.0 && z < 1.0)) {
      std::ostringstream os;
      os << "modal damping ratio of mode " << r + 1 << " = " << z << " is invalid; valid: 0 <= ratio < 1";
      throw InputError(os.str());
    }
    const double w = modes.omega[r];
    const double wd = w * std::sqrt(1.0 - z * z);
    const Complex lam(-z * w, wd);
    d.lambda[r] = lam;
    d.paired[std::size_t(r)] = true;
    d.vectors.col(r).head<kDofs>() = modes.shapes.col(r).cast<Complex>();
    d.vectors.col(r).tail<kDofs>() = lam * modes.shapes.col(r).cast<Complex>();
    for (int a = 0; a < 3; ++a) d.gain(r, a) = -modes.participation(r, a) / (lam - std::conj(lam));
  }
  return d;
}

DampedModes generalModes(const Matrix6d& M, const Matrix6d& K, const Matrix6d& C) {
  const Matrix6d Minv = M.inverse();
  Matrix12d A = Matrix12d::Zero();
  A.topRightCorner<6, 6>() = Matrix6d::Identity();
  A.bottomLeftCorner<6, 6>() = -Minv * K;
  A.bottomRightCorner<6, 6>() = -Minv * C;
  Eigen::EigenSolver<Matrix12d> es(A, true);
  if (es.info() != Eigen::Success)
    throw NumericalError("the eigenproblem of the damped state matrix (12x12) did not converge");
  using Matrix12cd = Eigen::Matrix<Complex, kStates, kStates>;
  const Matrix12cd V = es.eigenvectors();
  const Eigen::Matrix<Complex, kStates, 1> lam = es.eigenvalues();
  Eigen::JacobiSVD<Matrix12cd> svd(V);
  const double rc = svd.singularValues()(kStates - 1) / svd.singularValues()(0);
  if (!(rc > 1e-10)) {
    std::ostringstream os;
    os << "the damped modes are (nearly) defective: the eigenvector basis of the state matrix has "
          "reciprocal condition " << rc << " (e.g. critically damped modes); change the isolator damping";
    throw NumericalError(os.str());
  }
  Eigen::Matrix<Complex, kStates, 3> B = Eigen::Matrix<Complex, kStates, 3>::Zero();
  for (int a = 0; a < 3; ++a) B(6 + a, a) = -1.0;
  const Eigen::Matrix<Complex, kStates, 3> G = V.partialPivLu().solve(B);

  std::vector<int> keep;
  for (int k = 0; k < kStates; ++k) {
    const double mag = std::abs(lam[k]);
    if (lam[k].imag() > 1e-12 * mag || std::fabs(lam[k].imag()) <= 1e-12 * mag) keep.push_back(k);
  }
  std::sort(keep.begin(), keep.end(), [&](int a, int b) { return std::abs(lam[a]) < std::abs(lam[b]); });
  DampedModes d;
  d.classical = false;
  d.count = int(keep.size());
  d.lambda.resize(d.count);
  d.vectors.resize(kStates, d.count);
  d.gain.resize(d.count, 3);
  for (int i = 0; i < d.count; ++i) {
    const int k = keep[std::size_t(i)];
    const double mag = std::abs(lam[k]);
    const bool real = std::fabs(lam[k].imag()) <= 1e-12 * mag;
    d.lambda[i] = real ? Complex(lam[k].real(), 0.0) : lam[k];
    d.paired[std::size_t(i)] = !real;
    d.vectors.col(i) = V.col(k);
    d.gain.row(i) = G.row(k);
  }
  return d;
}

ChannelResidues channelResidues(const DampedModes& modes,
                                const Eigen::Matrix<double, Eigen::Dynamic, kStates>& channels, Axis axis) {
  const int a = int(axis);
  ChannelResidues out;
  out.R.resize(channels.rows(), modes.count);
  for (int k = 0; k < modes.count; ++k) {
    const double w = modes.paired[std::size_t(k)] ? 2.0 : 1.0;
    out.R.col(k) = (channels.cast<Complex>() * modes.vectors.col(k)) * (w * modes.gain(k, a));
  }
  out.direct = -channels.col(6 + a);
  return out;
}

void frequencyResponse(const DampedModes& modes, const ChannelResidues& res, double omega,
                       Eigen::Ref<Eigen::VectorXcd> out) {
  const Complex s(0.0, omega);
  out.setZero();
  for (int k = 0; k < modes.count; ++k) {
    const Complex lam = modes.lambda[k];
    if (modes.paired[std::size_t(k)]) {
      const Complex f1 = 0.5 / (s - lam);
      const Complex f2 = 0.5 / (s - std::conj(lam));
      out += res.R.col(k) * f1 + res.R.col(k).conjugate() * f2;
    } else {
      out += res.R.col(k) / (s - lam);
    }
  }
}

}  // namespace whirl::isolator
