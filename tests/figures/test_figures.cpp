// Figures and the HTML report (issue 9): every figure kind is drawn from a bundled model by
// `whirl run ... --report`, is a valid SVG and PNG, and the data gnuplot plotted (the .dat
// file beside each figure) is checked number by number against the CSV results.
// Missing gnuplot: a clear message, exit status 1, and the CSV / JSON results still written.
// (The report in headless Chromium: test_report_browser.cpp, labelled slow.)
#include "FigureTestSupport.hpp"
#include "whirl/report/Gnuplot.hpp"

using namespace whirl_figures_test;
namespace fs = std::filesystem;

namespace {

const char* kCampbellStudy =
    "[analysis]\nrun = campbell\n[campbell]\nrpm_min = 0\nrpm_max = 30000\nspeeds = 25\nf_max_hz = 800\n"
    "orders = 1, 2\nmodes = 3\n";

const char* kCampbellDampedStudy =
    "[analysis]\nrun = campbell, damped_modes\n[campbell]\nrpm_min = 0\nrpm_max = 6000\n"
    "speeds = 13\nf_max_hz = 60\nmodes = 2\n[damped_modes]\n"
    "speeds_rpm = 0, 1500, 3000, 4500, 6000\nwindows_hz = 23, 35\nwhirl = both\n";

// The sample rotor on its Table 9 bearings (models/tonnesen_lund/study5_damped_async.ini) at four
// speeds: one mode in window 1; in window 2 the mode near 99 Hz drops below the window above
// 4000 rpm (found at one speed only) while the one near 108 Hz is found at every speed.
const char* kTonnesenStabilityStudy =
    "[analysis]\nrun = damped_modes\n[damped_modes]\nspeeds_rpm = 4000, 6000, 8000, 10000\n"
    "windows_hz = 60, 80, 99.3, 115\nmodes = 2\ncross_check = false\n"
    "bearing.B1 = model=linear kxx=669560.0 bxx=924.12 kxy=453950.0 bxy=226.07 kyx=30312.0 byx=226.07 kyy=175310.0 "
    "byy=151.77\n"
    "bearing.B2 = model=linear kxx=899930.0 bxx=1157.2 kxy=569600.0 bxy=272.64 kyx=49946.0 byx=272.64 kyy=210970.0 "
    "byy=161.24\n"
    // the exact strategy: seed_newton misses the 107 Hz mode of window 2 above 4000 rpm (its
    // completeness is issue 16); the figures are checked on the complete mode set
    "[damped_search]\nmethod = state_space\n";

fs::path tonnesenStability() {
  return runFileWithReport(std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/soft_mounted.toml", "stability_modes",
                           kTonnesenStabilityStudy);
}

}  // namespace

TEST(FigureTools, GnuplotAndChromiumAreInstalled) {
  // scripts/bootstrap.sh installs both; a machine without them must not pass silently
  EXPECT_EQ(shell("command -v gnuplot").code, 0) << "gnuplot is missing: run scripts/bootstrap.sh (gnuplot-nox)";
  EXPECT_EQ(shell("command -v chromium").code, 0) << "chromium is missing: run scripts/bootstrap.sh (chromium)";
}

/// True if a curve of campbell.csv of the crossing's whirl sense passes through the crossing:
/// its value linearly interpolated at the crossing speed is within 2 % of the crossing frequency.
bool crossingOnACurve(const Csv& c, const Csv& x, std::size_t r) {
  const char sense = x.text(r, "whirl") == "forward" ? 'F' : 'B';
  const double s = x.num(r, "speed [rpm]"), f = x.num(r, "frequency [Hz]");
  for (std::size_t k = 1; k < c.header.size(); ++k) {
    if (c.header[k][0] != sense) continue;
    for (std::size_t i = 0; i + 1 < c.rows.size(); ++i) {
      const double s0 = c.num(i, "speed [rpm]"), s1 = c.num(i + 1, "speed [rpm]");
      if (s < s0 || s > s1 || c.rows[i][k].empty() || c.rows[i + 1][k].empty()) continue;
      const double f0 = std::stod(c.rows[i][k]), f1 = std::stod(c.rows[i + 1][k]);
      if (std::fabs(f0 + (f1 - f0) * (s - s0) / (s1 - s0) - f) <= 0.02 * f) return true;
    }
  }
  return false;
}

