// Damped natural modes and stability: closed forms (SDOF, Jeffcott, cross-coupled onset) and
// the two independent strategies (seed Newton-Raphson, state space) against each other.
#include <gtest/gtest.h>

#include "DampedTestSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

using namespace whirl;
namespace fs = std::filesystem;
using whirl::test::kPi;

namespace {

DampedModeRun modes(const LevelTwo& l2, const ElementTransfer& el, const DampedEigenStrategy& st, double spin,
                    std::vector<std::pair<double, double>> windows_hz, int points = 9, int n = 1) {
  DampedModeRequest rq;
  rq.speeds = {spin};
  for (auto [a, b] : windows_hz) rq.windows.emplace_back(2 * kPi * a, 2 * kPi * b);
  rq.points = points;
  rq.modes = n;
  rq.backward = false;
  return dampedModes(l2, el, st, rq);
}

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += x + "\n";
  return s;
}

}  // namespace

// A point mass on one damped bearing (slope fixed, massless shaft stub): m x'' + c x' + k x = 0.
// Both strategies must return nu = sqrt(k/m), zeta = c / (2 sqrt(k m)) for any damping level, and
// the log decrement 2 pi zeta / sqrt(1 - zeta^2).
TEST(DampedSdof, CriticalDampingRatioDefinition) {
  const double m = 12.0, k = 3.0e6;
  RotorModel r = test::uniformShaft(0.1, 0.05, 1);
  r.segments[0].mass_outer_diameter = 0.0;
  r.bodies.push_back(RigidBody{"mass", 0, m, 0.0, 0.0, 0.0});
  r.constraints.push_back(Constraint{0, false, true, false});
  r.actions.push_back(ActionStation{0, false, true, false});
  auto el = test::element("euler_distributed");
  const double wn = std::sqrt(k / m);
  for (double zeta : {0.02, 0.2, 0.6}) {
    const double c = 2.0 * zeta * std::sqrt(k * m);
    const auto b = test::linearBearing(test::params({{"k", std::to_string(k)}, {"b", std::to_string(c)}}));
    const LevelOne l1(r, *el, 4 * wn);
    const LevelTwo l2(l1, {{"b", 0, b.get()}});
    for (const char* key : {"seed_newton", "state_space"}) {
      const auto st = test::damped(key);
      const auto run = modes(l2, *el, *st, 2 * kPi * 50, {{0.7 * wn / (2 * kPi), 1.4 * wn / (2 * kPi)}});
      ASSERT_EQ(run.modes.size(), 1u) << key << " zeta " << zeta << "\n" << joined(run.warnings);
      const DampedMode& md = run.modes[0].mode;
      EXPECT_NEAR(md.nu / wn, 1.0, 1e-9) << key << " zeta " << zeta;
      EXPECT_NEAR(md.zeta, zeta, 1e-9) << key;
      EXPECT_NEAR(md.log_decrement, 2 * kPi * zeta / std::sqrt(1 - zeta * zeta), 1e-8) << key;
      // the eigenvalue of m s^2 + c s + k = 0
      EXPECT_NEAR(md.eigenvalue.real() / wn, -zeta, 1e-9) << key;
      EXPECT_NEAR(md.eigenvalue.imag() / wn, std::sqrt(1 - zeta * zeta), 1e-9) << key;
      if (std::string(key) == "seed_newton") {
        EXPECT_NEAR(md.system_damping / c, 1.0, 1e-9);  // the removed uniform damping is the damper
        EXPECT_NEAR(md.modal_mass / m, 1.0, 1e-9);
        EXPECT_NEAR(md.d_check, -zeta / 2, 1e-8);  // purely viscous damping: D = -zeta/2 (spec Sec. 7.5)
      }
    }
  }
}

