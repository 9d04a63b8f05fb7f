// Issue 16 item 1: every damped mode table reports the eigenvalue s as |s| / 2pi (the
// undamped-equivalent natural frequency), Im s / 2pi (the damped natural frequency) and Re s,
// beside zeta and the log decrement, and the seed's own nu_a, c_a and D check in their own
// columns (blank for the state space); the cross-check pairs the two strategies' modes by mode
// shape (MAC) and eigenvalue, not by the nearest frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "CliSupport.hpp"

namespace fs = std::filesystem;
using whirl::test::CsvTable;

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

/// Runs `whirl run MODEL ARGS -o DIR/NAME`; returns its stdout (the test fails if it fails).
std::string runInto(const fs::path& dir, const std::string& name, const std::string& model, const std::string& args) {
  const auto r = whirl::test::runWhirl("run " + std::string(WHIRL_SOURCE_DIR) + "/models/" + model + " " + args +
                                           " -o " + (dir / name).string(),
                                       dir);
  EXPECT_EQ(r.code, 0) << r.err;
  return r.out;
}

/// The relations of the eigenvalue columns in every row of a damped mode table (1e-12
/// relative), and the seed's own columns filled for the seed and blank for the state space.
void expectEigenvalueColumns(const CsvTable& t, const std::string& what, bool seed) {
  ASSERT_GT(t.rows(), 0u) << what;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string at = what + " row " + std::to_string(r + 2);
    const double abs_s = t.number(r, "|s| / 2pi [Hz]"), im = t.number(r, "Im s / 2pi [Hz]"),
                 re = t.number(r, "Re s [1/s]"), zeta = t.number(r, "zeta [-]"), logdec = t.number(r, "log decrement [-]");
    EXPECT_NEAR(abs_s, std::hypot(re, kTwoPi * im) / kTwoPi, 1e-12 * abs_s) << at << ": |s| = sqrt(Re^2 + Im^2)";
    EXPECT_NEAR(zeta, -re / (kTwoPi * abs_s), 1e-12 * std::fabs(zeta)) << at << ": zeta = -Re s / |s|";
    EXPECT_NEAR(logdec, kTwoPi * zeta / std::sqrt(1.0 - zeta * zeta), 1e-12 * std::fabs(logdec)) << at;
    EXPECT_NEAR(im, abs_s * std::sqrt(1.0 - zeta * zeta), 1e-12 * im) << at << ": Im s = |s| sqrt(1 - zeta^2)";
    EXPECT_GT(zeta, 1e-3) << at << ": a damped mode (the relations above would not tell |s| from Im s)";
    if (seed) {
      EXPECT_NEAR(t.number(r, "seed nu_a [Hz]"), abs_s, 1e-12 * abs_s) << at << ": the seed's |s| is its nu_a";
      EXPECT_FALSE(t.text(r, "seed c_a").empty()) << at;
      EXPECT_FALSE(t.text(r, "D check").empty()) << at;
    } else {
      for (const char* c : {"seed nu_a", "seed c_a", "D check"}) EXPECT_EQ(t.text(r, c), "") << at << ": " << c;
    }
  }
}

/// The inclination [deg] of the disk orbit (station 3) of each mode of a shapes table, in order.
std::vector<double> diskInclinations(const CsvTable& shapes) {
  std::vector<double> out;
  for (std::size_t r = 0; r < shapes.rows(); ++r)
    if (shapes.text(r, "station") == "3") out.push_back(shapes.number(r, "inclination [deg]"));
  return out;
}

}  // namespace

// The sample rotor on its Table 9 bearings at 8000 rpm (three modes, zeta 0.027 to 0.103) and
// the Jeffcott rotor's damped critical speed, each strategy on its own.
TEST(DampedColumns, EigenvalueColumnsSatisfyTheirRelationsForBothStrategies) {
  const fs::path dir = whirl::test::scratchDir("whirl_damped_columns");
  for (const char* method : {"seed_newton", "state_space"}) {
    const bool seed = std::string(method) == "seed_newton";
    const std::string m = std::string(" --set damped_search.method=") + method;
    runInto(dir, std::string("tl_") + method, "tonnesen_lund/soft_mounted.toml",
            "-c " + std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/study5_damped_async.ini"
            " --set analysis.run=damped_modes --set damped_modes.cross_check=false" + m);
    const CsvTable modes(dir / (std::string("tl_") + method) / "damped_modes.csv");
    ASSERT_EQ(modes.rows(), 3u) << method;
    expectEigenvalueColumns(modes, std::string("tonnesen_lund ") + method, seed);
    runInto(dir, std::string("jd_") + method, "jeffcott_damped/model.toml",
            "--set analysis.run=damped_critical_speeds --set damped_critical_speeds.cross_check=false" + m);
    expectEigenvalueColumns(CsvTable(dir / (std::string("jd_") + method) / "damped_critical_speeds.csv"),
                            std::string("jeffcott_damped critical speeds ") + method, seed);
    if (!seed) {
      // the well-damped third mode (zeta 0.103): the damped natural frequency Im s / 2pi lies
      // 0.5 % below |s| / 2pi (the factor sqrt(1 - zeta^2) = 0.99466), a difference a reader sees
      const double abs_s = modes.number(2, "|s| / 2pi [Hz]"), im = modes.number(2, "Im s / 2pi [Hz]");
      EXPECT_NEAR(1.0 - im / abs_s, 1.0 - std::sqrt(1.0 - std::pow(modes.number(2, "zeta [-]"), 2)), 1e-12);
      EXPECT_GT(1.0 - im / abs_s, 4e-3);
    }
  }
}

