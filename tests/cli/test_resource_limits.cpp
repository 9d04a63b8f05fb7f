// Resource limits of the analyses and physical ranges of the bundled bearings' parameters
// (issue 17, items 2 and 3): a window holding more roots than a search is run for, a shock run
// whose samples would not fit in memory, and absurd bearing parameters are each refused before
// anything is computed, with one InputError naming the place, the key and the number.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "StudySupport.hpp"
#include "TestSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/rotor/Sweep.hpp"

namespace fs = std::filesystem;
using namespace whirl;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("whirl_limits_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Outcome {
  std::string error = "(no error)";
  double seconds = 0.0;
};

/// Runs `study` (INI text) on `model` (a path, or TOML text written to model.toml).
Outcome runCase(const std::string& name, const std::string& model, const std::string& study, bool model_is_path = false) {
  const fs::path dir = scratch(name);
  fs::path model_path = model;
  if (!model_is_path) {
    model_path = dir / "model.toml";
    std::ofstream(model_path) << model;
  }
  std::ofstream(dir / "study.ini") << study;
  test::RunOptions o;
  o.model_path = model_path.string();
  o.study_path = (dir / "study.ini").string();
  o.output_dir = (dir / "out").string();
  std::ostringstream report;
  Outcome out;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    test::runStudy(test::registry(), o, report);
  } catch (const InputError& e) {
    out.error = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

/// A steel shaft, `count` segments of 0.5 m, 50 mm, on two stiff linear bearings.
std::string shaft(int count) {
  return R"([model]
units = "si"
[[material]]
density = 7850
elastic_modulus = 2e11
shear_modulus = 8e10
[[segment]]
length = 0.5
outer_diameter = 0.05
count = )" + std::to_string(count) + R"(
[[bearing]]
station = 1
model = "linear"
k = 1e7
[[bearing]]
station = )" + std::to_string(count + 1) + R"(
model = "linear"
k = 1e7
)";
}

/// The number N of "holds [at least ]N roots" in a message; -1 if none.
long rootsIn(const std::string& e) {
  std::smatch m;
  if (!std::regex_search(e, m, std::regex("holds (at least )?([0-9]+) roots"))) return -1;
  return std::stol(m[2]);
}

}  // namespace