// Jeffcott rotor on isotropic damped bearings, bearing stations retained. The bounce mode has
// zero disk slope, so gyroscopics do not act on it at any speed.
// Seed: W(nu, c) = det[Z_rotor + (k + i nu (b - c)) I] vanishes exactly at (nu0, b): nu_a is the
// undamped bounce frequency and zeta_a the first-order modal damping ratio (closed form in
// DampedTestSupport.hpp). State space: the root of the exact cubic characteristic equation.
TEST(DampedJeffcott, NaturalFrequencyAndDampingRatioClosedForm) {
  const test::Jeffcott J;
  const RotorModel r = J.model(false);
  const double k = 2.0e6, c = 1500.0;
  const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "1500"}}));
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 400);
  const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 2, b.get()}});
  const double nu0 = J.bounce(k), f0 = nu0 / (2 * kPi);
  const std::complex<double> s = J.bounceRoot(k, c);
  for (double rpm : {0.0, 6000.0}) {
    const double spin = rpm * 2 * kPi / 60;
    const auto seed = modes(l2, *el, *test::damped("seed_newton"), spin, {{0.8 * f0, 1.25 * f0}});
    ASSERT_EQ(seed.modes.size(), 1u) << joined(seed.warnings);
    const DampedMode& a = seed.modes[0].mode;
    EXPECT_NEAR(a.nu / nu0, 1.0, 1e-10) << rpm;
    EXPECT_NEAR(a.zeta / J.seedZeta(k, c), 1.0, 1e-8) << rpm;
    EXPECT_NEAR(a.system_damping / c, 1.0, 1e-9) << rpm;
    const auto ss = modes(l2, *el, *test::damped("state_space"), spin, {{0.8 * f0, 1.25 * f0}});
    ASSERT_EQ(ss.modes.size(), 1u) << joined(ss.warnings);
    const DampedMode& e = ss.modes[0].mode;
    EXPECT_NEAR(e.nu / std::abs(s), 1.0, 1e-9) << rpm;
    EXPECT_NEAR(e.zeta, -s.real() / std::abs(s), 1e-9) << rpm;
    // the two definitions agree to second order in the damping (spec Sec. 7.5): here
    // 1.2e-3 in frequency and 1.1e-2 relative in zeta (bearing loss factor nu0 b / k = 0.14)
    EXPECT_LT(std::fabs(a.nu / e.nu - 1.0), 2e-3) << rpm;
    EXPECT_LT(std::fabs(a.zeta / e.zeta - 1.0), 2e-2) << rpm;
    // mode shape: a forward circle, equal at the two bearings
    ASSERT_EQ(seed.modes[0].orbits.size(), 2u);
    EXPECT_NEAR(seed.modes[0].orbits[0].major, 1.0, 1e-9);
    EXPECT_NEAR(seed.modes[0].orbits[1].major, 1.0, 1e-8);
    EXPECT_NEAR(seed.modes[0].orbits[0].ellipticity, 0.0, 1e-12);
  }
}

// Jeffcott on isotropic bearings with damping b and cross-coupled stiffness Kxy = q, Kyx = -q.
// The forward bounce mode becomes unstable at q = b nu0 (analytic: at s = i nu the bearing
// impedance k + i (b nu - q) must be real). Both strategies: zeta changes sign there.
TEST(DampedStability, CrossCoupledOnsetMatchesAnalyticThreshold) {
  const test::Jeffcott J;
  const RotorModel r = J.model(false);
  const double k = 2.0e6, c = 800.0;
  const double nu0 = J.bounce(k), f0 = nu0 / (2 * kPi), q_crit = c * nu0;
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 400);
  for (const char* key : {"seed_newton", "state_space"}) {
    const auto st = test::damped(key);
    auto zeta = [&](double q) {
      const auto b = test::linearBearing(test::params(
          {{"k", "2e6"}, {"b", "800"}, {"kxy", text(q)}, {"kyx", text(-q)}}));
      const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 2, b.get()}});
      const auto run = modes(l2, *el, *st, 2 * kPi * 100, {{0.8 * f0, 1.25 * f0}});
      EXPECT_EQ(run.modes.size(), 1u) << key << " q " << q << "\n" << joined(run.warnings);
      if (run.modes.empty()) return 0.0;
      EXPECT_EQ(run.modes[0].problem, WhirlProblem::Forward);  // cross-coupling of this form is isotropic
      return run.modes[0].mode.zeta;
    };
    EXPECT_GT(zeta(0.5 * q_crit), 0.0) << key;
    EXPECT_LT(zeta(1.5 * q_crit), 0.0) << key;
    // onset by the secant method on zeta(q)
    double q0 = 0.5 * q_crit, q1 = 1.5 * q_crit, z0 = zeta(q0), z1 = zeta(q1);
    for (int it = 0; it < 30 && std::fabs(q1 - q0) > 1e-12 * q_crit && z1 != z0; ++it) {
      const double q2 = q1 - z1 * (q1 - q0) / (z1 - z0);
      q0 = q1;
      z0 = z1;
      q1 = q2;
      z1 = zeta(q1);
    }
    EXPECT_NEAR(q1 / q_crit, 1.0, 1e-7) << key;
  }
}