TEST(Figures, CampbellCurvesOrderLinesAndCrossingsAreTheResults) {
  const fs::path d = runWithReport("tonnesen_lund", "campbell", kCampbellStudy);
  expectImages(d, "campbell", {"speed [rpm]", "whirl frequency [Hz]", "forward 1", "backward 1", "forward whirl crossings",
                               "backward whirl crossings"});
  const Csv c = readCsv(d / "campbell.csv");
  const auto b = readDat(d / "figures" / "campbell.dat");
  ASSERT_EQ(b.size(), c.header.size() - 1 + 2 + 2) << "6 curves, 2 order lines, forward and backward crossings";
  for (std::size_t k = 1; k < c.header.size(); ++k) {
    // NaN cells (mode left the window) are gaps: compare only the finite ones
    const std::string h = c.header[k];
    expectBlockIsCsv(b[k - 1], c, "speed [rpm]", h, [&](std::size_t r) { return !c.rows[r][k].empty(); });
    EXPECT_EQ(b[k - 1].title, std::string(h[0] == 'F' ? "forward " : "backward ") + h.substr(1, 1));
  }
  for (int o = 1; o <= 2; ++o) {
    const Block& line = b[c.header.size() - 2 + std::size_t(o)];
    EXPECT_EQ(line.title, std::to_string(o) + "x order");
    for (std::size_t i = 0; i < line.x.size(); ++i) expectNear(line.y[i], o * line.x[i] / 60.0, "order line");
    EXPECT_LE(line.y.back(), 800.0 * (1 + 1e-12)) << "order line clipped to the frequency window";
  }
  // issue 15 item 7: the crossings drawn are those of the drawn curves (modes = 3) inside the
  // window; the table also holds the 1x backward crossing of the 4th mode (26379 rpm, 440 Hz)
  const Csv x = readCsv(d / "campbell_crossings.csv");
  std::size_t undrawn = 0;
  for (std::size_t r = 0; r < x.rows.size(); ++r)
    undrawn += x.num(r, "frequency [Hz]") <= 800.0 && !crossingOnACurve(c, x, r);
  EXPECT_GE(undrawn, 1u) << "the run has a crossing of a mode not drawn inside the window";
  for (const std::string whirl : {"forward", "backward"}) {
    const Block& circles = b[c.header.size() + 1 + (whirl == "forward" ? 0 : 1)];
    EXPECT_EQ(circles.title, whirl + " whirl crossings");
    expectBlockIsCsv(circles, x, "speed [rpm]", "frequency [Hz]", [&](std::size_t r) {
      return x.text(r, "whirl") == whirl && x.num(r, "frequency [Hz]") <= 800.0 && crossingOnACurve(c, x, r);
    });
  }
  // labels: the 1x forward crossings (critical speeds) in rpm; no backward crossing labelled
  const std::string gp = slurp(d / "figures" / "campbell.gp");
  std::size_t labels = 0;
  for (std::size_t p = gp.find("set label '"); p != std::string::npos; p = gp.find("set label '", p + 1)) ++labels;
  std::size_t critical = 0;
  for (std::size_t r = 0; r < x.rows.size(); ++r) {
    if (x.num(r, "order [-]") != 1.0 || x.num(r, "frequency [Hz]") > 800.0 || !crossingOnACurve(c, x, r)) continue;
    char rpm[32];
    std::snprintf(rpm, sizeof rpm, "set label '%.5g rpm'", x.num(r, "speed [rpm]"));
    const bool forward = x.text(r, "whirl") == "forward";
    critical += forward;
    EXPECT_EQ(gp.find(rpm) != std::string::npos, forward) << rpm << (forward ? " missing" : " labels a backward crossing");
  }
  EXPECT_EQ(labels, critical) << "one label per 1x forward crossing";
  EXPECT_EQ(critical, 3u) << "modes 1, 2, 3 cross the 1x line in forward whirl";
}

TEST(Figures, CampbellColoursTheDampedModesOfTheRunByDampingRatio) {
  const fs::path d = runWithReport("jeffcott_damped", "campbell_damped", kCampbellDampedStudy);
  expectImages(d, "campbell", {"damping ratio zeta [-]"});
  const Csv c = readCsv(d / "damped_modes.csv");
  const auto b = readDat(d / "figures" / "campbell.dat");
  const Block& dots = b.back();
  EXPECT_EQ(dots.title, "damped modes, |s| / 2pi (colour: damping ratio)");
  expectBlockIsCsv(dots, c, "speed [rpm]", "|s| / 2pi [Hz]", every);
  EXPECT_NE(slurp(d / "figures" / "campbell.gp").find("damped modes: |s| / 2pi [Hz]"), std::string::npos)
      << "the frequency axis says which quantity the dots are";
  ASSERT_EQ(dots.z.size(), c.rows.size());
  for (std::size_t r = 0; r < c.rows.size(); ++r) expectNear(dots.z[r], c.num(r, "zeta [-]"), "colour = zeta");
  EXPECT_NE(slurp(d / "figures" / "campbell.gp").find("using 1:2:3 with points pt 7 ps 1.6 palette"), std::string::npos);
  // issue 15 item 7: the colour box and the legend beside it left the plot a third of the
  // figure's width; the speed axis (0 to 6000 rpm, its first and last tick labels) spans at
  // least 60 % of it now
  const std::string svg = slurp(d / "figures" / "campbell.svg");
  const auto ticks = tickLabels(svg, 'x');
  ASSERT_GE(ticks.size(), 2u);
  double lo = ticks.front().x, hi = lo;
  for (const auto& t : ticks) lo = std::min(lo, t.x), hi = std::max(hi, t.x);
  const auto v = svg.find("viewBox=\"0 0 ");
  ASSERT_NE(v, std::string::npos);
  const double width = std::strtod(svg.c_str() + v + 13, nullptr);
  EXPECT_GE(hi - lo, 0.6 * width) << "plot width " << hi - lo << " of " << width;
  expectDistinctTicks(svg, 'c', "campbell colour box");
}

