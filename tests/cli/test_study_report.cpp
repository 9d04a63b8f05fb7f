// The set-up part of a `whirl run` report and listing: every printed plugin parameter carries
// its unit in the report's unit system (converted from the one it was written in), and
// `whirl plugins` prints declared defaults as the shortest text that reads back exactly.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Commands.hpp"
#include "whirl/core/NumberText.hpp"
#include "whirl/core/ParamText.hpp"
#include "whirl/rotor/Pedestal.hpp"
#include "StudySupport.hpp"
#include "TestSupport.hpp"

namespace fs = std::filesystem;
using namespace whirl;
using namespace whirl::test;

namespace {

// Exact definitions (NIST SP 811): 1 in = 0.0254 m, 1 lbf = 4.4482216152605 N. Independent of Units.
constexpr double kInch = 0.0254, kPoundForce = 4.4482216152605;

std::string sixDigits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);  // what the report prints: 6 significant digits
  return buf;
}

std::string model(const std::string& name) { return std::string(WHIRL_SOURCE_DIR) + "/models/" + name + "/model.toml"; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("whirl_report_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs `model_path` with the study `ini` (written to a scratch folder); returns the report text.
std::string report(const std::string& model_path, const std::string& ini, const std::string& units,
                   RunRecord* record = nullptr) {
  const fs::path dir = scratch("run");
  std::ofstream(dir / "study.ini") << ini;
  RunOptions o;
  o.model_path = model_path;
  o.study_path = (dir / "study.ini").string();
  o.output_dir = (dir / "out").string();
  o.output_units = units;
  std::ostringstream os;
  RunRecord r = runStudy(test::registry(), o, os);
  if (record) *record = r;
  fs::remove_all(dir);
  return os.str();
}

const char* kJeffcottStudy =
    "[analysis]\nrun = damped_modes\n[damped_search]\nmethod = seed_newton\n"
    "[damped_modes]\nspeeds_rpm = 0\nwindows_hz = 23, 35\npoints = 9\nwhirl = forward\n"
    "bearing.right = k=1e6\n";

}  // namespace

// The SI model's bearings (k = 2e6 N/m, b = 1500 N*s/m) reported in US units: the numbers the
// plugin uses, converted by the exact unit definitions, with labels. Before the fix the report
// echoed the typed text "k=2.0e6" (here "k=2000000"), unitless and in the wrong system.
TEST(StudyReport, BearingParametersInTheReportUnitsWithLabels) {
  RunRecord rec;
  const std::string text = report(model("jeffcott_damped"), kJeffcottStudy, "us", &rec);
  const double lbf_per_in = kPoundForce / kInch;  // N/m per lbf/in
  const std::string left = "bearing 'left' at station 1: linear b=" + sixDigits(1500.0 / lbf_per_in) + " lbf*s/in k=" +
                           sixDigits(2e6 / lbf_per_in) + " lbf/in\n";
  EXPECT_NE(text.find(left), std::string::npos) << text;
  EXPECT_EQ(sixDigits(2e6 / lbf_per_in), "11420.3");  // the model README's 11420 lbf/in
  // the plugin lines of the set-up and the run record: the same numbers
  EXPECT_NE(rec.plugins.at("bearing left").find("linear b=8.56522 lbf*s/in k=11420.3 lbf/in"), std::string::npos)
      << rec.plugins.at("bearing left");
  // the Level-II revision of one analysis (k = 1e6 N/m for the right bearing), also converted
  EXPECT_EQ(rec.plugins.at("bearing right (damped_modes)"), "linear b=8.56522 lbf*s/in k=" + sixDigits(1e6 / lbf_per_in) + " lbf/in");
  EXPECT_EQ(text.find("k=2000000"), std::string::npos) << text;
  EXPECT_EQ(text.find("=1e6"), std::string::npos) << text;
}

// The US sample rotor (ball bearings 800,000 lbf/in) reported in SI: 800000 * 175.126835... N/m.
TEST(StudyReport, UsModelBearingsInSi) {
  const std::string text = report(model("tonnesen_lund"), "[analysis]\nrun = static_loads\n", "si");
  const std::string k = "k=" + sixDigits(800000.0 * kPoundForce / kInch) + " N/m";
  EXPECT_EQ(k, "k=1.40101e+08 N/m");
  EXPECT_NE(text.find(k), std::string::npos) << text;
  EXPECT_EQ(text.find("k=800000"), std::string::npos) << text;
}

// Each parameter type as the plugin reads it: reals converted with their quantity's unit,
// dimensionless reals bare, integers and text as given, booleans spelled out, paths resolved
// against the directory of the file they came from.
TEST(StudyReport, EveryParameterTypeAsThePluginReadsIt) {
  ParamSchema schema;
  schema.real("k", 0.0, Quantity::Stiffness, "stiffness")
      .real("ratio", 0.5, Quantity::Dimensionless, "ratio")
      .real("mass", 0.0, Quantity::Mass, "mass")
      .integer("n", 1, "count")
      .boolean("flag", false, "flag")
      .text("mode", "slow", {"slow", "fast"}, "mode")
      .path("file", "table");
  RawParams raw;
  raw["k"] = RawParam{"1000", "t", ""};
  raw["ratio"] = RawParam{"0.25", "t", ""};
  raw["mass"] = RawParam{"10", "t", ""};  // lb (weight) in us: 10 lb = 4.5359237 kg exactly
  raw["n"] = RawParam{"12", "t", ""};
  raw["flag"] = RawParam{"yes", "t", ""};
  raw["mode"] = RawParam{"fast", "t", ""};
  raw["file"] = RawParam{"sub/../coeffs.csv", "t", "/data/model"};
  const Units us(UnitSystem::US), si(UnitSystem::SI);
  EXPECT_EQ(describeParams(schema, raw, us, si),
            " file=/data/model/coeffs.csv flag=true k=" + sixDigits(1000.0 * kPoundForce / kInch) +
                " N/m mass=4.53592 kg mode=fast n=12 ratio=0.25");
  // same system: the typed numbers back, with labels
  EXPECT_EQ(describeParams(schema, raw, us, us),
            " file=/data/model/coeffs.csv flag=true k=1000 lbf/in mass=10 lb mode=fast n=12 ratio=0.25");
  raw["k"].text = "-1";  // not what creating the plugin would accept either
  raw["k"].origin = "model.toml key k";
  ParamSchema positive;
  positive.real("k", 0.0, Quantity::Stiffness, "stiffness", 0.0);
  RawParams only_k{{"k", raw["k"]}};
  EXPECT_THROW(describeParams(positive, only_k, us, si), InputError);
}

// A bearing on a pedestal: the pedestal's numbers with units (the angular ones only when set).
TEST(StudyReport, PedestalWithUnits) {
  PedestalProperties ped;
  ped.mass = 10.0;
  ped.k = 1e7;
  ped.b = 0.0;
  const Units si(UnitSystem::SI), us(UnitSystem::US);
  EXPECT_EQ(describePedestal(ped, si), " on a pedestal: pedestal_mass=10 kg pedestal_k=1e+07 N/m pedestal_b=0 N*s/m");
  ped.k_theta = 2e5;
  EXPECT_EQ(describePedestal(ped, us),
            " on a pedestal: pedestal_mass=" + sixDigits(10.0 / 0.45359237) + " lb pedestal_k=" +
                sixDigits(1e7 * kInch / kPoundForce) + " lbf/in pedestal_b=0 lbf*s/in pedestal_inertia=0 lb*in^2" +
                " pedestal_k_theta=" + sixDigits(2e5 / (kPoundForce * kInch)) + " lbf*in/rad pedestal_b_theta=0 lbf*in*s/rad");
}

// `whirl plugins`: defaults such as the Newton search's relative_tolerance = 1e-12 were printed
// with 17 digits ("9.9999999999999998e-13"); now the shortest text that reads back exactly.
TEST(StudyReport, PluginListingDefaultsShortestRoundTrip) {
  EXPECT_EQ(whirl::shortest(1e-12), "1e-12");
  EXPECT_EQ(whirl::shortest(0.52), "0.52");
  EXPECT_EQ(whirl::shortest(2.08e11), "2.08e+11");
  for (double v : {0.1, 1.0 / 3.0, 386.08858267716535, 6.02214076e23, -2.5e-300}) {
    EXPECT_EQ(std::strtod(whirl::shortest(v).c_str(), nullptr), v) << whirl::shortest(v);  // round trip, bit for bit
  }
  std::ostringstream out, err;
  ASSERT_EQ(whirl::app::runCommandLine({"plugins"}, out, err), 0) << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("relative_tolerance   real     default 1e-12 "), std::string::npos) << text;
  EXPECT_NE(text.find("default 0.52 "), std::string::npos) << text;
  EXPECT_EQ(text.find("9999999"), std::string::npos) << text;
  EXPECT_EQ(text.find("0000000001"), std::string::npos) << text;
}