// A stepped rotor with three disks on two anisotropic, cross-coupled, damped bearings (coupled
// forward/backward whirl), at 0 and 6000 rpm: the seed's iteration and the state-space eigen
// solve find the same modes, one seed window between each pair of neighbouring state-space
// modes. nu_a vs |s| and zeta_a vs -Re(s)/|s| agree to second order in the damping (spec Sec.
// 7.5, non-uniform damping): stated tolerance |dnu/nu| <= 4e-3 and |dzeta/zeta| <= 0.1 for the
// six modes up to 400 Hz (zeta up to 0.01, one mode unstable at 6000 rpm), and halving every
// damping coefficient divides the relative frequency difference by 4 +- 1.5 (second order)
// wherever it is above 2e-4 (well above the 2e-5 discretisation level) and the mode's zeta
// halves with the damping (+-0.1; at 6000 rpm the 352.7 Hz mode's zeta falls to 0.36 x: the
// unchanged cross-coupled stiffness carries a large share of its damping). That 352.7 Hz mode
// lies at a fold of W(nu, c) (two eigenvalue branches of the impedance nearly meet, Im h changes
// sign nearby): the seed's splined iteration oscillates there and the root is found by the
// damped Newton on the exact impedance from the same start (reported as a warning).
TEST(DampedMultiMode, SeedAgreesWithStateSpaceEveryMode) {
  RotorModel m = test::uniformShaft(1.2, 0.05, 8);
  m.segments[3].outer_diameter = m.segments[3].mass_outer_diameter = 0.07;
  m.bodies.push_back(RigidBody{"d1", 2, 8.0, 0.06, 0.035, 0.0});
  m.bodies.push_back(RigidBody{"d2", 5, 12.0, 0.10, 0.055, 0.01});
  m.bodies.push_back(RigidBody{"d3", 8, 4.0, 0.02, 0.012, 0.0});
  for (int st : {0, 3, 6}) m.actions.push_back(ActionStation{st, false, true, false});
  m.actions.push_back(ActionStation{8, false, true, true});
  auto el = test::element("euler_distributed");
  const LevelOne l1(m, *el, 2 * kPi * 2500);
  const auto ss = test::damped("state_space", test::params({{"elements_per_segment", "4"}}));
  const auto seed = test::damped("seed_newton");
  auto bearings = [&](double scale) {
    auto b = [&](double kxx, double kyy, double kxy, double kyx, double bxx, double byy, double bxy) {
      return test::linearBearing(test::params({{"kxx", text(kxx)}, {"kyy", text(kyy)}, {"kxy", text(kxy)},
                                               {"kyx", text(kyx)}, {"bxx", text(scale * bxx)}, {"byy", text(scale * byy)},
                                               {"bxy", text(scale * bxy)}, {"byx", text(scale * bxy)}}));
    };
    std::vector<std::unique_ptr<BearingImpedance>> out;
    out.push_back(b(6e7, 1.5e7, 3e6, -1e6, 500, 370, 50));
    out.push_back(b(3e7, 0.6e7, 1e6, -2e6, 300, 200, 20));
    return out;
  };
  for (double rpm : {0.0, 6000.0}) {
    const double spin = rpm * 2 * kPi / 60;
    std::vector<double> diff[2], zetas[2];
    for (int level = 0; level < 2; ++level) {
      const auto brg = bearings(level == 0 ? 1.0 : 0.5);
      const LevelTwo l2(l1, {{"b1", 0, brg[0].get()}, {"b2", 8, brg[1].get()}});
      const auto all = modes(l2, *el, *ss, spin, {{20.0, 400.0}}, 9, 50);  // every mode of the window
      ASSERT_GE(all.modes.size(), 6u) << rpm;  // including the 352-354 Hz mode
      for (std::size_t j = 0; j < all.modes.size(); ++j) {
        const auto& ref = all.modes[j].mode;
        const double f = ref.nu / (2 * kPi);
        const double below = j > 0 ? all.modes[j - 1].mode.nu / (2 * kPi) : 0.5 * f;
        const double above = j + 1 < all.modes.size() ? all.modes[j + 1].mode.nu / (2 * kPi) : 1.15 * f;
        // the seed's advice: windows of about 10-20 % (spec Sec. 3.7), here at most +-7 %
        const auto got = modes(l2, *el, *seed, spin,
                               {{std::max(std::sqrt(below * f), 0.93 * f), std::min(std::sqrt(f * above), 1.07 * f)}}, 9, 1);
        ASSERT_EQ(got.modes.size(), 1u) << rpm << " rpm, mode at " << f << " Hz\n" << joined(got.warnings);
        const DampedMode& a = got.modes[0].mode;
        EXPECT_EQ(got.modes[0].problem, WhirlProblem::Coupled);
        const double dnu = std::fabs(a.nu / ref.nu - 1.0);
        if (level == 0) {
          EXPECT_LE(dnu, 4e-3) << rpm << " rpm, " << f << " Hz";
          EXPECT_LE(std::fabs(a.zeta / ref.zeta - 1.0), 0.1) << rpm << " rpm, " << f << " Hz, zeta " << ref.zeta;
        }
        diff[level].push_back(dnu);
        zetas[level].push_back(ref.zeta);
      }
    }
    ASSERT_EQ(diff[0].size(), diff[1].size());
    EXPECT_GE(diff[0].size(), 6u);
    for (std::size_t j = 0; j < diff[0].size(); ++j)
      if (diff[0][j] > 2e-4 && std::fabs(zetas[1][j] / zetas[0][j] - 0.5) <= 0.1) {
        EXPECT_NEAR(diff[0][j] / diff[1][j], 4.0, 1.5) << rpm << " rpm, mode " << j;
      }
  }
}

