// The lumped Myklestad-Prohl element (`myklestad_lumped`, spec Sec. 5.8 and 4.5): closed
// forms of one lumped piece, the exact dispersion of the lumped Holzer chain, the spec's
// free-free data point, and second-order convergence to `euler_distributed` as the
// subdivision doubles, laterally and torsionally, on a uniform shaft and on a disk rotor.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "TestSupport.hpp"
#include "whirl/rotor/TorsionalModes.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {

constexpr double E = 2.1e11, G = 8.1e10, RHO = 7850.0;

std::unique_ptr<ElementTransfer> lumped(int n, bool rotary = true, bool pitching = false) {
  return test::element("myklestad_lumped",
                       test::params({{"subdivisions", std::to_string(n)},
                                     {"rotary_correction", rotary ? "true" : "false"},
                                     {"pitching_inertia", pitching ? "true" : "false"}}));
}
std::unique_ptr<ElementTransfer> exact(bool rotary = true) {
  return test::element("euler_distributed", test::params({{"rotary_correction", rotary ? "true" : "false"}}));
}

std::vector<double> lateral(const RotorModel& m, const ElementTransfer& el, double nu_max, double spin = 0.0,
                            Whirl sense = Whirl::Forward) {
  auto s = test::search("newton");
  const auto bearings = test::makeBearings(m);
  NaturalFrequencyRequest rq;
  rq.speeds = {spin};
  rq.nu_min = 1.0;
  rq.nu_max = nu_max;
  rq.points = 60;
  rq.forward = sense == Whirl::Forward;
  rq.backward = sense == Whirl::Backward;
  rq.shapes = false;
  std::vector<double> out;
  for (const auto& mode : naturalFrequencies(m, el, bearings.view, *s, rq)) out.push_back(mode.frequency);
  return out;
}

std::vector<double> torsional(const RotorModel& m, const ElementTransfer& el, double nu_max) {
  auto s = test::search("newton");
  TorsionalFrequencyRequest rq;
  rq.nu_min = 1.0;
  rq.nu_max = nu_max;
  rq.points = 40;
  rq.shapes = false;
  std::vector<double> out;
  for (const auto& mode : torsionalFrequencies(m, el, *s, rq)) out.push_back(mode.frequency);
  return out;
}

/// A disk rotor: 0.9 m steel shaft (d = 40 mm, 6 segments) on two linear bearings at its
/// ends (stations 1 and 7), a 12 kg disk at station 3 and a 6 kg disk at station 6; a
/// torsional spring at the left end acts in torsion.
RotorModel diskRotor() {
  RotorModel m = test::uniformShaft(0.9, 0.04, 6, E, RHO, G);
  m.bodies.push_back(RigidBody{"disk A", 2, 12.0, 0.06, 0.032, 0.0});
  m.bodies.push_back(RigidBody{"disk B", 5, 6.0, 0.03, 0.016, 0.0});
  for (int st : {0, 6}) {
    BearingSpec b;
    b.name = "B" + std::to_string(st);
    b.station = st;
    b.model = "linear";
    b.params = test::params({{"k", "5e7"}});
    m.bearings.push_back(b);
  }
  m.torsional_springs.push_back(TorsionalSpring{0, 2.0e4});
  return m;
}

/// Observed orders log2(e_n / e_2n) of the relative errors of successive doublings.
void expectSecondOrder(const std::vector<std::vector<double>>& f, const std::vector<double>& ref,
                       const std::string& what, double tol = 0.1) {
  for (std::size_t mode = 0; mode < ref.size(); ++mode) {
    std::printf("%s, mode %zu: orders", what.c_str(), mode + 1);
    for (std::size_t k = 1; k < f.size(); ++k) {
      ASSERT_GT(f[k].size(), mode);
      ASSERT_GT(f[k - 1].size(), mode);
      const double e0 = std::fabs(f[k - 1][mode] / ref[mode] - 1.0);
      const double e1 = std::fabs(f[k][mode] / ref[mode] - 1.0);
      std::printf(" %.3f", std::log2(e0 / e1));
      EXPECT_NEAR(std::log2(e0 / e1), 2.0, tol) << what << " mode " << mode + 1 << " doubling " << k;
    }
    std::printf("; finest error %.2e\n", f.back()[mode] / ref[mode] - 1.0);
  }
}

}  // namespace