TEST(Figures, ModeShapesPassThroughTheStationResultsAndMarkTheSupports) {
  const fs::path d = runWithReport("overhung_disk", "overhung");
  expectImages(d, "mode_shapes_1", {"z [in]", "F1", "disks"});
  expectImages(d, "critical_speed_shapes", {"z [in]"});
  const Csv c = readCsv(d / "mode_shapes.csv");
  // issue 15 item 6: a backward mode with the frequency and station values of the forward mode
  // of the same number (at 0 rpm; to 1e-9 here) is drawn once, not as a second identical curve
  auto rowsOf = [&](double speed, const std::string& whirl, const std::string& mode) {
    std::vector<std::size_t> r;
    for (std::size_t i = 0; i < c.rows.size(); ++i)
      if (c.num(i, "speed [rpm]") == speed && c.text(i, "whirl") == whirl && c.text(i, "mode") == mode) r.push_back(i);
    return r;
  };
  auto difference = [&](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
    if (a.size() != b.size() || a.empty()) return 1.0;
    double most = std::fabs(c.num(a[0], "frequency [Hz]") / c.num(b[0], "frequency [Hz]") - 1.0);
    for (std::size_t i = 0; i < a.size(); ++i)
      for (const char* h : {"deflection [-]", "slope [rad/in]"})
        most = std::max(most, std::fabs(c.num(a[i], h) - c.num(b[i], h)));
    return most;
  };
  std::vector<double> speeds;
  for (std::size_t r = 0; r < c.rows.size(); ++r)
    if (std::find(speeds.begin(), speeds.end(), c.num(r, "speed [rpm]")) == speeds.end()) speeds.push_back(c.num(r, "speed [rpm]"));
  ASSERT_GE(speeds.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    // blocks: (curve, station points) per distinct shape at the speed, then the disks
    const std::string name = "mode_shapes_" + std::to_string(k + 1);
    const auto b = readDat(d / "figures" / (name + ".dat"));
    std::vector<std::pair<std::string, std::string>> modes;  // (whirl, mode) of each curve drawn
    std::vector<std::string> titles;
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      if (c.num(r, "speed [rpm]") != speeds[k]) continue;
      const auto m = std::make_pair(c.text(r, "whirl"), c.text(r, "mode"));
      if (std::find(modes.begin(), modes.end(), m) != modes.end()) continue;
      const double twin = difference(rowsOf(speeds[k], m.first, m.second), rowsOf(speeds[k], "forward", m.second));
      if (m.first == "backward" && twin <= 1e-9) {  // the forward curve stands for both
        const auto f = std::find(modes.begin(), modes.end(), std::make_pair(std::string("forward"), m.second));
        ASSERT_NE(f, modes.end());
        titles[std::size_t(f - modes.begin())] = "F" + m.second + " = B" + m.second;
        continue;
      }
      if (m.first == "backward") {
        EXPECT_GT(twin, 1e-3) << name << ": B" << m.second << " differs visibly from F" << m.second;
      }
      modes.push_back(m);
      titles.push_back((m.first == "forward" ? "F" : "B") + m.second);
    }
    ASSERT_EQ(b.size(), 2 * modes.size() + 1) << name;
    EXPECT_EQ(modes.size(), k == 0 ? 2u : 4u) << name << (k == 0 ? ": 0 rpm, F = B" : ": gyroscopic, F and B differ");
    for (std::size_t i = 0; i < modes.size(); ++i) {
      auto keep = [&](std::size_t r) {
        return c.num(r, "speed [rpm]") == speeds[k] && c.text(r, "whirl") == modes[i].first && c.text(r, "mode") == modes[i].second;
      };
      expectBlockIsCsv(b[2 * i + 1], c, "z [in]", "deflection [-]", keep);
      EXPECT_EQ(b[2 * i].title.substr(0, titles[i].size() + 1), titles[i] + " ") << name;
      EXPECT_EQ(b[2 * i].title.find("both whirl senses") != std::string::npos, titles[i].find('=') != std::string::npos)
          << b[2 * i].title;
      // the drawn curve goes through every station value (16 segments per station interval)
      const Block& curve = b[2 * i];
      const Block& st = b[2 * i + 1];
      for (std::size_t s = 0; s < st.x.size(); ++s) {
        expectNear(curve.x[16 * s], st.x[s], "curve at station z");
        expectNear(curve.y[16 * s], st.y[s], "curve at station deflection");
      }
    }
    expectNear(b.back().x.front(), 28.0, "the disk at station 3 (z = 28 in)");
  }
  const std::string gp = slurp(d / "figures" / "mode_shapes_1.gp");
  EXPECT_NE(gp.find("set arrow from 0, graph 0"), std::string::npos) << "support at station 1";
  EXPECT_NE(gp.find("set arrow from 20, graph 0"), std::string::npos) << "support at station 2";
}

TEST(Figures, TorsionalShapesResponseAndHolzerListingAreTheResults) {
  const fs::path d = runWithReport("torsion_two_disk", "torsion");
  expectImages(d, "torsional_mode_shapes", {"twist"});
  expectImages(d, "torsional_response", {"frequency [Hz]"});
  expectImages(d, "holzer_listing", {"end torque"});
  const Csv m = readCsv(d / "torsional_mode_shapes.csv");
  const auto bm = readDat(d / "figures" / "torsional_mode_shapes.dat");
  ASSERT_EQ(bm.size(), 1u);
  expectBlockIsCsv(bm[0], m, "z [in]", "twist [-]", every);
  const Csv h = readCsv(d / "holzer_listing.csv");
  const auto bh = readDat(d / "figures" / "holzer_listing.dat");
  ASSERT_EQ(bh.size(), 2u);
  expectBlockIsCsv(bh[0], h, "frequency [Hz]", "end torque [lbf*in/rad]", every);
  expectBlockIsCsv(bh[1], h, "frequency [Hz]", "end torque [lbf*in/rad]",
                   [&](std::size_t r) { return !h.text(r, "sign change").empty(); });
  const Csv t = readCsv(d / "torsional_response.csv");
  const auto bt = readDat(d / "figures" / "torsional_response.dat");
  ASSERT_FALSE(bt.empty());
  expectBlockIsCsv(bt[0], t, "frequency [Hz]", "twist / torque [rad/(lbf*in)]",
                   [&](std::size_t r) { return t.text(r, "load station") == t.text(0, "load station") &&
                                               t.text(r, "station") == t.text(0, "station"); },
                   absolute);
}

