// Figures and the HTML report (issue 9): every figure kind is drawn from a bundled model by
// `whirl run ... --report`, is a valid SVG and PNG, and the data gnuplot plotted (the .dat
// file beside each figure) is checked number by number against the CSV results.
// Missing gnuplot: a clear message, exit status 1, and the CSV / JSON results still written.
// (The report in headless Chromium: test_report_browser.cpp, labelled slow.)
#include "FigureTestSupport.hpp"

using namespace whirl_figures_test;
namespace fs = std::filesystem;

namespace {

const char* kCampbellStudy =
    "[analysis]\nrun = campbell\n[campbell]\nrpm_min = 0\nrpm_max = 30000\nspeeds = 25\nf_max_hz = 800\n"
    "orders = 1, 2\nmodes = 3\n";

}  // namespace

TEST(FigureTools, GnuplotAndChromiumAreInstalled) {
  // scripts/bootstrap.sh installs both; a machine without them must not pass silently
  EXPECT_EQ(shell("command -v gnuplot").code, 0) << "gnuplot is missing: run scripts/bootstrap.sh (gnuplot-nox)";
  EXPECT_EQ(shell("command -v chromium").code, 0) << "chromium is missing: run scripts/bootstrap.sh (chromium)";
}

TEST(Figures, CampbellCurvesOrderLinesAndCrossingsAreTheResults) {
  const fs::path d = runWithReport("tonnesen_lund", "campbell", kCampbellStudy);
  expectImages(d, "campbell", {"speed [rpm]", "whirl frequency [Hz]", "forward 1", "backward 1", "critical speeds"});
  const Csv c = readCsv(d / "campbell.csv");
  const auto b = readDat(d / "figures" / "campbell.dat");
  ASSERT_EQ(b.size(), c.header.size() - 1 + 2 + 1) << "6 curves, 2 order lines, crossings";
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
  expectBlockIsCsv(b.back(), readCsv(d / "campbell_crossings.csv"), "speed [rpm]", "frequency [Hz]", every);
}

TEST(Figures, CampbellColoursTheDampedModesOfTheRunByDampingRatio) {
  const fs::path d = runWithReport("jeffcott_damped", "campbell_damped",
                                   "[analysis]\nrun = campbell, damped_modes\n[campbell]\nrpm_min = 0\nrpm_max = 6000\n"
                                   "speeds = 13\nf_max_hz = 60\nmodes = 2\n[damped_modes]\n"
                                   "speeds_rpm = 0, 1500, 3000, 4500, 6000\nwindows_hz = 23, 35\nwhirl = both\n");
  expectImages(d, "campbell", {"damping ratio zeta [-]"});
  const Csv c = readCsv(d / "damped_modes.csv");
  const auto b = readDat(d / "figures" / "campbell.dat");
  const Block& dots = b.back();
  EXPECT_EQ(dots.title, "damped modes (colour: damping ratio)");
  expectBlockIsCsv(dots, c, "speed [rpm]", "frequency [Hz]", every);
  ASSERT_EQ(dots.z.size(), c.rows.size());
  for (std::size_t r = 0; r < c.rows.size(); ++r) expectNear(dots.z[r], c.num(r, "zeta [-]"), "colour = zeta");
  EXPECT_NE(slurp(d / "figures" / "campbell.gp").find("using 1:2:3 with points pt 7 ps 1.6 palette"), std::string::npos);
}

TEST(Figures, ModeShapesPassThroughTheStationResultsAndMarkTheSupports) {
  const fs::path d = runWithReport("overhung_disk", "overhung");
  expectImages(d, "mode_shapes_1", {"z [in]", "F1", "disks"});
  expectImages(d, "critical_speed_shapes", {"z [in]"});
  const Csv c = readCsv(d / "mode_shapes.csv");
  const auto b = readDat(d / "figures" / "mode_shapes_1.dat");
  // blocks: (curve, station points) per whirl and mode at the first speed, then the disks
  std::vector<std::pair<std::string, std::string>> modes;
  for (std::size_t r = 0; r < c.rows.size(); ++r)
    if (c.num(r, "speed [rpm]") == c.num(0, "speed [rpm]")) {
      const auto m = std::make_pair(c.text(r, "whirl"), c.text(r, "mode"));
      if (std::find(modes.begin(), modes.end(), m) == modes.end()) modes.push_back(m);
    }
  ASSERT_EQ(b.size(), 2 * modes.size() + 1);
  for (std::size_t i = 0; i < modes.size(); ++i) {
    auto keep = [&](std::size_t r) {
      return c.num(r, "speed [rpm]") == c.num(0, "speed [rpm]") && c.text(r, "whirl") == modes[i].first &&
             c.text(r, "mode") == modes[i].second;
    };
    expectBlockIsCsv(b[2 * i + 1], c, "z [in]", "deflection [-]", keep);
    // the drawn curve goes through every station value (16 segments per station interval)
    const Block& curve = b[2 * i];
    const Block& st = b[2 * i + 1];
    for (std::size_t s = 0; s < st.x.size(); ++s) {
      expectNear(curve.x[16 * s], st.x[s], "curve at station z");
      expectNear(curve.y[16 * s], st.y[s], "curve at station deflection");
    }
  }
  expectNear(b.back().x.front(), 28.0, "the disk at station 3 (z = 28 in)");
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
