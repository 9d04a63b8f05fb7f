// issue 16 item 2: seed_newton reports only verified roots, and a window is complete: the same
// mode set as the exact state space (docs/damped.md, seed_newton). Wide and narrow windows on the
// sample rotor (damped anisotropic bearings: bench_damped.cpp's and study 5's Table 9) and on the
// Jeffcott rotor (jeffcott_damped); each reported defect of the issue is a case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "DampedTestSupport.hpp"
#include "whirl/io/ModelReader.hpp"
#include "whirl/rotor/Pedestal.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {

std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += x + "\n";
  return s;
}

/// A rotor with its two bearings, Level I and II at one speed.
struct Rig {
  RotorModel model;
  std::unique_ptr<ElementTransfer> el = test::element("euler_distributed");
  std::vector<std::unique_ptr<BearingImpedance>> b;
  std::unique_ptr<LevelOne> l1;
  std::unique_ptr<LevelTwo> l2;
  Rig(const std::string& file, std::vector<RawParams> bearings, double rpm, bool si = false) {
    model = readModelFile(std::string(WHIRL_SOURCE_DIR) + "/models/" + file);
    std::vector<BearingPlacement> placed;
    for (std::size_t i = 0; i < model.bearings.size(); ++i) {
      const auto& spec = model.bearings[i];
      b.push_back(test::registry().make<BearingImpedance>("linear", bearings.empty() ? spec.params : bearings[i],
                                                          si ? Units() : model.units, spec.name));
      placed.push_back({spec.name, spec.station, b.back().get()});
    }
    l1 = std::make_unique<LevelOne>(model, *el, 2 * kPi * rpm / 60);
    l2 = std::make_unique<LevelTwo>(*l1, placed);
  }
  DampedModeRun run(const std::string& key, double rpm, double f_lo, double f_hi, int points, int modes = 1) const {
    DampedModeRequest rq;
    rq.speeds = {2 * kPi * rpm / 60};
    rq.windows = {{2 * kPi * f_lo, 2 * kPi * f_hi}};
    rq.points = points;
    rq.modes = modes;
    rq.cap_modes = false;  // every mode the strategy finds in the window
    rq.backward = false;   // isotropic bearings: the forward problem (anisotropic: the coupled one)
    return dampedModes(*l2, *el, *test::damped(key), rq);
  }
};

RawParams bearing(const char* kxx, const char* kxy, const char* kyx, const char* kyy, const char* bxx, const char* bxy,
                  const char* byx, const char* byy) {
  return test::params({{"kxx", kxx}, {"kxy", kxy}, {"kyx", kyx}, {"kyy", kyy}, {"bxx", bxx}, {"bxy", bxy},
                       {"byx", byx}, {"byy", byy}});
}
std::vector<RawParams> benchBearings() {  // tests/damped/bench_damped.cpp's fixture (SI)
  return {bearing("1.4e8", "2e7", "-1.5e7", "1.1e8", "6e4", "4e3", "4e3", "5e4"),
          bearing("1.3e8", "1.5e7", "-1e7", "1.2e8", "5e4", "3e3", "3e3", "4.5e4")};
}
std::vector<RawParams> table9Bearings() {  // study 5 (lb/in, lb*s/in)
  return {bearing("669560.0", "453950.0", "30312.0", "175310.0", "924.12", "226.07", "226.07", "151.77"),
          bearing("899930.0", "569600.0", "49946.0", "210970.0", "1157.2", "272.64", "272.64", "161.24")};
}

/// The seed's nu_a and the state space's |s| may differ by 1e-4 + k zeta^2 (docs/damped.md), zeta
/// the larger |zeta| of the pair; k = 3 is the cross-check's limit.
bool sameMode(const DampedMode& a, const DampedMode& b, double k) {
  const double z = std::max(std::fabs(a.zeta), std::fabs(b.zeta));
  return std::fabs(a.nu / b.nu - 1.0) <= 1e-4 + k * z * z && std::fabs(a.zeta - b.zeta) <= 0.02 + 1.5 * z * z + 0.5 * z;
}

