// The `whirl` program end to end: bundled models against their references, and broken
// input files, each of which must give one clear error line and a non-zero exit code.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "CliSupport.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

using Result = whirl::test::CliRun;

fs::path scratch() { return whirl::test::scratchDir("whirl_cli_test"); }

Result runCli(const std::string& args) { return whirl::test::runWhirl(args, scratch()); }

std::string model(const std::string& name) { return std::string(WHIRL_SOURCE_DIR) + "/models/" + name + "/model.toml"; }

const auto csv = whirl::test::csvRows;

/// Column `col` (by header prefix) of rows whose `filter` column equals `value`.
std::vector<double> column(const fs::path& p, const std::string& col, const std::string& filter = "",
                           const std::string& value = "") {
  const auto rows = csv(p);
  EXPECT_FALSE(rows.empty()) << p;
  if (rows.empty()) return {};
  int ci = -1, fi = -1;
  for (int i = 0; i < int(rows[0].size()); ++i) {
    if (ci < 0 && rows[0][std::size_t(i)].rfind(col, 0) == 0) ci = i;
    if (!filter.empty() && fi < 0 && rows[0][std::size_t(i)].rfind(filter, 0) == 0) fi = i;
  }
  EXPECT_GE(ci, 0) << col;
  std::vector<double> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (fi >= 0 && rows[r][std::size_t(fi)] != value) continue;
    out.push_back(std::stod(rows[r][std::size_t(ci)]));
  }
  return out;
}

void expectClose(const std::vector<double>& got, const std::vector<double>& ref, double rtol) {
  ASSERT_EQ(got.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(got[i] / ref[i], 1.0, rtol) << "entry " << i;
}

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

const char* kGoodModel = R"([model]
name = "test"
units = "us"

[[material]]
density = 0.283
elastic_modulus = 30e6
shear_modulus = 11.5e6

[[segment]]
length = 10.0
outer_diameter = 2.0
count = 3

[[bearing]]
station = 1
model = "linear"
k = 1e5

[[bearing]]
station = 4
model = "linear"
k = 1e5
)";

const char* kGoodStudy = R"([analysis]
run = natural_frequencies
[natural_frequencies]
f_max_hz = 500
)";

