// `whirl run DECK`, `whirl convert` both ways and `--layout report` on the shipped decks:
// the deck gives the same results as the modern model, and a round-tripped deck the same as
// the original.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("whirl_deck_cli_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

Result whirl(const std::string& args) {
  const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const std::string cmd = std::string(WHIRL_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string tl(const std::string& f) { return std::string(WHIRL_SOURCE_DIR) + "/models/tonnesen_lund/" + f; }

/// Column `name` of a CSV file (header "name [unit]" or "name").
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  std::size_t k = 0;
  while (k < head.size() && head[k].rfind(name, 0) != 0) ++k;
  std::vector<double> out;
  if (k == head.size()) return out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c;
    for (std::size_t i = 0; i <= k && std::getline(ss, c, ','); ++i) {
    }
    out.push_back(std::atof(c.c_str()));
  }
  return out;
}

}  // namespace

TEST(DeckCli, RunDeckEqualsTheModernModel) {
  const fs::path d = scratch() / "cs";
  const Result deck = whirl("run " + tl("critical_speeds.deck") + " -o " + d.string());
  ASSERT_EQ(deck.code, 0) << deck.err;
  EXPECT_TRUE(fs::exists(d / "critical_speeds.toml"));  // the converted files are kept
  // the modern model with the deck's study: same rotor, values to the deck's 9 digits
  const Result toml = whirl("run " + tl("model.toml") + " -c " + (d / "critical_speeds.ini").string() + " -o " +
                            (scratch() / "cs_toml").string());
  ASSERT_EQ(toml.code, 0) << toml.err;
  const auto a = column(d / "critical_speeds.csv", "speed"), b = column(scratch() / "cs_toml" / "critical_speeds.csv", "speed");
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  // the deck rounds calibrated inputs to 9 significant digits (relative change < 1e-8): 1e-7
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-7 * b[i]);
  // the reconstruction was calibrated to the report's first forward critical near 5920 rpm
  EXPECT_NEAR(a[0], 5920.0, 0.03 * 5920.0);
  EXPECT_NE(deck.out.find("Undamped critical speeds"), std::string::npos);
}