// 2 m of shaft has ~280 natural frequencies per whirl sense below 2 MHz: refused before the
// search with the count, in a fraction of the time the search would take.
TEST(RootsPerWindow, NaturalFrequenciesWindowWithTooManyRootsIsRefusedWithTheCount) {
  const Outcome o = runCase("nf_roots", shaft(4),
                            "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nf_max_hz = 2000000\n");
  EXPECT_NE(o.error.find("natural frequencies at 0 rpm, forward whirl: the window 1 .. 2e+06 Hz holds "), std::string::npos)
      << o.error;
  EXPECT_GT(rootsIn(o.error), kMaxRootsPerWindow) << o.error;
  EXPECT_NE(o.error.find("more than 200, the most one window is searched for"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("f_max_hz"), std::string::npos) << o.error;
  EXPECT_EQ(o.error.find('\n'), std::string::npos) << o.error;
  EXPECT_LT(o.seconds, 10.0);
}

// 10 m of shaft has ~400 critical speeds below 1e7 rpm (the largest window bound).
TEST(RootsPerWindow, CriticalSpeedWindowWithTooManyRootsIsRefusedWithTheCount) {
  const Outcome o = runCase("cs_roots", shaft(20),
                            "[analysis]\nrun = critical_speeds\n[critical_speeds]\nrpm_min = 100\nrpm_max = 1e7\n");
  EXPECT_NE(o.error.find("critical speeds (order 1, forward whirl): the window 100 .. 1e+07 rpm holds "), std::string::npos)
      << o.error;
  EXPECT_GT(rootsIn(o.error), kMaxRootsPerWindow) << o.error;
  EXPECT_NE(o.error.find("rpm_max"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("speed_groups_rpm"), std::string::npos) << o.error;
  EXPECT_LT(o.seconds, 10.0);
}

// The same shaft in windows of fewer roots runs (the limit is per window, not per analysis).
TEST(RootsPerWindow, AWindowBelowTheLimitRuns) {
  const Outcome o = runCase("nf_ok", shaft(4), "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nf_max_hz = 20000\n");
  EXPECT_EQ(o.error, "(no error)");
}

// Irvine's Appendix A box, half-sine pulse, end_time_s = 1500 (it grew to 4.3 GB and ran on):
// refused in prepare with the estimate and the key.
TEST(ShockMemory, EndTime1500IsRefusedBeforeAllocatingWithTheEstimate) {
  const std::string model = std::string(WHIRL_SOURCE_DIR) + "/models/irvine_appendix_a/model.toml";
  const Outcome o = runCase("shock_1500", model, "[analysis]\nrun = half_sine\n[half_sine]\nend_time_s = 1500\n", true);
  EXPECT_NE(o.error.find("study.ini"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("key 'half_sine.end_time_s'"), std::string::npos) << o.error;
  EXPECT_TRUE(std::regex_search(o.error, std::regex("half_sine from 0 to 1500 s would hold about [0-9.]+ GB of samples, "
                                                    "more than the limit of 1 GB")))
      << o.error;
  EXPECT_NE(o.error.find("the largest part is the SRS: "), std::string::npos) << o.error;
  EXPECT_EQ(o.error.find('\n'), std::string::npos) << o.error;
  EXPECT_LT(o.seconds, 10.0);
}

// ---- bundled bearing parameters: physical ranges, one error with file, line, key, value, range

namespace {

std::string onBearing(const std::string& lines) { return whirl::test::shaftOnBearings(lines); }

const std::string kJournal = "model = \"short_bearing\"\ndiameter = 0.05\nlength = 0.02\nclearance = 5e-5\nviscosity = 0.02\n"
                             "static_load = 500\n";

std::string journalWith(const std::string& from, const std::string& to) {
  std::string j = kJournal;
  const auto at = j.find(from);
  if (at == std::string::npos) throw std::logic_error(from);
  return j.replace(at, from.size(), to);
}

struct ParamCase {
  const char* name;
  std::string lines;
  std::vector<std::string> expected;
};

std::vector<ParamCase> paramCases() {
  return {
      {"clearance_zero", journalWith("clearance = 5e-5", "clearance = 0"),
       {"model.toml:17:", "'bearing[1].clearance'", "parameter 'clearance' = '0' is out of range; valid: [1e-08, 0.1] m"}},
      {"viscosity_zero", journalWith("viscosity = 0.02", "viscosity = 0"),
       {"model.toml:18:", "'bearing[1].viscosity'", "= '0' is out of range; valid: [1e-07, 100] Pa*s"}},
      {"diameter_1e3", journalWith("diameter = 0.05", "diameter = 1e3"),
       {"model.toml:15:", "'bearing[1].diameter'", "= '1000' is out of range; valid: [0.0001, 10] m"}},
      {"length_over_diameter", journalWith("length = 0.02", "length = 0.0001"),
       {"model.toml:16:", "'bearing[1].length'", "L/D = length / diameter = 0.002 is out of range; valid: [0.01, 10]"}},
      {"clearance_above_radius", journalWith("clearance = 5e-5", "clearance = 0.03"),
       {"model.toml:17:", "'bearing[1].clearance'", "clearance 0.03 m is not smaller than the radius 0.025 m"}},
      {"linear_k_1e25", "model = \"linear\"\nk = 1e25\n", {"model.toml:15:", "'bearing[1].k'", "valid: [0, 1e+20] N/m"}},
      {"linear_kxy_negative_huge", "model = \"linear\"\nk = 1e7\nkxy = -1e21\n",
       {"model.toml:16:", "'bearing[1].kxy'", "valid: [-1e+20, 1e+20] N/m"}},
      {"ball_modulus_zero",
       "model = \"ball_bearing\"\nballs = 9\nball_diameter = 0.0127\npitch_diameter = 0.065\nradial_load = 100\n"
       "elastic_modulus = 0\n",
       {"model.toml:19:", "'bearing[1].elastic_modulus'", "valid: [1000000000, 1e+13] Pa"}},
      {"ball_diameter_zero", "model = \"ball_bearing\"\nballs = 9\nball_diameter = 0\npitch_diameter = 0.065\n",
       {"model.toml:16:", "'bearing[1].ball_diameter'", "valid: [0.0001, 1] m"}},
  };
}

}  // namespace

class BearingParameterRange : public ::testing::TestWithParam<ParamCase> {};

TEST_P(BearingParameterRange, OneInputErrorWithFileLineKeyValueAndRange) {
  const ParamCase& c = GetParam();
  const Outcome o =
      runCase(c.name, onBearing(c.lines), "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nf_max_hz = 100\n");
  for (const auto& part : c.expected) EXPECT_NE(o.error.find(part), std::string::npos) << "want '" << part << "' in: " << o.error;
  EXPECT_EQ(o.error.find('\n'), std::string::npos) << o.error;
}

INSTANTIATE_TEST_SUITE_P(Issue17, BearingParameterRange, ::testing::ValuesIn(paramCases()),
                         [](const auto& p) { return std::string(p.param.name); });

// A journal inside every range runs.
TEST(BearingParameterRangeEdges, APhysicalJournalRuns) {
  const std::string actions = "[[action]]\nstation = 1\ncapability = [\"force\"]\n[[action]]\nstation = 5\ncapability = [\"force\"]\n";
  const Outcome o = runCase("journal_ok", onBearing(kJournal) + actions,
                            "[analysis]\nrun = resonances\n[resonances]\nspeeds_rpm = 3000\nf_min_hz = 5\nf_max_hz = 400\n");
  EXPECT_EQ(o.error, "(no error)");
}