/// MAC of two modes' shapes (forward and backward whirl components at the action DOFs), as the
/// cross-check pairs them (docs/damped.md).
double macOf(const DampedModeResult& a, const DampedModeResult& b) {
  Complex uv = 0.0;
  double uu = 0.0, vv = 0.0;
  for (std::size_t i = 0; i < a.forward.size() && i < b.forward.size(); ++i) {
    uv += std::conj(a.forward[i]) * b.forward[i] + std::conj(a.backward[i]) * b.backward[i];
    uu += std::norm(a.forward[i]) + std::norm(a.backward[i]);
    vv += std::norm(b.forward[i]) + std::norm(b.backward[i]);
  }
  return uu > 0.0 && vv > 0.0 ? std::norm(uv) / (uu * vv) : 0.0;
}

/// The relative tolerance of nu_a against |s|: 1e-4 + k zeta^2 (docs/damped.md).
double tolerance(double zeta, double k) { return 1e-4 + k * zeta * zeta; }

/// The same mode set: the modes of both strategies are paired globally (the best pair first by
/// the cross-check's score, (1 - MAC) / 0.1 plus the frequency difference over its tolerance, each mode once, only pairs within sameMode); every
/// mode of either with |zeta| <= zmax must be in a pair, unless it lies within its tolerance of a
/// window edge (its partner may lie just outside: nu_a and |s| differ by definition). Heavily
/// damped modes are left out: a seed root with zeta 0.52 can be an overdamped eigenvalue.
void expectSameModeSet(const DampedModeRun& seed, const DampedModeRun& ss, double k, const std::string& what,
                       double lo_hz, double hi_hz, double zmax = 0.3) {
  std::string listing = what + "\nseed:";
  for (const auto& m : seed.modes) listing += " " + std::to_string(m.mode.nu / (2 * kPi)) + " Hz/" + std::to_string(m.mode.zeta);
  listing += "\nstate space:";
  for (const auto& m : ss.modes) listing += " " + std::to_string(m.mode.nu / (2 * kPi)) + " Hz/" + std::to_string(m.mode.zeta);
  listing += "\nseed warnings:\n" + joined(seed.warnings);
  struct Pair {
    double score;
    std::size_t i, j;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < seed.modes.size(); ++i)
    for (std::size_t j = 0; j < ss.modes.size(); ++j) {
      const DampedMode &a = seed.modes[i].mode, &b = ss.modes[j].mode;
      if (!sameMode(a, b, k)) continue;
      const double mac = macOf(seed.modes[i], ss.modes[j]);
      const double z = std::max(std::fabs(a.zeta), std::fabs(b.zeta));
      pairs.push_back({(1.0 - mac) / 0.1 + std::fabs(a.nu / b.nu - 1.0) / tolerance(z, k), i, j});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.score < y.score; });
  std::vector<bool> in_a(seed.modes.size(), false), in_b(ss.modes.size(), false);
  for (const Pair& p : pairs)
    if (!in_a[p.i] && !in_b[p.j]) in_a[p.i] = in_b[p.j] = true;
  const auto mustPair = [&](const DampedMode& m) {
    const double f = m.nu / (2 * kPi), t = tolerance(m.zeta, k);
    return std::fabs(m.zeta) <= zmax && f > lo_hz * (1 + t) && f < hi_hz * (1 - t);
  };
  for (std::size_t i = 0; i < seed.modes.size(); ++i)
    EXPECT_TRUE(in_a[i] || !mustPair(seed.modes[i].mode))
        << "no partner for the seed's " << seed.modes[i].mode.nu / (2 * kPi) << " Hz\n" << listing;
  for (std::size_t j = 0; j < ss.modes.size(); ++j)
    EXPECT_TRUE(in_b[j] || !mustPair(ss.modes[j].mode))
        << "no partner for the state space's " << ss.modes[j].mode.nu / (2 * kPi) << " Hz\n" << listing;
}

/// No reported mode sits on a grid point or a window edge, and none is reported with an error
/// estimate of 0 (the seed's roots: the polishing correction, the scan's: the verification's).
void expectNoGridRoot(const DampedModeRun& seed, double f_lo, double f_hi, int points) {
  const auto g = makeGrid(2 * kPi * f_lo, 2 * kPi * f_hi, points, GridSpacing::Geometric);
  for (const auto& m : seed.modes) {
    EXPECT_GT(m.mode.error_estimate, 0.0) << m.mode.nu / (2 * kPi);
    for (double x : g) EXPECT_GT(std::fabs(m.mode.nu / x - 1.0), 1e-9) << "a mode on the grid point " << x / (2 * kPi);
  }
}

}  // namespace

// jeffcott_damped, 1-1000 Hz at rest: before, 9 points reported the window edge (1000 Hz, zeta
// 3.99), 10 points a grid point (464.16 Hz, error estimate 0), 30 points 35.62 Hz and 60 points
// only 265.66 Hz, missing the 28.83 Hz mode without a warning. Now every grid gives the state
// space's set, 28.83 Hz first. The disk-tilting mode (~241 Hz) is far from uniformly damped at the
// three retained DOFs: the two definitions differ by 5.7 zeta^2 there (docs/damped.md), 8 allowed.
TEST(SeedVerified, JeffcottOneToThousandHzFindsTheStateSpaceModes) {
  const Rig r("jeffcott_damped/model.toml", {}, 0.0);
  const auto ss = r.run("state_space", 0.0, 1, 1000, 9, 3);
  for (int points : {9, 10, 30, 60}) {
    const auto seed = r.run("seed_newton", 0.0, 1, 1000, points, 3);
    expectSameModeSet(seed, ss, 8.0, std::to_string(points) + " points", 1, 1000);
    expectNoGridRoot(seed, 1, 1000, points);
    ASSERT_FALSE(seed.modes.empty());
    EXPECT_NEAR(seed.modes[0].mode.nu / (2 * kPi), 28.83, 0.01) << points;
    for (const auto& m : seed.modes) EXPECT_GT(m.mode.zeta, 0.0) << m.mode.nu / (2 * kPi);
  }
}

// jeffcott_damped, 5-400 Hz, 2 modes: before, one root at 44.72 Hz, zeta -0.287, UNSTABLE, error
// estimate 0; now the two true modes, both stable.
TEST(SeedVerified, JeffcottFiveToFourHundredHzHasNoSpuriousUnstableRoot) {
  const Rig r("jeffcott_damped/model.toml", {}, 0.0);
  const auto seed = r.run("seed_newton", 0.0, 5, 400, 9, 2);
  const auto ss = r.run("state_space", 0.0, 5, 400, 9, 2);
  expectSameModeSet(seed, ss, 8.0, "5-400 Hz", 5, 400);
  expectNoGridRoot(seed, 5, 400, 9);
  for (const auto& m : seed.modes) EXPECT_GT(m.mode.zeta, 0.0) << m.mode.nu / (2 * kPi);
  // the seed's own iteration still converges to 44.72 Hz: the one warning names it as dropped
  ASSERT_EQ(seed.warnings.size(), 1u) << joined(seed.warnings);
  for (const auto& w : seed.warnings) {
    EXPECT_NE(w.find("not a verified root and not reported: 44.72"), std::string::npos) << w;
    EXPECT_NE(w.find("(limit 1e-10 for an unstable root)"), std::string::npos) << w;
  }
}

// The sample rotor on study 5's Table 9 bearings (a stable rotor): 8000 rpm in one window 20-250
// Hz reported a spurious UNSTABLE root (70.71 Hz, zeta -0.048) and one at 132.96 Hz, zeta -0.23;
// 4000 rpm, 90-200 Hz found 1 of 2 roots (missed 95.54 Hz, zeta 0.43).
TEST(SeedVerified, SampleRotorTable9BearingsWideWindows) {
  for (double rpm : {4000.0, 8000.0}) {
    const Rig r("tonnesen_lund/soft_mounted.toml", table9Bearings(), rpm);
    for (auto [lo, hi, points] : {std::tuple{20.0, 250.0, 9}, {90.0, 200.0, 9}, {60.0, 80.0, 9}, {90.0, 115.0, 9}}) {
      const auto seed = r.run("seed_newton", rpm, lo, hi, points, 2);
      const auto ss = r.run("state_space", rpm, lo, hi, points, 2);
      const std::string what = std::to_string(rpm) + " rpm, " + std::to_string(lo) + "-" + std::to_string(hi) + " Hz";
      expectSameModeSet(seed, ss, 3.0, what, lo, hi);
      expectNoGridRoot(seed, lo, hi, points);
      for (const auto& m : seed.modes) EXPECT_GT(m.mode.zeta, 0.0) << what << ": " << m.mode.nu / (2 * kPi);
    }
  }
}

// The benchmark's rotor (bench_damped.cpp: damped, cross-coupled anisotropic bearings), wide and
// narrow windows at 0, 8000 and 15000 rpm.
TEST(SeedVerified, SampleRotorBenchBearingsWideAndNarrowWindows) {
  for (double rpm : {0.0, 4000.0, 8000.0, 15000.0}) {
    const Rig r("tonnesen_lund/model.toml", benchBearings(), rpm, true);
    for (auto [lo, hi, points] :
         {std::tuple{20.0, 400.0, 12}, {60.0, 130.0, 7}, {150.0, 260.0, 7}, {90.0, 200.0, 9}, {40.0, 300.0, 30}}) {
      const auto seed = r.run("seed_newton", rpm, lo, hi, points, 3);
      const auto ss = r.run("state_space", rpm, lo, hi, points, 3);
      const std::string what = std::to_string(rpm) + " rpm, " + std::to_string(lo) + "-" + std::to_string(hi) + " Hz";
      expectSameModeSet(seed, ss, 3.0, what, lo, hi);
      expectNoGridRoot(seed, lo, hi, points);
    }
  }
}

// A window asking for more roots than it holds: one summary warning (before: 3-4), which says
// how many were found; a window without a root names the direction of the nearest one.
TEST(SeedVerified, AWindowShortOfRootsWarnsOnce) {
  const Rig r("jeffcott_damped/model.toml", {}, 0.0);
  const auto seed = r.run("seed_newton", 0.0, 5, 400, 9, 5);
  ASSERT_EQ(seed.warnings.size(), 1u) << joined(seed.warnings);
  EXPECT_NE(seed.warnings[0].find("found 2 of the 5 modes sought"), std::string::npos) << seed.warnings[0];
  const auto none = r.run("seed_newton", 0.0, 40, 120, 9, 1);  // between 28.83 and ~241 Hz
  EXPECT_TRUE(none.modes.empty());
  ASSERT_EQ(none.warnings.size(), 1u) << joined(none.warnings);
  EXPECT_NE(none.warnings[0].find("found 0 of the 1 modes sought"), std::string::npos) << none.warnings[0];
}

// issue 16 item 4 (a probe, not the fix): a Jeffcott rotor on massive undamped pedestals (the
// numbers of tests/plugins/test_pedestal.cpp's JeffcottOnPedestals: massless shaft 0.6 m x 30 mm,
// disk 20 kg, bearings 2e7 N/m on pedestals 4e6 N/m, 15 kg). The series combination has a pole
// at sqrt((kb + kp) / mp) = 201.4 Hz inside the window; it must not be reported as a mode, and
// the three modes the state space finds must be the seed's.
TEST(SeedVerified, JeffcottOnPedestalsReportsNoPole) {
  RotorModel r = test::uniformShaft(0.6, 0.03, 2);
  for (auto& seg : r.segments) seg.mass_outer_diameter = 0.0;
  r.bodies.push_back(RigidBody{"disk", 1, 20.0, 0.0, 0.0, 0.0});
  for (int st : {0, 2}) r.actions.push_back(ActionStation{st, false, true, false});
  const auto b = test::linearBearing(test::params({{"k", "2e7"}}));
  const PedestalBearing pb(*b, PedestalProperties{15.0, 4e6, 0.0, 0.0, 0.0, 0.0});
  const auto el = test::element("euler_distributed", test::params({{"rotary_correction", "false"}}));
  const LevelOne l1(r, *el, 2 * kPi * 500);
  const LevelTwo l2(l1, {{"L", 0, &pb}, {"R", 2, &pb}});
  DampedModeRequest rq;
  rq.speeds = {0.0};
  rq.windows = {{2 * kPi * 2, 2 * kPi * 500}};
  rq.points = 40;
  rq.modes = 5;
  rq.backward = false;
  rq.cap_modes = false;
  const auto seed = dampedModes(l2, *el, *test::damped("seed_newton"), rq);
  const auto ss = dampedModes(l2, *el, *test::damped("state_space"), rq);
  ASSERT_EQ(ss.modes.size(), 3u) << joined(ss.warnings);  // the exact modes (test_pedestal.cpp)
  EXPECT_EQ(seed.modes.size(), 3u) << joined(seed.warnings);
  const double pole = std::sqrt((2e7 + 4e6) / 15.0);
  for (const auto& m : seed.modes) EXPECT_GT(std::fabs(m.mode.nu / pole - 1.0), 1e-4) << "the pole reported as a mode";
  expectSameModeSet(seed, ss, 3.0, "pedestals", 2, 500);
}