TEST(DeckCli, ConvertRoundTripGivesTheSameDeckAndResults) {
  const fs::path d = scratch() / "rt";
  fs::create_directories(d);
  Result r = whirl("convert " + tl("critical_speeds.deck") + " -o " + (d / "cs.toml").string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(d / "cs.toml") && fs::exists(d / "cs.ini"));
  r = whirl("convert " + (d / "cs.toml").string() + " --to deck -o " + (d / "back.deck").string());
  ASSERT_EQ(r.code, 0) << r.err;
  // written from the same numbers, the deck is the original card for card
  EXPECT_EQ(slurp(d / "back.deck"), slurp(tl("critical_speeds.deck")));
  r = whirl("run " + (d / "back.deck").string() + " -o " + (d / "run_back").string());
  ASSERT_EQ(r.code, 0) << r.err;
  r = whirl("run " + tl("critical_speeds.deck") + " -o " + (d / "run_orig").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(column(d / "run_back" / "critical_speeds.csv", "speed"), column(d / "run_orig" / "critical_speeds.csv", "speed"));
}

TEST(DeckCli, UnbalanceDeckWithTwoSpeedGroups) {
  const fs::path d = scratch() / "ub";
  const Result r = whirl("run " + tl("unbalance.deck") + " -o " + d.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("converted to 1 Whirl model"), std::string::npos) << r.out;
  // each speed group's peak lies inside it (the report: 4230-4349 rpm and 6928-7182 rpm)
  const std::pair<const char*, std::pair<double, double>> groups[] = {{"g1", {4000, 5000}}, {"g2", {6000, 8000}}};
  for (const auto& [g, range] : groups) {
    const auto peaks = column(d / ("unbalance_response_peaks@" + std::string(g) + ".csv"), "speed");
    ASSERT_FALSE(peaks.empty()) << g;
    for (double p : peaks) EXPECT_TRUE(p > range.first && p < range.second) << g << ": " << p;
  }
  const Result c = whirl("convert " + tl("unbalance.deck") + " -o " + (d / "ub.toml").string());
  ASSERT_EQ(c.code, 0) << c.err;
  const Result back = whirl("convert " + (d / "ub.toml").string() + " --to deck -o " + (d / "back.deck").string());
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_EQ(slurp(d / "back.deck"), slurp(tl("unbalance.deck")));
}

TEST(DeckCli, DeckWithTwoParts) {
  // a second speed group on 800,000 lb/in Level I springs: two models, run into part1/ and part2/
  const fs::path d = scratch() / "two";
  fs::create_directories(d);
  std::string text = slurp(tl("level1_soft.deck"));
  text.replace(0, 10, "    2    0");
  text += "    1\n   11    1    2000.0    9000.0\n    1    1  800000.0       0.0\n    2    0  800000.0       0.0\n";
  std::ofstream(d / "two.deck") << text;
  const Result r = whirl("run " + (d / "two.deck").string() + " -o " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("converted to 2 Whirl models"), std::string::npos);
  EXPECT_FALSE(column(d / "out" / "part1" / "level1_listing.csv", "speed").empty());
  EXPECT_FALSE(column(d / "out" / "part2" / "level1_listing.csv", "speed").empty());
  const Result c = whirl("convert " + (d / "two.deck").string() + " -o " + (d / "m.toml").string());
  ASSERT_EQ(c.code, 0) << c.err;
  const Result back = whirl("convert " + (d / "m.toml").string() + " " + (d / "m-2.toml").string() + " --to deck -o " +
                            (d / "back.deck").string());
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_EQ(slurp(d / "back.deck"), text);
}

TEST(DeckCli, ReportLayout) {
  const Result r = whirl("run " + tl("critical_speeds.deck") + " --layout report -o " + (scratch() / "lay").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"1.0    CRITICAL SPEEDS, BALL BEARINGS", "2.0    SHAFT DIMENSIONS", "5.0    BEARING LOAD DISTRIBUTION", "6.0    NUMBER OF SPEED GROUPS 1",
                        "11.0   BENDING END DETERMINANTS", "13.0   LEVEL I DYNAMIC BEARING DATA", "14.0   CALCULATION SUMMARY",
                        "16.0   LEVEL II BEARING DATA", "18.0   CRITICAL SPEED CALCULATION"})
    EXPECT_NE(r.out.find(s), std::string::npos) << "missing '" << s << "'";
  EXPECT_TRUE(fs::exists(scratch() / "lay" / "whirl-report.txt"));
  // a modern model in the report's layout (with the deck's study: at most 11 points per group)
  const Result m = whirl("run " + tl("model.toml") + " -c " + (scratch() / "lay" / "critical_speeds.ini").string() +
                         " --layout report -o " + (scratch() / "lay2").string());
  EXPECT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("18.0   CRITICAL SPEED CALCULATION"), std::string::npos);
  // the bundled study sweeps 40 points and runs natural_frequencies, which has no report item: with
  // nothing the report's program can print, one error names every reason
  const Result big = whirl("run " + tl("model.toml") + " --layout report -o " + (scratch() / "lay3").string());
  EXPECT_EQ(big.code, 1);
  EXPECT_NE(big.err.find("--layout report: no analysis of this study has an item in the report's printout (critical_speeds: "),
            std::string::npos)
      << big.err;
  EXPECT_NE(big.err.find("critical_speeds.points asks for 40 points in a group"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("natural_frequencies: "), std::string::npos) << big.err;
}

