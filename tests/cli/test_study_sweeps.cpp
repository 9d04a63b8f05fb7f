// Speed/frequency groups (seed spec Sec. 3.7) and analysis instances in study files: a list of
// groups must give exactly what separate single-window runs give, and instances must read their
// own section over the shared defaults without overwriting each other's results.
#include <gtest/gtest.h>

#include "whirl/rotor/analyses/DampedTables.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>


#include "StudySupport.hpp"
#include "TestSupport.hpp"
#include "whirl/rotor/Sweep.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace fs = std::filesystem;
using whirl::InputError;
using namespace whirl::test;

namespace {

std::string model(const std::string& name) { return std::string(WHIRL_SOURCE_DIR) + "/models/" + name + "/model.toml"; }

/// Runs `model_name` with the study text `ini` (written to a scratch file); the report is dropped.
RunRecord run(const std::string& model_name, const std::string& ini, const std::vector<std::string>& overrides = {}) {
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path() / ("whirl_sweeps_" + std::to_string(::getpid()) + "_" +
                                                    std::to_string(++counter));
  fs::create_directories(dir);
  const fs::path study = dir / "study.ini";
  std::ofstream(study) << ini;
  RunOptions o;
  o.model_path = model(model_name);
  o.study_path = study.string();
  o.overrides = overrides;
  o.output_dir = (dir / "out").string();
  std::ostringstream report;
  RunRecord r = runStudy(whirl::test::registry(), o, report);
  fs::remove_all(dir);
  return r;
}

const ResultTable& table(const RunRecord& r, const std::string& name) {
  for (const auto& t : r.tables)
    if (t.name == name) return t;
  throw std::runtime_error("no table " + name);
}

double num(const Cell& c) { return std::holds_alternative<double>(c) ? std::get<double>(c) : double(std::get<long>(c)); }

/// Column `col` of every row of `t` whose column `key_col` equals `key` (all rows if key_col < 0).
std::vector<double> column(const ResultTable& t, std::size_t col, int key_col = -1, const std::string& key = "") {
  std::vector<double> v;
  for (const auto& row : t.rows)
    if (key_col < 0 || std::get<std::string>(row[std::size_t(key_col)]) == key) v.push_back(num(row[col]));
  return v;
}

/// Every number of `a` equals the one of `b` (same shape), column by column.
void expectSameNumbers(const ResultTable& a, const ResultTable& b) {
  ASSERT_EQ(a.rows.size(), b.rows.size()) << a.name;
  for (std::size_t i = 0; i < a.rows.size(); ++i)
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
      if (std::holds_alternative<std::string>(a.rows[i][c])) continue;
      if (std::isnan(num(a.rows[i][c])) && std::isnan(num(b.rows[i][c]))) continue;  // both blank
      EXPECT_DOUBLE_EQ(num(a.rows[i][c]), num(b.rows[i][c])) << a.name << " row " << i << " " << a.columns[c].name;
    }
}

Settings settingsOf(const std::string& ini) {
  const fs::path f = fs::temp_directory_path() / ("whirl_sweeps_settings_" + std::to_string(::getpid()) + ".ini");
  std::ofstream(f) << ini;
  Settings s;
  s.loadIni(f.string());
  fs::remove(f);
  return s;
}

/// The window of section [a] of `ini`, its keys validated as an analysis declares them.
whirl::Sweep sweepOf(const std::string& ini, whirl::SweepAxis axis, const whirl::SweepDefaults& d) {
  const Settings s = settingsOf(ini);
  whirl::ParamSchema schema;
  whirl::declareSweep(schema, axis, d);
  return whirl::readSweep(schema.validate(s.section("a"), whirl::Units(), "study [a]"), "a", axis, d);
}

}  // namespace