/// Replace the first occurrence of `from` in the good model.
std::string variant(const std::string& from, const std::string& to) {
  std::string s = kGoodModel;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

/// Runs a broken model; expects exit code 1 and ONE error line naming the file and `needle`.
void expectModelError(const std::string& name, const std::string& text, const std::string& needle) {
  const fs::path m = writeFile(name + ".toml", text);
  const fs::path st = writeFile("good_study.ini", kGoodStudy);
  const Result r = runCli("run " + m.string() + " -c " + st.string() + " -o " + (scratch() / "out").string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(m.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
}

}  // namespace

TEST(BundledModels, UniformShaftRigid) {
  const fs::path out = scratch() / "rigid";
  const Result r = runCli("run " + model("uniform_shaft_rigid") + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("frequency [Hz]"), std::string::npos);
  // Euler-Bernoulli pinned-pinned: f_n = (n pi / L)^2 sqrt(EI/mu) / (2 pi)
  const double g = 9.80665 / 0.0254, EI = 30e6 * kPi * 16 / 64, mu = 0.283 / g * kPi;
  std::vector<double> ref;
  for (int n = 1; n <= 5; ++n) ref.push_back(std::pow(n * kPi / 40.0, 2) * std::sqrt(EI / mu) / (2 * kPi));
  expectClose(column(out / "natural_frequencies.csv", "frequency [Hz]"), ref, 1e-10);
  EXPECT_TRUE(fs::exists(out / "results.json"));
  EXPECT_TRUE(fs::exists(out / "mode_shapes.csv"));
}

TEST(BundledModels, UniformShaftFlexible) {
  const fs::path out = scratch() / "flexible";
  const Result r = runCli("run " + model("uniform_shaft_flexible") + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // independent: roots of the 4x4 boundary determinant of a beam with end springs
  const double g = 9.80665 / 0.0254, EI = 30e6 * kPi * 16 / 64, mu = 0.283 / g * kPi, k = 1e5, L = 40.0;
  auto det = [&](double nu) {
    const long double b = std::pow(nu * nu * mu / EI, 0.25), x = b * L, B3 = EI * b * b * b;
    const long double ch = coshl(x), sh = sinhl(x), c = cosl(x), s = sinl(x);
    const long double m[4][4] = {{1, 0, -1, 0},
                                 {k, B3, k, -B3},
                                 {ch, sh, -c, -s},
                                 {B3 * sh - k * ch, B3 * ch - k * sh, B3 * s - k * c, -B3 * c - k * s}};
    auto d3 = [&](int skip) {
      long double a[3][3];
      for (int i = 1; i < 4; ++i)
        for (int j = 0, jj = 0; j < 4; ++j)
          if (j != skip) a[i - 1][jj++] = m[i][j];
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    long double d = 0;
    for (int j = 0; j < 4; ++j) d += ((j % 2) ? -1 : 1) * m[0][j] * d3(j);
    return double(d);
  };
  std::vector<double> ref;
  double a = 2 * kPi * 10, fa = det(a);
  for (int i = 1; i <= 20000 && ref.size() < 5; ++i) {
    double b = 2 * kPi * (10 + 0.1 * i), fb = det(b);
    if ((fa < 0) != (fb < 0)) {
      double lo = a, hi = b, flo = fa;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi), fm = det(mid);
        if ((fm < 0) == (flo < 0)) { lo = mid; flo = fm; } else { hi = mid; }
      }
      ref.push_back(0.5 * (lo + hi) / (2 * kPi));
    }
    a = b;
    fa = fb;
  }
  expectClose(column(out / "natural_frequencies.csv", "frequency [Hz]"), ref, 1e-9);
  std::vector<double> crit_ref(ref.begin(), ref.begin() + 4);
  for (double& f : crit_ref) f *= 60.0;
  expectClose(column(out / "critical_speeds.csv", "speed [rpm]"), crit_ref, 1e-9);
}

TEST(BundledModels, Jeffcott) {
  const fs::path out = scratch() / "jeffcott";
  const Result r = runCli("run " + model("jeffcott") + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const double g = 9.80665 / 0.0254, EI = 30e6 * kPi * std::pow(1.5, 4) / 64, ks = 48 * EI / std::pow(30.0, 3);
  const double keff = 1.0 / (1.0 / ks + 1.0 / 4e5), m = 100.0 / g;
  const double crit = std::sqrt(keff / m) * 60 / (2 * kPi);
  const auto c = column(out / "critical_speeds.csv", "speed [rpm]");
  ASSERT_GE(c.size(), 1u);
  EXPECT_NEAR(c[0] / crit, 1.0, 1e-10);
}

TEST(BundledModels, OverhungDiskAndSearchChoiceByStudyOnly) {
  const fs::path out = scratch() / "overhung";
  Result r = runCli("run " + model("overhung_disk") + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::map<std::string, std::vector<double>> ref = {
      {"0", {33.692543, 320.843737}}, {"10000", {43.451078, 522.860604}}, {"30000", {57.794944, 1089.426169}}};
  const auto rows = csv(out / "natural_frequencies.csv");
  for (const auto& [rpm, f] : ref) {
    std::vector<double> fwd;
    for (std::size_t i = 1; i < rows.size(); ++i)
      if (rows[i][0] == rpm && rows[i][1] == "forward") fwd.push_back(std::stod(rows[i][3]));
    expectClose(fwd, f, 2e-7);  // the reference is printed to 8 digits
  }
  expectClose(column(out / "critical_speeds.csv", "speed [rpm]"), {2149.172482}, 1e-9);
  // the same model under the other search, changing only a study setting
  const fs::path out2 = scratch() / "overhung_spline";
  r = runCli("run " + model("overhung_disk") + " --set search.method=spline -o " + out2.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("search: spline"), std::string::npos);
  const auto a = column(out / "natural_frequencies.csv", "frequency [Hz]");
  const auto b = column(out2 / "natural_frequencies.csv", "frequency [Hz]");
  ASSERT_EQ(a.size(), b.size());
  // 40 points over 1-2000 Hz is a ratio of 1.21, coarser than the seed advice (1.10)
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i] / a[i], 1.0, 1e-2) << i;
}

TEST(BundledModels, SampleRotorMainJob) {
  const fs::path out = scratch() / "tl";
  const Result r = runCli("run " + model("tonnesen_lund") + " --units si -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("reported in 'si'"), std::string::npos);
  EXPECT_NE(r.out.find("total mass 187.3"), std::string::npos) << r.out;  // 413.32 lb / 386.4 in/s^2
  const auto c = column(out / "critical_speeds.csv", "speed [rpm]");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(c[0], 5920.0, 0.01 * 5920.0);  // report: first forward critical near 5920 rpm
}

TEST(Cli, PluginsListsKindsKeysParametersUnitsAndFiles) {
  const Result r = runCli("plugins");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"[element]", "euler_distributed", "rotary_correction", "[bearing]", "linear",
                        "lbf/in | N/m", "[search]", "spline", "newton", "whirl_search_newton.so"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, EveryCommandHasHelpThatExitsWithZero) {
  // issue 15 item 13: `whirl compare --help` was an "unrecognised option" error
  for (const std::string c : {"run", "compare", "convert", "report", "plugins", "analyses"}) {
    for (const std::string& form : {c + " --help", c + " -h", "help " + c}) {
      const Result r = runCli(form);
      EXPECT_EQ(r.code, 0) << form << ": " << r.err;
      EXPECT_EQ(r.out.rfind("usage: whirl " + c, 0), 0u) << form << ": " << r.out;
      EXPECT_NE(r.out.find("--help"), std::string::npos) << form;  // the option list
      EXPECT_TRUE(r.err.empty()) << form << ": " << r.err;
    }
  }
  const Result all = runCli("help");
  EXPECT_EQ(all.code, 0);
  for (const char* c : {"whirl run", "whirl compare", "whirl convert", "whirl report", "whirl plugins", "whirl analyses"})
    EXPECT_NE(all.out.find(c), std::string::npos) << c;
  const Result bad = runCli("help frobnicate");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("unknown command 'frobnicate'; valid: run, compare"), std::string::npos) << bad.err;
}

TEST(Cli, AnalysesListsEveryAnalysisWithItsKeysAndTables) {
  const Result r = runCli("analyses");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"[critical_speeds] - ", "[unbalance_response] - ", "[damped_modes] - ", "[transmissibility] - ",
                        "[half_sine] - ", "system: isolated_mass", "also reads: [damped_search] [level2]",
                        "[level2] (shared section)", "[damped_search] (shared section)"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  // one analysis: its keys with type, default, unit in both systems, range and meaning; its tables
  const Result one = runCli("analyses critical_speeds");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(one.out.rfind("[critical_speeds] - ", 0), 0u) << one.out;
  EXPECT_EQ(one.out.find("[natural_frequencies]"), std::string::npos) << "only the one asked for";
  for (const char* s : {"rpm_min", "order", "integer", "tables: critical_speeds (report)"})
    EXPECT_NE(one.out.find(s), std::string::npos) << s << "\n" << one.out;
  const Result bad = runCli("analyses critical_sped");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("unknown analysis 'critical_sped'; valid: arbitrary, asynchronous_response"), std::string::npos)
      << bad.err;
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runCli("").code, 2);
  EXPECT_EQ(runCli("frobnicate").code, 2);
  EXPECT_EQ(runCli("run").code, 2);
  EXPECT_EQ(runCli("--version").code, 0);
}