TEST(DeckCli, ReportLayoutOfAModelPrintsWhatHasAnItemAndNotesTheRest) {
  // issue 15 item 2: the bundled study was refused outright because natural_frequencies has no
  // report item; now the critical speeds are laid out and one note names what was left out
  const fs::path out = scratch() / "lay4";
  const Result r = whirl("run " + tl("model.toml") + " --layout report --set critical_speeds.points=11 -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("note: --layout report prints the analyses the report's program has items for; left out (their "
                        "results are in whirl-report.txt and the CSV files): natural_frequencies: ",
                        0),
            0u)
      << r.out;
  EXPECT_NE(r.out.find("18.0   CRITICAL SPEED CALCULATION"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "natural_frequencies.csv")) << "the left-out analysis still ran";
  EXPECT_NE(slurp(out / "whirl-report.txt").find("Undamped natural frequencies"), std::string::npos);
}

TEST(DeckCli, BadDeckGivesOneClearError) {
  const fs::path bad = scratch() / "bad.deck";
  std::string text = slurp(tl("critical_speeds.deck"));
  text.replace(text.find("   32    1   18"), 5, "   99");
  std::ofstream(bad) << text;
  const Result r = whirl("run " + bad.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.deck:3: Card 3 (rotor model parameters), columns 1-5 (LSEG"), std::string::npos) << r.err;
}

TEST(DeckCli, DampedAsynchronousDeckInTheReportLayout) {
  const fs::path d = scratch() / "da";
  const Result r = whirl("run " + tl("damped_async.deck") + " --layout report -o " + d.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"9.0    EXCITATION FREQUENCIES (Hz)", "21.1   ASYNCHRONOUS RESPONSE: EXCITATION AND RESPONSE ORBITS", "21.2   ITERATION RECORD",
                        "21.3   DAMPED NATURAL MODES"})
    EXPECT_NE(r.out.find(s), std::string::npos) << "missing '" << s << "'";
  // a damped mode inside the first frequency group (the report: 68.11 Hz)
  bool found = false;
  for (double f : column(d / "damped_modes@g1f1.csv", "seed nu_a")) found = found || (f > 60.0 && f < 80.0);
  EXPECT_TRUE(found);
}

TEST(DeckCli, AsynchronousResonanceDeckWithTorsion) {
  // critical_speeds.deck turned into an asynchronous run at 8000 rpm (LRUN = 0), bending and
  // torsion (LTYP = 3), IRUN = 3: Items 9.0, 11.0, 12.0 and 20.0 of the report
  const fs::path d = scratch() / "async";
  fs::create_directories(d);
  std::istringstream in(slurp(tl("critical_speeds.deck")));
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 3) line = "   32    1   18    2    3    4    0";
    if (n == 59) line = "    0";
    if (n == 60) line = "    1    2    8000.0    8000.0";
    if (n == 63) line = "    1      80.0     120.0\n    2    5     200.0     500.0\n    3    0    0    0    0    0    0    0";
    text += line + "\n";
  }
  text.replace(text.find("    1      80.0"), 15, "    1    7      80.0");
  std::ofstream(d / "async.deck") << text;
  const Result r = whirl("run " + (d / "async.deck").string() + " --layout report -o " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"7.0    TYPE OF VIBRATION: TORSION AND BENDING", "9.0    EXCITATION FREQUENCIES (Hz)",
                        "12.0   TORSIONAL END STIFFNESS", "20.0   ASYNCHRONOUS RESONANCE"})
    EXPECT_NE(r.out.find(s), std::string::npos) << "missing '" << s << "'\n" << r.out.substr(0, 3000);
  // the forward resonance at 8000 rpm lies in 80-120 Hz (the first critical, ~98 Hz, moves little with speed)
  const auto f = column(d / "out" / "resonances.csv", "frequency");
  ASSERT_FALSE(f.empty());
  bool in_group = false;
  for (double x : f) in_group = in_group || (x > 80.0 && x < 120.0);
  EXPECT_TRUE(in_group);
  // and the deck comes back card for card
  const Result c = whirl("convert " + (d / "async.deck").string() + " -o " + (d / "a.toml").string());
  ASSERT_EQ(c.code, 0) << c.err;
  const Result back = whirl("convert " + (d / "a.toml").string() + " --to deck -o " + (d / "back.deck").string());
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_EQ(slurp(d / "back.deck"), text);
}