TEST(Sweep, SingleWindowIsTheClassicGrid) {
  const whirl::Sweep sw = sweepOf("[a]\nrpm_min = 1000\nrpm_max = 8000\npoints = 5\n", whirl::SweepAxis::Speed,
                                  {40, "geometric", -1.0, "points", "spacing"});
  ASSERT_EQ(sw.groups.size(), 1u);
  const auto p = sw.points();
  const auto ref = whirl::makeGrid(whirl::rpmToRadPerSec(1000), whirl::rpmToRadPerSec(8000), 5, whirl::GridSpacing::Geometric);
  ASSERT_EQ(p.size(), ref.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_DOUBLE_EQ(p[i], ref[i]);
}

TEST(Sweep, GroupsAreGeometricWithinEachGroupAndMergedInOrder) {
  // seed Sec. 3.7: x_i = x_lo r^(i-1), r = (x_hi/x_lo)^(1/(n-1)); overlapping groups share points once
  const whirl::Sweep sw = sweepOf("[a]\nfrequency_groups_hz = 90:110:3, 10:40:4, 100:120:3\n", whirl::SweepAxis::Frequency,
                                  {40, "geometric", 1.0, "points", "spacing"});
  ASSERT_EQ(sw.groups.size(), 3u);
  const double hz = whirl::hzToRadPerSec(1.0);
  const auto g2 = sw.grid(1);
  ASSERT_EQ(g2.size(), 4u);
  const double r = std::cbrt(4.0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(g2[std::size_t(i)] / hz, 10.0 * std::pow(r, i), 1e-12);
  const auto all = sw.points();
  EXPECT_EQ(all.size(), 10u);  // 3 + 4 + 3 distinct points (the groups overlap but share no point)
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1], all[i]);
  EXPECT_NEAR(sw.upper() / hz, 120.0, 1e-12);
}

