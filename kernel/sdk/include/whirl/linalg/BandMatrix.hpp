#pragma once
/// @file BandMatrix.hpp
/// A square band matrix with LU factorisation by partial pivoting (the LAPACK gbtrf
/// algorithm), determinant in wide range, solves, and the inertia (negative-pivot) count of
/// a symmetric band matrix by elimination without pivoting (Sylvester's law of inertia, as
/// used by the Wittrick-Williams algorithm). Storage is allocated once and reused: the hot
/// loop of a root search assembles and factors without allocating.
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "whirl/core/WideReal.hpp"

namespace whirl {

template <class Scalar>
class BandMatrix {
 public:
  BandMatrix() = default;
  /// n x n with kl sub- and ku super-diagonals.
  BandMatrix(int n, int kl, int ku) { resize(n, kl, ku); }

  void resize(int n, int kl, int ku) {
    n_ = n;
    kl_ = kl;
    ku_ = ku;
    ld_ = 2 * kl + ku + 1;
    ab_.assign(std::size_t(ld_) * std::size_t(n), Scalar(0));
    pivots_.assign(std::size_t(n), 0);
    if constexpr (!std::is_same_v<Scalar, double>) inverse_pivots_.assign(std::size_t(n), Scalar(0));
    factored_ = false;
  }
  int size() const { return n_; }
  int lowerBandwidth() const { return kl_; }
  int upperBandwidth() const { return ku_; }

  void setZero() {
    std::fill(ab_.begin(), ab_.end(), Scalar(0));
    factored_ = false;
  }
  /// A(i, j) += v; |i - j| must lie within the band.
  void add(int i, int j, Scalar v) { at(i, j) += v; }
  Scalar get(int i, int j) const {
    if (j - i > ku_ || i - j > kl_) return Scalar(0);
    return ab_[std::size_t(kl_ + ku_ + i - j) + std::size_t(j) * std::size_t(ld_)];
  }
  /// Replace row and column i by the identity row/column (a fixed degree of freedom).
  void constrain(int i) {
    for (int j = std::max(0, i - kl_); j <= std::min(n_ - 1, i + ku_); ++j) {
      at(i, j) = Scalar(0);
      at(j, i) = Scalar(0);
    }
    at(i, i) = Scalar(1);
  }

  /// In-place LU with partial pivoting. Returns false if an exactly zero pivot occurred
  /// (the matrix is singular); the factorisation is still usable for the determinant (0).
  /// The rotor's lateral (3, 3), coupled lateral (5, 5) and torsional (1, 1) bandwidths run a
  /// version compiled for them (unrolled inner loops); any other bandwidth the general one.
  bool factorLU() {
    if (kl_ == 3 && ku_ == 3) return factorLU<3, 3>();
    if (kl_ == 5 && ku_ == 5) return factorLU<5, 5>();  // the coupled lateral system
    if (kl_ == 1 && ku_ == 1) return factorLU<1, 1>();
    return factorLU<-1, -1>();
  }

  /// Determinant after factorLU(), as mantissa/exponent (real part for complex Scalar).
  WideReal determinant() const {
    const int kv = ku_ + kl_;
    WideReal det(1.0);
    bool negate = false;
    Scalar phase(1);
    double run = 1.0;  // product of pivots not yet folded into det (renormalised rarely)
    for (int j = 0; j < n_; ++j) {
      if (pivots_[std::size_t(j)] != j) negate = !negate;
      const Scalar d = ab(kv, j);
      if constexpr (std::is_same_v<Scalar, double>) {
        if (std::fabs(d) >= 0x1p-480 && std::fabs(d) <= 0x1p480) {
          run *= d;  // a plain product while it stays far from under- and overflow
          if (!(std::fabs(run) >= 0x1p-480 && std::fabs(run) <= 0x1p480)) {
            det *= run;
            run = 1.0;
          }
        } else {  // tiny, huge, zero or NaN pivot: straight into det
          det *= run;
          det *= d;
          run = 1.0;
        }
      } else {
        const double m = std::abs(d);
        det *= m;
        if (m > 0) phase *= d / m;
      }
    }
    if constexpr (std::is_same_v<Scalar, double>) det *= run;
    if constexpr (!std::is_same_v<Scalar, double>) det *= std::real(phase);
    if (negate) det *= -1.0;
    return det;
  }

