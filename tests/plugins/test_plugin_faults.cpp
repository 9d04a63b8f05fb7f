// Plugin fault containment (issue 17, item 5): faulty plugins built with the tests
// (plugins/fixtures/faulty_plugins.cpp, bad_registration.cpp). Each fault gives exit code 1
// and one error line naming the plugin key, its file and the place (bearing, Ω, ν), never an
// abort, a crash or a number computed from it; a whirl error thrown by a plugin keeps its class.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include "CliSupport.hpp"
#include "TestSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/plugin/Registry.hpp"

using namespace whirl;
namespace fs = std::filesystem;

namespace {

const std::string kFaulty = std::string(WHIRL_FAULTY_DIR) + "/faulty_plugins";
const std::string kFaultySo = kFaulty + "/faulty_plugins.so";

fs::path bad(const std::string& name) { return fs::path(WHIRL_FAULTY_DIR) / name / (name + ".so"); }

fs::path scratch() { return test::scratchDir("whirl_plugin_faults"); }

/// A shaft on two bearings: `left` (station 1) of model `left_model` (with the lines `left_params`), `right` linear.
std::string model(const std::string& left_model, const std::string& left_params = "") {
  return whirl::test::shaftOnBearings("model = \"" + left_model + "\"\n" + left_params);
}

const std::string kNaturalFrequencies = "[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nf_max_hz = 2000\n";

test::CliRun run(const std::string& name, const std::string& model_text, const std::string& study_text) {
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  std::ofstream(dir / "model.toml") << model_text;
  std::ofstream(dir / "study.ini") << study_text;
  return test::runWhirl("run " + (dir / "model.toml").string() + " -c " + (dir / "study.ini").string() + " -o " +
                            (dir / "out").string() + " --plugin-dir " + kFaulty,
                        dir);
}

/// Exit code 1, one error line on stderr (besides "whirl: note:" lines of study overrides),
/// containing every part of `parts` and matching `pattern`.
void expectOneError(const test::CliRun& raw, const std::vector<std::string>& parts, const std::string& pattern = "") {
  test::CliRun r = raw;
  std::string kept;
  std::istringstream lines(raw.err);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("whirl: note: ", 0) != 0) kept += line + "\n";
  r.err = kept;
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("whirl: error: ", 0), 0u) << r.err;
  for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "want '" << p << "' in: " << r.err;
  if (!pattern.empty()) {
    EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern))) << "want /" << pattern << "/ in: " << r.err;
  }
}

/// The place of a bearing call: key, file, bearing, Ω and ν with numbers.
std::string bearingPlace(const std::string& key) {
  return "plugin " + key + " \\(" + kFaultySo + "\\) at bearing left, Ω = [0-9.e+-]+ rpm, ν = [0-9.e+-]+ Hz: ";
}

struct BearingFault {
  const char* key;
  std::string what;  ///< what follows the place
};

class FaultyBearingCli : public ::testing::TestWithParam<BearingFault> {};

TEST_P(FaultyBearingCli, OneErrorNamingPluginFileBearingSpeedAndFrequency) {
  const BearingFault& f = GetParam();
  const test::CliRun r = run(f.key, model(f.key), kNaturalFrequencies);
  expectOneError(r, {"plugin " + std::string(f.key) + " (" + kFaultySo + ")", "at bearing left", f.what},
                 bearingPlace(f.key));
  // the kernel never diagnoses the fault as a property of the bearing or the rotor
  for (const char* wrong : {"anisotropic", "undamped resonance", "nan Hz", "Results written"})
    EXPECT_EQ(r.err.find(wrong), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch() / f.key / "out" / "natural_frequencies.csv"));
}

INSTANTIATE_TEST_SUITE_P(
    Issue17, FaultyBearingCli,
    ::testing::Values(BearingFault{"fault_throw_int", "threw a non-standard exception of type int"},
                      BearingFault{"fault_runtime_error", "threw std::runtime_error: the film burst"},
                      BearingFault{"fault_input_error", "speed outside the table of this bearing"},
                      BearingFault{"fault_numerical_error", "the film solver did not converge"},
                      BearingFault{"fault_nan", "returned non-finite Kxy = nan"},
                      BearingFault{"fault_inf", "returned non-finite Byy = inf"},
                      BearingFault{"fault_angular_undeclared",
                                   "returned K_angular_xx = 500000 although it declares no angular coefficients"}),
    [](const auto& p) { return std::string(p.param.key); });

