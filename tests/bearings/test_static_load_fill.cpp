// Static loads of fluid-film bearings from the rotor's static load distribution (issue 5):
// computed before the bearings are constructed and given to them as the typed value of their
// `static_load` parameter (whirl/rotor/RotorSystem.hpp), checked
// against hand statics (determinate rotors) and the continuous-beam solution (three
// bearings); the coefficients equal those of the same bearing given the load explicitly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "TestSupport.hpp"
#include "whirl/rotor/RotorSystem.hpp"
#include "whirl/rotor/StaticLoads.hpp"
#include "whirl/bearing/StaticLoadParameter.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;
using whirl::test::kPi;

namespace {

constexpr double kRho = 7850.0, kD = 0.05;

/// A plain journal bearing (SI): D 50 mm, L 20 mm, C 50 um, 0.02 Pa*s; static_load as given
/// ("" = omitted).
BearingSpec film(const std::string& name, int station, const std::string& model, const std::string& load) {
  RawParams p = test::params({{"diameter", "0.05"}, {"length", "0.02"}, {"clearance", "5e-5"}, {"viscosity", "0.02"}});
  if (model == "fluid_film_table") p["builtin"] = RawParam{"plain360_LD0.50", "test", ""};
  if (model == "fluid_film_table") p["length"] = RawParam{"0.025", "test", ""};
  if (!load.empty()) p[kStaticLoadParameter] = RawParam{load, "test", ""};
  return BearingSpec{name, station, model, p, "test", {}, std::nullopt};
}

double shaftWeightPerLength(const RotorModel& m) { return kRho * kPi * kD * kD / 4 * m.units.gravitySI(); }

/// Coefficients of bearing i of the model at `rpm`: its parameters as they stand, with the
/// static load filled for it (if any) as its typed value.
BearingCoefficients at(const RotorModel& m, std::size_t i, double rpm, const std::vector<FilledStaticLoad>& filled = {}) {
  RawParams raw = m.bearings[i].params;
  std::map<std::string, ParamSet::Value> typed;
  for (const auto& f : filled)
    if (f.bearing == m.bearings[i].name) {
      typed[kStaticLoadParameter] = f.load;
      raw.erase(kStaticLoadParameter);
    }
  const auto b = test::registry().make<BearingImpedance>(m.bearings[i].model, raw, m.units, "test", typed);
  return b->coefficients(rpm * 2 * kPi / 60, 0.0);
}

void expectSameCoefficients(const BearingCoefficients& a, const BearingCoefficients& b, double tol) {
  EXPECT_LE((a.K - b.K).cwiseAbs().maxCoeff(), tol * b.K.cwiseAbs().maxCoeff());
  EXPECT_LE((a.B - b.B).cwiseAbs().maxCoeff(), tol * b.B.cwiseAbs().maxCoeff());
}

}  // namespace

TEST(StaticLoadFill, SymmetricRotorGivesHalfTheWeightToEachBearing) {
  // 1 m shaft (4 segments), 20 kg disk at mid-span, fluid-film bearings at both ends: one
  // omits static_load, the other writes "auto"
  for (const std::string key : {"short_bearing", "fluid_film_table"}) {
    RotorModel m = test::uniformShaft(1.0, kD, 4);
    m.bodies.push_back(RigidBody{"disk", 2, 20.0, 0.1, 0.05, 0.0});
    m.bearings = {film("A", 0, key, ""), film("B", 4, key, "auto")};
    const double half = 0.5 * (shaftWeightPerLength(m) * 1.0 + 20.0 * m.units.gravitySI());
    const auto filled = fillStaticLoads(test::registry(), m);
    ASSERT_EQ(filled.size(), 2u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(filled[std::size_t(i)].bearing, i == 0 ? "A" : "B");
      // a determinate rotor: exact up to round-off, whatever the support stiffness
      std::printf("%s symmetric: W %.10g N vs half the weight %.10g N\n", key.c_str(), filled[std::size_t(i)].load, half);
      EXPECT_NEAR(filled[std::size_t(i)].load / half, 1.0, 1e-9) << key;
    }
    RotorModel given = m;
    given.bearings = {film("A", 0, key, std::to_string(half)), film("B", 4, key, std::to_string(half))};
    for (double rpm : {3000.0, 9000.0})
      for (std::size_t i = 0; i < 2; ++i)  // std::to_string keeps 6 decimals of ~200 N: 1e-8 relative
        expectSameCoefficients(at(m, i, rpm, filled), at(given, i, rpm), 1e-7);
  }
}

