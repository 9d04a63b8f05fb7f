// Level II bearing revision per analysis (study key <analysis>.bearing.<NAME>): the revised
// analysis must give exactly what a model with those bearings gives, other analyses of the
// same run keep the model's bearings, and malformed revisions are clear errors.
#include <gtest/gtest.h>

#include <cmath>

#include "CliSupport.hpp"

namespace fs = std::filesystem;
using whirl::test::CsvTable;
using whirl::test::runWhirl;

namespace {

const std::string kModel = std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml";

fs::path scratch() { return whirl::test::scratchDir("whirl_bearing_revision"); }

/// The sample rotor (800,000 lb/in bearings) with both bearings' parameters replaced.
fs::path modelWithBearings(const std::string& name, const std::string& params) {
  std::string text = whirl::test::slurpFile(kModel);
  const std::string from = "k = 800000.0";
  int replaced = 0;
  for (std::size_t at; (at = text.find(from)) != std::string::npos; ++replaced)
    text.replace(at, from.size(), params);
  EXPECT_EQ(replaced, 2);
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

fs::path study(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

std::vector<double> frequencies(const fs::path& out, const std::string& table) {
  return CsvTable(out / (table + ".csv")).numbers("frequency [Hz]");
}

}  // namespace

TEST(BearingRevision, ResonancesEqualTheModelWithThoseBearings) {
  const fs::path s = study("res.ini",
                           "[analysis]\nrun = resonances, natural_frequencies\n[resonances]\nspeeds_rpm = 8000\n"
                           "f_min_hz = 50\nf_max_hz = 120\npoints = 16\nbearing.B1 = k=400000\nbearing.B2 = k=400000\n"
                           "[natural_frequencies]\nspeeds_rpm = 8000\nf_min_hz = 50\nf_max_hz = 120\n"
                           "mode_shapes = false\n");
  const fs::path a = scratch() / "revised", b = scratch() / "model";
  auto r = runWhirl("run " + kModel + " -c " + s.string() + " -o " + a.string(), scratch());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("bearing B1 (resonances): linear k=400000"), std::string::npos) << r.out;
  const fs::path stiff = modelWithBearings("stiff.toml", "k = 400000.0");
  r = runWhirl("run " + stiff.string() + " -c " + s.string() + " --set resonances.bearing.B1=k=400000 -o " + b.string(),
               scratch());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto revised = frequencies(a, "resonances"), direct = frequencies(b, "resonances");
  ASSERT_EQ(revised.size(), 2u);  // the first forward and backward modes (90.1, 86.9 Hz)
  ASSERT_EQ(direct.size(), revised.size());
  for (std::size_t i = 0; i < revised.size(); ++i) EXPECT_NEAR(revised[i], direct[i], 1e-9 * direct[i]) << i;
  // natural_frequencies of the same run still use the model's bearings (800,000 lb/in)
  const auto own = frequencies(a, "natural_frequencies"), stiff_own = frequencies(b, "natural_frequencies");
  ASSERT_FALSE(own.empty());
  ASSERT_FALSE(stiff_own.empty());
  EXPECT_GT(std::fabs(own[0] - stiff_own[0]), 1.0);  // Hz: 800,000 against 400,000 lb/in
  EXPECT_NEAR(stiff_own[0], direct[0], 1e-7 * direct[0]);  // direct band analysis = Level II
}

TEST(BearingRevision, ReplacedPluginWithDampingEqualsTheModel) {
  const std::string b1 = "kxx=669560 bxx=924.12 kxy=453950 bxy=226.07 kyx=30312 byx=226.07 kyy=175310 byy=151.77";
  const fs::path s = study("damped.ini", "[analysis]\nrun = damped_modes\n[damped_modes]\nspeeds_rpm = 8000\n"
                                         "windows_hz = 60, 80\npoints = 21\ncross_check = false\nbearing.B1 = model=linear " +
                                             b1 + "\nbearing.B2 = model=linear " + b1 + "\n");
  std::string toml = b1;
  for (std::size_t at; (at = toml.find(' ')) != std::string::npos;) toml[at] = '\n';
  for (std::size_t at = 0; (at = toml.find('=', at)) != std::string::npos; at += 3) toml.replace(at, 1, " = ");
  const fs::path model = modelWithBearings("table9.toml", toml);
  const fs::path a = scratch() / "d_revised", b = scratch() / "d_model";
  auto r = runWhirl("run " + kModel + " -c " + s.string() + " -o " + a.string(), scratch());
  ASSERT_EQ(r.code, 0) << r.err;
  r = runWhirl("run " + model.string() + " -c " + s.string() + " -o " + b.string(), scratch());
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable ta(a / "damped_modes.csv"), tb(b / "damped_modes.csv");
  ASSERT_EQ(ta.rows(), 1u);
  ASSERT_EQ(tb.rows(), 1u);
  EXPECT_NEAR(ta.number(0, "seed nu_a [Hz]"), tb.number(0, "seed nu_a [Hz]"), 1e-12 * tb.number(0, "seed nu_a [Hz]"));
  EXPECT_NEAR(ta.number(0, "zeta"), tb.number(0, "zeta"), 1e-12);
  EXPECT_GT(ta.number(0, "zeta"), 0.01);  // the damping did reach the analysis
}

TEST(BearingRevision, MalformedRevisionsAreClearErrors) {
  const fs::path s = study("err.ini", "[analysis]\nrun = resonances\n[resonances]\nspeeds_rpm = 8000\n"
                                      "f_min_hz = 50\nf_max_hz = 90\n");
  const std::string base = "run " + kModel + " -c " + s.string() + " -o " + (scratch() / "err").string() + " --set ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"resonances.bearing.B1=k", "resonances.bearing.B1: 'k' is not key=value"},
      {"resonances.bearing.B1='k=1 k=2'", "parameter 'k' is given twice"},
      {"resonances.bearing.B9=k=1", "unknown study key 'resonances.bearing.B9'"},
      {"resonances.bearing.B1=kk=1", "unknown parameter 'kk'"},
      {"resonances.bearing.B1=model=nosuch", "unknown bearing 'nosuch'"},
      {"resonances.bearing.B1=k=-5", "resonances.bearing.B1"},
  };
  for (const auto& [set, message] : cases) {
    const auto r = runWhirl(base + set, scratch());
    EXPECT_EQ(r.code, 1) << set;
    EXPECT_NE(r.err.find(message), std::string::npos) << set << ": " << r.err;
    EXPECT_EQ(r.err.find("terminate"), std::string::npos) << set;
  }
}