// The state-space model is the same rotor: undamped, it reproduces Whirl's exact conservative
// Level-II resonances (distributed-mass element) to the finite-element discretisation error.
TEST(DampedMultiMode, StateSpaceUndampedMatchesExactConservativeModes) {
  RotorModel m = test::uniformShaft(1.2, 0.05, 8);
  m.bodies.push_back(RigidBody{"d2", 5, 12.0, 0.10, 0.055, 0.01});
  m.actions.push_back(ActionStation{0, false, true, false});
  m.actions.push_back(ActionStation{8, false, true, false});
  const auto b = test::linearBearing(test::params({{"k", "3e7"}}));
  auto el = test::element("euler_distributed");
  const LevelOne l1(m, *el, 2 * kPi * 2500);
  const LevelTwo l2(l1, {{"b1", 0, b.get()}, {"b2", 8, b.get()}});
  for (double rpm : {0.0, 9000.0}) {
    ResonanceRequest rq;
    rq.speeds = {rpm * 2 * kPi / 60};
    rq.nu_min = 2 * kPi * 20;
    rq.nu_max = 2 * kPi * 1500;
    rq.points = 40;
    rq.backward = false;
    const auto exact = asynchronousResonances(l2, *test::search("newton"), rq);
    const auto ss = test::damped("state_space", test::params({{"elements_per_segment", "4"}}));
    const auto got = modes(l2, *el, *ss, rq.speeds[0], {{20.0, 1500.0}}, 9, 50);
    ASSERT_GE(exact.size(), 3u);
    ASSERT_EQ(got.modes.size(), exact.size()) << rpm;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      EXPECT_NEAR(got.modes[i].mode.nu / exact[i].frequency, 1.0, 3e-5) << rpm << " mode " << i;  // FE: 2.1e-5 at mode 6
      EXPECT_NEAR(got.modes[i].mode.zeta, 0.0, 1e-9);
    }
  }
}

