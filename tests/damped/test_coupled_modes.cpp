// Issue 16 item 5: undamped natural frequencies and critical speeds on anisotropic bearings,
// from the coupled forward/backward problem (LateralSystem::assembleCoupled), against
// - the two plane problems of the same rotor at rest (aligned or rotated principal axes: the
//   coupled modes are those of the two isotropic rotors on the principal stiffnesses),
// - the exact state space with zero damping and the Level II coupled resonances (a disk with
//   polar inertia at speed: gyroscopic and anisotropic at once), and
// - the closed form of the Jeffcott rotor's bounce modes on the 1x order line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "CliSupport.hpp"
#include "whirl/core/NumberText.hpp"

namespace fs = std::filesystem;
using whirl::test::CsvTable;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// A uniform steel shaft with distributed mass (10 segments, 40 in, 2 in) on two linear bearings
/// whose lineal stiffness block is `bearing` (TOML lines), in US units.
std::string shaftModel(const std::string& bearing) {
  return "[model]\nname = \"anisotropic shaft\"\nunits = \"us\"\n"
         "[[material]]\nname = \"steel\"\ndensity = 0.283\nelastic_modulus = 30.0e6\nshear_modulus = 11.5e6\n"
         "[[segment]]\nlength = 4.0\nouter_diameter = 2.0\ncount = 10\n"
         "[[bearing]]\nname = \"left\"\nstation = 1\nmodel = \"linear\"\n" + bearing +
         "\n[[bearing]]\nname = \"right\"\nstation = 11\nmodel = \"linear\"\n" + bearing + "\n";
}

/// The Jeffcott rotor of models/jeffcott_damped (massless shaft, 20 kg disk with polar inertia
/// at midspan, action stations at the bearings and the disk) on undamped bearings
/// k = 2e6 N/m, kyy = 2.4e6 N/m.
std::string jeffcottModel() {
  std::ifstream in(std::string(WHIRL_SOURCE_DIR) + "/models/jeffcott_damped/model.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = text.find("b = 1500.0"); at != std::string::npos; at = text.find("b = 1500.0"))
    text.replace(at, 10, "b = 0.0\nkyy = 2.4e6");
  return text;
}

struct CoupledRun {
  int code;
  std::string out, err;
  fs::path dir;
};

CoupledRun run(const fs::path& scratch, const std::string& name, const std::string& model, const std::string& args) {
  const fs::path file = scratch / (name + ".toml");
  std::ofstream(file) << model;
  const fs::path out = scratch / name, study = scratch / "empty_study.ini";
  std::ofstream(study) << "# every setting from --set\n";
  const auto r = whirl::test::runWhirl("run " + file.string() + " -c " + study.string() + " " + args + " -o " + out.string(),
                                       scratch);
  return {r.code, r.out, r.err, out};
}

std::vector<double> column(const CsvTable& t, const std::string& name, const std::string& where = "",
                           const std::string& equals = "") {
  std::vector<double> out;
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (where.empty() || t.text(r, where) == equals) out.push_back(t.number(r, name));
  return out;
}

const std::string kShaftStudy =
    "--set analysis.run=natural_frequencies --set natural_frequencies.speeds_rpm=0 "
    "--set natural_frequencies.f_min_hz=10 --set natural_frequencies.f_max_hz=2000 --set natural_frequencies.points=30";

/// The natural frequencies of the shaft on isotropic bearings k (one plane: forward whirl at rest).
std::vector<double> planeFrequencies(const fs::path& scratch, const std::string& name, double k, const std::string& extra) {
  const CoupledRun r = run(scratch, name, shaftModel("k = " + whirl::roundTrip(k) + "\n" + extra),
                           kShaftStudy + " --set natural_frequencies.whirl=forward");
  EXPECT_EQ(r.code, 0) << r.err;
  return column(CsvTable(r.dir / "natural_frequencies.csv"), "frequency [Hz]");
}

/// The coupled run at rest against the union of the two plane problems on k1 and k2, and each
/// mode's orbit a straight line along the principal axis of its plane (inclination `angle1` for
/// the k1 modes, `angle1` + 90 deg for the k2 ones).
/// `extra`: more bearing keys for all three runs (a pedestal).
void expectUnionOfPlanes(const std::string& name, const std::string& bearing, double k1, double k2, double angle1,
                         const std::string& extra = "") {
  const fs::path scratch = whirl::test::scratchDir("whirl_coupled_" + name);
  const std::vector<double> p1 = planeFrequencies(scratch, "plane1", k1, extra),
                            p2 = planeFrequencies(scratch, "plane2", k2, extra);
  ASSERT_GE(p1.size(), 4u);
  ASSERT_EQ(p1.size(), p2.size());
  const CoupledRun r = run(scratch, "coupled", shaftModel(bearing + "\n" + extra), kShaftStudy);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("anisotropic bearings couple forward and backward whirl (at 0 rpm)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  const CsvTable t(r.dir / "natural_frequencies.csv");
  ASSERT_EQ(t.rows(), p1.size() + p2.size()) << r.out;
  const CsvTable orbits(r.dir / "coupled_mode_orbits.csv");
  for (std::size_t i = 0, a = 0, b = 0; i < t.rows(); ++i) {
    const double f = t.number(i, "frequency [Hz]");
    const bool first = b == p2.size() || (a < p1.size() && p1[a] < p2[b]);
    const double expected = first ? p1[a++] : p2[b++];
    EXPECT_NEAR(f, expected, 1e-10 * expected) << name << " mode " << i + 1;
    EXPECT_EQ(t.text(i, "whirl"), "planar") << name << " mode " << i + 1;
    EXPECT_EQ(t.number(i, "mode"), double(i + 1)) << name;
    // the orbit of the largest station deflection: a line along the mode's principal axis
    double big = -1.0, inclination = 0.0, minor = 0.0, phase = 0.0;
    for (std::size_t o = 0; o < orbits.rows(); ++o) {
      if (orbits.number(o, "mode") != double(i + 1) || orbits.text(o, "dof") != "deflection") continue;
      if (orbits.number(o, "major [-]") > big) {
        big = orbits.number(o, "major [-]");
        inclination = orbits.number(o, "inclination [deg]");
        minor = orbits.number(o, "minor [-]");
        phase = orbits.number(o, "phase [deg]");
      }
    }
    EXPECT_NEAR(big, 1.0, 1e-12) << name << " mode " << i + 1 << ": normalised";
    EXPECT_NEAR(minor, 0.0, 1e-6) << name << " mode " << i + 1 << ": a straight line";
    double want = first ? angle1 : angle1 + 90.0;
    if (want > 90.0) want -= 180.0;
    double d = std::fmod(std::fabs(inclination - want), 180.0);
    d = std::min(d, 180.0 - d);
    EXPECT_LT(d, 1e-6) << name << " mode " << i + 1 << ": inclination " << inclination << " deg, expected " << want;
    // t = 0 at the end of the major axis: the centre lies along it
    double dp = std::fmod(std::fabs(phase - inclination), 180.0);
    dp = std::min(dp, 180.0 - dp);
    EXPECT_LT(dp, 1e-6) << name << " mode " << i + 1 << ": phase " << phase << " deg, inclination " << inclination;
  }
}

}  // namespace

// Aligned principal axes: kxx = 1e5, kyy = 3e5 lbf/in. At rest the x and y planes are two
// independent rotors on isotropic 1e5 and 3e5 lbf/in bearings.
TEST(CoupledModes, AlignedAnisotropicBearingsAtRestGiveTheModesOfBothPlanes) {
  expectUnionOfPlanes("aligned", "kxx = 1.0e5\nkyy = 3.0e5", 1.0e5, 3.0e5, 0.0);
}

// Principal axes rotated by 30 deg: K = R diag(1e5, 3e5) R^T, so Kxy = Kyx != 0 (the whirl
// components are coupled through a complex term). The modes are those of the two principal planes,
// the orbits lines at 30 deg and 120 deg (-60 deg).
TEST(CoupledModes, RotatedPrincipalAxesGiveTheModesOfThePrincipalPlanes) {
  const double c = std::cos(kPi / 6.0), s = std::sin(kPi / 6.0), k1 = 1.0e5, k2 = 3.0e5;
  const double kxx = k1 * c * c + k2 * s * s, kyy = k1 * s * s + k2 * c * c, kxy = (k1 - k2) * c * s;
  using whirl::roundTrip;
  expectUnionOfPlanes("rotated",
                      "kxx = " + roundTrip(kxx) + "\nkyy = " + roundTrip(kyy) + "\nkxy = " + roundTrip(kxy) + "\nkyx = " + roundTrip(kxy),
                      k1, k2, 30.0);
}

// The same on massive undamped pedestals (100 lb, 2e5 lbf/in, isotropic): the pedestals are degrees
// of freedom of the coupled system (their clamped blocks' determinants and inertia), so no
// pedestal pole is taken for a mode and none is missed.
TEST(CoupledModes, AnisotropicBearingsOnPedestalsGiveTheModesOfBothPlanes) {
  expectUnionOfPlanes("pedestal", "kxx = 1.0e5\nkyy = 3.0e5", 1.0e5, 3.0e5, 0.0,
                      "pedestal_mass = 100.0\npedestal_k = 2.0e5");
}

// The Jeffcott rotor on anisotropic undamped bearings at 0 and 3000 rpm: the disk's polar inertia
// couples its tilt to the spin (forward and backward tilt modes split) while the anisotropy couples
// the whirl senses. Three independent methods: the coupled transfer-matrix system, the exact
// finite-element state space with zero damping (the shaft is massless, so its cubic elements are
// exact) and Level II's coupled resonances at the action stations.
TEST(CoupledModes, GyroscopicAnisotropicRotorAgreesWithTheStateSpaceAndLevelTwo) {
  const fs::path scratch = whirl::test::scratchDir("whirl_coupled_jeffcott");
  const std::string window = "speeds_rpm=0,3000";
  const CoupledRun nf = run(scratch, "nf", jeffcottModel(),
                     "--set analysis.run=natural_frequencies --set natural_frequencies." + window +
                         " --set natural_frequencies.f_min_hz=5 --set natural_frequencies.f_max_hz=300");
  ASSERT_EQ(nf.code, 0) << nf.err;
  const CoupledRun ss = run(scratch, "ss", jeffcottModel(),
                     "--set analysis.run=damped_modes --set damped_modes." + window +
                         " --set damped_modes.windows_hz=5,300 --set damped_modes.modes=4 --set damped_modes.cross_check=false"
                         " --set damped_search.method=state_space");
  ASSERT_EQ(ss.code, 0) << ss.err;
  const CoupledRun l2 = run(scratch, "l2", jeffcottModel(),
                     "--set analysis.run=resonances --set resonances." + window +
                         " --set resonances.f_min_hz=5 --set resonances.f_max_hz=300");
  ASSERT_EQ(l2.code, 0) << l2.err;
  const CsvTable a(nf.dir / "natural_frequencies.csv"), b(ss.dir / "damped_modes.csv"), c(l2.dir / "resonances.csv");
  for (const char* speed : {"0", "3000"}) {
    const std::vector<double> fa = column(a, "frequency [Hz]", "speed [rpm]", speed);
    const std::vector<double> fb = column(b, "Im s / 2pi [Hz]", "speed [rpm]", speed);
    const std::vector<double> fc = column(c, "frequency [Hz]", "speed [rpm]", speed);
    ASSERT_EQ(fa.size(), 4u) << speed << " rpm\n" << nf.out;
    ASSERT_EQ(fb.size(), 4u) << speed << " rpm\n" << ss.out;
    ASSERT_EQ(fc.size(), 4u) << speed << " rpm\n" << l2.out;
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(fa[k], fb[k], 1e-9 * fb[k]) << speed << " rpm mode " << k + 1 << ": against the state space";
      EXPECT_NEAR(fa[k], fc[k], 1e-9 * fc[k]) << speed << " rpm mode " << k + 1 << ": against Level II";
    }
  }
  // the whirl label is the orbit direction, as the state space's orbit column says
  ASSERT_EQ(a.rows(), b.rows());
  for (std::size_t r = 0; r < a.rows(); ++r)
    EXPECT_EQ(a.text(r, "whirl"), b.text(r, "orbit")) << "row " << r + 2;
  // bounce: x and y planes on 2e6 and 2.4e6 N/m (closed form, unaffected by the spin); tilt at
  // 3000 rpm: one backward and one forward mode around the 0-rpm pair
  const double EI = 2.1e11 * kPi * std::pow(0.03, 4) / 64.0, ks = 48.0 * EI / std::pow(0.8, 3);
  auto bounce = [&](double k) { return std::sqrt(ks * 2.0 * k / (ks + 2.0 * k) / 20.0) / (2.0 * kPi); };
  const std::vector<double> f3000 = column(a, "frequency [Hz]", "speed [rpm]", "3000");
  EXPECT_NEAR(f3000[0], bounce(2.0e6), 1e-10 * f3000[0]);
  EXPECT_NEAR(f3000[1], bounce(2.4e6), 1e-10 * f3000[1]);
  EXPECT_EQ(a.text(6, "whirl"), "backward");
  EXPECT_EQ(a.text(7, "whirl"), "forward");
  EXPECT_NE(nf.out.find("coupled modes not whirling forward: "), std::string::npos) << nf.out;
}

// Critical speeds on the 1x line of the same rotor: the two bounce modes (closed form; the
// midspan disk does not tilt in them) are synchronous critical speeds whatever the sign of the
// order, because the coupled problem holds both whirl senses.
TEST(CoupledModes, CriticalSpeedsOnAnisotropicBearingsIncludeBothPlanesForEitherOrder) {
  const fs::path scratch = whirl::test::scratchDir("whirl_coupled_critical");
  const double EI = 2.1e11 * kPi * std::pow(0.03, 4) / 64.0, ks = 48.0 * EI / std::pow(0.8, 3);
  auto bounce_rpm = [&](double k) { return 60.0 * std::sqrt(ks * 2.0 * k / (ks + 2.0 * k) / 20.0) / (2.0 * kPi); };
  std::vector<std::vector<double>> speeds;
  for (const char* order : {"1", "-1"}) {
    const CoupledRun r = run(scratch, std::string("order") + (order[0] == '-' ? "m" : "p"), jeffcottModel(),
                      std::string("--set analysis.run=critical_speeds --set critical_speeds.rpm_min=600") +
                          " --set critical_speeds.rpm_max=6000 --set critical_speeds.order=" + order);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("coupled forward and backward whirl"), std::string::npos) << r.out;
    speeds.push_back(column(CsvTable(r.dir / "critical_speeds.csv"), "speed [rpm]"));
    ASSERT_EQ(speeds.back().size(), 2u) << r.out;
    EXPECT_NEAR(speeds.back()[0], bounce_rpm(2.0e6), 1e-9 * speeds.back()[0]);
    EXPECT_NEAR(speeds.back()[1], bounce_rpm(2.4e6), 1e-9 * speeds.back()[1]);
    EXPECT_TRUE(fs::exists(r.dir / "coupled_critical_orbits.csv"));
  }
}
