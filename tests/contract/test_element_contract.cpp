// ElementTransfer contract (whirl/element/ElementTransfer.hpp) over every registered element key.
//
// What every element must satisfy, read from the header's definitions (state u = (w, theta, M,
// V), theta = w', M = EI theta', V = M', V' = nu^2 mu w; torsion t = (phi, T), T = GJ phi'):
// - pieces() >= 1 and never fewer for a higher nu_max;
// - finite transfers; a piece of zero length transfers nothing (identity);
// - reciprocity: the lateral transfer is symplectic, F^T J F = J with J pairing (w, V) and
//   (theta, M) — exactly what makes the dynamic stiffness of lateralDynamicStiffness symmetric
//   — and so det F = 1; the torsional transfer has det 1;
// - at standstill (spin 0) both whirl senses have the same transfer;
// - the static limit (nu = 0, any spin): the Euler-Bernoulli field of a beam of stiffness EI
//   (the cantilever flexibilities l/EI, l^2/2EI, l^3/6EI) and the torsional spring l/GJ;
// - the segment's mass mu L is neither lost nor doubled: at low frequency the shear jump of
//   the segment's pieces, divided by nu^2, plus twice the end mass, is mu L; the polar inertia
//   rho J L is all in the torsional transfer (torsion does not use endInertia);
// - endInertia is finite and non-negative;
// - stateless and thread-safe: the same bits from two threads at once.
// An element whose case says `exact = true` also transfers a piece exactly as its two halves
// do (an exact element splits for conditioning only).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include <Eigen/LU>

#include "ContractSupport.hpp"

using namespace whirl;
using whirl::contract::Case;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Section {
  const char* name;
  SegmentSection s;
};

/// Solid steel section of length L and diameter d.
SegmentSection steel(double L, double d) {
  const double E = 2.1e11, G = 8.1e10, rho = 7850.0, I = kPi * std::pow(d, 4) / 64.0;
  return SegmentSection{L, E * I, G * 2.0 * I, rho * kPi * d * d / 4.0, rho * I, rho * 2.0 * I};
}

std::vector<Section> sections() {
  SegmentSection massless = steel(0.2, 0.03);
  massless.mu = massless.rhoI = massless.rhoJ = 0.0;
  SegmentSection hollow = steel(0.3, 0.1);  // 100/80 mm tube
  const SegmentSection bore = steel(0.3, 0.08);
  hollow.EI -= bore.EI;
  hollow.GJ -= bore.GJ;
  hollow.mu -= bore.mu;
  hollow.rhoI -= bore.rhoI;
  hollow.rhoJ -= bore.rhoJ;
  return {{"stub", steel(0.05, 0.08)}, {"slender", steel(0.6, 0.02)}, {"massless", massless}, {"hollow", hollow}};
}

constexpr double kNuMax = 3000.0;  // rad/s
const double kSpins[] = {0.0, 2000.0};
const double kNus[] = {0.0, 30.0, 300.0, kNuMax};

std::vector<WhirlPoint> points() {
  std::vector<WhirlPoint> out;
  for (double spin : kSpins)
    for (double nu : kNus)
      for (Whirl w : {Whirl::Forward, Whirl::Backward}) out.push_back(WhirlPoint{spin, nu, w});
  return out;
}

std::string where(const Section& sec, const WhirlPoint& p) {
  std::ostringstream os;
  os << sec.name << " at spin " << p.spin << " rad/s, nu " << p.nu << " rad/s, " << name(p.sense);
  return os.str();
}

/// The lateral state made dimensionless over a piece of length l: (w, theta l, M l^2/EI, V l^3/EI).
Matrix4d balanced(const Matrix4d& F, const SegmentSection& s, double l) {
  const Vector4d d(1.0, l, l * l / s.EI, l * l * l / s.EI);
  return d.asDiagonal() * F * d.cwiseInverse().asDiagonal();
}
Matrix2d balanced(const Matrix2d& F, const SegmentSection& s, double l) {
  const Vector2d d(1.0, l / s.GJ);
  return d.asDiagonal() * F * d.cwiseInverse().asDiagonal();
}

/// J pairs w with V and theta with M (the work conjugates): F^T J F = J for a reciprocal field.
Matrix4d symplecticForm() {
  Matrix4d J = Matrix4d::Zero();
  J(0, 3) = 1.0;
  J(3, 0) = -1.0;
  J(1, 2) = -1.0;
  J(2, 1) = 1.0;
  return J;
}

/// The static Euler-Bernoulli field over a length l, torsion spring l/GJ.
Matrix4d staticLateral(const SegmentSection& s, double l) {
  Matrix4d F;
  F << 1.0, l, 0.5 * l * l / s.EI, l * l * l / (6.0 * s.EI),
       0.0, 1.0, l / s.EI, 0.5 * l * l / s.EI,
       0.0, 0.0, 1.0, l,
       0.0, 0.0, 0.0, 1.0;
  return F;
}

