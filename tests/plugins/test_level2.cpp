// Level I / Level II impedance alteration, anisotropic (coupled) modes, orbit parameters.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "TestSupport.hpp"
#include "whirl/rotor/LevelTwo.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {

std::unique_ptr<BearingImpedance> linear(RawParams p) {
  return test::registry().make<BearingImpedance>("linear", p, Units(), "test bearing");
}

/// A stepped steel rotor with three disks, action stations 1, 4, 7 (force) and 9 (force+moment).
RotorModel rotor() {
  RotorModel m = test::uniformShaft(1.2, 0.05, 8);
  m.segments[3].outer_diameter = m.segments[3].mass_outer_diameter = 0.07;
  m.bodies.push_back(RigidBody{"d1", 2, 8.0, 0.06, 0.035, 0.0});
  m.bodies.push_back(RigidBody{"d2", 5, 12.0, 0.10, 0.055, 0.01});
  m.bodies.push_back(RigidBody{"d3", 8, 4.0, 0.02, 0.012, 0.0});
  for (int st : {0, 3, 6}) m.actions.push_back(ActionStation{st, false, true, false});
  m.actions.push_back(ActionStation{8, false, true, true});
  m.nominal_springs.push_back(NominalSpring{0, 3e7, 0.0});
  m.nominal_springs.push_back(NominalSpring{8, 3e7, 0.0});
  return m;
}

std::vector<double> direct(RotorModel m, const std::vector<std::pair<int, const BearingImpedance*>>& brg,
                           double spin, Whirl sense, double hi) {
  std::vector<const BearingImpedance*> view;
  m.nominal_springs.clear();
  for (const auto& [st, b] : brg) {
    m.bearings.push_back(BearingSpec{"b", st, "linear", {}, "test", {}, std::nullopt});
    view.push_back(b);
  }
  auto el = test::element("euler_distributed");
  NaturalFrequencyRequest rq;
  rq.speeds = {spin};
  rq.nu_min = 2 * kPi * 5;
  rq.nu_max = hi;
  rq.points = 30;
  rq.forward = sense == Whirl::Forward;
  rq.backward = sense == Whirl::Backward;
  rq.shapes = false;
  std::vector<double> out;
  for (const auto& mode : naturalFrequencies(m, *el, view, *test::search("newton"), rq)) out.push_back(mode.frequency);
  return out;
}

std::vector<double> viaLevelTwo(const RotorModel& m, const std::vector<BearingPlacement>& brg, double spin,
                                bool forward, double hi) {
  auto el = test::element("euler_distributed");
  const LevelOne l1(m, *el, hi);
  const LevelTwo l2(l1, brg);
  ResonanceRequest rq;
  rq.speeds = {spin};
  rq.nu_min = 2 * kPi * 5;
  rq.nu_max = hi;
  rq.points = 30;
  rq.forward = forward;
  rq.backward = !forward;
  std::vector<double> out;
  for (const auto& mode : asynchronousResonances(l2, *test::search("newton"), rq)) out.push_back(mode.frequency);
  return out;
}

}  // namespace

TEST(LevelTwo, AlterationEqualsFullRecomputationAndMovingABearingToo) {
  const RotorModel m = rotor();
  const auto b1 = linear(test::params({{"k", "5e7"}})), b2 = linear(test::params({{"k", "2e6"}}));
  const double spin = 2 * kPi * 80, hi = 2 * kPi * 1500;
  for (bool fwd : {true, false}) {
    // the bearings at the nominal springs' stations
    auto a = viaLevelTwo(m, {{"b1", 0, b1.get()}, {"b2", 8, b2.get()}}, spin, fwd, hi);
    auto b = direct(m, {{0, b1.get()}, {8, b2.get()}}, spin, fwd ? Whirl::Forward : Whirl::Backward, hi);
    ASSERT_GE(a.size(), 4u);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i] / b[i], 1.0, 1e-10) << i;
    // bearing 2 moved to station 7 (index 6), without touching Level I
    a = viaLevelTwo(m, {{"b1", 0, b1.get()}, {"b2", 6, b2.get()}}, spin, fwd, hi);
    b = direct(m, {{0, b1.get()}, {6, b2.get()}}, spin, fwd ? Whirl::Forward : Whirl::Backward, hi);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i] / b[i], 1.0, 1e-10) << i;
    // an added third bearing
    a = viaLevelTwo(m, {{"b1", 0, b1.get()}, {"b2", 8, b2.get()}, {"b3", 3, b2.get()}}, spin, fwd, hi);
    b = direct(m, {{0, b1.get()}, {8, b2.get()}, {3, b2.get()}}, spin, fwd ? Whirl::Forward : Whirl::Backward, hi);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i] / b[i], 1.0, 1e-10) << i;
  }
}