TEST(Sweep, MalformedGroupsAreNamed) {
  auto err = [](const std::string& ini) {
    try {
      sweepOf(ini, whirl::SweepAxis::Speed, {40, "geometric", -1.0, "points", "spacing"});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(err("[a]\nspeed_groups_rpm = 4000:5000\n").find("'4000:5000' is not lower:upper:points"), std::string::npos);
  EXPECT_NE(err("[a]\nspeed_groups_rpm = 4000:x:5\n").find("'4000:x:5'"), std::string::npos);
  EXPECT_NE(err("[a]\nspeed_groups_rpm = 4000:5000:2.5\n").find("points must be a whole number"), std::string::npos);
  EXPECT_NE(err("[a]\nspeed_groups_rpm = 5000:4000:5\n").find("group 1"), std::string::npos);
  EXPECT_NE(err("[a]\nspeed_groups_rpm = 4000:5000:5\nrpm_min = 100\n").find("gives both speed_groups_rpm and rpm_min"),
            std::string::npos);
  EXPECT_NE(err("[a]\nspeed_groups_rpm = 4000:5000:5\npoints = 9\n").find("and points"), std::string::npos);
  EXPECT_NE(err("[a]\nrpm_max = 5000\n").find("missing key 'a.rpm_min'"), std::string::npos);
}

TEST(Settings, SectionsAreRawParametersWithTheirOrigin) {
  Settings s = settingsOf("[u]\nx = 1\ny = 2\n[u@b]\ny = 3\nz = 4\n");
  const auto raw = s.section("u", {"x"});
  EXPECT_EQ(raw.count("x"), 0u);
  EXPECT_EQ(raw.at("y").text, "2");
  EXPECT_NE(raw.at("y").origin.find("key 'u.y'"), std::string::npos) << raw.at("y").origin;
  EXPECT_EQ(s.section("u@b").at("z").text, "4");
  EXPECT_EQ(s.sections(), (std::vector<std::string>{"u", "u@b"}));
}

TEST(StudyGroups, NaturalFrequencyGroupsEqualSeparateWindows) {
  const std::string base = "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nspeeds_rpm = 0, 5000\n"
                           "mode_shapes = false\n";
  // overlapping groups: the roots at 35.4 Hz and 265.7 Hz lie in two groups each and must be
  // reported once (the Jeffcott rotor's roots: 35.4, 195.1, 265.7, 361.7 Hz)
  const RunRecord grouped = run("jeffcott", base + "frequency_groups_hz = 1:40:12, 30:300:30, 250:1000:12\n");
  const RunRecord whole = run("jeffcott", base + "f_min_hz = 1\nf_max_hz = 1000\npoints = 60\n");
  const auto& g = table(grouped, "natural_frequencies");
  const auto& w = table(whole, "natural_frequencies");
  ASSERT_EQ(g.rows.size(), w.rows.size());
  ASSERT_GE(w.rows.size(), 4u);
  for (std::size_t i = 0; i < w.rows.size(); ++i) {
    EXPECT_EQ(num(g.rows[i][0]), num(w.rows[i][0]));                                    // speed
    EXPECT_EQ(std::get<std::string>(g.rows[i][1]), std::get<std::string>(w.rows[i][1]));  // whirl
    EXPECT_EQ(num(g.rows[i][2]), num(w.rows[i][2]));                                    // mode number
    EXPECT_NEAR(num(g.rows[i][3]), num(w.rows[i][3]), 1e-8 * num(w.rows[i][3]));        // Hz (newton: 1e-10)
  }
}

TEST(StudyGroups, CriticalSpeedGroupsFindTheRootsOfEachGroup) {
  const std::string base = "[analysis]\nrun = critical_speeds\n[critical_speeds]\nmode_shapes = false\n";
  const RunRecord whole = run("uniform_shaft_flexible", base + "rpm_min = 1000\nrpm_max = 60000\npoints = 40\n");
  const auto& w = table(whole, "critical_speeds");
  ASSERT_GE(w.rows.size(), 2u);
  const double c1 = num(w.rows[0][2]), c2 = num(w.rows[1][2]);
  std::ostringstream groups;  // one narrow group around each of the first two critical speeds
  groups << "speed_groups_rpm = " << 0.9 * c1 << ":" << 1.1 * c1 << ":5, " << 0.9 * c2 << ":" << 1.1 * c2 << ":5\n";
  const RunRecord grouped = run("uniform_shaft_flexible", base + groups.str());
  const auto& g = table(grouped, "critical_speeds");
  ASSERT_EQ(g.rows.size(), 2u);
  EXPECT_NEAR(num(g.rows[0][2]), c1, 1e-8 * c1);
  EXPECT_NEAR(num(g.rows[1][2]), c2, 1e-8 * c2);
  EXPECT_EQ(num(g.rows[1][1]), 2.0);  // renumbered after the merge
}

TEST(StudyInstances, TwoUnbalanceGroupsWithTheirOwnUnbalance) {
  // the seed's sample study: one speed group with the unbalance at one station, another group
  // with it elsewhere; each instance must equal a separate run of its own settings
  const std::string shared = "[unbalance_response]\nunit = g*mm\nphases_deg = 0\namounts = 200\n";
  const RunRecord both = run("jeffcott_damped", "[analysis]\nrun = unbalance_response@low, unbalance_response@high\n" +
                                                    shared +
                                                    "[unbalance_response@low]\nspeed_groups_rpm = 600:900:4, 1000:1400:5\n"
                                                    "stations = 3\n[unbalance_response@high]\nrpm_min = 3000\n"
                                                    "rpm_max = 5000\npoints = 7\nstations = 5\n");
  const RunRecord low = run("jeffcott_damped", "[analysis]\nrun = unbalance_response\n" + shared +
                                                   "speed_groups_rpm = 600:900:4, 1000:1400:5\nstations = 3\n");
  const RunRecord high = run("jeffcott_damped", "[analysis]\nrun = unbalance_response\n" + shared +
                                                    "rpm_min = 3000\nrpm_max = 5000\npoints = 7\nstations = 5\n");
  const auto& bl = table(both, "unbalance_response@low");
  const auto& bh = table(both, "unbalance_response@high");
  const auto& l = table(low, "unbalance_response");
  const auto& h = table(high, "unbalance_response");
  expectSameNumbers(bl, l);
  expectSameNumbers(bh, h);
  EXPECT_NE(bl.rows.size(), bh.rows.size());
  // 4 + 5 speeds in the low groups, merged in ascending order
  const auto speeds = column(l, 0);
  EXPECT_NEAR(speeds.front(), 600.0, 1e-9);
  EXPECT_NEAR(speeds.back(), 1400.0, 1e-9);
  EXPECT_EQ(std::set<double>(speeds.begin(), speeds.end()).size(), 9u);  // rows: speed x station
  EXPECT_TRUE(std::is_sorted(speeds.begin(), speeds.end()));
}

TEST(StudyInstances, DampedModeGroupsEqualWindows) {
  const std::string base = "[analysis]\nrun = damped_modes\n[damped_search]\nmethod = state_space\n"
                           "[damped_modes]\nspeeds_rpm = 0, 3000\ncross_check = false\n";
  const RunRecord grouped = run("jeffcott_damped", base + "frequency_groups_hz = 23:35:9\n");
  const RunRecord windows = run("jeffcott_damped", base + "windows_hz = 23, 35\npoints = 9\n");
  const auto& g = table(grouped, "damped_modes");
  const auto& w = table(windows, "damped_modes");
  ASSERT_GE(g.rows.size(), 2u);
  expectSameNumbers(g, w);
}

TEST(StudyInstances, BadInstanceUseIsNamed) {
  auto err = [](const std::string& ini) {
    try {
      run("jeffcott", ini);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string nf = "[natural_frequencies]\nf_max_hz = 100\nmode_shapes = false\n";
  EXPECT_NE(err("[analysis]\nrun = natural_frequencies, natural_frequencies\n" + nf).find("twice"), std::string::npos);
  EXPECT_NE(err("[analysis]\nrun = natural_frequencies@\n" + nf).find("instance label"), std::string::npos);
  EXPECT_NE(err("[analysis]\nrun = natural_frequencies@a.b\n" + nf).find("instance label"), std::string::npos);
  // a section for an instance that is not run is an unknown key, not silently ignored
  EXPECT_NE(err("[analysis]\nrun = natural_frequencies\n" + nf + "[natural_frequencies@x]\npoints = 9\n")
                .find("natural_frequencies@x.points"),
            std::string::npos);
}

// level2.move / level2.remove change the Level-II bearings of every Level-II analysis: a damped
// analysis with a moved bearing equals the model with the bearing built in at that station.
TEST(StudyLevelTwo, MovedBearingAppliesToDampedAnalyses) {
  const std::string ini = "[analysis]\nrun = damped_modes\n[damped_search]\nmethod = state_space\n"
                          "[damped_modes]\nspeeds_rpm = 0, 3000\nwindows_hz = 5, 200\npoints = 30\ncross_check = false\n";
  const RunRecord moved = run("jeffcott_damped", ini + "[level2]\nmove = right@3\n");
  // the same model with the right bearing at station 3 (an action station: the disk's)
  std::ifstream in(model("jeffcott_damped"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "name = \"right\"\nstation = 5";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "name = \"right\"\nstation = 3");
  const fs::path dir = fs::temp_directory_path() / ("whirl_level2_move_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "model.toml") << text;
  std::ofstream(dir / "study.ini") << ini;
  RunOptions o;
  o.model_path = (dir / "model.toml").string();
  o.study_path = (dir / "study.ini").string();
  o.output_dir = (dir / "out").string();
  std::ostringstream report;
  const RunRecord built_in = runStudy(whirl::test::registry(), o, report);
  fs::remove_all(dir);
  const RunRecord plain = run("jeffcott_damped", ini);
  const auto& m = table(moved, "damped_modes");
  ASSERT_GE(m.rows.size(), 2u);
  expectSameNumbers(m, table(built_in, "damped_modes"));
  // and it is not the unmoved rotor
  const int abs_s = whirl::tables::damped_modes::AbsS;  // |s| / 2pi [Hz]
  const auto a = column(m, abs_s), b = column(table(plain, "damped_modes"), abs_s);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_GT(std::fabs(a[0] / b[0] - 1.0), 1e-3);
}

TEST(StudyCriticalSpeeds, BackwardWhirlCriticalSpeedsAreWhereTheBackwardCurvesCrossTheSpeed) {
  // issue 16 item 5: order = -1 gives the synchronous backward critical speeds. Independent
  // check: at each of them, natural_frequencies (backward whirl) has a frequency equal to the
  // spin; the overhung disk's gyroscopic coupling puts them below the forward ones.
  const std::string base = "[analysis]\nrun = critical_speeds\n[critical_speeds]\nmode_shapes = false\n"
                           "rpm_min = 100\nrpm_max = 60000\npoints = 60\n";
  const RunRecord fwd = run("overhung_disk", base + "order = 1\n");
  const RunRecord bwd = run("overhung_disk", base + "order = -1\n");
  const auto& f = table(fwd, "critical_speeds");
  const auto& b = table(bwd, "critical_speeds");
  ASSERT_GE(b.rows.size(), 2u);
  ASSERT_GE(f.rows.size(), 1u);
  EXPECT_LT(num(b.rows[0][2]), num(f.rows[0][2])) << "gyroscopic softening of the backward whirl";
  EXPECT_NE(b.title.find("backward whirl"), std::string::npos) << b.title;
  EXPECT_EQ(num(b.rows[0][0]), -1.0);
  for (const auto& row : b.rows) {
    const double rpm = num(row[2]), hz = num(row[3]);
    EXPECT_NEAR(hz, rpm / 60.0, 1e-12 * hz);
    std::ostringstream nf;
    nf << "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nmode_shapes = false\nwhirl = backward\n"
       << "speeds_rpm = " << whirl::roundTrip(rpm) << "\nf_min_hz = " << 0.5 * hz << "\nf_max_hz = " << 2.0 * hz << "\npoints = 30\n";
    const RunRecord at = run("overhung_disk", nf.str());
    double nearest = 1e300;
    for (const auto& r : table(at, "natural_frequencies").rows) nearest = std::min(nearest, std::fabs(num(r[3]) - hz));
    EXPECT_LT(nearest, 1e-7 * hz) << rpm << " rpm";
  }
  // order 0 is refused with the key and what is valid
  EXPECT_THROW(
      {
        try {
          run("overhung_disk", base + "order = 0\n");
        } catch (const whirl::InputError& e) {
          EXPECT_NE(std::string(e.what()).find("other than 0"), std::string::npos) << e.what();
          throw;
        }
      },
      whirl::InputError);
}