  /// Smallest |pivot| relative to the largest (a cheap conditioning indicator).
  double pivotRatio() const {
    const int kv = ku_ + kl_;
    double lo = INFINITY, hi = 0.0;
    for (int j = 0; j < n_; ++j) {
      const double a = std::abs(ab(kv, j));
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    return hi > 0 ? lo / hi : 0.0;
  }

  /// Solve A x = b in place after factorLU(). A zero pivot is replaced by `tiny` times the
  /// largest pivot (inverse iteration on a singular matrix).
  void solve(std::vector<Scalar>& b, double tiny = 1e-300) const {
    const int kv = ku_ + kl_;
    double hi = 0.0;
    for (int j = 0; j < n_; ++j) hi = std::max(hi, magnitude(ab(kv, j)));
    for (int j = 0; j < n_; ++j) {
      const int km = std::min(kl_, n_ - 1 - j);
      const int p = pivots_[std::size_t(j)];
      if (p != j) std::swap(b[std::size_t(j)], b[std::size_t(p)]);
      for (int q = 1; q <= km; ++q) b[std::size_t(j + q)] -= ab(kv + q, j) * b[std::size_t(j)];
    }
    for (int j = n_ - 1; j >= 0; --j) {
      Scalar d = ab(kv, j);
      if constexpr (std::is_same_v<Scalar, double>) {
        if (d == Scalar(0)) d = Scalar(tiny * (hi > 0 ? hi : 1.0));
        b[std::size_t(j)] /= d;
      } else {  // complex: multiply by the pivot's inverse (a complex division is ~10x slower)
        if (d == Scalar(0)) b[std::size_t(j)] /= Scalar(tiny * (hi > 0 ? hi : 1.0));
        else b[std::size_t(j)] *= inverse_pivots_[std::size_t(j)];
      }
      const Scalar x = b[std::size_t(j)];
      for (int i = std::max(0, j - kv); i < j; ++i) b[std::size_t(i)] -= ab(kv + i - j, j) * x;
    }
  }

  /// Number of negative eigenvalues of this (real symmetric or Hermitian, unfactored)
  /// matrix, by Gaussian elimination without pivoting into `work`. Pivots that vanish
  /// exactly are perturbed to +0 (the count is then that of A + 0 I from above).
  long negativeEigenvalueCount(BandMatrix& work) const {
    work = *this;
    long count = 0;
    const int b = std::min(kl_, ku_);
    const int kv = work.ku_ + work.kl_;
    for (int j = 0; j < n_; ++j) {
      double d = std::real(work.ab(kv, j));
      if (d < 0.0) ++count;
      if (d == 0.0) d = 1e-300;
      const int km = std::min(b, n_ - 1 - j);
      for (int p = 1; p <= km; ++p) {
        // complex: divide by the real pivot part by part (no complex division)
        const Scalar l = work.ab(kv + p, j) / d;
        if (l == Scalar(0)) continue;
        for (int c = j + 1; c <= std::min(j + b, n_ - 1); ++c) {
          work.ab(kv + j + p - c, c) -= l * work.ab(kv + j - c, c);
        }
      }
    }
    return count;
  }

 private:
  /// LAPACK gbtrf-style elimination; KL, KU >= 0 fix the bandwidths at compile time.
  template <int KL, int KU>
  bool factorLU() {
    const int kl = KL >= 0 ? KL : kl_, ku = KU >= 0 ? KU : ku_;
    const int kv = ku + kl;
    bool regular = true;
    int ju = 0;
    for (int j = 0; j < n_; ++j) {
      const int km = std::min(kl, n_ - 1 - j);
      int jp = 0;
      double best = -1.0;
      for (int p = 0; p <= km; ++p) {
        const double a = magnitude(ab(kv + p, j));
        if (a > best) {
          best = a;
          jp = p;
        }
      }
      pivots_[std::size_t(j)] = j + jp;
      if (ab(kv + jp, j) == Scalar(0)) {
        regular = false;
        continue;
      }
      ju = std::max(ju, std::min(j + ku + jp, n_ - 1));
      if (jp != 0) {
        for (int c = j; c <= ju; ++c) std::swap(ab(kv + j - c, c), ab(kv + j + jp - c, c));
      }
      Scalar* col = &ab(kv, j);
      const Scalar inv = Scalar(1) / col[0];
      if constexpr (!std::is_same_v<Scalar, double>) inverse_pivots_[std::size_t(j)] = inv;
      for (int p = 1; p <= km; ++p) col[p] *= inv;
      for (int c = j + 1; c <= ju; ++c) {
        Scalar* target = &ab(kv + j - c, c);
        const Scalar t = target[0];
        if (t == Scalar(0)) continue;
        if (KL >= 0 && km == KL) {  // full-length column: fixed trip count
          for (int p = 1; p <= (KL >= 0 ? KL : 0); ++p) target[p] -= col[p] * t;
        } else {
          for (int p = 1; p <= km; ++p) target[p] -= col[p] * t;
        }
      }
    }
    factored_ = true;
    return regular;
  }

  /// Pivot magnitude: |a| for real, |Re a| + |Im a| for complex (LAPACK's choice: no hypot).
  static double magnitude(Scalar a) {
    if constexpr (std::is_same_v<Scalar, double>) return std::fabs(a);
    else return std::fabs(a.real()) + std::fabs(a.imag());
  }

  Scalar& ab(int r, int c) { return ab_[std::size_t(r) + std::size_t(c) * std::size_t(ld_)]; }
  const Scalar& ab(int r, int c) const {
    return ab_[std::size_t(r) + std::size_t(c) * std::size_t(ld_)];
  }
  Scalar& at(int i, int j) { return ab(kl_ + ku_ + i - j, j); }

  int n_ = 0, kl_ = 0, ku_ = 0, ld_ = 1;
  std::vector<Scalar> ab_;
  std::vector<int> pivots_;
  std::vector<Scalar> inverse_pivots_;  // complex only: 1 / U(j, j)
  bool factored_ = false;
};

}  // namespace whirl
