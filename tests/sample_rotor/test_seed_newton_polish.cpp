// seed_newton polishes each damped root by Newton steps on the exact impedance. On the 32-segment
// sample rotor that impedance carries rounding noise of about 1e-12 in the relative step; a
// convergence test at machine precision (1e-13) once never passed there, so every root fell
// back to the spline root (1e-3 off on a 9-point window) with an error estimate of 0. The
// polished root must not depend on the window's grid and must come without a "did not
// converge" warning.
#include <gtest/gtest.h>

#include "CliSupport.hpp"

namespace fs = std::filesystem;
using whirl::test::CsvTable;

TEST(SeedNewtonPolish, ConvergesOnTheSampleRotorWhateverTheGrid) {
  const fs::path dir = whirl::test::scratchDir("whirl_polish");
  const fs::path s = dir / "damped.ini";
  std::ofstream(s) << "[analysis]\nrun = damped_modes\n[damped_modes]\nspeeds_rpm = 8000\nwindows_hz = 60, 80, 90, 115\n"
                      "modes = 2\ncross_check = false\n"
                      "bearing.B1 = model=linear kxx=669560 bxx=924.12 kxy=453950 bxy=226.07 kyx=30312 byx=226.07 "
                      "kyy=175310 byy=151.77\n"
                      "bearing.B2 = model=linear kxx=899930 bxx=1157.2 kxy=569600 bxy=272.64 kyx=49946 byx=272.64 "
                      "kyy=210970 byy=161.24\n";
  const std::string model = std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml";
  std::vector<std::vector<double>> found;
  for (const int points : {9, 41}) {
    const fs::path out = dir / ("p" + std::to_string(points));
    const auto r = whirl::test::runWhirl("run " + model + " -c " + s.string() + " --set damped_modes.points=" +
                                             std::to_string(points) + " -o " + out.string(),
                                         dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.find("did not converge"), std::string::npos) << points << " points:\n" << r.out;
    const CsvTable t(out / "damped_modes.csv");
    found.push_back(t.numbers("seed nu_a [Hz]"));
    for (const double e : t.numbers("error estimate")) EXPECT_GT(e, 0.0) << points;  // never a silent 0
  }
  ASSERT_EQ(found[0].size(), 3u);
  ASSERT_EQ(found[1].size(), 3u);
  // the polished roots converge to ~1e-11; 1e-9 leaves room for the noise
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(found[0][i], found[1][i], 1e-9 * found[1][i]) << i;
}
