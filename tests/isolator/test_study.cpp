// `whirl run` on the Appendix A model: the whole example end to end from the model file (with the
// study file beside it), report and result files, and the study's input checking.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "StudySupport.hpp"
#include "IsolatorTestSupport.hpp"
#include "TestSupport.hpp"

using namespace whirl;
using namespace whirl::test;
using namespace whirl::isolator::test;
namespace fs = std::filesystem;

namespace {

std::string modelDir() { return std::string(WHIRL_SOURCE_DIR) + "/models/irvine_appendix_a"; }

RunOptions options(const std::string& out, std::vector<std::string> overrides = {}) {
  RunOptions o;
  o.model_path = modelDir() + "/model.toml";
  o.output_dir = (fs::path(WHIRL_BINARY_DIR) / "test-output" / out).string();
  o.overrides = std::move(overrides);
  return o;
}

const ResultTable& table(const RunRecord& r, const std::string& name) {
  for (const auto& t : r.tables)
    if (t.name == name) return t;
  throw std::runtime_error("no table " + name);
}
double cell(const ResultTable& t, std::size_t row, std::size_t col) { return std::get<double>(t.rows.at(row).at(col)); }

}  // namespace

TEST(IsolatorStudy, AppendixAEndToEnd) {
  if (!haveCvode()) GTEST_SKIP() << "cvode plugin not built";
  std::ostringstream report;
  const RunOptions o = options("irvine_appendix_a");
  const RunRecord r = runStudy(whirl::test::registry(), o, report);  // dispatches on [model] kind
  const std::string text = report.str();
  EXPECT_NE(text.find("Natural frequencies"), std::string::npos);
  EXPECT_NE(text.find("frequency [Hz]"), std::string::npos);
  // natural frequencies (column 1, Hz)
  const auto& f = table(r, "natural_frequencies");
  const double ref[6] = {7.338, 12.02, 27.04, 27.47, 63.06, 83.19};
  for (std::size_t m = 0; m < 6; ++m) EXPECT_NEAR(cell(f, m, 1), ref[m], m == 0 ? 0.0005 : 0.005);
  // sine (frequency, accel x, y, z [G], ..., rel disp x, y [in] in columns 7, 8)
  const auto& s = table(r, "sine");
  EXPECT_NEAR(cell(s, 0, 1), 2.765, 0.0005);
  EXPECT_NEAR(cell(s, 0, 2), 3.414, 0.0005);
  EXPECT_NEAR(cell(s, 0, 7), 0.5073, 0.00005);
  EXPECT_NEAR(cell(s, 0, 8), 0.5853, 0.00005);
  // random: input GRMS, accel x, y rms
  const auto& rnd = table(r, "random");
  EXPECT_NEAR(cell(rnd, 0, 0), 6.06, 0.005);
  EXPECT_NEAR(cell(rnd, 0, 1), 0.938968, 1e-6);
  EXPECT_NEAR(cell(rnd, 0, 2), 0.842245, 1e-6);
  // half-sine: exact rows first (x, y, z), then the integrator's
  const auto& hs = table(r, "half_sine_extremes");
  EXPECT_EQ(std::get<std::string>(hs.rows[0][0]), "exact");
  EXPECT_NEAR(cell(hs, 0, 2), 23.16435, 2e-5);
  EXPECT_NEAR(cell(hs, 0, 4), -26.50252, 2e-5);
  EXPECT_NEAR(cell(hs, 0, 6), 1.382, 0.0005);
  EXPECT_NEAR(cell(hs, 1, 8), -1.338, 0.0005);
  EXPECT_EQ(std::get<std::string>(hs.rows[3][0]), "cvode");
  for (const char* shock : {"half_sine_cross_check", "arbitrary_cross_check"}) {
    const auto& x = table(r, shock);
    for (std::size_t i = 0; i < x.rows.size(); ++i) EXPECT_LT(cell(x, i, 1), 1e-4) << shock << " row " << i;
  }
  // static: x, y displacement [in]
  const auto& st = table(r, "static");
  EXPECT_NEAR(cell(st, 0, 1), -0.447, 0.0005);
  EXPECT_NEAR(cell(st, 1, 1), 0.595, 0.0005);
  // files
  for (const char* file : {"results.json", "natural_frequencies.csv", "transmissibility_y.csv", "random_psd.csv",
                           "half_sine_history.csv", "half_sine_history_cvode.csv", "half_sine_srs.csv",
                           "arbitrary_history.csv", "arbitrary_srs.csv", "static.csv"})
    EXPECT_TRUE(fs::exists(fs::path(o.output_dir) / file)) << file;
  EXPECT_EQ(r.info.at("model_kind"), "isolated_mass");
}