// One lumped piece, clamped at its left end: the free end carries half of the piece's mass
// m/2 and (with the options) the rotary correction rho*I_m*l/2 and the pitching inertia
// (m/2)(l/2)^2/3. The tip's condensed stiffness on (w, theta) is EI/l^3 [[12, -6l], [-6l, 4l^2]],
// so the frequencies are the roots of det(K - omega^2 diag(m/2, J)) (a quadratic), or, with
// J = 0, omega^2 = (3 EI/l^3) / (m/2).
TEST(MyklestadLumped, OneClampedPieceMatchesItsClosedForm) {
  const double L = 0.5, d = 0.05;
  RotorModel m = test::uniformShaft(L, d, 1, E, RHO, G);
  m.constraints.push_back(Constraint{0, true, true, false});
  const SegmentSection s = m.section(0);
  const double EI = s.EI, half = 0.5 * s.mu * L;
  {
    const auto f = lateral(m, *lumped(1, false, false), 1e5);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_NEAR(f[0] / std::sqrt(3.0 * EI / (L * L * L) / half), 1.0, 1e-10);
  }
  for (bool rotary : {false, true}) {
    const double J = half * L * L / 12.0 + (rotary ? 0.5 * s.rhoI * L : 0.0);
    const double k11 = 12 * EI / (L * L * L), k12 = -6 * EI / (L * L), k22 = 4 * EI / L;
    const double a = half * J, b = -(k11 * J + k22 * half), c = k11 * k22 - k12 * k12;
    const double disc = std::sqrt(b * b - 4 * a * c);
    const double w1 = std::sqrt((-b - disc) / (2 * a)), w2 = std::sqrt((-b + disc) / (2 * a));
    const auto f = lateral(m, *lumped(1, rotary, true), 1.05 * w2);
    ASSERT_EQ(f.size(), 2u) << "rotary " << rotary;
    EXPECT_NEAR(f[0] / w1, 1.0, 1e-10) << "rotary " << rotary;
    EXPECT_NEAR(f[1] / w2, 1.0, 1e-10) << "rotary " << rotary;
  }
}

TEST(MyklestadLumped, PieceTransfersAreUnimodularAndStaticallyExact) {
  const auto el = lumped(4, true, true);
  const auto ref = exact(false);
  const RotorModel m = test::uniformShaft(1.0, 0.06, 1, E, RHO, G);
  const SegmentSection s = m.section(0);
  for (double nu : {0.0, 300.0, 5000.0}) {
    const Matrix4d F = el->lateralTransfer(s, 0.25, WhirlPoint{0.0, nu, Whirl::Forward});
    EXPECT_NEAR(F.determinant(), 1.0, 1e-12) << nu;
    const Matrix2d T = el->torsionalTransfer(s, 0.25, nu);
    EXPECT_NEAR(T.determinant(), 1.0, 1e-12) << nu;
  }
  // at nu = 0 the lumped piece is the massless beam / spring, as is the exact element
  const Matrix4d F0 = el->lateralTransfer(s, 0.25, WhirlPoint{});
  const Matrix4d X0 = ref->lateralTransfer(s, 0.25, WhirlPoint{});
  EXPECT_LT((F0 - X0).cwiseAbs().maxCoeff(), 1e-15 * X0.cwiseAbs().maxCoeff());
  EXPECT_EQ(el->pieces(s, 1e6), 4);
  const EndInertia e = el->endInertia(s);
  EXPECT_DOUBLE_EQ(e.transverse, 0.5 * s.rhoI * s.length);
  EXPECT_DOUBLE_EQ(e.polar, 0.5 * s.rhoJ * s.length);
  EXPECT_DOUBLE_EQ(e.mass, 0.0);  // the translational masses are inside the piece transfer
}

TEST(MyklestadLumped, SubdivisionsBelowOneAreRejected) {
  try {
    lumped(0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("subdivisions"), std::string::npos) << e.what();
  }
}

// The free-free lumped Holzer chain of N equal pieces (end inertias J/2, interior J, springs
// k = GJ/l) has the exact modes cos(j n pi / N) and omega_n = 2 sqrt(k/J) sin(n pi / (2N)),
// i.e. omega_n = (2 N c / L) sin(n pi / (2 N)), c = sqrt(G / rho).
TEST(MyklestadLumped, TorsionIsTheLumpedHolzerChainExactly) {
  const double L = 1.3, c = std::sqrt(G / RHO);
  for (int N : {3, 10, 40}) {
    const RotorModel m = test::uniformShaft(L, 0.07, 1, E, RHO, G);
    const int modes = std::min(N - 1, 5);
    const double top = 2.0 * N * c / L * std::sin(modes * kPi / (2.0 * N)) * 1.01;
    const auto f = torsional(m, *lumped(N), top);
    ASSERT_EQ(int(f.size()), modes) << N;
    for (int n = 1; n <= modes; ++n)
      EXPECT_NEAR(f[std::size_t(n - 1)] / (2.0 * N * c / L * std::sin(n * kPi / (2.0 * N))), 1.0, 1e-10)
          << "N " << N << " mode " << n;
  }
}

