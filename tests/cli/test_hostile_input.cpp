// Hostile inputs (issue 17): syntactically valid, physically absurd rotor models and studies
// must give one InputError naming the file and line, the key, the value and what is valid,
// never NaN, a hang, an exhausted memory or a silently wrong number. Valid edge values pass.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "StudySupport.hpp"
#include "TestSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/ModelReader.hpp"

namespace fs = std::filesystem;
using namespace whirl;

namespace {

// line numbers matter: the expected messages name them
const std::string kBase = R"([model]
name = "hostile"
units = "us"
gravity = 386.4
[[material]]
density = 0.283
elastic_modulus = 30e6
shear_modulus = 11.5e6
[[segment]]
length = 10.0
outer_diameter = 2.0
inner_diameter = 0.5
mass_outer_diameter = 2.0
count = 2
[[disk]]
station = 2
weight = 50.0
cg_offset = 0.0
[[bearing]]
name = "left"
station = 1
model = "linear"
k = 1e5
misalignment_x = 0.0
static_k = 1e5
[[bearing]]
name = "right"
station = 3
model = "linear"
k = 1e5
[[action]]
station = 2
capability = ["force"]
[[constraint]]
station = 3
fix = ["twist"]
[[torsional_spring]]
station = 1
k = 1e6
)";

/// kBase with the line `from` replaced by `to` (which may span lines); `from` must occur.
std::string variant(const std::string& from, const std::string& to) {
  const auto at = kBase.find(from + "\n");
  if (at == std::string::npos) throw std::logic_error("no line '" + from + "' in the base model");
  return kBase.substr(0, at) + to + kBase.substr(at + from.size());
}