TEST(Figures, UnbalanceBodePolarOrbitsAndStabilityAreTheResults) {
  const fs::path d = runWithReport("jeffcott_damped", "jeffcott_damped");
  for (const char* n : {"unbalance_response_bode_amplitude", "unbalance_response_bode_phase",
                        "unbalance_response_polar", "unbalance_response_orbits", "unbalance_response_bearing_forces",
                        "stability_damping_ratio", "stability_log_decrement", "damped_modes_orbits"})
    expectImages(d, n, {});
  const Csv c = readCsv(d / "unbalance_response.csv");
  std::vector<std::string> stations;
  for (std::size_t r = 0; r < c.rows.size(); ++r)
    if (std::find(stations.begin(), stations.end(), c.text(r, "station")) == stations.end())
      stations.push_back(c.text(r, "station"));
  const auto amp = readDat(d / "figures" / "unbalance_response_bode_amplitude.dat");
  const auto ph = readDat(d / "figures" / "unbalance_response_bode_phase.dat");
  const auto po = readDat(d / "figures" / "unbalance_response_polar.dat");
  ASSERT_EQ(amp.size(), stations.size() + 1) << "a curve per station and the peaks";
  for (std::size_t s = 0; s < stations.size(); ++s) {
    auto keep = [&](std::size_t r) { return c.text(r, "station") == stations[s]; };
    expectBlockIsCsv(amp[s], c, "speed [rpm]", "major [m]", keep);
    expectBlockIsCsv(ph[s], c, "speed [rpm]", "phase [deg]", keep);
    const Block& p = po[2 * s + 1];  // (start marker, curve) per station
    std::size_t k = 0;
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      if (!keep(r)) continue;
      const double a = c.num(r, "major [m]"), q = c.num(r, "phase [deg]") * M_PI / 180.0;
      EXPECT_NEAR(p.x[k], a * std::cos(q), 1e-12 * a);
      EXPECT_NEAR(p.y[k], a * std::sin(q), 1e-12 * a);
      ++k;
    }
  }
  expectBlockIsCsv(amp.back(), readCsv(d / "unbalance_response_peaks.csv"), "speed [rpm]", "amplitude (major) [m]", every);
  // orbits: the largest radius of each ellipse is the major semi-axis of some station's peak row
  const auto orb = readDat(d / "figures" / "unbalance_response_orbits.dat");
  ASSERT_EQ(orb.size(), stations.size()) << "one peak speed (all stations peak together)";
  for (const Block& e : orb) {
    double rmax = 0.0;
    for (std::size_t i = 0; i < e.x.size(); ++i) rmax = std::max(rmax, std::hypot(e.x[i], e.y[i]));
    bool found = false;
    for (std::size_t r = 0; r < c.rows.size(); ++r) found |= std::fabs(c.num(r, "major [m]") - rmax) <= 1e-9 * rmax;
    EXPECT_TRUE(found) << e.title << ": radius " << rmax << " is no major semi-axis of the results";
  }
  const Csv dm = readCsv(d / "damped_modes.csv");
  const auto z = readDat(d / "figures" / "stability_damping_ratio.dat");
  const auto ld = readDat(d / "figures" / "stability_log_decrement.dat");
  ASSERT_EQ(z.size(), 1u) << "one window, forward whirl";
  expectBlockIsCsv(z[0], dm, "speed [rpm]", "zeta [-]", every);
  expectBlockIsCsv(ld[0], dm, "speed [rpm]", "log decrement [-]", every);
}

TEST(Figures, AsynchronousResponseIsDrawnVersusFrequency) {
  const fs::path d = runWithReport("jeffcott_damped", "asynchronous",
                                   "[analysis]\nrun = asynchronous_response\n[asynchronous_response]\nspeed_rpm = 3000\n"
                                   "f_min_hz = 5\nf_max_hz = 60\npoints = 60\nforce_stations = 3\nforces = 1, 0, 0, 0\n");
  expectImages(d, "asynchronous_response_bode_amplitude", {"frequency [Hz]"});
  const Csv c = readCsv(d / "asynchronous_response.csv");
  const auto amp = readDat(d / "figures" / "asynchronous_response_bode_amplitude.dat");
  expectBlockIsCsv(amp[0], c, "frequency [Hz]", "major [m]",
                   [&](std::size_t r) { return c.text(r, "station") == c.text(0, "station"); });
}

TEST(Figures, LevelOneDeterminantsAndTheirSignChangesAreTheResults) {
  const fs::path d = runWithReport("tonnesen_lund", "level1",
                                   "[analysis]\nrun = level1_listing\n[level1_listing]\nf_max_hz = 2000\npoints = 80\n");
  expectImages(d, "level1_listing", {"log10 |D|", "sign change"});
  const Csv c = readCsv(d / "level1_listing.csv");
  const auto b = readDat(d / "figures" / "level1_listing.dat");
  std::size_t k = 0;
  for (const std::string dd : {"D+", "D-"}) {
    ASSERT_LT(k, b.size());
    expectBlockIsCsv(b[k++], c, "frequency [Hz]", "log10|" + dd + "| [-]", every);
    auto change = [&](std::size_t r) { return r > 0 && c.text(r, dd + " sign") != c.text(r - 1, dd + " sign"); };
    bool any = false;
    for (std::size_t r = 0; r < c.rows.size(); ++r) any |= change(r);
    if (any) expectBlockIsCsv(b[k++], c, "frequency [Hz]", "log10|" + dd + "| [-]", change);
  }
  EXPECT_EQ(k, b.size());
  EXPECT_GE(b.size(), 3u) << "the listing has sign changes to mark";
}

TEST(Figures, IsolatorTransmissibilityPsdShockHistoryAndSrsAreTheResults) {
  const fs::path d = runWithReport("irvine_appendix_a", "irvine");
  for (const char* n : {"transmissibility_x", "random_psd", "half_sine_history", "half_sine_srs", "arbitrary_srs"})
    expectImages(d, n, {"accel"});
  const struct {
    const char* figure;
    const char* csv;
    const char* x;
    std::vector<std::string> y;
  } cases[] = {
      {"transmissibility_x", "transmissibility_x.csv", "frequency [Hz]", {"accel x [G/G]", "accel y [G/G]"}},
      {"random_psd", "random_psd.csv", "frequency [Hz]", {"input [G^2/Hz]", "accel x [G^2/Hz]", "accel y [G^2/Hz]"}},
      {"half_sine_history", "half_sine_history.csv", "time [s]", {"base accel [G]", "accel x [G]", "accel y [G]"}},
      {"half_sine_srs", "half_sine_srs.csv", "frequency [Hz]",
       {"input + [G]", "input - [G]", "input maximax [G]", "CG x maximax [G]", "CG y maximax [G]"}},
  };
  for (const auto& k : cases) {
    const Csv c = readCsv(d / k.csv);
    const auto b = readDat(d / "figures" / (std::string(k.figure) + ".dat"));
    ASSERT_EQ(b.size(), k.y.size()) << k.figure << ": zero channels (z, rotations) are left out";
    for (std::size_t i = 0; i < k.y.size(); ++i) expectBlockIsCsv(b[i], c, k.x, k.y[i], every);
  }
}

