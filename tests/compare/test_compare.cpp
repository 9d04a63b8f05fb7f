// `whirl compare` end to end (in process): the observed convergence order of the lumped
// Myklestad element and the exactness of the distributed one against the analytic
// pinned-pinned shaft; a spline search that misses two close modes, whose next mode must keep
// its identity; and the bad-input messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "Commands.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = WHIRL_SOURCE_DIR;

struct Outcome {
  int code = -1;
  std::string out, err;
};

Outcome compare(const std::vector<std::string>& args) {
  std::vector<std::string> all{"compare"};
  all.insert(all.end(), args.begin(), args.end());
  std::ostringstream out, err;
  const int code = whirl::app::runCommandLine(all, out, err);
  return {code, out.str(), err.str()};
}

std::string outputDir(const std::string& name) {
  return (fs::path(WHIRL_BINARY_DIR) / "test-output" / ("compare_" + name)).string();
}

/// compare.csv as rows of named fields (the quantity ids hold no commas).
std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (line.back() == ',') f.push_back("");
    if (header.empty()) {
      header = f;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

const std::map<std::string, std::string>& find(const std::vector<std::map<std::string, std::string>>& rows,
                                               const std::string& mode,
                                               const std::map<std::string, std::string>& settings) {
  for (const auto& r : rows) {
    if (r.at("quantity").find("; " + mode + ";") == std::string::npos) continue;
    bool all = true;
    for (const auto& [k, v] : settings) all = all && r.at(k) == v;
    if (all) return r;
  }
  throw std::runtime_error("no row for " + mode);
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
  return std::stod(row.at(column));
}

}  // namespace