TEST(DeckCli, StudyFileWithADeckIsRefused) {
  const Result r = whirl("run " + tl("critical_speeds.deck") + " -c " + tl("study.ini") + " -o " + (scratch() / "c").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("a deck carries its own study"), std::string::npos) << r.err;
}

/// Rows (frequency) of a resonance table whose whirl column is `whirl`.
std::vector<double> resonances(const fs::path& csv, const std::string& whirl) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    if (c.size() > 3 && c[1] == whirl) out.push_back(std::atof(c[3].c_str()));
  }
  return out;
}

TEST(DeckCli, DecksAgreeWithTheSampleRotorStudies) {
  // the same studies written as TOML model + INI (models/tonnesen_lund, issue 7 items 1-2): the
  // decks' inputs differ only by the 10-column rounding (< 1e-8), so the roots agree to 1e-6
  const fs::path d = scratch() / "studies";
  Result r = whirl("run " + tl("unbalance.deck") + " -o " + (d / "ub_deck").string());
  ASSERT_EQ(r.code, 0) << r.err;
  r = whirl("run " + tl("soft_mounted.toml") + " -c " + tl("study3_unbalance.ini") + " -o " + (d / "ub_toml").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& [mine, theirs] : {std::pair<const char*, const char*>{"g1", "low"}, {"g2", "high"}}) {
    const auto a = column(d / "ub_deck" / ("unbalance_response_peaks@" + std::string(mine) + ".csv"), "speed");
    const auto b = column(d / "ub_toml" / ("unbalance_response_peaks@" + std::string(theirs) + ".csv"), "speed");
    ASSERT_EQ(a.size(), b.size()) << mine;
    ASSERT_FALSE(a.empty());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6 * b[i]) << mine << " peak " << i;
  }
  r = whirl("run " + tl("async_resonance.deck") + " -o " + (d / "as_deck").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("converted to 2 Whirl models"), std::string::npos);  // two Level I springs
  r = whirl("run " + tl("soft_mounted.toml") + " -c " + tl("study4_async_resonances.ini") + " -o " + (d / "as_toml").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& [part, inst] : {std::pair<const char*, const char*>{"part1", "half_speed"}, {"part2", "near_sync"}})
    for (const char* whirl_sense : {"forward", "backward"}) {
      const auto a = resonances(d / "as_deck" / part / "resonances.csv", whirl_sense);
      const auto b = resonances(d / "as_toml" / ("resonances@" + std::string(inst) + ".csv"), whirl_sense);
      ASSERT_FALSE(b.empty()) << inst;
      ASSERT_EQ(a.size(), b.size()) << inst << " " << whirl_sense;
      for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6 * b[i]) << inst << " " << whirl_sense;
    }
}

namespace {

/// The rows of every item 11.0 (bending end determinants) of a report-layout printout, in order.
std::vector<int> determinantRows(const std::string& out) {
  std::vector<int> rows;
  std::istringstream in(out);
  std::string line;
  int* n = nullptr;
  while (std::getline(in, line)) {
    if (line.rfind("11.0 ", 0) == 0) {
      rows.push_back(0);
      n = &rows.back();
      std::getline(in, line);  // the heading
      continue;
    }
    if (line.empty()) n = nullptr;
    else if (n) ++*n;
  }
  return rows;
}

}  // namespace