TEST(Report, IsOneSelfContainedFileWithEverySectionFigureAndTable) {
  const fs::path d = runWithReport("jeffcott_damped", "jeffcott_damped");
  const std::string html = slurp(d / "report.html");
  ASSERT_FALSE(html.empty());
  for (const char* id : {"model", "run", "warnings", "figures", "tables"})
    EXPECT_NE(html.find(std::string("<section id='") + id + "'"), std::string::npos) << id;
  EXPECT_EQ(html.find("<script"), std::string::npos) << "no scripts";
  for (const char* ext : {"src='http", "href='http", "src=\"http", "href=\"http", "url(http", "@import"})
    EXPECT_EQ(html.find(ext), std::string::npos) << "external reference " << ext;
  EXPECT_NE(html.find("aria-label='rotor drawing'"), std::string::npos);
  std::size_t images = 0;
  for (std::size_t p = html.find("data:image/svg+xml;base64,"); p != std::string::npos;
       p = html.find("data:image/svg+xml;base64,", p + 1))
    ++images;
  std::size_t svgs = 0;
  for (const auto& e : fs::directory_iterator(d / "figures")) svgs += e.path().extension() == ".svg";
  EXPECT_EQ(images, svgs) << "every figure embedded";
  for (const auto& e : fs::directory_iterator(d)) {
    if (e.path().extension() != ".csv") continue;
    EXPECT_NE(html.find("id='table-" + e.path().stem().string() + "'"), std::string::npos) << e.path();
  }
  EXPECT_NE(html.find("seed_newton"), std::string::npos) << "plugin keys";
  EXPECT_NE(html.find("whirl_version"), std::string::npos);
}

TEST(MissingGnuplot, ClearMessageAndTheResultsAreStillWritten) {
  const fs::path d = scratch() / "no_gnuplot";
  const Result r = shell(std::string(WHIRL_EXE) + " run " + model("jeffcott") + " -o " + d.string() +
                         " --report --gnuplot /nonexistent/gnuplot");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("'/nonexistent/gnuplot' is not an executable file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gnuplot-nox"), std::string::npos) << "says how to get it: " << r.err;
  EXPECT_TRUE(fs::exists(d / "results.json"));
  EXPECT_TRUE(fs::exists(d / "critical_speeds.csv"));
  EXPECT_FALSE(fs::exists(d / "figures" / "mode_shapes_1.svg"));
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("no figures drawn"), std::string::npos) << "the report is written and says why it has no figures";

  const fs::path e = scratch() / "no_gnuplot_on_path";
  const Result p = shell("env PATH=/nonexistent " + std::string(WHIRL_EXE) + " run " + model("jeffcott") + " -o " +
                         e.string() + " --figures");
  EXPECT_EQ(p.code, 1) << p.err;
  EXPECT_NE(p.err.find("'gnuplot' was not found on PATH (/nonexistent)"), std::string::npos) << p.err;
  EXPECT_TRUE(fs::exists(e / "results.json"));
  EXPECT_TRUE(fs::exists(e / "natural_frequencies.csv"));
}

TEST(Figures, CompareErrorVersusRefinementIsTheComparison) {
  const fs::path d = scratch() / "compare";
  const std::string src = WHIRL_SOURCE_DIR;
  const Result run = shell(std::string(WHIRL_EXE) + " compare " + model("uniform_shaft_rigid") +
                           " --vary element.model=myklestad_lumped --vary element.subdivisions=2,4,8 --exact " + src +
                           "/models/studies/lumped_vs_distributed/uniform_shaft_exact.csv -o " + d.string());
  ASSERT_EQ(run.code, 0) << run.err;
  const Result r = shell(std::string(WHIRL_EXE) + " report " + d.string());
  ASSERT_EQ(r.code, 0) << r.err;
  expectImages(d, "compare_element_subdivisions", {"element.subdivisions", "mode 1"});
  const Csv c = readCsv(d / "compare.csv");
  const auto b = readDat(d / "figures" / "compare_element_subdivisions.dat");
  std::vector<std::string> quantities;
  for (std::size_t i = 0; i < c.rows.size(); ++i)
    if (std::find(quantities.begin(), quantities.end(), c.text(i, "quantity")) == quantities.end())
      quantities.push_back(c.text(i, "quantity"));
  ASSERT_EQ(b.size(), quantities.size()) << "one line per compared quantity (mode)";
  for (std::size_t q = 0; q < quantities.size(); ++q) {
    EXPECT_NE(quantities[q].find(b[q].title), std::string::npos) << b[q].title << " names " << quantities[q];
    expectBlockIsCsv(b[q], c, "element.subdivisions", "relative difference [-]",
                     [&](std::size_t i) { return c.text(i, "quantity") == quantities[q] && c.text(i, "status") == "ok"; },
                     absolute);
  }
}

TEST(ReportCommand, RedrawsFromAResultsFolderAndRejectsAMissingOne) {
  const fs::path d = runWithReport("torsion_two_disk", "torsion");
  const fs::path out = scratch() / "torsion_again.html";
  const Result r = shell(std::string(WHIRL_EXE) + " report " + d.string() + " -o " + out.string() + " --pdf");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(d / "figures" / "holzer_listing.pdf"));
  const Result bad = shell(std::string(WHIRL_EXE) + " report " + (scratch() / "nowhere").string());
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("results.json: cannot read"), std::string::npos) << bad.err;
}

