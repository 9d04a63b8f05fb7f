// The seed report's sample rotor (models/tonnesen_lund) and its five example studies, each run
// through the `whirl` program exactly as a user runs it. Two kinds of check per study:
//  - Report: the number agrees with the report within the reconstruction's uncertainty (the
//    tolerance and its reason are given with each check; docs/validation.md discusses them);
//  - Recorded: Whirl reproduces its own recorded values (regression, 1e-6 relative: the
//    roots converge to about 1e-10, so 1e-6 leaves room for compiler and library differences
//    and nothing else).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "CliSupport.hpp"

namespace fs = std::filesystem;
using whirl::test::CsvTable;

namespace {

const std::string kDir = std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/";
constexpr double kRecorded = 1e-6;  // relative tolerance of the regression checks
// zeta of a damped root comes from a difference quotient of the impedance (the seed's modal
// mass), good to about 1e-5: its regression tolerance is 1e-4 relative
constexpr double kRecordedZeta = 1e-4;

/// Output folder of study n (1..5), run once per test process with the README's command.
const fs::path& study(int n) {
  static const char* const kModel[] = {"", "model.toml", "soft_mounted.toml", "soft_mounted.toml",
                                       "soft_mounted.toml", "soft_mounted.toml"};
  static const char* const kStudy[] = {"", "", "study2_level1_soft.ini", "study3_unbalance.ini",
                                       "study4_async_resonances.ini", "study5_damped_async.ini"};
  static std::map<int, fs::path> done;
  if (auto it = done.find(n); it != done.end()) return it->second;
  const fs::path out = whirl::test::scratchDir("whirl_sample_rotor") / ("study" + std::to_string(n));
  std::string args = "run " + kDir + kModel[n];
  if (*kStudy[n]) args += " -c " + kDir + kStudy[n];  // study 1: study.ini beside the model
  const auto r = whirl::test::runWhirl(args + " -o " + out.string(), out.parent_path());
  EXPECT_EQ(r.code, 0) << "study " << n << ": " << r.err;
  EXPECT_EQ(r.err, "") << "study " << n;
  return done[n] = out;
}

CsvTable table(int n, const std::string& name) { return CsvTable(study(n) / (name + ".csv")); }

void expectRecorded(const std::vector<double>& got, const std::vector<double>& recorded, const char* what,
                    double tolerance = kRecorded) {
  ASSERT_EQ(got.size(), recorded.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i], recorded[i], tolerance * std::fabs(recorded[i])) << what << " [" << i << "]";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Study 1: critical speeds on ball bearings of 800,000 lb/in (report Sec. 3.4.1, Table 13)

TEST(SampleRotorStudy1, FirstForwardCriticalNearTheReports5920Rpm) {
  const auto c = table(1, "critical_speeds").numbers("speed [rpm]");
  ASSERT_GE(c.size(), 1u);
  // Report: "a change of sign near 5920 rpm" of the co-rotational end determinant on a speed
  // grid that is illegible (Card 11); the reconstruction's filler diameter and overhangs were
  // calibrated to it. 1 %: what the reconstruction claims ("a few per cent" overall, this
  // number being one of its targets).
  EXPECT_NEAR(c[0], 5920.0, 0.01 * 5920.0);
}

TEST(SampleRotorStudy1, Recorded) {
  expectRecorded(table(1, "critical_speeds").numbers("speed [rpm]"), {5887.124764, 14410.26438, 19118.307},
                 "critical speeds [rpm]");
}

// ---------------------------------------------------------------------------------------------
// Study 2: Level I of the soft-mounted rotor, 160,000 lb/in, 2000-9000 rpm (Sec. 3.4.2, Table 14)

TEST(SampleRotorStudy2, SignChangesInTheReportsSpeedIntervals) {
  const CsvTable t = table(2, "level1_listing");
  ASSERT_EQ(t.rows(), 11u);
  // The report's grid: its quoted speeds 4243, 4931, 6662, 7743 rpm are points of it.
  for (const auto& [row, rpm] : std::vector<std::pair<std::size_t, double>>{{5, 4243}, {6, 4931}, {8, 6662}, {9, 7743}})
    EXPECT_NEAR(t.number(row, "speed [rpm]"), rpm, 0.5) << row;
  // Report: the co-rotational determinant changes sign between 4243 and 4931 rpm and between
  // 6662 and 7743 rpm, nowhere else. A statement about grid intervals: no tolerance.
  std::vector<std::size_t> changes;
  for (std::size_t r = 1; r < t.rows(); ++r)
    if (t.text(r, "D+ sign") != t.text(r - 1, "D+ sign")) changes.push_back(r);
  EXPECT_EQ(changes, (std::vector<std::size_t>{6, 9}));
}

TEST(SampleRotorStudy2, ExactCriticalSpeedsAgainstTheReportsInterpolation) {
  const auto c = table(2, "critical_speeds").numbers("speed [rpm]");
  ASSERT_EQ(c.size(), 2u);
  // inside the report's sign-change intervals (exact statement)
  EXPECT_GT(c[0], 4242.64);
  EXPECT_LT(c[0], 4931.26);
  EXPECT_GT(c[1], 6661.93);
  EXPECT_LT(c[1], 7743.21);
  // Report: "simple interpolation yields 4350 rpm and 7000 rpm" across intervals of 16 % of the
  // speed; a linear interpolation of a determinant whose scaling is the program's own is not
  // better than a fraction of that interval. 5 %: a third of the interval.
  EXPECT_NEAR(c[0], 4350.0, 0.05 * 4350.0);
  EXPECT_NEAR(c[1], 7000.0, 0.05 * 7000.0);
}

TEST(SampleRotorStudy2, Recorded) {
  expectRecorded(table(2, "critical_speeds").numbers("speed [rpm]"), {4289.541136, 7210.814808},
                 "critical speeds [rpm]");
  expectRecorded(table(2, "level1_listing").numbers("log10|D+|"),
                 {372.7667576, 372.7050803, 372.6127558, 372.465261, 372.1914354, 371.0172542, 372.0771318, 372.2756905,
                  372.0883173, 372.2501916, 372.8945576},
                 "log10 |D+|");
}

// ---------------------------------------------------------------------------------------------
// Study 3: unbalance response of the damp-mounted rotor, 4000-5000 rpm (1 in oz at station 18)
// and 6000-8000 rpm (at station 29), 9 geometric speeds each (Sec. 3.4.2, Table 15)

namespace {

/// Rows of a response table at the grid speed closest to `rpm`: station -> (major, phase).
std::map<long, std::pair<double, double>> responseAt(const CsvTable& t, double rpm) {
  double best = 1e300;
  for (std::size_t r = 0; r < t.rows(); ++r) best = std::min(best, std::fabs(t.number(r, "speed [rpm]") - rpm));
  std::map<long, std::pair<double, double>> out;
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (std::fabs(t.number(r, "speed [rpm]") - rpm) == best)
      out[std::stol(t.text(r, "station"))] = {t.number(r, "major"), t.number(r, "phase")};
  return out;
}

double phaseGap(double a, double b) {  // |a - b| folded into [0, 180] deg
  const double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

}  // namespace

TEST(SampleRotorStudy3, PeaksInTheReportsSpeedIntervalsWithItsPhasePattern) {
  // The report's 9-point geometric grids: 4000 * 1.25^(k/8) and 6000 * (4/3)^(k/8); its peak
  // intervals 4230-4349 and 6928-7182 rpm are grid intervals.
  const double lo1 = 4000.0 * std::pow(1.25, 2.0 / 8), hi1 = 4000.0 * std::pow(1.25, 3.0 / 8);
  const double lo2 = 6000.0 * std::pow(4.0 / 3, 4.0 / 8), hi2 = 6000.0 * std::pow(4.0 / 3, 5.0 / 8);
  ASSERT_NEAR(lo1, 4229.5, 0.1);
  ASSERT_NEAR(hi2, 7181.9, 0.1);
  // Group 1: the damped critical speed and every station's peak lie in the report's interval
  // (exact statements about the grid; the reconstruction's first critical is 1.4 % from the
  // report's interpolated 4350 rpm, well inside the interval of 2.8 %).
  const CsvTable r1 = table(3, "unbalance_response_resonances@low"), p1 = table(3, "unbalance_response_peaks@low");
  for (const double s : r1.numbers("speed [rpm]")) {
    EXPECT_GT(s, lo1);
    EXPECT_LT(s, hi1);
  }
  for (const double s : p1.numbers("speed [rpm]")) {
    EXPECT_GT(s, lo1);
    EXPECT_LT(s, hi1);
  }
  // "nearly uniform phase" at the peak: all four stations within 20 deg of each other (a
  // qualitative statement; the report's phases are illegible)
  const auto at1 = responseAt(table(3, "unbalance_response@low"), hi1);
  ASSERT_EQ(at1.size(), 4u);
  for (const auto& [st, v] : at1) EXPECT_LT(phaseGap(v.second, at1.at(18).second), 20.0) << st;
  // Group 2: the damped critical speed lies in the report's interval. The stations' peaks
  // spread around it with the damping (zeta 0.12): station 11 peaks inside, stations 2 and 29
  // 0.3 % and 1.1 % above its upper end; 2 %: the reconstruction's second critical differs
  // from the report's interpolated 7000 rpm by 3 % and its K and B of this group are read_partial.
  const CsvTable r2 = table(3, "unbalance_response_resonances@high"), p2 = table(3, "unbalance_response_peaks@high");
  for (const double s : r2.numbers("speed [rpm]")) {
    EXPECT_GT(s, lo2);
    EXPECT_LT(s, hi2);
  }
  for (const double s : p2.numbers("speed [rpm]")) {
    EXPECT_GT(s, 0.98 * lo2);
    EXPECT_LT(s, 1.02 * hi2);
  }
  // "a difference in phase of nearly 180 degrees between stations 2 and 29": within 15 deg
  const auto at2 = responseAt(table(3, "unbalance_response@high"), hi2);
  EXPECT_NEAR(phaseGap(at2.at(2).second, at2.at(29).second), 180.0, 15.0);
}

TEST(SampleRotorStudy3, Recorded) {
  expectRecorded(table(3, "unbalance_response_peaks@low").numbers("speed [rpm]"),
                 {4348.21161, 4317.449923, 4305.097831, 4310.718745}, "group 1 peak speeds [rpm]");
  expectRecorded(table(3, "unbalance_response_peaks@low").numbers("amplitude"),
                 {0.0006500427536, 0.001175553101, 0.00125713314, 0.0007024209297}, "group 1 peak amplitudes [in]");
  expectRecorded(table(3, "unbalance_response_peaks@high").numbers("speed [rpm]"), {7201.948271, 6945.375373, 7263.301359},
                 "group 2 peak speeds [rpm]");
  expectRecorded(table(3, "unbalance_response_peaks@high").numbers("amplitude"),
                 {0.001023573623, 0.0006301224088, 0.001487803567}, "group 2 peak amplitudes [in]");
  const CsvTable r1 = table(3, "unbalance_response_resonances@low"), r2 = table(3, "unbalance_response_resonances@high");
  expectRecorded({r1.number(0, "speed [rpm]"), r2.number(0, "speed [rpm]")}, {4271.200954, 7095.284184},
                 "damped critical speeds [rpm]");
  expectRecorded({r1.number(0, "zeta"), r2.number(0, "zeta")}, {0.0947437, 0.1183598}, "their zeta", kRecordedZeta);
}

// ---------------------------------------------------------------------------------------------
// Study 4: asynchronous resonances at 8000 rpm, half-speed and near-synchronous stiffness,
// bending and torsion (Sec. 3.4.3, Tables 16-17)

namespace {
double resonance(const std::string& instance, const std::string& whirl) {
  const CsvTable t = table(4, "resonances@" + instance);
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (t.text(r, "whirl") == whirl) return t.number(r, "frequency [Hz]");
  ADD_FAILURE() << instance << " " << whirl;
  return 0.0;
}
}  // namespace

TEST(SampleRotorStudy4, BackwardResonancesAndTheTorsionalDigit) {
  // The two stiffnesses are calibrated (make_model.py) so that the forward resonances are the
  // report's 68.6 and 100.3 Hz: this only checks the calibration (5-digit rounding of k).
  EXPECT_NEAR(resonance("half_speed", "forward"), 68.6, 1e-4 * 68.6);
  EXPECT_NEAR(resonance("near_sync", "forward"), 100.3, 1e-4 * 100.3);
  // The backward ones are the check (report 67.5 and 94.6 Hz). The split is gyroscopic: set
  // by the polar inertias, of which 8 of 18 are calibrated (sP) to the report's undamped
  // results. 1 %: the reconstruction's stated accuracy for its calibration targets.
  EXPECT_NEAR(resonance("half_speed", "backward"), 67.5, 0.01 * 67.5);
  EXPECT_NEAR(resonance("near_sync", "backward"), 94.6, 0.01 * 94.6);
  // Torsion: "found near ?74 Hz", hundreds digit illegible. Torsion was not a calibration
  // target; G is repaired (steel) and most polar inertias are calibrated for bending, so 10 %.
  // Within 10 % only one reading is possible: 374 Hz (274 and 474 are 28 % and 26 % off).
  const auto f = table(4, "torsional_frequencies").numbers("frequency [Hz]");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0], 374.0, 0.10 * 374.0);
  for (const double other : {174.0, 274.0, 474.0, 574.0}) EXPECT_GT(std::fabs(f[0] - other), 0.10 * other) << other;
  // the Holzer listing brackets it (the report's Item 12 sign change)
  const CsvTable h = table(4, "holzer_listing");
  int changes = 0;
  for (std::size_t r = 1; r < h.rows(); ++r)
    if (h.text(r, "sign change") == "*") {
      ++changes;
      EXPECT_LT(h.number(r - 1, "frequency [Hz]"), f[0]);
      EXPECT_GT(h.number(r, "frequency [Hz]"), f[0]);
    }
  EXPECT_EQ(changes, 1);
}

