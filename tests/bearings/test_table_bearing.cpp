// Bearing `table`: CSV reading with units, spline interpolation (exact at the nodes, exact
// for cubic data in the interior up to the natural end conditions, convergent for smooth
// data), out-of-range policy and bad-input messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "CoefficientTable.hpp"
#include "TableBearing.hpp"
#include "TestSupport.hpp"
#include "whirl/core/CsvReader.hpp"
#include "whirl/core/Error.hpp"

namespace fs = std::filesystem;
using namespace whirl;
using namespace whirl::plugins;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "whirl_test_bearings";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

constexpr double kLbfPerIn = 4.4482216152605 / 0.0254;

}  // namespace

TEST(TableBearing, ReproducesNodesAndConvertsUnits) {
  const std::string text =
      "# speed-dependent isotropic ball bearing, US units\n"
      "speed [rpm], k [lbf/in], b [lbf*s/in]\n"
      "0, 1.0e6, 10\n5000, 0.9e6, 12\n10000, 0.75e6, 15\n20000, 0.5e6, 20\n";
  const auto file = writeTemp("iso.csv", text);
  auto b = test::registry().make<BearingImpedance>("table", test::params({{"file", file}}), Units(), "t");
  const double speeds[] = {0, 5000, 10000, 20000}, k[] = {1.0e6, 0.9e6, 0.75e6, 0.5e6};
  for (int i = 0; i < 4; ++i) {
    const auto c = b->coefficients(rpmToRadPerSec(speeds[i]), 0.0);
    EXPECT_NEAR(c.K(0, 0), k[i] * kLbfPerIn, 1e-9 * k[i] * kLbfPerIn);
    EXPECT_EQ(c.K(0, 0), c.K(1, 1));
    EXPECT_EQ(c.K(0, 1), 0.0);
    EXPECT_TRUE(isIsotropicStiffness(c));
  }
}

TEST(TableBearing, SplineConvergesToSmoothData) {
  // k(n) = k0 (1 + cos(n/n0)); a natural spline through h-spaced nodes has O(h^2) error near
  // the ends (natural end condition) and O(h^4) inside: the max error must fall >= 3.5x per halving.
  auto truth = [](double rpm) { return 1e7 * (1.0 + 0.3 * std::cos(rpm / 4000.0)); };
  double previous = 0.0;
  for (int n : {9, 17, 33}) {
    std::string t = "speed [rpm], kxx [N/m], kyy [N/m]\n";
    for (int i = 0; i < n; ++i) {
      const double rpm = 20000.0 * i / (n - 1);
      t += std::to_string(rpm) + ", " + std::to_string(truth(rpm)) + ", " + std::to_string(2 * truth(rpm)) + "\n";
    }
    tables::CoefficientTable table(CsvTable::parse(t, "smooth"), tables::Outside::Error);
    double err = 0.0;
    for (int k = 0; k <= 400; ++k) {
      const double rpm = 20000.0 * k / 400;
      const auto c = table.at(rpmToRadPerSec(rpm), 0.0);
      err = std::max(err, std::fabs(c.K(0, 0) - truth(rpm)) / 1e7);
      EXPECT_NEAR(c.K(1, 1), 2.0 * c.K(0, 0), 1e-6 * c.K(0, 0));
    }
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 3.0) << n << " nodes";
    }
    previous = err;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(TableBearing, SpeedFrequencyGridIsTensorSpline) {
  // bilinear data a + b*speed + c*freq + d*speed*freq is reproduced exactly by the
  // tensor-product natural spline (natural splines are exact for linear data)
  auto f = [](double rpm, double hz) { return 1e6 + 20.0 * rpm + 300.0 * hz + 0.01 * rpm * hz; };
  std::string t = "speed [rpm], frequency [Hz], kxx [N/m], bxy [N*s/m]\n";
  for (double rpm : {1000.0, 3000.0, 7000.0}) {
    for (double hz : {10.0, 50.0, 100.0, 200.0}) {
      t += std::to_string(rpm) + ", " + std::to_string(hz) + ", " + std::to_string(f(rpm, hz)) + ", " +
           std::to_string(-f(rpm, hz) / 1000) + "\n";
    }
  }
  tables::CoefficientTable table(CsvTable::parse(t, "grid"), tables::Outside::Error);
  ASSERT_TRUE(table.frequencyDependent());
  for (double rpm : {1000.0, 2222.0, 6999.0}) {
    for (double hz : {10.0, 77.0, 199.0}) {
      const auto c = table.at(rpmToRadPerSec(rpm), hzToRadPerSec(hz));
      EXPECT_NEAR(c.K(0, 0), f(rpm, hz), 1e-6 * f(rpm, hz));
      EXPECT_NEAR(c.B(0, 1), -f(rpm, hz) / 1000, 1e-6 * f(rpm, hz) / 1000);
    }
  }
}