TEST(Figures, EveryAnalysisInstanceGetsItsOwnFigures) {
  // issue 15 item 15: figures looked their tables up by exact name and drew nothing for
  // unbalance_response@low; each instance now draws from its own tables
  const fs::path d = runWithReport("jeffcott_damped", "instances",
                                   "[analysis]\nrun = unbalance_response@low, unbalance_response@high\n"
                                   "[unbalance_response]\npoints = 40\nstations = 3\namounts = 200\nunit = g*mm\n"
                                   "phases_deg = 0\n[unbalance_response@low]\nrpm_min = 300\nrpm_max = 1500\n"
                                   "[unbalance_response@high]\nrpm_min = 1500\nrpm_max = 6000\n");
  for (const std::string label : {"@low", "@high"}) {
    for (const std::string n : {"unbalance_response_bode_amplitude", "unbalance_response_bode_phase",
                                "unbalance_response_polar", "unbalance_response_bearing_forces"})
      expectImages(d, n + label, {});
    const Csv c = readCsv(d / ("unbalance_response" + label + ".csv"));
    const auto amp = readDat(d / "figures" / ("unbalance_response_bode_amplitude" + label + ".dat"));
    ASSERT_GE(amp.size(), 1u);
    const std::string first = c.text(0, "station");  // the first station's curve comes first
    expectBlockIsCsv(amp[0], c, "speed [rpm]", "major [m]", [&](std::size_t r) { return c.text(r, "station") == first; });
    ASSERT_FALSE(amp[0].x.empty());
    EXPECT_DOUBLE_EQ(amp[0].x.front(), label == "@low" ? 300.0 : 1500.0) << "the instance's own speeds";
    EXPECT_DOUBLE_EQ(amp[0].x.back(), label == "@low" ? 1500.0 : 6000.0);
  }
  EXPECT_FALSE(fs::exists(d / "figures" / "unbalance_response_bode_amplitude.svg")) << "no unlabelled copy";
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("id='figure-unbalance_response_bode_amplitude@low'"), std::string::npos);
  EXPECT_NE(html.find("id='figure-unbalance_response_bode_amplitude@high'"), std::string::npos);
}

TEST(Report, WeightsAndMassesUseTheModelsGravity) {
  // issue 15 item 8: the HTML summary converted weights with standard gravity (a 40-lb disk of a
  // model with gravity = 386.4 in/s^2 was shown as 39.9678 lb) while the text report used the model's
  const fs::path m = scratch() / "gravity_model.toml";
  std::ofstream(m) << "[model]\nname = \"gravity\"\nunits = \"us\"\ngravity = 386.4\n"
                      "[[material]]\ndensity = 0.283\nelastic_modulus = 30e6\nshear_modulus = 11.5e6\n"
                      "[[segment]]\nlength = 10.0\nouter_diameter = 2.0\ncount = 2\n"
                      "[[disk]]\nname = \"wheel\"\nstation = 2\nweight = 40.0\n"
                      "[[bearing]]\nstation = 1\nmodel = \"linear\"\nk = 1e5\n[[bearing]]\nstation = 3\nmodel = \"linear\"\nk = 1e5\n";
  const fs::path d = scratch() / "gravity";
  const Result r = shell(std::string(WHIRL_EXE) + " run " + m.string() + " -o " + d.string() +
                         " --report --set natural_frequencies.f_max_hz=500");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("<td>wheel</td><td>2</td><td>40</td>"), std::string::npos) << "the disk as given: 40 lb";
  // the total weight: 0.283 lb/in^3 * 20 in * pi (1 in)^2 + 40 lb, the same in the text report and the HTML
  const double total = 0.283 * 20.0 * M_PI + 40.0;
  const auto shown = [](const std::string& text, const std::string& after) {
    const auto p = text.find(after);
    return p == std::string::npos ? -1.0 : std::strtod(text.c_str() + p + after.size(), nullptr);
  };
  EXPECT_NEAR(shown(html, "total mass "), total, 1e-4 * total) << "HTML";
  EXPECT_NEAR(shown(r.out, "total mass "), total, 1e-4 * total) << "text report";
}