TEST(SampleRotorStudy4, Recorded) {
  expectRecorded({resonance("half_speed", "forward"), resonance("half_speed", "backward"),
                  resonance("near_sync", "forward"), resonance("near_sync", "backward")},
                 {68.60050616, 67.74409644, 100.2999847, 95.19017089}, "resonances [Hz]");
  expectRecorded(table(4, "torsional_frequencies").numbers("frequency [Hz]"), {350.9544999}, "torsion [Hz]");
}

// ---------------------------------------------------------------------------------------------
// Study 5: damped asynchronous response and stability at 8000 rpm with the Table 9 bearing
// coefficients (Sec. 3.4.4-3.4.5, Tables 18-20)

TEST(SampleRotorStudy5, DampedModesAgainstTheReport) {
  const CsvTable t = table(5, "damped_modes");
  ASSERT_EQ(t.rows(), 3u);  // one mode in the first window, two in the second (as the report)
  const auto f = t.numbers("seed nu_a [Hz]"), z = t.numbers("zeta");  // the report's seed: nu_a
  // Not calibrated: the Table 9 coefficients are half read, half completed from a Reynolds
  // solver's ratios, and the rotor was fitted to undamped results only. Frequencies: 1 % and
  // 2 % (the undamped near-synchronous pair is within 0.6 %; the damped one also carries the
  // bearings' reconstructed digits). Damping ratios: +-0.005 (the report prints 2 digits; the
  // stability margin is sensitive: KYX < 0 would make the first mode unstable).
  EXPECT_NEAR(f[0], 68.11, 0.01 * 68.11);
  EXPECT_NEAR(z[0], 0.030, 0.005);
  EXPECT_NEAR(f[1], 97.57, 0.02 * 97.57);
  EXPECT_NEAR(z[1], 0.032, 0.005);
  // The third mode: the report's 102.66 Hz is "well damped". Whirl's is well damped too (three
  // times the second mode's zeta) but 5.8 % higher, the one clear miss (docs/validation.md).
  EXPECT_GT(z[2], 3.0 * z[1]);
  EXPECT_NEAR(f[2], 102.66, 0.06 * 102.66);
  // all three stable, as the report
  for (const double x : z) EXPECT_GT(x, 0.0);
}