// Several roots in one window by deflation (seed) equal the roots found one window each.
TEST(DampedSeed, DeflationFindsFurtherRootsInTheSameWindow) {
  const test::Jeffcott J;
  const RotorModel r = J.model(true);
  const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "600"}}));
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 600);
  const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 2, b.get()}});
  const auto ss = modes(l2, *el, *test::damped("state_space"), 0.0, {{10.0, 500.0}}, 9, 50);
  ASSERT_GE(ss.modes.size(), 2u) << joined(ss.warnings);
  const double f1 = ss.modes[0].mode.nu / (2 * kPi), f2 = ss.modes[1].mode.nu / (2 * kPi);
  DampedModeRequest rq;
  rq.speeds = {0.0};
  rq.windows = {{2 * kPi * 0.9 * f1, 2 * kPi * 1.1 * f2}};
  rq.points = 11;
  rq.modes = 2;
  rq.backward = false;
  rq.record = true;
  const auto seed = dampedModes(l2, *el, *test::damped("seed_newton"), rq);
  ASSERT_EQ(seed.modes.size(), 2u) << joined(seed.warnings);
  const auto one = modes(l2, *el, *test::damped("seed_newton"), 0.0, {{0.9 * f1, 1.1 * f1}});
  const auto two = modes(l2, *el, *test::damped("seed_newton"), 0.0, {{0.9 * f2, 1.1 * f2}});
  ASSERT_EQ(one.modes.size(), 1u);
  ASSERT_EQ(two.modes.size(), 1u);
  EXPECT_NEAR(seed.modes[0].mode.nu / one.modes[0].mode.nu, 1.0, 1e-10);
  EXPECT_NEAR(seed.modes[1].mode.nu / two.modes[0].mode.nu, 1.0, 1e-10);
  EXPECT_NEAR(seed.modes[1].mode.zeta, two.modes[0].mode.zeta, 1e-9);
  // the iteration record: both roots, each ending "converged"
  int converged = 0;
  for (const auto& e : seed.record) converged += e.step.event.rfind("converged", 0) == 0;
  EXPECT_EQ(converged, 2);
}

// Damped critical speeds (synchronous line): the Jeffcott bounce mode has no gyroscopic
// term, so the damped critical speed of both strategies equals the fixed-speed value.
TEST(DampedCritical, SynchronousLineJeffcott) {
  const test::Jeffcott J;
  const RotorModel r = J.model(false);
  const double k = 2.0e6, c = 1500.0;
  const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "1500"}}));
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 400);
  const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 2, b.get()}});
  const double nu0 = J.bounce(k);
  const std::complex<double> s = J.bounceRoot(k, c);
  DampedModeRequest rq;
  rq.synchronous = true;
  rq.windows = {{0.8 * nu0, 1.25 * nu0}};
  rq.backward = false;
  const auto seed = dampedModes(l2, *el, *test::damped("seed_newton"), rq);
  ASSERT_EQ(seed.modes.size(), 1u) << joined(seed.warnings);
  EXPECT_NEAR(seed.modes[0].mode.nu / nu0, 1.0, 1e-10);
  EXPECT_NEAR(seed.modes[0].mode.spin / nu0, 1.0, 1e-10);
  const auto ss = dampedModes(l2, *el, *test::damped("state_space"), rq);
  ASSERT_EQ(ss.modes.size(), 1u) << joined(ss.warnings);
  EXPECT_NEAR(ss.modes[0].mode.nu / std::abs(s), 1.0, 1e-9);
  EXPECT_NEAR(ss.modes[0].mode.spin / std::abs(s), 1.0, 1e-9);
}

