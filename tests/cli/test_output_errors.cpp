// Issue 17 items 3, 4 and 6 through the `whirl` program: no silent output loss (a file that
// cannot be written is one error naming it, exit code 1, and "Results written" is not printed),
// `whirl convert` never overwrites its input (nor an existing file without --force), input
// files must be regular files of bounded size, study and --set errors name their place, and
// exceptions of libraries become the same one-line error.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "CliSupport.hpp"

namespace fs = std::filesystem;
using whirl::test::CliRun;
using whirl::test::slurpFile;

namespace {

const std::string kSource = WHIRL_SOURCE_DIR;
const std::string kJeffcott = kSource + "/models/jeffcott/model.toml";
const std::string kDeck = kSource + "/models/tonnesen_lund/critical_speeds.deck";

/// A fresh scratch folder for one test.
fs::path fresh(const std::string& name) {
  const fs::path d = whirl::test::scratchDir("whirl_output_errors") / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

CliRun runCli(const std::string& args, const fs::path& dir) { return whirl::test::runWhirl(args, dir); }

std::size_t lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

/// Exit code 1 and exactly one line on stderr besides the notes of overrides ("whirl: note:"),
/// starting "whirl: error: " and holding every part.
void expectOneError(const CliRun& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.code, 1) << r.err;
  std::string errors;
  std::istringstream in(r.err);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("whirl: note: ", 0) != 0) errors += line + "\n";
  EXPECT_EQ(lines(errors), 1u) << r.err;
  EXPECT_EQ(errors.rfind("whirl: error: ", 0), 0u) << r.err;
  for (const auto& p : parts) EXPECT_NE(errors.find(p), std::string::npos) << "want '" << p << "' in: " << r.err;
}