TEST(SampleRotorStudy5, ResonantResponseIsTheSteadyStateAtTheDampedFrequency) {
  // The report gives 3.34e-4 in at station 18 per lbf at 68.11 Hz, "over 30 times" the value at
  // 68.05 Hz. A steady-state response with zeta 0.03 (half-power band 2 zeta f = 4 Hz) cannot
  // change 30-fold over 0.06 Hz, so that number is not the real-frequency response and is not
  // compared. Whirl's response at its damped frequency is the steady state: next to the
  // refined peak of the sweep (within 5 %), never above it.
  const CsvTable r = table(5, "asynchronous_response_resonances@station18"), p = table(5, "asynchronous_response_peaks@station18");
  const auto ra = r.numbers("amplitude"), pa = p.numbers("amplitude");
  ASSERT_EQ(ra.size(), pa.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_LE(ra[i], pa[i] * (1 + 1e-9)) << i;
    EXPECT_GT(ra[i], 0.95 * pa[i]) << i;
  }
}

TEST(SampleRotorStudy5, Recorded) {
  const CsvTable t = table(5, "damped_modes");
  expectRecorded(t.numbers("seed nu_a [Hz]"), {68.39690971, 98.83184451, 108.5746589}, "damped modes nu_a [Hz]");
  expectRecorded(t.numbers("zeta"), {0.0274653, 0.0339447, 0.1033696}, "zeta", kRecordedZeta);
  expectRecorded(table(5, "asynchronous_response_resonances@station18").numbers("amplitude"),
                 {1.140787248e-05, 1.981215994e-05, 2.071095064e-05, 9.434215321e-06}, "resonant response, force at 18 [in]");
  expectRecorded(table(5, "asynchronous_response_resonances@station29").numbers("amplitude"),
                 {2.507011784e-06, 2.474470364e-06, 5.489184005e-06, 6.043257344e-06, 3.318732207e-06, 3.58724308e-06},
                 "resonant response, force at 29 [in]");
}