// Bad input and numerical trouble: clear messages, nothing silently wrong.
TEST(DampedSeed, WindowWithoutRootAndNonConvergingStartAreReported) {
  const test::Jeffcott J;
  const RotorModel r = J.model(false);
  const auto b = test::linearBearing(test::params({{"k", "2e6"}, {"b", "1500"}}));
  auto el = test::element("euler_distributed");
  const LevelOne l1(r, *el, 2 * kPi * 400);
  const LevelTwo l2(l1, {{"left", 0, b.get()}, {"right", 2, b.get()}});
  const double f0 = J.bounce(2e6) / (2 * kPi);
  // a window holding no root (between the bounce and the conical mode)
  const auto none = modes(l2, *el, *test::damped("seed_newton"), 0.0, {{1.3 * f0, 1.45 * f0}});
  EXPECT_TRUE(none.modes.empty());
  const std::string w = joined(none.warnings);
  EXPECT_NE(w.find("found 0 of the 1 modes sought"), std::string::npos) << w;
  // the bounce mode lies below this window, the disk-tilting mode above: the one warning names
  // where an eigenvalue branch extrapolates to a root (an estimate, not a verified root: issue 16)
  EXPECT_EQ(none.warnings.size(), 1u) << w;
  EXPECT_NE(w.find("extrapolates to a root"), std::string::npos) << w;
  const auto ssnone = modes(l2, *el, *test::damped("state_space"), 0.0, {{1.3 * f0, 1.45 * f0}});
  EXPECT_TRUE(ssnone.modes.empty());
  EXPECT_NE(joined(ssnone.warnings).find("found 0 of the 1 modes sought"), std::string::npos);
  // a user start that cannot converge in the allowed iterations
  DampedModeRequest rq;
  rq.speeds = {0.0};
  rq.windows = {{2 * kPi * 0.8 * f0, 2 * kPi * 1.25 * f0}};
  rq.backward = false;
  rq.starts = {{2 * kPi * 1.2 * f0, -5e4}};
  const auto st = test::damped("seed_newton", test::params({{"max_iterations", "2"}}));
  const auto bad = dampedModes(l2, *el, *st, rq);
  EXPECT_EQ(bad.modes.size(), 1u);  // the completeness scan finds the bounce mode all the same (issue 16)
  const std::string wb = joined(bad.warnings);
  EXPECT_NE(wb.find("user start 1"), std::string::npos) << wb;
  EXPECT_NE(wb.find("no convergence in 2 iterations"), std::string::npos) << wb;
  // bad requests
  rq.points = 2;
  EXPECT_THROW(dampedModes(l2, *el, *test::damped("seed_newton"), rq), InputError);
  EXPECT_THROW(test::damped("seed_newton", test::params({{"islo", "7"}})), InputError);
}

// issue 16 item 6: whatever a strategy returns, a window reports oscillating modes only (an
// overdamped root has no frequency and no log decrement), at most the number sought, each
// dropped root named in one warning; the table's stability label has a round-off band.
TEST(DampedScreen, OverdampedRootsAndModesBeyondTheCountAreDroppedWithOneWarningEach) {
  const auto mode = [](double nu, double zeta, Complex s) {
    DampedMode m;
    m.nu = nu;
    m.zeta = zeta;
    m.eigenvalue = s;
    m.log_decrement = logDecrement(zeta);
    return m;
  };
  const double w = 2 * kPi * 100.0;
  DampedSearchResult r;
  r.modes = {mode(1452.6, 1.0, Complex(-1452.6, 0.0)),                     // a real eigenvalue (state space)
             mode(w, 0.01, w * Complex(-0.01, std::sqrt(1 - 1e-4))),         // a mode
             mode(1.2 * w, 0.02, 1.2 * w * Complex(-0.02, std::sqrt(1 - 4e-4))),  // a mode
             mode(2 * w, 3.99, Complex(0.0, 0.0)),                           // zeta > 1 (seed: no eigenvalue)
             mode(3 * w, 0.05, 3 * w * Complex(-0.05, std::sqrt(1 - 25e-4)))};   // beyond modes = 2
  screenDampedModes(r, 2);
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_EQ(r.modes[0].nu, w);
  EXPECT_EQ(r.modes[1].nu, 1.2 * w);
  ASSERT_EQ(r.warnings.size(), 2u) << joined(r.warnings);
  EXPECT_NE(r.warnings[0].find("overdamped (real, non-oscillating) roots not reported as a mode: s = -1452.6 1/s (zeta 1)"),
            std::string::npos)
      << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("(zeta 3.99)"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("more modes than the 2 sought"), std::string::npos) << r.warnings[1];
  EXPECT_NE(r.warnings[1].find("300 Hz (zeta 0.05)"), std::string::npos) << r.warnings[1];
  // nothing to drop: no warning
  DampedSearchResult clean;
  clean.modes = {mode(w, 0.01, w * Complex(-0.01, std::sqrt(1 - 1e-4)))};
  screenDampedModes(clean, 1);
  EXPECT_EQ(clean.modes.size(), 1u);
  EXPECT_TRUE(clean.warnings.empty());
}