TEST(FaultyFactoryCli, NullptrNamesKeyFileAndTheModelLine) {
  const test::CliRun r = run("null_factory", model("fault_null_factory"), kNaturalFrequencies);
  expectOneError(r, {"model.toml:", "bearing 'left'", "plugin fault_null_factory (" + kFaultySo + ")",
                     "its factory returned no bearing object (nullptr)"});
}

TEST(FaultyFactoryCli, ThrowIntInTheFactoryNamesKeyFileAndTheModelLine) {
  const test::CliRun r = run("factory_throw_int", model("fault_factory_throw_int"), kNaturalFrequencies);
  expectOneError(r, {"model.toml:", "bearing 'left'", "plugin fault_factory_throw_int (" + kFaultySo + ")",
                     "threw a non-standard exception of type int"});
}

TEST(FaultyElementCli, ThrowIntInTheTransferMatrix) {
  const test::CliRun r = run("element", model("linear", "k = 1e7\n"),
                             "[element]\nmodel = fault_element_throw_int\n" + kNaturalFrequencies);
  expectOneError(r, {"plugin fault_element_throw_int (" + kFaultySo + ")", "in lateralTransfer",
                     "threw a non-standard exception of type int"},
                 "in lateralTransfer of a segment 0.5 m long \\(piece [0-9.e+-]+ m\\), Ω = 0 rpm, ν = [0-9.e+-]+ Hz");
}

TEST(FaultySearchCli, RuntimeErrorNamesTheSearchAndItsWindow) {
  const test::CliRun r = run("search", model("linear", "k = 1e7\n"),
                             "[search]\nmethod = fault_search_runtime_error\n" + kNaturalFrequencies);
  expectOneError(r, {"plugin fault_search_runtime_error (" + kFaultySo + ")", "in findRoots on [6.28319, 12566.4] rad/s (40 grid points)",
                     "threw std::runtime_error: bracketing failed"});
}