// Spec Sec. 5.8: a free-free uniform beam with 20 equal lumps gives the first frequency
// about 0.8 % low, with 80 lumps about 0.05 % low. We read "lumps" as pieces (the end lumps
// are half-pieces); the observed errors are asserted within a band around the quoted ones.
TEST(MyklestadLumped, SpecDataPointFreeFreeBeam) {
  const double L = 1.2, d = 0.05;
  const RotorModel m = test::uniformShaft(L, d, 1, E, RHO, G);
  const SegmentSection s = m.section(0);
  const double f1 = std::pow(test::freeFreeBetaL(1) / L, 2) * std::sqrt(s.EI / s.mu);
  const double e20 = lateral(m, *lumped(20, false), 1.05 * f1).at(0) / f1 - 1.0;
  const double e80 = lateral(m, *lumped(80, false), 1.05 * f1).at(0) / f1 - 1.0;
  std::printf("free-free beam, first mode: 20 pieces %.4f %%, 80 pieces %.4f %%\n", 100 * e20, 100 * e80);
  EXPECT_LT(e20, 0.0);
  EXPECT_LT(e80, 0.0);
  EXPECT_NEAR(e20, -0.008, 0.002);
  EXPECT_NEAR(e80, -0.0005, 0.00015);
}

// Lateral convergence on a free-free uniform shaft (modes 1-3): O(h^2).
TEST(MyklestadLumped, LateralUniformShaftConvergesSecondOrder) {
  const RotorModel m = test::uniformShaft(1.2, 0.05, 3, E, RHO, G);
  const SegmentSection s = m.section(0);
  const double top = 1.05 * std::pow(test::freeFreeBetaL(3) / 1.2, 2) * std::sqrt(s.EI / s.mu);
  const auto ref = lateral(m, *exact(), top);
  ASSERT_EQ(ref.size(), 3u);
  std::vector<std::vector<double>> f;
  for (int n : {4, 8, 16, 32}) f.push_back(lateral(m, *lumped(n), top));
  expectSecondOrder(f, ref, "uniform shaft");
  // 96 pieces in all: below the spec's 0.05 % at 80
  EXPECT_LT(std::fabs(f.back()[0] / ref[0] - 1.0), 4e-4);
}

// Lateral convergence on a disk rotor on bearings, at rest and in forward and backward
// whirl at 12000 rpm (gyroscopic disks): O(h^2) for the first three modes.
TEST(MyklestadLumped, LateralDiskRotorConvergesSecondOrder) {
  const RotorModel m = diskRotor();
  for (const auto& [spin, sense] : {std::pair{0.0, Whirl::Forward}, std::pair{rpmToRadPerSec(12000), Whirl::Forward},
                                     std::pair{rpmToRadPerSec(12000), Whirl::Backward}}) {
    auto ref = lateral(m, *exact(), 2.0e4, spin, sense);
    ASSERT_GE(ref.size(), 3u);
    ref.resize(3);
    std::vector<std::vector<double>> f;
    for (int n : {4, 8, 16, 32}) f.push_back(lateral(m, *lumped(n), 2.0e4, spin, sense));
    expectSecondOrder(f, ref, std::string("disk rotor ") + name(sense) + " " + std::to_string(spin));
  }
}

// The pitching option changes the discretisation error but not the limit: still O(h^2).
TEST(MyklestadLumped, PitchingInertiaStillConvergesSecondOrder) {
  const RotorModel m = diskRotor();
  auto ref = lateral(m, *exact(), 2.0e4);
  ref.resize(3);
  std::vector<std::vector<double>> f;
  for (int n : {2, 4, 8, 16}) f.push_back(lateral(m, *lumped(n, true, true), 2.0e4));
  expectSecondOrder(f, ref, "pitching");
}

// Torsional convergence: the free-free uniform shaft (against n c / 2L) and the disk rotor
// with its spring (against euler_distributed), modes 1-3, O(h^2).
TEST(MyklestadLumped, TorsionConvergesSecondOrder) {
  const double L = 1.2, c = std::sqrt(G / RHO);
  const RotorModel shaft = test::uniformShaft(L, 0.05, 2, E, RHO, G);
  const std::vector<double> analytic = {kPi * c / L, 2 * kPi * c / L, 3 * kPi * c / L};
  std::vector<std::vector<double>> f;
  for (int n : {4, 8, 16, 32}) f.push_back(torsional(shaft, *lumped(n), 3.2 * kPi * c / L));
  expectSecondOrder(f, analytic, "uniform shaft torsion", 0.02);

  const RotorModel rotor = diskRotor();
  auto ref = torsional(rotor, *exact(), 6.0e4);
  ASSERT_GE(ref.size(), 3u);
  ref.resize(3);
  f.clear();
  for (int n : {2, 4, 8, 16}) f.push_back(torsional(rotor, *lumped(n), 6.0e4));
  expectSecondOrder(f, ref, "disk rotor torsion");
}
