// A bearing in series with a pedestal (spec Sec. 6.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/LU>

#include "TestSupport.hpp"
#include "whirl/rotor/DampedAnalysis.hpp"
#include "whirl/rotor/LateralModes.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/rotor/Pedestal.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;
using whirl::test::kPi;

TEST(Pedestal, SeriesImpedanceMatchesTheScalarFormula) {
  const auto b = test::registry().make<BearingImpedance>(
      "linear", test::params({{"kxx", "3e7"}, {"kyy", "1e7"}, {"kxy", "2e6"}, {"bxx", "900"}, {"byy", "400"}}), Units(), "b");
  const PedestalProperties p{40.0, 5e7, 2000.0, 0.0, 0.0, 0.0};
  const PedestalBearing pb(*b, p);
  const Complex i(0, 1);
  for (double nu : {0.0, 150.0, 2 * kPi * 400}) {
    const BearingCoefficients c = pb.coefficients(0.0, nu), c0 = b->coefficients(0.0, nu);
    const double w = nu > 0 ? nu : 1e-6;
    const Matrix2cd Zb = c0.K.cast<Complex>() + i * w * c0.B.cast<Complex>();
    const Complex zp = p.k - w * w * p.mass + i * w * p.b;
    const Matrix2cd Z = (Zb.inverse() + Matrix2cd::Identity() / zp).inverse();  // (Zb^-1 + Zp^-1)^-1
    for (int r = 0; r < 2; ++r)
      for (int s = 0; s < 2; ++s) {
        EXPECT_NEAR(c.K(r, s), Z(r, s).real(), 1e-6 * std::abs(Z(0, 0))) << nu;
        EXPECT_NEAR(c.B(r, s), Z(r, s).imag() / w, 1e-6 * std::abs(Z(0, 0)) / w) << nu;
      }
  }
  // static limit: springs in series
  const BearingCoefficients s0 = pb.coefficients(0.0, 0.0);
  EXPECT_NEAR(s0.K(1, 1), 0.0, 1e300);  // finite
  const auto iso = test::registry().make<BearingImpedance>("linear", test::params({{"k", "3e7"}}), Units(), "b");
  const PedestalBearing pi(*iso, PedestalProperties{0.0, 6e7, 0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(pi.coefficients(0.0, 0.0).K(0, 0), 3e7 * 6e7 / 9e7, 1e-3);
  EXPECT_THROW(PedestalBearing(*iso, PedestalProperties{1.0, 0.0, 0.0, 0.0, 0.0, 0.0}), InputError);
}

namespace {

/// A massless-shaft Jeffcott rotor (point disk at the middle) whose two bearings k_b sit on
/// pedestals (K_p, M_p). With M_p > 0 the pedestal is a degree of freedom: the exact modes are
/// the symmetric pair of the 2x2 system disk -- (shaft in series with both bearings) -- both
/// pedestals -- ground, and the antisymmetric mode of the pedestals alone (sqrt(K_p/M_p): the
/// shaft rotates rigidly about the disk). The bearing-pedestal series impedance has a pole at
/// the pedestal's clamped resonance sqrt((k_b + K_p)/M_p); no characteristic function may
/// report it as a root.
struct JeffcottOnPedestals {
  double L = 0.6, d = 0.03, E = 2.1e11, m = 20.0, kb = 2e7, kp = 4e6, mp = 15.0;
  RotorModel model() const {
    RotorModel r = test::uniformShaft(L, d, 2, E);
    for (auto& s : r.segments) s.mass_outer_diameter = 0.0;
    r.bodies.push_back(RigidBody{"disk", 1, m, 0.0, 0.0, 0.0});
    return r;
  }
  double shaftStiffness() const { return 48 * (E * kPi * std::pow(d, 4) / 64) / (L * L * L); }
  std::vector<double> exactModes() const {  // ascending [rad/s], M_p > 0
    const double k1 = 1.0 / (1.0 / shaftStiffness() + 1.0 / (2 * kb));
    // det [[k1 - m x, -k1], [-k1, k1 + 2 kp - 2 mp x]] = 0, x = nu^2
    const double a = m * 2 * mp, b = -(m * (k1 + 2 * kp) + 2 * mp * k1), c = k1 * 2 * kp;
    const double disc = std::sqrt(b * b - 4 * a * c);
    std::vector<double> out = {std::sqrt((-b - disc) / (2 * a)), std::sqrt(kp / mp), std::sqrt((-b + disc) / (2 * a))};
    std::sort(out.begin(), out.end());
    return out;
  }
  double pole() const { return std::sqrt((kb + kp) / mp); }
  std::unique_ptr<BearingImpedance> bearing() const {
    return test::registry().make<BearingImpedance>("linear", test::params({{"k", std::to_string(kb)}}), Units(), "b");
  }
  PedestalProperties pedestal() const { return PedestalProperties{mp, kp, 0.0, 0.0, 0.0, 0.0}; }
  /// Forward resonances at rest, 2 ... 500 Hz, through Level II (action stations at the bearings).
  std::vector<LevelTwoMode> levelTwoModes(std::vector<std::string>* warnings) const {
    RotorModel r = model();
    for (int st : {0, 2}) r.actions.push_back(ActionStation{st, false, true, false});
    const auto b = bearing();
    const PedestalBearing pb(*b, pedestal());
    auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
    const LevelOne l1(r, *el, 2 * kPi * 500);
    const LevelTwo l2(l1, {{"L", 0, &pb}, {"R", 2, &pb}});
    ResonanceRequest rq;
    rq.speeds = {0.0};
    rq.nu_min = 2 * kPi * 2;
    rq.nu_max = 2 * kPi * 500;
    rq.points = 40;
    rq.backward = false;
    return asynchronousResonances(l2, *test::search("newton"), rq, warnings);
  }
};

}  // namespace

// Massless pedestal springs: the disk sees the shaft in series with the two legs (bearing in
// series with pedestal) in parallel.
TEST(Pedestal, JeffcottOnPedestalSpringsHasTheSeriesStiffnessFrequency) {
  JeffcottOnPedestals cs;
  cs.mp = 0.0;
  const auto modes = cs.levelTwoModes(nullptr);
  const double leg = 1.0 / (1.0 / cs.kb + 1.0 / cs.kp);
  const double keff = 1.0 / (1.0 / cs.shaftStiffness() + 1.0 / (2 * leg));
  ASSERT_GE(modes.size(), 1u);
  EXPECT_NEAR(modes[0].frequency / std::sqrt(keff / cs.m), 1.0, 1e-9);
}

TEST(Pedestal, MassivePedestalLevelTwoFindsTheModesAndNoPole) {
  const JeffcottOnPedestals cs;
  ASSERT_LT(cs.pole(), 2 * kPi * 500);
  std::vector<std::string> warnings;
  const auto modes = cs.levelTwoModes(&warnings);
  const auto exact = cs.exactModes();
  ASSERT_EQ(modes.size(), exact.size()) << "pole at " << cs.pole() << " rad/s";
  for (std::size_t i = 0; i < exact.size(); ++i) EXPECT_NEAR(modes[i].frequency / exact[i], 1.0, 1e-9) << i;
  for (const auto& w : warnings) ADD_FAILURE() << w;
}

TEST(Pedestal, MassivePedestalWholeRotorFindsTheModesAndNoPole) {
  const JeffcottOnPedestals cs;
  RotorModel model = cs.model();
  model.bearings.push_back(BearingSpec{"L", 0, "linear", test::params({{"k", std::to_string(cs.kb)}}), "test", {}, std::nullopt});
  model.bearings.push_back(BearingSpec{"R", 2, "linear", test::params({{"k", std::to_string(cs.kb)}}), "test", {}, std::nullopt});
  const auto b = cs.bearing();
  const PedestalBearing pb(*b, cs.pedestal());
  auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
  NaturalFrequencyRequest nq;
  nq.speeds = {0.0};
  nq.nu_min = 2 * kPi * 2;
  nq.nu_max = 2 * kPi * 500;
  nq.points = 40;
  nq.backward = false;
  nq.shapes = false;
  ModalSearchStats stats;
  const auto modes = naturalFrequencies(model, *el, {&pb, &pb}, *test::search("newton"), nq, &stats);
  const auto exact = cs.exactModes();
  ASSERT_EQ(modes.size(), exact.size()) << "pole at " << cs.pole() << " rad/s";
  for (std::size_t i = 0; i < exact.size(); ++i) {
    EXPECT_NEAR(modes[i].frequency / exact[i], 1.0, 1e-9) << i;
    EXPECT_EQ(modes[i].number, int(i) + 1);
  }
  for (const auto& w : stats.warnings) ADD_FAILURE() << w;
  // with the pedestal as a degree of freedom the Wittrick-Williams count is exact again (constant
  // bearings, monotone inertia): it rises by exactly the three modes over the window, not across
  // the pole (there the condensed rotor loses a negative eigenvalue and the pedestal gains one)
  const LateralSystem system(model, *el, modelSupports(model, {&pb, &pb}), nq.nu_max);
  EXPECT_TRUE(system.bearingsConstant({0.0, nq.nu_min, Whirl::Forward}, {0.0, nq.nu_max, Whirl::Forward}));
  LateralWorkspace ws;
  auto count = [&](double nu) { return system.negativeEigenvalues({0.0, nu, Whirl::Forward}, ws); };
  EXPECT_EQ(count(nq.nu_max) - count(nq.nu_min), 3);
  EXPECT_EQ(count(cs.pole() * 1.001) - count(cs.pole() * 0.999), 0);
}

// The state space keeps the pedestals as degrees of freedom: in one wide window it finds all
// three exact modes (massless shaft: the Hermite elements are exact) and nothing at the series
// pole; with light damping the same modes, damped, still every one.
TEST(Pedestal, StateSpaceFindsEveryModeOnMassivePedestalsInOneWideWindow) {
  const JeffcottOnPedestals cs;
  RotorModel r = cs.model();
  for (int st : {0, 2}) r.actions.push_back(ActionStation{st, false, true, false});
  auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
  const LevelOne l1(r, *el, 2 * kPi * 500);
  const auto exact = cs.exactModes();
  for (double b : {0.0, 200.0}) {
    SCOPED_TRACE("bearing damping " + std::to_string(b));
    const auto bearing = test::registry().make<BearingImpedance>(
        "linear", test::params({{"k", std::to_string(cs.kb)}, {"b", std::to_string(b)}}), Units(), "b");
    PedestalProperties p = cs.pedestal();
    p.b = 0.5 * b;
    const PedestalBearing pb(*bearing, p);
    const LevelTwo l2(l1, {{"L", 0, &pb}, {"R", 2, &pb}});
    DampedModeRequest rq;
    rq.speeds = {0.0};
    rq.windows = {{2 * kPi * 1, 2 * kPi * 1000}};
    rq.modes = 3;
    rq.backward = false;
    const auto strategy = test::registry().make<DampedEigenStrategy>("state_space", {}, Units(), "ss");
    const auto run = dampedModes(l2, *el, *strategy, rq);
    std::string warned;
    for (const auto& w : run.warnings) warned += "\n  " + w;
    ASSERT_EQ(run.modes.size(), exact.size()) << "pole at " << cs.pole() << " rad/s" << warned;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      // undamped: exact to round-off; lightly damped (zeta ~ 1e-3, not proportional): the
      // frequencies move at second order in the damping, 5.3e-6 measured here
      const double zeta = run.modes[i].mode.zeta, tol = b == 0.0 ? 1e-9 : 2e-5;
      EXPECT_NEAR(run.modes[i].mode.nu / exact[i], 1.0, tol) << i;
      if (b == 0.0) EXPECT_NEAR(zeta, 0.0, 1e-9) << i;
      else EXPECT_GT(zeta, 1e-4) << i;
    }
  }
}