// An undamped rotor's modes have |zeta| ~ 1e-12 of round-off: labelled neutral, not UNSTABLE or
// stable (damped_modes.neutral_zeta, default 1e-6); the damped Jeffcott rotor's zeta 0.011 is stable.
TEST(DampedScreen, RoundOffDampingIsNeutralInTheTable) {
  const fs::path dir = fs::temp_directory_path() / ("whirl_damped_neutral_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto labels = [&](const std::string& name, const std::string& extra) {
    const std::string cmd = std::string(WHIRL_EXE) + " run " + std::string(WHIRL_SOURCE_DIR) +
                            "/models/jeffcott_damped/model.toml " + extra +
                            " --set analysis.run=damped_modes --set damped_modes.speeds_rpm=0,3000"
                            " --set damped_modes.windows_hz=5,100 --set damped_search.method=state_space"
                            " --set damped_modes.cross_check=false -o " +
                            (dir / name).string() + " > " + (dir / "log.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(dir / name / "damped_modes.csv");
    std::string line;
    std::getline(in, line);
    std::vector<std::string> out;
    while (std::getline(in, line)) {
      for (const char* l : {",stable,", ",neutral,", ",UNSTABLE,"})
        if (line.find(l) != std::string::npos) out.push_back(std::string(l).substr(1, std::string(l).size() - 2));
    }
    return out;
  };
  const auto undamped = labels("undamped", "--set damped_modes.bearing.left=b=0 --set damped_modes.bearing.right=b=0");
  ASSERT_FALSE(undamped.empty());
  for (const auto& l : undamped) EXPECT_EQ(l, "neutral");
  const auto damped = labels("damped", "");
  ASSERT_FALSE(damped.empty());
  for (const auto& l : damped) EXPECT_EQ(l, "stable");
  fs::remove_all(dir);
}

// issue 16 item 2 (last part): a seed mode beyond the definitions' agreement is a warning, not a
// silent table row: jeffcott_damped, 5-400 Hz, modes = 2, the disk-tilting mode (seed 230.36 Hz,
// zeta 0.089; state space 241.33 Hz, zeta 0.047; the damping is far from uniform at the three
// retained DOFs). Before issue 16 the seed reported a spurious 44.72 Hz, zeta -0.287 "UNSTABLE"
// root here (paired with 28.83 Hz, 36 % away); now it is verified away (test_seed_verified.cpp).
// The bundled study (narrow windows) agrees within 1e-4 + 3 zeta^2 and warns nothing of the kind.
TEST(DampedCrossCheck, DisagreementBeyondTheDefinitionsIsAWarning) {
  const fs::path dir = fs::temp_directory_path() / ("whirl_damped_cross_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string model = std::string(WHIRL_SOURCE_DIR) + "/models/jeffcott_damped/";
  const auto run = [&](const std::string& args) {
    const std::string cmd = std::string(WHIRL_EXE) + " run " + model + "model.toml " + args + " -o " +
                            (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(dir / "log.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string wide = run("--set analysis.run=damped_modes --set damped_modes.windows_hz=5,400 --set damped_modes.modes=2");
  EXPECT_NE(wide.find("warning: cross-check: 0 rpm, window 1, forward: seed_newton's mode at 230.36"), std::string::npos)
      << wide;
  EXPECT_EQ(wide.find("UNSTABLE"), std::string::npos) << wide;
  EXPECT_NE(wide.find("more than the 1e-4 + 3 zeta^2 their definitions allow"), std::string::npos) << wide;
  const std::string bundled = run("-c " + model + "study.ini");
  EXPECT_NE(bundled.find("Cross-check: seed_newton against state_space"), std::string::npos) << bundled;
  EXPECT_EQ(bundled.find("warning: cross-check: "), std::string::npos) << bundled;
  fs::remove_all(dir);
}

// The exact state space is complete: one wide window (1-1000 Hz) on the sample rotor with
// damped, cross-coupled, anisotropic bearings at 8000 rpm holds the same modes as narrow windows
// around each of them (eigenvalues to 1e-9), and every mode is verified (finite, bounded
// round-off estimate).
TEST(DampedStateSpace, WideWindowFindsWhatNarrowWindowsFind) {
  const RotorModel m = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml");
  auto el = test::element("euler_distributed");
  const auto b1 = test::linearBearing(test::params(
      {{"kxx", "1.4e8"}, {"kyy", "1.1e8"}, {"kxy", "2e7"}, {"kyx", "-1.5e7"}, {"bxx", "6e4"}, {"byy", "5e4"}}));
  const auto b2 = test::linearBearing(test::params(
      {{"kxx", "1.3e8"}, {"kyy", "1.2e8"}, {"kxy", "1.5e7"}, {"kyx", "-1e7"}, {"bxx", "5e4"}, {"byy", "4.5e4"}}));
  const LevelOne l1(m, *el, 2 * kPi * 1000);
  const LevelTwo l2(l1, {{"B1", m.bearings[0].station, b1.get()}, {"B2", m.bearings[1].station, b2.get()}});
  const auto ss = test::damped("state_space");
  const double spin = 2 * kPi * 8000 / 60;
  const auto wide = modes(l2, *el, *ss, spin, {{1.0, 1000.0}}, 9, 40);
  ASSERT_GE(wide.modes.size(), 8u) << joined(wide.warnings);
  for (const auto& w : wide.warnings) EXPECT_EQ(w.find("not searched completely"), std::string::npos) << w;
  for (const auto& md : wide.modes) {
    const double f = md.mode.nu / (2 * kPi);
    const auto narrow = modes(l2, *el, *ss, spin, {{0.97 * f, 1.03 * f}}, 9, 4);
    const DampedModeResult* same = nullptr;
    for (const auto& n : narrow.modes)
      if (std::abs(n.mode.eigenvalue - md.mode.eigenvalue) <= 1e-9 * md.mode.nu) same = &n;
    std::string got;
    for (const auto& n : narrow.modes) got += " " + text(n.mode.nu / (2 * kPi)) + "/" + text(n.mode.zeta);
    EXPECT_NE(same, nullptr) << f << " Hz (zeta " << md.mode.zeta << "): not found again in [" << 0.97 * f << ", "
                             << 1.03 * f << "] Hz; found" << got << joined(narrow.warnings);
    EXPECT_TRUE(std::isfinite(md.mode.error_estimate) && md.mode.error_estimate < 1e-6 * md.mode.nu) << f;
  }
  // and each narrow window holds nothing the wide one missed
  for (std::size_t i = 0; i + 1 < wide.modes.size(); ++i) {
    const double a = wide.modes[i].mode.nu / (2 * kPi), b = wide.modes[i + 1].mode.nu / (2 * kPi);
    if (b / a < 1.02) continue;
    const auto between = modes(l2, *el, *ss, spin, {{1.001 * a, 0.999 * b}}, 9, 1);
    EXPECT_TRUE(between.modes.empty()) << "a mode between " << a << " and " << b << " Hz the wide window missed";
  }
}