/// max |a_ij - b_ij| relative to the larger of |a_ij|, |b_ij|, and `floor`.
template <class M> double relativeDifference(const M& a, const M& b, double floor) {
  double worst = 0.0;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) {
      const double scale = std::max({std::fabs(a(i, j)), std::fabs(b(i, j)), floor});
      worst = std::max(worst, std::fabs(a(i, j) - b(i, j)) / scale);
    }
  return worst;
}

class ElementContract : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    ASSERT_TRUE(c.registered) << c.file << ": element case for '" << c.key << "', which is not registered";
    element_ = contract::make<ElementTransfer>(c);
  }
  /// Piece length the kernel would use for this section up to kNuMax.
  double piece(const SegmentSection& s) const { return s.length / element_->pieces(s, kNuMax); }
  std::unique_ptr<ElementTransfer> element_;
};

}  // namespace

TEST_P(ElementContract, PiecesAtLeastOneAndMonotoneInFrequency) {
  for (const auto& sec : sections()) {
    int last = 0;
    for (double nu : {0.0, 1.0, 10.0, 100.0, 1e3, 3e3, 1e4, 3e4, 1e5}) {
      const int n = element_->pieces(sec.s, nu);
      EXPECT_GE(n, 1) << sec.name << " at nu_max " << nu;
      EXPECT_GE(n, last) << sec.name << ": fewer pieces at nu_max " << nu << " than below it";
      last = n;
    }
  }
}

TEST_P(ElementContract, FiniteSymplecticLateralTransferWithUnitDeterminant) {
  const Matrix4d J = symplecticForm();
  for (const auto& sec : sections()) {
    const double l = piece(sec.s);
    for (const WhirlPoint& p : points()) {
      const Matrix4d F = element_->lateralTransfer(sec.s, l, p);
      ASSERT_TRUE(F.allFinite()) << where(sec, p) << "\n" << F;
      const Matrix4d B = balanced(F, sec.s, l);
      const double size = std::max(1.0, B.cwiseAbs().maxCoeff());
      EXPECT_LE((B.transpose() * J * B - J).cwiseAbs().maxCoeff(), 1e-11 * size * size)
          << where(sec, p) << ": F^T J F != J (not reciprocal: the dynamic stiffness would not be symmetric)\n"
          << B;
      EXPECT_NEAR(B.determinant(), 1.0, 1e-10 * std::pow(size, 4)) << where(sec, p);
    }
  }
}

TEST_P(ElementContract, TorsionalTransferFiniteWithUnitDeterminant) {
  for (const auto& sec : sections()) {
    const double l = piece(sec.s);
    for (double nu : kNus) {
      const Matrix2d F = element_->torsionalTransfer(sec.s, l, nu);
      ASSERT_TRUE(F.allFinite()) << sec.name << " at nu " << nu;
      const Matrix2d B = balanced(F, sec.s, l);
      const double size = std::max(1.0, B.cwiseAbs().maxCoeff());
      EXPECT_NEAR(B.determinant(), 1.0, 1e-12 * size * size) << sec.name << " at nu " << nu << "\n" << B;
    }
  }
}