TEST(Figures, TickLabelsTellEveryTickApartOnAnyRange) {
  // issue 15 item 4: gnuplot's default label format ('% h', 6 digits) repeated labels on narrow
  // ranges (nine y labels "0.0109772" on the Jeffcott rotor's damping ratio, constant but for
  // round-off in the 15th digit) and labelled no tick on a log axis inside one decade
  struct Case {
    std::string name;
    std::vector<double> x, y;
    bool log = false;
  };
  const std::vector<Case> cases = {
      {"ticks_round_off", {0, 3000}, {0.010977186407162906, 0.010977186407177509}},
      {"ticks_narrow", {0, 1}, {0.008, 0.008 + 2e-8}},  // 2.5e-6 of the value: 7 digits needed
      {"ticks_issue_range", {0, 1, 2}, {0.007988, 0.00801, 0.008012}},
      {"ticks_offset", {0, 1}, {1e6 + 0.5, 1e6 + 3.5}},
      {"ticks_negative", {-3e-5, 2e-5}, {-1.00001, -1.00003}},
      {"ticks_tiny", {0, 1}, {3e-7, 9e-6}},
      {"ticks_log_one_decade", {20, 30}, {2.1e-5, 2.9e-5}, true},
      {"ticks_log_two_decades", {5, 600}, {1e-3, 5e2}, true},
  };
  const fs::path dir = scratch() / "ticks";
  whirl::report::GnuplotOptions options;
  options.png = false;
  for (const auto& c : cases) {
    whirl::Figure f;
    f.name = c.name;
    f.title = c.name;
    f.xlabel = "x [-]";
    f.ylabel = "y [-]";
    f.logx = f.logy = c.log;
    f.series.push_back(whirl::Series{"data", c.x, c.y, "linespoints", {}});
    whirl::report::renderFigure(f, dir.string(), options);
    const std::string svg = slurp(dir / (c.name + ".svg"));
    expectDistinctTicks(svg, 'x', c.name);
    expectDistinctTicks(svg, 'y', c.name);
    // the labelled ticks span the data
    const auto y = tickLabels(svg, 'y');
    ASSERT_FALSE(y.empty()) << c.name;
    const auto [lo, hi] = std::minmax_element(c.y.begin(), c.y.end());
    double ylo = y.front().value, yhi = y.front().value;
    for (const auto& l : y) ylo = std::min(ylo, l.value), yhi = std::max(yhi, l.value);
    EXPECT_LE(ylo, *hi) << c.name;
    EXPECT_GE(yhi, *lo) << c.name;
  }
  // the figures of a run: the Jeffcott rotor's damping ratio, the colour box of the Campbell diagram
  const fs::path d = runWithReport("jeffcott_damped", "jeffcott_damped");
  expectDistinctTicks(slurp(d / "figures" / "stability_damping_ratio.svg"), 'y', "stability_damping_ratio");
  expectDistinctTicks(slurp(d / "figures" / "stability_log_decrement.svg"), 'y', "stability_log_decrement");
}

TEST(Figures, AGapInASeriesIsOneBlankLineOfItsDataBlock) {
  // two blank lines end a data block for gnuplot's `index`: a run of missing points written as
  // several blank lines made every later series be read from the wrong block
  whirl::Figure f;
  f.name = "gaps";
  f.title = "gaps";
  f.series.push_back(whirl::Series{"with gaps", {0, 1, 2, 3, 4, 5}, {1, NAN, NAN, 2, 3, NAN}, "lines", {}});
  f.series.push_back(whirl::Series{"after", {0, 1}, {3, 4}, "lines", {}});
  whirl::report::GnuplotOptions options;
  options.png = false;
  const fs::path dir = scratch() / "gaps";
  whirl::report::renderFigure(f, dir.string(), options);
  EXPECT_EQ(slurp(dir / "gaps.dat"), "# series 0: with gaps\n0 1\n\n3 2\n4 3\n\n\n# series 1: after\n0 3\n1 4\n\n\n");
}

TEST(Figures, StabilityDrawsOneCurvePerModeFollowedAcrossSpeeds) {
  // issue 15 item 16: all rows of a window and whirl were one line, zigzagging between its modes
  const fs::path d = tonnesenStability();
  const Csv c = readCsv(d / "damped_modes.csv");
  auto group = [&](std::size_t r) { return c.text(r, "window") + "," + c.text(r, "whirl"); };
  // the curves a reader expects: per window and whirl, the most modes found at one speed
  std::map<std::string, std::map<double, int>> found;
  for (std::size_t r = 0; r < c.rows.size(); ++r) ++found[group(r)][c.num(r, "speed [rpm]")];
  std::size_t curves = 0;
  for (const auto& [g, per_speed] : found) {
    int most = 0;
    for (const auto& [s, n] : per_speed) most = std::max(most, n);
    curves += std::size_t(most);
  }
  ASSERT_EQ(curves, 3u) << "window 1: one mode; window 2: two";
  for (const auto& [figure, value] : {std::pair<std::string, std::string>{"stability_damping_ratio", "zeta [-]"},
                                      {"stability_log_decrement", "log decrement [-]"}}) {
    const auto b = readDat(d / "figures" / (figure + ".dat"));
    const std::string gp = slurp(d / "figures" / (figure + ".gp"));
    ASSERT_EQ(b.size(), curves) << figure << ": one curve per mode";
    std::vector<int> used(c.rows.size(), 0);
    std::size_t singles = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      // each point is one row of the table (speed and value, to the CSV's 17 digits)
      std::vector<std::size_t> rows;
      for (std::size_t i = 0; i < b[k].x.size(); ++i) {
        std::vector<std::size_t> match;
        for (std::size_t r = 0; r < c.rows.size(); ++r)
          if (std::fabs(c.num(r, "speed [rpm]") - b[k].x[i]) <= kSame * std::max(1.0, b[k].x[i]) &&
              std::fabs(c.num(r, value) - b[k].y[i]) <= kSame * std::fabs(c.num(r, value)))
            match.push_back(r);
        ASSERT_EQ(match.size(), 1u) << figure << " '" << b[k].title << "' point " << i << " is no single row";
        rows.push_back(match[0]);
        ++used[match[0]];
      }
      for (std::size_t i = 1; i < rows.size(); ++i) {
        EXPECT_EQ(group(rows[i]), group(rows[0])) << b[k].title << ": one window and whirl";
        EXPECT_GT(c.num(rows[i], "speed [rpm]"), c.num(rows[i - 1], "speed [rpm]")) << b[k].title;
        // followed by nearest |s| / 2pi: no other mode of the group at this speed is nearer
        const double f0 = c.num(rows[i - 1], "|s| / 2pi [Hz]"), f1 = c.num(rows[i], "|s| / 2pi [Hz]");
        for (std::size_t r = 0; r < c.rows.size(); ++r)
          if (r != rows[i] && group(r) == group(rows[0]) && c.num(r, "speed [rpm]") == c.num(rows[i], "speed [rpm]")) {
            EXPECT_LT(std::fabs(f1 - f0), std::fabs(c.num(r, "|s| / 2pi [Hz]") - f0)) << b[k].title;
          }
      }
      EXPECT_NE(b[k].title.find("window " + c.text(rows[0], "window") + ", " + c.text(rows[0], "whirl") + ", mode "),
                std::string::npos)
          << b[k].title;
      if (rows.size() == 1) {  // a mode found once is a marker, not an invisible one-point line
        ++singles;
        EXPECT_NE(gp.find("index " + std::to_string(k) + " using 1:2 with points"), std::string::npos) << b[k].title;
        EXPECT_NEAR(c.num(rows[0], "speed [rpm]"), 4000.0, 1e-9);  // 3999.9999999999995: issue 16 item 7
      }
    }
    EXPECT_EQ(singles, 1u) << "the mode near 99 Hz is in window 2 at 4000 rpm only";
    for (std::size_t r = 0; r < c.rows.size(); ++r) EXPECT_EQ(used[r], 1) << figure << ": row " << r + 2 << " drawn once";
  }
}