TEST(IsolatorStudy, ReportUnitsAndDampingOverride) {
  std::ostringstream report;
  RunOptions o = options("si", {"analysis.run=modes, sine, static", "damping.ratio=0.05"});
  o.output_units = "si";
  o.overrides.push_back("output.histories=false");
  const RunRecord r = runStudy(whirl::test::registry(), o, report);
  const auto& st = table(r, "static");
  EXPECT_EQ(st.columns[1].unit, "m");
  EXPECT_NEAR(cell(st, 1, 1), 0.594502 * kInch, 1e-6 * kInch);
  const auto& f = table(r, "natural_frequencies");
  EXPECT_NEAR(cell(f, 0, 2), 0.05, 1e-15);  // the override replaced the model's 8 %
  const auto& s = table(r, "sine");
  EXPECT_GT(cell(s, 0, 2), 3.414);  // less damping, more response near the first mode
}

TEST(IsolatorStudy, AnalysesRunAsInstancesWithTheirOwnSettings) {
  // issue 15 item 9: isolated-mass studies refused `run = sine@a, sine@b`
  std::ostringstream report;
  const RunOptions o = options("instances", {"analysis.run=modes, sine@near, sine@far", "sine@near.frequency_hz=7.3",
                                             "sine@far.frequency_hz=200", "output.histories=false"});
  const RunRecord r = runStudy(whirl::test::registry(), o, report);
  const auto& near = table(r, "sine@near");
  const auto& far = table(r, "sine@far");
  EXPECT_NEAR(cell(near, 0, 0), 7.3, 1e-12);
  EXPECT_NEAR(cell(far, 0, 0), 200.0, 1e-12);
  EXPECT_NEAR(cell(near, 0, 2), 3.414, 0.0005) << "the instance at 7.3 Hz is Irvine's sine case";
  EXPECT_LT(cell(far, 0, 2), 0.1) << "far above the modes the mass is isolated";
  EXPECT_TRUE(fs::exists(fs::path(o.output_dir) / "sine@near.csv"));
  EXPECT_TRUE(fs::exists(fs::path(o.output_dir) / "sine@far.csv"));
}

TEST(IsolatorStudy, BadStudyInputIsAClearError) {
  std::ostringstream report;
  auto run = [&](std::vector<std::string> sets) {
    RunOptions o = options("bad", std::move(sets));
    runStudy(whirl::test::registry(), o, report);
  };
  expectError<InputError>([&] { run({"analysis.run=modes, fft"}); }, {"analysis.run", "fft", "valid: arbitrary, half_sine, modes"});
  expectError<InputError>([&] { run({"sine.amplitude=2"}); }, {"unknown study key 'sine.amplitude'", "sine.axis, sine.amplitude_g"});
  expectError<InputError>([&] { run({"sine.axis=w"}); }, {"sine.axis", "'w'", "valid: x, y, z"});
  expectError<InputError>([&] { run({"analysis.run=random", "random.psd=20, 0.01, 10, 0.04"}); },
                          {"random.psd", "frequencies must increase strictly"});
  expectError<InputError>([&] { run({"analysis.run=arbitrary", "arbitrary.file=missing.csv", "arbitrary.solver=exact"}); },
                          {"missing.csv", "cannot open"});
  expectError<InputError>([&] { run({"analysis.run=half_sine", "half_sine.solver=rk4"}); }, {"solver", "rk4", "exact, cvode, both"});
  expectError<InputError>([&] { run({"damping.ratio=1.5"}); }, {"damping", "1.5"});
  expectError<InputError>([&] { run({"typo.key=1"}); }, {"unknown study key 'typo.key'"});
}