std::string readError(const std::string& text) {
  try {
    readModelText(text, "hostile.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// A case name as a test name: letters, digits and '_' only.
std::string testName(std::string name) {
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

struct ModelCase {
  const char* name;
  std::string text;
  std::vector<std::string> expected;  ///< parts of the message: "file:line", key, value, range
};

std::vector<ModelCase> modelCases() {
  const std::string inch_length = "valid: [3.937007874e-05, 39370.07874] in";
  return {
      {"length_inf", variant("length = 10.0", "length = inf"), {"hostile.toml:10:", "'segment[1].length'", "= inf", "must be finite", inch_length}},
      {"length_1e308", variant("length = 10.0", "length = 1e308"), {"hostile.toml:10:", "'segment[1].length'", "1e+308", "is too large", inch_length}},
      {"length_1e9", variant("length = 10.0", "length = 1e9"), {"hostile.toml:10:", "'segment[1].length'", "1000000000", inch_length}},
      {"length_tiny", variant("length = 10.0", "length = 1e-5"), {"hostile.toml:10:", "'segment[1].length'", "is too small", inch_length}},
      {"rotor_2e-5_in_long", variant("length = 10.0", "length = 1e-5"), {"hostile.toml:10:", "'segment[1].length'", "1.0000000000000001e-05"}},
      {"rotor_too_short", variant("length = 10.0", "length = 0.001"), {"hostile.toml:10:", "'segment[1].length' gives the rotor a length of 0.00", "is too small", "valid: [0.003937007874, 393700.7874] in"}},
      {"rotor_too_long", variant("count = 2", "count = 2\n[[segment]]\nlength = 39000.0\nouter_diameter = 2.0\ncount = 11"), {"hostile.toml:16:", "'segment[2].length' gives the rotor a length of 4290", "is too large", "393700.7874] in"}},
      {"outer_diameter_inf", variant("outer_diameter = 2.0", "outer_diameter = inf"), {"hostile.toml:11:", "'segment[1].outer_diameter'", "= inf", "must be finite", "valid: [3.937007874e-05, 3937.007874] in"}},
      {"outer_diameter_1e-300", variant("outer_diameter = 2.0", "outer_diameter = 1e-300"), {"hostile.toml:11:", "'segment[1].outer_diameter'", "e-300", "is too small", "valid: [3.937007874e-05"}},
      {"inner_diameter_nan", variant("inner_diameter = 0.5", "inner_diameter = nan"), {"hostile.toml:12:", "'segment[1].inner_diameter'", "= nan", "must be finite", "valid: [0, 3937.007874] in"}},
      {"mass_outer_diameter_typo", variant("mass_outer_diameter = 2.0", "mass_outer_diameter = 3.78e5"), {"hostile.toml:13:", "'segment[1].mass_outer_diameter'", "378000", "is too large", "valid: [0, 3937.007874] in"}},
      {"count_1e9", variant("count = 2", "count = 1000000000"), {"hostile.toml:14:", "'segment[1].count'", "= 1000000000", "valid: 1..100000"}},
      {"count_float", variant("count = 2", "count = 1e9"), {"hostile.toml:14:", "'segment[1].count'", "must be an integer"}},
      {"segments_in_all", variant("count = 2", "count = 2\n[[segment]]\nlength = 1.0\nouter_diameter = 1.0\ncount = 99999"), {"hostile.toml:18:", "'segment[2].count'", "= 99999", "100001 segments in all", "up to 100000"}},
      {"density_inf", variant("density = 0.283", "density = inf"), {"hostile.toml:6:", "'material[1].density'", "= inf", "must be finite", "lb/in^3"}},
      {"density_zero", variant("density = 0.283", "density = 0"), {"hostile.toml:6:", "'material[1].density'", "= 0", "must be positive", "valid: ["}},
      {"elastic_modulus_inf", variant("elastic_modulus = 30e6", "elastic_modulus = inf"), {"hostile.toml:7:", "'material[1].elastic_modulus'", "= inf", "valid: ["}},
      {"shear_modulus_1e308", variant("shear_modulus = 11.5e6", "shear_modulus = 1e308"), {"hostile.toml:8:", "'material[1].shear_modulus'", "1e+308", "is too large", "valid: ["}},
      {"gravity_inf", variant("gravity = 386.4", "gravity = inf"), {"hostile.toml:4:", "'model.gravity'", "= inf", "must be finite", "valid: ["}},
      {"gravity_zero", variant("gravity = 386.4", "gravity = 0"), {"hostile.toml:4:", "'model.gravity'", "must be positive", "valid: ["}},
      {"disk_weight_1e308", variant("weight = 50.0", "weight = 1e308"), {"hostile.toml:17:", "'disk[1].weight'", "1e+308", "is too large", "lbf"}},
      {"disk_weight_inf", variant("weight = 50.0", "weight = inf"), {"hostile.toml:17:", "'disk[1].weight'", "= inf", "must be finite", "valid: [0, "}},
      {"disk_mass_inf", variant("weight = 50.0", "mass = inf"), {"hostile.toml:17:", "'disk[1].mass'", "= inf", "valid: [0, "}},
      {"disk_cg_offset_nan", variant("cg_offset = 0.0", "cg_offset = nan"), {"hostile.toml:18:", "'disk[1].cg_offset'", "= nan", "valid: [-3937.007874, 3937.007874] in"}},
      {"misalignment_x_nan", variant("misalignment_x = 0.0", "misalignment_x = nan"), {"hostile.toml:24:", "'bearing[1].misalignment_x'", "= nan", "must be finite", "valid: [-39.37007874, 39.37007874] in"}},
      {"static_k_1e300", variant("static_k = 1e5", "static_k = 1e300"), {"hostile.toml:25:", "'bearing[1].static_k'", "e+300", "is too large", "lbf/in"}},
      {"pedestal_k_inf", variant("static_k = 1e5", "pedestal_k = inf"), {"hostile.toml:25:", "'bearing[1].pedestal_k'", "= inf", "valid: ["}},
      {"torsional_spring_k_inf", variant("k = 1e6", "k = inf"), {"hostile.toml:39:", "'torsional_spring[1].k'", "= inf", "must be finite", "valid: ["}},
      {"torsional_spring_k_negative", variant("k = 1e6", "k = -5"), {"hostile.toml:39:", "'torsional_spring[1].k'", "= -5 must be positive", "valid: ["}},
      {"action_station_twice", kBase + "[[action]]\nstation = 2\ncapability = [\"moment\"]\n", {"hostile.toml:41:", "'action[2].station'", "= 2 is already the station of action[1].station at hostile.toml:32", "one [[action]] per station"}},
      {"bearing_name_twice", variant("name = \"right\"", "name = \"left\""), {"hostile.toml:27:", "'bearing[2].name'", "= 'left' is already the name of bearing[1].name at hostile.toml:20"}},
      {"default_bearing_name_taken", variant("name = \"right\"", "name = \"B3\"") + "[[bearing]]\nstation = 2\nmodel = \"linear\"\n", {"'bearing[3].name'", "= 'B3'"}},
      {"constraint_twice", kBase + "[[constraint]]\nstation = 3\nfix = [\"deflection\"]\n", {"hostile.toml:41:", "'constraint[2].station'", "= 3 is already the station of constraint[1].station at hostile.toml:35", "with all its fixes"}},
      {"disk_station_twice", kBase + "[[disk]]\nstation = 2\nweight = 5.0\n", {"hostile.toml:41:", "'disk[2].station'", "= 2 is already the station of disk[1].station at hostile.toml:16", "one [[disk]] per station"}},
      {"torsional_spring_station_twice", kBase + "[[torsional_spring]]\nstation = 1\nk = 2e6\n", {"hostile.toml:41:", "'torsional_spring[2].station'", "= 1 is already the station of torsional_spring[1].station at hostile.toml:38", "one [[torsional_spring]] per station"}},
      {"constraint_fix_repeated", variant("fix = [\"twist\"]", "fix = [\"twist\", \"twist\"]"), {"hostile.toml:36:", "'constraint[1].fix'", "entry 'twist' is given twice"}},
  };
}

}  // namespace

class HostileModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(HostileModel, OneInputErrorWithItsPlace) {
  const ModelCase& c = GetParam();
  const std::string e = readError(c.text);
  for (const auto& part : c.expected) EXPECT_NE(e.find(part), std::string::npos) << "want '" << part << "' in: " << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(Issue17, HostileModel, ::testing::ValuesIn(modelCases()),
                         [](const auto& p) { return testName(p.param.name); });

// Valid edge values still read, with the same numbers as before.
TEST(HostileModelEdges, ValidEdgeValuesPass) {
  EXPECT_NO_THROW(readModelText(kBase, "hostile.toml"));
  EXPECT_NO_THROW(readModelText(variant("inner_diameter = 0.5", "inner_diameter = 0"), "hostile.toml"));
  const RotorModel jeffcott = readModelText(variant("mass_outer_diameter = 2.0", "mass_outer_diameter = 0"), "hostile.toml");
  EXPECT_EQ(jeffcott.section(0).mu, 0.0);
  EXPECT_NO_THROW(readModelText(variant("cg_offset = 0.0", "cg_offset = -3.5"), "hostile.toml"));
  EXPECT_NO_THROW(readModelText(variant("weight = 50.0", "weight = 0"), "hostile.toml"));
  std::string many = variant("count = 2", "count = 100000");  // the most segments, 10000 in long
  many.replace(many.find("length = 10.0"), 13, "length = 0.1");
  EXPECT_NO_THROW(readModelText(many, "hostile.toml"));
  const RotorModel m = readModelText(kBase, "hostile.toml");
  EXPECT_DOUBLE_EQ(m.segments[0].length, 10.0 * 0.0254);
  EXPECT_DOUBLE_EQ(m.segments[0].mass_inner_diameter, 0.5 * 0.0254);
}

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("whirl_hostile_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The InputError of a study run of `model` (text) with `study` (INI text); "(no error)" if none.
std::string studyError(const std::string& name, const std::string& model, const std::string& study) {
  const fs::path dir = scratch(name);
  std::ofstream(dir / "model.toml") << model;
  std::ofstream(dir / "study.ini") << study;
  test::RunOptions o;
  o.model_path = (dir / "model.toml").string();
  o.study_path = (dir / "study.ini").string();
  o.output_dir = (dir / "out").string();
  std::ostringstream report;
  try {
    test::runStudy(test::registry(), o, report);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kShaft = R"([model]
units = "si"
[[material]]
density = 7850
elastic_modulus = 2e11
shear_modulus = 8e10
[[segment]]
length = 0.5
outer_diameter = 0.05
count = 4
[[bearing]]
station = 1
model = "linear"
k = 1e7
[[bearing]]
station = 5
model = "linear"
k = 1e7
)";

// a thin wire 500 m long: at 1 MHz its wave number x length needs ~5.6e5 pieces
const std::string kWire = R"([model]
units = "si"
[[material]]
density = 7850
elastic_modulus = 2e11
shear_modulus = 8e10
[[segment]]
length = 500
outer_diameter = 0.001
[[bearing]]
station = 1
model = "linear"
k = 1e7
[[bearing]]
station = 2
model = "linear"
k = 1e7
)";

struct StudyCase {
  const char* name;
  std::string model;
  std::string study;
  std::vector<std::string> expected;
};

std::vector<StudyCase> studyCases() {
  const std::string nf = "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\n";
  const std::string cs = "[analysis]\nrun = critical_speeds\n[critical_speeds]\nrpm_min = 100\n";
  return {
      {"f_max_hz_1e308", kShaft, nf + "f_max_hz = 1e308\n", {"study.ini:4: key 'natural_frequencies.f_max_hz'", "'f_max_hz' = '1e308'", "valid: [0, 10000000] Hz"}},
      {"f_max_hz_inf", kShaft, nf + "f_max_hz = inf\n", {"study.ini:4: key 'natural_frequencies.f_max_hz'", "'f_max_hz' = 'inf'", "is not a finite real number"}},
      {"rpm_max_2.1e9", kShaft, cs + "rpm_max = 2.1e9\n", {"study.ini:5: key 'critical_speeds.rpm_max'", "'rpm_max' = '2.1e9'", "valid: [0, 10000000] rpm"}},
      {"frequency_group_1e308", kShaft, nf + "frequency_groups_hz = 1:1e308:10\n", {"frequency_groups_hz", "1e308", "valid: [0, 10000000] Hz"}},
      {"ini_line_not_a_key", kShaft, nf + "f_max_hz 100\n", {"study.ini:4: 'f_max_hz 100' is neither a [section] line nor a key = value line"}},
      {"ini_key_twice", kShaft, nf + "f_max_hz = 100\nf_max_hz = 200\n", {"study.ini:5:", "'natural_frequencies.f_max_hz' = '200'", "given twice", "first = '100' at ", "study.ini:4)"}},
      {"pieces_per_segment", kWire, nf + "f_max_hz = 1000000\npoints = 2\nspacing = linear\n", {"segment 1", "more than 10000 element pieces", "lateral", "valid: 1..10000 per segment"}},
  };
}

}  // namespace

class HostileStudy : public ::testing::TestWithParam<StudyCase> {};

TEST_P(HostileStudy, OneInputErrorWithItsPlace) {
  const StudyCase& c = GetParam();
  const std::string e = studyError(c.name, c.model, c.study);
  for (const auto& part : c.expected) EXPECT_NE(e.find(part), std::string::npos) << "want '" << part << "' in: " << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(Issue17, HostileStudy, ::testing::ValuesIn(studyCases()),
                         [](const auto& p) { return testName(p.param.name); });

// A --set overriding a key of the study file is documented behaviour, not a duplicate.
TEST(HostileStudyEdges, SetOverridesAFileKey) {
  const fs::path dir = scratch("override");
  std::ofstream(dir / "model.toml") << kShaft;
  std::ofstream(dir / "study.ini") << "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nf_max_hz = 100\n";
  test::RunOptions o;
  o.model_path = (dir / "model.toml").string();
  o.study_path = (dir / "study.ini").string();
  o.output_dir = (dir / "out").string();
  o.overrides = {"natural_frequencies.f_max_hz=300"};
  std::ostringstream report;
  EXPECT_NO_THROW(test::runStudy(test::registry(), o, report));
}