TEST(StaticLoadFill, AsymmetricRotorMatchesHandStaticsAndKeepsExplicitLoads) {
  // 1.2 m shaft (6 segments): bearings at z = 0.2 (short_bearing, auto) and z = 1.0 (a linear
  // spring, its K at rest); an overhung 15 kg disk at z = 1.2 with CG offset 0.04 m; a third
  // fluid-film bearing with an explicit load would be kept as it is (checked below).
  RotorModel m = test::uniformShaft(1.2, kD, 6);
  m.bodies.push_back(RigidBody{"disk", 6, 15.0, 0.1, 0.05, 0.04});
  m.bearings = {film("A", 1, "short_bearing", "auto"),
                BearingSpec{"B", 5, "linear", test::params({{"k", "2e8"}}), "test", {}, std::nullopt}};
  const double g = m.units.gravitySI(), shaft = shaftWeightPerLength(m) * 1.2, W = 15.0 * g;
  const double total = shaft + W, cg = (shaft * 0.6 + W * 1.24) / total;
  const double RA = total * (1.0 - cg) / 0.8;  // moments about B (z = 1.0)
  const auto filled = fillStaticLoads(test::registry(), m);
  ASSERT_EQ(filled.size(), 1u);
  std::printf("asymmetric: W_A %.10g N vs hand statics %.10g N (total %.6g N)\n", filled[0].load, RA, total);
  EXPECT_NEAR(filled[0].load / RA, 1.0, 1e-9);
  // the static_loads analysis on the bearings of the rotor system (its own fill) gives the same
  // load without evaluating the fluid-film bearing at standstill (it would refuse 0 rpm)
  RotorModel unfilled = m;
  unfilled.bearings[0] = film("A", 1, "short_bearing", "auto");
  const RotorSystem system(test::registry(), unfilled, RotorSystemSettings{});
  ASSERT_EQ(system.filledStaticLoads().size(), 1u);
  EXPECT_EQ(system.filledStaticLoads()[0].load, filled[0].load);
  const StaticLoadResult r = staticLoads(system.model(), system.bearings());
  EXPECT_NEAR(r.bearings[0].load_x / RA, 1.0, 1e-9);
  EXPECT_NEAR(r.bearings[1].load_x / (total - RA), 1.0, 1e-9);
  RotorModel given = m;
  given.bearings[0] = film("A", 1, "short_bearing", std::to_string(RA));
  expectSameCoefficients(at(m, 0, 6000.0, filled), at(given, 0, 6000.0), 1e-7);
  // an explicit value is never replaced
  RotorModel keep = given;
  keep.bearings[0] = film("A", 1, "short_bearing", "123.5");
  EXPECT_TRUE(fillStaticLoads(test::registry(), keep).empty());
  EXPECT_EQ(keep.bearings[0].params.at("static_load").text, "123.5");
}

TEST(StaticLoadFill, ThreeBearingsStaticallyIndeterminate) {
  // uniform shaft, two equal spans l on three fluid-film bearings (rigid supports in the
  // static solve): reactions 3/8, 10/8, 3/8 of q l (continuous beam, three-moment equation).
  // Tolerance 1e-5: the supports stand in as 1e6 x the shaft's 48 EI/L^3 (rigidSupportStiffness);
  // their compliance shifts the loads by 1.2e-6 here.
  for (int n : {4, 400}) {  // 400 segments: the stand-in stiffness is then below the segments' own
    RotorModel m = test::uniformShaft(1.0, kD, n);
    m.bearings = {film("A", 0, "short_bearing", ""), film("B", n / 2, "short_bearing", ""),
                  film("C", n, "short_bearing", "")};
    const double ql = shaftWeightPerLength(m) * 0.5;
    const auto filled = fillStaticLoads(test::registry(), m);
    ASSERT_EQ(filled.size(), 3u);
    std::printf("three bearings, %d segments: %.8g / %.8g / %.8g x q l (3/8, 10/8, 3/8)\n", n, filled[0].load / ql,
                filled[1].load / ql, filled[2].load / ql);
    EXPECT_NEAR(filled[0].load / (3.0 / 8.0 * ql), 1.0, 1e-5);
    EXPECT_NEAR(filled[1].load / (10.0 / 8.0 * ql), 1.0, 1e-5);
    EXPECT_NEAR(filled[2].load / (3.0 / 8.0 * ql), 1.0, 1e-5);
  }
}

TEST(StaticLoadFill, ALoadThatIsNotPositiveIsAnError) {
  // bearings at z = 0 and 0.25 of a 1 m shaft with a heavy overhung disk at z = 1: the
  // rotor lifts off the first bearing
  RotorModel m = test::uniformShaft(1.0, kD, 4);
  m.bodies.push_back(RigidBody{"disk", 4, 50.0, 0.1, 0.05, 0.0});
  m.bearings = {film("A", 0, "short_bearing", "auto"), film("B", 1, "short_bearing", "auto")};
  try {
    fillStaticLoads(test::registry(), m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("bearing 'A'"), std::string::npos) << w;
    EXPECT_NE(w.find("give static_load"), std::string::npos) << w;
  }
}