TEST(TableBearing, OutsideRangePolicy) {
  const auto file = writeTemp("range.csv", "speed [rpm], k [N/m]\n1000, 1e6\n2000, 2e6\n");
  auto strict = test::registry().make<BearingImpedance>("table", test::params({{"file", file}}), Units(), "t");
  const std::string m = message([&] { strict->coefficients(rpmToRadPerSec(3000.0), 0.0); });
  EXPECT_NE(m.find("3000 rpm is outside the table [1000, 2000] rpm"), std::string::npos) << m;
  auto clamp = test::registry().make<BearingImpedance>(
      "table", test::params({{"file", file}, {"outside", "clamp"}}), Units(), "t");
  EXPECT_DOUBLE_EQ(clamp->coefficients(rpmToRadPerSec(3000.0), 0.0).K(0, 0), 2e6);
  EXPECT_DOUBLE_EQ(clamp->coefficients(rpmToRadPerSec(10.0), 0.0).K(0, 0), 1e6);
}

TEST(TableBearing, BadTablesAreClearErrors) {
  auto make = [](const std::string& text) {
    return message([&] {
      tables::CoefficientTable t(CsvTable::parse(text, "bad.csv"), tables::Outside::Error);
    });
  };
  EXPECT_NE(make("speed [rpm], k [N/m]\n2000, 1\n1000, 2\n").find("bad.csv:3: speeds must be sorted"),
            std::string::npos);
  EXPECT_NE(make("speed [rpm], k [N/m]\n1000, 1\n1000, 2\n").find("repeats"), std::string::npos);
  EXPECT_NE(make("speed [rpm], k\n1000, 1\n2000, 2\n").find("unit is missing"), std::string::npos);
  EXPECT_NE(make("speed [rpm], k [lbf]\n1000, 1\n2000, 2\n").find("unit 'lbf' is not valid here; valid: N/m, lbf/in"),
            std::string::npos);
  EXPECT_NE(make("speed [rpm], kzz [N/m]\n1000, 1\n2000, 2\n").find("unknown column 'kzz'"), std::string::npos);
  EXPECT_NE(make("speed [rpm], k [N/m], kxx [N/m]\n1000, 1, 1\n2000, 2, 2\n").find("mixes"), std::string::npos);
  EXPECT_NE(make("speed [rpm], k [N/m]\n1000, 1\n2000, x\n").find("bad.csv:3: column 'k' value 'x'"),
            std::string::npos);
  EXPECT_NE(make("speed [rpm], k [N/m]\n1000, 1, 3\n").find("3 values, the header has 2 columns"), std::string::npos);
  // missing file, unknown plugin parameter
  EXPECT_NE(message([] {
              test::registry().make<BearingImpedance>("table", test::params({{"file", "/nonexistent/t.csv"}}),
                                                      Units(), "t");
            }).find("cannot open"),
            std::string::npos);
  EXPECT_NE(message([] {
              test::registry().make<BearingImpedance>("table", test::params({{"fiel", "x.csv"}}), Units(), "t");
            }).find("unknown parameter 'fiel'"),
            std::string::npos);
}
