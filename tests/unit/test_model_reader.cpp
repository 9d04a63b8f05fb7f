// Model file reading: values, units, defaults, provenance of errors.
#include <gtest/gtest.h>

#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

using namespace whirl;

TEST(ModelReader, ReadsUsModelAndConvertsToSI) {
  const RotorModel m = readModelText(R"([model]
name = "r"
units = "us"
gravity = 386.4
[[material]]
density = 0.283
elastic_modulus = 30e6
shear_modulus = 11.5e6
[[material]]
density = 0.1
elastic_modulus = 10e6
shear_modulus = 4e6
from_segment = 3
[[segment]]
length = 2.0
outer_diameter = 1.0
inner_diameter = 0.5
mass_outer_diameter = 1.2
count = 3
[[disk]]
station = 2
weight = 10.0
polar_inertia = 20.0
transverse_inertia = 10.0
cg_offset = 0.5
[[action]]
station = 2
code = 7
[[constraint]]
station = 4
fix = ["deflection", "slope"]
)", "r.toml");
  ASSERT_EQ(m.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(m.segments[0].length, 2.0 * 0.0254);
  EXPECT_DOUBLE_EQ(m.segments[0].mass_inner_diameter, 0.5 * 0.0254);  // defaults to the stiffness ID
  EXPECT_EQ(m.materialOf(2).name, "material 2");
  EXPECT_EQ(m.materialOf(1).name, "material 1");
  const double lb_mass = 4.4482216152605 / (386.4 * 0.0254);
  EXPECT_NEAR(m.bodies[0].mass, 10.0 * lb_mass, 1e-12);
  EXPECT_NEAR(m.bodies[0].polar, 20.0 * lb_mass * 0.0254 * 0.0254, 1e-15);
  EXPECT_EQ(m.bodies[0].station, 1);
  EXPECT_TRUE(m.actions[0].force && m.actions[0].moment && !m.actions[0].torque);
  EXPECT_TRUE(m.constraints[0].deflection && m.constraints[0].slope && !m.constraints[0].twist);
  EXPECT_NEAR(m.units.gravitySI(), 386.4 * 0.0254, 1e-15);
}

TEST(ModelReader, ReadsNominalSpringsInTheModelUnits) {
  // [[nominal_spring]] is documented in docs/user-guide.md; the reader once refused the table
  const RotorModel m = readModelText(R"([model]
units = "us"
[[material]]
density = 0.283
elastic_modulus = 30e6
shear_modulus = 11.5e6
[[segment]]
length = 2.0
outer_diameter = 1.0
count = 2
[[nominal_spring]]
station = 3
k = 160000.0
k_theta = 2.0e6
)", "n.toml");
  ASSERT_EQ(m.nominal_springs.size(), 1u);
  EXPECT_EQ(m.nominal_springs[0].station, 2);
  EXPECT_NEAR(m.nominal_springs[0].k, 160000.0 * 4.4482216152605 / 0.0254, 1e-6);
  EXPECT_NEAR(m.nominal_springs[0].k_theta, 2.0e6 * 4.4482216152605 * 0.0254, 1e-9);
}

TEST(ModelReader, ErrorsNameFileLineAndKey) {
  try {
    readModelText("[model]\nunits = \"si\"\n[[material]]\ndensity = 7800\nelastic_modulus = 2e11\n"
                  "shear_modulus = 8e10\n[[segment]]\nlength = 1\nouter_diameter = 0.05\n"
                  "[[disk]]\nstation = 1\nmass = -3\n", "bad.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.toml:12: key 'disk[1].mass' = -3 must be >= 0; valid: [0, 10000000] kg");
  }
  EXPECT_THROW(readModelText("[model]\nunits = \"si\"\n", "none.toml"), InputError);  // no segments
}

TEST(ModelReader, NumbersMustBeFinite) {
  // TOML allows inf and nan; a rotor model does not (before, `length = inf` ran and found no mode)
  const std::string head = "[model]\nunits = \"si\"\n[[material]]\ndensity = 7800\nelastic_modulus = 2e11\n"
                           "shear_modulus = 8e10\n[[segment]]\nouter_diameter = 0.05\n";
  auto message = [&](const std::string& tail) {
    try {
      readModelText(head + tail, "f.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("length = inf\n"), "f.toml:9: key 'segment[1].length' = inf must be finite; valid: [1e-06, 1000] m");
  EXPECT_EQ(message("length = 1\n[[disk]]\nstation = 1\ncg_offset = nan\n"), "f.toml:12: key 'disk[1].cg_offset' = nan must be finite; valid: [-100, 100] m");
  // the messages keep writing numbers with 17 significant digits
  EXPECT_EQ(message("length = -0.1\n"), "f.toml:9: key 'segment[1].length' = -0.10000000000000001 must be positive; valid: [1e-06, 1000] m");
}