TEST(BrokenModel, MissingKey) { expectModelError("missing", variant("length = 10.0\n", ""), "missing key 'segment[1].length'"); }
TEST(BrokenModel, NegativeLength) {
  expectModelError("negative", variant("length = 10.0", "length = -10.0"), "'segment[1].length' = -10 must be positive");
}
TEST(BrokenModel, InnerDiameterNotBelowOuter) {
  expectModelError("inner", variant("outer_diameter = 2.0", "outer_diameter = 2.0\ninner_diameter = 2.5"),
                   "'segment[1].inner_diameter' = 2.5 must be smaller than outer_diameter");
}
TEST(BrokenModel, UnknownUnitSystem) {
  expectModelError("units", variant("units = \"us\"", "units = \"imperial\""), "valid: us, si");
}
TEST(BrokenModel, StationOutOfRange) {
  expectModelError("station", variant("station = 4", "station = 9"), "'bearing[2].station' = 9 is out of range; valid: 1..4");
}
TEST(BrokenModel, UnknownPlugin) {
  expectModelError("plugin", variant("model = \"linear\"", "model = \"magnetic\""), "unknown bearing 'magnetic'; valid: ");
}
TEST(BrokenModel, UnknownKeyAndBadParameter) {
  expectModelError("typo", variant("count = 3", "count = 3\nouter_diamter = 2"), "unknown key 'segment[1].outer_diamter'");
  expectModelError("param", variant("k = 1e5", "kk = 1e5"), "unknown parameter 'kk'");
}
TEST(BrokenModel, NotToml) { expectModelError("syntax", "[model\nname = ", "test"); }