std::string inQuotes(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

// results.json a link to /dev/full: the write fails with ENOSPC and says so; the link and the
// device stay (the file a link names is written, not the link replaced by a new file).
TEST(OutputErrors, FullDiskThroughASymlinkIsAnErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path d = fresh("full");
  const fs::path out = d / "out";
  fs::create_directories(out);
  fs::create_symlink("/dev/full", out / "results.json");
  const CliRun r = runCli("run " + kJeffcott + " -o " + inQuotes(out), d);
  expectOneError(r, {(out / "results.json").string() + " (-> /dev/full): cannot write: No space left on device"});
  EXPECT_EQ(r.out.find("Results written"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_symlink(out / "results.json"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_TRUE(fs::exists(out / "critical_speeds.csv"));  // the files before it were written
}

// A link to a regular file: the file it names gets the results, the link stays a link, and no
// temporary file is left beside either.
TEST(OutputErrors, ASymlinkedResultFileIsReplacedBehindTheLink) {
  const fs::path d = fresh("link");
  const fs::path out = d / "out", elsewhere = d / "elsewhere";
  fs::create_directories(out);
  fs::create_directories(elsewhere);
  std::ofstream(elsewhere / "r.json") << "old";
  fs::create_symlink(fs::path("..") / "elsewhere" / "r.json", out / "results.json");
  const CliRun r = runCli("run " + kJeffcott + " -o " + inQuotes(out), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Results written"), std::string::npos);
  EXPECT_TRUE(fs::is_symlink(out / "results.json"));
  EXPECT_NE(slurpFile(elsewhere / "r.json").find("\"tables\""), std::string::npos);
  for (const auto& dir : {out, elsewhere})
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_NE(e.path().filename().string().front(), '.') << "left over: " << e.path();
}

// An output folder below a regular file cannot be made: one error naming the folder.
TEST(OutputErrors, OutputFolderBelowARegularFile) {
  const fs::path d = fresh("notdir");
  std::ofstream(d / "file") << "x";
  const CliRun r = runCli("run " + kJeffcott + " -o " + inQuotes(d / "file" / "out"), d);
  expectOneError(r, {(d / "file" / "out").string() + ": cannot create the folder: Not a directory"});
  EXPECT_EQ(r.out.find("Results written"), std::string::npos);
}

// A result file that is a folder: one error naming the file, no "Results written".
TEST(OutputErrors, AResultFileThatIsAFolder) {
  const fs::path d = fresh("isdir");
  fs::create_directories(d / "out" / "natural_frequencies.csv");
  const CliRun r = runCli("run " + kJeffcott + " -o " + inQuotes(d / "out"), d);
  expectOneError(r, {(d / "out" / "natural_frequencies.csv").string() + ": cannot write: it is a directory"});
  EXPECT_EQ(r.out.find("Results written"), std::string::npos);
}

// Without write permission on the folder (meaningless as root, who may write anyway).
TEST(OutputErrors, AFolderWithoutWritePermission) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: a folder without write permission is still writable";
  const fs::path d = fresh("readonly");
  fs::create_directories(d / "out");
  fs::permissions(d / "out", fs::perms::owner_read | fs::perms::owner_exec);
  const CliRun r = runCli("run " + kJeffcott + " -o " + inQuotes(d / "out"), d);
  fs::permissions(d / "out", fs::perms::owner_all);
  expectOneError(r, {"cannot write: cannot create a temporary file in " + (d / "out").string(), "Permission denied"});
  EXPECT_EQ(r.out.find("Results written"), std::string::npos);
}

// The report itself on a full disk (stdout redirected to /dev/full) is not a success.
TEST(OutputErrors, StandardOutputOnAFullDisk) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path d = fresh("stdout");
  const std::string cmd = std::string(WHIRL_EXE) + " run " + kJeffcott + " -o " + inQuotes(d / "out") +
                          " >/dev/full 2>" + inQuotes(d / "err");
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const CliRun r{WEXITSTATUS(status), "", slurpFile(d / "err")};
  expectOneError(r, {"standard output: the report could not be written"});
}

// ---- whirl convert: never its input, an existing file only with --force

TEST(ConvertOverwrite, NeverOverwritesTheInputDeck) {
  const fs::path d = fresh("convert_input");
  fs::copy_file(kDeck, d / "in.deck");
  const std::string before = slurpFile(d / "in.deck");
  for (const std::string force : {"", " --force"}) {
    const CliRun r = runCli("convert " + inQuotes(d / "in.deck") + " -o " + inQuotes(d / "in.deck") + force, d);
    expectOneError(r, {(d / "in.deck").string() + ": is the input file", "never writes over an input file"});
    EXPECT_EQ(slurpFile(d / "in.deck"), before) << force;
  }
  // also as the study written beside the model (a deck named x.ini), and through a link
  fs::copy_file(kDeck, d / "x.ini");
  CliRun r = runCli("convert " + inQuotes(d / "x.ini") + " --force", d);
  expectOneError(r, {(d / "x.ini").string() + ": is the input file"});
  EXPECT_FALSE(fs::exists(d / "x.toml"));  // nothing written when one file may not be
  r = runCli("run " + inQuotes(d / "x.ini") + " -o " + inQuotes(d), d);  // run converts into its folder
  expectOneError(r, {(d / "x.ini").string() + ": is the input file"});
  EXPECT_EQ(slurpFile(d / "x.ini"), before);
  fs::create_symlink(d / "in.deck", d / "link.toml");
  r = runCli("convert " + inQuotes(d / "in.deck") + " -o " + inQuotes(d / "link.toml") + " --force", d);
  expectOneError(r, {(d / "link.toml").string() + ": is the input file " + (d / "in.deck").string()});
  EXPECT_EQ(slurpFile(d / "in.deck"), before);
}

TEST(ConvertOverwrite, AnExistingOutputNeedsForce) {
  const fs::path d = fresh("convert_force");
  CliRun r = runCli("convert " + kDeck + " -o " + inQuotes(d / "m.toml"), d);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ofstream(d / "m.ini") << "# mine\n";
  r = runCli("convert " + kDeck + " -o " + inQuotes(d / "m.toml"), d);
  expectOneError(r, {(d / "m.toml").string() + ": exists", "--force"});
  EXPECT_EQ(slurpFile(d / "m.ini"), "# mine\n");  // checked before anything is written
  r = runCli("convert " + kDeck + " -o " + inQuotes(d / "m.toml") + " --force", d);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurpFile(d / "m.ini"), "# mine\n");

  // --to deck: the model and its study are inputs; another existing file needs --force
  for (const char* input : {"m.toml", "m.ini"}) {
    r = runCli("convert " + inQuotes(d / "m.toml") + " --to deck -o " + inQuotes(d / input) + " --force", d);
    expectOneError(r, {(d / input).string() + ": is the input file"});
  }
  std::ofstream(d / "out.deck") << "old\n";
  r = runCli("convert " + inQuotes(d / "m.toml") + " --to deck -o " + inQuotes(d / "out.deck"), d);
  expectOneError(r, {(d / "out.deck").string() + ": exists", "--force"});
  EXPECT_EQ(slurpFile(d / "out.deck"), "old\n");
  r = runCli("convert " + inQuotes(d / "m.toml") + " --to deck -o " + inQuotes(d / "out.deck") + " --force", d);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurpFile(d / "out.deck"), "old\n");
}

TEST(ConvertOverwrite, HelpNamesForce) {
  const fs::path d = fresh("convert_help");
  const CliRun r = runCli("convert --help", d);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
}

// ---- input files: regular files of bounded size

TEST(InputFiles, NotRegularFilesAreOneErrorNamingTheFile) {
  const fs::path d = fresh("inputs");
  fs::create_directories(d / "folder.toml");
  ASSERT_EQ(::mkfifo((d / "fifo.toml").c_str(), 0600), 0);
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"run /dev/zero", "/dev/zero: cannot read model file: it is a character device, not a regular file"},
      {"run " + inQuotes(d / "folder.toml"), (d / "folder.toml").string() + ": cannot read model file: it is a directory"},
      {"run " + inQuotes(d), d.string() + ": cannot read model file: it is a directory"},
      {"run " + inQuotes(d / "fifo.toml"), (d / "fifo.toml").string() + ": cannot read model file: it is a FIFO"},
      {"run " + inQuotes(d / "missing.toml"), (d / "missing.toml").string() + ": cannot open model file: No such file or directory"},
      {"run " + kJeffcott + " -c /dev/zero", "/dev/zero: cannot read study file: it is a character device"},
      {"run " + kJeffcott + " -c " + inQuotes(d), d.string() + ": cannot read study file: it is a directory"},
      {"convert " + inQuotes(d / "folder.toml") + " --to deck", (d / "folder.toml").string() + ": cannot read model file: it is a directory"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    expectOneError(runCli(c.args + " -o " + inQuotes(d / "out"), d), {c.expected});
  }
  fs::create_directories(d / "cards.deck");
  expectOneError(runCli("run " + inQuotes(d / "cards.deck") + " -o " + inQuotes(d / "out"), d),
                 {(d / "cards.deck").string() + ": cannot read deck file: it is a directory"});
}