// An error of a bearing that passes through a search plugin (the search evaluates the
// characteristic function, which evaluates the bearing) names the bearing, once, not the search.
// The bearing throws only inside the window (100 .. 1500 Hz of 1 .. 2000 Hz), where only the
// search evaluates it.
TEST(FaultySearchCli, BearingErrorPassesThroughTheSearchUnchanged) {
  const test::CliRun r = run("through", model("fault_runtime_error_mid_band"),
                             "[search]\nmethod = fault_search_forwarding\n" + kNaturalFrequencies);
  expectOneError(r, {"threw std::runtime_error: the film burst mid-band"}, bearingPlace("fault_runtime_error_mid_band"));
  EXPECT_EQ(r.err.find("fault_search_forwarding"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("plugin "), r.err.rfind("plugin ")) << "named twice: " << r.err;
}

TEST(FaultyDampedCli, ThrowIntNamesTheDampedSearchAndItsWindow) {
  const std::string actions = "[[action]]\nstation = 1\ncapability = [\"force\"]\n[[action]]\nstation = 5\ncapability = [\"force\"]\n";
  const test::CliRun r = run("damped", model("linear", "k = 1e7\nb = 500\n") + actions,
                             "[damped_search]\nmethod = fault_damped_throw_int\n[analysis]\nrun = damped_modes\n"
                             "[damped_modes]\nspeeds_rpm = 0\nwindows_hz = 10, 400\ncross_check = false\n");
  expectOneError(r, {"plugin fault_damped_throw_int (" + kFaultySo + ")", "in findModes, ν = 10 Hz .. 400 Hz",
                     "threw a non-standard exception of type int"});
}

TEST(FaultyIntegratorCli, BadAllocNamesTheIntegratorAndTheTimes) {
  const fs::path dir = scratch() / "integrator";
  fs::create_directories(dir);
  std::ofstream(dir / "study.ini") << "[analysis]\nrun = half_sine\n[half_sine]\nsolver = cvode\n[integrator]\n"
                                       "method = fault_integrator_bad_alloc\n";
  const test::CliRun r = test::runWhirl("run " + std::string(WHIRL_SOURCE_DIR) + "/models/irvine_appendix_a/model.toml -c " +
                                            (dir / "study.ini").string() + " -o " + (dir / "out").string() +
                                            " --plugin-dir " + kFaulty,
                                        dir);
  expectOneError(r, {"plugin fault_integrator_bad_alloc (" + kFaultySo + ") (study [integrator]) in integrate from t = 0 s to 1.5 s",
                     "threw std::bad_alloc: std::bad_alloc"});
}

TEST(FaultyAnalysisCli, ThrowIntInRunNamesTheAnalysis) {
  const test::CliRun r = run("analysis", model("linear", "k = 1e7\n"), "[analysis]\nrun = fault_analysis_throw_int\n");
  expectOneError(r, {"plugin fault_analysis_throw_int (" + kFaultySo + ") in analysis fault_analysis_throw_int (run)",
                     "threw a non-standard exception of type int"});
}

// The figure code of an analysis from a plugin file is guarded too (whirl run --figures).
TEST(FaultyAnalysisCli, ThrowIntInTheFiguresNamesTheAnalysis) {
  const fs::path dir = scratch() / "figures";
  fs::create_directories(dir);
  std::ofstream(dir / "model.toml") << model("linear", "k = 1e7\n");
  std::ofstream(dir / "study.ini") << "[analysis]\nrun = fault_figures_throw_int\n";
  const test::CliRun r = test::runWhirl("run " + (dir / "model.toml").string() + " -c " + (dir / "study.ini").string() +
                                            " -o " + (dir / "out").string() + " --figures --plugin-dir " + kFaulty,
                                        dir);
  expectOneError(r, {"plugin fault_figures_throw_int (" + kFaultySo + ") in the figures of analysis fault_figures_throw_int",
                     "threw a non-standard exception of type int"});
}

struct BadRegistration {
  const char* name;
  std::string what;
};

class BadRegistrationCli : public ::testing::TestWithParam<BadRegistration> {};

TEST_P(BadRegistrationCli, RefusedWithOneErrorNamingTheFile) {
  const BadRegistration& b = GetParam();
  const fs::path dir = scratch() / b.name;
  fs::create_directories(dir);
  const test::CliRun r = test::runWhirl("plugins --plugin-dir " + bad(b.name).parent_path().string(), dir);
  expectOneError(r, {bad(b.name).string(), b.what});
}

INSTANTIATE_TEST_SUITE_P(
    Issue17, BadRegistrationCli,
    ::testing::Values(BadRegistration{"bad_key_empty", "bearing key '' (from " + bad("bad_key_empty").string() +
                                                           ") is not a valid key (it is empty)"},
                      BadRegistration{"bad_key_chars", "bearing key 'Fluid Film!' (from " + bad("bad_key_chars").string() +
                                                           ") is not a valid key"},
                      BadRegistration{"registration_throws_int", "its registration threw a non-standard exception"},
                      BadRegistration{"registration_throws_runtime", "its registration failed: out of table memory"}),
    [](const auto& p) { return std::string(p.param.name); });

// ---- in process: the classes of the errors, the numbers in the message, registration ----------

template <class E, class F> std::string messageOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong class: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::unique_ptr<BearingImpedance> faultyBearing(Registry& r, const std::string& key) {
  if (!r.has<BearingImpedance>(key)) r.loadFile(kFaultySo);
  return r.make<BearingImpedance>(key, {}, Units(), "model.toml:12: bearing 'left'", {}, "bearing left");
}

TEST(FaultyBearing, AWhirlErrorKeepsItsClassAndGainsItsPlace) {
  Registry r;
  const auto input = faultyBearing(r, "fault_input_error");
  // 100 rad/s = 954.93 rpm, 50 rad/s = 7.95775 Hz
  EXPECT_EQ(messageOf<InputError>([&] { input->coefficients(100.0, 50.0); }),
            "plugin fault_input_error (" + kFaultySo +
                ") at bearing left, Ω = 954.93 rpm, ν = 7.95775 Hz: speed outside the table of this bearing");
  const auto numerical = faultyBearing(r, "fault_numerical_error");
  EXPECT_NE(messageOf<NumericalError>([&] { numerical->coefficients(100.0, 50.0); }).find("at bearing left, Ω = 954.93 rpm"),
            std::string::npos);
  const auto other = faultyBearing(r, "fault_runtime_error");
  EXPECT_NE(messageOf<PluginError>([&] { other->coefficients(0.0, 0.0); }).find("Ω = 0 rpm, ν = 0 Hz: threw std::runtime_error"),
            std::string::npos);
  const auto any = faultyBearing(r, "fault_throw_int");
  EXPECT_NE(messageOf<PluginError>([&] { any->coefficients(0.0, 0.0); }).find("non-standard exception of type int"),
            std::string::npos);
}

TEST(FaultyBearing, ContradictedCapabilityAndNonFiniteValuesAreRefused) {
  Registry r;
  const auto angular = faultyBearing(r, "fault_angular_undeclared");
  EXPECT_FALSE(angular->hasAngularCoefficients());
  EXPECT_NE(messageOf<PluginError>([&] { angular->coefficients(10.0, 10.0); }).find("hasAngularCoefficients() is false"),
            std::string::npos);
  EXPECT_NE(messageOf<PluginError>([&] { faultyBearing(r, "fault_nan")->coefficients(10.0, 10.0); }).find("Kxy = nan"),
            std::string::npos);
  EXPECT_NE(messageOf<PluginError>([&] { faultyBearing(r, "fault_null_factory"); })
                .find("model.toml:12: bearing 'left': plugin fault_null_factory (" + kFaultySo + "): its factory returned no"),
            std::string::npos);
}

TEST(FaultyRegistration, NothingOfAFailedPluginStaysRegistered) {
  for (const char* name : {"registration_throws_int", "registration_throws_runtime"}) {
    Registry r;
    EXPECT_NE(messageOf<PluginError>([&] { r.loadFile(bad(name)); }).find(bad(name).string()), std::string::npos);
    EXPECT_FALSE(r.has<BearingImpedance>("fault_partial")) << name;
  }
}

TEST(FaultyRegistration, KeysAreValidatedWhenRegistered) {
  for (const char* ok : {"linear", "fluid_film_table", "a", "k2"}) EXPECT_TRUE(Registry::validKey(ok)) << ok;
  for (const char* no : {"", "Linear", "2k", "fluid-film", "a b", "_x", "key\n"}) EXPECT_FALSE(Registry::validKey(no)) << no;
  EXPECT_FALSE(Registry::validKey(std::string(65, 'a')));
  EXPECT_TRUE(Registry::validKey(std::string(64, 'a')));
  Registry r;
  EXPECT_NE(messageOf<PluginError>([&] {
              r.add<BearingImpedance>("", "empty", {}, [](const ParamSet&) { return std::unique_ptr<BearingImpedance>(); });
            }).find("is not a valid key (it is empty)"),
            std::string::npos);
}

// The bundled plugins are guarded too, and the guard changes no number: a linear bearing
// returns exactly its coefficients.
TEST(GuardedBundledPlugin, LinearBearingCoefficientsPassUnchanged) {
  Registry r;
  r.loadDirectory(WHIRL_TEST_PLUGIN_DIR);
  RawParams p{{"k", RawParam{"1.5e6", "test", ""}}, {"kxy", RawParam{"-2.5e5", "test", ""}}, {"b", RawParam{"310", "test", ""}}};
  const auto b = r.make<BearingImpedance>("linear", p, Units(), "test", {}, "bearing left");
  const BearingCoefficients c = b->coefficients(300.0, 200.0);
  EXPECT_EQ(c.K(0, 0), 1.5e6);
  EXPECT_EQ(c.K(0, 1), -2.5e5);
  EXPECT_EQ(c.B(1, 1), 310.0);
  EXPECT_FALSE(b->hasAngularCoefficients());
}

}  // namespace
