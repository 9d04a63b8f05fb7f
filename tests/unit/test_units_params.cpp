// Units and parameter validation.
#include <gtest/gtest.h>

#include "whirl/core/Error.hpp"
#include "whirl/core/Params.hpp"
#include "whirl/core/Units.hpp"

using namespace whirl;

TEST(Units, UsConversionsAreExactAndWeightBasedMassesUseTheModelGravity) {
  const Units us(UnitSystem::US);  // standard gravity
  EXPECT_DOUBLE_EQ(us.toSI(Quantity::Length, 1.0), 0.0254);
  EXPECT_DOUBLE_EQ(us.toSI(Quantity::Force, 1.0), 4.4482216152605);
  EXPECT_NEAR(us.toSI(Quantity::Modulus, 1.0), 6894.757293168, 1e-9);
  EXPECT_NEAR(us.toSI(Quantity::Mass, 1.0), 0.45359237, 1e-12);  // 1 lb weight under g_n = 1 lbm
  EXPECT_NEAR(us.toSI(Quantity::Stiffness, 1.0), 175.126835, 1e-6);
  const Units report(UnitSystem::US, 386.4 * 0.0254);  // the seed's g
  EXPECT_NEAR(report.toSI(Quantity::Mass, 386.4), 4.4482216152605 / 0.0254, 1e-9);  // 1 lbf s^2/in
  EXPECT_DOUBLE_EQ(us.fromSI(Quantity::Length, us.toSI(Quantity::Length, 3.7)), 3.7);
  EXPECT_EQ(us.label(Quantity::Stiffness), "lbf/in");
  EXPECT_EQ(Units(UnitSystem::SI).label(Quantity::Stiffness), "N/m");
  EXPECT_THROW(Units::parse("imperial"), InputError);
  EXPECT_EQ(Units::parse("si"), UnitSystem::SI);
}

TEST(Units, TypedSpeedsAndFrequenciesReadBackExactly) {
  // issue 16 item 7: 4000 rpm -> rad/s -> rpm gave 3999.9999999999995 (two roundings); a value
  // the user typed (at most three decimals) comes back exactly, every other value is the plain
  // conversion (to the last bit)
  int typed_rpm = 0, typed_hz = 0;
  for (int k = 1; k <= 200000; ++k) {
    for (double x : {double(k), k / 10.0, k / 1000.0}) {
      typed_rpm += radPerSecToRpm(rpmToRadPerSec(x)) == x;
      typed_hz += radPerSecToHz(hzToRadPerSec(x)) == x;
    }
  }
  EXPECT_EQ(typed_rpm, 600000);
  EXPECT_EQ(typed_hz, 600000);
  EXPECT_EQ(radPerSecToRpm(rpmToRadPerSec(8000.0)), 8000.0);
  EXPECT_EQ(radPerSecToHz(hzToRadPerSec(99.3)), 99.3);
  for (double w : {1234.5678901234567, 0.1, 3.0e5, 628.3185307179587}) {
    const double rpm = radPerSecToRpm(w), hz = radPerSecToHz(w);
    // a snapped value maps back to exactly w; an unsnapped one is the plain conversion
    EXPECT_TRUE(rpmToRadPerSec(rpm) == w || rpm == w * 60.0 / kTwoPi) << w;
    EXPECT_TRUE(hzToRadPerSec(hz) == w || hz == w / kTwoPi) << w;
    EXPECT_NEAR(rpm, w * 60.0 / kTwoPi, 1e-15 * rpm);
    EXPECT_NEAR(hz, w / kTwoPi, 1e-15 * hz);
  }
}

TEST(Params, DefaultsConversionRangesAndUnknownNames) {
  ParamSchema s;
  s.real("k", 0.0, Quantity::Stiffness, "stiffness", 0.0);
  s.integer("n", 4, "count", 1, 10);
  s.boolean("on", true, "switch");
  s.text("mode", "a", {"a", "b"}, "choice");
  s.real("opt", std::nullopt, Quantity::Length, "optional");
  const Units us(UnitSystem::US);
  RawParams raw{{"k", RawParam{"2", "f:1", ""}}, {"mode", RawParam{"b", "f:2", ""}}};
  const ParamSet p = s.validate(raw, us, "thing");
  EXPECT_NEAR(p.real("k"), 2 * 175.126835, 1e-5);  // converted to SI
  EXPECT_EQ(p.integer("n"), 4);
  EXPECT_TRUE(p.boolean("on"));
  EXPECT_EQ(p.text("mode"), "b");
  EXPECT_FALSE(p.has("opt"));
  auto fails = [&](RawParams r, const std::string& needle) {
    try {
      s.validate(r, us, "thing");
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "no error for " << needle;
  };
  fails({{"kk", RawParam{"1", "f:3", ""}}}, "f:3: unknown parameter 'kk' for thing; valid: k, n, on, mode, opt");
  fails({{"k", RawParam{"-1", "f:4", ""}}}, "out of range; valid: [0, inf] lbf/in");
  fails({{"n", RawParam{"11", "f:5", ""}}}, "out of range");
  fails({{"n", RawParam{"2.5", "f:5", ""}}}, "not an integer");
  fails({{"mode", RawParam{"c", "f:6", ""}}}, "valid: a, b");
  fails({{"k", RawParam{"nan", "f:7", ""}}}, "not a finite real number");
}

TEST(Params, PathsResolveAgainstTheirFilesDirectory) {
  ParamSchema s;
  s.path("file", "a table");
  const ParamSet p = s.validate({{"file", RawParam{"data/t.csv", "m.toml:3", "/models/x"}}}, Units(), "b");
  EXPECT_EQ(p.text("file"), "/models/x/data/t.csv");
  const ParamSet q = s.validate({{"file", RawParam{"/abs/t.csv", "m.toml:3", "/models/x"}}}, Units(), "b");
  EXPECT_EQ(q.text("file"), "/abs/t.csv");
}