TEST(LevelTwo, NominalSpringsAsBearingsReproduceLevelOne) {
  const RotorModel m = rotor();
  const auto k = linear(test::params({{"k", "3e7"}}));
  const double hi = 2 * kPi * 1500;
  const auto a = viaLevelTwo(m, {{"n1", 0, k.get()}, {"n2", 8, k.get()}}, 0.0, true, hi);
  // the Level-I rotor itself (rotor on its nominal springs), computed without Level I
  const auto b = direct(m, {{0, k.get()}, {8, k.get()}}, 0.0, Whirl::Forward, hi);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i] / b[i], 1.0, 1e-10);
  // Level II lists the complete set of actual bearings: none = the free-free rotor
  const auto free = viaLevelTwo(m, {}, 0.0, true, hi);
  const auto ref = direct(m, {}, 0.0, Whirl::Forward, hi);
  ASSERT_EQ(free.size(), ref.size());
  for (std::size_t i = 0; i < free.size(); ++i) EXPECT_NEAR(free[i] / ref[i], 1.0, 1e-10);
}

// A 20-lb disk overhung on a massless shaft carried by two anisotropic springs (kxx != kyy):
// the coupled Level-II modes against a state-space eigen solve, in the test, of the disk's
// four degrees of freedom M q'' + Omega G q' + K q = 0.
TEST(LevelTwo, AnisotropicCoupledModesMatchStateSpace) {
  const double E = 2.1e11, d = 0.025, a = 0.5, b = 0.2, m = 9.0, Jt = 0.018, Ip = 0.036;
  const double kx = 4e6, ky = 1.2e6;
  RotorModel model = test::uniformShaft(a + b, d, 2, E);
  model.segments[0].length = a;
  model.segments[1].length = b;
  for (auto& s : model.segments) s.mass_outer_diameter = 0.0;
  model.bodies.push_back(RigidBody{"disk", 2, m, Ip, Jt, 0.0});
  model.actions.push_back(ActionStation{0, false, true, false});
  model.actions.push_back(ActionStation{1, false, true, false});
  const auto brg = linear(test::params({{"kxx", "4e6"}, {"kyy", "1.2e6"}}));
  auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
  const LevelOne l1(model, *el, 2 * kPi * 3000);
  const LevelTwo l2(l1, {{"b1", 0, brg.get()}, {"b2", 1, brg.get()}});

  // reference: per plane, condense the massless shaft on its springs to the disk's (w, slope)
  const double EI = E * kPi * std::pow(d, 4) / 64;
  auto beam = [&](double l) {
    Eigen::Matrix4d k;
    k << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l, 2 * l * l,
        -6 * l, 4 * l * l;
    return Eigen::Matrix4d(k * EI / (l * l * l));
  };
  auto tip = [&](double kb) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6, 6);
    K.block<4, 4>(0, 0) += beam(a);
    K.block<4, 4>(2, 2) += beam(b);
    K(0, 0) += kb;
    K(2, 2) += kb;
    const Eigen::MatrixXd Kii = K.topLeftCorner(4, 4), Kia = K.topRightCorner(4, 2);
    return Eigen::Matrix2d(K.bottomRightCorner(2, 2) - Kia.transpose() * Kii.ldlt().solve(Kia));
  };
  const Eigen::Matrix2d Kx = tip(kx), Ky = tip(ky);
  for (double rpm : {0.0, 9000.0}) {
    const double spin = rpm * 2 * kPi / 60;
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero(), K = Eigen::Matrix4d::Zero(), G = Eigen::Matrix4d::Zero();
    M.diagonal() << m, Jt, m, Jt;  // q = (x, slope_x, y, slope_y)
    K.topLeftCorner<2, 2>() = Kx;
    K.bottomRightCorner<2, 2>() = Ky;
    G(1, 3) = Ip;
    G(3, 1) = -Ip;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, 8);
    A.topRightCorner(4, 4) = Eigen::Matrix4d::Identity();
    A.bottomLeftCorner(4, 4) = -M.inverse() * K;
    A.bottomRightCorner(4, 4) = -M.inverse() * (spin * G);
    Eigen::EigenSolver<Eigen::MatrixXd> es(A);
    std::vector<double> ref;
    for (int i = 0; i < 8; ++i)
      if (es.eigenvalues()(i).imag() > 0) ref.push_back(es.eigenvalues()(i).imag());
    std::sort(ref.begin(), ref.end());
    ResonanceRequest rq;
    rq.speeds = {spin};
    rq.nu_min = 2 * kPi * 2;
    rq.nu_max = 2 * kPi * 3000;
    rq.points = 40;
    const auto modes = asynchronousResonances(l2, *test::search("newton"), rq);
    ASSERT_EQ(modes.size(), ref.size()) << rpm;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_EQ(modes[i].problem, WhirlProblem::Coupled);
      EXPECT_NEAR(modes[i].frequency / ref[i], 1.0, 1e-9) << rpm << " rpm mode " << i;
    }
    if (rpm == 0.0) {  // no spin: planar modes, straight-line orbits along x or y
      for (const auto& mode : modes) {
        for (const auto& o : mode.orbits) {
          if (o.major < 1e-9) continue;
          EXPECT_NEAR(o.ellipticity, 1.0, 1e-6);
          EXPECT_NEAR(o.minor, 0.0, 1e-6 * o.major);
          EXPECT_TRUE(std::fabs(o.inclination) < 1e-6 || std::fabs(std::fabs(o.inclination) - kPi / 2) < 1e-6);
        }
      }
    }
  }
}

