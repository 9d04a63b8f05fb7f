// Static bearing loads against hand statics (determinate) and the three-moment solution of a
// continuous beam (indeterminate).
#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "whirl/rotor/StaticLoads.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {
BearingSpec bearing(const std::string& name, int station, double k) {
  return BearingSpec{name, station, "linear", test::params({{"k", std::to_string(k)}}), "test", {}, std::nullopt};
}
}  // namespace

TEST(StaticLoads, TwoBearingsWithOverhungDiskMatchHandStatics) {
  // 1.2 m shaft (4 segments), bearings at stations 2 and 4, disk 30 kg at station 5 (overhang)
  // with CG offset 0.05 m; the loads do not depend on the bearing stiffness (determinate).
  RotorModel m = test::uniformShaft(1.2, 0.05, 4);
  m.bodies.push_back(RigidBody{"disk", 4, 30.0, 0.2, 0.1, 0.05});
  const double g = m.units.gravitySI();
  for (double k : {1e6, 1e9}) {
    m.bearings = {bearing("A", 1, k), bearing("B", 3, k)};
    const auto brg = test::makeBearings(m);
    const StaticLoadResult r = staticLoads(m, brg.view);
    const double q = 7850.0 * kPi * 0.05 * 0.05 / 4 * g, W = 30.0 * g;
    const double shaft = q * 1.2, total = shaft + W;
    const double cg = (shaft * 0.6 + W * 1.25) / total;
    EXPECT_NEAR(r.weight / total, 1.0, 1e-12);
    EXPECT_NEAR(r.cg, cg, 1e-12);
    // moments about bearing A (z = 0.3): R_B * 0.6 = total * (cg - 0.3)
    const double RB = total * (cg - 0.3) / 0.6, RA = total - RB;
    ASSERT_EQ(r.bearings.size(), 2u);
    EXPECT_NEAR(r.bearings[0].load_x / RA, 1.0, 1e-9) << k;
    EXPECT_NEAR(r.bearings[1].load_x / RB, 1.0, 1e-9) << k;
    EXPECT_NEAR(r.bearings[0].load_y, 0.0, 1e-9);
  }
}

TEST(StaticLoads, AngularStaticStiffnessIsZeroUnlessGiven) {
  // bearings with an angular dynamic stiffness and no static_k_theta: no angular restraint in
  // the static solve (the report's Card 7 T5 = 0), so the loads are the hand statics and the
  // bearings carry no moment; static_k_theta given: the slopes are restrained, moments appear.
  RotorModel m = test::uniformShaft(1.2, 0.05, 4);
  m.bodies.push_back(RigidBody{"disk", 4, 30.0, 0.2, 0.1, 0.05});
  const auto angular = [](const std::string& name, int station) {
    return BearingSpec{name, station, "linear", test::params({{"k", "1e8"}, {"k_theta", "1e7"}}), "test", {}, std::nullopt};
  };
  m.bearings = {angular("A", 1), angular("B", 3)};
  const double g = m.units.gravitySI();
  const double shaft = 7850.0 * kPi * 0.05 * 0.05 / 4 * g * 1.2, W = 30.0 * g, total = shaft + W;
  const double cg = (shaft * 0.6 + W * 1.25) / total, RB = total * (cg - 0.3) / 0.6;
  {
    const auto brg = test::makeBearings(m);
    const StaticLoadResult r = staticLoads(m, brg.view);
    ASSERT_EQ(r.bearings.size(), 2u);
    EXPECT_NEAR(r.bearings[0].load_x / (total - RB), 1.0, 1e-9);
    EXPECT_NEAR(r.bearings[1].load_x / RB, 1.0, 1e-9);
    EXPECT_EQ(r.bearings[0].moment_x, 0.0);
    EXPECT_EQ(r.bearings[1].moment_x, 0.0);
  }
  for (auto& b : m.bearings) b.statics.k_theta = 1e7;
  const auto brg = test::makeBearings(m);
  const StaticLoadResult r = staticLoads(m, brg.view);
  EXPECT_GT(std::abs(r.bearings[0].moment_x) + std::abs(r.bearings[1].moment_x), 1.0);
  EXPECT_NEAR(r.bearings[0].load_x + r.bearings[1].load_x, total, 1e-9 * total);
  EXPECT_GT(std::abs(r.bearings[1].load_x - RB), 1e-3 * RB);
}

TEST(StaticLoads, ThreeBearingContinuousBeamIsSolvedNotRefused) {
  // two equal spans l under uniform weight q on stiff supports: reactions 3/8, 10/8, 3/8 q l
  // (three-moment equation); with springs k the exact reactions follow from compatibility.
  const double L = 2.0, l = L / 2;
  RotorModel m = test::uniformShaft(L, 0.04, 8);
  const double EI = 2.1e11 * kPi * std::pow(0.04, 4) / 64, q = 7850.0 * kPi * 0.04 * 0.04 / 4 * m.units.gravitySI();
  const double k = 1e13;  // effectively rigid: 48 EI / l^3 is ~1e5 N/m
  m.bearings = {bearing("A", 0, k), bearing("B", 4, k), bearing("C", 8, k)};
  const auto brg = test::makeBearings(m);
  StaticLoadResult r = staticLoads(m, brg.view);
  EXPECT_NEAR(r.bearings[0].load_x / (3.0 / 8 * q * l), 1.0, 1e-6);
  EXPECT_NEAR(r.bearings[1].load_x / (10.0 / 8 * q * l), 1.0, 1e-6);
  EXPECT_NEAR(r.bearings[2].load_x / (3.0 / 8 * q * l), 1.0, 1e-6);
  // soft middle bearing: superpose the middle reaction R on the simply supported beam,
  // q-deflection 5 q L^4 / (384 EI) - R L^3 / (48 EI) = R / k2 (end supports rigid)
  const double k2 = 2e5;
  m.bearings[1] = bearing("B", 4, k2);
  const auto brg2 = test::makeBearings(m);
  r = staticLoads(m, brg2.view);
  const double R = (5 * q * std::pow(L, 4) / (384 * EI)) / (1 / k2 + std::pow(L, 3) / (48 * EI));
  EXPECT_NEAR(r.bearings[1].load_x / R, 1.0, 1e-6);
  EXPECT_NEAR((r.bearings[0].load_x + r.bearings[1].load_x + r.bearings[2].load_x) / (q * L), 1.0, 1e-12);
}

TEST(StaticLoads, MisalignmentAndMissingStiffness) {
  RotorModel m = test::uniformShaft(1.0, 0.05, 2);
  m.bearings = {bearing("A", 0, 1e7), bearing("B", 1, 1e7), bearing("C", 2, 1e7)};
  m.bearings[1].statics.misalignment_y = 1e-4;  // middle bearing 0.1 mm off in y: pure y loads
  auto brg = test::makeBearings(m);
  const StaticLoadResult r = staticLoads(m, brg.view);
  EXPECT_NEAR(r.bearings[0].load_y + r.bearings[1].load_y + r.bearings[2].load_y, 0.0, 1e-9);
  EXPECT_LT(r.bearings[1].load_y, 0.0);  // it pushes the rotor toward +y: the rotor pushes back
  RotorModel free = test::uniformShaft(1.0, 0.05, 2);
  free.bearings = {bearing("A", 0, 0.0), bearing("B", 2, 1e7)};
  auto b2 = test::makeBearings(free);
  EXPECT_THROW(staticLoads(free, b2.view), InputError);
}