TEST(BrokenStudy, TypoEmptyWindowAndTooFewPoints) {
  const fs::path m = writeFile("good.toml", kGoodModel);
  const std::string base = "run " + m.string() + " -o " + (scratch() / "o").string();
  Result r = runCli(base + " -c " + writeFile("typo.ini", std::string(kGoodStudy) + "f_maxhz = 3\n").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown study key 'natural_frequencies.f_maxhz'"), std::string::npos) << r.err;
  r = runCli(base + " -c " + writeFile("empty.ini", "[natural_frequencies]\nf_min_hz = 600\nf_max_hz = 500\n").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("empty window"), std::string::npos) << r.err;
  r = runCli(base + " -c " + writeFile("points.ini", std::string(kGoodStudy) + "points = 1\n").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("natural_frequencies.points': parameter 'points' = '1' is out of range; valid: [2, 100000]"), std::string::npos) << r.err;
  r = runCli(base + " -c " + writeFile("method.ini", std::string(kGoodStudy) + "[search]\nmethod = secant\n").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown search 'secant'; valid: newton, spline"), std::string::npos) << r.err;
  r = runCli(base + " -c " + writeFile("good_study.ini", kGoodStudy).string() + " --set natural_frequencies.f_max_hz=abc");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--set natural_frequencies.f_max_hz=abc: parameter 'f_max_hz' = 'abc' is not a finite real number"), std::string::npos) << r.err;
}

TEST(Cli, RepeatedWarningsArePrintedOncePerKindAndKeptInFull) {
  // issue 15 item 18: "found 1 of the 3 modes sought" was printed for every speed and window
  const fs::path out = scratch() / "warnings";
  const Result r = runCli("run " + model("jeffcott_damped") +
                          " --set analysis.run=damped_modes --set damped_modes.speeds_rpm=0,1000,2000,3000,4000"
                          " --set damped_modes.modes=3 --set damped_modes.cross_check=false -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  auto count = [](const std::string& text, const std::string& what) {
    int n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count(r.out, "found 1 of the 3 modes sought"), 1) << r.out;
  // issue 16: seed_newton's one summary warning goes on to say where a further root may lie
  EXPECT_NE(r.out.find("0 rpm, window 1 (23 Hz - 35 Hz), forward: found 1 of the 3 modes sought in [23 Hz, 35 Hz]"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(and 4 more like it; every one in results.json)"), std::string::npos) << r.out;
  const std::string json = whirl::test::slurpFile(out / "results.json");
  EXPECT_EQ(count(json, "found 1 of the 3 modes sought"), 5) << "one per speed in results.json";
  for (const char* speed : {"\"0 rpm,", "\"1000 rpm,", "\"4000 rpm,"}) EXPECT_NE(json.find(speed), std::string::npos) << speed;
}

TEST(Cli, PeaksWithoutANearbyDampedModeAreATableNoteNotWarnings) {
  // issue 15 item 10: a 200-speed sweep printed one warning per peak whose +-3 grid points hold
  // no damped critical speed; that is information for the resonance table
  const fs::path out = scratch() / "lonely_peaks";
  const Result r = runCli("run " + std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml -c " +
                          std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/study3_unbalance.ini" +
                          " --set unbalance_response.points=200 -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("warning: station"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("note: 4 of 4 peaks have no damped mode near them (see 'note'); the damped search's messages "
                       "are in results.json"),
            std::string::npos)
      << r.out;
  const auto rows = csv(out / "unbalance_response_resonances@low.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].back(), "note");
  const auto peaks = csv(out / "unbalance_response_peaks@low.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], peaks[i][0]) << "one row per peak, its station";
    EXPECT_EQ(rows[i][1], peaks[i][1]) << "at the peak's speed";
    EXPECT_EQ(rows[i][3], "-") << "no zeta";
    EXPECT_NE(rows[i].back().find("no damped mode found in "), std::string::npos) << rows[i].back();
  }
  EXPECT_NE(whirl::test::slurpFile(out / "results.json").find("station 18 peak: window 1"), std::string::npos)
      << "the search's own messages are kept";
}