TEST_P(ElementContract, PieceOfZeroLengthIsIdentity) {
  for (const auto& sec : sections()) {
    for (const WhirlPoint& p : points()) {
      const Matrix4d F = element_->lateralTransfer(sec.s, 0.0, p);
      EXPECT_LE((F - Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-14) << where(sec, p) << "\n" << F;
      const Matrix2d T = element_->torsionalTransfer(sec.s, 0.0, p.nu);
      EXPECT_LE((T - Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-14) << sec.name << " torsion at nu " << p.nu;
    }
  }
}

TEST_P(ElementContract, BothWhirlSensesAgreeAtStandstill) {
  for (const auto& sec : sections()) {
    const double l = piece(sec.s);
    for (double nu : kNus) {
      const Matrix4d f = element_->lateralTransfer(sec.s, l, WhirlPoint{0.0, nu, Whirl::Forward});
      const Matrix4d b = element_->lateralTransfer(sec.s, l, WhirlPoint{0.0, nu, Whirl::Backward});
      EXPECT_LE(relativeDifference(balanced(f, sec.s, l), balanced(b, sec.s, l), 1.0), 1e-14)
          << sec.name << " at nu " << nu;
    }
  }
}

TEST_P(ElementContract, StaticLimitIsTheEulerBernoulliBeam) {
  if (!GetParam().flag("euler_static", true)) GTEST_SKIP() << "the case says the element is not an Euler-Bernoulli beam";
  for (const auto& sec : sections()) {
    for (double l : {piece(sec.s), sec.s.length}) {
      for (double spin : kSpins) {
        for (Whirl w : {Whirl::Forward, Whirl::Backward}) {
          const WhirlPoint p{spin, 0.0, w};
          const Matrix4d F = element_->lateralTransfer(sec.s, l, p);
          EXPECT_LE(relativeDifference(balanced(F, sec.s, l), balanced(staticLateral(sec.s, l), sec.s, l), 1.0), 1e-13)
              << where(sec, p) << ", piece " << l << " m: not the cantilever flexibility of EI\n" << F;
        }
      }
      Matrix2d spring;
      spring << 1.0, l / sec.s.GJ, 0.0, 1.0;
      const Matrix2d T = element_->torsionalTransfer(sec.s, l, 0.0);
      EXPECT_LE(relativeDifference(balanced(T, sec.s, l), balanced(spring, sec.s, l), 1.0), 1e-13)
          << sec.name << ": static torsion is not the spring l/GJ\n" << T;
    }
  }
}

TEST_P(ElementContract, SegmentMassAndPolarInertiaAreConserved) {
  for (const auto& sec : sections()) {
    const double nu = 1e-3;  // low enough that the shear jump is nu^2 times the mass
    const int n = element_->pieces(sec.s, kNuMax);
    const double l = sec.s.length / n;
    Matrix4d lateral = Matrix4d::Identity();
    Matrix2d torsion = Matrix2d::Identity();
    for (int k = 0; k < n; ++k) {
      lateral = element_->lateralTransfer(sec.s, l, WhirlPoint{0.0, nu, Whirl::Forward}) * lateral;
      torsion = element_->torsionalTransfer(sec.s, l, nu) * torsion;
    }
    const EndInertia e = element_->endInertia(sec.s);
    const double mass = lateral(3, 0) / (nu * nu) + 2.0 * e.mass, expected = sec.s.mu * sec.s.length;
    EXPECT_NEAR(mass, expected, 1e-9 * expected + 1e-12) << sec.name << ": segment mass (pieces + both ends)";
    const double polar = -torsion(1, 0) / (nu * nu), expected_polar = sec.s.rhoJ * sec.s.length;
    EXPECT_NEAR(polar, expected_polar, 1e-9 * expected_polar + 1e-15) << sec.name << ": polar inertia in torsion";
  }
}

TEST_P(ElementContract, EndInertiaFiniteAndNonNegative) {
  for (const auto& sec : sections()) {
    const EndInertia e = element_->endInertia(sec.s);
    for (double v : {e.mass, e.transverse, e.polar}) {
      EXPECT_TRUE(std::isfinite(v)) << sec.name;
      EXPECT_GE(v, 0.0) << sec.name;
    }
  }
}

TEST_P(ElementContract, ExactElementSplitsWithoutChange) {
  if (!GetParam().flag("exact", false)) GTEST_SKIP() << "an approximate element discretises by its piece count";
  for (const auto& sec : sections()) {
    const double l = piece(sec.s);
    for (const WhirlPoint& p : points()) {
      const Matrix4d whole = element_->lateralTransfer(sec.s, l, p);
      const Matrix4d half = element_->lateralTransfer(sec.s, 0.5 * l, p);
      EXPECT_LE(relativeDifference(balanced(whole, sec.s, l), balanced(Matrix4d(half * half), sec.s, l), 1e-3), 1e-11)
          << where(sec, p);
      const Matrix2d tw = element_->torsionalTransfer(sec.s, l, p.nu);
      const Matrix2d th = element_->torsionalTransfer(sec.s, 0.5 * l, p.nu);
      EXPECT_LE(relativeDifference(balanced(tw, sec.s, l), balanced(Matrix2d(th * th), sec.s, l), 1e-3), 1e-11)
          << sec.name << " torsion at nu " << p.nu;
    }
  }
}

TEST_P(ElementContract, StatelessAndThreadSafe) {
  auto evaluate = [&] {
    std::vector<double> out;
    for (const auto& sec : sections()) {
      const double l = piece(sec.s);
      for (int repeat = 0; repeat < 20; ++repeat)
        for (const WhirlPoint& p : points()) {
          const Matrix4d F = element_->lateralTransfer(sec.s, l, p);
          out.insert(out.end(), F.data(), F.data() + 16);
          const Matrix2d T = element_->torsionalTransfer(sec.s, l, p.nu);
          out.insert(out.end(), T.data(), T.data() + 4);
        }
      const EndInertia e = element_->endInertia(sec.s);
      out.insert(out.end(), {e.mass, e.transverse, e.polar, double(element_->pieces(sec.s, kNuMax))});
    }
    return out;
  };
  const std::vector<double> serial = evaluate();
  std::vector<double> a, b;
  std::thread ta([&] { a = evaluate(); }), tb([&] { b = evaluate(); });
  ta.join();
  tb.join();
  EXPECT_TRUE(a == serial && b == serial) << "results differ between calls or threads";
}

INSTANTIATE_TEST_SUITE_P(Elements, ElementContract,
                         ::testing::ValuesIn(contract::casesFor<ElementTransfer>("element")),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });
