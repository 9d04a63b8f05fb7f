// Torsional input and the `whirl run` torsion analyses: the [[torsional_spring]] table, the
// bundled two-disk model against its closed form, and bad study input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "CliSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

namespace fs = std::filesystem;
using namespace whirl;

namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kBase = R"([model]
units = "us"
[[material]]
density = 0.283
elastic_modulus = 30e6
shear_modulus = 11.5e6
[[segment]]
length = 10.0
outer_diameter = 2.0
count = 2
)";

std::string readError(const std::string& extra) {
  try {
    readModelText(std::string(kBase) + extra, "t.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

fs::path scratch() { return whirl::test::scratchDir("whirl_torsion_test"); }

using test::CliRun;

CliRun runWhirl(const std::string& args) { return test::runWhirl(args, scratch()); }

const auto csv = test::csvRows;

const std::string kModel = std::string(WHIRL_SOURCE_DIR) + "/models/torsion_two_disk/model.toml";

/// The bundled model's closed form (README.md), US units: k = G pi d^4 / (32 L),
/// I = polar weight-inertia / g.
struct TwoDisk {
  double g = 9.80665 / 0.0254;
  double k = 11.5e6 * kPi * 16.0 / (32.0 * 20.0);
  double I1 = 2000.0 / g, I2 = 1000.0 / g;
  double omega() const { return std::sqrt(k * (I1 + I2) / (I1 * I2)); }
};

}  // namespace

TEST(TorsionalSpringInput, ReadsAndConvertsToSI) {
  const RotorModel m = readModelText(std::string(kBase) + "[[torsional_spring]]\nstation = 3\nk = 2.5e5\n", "t.toml");
  ASSERT_EQ(m.torsional_springs.size(), 1u);
  EXPECT_EQ(m.torsional_springs[0].station, 2);
  EXPECT_NEAR(m.torsional_springs[0].k, 2.5e5 * 4.4482216152605 * 0.0254, 1e-9);
}

TEST(TorsionalSpringInput, ErrorsNameFileLineAndKey) {
  std::string e = readError("[[torsional_spring]]\nstation = 2\nk = -5.0\n");
  EXPECT_NE(e.find("t.toml:13"), std::string::npos) << e;
  EXPECT_NE(e.find("'torsional_spring[1].k' = -5 must be positive"), std::string::npos) << e;
  e = readError("[[torsional_spring]]\nstation = 4\nk = 5.0\n");
  EXPECT_NE(e.find("t.toml:12"), std::string::npos) << e;
  EXPECT_NE(e.find("'torsional_spring[1].station' = 4 is out of range; valid: 1..3"), std::string::npos) << e;
  e = readError("[[torsional_spring]]\nstation = 1\nk = 5.0\nstiffness = 3\n");
  EXPECT_NE(e.find("t.toml:14: unknown key 'torsional_spring[1].stiffness'; valid: station, k"), std::string::npos) << e;
  e = readError("[[torsional_spring]]\nstation = 1\n");
  EXPECT_NE(e.find("missing key 'torsional_spring[1].k'"), std::string::npos) << e;
  e = readError("[torsional_spring]\nstation = 1\nk = 1.0\n");
  EXPECT_NE(e.find("must be an array of tables ([[torsional_spring]])"), std::string::npos) << e;
}

// The bundled model through `whirl run`: natural frequency, Holzer listing (hand Holzer
// table and its one sign change), mobility (2x2 inverse by hand), both elements.
TEST(TorsionCli, BundledTwoDiskModelAgainstClosedForm) {
  const TwoDisk ref;
  for (const std::string el : {"euler_distributed", "myklestad_lumped"}) {
    const fs::path out = scratch() / ("two_disk_" + el);
    const CliRun r = runWhirl("run " + kModel + " --set element.model=" + el + " -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("1 sign change(s)"), std::string::npos) << r.out;
    const auto f = csv(out / "torsional_frequencies.csv");
    ASSERT_EQ(f.size(), 2u) << el;
    EXPECT_EQ(f[0][1], "frequency [Hz]");
    EXPECT_NEAR(std::stod(f[1][1]) / (ref.omega() / (2 * kPi)), 1.0, 1e-10) << el;

    const auto h = csv(out / "holzer_listing.csv");
    ASSERT_EQ(h.size(), 21u);
    EXPECT_EQ(h[0][1], "end torque [lbf*in/rad]");
    int changes = 0;
    for (std::size_t i = 1; i < h.size(); ++i) {
      const double w = 2 * kPi * std::stod(h[i][0]), w2 = w * w;
      const double T1 = -w2 * ref.I1, phi2 = 1.0 + T1 / ref.k, H = T1 - w2 * ref.I2 * phi2;
      EXPECT_NEAR(std::stod(h[i][1]) / H, 1.0, 1e-10) << h[i][0];
      if (h[i][2] == "*") {
        ++changes;
        EXPECT_LT(2 * kPi * std::stod(h[i - 1][0]), ref.omega());
        EXPECT_GT(w, ref.omega());
      }
    }
    EXPECT_EQ(changes, 1);

    const auto a = csv(out / "torsional_mobility.csv");
    ASSERT_EQ(a.size(), 1u + 4u * 4u);
    EXPECT_EQ(a[0][3], "twist / torque [rad/(lbf*in)]");
    for (std::size_t i = 1; i < a.size(); ++i) {
      const double w2 = std::pow(2 * kPi * std::stod(a[i][0]), 2);
      const double p = ref.k - w2 * ref.I1, q = -ref.k, s = ref.k - w2 * ref.I2, det = p * s - q * q;
      const int load = std::stoi(a[i][1]), st = std::stoi(a[i][2]);
      const double expect = load != st ? -q / det : (load == 1 ? s / det : p / det);
      EXPECT_NEAR(std::stod(a[i][3]) / expect, 1.0, 1e-10) << load << " " << st;
    }
    EXPECT_TRUE(fs::exists(out / "torsional_response.csv"));
    // mode shape: the disks twist in the ratio -I2 : I1, linearly along the massless shaft
    const auto shape = csv(out / "torsional_mode_shapes.csv");
    ASSERT_EQ(shape.size(), 4u);
    const double ratio = -ref.I2 / ref.I1;
    const std::vector<double> expect_shape = {ratio, 0.5 * (ratio + 1.0), 1.0};
    for (std::size_t st = 0; st < 3; ++st) EXPECT_NEAR(std::stod(shape[st + 1][4]), expect_shape[st], 1e-12) << st;
  }
}

TEST(TorsionCli, BadStudyInputGivesOneClearError) {
  const fs::path out = scratch() / "bad";
  CliRun r = runWhirl("run " + kModel + " --set torsional_response.load_stations=2 -o " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("a unit torque at station 2, which has no torsional capability"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("valid: 1, 3"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = runWhirl("run " + kModel + " --set torsional_frequencies.f_max_hz=5 -o " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("[torsional_frequencies]: empty window"), std::string::npos) << r.err;
  r = runWhirl("run " + kModel + " --set holzer_listing.points=1 -o " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--set holzer_listing.points=1: parameter 'points' = '1' is out of range"), std::string::npos) << r.err;
  r = runWhirl("run " + kModel + " --set torsional_response.fmax_hz=3 -o " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown study key 'torsional_response.fmax_hz'"), std::string::npos) << r.err;
}