// Issue 15, item 1: a speed group's rows come from its own part and instance, never from a
// group whose window touches or overlaps it. The shipped deck's two groups (50-90 Hz and
// 85-115 Hz) are computed on different springs (two parts): 11 + 11 rows, not 13 + 12. A deck
// whose two touching groups share the springs (one part, two instances): 11 + 11, not 12 + 12.
TEST(DeckCli, ReportLayoutGroupsHoldOnlyTheirOwnRows) {
  const Result shipped = whirl("run " + tl("async_resonance.deck") + " --layout report -o " + (scratch() / "own1").string());
  ASSERT_EQ(shipped.code, 0) << shipped.err;
  EXPECT_EQ(determinantRows(shipped.out), (std::vector<int>{11, 11})) << shipped.out;
  std::string deck = slurp(tl("async_resonance.deck"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"  960950.0", "  139890.0"}, {"      85.0     115.0", "      90.0     130.0"}}) {
    const auto at = deck.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    deck.replace(at, from.size(), to);
    if (from == "  960950.0") deck.replace(deck.find(from), from.size(), to);  // both bearings
  }
  const fs::path touching = scratch() / "touching.deck";
  std::ofstream(touching) << deck;
  const Result one_part = whirl("run " + touching.string() + " --layout report -o " + (scratch() / "own2").string());
  ASSERT_EQ(one_part.code, 0) << one_part.err;
  EXPECT_NE(one_part.out.find("converted to 1 Whirl model"), std::string::npos) << one_part.out;
  EXPECT_EQ(determinantRows(one_part.out), (std::vector<int>{11, 11})) << one_part.out;
}

TEST(DeckCli, Card7AngularStiffnessZeroMeansNoAngularRestraint) {
  // Card 7 T5 = 0 (the shipped deck) with an angular Level I spring on Card 12: the static
  // loads are those without angular restraint (no bearing moments; the two-bearing loads are
  // statically determinate), as the report's Card 7 data alone set the load distribution. An
  // angular T5 restrains the slopes: bearing moments appear and the loads move.
  const std::string deck = slurp(tl("critical_speeds.deck"));
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = deck;
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
    return s;
  };
  const std::string card12 = "  800000.0       0.0\n", card12_angular = "  800000.0  500000.0\n";
  ASSERT_NE(deck.find(card12), std::string::npos);
  const auto loads = [&](const std::string& text, const std::string& name) {
    const fs::path d = scratch() / name;
    fs::create_directories(d);
    std::ofstream(d / "in.deck") << text;
    const Result r = whirl("run " + (d / "in.deck").string() + " -o " + (d / "out").string());
    EXPECT_EQ(r.code, 0) << r.err;
    return std::make_pair(column(d / "out" / "static_loads.csv", "load x"),
                          column(d / "out" / "static_loads.csv", "moment x"));
  };
  const auto [load0, moment0] = loads(deck, "t5_plain");
  const auto [load1, moment1] = loads(replaced(card12, card12_angular), "t5_card12_angular");
  ASSERT_EQ(load0.size(), 2u);
  ASSERT_EQ(load1.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_NEAR(load1[b], load0[b], 1e-9 * load0[b]) << "bearing " << b;
    EXPECT_EQ(moment1[b], 0.0) << "bearing " << b;
  }
  // the seed rotor's loads (docs/validation.md): 186.709 / 226.611 lbf
  EXPECT_NEAR(load0[0], 186.709, 1e-3);
  EXPECT_NEAR(load0[1], 226.611, 1e-3);
  // Card 7 "    1    2       0.0       0.0       0.0       0.0       0.0       0.0": T5 (columns
  // 51-70) set to 5e5 in-lb/rad in both planes restrains the slopes
  std::string t5 = replaced(card12, card12_angular);
  for (const char* b : {"    1    2", "    2   29"}) {
    const std::string from = std::string(b) + "       0.0       0.0       0.0       0.0       0.0       0.0\n";
    const std::size_t at = t5.find(from);
    ASSERT_NE(at, std::string::npos) << b;
    t5.replace(at, from.size(), std::string(b) + "       0.0       0.0       0.0       0.0  500000.0  500000.0\n");
  }
  const auto [load2, moment2] = loads(t5, "t5_given");
  ASSERT_EQ(moment2.size(), 2u);
  EXPECT_GT(std::abs(moment2[0]) + std::abs(moment2[1]), 1.0);
  EXPECT_GT(std::abs(load2[0] - load0[0]), 1e-3);
}
