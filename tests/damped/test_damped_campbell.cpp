// Issue 16 item 5: the damped Campbell diagram. Every damped mode table says, beside the whirl
// problem solved, the direction of the mode's orbits at the action stations (forward, backward,
// mixed), so that modes of the coupled problem on anisotropic bearings are labelled as an
// engineer reads a Campbell diagram; a damped_modes run over several speeds draws the damped
// Campbell diagram (Im s / 2pi against speed, forward solid, backward dashed, log dec as colour).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "CliSupport.hpp"

namespace fs = std::filesystem;
using whirl::test::CsvTable;

namespace {

/// An overhung disk (strong gyroscopic splitting) on two damped linear bearings, SI; `aniso`:
/// kyy = (1 + aniso) kxx.
std::string overhungModel(double aniso) {
  const double k = 5e6, ky = k * (1.0 + aniso);
  return "[model]\nname = \"overhung\"\nunits = \"si\"\n[[material]]\nname = \"steel\"\ndensity = 7850.0\n"
         "elastic_modulus = 2.1e11\nshear_modulus = 8.1e10\n[[segment]]\nlength = 0.15\nouter_diameter = 0.04\n"
         "count = 4\n[[disk]]\nname = \"disk\"\nstation = 5\nmass = 12.0\npolar_inertia = 0.25\n"
         "transverse_inertia = 0.13\n"
         "[[bearing]]\nname = \"a\"\nstation = 1\nmodel = \"linear\"\nkxx = " + std::to_string(k) + "\nkyy = " +
         std::to_string(ky) + "\nbxx = 400.0\nbyy = 400.0\n"
         "[[bearing]]\nname = \"b\"\nstation = 3\nmodel = \"linear\"\nkxx = " + std::to_string(k) + "\nkyy = " +
         std::to_string(ky) + "\nbxx = 400.0\nbyy = 400.0\n"
         "[[action]]\nstation = 1\ncapability = [\"force\"]\n[[action]]\nstation = 3\ncapability = [\"force\"]\n"
         "[[action]]\nstation = 5\ncapability = [\"force\"]\n";
}

CsvTable runModes(const fs::path& dir, const std::string& name, double aniso, const std::string& extra = "") {
  const fs::path model = dir / (name + ".toml");
  std::ofstream(model) << overhungModel(aniso);
  const auto r = whirl::test::runWhirl("run " + model.string() +
                                           " --set analysis.run=damped_modes --set damped_search.method=state_space"
                                           " --set damped_modes.cross_check=false --set damped_modes.whirl=both"
                                           " --set damped_modes.speeds_rpm=12000 --set damped_modes.windows_hz=5,400"
                                           " --set damped_modes.modes=8 " + extra + " -o " + (dir / name).string(),
                                       dir);
  EXPECT_EQ(r.code, 0) << r.err;
  return CsvTable(dir / name / "damped_modes.csv");
}

}  // namespace

// On isotropic bearings the forward and backward problems are solved apart; the orbit of every
// mode must then whirl the way its problem does. With 0.1 % anisotropy the problem is coupled
// and every mode's orbit must still be that of the isotropic mode it continues (the gyroscopic
// splitting at 12000 rpm is far larger than the anisotropy's).
TEST(DampedCampbell, OrbitDirectionOfCoupledModesIsTheWhirlOfTheIsotropicMode) {
  const fs::path dir = whirl::test::scratchDir("whirl_damped_campbell");
  const CsvTable iso = runModes(dir, "iso", 0.0);
  ASSERT_GE(iso.rows(), 4u);
  int forward = 0, backward = 0;
  for (std::size_t r = 0; r < iso.rows(); ++r) {
    EXPECT_EQ(iso.text(r, "orbit"), iso.text(r, "whirl")) << "row " << r + 2;
    forward += iso.text(r, "whirl") == "forward";
    backward += iso.text(r, "whirl") == "backward";
  }
  EXPECT_GE(forward, 2);
  EXPECT_GE(backward, 2);
  const CsvTable coupled = runModes(dir, "aniso", 1e-3);
  ASSERT_EQ(coupled.rows(), iso.rows());
  for (std::size_t r = 0; r < coupled.rows(); ++r) {
    EXPECT_EQ(coupled.text(r, "whirl"), "coupled");
    const double f = coupled.number(r, "|s| / 2pi [Hz]");
    std::size_t best = 0;
    for (std::size_t i = 1; i < iso.rows(); ++i)
      if (std::fabs(iso.number(i, "|s| / 2pi [Hz]") - f) < std::fabs(iso.number(best, "|s| / 2pi [Hz]") - f)) best = i;
    EXPECT_NEAR(iso.number(best, "|s| / 2pi [Hz]") / f, 1.0, 2e-3) << f << " Hz";
    EXPECT_EQ(coupled.text(r, "orbit"), iso.text(best, "whirl")) << f << " Hz";
  }
}

// Several speeds: the report draws the damped Campbell diagram; one speed: it does not.
TEST(DampedCampbell, DiagramDrawnForASpeedSweep) {
  const fs::path dir = whirl::test::scratchDir("whirl_damped_campbell_fig");
  runModes(dir, "sweep", 0.05, "--set damped_modes.speeds_rpm=0,4000,8000,12000 --report");
  EXPECT_TRUE(fs::exists(dir / "sweep" / "figures" / "damped_campbell.svg"));
  runModes(dir, "single", 0.05, "--report");
  EXPECT_TRUE(fs::exists(dir / "single" / "figures" / "stability_damping_ratio.svg"));
  EXPECT_FALSE(fs::exists(dir / "single" / "figures" / "damped_campbell.svg"));
}