TEST(InputFiles, AModelLargerThanTheLimit) {
  const fs::path d = fresh("large");
  {
    std::ofstream big(d / "big.toml");
    big << "[model]\n";
  }
  fs::resize_file(d / "big.toml", (std::uintmax_t(64) << 20) + 1);  // sparse: nothing is written
  expectOneError(runCli("run " + inQuotes(d / "big.toml") + " -o " + inQuotes(d / "out"), d),
                 {(d / "big.toml").string() + ": cannot read model file: it is 67108865 bytes; the limit is 67108864 bytes (64 MiB)"});
}

TEST(InputFiles, ATimeHistoryThatIsADevice) {
  const fs::path d = fresh("history");
  const CliRun r = runCli("run " + kSource + "/models/irvine_appendix_a/model.toml --set analysis.run=arbitrary "
                         "--set arbitrary.file=/dev/zero --set output.histories=false -o " + inQuotes(d / "out"), d);
  expectOneError(r, {"/dev/zero: cannot read time-history file: it is a character device"});
}

// ---- every error names its place

TEST(ErrorPlaces, StudyFileErrorsCarryFileAndLine) {
  const fs::path d = fresh("study_lines");
  const std::string study = (d / "s.ini").string();
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"[analysis]\nrun = natural_frequencies\n\n[natural_frequencies]\nf_max_hz = 1e308\n",
       study + ":5: key 'natural_frequencies.f_max_hz': parameter 'f_max_hz' = '1e308' is out of range"},
      {"[analysis]\nrun = natural_frequencies\n[natural_frequencies]\n# comment\nf_max_hz = 100\npointz = 3\n",
       study + ":6: key 'natural_frequencies.pointz': unknown study key 'natural_frequencies.pointz'"},
      {"[analysis]\nrun = natural_frequencies\nthis line is wrong\n",
       study + ":3: 'this line is wrong' is neither a [section] line nor a key = value line"},
      {"[analysis]\nrun = natural_frequencies\n[natural_frequencies]\nf_max_hz = 100\n[natural_frequencies]\nf_max_hz = 200\n",
       study + ":6: key 'natural_frequencies.f_max_hz' = '200' is given twice in the file (first = '100' at " + study + ":4)"},
      {"[analysis]\nrun = natural_frequencies\n[element]\nmodel = no_such_element\n[natural_frequencies]\nf_max_hz = 100\n",
       study + ":4: key 'element.model'"},
      {"# an unknown analysis\n[analysis]\nrun = no_such, natural_frequencies\n",
       study + ":3: key 'analysis.run': entry 'no_such' is unknown for a rotor model"},
      {"[analysis]\nrun = unbalance_response\n[unbalance_response]\nrpm_min = 100\nrpm_max = 1000\nstations = 2, 9\n"
       "amounts = 1, 1\n",
       study + ":6: key 'unbalance_response.stations': entry 9 is not a station number; valid: 1..3"},
      {"[analysis]\nrun = critical_speeds\n[critical_speeds]\nspeed_groups_rpm = 4000:5000\n",
       study + ":4: key 'critical_speeds.speed_groups_rpm': entry '4000:5000' is not lower:upper:points"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    std::ofstream(study) << c.text;
    expectOneError(runCli("run " + kJeffcott + " -c " + inQuotes(study) + " -o " + inQuotes(d / "out"), d), {c.expected});
  }
}