TEST(LevelTwo, BearingAtAStationWithoutLateralCapabilityIsAnError) {
  const RotorModel m = rotor();
  auto el = test::element("euler_distributed");
  const LevelOne l1(m, *el, 1000.0);
  const auto b = linear(test::params({{"k", "1e6"}}));
  EXPECT_THROW(LevelTwo(l1, {{"b", 2, b.get()}}), InputError);  // station 3 is not an action station
  const auto ang = linear(test::params({{"k", "1e6"}, {"k_theta", "1e4"}}));
  EXPECT_THROW(LevelTwo(l1, {{"b", 0, ang.get()}}), InputError);  // no moment capability at station 1
  EXPECT_NO_THROW(LevelTwo(l1, {{"b", 8, ang.get()}}));
}

// The angular capability is a declared property of the bearing, not a probe at standstill: a
// fluid film (no coefficients at 0 rpm) that returns tilt coefficients is refused at a station
// without lateral moment capability (before, the failing probe skipped the check), accepted where
// the station has it, and without tilt coefficients accepted anywhere with force capability.
TEST(LevelTwo, DeclaredAngularCapabilityOfAFluidFilmIsChecked) {
  const RotorModel m = rotor();
  auto el = test::element("euler_distributed");
  const LevelOne l1(m, *el, 1000.0);
  auto film = [](const char* tilt) {
    return test::registry().make<BearingImpedance>(
        "fluid_film_table",
        test::params({{"builtin", "plain360_LD0.30"}, {"diameter", "0.0627"}, {"length", "0.01881"},
                      {"clearance", "4.6e-5"}, {"viscosity", "3.35e-3"}, {"static_load", "919"},
                      {"tilt_coefficients", tilt}}),
        Units(), "test film");
  };
  const auto tilt = film("true"), plain = film("false");
  EXPECT_THROW(tilt->coefficients(0.0, 0.0), Error);  // why a probe at standstill cannot tell
  EXPECT_TRUE(tilt->hasAngularCoefficients());
  EXPECT_FALSE(plain->hasAngularCoefficients());
  EXPECT_THROW(LevelTwo(l1, {{"b", 0, tilt.get()}}), InputError);  // no moment capability at station 1
  EXPECT_NO_THROW(LevelTwo(l1, {{"b", 8, tilt.get()}}));
  EXPECT_NO_THROW(LevelTwo(l1, {{"b", 0, plain.get()}}));
}

TEST(Orbit, ForwardBackwardLineAndEllipseByHand) {
  const Complex i(0, 1);
  Orbit o = orbitFromWhirl(2.0 * std::exp(i * 0.3), 0.0);  // pure forward circle
  EXPECT_DOUBLE_EQ(o.major, 2.0);
  EXPECT_DOUBLE_EQ(o.minor, 2.0);
  EXPECT_DOUBLE_EQ(o.ellipticity, 0.0);
  EXPECT_NEAR(o.phase, 0.3, 1e-15);
  o = orbitFromWhirl(0.0, 1.5 * std::exp(i * 0.2));  // pure backward circle
  EXPECT_DOUBLE_EQ(o.minor, -1.5);
  EXPECT_NEAR(o.phase, -0.2, 1e-15);
  // straight line along 30 deg from x: x = cos30 cos(nu t), y = sin30 cos(nu t)
  Complex a, b;
  whirlFromCartesian(std::cos(kPi / 6), std::sin(kPi / 6), a, b);
  o = orbitFromWhirl(a, b);
  EXPECT_NEAR(o.major, 1.0, 1e-15);
  EXPECT_NEAR(o.minor, 0.0, 1e-15);
  EXPECT_NEAR(o.ellipticity, 1.0, 1e-15);
  EXPECT_NEAR(o.inclination, kPi / 6, 1e-15);
  // ellipse x = 2 cos(nu t), y = 1 sin(nu t) (forward, major along x): x = 2, y = -i
  whirlFromCartesian(2.0, -i, a, b);
  o = orbitFromWhirl(a, b);
  EXPECT_NEAR(o.major, 2.0, 1e-15);
  EXPECT_NEAR(o.minor, 1.0, 1e-15);
  EXPECT_NEAR(o.inclination, 0.0, 1e-15);
  EXPECT_NEAR(o.ellipticity, 1.0 / 3.0, 1e-15);
}
