// seed_newton numerics (issue 4): the allocation-free determinant / cofactor-trace evaluator
// against Eigen and explicit minors, and the polishing on the exact impedance on a wide window
// whose spline root is far off (the benchmark configuration).
#include <gtest/gtest.h>

#include <random>

#include "DampedTestSupport.hpp"
#include "DeterminantAndCofactors.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;
using whirl::test::kPi;
using whirl::plugins::seed_newton::DeterminantAndCofactors;

namespace {

Eigen::MatrixXcd randomMatrix(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXcd A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = Complex(u(gen), u(gen));
  return A;
}

/// tr adj A as the sum of the principal minors (Eigen's LU), the definition.
Complex minorsSum(const Eigen::MatrixXcd& A) {
  const Eigen::Index n = A.rows();
  Complex s = 0.0;
  for (Eigen::Index m = 0; m < n; ++m) {
    Eigen::MatrixXcd M(n - 1, n - 1);
    for (Eigen::Index i = 0, r = 0; i < n; ++i) {
      if (i == m) continue;
      for (Eigen::Index j = 0, c = 0; j < n; ++j)
        if (j != m) M(r, c++) = A(i, j);
      ++r;
    }
    s += M.determinant();
  }
  return s;
}

}  // namespace

// Generic matrices of order 1-20: det and tr adj A agree with Eigen's determinant and the sum
// of principal minors to 1e-12 relative (rounding of an LU of order <= 20 on O(1) entries).
TEST(SeedDeterminant, MatchesEigenAndPrincipalMinors) {
  DeterminantAndCofactors eval;
  for (int n : {1, 2, 3, 4, 8, 16, 20}) {
    const Eigen::MatrixXcd A = randomMatrix(n, unsigned(n));
    const auto d = eval(A);
    EXPECT_LE(std::abs(d.det - A.determinant()), 1e-12 * std::abs(A.determinant())) << n;
    const Complex ref = n == 1 ? Complex(1.0) : minorsSum(A);
    EXPECT_LE(std::abs(d.cofactor_trace - ref), 1e-12 * std::abs(ref)) << n;
  }
}

// Near a root of det A (what the seed's iteration converges to): A = B - lambda I with lambda
// an eigenvalue of B perturbed by 1e-10, so det A ~ 1e-10 and A^-1 ~ 1e10 (det itself then only
// to eps * cond ~ 1e-6 relative, in any LU). The product
// det A * tr A^-1 still gives tr adj A to 1e-9 relative; an exactly singular A (a zero pivot)
// takes the principal-minor path and is exact to rounding.
TEST(SeedDeterminant, NearAndExactlySingular) {
  DeterminantAndCofactors eval;
  const Eigen::MatrixXcd B = randomMatrix(8, 7u);
  const Complex lambda = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(B).eigenvalues()(3);
  Eigen::MatrixXcd A = B;
  A.diagonal().array() -= lambda + Complex(1e-10, 0.0);
  const auto d = eval(A);
  const Complex ref = minorsSum(A);
  EXPECT_LE(std::abs(d.cofactor_trace - ref), 1e-9 * std::abs(ref));
  EXPECT_LE(std::abs(d.det), 1e-6);  // near singular indeed (~1e-10 times the other factors)
  EXPECT_LE(std::abs(d.det - A.determinant()), 1e-5 * std::abs(A.determinant()));  // eps * cond

  Eigen::MatrixXcd S = randomMatrix(5, 11u);
  S.row(0).setZero();  // first pivot exactly zero: rank 4, tr adj S = the (0,0) minor
  S(0, 0) = 0.0;
  const auto z = eval(S);
  EXPECT_EQ(z.det, Complex(0.0));
  const Complex refS = minorsSum(S);
  EXPECT_LE(std::abs(z.cofactor_trace - refS), 1e-13 * std::abs(refS));
  EXPECT_GT(std::abs(refS), 1e-3);
}

// The damped-modes benchmark configuration: the 32-segment sample rotor on two 8-coefficient
// bearings at standstill, one window 60-130 Hz with 7 grid points (wider than the seed's
// advice of 10-20 %). The spline root (100.46 Hz) lies 4 % above the true one, which the
// polishing must still reach: no warning, and the root agrees with the state-space mode at
// 96.45 Hz to second order in the damping (zeta = 0.029, zeta^2 = 8.5e-4: stated 1e-3 in
// frequency, 1e-2 relative in zeta). Before the damped polishing this root was reported
// unpolished at 100.46 Hz with a warning (polishing moved more than 5 % of the window). The
// window also holds a lower mode, which the completeness scan finds (issue 16).
TEST(SeedPolish, ReachesTheRootFromAFarSplineRootOnAWideWindow) {
  const RotorModel model = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  const auto el = test::element("euler_distributed");
  const auto b1 = test::linearBearing(test::params({{"kxx", "1.4e8"}, {"kyy", "1.1e8"}, {"kxy", "2e7"}, {"kyx", "-1.5e7"},
                                                    {"bxx", "6e4"}, {"byy", "5e4"}, {"bxy", "4e3"}, {"byx", "4e3"}}));
  const auto b2 = test::linearBearing(test::params({{"kxx", "1.3e8"}, {"kyy", "1.2e8"}, {"kxy", "1.5e7"}, {"kyx", "-1e7"},
                                                    {"bxx", "5e4"}, {"byy", "4.5e4"}, {"bxy", "3e3"}, {"byx", "3e3"}}));
  const LevelOne l1(model, *el, 2 * kPi * 300);
  const LevelTwo l2(l1, {{"B1", model.bearings[0].station, b1.get()}, {"B2", model.bearings[1].station, b2.get()}});
  DampedModeRequest rq;
  rq.speeds = {0.0};
  rq.windows = {{2 * kPi * 60, 2 * kPi * 130}};
  rq.points = 7;
  rq.cap_modes = false;  // every mode of the window (issue 16: the seed's scan finds a second, lower one)
  const auto seed = dampedModes(l2, *el, *test::damped("seed_newton"), rq);
  ASSERT_EQ(seed.modes.size(), 2u);
  EXPECT_TRUE(seed.warnings.empty()) << seed.warnings.front();
  const auto ss = dampedModes(l2, *el, *test::damped("state_space"), rq);
  const DampedMode& a = seed.modes[1].mode;  // the seed iteration's root, polished from 100.46 Hz
  const DampedMode* ref = nullptr;
  for (const auto& m : ss.modes)
    if (!ref || std::fabs(m.mode.nu - a.nu) < std::fabs(ref->nu - a.nu)) ref = &m.mode;
  ASSERT_NE(ref, nullptr);
  EXPECT_NEAR(a.nu / ref->nu, 1.0, 1e-3);
  EXPECT_NEAR(a.zeta / ref->zeta, 1.0, 1e-2);
  EXPECT_GT(a.error_estimate, 0.03 * a.nu);  // the polishing moved the root by more than 3 %
}