// The Jeffcott rotor on anisotropic, heavily damped bearings (kyy = 1.2 kxx, b = 15000 N*s/m)
// at rest: two modes 0.04 % apart, one along y (inclination 90 deg) and one along x (0 deg).
// The seed's nu_a lies 0.24 % and 0.35 % below the state space's |s| (1.6 and 1.7 zeta^2), more
// than the split, so the nearest frequency pairs the seed's x mode with the state space's y mode
// (and the state space's y mode with the seed's x mode). The MAC of the shapes pairs x with x
// and y with y, in both directions, without a warning.
TEST(DampedCrossCheck, PairsByModeShapeWhereTheNearestFrequencyIsTheOtherMode) {
  const fs::path dir = whirl::test::scratchDir("whirl_damped_mac");
  const std::string study =
      "--set analysis.run=damped_modes --set damped_modes.speeds_rpm=0 --set damped_modes.windows_hz=27,34"
      " --set damped_modes.modes=2 --set damped_modes.points=9 --set damped_modes.bearing.left=kyy=2.4e6,b=15000"
      " --set damped_modes.bearing.right=kyy=2.4e6,b=15000 --set damped_search.method=";
  struct Side {
    std::string key, out;
    std::vector<double> abs_s, inclination;
  };
  std::vector<Side> sides = {{"seed_newton", "", {}, {}}, {"state_space", "", {}, {}}};
  for (Side& s : sides) {
    s.out = runInto(dir, s.key, "jeffcott_damped/model.toml", study + s.key);
    EXPECT_EQ(s.out.find("warning: cross-check: "), std::string::npos) << s.out;
    s.abs_s = CsvTable(dir / s.key / "damped_modes.csv").numbers("|s| / 2pi [Hz]");
    s.inclination = diskInclinations(CsvTable(dir / s.key / "damped_modes_shapes.csv"));
    ASSERT_EQ(s.abs_s.size(), 2u) << s.key;
    ASSERT_EQ(s.inclination.size(), 2u) << s.key;
    EXPECT_LT(std::fabs(s.abs_s[1] / s.abs_s[0] - 1.0), 2e-3) << s.key << ": two close modes";
    EXPECT_GT(std::fabs(std::fabs(s.inclination[0]) - std::fabs(s.inclination[1])), 80.0) << s.key << ": one x, one y";
  }
  for (std::size_t k = 0; k < 2; ++k) {
    const Side &a = sides[k], &b = sides[1 - k];
    const CsvTable x(dir / a.key / "damped_modes_cross_check.csv");
    ASSERT_EQ(x.rows(), 2u) << a.key;
    std::size_t misled = 0;
    for (std::size_t r = 0; r < 2; ++r) {
      const double fa = x.number(r, "|s| / 2pi " + a.key), fb = x.number(r, "|s| / 2pi " + b.key);
      EXPECT_NEAR(fa, a.abs_s[r], 1e-12 * fa) << a.key << " row " << r;
      // the partner: b's mode whose orbit has the same direction as a's
      const std::size_t same = std::fabs(std::fabs(b.inclination[0]) - std::fabs(a.inclination[r])) < 10.0 ? 0 : 1;
      EXPECT_NEAR(fb, b.abs_s[same], 1e-12 * fb) << a.key << " row " << r << ": paired with the other mode";
      EXPECT_GT(x.number(r, "MAC"), 0.999) << a.key << " row " << r;
      // where the nearest frequency points
      const std::size_t nearest = std::fabs(b.abs_s[0] - fa) < std::fabs(b.abs_s[1] - fa) ? 0 : 1;
      misled += nearest != same;
    }
    EXPECT_EQ(misled, 1u) << a.key << ": the nearest frequency would pair one mode wrongly (the case is a test)";
  }
}