// Myklestad-Prohl lumping (massless exact beam pieces, half-piece masses at their ends) is a
// trapezoidal quadrature of the distributed mass against the beam's exact flexibility, whose
// kernel has a jump in its third derivative at the load: the frequency error falls as h^4.
// Adding each half-piece's pitching inertia (spec Sec. 5.8) adds rotary inertia of order
// mu h^2 that the Euler-Bernoulli reference lacks: second order. The exact distributed element
// must agree with the analytic values to rounding.
TEST(Compare, UniformShaftOrdersAgainstAnalyticValues) {
  const std::string out = outputDir("uniform_shaft");
  const Outcome r = compare({kSource + "/models/uniform_shaft_rigid/model.toml", "--vary",
                             "element.model=myklestad_lumped,euler_distributed", "--vary",
                             "element.pitching_inertia=false,true", "--vary", "element.subdivisions=2,4,8,16", "--exact",
                             kSource + "/models/studies/lumped_vs_distributed/uniform_shaft_exact.csv", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = readCsv(out + "/compare.csv");
  const std::string order = "order in element.subdivisions [-]";
  for (const std::string mode : {"mode 1", "mode 2", "mode 3"}) {
    // between 8 and 16 pieces the asymptotic orders are reached to 0.05 (observed 4.00-4.03 and 1.99-2.00)
    const auto& lumped = find(rows, mode, {{"element.model", "myklestad_lumped"}, {"element.pitching_inertia", "false"},
                                           {"element.subdivisions", "16"}});
    EXPECT_NEAR(number(lumped, order), 4.0, 0.05) << mode;
    EXPECT_LT(number(lumped, "relative difference [-]"), 0.0) << "lumping lowers the frequencies";
    const auto& pitching = find(rows, mode, {{"element.model", "myklestad_lumped"}, {"element.pitching_inertia", "true"},
                                             {"element.subdivisions", "16"}});
    EXPECT_NEAR(number(pitching, order), 2.0, 0.05) << mode;
    const auto& exact = find(rows, mode, {{"element.model", "euler_distributed"}});
    EXPECT_EQ(exact.at("element.subdivisions"), "-") << "subdivisions is not a parameter of euler_distributed";
    // machine level: the root search converges to ~1e-13 relative (the analytic values are
    // exact to 1e-16); anything above 1e-12 would be a modelling error
    EXPECT_LT(std::fabs(number(exact, "relative difference [-]")), 1e-12) << mode;
    EXPECT_EQ(exact.at("status"), "ok");
  }
  // 4 plugin settings x 4 subdivisions for Myklestad, one run of the distributed element
  EXPECT_EQ(readCsv(out + "/combinations.csv").size(), 9u);
  EXPECT_TRUE(fs::exists(out + "/compare.md"));
  EXPECT_TRUE(fs::exists(out + "/compare.json"));
}

// On a real disk rotor (Tonnesen & Lund: stepped shaft, disks and collars) the h^2 term of the
// quadrature no longer cancels and the lumped element converges at second order, the classical
// result (observed 1.9993-2.0001 between 4 and 8 pieces per segment for modes 1-4 at rest).
TEST(Compare, DiskRotorLumpedOrderIsTwo) {
  const std::string out = outputDir("disk_rotor");
  const Outcome r = compare({kSource + "/models/tonnesen_lund/model.toml", "-c",
                             kSource + "/models/studies/lumped_vs_distributed/disk_rotor.ini", "--vary",
                             "element.model=myklestad_lumped,euler_distributed", "--vary", "element.subdivisions=4,8",
                             "--only", "speed 0 rpm; whirl forward", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = readCsv(out + "/compare.csv");
  for (const std::string mode : {"mode 1", "mode 2", "mode 3", "mode 4"}) {
    const auto& lumped = find(rows, mode, {{"element.model", "myklestad_lumped"}, {"element.subdivisions", "8"}});
    EXPECT_NEAR(number(lumped, "order in element.subdivisions [-]"), 2.0, 0.02) << mode;
    EXPECT_LT(std::fabs(number(lumped, "relative difference [-]")), 3e-5) << mode;  // observed <= 2.2e-5
  }
}

// Six linear grid points over 20-660 Hz put both close modes (67.99 and 69.59 Hz) into the first
// interval, where the function does not change sign: the spline misses both. Its next root is
// mode 3 (625.9 Hz) and must be compared with mode 3, not with mode 1.
TEST(Compare, MissedCloseModesAreMissingNotMismatched) {
  const std::string out = outputDir("close_modes");
  const Outcome r = compare({kSource + "/tests/compare/close_modes.toml", "-c", kSource + "/tests/compare/close_modes.ini",
                             "--set", "natural_frequencies.points=6", "--set", "natural_frequencies.spacing=linear", "--set",
                             "natural_frequencies.f_min_hz=20", "--set", "natural_frequencies.f_max_hz=660", "--vary",
                             "search.method=spline,newton", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = readCsv(out + "/compare.csv");
  for (const std::string mode : {"mode 1", "mode 2"}) {
    EXPECT_EQ(find(rows, mode, {{"search.method", "spline"}}).at("status"), "missing") << mode;
    EXPECT_EQ(find(rows, mode, {{"search.method", "newton"}}).at("status"), "reference") << mode;
  }
  const auto& third = find(rows, "mode 3", {{"search.method", "spline"}});
  EXPECT_EQ(third.at("status"), "ok");
  EXPECT_NEAR(number(third, "reference"), 625.8835528, 1e-6);
  // the coarse spline root is within a few per cent of its own mode (observed +1.5 %)
  EXPECT_LT(std::fabs(number(third, "relative difference [-]")), 0.05);
  for (const auto& row : rows) EXPECT_NE(row.at("status"), "extra") << row.at("quantity");
}

TEST(Compare, VaryKeyNoPluginDeclaresListsTheValidKeys) {
  const Outcome r = compare({kSource + "/models/uniform_shaft_rigid/model.toml", "--vary", "element.subdivision=2,4", "-o",
                             outputDir("bad_key")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--vary element.subdivision: no selected element plugin declares 'subdivision'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("euler_distributed: element.model, element.rotary_correction, element.max_piece_phase"),
            std::string::npos)
      << r.err;
}

TEST(Compare, VaryValueOutsideItsRangeNamesTheRange) {
  const Outcome r = compare({kSource + "/models/uniform_shaft_rigid/model.toml", "--vary", "element.model=myklestad_lumped",
                             "--vary", "element.subdivisions=0,4", "-o", outputDir("bad_value")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("element.subdivisions=0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out of range; valid: [1, 1000000]"), std::string::npos) << r.err;
}

TEST(Compare, UnknownPluginAndUnknownAnalysisKey) {
  const std::string model = kSource + "/models/uniform_shaft_rigid/model.toml";
  Outcome r = compare({model, "--vary", "search.method=spline,bisection", "-o", outputDir("bad_plugin")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown search plugin 'bisection'; valid: newton, spline"), std::string::npos) << r.err;
  r = compare({model, "--vary", "natural_frequencies.pointz=10,20", "-o", outputDir("bad_study_key")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown study key 'natural_frequencies.pointz'; keys of this section:"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("natural_frequencies.points"), std::string::npos) << r.err;
  r = compare({model, "--vary", "critical_speeds.points=10,20", "-o", outputDir("bad_section")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("sections read: analysis, element, natural_frequencies, search"), std::string::npos) << r.err;
  r = compare({model, "--vary", "natural_frequencies.points", "-o", outputDir("bad_syntax")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("expected section.key=value1,value2"), std::string::npos) << r.err;
  r = compare({model, "--vary", "natural_frequencies.points=20,40", "--reference", "natural_frequencies.points=30", "-o",
               outputDir("bad_reference")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no combination has these settings"), std::string::npos) << r.err;
}

TEST(Compare, MalformedExactValuesFileNamesTheLine) {
  const std::string dir = outputDir("bad_exact");
  fs::create_directories(dir);
  {
    std::ofstream f(dir + "/exact.csv");
    f << "# comment\nquantity,value\nnatural_frequencies; speed 0 rpm; whirl forward; mode 1; frequency [Hz],99.3x\n";
  }
  const Outcome r = compare({kSource + "/models/uniform_shaft_rigid/model.toml", "--vary", "search.method=spline,newton",
                             "--exact", dir + "/exact.csv", "-o", dir});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("exact.csv:3: value '99.3x' of 'natural_frequencies; speed 0 rpm; whirl forward; mode 1; "
                       "frequency [Hz]' is not a finite number"),
            std::string::npos)
      << r.err;
}

// issue 15 item 17: compare on resonances gave an empty table with no note. Resonances are now
// followed (a resonance frequency per speed, whirl and mode); a listing is named as not
// compared; a run of nothing compare can follow is an error naming what it can follow.
TEST(Compare, ResonancesAreComparedAndListingsAreNamedAsNotCompared) {
  const std::string model = kSource + "/models/tonnesen_lund/soft_mounted.toml";
  const std::string study = kSource + "/models/tonnesen_lund/study4_async_resonances.ini";
  const std::string dir = outputDir("resonances");
  Outcome r = compare({model, "-c", study, "--set", "analysis.run=resonances@half_speed, resonances@near_sync, holzer_listing", "--vary",
                       "resonances.points=8,16", "-o", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = readCsv(dir + "/compare.csv");
  ASSERT_EQ(rows.size(), 8u) << "two instances, forward and backward resonance, two combinations";
  for (const auto& row : rows) {
    const std::string& id = row.at("quantity");
    const bool half = id.rfind("resonances@half_speed; speed 8000 rpm; whirl ", 0) == 0;
    EXPECT_TRUE(half || id.rfind("resonances@near_sync; speed 8000 rpm; whirl ", 0) == 0) << id;
    const double f = number(row, "value");  // study4: 67.7 and 68.6 Hz near half speed, 95.2 and 100.3 Hz near 1x
    EXPECT_GT(f, half ? 67.0 : 95.0) << id;
    EXPECT_LT(f, half ? 69.0 : 101.0) << id;
    EXPECT_LT(std::fabs(number(row, "relative difference [-]")), 1e-9) << "newton: the grid only brackets";
  }
  EXPECT_NE(r.out.find("- note: not compared (their tables hold no quantity compare follows: listings, response "
                       "curves): holzer_listing; compare follows "),
            std::string::npos)
      << r.out;
  r = compare({model, "-c", study, "--set", "analysis.run=holzer_listing", "--vary", "search.method=newton,spline", "-o",
               outputDir("listing_only")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("none of the analyses of this run (holzer_listing) has a quantity compare follows; it compares "
                       "asynchronous_response, campbell, critical_speeds"),
            std::string::npos)
      << r.err;
}