TEST(ErrorPlaces, SetErrorsSayTheSetOption) {
  const fs::path d = fresh("set_errors");
  struct Case {
    std::string set, expected;
  };
  const std::vector<Case> cases = {
      {"natural_frequencies.f_max_hz=1e308", "--set natural_frequencies.f_max_hz=1e308: parameter 'f_max_hz' = '1e308' is out of range"},
      {"natural_frequencies.pointz=3", "--set natural_frequencies.pointz=3: unknown study key 'natural_frequencies.pointz'"},
      {"no_equals_sign", "--set 'no_equals_sign': expected section.key=value"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    expectOneError(runCli("run " + kJeffcott + " --set " + c.set + " -o " + inQuotes(d / "out"), d), {c.expected});
  }
}

// --set over a key of the study file is documented to win; the run says so on stderr (the
// report on stdout is unchanged), naming the key, both values and the file and line.
TEST(ErrorPlaces, OverridesAreReported) {
  const fs::path d = fresh("overrides");
  CliRun r = runCli("run " + kJeffcott + " --set natural_frequencies.f_max_hz=500 -o " + inQuotes(d / "out"), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("whirl: note: --set natural_frequencies.f_max_hz=500 overrides natural_frequencies.f_max_hz = "
                       "'1000' of " + kSource + "/models/jeffcott/study.ini:18\n"),
            std::string::npos)
      << r.err;
  // a study file over a model's [study] table (an isolated mass): the same note
  r = runCli("run " + kSource + "/models/irvine_appendix_a/model.toml --set analysis.run=modes -o " + inQuotes(d / "iso"), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("whirl: note: " + kSource + "/models/irvine_appendix_a/study.ini:6 overrides analysis.run = "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("of " + kSource + "/models/irvine_appendix_a/model.toml:29\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("whirl: note: --set analysis.run=modes overrides analysis.run = 'modes, transmissibility"),
            std::string::npos)
      << r.err;
  // a deck's converted study, and whirl compare's --set (a --vary value is no override)
  r = runCli("run " + kDeck + " --set analysis.run=critical_speeds -o " + inQuotes(d / "deck"), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("whirl: note: --set analysis.run=critical_speeds overrides analysis.run = 'static_loads, "
                       "level1_listing, critical_speeds' of " + (d / "deck" / "critical_speeds.ini").string() + ":5\n"),
            std::string::npos)
      << r.err;
  r = runCli("compare " + kJeffcott + " --vary natural_frequencies.points=20,30 --set natural_frequencies.f_max_hz=500 -o " +
             inQuotes(d / "cmp"), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("whirl: note: --set natural_frequencies.f_max_hz=500 overrides"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("natural_frequencies.points"), std::string::npos) << r.err;
  r = runCli("compare " + kJeffcott + " --vary natural_frequencies.points=20,30 --set natural_frequencies.points=25 -o " +
             inQuotes(d / "cmp2"), d);
  expectOneError(r, {"--vary natural_frequencies.points and --set natural_frequencies.points=25 name the same key"});
}

// A library's exception (here nlohmann::json's, from a results.json with a wrong type) is the
// same one-line error, naming the place, with exit code 1.
TEST(ErrorPlaces, LibraryExceptionsBecomeOneLine) {
  const fs::path d = fresh("library");
  fs::create_directories(d / "res");
  std::ofstream(d / "res" / "results.json") << R"({"info": {}, "tables": {"t": {"title": 5, "columns": [], "rows": []}}})";
  const CliRun r = runCli("report " + inQuotes(d / "res") + " -o " + inQuotes(d / "r.html"), d);
  expectOneError(r, {"whirl: error: " + (d / "res").string() + ": [json.exception.type_error", "(while drawing its figures"});
}

// A std::filesystem error (here: a results folder that is a link to itself) names its path.
TEST(ErrorPlaces, FilesystemErrorsNameTheirPath) {
  const fs::path d = fresh("fs_error");
  fs::create_symlink(d / "loop", d / "loop");
  const CliRun r = runCli("report " + inQuotes(d / "loop"), d);
  expectOneError(r, {"whirl: error: " + (d / "loop" / "results.json").string() + ": ", "Too many levels of symbolic links",
                     "(while drawing its figures"});
  EXPECT_EQ(r.err.find("filesystem error:"), std::string::npos) << r.err;
}

// Memory exhausted (std::bad_alloc) is a message, not an abort, naming the analysis. A shock
// of 100 s needs about 300 MB (a default run of this model fits in 100 MB of address space):
// well above the 150 MB allowed here, well below the 1 GB at which a declared limit of shock
// runs refuses before allocating.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WHIRL_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define WHIRL_TEST_ASAN 1
#endif

TEST(ErrorPlaces, ExhaustedMemoryIsOneLine) {
#ifdef WHIRL_TEST_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit and reports allocation failures itself";
#endif
  const fs::path d = fresh("memory");
  const std::string cmd = "ulimit -v 150000; " + std::string(WHIRL_EXE) + " run " + kSource +
                          "/models/irvine_appendix_a/model.toml --set analysis.run=half_sine "
                          "--set half_sine.end_time_s=100 --set output.histories=false -o " +
                          inQuotes(d / "out") + " >/dev/null 2>" + inQuotes(d / "err");
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal";
  const CliRun r{WEXITSTATUS(status), "", slurpFile(d / "err")};
  expectOneError(r, {"analysis 'half_sine': memory was exhausted (std::bad_alloc) while it ran"});
}