/// The damped-mode orbit figures of a run: one per mode at the highest speed, the orbits of its
/// action stations (deflection) with the whirl sense of each in the legend and an arrowhead.
void expectOrbitFiguresPerMode(const fs::path& d, std::size_t expected_modes) {
  const Csv sh = readCsv(d / "damped_modes_shapes.csv");
  const Csv dm = readCsv(d / "damped_modes.csv");
  double top = 0.0;
  for (std::size_t r = 0; r < dm.rows.size(); ++r) top = std::max(top, dm.num(r, "speed [rpm]"));
  std::vector<std::size_t> modes;  // damped_modes rows at the highest speed
  for (std::size_t r = 0; r < dm.rows.size(); ++r)
    if (dm.num(r, "speed [rpm]") == top) modes.push_back(r);
  ASSERT_EQ(modes.size(), expected_modes);
  // the shapes table lists the modes in the order of damped_modes, each action DOF once
  std::vector<std::vector<std::size_t>> blocks;
  std::vector<std::string> seen;
  for (std::size_t r = 0; r < sh.rows.size(); ++r) {
    const std::string at = sh.text(r, "station") + sh.text(r, "dof");
    if (blocks.empty() || std::find(seen.begin(), seen.end(), at) != seen.end() ||
        sh.text(r, "speed [rpm]") != sh.text(blocks.back().front(), "speed [rpm]")) {
      blocks.emplace_back();
      seen.clear();
    }
    blocks.back().push_back(r);
    seen.push_back(at);
  }
  ASSERT_EQ(blocks.size(), dm.rows.size());
  EXPECT_FALSE(fs::exists(d / "figures" / ("damped_modes_orbits_" + std::to_string(modes.size() + 1) + ".svg")));
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const std::string name = modes.size() == 1 ? "damped_modes_orbits" : "damped_modes_orbits_" + std::to_string(k + 1);
    const std::string svg = slurp(d / "figures" / (name + ".svg"));
    char rpm[32];
    std::snprintf(rpm, sizeof rpm, "%.5g rpm", top);
    EXPECT_NE(svg.find(rpm), std::string::npos) << name << ": the speed in the title";
    EXPECT_NE(svg.find(dm.text(modes[k], "whirl")), std::string::npos) << name << ": the mode's whirl in the title";
    const auto b = readDat(d / "figures" / (name + ".dat"));
    const std::string gp = slurp(d / "figures" / (name + ".gp"));
    std::vector<std::size_t> orbits;
    for (std::size_t r : blocks[modes[k]])
      if (sh.text(r, "dof") == "deflection") orbits.push_back(r);
    ASSERT_EQ(b.size(), orbits.size()) << name << ": one orbit per action station";
    std::size_t arrows = 0;
    for (std::size_t p = gp.find("head filled"); p != std::string::npos; p = gp.find("head filled", p + 1)) ++arrows;
    std::size_t senses = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double major = sh.num(orbits[i], "major [-]"), minor = sh.num(orbits[i], "minor [-]");
      double rmax = 0.0, rmin = 1e300, area = 0.0;
      for (std::size_t j = 0; j < b[i].x.size(); ++j) {
        rmax = std::max(rmax, std::hypot(b[i].x[j], b[i].y[j]));
        rmin = std::min(rmin, std::hypot(b[i].x[j], b[i].y[j]));
        if (j + 1 < b[i].x.size()) area += 0.5 * (b[i].x[j] * b[i].y[j + 1] - b[i].x[j + 1] * b[i].y[j]);
      }
      EXPECT_NEAR(rmax, major, 1e-12 * major) << name << " " << b[i].title;
      EXPECT_NEAR(rmin, std::fabs(minor), 1e-12 * major) << name << " " << b[i].title;
      // the signed area (counter-clockwise: forward) of the 96-sided polygon is pi a b to 1e-3
      EXPECT_NEAR(area / M_PI, major * minor, 1e-3 * major * major) << name << " " << b[i].title;
      EXPECT_EQ(b[i].title, "station " + sh.text(orbits[i], "station") + ", " + (minor > 0 ? "forward" : "backward"));
      senses += minor != 0.0;
    }
    EXPECT_EQ(arrows, senses) << name << ": an arrowhead on every orbit that is not a line";
  }
}

TEST(Figures, DampedModeOrbitsArePerModeAtOneSpeedWithTheirWhirlSense) {
  // issue 15 item 5: one figure drew every mode at every speed (30 identical normalised circles
  // for the Jeffcott rotor at five speeds, forward and backward) with a legend wider than the plot
  const fs::path d = runWithReport("jeffcott_damped", "campbell_damped", kCampbellDampedStudy);
  expectOrbitFiguresPerMode(d, 2);  // 6000 rpm: forward and backward
  EXPECT_FALSE(fs::exists(d / "figures" / "damped_modes_orbits.svg")) << "no figure of every mode";
  // anisotropic bearings: ellipses, each with its own sense
  expectOrbitFiguresPerMode(tonnesenStability(), 2);  // 10000 rpm: one mode in each window
}
