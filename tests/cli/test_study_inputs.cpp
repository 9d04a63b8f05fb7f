// How a study's inputs are found and checked: relative paths in a Level-II bearing revision
// are relative to the study file (as a model's are to the model file), whatever the current
// directory; sections of analyses a run does not plan are noted, not errors, while keys
// nobody reads in a section that is used (or no analysis's at all) stay errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "StudySupport.hpp"
#include "TestSupport.hpp"
#include "whirl/core/Error.hpp"

namespace fs = std::filesystem;
using namespace whirl;
using namespace whirl::test;

namespace {

const std::string kSampleRotor = std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/model.toml";

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("whirl_inputs_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Changes the current directory for one scope.
struct WorkingDirectory {
  explicit WorkingDirectory(const fs::path& d) : before(fs::current_path()) { fs::current_path(d); }
  ~WorkingDirectory() { fs::current_path(before); }
  fs::path before;
};

/// `study` empty: the study.ini beside the model. `report` receives the printed report.
RunRecord run(const std::string& model, const fs::path& study, const fs::path& out,
              const std::vector<std::string>& overrides = {}, std::string* report = nullptr) {
  RunOptions o;
  o.model_path = model;
  o.study_path = study.string();
  o.output_dir = out.string();
  o.overrides = overrides;
  std::ostringstream os;
  RunRecord r = runStudy(test::registry(), o, os);
  if (report) *report = os.str();
  return r;
}

std::string bundled(const std::string& name) { return std::string(WHIRL_SOURCE_DIR) + "/models/" + name + "/model.toml"; }

/// The InputError message of a run that must fail.
std::string errorOf(const std::string& model, const fs::path& study, const std::vector<std::string>& overrides) {
  try {
    run(model, study, scratch("error") / "out", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

std::vector<double> frequencies(const RunRecord& r, const std::string& table) {
  for (const auto& t : r.tables)
    if (t.name == table) {
      std::vector<double> f;
      for (const auto& row : t.rows) f.push_back(std::get<double>(row[3]));  // frequency [Hz]
      return f;
    }
  throw std::runtime_error("no table " + table);
}

// Resonances of the sample rotor at 8000 rpm with both bearings revised to 400,000 lbf/in.
const char* kResonances = "[analysis]\nrun = resonances\n[resonances]\nspeeds_rpm = 8000\nf_min_hz = 50\n"
                          "f_max_hz = 120\npoints = 16\n";

}  // namespace

// A revision `model=table file=coeffs.csv` in a study file finds the CSV beside the study, run
// from another directory (before the fix it was looked for in the current directory: "cannot
// open"). The table is constant at 400,000 lbf/in, so the resonances must equal those of the
// linear revision k=400000 to round-off (1e-12 relative: a cubic spline through equal values is
// that constant exactly; only the summation order of the assembly differs).
TEST(StudyRevision, RelativeTablePathIsRelativeToTheStudyFile) {
  const fs::path dir = scratch("revision");
  std::ofstream(dir / "coeffs.csv") << "speed [rpm], k [lbf/in]\n0, 4.0e5\n15000, 4.0e5\n30000, 4.0e5\n";
  std::ofstream(dir / "table.ini") << kResonances << "bearing.B1 = model=table file=coeffs.csv\n"
                                   << "bearing.B2 = model=table, file=coeffs.csv\n";
  std::ofstream(dir / "linear.ini") << kResonances << "bearing.B1 = k=400000\nbearing.B2 = k=400000\n";
  fs::create_directories(dir / "elsewhere");
  RunRecord table, linear;
  {
    WorkingDirectory cd(dir / "elsewhere");
    ASSERT_NO_THROW(table = run(kSampleRotor, dir / "table.ini", dir / "out_table"));
  }
  linear = run(kSampleRotor, dir / "linear.ini", dir / "out_linear");
  EXPECT_NE(table.plugins.at("bearing B1 (resonances)").find("table file=" + (dir / "coeffs.csv").string()),
            std::string::npos)
      << table.plugins.at("bearing B1 (resonances)");
  const auto a = frequencies(table, "resonances"), b = frequencies(linear, "resonances");
  ASSERT_EQ(a.size(), 2u);  // the first forward and backward modes
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12 * b[i]) << i;
  EXPECT_LT(a[0], 95.0);  // the revision reached the analysis: the model's bearings give 98.7 Hz (forward)
  fs::remove_all(dir);
}

// Given with --set, a relative path is relative to the current directory (documented); a
// missing file stays a clear error naming the path.
TEST(StudyRevision, RelativePathInSetIsRelativeToTheCurrentDirectory) {
  const fs::path dir = scratch("revision_set");
  std::ofstream(dir / "plain.ini") << kResonances;
  fs::create_directories(dir / "cwd");
  std::ofstream(dir / "cwd" / "local.csv") << "speed [rpm], k [lbf/in]\n0, 4.0e5\n30000, 4.0e5\n";
  WorkingDirectory cd(dir / "cwd");
  RunRecord r;
  ASSERT_NO_THROW(r = run(kSampleRotor, dir / "plain.ini", dir / "out",
                          {"resonances.bearing.B1=model=table file=local.csv"}));
  EXPECT_NE(r.plugins.at("bearing B1 (resonances)").find("file=local.csv"), std::string::npos);
  try {
    run(kSampleRotor, dir / "plain.ini", dir / "out", {"resonances.bearing.B1=model=table file=nosuch.csv"});
    ADD_FAILURE() << "a missing table file must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nosuch.csv"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// A bundled model's study has sections for analyses this invocation does not run: they are
// noted (one line naming them, also in results.json) and the run goes on. Before the fix:
// "unknown study key 'critical_speeds.points'". The frequencies must be those of the same
// analysis run by the full study (the ignored sections do not change anything).
TEST(StudyKeys, SectionsOfAnalysesNotRunAreNotedNotErrors) {
  const fs::path out = scratch("not_run");
  std::string report;
  RunRecord only, both;
  ASSERT_NO_THROW(only = run(bundled("jeffcott"), "", out / "a", {"analysis.run=natural_frequencies"}, &report));
  EXPECT_EQ(only.info.at("study_sections_not_read"), "[critical_speeds]");
  EXPECT_NE(report.find("  note: not read (sections of analyses not run now): [critical_speeds]\n"), std::string::npos)
      << report;
  both = run(bundled("jeffcott"), "", out / "b");
  EXPECT_EQ(both.info.count("study_sections_not_read"), 0u);  // everything runs: no note
  const auto a = frequencies(only, "natural_frequencies"), b = frequencies(both, "natural_frequencies");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);

  // the damped model: four analysis sections and the damped search plugin's section
  RunRecord damped;
  ASSERT_NO_THROW(damped = run(bundled("jeffcott_damped"), "", out / "c",
                               {"analysis.run=natural_frequencies", "natural_frequencies.f_max_hz=100"}));
  EXPECT_EQ(damped.info.at("study_sections_not_read"),
            "[damped_critical_speeds], [damped_modes], [damped_search], [unbalance_response]");

  // instances of an analysis that does not run, and a Level-II section without Level-II analyses
  std::ofstream(out / "instances.ini") << "[analysis]\nrun = critical_speeds@low, critical_speeds@high\n"
                                       << "[critical_speeds]\nrpm_min = 500\nrpm_max = 20000\npoints = 30\n"
                                       << "[critical_speeds@low]\nrpm_max = 5000\n[critical_speeds@high]\n"
                                       << "rpm_min = 5000\n[level2]\nremove = left\n";
  RunRecord inst;
  ASSERT_NO_THROW(inst = run(bundled("jeffcott"), out / "instances.ini", out / "d",
                             {"analysis.run=natural_frequencies", "natural_frequencies.f_max_hz=100"}));
  EXPECT_EQ(inst.info.at("study_sections_not_read"), "[critical_speeds], [critical_speeds@high], [critical_speeds@low], [level2]");
  fs::remove_all(out);
}

// Typos stay errors: a key nobody reads in the section of an analysis that runs (also its
// shared section when only an instance runs, and a support section of an analysis that runs),
// a section that belongs to no analysis at all, and any --set key nobody reads.
TEST(StudyKeys, TyposInSectionsThatRunOrOfNoAnalysisStayErrors) {
  const std::string jeffcott = bundled("jeffcott");
  std::string e = errorOf(jeffcott, "", {"analysis.run=natural_frequencies", "natural_frequencies.f_maxhz=3"});
  EXPECT_NE(e.find("unknown study key 'natural_frequencies.f_maxhz'; keys of this section:"), std::string::npos) << e;
  e = errorOf(jeffcott, "", {"analysis.run=natural_frequencies", "natural_frequency.points=5"});
  EXPECT_NE(e.find("unknown study key 'natural_frequency.points'; no analysis or plugin of this run reads "
                   "[natural_frequency]"), std::string::npos) << e;
  e = errorOf(jeffcott, "", {"critical_speeds.pointz=3"});  // the study runs critical_speeds
  EXPECT_NE(e.find("unknown study key 'critical_speeds.pointz'"), std::string::npos) << e;
  e = errorOf(jeffcott, "", {"analysis.run=critical_speeds@low", "critical_speeds.pointz=3"});
  EXPECT_NE(e.find("unknown study key 'critical_speeds.pointz'"), std::string::npos) << e;
  // an instance section of an analysis that runs, but not listed (StudyInstances.BadInstanceUseIsNamed)
  const fs::path dir = scratch("typo_instance");
  std::ofstream(dir / "s.ini") << "[analysis]\nrun = critical_speeds@low\n[critical_speeds]\nrpm_min = 500\n"
                               << "rpm_max = 20000\n[critical_speeds@low]\nrpm_max = 5000\n[critical_speeds@lo]\npoints = 9\n";
  e = errorOf(jeffcott, dir / "s.ini", {});
  EXPECT_NE(e.find("unknown study key 'critical_speeds@lo.points'"), std::string::npos) << e;
  fs::remove_all(dir);
  // a value typed for this run must be read, even in the section of an analysis not run
  // (whirl compare --vary critical_speeds.points=10,20 would otherwise compare nothing)
  e = errorOf(jeffcott, "", {"analysis.run=natural_frequencies", "critical_speeds.points=5"});
  EXPECT_NE(e.find("--set critical_speeds.points=5: unknown study key 'critical_speeds.points'; no analysis or plugin "
                   "of this run reads [critical_speeds]"), std::string::npos) << e;
  e = errorOf(jeffcott, "", {"analysis.run=natural_frequencies", "analysis.unitz=si"});
  EXPECT_NE(e.find("unknown study key 'analysis.unitz'"), std::string::npos) << e;
  e = errorOf(bundled("tonnesen_lund"), "", {"analysis.run=resonances", "resonances.speeds_rpm=8000",
                                              "resonances.f_max_hz=120", "level1.cach=x.bin"});
  EXPECT_NE(e.find("unknown study key 'level1.cach'"), std::string::npos) << e;
}
